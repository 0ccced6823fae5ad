"""The frame of a PDDL file: ``(define (domain|problem NAME) sections...)``, which sections
and requirements are read, and the refusal by name of those that are not."""

from __future__ import annotations

from ...errors import DomainError
from ...suggest import closest_names
from .scope import Reader
from .sexpr import SList, Symbol, short

SUPPORTED_REQUIREMENTS = frozenset({
    ":strips", ":typing", ":negative-preconditions", ":disjunctive-preconditions", ":equality",
    ":existential-preconditions", ":universal-preconditions", ":quantified-preconditions",
    ":conditional-effects", ":adl", ":action-costs", ":derived-predicates",
})
UNSUPPORTED_REQUIREMENTS = frozenset({
    ":numeric-fluents", ":fluents", ":object-fluents", ":durative-actions", ":duration-inequalities",
    ":continuous-effects", ":timed-initial-literals", ":preferences", ":constraints", ":time",
    ":non-deterministic", ":probabilistic-effects",
})
DOMAIN_SECTIONS = (":requirements", ":types", ":constants", ":predicates", ":functions", ":action",
                    ":derived")
_UNSUPPORTED_SECTIONS = {":durative-action": "durative actions (:durative-action)", ":process": "processes",
                         ":event": "events", ":constraints": "constraints (:constraints)"}
PROBLEM_SECTIONS = (":domain", ":requirements", ":objects", ":init", ":goal", ":metric")


def file_header(reader: Reader, top: SList, expected: str) -> Symbol:
    """The name in ``(define (domain NAME) ...)`` / ``(define (problem NAME) ...)``."""
    if top.head != "define":
        reader.fail(top, f"PDDL syntax error: a {expected} file starts with (define ({expected} NAME) ...), "
                    f"not {short(top, 30)}")
    kind = top[1] if len(top) > 1 else None
    if not isinstance(kind, SList) or len(kind) != 2 or kind.head not in ("domain", "problem"):
        reader.fail(kind if kind is not None else top, f"PDDL syntax error: expected ({expected} NAME) after define")
    if kind.head != expected:
        raise DomainError(f"{reader.source}: this is a PDDL {kind.head} file, where a {expected} "
                          "file was expected (--domain DOMAIN.pddl --problem PROBLEM.pddl)")
    return reader.symbol(kind[1], f"{expected} name")


def file_sections(reader: Reader, top: SList, known: tuple[str, ...], what: str) -> list[SList]:
    """The sections of a domain or problem, each one of ``known`` (else refused by name)."""
    sections = []
    for node in top[2:]:
        node = reader.slist(node, f"{what} section")
        head = node.head
        if head in _UNSUPPORTED_SECTIONS and what == "domain":
            reader.unsupported(node, _UNSUPPORTED_SECTIONS[head])
        if head not in known:
            hint = closest_names(head, known)
            reader.unsupported(node, f"unknown {what} section {head or short(node, 20)!r}"
                               + (f"; did you mean {', '.join(hint)}?" if hint else ""))
        sections.append(node)
    return sections


def check_requirements(reader: Reader, node: SList) -> None:
    """Refuse the requirements obtea does not read (by name), and unknown words."""
    for word in node[1:]:
        word = reader.symbol(word, ":requirements")
        if word.key in UNSUPPORTED_REQUIREMENTS:
            reader.unsupported(word, f"requirement {word.key}")
        if word.key not in SUPPORTED_REQUIREMENTS:
            hint = closest_names(word.key, SUPPORTED_REQUIREMENTS | UNSUPPORTED_REQUIREMENTS)
            reader.unsupported(word, f"unknown requirement {word}" + (f"; did you mean {', '.join(hint)}?" if hint else ""))
