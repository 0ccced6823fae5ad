"""The development sets: every goal is valid (and reachable) in its domain, the difficulty
matches the goal's structure, and no dev instruction borrows the test sentences' wording."""

from __future__ import annotations

import re

import pytest

from obtea.cli.bench_intent import evaluation_set
from obtea.domain import ground, validate_goal
from obtea.domain.cafe import load_cafe_domain
from obtea.intent.dataset import (
    DIFFICULTIES,
    DatasetError,
    cafe_dev_instructions,
    cafe_instructions,
    parse_examples,
    read_instruction_folder,
)
from obtea.logic import atoms, parse_goal

CAFE = load_cafe_domain()
TAGS = {"indirect", "synonym", "polite", "negation", "either-or", "neither-nor", "shared-argument",
        "three-part", "number-word"}


def kitchen_domain():
    return evaluation_set("pddl-dev")[0]


def kitchen_items():
    return evaluation_set("pddl-dev")[1]


def sets():
    return [("cafe-dev", CAFE, cafe_dev_instructions()), ("kitchen", kitchen_domain(), kitchen_items())]


def test_the_sets_have_the_promised_sizes_and_spread():
    dev = cafe_dev_instructions()
    assert len(dev) >= 60 and len(kitchen_items()) >= 15
    for _name, _domain, items in sets():
        counts = {d: sum(item.difficulty == d for item in items) for d in DIFFICULTIES}
        assert min(counts.values()) >= 5, counts
        assert len({item.id for item in items}) == len(items)
        assert len({item.instruction.lower() for item in items}) == len(items)
    assert dev[0].id == "dev-easy-1" and kitchen_items()[0].id == "kitchen-easy-1"


@pytest.mark.parametrize("name", ["cafe-dev", "kitchen"])
def test_every_goal_parses_validates_and_matches_its_difficulty(name):
    domain, items = next((d, i) for n, d, i in sets() if n == name)
    for item in items:
        goal = parse_goal(item.goal, domain.predicate_names())
        assert validate_goal(domain, goal) == [], item
        literals = len(list(atoms(goal)))
        expected = {"easy": (1, 1), "medium": (2, 2), "hard": (3, 99)}[item.difficulty]
        assert expected[0] <= literals <= expected[1], (item.id, item.goal)
        assert item.tags and set(item.tags) <= TAGS, item


@pytest.mark.slow
def test_every_kitchen_goal_is_reachable():
    planning = pytest.importorskip("obtea.planning", reason="the planner (obtea.planning) is not available")
    domain = kitchen_domain()
    for item in kitchen_items():
        result = planning.plan(ground(domain, goal=item.goal))
        assert result.cost is not None, item


def _words(text: str) -> list[str]:
    return re.findall(r"[a-z0-9']+", text.lower().replace("’", "'"))


def _ngrams(text: str, n: int) -> set[tuple[str, ...]]:
    words = _words(text)
    return {tuple(words[i:i + n]) for i in range(len(words) - n + 1)}


def test_no_dev_instruction_shares_six_words_in_a_row_with_a_test_sentence():
    test_grams = set().union(*(_ngrams(item.instruction, 6) for item in cafe_instructions()))
    for item in [*cafe_dev_instructions(), *kitchen_items()]:
        shared = _ngrams(item.instruction, 6) & test_grams
        assert not shared, (item.id, sorted(" ".join(g) for g in shared))


def test_a_tags_line_is_optional_and_checked():
    (plain, tagged) = parse_examples(
        "Instruction: a\nGoal: Active_AC\n\nInstruction: b\nGoal: Closed_Curtain\nTags: negation, polite\n", "easy",
    )
    assert plain.tags == () and tagged.tags == ("negation", "polite")
    with pytest.raises(DatasetError, match=r"demo.txt:3: expected 'Tags: …'"):
        parse_examples("Instruction: a\nGoal: b\nNotes: c\n", "easy", "demo.txt")


def test_a_folder_without_instruction_files_is_an_error(tmp_path):
    with pytest.raises(DatasetError, match="no {easy,medium,hard}_instr_goal.txt"):
        read_instruction_folder(tmp_path)
