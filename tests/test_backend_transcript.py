"""Recording conversations to a JSONL transcript and replaying them."""

from __future__ import annotations

import json

import pytest

from obtea.errors import BackendError
from obtea.intent.backends import RecordingBackend, ReplayBackend, exchange_key, make_backend


class CountingBackend:
    """A fake model: answers "A<n>" for its n-th call."""

    name = "fake:counter"

    def __init__(self):
        self.calls = 0

    def complete(self, messages, grammar=None):
        self.calls += 1
        return f"A{self.calls}"


def ask(text: str) -> list[dict]:
    return [{"role": "system", "content": "Domain text."}, {"role": "user", "content": f"Instruction: {text}"}]


def test_recorded_answers_replay_exactly(tmp_path):
    path = tmp_path / "run" / "transcript.jsonl"
    recorder = RecordingBackend(CountingBackend(), path)
    answers = [recorder.complete(ask("bring coffee"), "root ::= \"x\""), recorder.complete(ask("clean up"))]
    replay = make_backend("replay", transcript=str(path))
    assert [replay.complete(ask("bring coffee"), "root ::= \"x\""), replay.complete(ask("clean up"))] == answers


def test_records_hold_key_messages_grammar_hash_answer_and_backend(tmp_path):
    path = tmp_path / "t.jsonl"
    RecordingBackend(CountingBackend(), path).complete(ask("bring coffee"), "root ::= \"x\"")
    (record,) = [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines()]
    assert record["key"] == exchange_key(ask("bring coffee"), "root ::= \"x\"")
    assert record["backend"] == "fake:counter"
    assert record["messages"] == ask("bring coffee")
    assert len(record["grammar_sha256"]) == 64
    assert record["answer"] == "A1"


def test_recording_appends_to_an_existing_transcript(tmp_path):
    path = tmp_path / "t.jsonl"
    RecordingBackend(CountingBackend(), path).complete(ask("one"))
    RecordingBackend(CountingBackend(), path).complete(ask("two"))
    assert len(path.read_text(encoding="utf-8").splitlines()) == 2


def test_make_backend_record_option_wraps_the_backend(tmp_path):
    path = tmp_path / "t.jsonl"
    transcript = tmp_path / "source.jsonl"
    RecordingBackend(CountingBackend(), transcript).complete(ask("one"))
    backend = make_backend("replay", transcript=str(transcript), record=str(path))
    assert isinstance(backend, RecordingBackend)
    assert backend.complete(ask("one")) == "A1"
    assert json.loads(path.read_text(encoding="utf-8"))["backend"] == "replay"


def test_keys_are_canonical_and_sensitive_to_content():
    messages = ask("bring coffee")
    reordered = [{"content": m["content"], "role": m["role"]} for m in messages]
    assert exchange_key(messages, None) == exchange_key(reordered, None)
    assert exchange_key(messages, None) != exchange_key(messages, "root ::= \"x\"")
    assert exchange_key(messages, None) != exchange_key(ask("bring tea"), None)
    assert len(exchange_key(messages, None)) == 64


def test_a_missing_prompt_names_its_first_words_and_the_file(tmp_path):
    path = tmp_path / "t.jsonl"
    RecordingBackend(CountingBackend(), path).complete(ask("bring coffee"))
    replay = ReplayBackend(path)
    with pytest.raises(BackendError) as err:
        replay.complete(ask("please bring the tea to the second table near the window quickly"))
    message = str(err.value)
    assert "Instruction: please bring the tea to the second" in message
    assert str(path) in message
    with pytest.raises(BackendError, match="with this grammar"):
        replay.complete(ask("bring coffee"), "root ::= \"x\"")


def test_a_repeated_prompt_replays_its_answers_in_order_then_the_last(tmp_path):
    path = tmp_path / "t.jsonl"
    recorder = RecordingBackend(CountingBackend(), path)
    for _ in range(2):
        recorder.complete(ask("bring coffee"))
    replay = ReplayBackend(path)
    assert [replay.complete(ask("bring coffee")) for _ in range(3)] == ["A1", "A2", "A2"]


def test_a_torn_last_line_is_skipped(tmp_path):
    path = tmp_path / "t.jsonl"
    RecordingBackend(CountingBackend(), path).complete(ask("bring coffee"))
    with path.open("a", encoding="utf-8") as handle:
        handle.write('{"key": "abc", "answ')
    assert ReplayBackend(path).complete(ask("bring coffee")) == "A1"


def test_a_malformed_line_inside_the_file_is_an_error_with_its_line(tmp_path):
    path = tmp_path / "t.jsonl"
    path.write_text('not json\n{"key": "k", "answer": "A"}\n', encoding="utf-8")
    with pytest.raises(BackendError, match=r"t\.jsonl:1: not a JSON object"):
        ReplayBackend(path)
    path.write_text('{"key": "k"}\n{"key": "k", "answer": "A"}\n', encoding="utf-8")
    with pytest.raises(BackendError, match=r"t\.jsonl:1: a record needs"):
        ReplayBackend(path)


def test_a_missing_transcript_is_a_clear_error(tmp_path):
    with pytest.raises(BackendError, match="does not exist"):
        ReplayBackend(tmp_path / "none.jsonl")
