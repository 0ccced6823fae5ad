"""Goal formulas: both syntaxes, errors with positions, NNF/DNF, equivalence, printing."""

from __future__ import annotations

import itertools

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from conftest import CAFE_PREDICATES, cafe_goal_texts
from obtea.errors import GoalSyntaxError
from obtea.logic import (
    And,
    Atom,
    Literal,
    Not,
    Or,
    atoms,
    dnf,
    dnf_formula,
    equivalent,
    evaluate,
    nnf,
    parse_goal,
    to_text,
)

PREDICATES = ("On", "Active", "Holding", "Closed")
ATOMS = st.builds(
    Atom,
    st.sampled_from(PREDICATES),
    st.lists(st.sampled_from(["Coffee", "Table1", "AC", "Bar2"]), min_size=1, max_size=2).map(tuple),
)


def formulas(atom_strategy=ATOMS):
    return st.recursive(
        atom_strategy,
        lambda inner: st.one_of(
            inner.map(Not),
            st.lists(inner, min_size=2, max_size=3).map(lambda parts: And(tuple(parts))),
            st.lists(inner, min_size=2, max_size=3).map(lambda parts: Or(tuple(parts))),
        ),
        max_leaves=8,
    )


def all_assignments(names):
    for bits in itertools.product((False, True), repeat=len(names)):
        yield {name for name, bit in zip(names, bits) if bit}


def brute_equivalent(f, g) -> bool:
    names = list(dict.fromkeys([*atoms(f), *atoms(g)]))
    return all(evaluate(f, a) == evaluate(g, a) for a in all_assignments(names))


# --- parsing ---------------------------------------------------------------------------

ON = Atom("On", ("Coffee", "Table1"))
AC = Atom("Active", ("AC",))
CURTAIN = Atom("Closed", ("Curtain",))


@pytest.mark.parametrize(
    "text",
    [
        "On(Coffee,Table1) & (Active(AC) | ~Closed(Curtain))",
        "On(Coffee, Table1) ∧ (Active(AC) ∨ ¬Closed(Curtain))",
        "On(Coffee,Table1) and (Active(AC) or not Closed(Curtain))",
        "On_Coffee_Table1 & (Active_AC | ~Closed_Curtain)",
        "  On_Coffee_Table1&(Active_AC|~ Closed_Curtain) ",
    ],
)
def test_both_syntaxes_and_all_operator_spellings_give_the_same_formula(text: str) -> None:
    assert parse_goal(text, CAFE_PREDICATES) == And((ON, Or((AC, Not(CURTAIN)))))


def test_precedence_is_not_then_and_then_or() -> None:
    goal = parse_goal("~Closed_Curtain | Active_AC & ~Low_ACTemperature", CAFE_PREDICATES)
    low = Atom("Low", ("ACTemperature",))
    assert goal == Or((Not(CURTAIN), And((AC, Not(low)))))


def test_dataset_names_need_the_predicates_to_be_split() -> None:
    assert parse_goal("On_Coffee_Table1") == Atom("On_Coffee_Table1")
    assert parse_goal("On_Coffee_Table1", ["On"]) == ON


def test_longest_predicate_prefix_wins() -> None:
    assert parse_goal("On_Top_A", ["On", "On_Top"]) == Atom("On_Top", ("A",))


def test_keywords_are_whole_words_only() -> None:
    assert parse_goal("android & Notice | Order") == Or((And((Atom("android"), Atom("Notice"))), Atom("Order")))


@pytest.mark.parametrize(
    ("text", "column", "expected"),
    [
        ("On_Coffee_Table1 & ", 19, "an atom"),
        ("Active_AC & & Exists_Coffee", 13, "an atom"),
        ("(Active_AC | Exists_Coffee", 27, "')'"),
        ("Active_AC Exists_Coffee", 11, "'&'"),
        ("Active_AC # Exists_Coffee", 11, "'&'"),
    ],
)
def test_syntax_errors_say_where_and_what_was_expected(text: str, column: int, expected: str) -> None:
    with pytest.raises(GoalSyntaxError) as caught:
        parse_goal(text, CAFE_PREDICATES)
    assert caught.value.column == column
    assert expected in caught.value.expected
    assert f"column {column}" in str(caught.value)


def test_mixing_the_syntaxes_within_one_atom_is_an_error() -> None:
    with pytest.raises(GoalSyntaxError, match="mixes the two syntaxes"):
        parse_goal("On_Coffee(Table1)", CAFE_PREDICATES)


def test_empty_goal_is_an_error() -> None:
    with pytest.raises(GoalSyntaxError, match="empty"):
        parse_goal("   ")


