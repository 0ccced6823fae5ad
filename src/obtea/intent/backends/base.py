"""What every language-model backend offers: the :class:`Backend` protocol and messages.

A backend answers one question: given the conversation so far (system text, instructions,
earlier answers, feedback), what is the model's next answer? Answers are single lines (a goal
formula), so every backend stops at the end of the line and strips the text. An optional GBNF
grammar (llama.cpp syntax, see :mod:`obtea.intent.grammar`) constrains the answer where the
backend supports it.
"""

from __future__ import annotations

import logging
from typing import Protocol, runtime_checkable

from ...errors import BackendError

log = logging.getLogger(__name__)

#: Longest answer kept from any backend: a goal is far shorter, and every feedback round
#: quotes the previous answer, so a runaway answer would grow every later prompt.
MAX_ANSWER_CHARS = 1_000

#: One turn of a conversation: ``{"role": "system"|"user"|"assistant", "content": str}``.
Message = dict

ROLES = ("system", "user", "assistant")


@runtime_checkable
class Backend(Protocol):
    """A language model that continues a conversation with one line of text."""

    name: str

    def complete(self, messages: list[Message], grammar: str | None = None) -> str:
        """The model's answer (one line, stripped) to ``messages``; ``grammar`` is GBNF or None."""
        ...


def check_messages(messages: list[Message]) -> list[Message]:
    """Validate a conversation and return it as plain ``{"role", "content"}`` dicts.

    Raises :class:`BackendError` naming the offending turn, so a caller's mistake never
    reaches a model (or a transcript) half-formed.
    """
    if not messages:
        raise BackendError("the conversation is empty; give at least one message")
    clean: list[Message] = []
    for index, message in enumerate(messages):
        if not isinstance(message, dict):
            raise BackendError(f"message {index} is a {type(message).__name__}, expected a dict")
        role, content = message.get("role"), message.get("content")
        if role not in ROLES:
            raise BackendError(f"message {index} has role {role!r}; expected one of {', '.join(ROLES)}")
        if not isinstance(content, str):
            raise BackendError(f"message {index} ({role}) has no text content")
        clean.append({"role": role, "content": content})
    return clean


def first_line(text: str) -> str:
    """The first non-empty line of ``text``, stripped (models sometimes add a second line)."""
    for line in text.splitlines():
        if line.strip():
            return line.strip()
    return ""


def cap_answer(text: str, source: str, limit: int = MAX_ANSWER_CHARS) -> str:
    """``text`` cut to ``limit`` characters (with a warning naming ``source`` when cut)."""
    if len(text) <= limit:
        return text
    log.warning("%s: the answer has %d characters; only the first %d are kept", source, len(text), limit)
    return text[:limit]


def prompt_preview(messages: list[Message], words: int = 8) -> str:
    """The first words of the last user turn, to name a prompt in error messages."""
    users = [m["content"] for m in messages if m.get("role") == "user"] or [messages[-1]["content"]]
    tokens = users[-1].split()
    preview = " ".join(tokens[:words])
    return preview + (" ..." if len(tokens) > words else "")
