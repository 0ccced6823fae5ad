"""Anchoring: does the instruction ask for every literal of a goal, with the right sign?

Whatever wrote the goal (the structure, the embedded model, a server), each literal of its
negation normal form must point at the words that ask for it (:class:`~.analysis.Anchor`):

* anchored when the analysis (:func:`obtea.intent.analysis.analyse`) read that very signed
  literal from the instruction;
* a **negation problem** when the instruction asks for the opposite sign ("do not turn on the
  hall light" read as ``Active(HallLight)``), or the literal is negative and no word of the
  instruction negates anything;
* an **anchor problem** ("nothing in the instruction asks for On(Water,Table1)") when it names
  an object the instruction does not mention, or a predicate no phrase of the instruction
  expresses.

A literal whose objects are all mentioned and whose predicate some phrase expresses is
accepted with the span of its objects: the structure may have missed a reading the model found.
The problems feed the reflective feedback like syntax and name errors
(:mod:`obtea.intent.feedback`).
"""

from __future__ import annotations

from ..logic import And, Atom, Formula, Not, Or, nnf, to_text
from .checker import Problem
from .reading import Anchor, Reading


def signed_literals(formula: Formula) -> list[tuple[Atom, bool]]:
    """The literals of ``formula``'s negation normal form, in order, without repeats."""
    found: list[tuple[Atom, bool]] = []

    def walk(node: Formula) -> None:
        if isinstance(node, Atom):
            found.append((node, True))
        elif isinstance(node, Not):
            found.append((node.operand, False))
        elif isinstance(node, (And, Or)):
            for part in node.operands:
                walk(part)

    walk(nnf(formula))
    return list(dict.fromkeys(found))


def anchor_goal(goal: Formula, reading: Reading) -> tuple[dict[str, Anchor], list[Problem]]:
    """Anchors of ``goal``'s literals (``to_text`` of the literal -> span) and the problems
    of the literals that have none."""
    anchors: dict[str, Anchor] = {}
    problems: list[Problem] = []
    for atom, positive in signed_literals(goal):
        literal = to_text(atom if positive else Not(atom))
        anchor = reading.asked.get((atom, positive))
        if anchor is not None:
            anchors[literal] = anchor
            continue
        opposite = reading.asked.get((atom, not positive))
        if opposite is not None:
            wanted = to_text(Not(atom) if positive else atom)
            problems.append(Problem(
                "negation", literal,
                f"the instruction asks for {wanted}, not {literal} ('{opposite.text}')", (wanted,)))
            continue
        missing = [arg for arg in atom.args if arg not in reading.mentioned]
        if missing:
            problems.append(Problem(
                "anchor", literal,
                f"nothing in the instruction asks for {literal} (it never mentions {', '.join(missing)})"))
            continue
        if atom.predicate not in reading.cued and atom.args:
            problems.append(Problem("anchor", literal, f"nothing in the instruction asks for {literal}"))
            continue
        if not positive and not reading.negations:
            problems.append(Problem(
                "negation", literal, f"no word of the instruction negates {to_text(atom)}", (to_text(atom),)))
            continue
        spans = [reading.mentioned[arg] for arg in atom.args]
        if spans:
            start, end = min(s.start for s in spans), max(s.end for s in spans)
            anchors[literal] = Anchor(start, end, reading.instruction[start:end])
    return anchors, problems
