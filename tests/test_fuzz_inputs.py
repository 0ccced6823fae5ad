"""Fuzzing the readers of user input: whatever the goal text or problem file, the result is a
valid value or one short :class:`~obtea.errors.ObteaError`, never another exception, a hang
or a long message (docs/ERRORS.md). ``FUZZ_EXAMPLES=N`` runs N cases per property (default
1000)."""

from __future__ import annotations

import json
import os
import tempfile

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from obtea.errors import GoalSyntaxError, LimitExceededError, ObteaError, ProblemFileError
from obtea.logic import Formula, dnf, parse_goal, to_text
from obtea.planning import plan
from obtea.planning.limits import SearchLimits
from obtea.strips import Task, read_problem
from obtea.strips.problem_file import problem_from_json

PREDICATES = ["On", "Holding", "HandEmpty"]
FUZZ = settings(max_examples=int(os.environ.get("FUZZ_EXAMPLES", 1000)), deadline=None, suppress_health_check=[HealthCheck.too_slow])
LIMITS = SearchLimits(seconds=5, max_conditions=2_000)


def short(error: Exception) -> None:
    """An error message fit for one stderr line: bounded, whatever the input's size."""
    first, *rest = str(error).splitlines()
    assert len(first) <= 400 and len(rest) <= 2 and all(len(line) <= 200 for line in rest), str(error)[:500]


GOAL_PIECES = st.sampled_from([
    "On", "Holding", "HandEmpty", "On_Coffee_Table1", "Holding_Coffee", "Coffee", "Table1", "x", "A.b-c",
    "(", ")", "(", ")", ",", "~", "&", "|", "¬", "∧", "∨", " and ", " or ", " not ", " ", "_", "1",
    "\t", "\n", "é", "'", '"', "$", "((", "))", "~~",
])


@pytest.mark.slow
@FUZZ
@given(st.lists(GOAL_PIECES, max_size=40).map("".join) | st.text(max_size=60))
def test_the_goal_parser_gives_a_formula_or_a_syntax_error(text: str) -> None:
    try:
        formula = parse_goal(text, PREDICATES)
    except GoalSyntaxError as err:
        assert 1 <= err.column <= len(text) + 1
        short(err)
        return
    again = parse_goal(to_text(formula), PREDICATES)
    assert again == formula  # printing and re-parsing gives the same formula
    try:
        terms = dnf(formula)
    except LimitExceededError as err:
        short(err)
        return
    assert all(isinstance(term, frozenset) for term in terms)


def _formulas() -> st.SearchStrategy[str]:
    atom = st.sampled_from(["On(Coffee,Table1)", "Holding(Coffee)", "HandEmpty", "On_Tea_Bar", "P", "Q"])
    return st.recursive(
        atom,
        lambda inner: st.one_of(
            inner.map(lambda f: f"~{f}"),
            inner.map(lambda f: f"({f})"),
            st.lists(inner, min_size=2, max_size=4).map(" & ".join),
            st.lists(inner, min_size=2, max_size=4).map(" | ".join),
        ),
        max_leaves=60,
    )


@pytest.mark.slow
@FUZZ
@given(_formulas(), st.integers(0, 150))
def test_nested_goals_parse_or_are_refused_for_their_depth(text: str, extra: int) -> None:
    text = "~" * extra + text
    try:
        formula = parse_goal(text, PREDICATES)
    except GoalSyntaxError as err:
        assert "nested more than 100 levels deep" in str(err)
        short(err)
        return
    assert isinstance(formula, Formula.__args__)  # type: ignore[attr-defined]
    try:
        dnf(formula)
    except LimitExceededError as err:
        assert "would have" in str(err)


ATOMS = st.sampled_from(["A", "B", "C", "On(Coffee,Table1)", "Holding(Coffee)", "~A", "", " ", "A(", "1-x",
                         "On(Coffee, Table1)", "B.c"])
JSON_VALUES = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats() | st.text(max_size=8) | ATOMS,
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=6) | ATOMS, inner, max_size=4),
    max_leaves=12,
)


def _actions() -> st.SearchStrategy:
    action = st.fixed_dictionaries(
        {"name": st.sampled_from(["a", "b", "c", "Move(X)", ""]) | JSON_VALUES},
        optional={
            "pre": st.lists(ATOMS, max_size=3) | JSON_VALUES,
            "add": st.lists(ATOMS, max_size=3) | JSON_VALUES,
            "del": st.lists(ATOMS, max_size=3) | JSON_VALUES,
            "cost": st.integers(-2, 20) | st.floats(allow_nan=True) | JSON_VALUES,
            "extra": JSON_VALUES,
        },
    )
    return st.lists(action, max_size=5)


PROBLEMS = st.fixed_dictionaries(
    {},
    optional={
        "actions": _actions() | JSON_VALUES,
        "init": st.lists(ATOMS, max_size=4) | JSON_VALUES,
        "goal": st.sampled_from(["A", "B & ~C", "A | On(Coffee,Table1)", "A &", "~", "B_c"]) | JSON_VALUES,
        "mutex_groups": st.lists(st.lists(ATOMS, max_size=3), max_size=2) | JSON_VALUES,
        "name": JSON_VALUES,
        "other": JSON_VALUES,
    },
)


@pytest.mark.slow
@FUZZ
@given(PROBLEMS | JSON_VALUES)
def test_the_problem_reader_gives_a_task_or_a_problem_file_error(data) -> None:
    try:
        task = problem_from_json(data, source="fuzz.json")
    except ProblemFileError as err:
        assert str(err).startswith("fuzz.json")
        short(err)
        return
    assert isinstance(task, Task)
    if task.goal is None:
        return
    try:
        result = plan(task, limits=LIMITS)
    except ObteaError as err:  # unreachable, a limit, or mutex groups the actions break
        short(err)
        return
    assert result.cost >= 0 and result.plan is not None


@pytest.mark.slow
@FUZZ
@given(st.binary(max_size=200) | PROBLEMS.map(lambda d: json.dumps(d).encode("utf-8"))
       | st.builds(lambda d, cut: json.dumps(d).encode("utf-16")[:cut], PROBLEMS, st.integers(0, 300)))
def test_problem_files_of_any_bytes_are_read_or_refused(data: bytes) -> None:
    fd, path = tempfile.mkstemp(suffix=".json")
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
        try:
            read_problem(path, goal="A")
        except ProblemFileError as err:
            assert str(err).startswith(path)
            short(err)
    finally:
        os.unlink(path)
