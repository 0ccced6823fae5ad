"""The simulation behind :mod:`obtea.intent.procedures`: a procedure's steps applied to the
problem's initial state with the domain's own PDDL semantics
(:class:`obtea.domain.pddl.replay.PddlWorld`), each step applied, completed (actions inserted
for a false precondition, :data:`COMPLETION_DEPTH` levels deep), relaxed or skipped, and the
end state's facts on the goal-like predicates (the fluents) that make the goal.
"""

from __future__ import annotations

import itertools
import logging
from collections.abc import Iterable
from dataclasses import dataclass, field

from ..domain.model import Domain
from ..domain.pddl.replay import Fact, PddlWorld, ReplayError, SExpr, _show
from ..errors import ObteaError
from ..logic import Atom
from .procedure_steps import PARTICLES, Step, action_words, agents_by_type

log = logging.getLogger(__name__)

#: Levels of inserted actions that complete a step's precondition.
COMPLETION_DEPTH = 2


@dataclass
class Applied:
    """A step as simulated: how (``applied``, ``completed``, ``relaxed``, ``repeated``,
    ``skipped``), the reading taken (``call``: action and arguments), the facts its
    precondition relied on, the facts it added and deleted, the actions inserted before it."""

    step: Step
    how: str
    call: tuple[str, tuple[str, ...]] = ("", ())
    used: set[Fact] = field(default_factory=set)
    adds: set[Fact] = field(default_factory=set)
    deletes: set[Fact] = field(default_factory=set)
    inserted: list[str] = field(default_factory=list)
    purpose: bool = False  # an action without effects: the state it is done in is the point
    movement: bool = False  # an action with universal effects: it moves the agent
    stateless: bool = False  # relaxed, needing a mode its object has none of (see Simulation._stateless)



def pddl_world(domain: Domain) -> PddlWorld | None:
    """The domain's PDDL world with the problem's objects and initial state."""
    source = getattr(domain.pddl, "domain", None)
    if source is None or not domain.actions:
        return None
    objects = " ".join(f"{name} - {kind}" for name, kind in domain.objects.items())
    facts = []
    for text in domain.init:
        atom = Atom.from_text(text)
        facts.append(f"({' '.join((atom.predicate, *atom.args))})")
    problem = f"(define (problem procedure) (:domain {domain.name}) (:objects {objects}) (:init {' '.join(facts)}))"
    try:
        return PddlWorld(_show(source), problem)
    except (ReplayError, ObteaError, IndexError, ValueError) as err:
        log.info("no procedure simulation for %s: %s", domain.name, err)
        return None


