"""Language-model backends: the embedded offline model, OpenAI-compatible servers, replay.

Every backend implements :class:`Backend`: ``complete(messages, grammar=None) -> str`` returns
the model's one-line answer to a conversation, optionally constrained by a GBNF grammar.
:func:`make_backend` builds one by kind; ``record=PATH`` wraps any backend in a
:class:`RecordingBackend`, and ``make_backend("replay", transcript=PATH)`` answers from the file.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable

from ...errors import BackendError
from ...suggest import closest_names
from .base import Backend, Message
from .embedded import EmbeddedBackend
from .openai_compat import OpenAIBackend
from .rendering import completion_prompt
from .transcript import RecordingBackend, ReplayBackend, exchange_key, read_transcript

KINDS = {"embedded": EmbeddedBackend, "openai": OpenAIBackend, "replay": ReplayBackend}


class LazyBackend:
    """A backend built on first use: interpretations the structure answers by itself never
    load a model. ``score`` is offered when the built backend has one (else it gives None)."""

    def __init__(self, factory: Callable[[], Backend], name: str):
        self._factory = factory
        self._backend: Backend | None = None
        self.name = name

    @property
    def backend(self) -> Backend:
        if self._backend is None:
            self._backend = self._factory()
            self.name = self._backend.name
        return self._backend

    def complete(self, messages: list[Message], grammar: str | None = None) -> str:
        return self.backend.complete(messages, grammar=grammar)

    def score(self, messages: list[Message], answers: list[str]) -> list[float] | None:
        score = getattr(self.backend, "score", None)
        return None if score is None else score(messages, answers)


def make_backend(kind: str = "embedded", **options) -> Backend:
    """A backend of ``kind`` ("embedded", "openai" or "replay") configured by ``options``.

    Options are the backend's constructor arguments (``model``, ``base_url``, ``api_key_env``,
    ``api``, ``grammar_field``, ``timeout``, ``max_retries``, ``seed``, ``max_tokens``,
    ``n_ctx``, ``transcript`` ...); options given as ``None`` take the default. ``record=PATH``
    appends every exchange to a transcript. An unknown kind or option is a
    :class:`BackendError` that names the accepted ones.
    """
    if kind not in KINDS:
        hint = closest_names(kind, KINDS)
        raise BackendError(
            f"unknown backend {kind!r}" + (f"; did you mean {', '.join(hint)}?" if hint else "")
            + f" (choose from {', '.join(KINDS)})"
        )
    options = {name: value for name, value in options.items() if value is not None}
    record = options.pop("record", None)
    cls = KINDS[kind]
    accepted = [p for p in inspect.signature(cls.__init__).parameters if p != "self"]
    unknown = sorted(set(options) - set(accepted))
    if unknown:
        raise BackendError(
            f"the {kind} backend has no option {', '.join(unknown)}; its options are "
            f"{', '.join(accepted + ['record'])}"
        )
    if kind == "replay" and "transcript" not in options:
        raise BackendError("the replay backend needs transcript=PATH (a recorded JSONL file)")
    backend = cls(**options)
    return RecordingBackend(backend, record) if record is not None else backend


__all__ = [
    "Backend", "BackendError", "EmbeddedBackend", "KINDS", "LazyBackend", "Message", "OpenAIBackend",
    "RecordingBackend", "ReplayBackend", "completion_prompt", "exchange_key", "make_backend",
    "read_transcript",
]
