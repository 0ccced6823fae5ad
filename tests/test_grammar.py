"""The GBNF goal grammar: llama.cpp accepts it, and everything it generates is a typed goal."""

from __future__ import annotations

import random
from functools import cache

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from obtea.domain.model import Domain, Parameter, Predicate
from obtea.errors import BackendError, DomainError, UnknownNameError
from obtea.intent.grammar import Ref, goal_grammar, goal_rules, type_domains
from obtea.logic import And, Atom, Not, Or, parse_goal
from optional import needs_embedded_model


def domain() -> Domain:
    """A small typed café: items, places (tables a sub-type), furniture, an appliance."""
    return Domain(
        name="mini",
        types={"object": None, "item": "object", "place": "object", "table": "place",
               "furniture": "object", "appliance": "object"},
        objects={"Coffee": "item", "Milk": "item", "MilkDrink": "item", "VacuumCup": "item",
                 "Bar": "place", "Bar2": "place", "Table1": "table", "Table2": "table",
                 "Floor": "furniture", "Chairs": "furniture", "AC": "appliance"},
        predicates={
            "On": Predicate("On", (Parameter("o", "item"), Parameter("p", "place"))),
            "RobotNear": Predicate("RobotNear", (Parameter("x", "object"),)),
            "IsClean": Predicate("IsClean", (Parameter("f", "furniture"),)),
            "Active": Predicate("Active", (Parameter("a", "appliance"),)),
            "HandEmpty": Predicate("HandEmpty", ()),
        },
    )


ROOT = Ref("root")


def sample(rules, rng: random.Random, symbol=ROOT) -> str:
    """One random derivation of ``symbol``: a random walk choosing alternatives uniformly."""
    if isinstance(symbol, str):
        return symbol
    alternative = rng.choice(rules[symbol.name])
    return "".join(sample(rules, rng, s) for s in alternative)


def recognizer(rules):
    """``accepts(text)``: does the grammar generate exactly ``text``? (memoised descent)"""

    def accepts(text: str) -> bool:
        @cache
        def ends(name: str, start: int) -> frozenset[int]:
            result = set()
            for alternative in rules[name]:
                positions = {start}
                for symbol in alternative:
                    following = set()
                    for position in positions:
                        if isinstance(symbol, Ref):
                            following |= ends(symbol.name, position)
                        elif text.startswith(symbol, position):
                            following.add(position + len(symbol))
                    positions = following
                result |= positions
            return frozenset(result)

        return len(text) in ends("root", 0)

    return accepts


def literal_ok(formula, allowed: dict[str, list[list[str]]]) -> bool:
    """A (possibly negated) atom of a known predicate with objects it allows."""
    if isinstance(formula, Not):
        formula = formula.operand
    if not isinstance(formula, Atom) or formula.predicate not in allowed:
        return False
    domains = allowed[formula.predicate]
    return len(formula.args) == len(domains) and all(a in d for a, d in zip(formula.args, domains))


def flat(formula, kind, limit, item_ok) -> bool:
    """``formula`` is one item, or a ``kind`` node of at most ``limit`` items."""
    if isinstance(formula, kind):
        return len(formula.operands) <= limit and all(item_ok(f) for f in formula.operands)
    return item_ok(formula)


def well_shaped(goal, allowed, terms: int, literals: int) -> bool:
    """Disjunction of conjunctions of units; a unit a literal or a one-level (negated) group."""

    def lit(f):
        return literal_ok(f, allowed)

    def inner(f):
        return flat(f, Or, terms, lambda t: flat(t, And, literals, lit))

    def unit(f):
        if lit(f):
            return True
        return inner(f.operand) if isinstance(f, Not) else inner(f)

    return flat(goal, Or, terms, lambda t: flat(t, And, literals, unit))


def allowed_objects(d: Domain, objects=None) -> dict[str, list[list[str]]]:
    domains = type_domains(d, objects)
    return {name: [domains[p.type] for p in pred.parameters] for name, pred in d.predicates.items()}


@settings(max_examples=150, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    style=st.sampled_from(["dataset", "paper"]),
    objects=st.sampled_from([None, ["Coffee", "Table2"], ["Milk", "MilkDrink", "Bar", "AC"], ["Floor"]]),
    terms=st.integers(1, 3),
    literals=st.integers(1, 3),
)
@pytest.mark.slow
def test_every_generated_goal_parses_and_is_well_typed(seed, style, objects, terms, literals):
    d = domain()
    rules = goal_rules(d, objects, max_literals_per_term=literals, max_terms=terms, style=style)
    rng = random.Random(seed)
    allowed = allowed_objects(d, objects)
    for _ in range(20):
        text = sample(rules, rng)
        goal = parse_goal(text, d.predicate_names())
        assert well_shaped(goal, allowed, terms, literals), text


@needs_embedded_model
@needs_embedded_model
@pytest.mark.parametrize("style", ["dataset", "paper"])
@pytest.mark.parametrize("objects", [None, ["Coffee", "Table2"]])
def test_llama_cpp_accepts_the_grammar(llama_vocab, style, objects):
    from llama_cpp import LlamaGrammar

    from obtea.intent.backends.decoding import check_grammar

    text = goal_grammar(domain(), objects, style=style)
    check_grammar(llama_vocab, text)
    assert LlamaGrammar.from_string(text, verbose=False)._grammar == text


