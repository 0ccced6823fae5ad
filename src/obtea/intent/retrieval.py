"""Choosing demonstrations by similarity: TF-IDF vectors of instructions, cosine similarity.

A small TF-IDF in the usual form (as scikit-learn's default ``TfidfVectorizer``): lower-case
word tokens of two or more characters, term frequency times smoothed inverse document
frequency ``ln((1 + n) / (1 + df)) + 1`` fitted on the pool, vectors normalised to unit
length. The query's own text is never returned: a pool entry whose instruction is the query
(ignoring case and spacing) is skipped, so evaluating on a pool that holds the item cannot
leak its answer.
"""

from __future__ import annotations

import math
import re
from collections import Counter
from collections.abc import Sequence

from .dataset import Example

_TOKEN = re.compile(r"[a-z0-9]{2,}")


def tokens(text: str) -> list[str]:
    """The word tokens TF-IDF counts: lower-case runs of letters and digits, 2+ characters."""
    return _TOKEN.findall(text.lower())


def _normalised(text: str) -> str:
    return " ".join(text.lower().split())


class TfidfRetriever:
    """Finds the pool instructions most similar to a query instruction."""

    def __init__(self, pool: Sequence[Example]):
        self.pool = list(pool)
        counts = [Counter(tokens(example.instruction)) for example in self.pool]
        document_frequency = Counter(term for count in counts for term in count)
        n = len(self.pool)
        self.idf = {term: math.log((1 + n) / (1 + df)) + 1 for term, df in document_frequency.items()}
        self._vectors = [self._unit(count) for count in counts]

    def _unit(self, count: Counter) -> dict[str, float]:
        weights = {term: tf * self.idf[term] for term, tf in count.items() if term in self.idf}
        norm = math.sqrt(sum(w * w for w in weights.values()))
        return {term: w / norm for term, w in weights.items()} if norm else {}

    def similarities(self, query: str) -> list[float]:
        """Cosine similarity of the query to every pool entry, in pool order."""
        vector = self._unit(Counter(tokens(query)))
        return [sum(w * other.get(term, 0.0) for term, w in vector.items()) for other in self._vectors]

    def nearest(self, query: str, k: int) -> list[Example]:
        """The ``k`` most similar pool entries, most similar *last* (closest to the question).

        Ties keep pool order; the query itself is excluded.
        """
        if k <= 0:
            return []
        query_key = _normalised(query)
        scored = [
            (score, index)
            for index, score in enumerate(self.similarities(query))
            if _normalised(self.pool[index].instruction) != query_key
        ]
        scored.sort(key=lambda pair: (-pair[0], pair[1]))
        return [self.pool[index] for _, index in reversed(scored[:k])]
