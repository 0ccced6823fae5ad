"""From an instruction to a checked goal formula: structure first, then the model, checkers
and reflective feedback.

The stages run are chosen by :class:`Pipeline` (``obtea interpret --pipeline``):

* ``structure`` — the lexicon and the clause analysis alone (:mod:`obtea.intent.analysis`),
  no model: the first candidate goal, or no goal when the structure finds no request;
* ``ranked`` — as ``structure``, but several candidates (an ambiguous "the table") are ranked
  by their likelihood as the model's answer to the prompt (backends with ``score``, i.e. the
  embedded one; others keep the structure's order), and where the structure finds nothing the
  model writes the goal under the grammar, once, without feedback;
* ``full`` (the default) — as ``ranked``, with the checkers and the reflective feedback
  (syntax, names, types, and anchoring) on a model-written goal;
* ``llm`` — the model writes every goal; checkers, anchoring and feedback as in ``full``;
* ``legacy`` — the model writes every goal; syntax and name checkers and feedback only, no
  anchoring (the pipeline of the paper, kept for comparison).

Every pipeline but ``legacy`` anchors the goal's literals in the instruction
(:mod:`obtea.intent.anchoring`) and reports ``anchors``, ``confidence``, ``ungrounded`` and
``warnings``.

In the model stages, :func:`interpret` asks the model for a goal, checks the answer (syntax, then names, types
and arities against the domain) and, while it is invalid, continues the *same* conversation:
the answer becomes an assistant turn and a feedback user turn lists the problems and the
cumulative blacklists (REFERENCE §5.3, as the authors' earlier version does; their published
loop re-sends the first prompt and so drops the feedback). It stops at the first valid
answer or after ``max_feedback`` feedback rounds.

With ``grammar=True`` the model's output is constrained by a GBNF grammar generated from the
domain (:func:`obtea.intent.grammar.goal_grammar`); with ``narrow_objects=True`` that grammar
only offers the objects the instruction mentions (:func:`obtea.intent.object_resolution.candidate_objects`),
or every object when none is recognised.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from enum import Enum

from ..domain.model import Domain
from ..logic import DNF, Formula, dnf, term_text, to_text
from .analysis import analyse
from .anchoring import anchor_goal
from .backends import Backend
from .checker import Problem, check_goal
from .dataset import Example, demonstration_pool, retrieval_pool
from .feedback import Blacklists, feedback_message
from .grammar import goal_grammar, goal_predicates
from .object_resolution import candidate_objects
from .procedures import adopt_procedure
from .prompt import Message, build_messages, fixed_demonstrations
from .reading import Anchor, Reading
from .retrieval import TfidfRetriever

log = logging.getLogger(__name__)

DEFAULT_SHOTS = 1  # measured: with the embedded model 1 fixed demonstration beats 5 (which it copies)
DEFAULT_MAX_FEEDBACK = 5
#: Below this confidence ``obtea "..."`` asks before planning.
LOW_CONFIDENCE = 0.6
#: A reading through phrases induced from the domain's names (no lexicon written for them) is
#: a guess: it keeps this share of its confidence (0.9 -> 0.68, still above LOW_CONFIDENCE).
INDUCED_CONFIDENCE = 0.75
#: The model ranks at most this many readings (more is a question for the user, not the model).
MAX_RANKED = 3


class Pipeline(str, Enum):
    """The stages :func:`interpret` runs (see the module docs)."""

    STRUCTURE = "structure"
    RANKED = "ranked"
    FULL = "full"
    LLM = "llm"
    LEGACY = "legacy"

    @property
    def uses_structure(self) -> bool:
        return self in (Pipeline.STRUCTURE, Pipeline.RANKED, Pipeline.FULL)

    @property
    def anchors(self) -> bool:
        return self is not Pipeline.LEGACY


DEFAULT_PIPELINE = Pipeline.FULL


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
    pipeline: Pipeline = DEFAULT_PIPELINE
    source: str = "model"  # structure | ranked | model
    anchors: dict[str, Anchor] = field(default_factory=dict)
    confidence: float | None = None  # None: not measured (the legacy pipeline)
    ungrounded: list[dict] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    coverage: str = "complete"  # complete | partial (a request left open, a word left out) | empty

    @property
    def valid(self) -> bool:
        return self.goal is not None

    @property
    def needs_confirmation(self) -> bool:
        """Low confidence or a noun that names nothing in the domain: ask before acting."""
        if not self.valid or self.confidence is None:
            return False
        return self.confidence < LOW_CONFIDENCE or bool(self.ungrounded)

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
            "pipeline": self.pipeline.value,
            "source": self.source,
            "anchors": {literal: anchor.to_json() for literal, anchor in self.anchors.items()},
            "confidence": None if self.confidence is None else round(self.confidence, 3),
            "ungrounded": self.ungrounded,
            "warnings": self.warnings,
            "coverage": self.coverage,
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
    pipeline: Pipeline | str = DEFAULT_PIPELINE,
) -> Interpretation:
    """Interpret ``instruction`` as a goal over ``domain`` with the stages of ``pipeline``
    (:class:`Pipeline`; the model stages take up to ``max_feedback`` feedback rounds).

    ``pool`` holds the demonstrations to choose from (default: the ones shipped for the
    domain, and for retrieval also its shipped instruction items); ``difficulty`` picks the
    paper's per-difficulty fixed demonstrations. The backend is only asked when a stage needs
    it (wrap it in :class:`~obtea.intent.backends.LazyBackend` to load a model only then).
    """
    pipeline = Pipeline(pipeline)
    reading = analyse(instruction, domain) if pipeline.anchors else None
    if reading is not None and pipeline.uses_structure:
        adopt_procedure(reading, domain)  # a described procedure asks for the state it ends in
    if pool is None:
        pool = retrieval_pool(domain.name) if retrieve else demonstration_pool(domain.name)
    demonstrations = choose_demonstrations(instruction, pool, shots, retrieve, difficulty)
    if len(demonstrations) < shots:
        log.info("only %d demonstrations available for %d shots", len(demonstrations), shots)
    messages = build_messages(instruction, domain, demonstrations)
    if reading is not None and pipeline.uses_structure and reading.candidates:
        return _from_structure(instruction, domain, backend, reading, messages, demonstrations, pipeline)
    if pipeline is Pipeline.STRUCTURE or (reading is not None and pipeline.uses_structure and (
            reading.ungrounded or not reading.complete or not reading.mentioned and _needs_objects(domain))):
        # no request the structure can read, one naming what the domain lacks or leaving an
        # argument open ("bring me a coffee": where?), or no object named at all (no literal
        # the model writes could be anchored): no guess
        if reading is not None and not reading.mentioned and not reading.ungrounded:
            reading.warnings.append("the instruction names no object of the domain")
        result = Interpretation(instruction, None, [], messages, demonstrations, pipeline=pipeline, source="structure")
        return _report(result, reading)
    if pipeline is Pipeline.RANKED:
        max_feedback = 0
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
        problems = checked.problems
        if checked.valid and reading is not None:
            problems = tuple(anchor_goal(checked.goal, reading)[1])
        if not problems:
            attempts.append(Attempt(answer, checked.text, ()))
            goal = checked.goal
            break
        log.info("attempt %d %r: %s", round_index, answer, "; ".join(p.message for p in problems))
        feedback = None
        repeated = pipeline.anchors and any(a.answer == answer for a in attempts)
        if round_index < max_feedback and not repeated:
            blacklists.add(checked.text, problems)
            feedback = feedback_message(problems, blacklists)
            messages = [*messages, {"role": "assistant", "content": answer},
                        {"role": "user", "content": feedback}]
        attempts.append(Attempt(answer, checked.text, problems, feedback))
        if repeated:  # the model gives the same answer again: more feedback will not help
            break
    conversation = [*messages, {"role": "assistant", "content": attempts[-1].answer}]
    result = Interpretation(instruction, goal, attempts, conversation, demonstrations, objects, pipeline=pipeline)
    return _report(result, reading)


def _from_structure(
    instruction: str, domain: Domain, backend: Backend, reading: Reading, messages: list[Message],
    demonstrations: list[Example], pipeline: Pipeline,
) -> Interpretation:
    """The structure's goal: its only candidate, or the one the model finds most likely."""
    texts = [to_text(c, style="dataset") for c in reading.candidates]
    probabilities = [1.0 / len(texts)] * len(texts)
    source = "structure"
    if 1 < len(texts) <= MAX_RANKED and pipeline is not Pipeline.STRUCTURE:
        scores = rank_scores(backend, messages, texts)
        if scores is not None:
            top = max(scores)
            weights = [math.exp(s - top) for s in scores]
            probabilities = [w / sum(weights) for w in weights]
            source = "ranked"
    best = max(range(len(texts)), key=lambda i: (probabilities[i], -i))
    checked = check_goal(texts[best], domain)
    attempt = Attempt(texts[best], checked.text, checked.problems)
    conversation = [*messages, {"role": "assistant", "content": texts[best]}]
    goal = checked.goal if checked.valid else None
    result = Interpretation(instruction, goal, [attempt], conversation, demonstrations,
                            pipeline=pipeline, source=source)
    result.confidence = probabilities[best]
    result = _report(result, reading)
    if len(texts) > 1:
        shown = ", ".join(to_text(c) for c in reading.candidates[:3]) + (", ..." if len(texts) > 3 else "")
        how = f"the model chose {to_text(result.goal)}" if source == "ranked" else "name the one meant"
        result.warnings.insert(0, f"{len(texts)} readings ({shown}); {how}")
    return result


