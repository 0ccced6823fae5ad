"""The café domain of the paper, shipped as data (``obtea/data/cafe/cafe.toml``).

Two variants (:data:`CAFE_DOMAINS`): ``cafe``, the café with the reference implementation's
bugs fixed, and ``cafe-reference``, the reference's café exactly (``cafe_reference.toml``,
open-world literals, its quirks and initial state) to compare with the paper's numbers.

* :func:`load_cafe_domain` — the typed domain (objects, predicates, schemas, synonyms, init);
* :func:`cafe_task` — the ground task with the "human experience" costs or the paper's
  random costs;
* :func:`paper_cost_tasks` — the paper's random-cost protocol: ``lists`` action lists drawn
  in sequence from one seed, each with 1 to ``multiple_num + 1`` copies per action family;
"""

from __future__ import annotations

from functools import lru_cache
from importlib import resources

from ..errors import DomainError
from ..logic import Formula
from ..strips import Task
from .cafe_reference import reference_initial_state
from .costs import paper_cost_action_lists
from .goals import resolve_goal, true_static_goal_atoms
from .grounding import ground
from .model import Domain
from .native import parse_native

COST_SETS = ("human", "paper")
CAFE_DOMAINS = ("cafe", "cafe-reference")
_FILES = {"cafe": "cafe.toml", "cafe-reference": "cafe_reference.toml"}

# The paper's "cost set based on human experience" (REFERENCE §1.3): the schema costs of
# cafe.toml. Listed here so that code and tests can name them.
HUMAN_COSTS = {"Make": 2, "MoveTo": 10, "PickUp": 2, "PutDown": 100,
               "PutDown(Anything,Anywhere)": 0, "Clean": 1, "Turn": 1}


@lru_cache(maxsize=2)
def _cafe_text(name: str) -> str:
    return resources.files("obtea").joinpath("data", "cafe", _FILES[name]).read_text(encoding="utf-8")


def load_cafe_domain(name: str = "cafe") -> Domain:
    """The café domain ``name`` (a fresh object each call, so callers may change it)."""
    if name not in CAFE_DOMAINS:
        raise DomainError(f"unknown café domain {name!r}; choose one of {', '.join(CAFE_DOMAINS)}")
    domain = parse_native(_cafe_text(name), source=name)
    if name == "cafe-reference":
        domain.init = reference_initial_state(domain)
    return domain


@lru_cache(maxsize=2)
def _human_task(name: str = "cafe") -> Task:
    return ground(load_cafe_domain(name))


def cafe_task(
    costs: str = "human",
    goal: str | Formula | None = None,
    *,
    seed: int = 1,
    multiple_num: int = 0,
    domain_name: str = "cafe",
) -> Task:
    """The ground café task from the default initial state.

    ``costs="human"``: the paper's human-experience costs. ``costs="paper"``: the first action
    list of :func:`paper_cost_tasks` (``seed``, ``multiple_num``). ``goal`` is validated.
    ``domain_name`` is one of :data:`CAFE_DOMAINS`.
    """
    if costs not in COST_SETS:
        raise DomainError(f"unknown café cost set {costs!r}; choose one of {', '.join(COST_SETS)}")
    domain = load_cafe_domain(domain_name)
    formula = resolve_goal(domain, goal) if goal is not None else None
    if costs == "paper":
        task = paper_cost_tasks(seed=seed, lists=1, multiple_num=multiple_num, domain_name=domain_name)[0]
    else:
        base = _human_task(domain_name)
        task = base.with_actions(list(base.actions))
    task.goal = formula
    if formula is not None:  # goal atoms of static predicates that hold, hold forever
        task.init = task.init | {task.atoms.intern(name) for name in true_static_goal_atoms(domain, formula)}
    return task


def paper_cost_tasks(seed: int = 1, lists: int = 10, multiple_num: int = 5,
                     domain_name: str = "cafe") -> list[Task]:
    """The café tasks of the paper's random-cost protocol (REFERENCE §1.3, §2).

    ``random.seed(seed)`` once; then for each of ``lists`` action lists: for each action family
    in alphabetical order (Clean, Make, MoveTo, PickUp, PutDown, Turn) draw
    ``randint(1, multiple_num + 1)`` copies of each of its ground actions, named with the copy
    index appended (``MoveTo(Bar)0``); sort all by name and give each ``randint(1, 100)``.
    ``seed=1, lists=10, multiple_num=5`` are the paper's Table-3 settings.
    """
    base = _human_task(domain_name)
    return [base.with_actions(actions, name=f"{domain_name}-paper-{seed}-{k}")
            for k, actions in enumerate(paper_cost_action_lists(base, seed, lists, multiple_num))]
