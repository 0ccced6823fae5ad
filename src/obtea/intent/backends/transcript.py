"""Recording and replaying conversations with a model, for reproducible offline runs.

A transcript is a JSONL file, one object per exchange::

    {"key": "<sha256>", "backend": "embedded:gemma-3-270m-q4_k_m",
     "messages": [{"role": "system", "content": "..."}, ...],
     "grammar_sha256": "<sha256 or null>", "answer": "On_Coffee_Table1"}

The key is the sha256 of the canonical JSON of the messages and the grammar, so a replay
answers exactly the prompts that were recorded, whatever model recorded them. When one prompt was
recorded several times (repeated runs with sampling), replay returns the answers in recorded
order and then keeps returning the last.

Recording appends one complete line per exchange with a single write and flushes it; a run
that is killed can at worst leave a torn final line, which replay skips with a warning.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
from pathlib import Path

from ...errors import BackendError
from ...fileio import prepare_append, read_text_file
from .base import Backend, Message, cap_answer, check_messages, prompt_preview

log = logging.getLogger(__name__)


def _sha256(text: str) -> str:
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def exchange_key(messages: list[Message], grammar: str | None) -> str:
    """Deterministic key of one request: sha256 of canonical JSON of (messages, grammar)."""
    canonical = json.dumps(
        {"messages": check_messages(messages), "grammar": grammar},
        sort_keys=True,
        ensure_ascii=False,
        separators=(",", ":"),
    )
    return _sha256(canonical)


def read_transcript(path: str | Path) -> dict[str, list[dict]]:
    """The exchanges of a transcript grouped by key, in recorded order.

    Raises :class:`BackendError` naming the file and line of a malformed record; only a torn
    *last* line (an interrupted write) is skipped.
    """
    source = Path(path)
    if not source.exists():
        raise BackendError(f"transcript {source} does not exist")
    lines = read_text_file(source, "the transcript", BackendError).splitlines()
    records: dict[str, list[dict]] = {}
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            record = json.loads(line)
        except json.JSONDecodeError as err:
            if number == len(lines):
                log.warning("%s:%d: skipping a torn last line (%s)", source, number, err.msg)
                continue
            raise BackendError(f"{source}:{number}: not a JSON object ({err.msg})") from None
        if not isinstance(record, dict) or not isinstance(record.get("key"), str) \
                or not isinstance(record.get("answer"), str):
            raise BackendError(f"{source}:{number}: a record needs a string 'key' and 'answer'")
        records.setdefault(record["key"], []).append(record)
    return records


class RecordingBackend:
    """Wraps another backend and appends every exchange to a JSONL transcript."""

    def __init__(self, inner: Backend, transcript: str | Path):
        self.inner = inner
        self.name = inner.name
        self.transcript = prepare_append(transcript)

    def complete(self, messages: list[Message], grammar: str | None = None) -> str:
        messages = check_messages(messages)
        answer = self.inner.complete(messages, grammar)
        record = {
            "key": exchange_key(messages, grammar),
            "backend": self.inner.name,
            "messages": messages,
            "grammar_sha256": None if grammar is None else _sha256(grammar),
            "answer": answer,
        }
        line = (json.dumps(record, ensure_ascii=False, sort_keys=True) + "\n").encode("utf-8")
        fd = os.open(self.transcript, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)
        try:
            os.write(fd, line)
        finally:
            os.close(fd)
        return answer


class ReplayBackend:
    """Answers from a recorded transcript; an unrecorded prompt is a :class:`BackendError`."""

    name = "replay"

    def __init__(self, transcript: str | Path):
        self.transcript = Path(transcript)
        self._records = read_transcript(self.transcript)
        self._served: dict[str, int] = {}

    @property
    def recorded_backends(self) -> list[str]:
        """Names of the backends that recorded the transcript (sorted)."""
        return sorted({r.get("backend", "?") for rs in self._records.values() for r in rs})

    def complete(self, messages: list[Message], grammar: str | None = None) -> str:
        key = exchange_key(messages, grammar)
        answers = self._records.get(key)
        if not answers:
            with_grammar = "with this grammar" if grammar is not None else "without a grammar"
            raise BackendError(
                f"transcript {self.transcript} has no answer for the prompt "
                f"{prompt_preview(messages)!r} ({with_grammar}); record it first with a live backend (--transcript FILE)"
            )
        index = self._served.get(key, 0)
        self._served[key] = index + 1
        return cap_answer(answers[min(index, len(answers) - 1)]["answer"], f"transcript {self.transcript}")
