"""PDDL in and out: reading domains and problems (STRIPS, typing, action costs, ADL) into a
:class:`~obtea.domain.model.Domain`, grounding them with Fast Downward's translator, writing
ground tasks as PDDL for Fast Downward, and solving them with Fast Downward to cross-check
optimal costs; plans in the IPC format and a VAL-style replay that checks them against the
PDDL files."""

from .plan_file import format_ipc_plan, ipc_step, parse_ipc_plan, write_ipc_plan
from .reader import parse_pddl, parse_pddl_goal, read_pddl
from .replay import ReplayError, ReplayResult, replay_files
from .writer import PddlNames, task_to_pddl, write_pddl

__all__ = ["PddlNames", "ReplayError", "ReplayResult", "format_ipc_plan", "ipc_step", "parse_ipc_plan",
           "parse_pddl", "parse_pddl_goal", "read_pddl", "replay_files", "task_to_pddl", "write_ipc_plan",
           "write_pddl"]
