"""``obtea domain show D --lexicon``: the words the intent stage reads for a domain, written
out as a lexicon file that a user can correct and pass back with ``--lexicon``."""

from __future__ import annotations

from pathlib import Path

import tomllib

from obtea.cli.main import main

HOSPITAL = Path(__file__).resolve().parents[1] / "examples" / "pddl" / "hospital"
DOMAIN = ["--domain", str(HOSPITAL / "domain.pddl"), "--problem", str(HOSPITAL / "p01.pddl")]


def _lexicon(capsys) -> str:
    assert main(["domain", "show", str(HOSPITAL / "domain.pddl"), "--problem", str(HOSPITAL / "p01.pddl"),
                 "--lexicon"]) == 0
    return capsys.readouterr().out


def _goal(capsys, instruction: str, *extra: str) -> str:
    assert main(["interpret", instruction, *DOMAIN, "--pipeline", "structure", *extra]) == 0
    return capsys.readouterr().out.splitlines()[0]


def test_the_induced_words_are_written_as_a_lexicon_file(capsys):
    tables = tomllib.loads(_lexicon(capsys))["lexicon"]
    assert {"at", "robot-at", "open"} <= set(tables)
    assert any("{o}" in phrase and "{r}" in phrase for phrase in tables["at"]["says"])  # at(?o - item, ?r - room)
    assert all(set(entry) == {"says", "negated"} for entry in tables.values())


def test_the_file_read_back_reads_as_before_and_a_corrected_phrase_is_heard(capsys, tmp_path):
    text = _lexicon(capsys)
    words = tmp_path / "words.toml"
    words.write_text(text)
    request = "Bring the medicine to ward A"
    assert _goal(capsys, request) == _goal(capsys, request, "--lexicon", str(words)) == "goal: at(medicine,ward-a)"
    tables = tomllib.loads(text)
    tables["lexicon"]["at"]["says"].append("stow {o} away in {r}")
    words.write_text("\n".join(f'[lexicon."{name}"]\nsays = {entry["says"]!r}\nnegated = {entry["negated"]!r}'
                               .replace("'", '"') for name, entry in tables["lexicon"].items()) + "\n")
    assert _goal(capsys, "Stow the linen away in ward B", "--lexicon", str(words)) == "goal: at(linen,ward-b)"


def test_lexicon_output_is_not_json(capsys):
    assert main(["domain", "show", "cafe", "--lexicon", "--json"]) == 1
    assert "--lexicon prints a TOML lexicon file" in capsys.readouterr().err
