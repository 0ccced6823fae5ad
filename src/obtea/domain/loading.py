"""Resolving a domain argument: a built-in name (``cafe``), a PDDL file or a native file."""

from __future__ import annotations

from pathlib import Path

from ..errors import DomainError
from ..suggest import closest_names
from .model import Domain

BUILTIN_DOMAINS = ("cafe", "cafe-reference")
NATIVE_SUFFIXES = (".toml", ".json")


def load_domain(spec: str | Path, problem: str | Path | None = None) -> Domain:
    """``cafe`` / ``cafe-reference``, ``FILE.pddl`` (with its ``problem`` file, needed for objects and init unless
    the domain declares constants) or a native ``FILE.toml`` / ``FILE.json``."""
    text = str(spec)
    path = Path(text)
    if text in BUILTIN_DOMAINS and not path.exists():
        if problem is not None:
            raise DomainError(f"--problem is for PDDL domains; the built-in {text} domain has its own objects")
        from .cafe import load_cafe_domain

        return load_cafe_domain(text)
    if path.suffix.lower() == ".pddl":
        from .pddl import read_pddl

        return read_pddl(path, problem)
    if path.suffix.lower() in NATIVE_SUFFIXES:
        if problem is not None:
            raise DomainError(f"{path}: --problem is for PDDL domains; put init and goal in the native file")
        from .native import read_native

        return read_native(path)
    if path.exists():
        raise DomainError(f"{path}: unknown domain file type {path.suffix or '(none)'!r}; "
                          "expected .pddl, .toml or .json")
    hint = closest_names(text, BUILTIN_DOMAINS)
    raise DomainError(
        f"unknown domain {text!r}: give a built-in name ({', '.join(BUILTIN_DOMAINS)}), a .pddl "
        "file or a .toml/.json file" + (f"; did you mean {', '.join(hint)}?" if hint else "")
    )
