"""Evaluating goal interpretation on instruction → goal items, with the paper's metrics.

For each item the interpreter runs with up to ``max_feedback`` feedback rounds; the result
keeps the index ``t`` of the first grammatical answer (REFERENCE §5.5):

* **GA-fF** (grammatical accuracy after f feedback rounds) is 1 when ``t <= f``;
* **IA-fF** (interpretation accuracy) is 1 when ``t <= f`` and that answer is *logically
  equivalent* to the ground truth (:func:`obtea.logic.equivalent`);
* **IA-lenient** is the reference's "literal inclusion": every literal of the ground truth's DNF
  occurs somewhere in the answer's DNF, whatever the ``&``/``|`` structure and extra literals;
* **asks** is the share of items for which ``obtea "..."`` would ask before planning (low
  confidence or a word naming nothing in the domain), **silent errors** the share given a wrong
  goal *without* that question — the mistakes a user would not be warned of (no goal at all is
  an error message, not silent).

A table row is the mean over items of one difficulty (and over all items), averaged over
runs (the mean of the per-run means), with the median and mean seconds per item. Results are
one JSON object per item and run, written as they are produced, so an interrupted evaluation
resumes where it stopped.

**Leave-one-goal-out.** No item is ever interpreted with a demonstration whose goal is
logically equivalent to the item's own goal (:func:`leave_goal_out`), whether the
demonstrations are retrieved or fixed: a sentence asking for the same thing in other words
would hand the model the answer. The demonstrations each result actually used are recorded, and
:func:`evaluate_item` refuses a result that breaks the rule (:class:`ProtocolError`).
"""

from __future__ import annotations

import json
import logging
import statistics
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path

from ..domain.model import Domain
from ..errors import ObteaError
from ..fileio import atomic_write_text
from ..logic import Formula, dnf, equivalent, parse_goal, to_text
from .backends import Backend
from .dataset import DIFFICULTIES, Example, demonstration_pool, retrieval_pool
from .interpreter import interpret

log = logging.getLogger(__name__)

DEFAULT_LEVELS = (0, 1, 5)


@dataclass(frozen=True)
class Setting:
    """One configuration of the interpreter under evaluation."""

    shots: int
    retrieve: bool = False
    grammar: bool = True
    narrow: bool = True
    max_feedback: int = 5
    mixed: bool = False  # fixed demonstrations alternate difficulties (as on the command line)
    pipeline: str | None = None  # the interpreter's pipeline; None: its default

    @property
    def key(self) -> str:
        """A stable text key, used to match results when resuming."""
        key = (f"shots={self.shots},retrieve={int(self.retrieve)},grammar={int(self.grammar)},"
               f"narrow={int(self.narrow)},feedback={self.max_feedback}")
        key += ",mixed=1" if self.mixed else ""
        return key + (f",pipeline={self.pipeline}" if self.pipeline else "")

    @property
    def label(self) -> str:
        """How a table names the setting: ``5-shot retrieved, grammar, narrowed``."""
        kind = " retrieved" if self.retrieve else " mixed" if self.mixed else ""
        parts = [self.pipeline] if self.pipeline else []
        parts.append(f"{self.shots}-shot" + (kind if self.shots else ""))
        if self.grammar:
            parts.append("grammar" + (", narrowed" if self.narrow else ", all objects"))
        else:
            parts.append("no grammar")
        return ", ".join(parts)


@dataclass(frozen=True)
class ItemResult:
    """The outcome of interpreting one item once (one line of the results file)."""

    setting: str
    run: int
    id: str
    difficulty: str
    instruction: str
    truth: str
    answers: tuple[str, ...]
    errors: tuple[tuple[str, ...], ...]
    first_valid: int | None
    goal: str | None
    equivalent: bool
    literal_inclusion: bool
    backend: str = ""
    seconds: float = 0.0
    demonstrations: tuple[str, ...] = ()
    source: str = ""  # which stage wrote the goal: structure, ranked or model
    confidence: float | None = None
    asks: bool = False  # obtea "..." would ask before planning this goal

    @property
    def silent_error(self) -> bool:
        """A goal that is wrong, given without a question about it (no goal at all is an error
        the user sees)."""
        return self.goal is not None and not self.equivalent and not self.asks

    def grammatical_at(self, feedback: int) -> bool:
        """GA-fF of this item: a grammatical answer within ``feedback`` feedback rounds."""
        return self.first_valid is not None and self.first_valid <= feedback

    def correct_at(self, feedback: int, lenient: bool = False) -> bool:
        """IA-fF: grammatical within ``feedback`` rounds and equivalent (or, lenient, including)."""
        return self.grammatical_at(feedback) and (self.literal_inclusion if lenient else self.equivalent)

    def to_json(self) -> dict:
        data = asdict(self)
        data["answers"] = list(self.answers)
        data["errors"] = [list(e) for e in self.errors]
        data["demonstrations"] = list(self.demonstrations)
        return data

    @classmethod
    def from_json(cls, data: dict) -> ItemResult:
        return cls(
            setting=data["setting"], run=int(data["run"]), id=data["id"], difficulty=data["difficulty"],
            instruction=data["instruction"], truth=data["truth"], answers=tuple(data["answers"]),
            errors=tuple(tuple(e) for e in data["errors"]), first_valid=data["first_valid"],
            goal=data["goal"], equivalent=bool(data["equivalent"]),
            literal_inclusion=bool(data["literal_inclusion"]), backend=data.get("backend", ""),
            seconds=float(data.get("seconds", 0.0)),
            demonstrations=tuple(data.get("demonstrations", ())), source=data.get("source", ""),
            confidence=data.get("confidence"), asks=bool(data.get("asks", False)),
        )


