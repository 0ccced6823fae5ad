"""Rendering a chat conversation as one plain-text prompt for base (completion) models.

Base models such as the embedded Gemma 3 270M have no chat template: they continue text. The
conversation becomes a few-shot document in which every answer follows an answer cue::

    <system text>

    <user turn, e.g. "Instruction: bring coffee to table 1">
    Goal: <assistant answer>
    <user turn, e.g. feedback on that answer>
    Goal:

The model continues after the final cue and stops at the end of the line. The rendering is
deterministic and prefix-stable: appending turns only appends text, and the system text (the
domain, the demonstrations) always comes first, byte for byte, so a backend that caches the
evaluated prefix (llama.cpp does) only evaluates the new instruction. A user turn that already
ends with the cue (a prompt builder may write ``...\\nGoal:`` itself) gets no second cue.
"""

from __future__ import annotations

from .base import Message, check_messages

DEFAULT_CUE = "Goal:"


def completion_prompt(messages: list[Message], cue: str = DEFAULT_CUE) -> str:
    """The text a completion model continues; ends with ``cue`` (no trailing space)."""
    parts: list[str] = []
    cue_open = False  # True when the text ends with a cue waiting for an answer
    for message in check_messages(messages):
        role, content = message["role"], message["content"].strip("\n")
        if role == "system":
            parts.append(content.rstrip() + "\n\n")
            cue_open = False
        elif role == "user":
            if cue_open:  # two user turns in a row: the first one stays unanswered
                parts.append("\n")
            text = content.rstrip()
            parts.append(text if text.endswith(cue) else f"{text}\n{cue}")
            cue_open = True
        else:  # assistant
            answer = content.strip()
            parts.append(f" {answer}\n" if cue_open else f"{cue} {answer}\n")
            cue_open = False
    if not cue_open:
        parts.append(cue)
    return "".join(parts)
