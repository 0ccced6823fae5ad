"""The native domain format (TOML / JSON): the documented example, and errors with lines."""

from __future__ import annotations

import json
import sys

import pytest

from obtea.domain import ground, parse_native, read_native
from obtea.errors import DomainError

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

KITCHEN = """\
name = "kitchen"
description = "A robot that brings cups to tables."
init = ["RobotAt(Counter)", "HandEmpty", "CupAt(Mug,Counter)", "Route(Counter,Table)", "Route(Table,Counter)"]
goal = "CupAt(Mug,Table) & RobotAt(Counter)"
mutex = [["RobotAt(*)"]]

[types]
place = "object"
cup = "object"

[objects]
place = ["Counter", "Table"]
cup = ["Mug"]

[predicates]
RobotAt = ["?p - place"]
CupAt = { parameters = ["?c - cup", "?p - place"], description = "?c stands on ?p" }
Holding = ["?c - cup"]
HandEmpty = []
Route = ["?from - place", "?to - place"]

[[actions]]
name = "Go"
label = "GoTo(?to)"
parameters = ["?from - place", "?to - place"]
pre = ["RobotAt(?from)", "Route(?from,?to)", "?from != ?to"]
add = ["RobotAt(?to)"]
del = ["RobotAt(?from)"]
cost = 3

[[actions]]
name = "Take"
parameters = ["?c - cup", "?p - place"]
pre = ["RobotAt(?p)", "CupAt(?c,?p)", "HandEmpty"]
add = ["Holding(?c)"]
del = ["CupAt(?c,?p)", "HandEmpty"]

[[actions]]
name = "Place"
parameters = ["?c - cup", "?p - place"]
pre = ["RobotAt(?p)", "Holding(?c)"]
add = ["CupAt(?c,?p)", "HandEmpty"]
del = ["Holding(?c)"]

[synonyms]
"the counter" = "Counter"
"""


def test_the_documented_example_reads_and_grounds():
    domain = parse_native(KITCHEN, source="kitchen.toml")
    assert domain.objects == {"Counter": "place", "Table": "place", "Mug": "cup"}
    assert domain.predicates["CupAt"].description == "?c stands on ?p"
    assert domain.static_predicates() == ["Route"]
    assert domain.synonyms == {"the counter": "Counter"}
    task = ground(domain)
    names = sorted(a.name for a in task.actions)
    assert names == ["GoTo(Counter)", "GoTo(Table)", "Place(Mug,Counter)", "Place(Mug,Table)",
                     "Take(Mug,Counter)", "Take(Mug,Table)"]
    go = next(a for a in task.actions if a.name == "GoTo(Table)")
    assert task.condition_text(go.pre) == ["RobotAt(Counter)"]  # Route was evaluated away
    assert go.cost == 3
    assert sorted(task.atoms.name(a) for a in task.init) == ["CupAt(Mug,Counter)", "HandEmpty", "RobotAt(Counter)"]
    assert any(sorted(task.atoms.name(a) for a in g) == ["RobotAt(Counter)", "RobotAt(Table)"]
               for g in task.mutex_groups)


def test_json_is_the_same_format():
    data = tomllib.loads(KITCHEN)
    domain = parse_native(json.dumps(data), source="kitchen.json", syntax="json")
    assert len(ground(domain).actions) == 6


def test_read_native_reads_a_file(tmp_path):
    path = tmp_path / "kitchen.toml"
    path.write_text(KITCHEN, encoding="utf-8")
    assert read_native(path).name == "kitchen"
    with pytest.raises(DomainError, match="cannot read"):
        read_native(tmp_path / "missing.toml")


def line_of(text: str, needle: str) -> int:
    return next(i for i, line in enumerate(text.splitlines(), start=1) if needle in line)


@pytest.mark.parametrize(
    "old, new, message, needle",
    [
        ('RobotAt = ["?p - place"]', 'RobotAt = ["?p - plase"]', "unknown type 'plase'; did you mean place", "plase"),
        ('pre = ["RobotAt(?p)", "Holding(?c)"]', 'pre = ["RobotAt(?p)", "Holdin(?c)"]',
         "unknown predicate 'Holdin'; did you mean Holding", "Holdin("),
        ('add = ["Holding(?c)"]', 'add = ["Holding(?c,?p)"]', "Holding takes 1 argument", "Holding(?c,?p)"),
        ('add = ["Holding(?c)"]', 'add = ["Holding(?p)"]', "is of type place but Holding expects type cup",
         "Holding(?p)"),
        ('add = ["Holding(?c)"]', 'add = ["Holding(?x)"]', "?x is not a parameter in scope", "Holding(?x)"),
        ('cost = 3', 'cost = -3', "cost must be a number", "cost = -3"),
        ('cost = 3', 'costs = 3', "unknown key 'costs'; did you mean cost", "costs = 3"),
        ('"the counter" = "Counter"', '"the counter" = "Countr"', "unknown object 'Countr'", "the counter"),
        ('"HandEmpty", "CupAt(Mug,Counter)"', '"HandEmpty", "CupAt(Mug,Sink)"', "unknown object 'Sink'", "Sink"),
    ],
)
def test_errors_name_the_file_the_line_and_the_construct(old, new, message, needle):
    text = KITCHEN.replace(old, new)
    assert text != KITCHEN
    with pytest.raises(DomainError) as caught:
        parse_native(text, source="kitchen.toml")
    assert message in str(caught.value)
    assert str(caught.value).startswith(f"kitchen.toml:{line_of(text, needle)}:")


def test_a_conditional_effect_on_a_fluent_predicate_is_refused():
    text = KITCHEN.replace('del = ["RobotAt(?from)"]\ncost = 3', 'del = ["RobotAt(?from)"]\ncost = 3\n'
                           '[[actions.forall]]\nvars = ["?c - cup"]\nwhen = ["Holding(?c)"]\nadd = ["CupAt(?c,?to)"]')
    with pytest.raises(DomainError, match="depends on Holding, which actions change"):
        parse_native(text, source="k.toml")


def test_an_object_declared_twice_and_bad_toml_are_errors():
    with pytest.raises(DomainError, match="object Mug is declared twice"):
        parse_native(KITCHEN.replace('cup = ["Mug"]', 'cup = ["Mug"]\nfurniture = ["Mug"]'), source="k.toml")
    with pytest.raises(DomainError, match=r"k.toml: invalid TOML: .*line 2"):
        parse_native('name = "x"\n[types\n', source="k.toml")
    with pytest.raises(DomainError, match=r"k.json:1:\d+: invalid JSON"):
        parse_native("{nope", source="k.json", syntax="json")


def test_a_goal_with_a_syntax_error_is_reported():
    with pytest.raises(DomainError, match="goal syntax error"):
        parse_native(KITCHEN.replace('goal = "CupAt(Mug,Table) & RobotAt(Counter)"', 'goal = "CupAt(Mug,Table) &"'),
                     source="k.toml")
