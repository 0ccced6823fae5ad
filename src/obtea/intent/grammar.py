"""GBNF grammars of goal formulas over a domain, for grammar-constrained decoding.

The grammar admits exactly the well-formed goals a domain can express: every predicate with
only the objects of its parameter types, combined with ``~``, ``&``, ``|`` and one level of
parentheses, with optional single spaces around operators. A model decoding under it cannot
produce a syntax error, an unknown predicate or an ill-typed argument; what is left to check is
meaning. The language is finite (at most ``max_terms`` disjuncts of at most
``max_literals_per_term`` conjuncts, a conjunct being a literal or a parenthesised group of the
same shape over literals), so a small model cannot run on forever; a line end (one to four
newlines, as tokenizers merge them) may end the goal, which lets a completion model stop where
it would naturally stop instead of being forced into another ``|``.

The grammar is first built as a plain BNF structure (:func:`goal_rules`, rule name to
alternatives, each a sequence of terminals and rule references) and then printed in llama.cpp's
GBNF syntax (:func:`to_gbnf`), which llama.cpp servers and vLLM/xgrammar also read.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass

from ..domain.model import Domain
from ..errors import DomainError, ObteaError, UnknownNameError
from ..suggest import closest_names

STYLES = ("dataset", "paper")
MAX_NEWLINES = 4


@dataclass(frozen=True)
class Ref:
    """A reference to another rule inside an alternative."""

    name: str


Symbol = str | Ref  # a str is a terminal (literal text)
Alternative = tuple[Symbol, ...]
Rules = dict[str, list[Alternative]]  # insertion-ordered; "root" first


def _rule_name(prefix: str, name: str, taken: set[str]) -> str:
    """A GBNF rule name (letters, digits, dashes) for ``name``, unique among ``taken``."""
    base = f"{prefix}-{re.sub(r'[^A-Za-z0-9]+', '-', name).strip('-') or 'x'}"
    candidate, counter = base, 2
    while candidate in taken:
        candidate, counter = f"{base}-{counter}", counter + 1
    taken.add(candidate)
    return candidate


def _joined(item: Symbol, separator: Ref, limit: int) -> list[Alternative]:
    """Alternatives for 1..limit copies of ``item`` separated by ``separator``."""
    alternatives: list[Alternative] = []
    for count in range(1, limit + 1):
        sequence: list[Symbol] = [item]
        for _ in range(count - 1):
            sequence += [separator, item]
        alternatives.append(tuple(sequence))
    return alternatives


def goal_predicates(domain: Domain) -> list[str]:
    """The predicates a goal is about: those some action changes (all, for a domain without
    actions). A static predicate such as the café's ``MadeAt`` is fixed by the initial state."""
    fluent = domain.fluent_predicates() if domain.actions else []
    return fluent or domain.predicate_names()


def goal_parameter_types(domain: Domain, predicate: str) -> tuple[str, ...]:
    """The type (expression) of each parameter of ``predicate`` as a goal uses it: the
    predicate's ``goal_types`` where given (``Exists`` over ``makable`` items), else its
    declared types."""
    declared = domain.predicates[predicate]
    return declared.goal_types or tuple(p.type for p in declared.parameters)


def type_domains(
    domain: Domain,
    objects: Iterable[str] | None,
    predicates: Iterable[str] | None = None,
    fallback: bool = True,
) -> dict[str, list[str]]:
    """For each goal parameter type of ``predicates`` (default :func:`goal_predicates`), the
    objects the grammar offers for it.

    With ``objects``, a type keeps only those objects, unless none of them has the type, in
    which case it keeps all its objects (so every predicate stays expressible) or, with
    ``fallback=False``, none.
    """
    wanted: set[str] | None = None
    if objects is not None:
        wanted = set(objects)
        unknown = sorted(wanted - set(domain.objects))
        if unknown:
            raise UnknownNameError("object", unknown[0], closest_names(unknown[0], domain.objects))
    domains: dict[str, list[str]] = {}
    for predicate in goal_predicates(domain) if predicates is None else predicates:
        for kind in goal_parameter_types(domain, predicate):
            if kind not in domains:
                every = domain.objects_of_type(kind)
                kept = every if wanted is None else [o for o in every if o in wanted]
                domains[kind] = kept or (every if fallback else [])
    return domains