def _needs_objects(domain: Domain) -> bool:
    """Does every goal predicate take arguments (so that a goal must name objects)?"""
    return all(domain.predicates[name].arity for name in goal_predicates(domain))


def rank_scores(backend: Backend, messages: list[Message], answers: list[str]) -> list[float] | None:
    """The backend's log-likelihood of each answer, or None when it cannot score."""
    score = getattr(backend, "score", None)
    return None if score is None else score(messages, answers)


def _report(result: Interpretation, reading: Reading | None) -> Interpretation:
    """Anchors, warnings, ungrounded words and the confidence of ``result``."""
    if reading is None:
        return result
    result.ungrounded = list(reading.ungrounded)
    result.warnings = list(reading.warnings)
    left_out = sum("not part of the goal" in w for w in reading.warnings)
    left_out += sum("type" in u for u in reading.ungrounded)  # "the bathtub": the problem has none
    result.coverage = "empty" if result.goal is None else "complete" if reading.complete and not left_out else "partial"
    if result.goal is None:
        result.confidence = 0.0
        return result
    if result.confidence is None:
        result.confidence = 0.5  # written by the model and anchored; the structure found nothing
    result.anchors, problems = anchor_goal(result.goal, reading)
    if result.source == "model":
        result.warnings.append("the goal was written by the language model: the structure found no request")
    result.warnings += [p.message for p in problems]
    confidence = result.confidence * (0.9 if reading.complete else 0.6)
    confidence *= 0.65 ** left_out  # a word left out: ask
    if reading.induced:  # words guessed from the domain's names, not written for it
        confidence *= INDUCED_CONFIDENCE
    if result.ungrounded or problems:
        confidence = min(confidence, 0.4)
    result.confidence = confidence
    return result
