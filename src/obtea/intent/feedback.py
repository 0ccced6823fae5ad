"""The feedback message sent back to the model after an invalid answer (the paper's reflective
feedback, REFERENCE §5.3).

It lists what was wrong with the latest answer (with the closest valid names) and three
blacklists that grow over the conversation: malformed text (answers that did not parse and
literals of the wrong shape), unknown condition predicates, and unknown objects. Then it
repeats the rules for the corrected answer.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field

from .checker import Problem

#: Which blacklist a problem kind feeds; kinds not listed (``unsatisfiable``) feed none.
_BLACKLIST_OF_KIND = {
    "syntax": "syntax", "type": "syntax", "arity": "syntax", "literal": "syntax",
    "predicate": "predicates", "object": "objects",
}

_RULES = """\
Rules for the next answer:
1. Do not use any text from the three blacklists.
2. Replace a blacklisted object by the closest object listed under [Objects], and a \
blacklisted predicate by the closest predicate listed under [Condition Predicates].
3. Output only the corrected formula, on one line, without any explanation."""


@dataclass
class Blacklists:
    """The texts the model must not use again, in the order they were first found."""

    syntax: list[str] = field(default_factory=list)
    predicates: list[str] = field(default_factory=list)
    objects: list[str] = field(default_factory=list)

    def add(self, answer_text: str, problems: Iterable[Problem]) -> None:
        """Record one invalid answer: a syntax error blacklists the whole answer text."""
        for problem in problems:
            target = _BLACKLIST_OF_KIND.get(problem.kind)
            if target is None:
                continue
            text = answer_text if problem.kind == "syntax" else problem.name
            entries = getattr(self, target)
            if text and text not in entries:
                entries.append(text)


def describe(problem: Problem) -> str:
    """One line for a problem, with its suggestions."""
    if problem.suggestions:
        return f"{problem.message} (valid: {', '.join(problem.suggestions)})"
    return problem.message


def feedback_message(problems: Iterable[Problem], blacklists: Blacklists) -> str:
    """The user turn that answers an invalid goal."""
    lines = ["That goal is not valid:"]
    lines += [f"- {describe(problem)}" for problem in problems]
    lines += [
        "",
        f"[Syntax Blacklist] {', '.join(blacklists.syntax)}",
        f"[Condition Predicate Blacklist] {', '.join(blacklists.predicates)}",
        f"[Object Blacklist] {', '.join(blacklists.objects)}",
        "",
        _RULES,
    ]
    return "\n".join(lines)
