"""EAI goal interpretation (Li et al., "Embodied Agent Interface", NeurIPS 2024) scored offline.

A task is a person's words, a PDDL domain and problem, and the gold goal. The words go to the
interpreter (:func:`obtea.intent.interpreter.interpret`) with the task's domain and problem;
the literals of its answer are compared with the gold goal's by EAI's micro precision, recall
and F1, summed over the tasks of a suite and split as EAI splits them: *state* literals (one
argument: ``on computer``, ``not dusty sweater_n_01_1``), *relation* literals (two or more:
``inside character home_office``) and overall.

The data folder (``--data``) holds ``goal_interpretation/{virtualhome,behavior}_dev.jsonl`` and
the suites' PDDL files beside them (``virtualhome/virtualhome.pddl``, ``behavior/behavior.pddl``
and the problems each task names):

* VirtualHome: the input is the task's name and the description ("Browse internet. I walk to
  ..."); the gold goal is the problem's ``:goal`` (tasks whose goal is empty are not scored,
  as in EAI).
* BEHAVIOR: the input is the instruction; the gold goal is ``goal_conditions``, conditions that
  must all hold, each a list of options (groundings); for each condition the option that
  overlaps the answer most is the one scored (ties: the shorter, then the first).

An answer with several DNF terms is scored by its first term (the reading the interpreter put
first). Literals are compared as lower-case ``[not ]predicate arg ...`` strings.
"""

from __future__ import annotations

import json
import logging
import os
import re
import statistics
import time
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..errors import ObteaError
from ..logic import Formula, dnf

log = logging.getLogger(__name__)

SUITES = ("virtualhome", "behavior")
#: The suite's domain file, relative to the data folder.
DOMAIN_FILES = {"virtualhome": "virtualhome/virtualhome.pddl", "behavior": "behavior/behavior.pddl"}
#: The suite's task list, relative to the data folder.
TASK_FILES = {suite: f"goal_interpretation/{suite}_dev.jsonl" for suite in SUITES}  # what marks a data folder
#: Where the data folder is looked for above the repository: ``<ancestor>/shared/datasets/eai``.
DATA_RELATIVE = Path("shared") / "datasets" / "eai"
DATA_ENVIRONMENT = "OBTEA_EAI_DATA"
CATEGORIES = ("state", "relation")
#: Published overall F1 (EAI Table 3): VirtualHome, BEHAVIOR.
PUBLISHED_F1 = {
    "Claude-3.5 Sonnet": (33.0, 82.7),
    "Claude-3 Opus": (31.4, 77.0),
    "Claude-3 Haiku": (28.0, 52.5),
    "Cohere Command R": (36.7, 36.0),
}

Option = frozenset[str]
Condition = tuple[Option, ...]


def default_data_dir(start: Path | None = None) -> Path | None:
    """The EAI data folder: ``$OBTEA_EAI_DATA``, else ``shared/datasets/eai`` beside the
    repository or beside one of its parent folders; ``None`` when none exists."""
    configured = os.environ.get(DATA_ENVIRONMENT)
    if configured:
        return Path(configured)
    repository = start or Path(__file__).resolve().parents[3]
    for folder in repository.parents:
        candidate = folder / DATA_RELATIVE
        if candidate.is_dir():
            return candidate
    return None


def resolve_data_dir(given: str | None) -> Path:
    """The data folder of ``--data`` (or the default), checked to hold the task lists."""
    folder = Path(given) if given else default_data_dir()
    if folder is None:
        raise ObteaError(
            f"no EAI data folder found (looked for ../{DATA_RELATIVE} above the repository); "
            f"give it with --data DIR or ${DATA_ENVIRONMENT}"
        )
    if not folder.is_dir():
        raise ObteaError(f"--data {folder}: no such folder")
    missing = [name for name in TASK_FILES.values() if not (folder / name).is_file()]
    if len(missing) == len(TASK_FILES):
        raise ObteaError(f"--data {folder}: not an EAI data folder (no {' or '.join(TASK_FILES.values())})")
    return folder


