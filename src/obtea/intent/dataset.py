"""Instruction → goal pairs: the café evaluation set and the demonstration pools.

Both use the dataset's text format: blocks separated by blank lines, each block two lines,
``Instruction: …`` and ``Goal: …`` (a formula in either goal syntax). The goal stays text
here; it is parsed against a domain where it is used, so one file can be read without one.

Shipped files live in the package data folder ``obtea/data/<domain>/``:
``instructions/{easy,medium,hard}_instr_goal.txt`` (the 100 café items, see the README
there) and ``demonstrations_{easy,medium,hard}.txt`` (the few-shot pool written for this
project, disjoint from the evaluation items).
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib import resources
from pathlib import Path

from ..errors import ObteaError

DIFFICULTIES = ("easy", "medium", "hard")

class DatasetError(ObteaError):
    """A malformed instruction/goal file; the message names the file and line."""


@dataclass(frozen=True)
class Example:
    """One instruction with its goal formula (text), from a named file.

    ``id`` is ``<difficulty>-<n>`` with ``n`` counted from 1 in file order (``demo-easy-1`` for
    the shipped demonstrations), so a result line names the item unambiguously.
    """

    id: str
    difficulty: str
    instruction: str
    goal: str


def parse_examples(text: str, difficulty: str, source: str = "<text>", prefix: str = "") -> list[Example]:
    """Read the blocks of one instruction/goal file; ids are ``<prefix><difficulty>-<n>``.

    Surrounding quotes of an instruction (the easy and medium files quote them) are removed;
    the words stay as written.
    """
    examples: list[Example] = []
    block: list[tuple[int, str]] = []
    for number, raw in enumerate([*text.splitlines(), ""], start=1):
        if raw.strip():
            block.append((number, raw.strip()))
        elif block:
            examples.append(_example(block, difficulty, f"{prefix}{difficulty}-{len(examples) + 1}", source))
            block = []
    return examples


def _example(block: list[tuple[int, str]], difficulty: str, id: str, source: str) -> Example:
    first_line, first = block[0]
    if len(block) != 2 or not first.startswith("Instruction:") or not block[1][1].startswith("Goal:"):
        raise DatasetError(
            f"{source}:{first_line}: expected a block of two lines 'Instruction: …' and 'Goal: …'"
        )
    instruction = _unquote(first[len("Instruction:"):].strip())
    goal = block[1][1][len("Goal:"):].strip()
    if not instruction or not goal:
        raise DatasetError(f"{source}:{first_line}: empty instruction or goal")
    return Example(id, difficulty, instruction, goal)


def _unquote(text: str) -> str:
    if len(text) >= 2 and text[0] == text[-1] and text[0] in "\"'":
        return text[1:-1].strip()
    return text


def read_examples(path: str | Path, difficulty: str | None = None) -> list[Example]:
    """Examples of a file; the difficulty defaults to the file name's first word (``easy_…``)."""
    file = Path(path)
    try:
        text = file.read_text(encoding="utf-8")
    except OSError as err:
        raise DatasetError(f"cannot read {file}: {err.strerror or err}") from None
    if difficulty is None:
        difficulty = file.stem.split("_")[0]
    return parse_examples(text, difficulty, str(file))


def _package_file(domain: str, name: str) -> str | None:
    target = resources.files("obtea") / "data" / domain / name
    return target.read_text(encoding="utf-8") if target.is_file() else None


def shipped_instructions(domain: str, difficulties: tuple[str, ...] = DIFFICULTIES) -> list[Example]:
    """The instruction/goal items shipped for a domain (``[]`` when it has none), in file order."""
    items: list[Example] = []
    for difficulty in difficulties:
        if difficulty not in DIFFICULTIES:
            raise DatasetError(f"unknown difficulty {difficulty!r}; expected {', '.join(DIFFICULTIES)}")
        name = f"instructions/{difficulty}_instr_goal.txt"
        text = _package_file(domain, name)
        if text is not None:
            items.extend(parse_examples(text, difficulty, f"{domain}/{name}"))
    return items


def cafe_instructions(difficulties: tuple[str, ...] = DIFFICULTIES) -> list[Example]:
    """The 100 café evaluation items (30 easy, 30 medium, 40 hard), in file order."""
    items = shipped_instructions("cafe", difficulties)
    if not items:
        raise DatasetError("the package data files cafe/instructions/*.txt are missing; reinstall obtea")
    return items


def demonstration_pool(domain: str) -> list[Example]:
    """The shipped few-shot demonstrations of a domain (empty when it has none), easy first."""
    pool: list[Example] = []
    for difficulty in DIFFICULTIES:
        name = f"demonstrations_{difficulty}.txt"
        text = _package_file(domain, name)
        if text is not None:
            pool.extend(parse_examples(text, difficulty, f"{domain}/{name}", prefix="demo-"))
    return pool


def retrieval_pool(domain: str) -> list[Example]:
    """What retrieval draws from outside an evaluation: the demonstrations and the shipped
    instruction items of the domain (for the café, 30 + 100 pairs)."""
    return demonstration_pool(domain) + shipped_instructions(domain)
