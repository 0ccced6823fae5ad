"""The native domain format: one TOML (or JSON) document describing a typed domain.

```toml
name = "kitchen"
init = ["RobotAt(Counter)"]
mutex = [["RobotAt(*)"]]

[types]            # type = parent type ("object" is the root)
place = "object"

[objects]          # type = [objects]
place = ["Counter", "Table"]

[predicates]       # name = [typed parameters], or a table with parameters/description
RobotAt = ["?p - place"]

[[actions]]
name = "Go"
parameters = ["?from - place", "?to - place"]
pre = ["RobotAt(?from)", "?from != ?to"]
add = ["RobotAt(?to)"]
del = ["RobotAt(?from)"]
cost = 3
```

Literals are written like goals (``On(?o,?p)``, ``~Exists(?x)``), ``?x != ?y`` is a
constraint; a ``[[actions.forall]]`` table (``vars``, ``when``, ``add``, ``del``) is a forall
effect. ``label`` names the ground actions (``"Turn(?a,On)"``), ``[synonyms]`` maps phrases to
objects. ``[negations]`` (``On = "NotOn"``) declares explicit-negation predicates (open world:
a goal's ``~On(a,b)`` means ``NotOn(a,b)``) and ``infer_mutex = false`` keeps only the declared
mutex groups. docs/DOMAINS.md documents every key with a worked example.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

from ..errors import DomainError, GoalSyntaxError
from ..fileio import parse_json, read_text_file
from ..logic import parse_goal
from ..suggest import closest_names
from .locate import SourceLocator
from .model import (
    ROOT_TYPE,
    ActionSchema,
    AtomTemplate,
    Domain,
    ForallEffect,
    LiteralTemplate,
    MutexDeclaration,
    Parameter,
    Predicate,
    PredicatePhrases,
)
from .syntax import parse_atom, parse_literal, parse_parameter
from .validation import validate_domain

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - Python 3.10
    import tomli as tomllib

_TOP_KEYS = ("name", "description", "types", "objects", "predicates", "actions", "init", "goal",
             "mutex", "infer_mutex", "negations", "synonyms", "lexicon", "related")
_LEXICON_FILE_KEYS = ("synonyms", "lexicon", "related")
_LEXICON_KEYS = ("says", "negated")
_ACTION_KEYS = ("name", "label", "description", "parameters", "pre", "add", "del", "forall", "cost")
_FORALL_KEYS = ("vars", "when", "add", "del")
_PREDICATE_KEYS = ("parameters", "description", "goal_types")


def read_native(path: str | Path) -> Domain:
    """Read a native domain file (``.toml`` or ``.json``)."""
    path = Path(path)
    text = read_text_file(path, "the domain file", DomainError)
    return parse_native(text, source=str(path), syntax="json" if path.suffix == ".json" else "toml")


def parse_native(text: str, source: str = "<domain>", syntax: str = "toml") -> Domain:
    """Parse native domain text (``syntax`` is ``toml`` or ``json``)."""
    try:
        data = parse_json(text, source, DomainError) if syntax == "json" else tomllib.loads(text)
    except RecursionError:
        raise DomainError(f"{source}: the TOML is nested too deeply to read") from None
    except tomllib.TOMLDecodeError as err:
        raise DomainError(f"{source}: invalid TOML: {err}") from None
    locator = SourceLocator(source, text)
    domain = _Reader(locator).domain(data)
    validate_domain(domain, locator)
    return domain


def read_lexicon(path: str | Path, domain: Domain) -> Domain:
    """Add the words of a lexicon file (TOML with ``[synonyms]``, ``[lexicon.<Predicate>]``,
    ``[related]``, as in a native domain) to ``domain``; the file's entries win."""
    source = str(path)
    text = read_text_file(path, "the lexicon", DomainError)
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise DomainError(f"{source}: invalid TOML: {err}") from None
    locator = SourceLocator(source, text)
    reader = _Reader(locator)
    reader.check_keys(data, _LEXICON_FILE_KEYS, "lexicon file")
    synonyms, lexicon, related = reader.words(data)
    domain.synonyms.update(synonyms)
    domain.lexicon.update(lexicon)
    domain.related.update(related)
    validate_domain(domain, locator)
    return domain