@dataclass(frozen=True)
class EaiTask:
    """One task: its id, the words given to the interpreter, its problem file (relative to the
    data folder) and, for BEHAVIOR, the gold conditions (``None``: the problem's ``:goal``)."""

    suite: str
    id: str
    instruction: str
    problem: str
    conditions: tuple[Condition, ...] | None = None


def task_file(suite: str, task_set: str = "dev") -> str:
    """Where ``suite``'s tasks of ``task_set`` lie in the data folder: the development sets are
    ``dev``; a held-out set laid beside them in the same form (``virtualhome_test.jsonl``) is
    run with ``--set test``."""
    return f"goal_interpretation/{suite}_{task_set}.jsonl"


def read_tasks(data: Path, suite: str, task_set: str = "dev") -> list[EaiTask]:
    """The tasks of ``suite`` (of ``task_set``) in file order."""
    if suite not in SUITES:
        raise ObteaError(f"unknown EAI suite {suite!r}; expected one of {', '.join(SUITES)}")
    if not re.fullmatch(r"[A-Za-z0-9_-]+", task_set):
        raise ObteaError(f"--set {task_set!r}: a set is named by letters, digits, '-' and '_' (e.g. dev)")
    path = data / task_file(suite, task_set)
    if not path.is_file():
        raise ObteaError(f"{path}: the {suite} task list is missing from the data folder")
    tasks: list[EaiTask] = []
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        if not line.strip():
            continue
        try:
            tasks.append(_task(suite, json.loads(line)))
        except (json.JSONDecodeError, KeyError, TypeError, ValueError) as err:
            raise ObteaError(f"{path}:{number}: not an EAI {suite} task ({err})") from None
    return tasks


def _task(suite: str, record: dict[str, Any]) -> EaiTask:
    if suite == "virtualhome":
        task, description = record["task"].strip(), record["description"].strip()
        instruction = f"{task}. {description}" if not task.endswith(".") else f"{task} {description}"
        return EaiTask(suite, str(record["id"]), instruction, record["problem"])
    conditions = tuple(
        tuple(frozenset(canonical(text) for text in option) for option in condition)
        for condition in record["goal_conditions"]
    )
    if any(not condition for condition in conditions):
        raise ValueError("a goal condition without options")
    return EaiTask(suite, str(record["id"]), record["instruction"].strip(), record["problem"], conditions)


def canonical(literal: str) -> str:
    """A literal as compared: lower case, single spaces (``"not open jar_n_01_1"``)."""
    return " ".join(literal.lower().split())


def formula_literals(goal: Formula | None) -> list[str]:
    """The literals of ``goal``'s first DNF term (none for no goal), in canonical form."""
    if goal is None:
        return []
    terms = dnf(goal)
    if not terms:
        return []
    literals = sorted(terms[0], key=str)
    return [canonical(("" if lit.positive else "not ") + " ".join((lit.atom.predicate, *lit.atom.args)))
            for lit in literals]


def category(literal: str) -> str:
    """``state`` for a literal over one object (or none), ``relation`` for two or more."""
    words = literal.split()
    if words and words[0] == "not":
        words = words[1:]
    return "state" if len(words) <= 2 else "relation"


def gold_literals(conditions: Sequence[Condition], answer: set[str]) -> set[str]:
    """The gold literals: for each condition the option that overlaps ``answer`` most (ties:
    the shorter option, then the first), all of them together."""
    chosen: set[str] = set()
    for condition in conditions:
        best = max(enumerate(condition), key=lambda item: (len(item[1] & answer), -len(item[1]), -item[0]))[1]
        chosen |= best
    return chosen


@dataclass
class Counts:
    """True positives, false positives and false negatives of one category."""

    tp: int = 0
    fp: int = 0
    fn: int = 0

    def add(self, other: Counts) -> None:
        self.tp, self.fp, self.fn = self.tp + other.tp, self.fp + other.fp, self.fn + other.fn

    def scores(self) -> dict[str, float | None]:
        """Precision, recall and F1 in percent (``None`` where the denominator is zero)."""
        precision = 100.0 * self.tp / (self.tp + self.fp) if self.tp + self.fp else None
        recall = 100.0 * self.tp / (self.tp + self.fn) if self.tp + self.fn else None
        if precision is None or recall is None:
            f1 = None
        else:
            f1 = 2 * precision * recall / (precision + recall) if precision + recall else 0.0
        return {"precision": precision, "recall": recall, "f1": f1}


