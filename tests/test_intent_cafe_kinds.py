"""The café's harder kinds of instruction, one mechanism each, on hand-written sentences (none
from the evaluation sets): a described state followed by a request to remedy it, "or rather"
and "otherwise", an elliptical clause that carries a negation,
the speaker's place and the wanted object in different sentences, and coordinated requests
that must not borrow each other's arguments."""

from __future__ import annotations

import pytest

from obtea.domain.cafe import load_cafe_domain
from obtea.intent.analysis import analyse
from obtea.logic import equivalent, parse_goal, to_text

CAFE = load_cafe_domain()


def first_reading(instruction: str) -> str | None:
    reading = analyse(instruction, CAFE)
    return to_text(reading.candidates[0]) if reading.candidates else None


def assert_reads(instruction: str, goal: str) -> None:
    got = first_reading(instruction)
    assert got is not None, f"no goal for {instruction!r}"
    assert equivalent(parse_goal(got), parse_goal(goal)), f"{instruction!r} read as {got}, not {goal}"


@pytest.mark.parametrize("instruction, goal", [
    ("The AC is on. Could you deal with it?", "~Active(AC)"),
    ("The curtains are open. Can you sort that out?", "Closed(Curtain)"),
    ("The AC is on and the tube light is off, can you fix that?", "~Active(AC) & Active(TubeLight)"),
    # "dirty" is read as the cleaning it asks for: the remedy keeps that polarity
    ("The hall light is on and the floor is dirty; please fix that.", "~Active(HallLight) & IsClean(Floor)"),
])
def test_a_described_state_followed_by_a_remedy_asks_for_its_opposite(instruction, goal):
    assert_reads(instruction, goal)


@pytest.mark.parametrize("instruction, goal", [
    ("Make sure the AC is on", "Active(AC)"),  # a state asked for, no remedy
    ("The floor is dirty, please clean it", "IsClean(Floor)"),  # the request says what it wants
    ("It's too dark in here, please fix that", "Active(TubeLight) | Active(HallLight)"),  # a complaint
])
def test_without_a_described_state_to_remedy_the_polarity_stays(instruction, goal):
    assert_reads(instruction, goal)


@pytest.mark.parametrize("instruction, goal", [
    ("Bring a water to table 2 — or rather a coffee", "On(Coffee,Table2)"),
    ("Bring a water to table 2. Or rather, a coffee.", "On(Coffee,Table2)"),
    ("Bring a milk to table 1, or rather to table 3", "On(Milk,Table3)"),
    ("Switch on the AC and bring a water to table 2, or rather a coffee", "Active(AC) & On(Coffee,Table2)"),
])
def test_or_rather_replaces_the_request_before_with_the_one_after(instruction, goal):
    assert_reads(instruction, goal)


@pytest.mark.parametrize("instruction, goal", [
    ("Bring a coffee to table 2, otherwise a water", "On(Coffee,Table2) | On(Water,Table2)"),
    ("Bring a coffee to table 2. Otherwise, a water.", "On(Coffee,Table2) | On(Water,Table2)"),
    ("Switch the AC on. Otherwise open the curtains.", "Active(AC) | ~Closed(Curtain)"),
])
def test_otherwise_offers_an_alternative_also_across_a_full_stop(instruction, goal):
    assert_reads(instruction, goal)


@pytest.mark.parametrize("instruction, goal", [
    ("Don't turn on the AC, and the hall light too", "~Active(AC) & ~Active(HallLight)"),
    ("Please don't switch on the AC, or the hall light either", "~Active(AC) & ~Active(HallLight)"),
    ("Don't leave the chips on table 1, and the yogurt neither", "~On(Chips,Table1) & ~On(Yogurt,Table1)"),
    # after "nor" the connective negates: the negation before is not counted twice
    ("Don't turn on the AC nor the hall light", "~Active(AC) & ~Active(HallLight)"),
    ("Don't put a coffee on table 1 nor on table 2", "~On(Coffee,Table1) & ~On(Coffee,Table2)"),
    ("Don't put a coffee on table 1, nor a water", "~On(Coffee,Table1) & ~On(Water,Table1)"),
    ("Don't turn on the AC, nor open the curtains", "~Active(AC) & Closed(Curtain)"),
])
def test_an_elliptical_clause_carries_the_negation_to_its_object(instruction, goal):
    assert_reads(instruction, goal)


@pytest.mark.parametrize("instruction, goal", [
    ("We're sitting at table 6. A coffee, please.", "On(Coffee,WindowTable6)"),
    ("I'm currently at table 3. A milk would be great.", "On(Milk,Table3)"),
    ("I'm at table 2. A coffee and a cake, please.", "On(Coffee,Table2) & On(Cake,Table2)"),
    ("I'm at table 3. Turn on the AC. A coffee too, please.", "Active(AC) & On(Coffee,Table3)"),
    ("I'm seated at table two. Could I get a water?", "On(Water,Table2)"),
])
def test_the_speakers_place_in_one_sentence_receives_the_object_named_in_another(instruction, goal):
    assert_reads(instruction, goal)


@pytest.mark.parametrize("instruction", [
    "I'm at table 3. The coffee was cold.",  # a remark about the coffee, not a request
    "A coffee, please.",  # no place said
])
def test_an_object_named_alone_asks_for_nothing_without_a_place_or_with_other_words(instruction):
    assert first_reading(instruction) is None


@pytest.mark.parametrize("instruction, goal", [
    ("Take the milk to table 1 or table 2, and the chips to table 3",
     "(On(Milk,Table1) | On(Milk,Table2)) & On(Chips,Table3)"),
    ("Take the milk to table 1 or table 2 and the chips to table 3",
     "(On(Milk,Table1) | On(Milk,Table2)) & On(Chips,Table3)"),
    ("Put a water on table 2 or table 3, and a cake on the bar",
     "(On(Water,Table2) | On(Water,Table3)) & On(Cake,Bar)"),
    # sharing forward stays where nothing before has the argument
    ("Bring either a coffee, a cake, or a yogurt to table 2",
     "On(Coffee,Table2) | On(Cake,Table2) | On(Yogurt,Table2)"),
    ("Bring a coffee to table 1 or a cake", "On(Coffee,Table1) | On(Cake,Table1)"),
    ("Bring the chips, a yogurt, and a milk to table 2",
     "On(Chips,Table2) & On(Yogurt,Table2) & On(Milk,Table2)"),
])
def test_coordinated_requests_keep_their_own_arguments(instruction, goal):
    assert_reads(instruction, goal)
