"""The subset index finds a stored subset exactly when a linear scan does, both while the
family is small enough to be scanned and once it lives in the set-trie."""

import pytest
from hypothesis import given
from hypothesis import strategies as st

from obtea.planning.subset_index import SubsetIndex
from obtea.subset_index import SCAN_LIMIT

SETS = st.frozensets(st.integers(0, 12), max_size=6)
#: the default (small families scanned, larger ones moved to the trie) and every family in the trie
LIMITS = pytest.mark.parametrize("scan_limit", [SCAN_LIMIT, 0], ids=["scanned-then-trie", "trie"])


@LIMITS
@given(stored=st.lists(SETS, max_size=60), queries=st.lists(SETS, min_size=1, max_size=10))
def test_subset_query_agrees_with_a_scan(scan_limit, stored: list[frozenset[int]],
                                         queries: list[frozenset[int]]) -> None:
    index = SubsetIndex(scan_limit)
    for item in stored:
        index.add(item)
    assert len(index) == len(set(stored))
    for query in queries:
        assert index.has_subset_of(query) == any(item <= query for item in stored)
        assert index.has_subset_of(sorted(query)) == any(item <= query for item in stored)


@LIMITS
@given(stored=st.lists(st.tuples(SETS, st.integers(0, 5)), max_size=60), query=SETS,
       at_most=st.integers(0, 5))
def test_a_subset_counts_only_when_its_value_is_low_enough(scan_limit, stored, query, at_most) -> None:
    index = SubsetIndex(scan_limit)
    for item, value in stored:
        index.add(item, value)
    assert index.has_subset_of(query, at_most) == any(item <= query and value <= at_most for item, value in stored)