def literal_inclusion(truth: Formula, answer: Formula) -> bool:
    """The reference's lenient IA: all literals of the truth's DNF appear in the answer's DNF."""
    truth_literals = {literal for term in dnf(truth) for literal in term}
    answer_literals = {literal for term in dnf(answer) for literal in term}
    return truth_literals <= answer_literals


class ProtocolError(ObteaError):
    """An evaluation broke leave-one-goal-out: a demonstration shares the item's goal."""


class GoalOracle:
    """Parses goal texts once and answers "are these two goals equivalent?" with a cache."""

    def __init__(self, domain: Domain):
        self._predicates = domain.predicate_names()
        self._parsed: dict[str, Formula] = {}
        self._equivalent: dict[tuple[str, str], bool] = {}

    def formula(self, goal: str) -> Formula:
        if goal not in self._parsed:
            self._parsed[goal] = parse_goal(goal, self._predicates)
        return self._parsed[goal]

    def same_goal(self, left: str, right: str) -> bool:
        key = (left, right) if left <= right else (right, left)
        if key not in self._equivalent:
            self._equivalent[key] = equivalent(self.formula(left), self.formula(right))
        return self._equivalent[key]


def _same_text(left: str, right: str) -> bool:
    return " ".join(left.lower().split()) == " ".join(right.lower().split())


def leave_goal_out(item: Example, candidates: Iterable[Example], oracle: GoalOracle) -> list[Example]:
    """The candidates an item may see as demonstrations: never the item itself (same id or same
    words) and never one whose goal is logically equivalent to the item's goal."""
    return [
        other for other in candidates
        if other.id != item.id and not _same_text(other.instruction, item.instruction)
        and not oracle.same_goal(other.goal, item.goal)
    ]


def check_protocol(item: Example, used: Sequence[Example], oracle: GoalOracle) -> None:
    """Raise :class:`ProtocolError` when a demonstration used for ``item`` shares its goal."""
    for other in used:
        if other.id == item.id or _same_text(other.instruction, item.instruction) \
                or oracle.same_goal(other.goal, item.goal):
            raise ProtocolError(
                f"leave-one-goal-out broken: item {item.id} ({item.goal}) was shown demonstration "
                f"{other.id} ({other.goal})"
            )


def evaluate_item(
    item: Example,
    domain: Domain,
    backend: Backend,
    setting: Setting,
    pool: Sequence[Example],
    run: int = 0,
    oracle: GoalOracle | None = None,
) -> ItemResult:
    """Interpret one item and score it against its ground truth.

    ``pool`` is passed to the interpreter as the demonstrations it may use (see
    :func:`demonstrations_for`); the demonstrations it did use are checked against the item's
    goal and recorded.
    """
    oracle = oracle or GoalOracle(domain)
    truth = oracle.formula(item.goal)
    options = {"pipeline": setting.pipeline} if setting.pipeline else {}
    started = time.perf_counter()
    result = interpret(
        item.instruction, domain, backend, shots=setting.shots, retrieve=setting.retrieve,
        grammar=setting.grammar, narrow_objects=setting.narrow, max_feedback=setting.max_feedback,
        pool=pool, difficulty=None if setting.retrieve or setting.mixed else item.difficulty, **options,
    )
    seconds = time.perf_counter() - started
    check_protocol(item, result.demonstrations, oracle)
    goal = result.goal
    return ItemResult(
        setting=setting.key, run=run, id=item.id, difficulty=item.difficulty,
        instruction=item.instruction, truth=to_text(truth),
        answers=tuple(a.answer for a in result.attempts),
        errors=tuple(tuple(p.message for p in a.problems) for a in result.attempts),
        first_valid=result.first_valid,
        goal=None if goal is None else to_text(goal),
        equivalent=goal is not None and equivalent(goal, truth),
        literal_inclusion=goal is not None and literal_inclusion(truth, goal),
        backend=getattr(backend, "name", type(backend).__name__),
        seconds=round(seconds, 3),
        demonstrations=tuple(example.id for example in result.demonstrations),
        source=result.source,
        confidence=None if result.confidence is None else round(result.confidence, 3),
        asks=result.needs_confirmation,
    )


