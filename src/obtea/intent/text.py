"""Words of an instruction with their character spans, normalised for matching.

Every later step (object mentions, lexicon phrases, clause analysis, anchoring) works on the
:class:`Token` list of :func:`tokenize`, so every literal it produces can point back at the
characters of the instruction that ask for it. Normalisation is deliberately plain English:

* lower case; contractions expanded ("don't" -> "do not", "isn't" -> "is not", "I'd" -> "i
  would", "it's" -> "it is"), each part keeping the span of the whole contraction;
* numbers as digits ("one", "first", "1st" -> "1");
* ``form`` is a crude stem used to compare words ("bringing", "brings" -> "bring";
  "curtains" -> "curtain"; "cleaned" -> "clean").
"""

from __future__ import annotations

import re
from dataclasses import dataclass

NUMBER_WORDS = {
    "zero": 0, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7,
    "eight": 8, "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "thirteen": 13,
    "fourteen": 14, "fifteen": 15, "sixteen": 16, "seventeen": 17, "eighteen": 18,
    "nineteen": 19, "twenty": 20,
}
ORDINAL_WORDS = {
    "first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6, "seventh": 7,
    "eighth": 8, "ninth": 9, "tenth": 10, "eleventh": 11, "twelfth": 12,
}
_CONTRACTIONS = {
    "don't": "do not", "doesn't": "does not", "didn't": "did not", "isn't": "is not",
    "aren't": "are not", "wasn't": "was not", "weren't": "were not", "won't": "will not",
    "wouldn't": "would not", "can't": "can not", "cannot": "can not", "couldn't": "could not",
    "shouldn't": "should not", "mustn't": "must not", "haven't": "have not", "hasn't": "has not",
    "let's": "let us", "it's": "it is", "that's": "that is", "there's": "there is",
    "here's": "here is", "what's": "what is", "i'm": "i am", "you're": "you are",
    "we're": "we are", "they're": "they are", "i've": "i have", "we've": "we have",
    "i'll": "i will", "you'll": "you will", "we'll": "we will", "i'd": "i would",
    "you'd": "you would", "we'd": "we would", "it'd": "it would",
}
_WORD = re.compile(r"[A-Za-z]+(?:['’][A-Za-z]+)?|\d+(?:st|nd|rd|th)?|[.,;:!?()]")
_ORDINAL_DIGITS = re.compile(r"^(\d+)(?:st|nd|rd|th)$")
#: Punctuation that ends a sentence (a clause boundary the analysis never crosses).
SENTENCE_END = {".", "!", "?", ";"}


@dataclass(frozen=True)
class Token:
    """One normalised word: ``text`` (lower case, numbers as digits), ``form`` (its stem for
    comparisons) and ``start``/``end`` (its characters in the instruction)."""

    text: str
    form: str
    start: int
    end: int

    @property
    def is_punct(self) -> bool:
        return not self.text[0].isalnum()


def singular(word: str) -> str:
    """A crude singular: enough for "curtains", "candies", "glasses", "boxes"."""
    if len(word) <= 3 or word.isdigit():
        return word
    if word.endswith("ies") and len(word) > 4:
        return word[:-3] + "y"
    if word.endswith(("sses", "shes", "ches", "xes", "zes")):
        return word[:-2]
    if word.endswith("s") and not word.endswith(("ss", "us", "is")):
        return word[:-1]
    return word


#: Irregular verb forms and their base form ("drawn back" compares with "draw back").
IRREGULAR = {
    "brought": "bring", "taken": "take", "took": "take", "left": "leave", "kept": "keep",
    "held": "hold", "made": "make", "done": "do", "did": "do", "swept": "sweep", "drawn": "draw",
    "drew": "draw", "thrown": "throw", "threw": "throw", "gone": "go", "went": "go", "given": "give",
    "gave": "give", "got": "get", "gotten": "get", "sent": "send", "lit": "light", "shut": "shut",
    "set": "set", "put": "put", "brewed": "brew", "came": "come", "stood": "stand", "wiped": "wipe",
    "mopped": "mop", "ran": "run", "caught": "catch", "fed": "feed", "laid": "lay", "hung": "hang",
    "washed": "wash", "dried": "dry", "carried": "carry", "emptied": "empty", "tidied": "tidy",
}


def stem(word: str) -> str:
    """Compare words by this: plural and verb endings removed ("bringing" -> "bring",
    "closed" -> "clos", "close" -> "clos", "cleaned" -> "clean", "switches" -> "switch",
    "brought" -> "bring")."""
    word = IRREGULAR.get(word, word)
    if word.isdigit() or len(word) <= 3:
        return word
    base = singular(word)
    for suffix in ("ing", "ed"):
        if base.endswith(suffix) and len(base) - len(suffix) >= 3:
            base = base[: -len(suffix)]
            if len(base) > 3 and base[-1] == base[-2] and base[-1] not in "ls":  # "stopped"
                base = base[:-1]
            break
    if base.endswith("e") and len(base) > 3:
        base = base[:-1]
    return base


def normal_word(raw: str) -> str:
    """A word as the analysis reads it: lower case, numbers as digits."""
    word = raw.lower()
    ordinal = _ORDINAL_DIGITS.match(word)
    if ordinal:
        return ordinal.group(1)
    if word in NUMBER_WORDS:
        return str(NUMBER_WORDS[word])
    if word in ORDINAL_WORDS:
        return str(ORDINAL_WORDS[word])
    return word


def tokenize(text: str) -> list[Token]:
    """The normalised tokens of ``text`` with their character spans."""
    tokens: list[Token] = []
    for match in _WORD.finditer(text):
        raw = match.group().replace("’", "'")
        lowered = raw.lower()
        expansion = _CONTRACTIONS.get(lowered)
        if expansion is None and lowered.endswith("'s"):  # "the chef's" -> "the chef"
            expansion = lowered[:-2]
        if expansion is None and lowered.endswith("n't"):
            expansion = f"{lowered[:-3]} not"
        parts = expansion.split() if expansion else [lowered]
        for part in parts:
            word = normal_word(part.replace("'", ""))
            tokens.append(Token(word, stem(word), match.start(), match.end()))
    return tokens


def span_text(text: str, tokens: list[Token], first: int, last: int) -> str:
    """The instruction's characters from token ``first`` to token ``last`` (inclusive)."""
    return text[tokens[first].start : tokens[last].end]
