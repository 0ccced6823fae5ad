"""The set-trie the planners prune with; it lives in :mod:`obtea.subset_index` because the
goal normal forms (a lower layer) use it too."""

from ..subset_index import SubsetIndex

__all__ = ["SubsetIndex"]