def demonstrations_for(
    item: Example, items: Sequence[Example], domain: Domain, setting: Setting, oracle: GoalOracle | None = None,
) -> list[Example]:
    """The pool an item draws its demonstrations from, leave-one-goal-out.

    Retrieval draws from what the interpreter retrieves from outside an evaluation (the
    domain's shipped demonstrations and instruction items) and the evaluation items; fixed
    demonstrations come from the domain's shipped pool. Either way every example with the
    item's goal (or its words) is removed (:func:`leave_goal_out`).
    """
    if setting.retrieve:
        candidates = list({example.id: example for example in [*retrieval_pool(domain.name), *items]}.values())
    else:
        candidates = demonstration_pool(domain.name)
    return leave_goal_out(item, candidates, oracle or GoalOracle(domain))


def _same_backend(recorded: str, name: str) -> bool:
    if recorded == name:
        return True
    kinds = recorded.split(":", 1)[0], name.split(":", 1)[0]
    return kinds[0] == kinds[1] and (":" not in recorded or ":" not in name)


class ResultsFile:
    """The JSON-lines results of an evaluation, appended one line per item as it finishes."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        self.results: list[ItemResult] = []
        if self.path.exists():
            self._load()

    def _load(self) -> None:
        lines = self.path.read_text(encoding="utf-8").splitlines()
        kept: list[str] = []
        for number, line in enumerate(lines, start=1):
            if not line.strip():
                continue
            try:
                self.results.append(ItemResult.from_json(json.loads(line)))
                kept.append(line)
            except (json.JSONDecodeError, KeyError, TypeError, ValueError) as err:
                if number == len(lines):  # a line torn by an interrupted run
                    log.warning("%s:%d: dropping a torn last line", self.path, number)
                    atomic_write_text(self.path, "".join(k + "\n" for k in kept))
                    break
                raise ObteaError(f"{self.path}:{number}: not an evaluation result ({err})") from None

    def done(self) -> set[tuple[str, int, str]]:
        return {(r.setting, r.run, r.id) for r in self.results}

    def check_backend(self, name: str) -> None:
        """Refuse to mix results of different backends in one file.

        A backend not loaded yet is known by its kind only (``embedded``, a lazy backend), a
        loaded one by kind and model (``embedded:gemma-3-270m-q4_k_m``); the two agree."""
        others = sorted({r.backend for r in self.results if r.backend and not _same_backend(r.backend, name)})
        if others:
            raise ObteaError(
                f"{self.path} holds results of backend {', '.join(others)}, not {name}; "
                "write to another --jsonl file"
            )

    def append(self, result: ItemResult) -> None:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        with self.path.open("a", encoding="utf-8") as handle:
            handle.write(json.dumps(result.to_json(), ensure_ascii=False) + "\n")
            handle.flush()
        self.results.append(result)


def evaluate(
    items: Sequence[Example],
    domain: Domain,
    backend: Backend,
    settings: Iterable[Setting],
    runs: int = 1,
    results_file: ResultsFile | None = None,
    pool_items: Sequence[Example] | None = None,
    on_result: Callable[[ItemResult], None] | None = None,
) -> list[ItemResult]:
    """Interpret every item under every setting ``runs`` times; return all results.

    Results already in ``results_file`` are reused (not recomputed) and new ones appended to
    it. ``pool_items`` are the items retrieval may draw from (default: ``items``); evaluating a
    subset still retrieves from the whole set, minus the item itself. ``on_result`` is called
    after each item (a progress bar).
    """
    pool_items = list(items if pool_items is None else pool_items)
    oracle = GoalOracle(domain)
    done: dict[tuple[str, int, str], ItemResult] = {}
    if results_file is not None:
        results_file.check_backend(getattr(backend, "name", ""))
        done = {(r.setting, r.run, r.id): r for r in results_file.results}
    collected: list[ItemResult] = []
    for setting in settings:
        for run in range(runs):
            for item in items:
                previous = done.get((setting.key, run, item.id))
                if previous is not None and previous.instruction != item.instruction:
                    log.warning("%s: the recorded result is for another instruction; redoing it", item.id)
                    previous = None
                if previous is None:
                    pool = demonstrations_for(item, pool_items, domain, setting, oracle)
                    previous = evaluate_item(item, domain, backend, setting, pool, run, oracle)
                    if results_file is not None:
                        results_file.append(previous)
                collected.append(previous)
                if on_result is not None:
                    on_result(previous)
    return collected


def _percent(values: list[bool]) -> float:
    return 100.0 * sum(values) / len(values) if values else 0.0


def latency(results: Sequence[ItemResult]) -> dict[str, float]:
    """Median and mean seconds per interpreted item (every feedback round included)."""
    seconds = [r.seconds for r in results]
    if not seconds:
        return {"seconds-median": 0.0, "seconds-mean": 0.0}
    return {"seconds-median": round(statistics.median(seconds), 3),
            "seconds-mean": round(statistics.fmean(seconds), 3)}


def summarize(
    results: Iterable[ItemResult],
    settings: Sequence[Setting],
    levels: Sequence[int] = DEFAULT_LEVELS,
) -> list[dict]:
    """Table rows: for each setting and difficulty (then ``all``), GA-fF and IA-fF for every
    level f, the lenient IA at the highest level, the asks and silent errors, in percent, and
    the median and mean seconds per item."""
    results = list(results)
    top = max(levels)
    rows = []
    for setting in settings:
        mine = [r for r in results if r.setting == setting.key]
        groups = [d for d in DIFFICULTIES if any(r.difficulty == d for r in mine)]
        for group in [*groups, "all"]:
            chosen = [r for r in mine if group == "all" or r.difficulty == group]
            if not chosen:
                continue
            runs = sorted({r.run for r in chosen})
            row: dict = {
                "setting": setting.key, "label": setting.label, "shots": setting.shots,
                "retrieve": setting.retrieve, "grammar": setting.grammar, "narrow": setting.narrow,
                "max_feedback": setting.max_feedback, "difficulty": group,
                "items": len({r.id for r in chosen}), "runs": len(runs),
            }

            def mean_over_runs(score: Callable[[ItemResult], bool]) -> float:
                per_run = [_percent([score(r) for r in chosen if r.run == run]) for run in runs]  # noqa: B023
                return round(sum(per_run) / len(per_run), 2)

            for level in levels:
                row[f"GA-{level}F"] = mean_over_runs(lambda r, f=level: r.grammatical_at(f))
            for level in levels:
                row[f"IA-{level}F"] = mean_over_runs(lambda r, f=level: r.correct_at(f))
            row[f"IA-lenient-{top}F"] = mean_over_runs(lambda r: r.correct_at(top, lenient=True))
            row["asks"] = mean_over_runs(lambda r: r.asks)
            row["silent-errors"] = mean_over_runs(lambda r: r.silent_error)
            row.update(latency(chosen))
            rows.append(row)
    return rows


def markdown_table(rows: Sequence[dict], levels: Sequence[int] = DEFAULT_LEVELS) -> str:
    """The rows as the paper's table: GA after each feedback level, strict IA, lenient IA, and
    the questions asked, the silent errors and the seconds per item (median, mean)."""
    top = max(levels)
    headers = ["setting", "difficulty", "items", *(f"GA-{f}F" for f in levels),
               f"IA-{top}F (equivalent)", f"IA-{top}F (literal inclusion)", "asks", "silent errors",
               "s/item median", "s/item mean"]
    lines = ["| " + " | ".join(headers) + " |", "|" + "|".join("---" for _ in headers) + "|"]
    for row in rows:
        cells = [row["label"], row["difficulty"], str(row["items"])]
        cells += [f"{row[f'GA-{f}F']:.1f}" for f in levels]
        cells += [f"{row[f'IA-{top}F']:.1f}", f"{row[f'IA-lenient-{top}F']:.1f}"]
        cells += [f"{row['asks']:.1f}", f"{row['silent-errors']:.1f}"]
        cells += [f"{row['seconds-median']:.2f}", f"{row['seconds-mean']:.2f}"]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def failures_table(results: Iterable[ItemResult], settings: Sequence[Setting], feedback: int) -> str:
    """The items not strictly right within ``feedback`` rounds, per setting: what was asked,
    the ground truth and the goal given (``none``: no valid goal), as a markdown table."""
    labels = {setting.key: setting.label for setting in settings}
    lines = ["| setting | item | instruction | ground truth | goal |", "|---|---|---|---|---|"]
    for result in results:
        if result.setting in labels and not result.correct_at(feedback):
            cells = [labels[result.setting], result.id, result.instruction, result.truth, result.goal or "none"]
            lines.append("| " + " | ".join(cell.replace("|", "\\|") for cell in cells) + " |")
    return "\n".join(lines) + "\n"
