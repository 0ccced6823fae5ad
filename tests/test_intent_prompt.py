"""The prompt built from a domain, fixed and retrieved demonstrations, the demonstration pool."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from obtea.domain.cafe import load_cafe_domain
from obtea.intent.checker import check_goal
from obtea.intent.dataset import DatasetError, Example, cafe_instructions, demonstration_pool, parse_examples
from obtea.intent.evaluation import Setting, demonstrations_for
from obtea.intent.prompt import build_messages, fixed_demonstrations, object_lines, predicate_lines
from obtea.intent.retrieval import TfidfRetriever, tokens

CAFE = load_cafe_domain()
ITEMS = cafe_instructions()
POOL = demonstration_pool("cafe")


def section(text: str, name: str) -> str:
    """The lines of one ``[Section]`` of the system text, up to the next blank line."""
    start = text.index(f"[{name}]\n") + len(name) + 3
    end = text.find("\n\n", start)
    return text[start:] if end < 0 else text[start:end]


def test_messages_are_a_system_turn_and_the_instruction():
    messages = build_messages("  Bring me a coffee at table one  ", CAFE, POOL[:2])
    assert [m["role"] for m in messages] == ["system", "user"]
    assert messages[1]["content"] == "Instruction: Bring me a coffee at table one"
    system = messages[0]["content"]
    for heading in ("[Condition Predicates]", "[Objects]", "[Examples]"):
        assert heading in system
    assert "Output only the formula, on one line" in system
    assert "On_Coffee_Table1" in system  # the syntax is shown by example


def test_predicates_with_typed_domains_and_without_static_ones():
    lines = predicate_lines(CAFE)
    assert "On_<item>_<place>: <item> stands on <place>" in lines
    assert any(line.startswith("RobotNear_<location or person>") for line in lines)
    assert any(line.startswith("Exists_<makable>:") for line in lines)  # the goal type, not <item>
    assert not any(line.startswith("MadeAt") for line in lines)  # static: fixed by the initial state
    assert len(lines) == 8


def test_objects_grouped_by_type_cover_every_goal_argument():
    text = "\n".join(object_lines(CAFE))
    system = build_messages("x", CAFE)[0]["content"]
    assert section(system, "Objects") == text
    groups = dict(line.split(" = ", 1) for line in object_lines(CAFE))
    assert groups["<makable>"] == "Coffee, Water, Dessert"
    assert groups["<location>"] == "<item> + <place>"
    assert "Table1" in groups["<place>"].split(", ")  # a small sub-type is listed inline
    assert groups["<appliance>"] == "AC, TubeLight, HallLight"
    named = set(text.replace(",", " ").split())
    for item in ITEMS:  # every object of every ground-truth goal is listed
        goal = check_goal(item.goal, CAFE).goal
        for atom in _atoms(goal):
            assert set(atom.args) <= named, item.id


def _atoms(formula):
    from obtea.logic import atoms

    return list(atoms(formula))


def test_zero_shots_have_no_examples_section():
    system = build_messages("Turn on the AC", CAFE, [])[0]["content"]
    assert "[Examples]" not in system


def test_demonstrations_are_reprinted_in_the_dataset_syntax():
    example = Example("x-1", "hard", "Deliver coffee", "( On(Coffee,Table1) | On_Coffee_Table2 )")
    system = build_messages("y", CAFE, [example])[0]["content"]
    assert section(system, "Examples") == "Instruction: Deliver coffee\nGoal: On_Coffee_Table1 | On_Coffee_Table2"


def test_the_prompt_prefix_does_not_depend_on_the_instruction():
    first = build_messages("Bring me tea", CAFE, POOL[:3])
    second = build_messages("Turn off the lights", CAFE, POOL[:3])
    assert first[0] == second[0]


def test_fixed_demonstrations_per_difficulty_are_the_first_ones():
    hard = [e for e in POOL if e.difficulty == "hard"]
    assert fixed_demonstrations(POOL, 5, "hard") == hard[:5]
    assert fixed_demonstrations(POOL, 1, "easy") == [POOL[0]]
    assert fixed_demonstrations(POOL, 0, "easy") == []


def test_fixed_demonstrations_without_difficulty_alternate():
    chosen = fixed_demonstrations(POOL, 4)
    assert [e.difficulty for e in chosen] == ["easy", "medium", "hard", "easy"]


def test_shipped_demonstrations_are_valid_and_not_evaluation_items():
    assert len(POOL) == 30
    evaluation = {" ".join(item.instruction.lower().split()) for item in ITEMS}
    for example in POOL:
        assert check_goal(example.goal, CAFE).valid, example.id
        assert " ".join(example.instruction.lower().split()) not in evaluation, example.id


def test_dataset_blocks_and_errors():
    text = 'Instruction: "Make tea"\nGoal: Exists_Tea\n\n\nInstruction: Go\nGoal: RobotNear_Bar\n'
    examples = parse_examples(text, "easy", "demo.txt")
    assert [(e.id, e.instruction, e.goal) for e in examples] == [
        ("easy-1", "Make tea", "Exists_Tea"), ("easy-2", "Go", "RobotNear_Bar")]
    with pytest.raises(DatasetError, match=r"demo.txt:4: expected a block of two lines"):
        parse_examples("Instruction: a\nGoal: b\n\nGoal: c\n", "easy", "demo.txt")


def test_the_cafe_set_has_the_paper_counts():
    counts = {d: sum(1 for i in ITEMS if i.difficulty == d) for d in ("easy", "medium", "hard")}
    assert counts == {"easy": 30, "medium": 30, "hard": 40}
    assert len({i.id for i in ITEMS}) == 100


# --- retrieval ------------------------------------------------------------------------------

def test_tfidf_matches_the_textbook_formula():
    pool = [Example("a", "easy", "bring coffee", "g"), Example("b", "easy", "bring tea please", "g")]
    retriever = TfidfRetriever(pool)
    idf_bring = math.log(3 / 3) + 1
    idf_coffee = math.log(3 / 2) + 1
    assert retriever.idf["bring"] == pytest.approx(idf_bring)
    assert retriever.idf["coffee"] == pytest.approx(idf_coffee)
    # query "coffee": cosine with document a = weight of coffee in a's unit vector
    expected = idf_coffee / math.sqrt(idf_bring**2 + idf_coffee**2)
    assert retriever.similarities("coffee") == pytest.approx([expected, 0.0])
    assert tokens("Table 2, a coffee!") == ["table", "coffee"]


def test_nearest_puts_the_most_similar_last():
    pool = [
        Example("a", "easy", "turn on the light", "g"),
        Example("b", "easy", "bring coffee to table one", "g"),
        Example("c", "easy", "bring a coffee", "g"),
    ]
    chosen = TfidfRetriever(pool).nearest("please bring me a coffee", 2)
    assert [e.id for e in chosen] == ["b", "c"]


def test_retrieval_never_returns_the_query_itself():
    retriever = TfidfRetriever(ITEMS)
    for item in ITEMS:
        chosen = retriever.nearest(item.instruction.upper() + "  ", 5)
        assert len(chosen) == 5
        assert all(e.instruction != item.instruction for e in chosen), item.id


def test_leave_one_goal_out_pool_for_the_evaluation():
    """Retrieval draws from the shipped demonstrations and the other items, minus every one
    with the item's goal (tests/test_intent_protocol.py covers the protocol itself)."""
    setting = Setting(5, retrieve=True)
    for item in ITEMS[::7]:
        pool = demonstrations_for(item, ITEMS, CAFE, setting)
        same_text = [other for other in ITEMS if other is not item and other.goal == item.goal]
        assert item not in pool and not any(other in pool for other in same_text)
        assert {d.id for d in POOL if d.goal != item.goal} <= {d.id for d in pool}
        assert len([other for other in pool if other in ITEMS]) <= 99 - len(same_text)
    assert demonstrations_for(ITEMS[0], ITEMS, CAFE, Setting(5)) == POOL  # no demonstration asks for coffee


@settings(max_examples=40, deadline=None)
@given(st.lists(st.text(alphabet="abc de", min_size=1, max_size=12), min_size=1, max_size=8), st.data())
def test_the_query_is_excluded_whatever_the_pool(texts, data):
    pool = [Example(f"x-{i}", "easy", text, "g") for i, text in enumerate(texts)]
    query = data.draw(st.sampled_from(texts))
    k = data.draw(st.integers(min_value=0, max_value=10))
    chosen = TfidfRetriever(pool).nearest(query, k)
    key = " ".join(query.lower().split())
    assert all(" ".join(e.instruction.lower().split()) != key for e in chosen)
    assert len(chosen) == min(k, sum(1 for t in texts if " ".join(t.lower().split()) != key))
