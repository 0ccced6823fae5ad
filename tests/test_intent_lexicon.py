"""The intent lexicon: its format in native domains and lexicon files, phrases derived from
PDDL names, anchoring problems in the feedback, and the confirmation before planning."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from intent_support import ScriptedBackend
from obtea.cli.main import main
from obtea.domain import load_domain, parse_native
from obtea.domain.native import read_lexicon
from obtea.errors import DomainError
from obtea.intent.analysis import analyse
from obtea.intent.anchoring import anchor_goal
from obtea.intent.interpreter import Pipeline, interpret
from obtea.logic import equivalent, parse_goal, to_text

DATA = Path(__file__).parent / "data" / "intent"
KITCHEN = ["--domain", str(DATA / "kitchen-domain.pddl"), "--problem", str(DATA / "kitchen-problem.pddl")]

LAMPS = """\
name = "lamps"
[types]
lamp = "object"
[objects]
lamp = ["DeskLamp", "FloorLamp"]
[predicates]
Lit = ["?l - lamp"]
[[actions]]
name = "Light"
parameters = ["?l - lamp"]
add = ["Lit(?l)"]
[[actions]]
name = "Douse"
parameters = ["?l - lamp"]
del = ["Lit(?l)"]
[synonyms]
"reading lamp" = "DeskLamp"
[lexicon.Lit]
says = ["brighten {l}", "{lamp} glows", "gloomy {l=DeskLamp|FloorLamp}"]
negated = ["snuff {lamp}", "kill {l}"]
[related]
"candle" = "FloorLamp"
"""


def goal_of(instruction: str, domain) -> str:
    reading = analyse(instruction, domain)
    assert reading.candidates, reading.warnings
    return to_text(reading.candidates[0])


def test_lexicon_phrases_with_slots_by_name_type_and_defaults():
    lamps = parse_native(LAMPS, source="lamps.toml")
    assert lamps.lexicon["Lit"].negative == ("snuff {lamp}", "kill {l}")
    assert goal_of("brighten the reading lamp", lamps) == "Lit(DeskLamp)"
    assert goal_of("make sure the floor lamp glows", lamps) == "Lit(FloorLamp)"
    assert goal_of("please snuff the reading lamp", lamps) == "~Lit(DeskLamp)"
    assert goal_of("do not kill the floor lamp", lamps) == "Lit(FloorLamp)"
    assert goal_of("it is gloomy", lamps) == "Lit(DeskLamp) | Lit(FloorLamp)"
    reading = analyse("brighten the candle", lamps)
    assert reading.ungrounded == [{"word": "candle", "closest": ["FloorLamp"]}]


@pytest.mark.parametrize("replace, message", [
    ('[lexicon.Lit]', '[lexicon.Glow]'),
    ('"brighten {l}"', '"brighten {colour}"'),
    ('{l=DeskLamp|FloorLamp}', '{l=DeskLamp|Candle}'),
    ('negated = ["snuff {lamp}", "kill {l}"]', 'negated = "snuff"'),
])
def test_lexicon_errors_name_the_file_and_line(replace, message):
    with pytest.raises(DomainError) as caught:
        parse_native(LAMPS.replace(replace, message), source="lamps.toml")
    text = str(caught.value)
    assert text.startswith("lamps.toml:") and text.split(":")[1].isdigit()


def test_a_lexicon_file_adds_words_to_a_pddl_domain(tmp_path, capsys):
    lexicon = tmp_path / "kitchen-words.toml"
    lexicon.write_text('[synonyms]\n"larder" = "pantry"\n[lexicon.holding]\nsays = ["cradle {item}"]\n')
    domain = read_lexicon(lexicon, load_domain(KITCHEN[1], KITCHEN[3]))
    assert goal_of("cradle the bread", domain) == "holding(bread)"
    assert goal_of("put the milk in the larder", domain) == "at(milk,pantry)"
    code = main(["interpret", "cradle the cereal box", *KITCHEN, "--lexicon", str(lexicon), "--json"])
    assert code == 0 and json.loads(capsys.readouterr().out)["goal"] == "holding(cereal-box)"
    bad = tmp_path / "bad.toml"
    bad.write_text('[lexicon.holding]\nsays = ["cradle {colour}"]\n')
    assert main(["interpret", "cradle the bread", *KITCHEN, "--lexicon", str(bad)]) == 1
    assert capsys.readouterr().err.startswith(f"error: {bad}:2:")


@pytest.mark.parametrize("instruction, goal", [
    ("bring the milk to the kitchen and close the pantry door", "at(milk,kitchen) & ~open(pantry-door)"),
    ("switch off the light and open the back door", "~light-on(ceiling-light) & open(back-door)"),
    ("shut the doors", "~open(pantry-door) & ~open(back-door)"),
    ("go to the dining room", "robot-at(dining-room)"),
    ("turn the ceiling light on but leave the back door closed",
     "light-on(ceiling-light) & ~open(back-door)"),
])
def test_phrases_derived_from_pddl_names(instruction, goal):
    domain = load_domain(KITCHEN[1], KITCHEN[3])
    assert equivalent(parse_goal(goal_of(instruction, domain)), parse_goal(goal))


CAFE = load_domain("cafe")


def test_an_unanchored_literal_is_a_checker_error_in_the_feedback():
    reading = analyse("Bring me a coffee at table one", CAFE)
    anchors, problems = anchor_goal(parse_goal("On(Coffee,Table1) | On(Water,Table1)"), reading)
    assert "On(Coffee,Table1)" in anchors
    assert [p.kind for p in problems] == ["anchor"]
    assert problems[0].message.startswith("nothing in the instruction asks for On(Water,Table1)")
    backend = ScriptedBackend(["On_Coffee_Table1 | On_Water_Table1", "On_Coffee_Table1"])
    result = interpret("Bring me a coffee at table one", CAFE, backend, grammar=False, pipeline="llm")
    assert result.goal == parse_goal("On(Coffee,Table1)")
    feedback = result.attempts[0].feedback
    assert "nothing in the instruction asks for On(Water,Table1)" in feedback


def test_a_flipped_negation_is_a_checker_error():
    instruction = "Clean the floor but do not turn on the hall light"
    backend = ScriptedBackend(["Active_HallLight & IsClean_Floor", "~Active_HallLight & IsClean_Floor"])
    result = interpret(instruction, CAFE, backend, grammar=False, pipeline=Pipeline.LLM)
    first = result.attempts[0]
    assert [p.kind for p in first.problems] == ["negation"]
    assert "asks for ~Active(HallLight), not Active(HallLight)" in first.problems[0].message
    assert result.goal == parse_goal("~Active(HallLight) & IsClean(Floor)")
    reading = analyse("Turn on the AC", CAFE)
    _, problems = anchor_goal(parse_goal("Active(AC) & ~Closed(Curtain)"), reading)
    assert [p.kind for p in problems] == ["anchor"]


def test_the_structure_answers_without_the_model_and_ranks_ambiguity():
    class Ranking(ScriptedBackend):
        def score(self, messages, answers):
            self.scored = answers
            return [-5.0 if "CoffeeStation" in a else -9.0 for a in answers]

    backend = Ranking([])
    result = interpret("Bring me a coffee at table one", CAFE, backend)
    assert result.source == "structure" and result.confidence >= 0.6 and backend.calls == []
    assert result.anchors["On(Coffee,Table1)"].text == "Bring me a coffee at table one"
    ranked = interpret("Please put the chips at the station", CAFE, backend)
    assert ranked.source == "ranked" and to_text(ranked.goal) == "On(Chips,CoffeeStation)"
    assert backend.scored == ["On_Chips_WaterStation", "On_Chips_CoffeeStation"] and ranked.confidence > 0.5
    # the tube light is on already: "the light" to switch on is the hall light, no ranking needed
    settled = interpret("Please switch on the light", CAFE, backend)
    assert settled.source == "structure" and to_text(settled.goal) == "Active(HallLight)"
    many = interpret("Please put the newspaper on the table", CAFE, backend)  # nine tables: ask
    assert many.source == "structure" and many.needs_confirmation
    only = interpret("Please put the newspaper on the table", CAFE, backend, pipeline="structure")
    assert only.source == "structure" and only.needs_confirmation


def run(capsys, *argv):
    code = main(list(argv))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_solve_says_the_goal_in_words_before_the_tree(capsys):
    code, out, _ = run(capsys, "Bring me a coffee at table one")
    assert code == 0
    lines = out.splitlines()
    assert lines[1] == "goal: On(Coffee,Table1)" and lines[2] == "meaning: Coffee stands on Table1"
    assert "behavior tree:" in out


def test_an_unknown_noun_is_no_silent_plan(capsys):
    code, out, err = run(capsys, "I'd like a cappuccino at table three")
    assert code == 1 and "behavior tree" not in out
    assert "no object 'cappuccino' in the domain; closest: Coffee" in err


def test_an_uncertain_reading_asks_first_or_stops_without_a_terminal(capsys, monkeypatch):
    instruction = "Please put the newspaper on the table"
    code, out, err = run(capsys, instruction, "--pipeline", "structure")
    assert code == 1 and "behavior tree" not in out
    assert "not planning an uncertain reading" in err and "--yes" in err
    code, out, _ = run(capsys, instruction, "--pipeline", "structure", "--yes")
    assert code == 0 and "behavior tree:" in out

    class Terminal:
        def __init__(self, stream):
            self.stream = stream

        def isatty(self):
            return True

        def __getattr__(self, name):
            return getattr(self.stream, name)

    monkeypatch.setattr("sys.stdin", Terminal(__import__("sys").stdin))
    monkeypatch.setattr("sys.stdout", Terminal(__import__("sys").stdout))
    monkeypatch.setattr("builtins.input", lambda prompt: "n")
    code, out, err = run(capsys, instruction, "--pipeline", "structure")
    assert code == 1 and "uncertain:" in out and "not confirmed" in err
    monkeypatch.setattr("builtins.input", lambda prompt: "y")
    code, out, _ = run(capsys, instruction, "--pipeline", "structure")
    assert code == 0 and "behavior tree:" in out


def test_interpret_json_reports_anchors_confidence_ungrounded_warnings(capsys):
    code, out, _ = run(capsys, "interpret", "Clean the floor but do not turn on the hall light", "--json")
    data = json.loads(out)
    assert code == 0 and {"anchors", "confidence", "ungrounded", "warnings"} <= set(data)
    assert data["anchors"]["~Active(HallLight)"]["text"] == "do not turn on the hall light"
    assert data["confidence"] >= 0.6 and data["ungrounded"] == [] and data["warnings"] == []
