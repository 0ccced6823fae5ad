"""Typed first-order domains: the model, native and PDDL readers, grounding, mutex analysis,
goal validation, and the built-in café domain."""

from .goals import GoalProblem, check_goal, resolve_goal, validate_goal
from .grounding import GroundingReport, ground, ground_with_report
from .loading import BUILTIN_DOMAINS, load_domain
from .model import (
    ActionSchema,
    AtomTemplate,
    Domain,
    ForallEffect,
    LiteralTemplate,
    MutexDeclaration,
    Parameter,
    Predicate,
)
from .mutex import describe_group, infer_mutex_groups, verify_mutex_group
from .native import parse_native, read_native

__all__ = [
    "BUILTIN_DOMAINS", "ActionSchema", "AtomTemplate", "Domain", "ForallEffect", "GoalProblem",
    "GroundingReport", "LiteralTemplate", "MutexDeclaration", "Parameter", "Predicate",
    "check_goal", "describe_group", "ground", "ground_with_report", "infer_mutex_groups",
    "load_domain", "parse_native", "read_native", "resolve_goal", "validate_goal",
    "verify_mutex_group",
]