class Simulation:
    """The state of the world along the steps, and the reading of the end state."""

    def __init__(self, world: PddlWorld, domain: Domain):
        self.world = world
        self.state: set[Fact] = set(world.init)
        self.start = frozenset(world.init)
        self.fluents = {fact[0] for action in world.actions.values()
                        for fact in _effect_atoms(action.effect)}
        self.agents = sorted({name.lower() for name in agents_by_type(domain).values()})
        self.done: set[tuple[str, tuple[str, ...]]] = set()
        self.made: set[Fact] = set()  # what the steps made true: completions do not undo it
        self.movements = {name for name, action in world.actions.items() if _has_forall(action.effect, conditional=True)}
        self.opposite: dict[str, set[str]] = {}
        for action in world.actions.values():  # a switch: needs Q, ends Q, makes P (closed -> open)
            adds, deletes = _plain_effects(action.effect)
            needed = set(_condition_atoms(action.precondition))
            for deleted in deletes:
                for added in adds:
                    if deleted in needed and added[0] != deleted[0] and added[1:] == deleted[1:]:
                        self.opposite.setdefault(added[0], set()).add(deleted[0])
                        self.opposite.setdefault(deleted[0], set()).add(added[0])
        self.positional = {fact[0] for action in world.actions.values() if _has_forall(action.effect)
                           for fact in _effect_atoms(action.effect)} - {
            fact[0] for action in world.actions.values() if not _has_forall(action.effect)
            for fact in _effect_atoms(action.effect)}

    # -- applying steps ------------------------------------------------------------------------
    def apply(self, step: Step) -> Applied:
        """Simulate the step with its first reading that applies or that inserted actions
        complete, else the first not ruled out by a fixed property (relaxed)."""
        options = [filled for name, args in step.options
                   if (filled := self._fill(name.lower(), tuple(None if a is None else a.lower() for a in args)))]
        if not options:
            return Applied(step, "skipped", call=(step.action.lower(), ()))
        if options[0] in self.done or (step.placing and self._there(*options[0])):
            return Applied(step, "repeated", call=options[0])
        if self._idle(*options[0]):  # "in" the dishwasher the plate is already in: placed on it
            changing = [filled for name, args in step.fallbacks
                        if (filled := self._fill(name.lower(), tuple(None if a is None else a.lower() for a in args)))
                        and filled[1] == options[0][1] and not self._idle(*filled)]
            options = changing[:1] + options
        for name, args in options:
            binding = self._binding(name, args)
            precondition = self.world.actions[name].precondition
            if self.world.holds(precondition, self.state, binding):
                return self._run(step, name, args, "applied", [])
            held = self._through_container(name, args)
            if held is not None:  # "drink the water": from the glass in hand it was poured into
                return self._run(step, name, held, "applied", [])
            if not self._possible(precondition, binding):
                continue
            before = set(self.state)
            inserted = self._complete(precondition, binding, COMPLETION_DEPTH)
            if self.world.holds(precondition, self.state, binding):
                return self._run(step, name, args, "completed", inserted)
            self.state = before
        for name, args in options:
            binding = self._binding(name, args)
            precondition = self.world.actions[name].precondition
            if self._possible(precondition, binding):
                applied = self._run(step, name, args, "relaxed", [])
                applied.stateless = self._stateless(precondition, binding)
                return applied
        return Applied(step, "skipped", call=options[0])  # a fixed property of the objects forbids it

    def _there(self, name: str, args: tuple[str, ...]) -> bool:
        """Is the agent already in the relation to the object the reading would put it in
        (on the sofa it lay down on, for "relax on the sofa")?"""
        adds: set[Fact] = set()
        self.world.effects(self.world.actions[name].effect, self.state, self._binding(name, args), adds, set())
        relations = [f for f in adds if len(f) == 3 and set(f[1:]) & set(self.agents)]
        return bool(relations) and all(f in self.state for f in relations)

    def _through_container(self, name: str, args: tuple[str, ...]) -> tuple[str, ...] | None:
        """For an activity (an action without effects) that cannot be done on a thing, the
        arguments with the thing replaced by what an earlier step put it in, where the activity
        can be done on that ("drink the water" poured into the glass one holds: drink from the
        glass)."""
        if not _empty(self.world.actions[name].effect):
            return None
        agents = set(self.agents)
        for index, arg in enumerate(args):
            if arg in agents:
                continue
            for fact in sorted(self.made & self.state):  # put there by a step, not by the scene
                if len(fact) == 3 and fact[1] == arg and fact[2] not in agents and fact[2] not in args:
                    changed = (*args[:index], fact[2], *args[index + 1 :])
                    if self.world.holds(self.world.actions[name].precondition, self.state, self._binding(name, changed)):
                        return changed
        return None

    def _idle(self, name: str, args: tuple[str, ...]) -> bool:
        """Does the reading act on the named objects but change nothing of them (putting a
        plate inside a dishwasher it is already inside of)?"""
        adds: set[Fact] = set()
        deletes: set[Fact] = set()
        self.world.effects(self.world.actions[name].effect, self.state, self._binding(name, args), adds, deletes)
        things, agents = set(args) - set(self.agents), set(self.agents)
        touched = [f for f in adds | deletes if set(f[1:]) & things and not set(f[1:]) & agents]
        return bool(touched) and all((f in self.state) == (f in adds) for f in touched)

    def _fill(self, name: str, args: tuple[str | None, ...]) -> tuple[str, tuple[str, ...]] | None:
        """The reading with its open arguments filled by the one object each that the action's
        fixed properties allow ("sit down": the one thing to sit on); ``None`` when there is
        not exactly one."""
        if None not in args:
            return name, args  # type: ignore[return-value]
        action = self.world.actions[name]
        open_at = [i for i, a in enumerate(args) if a is None]
        fits: list[tuple[str, ...]] = []
        for index in open_at:
            kinds = action.parameters[index][1]
            fits.append(tuple(o for o in self.world._objects(kinds) if o not in self.agents and o not in args))
        found = None
        for chosen in itertools.product(*fits):
            filled = list(args)
            for index, obj in zip(open_at, chosen):
                filled[index] = obj
            if len(set(chosen)) == len(chosen) and self._possible(action.precondition, self._binding(name, filled)):
                if found is not None:
                    return None  # several fit: the words did not say which
                found = tuple(filled)
        return None if found is None else (name, found)  # type: ignore[return-value]

    def _binding(self, name: str, args: tuple[str, ...]) -> dict[str, str]:
        return {param: value for (param, _), value in zip(self.world.actions[name].parameters, args)}

    def _run(self, step: Step, name: str, args: tuple[str, ...], how: str, inserted: list[str]) -> Applied:
        """Apply the chosen reading (its effects, whether or not its precondition holds)."""
        action = self.world.actions[name]
        binding = self._binding(name, args)
        applied = Applied(step, how, call=(name, args), inserted=inserted, purpose=_empty(action.effect),
                          movement=_has_forall(action.effect))
        applied.used = self._used(action.precondition, binding)
        if how == "relaxed" and applied.purpose:  # its point is the state it needs: assume it
            needed = self._assumed(action.precondition, binding)
            applied.used |= {fact for fact, positive in needed if positive}
            self.state |= {fact for fact, positive in needed if positive}
        self.world.effects(action.effect, self.state, binding, applied.adds, applied.deletes)
        applied.deletes |= {opposite for fact in applied.adds for opposite in self._opposites(fact)}
        self.state = (self.state - applied.deletes) | applied.adds
        self.made |= applied.adds
        self.made -= applied.deletes
        self.done.add((name, args))
        return applied

    def _opposites(self, fact: Fact) -> set[Fact]:
        """The facts ``fact`` excludes: where an action makes one predicate true and another
        false on the same arguments (``open`` / ``closed``), making the one true ends the other."""
        return {(other, *fact[1:]) for other in self.opposite.get(fact[0], ())}

    def _possible(self, precondition: SExpr | None, binding: dict[str, str]) -> bool:
        """Can the precondition ever hold: do its static literals (of predicates no action
        changes) hold, in some disjunct?"""
        def static(node: SExpr | None) -> bool:
            if node is None or isinstance(node, str) or not node:
                return True
            head = node[0]
            if head == "and":
                return all(static(part) for part in node[1:])
            if head == "or":
                return any(static(part) for part in node[1:])
            if head in _CONNECTIVES or node[0] in self.fluents:
                return True
            return self.world._ground(node, binding) in self.state

        return static(precondition)

    def _assumed(self, precondition: SExpr | None, binding: dict[str, str]) -> list[tuple[Fact, bool]]:
        """The literals a relaxed activity is assumed done in: of the cheapest disjuncts, the
        first whose missing facts some action of the domain would make from here (holding a
        glass in the hand grabbing fills first, not in whichever hand the domain lists first)."""
        if not (isinstance(precondition, list) and precondition and precondition[0] == "or"):
            return self._needs(precondition, binding) or []
        options = [o for o in (self._needs(part, binding) for part in precondition[1:]) if o is not None]
        if not options:
            return []
        cost = [sum((f in self.state) != positive for f, positive in o) for o in options]
        cheapest = [o for o, c in zip(options, cost) if c == min(cost)]
        for option in cheapest:
            if all(fact in self.state or self._producible(fact) for fact, positive in option if positive):
                return option
        return cheapest[0]

    def _producible(self, fact: Fact) -> bool:
        """Would some action, applied now on the fact's objects, add the fact?"""
        for action in self.world.actions.values():
            for binding in self._bindings(action, fact[1:]):
                adds: set[Fact] = set()
                self.world.effects(action.effect, self.state, binding, adds, set())
                if fact in adds:
                    return True
        return False

    def _stateless(self, precondition: SExpr | None, binding: dict[str, str]) -> bool:
        """Does the precondition need an object in a mode it has none of: a switched state
        (``closed`` for opening) where the initial state gives the object neither it nor any
        of its opposites (a book that is neither open nor closed is not opened in this domain)."""
        for fact, positive in self._needs(precondition, binding) or []:
            if positive and len(fact) == 2 and fact[0] in self.opposite and fact[1] not in self.agents:
                modes = {fact, *self._opposites(fact)}
                if not modes & self.start:
                    return True
        return False

    def _complete(self, precondition: SExpr | None, binding: dict[str, str], depth: int) -> list[str]:
        """Insert actions that make the precondition's false literals true (trying the
        disjuncts of an ``or`` from the one with the fewest false literals); their names."""
        if self.world.holds(precondition, self.state, binding) or not isinstance(precondition, list):
            return []
        head = precondition[0] if precondition else ""
        if head == "and":
            return [name for part in precondition[1:] for name in self._complete(part, binding, depth)]
        if head == "or":
            options = sorted(precondition[1:], key=lambda part: self._false_count(part, binding))
            for option in options:
                before = set(self.state)
                inserted = self._complete(option, binding, depth)
                if self.world.holds(option, self.state, binding):
                    return inserted
                self.state = before
            return []
        needed = self._needs(precondition, binding)
        inserted: list[str] = []
        for fact, positive in needed or []:
            if (fact in self.state) != positive:
                inserted += self._achieve(fact, positive, depth)
        return inserted

    def _false_count(self, formula: SExpr, binding: dict[str, str]) -> int:
        needed = self._needs(formula, binding)
        return 99 if needed is None else sum((fact in self.state) != positive for fact, positive in needed)

    def _achieve(self, fact: Fact, positive: bool, depth: int) -> list[str]:
        """Apply one action (completing its own precondition, ``depth`` levels) that makes
        ``fact`` true (or false) without undoing what an earlier step made; the actions applied."""
        if depth <= 0:
            return []
        for name, action in self.world.actions.items():
            for binding in self._bindings(action, fact[1:]):
                adds: set[Fact] = set()
                deletes: set[Fact] = set()
                self.world.effects(action.effect, self.state, binding, adds, deletes)
                undone = {f for f in deletes & self.made if f[0] not in self.positional}  # moving on is fine
                if fact not in (adds if positive else deletes) or undone:
                    continue
                before = set(self.state)
                inserted = []
                if not self.world.holds(action.precondition, self.state, binding):
                    inserted = self._complete(action.precondition, binding, depth - 1)
                    if not self.world.holds(action.precondition, self.state, binding):
                        self.state = before
                        continue
                adds, deletes = set(), set()
                self.world.effects(action.effect, self.state, binding, adds, deletes)
                self.state = (self.state - deletes) | adds
                args = [binding[param] for param, _ in action.parameters]
                if not _has_forall(action.effect):  # a later step saying it again repeats it (not a walk)
                    self.done.add((name, tuple(args)))
                return [*inserted, f"{name}({', '.join(args)})"]
        return []

    def _bindings(self, action, values: tuple[str, ...]) -> Iterable[dict[str, str]]:
        """Bindings of ``action``'s parameters: agents to the agent, the rest to ``values``."""
        others = [v for v in values if v not in self.agents]
        open_params = []
        binding: dict[str, str] = {}
        for param, kinds in action.parameters:
            agent = next((a for a in self.agents if self.world._has_type(a, kinds)), None)
            if agent is not None and not any(self.world._has_type(v, kinds) for v in others):
                binding[param] = agent
            else:
                open_params.append((param, kinds))
        if len(open_params) > len(others):
            return
        for chosen in itertools.permutations(others, len(open_params)):
            if all(self.world._has_type(v, kinds) for v, (_, kinds) in zip(chosen, open_params)):
                yield {**binding, **{param: v for v, (param, _) in zip(chosen, open_params)}}

    def _needs(self, formula: SExpr | None, binding: dict[str, str]) -> list[tuple[Fact, bool]] | None:
        """The literals that make ``formula`` true, for its cheapest disjunct in the current
        state (``None``: it has a quantifier or an implication, not completed)."""
        if formula is None or formula == [] or formula == ["and"]:
            return []
        if isinstance(formula, str):
            return [((formula,), True)]
        head, args = formula[0], formula[1:]
        if head == "and":
            parts = [self._needs(part, binding) for part in args]
            return None if any(p is None for p in parts) else [lit for p in parts for lit in p]  # type: ignore[union-attr]
        if head == "or":
            options = [o for o in (self._needs(part, binding) for part in args) if o is not None]
            if not options:
                return None
            return min(options, key=lambda o: sum((f in self.state) != positive for f, positive in o))
        if head == "not" and isinstance(args[0], list) and args[0] and args[0][0] not in _CONNECTIVES:
            return [(self.world._ground(args[0], binding), False)]
        if head in _CONNECTIVES:
            return None
        return [(self.world._ground(formula, binding), True)]

    def _used(self, formula: SExpr | None, binding: dict[str, str]) -> set[Fact]:
        """The positive atoms of ``formula`` that are true now (what the step relied on)."""
        found: set[Fact] = set()

        def walk(node: SExpr | None, positive: bool) -> None:
            if node is None or isinstance(node, str) or not node:
                return
            head = node[0]
            if head in ("and", "or"):
                for part in node[1:]:
                    walk(part, positive)
            elif head == "not":
                walk(node[1], not positive)
            elif head not in _CONNECTIVES and positive:
                fact = self.world._ground(node, binding)
                if fact in self.state:
                    found.add(fact)

        walk(formula, True)
        return found

    # -- the end state -------------------------------------------------------------------------
    def goal_facts(self, steps: list[Applied]) -> dict[Fact, Step]:
        """The goal's facts, each with the step it comes from (see the module docs)."""
        made: dict[Fact, int] = {}
        for index, applied in enumerate(steps):
            for fact in applied.deletes:
                made.pop(fact, None)
            named = set(applied.call[1])
            for fact in _named_effects(applied):
                if set(fact[1:]) <= named:
                    made[fact] = index
        kept: dict[Fact, Step] = {}
        moved: dict[Fact, int] = {}
        for fact, index in made.items():
            if fact not in self.state or fact in self.start or fact[0] not in self.fluents:
                continue
            if self._means(fact, index, steps) or self._preparation(fact, index, steps):
                continue
            if steps[index].movement:
                moved[fact] = index
                continue
            kept[fact] = steps[index].step
        purposes = [i for i, a in enumerate(steps) if a.purpose and a.how not in ("repeated", "skipped")]
        for index, applied in enumerate(steps):
            if purposes and index == purposes[-1]:  # the activity the procedure ends with
                for fact in sorted(applied.used):
                    if fact[0] not in self.fluents or fact not in self.state:
                        continue
                    if fact[0] in self.positional:  # "find the cat": where it was done, if nothing else
                        moved.setdefault(fact, index)
                    else:
                        kept.setdefault(fact, applied.step)
        how = {id(a.step): a.how for a in steps}
        for fact, step in list(kept.items()):
            if fact[0] not in self.opposite or len(fact) != 2 or how.get(id(step)) == "relaxed":
                continue  # (a relaxed switch says nothing of the states it needed)
            for mode in sorted(self.opposite):  # the switched object's other modes, as they were
                other = (mode, fact[1])
                if other[0] != fact[0] and other in self.state and other in self.start:
                    kept.setdefault(other, step)
        if not kept and moved:
            last = max(moved.values())
            kept = {fact: steps[index].step for fact, index in moved.items() if index == last}
        return dict(sorted(kept.items()))

    def _preparation(self, fact: Fact, index: int, steps: list[Applied]) -> bool:
        """A mode set on an object that had none of that kind (opening a book that is neither
        open nor closed) in order to do, later, an activity on it (reading it), or to undo
        what an earlier step set (turning the tap off again): not an end."""
        modes = {fact, *self._opposites(fact)}
        if len(modes) > 1 and not modes & self.start and any(modes & earlier.adds for earlier in steps[:index]):
            return True  # back to the mode it had before the earlier step (the tap turned on, then off)
        if not steps[index].stateless:
            return False
        return any(later.purpose and later.how != "skipped" and set(fact[1:]) <= set(later.call[1])
                   for later in steps[index + 1 :])

    def _means(self, fact: Fact, index: int, steps: list[Applied]) -> bool:
        """A relation of the agent that a later step with effects relied on, or a posture
        taken before acting on other things."""
        if not set(fact[1:]) & set(self.agents):
            return False
        if any(fact in later.used and not later.purpose for later in steps[index + 1 :]):
            return True
        # a posture (a step that changes the agent's own state: sitting, lying) taken for what
        # comes next with other things (sitting down to switch the computer on)
        if not any(len(made) == 2 and made[1] in self.agents for made in steps[index].adds):
            return False
        own = set(steps[index].call[1])
        return any(later.how != "skipped" and set(later.call[1]) - own - set(self.agents)
                   for later in steps[index + 1 :])


