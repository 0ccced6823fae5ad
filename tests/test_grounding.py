"""Object grounding: narrowing a domain's objects to those an instruction mentions."""

from __future__ import annotations

import pytest

from obtea.domain.model import Domain, Parameter, Predicate
from obtea.intent.object_resolution import candidate_objects, normalize


def cafe() -> Domain:
    """A small café typed like the built-in one, with a synonym table."""
    items = ["Coffee", "Water", "Dessert", "Softdrink", "BottledDrink", "Yogurt", "Milk", "MilkDrink",
             "VacuumCup", "Chips", "NFCJuice", "PackagedCoffee", "Drinks"]
    places = ["Bar", "Bar2", "WaterStation", "CoffeeStation", "Table1", "Table2", "Table3",
              "WindowTable4", "WindowTable6", "LoungeArea"]
    objects = {name: ("makable" if name in ("Coffee", "Water", "Dessert") else "item") for name in items}
    objects.update(dict.fromkeys(places, "place"))
    objects.update({"Floor": "furniture", "Chairs": "furniture", "AC": "appliance",
                    "TubeLight": "appliance", "HallLight": "appliance", "Curtain": "furnishing",
                    "ACTemperature": "control"})
    types = {"object": None, "thing": "object", "item": "thing", "makable": "item", "place": "thing",
             "furniture": "object", "appliance": "object", "furnishing": "object", "control": "object"}

    def predicate(name, *kinds):
        return Predicate(name, tuple(Parameter(f"x{i}", kind) for i, kind in enumerate(kinds)))

    predicates = {p.name: p for p in [
        predicate("RobotNear", "thing"), predicate("On", "item", "place"), predicate("Holding", "item"),
        predicate("Exists", "makable"), predicate("IsClean", "furniture"),
        predicate("Active", "appliance"), predicate("Closed", "furnishing"), predicate("Low", "control"),
    ]}
    synonyms = {"air conditioner": "AC", "crisps": "Chips", "coffee table": "CoffeeStation"}
    return Domain("cafe", types, objects, predicates, synonyms=synonyms)


DOMAIN = cafe()


@pytest.mark.parametrize(
    "instruction, expected",
    [
        ("Please bring the VACUUMCUP over", {"VacuumCup"}),  # the name, any case
        ("Fetch my vacuum cup", {"VacuumCup"}),  # split CamelCase
        ("a soft drink, please", {"Softdrink"}),  # a one-word name written as two words
        ("Water for table two", {"Table2"}),
        ("coffee at the 2nd table", {"Table2"}),
        ("the second table", {"Table2"}),
        ("to table 2 please", {"Table2"}),
        ("to Table2 please", {"Table2"}),
        ("table number 3", {"Table3"}),
        ("the window table 6", {"WindowTable6"}),
        ("the sixth window table", {"WindowTable6"}),
        ("go to bar 2", {"Bar2"}),
        ("avoid tables 1 and 3", {"Table1", "Table3"}),  # a list of numbers
        ("close the curtains", {"Curtain"}),  # plural
        ("switch on the air conditioner", {"AC"}),  # synonym
        ("serve crisps", {"Chips"}),
        ("deliver it to the coffee table", {"CoffeeStation"}),  # the longer phrase wins
        ("some yoghurt", {"Yogurt"}),  # a near-miss of a long word
        ("a bottled beverage", {"BottledDrink"}),  # a distinctive modifier
        ("the light in the hall", {"HallLight"}),
    ],
)
def test_mentions(instruction, expected):
    assert expected <= set(candidate_objects(instruction, DOMAIN))


def test_a_longer_mention_hides_the_shorter_names_inside_it():
    found = set(candidate_objects("Put it on the window table 6", DOMAIN))
    assert "WindowTable6" in found
    assert not found & {"Table1", "Table2", "Table3"}
    assert "Coffee" not in candidate_objects("bring the coffee table a soft drink", DOMAIN)


def test_a_bare_head_noun_means_every_object_it_heads():
    assert {"TubeLight", "HallLight"} <= set(candidate_objects("turn off the lights", DOMAIN))
    tables = set(candidate_objects("bring it to my table", DOMAIN))
    assert {"Table1", "Table2", "Table3", "WindowTable4", "WindowTable6"} <= tables


def test_a_named_predicate_keeps_its_small_types():
    assert {"Floor", "Chairs"} <= set(candidate_objects("please clean up", DOMAIN))
    assert {"AC", "TubeLight", "HallLight"} <= set(candidate_objects("activate something", DOMAIN))


def test_an_object_of_a_small_type_brings_its_alternatives():
    found = set(candidate_objects("turn on the tube light and bring water to the bar", DOMAIN))
    assert {"AC", "HallLight"} <= found
    assert {"Water", "Bar"} <= found


def test_results_are_few_in_domain_order_and_empty_when_nothing_matches():
    found = candidate_objects("Deliver yogurt to table 3 and the vacuum cup to the coffee station", DOMAIN)
    assert found == [name for name in DOMAIN.objects if name in set(found)]
    assert {"Yogurt", "Table3", "VacuumCup", "CoffeeStation"} <= set(found)
    assert len(found) <= 6
    assert candidate_objects("hello there, how are you?", DOMAIN) == []
    assert candidate_objects("", DOMAIN) == []


def test_synonyms_to_unknown_objects_are_ignored():
    domain = cafe()
    domain.synonyms["espresso"] = "Espresso"
    assert candidate_objects("an espresso", domain) == []


def test_normalize():
    assert normalize("Bring 2 coffees to the 3rd Table, number four!") == \
        ["bring", "2", "coffee", "to", "the", "3", "table", "4"]
    assert normalize("bar2") == ["bar", "2"]


def test_pddl_style_lower_case_hyphenated_names():
    names = ["red-cup", "table_2", "robot1", "blue_block"] + [f"spare{i}" for i in range(8)]
    domain = Domain("pddl", {"object": None}, dict.fromkeys(names, "object"),
                    {"at": Predicate("at", (Parameter("x"), Parameter("y")))})
    assert candidate_objects("bring the red cup to table 2", domain) == ["red-cup", "table_2"]
    assert candidate_objects("move robot 1 next to the blue block", domain) == ["robot1", "blue_block"]
    assert candidate_objects("the cups", domain) == ["red-cup"]
