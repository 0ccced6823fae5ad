"""The backend factory, message validation and the text rendering used by completion models."""

from __future__ import annotations

import pytest

from obtea.errors import BackendError
from obtea.intent.backends import Backend, ReplayBackend, completion_prompt, make_backend

SYSTEM = {"role": "system", "content": "Translate instructions into goals.\n\nInstruction: x\nGoal: A"}


def conversation(*turns: str) -> list[dict]:
    """System text, then alternating user/assistant turns."""
    roles = ["user", "assistant"]
    return [SYSTEM] + [{"role": roles[i % 2], "content": t} for i, t in enumerate(turns)]


def test_rendering_puts_system_first_and_ends_with_the_cue():
    text = completion_prompt(conversation("Instruction: bring coffee"))
    assert text == (
        "Translate instructions into goals.\n\nInstruction: x\nGoal: A\n\n"
        "Instruction: bring coffee\nGoal:"
    )


def test_rendering_of_feedback_turns():
    text = completion_prompt(conversation("Instruction: bring coffee", "On_Coffe", "Unknown object Coffe."))
    assert text.endswith("Instruction: bring coffee\nGoal: On_Coffe\nUnknown object Coffe.\nGoal:")


def test_rendering_is_prefix_stable_so_the_kv_cache_is_reused():
    """A feedback round only appends text, and every instruction shares the system prefix."""
    first = completion_prompt(conversation("Instruction: bring coffee"))
    after_feedback = completion_prompt(conversation("Instruction: bring coffee", "On_Coffe", "Wrong."))
    assert after_feedback.startswith(first)
    system_part = first[: first.index("Instruction: bring coffee")]
    assert completion_prompt(conversation("Instruction: clean the floor")).startswith(system_part)


def test_a_user_turn_that_ends_with_the_cue_gets_no_second_cue():
    text = completion_prompt([{"role": "user", "content": "Instruction: go\nGoal:"}])
    assert text == "Instruction: go\nGoal:"


def test_the_cue_is_configurable():
    assert completion_prompt([{"role": "user", "content": "Q: 2+2"}], cue="A:") == "Q: 2+2\nA:"


@pytest.mark.parametrize(
    "messages, fragment",
    [
        ([], "empty"),
        ([{"role": "robot", "content": "hi"}], "role 'robot'"),
        ([{"role": "user"}], "no text content"),
        (["hello"], "message 0 is a str"),
    ],
)
def test_malformed_conversations_are_clear_errors(messages, fragment):
    with pytest.raises(BackendError, match=fragment):
        completion_prompt(messages)


def test_unknown_backend_kind_suggests_the_closest():
    with pytest.raises(BackendError, match=r"unknown backend 'embeded'; did you mean embedded"):
        make_backend("embeded")


def test_unknown_option_names_the_accepted_ones():
    with pytest.raises(BackendError, match=r"the openai backend has no option temprature; its options are .*timeout"):
        make_backend("openai", base_url="http://127.0.0.1:1/v1", temprature=0)


def test_replay_needs_a_transcript():
    with pytest.raises(BackendError, match="transcript=PATH"):
        make_backend("replay")


def test_none_options_take_the_defaults(tmp_path):
    transcript = tmp_path / "t.jsonl"
    transcript.write_text("", encoding="utf-8")
    backend = make_backend("replay", transcript=str(transcript), record=None)
    assert isinstance(backend, ReplayBackend)
    assert isinstance(backend, Backend)
