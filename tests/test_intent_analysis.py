"""Clause and connective analysis on the café lexicon: hand-written sentences (none from the
dataset) covering coordination, shared arguments, negation scope, either/neither, indirect
requests, number words, and the failures the structure must not repeat."""

from __future__ import annotations

import pytest

from obtea.domain.cafe import load_cafe_domain
from obtea.intent.analysis import analyse
from obtea.logic import equivalent, parse_goal, to_text

CAFE = load_cafe_domain()


def reads(instruction: str) -> str | None:
    reading = analyse(instruction, CAFE)
    return to_text(reading.candidates[0]) if reading.candidates else None


@pytest.mark.parametrize("instruction, goal", [
    # the failures of the model-only pipeline
    ("Bring me a coffee at table one", "On(Coffee,Table1)"),
    ("Please turn on the air conditioner", "Active(AC)"),
    ("Clean the floor but do not turn on the hall light", "IsClean(Floor) & ~Active(HallLight)"),
    ("Put a dessert on table two and close the curtains", "On(Dessert,Table2) & Closed(Curtain)"),
    # numbers, articles, plurals
    ("Could I get some water at the first table?", "On(Water,Table1)"),
    ("Water for table 3, thanks", "On(Water,Table3)"),
    ("drop the crisps off at table number two", "On(Chips,Table2)"),
    # coordination and shared arguments
    ("Bring a milk or a yogurt to the bar", "On(Milk,Bar) | On(Yogurt,Bar)"),
    ("Mop the floor and the chairs", "IsClean(Floor) & IsClean(Chairs)"),
    ("Take coffee to table 2 and water to table 3", "On(Coffee,Table2) & On(Water,Table3)"),
    ("brew a coffee, make some water and prepare a dessert",
     "Exists(Coffee) & Exists(Water) & Exists(Dessert)"),
    ("Switch on the AC as well as the tube light", "Active(AC) & Active(TubeLight)"),
    # either / neither / or / otherwise
    ("Either shut the curtains or switch the AC on", "Closed(Curtain) | Active(AC)"),
    ("Neither turn on the hall light nor open the curtains",
     "~Active(HallLight) & Closed(Curtain)"),
    ("Bring chips to table 1 and either juice to table 2 or water to table 3",
     "On(Chips,Table1) & (On(NFCJuice,Table2) | On(Water,Table3))"),
    ("Serve the cake at the bar, otherwise bring it a sandwich", "On(Cake,Bar) | On(Sandwiches,Bar)"),
    # negation scope
    ("Don't switch off the tube light and wipe the chairs", "Active(TubeLight) & IsClean(Chairs)"),
    ("Do not leave the chips on table 1 or table 2", "~On(Chips,Table1) & ~On(Chips,Table2)"),
    ("Make sure the hall light isn't on", "~Active(HallLight)"),
    ("Please wipe table one without opening the curtains", "IsClean(Table1) & Closed(Curtain)"),
    ("Don't forget to turn the hall light on", "Active(HallLight)"),
    ("stay away from the entrance", "~RobotNear(Entrance)"),
    # indirect requests and complaints
    ("It's too hot in here", "Low(ACTemperature)"),
    ("Brr, it is freezing", "~Low(ACTemperature)"),
    ("I'd love a sandwich at the reading nook", "On(Sandwiches,ReadingNook)"),
    ("I'm sitting at table 2, could you bring me a soda?", "On(Softdrink,Table2)"),
    ("It's really dark, please switch the hall light on", "Active(HallLight)"),
    # pronouns, conditions, reports, steps
    ("Clean table one, then bring a yogurt there", "IsClean(Table1) & On(Yogurt,Table1)"),
    ("Neither the coffee nor the dessert should stay on the bar; bring them to table 2",
     "~On(Coffee,Bar) & ~On(Dessert,Bar) & On(Coffee,Table2) & On(Dessert,Table2)"),
    ("If the AC is running, switch it off", "~Active(AC)"),
    ("I spilled my juice, could you wipe the floor?", "IsClean(Floor)"),
    ("Grab a banana and take it over to the lounge", "On(Banana,LoungeArea)"),
    ("Could you switch on the AC, or if not, open the curtains?", "Active(AC) | ~Closed(Curtain)"),
    ("I no longer need the hall light on", "~Active(HallLight)"),
    ("Don't turn the light on in the hall", "~Active(HallLight)"),
    ("I'd like the curtains drawn back", "~Closed(Curtain)"),
    ("Get me some crisps, I'm at window table 4", "On(Chips,WindowTable4)"),
    ("Make sure the coffee is ready, but not at the coffee station",
     "Exists(Coffee) & ~On(Coffee,CoffeeStation)"),
    ("A soda for my table please, that's table 3", "On(Softdrink,Table3)"),
    ("Take a cake and a coffee over to quiet table 1", "On(Cake,QuietTable1) & On(Coffee,QuietTable1)"),
    ("Once you've cleaned the floor, turn off the hall light", "IsClean(Floor) & ~Active(HallLight)"),
    ("Turn off every light", "~Active(TubeLight) & ~Active(HallLight)"),
    ("Wipe the chairs, or if you can't, mop the floor", "IsClean(Chairs) | IsClean(Floor)"),
    ("The hall light is off; please turn it on", "Active(HallLight)"),
    ("Bring water to the second table and a coffee to the third", "On(Water,Table2) & On(Coffee,Table3)"),
    ("Switch the lights off, except the tube light", "~Active(HallLight) & Active(TubeLight)"),
    ("Turn on all the lights apart from the hall light", "Active(TubeLight) & ~Active(HallLight)"),
    ("Bring me a cofee at tabel one", "On(Coffee,Table1)"),
    # three-part requests
    ("Lower the temperature, close the drapes and bring an apple to table 3",
     "Low(ACTemperature) & Closed(Curtain) & On(Apple,Table3)"),
])
def test_hand_written_instructions(instruction, goal):
    got = reads(instruction)
    assert got is not None, instruction
    assert equivalent(parse_goal(got), parse_goal(goal)), f"{instruction!r}: {got} != {goal}"


