"""Greedy (or top-k sampled) decoding of one line with llama.cpp, optionally under a grammar.

llama-cpp-python applies a grammar to the whole vocabulary at every step; with Gemma 3's
262,144 tokens that costs about 0.4 s per generated token on one core, far more than the model.
This decoder asks the grammar only about the most likely candidates first (64, then 4,096,
then all), which gives exactly the token plain grammar-constrained greedy decoding gives: when
some of the top candidates are allowed, no allowed token outside them can score higher.

It also keeps llama-cpp-python's prompt cache: the tokens shared with the previous prompt stay
evaluated and only the new suffix is decoded.
"""

from __future__ import annotations

import ctypes
from typing import Any

import numpy as np

from ...errors import BackendError

CANDIDATE_STEPS = (64, 4096)  # candidates shown to the grammar before the whole vocabulary
_TOKEN_DATA = np.dtype([("id", "<i4"), ("logit", "<f4"), ("p", "<f4")], align=True)


def _capi():
    from llama_cpp import llama_cpp as capi

    return capi


class GrammarFilter:
    """llama.cpp's grammar sampler, used to mask candidate tokens and track accepted ones."""

    def __init__(self, llama: Any, grammar: str):
        self._capi = _capi()
        self._sampler = self._capi.llama_sampler_init_grammar(
            llama._model.vocab, grammar.encode("utf-8"), b"root"
        )
        if not self._sampler:
            raise BackendError("llama.cpp rejected the GBNF grammar (its parser printed the reason above)")

    def allowed(self, candidates: np.ndarray, logits: np.ndarray) -> np.ndarray:
        """A boolean mask: which of ``candidates`` (token ids) the grammar allows next."""
        data = np.zeros(len(candidates), dtype=_TOKEN_DATA)
        data["id"] = candidates
        data["logit"] = logits[candidates]
        array = self._capi.llama_token_data_array(
            data=data.ctypes.data_as(ctypes.POINTER(self._capi.llama_token_data)),
            size=len(candidates),
            selected=-1,
            sorted=False,
        )
        self._capi.llama_sampler_apply(self._sampler, ctypes.byref(array))
        return np.isfinite(data["logit"])

    def accept(self, token: int) -> None:
        self._capi.llama_sampler_accept(self._sampler, token)

    def close(self) -> None:
        if self._sampler:
            self._capi.llama_sampler_free(self._sampler)
            self._sampler = None


def check_grammar(llama: Any, grammar: str) -> None:
    """Raise :class:`BackendError` unless llama.cpp's GBNF parser accepts ``grammar``."""
    GrammarFilter(llama, grammar).close()


def evaluate_prompt(llama: Any, tokens: list[int]) -> None:
    """Evaluate ``tokens``, reusing the cached prefix they share with the previous prompt."""
    cached = llama.n_tokens
    limit = min(cached, len(tokens))
    previous = np.asarray(llama.input_ids[:limit])
    differ = np.nonzero(previous != np.asarray(tokens[:limit]))[0]
    common = int(differ[0]) if len(differ) else limit
    common = min(common, len(tokens) - 1)  # decode at least one token to get fresh logits
    if common > 0 and llama._ctx.kv_cache_seq_rm(-1, common, -1):
        llama.n_tokens = common
    else:
        llama.reset()
    llama.eval(tokens[llama.n_tokens :])


def _ranked(logits: np.ndarray, count: int) -> np.ndarray:
    """The ``count`` best token ids, best first (ties: lower id first)."""
    if count >= len(logits):
        top = np.arange(len(logits))
    else:
        top = np.sort(np.argpartition(-logits, count)[:count])
    return top[np.argsort(-logits[top], kind="stable")]


def _choose(
    logits: np.ndarray, grammar: GrammarFilter | None, temperature: float, rng: np.random.Generator, top_k: int
) -> int | None:
    """The next token: the best allowed one (temperature 0) or one sampled among the top
    ``top_k`` allowed ones; ``None`` when the grammar allows nothing."""
    for count in (*CANDIDATE_STEPS, len(logits)):
        ranked = _ranked(logits, min(count, len(logits)))
        if grammar is not None:
            ranked = ranked[grammar.allowed(ranked, logits)]
        if len(ranked):
            break
        if count >= len(logits):
            return None
    if temperature <= 0:
        return int(ranked[0])
    pool = ranked[:top_k]
    weights = np.exp((logits[pool] - logits[pool[0]]) / temperature)
    return int(rng.choice(pool, p=weights / weights.sum()))


def decode_line(
    llama: Any,
    tokens: list[int],
    grammar: GrammarFilter | None,
    max_tokens: int,
    temperature: float = 0.0,
    rng: np.random.Generator | None = None,
    top_k: int = 40,
) -> str:
    """Continue ``tokens`` until a newline, the end of text, or ``max_tokens``; the text."""
    capi = _capi()
    vocab = llama._model.vocab
    n_vocab = llama.n_vocab()
    rng = rng or np.random.default_rng(0)
    evaluate_prompt(llama, tokens)
    pieces: list[bytes] = []
    for step in range(max_tokens):
        logits = np.ctypeslib.as_array(llama._ctx.get_logits_ith(-1), shape=(n_vocab,))
        token = _choose(logits, grammar, temperature, rng, top_k)
        if token is None or capi.llama_vocab_is_eog(vocab, token):
            break
        piece = llama.detokenize([token])
        if b"\n" in piece:
            pieces.append(piece.split(b"\n", 1)[0])
            break
        pieces.append(piece)
        if grammar is not None:
            grammar.accept(token)
        if step + 1 < max_tokens:
            llama.eval([token])
    return b"".join(pieces).decode("utf-8", errors="replace")


def score_continuation(llama: Any, tokens: list[int], continuation: list[int]) -> float:
    """The log-probability of ``continuation`` after ``tokens`` (natural log, summed over its
    tokens); the prompt prefix stays cached, so scoring several continuations of one prompt
    evaluates the prompt once."""
    n_vocab = llama.n_vocab()
    evaluate_prompt(llama, tokens)
    total = 0.0
    for index, token in enumerate(continuation):
        logits = np.ctypeslib.as_array(llama._ctx.get_logits_ith(-1), shape=(n_vocab,)).astype(np.float64)
        top = logits.max()
        total += float(logits[token] - top - np.log(np.exp(logits - top).sum()))
        if index + 1 < len(continuation):
            llama.eval([token])
    return total
