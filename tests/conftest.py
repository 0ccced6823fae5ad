"""Shared test fixtures and paths."""

from __future__ import annotations

import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(Path(__file__).resolve().parent))  # test helper modules


def cafe_dataset_dir() -> Path:
    """The café instruction/goal files shipped inside the package."""
    return ROOT / "src" / "obtea" / "data" / "cafe" / "instructions"


CAFE_PREDICATES = ("RobotNear", "On", "Holding", "Exists", "IsClean", "Active", "Closed", "Low")


def cafe_goal_texts() -> list[str]:
    """The 100 ground-truth goals of the café dataset, in file order (easy, medium, hard)."""
    goals = []
    for level in ("easy", "medium", "hard"):
        text = (cafe_dataset_dir() / f"{level}_instr_goal.txt").read_text(encoding="utf-8")
        goals += [m.group(1).strip() for m in re.finditer(r"^Goal:\s*(.+)$", text, re.MULTILINE)]
    return goals
