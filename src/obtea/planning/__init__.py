"""Behavior-tree planning: OBTEA (optimal), the BT Expansion baseline, compaction, assembly."""

from .planner import ALGORITHMS, ASSEMBLIES, SEARCHES, PlanResult, plan
from .search import SubgoalSearch

__all__ = ["ALGORITHMS", "ASSEMBLIES", "SEARCHES", "PlanResult", "SubgoalSearch", "plan"]
