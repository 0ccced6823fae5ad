"""Nothing the interpreter knows was copied from the test sentences: no lexicon phrase and no
object alias contains a run of four or more words of one of the paper's 100 instructions.

A phrase's literal words between ``{slots}`` are expanded over their ``a|b`` alternatives; every
run of four or more consecutive words is compared with the word 4-grams (and longer) of the
test sentences. Common short phrases ("turn on the", "hall light") are below the threshold;
what is left is wording particular to one test sentence.

The same holds for EAI's goal-interpretation development sets: no file under ``src/`` or
``tests/`` holds a run of six consecutive words of one of their task names, descriptions or
instructions (the test skips where the data folder is absent).
"""

from __future__ import annotations

import itertools
import json
import re
from pathlib import Path

import pytest

from obtea.bench.eai_bench import default_data_dir
from obtea.domain.cafe import load_cafe_domain
from obtea.intent.dataset import cafe_instructions

MIN_WORDS = 4
_WORD = re.compile(r"[a-z0-9]+")


def words(text: str) -> list[str]:
    """Lower-case words; apostrophes dropped ("don't" -> "dont"), punctuation ignored."""
    return _WORD.findall(text.lower().replace("’", "'").replace("'", ""))


def test_sentence_runs() -> set[tuple[str, ...]]:
    runs: set[tuple[str, ...]] = set()
    for item in cafe_instructions():
        sentence = words(item.instruction)
        for n in range(MIN_WORDS, len(sentence) + 1):
            runs.update(tuple(sentence[i:i + n]) for i in range(len(sentence) - n + 1))
    return runs


test_sentence_runs.__test__ = False  # a helper, not a test


def literal_runs(phrase: str) -> list[tuple[str, ...]]:
    """The word sequences a phrase can match between its slots, alternatives expanded."""
    runs: list[tuple[str, ...]] = []
    for part in re.split(r"\{[^}]*\}", phrase):
        positions = [[" ".join(words(alt)) for alt in token.split("|")] for token in part.split()]
        for combination in itertools.product(*positions):
            run = tuple(w for chunk in combination for w in chunk.split())
            if len(run) >= MIN_WORDS:
                runs.append(run)
    return runs


def leaks(phrases: list[str]) -> list[str]:
    forbidden = test_sentence_runs()
    found = []
    for phrase in phrases:
        for run in literal_runs(phrase):
            grams = {run[i:i + n] for n in range(MIN_WORDS, len(run) + 1) for i in range(len(run) - n + 1)}
            if grams & forbidden:
                found.append(f"{phrase!r}: {' '.join(max(grams & forbidden, key=len))!r}")
                break
    return found


def test_the_check_finds_a_copied_phrase():
    assert leaks(["bring {item} across the room|hall to {place}"]) == []
    assert leaks(["fetching my vacuum cup to the {place}"]) == [
        "'fetching my vacuum cup to the {place}': 'fetching my vacuum cup to the'"]
    assert leaks(["give {f} a good|thorough sweep"]) == []  # "a thorough sweep": three words only
    assert leaks(["{f} a thorough|quick sweep it looks"]) == ["'{f} a thorough|quick sweep it looks': "
                                                              "'a thorough sweep it looks'"]


def test_no_lexicon_phrase_or_alias_is_taken_from_a_test_sentence():
    domain = load_cafe_domain()
    phrases = list(domain.synonyms)
    for entry in domain.lexicon.values():
        phrases += [*entry.positive, *entry.negative]
    phrases += list(domain.related)
    assert leaks(phrases) == []


# EAI's goal-interpretation development sets: their wording stays out of the code and the tests,
# so that what the interpreter learns carries over to the held-out tasks.

EAI_WINDOW = 6
#: Files whose words are searched: everything textual under src/ and tests/.
SEARCHED_SUFFIXES = {".py", ".toml", ".json", ".jsonl", ".txt", ".md", ".pddl", ".gbnf", ".js", ".html"}
REPOSITORY = Path(__file__).resolve().parents[1]


def windows(text: str, size: int = EAI_WINDOW) -> set[tuple[str, ...]]:
    """Every run of ``size`` consecutive words of ``text``."""
    found = words(text)
    return {tuple(found[i:i + size]) for i in range(len(found) - size + 1)}


def eai_dev_texts(data: Path) -> list[str]:
    """The person's words of every EAI development task: VirtualHome's task names and
    descriptions, BEHAVIOR's instructions."""
    texts: list[str] = []
    for suite, fields in (("virtualhome", ("task", "description")), ("behavior", ("instruction",))):
        path = data / "goal_interpretation" / f"{suite}_dev.jsonl"
        for line in path.read_text(encoding="utf-8").splitlines():
            if line.strip():
                record = json.loads(line)
                texts += [record[name] for name in fields]
    return texts


def copied_windows(texts: list[str], files: list[Path]) -> list[str]:
    """``file: words`` for each file that holds a window of ``texts``."""
    forbidden = set().union(*(windows(text) for text in texts))
    found = []
    for path in files:
        shared = windows(path.read_text(encoding="utf-8", errors="replace")) & forbidden
        if shared:
            found.append(f"{path.name}: {' '.join(min(shared))!r}")
    return found


def test_the_eai_check_finds_a_copied_window(tmp_path):
    source = tmp_path / "phrases.py"
    source.write_text('PHRASES = ["# then I carry the ladder out to the shed"]\n')
    texts = ["First I carry the ladder out to the shed and lock it."]
    assert copied_windows(texts, [source]) == ["phrases.py: 'carry the ladder out to the'"]
    source.write_text('PHRASES = ["carry the ladder", "lock the shed"]\n')
    assert copied_windows(texts, [source]) == []


def test_no_eai_dev_wording_in_the_code_or_the_tests():
    data = default_data_dir()
    if data is None or not (data / "goal_interpretation" / "virtualhome_dev.jsonl").is_file():
        pytest.skip("the EAI development sets are not on this machine (give $OBTEA_EAI_DATA)")
    files = [path for folder in ("src", "tests") for path in sorted((REPOSITORY / folder).rglob("*"))
             if path.is_file() and path.suffix in SEARCHED_SUFFIXES and "__pycache__" not in path.parts]
    assert copied_windows(eai_dev_texts(data), files) == []
