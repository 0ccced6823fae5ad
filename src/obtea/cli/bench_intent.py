"""``obtea bench intent``: goal-interpretation accuracy on an instruction set.

Registered by ``obtea bench`` (:mod:`obtea.cli.bench`) through :func:`register`. Prints the
paper's table (GA after 0/1/5 feedback rounds, IA as logical equivalence, the reference's
lenient literal-inclusion IA, seconds per item) per difficulty, or ``{"rows": [...]}`` with
``--json``. ``--set`` chooses the items: ``test`` (the paper's 100 café instructions),
``dev`` (the café development set), ``pddl-dev`` (the kitchen example's instructions) or a
folder of instruction files for ``--domain``.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from tqdm import tqdm

from ..domain import Domain, load_domain
from ..domain.cafe import load_cafe_domain
from ..domain.native import read_lexicon
from ..errors import ObteaError
from ..fileio import atomic_write_text
from ..intent.dataset import (
    DIFFICULTIES,
    Example,
    cafe_dev_instructions,
    cafe_instructions,
    read_instruction_folder,
)
from ..intent.evaluation import (
    DEFAULT_LEVELS,
    ResultsFile,
    Setting,
    evaluate,
    failures_table,
    markdown_table,
    summarize,
)
from ..intent.interpreter import DEFAULT_SHOTS, Pipeline
from .commands import BENCHES
from .common import add_command, output_path, print_json
from .interpret import add_backend_arguments, add_domain_arguments, add_prompt_arguments, backend_from_args

SETS = ("test", "dev", "pddl-dev")
#: The pipelines of the ablation: structure alone, + model ranking, + feedback, the paper's.
ABLATION = (Pipeline.STRUCTURE.value, Pipeline.RANKED.value, Pipeline.FULL.value, Pipeline.LEGACY.value)
#: The kitchen example of a source checkout (the pddl-dev set); not part of an installed package.
KITCHEN = Path(__file__).resolve().parents[3] / "examples" / "pddl" / "kitchen"


def register(benches: argparse._SubParsersAction) -> None:
    parser = add_command(
        benches, "intent", handle,
        help=BENCHES["intent"],
        description=(
            "Interpret an instruction set and score the goals: GA-fF = grammatical within f\n"
            "feedback rounds; IA = logically equivalent to the ground truth after the last round;\n"
            "the lenient IA is the reference's literal inclusion; seconds per item, median and mean.\n"
            "Rows per difficulty and overall. Demonstrations are chosen leave-one-goal-out: never\n"
            "one whose goal is equivalent to the item's.\n\n"
            "examples:\n"
            "  obtea bench intent --shots 0,1,5 --jsonl intent.jsonl --transcript intent-transcript.jsonl\n"
            "  obtea bench intent --set dev --shots 5 --retrieve\n"
            "  obtea bench intent --backend replay --transcript intent-transcript.jsonl --shots 5\n"
            "  obtea bench intent --shots 5 --retrieve --no-grammar --difficulty hard --limit 10"
        ),
    )
    parser.add_argument("--set", default="test", metavar="NAME|DIR", dest="item_set",
                        help="test: the paper's 100 café instructions (default); dev: the café "
                             "development set (72); pddl-dev: the kitchen example's 20 (from a "
                             "source checkout); or a folder of {easy,medium,hard}_instr_goal.txt "
                             "for --domain")
    add_domain_arguments(parser)
    add_backend_arguments(parser)
    add_prompt_arguments(parser, single=False)
    parser.add_argument("--shots", metavar="LIST",
                        help="comma-separated demonstration counts, one setting each (default 0,1,5; "
                             f"with --ablation {DEFAULT_SHOTS}, as obtea interpret)")
    parser.add_argument("--feedback", default=",".join(map(str, DEFAULT_LEVELS)), metavar="LIST",
                        help="feedback levels f reported as GA-fF/IA-fF (default 0,1,5); the "
                             "interpreter runs up to the largest")
    parser.add_argument("--mixed", action="store_true",
                        help="fixed demonstrations alternate easy, medium, hard (as obtea interpret "
                             "does) instead of being those of the item's difficulty (the paper's)")
    parser.add_argument("--ablation", action="store_true",
                        help=f"one setting per pipeline ({', '.join(ABLATION)}) instead of --pipeline, "
                             "with the demonstrations of obtea interpret (alternating fixed ones, "
                             "never chosen by the item's difficulty) unless --retrieve")
    parser.add_argument("--runs", type=int, default=1, metavar="N",
                        help="repetitions of every setting, averaged (default 1: the embedded model "
                             "is deterministic; the paper used 5 with a sampling model)")
    parser.add_argument("--difficulty", default=",".join(DIFFICULTIES), metavar="LIST",
                        help="comma-separated difficulties (default easy,medium,hard)")
    parser.add_argument("--limit", type=int, metavar="N",
                        help="only the first N items of each difficulty (default all)")
    parser.add_argument("--jsonl", metavar="FILE", type=output_path,
                        help="per-item results, one JSON object a line, written as they finish; "
                             "a rerun skips the items already in it")
    parser.add_argument("--markdown", metavar="FILE", type=output_path, help="also write the table to FILE")
    parser.add_argument("--json", action="store_true", help='print one JSON object {"rows": [...]}')
    parser.add_argument("--failures", action="store_true",
                        help="after the table, list the items whose goal is not equivalent to the "
                             "ground truth (with --json: a \"failures\" list of result objects)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")


def _int_list(text: str, option: str) -> list[int]:
    try:
        values = [int(part) for part in text.split(",") if part.strip()]
    except ValueError:
        raise ObteaError(f"{option} takes comma-separated whole numbers, not {text!r}") from None
    if not values or any(v < 0 for v in values):
        raise ObteaError(f"{option} needs numbers ≥ 0, got {text!r}")
    return list(dict.fromkeys(values))


def _difficulties(text: str) -> tuple[str, ...]:
    chosen = tuple(dict.fromkeys(part.strip() for part in text.split(",") if part.strip()))
    unknown = [d for d in chosen if d not in DIFFICULTIES]
    if unknown or not chosen:
        raise ObteaError(f"--difficulty takes {', '.join(DIFFICULTIES)}, not {text!r}")
    return chosen


def evaluation_set(name: str, domain_spec: str = "cafe", problem: str | None = None) -> tuple[Domain, list[Example]]:
    """The domain and items of ``--set``: a named set (which brings its domain), or a folder of
    instruction files over ``domain_spec``."""
    if name in SETS and (domain_spec != "cafe" or problem is not None):
        raise ObteaError(f"--set {name} brings its own domain; --domain and --problem are for a folder set")
    if name in ("test", "dev"):
        return load_cafe_domain(), cafe_instructions() if name == "test" else cafe_dev_instructions()
    if name == "pddl-dev":
        if not KITCHEN.is_dir():
            raise ObteaError(
                "--set pddl-dev needs the source checkout's examples/pddl/kitchen; give its instructions "
                "folder with --set DIR --domain domain.pddl --problem p01.pddl instead"
            )
        domain = load_domain(KITCHEN / "domain.pddl", KITCHEN / "p01.pddl")
        return domain, read_instruction_folder(KITCHEN / "instructions", prefix="kitchen-")
    folder = Path(name)
    if not folder.is_dir():
        raise ObteaError(f"--set takes {', '.join(SETS)} or a folder of instruction files, not {name!r}")
    return load_domain(domain_spec, problem), read_instruction_folder(folder, prefix="custom-")


def settings_from_args(args: argparse.Namespace) -> tuple[list[Setting], list[int]]:
    """The settings to run (one per pipeline and shot count) and the feedback levels to report."""
    default_shots = str(DEFAULT_SHOTS) if args.ablation else "0,1,5"
    shots = _int_list(args.shots or default_shots, "--shots")
    levels = sorted(_int_list(args.feedback, "--feedback"))
    pipelines = ABLATION if args.ablation else (args.pipeline,)
    mixed = (args.mixed or args.ablation) and not args.retrieve
    settings = [
        Setting(k, retrieve=args.retrieve and k > 0, grammar=not args.no_grammar,
                narrow=not args.no_narrow, max_feedback=levels[-1], mixed=mixed and k > 0, pipeline=pipeline)
        for pipeline in pipelines
        for k in shots
    ]
    return settings, levels


def handle(args: argparse.Namespace) -> int:
    settings, levels = settings_from_args(args)
    if args.runs < 1:
        raise ObteaError("--runs must be at least 1")
    if args.limit is not None and args.limit < 1:
        raise ObteaError("--limit must be at least 1")
    domain, everything = evaluation_set(args.item_set, args.domain, args.problem)
    if args.lexicon:
        read_lexicon(args.lexicon, domain)
    chosen = _difficulties(args.difficulty)
    items = []
    for difficulty in chosen:
        group = [item for item in everything if item.difficulty == difficulty]
        items.extend(group[: args.limit] if args.limit else group)
    if not items:
        raise ObteaError(f"--set {args.item_set} has no {'/'.join(chosen)} items")
    backend = backend_from_args(args)
    results_file = ResultsFile(args.jsonl) if args.jsonl else None
    with tqdm(total=len(settings) * args.runs * len(items), file=sys.stderr, unit="item",
              disable=args.no_progress, desc="intent") as bar:
        results = evaluate(items, domain, backend, settings, runs=args.runs,
                           results_file=results_file, pool_items=everything,
                           on_result=lambda _result: bar.update())
    rows = summarize(results, settings, levels)
    table = markdown_table(rows, levels)
    if args.markdown:
        atomic_write_text(args.markdown, table)
    top = levels[-1]
    if args.json:
        data: dict = {"rows": rows}
        if args.failures:
            data["failures"] = [r.to_json() for r in results if not r.correct_at(top)]
        print_json(data)
    else:
        sys.stdout.write(table)
        if args.failures:
            sys.stdout.write("\n" + failures_table(results, settings, top))
    return 0
