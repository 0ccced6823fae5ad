"""Fast Downward's translator, run in-process on a domain read from PDDL.

The translator (the ``fast-downward-translate`` package, installed with ``up-fast-downward``)
parses PDDL, normalises ADL (disjunctions split, quantifiers and complex conditions turned
into axioms) and grounds by relaxed reachability. This module is the one way obtea invokes
it, shared by the grounding front end (:mod:`.fd_grounding`) and invariant synthesis:

* :func:`translator_inputs` writes the domain and a problem for a given initial state (the
  translator reads text; obtea's names are mapped back through :func:`name_map`);
* :func:`normalized_task` parses and normalises them (:func:`normalize_texts` does it for any
  PDDL text, e.g. a ground task written by :mod:`.writer`);
* :func:`explore` grounds a normalised task.

The translator prints progress on stdout and keeps global options; both are handled here.
"""

from __future__ import annotations

import contextlib
import io
import logging
from collections.abc import Iterable
from typing import Any

from ...errors import BackendError, DomainError
from ...logic import Atom
from ..model import Domain
from .sexpr import SList, Symbol, to_text

log = logging.getLogger(__name__)


def translator_available() -> bool:
    """True when Fast Downward's translator is importable."""
    try:
        import fast_downward.translate.instantiate  # noqa: F401
    except ImportError:
        return False
    return True


def translator_inputs(domain: Domain, init: Iterable[str] | None = None) -> tuple[str, str]:
    """PDDL domain and problem text for the translator: the domain as read (constants the
    actions use before any declaration added to ``:constants``), the domain's objects, the
    initial state ``init`` (default the domain's), the function values and an empty goal
    (obtea keeps its own goal formula; grounding does not depend on it)."""
    source = _source(domain)
    late = source.late_constants
    constants = dict(late.items())
    sections: list[Any] = []
    added = False
    for node in source.domain:
        if isinstance(node, SList) and node.head == ":constants" and constants:
            node = SList(node.line, [*node, *_typed(constants)])
            added = True
        elif isinstance(node, SList) and node.head in (":predicates", ":functions", ":action", ":derived") \
                and constants and not added:
            sections.append(SList(node.line, [Symbol(":constants", node.line), *_typed(constants)]))
            added = True
        sections.append(node)
    domain_text = to_text(_plain_numbers(SList(source.domain.line, sections)))
    declared = {str(name).lower() for name in _declared_constants(source.domain)} | set(late)
    objects = {name: kind for name, kind in domain.objects.items() if name.lower() not in declared}
    facts = [_pddl_atom(text) for text in (domain.init if init is None else init)]
    facts += [f"(= {_pddl_atom(term)} {_number(value)})" for term, value in domain.functions.items()]
    if source.metric:
        facts.append("(= (total-cost) 0)")
    problem = [f"(define (problem {source.problem_name}) (:domain {domain.name})",
               f"(:objects {' '.join(_typed(objects))})",
               f"(:init {' '.join(facts)})", "(:goal (and))"]
    if source.metric:
        problem.append("(:metric minimize (total-cost))")
    return domain_text, "\n".join(problem) + ")"


def name_map(domain: Domain) -> dict[str, str]:
    """Lower-case name → obtea spelling, for predicates, objects and actions (the translator
    lower-cases everything)."""
    names = {name.lower(): name for name in domain.predicates}
    names.update({name.lower(): name for name in domain.objects})
    names.update({schema.name.lower(): schema.name for schema in domain.actions})
    return names


def normalized_task(domain: Domain, init: Iterable[str] | None = None) -> Any:
    """The translator's parsed and normalised task of ``domain`` from ``init``."""
    domain_text, problem_text = translator_inputs(domain, init)
    return normalize_texts(domain_text, problem_text, domain.source)


def normalize_texts(domain_text: str, problem_text: str, source: str = "<pddl>") -> Any:
    """Parse and normalise PDDL text with the translator (``fast_downward.translate.pddl.Task``,
    what ``instantiate``, ``invariant_finder`` and the rest of the translator take); its input
    errors become :class:`DomainError` naming ``source``."""
    try:
        from fast_downward.translate.normalize import normalize
        from fast_downward.translate.options import set_options
        from fast_downward.translate.pddl_parser import lisp_parser, parsing_functions
    except ImportError:
        raise BackendError("Fast Downward's translator is not installed (pip install up-fast-downward)") from None
    with quiet():
        set_options(["domain.pddl", "problem.pddl"])
        try:
            task = parsing_functions.parse_task(lisp_parser.parse_nested_list(domain_text.splitlines()),
                                                lisp_parser.parse_nested_list(problem_text.splitlines()))
        except SystemExit as stop:  # the translator exits on input errors it prints
            raise DomainError(f"{source}: Fast Downward's translator refuses the task: {_last_line(stop)}") from None
        except Exception as err:
            if type(err).__module__.startswith("fast_downward"):
                first = str(err).strip().splitlines()[0] if str(err).strip() else type(err).__name__
                raise DomainError(f"{source}: Fast Downward's translator refuses the task: {first}") from None
            raise
        normalize(task)
    return task


def explore(task: Any) -> tuple:
    """Ground a normalised task: the translator's ``instantiate.explore`` (relaxed
    reachability), returning ``(reachable, atoms, actions, goal, axioms, parameters)``."""
    from fast_downward.translate.instantiate import explore as fd_explore

    with quiet():
        return fd_explore(task)


@contextlib.contextmanager
def quiet():
    """Silence the translator's progress output (captured and logged at debug level)."""
    buffer = io.StringIO()
    try:
        with contextlib.redirect_stdout(buffer):
            yield
    finally:
        if buffer.getvalue():
            log.debug("translator: %s", buffer.getvalue().strip())


def _source(domain: Domain):
    if domain.pddl is None:
        raise DomainError(f"{domain.source}: Fast Downward's translator grounds PDDL domains only")
    return domain.pddl


def _declared_constants(tree: SList) -> list[Symbol]:
    found = []
    for node in tree:
        if isinstance(node, SList) and node.head == ":constants":
            items = list(node[1:])
            skip = False
            for item in items:
                if skip:
                    skip = False
                elif isinstance(item, Symbol) and item == "-":
                    skip = True
                elif isinstance(item, Symbol):
                    found.append(item)
    return found


def _plain_numbers(node: Any) -> Any:
    """The tree with numbers written with an exponent (``1e2``, ``0.5e1``) in plain digits when
    they are whole: the translator reads digits only, and takes ``1e2`` for the name of a
    function without a value (the actions costing it silently vanish)."""
    if isinstance(node, SList):
        return SList(node.line, [_plain_numbers(item) for item in node])
    if isinstance(node, Symbol) and "e" in node.lower() and node[:1].isdigit():
        try:
            value = float(node)
        except ValueError:
            return node
        if value.is_integer():
            return Symbol(str(int(value)), node.line)
    return node


def _typed(objects: dict[str, str]) -> list[str]:
    return [f"{name} - {kind}" for name, kind in objects.items()]


def _pddl_atom(text: str) -> str:
    atom = Atom.from_text(text)
    return f"({' '.join((atom.predicate, *atom.args))})"


def _number(value: float) -> str:
    return str(int(value)) if float(value).is_integer() else repr(float(value))


def _last_line(stop: SystemExit) -> str:
    return str(stop.code) if stop.code not in (None, 0) and not isinstance(stop.code, int) else "invalid input"
