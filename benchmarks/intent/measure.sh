#!/usr/bin/env bash
# Measure the goal-interpretation tables of docs/INTENT.md with the shipped defaults (embedded
# model): the ablation (structure alone, + model ranking, + feedback, the paper's pipeline) on the
# café test set (the paper's 100), the café development set and the kitchen set.
#   benchmarks/intent/measure.sh [OUT]     (from anywhere; OUT defaults to benchmarks/intent/runs)
# Per-item results go to OUT/<set>.jsonl as they finish: a rerun resumes where it stopped
# (delete the files to measure again after a code change). Tables: OUT/<set>.md; the items that
# are not strictly right: OUT/<set>-failures.md; machine load before and after: OUT/load.txt.
set -euo pipefail
cd "$(dirname "$0")/../.."
OUT=${1:-benchmarks/intent/runs}
OBTEA=${OBTEA:-.venv/bin/obtea}
mkdir -p "$OUT"
echo "start: $(uptime) ($(nproc) cores, commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown))" >> "$OUT/load.txt"
for set in test dev pddl-dev; do
  "$OBTEA" bench intent --set "$set" --ablation --jsonl "$OUT/$set.jsonl" --markdown "$OUT/$set.md"
  "$OBTEA" bench intent --set "$set" --ablation --jsonl "$OUT/$set.jsonl" --failures --no-progress \
    | sed -n '/^| setting | item /,$p' > "$OUT/$set-failures.md"
  echo "$set done: $(uptime)" >> "$OUT/load.txt"
done
