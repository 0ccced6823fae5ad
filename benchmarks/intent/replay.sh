#!/usr/bin/env bash
# Re-score the recorded goal-interpretation runs of docs/INTENT.md without a model: every
# setting is replayed from its transcript and its table compared with the recorded one.
#   benchmarks/intent/replay.sh            (from the repository root; about a minute)
# The recording commands were the same with --backend embedded (the default) and
# --transcript/--markdown/--jsonl naming the files of this folder.
set -euo pipefail
cd "$(dirname "$0")/../.."
HERE=benchmarks/intent
status=0
check() {  # name, flags...
  name=$1; shift
  if .venv/bin/obtea bench intent --backend replay --transcript "$HERE/transcripts/$name.jsonl" \
       --no-progress "$@" | diff -q - "$HERE/tables/$name.md" >/dev/null; then
    echo "$name: same table"
  else
    echo "$name: DIFFERENT table"; status=1
  fi
}
check grammar-retrieved --shots 5,1 --retrieve
check grammar-fixed --shots 5,1,0
check nogrammar-retrieved --shots 5,1 --retrieve --no-grammar
check nogrammar-fixed --shots 5,1,0 --no-grammar
check allobjects-retrieved --shots 5 --retrieve --no-narrow
check allobjects-fixed --shots 5,1,0 --no-narrow
check grammar-mixed --shots 5,1 --mixed
exit $status
