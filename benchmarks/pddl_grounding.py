"""Grounding PDDL with obtea's own grounder and with Fast Downward's translator, side by side.

For each domain/problem pair the task is grounded both ways (CPU time, atoms, actions), then
planned with each under the same time budget (conditions expanded, cost, or "limit"). The
translator's relaxed reachability removes atoms and actions the search would otherwise
regress through; the costs must agree wherever both finish. All figures come from this one
process, CPU times by ``time.process_time`` (robust to a busy machine).

    .venv/bin/python benchmarks/pddl_grounding.py SUITE_DIR --domains depot hanoi logistics00 --per-domain 2
    .venv/bin/python benchmarks/pddl_grounding.py SUITE_DIR --budget 20

``SUITE_DIR`` holds ``suite.json`` (pairs ``{"domain": ..., "problem": ...}`` relative to it).
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

from obtea.domain import ground_with_report, load_domain
from obtea.errors import ObteaError
from obtea.planning import plan
from obtea.planning.limits import SearchLimits


def measure(domain, grounder: str, budget: float) -> dict:
    started = time.process_time()
    task, report = ground_with_report(domain, grounder=grounder)
    row = {"ground_s": time.process_time() - started, "atoms": report.literals, "actions": report.actions}
    started = time.process_time()
    try:
        result = plan(task, limits=SearchLimits(seconds=budget))
        row.update(cost=result.cost, expanded=result.stats.get("expanded"))
    except ObteaError as err:
        row.update(cost=None, expanded=None, note=type(err).__name__)
    row["plan_s"] = time.process_time() - started
    return row


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("suite", type=Path)
    parser.add_argument("--domains", nargs="*", help="domain folders to include (default all)")
    parser.add_argument("--per-domain", type=int, default=2, help="first N problems of each domain")
    parser.add_argument("--budget", type=float, default=10.0, help="planning seconds per task and grounder")
    args = parser.parse_args()
    pairs: dict[str, list] = {}
    for entry in json.loads((args.suite / "suite.json").read_text()):
        folder = entry["domain"].split("/")[0]
        if args.domains and folder not in args.domains:
            continue
        if len(pairs.setdefault(folder, [])) < args.per_domain:
            pairs[folder].append(entry)
    print(f"{'problem':38} {'grounder':10} {'ground s':>8} {'atoms':>6} {'actions':>7} {'plan s':>7} "
          f"{'expanded':>9} {'cost':>6}")
    totals = {"obtea": [0.0, 0, 0], "translator": [0.0, 0, 0]}
    for entries in pairs.values():
        for entry in entries:
            name = entry["problem"]
            try:
                domain = load_domain(args.suite / entry["domain"], args.suite / entry["problem"])
            except ObteaError as err:
                print(f"{name:38} refused: {err}")
                continue
            rows = {}
            for grounder in ("obtea", "translator"):
                try:
                    rows[grounder] = row = measure(domain, grounder, args.budget)
                except ObteaError as err:
                    print(f"{name:38} {grounder:10} refused: {str(err)[:80]}")
                    continue
                total = totals[grounder]
                total[0] += row["ground_s"]
                total[1] += row["atoms"]
                total[2] += row["actions"]
                cost = "limit" if row["cost"] is None else f"{row['cost']:g}"
                print(f"{name:38} {grounder:10} {row['ground_s']:8.2f} {row['atoms']:6} {row['actions']:7} "
                      f"{row['plan_s']:7.2f} {row['expanded'] or '-':>9} {cost:>6}", flush=True)
            costs = {r["cost"] for r in rows.values() if r.get("cost") is not None}
            if len(costs) > 1:
                print(f"  COSTS DIFFER: {costs}")
    for grounder, (seconds, atoms, actions) in totals.items():
        print(f"total {grounder:10} ground {seconds:.2f} s, {atoms} atoms, {actions} actions")


if __name__ == "__main__":
    main()
