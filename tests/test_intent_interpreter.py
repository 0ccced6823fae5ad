"""Reflective feedback: one conversation, cumulative blacklists, retry limit, grammar use.

These tests exercise the model loop itself, so they run the model-only ``legacy`` pipeline
(the structure would answer most of these instructions without asking the model)."""

from __future__ import annotations

from pathlib import Path

import pytest

from intent_support import ScriptedBackend
from obtea.domain.cafe import load_cafe_domain
from obtea.errors import BackendError
from obtea.intent.backends import make_backend, read_transcript
from obtea.intent.grammar import goal_grammar
from obtea.intent.interpreter import interpret as _interpret
from obtea.intent.object_resolution import candidate_objects
from obtea.logic import Atom, parse_goal

CAFE = load_cafe_domain()
DATA = Path(__file__).parent / "data" / "intent"


def interpret(*args, **options):
    return _interpret(*args, pipeline="legacy", **options)


def test_a_valid_first_answer_needs_no_feedback():
    backend = ScriptedBackend(["On_Coffee_Table1"])
    result = interpret("Bring me a coffee at table one", CAFE, backend, grammar=False)
    assert result.valid and result.goal == Atom("On", ("Coffee", "Table1"))
    assert result.first_valid == 0 and len(result.attempts) == 1
    assert result.attempts[0].feedback is None
    assert len(backend.calls) == 1
    assert result.messages[-1] == {"role": "assistant", "content": "On_Coffee_Table1"}


def test_feedback_continues_the_same_conversation():
    backend = ScriptedBackend(["On_Cofee_Table1", "Near_Bar & On_Coffee_Table1", "On_Coffee_Table1"])
    result = interpret("Bring me a coffee at table one", CAFE, backend, grammar=False, shots=1)
    assert result.valid and result.first_valid == 2
    first, second, third = (messages for messages, _ in backend.calls)
    assert [m["role"] for m in first] == ["system", "user"]
    assert second[:2] == first
    assert [m["role"] for m in second[2:]] == ["assistant", "user"]
    assert second[2]["content"] == "On_Cofee_Table1"
    assert third[:4] == second
    assert third[4]["content"] == "Near_Bar & On_Coffee_Table1"
    feedback_1, feedback_2 = second[3]["content"], third[5]["content"]
    assert "unknown object 'Cofee'" in feedback_1 and "Coffee" in feedback_1
    assert "[Object Blacklist] Cofee" in feedback_1
    # blacklists accumulate: the second feedback still lists Cofee, and adds the predicate
    assert "[Object Blacklist] Cofee" in feedback_2
    assert "[Condition Predicate Blacklist] Near" in feedback_2
    assert "RobotNear" in feedback_2
    assert [a.feedback for a in result.attempts] == [feedback_1, feedback_2, None]


def test_a_syntax_error_blacklists_the_answer_and_names_the_column():
    backend = ScriptedBackend(["On_Coffee_Table1 &", "On_Coffee_Table1"])
    result = interpret("Bring coffee", CAFE, backend, grammar=False, shots=0)
    feedback = result.attempts[0].feedback
    assert "column 19" in feedback and "[Syntax Blacklist] On_Coffee_Table1 &" in feedback


def test_the_retry_limit_is_the_number_of_feedback_rounds():
    backend = ScriptedBackend(["Coffee"] * 3)
    result = interpret("Coffee!", CAFE, backend, grammar=False, max_feedback=2)
    assert not result.valid and result.goal is None and result.first_valid is None
    assert len(result.attempts) == 3 and backend.answers == []
    assert result.attempts[-1].feedback is None
    assert all(a.problems[0].kind == "literal" for a in result.attempts)
    zero = interpret("Coffee!", CAFE, ScriptedBackend(["Coffee"]), grammar=False, max_feedback=0)
    assert len(zero.attempts) == 1 and not zero.valid


def test_the_grammar_is_narrowed_to_the_mentioned_objects():
    instruction = "Please bring the yogurt to table two"
    backend = ScriptedBackend(["On_Yogurt_Table2"])
    result = interpret(instruction, CAFE, backend)
    objects = candidate_objects(instruction, CAFE)
    assert "Yogurt" in objects and "Table2" in objects
    assert result.objects == objects
    assert backend.calls[0][1] == goal_grammar(CAFE, objects=objects)


