"""``obtea domain show``: a domain's objects by type, predicates, schemas and ground counts."""

from __future__ import annotations

import argparse
import json
import re
import sys
from typing import Any

from ..domain import Domain, describe_group, ground_with_report, load_domain
from ..domain.model import ActionSchema
from ..errors import ObteaError
from .commands import COMMANDS
from .common import add_command, print_json


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_command(
        subparsers,
        "domain",
        handle,
        help=COMMANDS["domain"],
        description=(
            "Show a domain: its objects by type, predicates with their parameter types, action\n"
            "schemas, and the number of ground literals and actions.\n\n"
            "examples:\n"
            "  obtea domain show cafe\n"
            "  obtea domain show cafe --json\n"
            "  obtea domain show examples/pddl/gripper/domain.pddl --problem examples/pddl/gripper/p01.pddl\n"
            "  obtea domain show examples/pddl/hospital/domain.pddl --problem examples/pddl/hospital/p01.pddl \\\n"
            "      --lexicon > hospital-words.toml      (edit it, then: obtea interpret ... --lexicon hospital-words.toml)"
        ),
    )
    parser.add_argument("action", choices=("show",), help="what to do (show)")
    parser.add_argument("domain", metavar="NAME|FILE", help="cafe, FILE.pddl or FILE.toml / FILE.json")
    parser.add_argument("--problem", metavar="FILE", help="the PDDL problem of a PDDL domain")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--lexicon", action="store_true",
                        help="print the words the intent stage reads for each goal predicate, the domain's own "
                             "or those induced from its names, as a lexicon file (TOML) to correct and pass "
                             "back with --lexicon FILE")


def handle(args: argparse.Namespace) -> int:
    domain = load_domain(args.domain, args.problem)
    if args.lexicon:
        if args.json:
            raise ObteaError("--lexicon prints a TOML lexicon file; leave out --json")
        sys.stdout.write(lexicon_toml(domain))
        return 0
    task, report = ground_with_report(domain)
    summary = domain_summary(domain)
    summary.update(
        literals=report.literals,
        actions=report.actions,
        literals_by_predicate=report.literals_by_predicate,
        actions_by_schema=report.actions_by_schema,
        static_atoms=report.static_atoms,
        grounding_seconds=round(report.seconds, 4),
        mutex_groups=[describe_group(task, group) for group in task.mutex_groups],
    )
    if args.json:
        print_json(summary)
    else:
        sys.stdout.write(domain_text(summary))
    return 0


def lexicon_toml(domain: Domain) -> str:
    """``[lexicon.<Predicate>]`` tables of every goal predicate, in the syntax of a lexicon file
    (docs/DOMAINS.md), each marked as the domain's own words or as induced from its names."""
    from ..intent.lexicon import domain_lexicon

    lines = [f"# The words obtea reads for the goal predicates of {domain.name}: edit, then pass with --lexicon FILE.",
             "# A {slot} is a parameter of the predicate (docs/DOMAINS.md, the intent lexicon)."]
    for predicate, (entry, induced) in domain_lexicon(domain).items():
        names = [param.name.lstrip("?") for param in domain.predicates[predicate].parameters]

        def named(text: str, names: list[str] = names) -> str:
            # induced phrases number their slots; a lexicon file names them
            return re.sub(r"\{(\d+)", lambda m: "{" + names[int(m.group(1))], text)

        lines += ["", f"# {'induced from the names' if induced else 'written in the domain'}",
                  f"[lexicon.{json.dumps(predicate) if not predicate.isidentifier() else predicate}]",
                  f"says = {json.dumps([named(t) for t in entry.positive], ensure_ascii=False)}",
                  f"negated = {json.dumps([named(t) for t in entry.negative], ensure_ascii=False)}"]
    return "\n".join(lines) + "\n"


def domain_summary(domain: Domain) -> dict[str, Any]:
    """The lifted part of ``obtea domain show --json``."""
    static = set(domain.static_predicates())
    return {
        "name": domain.name,
        "source": domain.source,
        "description": domain.description,
        "types": dict(domain.types),
        "objects": domain.objects_by_type(),
        "predicates": {
            name: {
                "parameters": [{"name": p.name, "type": p.type} for p in pred.parameters],
                "domains": [len(objs) for objs in domain.parameter_domains(name)],
                "goal_types": list(pred.goal_types),
                "static": name in static,
                "description": pred.description,
            }
            for name, pred in domain.predicates.items()
        },
        "actions_schemas": [_schema_json(schema) for schema in domain.actions],
        "init": list(domain.init),
        "goal": None if domain.goal is None else _goal_text(domain),
        "synonyms": dict(domain.synonyms),
        "lexicon": {name: {"says": list(p.positive), "negated": list(p.negative)}
                    for name, p in domain.lexicon.items()},
        "related": dict(domain.related),
    }


