"""Behavior-tree planning: OBTEA (optimal), the BT Expansion baseline, compaction, assembly."""

from .planner import ALGORITHMS, ASSEMBLIES, PlanResult, plan
from .search import SubgoalSearch

__all__ = ["ALGORITHMS", "ASSEMBLIES", "PlanResult", "SubgoalSearch", "plan"]