# --- the café dataset ------------------------------------------------------------------


def test_all_100_cafe_goals_parse_in_both_syntaxes_and_their_dnf_is_equivalent() -> None:
    goals = cafe_goal_texts()
    assert len(goals) == 100
    for text in goals:
        formula = parse_goal(text, CAFE_PREDICATES)
        assert all(atom.predicate in CAFE_PREDICATES and atom.args for atom in atoms(formula)), text
        assert parse_goal(to_text(formula, "paper")) == formula
        assert parse_goal(to_text(formula, "dataset"), CAFE_PREDICATES) == formula
        terms = dnf(formula)
        assert terms and equivalent(formula, dnf_formula(terms)), text


def test_dnf_of_a_cafe_goal() -> None:
    formula = parse_goal("(On_Dessert_Table1 | On_Water_Table2) & Active_HallLight", CAFE_PREDICATES)
    light = Literal(Atom("Active", ("HallLight",)))
    assert dnf(formula) == (
        frozenset({Literal(Atom("On", ("Dessert", "Table1"))), light}),
        frozenset({Literal(Atom("On", ("Water", "Table2"))), light}),
    )


# --- normal forms ----------------------------------------------------------------------


def test_dnf_drops_contradictions_and_absorbed_terms() -> None:
    a, b = Atom("a"), Atom("b")
    assert dnf(And((a, Not(a)))) == ()
    assert dnf(Or((a, And((a, b))))) == (frozenset({Literal(a)}),)
    assert dnf(Or((And((a, b)), a))) == (frozenset({Literal(a)}),)
    assert dnf(And((Or((a, b)), Not(a)))) == (frozenset({Literal(b), Literal(a, False)}),)


def test_a_conjunction_of_literals_is_its_own_single_term() -> None:
    a, b = Atom("a"), Atom("b")
    assert dnf(And((a, Not(b), a))) == (frozenset({Literal(a), Literal(b, False)}),)
    assert dnf(Not(a)) == (frozenset({Literal(a, False)}),)
    assert dnf(And((Not(b), a, Not(a)))) == ()
    assert dnf(And((a, Not(Not(b))))) == (frozenset({Literal(a), Literal(b)}),)  # not literals: expanded


def test_nnf_applies_de_morgan() -> None:
    a, b = Atom("a"), Atom("b")
    assert nnf(Not(Or((a, Not(b))))) == And((Not(a), b))


@pytest.mark.slow
@settings(max_examples=300, deadline=None)
@given(formulas())
def test_dnf_is_equivalent_to_the_formula(formula) -> None:
    terms = dnf(formula)
    if not terms:
        assert not any(evaluate(formula, a) for a in all_assignments(list(atoms(formula))))
        return
    rebuilt = dnf_formula(terms)
    assert brute_equivalent(formula, rebuilt)
    assert all(not (t1 < t2) for t1 in terms for t2 in terms)  # absorbed


@pytest.mark.slow
@settings(max_examples=300, deadline=None)
@given(formulas())
def test_nnf_is_equivalent_and_negates_only_atoms(formula) -> None:
    result = nnf(formula)
    assert brute_equivalent(formula, result)
    stack = [result]
    while stack:
        node = stack.pop()
        if isinstance(node, Not):
            assert isinstance(node.operand, Atom)
        elif isinstance(node, (And, Or)):
            stack.extend(node.operands)


@pytest.mark.slow
@settings(max_examples=300, deadline=None)
@given(formulas())
def test_printing_and_parsing_round_trips_in_both_syntaxes(formula) -> None:
    assert parse_goal(to_text(formula, "paper")) == formula
    assert parse_goal(to_text(formula, "dataset"), PREDICATES) == formula


@pytest.mark.slow
@settings(max_examples=300, deadline=None)
@given(formulas(), formulas())
def test_equivalence_agrees_with_brute_force(f, g) -> None:
    assert equivalent(f, g) == brute_equivalent(f, g)
    assert equivalent(f, dnf_formula(dnf(f))) if dnf(f) else True


@pytest.mark.slow
def test_equivalence_beyond_the_truth_table_uses_the_sat_solver() -> None:
    names = [Atom(f"x{i}") for i in range(30)]
    chain = And(tuple(Or((names[i], names[i + 1])) for i in range(0, 30, 2)))
    reordered = And(tuple(Or((names[i + 1], names[i])) for i in reversed(range(0, 30, 2))))
    assert equivalent(chain, reordered)
    assert not equivalent(chain, And((chain, names[0])))
