"""PDDL inputs that used to give wrong answers or run unbounded: costs written with an
exponent, goals false in every state, and grounding past ``--time-limit``."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from obtea.cli.main import main

ROOT = Path(__file__).resolve().parent.parent
BLOCKS = ROOT / "examples" / "pddl" / "blocksworld"


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def _domain_costing(tmp_path: Path, cost: str) -> str:
    """The blocksworld domain with its cost-2 actions (stack, unstack) costing ``cost``."""
    text = (BLOCKS / "domain.pddl").read_text().replace("(increase (total-cost) 2)", f"(increase (total-cost) {cost})")
    path = tmp_path / "domain.pddl"
    path.write_text(text)
    return str(path)


@pytest.mark.parametrize(("written", "value"), [("1e2", 100), ("0.5e1", 5), ("2E1", 20)])
def test_a_cost_with_an_exponent_is_that_cost(capsys, tmp_path, written, value) -> None:
    domain = _domain_costing(tmp_path, written)
    code, out, err = run(capsys, "ground", "--domain", domain, "--problem", str(BLOCKS / "p01.pddl"))
    assert code == 0, err
    costs = sorted({action["cost"] for action in json.loads(out)["actions"]})
    plain = run(capsys, "ground", "--domain", str(BLOCKS / "domain.pddl"), "--problem", str(BLOCKS / "p01.pddl"))
    assert len(json.loads(out)["actions"]) == len(json.loads(plain[1])["actions"]) == 24
    assert costs == [1, value]
    code, out, _ = run(capsys, "plan", "--domain", domain, "--problem", str(BLOCKS / "p01.pddl"), "--json")
    assert code == 0 and json.loads(out)["plan"]


def test_a_cost_too_large_to_add_up_is_the_overflow_limit(capsys, tmp_path) -> None:
    code, _, err = run(capsys, "plan", "--domain", _domain_costing(tmp_path, "1e308"),
                       "--problem", str(BLOCKS / "p01.pddl"))
    assert code == 4 and "overflows" in err


def test_a_goal_false_in_every_state_is_unreachable(capsys, tmp_path) -> None:
    code, _, err = run(capsys, "plan", "--domain", str(BLOCKS / "domain.pddl"), "--problem", str(BLOCKS / "p01.pddl"),
                       "--goal", "(= a b)")
    assert code == 2 and "false in every state" in err
    problem = tmp_path / "p.pddl"
    problem.write_text("(define (problem e) (:domain blocksworld) (:objects a b - block)\n"
                       "  (:init (handempty) (ontable a) (ontable b) (clear a) (clear b))\n  (:goal (= a b)))")
    code, _, err = run(capsys, "plan", "--domain", str(BLOCKS / "domain.pddl"), "--problem", str(problem))
    assert code == 2 and f"{problem}:3:" in err


def test_a_goal_on_a_predicate_derived_only_from_itself_is_unreachable(capsys, tmp_path) -> None:
    domain = tmp_path / "cycle.pddl"
    domain.write_text("(define (domain cycle) (:requirements :strips :derived-predicates)\n"
                      "  (:predicates (p ?x) (d ?x) (q))\n  (:derived (d ?x) (d ?x))\n"
                      "  (:action a :parameters (?x) :precondition (p ?x) :effect (q)))")
    problem = tmp_path / "p.pddl"
    problem.write_text("(define (problem c) (:domain cycle) (:objects o) (:init (p o)) (:goal (d o)))")
    code, _, err = run(capsys, "plan", "--domain", str(domain), "--problem", str(problem))
    assert code == 2 and "false in every state" in err


def test_grounding_stops_at_the_time_limit(capsys, tmp_path) -> None:
    """20,000 objects: Fast Downward's parser alone takes several seconds on them."""
    names = " ".join(f"b{i}" for i in range(20_000))
    problem = tmp_path / "big.pddl"
    problem.write_text(f"(define (problem big) (:domain blocksworld) (:objects {names} - block)"
                       " (:init (handempty) (ontable b0) (clear b0)) (:goal (holding b0)))")
    code, out, err = run(capsys, "plan", "--domain", str(BLOCKS / "domain.pddl"), "--problem", str(problem),
                         "--time-limit", "0.5")
    assert code == 4 and out == ""
    assert "took more than --time-limit 0.5 s" in err and len(err.splitlines()) == 1