def score_answer(answer: Sequence[str], gold: set[str]) -> dict[str, Counts]:
    """Counts per category and overall of ``answer`` against ``gold``."""
    predicted = set(answer)
    counts = {name: Counts() for name in (*CATEGORIES, "overall")}
    for literal in predicted:
        bucket = counts[category(literal)]
        if literal in gold:
            bucket.tp += 1
        else:
            bucket.fp += 1
    for literal in gold - predicted:
        counts[category(literal)].fn += 1
    for name in CATEGORIES:
        counts["overall"].add(counts[name])
    return counts


@dataclass(frozen=True)
class InterpreterSettings:
    """How the interpreter runs: its pipeline and backend options (picklable, so that a worker
    process builds its own backend once)."""

    pipeline: str
    backend: str = "embedded"
    model: str | None = None
    base_url: str | None = None
    transcript: str | None = None
    timeout: float | None = None


_BACKENDS: dict[InterpreterSettings, Any] = {}


def _backend(settings: InterpreterSettings):
    """The worker's backend for ``settings``, built on first use (the embedded model loads
    only when a stage asks it)."""
    if settings not in _BACKENDS:
        from ..intent.backends import LazyBackend, make_backend

        if settings.backend == "replay":
            _BACKENDS[settings] = make_backend("replay", transcript=settings.transcript)
        elif settings.backend == "embedded":
            _BACKENDS[settings] = LazyBackend(
                lambda: make_backend("embedded", model=settings.model, record=settings.transcript), "embedded")
        else:
            _BACKENDS[settings] = make_backend(settings.backend, model=settings.model, base_url=settings.base_url,
                                               record=settings.transcript, timeout=settings.timeout)
    return _BACKENDS[settings]


@dataclass(frozen=True)
class EaiJob:
    """Interpret one task and score the answer (a :class:`~obtea.bench.runner.Job`)."""

    task: EaiTask
    data: str
    settings: InterpreterSettings

    @property
    def key(self) -> tuple:
        return ("eai", self.task.suite, self.task.id, self.settings.pipeline)

    def run(self) -> list[dict[str, Any]]:
        from ..domain import load_domain
        from ..intent.interpreter import interpret

        data = Path(self.data)
        row: dict[str, Any] = {"suite": self.task.suite, "id": self.task.id, "pipeline": self.settings.pipeline}
        started = time.perf_counter()
        try:
            domain = load_domain(data / DOMAIN_FILES[self.task.suite], data / self.task.problem)
        except ObteaError as err:
            if self.task.conditions is None:  # the gold goal is in the file: nothing to score against
                return [{**row, "scored": False, "error": f"cannot load the problem: {err}"}]
            # the gold goal is known: the task counts, with no answer
            row["error"] = f"cannot load the problem: {err}"
            return [self._scored(row, self.task.conditions, [], 0.0)]
        row["load_seconds"] = round(time.perf_counter() - started, 4)
        conditions = self.task.conditions
        if conditions is None:
            conditions = tuple((frozenset({literal}),) for literal in formula_literals(domain.goal))
        if not conditions:
            return [{**row, "scored": False, "error": "the gold goal is empty (not scored, as in EAI)"}]
        started = time.perf_counter()
        answer: list[str] = []
        try:
            result = interpret(self.task.instruction, domain, _backend(self.settings), pipeline=self.settings.pipeline)
            answer = formula_literals(result.goal)
            row.update(source=result.source, confidence=result.confidence, warnings=result.warnings)
        except ObteaError as err:
            row["error"] = str(err)
        return [self._scored(row, conditions, answer, time.perf_counter() - started)]

    @staticmethod
    def _scored(row: dict[str, Any], conditions: Sequence[Condition], answer: list[str],
                seconds: float) -> dict[str, Any]:
        """``row`` with the answer, the gold literals chosen for it and the counts."""
        row["seconds"] = round(seconds, 4)
        gold = gold_literals(conditions, set(answer))
        counts = score_answer(answer, gold)
        row.update(
            scored=True, answer=answer, gold=sorted(gold), exact=set(answer) == gold,
            **{f"{kind}_{name}": getattr(counts[name], kind) for name in counts for kind in ("tp", "fp", "fn")},
        )
        return row


