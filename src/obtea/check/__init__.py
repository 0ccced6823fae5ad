"""Checking behavior trees written by anyone: grounding, execution, cost and coverage."""

from .sampling import reachable_states
from .scoring import CheckReport, StartResult, check_tree

__all__ = ["CheckReport", "StartResult", "check_tree", "reachable_states"]