@needs_embedded_model
def test_a_grammar_llama_cpp_rejects_is_a_backend_error(llama_vocab):
    from obtea.intent.backends.decoding import check_grammar

    with pytest.raises(BackendError, match="rejected the GBNF grammar"):
        check_grammar(llama_vocab, "root ::= undefined-rule")


@pytest.fixture(scope="module")
def llama_vocab():
    """The embedded model's vocabulary only (enough for llama.cpp's grammar parser)."""
    import llama_cpp

    from obtea.intent.backends.embedded import default_model_path

    return llama_cpp.Llama(str(default_model_path()), vocab_only=True, verbose=False)


def test_predicates_take_only_objects_of_their_parameter_types():
    accepts = recognizer(goal_rules(domain()))
    assert accepts("On_Coffee_Table2")
    assert accepts("On_MilkDrink_Bar2")  # Milk is a prefix of MilkDrink: both stay possible
    assert accepts("RobotNear_Floor")  # parameter type "object" takes everything
    assert not accepts("On_Table2_Coffee")
    assert not accepts("IsClean_Coffee")
    assert not accepts("Active_Floor")
    assert not accepts("Holding_Coffee")  # no such predicate
    assert not accepts("On_Coffee")  # arity


def test_objects_narrow_every_type_and_an_emptied_type_keeps_all_its_objects():
    accepts = recognizer(goal_rules(domain(), ["Coffee", "Table2"]))
    assert accepts("On_Coffee_Table2 & RobotNear_Table2")
    assert not accepts("On_Milk_Table2")
    assert not accepts("RobotNear_Bar")
    assert accepts("IsClean_Floor | Active_AC")  # no furniture or appliance was named: all kept


def test_operators_parentheses_and_optional_single_spaces():
    accepts = recognizer(goal_rules(domain()))
    for text in [
        "(On_Coffee_Bar | On_Coffee_Bar2) & ~RobotNear_Bar",
        "On_Coffee_Table2 & ~(RobotNear_Table1 | RobotNear_Table2)",
        "( RobotNear_Bar2 | RobotNear_Bar ) & ~Active_AC",
        "~IsClean_Floor|HandEmpty&Active_AC",
        " Active_AC\n",
    ]:
        assert accepts(text), text
    for text in ["Active_AC  & HandEmpty", "((Active_AC))", "~~Active_AC", "Active_AC &", "active_ac"]:
        assert not accepts(text), text


def test_the_language_is_bounded():
    rules = goal_rules(domain(), max_literals_per_term=2, max_terms=2)
    accepts = recognizer(rules)
    assert accepts("Active_AC & HandEmpty | IsClean_Floor & IsClean_Chairs")
    assert not accepts("Active_AC & HandEmpty & IsClean_Floor")
    assert not accepts("Active_AC | HandEmpty | IsClean_Floor")
    assert not accepts("(Active_AC | HandEmpty | IsClean_Floor)")

    def reachable(name, path=()):  # no rule reaches itself, so every derivation is finite
        assert name not in path, f"recursive rule {name}"
        for alternative in rules[name]:
            for symbol in alternative:
                if isinstance(symbol, Ref):
                    reachable(symbol.name, path + (name,))

    reachable("root")


def test_paper_style():
    accepts = recognizer(goal_rules(domain(), style="paper"))
    assert accepts("On(Coffee,Table2) & ~Active(AC) | HandEmpty")
    assert accepts("On(Coffee, Table2)")
    assert not accepts("On_Coffee_Table2")
    assert parse_goal("On(Coffee, Table2)") == Atom("On", ("Coffee", "Table2"))


def test_unknown_objects_are_named_with_a_suggestion():
    with pytest.raises(UnknownNameError, match=r"unknown object 'Cofee'; did you mean Coffee"):
        goal_grammar(domain(), ["Cofee"])


def test_dataset_style_refuses_objects_with_underscores():
    d = domain()
    d.objects["table_3"] = "table"
    with pytest.raises(DomainError, match="'table_3' contains '_'"):
        goal_grammar(d)
    assert recognizer(goal_rules(d, style="paper"))("On(Coffee,table_3)")


def test_gbnf_text_names_every_predicate_rule_once():
    text = goal_grammar(domain())
    rule_names = [line.split(" ::= ")[0] for line in text.splitlines()]
    assert len(rule_names) == len(set(rule_names))
    assert rule_names[0] == "root"
    assert 'atom-On ::= "On_" type-item "_" type-place' in text


def test_predicates_can_be_chosen_and_unknown_ones_are_named():
    accepts = recognizer(goal_rules(domain(), predicates=["On", "HandEmpty"]))
    assert accepts("On_Coffee_Bar & HandEmpty")
    assert not accepts("Active_AC")
    with pytest.raises(UnknownNameError, match=r"unknown predicate 'Of'; did you mean On"):
        goal_grammar(domain(), predicates=["Of"])


def test_without_fallback_predicates_over_unnamed_types_are_left_out():
    accepts = recognizer(goal_rules(domain(), ["Coffee", "Table2"], fallback=False))
    assert accepts("On_Coffee_Table2 | RobotNear_Coffee | HandEmpty")
    assert not accepts("IsClean_Floor") and not accepts("Active_AC")
    only_furniture = recognizer(goal_rules(domain(), ["Floor"], predicates=["On", "IsClean"], fallback=False))
    assert only_furniture("IsClean_Floor") and not only_furniture("On_Coffee_Bar")
    nothing_left = recognizer(goal_rules(domain(), ["Floor"], predicates=["On"], fallback=False))
    assert nothing_left("On_Coffee_Bar")  # no predicate would remain: all objects after all
