"""Procedures to end states: "I go over to the desk, pick up the lamp and switch it on" asks for
the state the procedure ends in, not for a literal per noun.

The steps (:mod:`obtea.intent.procedure_steps`) are simulated from the problem's initial state
with the domain's own PDDL semantics (:class:`obtea.domain.pddl.replay.PddlWorld`: conditional
and universal effects, disjunctive and quantified preconditions). A step whose precondition
is false is first *completed*: for each false literal of its cheapest disjunct an action of
the domain that makes it true on the same objects is inserted (walking to an object before
grabbing it, grabbing a glass before drinking from it), up to two levels deep. A step that
still cannot apply is *relaxed*: its effects are applied anyway, and a warning says so. A
step that repeats an earlier one is skipped.

The goal is read from the end state, restricted to the **goal-like predicates**, inferred
from the domain: the fluents (the predicates some action's effect changes; the static ones,
``grabbable``, ``has_switch``, never change and are never goals). It is made of

* the facts a step made true on the objects it names (not side effects on other objects),
  that still hold at the end and did not hold at the start;
* minus the agent's relations that a later step with effects relied on (walking *to* the
  sofa in order to sit on it: a means, not an end); the states of the other objects stay;
* plus the agent's relations the last action without effects needed (watching needs facing
  the television, reading needs holding the book: the point of the activity a procedure ends
  with is the state it is done in; earlier ones, like looking at something, pass);
* plus, for an object a step switched (``open`` / ``closed``, ``on`` / ``off``: predicates
  that a domain action turns into each other), its other such states as they were and still
  are (a lamp switched on stays plugged in and a stereo closed); states made by inserted
  actions are means and do not count;
* the agent's position (facts made by actions with universal effects, i.e. movements) only
  when the procedure achieves nothing else, and then only the last movement's.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from ..domain.model import Domain
from ..domain.pddl.replay import Fact
from ..errors import LimitExceededError
from ..logic import Atom, Formula, dnf, to_text
from ..logic.formula import conjunction
from .procedure_simulation import Applied, Simulation, pddl_world
from .procedure_steps import Step, StepReader
from .reading import Anchor, Reading
from .text import SENTENCE_END, tokenize

#: A procedure is read as one when it has at least this many steps.
MIN_STEPS = 2


@dataclass
class ProcedureReading:
    """The steps read and simulated, the goal (``None``: no end state to ask for), the facts
    that make it with the step each comes from, and what the user should know."""

    steps: list[Applied] = field(default_factory=list)
    goal: Formula | None = None
    sources: dict[Fact, Step] = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)
    moves: bool = False  # the words move the agent about ("go to the kitchen")

    @property
    def effective(self) -> list[Applied]:
        """The steps simulated (neither repeats nor impossible ones)."""
        return [a for a in self.steps if a.how not in ("repeated", "skipped")]

    @property
    def effective_steps(self) -> int:
        return len(self.effective)

    @property
    def mostly_relaxed(self) -> bool:
        """More of the steps were relaxed (could not apply) than applied."""
        return sum(a.how == "relaxed" for a in self.steps) * 2 > self.effective_steps

    @property
    def carries(self) -> bool:
        """Does every step read as a walk name two things ("move the box to the floor")? Then
        it takes the first to the second: no walk is told."""
        walks = [a for a in self.steps if a.movement]
        return bool(walks) and all(len({args[0] for _, args in a.step.options if args}) > 1 for a in walks)

    @property
    def is_procedure(self) -> bool:
        return self.effective_steps >= MIN_STEPS and self.goal is not None


_FIRST_PERSON = {"i", "me", "my", "we", "our", "us"}


def read_procedure(instruction: str, domain: Domain) -> ProcedureReading | None:
    """The end state the instruction's steps lead to, or ``None`` when the domain has no PDDL
    actions to simulate."""
    world = pddl_world(domain)
    if world is None:
        return None
    simulation = Simulation(world, domain)
    reading = StepReader(domain, movements=simulation.movements).read(instruction)
    result = ProcedureReading(moves=reading.moves)
    for step in _heading_last(instruction, reading.steps):
        result.steps.append(simulation.apply(step))
    for applied in result.steps:
        if applied.how == "relaxed":
            result.warnings.append(f"step '{applied.step.text}' ({_call(applied)}) cannot apply; "
                                   "its effects were assumed")
        elif applied.how == "skipped" and not applied.call[1]:
            result.warnings.append(f"step '{applied.step.text}' names nothing its action can act on; skipped")
        elif applied.how == "skipped":
            result.warnings.append(f"step '{applied.step.text}' ({_call(applied)}) is impossible "
                                   "for these objects; skipped")
    result.warnings += [f"step '{text}' names nothing its action can act on; skipped" for text in reading.unread]
    facts = simulation.goal_facts(result.steps)
    if facts:
        names = {name.lower(): name for name in (*domain.objects, *domain.predicates)}
        result.sources = facts
        result.goal = conjunction([Atom(names.get(fact[0], fact[0]), tuple(names.get(a, a) for a in fact[1:]))
                                   for fact in facts])
    return result


def adopt_procedure(reading: Reading, domain: Domain) -> bool:
    """Make the end state of the instruction's procedure the reading's goal, when the
    instruction describes one (:data:`MIN_STEPS` steps or more, or one step where the words
    read as no request); True when it did."""
    procedure = read_procedure(reading.instruction, domain)
    if procedure is None or procedure.goal is None:
        return False
    extends = bool(reading.candidates) and _extends(procedure.goal, reading.candidates[0])
    if not procedure.is_procedure and (not procedure.effective_steps or (reading.candidates and not extends)):
        return False  # one step, and the words read as another request: the request stands
    narrated = _narrated(reading.instruction) or _heading(reading.instruction) is not None
    if not narrated and all(a.step.approach for a in procedure.effective):
        return False  # "sort the envelopes": words no action of the domain reads; going there is not asked
    if (reading.candidates and reading.complete and not extends and not narrated
            and (procedure.mostly_relaxed or not procedure.moves)):
        # requests the analysis reads whole, with no one telling what they do, and either no
        # way walked (no verb of the domain's movements) or steps that mostly cannot run from
        # the initial state ("clean the shelves, put the books in the box"): a list of
        # requests, kept as read
        return False
    if reading.candidates and not extends and not narrated and not procedure.moves \
            and _size(procedure.goal) < _size(reading.candidates[0]):
        # requests read in part, with no one telling what they do and no way walked, whose
        # steps end in less than the requests ask ("put the cups, the bowls and the spoons
        # from the cupboard near the sink"): the requests are kept as read
        return False
    if (reading.candidates and reading.complete and not narrated and procedure.carries
            and _extends(reading.candidates[0], procedure.goal)):
        # requests read whole, with no one telling what they do, of which the steps' end state
        # is a part ("move the box to the floor and put the lid on it": moving is no walk)
        return False
    reading.candidates = [procedure.goal]
    reading.induced = True  # inferred through the domain's actions, not asked for in so many words
    names = {name.lower(): name for name in (*domain.objects, *domain.predicates)}
    for fact, step in procedure.sources.items():
        atom = Atom(names.get(fact[0], fact[0]), tuple(names.get(a, a) for a in fact[1:]))
        anchor = Anchor(step.start, step.end, step.text)
        reading.asked[(atom, True)] = anchor
        reading.anchors[to_text(atom)] = anchor
        for arg in atom.args:
            reading.mentioned.setdefault(arg, anchor)
    steps = procedure.effective_steps
    plural = "s" if steps > 1 else ""
    reading.warnings = [f"read as a procedure of {steps} step{plural}: the goal is the state it ends in",
                        *procedure.warnings]
    return True


#: A first sentence of at most this many words, followed by more, is a heading.
HEADING_WORDS = 5


def _heading_last(instruction: str, steps: list[Step]) -> list[Step]:
    """The steps in the order they are done: a heading's ("Water the plants. I fill the can,
    walk to the pots and pour.") after the others, since it names what the steps lead to, the
    activity the procedure ends with (see :func:`_heading`)."""
    heading_end = _heading(instruction)
    if heading_end is None:
        return steps
    heading = [step for step in steps if step.start < heading_end]
    rest = [step for step in steps if step.start >= heading_end]
    return [*rest, *heading] if heading and rest else steps


#: Words a heading leaves out: it is written as a title ("Water plants"), not as a request
#: ("Water the plants, please") nor told by someone ("I water plants").
_NOT_IN_HEADINGS = _FIRST_PERSON | {"the", "a", "an", "this", "that", "it", "please", "you", "your"}


def _heading(instruction: str) -> int | None:
    """Where the instruction's heading ends (its first sentence written as a title, of at most
    :data:`HEADING_WORDS` words, with more after it), or ``None``."""
    tokens = tokenize(instruction)
    end = next((k for k, token in enumerate(tokens) if token.text in SENTENCE_END), None)
    if end is None or not 0 < end <= HEADING_WORDS or end == len(tokens) - 1:
        return None
    if any(token.text in _NOT_IN_HEADINGS for token in tokens[:end]):
        return None
    return tokens[end].start


def _extends(goal: Formula, request: Formula) -> bool:
    """Does the end state ask for everything the request asks for (and more: the lamp switched
    on also stays plugged in)?"""
    wanted = dnf(request)
    held = dnf(goal)
    return len(wanted) == 1 and len(held) == 1 and wanted[0] < held[0]


def _size(formula: Formula) -> int:
    """How many literals the first DNF term of ``formula`` has (0 when it is too large to expand)."""
    try:
        terms = dnf(formula)
    except LimitExceededError:
        return 0
    return len(terms[0]) if terms else 0


def _narrated(instruction: str) -> bool:
    """Told in the first person ("I walk to the sofa"): the speaker describes what they do."""
    return any(word in _FIRST_PERSON for word in re.findall(r"[a-z]+", instruction.lower()))


def _call(applied: Applied) -> str:
    name, args = applied.call
    return f"{name}({', '.join(args)})"