def _goal_text(domain: Domain) -> str:
    from ..logic import to_text

    return to_text(domain.goal)


def _schema_json(schema: ActionSchema) -> dict[str, Any]:
    return {
        "name": schema.name,
        "label": schema.label,
        "parameters": [{"name": p.name, "type": p.type} for p in schema.parameters],
        "pre": [str(lit) for lit in schema.pre] + [f"{a} != {b}" for a, b in schema.distinct],
        "add": [str(a) for a in schema.add],
        "del": [str(a) for a in schema.delete],
        "forall": [
            {
                "vars": [str(v) for v in forall.variables],
                "when": [str(lit) for lit in forall.condition] + [f"{a} != {b}" for a, b in forall.distinct],
                "add": [str(a) for a in forall.add],
                "del": [str(a) for a in forall.delete],
            }
            for forall in schema.foralls
        ],
        "cost": schema.cost,
        "cost_function": None if schema.cost_function is None else str(schema.cost_function),
        "needs_translator": schema.needs_translator or None,
    }


def domain_text(summary: dict[str, Any]) -> str:
    """The human-readable ``obtea domain show``."""
    lines = [f"domain {summary['name']}" + (f" — {summary['description']}" if summary["description"] else ""),
             f"source: {summary['source']}"]
    objects = summary["objects"]
    lines.append(f"objects ({sum(len(v) for v in objects.values())}) by type:")
    for kind, names in objects.items():
        parent = summary["types"].get(kind)
        lines.append(f"  {kind}{f' < {parent}' if parent else ''} ({len(names)}): {', '.join(names)}")
    lines.append(f"predicates ({len(summary['predicates'])}):")
    for name, pred in summary["predicates"].items():
        params = ", ".join(f"{p['name']} - {p['type']}" for p in pred["parameters"])
        signature = f"{name}({params})" if params else name
        if pred["static"]:
            count = "static (fixed by the initial state)"
        else:
            count = f"{summary['literals_by_predicate'].get(name, 0)} ground literals"
        extra = f"; goals use {', '.join(pred['goal_types'])}" if pred["goal_types"] else ""
        lines.append(f"  {signature:48} {count}{extra}")
    lines.append(f"action schemas ({len(summary['actions_schemas'])}):")
    for schema in summary["actions_schemas"]:
        params = ", ".join(f"{p['name']} - {p['type']}" for p in schema["parameters"])
        label = f"  → {schema['label']}" if schema["label"] else ""
        count = summary["actions_by_schema"].get(schema["name"], 0)
        cost = schema["cost_function"] or _number(schema["cost"])
        lines.append(f"  {schema['name']}({params}){label}   cost {cost}, {count} ground")
        if schema["needs_translator"]:
            lines.append(f"      grounded by Fast Downward's translator: {schema['needs_translator']}")
        for key in ("pre", "add", "del"):
            if schema[key]:
                lines.append(f"      {key}: {', '.join(schema[key])}")
        for forall in schema["forall"]:
            when = f" when {', '.join(forall['when'])}" if forall["when"] else ""
            effects = [f"add {a}" for a in forall["add"]] + [f"del {d}" for d in forall["del"]]
            lines.append(f"      forall {', '.join(forall['vars'])}{when}: {', '.join(effects)}")
    groups = summary["mutex_groups"]
    shown = ", ".join(groups[:4]) + (f", ... ({len(groups) - 4} more)" if len(groups) > 4 else "")
    lines.append(
        f"ground: {summary['literals']} literals, {summary['actions']} actions "
        f"({summary['grounding_seconds']:.3f} s with the mutex analysis), "
        f"{len(summary['init'])} initial atoms"
    )
    lines.append(f"mutex groups ({len(groups)}): {shown or 'none'}")
    if summary["synonyms"]:
        lines.append(f"synonyms: {len(summary['synonyms'])} phrases")
    if summary["lexicon"]:
        count = sum(len(p["says"]) + len(p["negated"]) for p in summary["lexicon"].values())
        lines.append(f"lexicon: {count} phrases for {len(summary['lexicon'])} predicates, "
                     f"{len(summary['related'])} related names")
    return "\n".join(lines) + "\n"


def _number(value: float) -> str:
    return str(int(value)) if float(value).is_integer() else str(value)
