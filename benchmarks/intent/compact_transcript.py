"""Shrink a recorded transcript to what replay needs: key, backend, grammar hash and answer.

A full transcript stores every conversation (the prompt is ~3 KB and repeats in every record);
replay only looks up the key (the sha256 of the messages and the grammar) and returns the answer.
The prompts are rebuilt by the code at replay time, so a compacted transcript still only
answers exactly the recorded prompts.

    .venv/bin/python benchmarks/intent/compact_transcript.py FULL.jsonl COMPACT.jsonl
"""

from __future__ import annotations

import json
import sys

from obtea.fileio import atomic_write_text
from obtea.intent.backends import read_transcript

KEPT = ("key", "backend", "grammar_sha256", "answer")


def main(source: str, target: str) -> int:
    records = [record for group in read_transcript(source).values() for record in group]
    lines = [json.dumps({k: r.get(k) for k in KEPT}, ensure_ascii=False, sort_keys=True) for r in records]
    atomic_write_text(target, "".join(line + "\n" for line in lines))
    print(f"{target}: {len(lines)} exchanges")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