def goal_rules(
    domain: Domain,
    objects: Iterable[str] | None = None,
    max_literals_per_term: int = 3,
    max_terms: int = 3,
    style: str = "dataset",
    predicates: Iterable[str] | None = None,
    fallback: bool = True,
) -> Rules:
    """The goal grammar of ``domain`` as a BNF structure (see :func:`goal_grammar`)."""
    if style not in STYLES:
        raise ObteaError(f"unknown goal style {style!r}; expected one of {', '.join(STYLES)}")
    if max_literals_per_term < 1 or max_terms < 1:
        raise ObteaError("max_literals_per_term and max_terms must be at least 1")
    chosen = goal_predicates(domain) if predicates is None else list(predicates)
    for name in chosen:
        if name not in domain.predicates:
            raise UnknownNameError("predicate", name, closest_names(name, domain.predicates))
    domains = type_domains(domain, objects, chosen, fallback)
    if not fallback and not any(all(domains[k] for k in goal_parameter_types(domain, name)) for name in chosen):
        domains = type_domains(domain, objects, chosen)  # nothing left to say: fall back after all
    if style == "dataset":
        for obj in (o for objs in domains.values() for o in objs):
            if "_" in obj:
                raise DomainError(
                    f"object {obj!r} contains '_', which the dataset goal syntax cannot express; "
                    "use the paper syntax (style='paper')"
                )
    taken = {"root", "goal", "term", "unit", "group", "inner", "iterm", "literal", "atom",
             "and", "or", "ws", "end"}
    type_rules: dict[str, str] = {t: _rule_name("type", t, taken) for t in domains}
    atom_alternatives: list[Alternative] = []
    predicate_rules: Rules = {}
    for name in chosen:
        kinds = goal_parameter_types(domain, name)
        if any(not domains[kind] for kind in kinds):
            continue  # a parameter type without objects: no ground atom exists
        rule = _rule_name("atom", name, taken)
        args = [Ref(type_rules[kind]) for kind in kinds]
        sequence: list[Symbol]
        if not args:
            sequence = [name]
        elif style == "dataset":
            sequence = [f"{name}_"]
            for index, arg in enumerate(args):
                sequence += ([] if index == 0 else ["_"]) + [arg]
        else:
            sequence = [f"{name}("]
            for index, arg in enumerate(args):
                sequence += ([] if index == 0 else [",", Ref("ws")]) + [arg]
            sequence.append(")")
        predicate_rules[rule] = [tuple(sequence)]
        atom_alternatives.append((Ref(rule),))
    if not atom_alternatives:
        raise DomainError(f"domain {domain.name!r} has no predicate with objects for every parameter")
    rules: Rules = {
        "root": [(Ref("ws"), Ref("goal"), Ref("end")), (Ref("ws"), Ref("goal"))],
        "goal": _joined(Ref("term"), Ref("or"), max_terms),
        "term": _joined(Ref("unit"), Ref("and"), max_literals_per_term),
        "unit": [(Ref("literal"),), (Ref("group"),)],
        "group": [("(", Ref("ws"), Ref("inner"), Ref("ws"), ")"),
                  ("~(", Ref("ws"), Ref("inner"), Ref("ws"), ")")],
        "inner": _joined(Ref("iterm"), Ref("or"), max_terms),
        "iterm": _joined(Ref("literal"), Ref("and"), max_literals_per_term),
        "literal": [(Ref("atom"),), ("~", Ref("atom"))],
        "atom": atom_alternatives,
        "and": [(Ref("ws"), "&", Ref("ws"))],
        "or": [(Ref("ws"), "|", Ref("ws"))],
        "ws": [(), (" ",)],
        # Line ends a model may emit as one token ("\n\n" before a blank line); the caller
        # stops at the first newline, so the grammar need not say what follows.
        "end": [("\n" * count,) for count in range(1, MAX_NEWLINES + 1)],
    }
    rules.update(predicate_rules)
    for type_name, rule in type_rules.items():
        if domains[type_name]:
            rules[rule] = [(obj,) for obj in domains[type_name]]
    return rules


def _terminal(text: str) -> str:
    escaped = text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")
    return f'"{escaped}"'


def _sequence(alternative: Alternative) -> str:
    return " ".join(s.name if isinstance(s, Ref) else _terminal(s) for s in alternative)


def to_gbnf(rules: Rules) -> str:
    """Print a BNF structure in llama.cpp GBNF (an empty alternative becomes ``( ... )?``)."""
    lines = []
    for name, alternatives in rules.items():
        non_empty = [a for a in alternatives if a]
        body = " | ".join(_sequence(a) for a in non_empty)
        if len(non_empty) < len(alternatives):
            body = f"( {body} )?"
        lines.append(f"{name} ::= {body}")
    return "\n".join(lines) + "\n"


def goal_grammar(
    domain: Domain,
    objects: Iterable[str] | None = None,
    max_literals_per_term: int = 3,
    max_terms: int = 3,
    style: str = "dataset",
    predicates: Iterable[str] | None = None,
    fallback: bool = True,
) -> str:
    """A GBNF grammar of the goals over ``domain`` in ``style`` ("dataset" or "paper").

    Each predicate takes only the objects of its parameter types (its ``goal_types`` where the
    domain gives them); ``objects`` (e.g. from
    :func:`obtea.intent.object_resolution.candidate_objects`) narrows every type to those objects, and
    a type none of whose objects remain keeps all of them (with ``fallback=False`` the
    predicates over such a type are left out instead, unless that leaves none). ``predicates``
    defaults to the
    predicates actions change (:func:`goal_predicates`). Every string the grammar generates
    parses with :func:`obtea.logic.parse_goal` given the domain's predicate names.
    """
    return to_gbnf(goal_rules(domain, objects, max_literals_per_term, max_terms, style, predicates, fallback))
