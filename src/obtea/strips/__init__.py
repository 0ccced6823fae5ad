"""Ground STRIPS tasks with signed literals, and the problem-file format of DESIGN §4."""

from .problem_file import read_problem, task_to_json, write_problem
from .task import (
    Action,
    AtomTable,
    Condition,
    State,
    Task,
    atom_of,
    condition_holds,
    consistent,
    is_negative,
    literal_holds,
    negative,
    positive,
)

__all__ = [
    "Action", "AtomTable", "Condition", "State", "Task", "atom_of", "condition_holds",
    "consistent", "is_negative", "literal_holds", "negative", "positive", "read_problem",
    "task_to_json", "write_problem",
]
