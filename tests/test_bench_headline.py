"""``benchmarks/headline.py``: the documented headline figures, and how a re-run is compared."""

from __future__ import annotations

import importlib.util
import sys

import pytest

from conftest import ROOT


@pytest.fixture(scope="module")
def headline():
    spec = importlib.util.spec_from_file_location("headline", ROOT / "benchmarks" / "headline.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules["headline"] = module  # dataclasses look their module up while it loads
    try:
        spec.loader.exec_module(module)
        yield module
    finally:
        sys.modules.pop("headline", None)


def test_every_documented_figure_is_still_stated_by_its_file(headline):
    texts = {name: (ROOT / name).read_text(encoding="utf-8") for name in {f.doc for f in headline.DOCUMENTED}}
    missing = [f for f in headline.DOCUMENTED if f.text not in texts[f.doc]]
    assert not missing, [(f.setting, f.row, f.field, f.text, f.doc) for f in missing]


def test_every_figure_belongs_to_a_setting_that_can_be_re_run(headline):
    assert {f.setting for f in headline.DOCUMENTED} == set(headline.SETTINGS)


def test_a_changed_cost_is_flagged_and_a_time_is_given_as_median_range_and_ratio(headline):
    cost = headline.Figure("s", "easy", "obtea", "cost", 67.4, "README.md", "67.4")
    plan = headline.Figure("s", "easy", "obtea", "planning_seconds", 0.002, "README.md", "2 ms")
    runs = [{("easy", "obtea"): {"cost": 67.4, "planning_seconds": t}} for t in (0.003, 0.004, 0.010)]
    lines = headline.compare([cost, plan], runs)
    assert lines[0][-1] == "ok"
    assert lines[1][-2:] == ["4.00 ms (3.00 ms–10 ms)", "2.00×"]
    changed = [{("easy", "obtea"): {"cost": 70.0}}]
    assert headline.compare([cost], changed)[0][-2:] == ["70.0", "DIFFERS"]
    assert headline.compare([cost], [{}])[0][-1] == "MISSING"


def test_the_one_list_reference_cafe_gives_the_documented_costs_and_ticks(headline):
    run = headline.SETTINGS["cafe-reference-1"].run
    figures = [f for f in headline.DOCUMENTED if f.setting == "cafe-reference-1" and not f.timed]
    lines = headline.compare(figures, [run()])
    assert [line[-1] for line in lines] == ["ok"] * len(figures), lines
