"""The translator grounding's DNF terms: absorption keeps exactly the minimal distinct terms."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from obtea.domain.pddl.fd_grounding import _minimal

TERMS = st.lists(st.frozensets(st.integers(min_value=0, max_value=11), max_size=6), max_size=80)


@settings(max_examples=300, deadline=None)
@given(TERMS)
def test_absorption_keeps_the_minimal_terms_once_each(terms) -> None:
    kept = _minimal(terms)
    assert len(kept) == len(set(kept))
    assert set(kept) == {t for t in terms if not any(other < t for other in terms)}
    assert [len(t) for t in kept] == sorted(len(t) for t in kept)  # shortest first: the order the ground actions follow
