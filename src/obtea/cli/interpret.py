"""``obtea interpret``: an instruction in, a checked goal formula and its DNF out.

The options that choose the model and the prompt are shared with ``obtea solve`` and
``obtea bench intent`` (:func:`add_backend_arguments`, :func:`add_prompt_arguments`).
"""

from __future__ import annotations

import argparse
import sys

from ..domain import Domain, load_domain
from ..domain.native import read_lexicon
from ..errors import LimitExceededError, ObteaError
from ..intent.backends import Backend, LazyBackend, make_backend
from ..intent.backends.openai_compat import DEFAULT_TIMEOUT
from ..intent.dataset import read_examples
from ..intent.feedback import describe
from ..intent.interpreter import (
    DEFAULT_MAX_FEEDBACK,
    DEFAULT_PIPELINE,
    DEFAULT_SHOTS,
    Interpretation,
    Pipeline,
    interpret,
)
from ..logic import to_text
from .commands import COMMANDS
from .common import add_command, declare_domain_and_problem, output_path, print_json

BACKENDS = ("embedded", "openai", "replay")
#: The longest instruction read (docs/ERRORS.md): a request to a robot is a few sentences;
#: the clause analysis grows faster than the text, so a page of it would take minutes.
MAX_INSTRUCTION = 2_000


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_command(
        subparsers, "interpret", handle,
        help=COMMANDS["interpret"],
        description=(
            "Read the goal of an instruction from its words (the domain's lexicon and the clause\n"
            "structure); where that finds nothing, ask the language model and, while its answer is\n"
            "invalid or asks for something the instruction does not, tell it what is wrong (up to\n"
            "--feedback rounds). --pipeline chooses the stages. Exit code 1 when no valid goal came out.\n\n"
            "examples:\n"
            '  obtea interpret "Could you bring me a coffee at table one?"\n'
            '  obtea interpret "Turn on the AC" --retrieve --shots 5 --json\n'
            '  obtea interpret "Bring water to table 2" --backend openai --base-url http://localhost:8080/v1'
        ),
    )
    parser.add_argument("instruction", help="what the person asks, in their words")
    add_domain_arguments(parser)
    add_backend_arguments(parser)
    add_prompt_arguments(parser)
    parser.add_argument("--json", action="store_true",
                        help="print one JSON object: goal, dnf, valid, attempts (answers and errors), "
                             "anchors, confidence, ungrounded, warnings")


def add_domain_arguments(parser: argparse.ArgumentParser) -> None:
    """``--domain`` (default ``cafe``), ``--problem`` and ``--lexicon``: the domain an
    instruction is read against, with its words."""
    declare_domain_and_problem(parser, default="cafe")
    parser.add_argument("--lexicon", metavar="FILE",
                        help="TOML file of words for the domain ([synonyms], [lexicon.<Predicate>], "
                             "[related]; see docs/DOMAINS.md); its entries win")


def domain_from_args(args: argparse.Namespace) -> Domain:
    """The domain of ``--domain``/``--problem`` with the words of ``--lexicon``."""
    domain = load_domain(args.domain, args.problem)
    if getattr(args, "lexicon", None):
        read_lexicon(args.lexicon, domain)
    return domain


def add_backend_arguments(parser: argparse.ArgumentParser) -> None:
    """``--backend``, ``--model``, ``--base-url`` and ``--transcript``."""
    parser.add_argument("--backend", choices=BACKENDS, default="embedded",
                        help="embedded: the offline Gemma 3 270M model (default); openai: an "
                             "OpenAI-compatible server; replay: answers from a --transcript")
    parser.add_argument("--model", metavar="PATH",
                        help="GGUF file of the embedded backend, or the model name of a server")
    parser.add_argument("--base-url", metavar="URL", help="server URL of the openai backend")
    parser.add_argument("--transcript", metavar="FILE", type=output_path,
                        help="JSONL transcript: answers are read from it with --backend replay, "
                             "and appended to it otherwise")
    parser.add_argument("--timeout", type=float, metavar="SECONDS",
                        help=f"openai backend: seconds one answer may take, retries included "
                             f"(default {DEFAULT_TIMEOUT:g})")


