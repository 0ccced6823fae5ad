"""Grounding: types and sub-types, forall flattening, static pruning, inequalities, goals."""

from __future__ import annotations

import itertools

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from obtea.domain import ground, ground_with_report, parse_native
from obtea.domain.model import (
    ActionSchema,
    AtomTemplate,
    Domain,
    ForallEffect,
    LiteralTemplate,
    Parameter,
    Predicate,
)
from obtea.errors import DomainError, UnknownNameError
from obtea.logic import parse_goal

ROBOT = """\
name = "robot"
init = ["At(A)", "Link(A,B)", "Link(B,C)", "Link(A,C)", "Broken(C2)"]

[types]
place = "object"
room = "place"
hall = "place"
crate = "object"

[objects]
room = ["A", "B"]
hall = ["C"]
crate = ["C1", "C2"]

[predicates]
At = ["?p - place"]
Link = ["?a - place", "?b - place"]
Broken = ["?c - crate"]
Fixed = ["?c - crate"]
Lit = ["?r - room"]

[[actions]]
name = "Go"
parameters = ["?from - place", "?to - place"]
pre = ["At(?from)", "Link(?from,?to)"]
add = ["At(?to)"]
[[actions.forall]]
vars = ["?other - place"]
when = ["?other != ?to"]
del = ["At(?other)"]

[[actions]]
name = "Fix"
parameters = ["?c - crate"]
pre = ["Broken(?c)", "~Fixed(?c)"]
add = ["Fixed(?c)"]

[[actions]]
name = "LightAll"
parameters = []
[[actions.forall]]
vars = ["?r - room"]
add = ["Lit(?r)"]
"""


def test_static_preconditions_are_evaluated_and_narrow_the_bindings():
    task, report = ground_with_report(parse_native(ROBOT, source="robot.toml"))
    names = [a.name for a in task.actions]
    assert names == ["Go(A,B)", "Go(A,C)", "Go(B,C)", "Fix(C2)", "LightAll"]
    assert report.static_predicates == ["Broken", "Link"]
    assert report.static_atoms == 4
    assert all("Link" not in name and "Broken" not in name for name in task.atoms.names())
    fix = task.actions[3]
    assert task.condition_text(fix.pre) == ["~Fixed(C2)"]


def test_forall_effects_are_flattened_over_the_subtypes():
    task = ground(parse_native(ROBOT, source="robot.toml"))
    go = task.actions[0]  # Go(A,B): leaves every other place, A and C
    assert sorted(task.atoms.name(a) for a in go.add) == ["At(B)"]
    assert sorted(task.atoms.name(a) for a in go.delete) == ["At(A)", "At(C)"]
    light = task.actions[-1]
    assert sorted(task.atoms.name(a) for a in light.add) == ["Lit(A)", "Lit(B)"]  # rooms only, not the hall


def test_report_counts_literals_and_actions_per_schema():
    task, report = ground_with_report(parse_native(ROBOT, source="robot.toml"))
    # At ×3, Fixed(C2) (Fix(C1) is pruned: C1 is not broken), Lit ×2
    assert report.literals == len(task.atoms) == 6
    assert report.literals_by_predicate == {"At": 3, "Fixed": 1, "Lit": 2}
    assert report.actions == 5
    assert report.actions_by_schema == {"Go": 3, "Fix": 1, "LightAll": 1}


def test_goals_are_parsed_validated_and_static_goal_atoms_hold_initially():
    domain = parse_native(ROBOT, source="robot.toml")
    task = ground(domain, goal="At_C & Link_A_B")
    assert task.goal == parse_goal("At(C) & Link(A,B)")
    link = task.atoms.id("Link(A,B)")
    assert link in task.init  # a static atom that holds stays true forever
    with pytest.raises(UnknownNameError, match="unknown object 'D'"):
        ground(domain, goal="At(D)")


def test_an_explicit_initial_state_is_validated():
    domain = parse_native(ROBOT, source="robot.toml")
    task = ground(domain, init=["At(B)", "Link(B,C)"])
    assert [a.name for a in task.actions][:1] == ["Go(B,C)"]
    with pytest.raises(DomainError, match="init atom At\\(Q\\): unknown object 'Q'"):
        ground(domain, init=["At(Q)"])


