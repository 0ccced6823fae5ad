"""PDDL in and out: reading typed STRIPS domains and problems (with the ``pddl`` package) into
a :class:`~obtea.domain.model.Domain`, writing ground tasks as PDDL for Fast Downward, and
solving them with Fast Downward to cross-check optimal costs."""

from .reader import parse_pddl, read_pddl
from .writer import PddlNames, task_to_pddl, write_pddl

__all__ = ["PddlNames", "parse_pddl", "read_pddl", "task_to_pddl", "write_pddl"]
