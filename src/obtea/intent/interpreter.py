"""From an instruction to a checked goal formula: prompt, model, checkers, reflective feedback.

:func:`interpret` asks the model for a goal, checks the answer (syntax, then names, types
and arities against the domain) and, while it is invalid, continues the *same* conversation:
the answer becomes an assistant turn and a feedback user turn lists the problems and the
cumulative blacklists (REFERENCE §5.3, as the authors' earlier version does; their published
loop re-sends the first prompt and so drops the feedback). It stops at the first valid
answer or after ``max_feedback`` feedback rounds.

With ``grammar=True`` the model's output is constrained by a GBNF grammar generated from the
domain (:func:`obtea.intent.grammar.goal_grammar`); with ``narrow_objects=True`` that grammar
only offers the objects the instruction mentions (:func:`obtea.intent.grounding.candidate_objects`),
or every object when none is recognised.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass, field

from ..domain.model import Domain
from ..logic import DNF, Formula, dnf, term_text, to_text
from .backends import Backend
from .checker import Problem, check_goal
from .dataset import Example, demonstration_pool, retrieval_pool
from .feedback import Blacklists, feedback_message
from .grammar import goal_grammar
from .grounding import candidate_objects
from .prompt import Message, build_messages, fixed_demonstrations
from .retrieval import TfidfRetriever

log = logging.getLogger(__name__)

DEFAULT_SHOTS = 1  # measured: with the embedded model 1 fixed demonstration beats 5 (which it copies)
DEFAULT_MAX_FEEDBACK = 5


@dataclass(frozen=True)
class Attempt:
    """One answer of the model: the raw text, the formula read from it, the problems found
    and the feedback sent back (``None`` when the answer was valid or the last one)."""

    answer: str
    formula: str
    problems: tuple[Problem, ...]
    feedback: str | None = None

    @property
    def valid(self) -> bool:
        return not self.problems

    def to_json(self) -> dict:
        return {
            "answer": self.answer,
            "valid": self.valid,
            "errors": [problem.to_json() for problem in self.problems],
            "feedback": self.feedback,
        }


@dataclass
class Interpretation:
    """The outcome of :func:`interpret`.

    ``goal`` is the valid goal (``None`` when every attempt failed); ``attempts`` are all
    answers in order; ``messages`` the whole conversation, ending with the last answer; ``objects`` the objects the grammar
    was narrowed to (``None``: all of them, or no grammar).
    """

    instruction: str
    goal: Formula | None
    attempts: list[Attempt]
    messages: list[Message]
    demonstrations: list[Example] = field(default_factory=list)
    objects: list[str] | None = None

    @property
    def valid(self) -> bool:
        return self.goal is not None

    @property
    def first_valid(self) -> int | None:
        """Index of the first valid attempt (0 = no feedback needed), ``None`` if none."""
        return next((i for i, attempt in enumerate(self.attempts) if attempt.valid), None)

    def dnf(self) -> DNF:
        return dnf(self.goal) if self.goal is not None else ()

    def to_json(self) -> dict:
        return {
            "instruction": self.instruction,
            "goal": None if self.goal is None else to_text(self.goal),
            "dnf": [term_text(term) for term in self.dnf()],
            "valid": self.valid,
            "attempts": [attempt.to_json() for attempt in self.attempts],
            "demonstrations": [example.id for example in self.demonstrations],
            "objects": self.objects,
        }


def choose_demonstrations(
    instruction: str,
    pool: Sequence[Example],
    shots: int,
    retrieve: bool = False,
    difficulty: str | None = None,
) -> list[Example]:
    """The ``shots`` demonstrations for one instruction: the most similar ones of the pool
    (``retrieve``, never the instruction itself) or the fixed first ones."""
    if retrieve:
        return TfidfRetriever(pool).nearest(instruction, shots)
    return fixed_demonstrations(pool, shots, difficulty)


def interpret(
    instruction: str,
    domain: Domain,
    backend: Backend,
    *,
    shots: int = DEFAULT_SHOTS,
    retrieve: bool = False,
    grammar: bool = True,
    narrow_objects: bool = True,
    max_feedback: int = DEFAULT_MAX_FEEDBACK,
    pool: Sequence[Example] | None = None,
    difficulty: str | None = None,
) -> Interpretation:
    """Interpret ``instruction`` as a goal over ``domain`` with up to ``max_feedback`` rounds.

    ``pool`` holds the demonstrations to choose from (default: the ones shipped for the
    domain, and for retrieval also its shipped instruction items); ``difficulty`` picks the
    paper's per-difficulty fixed demonstrations.
    """
    if pool is None:
        pool = retrieval_pool(domain.name) if retrieve else demonstration_pool(domain.name)
    demonstrations = choose_demonstrations(instruction, pool, shots, retrieve, difficulty)
    if len(demonstrations) < shots:
        log.info("only %d demonstrations available for %d shots", len(demonstrations), shots)
    messages = build_messages(instruction, domain, demonstrations)
    objects: list[str] | None = None
    gbnf: str | None = None
    if grammar:
        objects = (candidate_objects(instruction, domain) or None) if narrow_objects else None
        gbnf = goal_grammar(domain, objects=objects)

    blacklists = Blacklists()
    attempts: list[Attempt] = []
    goal: Formula | None = None
    for round_index in range(max_feedback + 1):
        answer = backend.complete(messages, grammar=gbnf)
        checked = check_goal(answer, domain)
        if checked.valid:
            attempts.append(Attempt(answer, checked.text, ()))
            goal = checked.goal
            break
        log.info("attempt %d %r: %s", round_index, answer, "; ".join(p.message for p in checked.problems))
        feedback = None
        if round_index < max_feedback:
            blacklists.add(checked.text, checked.problems)
            feedback = feedback_message(checked.problems, blacklists)
            messages = [*messages, {"role": "assistant", "content": answer},
                        {"role": "user", "content": feedback}]
        attempts.append(Attempt(answer, checked.text, checked.problems, feedback))
    conversation = [*messages, {"role": "assistant", "content": attempts[-1].answer}]
    return Interpretation(instruction, goal, attempts, conversation, demonstrations, objects)
