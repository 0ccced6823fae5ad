"""Instruction → goal pairs: the café evaluation set and the demonstration pools.

Both use the dataset's text format: blocks separated by blank lines, each block two lines,
``Instruction: …`` and ``Goal: …`` (a formula in either goal syntax), optionally followed by a
third line ``Tags: a, b`` naming what the item exercises (``negation``, ``either-or``, …). The
goal stays text here; it is parsed against a domain where it is used, so one file can be read
without one.

Shipped files live in the package data folder ``obtea/data/<domain>/``:
``instructions/{easy,medium,hard}_instr_goal.txt`` (the 100 café items, the *test* set, see the
README there), ``dev/{easy,medium,hard}_instr_goal.txt`` (the development set written for this
project in other phrasings) and ``demonstrations_{easy,medium,hard}.txt`` (the few-shot pool
written for this project, disjoint from the evaluation items). A folder of such files for any
domain is read with :func:`read_instruction_folder`.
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
    the shipped demonstrations, ``dev-easy-1`` for the development set), so a result line names
    the item unambiguously. ``tags`` are the words of the optional ``Tags:`` line.
    """

    id: str
    difficulty: str
    instruction: str
    goal: str
    tags: tuple[str, ...] = ()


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
    if (len(block) not in (2, 3) or not first.startswith("Instruction:")
            or not block[1][1].startswith("Goal:")):
        raise DatasetError(
            f"{source}:{first_line}: expected a block of two lines 'Instruction: …' and 'Goal: …' "
            "(and optionally 'Tags: …')"
        )
    tags: tuple[str, ...] = ()
    if len(block) == 3:
        tags_line, tags_text = block[2]
        if not tags_text.startswith("Tags:"):
            raise DatasetError(f"{source}:{tags_line}: expected 'Tags: …' as the third line of a block")
        tags = tuple(tag.strip() for tag in tags_text[len("Tags:"):].split(",") if tag.strip())
    instruction = _unquote(first[len("Instruction:"):].strip())
    goal = block[1][1][len("Goal:"):].strip()
    if not instruction or not goal:
        raise DatasetError(f"{source}:{first_line}: empty instruction or goal")
    return Example(id, difficulty, instruction, goal, tags)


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


def read_instruction_folder(
    folder: str | Path, prefix: str = "", difficulties: tuple[str, ...] = DIFFICULTIES,
) -> list[Example]:
    """The items of a folder holding ``{easy,medium,hard}_instr_goal.txt`` (a missing
    difficulty is skipped; a folder with none of them is an error)."""
    root = Path(folder)
    items: list[Example] = []
    found = False
    for difficulty in difficulties:
        file = root / f"{difficulty}_instr_goal.txt"
        if file.is_file():
            found = True
            items.extend(parse_examples(file.read_text(encoding="utf-8"), difficulty, str(file), prefix))
    if not found:
        raise DatasetError(f"{root}: no {{easy,medium,hard}}_instr_goal.txt instruction files in this folder")
    return items


def _package_file(domain: str, name: str) -> str | None:
    target = resources.files("obtea") / "data" / domain / name
    return target.read_text(encoding="utf-8") if target.is_file() else None


def shipped_instructions(
    domain: str, difficulties: tuple[str, ...] = DIFFICULTIES, folder: str = "instructions", prefix: str = "",
) -> list[Example]:
    """The instruction/goal items shipped for a domain in ``folder`` (``[]`` when it has
    none), in file order; ids start with ``prefix``."""
    items: list[Example] = []
    for difficulty in difficulties:
        if difficulty not in DIFFICULTIES:
            raise DatasetError(f"unknown difficulty {difficulty!r}; expected {', '.join(DIFFICULTIES)}")
        name = f"{folder}/{difficulty}_instr_goal.txt"
        text = _package_file(domain, name)
        if text is not None:
            items.extend(parse_examples(text, difficulty, f"{domain}/{name}", prefix))
    return items


def cafe_instructions(difficulties: tuple[str, ...] = DIFFICULTIES) -> list[Example]:
    """The 100 café evaluation items (30 easy, 30 medium, 40 hard), in file order."""
    items = shipped_instructions("cafe", difficulties)
    if not items:
        raise DatasetError("the package data files cafe/instructions/*.txt are missing; reinstall obtea")
    return items


def cafe_dev_instructions(difficulties: tuple[str, ...] = DIFFICULTIES) -> list[Example]:
    """The café development set (72 items, 24 per difficulty, ids ``dev-<difficulty>-<n>``),
    written in phrasings of its own; develop on these, report the 100 as the test."""
    items = shipped_instructions("cafe", difficulties, folder="dev", prefix="dev-")
    if not items:
        raise DatasetError("the package data files cafe/dev/*.txt are missing; reinstall obtea")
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
