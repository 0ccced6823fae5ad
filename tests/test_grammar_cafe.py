"""The goal grammar of the built-in café domain: it covers every goal of the café dataset."""

from __future__ import annotations

import random

import pytest

from conftest import cafe_goal_texts
from obtea.domain.cafe import load_cafe_domain
from obtea.intent.grammar import goal_grammar, goal_predicates, goal_rules
from obtea.logic import parse_goal
from optional import needs_embedded_model
from test_grammar import recognizer, sample

CAFE = load_cafe_domain()
RULES = goal_rules(CAFE)
ACCEPTS = recognizer(RULES)


@pytest.mark.parametrize("goal", cafe_goal_texts())
def test_every_dataset_goal_is_in_the_cafe_grammar(goal):
    assert ACCEPTS(" ".join(goal.split())), goal


def test_cafe_grammar_uses_goal_types_and_leaves_out_static_predicates():
    assert "MadeAt" not in goal_predicates(CAFE)
    assert ACCEPTS("Exists_Coffee") and not ACCEPTS("Exists_Chips")  # only makables can change
    assert ACCEPTS("RobotNear_Customer") and ACCEPTS("Holding_Nothing")  # union types
    assert ACCEPTS("IsClean_Table1") and not ACCEPTS("IsClean_Table2")
    assert not ACCEPTS("MadeAt_Coffee_CoffeeStation")


def test_random_cafe_goals_parse():
    rng = random.Random(7)
    for _ in range(300):
        parse_goal(sample(RULES, rng), CAFE.predicate_names())


def test_narrowed_cafe_grammar_is_much_smaller():
    full = goal_grammar(CAFE)
    narrowed = goal_grammar(CAFE, ["Coffee", "Table2"])
    assert len(narrowed) < len(full) / 3
    assert '"Coffee"' in narrowed and '"Chips"' not in narrowed


@needs_embedded_model
def test_llama_cpp_accepts_the_cafe_grammar():
    import llama_cpp

    from obtea.intent.backends.decoding import check_grammar
    from obtea.intent.backends.embedded import default_model_path

    vocab = llama_cpp.Llama(str(default_model_path()), vocab_only=True, verbose=False)
    check_grammar(vocab, goal_grammar(CAFE))
    check_grammar(vocab, goal_grammar(CAFE, style="paper"))