def test_every_literal_is_anchored_to_the_words_that_ask_for_it():
    reading = analyse("Clean the floor but do not turn on the hall light", CAFE)
    assert reading.anchors["IsClean(Floor)"].text == "Clean the floor"
    assert reading.anchors["~Active(HallLight)"].text == "do not turn on the hall light"
    text = reading.instruction
    anchor = reading.anchors["~Active(HallLight)"]
    assert text[anchor.start : anchor.end] == anchor.text


def test_an_unknown_noun_is_reported_with_the_closest_object_and_gives_no_goal():
    reading = analyse("I'd like a cappuccino at table three", CAFE)
    assert reading.candidates == []
    assert reading.ungrounded == [{"word": "cappuccino", "closest": ["Coffee"]}]
    assert "no object 'cappuccino' in the domain; closest: Coffee" in reading.warnings


def test_an_ambiguous_noun_gives_every_reading_as_a_candidate():
    reading = analyse("Please put the newspaper on the table", CAFE)
    goals = {to_text(c) for c in reading.candidates}
    assert len(goals) > 1 and "On(Newspaper,Table1)" in goals and "On(Newspaper,Table2)" in goals


def test_a_mentioned_object_left_out_of_the_goal_is_a_warning():
    reading = analyse("Turn on the AC, the chips are tasty", CAFE)
    assert to_text(reading.candidates[0]) == "Active(AC)"
    assert any("chips" in w and "not part of the goal" in w for w in reading.warnings)


def test_a_place_the_domain_lacks_is_reported():
    reading = analyse("Take the mug to the patio", CAFE)
    assert [u["word"] for u in reading.ungrounded] == ["patio"]


def test_an_instruction_without_a_request_gives_no_candidate():
    assert analyse("What a lovely day", CAFE).candidates == []
