"""The typed domain model: union types, sub-types, goal domains, static predicates, labels."""

from __future__ import annotations

from obtea.domain import ActionSchema, Domain, Parameter, Predicate
from obtea.domain.model import AtomTemplate, type_names


def small_domain() -> Domain:
    return Domain(
        name="d",
        types={"object": None, "location": "object", "item": "location", "makable": "item",
               "place": "location", "hand": "object"},
        objects={"Cup": "item", "Tea": "makable", "Bar": "place", "Nothing": "hand"},
        predicates={
            "Holding": Predicate("Holding", (Parameter("?o", "item|hand"),)),
            "Exists": Predicate("Exists", (Parameter("?o", "item"),), goal_types=("makable",)),
            "Near": Predicate("Near", (Parameter("?x", "location"),)),
            "Station": Predicate("Station", (Parameter("?x", "makable"), Parameter("?p", "place"))),
        },
        actions=[ActionSchema("Make", (Parameter("?x", "makable"),), add=(AtomTemplate("Exists", ("?x",)),))],
    )


def test_union_types_and_subtypes_select_objects_in_declaration_order():
    domain = small_domain()
    assert type_names("item | hand") == ("item", "hand")
    assert domain.objects_of_type("item") == ["Cup", "Tea"]
    assert domain.objects_of_type("item|hand") == ["Cup", "Tea", "Nothing"]
    assert domain.objects_of_type("location") == ["Cup", "Tea", "Bar"]
    assert domain.objects_of_type("object") == ["Cup", "Tea", "Bar", "Nothing"]
    assert domain.is_subtype("makable", "location") and not domain.is_subtype("hand", "location")
    assert domain.type_within("makable|place", "location") and not domain.type_within("item|hand", "item")


def test_goal_domains_narrow_parameter_domains_where_declared():
    domain = small_domain()
    assert domain.parameter_domains("Exists") == [["Cup", "Tea"]]
    assert domain.goal_domains("Exists") == [["Tea"]]
    assert domain.goal_domains("Holding") == [["Cup", "Tea", "Nothing"]]


def test_static_and_fluent_predicates_follow_the_effects():
    domain = small_domain()
    assert domain.fluent_predicates() == ["Exists"]
    assert domain.static_predicates() == ["Holding", "Near", "Station"]


def test_ground_names_follow_the_label_template():
    turn = ActionSchema("TurnOn", (Parameter("?a", "appliance"),), label="Turn(?a,On)")
    assert turn.ground_name({"?a": "AC"}) == "Turn(AC,On)" and turn.family == "Turn"
    plain = ActionSchema("PutDown", (Parameter("?o"), Parameter("?p")))
    assert plain.ground_name({"?o": "Cup", "?p": "Bar"}) == "PutDown(Cup,Bar)" and plain.family == "PutDown"
    anything = ActionSchema("Drop", (), label="PutDown(Anything,Anywhere)")
    assert anything.ground_name({}) == "PutDown(Anything,Anywhere)"
    assert ActionSchema("noop").ground_name({}) == "noop"