_CONNECTIVES = {"and", "or", "not", "imply", "exists", "forall", "when", "="}


def _named_effects(applied: Applied) -> set[Fact]:
    """The facts the step added, less the side effects its action's name does not speak of:
    where it made several facts on the same objects (``put_on``: ``obj_ontop`` and
    ``obj_next_to``), those whose predicate the name's words say ("on" for ``ontop``)."""
    said = set(action_words(applied.call[0])[1:])
    by_args: dict[tuple[str, ...], list[Fact]] = {}
    for fact in applied.adds:
        by_args.setdefault(fact[1:], []).append(fact)
    kept: set[Fact] = set()
    for facts in by_args.values():
        spoken = [f for f in facts if _speaks_of(said, f[0])]
        kept.update(spoken if len(facts) > 1 and spoken else facts)
    return kept


def _speaks_of(words: set[str], predicate: str) -> bool:
    """Do the action-name ``words`` name ``predicate`` ("on" names ``obj_ontop``, "inside"
    ``obj_inside``)?"""
    for part in action_words(predicate):
        if part in words or PARTICLES.get(part, frozenset()) & words:
            return True
    return False


def _effect_atoms(effect: SExpr | None) -> Iterable[tuple[str, ...]]:
    """Every atom an effect adds or deletes (as written, unground)."""
    if not isinstance(effect, list) or not effect:
        return
    head = effect[0]
    if head == "and":
        for part in effect[1:]:
            yield from _effect_atoms(part)
    elif head == "forall" or head == "when":
        yield from _effect_atoms(effect[2])
    elif head == "not":
        yield from _effect_atoms(effect[1])
    elif head not in ("increase", "decrease", "assign", "scale-up", "scale-down") and isinstance(head, str):
        yield tuple(str(part) for part in effect)


