"""Nothing the interpreter knows was copied from the test sentences: no lexicon phrase and no
object alias contains a run of four or more words of one of the paper's 100 instructions.

A phrase's literal words between ``{slots}`` are expanded over their ``a|b`` alternatives; every
run of four or more consecutive words is compared with the word 4-grams (and longer) of the
test sentences. Common short phrases ("turn on the", "hall light") are below the threshold;
what is left is wording particular to one test sentence.
"""

from __future__ import annotations

import itertools
import re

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
