"""Finding the domain/problem pairs of PDDL benchmark folders, laid out the way the IPC does.

Every ``.pddl`` file is classified by what it defines (``(define (domain ...))`` or
``(define (problem ...))``), not by its name. A problem's domain file is, in this order:

1. beside it, named after it: ``p01-domain.pddl`` / ``p01_domain.pddl`` / ``domain-p01.pddl`` /
   ``domain_p01.pddl`` for ``p01.pddl`` (the competitions that give one domain file per problem),
   or ``d01.pddl`` for ``p01.pddl``;
2. ``domain.pddl`` beside it;
3. the one domain file beside it whose ``(domain NAME)`` is the problem's ``(:domain NAME)``;
4. the same, in the nearest parent folder (up to three levels: the EAI layout keeps
   ``virtualhome.pddl`` above ``problem_pddl/<task>/<id>.pddl``).

A problem without a domain file still becomes a pair (``domain=None``), so that the benchmark
reports it instead of silently skipping it.
"""

from __future__ import annotations

import logging
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

from ..errors import ObteaError

log = logging.getLogger(__name__)

_DEFINE = re.compile(r"\(\s*define\s*\(\s*(domain|problem)\s+([^\s()]+)", re.IGNORECASE)
_DOMAIN_OF_PROBLEM = re.compile(r"\(\s*:domain\s+([^\s()]+)", re.IGNORECASE)
_PARENT_LEVELS = 3


@dataclass(frozen=True)
class PddlPair:
    """A problem file and the domain file it goes with (``None`` when none was found)."""

    domain: Path | None
    problem: Path


@dataclass(frozen=True)
class _PddlFile:
    path: Path
    kind: str  # "domain" or "problem"
    name: str  # the domain's name (for a problem: the domain it names)


def natural_key(path: Path) -> list:
    """Sort ``p2`` before ``p10``."""
    return [int(part) if part.isdigit() else part.lower() for part in re.split(r"(\d+)", str(path))]


def classify(path: Path) -> _PddlFile | None:
    """What a PDDL file defines, or None when it defines neither a domain nor a problem."""
    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except OSError as err:
        raise ObteaError(f"{path}: cannot read the file ({err.strerror})") from None
    text = re.sub(r";[^\n]*", "", text)
    define = _DEFINE.search(text)
    if define is None:
        return None
    if define.group(1).lower() == "domain":
        return _PddlFile(path, "domain", define.group(2).lower())
    of = _DOMAIN_OF_PROBLEM.search(text)
    return _PddlFile(path, "problem", of.group(1).lower() if of else "")


def _expand(paths: Sequence[str | Path]) -> list[Path]:
    """The PDDL files of the arguments, in the order given (a folder's in natural order)."""
    files: list[Path] = []
    for spec in paths:
        path = Path(spec)
        if path.is_dir():
            found = [p for p in path.rglob("*") if p.suffix.lower() == ".pddl" and p.is_file()]
            files.extend(sorted(found, key=natural_key))
        elif path.is_file():
            files.append(path)
        else:
            raise ObteaError(f"{path}: no such file or folder")
    return list(dict.fromkeys(files))


def find_pairs(paths: Sequence[str | Path]) -> list[PddlPair]:
    """The pairs of the given folders (searched recursively) and files, problems in the order
    given (a folder's in natural order)."""
    classified: dict[Path, _PddlFile] = {}
    for path in _expand(paths):
        found = classify(path)
        if found is None:
            log.warning("%s: defines neither a domain nor a problem; skipped", path)
        else:
            classified[path] = found
    cache = dict(classified)
    pairs = []
    for item in classified.values():
        if item.kind != "problem":
            continue
        domain = _domain_for(item, cache)
        if domain is None:
            log.warning("%s: no domain file found for domain %r", item.path, item.name)
        pairs.append(PddlPair(domain, item.path))
    if not pairs:
        raise ObteaError(f"no PDDL problem files in {', '.join(str(p) for p in paths)}")
    return pairs


def _domains_in(folder: Path, cache: dict[Path, _PddlFile]) -> list[_PddlFile]:
    found = []
    for path in sorted(folder.glob("*"), key=natural_key):
        if path.suffix.lower() != ".pddl" or not path.is_file():
            continue
        if path not in cache:
            item = classify(path)
            if item is None:
                continue
            cache[path] = item
        if cache[path].kind == "domain":
            found.append(cache[path])
    return found


def _named_after(problem: Path) -> Iterable[str]:
    stem = problem.stem
    yield from (f"{stem}-domain.pddl", f"{stem}_domain.pddl", f"domain-{stem}.pddl", f"domain_{stem}.pddl")
    if stem[:1].lower() == "p" and stem[1:].isdigit():
        yield f"d{stem[1:]}.pddl"


def _domain_for(problem: _PddlFile, cache: dict[Path, _PddlFile]) -> Path | None:
    folder = problem.path.parent
    beside = {d.path.name.lower(): d for d in _domains_in(folder, cache)}
    for name in _named_after(problem.path):
        if name.lower() in beside:
            return beside[name.lower()].path
    if "domain.pddl" in beside:
        return beside["domain.pddl"].path
    for level, current in enumerate([folder, *folder.parents]):
        if level > _PARENT_LEVELS:
            break
        domains = _domains_in(current, cache) if level else list(beside.values())
        matching = [d for d in domains if d.name == problem.name]
        if len(matching) == 1:
            return matching[0].path
        if len(matching) > 1:
            log.warning("%s: several domain files named %r in %s; taking %s", problem.path, problem.name,
                        current, matching[0].path.name)
            return matching[0].path
    return None