def test_without_narrowing_or_grammar():
    backend = ScriptedBackend(["On_Yogurt_Table2", "On_Yogurt_Table2"])
    wide = interpret("Please bring the yogurt to table two", CAFE, backend, narrow_objects=False)
    assert wide.objects is None and backend.calls[0][1] == goal_grammar(CAFE)
    interpret("Please bring the yogurt to table two", CAFE, backend, grammar=False)
    assert backend.calls[1][1] is None


def test_an_instruction_without_known_objects_gets_the_full_grammar():
    backend = ScriptedBackend(["Active_AC"])
    result = interpret("Zzz qqq", CAFE, backend)
    assert candidate_objects("Zzz qqq", CAFE) == [] and result.objects is None
    assert backend.calls[0][1] == goal_grammar(CAFE)


def test_retrieved_demonstrations_come_from_the_pool():
    from obtea.intent.dataset import cafe_instructions

    items = cafe_instructions()
    query = items[0]
    pool = [item for item in items if item.id != query.id]
    backend = ScriptedBackend(["Exists_Coffee"])
    result = interpret(query.instruction, CAFE, backend, shots=3, retrieve=True, pool=pool, grammar=False)
    assert len(result.demonstrations) == 3
    assert all(d in pool for d in result.demonstrations)
    system = backend.calls[0][0][0]["content"]
    assert all(d.instruction in system for d in result.demonstrations)


def test_replayed_transcript_repairs_an_unknown_object():
    transcript = DATA / "repair-unknown-object.jsonl"
    backend = make_backend("replay", transcript=transcript)
    result = interpret("Could you bring me a coffee at table one?", CAFE, backend, grammar=False)
    assert [a.answer for a in result.attempts] == ["On_Cofee_Table1", "On_Coffee_Table1"]
    assert result.attempts[0].problems[0].kind == "object"
    assert result.attempts[0].problems[0].suggestions[0] == "Coffee"
    assert result.valid and result.goal == parse_goal("On(Coffee,Table1)")
    records = [r for rs in read_transcript(transcript).values() for r in rs]
    second = next(r for r in records if r["answer"] == "On_Coffee_Table1")
    assert [m["role"] for m in second["messages"]] == ["system", "user", "assistant", "user"]


def test_replay_refuses_a_different_prompt():
    backend = make_backend("replay", transcript=DATA / "repair-unknown-object.jsonl")
    with pytest.raises(BackendError, match="no answer"):
        interpret("Could you bring me a coffee at table one?", CAFE, backend, grammar=False, shots=0)


def test_interpretation_json():
    backend = ScriptedBackend(["On_Cofee_Table1", "On_Coffee_Table1 | Active_AC"])
    data = interpret("Coffee at table one or the AC on", CAFE, backend, grammar=False).to_json()
    assert data["goal"] == "On(Coffee,Table1) | Active(AC)"
    assert data["dnf"] == [["On(Coffee,Table1)"], ["Active(AC)"]]
    assert data["valid"] is True
    assert [a["answer"] for a in data["attempts"]] == ["On_Cofee_Table1", "On_Coffee_Table1 | Active_AC"]
    assert data["attempts"][0]["errors"][0]["kind"] == "object"
    assert data["attempts"][1]["errors"] == []


def test_retrieval_by_default_draws_from_demonstrations_and_shipped_items():
    from obtea.intent.dataset import cafe_instructions, retrieval_pool

    query = cafe_instructions()[40]
    backend = ScriptedBackend(["Active_AC"])
    result = interpret(query.instruction, CAFE, backend, shots=5, retrieve=True, grammar=False)
    pool = retrieval_pool("cafe")
    assert len(pool) == 130
    assert len(result.demonstrations) == 5 and all(d in pool for d in result.demonstrations)
    assert all(d.instruction != query.instruction for d in result.demonstrations)


def test_a_custom_pool_without_difficulties_gives_its_first_demonstrations():
    from obtea.intent.dataset import parse_examples

    pool = parse_examples("Instruction: a\nGoal: Active_AC\n\nInstruction: b\nGoal: Closed_Curtain\n", "custom")
    backend = ScriptedBackend(["Active_AC"])
    result = interpret("Turn on the AC", CAFE, backend, shots=1, pool=pool, grammar=False)
    assert [d.instruction for d in result.demonstrations] == ["a"]