def eai_jobs(tasks: Sequence[EaiTask], data: Path, settings: InterpreterSettings) -> Iterator[EaiJob]:
    for task in tasks:
        yield EaiJob(task, str(data), settings)


@dataclass
class SuiteSummary:
    """The scores of one suite: counts per category, exact matches, tasks, timing."""

    suite: str
    pipeline: str
    counts: dict[str, Counts] = field(default_factory=lambda: {n: Counts() for n in (*CATEGORIES, "overall")})
    tasks: int = 0
    unscored: int = 0
    exact: int = 0
    no_goal: int = 0
    errors: int = 0
    seconds: list[float] = field(default_factory=list)

    def to_json(self) -> dict[str, Any]:
        row: dict[str, Any] = {"suite": self.suite, "pipeline": self.pipeline, "tasks": self.tasks,
                               "unscored": self.unscored, "exact": self.exact, "no_goal": self.no_goal,
                               "errors": self.errors}
        for name, counts in self.counts.items():
            for measure, value in counts.scores().items():
                row[f"{name}_{measure}"] = None if value is None else round(value, 1)
        row["median_seconds"] = round(statistics.median(self.seconds), 4) if self.seconds else None
        row["mean_seconds"] = round(statistics.fmean(self.seconds), 4) if self.seconds else None
        return row


def summarize(rows: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """One summary row per suite and pipeline, in the order they first appear."""
    summaries: dict[tuple[str, str], SuiteSummary] = {}
    for row in rows:
        key = (row["suite"], row["pipeline"])
        summary = summaries.setdefault(key, SuiteSummary(*key))
        if not row.get("scored"):
            summary.unscored += 1
            continue
        summary.tasks += 1
        summary.exact += bool(row["exact"])
        summary.no_goal += not row["answer"]
        summary.errors += "error" in row
        summary.seconds.append(row["seconds"])
        for name, counts in summary.counts.items():
            counts.add(Counts(row[f"tp_{name}"], row[f"fp_{name}"], row[f"fn_{name}"]))
    return [summary.to_json() for summary in summaries.values()]


def _percent(value: float | None) -> str:
    return "-" if value is None else f"{value:.1f}"


def table(summary: Sequence[dict[str, Any]]) -> str:
    """The markdown table of :func:`summarize`'s rows."""
    header = ("| suite | pipeline | tasks | state P / R / F1 | relation P / R / F1 | overall P / R / F1 "
              "| exact | no goal | median s |\n|---|---|---:|---|---|---|---:|---:|---:|\n")
    lines = []
    for row in summary:
        cells = [" / ".join(_percent(row[f"{name}_{m}"]) for m in ("precision", "recall", "f1"))
                 for name in (*CATEGORIES, "overall")]
        median = "-" if row["median_seconds"] is None else f"{row['median_seconds']:.3f}"
        lines.append(f"| {row['suite']} | {row['pipeline']} | {row['tasks']} | {' | '.join(cells)} "
                     f"| {row['exact']} | {row['no_goal']} | {median} |\n")
    return header + "".join(lines)


def task_table(rows: Sequence[dict[str, Any]]) -> str:
    """One line per task: its id, true/false positives and false negatives, exact, answer."""
    lines = ["| suite | id | tp | fp | fn | exact | answer |\n|---|---|---:|---:|---:|---|---|\n"]
    for row in rows:
        if not row.get("scored"):
            lines.append(f"| {row['suite']} | {row['id']} | | | | | ({row.get('error', 'not scored')}) |\n")
            continue
        answer = ", ".join(row["answer"]) or "(no goal)"
        lines.append(f"| {row['suite']} | {row['id']} | {row['tp_overall']} | {row['fp_overall']} "
                     f"| {row['fn_overall']} | {'yes' if row['exact'] else 'no'} | {answer} |\n")
    return "".join(lines)
