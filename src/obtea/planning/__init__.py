"""Behavior-tree planning: OBTEA (optimal), the BT Expansion baseline, compaction, assembly."""

from .planner import ALGORITHMS, PlanResult, plan
from .search import SubgoalSearch

__all__ = ["ALGORITHMS", "PlanResult", "SubgoalSearch", "plan"]