def _condition_atoms(condition: SExpr | None) -> Iterable[tuple[str, ...]]:
    """The atoms a condition asks to be true somewhere in its conjunctions and disjunctions."""
    if not isinstance(condition, list) or not condition:
        return
    if condition[0] in ("and", "or"):
        for part in condition[1:]:
            yield from _condition_atoms(part)
    elif condition[0] not in _CONNECTIVES:
        yield tuple(str(part) for part in condition)


def _plain_effects(effect: SExpr | None) -> tuple[list[tuple[str, ...]], list[tuple[str, ...]]]:
    """The unconditional atoms an effect adds and deletes (as written)."""
    adds: list[tuple[str, ...]] = []
    deletes: list[tuple[str, ...]] = []
    parts = effect[1:] if isinstance(effect, list) and effect and effect[0] == "and" else [effect]
    for part in parts:
        if not isinstance(part, list) or not part:
            continue
        if part[0] == "not" and isinstance(part[1], list):
            deletes.append(tuple(str(p) for p in part[1]))
        elif part[0] not in _CONNECTIVES and part[0] not in ("increase", "decrease", "assign"):
            adds.append(tuple(str(p) for p in part))
    return adds, deletes


def _empty(effect: SExpr | None) -> bool:
    return not any(True for _ in _effect_atoms(effect))


def _has_forall(effect: SExpr | None, conditional: bool = False) -> bool:
    """Does ``effect`` hold a universal effect (with ``conditional``: one whose parts depend on
    where things are, ``forall ... when``, as walking away from what is not near the goal; a
    grasp that lets go of every relation of the object it takes is no movement)?"""
    if not isinstance(effect, list) or not effect:
        return False
    if effect[0] == "forall":
        return not conditional or _has_when(effect)
    return effect[0] == "and" and any(_has_forall(part, conditional) for part in effect[1:])


def _has_when(effect: SExpr) -> bool:
    if not isinstance(effect, list) or not effect:
        return False
    return effect[0] == "when" or any(_has_when(part) for part in effect[1:])
