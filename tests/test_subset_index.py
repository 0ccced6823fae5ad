"""The set-trie finds a stored subset exactly when a linear scan does."""

from hypothesis import given
from hypothesis import strategies as st

from obtea.planning.subset_index import SubsetIndex

SETS = st.frozensets(st.integers(0, 12), max_size=6)


@given(st.lists(SETS, max_size=30), st.lists(SETS, min_size=1, max_size=10))
def test_subset_query_agrees_with_a_scan(stored: list[frozenset[int]], queries: list[frozenset[int]]) -> None:
    index = SubsetIndex()
    for item in stored:
        index.add(item)
    assert len(index) == len(set(stored))
    for query in queries:
        assert index.has_subset_of(query) == any(item <= query for item in stored)
