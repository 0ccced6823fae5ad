"""Regenerate the scripted transcripts of this folder (run from the repository root).

Each case runs the real interpreter with a backend that gives scripted answers, recorded by
the real :class:`~obtea.intent.backends.RecordingBackend`, so the files have exactly the
recorder's format and keys. When the prompt changes on purpose, rerun this script.

    .venv/bin/python tests/data/intent/make_transcripts.py
"""

from __future__ import annotations

import sys
from pathlib import Path

from obtea.domain.cafe import load_cafe_domain
from obtea.intent.backends import RecordingBackend
from obtea.intent.interpreter import interpret

HERE = Path(__file__).resolve().parent

# name: (instruction, interpret options, scripted answers)
CASES = {
    # The first answer misspells an object; the feedback names it and the model repairs it.
    "repair-unknown-object": (
        "Could you bring me a coffee at table one?",
        {"grammar": False},
        ["On_Cofee_Table1", "On_Coffee_Table1"],
    ),
    # Never valid: an unknown predicate, then a bare object (the CLI's exit code 1).
    "never-valid": (
        "Please do the thing.",
        {"grammar": False, "max_feedback": 1},
        ["Do_Thing", "Coffee"],
    ),
    # Valid but unreachable: the coffee cannot be on two tables (the CLI's exit code 2).
    "unreachable": (
        "Put the coffee on table one and on table two.",
        {"grammar": False},
        ["On_Coffee_Table1 & On_Coffee_Table2"],
    ),
}


class Scripted:
    name = "scripted"

    def __init__(self, answers: list[str]):
        self.answers = list(answers)

    def complete(self, messages, grammar=None):
        return self.answers.pop(0)


def main() -> int:
    domain = load_cafe_domain()
    for name, (instruction, options, answers) in CASES.items():
        path = HERE / f"{name}.jsonl"
        path.unlink(missing_ok=True)
        backend = RecordingBackend(Scripted(answers), path)
        result = interpret(instruction, domain, backend, **options)
        print(f"{path.name}: {len(result.attempts)} attempt(s), valid={result.valid}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