class _Reader:
    def __init__(self, locator: SourceLocator):
        self.at = locator

    def fail(self, message: str, *needles: str, after_line: int | None = None) -> None:
        raise DomainError(f"{self.at.where(*needles, after_line=after_line)}: {message}")

    def expect(self, value: Any, kind: type | tuple, what: str, *needles: str, after_line: int | None = None) -> Any:
        if not isinstance(value, kind) or isinstance(value, bool) and kind is not bool:
            names = {str: "a string", list: "a list", dict: "a table", (int, float): "a number"}
            self.fail(f"{what} must be {names.get(kind, kind)}, not {value!r}", *needles, after_line=after_line)
        return value

    def strings(self, value: Any, what: str, *needles: str, after_line: int | None = None) -> list[str]:
        if value is None:
            return []
        if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
            self.fail(f"{what} must be a list of strings", *needles, after_line=after_line)
        if any(not v.strip() for v in value):
            self.fail(f"{what} holds an empty phrase; every phrase needs a word", *needles, after_line=after_line)
        return value

    def check_keys(self, data: dict, allowed: tuple[str, ...], what: str, after_line: int | None = None) -> None:
        for key in data:
            if key not in allowed:
                hint = closest_names(key, allowed)
                self.fail(f"{what}: unknown key {key!r}" + (f"; did you mean {', '.join(hint)}?" if hint else
                          f"; expected one of {', '.join(allowed)}"), key, after_line=after_line)

    def parsed(self, parser, text: str, what: str, after_line: int | None):
        try:
            return parser(text)
        except ValueError as err:
            self.fail(f"{what}: {err}", text, after_line=after_line)

    def domain(self, data: Any) -> Domain:
        self.expect(data, dict, "the domain", "")
        self.check_keys(data, _TOP_KEYS, "domain")
        name = self.expect(data.get("name", Path(self.at.source).stem), str, "'name'", "name")
        types: dict[str, str | None] = {ROOT_TYPE: None}
        for kind, parent in self.expect(data.get("types", {}), dict, "[types]", "types").items():
            self.expect(parent, str, f"the parent of type {kind}", kind)
            types[kind] = None if kind == ROOT_TYPE else parent
        objects: dict[str, str] = {}
        for kind, names in self.expect(data.get("objects", {}), dict, "[objects]", "objects").items():
            for obj in self.strings(names, f"objects of type {kind}", kind):
                if obj in objects:
                    self.fail(f"object {obj} is declared twice (as {objects[obj]} and {kind}); an "
                              "object has one type — use a union type in the predicate instead", obj)
                objects[obj] = kind
        predicates = {}
        for pred_name, spec in self.expect(data.get("predicates", {}), dict, "[predicates]", "predicates").items():
            predicates[pred_name] = self.predicate(pred_name, spec)
        actions = [self.action(raw, i) for i, raw in
                   enumerate(self.expect(data.get("actions", []), list, "[[actions]]", "actions"))]
        mutexes = []
        for group in self.expect(data.get("mutex", []), list, "'mutex'", "mutex"):
            templates = [self.parsed(parse_atom, t, "mutex group", self.at.line_of("mutex"))
                         for t in self.strings(group, "each mutex group", "mutex")]
            mutexes.append(MutexDeclaration(tuple(templates)))
        negations = {}
        for positive, negative in self.expect(data.get("negations", {}), dict, "[negations]", "negations").items():
            self.expect(negative, str, f"the negation of {positive}", positive)
            for pred in (positive, negative):
                if pred not in predicates:
                    self.fail(f"[negations]: {pred} is not a declared predicate", pred)
            negations[positive] = negative
        infer = self.expect(data.get("infer_mutex", True), bool, "'infer_mutex'", "infer_mutex")
        synonyms, lexicon, related = self.words(data)
        domain = Domain(
            name=name,
            types=types,
            objects=objects,
            predicates=predicates,
            actions=actions,
            init=[t.strip() for t in self.strings(data.get("init"), "'init'", "init")],
            synonyms=synonyms,
            lexicon=lexicon,
            related=related,
            source=self.at.source,
            mutexes=mutexes,
            description=self.expect(data.get("description", ""), str, "'description'", "description"),
            negations=negations,
            infer_mutexes=infer,
        )
        goal = data.get("goal")
        if goal is not None:
            self.expect(goal, str, "'goal'", "goal")
            try:
                domain.goal = parse_goal(goal, list(predicates))
            except GoalSyntaxError as err:
                self.fail(f"goal: {err}", "goal")
        return domain

    def words(self, data: dict) -> tuple[dict[str, str], dict[str, PredicatePhrases], dict[str, str]]:
        """The ``[synonyms]``, ``[lexicon.<Predicate>]`` and ``[related]`` tables."""
        synonyms = {}
        for phrase, obj in self.expect(data.get("synonyms", {}), dict, "[synonyms]", "synonyms").items():
            synonyms[phrase.lower()] = self.expect(obj, str, f"synonym {phrase!r}", phrase)
        lexicon = {}
        for pred_name, spec in self.expect(data.get("lexicon", {}), dict, "[lexicon]", "lexicon").items():
            self.expect(spec, dict, f"[lexicon.{pred_name}]", pred_name)
            self.check_keys(spec, _LEXICON_KEYS, f"[lexicon.{pred_name}]")
            lexicon[pred_name] = PredicatePhrases(
                tuple(self.strings(spec.get("says"), f"[lexicon.{pred_name}] says", pred_name)),
                tuple(self.strings(spec.get("negated"), f"[lexicon.{pred_name}] negated", pred_name)),
            )
        related = {}
        for phrase, obj in self.expect(data.get("related", {}), dict, "[related]", "related").items():
            related[phrase.lower()] = self.expect(obj, str, f"related name {phrase!r}", phrase)
        return synonyms, lexicon, related

    def predicate(self, name: str, spec: Any) -> Predicate:
        line = self.at.line_of(name)
        description, goal_types = "", ()
        if isinstance(spec, dict):
            self.check_keys(spec, _PREDICATE_KEYS, f"predicate {name}", after_line=line)
            description = self.expect(spec.get("description", ""), str, f"predicate {name}: description",
                                      "description", after_line=line)
            goal_types = tuple(self.strings(spec.get("goal_types"), f"predicate {name}: goal_types",
                                            "goal_types", after_line=line))
            spec = spec.get("parameters", [])
        params = tuple(
            self.parsed(parse_parameter, text if text.lstrip().startswith("?") else f"?a{i} - {text}",
                        f"predicate {name}", line)
            for i, text in enumerate(self.strings(spec, f"predicate {name}: parameters", name), start=1)
        )
        return Predicate(name, params, description, goal_types)

    def action(self, raw: Any, index: int) -> ActionSchema:
        self.expect(raw, dict, f"action #{index + 1}", "actions")
        name = self.expect(raw.get("name"), str, f"action #{index + 1}: 'name'", "actions")
        line = self.at.line_of(f'"{name}"', name)
        where = f"action {name}"
        self.check_keys(raw, _ACTION_KEYS, where, after_line=line)
        params = tuple(self.parsed(parse_parameter, t, where, line)
                       for t in self.strings(raw.get("parameters"), f"{where}: parameters", "parameters",
                                             after_line=line))
        pre, distinct = self.literals(raw.get("pre"), f"{where}: pre", line)
        add = tuple(self.parsed(parse_atom, t, f"{where}: add", line)
                    for t in self.strings(raw.get("add"), f"{where}: add", "add", after_line=line))
        delete = tuple(self.parsed(parse_atom, t, f"{where}: del", line)
                       for t in self.strings(raw.get("del"), f"{where}: del", "del", after_line=line))
        foralls = tuple(self.forall(f, where, line) for f in
                        self.expect(raw.get("forall", []), list, f"{where}: forall", "forall", after_line=line))
        cost = self.expect(raw.get("cost", 1), (int, float), f"{where}: cost", "cost", after_line=line)
        label = raw.get("label")
        if label is not None:
            self.expect(label, str, f"{where}: label", "label", after_line=line)
            self.parsed(parse_atom, label, f"{where}: label", line)
        return ActionSchema(
            name=name, parameters=params, pre=pre, add=add, delete=delete, foralls=foralls,
            cost=cost, distinct=distinct, label=label,
            description=self.expect(raw.get("description", ""), str, f"{where}: description",
                                    "description", after_line=line),
        )

    def literals(self, value: Any, what: str, line: int | None
                 ) -> tuple[tuple[LiteralTemplate, ...], tuple[tuple[str, str], ...]]:
        literals, distinct = [], []
        for text in self.strings(value, what, what.rsplit(" ", 1)[-1], after_line=line):
            parsed = self.parsed(parse_literal, text, what, line)
            (distinct if isinstance(parsed, tuple) else literals).append(parsed)
        return tuple(literals), tuple(distinct)

    def forall(self, raw: Any, where: str, line: int | None) -> ForallEffect:
        self.expect(raw, dict, f"{where}: each forall", "forall", after_line=line)
        self.check_keys(raw, _FORALL_KEYS, f"{where}: forall", after_line=line)
        variables: tuple[Parameter, ...] = tuple(
            self.parsed(parse_parameter, t, f"{where}: forall", line)
            for t in self.strings(raw.get("vars"), f"{where}: forall vars", "vars", after_line=line))
        if not variables:
            self.fail(f"{where}: a forall needs 'vars'", "forall", after_line=line)
        condition, distinct = self.literals(raw.get("when"), f"{where}: forall when", line)
        add: tuple[AtomTemplate, ...] = tuple(
            self.parsed(parse_atom, t, f"{where}: forall add", line)
            for t in self.strings(raw.get("add"), f"{where}: forall add", "add", after_line=line))
        delete: tuple[AtomTemplate, ...] = tuple(
            self.parsed(parse_atom, t, f"{where}: forall del", line)
            for t in self.strings(raw.get("del"), f"{where}: forall del", "del", after_line=line))
        return ForallEffect(variables, condition, add, delete, distinct)