def add_prompt_arguments(parser: argparse.ArgumentParser, *, single: bool = True) -> None:
    """``--shots``, ``--retrieve``, ``--no-grammar``, ``--no-narrow``, ``--feedback``, ``--demonstrations``.

    ``single=False`` leaves out ``--shots`` and ``--feedback`` (the benchmark takes lists).
    """
    if single:
        parser.add_argument("--shots", type=int, default=DEFAULT_SHOTS, metavar="K",
                            help=f"few-shot demonstrations in the prompt (default {DEFAULT_SHOTS})")
        parser.add_argument("--feedback", type=int, default=DEFAULT_MAX_FEEDBACK, metavar="N",
                            help=f"feedback rounds after an invalid answer (default {DEFAULT_MAX_FEEDBACK})")
        parser.add_argument("--demonstrations", metavar="FILE",
                            help="demonstration pool ('Instruction: …' / 'Goal: …' blocks) instead of "
                                 "the domain's shipped one")
    parser.add_argument("--pipeline", choices=[p.value for p in Pipeline], default=None,
                        help="structure: lexicon and clause analysis only; ranked: + the model ranks "
                             "ambiguous readings and writes the goal where the structure finds none; "
                             "full (default): + checkers and feedback; llm: the model writes every goal "
                             "(with anchoring); legacy: the paper's pipeline, no anchoring")
    parser.add_argument("--retrieve", action="store_true",
                        help="choose the demonstrations most similar to the instruction (TF-IDF) "
                             "instead of fixed ones")
    parser.add_argument("--no-grammar", action="store_true",
                        help="do not constrain the answer with the domain's goal grammar")
    parser.add_argument("--no-narrow", action="store_true",
                        help="offer every object in the grammar, not only those the instruction mentions")


def backend_from_args(args: argparse.Namespace) -> Backend:
    """The backend the arguments choose, recording to ``--transcript`` unless it replays it."""
    if args.timeout is not None and args.backend != "openai":
        raise ObteaError("--timeout applies to --backend openai")
    if args.backend == "replay":
        if not args.transcript:
            raise ObteaError("--backend replay needs --transcript FILE (a recorded JSONL transcript)")
        if args.model or args.base_url:
            raise ObteaError("--model and --base-url do not apply to --backend replay")
        return make_backend("replay", transcript=args.transcript)
    if args.backend == "embedded":  # load the model only if a stage needs it
        return LazyBackend(lambda: make_backend("embedded", model=args.model, record=args.transcript), "embedded")
    return make_backend(args.backend, model=args.model, base_url=args.base_url, record=args.transcript,
                        timeout=args.timeout)


def check_counts(args: argparse.Namespace) -> None:
    for option in ("shots", "feedback"):
        value = getattr(args, option, 0)
        if isinstance(value, int) and value < 0:
            raise ObteaError(f"--{option} must be 0 or more, not {value}")


def interpret_from_args(instruction: str, domain: Domain, args: argparse.Namespace) -> Interpretation:
    """Run the interpreter as the shared options say."""
    if len(instruction) > MAX_INSTRUCTION:
        raise LimitExceededError(f"the instruction has {len(instruction):,} characters; at most "
                                 f"{MAX_INSTRUCTION:,} are read (say one request at a time)")
    check_counts(args)
    pool = read_examples(args.demonstrations, "custom") if args.demonstrations else None
    return interpret(
        instruction, domain, backend_from_args(args), shots=args.shots, retrieve=args.retrieve,
        grammar=not args.no_grammar, narrow_objects=not args.no_narrow, max_feedback=args.feedback,
        pool=pool, pipeline=args.pipeline or DEFAULT_PIPELINE,
    )


class InvalidInterpretation(ObteaError):
    """No valid goal after every feedback round; the message lists the attempts."""

    def __init__(self, result: Interpretation):
        self.result = result
        if not result.attempts:
            reasons = result.warnings or ["the structure found no request (try --pipeline full for the model)"]
            super().__init__(f"no goal for {result.instruction!r}: " + "; ".join(reasons))
            return
        lines = [f"no valid goal for {result.instruction!r} after {len(result.attempts)} attempt(s):"]
        for index, attempt in enumerate(result.attempts):
            problems = "; ".join(describe(p) for p in attempt.problems)
            lines.append(f"  {index}: {attempt.answer!r}: {problems}")
        lines += [f"  note: {warning}" for warning in result.warnings]
        super().__init__("\n".join(lines))


def print_interpretation(result: Interpretation) -> None:
    """Goal, DNF and (when it took feedback) the attempts, for people."""
    out = sys.stdout
    if len(result.attempts) > 1:
        out.write("attempts:\n")
        for index, attempt in enumerate(result.attempts):
            verdict = "valid" if attempt.valid else "; ".join(describe(p) for p in attempt.problems)
            out.write(f"  {index}: {attempt.answer}  ({verdict})\n")
    out.write(f"goal: {to_text(result.goal)}\n")
    out.write(f"goal (DNF): {' | '.join(' & '.join(term) for term in result.to_json()['dnf'])}\n")
    if result.confidence is not None:
        out.write(f"confidence: {result.confidence:.2f} ({result.source})\n")
        for literal, anchor in result.anchors.items():
            out.write(f"  {literal}  <-  \"{anchor.text}\"\n")
        for warning in result.warnings:
            out.write(f"warning: {warning}\n")


def handle(args: argparse.Namespace) -> int:
    domain = domain_from_args(args)
    result = interpret_from_args(args.instruction, domain, args)
    if args.json:
        print_json(result.to_json())
        if not result.valid:
            raise InvalidInterpretation(result)
        return 0
    if not result.valid:
        raise InvalidInterpretation(result)
    print_interpretation(result)
    return 0
