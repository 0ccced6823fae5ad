"""Grounding on the café dataset: the goal's objects are among the few candidates.

Recall is the fraction of the 100 instructions whose goal objects all lie among the candidates
(or, for the grammar, among the objects the narrowed grammar offers, which keeps a whole type
when none of its objects was named). The thresholds are a little under the measured values
(0.95 / 0.97 / 4.9 candidates of 85) so a regression fails.
"""

from __future__ import annotations

import re

from conftest import cafe_dataset_dir
from obtea.domain.cafe import load_cafe_domain
from obtea.intent.grammar import goal_parameter_types, type_domains
from obtea.intent.object_resolution import candidate_objects
from obtea.logic import atoms, parse_goal


def pairs() -> list[tuple[str, str]]:
    found = []
    for level in ("easy", "medium", "hard"):
        text = (cafe_dataset_dir() / f"{level}_instr_goal.txt").read_text(encoding="utf-8")
        found += re.findall(r"^Instruction:\s*(.+?)\s*\nGoal:\s*(.+?)\s*$", text, re.MULTILINE)
    return [(instruction.strip('"'), goal) for instruction, goal in found]


def measure(domain):
    hits = grammar_hits = size = 0
    data = pairs()
    for instruction, goal_text in data:
        goal = parse_goal(goal_text, domain.predicate_names())
        candidates = candidate_objects(instruction, domain)
        offered = type_domains(domain, candidates or None)
        hits += {a for atom in atoms(goal) for a in atom.args} <= set(candidates or domain.objects)
        grammar_hits += all(
            all(arg in offered[kind] for arg, kind in zip(atom.args, goal_parameter_types(domain, atom.predicate)))
            for atom in atoms(goal)
        )
        size += len(candidates or domain.objects)
    return hits / len(data), grammar_hits / len(data), size / len(data), len(data)


def test_recall_and_size_on_the_cafe_dataset():
    recall, grammar_recall, mean_size, count = measure(load_cafe_domain())
    assert count == 100
    assert recall >= 0.93 and grammar_recall >= 0.95
    assert mean_size <= 6


def test_names_alone_still_find_most_objects():
    domain = load_cafe_domain()
    domain.synonyms = {}
    recall, grammar_recall, mean_size, _ = measure(domain)
    assert recall >= 0.8 and grammar_recall >= 0.88
    assert mean_size <= 8
