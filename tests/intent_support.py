"""Shared pieces of the intent tests: a small café-like domain and a scripted backend."""

from __future__ import annotations

from pathlib import Path

from obtea.domain import load_domain
from obtea.domain.model import Domain, Parameter, Predicate
from obtea.intent.analysis import analyse
from obtea.intent.procedures import read_procedure
from obtea.logic import dnf, to_text


def placing_actions(*relations: str) -> str:
    """PDDL actions for a test domain: ``grasp``, and ``place_R`` for each two-place relation
    ``R`` (the held thing ends in relation ``R`` to the other argument and is let go)."""
    actions = ["  (:action grasp :parameters (?o - object) :precondition (not (holding ?o)) :effect (holding ?o))"]
    for relation in relations:
        actions.append(f"  (:action place_{relation} :parameters (?o - object ?p - object)\n"
                       f"     :precondition (holding ?o) :effect (and ({relation} ?o ?p) (not (holding ?o))))")
    return "\n".join(actions)


def pddl_domain(folder: Path, domain_text: str, problem_text: str) -> Domain:
    """A PDDL domain and problem written for a test, loaded as obtea loads them."""
    (folder / "domain.pddl").write_text(domain_text)
    (folder / "problem.pddl").write_text(problem_text)
    return load_domain(folder / "domain.pddl", folder / "problem.pddl")


def first_term_literals(instruction: str, domain: Domain) -> set[str]:
    """The literals of the first DNF term of the analysis's first reading."""
    reading = analyse(instruction, domain)
    assert reading.candidates, f"no reading for {instruction!r}"
    return {str(literal) for literal in next(iter(dnf(reading.candidates[0])))}


def procedure_goal(text: str, domain: Domain) -> str | None:
    """The goal a described procedure ends in, as text, or ``None`` when it gives none."""
    procedure = read_procedure(text, domain)
    return None if procedure is None or procedure.goal is None else to_text(procedure.goal)


def small_cafe() -> Domain:
    """A café with a few items and places, typed like the built-in one (hand-built for tests)."""
    types = {
        "object": None, "thing": "object", "item": "thing", "makable": "item", "place": "thing",
        "table": "place", "appliance": "object", "furnishing": "object", "control": "object",
    }
    objects = {
        "Coffee": "makable", "Water": "makable", "Dessert": "makable",
        "Chips": "item", "Yogurt": "item", "VacuumCup": "item", "NFCJuice": "item",
        "Bar": "place", "Bar2": "place", "WaterStation": "place", "CoffeeStation": "place",
        "Table1": "table", "Table2": "table", "Table3": "table",
        "AC": "appliance", "TubeLight": "appliance", "HallLight": "appliance",
        "Curtain": "furnishing", "ACTemperature": "control",
    }
    predicates = {
        "RobotNear": Predicate("RobotNear", (Parameter("x", "thing"),)),
        "On": Predicate("On", (Parameter("o", "item"), Parameter("p", "place"))),
        "Holding": Predicate("Holding", (Parameter("o", "item"),)),
        "Exists": Predicate("Exists", (Parameter("o", "makable"),)),
        "IsClean": Predicate("IsClean", (Parameter("f", "table"),)),
        "Active": Predicate("Active", (Parameter("a", "appliance"),)),
        "Closed": Predicate("Closed", (Parameter("f", "furnishing"),)),
        "Low": Predicate("Low", (Parameter("c", "control"),)),
    }
    synonyms = {"air conditioner": "AC", "crisps": "Chips", "juice": "NFCJuice"}
    return Domain("cafe", types, objects, predicates, synonyms=synonyms)


class ScriptedBackend:
    """Answers from a list, in order, and remembers every conversation and grammar it saw."""

    name = "scripted"

    def __init__(self, answers: list[str]):
        self.answers = list(answers)
        self.calls: list[tuple[list[dict], str | None]] = []

    def complete(self, messages: list[dict], grammar: str | None = None) -> str:
        self.calls.append(([dict(m) for m in messages], grammar))
        if not self.answers:
            raise AssertionError("the scripted backend ran out of answers")
        return self.answers.pop(0)