def test_contradictory_preconditions_drop_the_action_and_name_clashes_are_errors():
    domain = Domain(
        name="d", types={"object": None}, objects={"X": "object", "Y": "object"},
        predicates={"P": Predicate("P", (Parameter("?a"),)), "Q": Predicate("Q", (Parameter("?a"),))},
        actions=[ActionSchema("A", (Parameter("?a"), Parameter("?b")),
                              pre=(LiteralTemplate(AtomTemplate("P", ("?a",))),
                                   LiteralTemplate(AtomTemplate("P", ("?b",)), False)),
                              add=(AtomTemplate("P", ("?b",)),))],
    )
    task, report = ground_with_report(domain)
    assert sorted(a.name for a in task.actions) == ["A(X,Y)", "A(Y,X)"]
    assert report.dropped_inconsistent == 2
    domain.actions.append(ActionSchema("B", (Parameter("?a"),), label="A(?a,X)", add=(AtomTemplate("Q", ("?a",)),)))
    with pytest.raises(DomainError, match="A\\(Y,X\\) is produced by both A and B"):
        ground(domain)


# -- an independent reference grounder for random small domains ---------------------------

def naive_ground(domain: Domain) -> dict[str, tuple[frozenset, frozenset, frozenset]]:
    """Every binding of the full product, constraints checked at the end."""
    static = set(domain.static_predicates())
    facts = set(domain.init)

    def text(atom: AtomTemplate, binding: dict) -> str:
        args = [binding.get(a, a) for a in atom.args]
        return f"{atom.predicate}({','.join(args)})" if args else atom.predicate

    result = {}
    for schema in domain.actions:
        domains = [domain.objects_of_type(p.type) for p in schema.parameters]
        for values in itertools.product(*domains):
            binding = {p.name: v for p, v in zip(schema.parameters, values)}
            if any(binding[a] == binding[b] for a, b in schema.distinct):
                continue
            if any((text(lit.atom, binding) in facts) != lit.positive for lit in schema.pre if lit.atom.predicate in static):
                continue
            pre = frozenset((text(lit.atom, binding), lit.positive) for lit in schema.pre if lit.atom.predicate not in static)
            if any((name, not sign) in pre for name, sign in pre):
                continue
            add = {text(a, binding) for a in schema.add}
            delete = {text(a, binding) for a in schema.delete}
            for forall in schema.foralls:
                inner_domains = [domain.objects_of_type(v.type) for v in forall.variables]
                for inner_values in itertools.product(*inner_domains):
                    inner = {**binding, **{v.name: x for v, x in zip(forall.variables, inner_values)}}
                    if any(inner[a] == inner[b] for a, b in forall.distinct):
                        continue
                    if any((text(lit.atom, inner) in facts) != lit.positive for lit in forall.condition):
                        continue
                    add |= {text(a, inner) for a in forall.add}
                    delete |= {text(a, inner) for a in forall.delete}
            result[schema.ground_name(binding)] = (pre, frozenset(add), frozenset(delete - add))
    return result


@st.composite
def random_domains(draw) -> Domain:
    objects = {f"o{i}": draw(st.sampled_from(["a", "b"])) for i in range(draw(st.integers(2, 4)))}
    types = {"object": None, "a": "object", "b": "object"}
    kinds = ["a", "b", "a|b"]
    predicates = {
        "F": Predicate("F", (Parameter("?x", draw(st.sampled_from(kinds))),)),
        "G": Predicate("G", (Parameter("?x", "a|b"), Parameter("?y", "a|b"))),
        "S": Predicate("S", (Parameter("?x", "a|b"), Parameter("?y", "a|b"))),  # static
    }
    names = list(objects)
    init = [f"S({x},{y})" for x in names for y in names if draw(st.booleans())]
    init += [f"G({x},{y})" for x in names for y in names if draw(st.booleans())]
    fkind = predicates["F"].parameters[0].type
    schema = ActionSchema(
        "A",
        (Parameter("?x", fkind), Parameter("?y", "a|b")),
        pre=(LiteralTemplate(AtomTemplate("S", ("?x", "?y")), draw(st.booleans())),
             LiteralTemplate(AtomTemplate("G", ("?y", "?x")), draw(st.booleans()))),
        add=(AtomTemplate("F", ("?x",)),),
        foralls=(ForallEffect((Parameter("?z", "a|b"),),
                              (LiteralTemplate(AtomTemplate("S", ("?z", "?y")), draw(st.booleans())),),
                              delete=(AtomTemplate("G", ("?x", "?z")),),
                              distinct=(("?z", "?x"),) if draw(st.booleans()) else ()),),
        distinct=(("?x", "?y"),) if draw(st.booleans()) else (),
    )
    return Domain("random", types, objects, predicates, [schema], init)


@settings(max_examples=60, deadline=None)
@given(random_domains())
def test_grounding_matches_a_naive_reference_grounder(domain):
    task = ground(domain, mutexes=False)
    expected = naive_ground(domain)
    got = {
        a.name: (
            frozenset((task.atoms.name(lit >> 1), not lit & 1) for lit in a.pre),
            frozenset(task.atoms.name(x) for x in a.add),
            frozenset(task.atoms.name(x) for x in a.delete),
        )
        for a in task.actions
    }
    assert got == expected
