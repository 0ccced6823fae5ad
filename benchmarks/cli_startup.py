"""How long the ``obtea`` command takes to start: ``--help``, ``plan --help`` and a small plan.

Each command runs in a fresh ``python -m obtea`` subprocess, ``--runs`` times; the script prints
the median wall-clock seconds of each. ``--against SRC`` also times the sources in SRC (the
``src`` folder of another checkout, e.g. ``git archive main src | tar -x -C /tmp/main``), the
two interleaved run by run so that both see the same machine load, and prints the ratio of
this checkout's median to SRC's.

    .venv/bin/python benchmarks/cli_startup.py --runs 15
    .venv/bin/python benchmarks/cli_startup.py --runs 15 --against /tmp/main/src
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

#: What is timed: a name and the arguments of ``python -m obtea``.
COMMANDS: dict[str, list[str]] = {
    "--help": ["--help"],
    "plan --help": ["plan", "--help"],
    "plan (café)": ["plan", "--domain", "cafe", "--goal", "On(Coffee,Table1)"],
}


def time_command(source: Path, arguments: list[str]) -> float:
    """Seconds one ``python -m obtea ARGUMENTS`` takes with ``source`` first on the path."""
    environment = {**os.environ, "PYTHONPATH": str(source)}
    started = time.perf_counter()
    subprocess.run([sys.executable, "-m", "obtea", *arguments], env=environment, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - started


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=11, help="runs of each command (default 11)")
    parser.add_argument("--against", type=Path, metavar="SRC",
                        help="also time the obtea sources in SRC and print the ratio")
    args = parser.parse_args(argv)
    if args.runs < 1:
        parser.error("--runs must be at least 1")
    sources = {"this": ROOT / "src"}
    if args.against is not None:
        if not (args.against / "obtea" / "__init__.py").is_file():
            parser.error(f"--against {args.against}: no obtea package there")
        sources["against"] = args.against.resolve()
    seconds: dict[tuple[str, str], list[float]] = {}
    for name, arguments in COMMANDS.items():
        for _ in range(args.runs):
            for label, source in sources.items():
                seconds.setdefault((label, name), []).append(time_command(source, arguments))
    header = "| command | this checkout (s) |" + (" SRC (s) | this / SRC |" if "against" in sources else "")
    print(header)
    print("|" + "---|" * (header.count("|") - 1))
    for name in COMMANDS:
        this = statistics.median(seconds["this", name])
        line = f"| {name} | {this:.3f} |"
        if "against" in sources:
            other = statistics.median(seconds["against", name])
            line += f" {other:.3f} | {this / other:.2f} |"
        print(line)
    print(f"\nmedian of {args.runs} runs each, python {sys.version.split()[0]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
