"""PNG figures of the benchmarks (matplotlib, Agg backend: no display needed)."""

from __future__ import annotations

import io
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from ..errors import ObteaError
from ..fileio import atomic_write_bytes
from ..intent.dataset import DIFFICULTIES
from .report import group

_LABELS = {"obtea": "OBTEA", "bt-expansion": "BT Expansion"}


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(figure, path: str | Path) -> None:
    target = Path(path)
    if target.suffix.lower() != ".png":
        raise ObteaError(f"--plot {path}: the figure is written as PNG; use a .png file name")
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=120, bbox_inches="tight")
    atomic_write_bytes(target, buffer.getvalue())


def compaction_plot(summary: Sequence[dict[str, Any]], path: str | Path, title: str) -> None:
    """Condition ticks (paper-compatible) against the maximum compaction depth, per difficulty."""
    plt = _pyplot()
    figure, axis = plt.subplots(figsize=(6.4, 4.0))
    for difficulty in (*DIFFICULTIES, "all"):
        points = sorted((r["depth"], r["reference_condition_ticks"]) for r in summary
                        if r["difficulty"] == difficulty and r["reference_condition_ticks"] is not None)
        if points:
            axis.plot([d for d, _ in points], [t for _, t in points], marker="o", markersize=3,
                      label=difficulty, linestyle="--" if difficulty == "all" else "-")
    axis.set_yscale("log")  # easy goals tick two orders of magnitude less than hard ones
    axis.set_xlabel("maximum compaction depth")
    axis.set_ylabel("condition node ticks (literals per visit)")
    axis.set_xticks(range(0, 20, 2))
    axis.set_title(title)
    axis.grid(alpha=0.3, which="both")
    axis.legend()
    _save(figure, path)
    plt.close(figure)


def scaling_plot(summary: Sequence[dict[str, Any]], path: str | Path, title: str) -> None:
    """Planning time and explored conditions against ground actions, log-log, both planners."""
    plt = _pyplot()
    figure, (time_axis, explored_axis) = plt.subplots(1, 2, figsize=(10, 4.0))
    for algorithm, entries in group(summary, lambda r: r["algorithm"]).items():
        entries = sorted((e for e in entries if e["planning_seconds"] is not None), key=lambda e: e["actions"])
        actions = [e["actions"] for e in entries]
        label = _LABELS.get(algorithm, algorithm)
        time_axis.plot(actions, [max(e["planning_seconds"], 1e-6) for e in entries], marker="o", label=label)
        explored_axis.plot(actions, [max(e["explored"], 1) for e in entries], marker="o", label=label)
    for axis, ylabel in ((time_axis, "planning time per problem (s)"), (explored_axis, "conditions explored")):
        axis.set_xscale("log")
        axis.set_yscale("log")
        axis.set_xlabel("ground actions")
        axis.set_ylabel(ylabel)
        axis.grid(alpha=0.3, which="both")
        axis.legend()
    figure.suptitle(title)
    figure.subplots_adjust(wspace=0.35)
    _save(figure, path)
    plt.close(figure)
