"""Pieces shared by the subcommands: options every command takes, JSON output, task loading."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable
from typing import TYPE_CHECKING, Any, NamedTuple

from ..errors import LimitExceededError, ObteaError, StateError, abbreviate
from ..fileio import read_text_file
from ..planning.limits import SearchLimits
from ..processes import deadline_alarm
from ..strips import Task, read_problem

if TYPE_CHECKING:  # the domain modules load when a command reads a domain, not to declare options
    from ..domain.model import Domain
    from ..domain.state import StateAtom

#: Interactive defaults of the search limits (docs/ERRORS.md).
DEFAULT_TIME_LIMIT = 60.0
DEFAULT_MAX_CONDITIONS = 1_000_000
#: The largest ``--memory-limit`` taken (1 PiB: far above any machine, far below the kernel's limit).
MAX_MEMORY_MB = 2**30

_COMMON = argparse.ArgumentParser(add_help=False)
_COMMON.add_argument("-v", "--verbose", action="count", default=argparse.SUPPRESS,
                     help="more log output (-vv for debug)")
_COMMON.add_argument("--debug", action="store_true", default=argparse.SUPPRESS,
                     help="show tracebacks instead of one-line errors")


def add_command(
    subparsers: argparse._SubParsersAction,
    name: str,
    handler: Callable[[argparse.Namespace], int],
    help: str,
    description: str | None = None,
) -> argparse.ArgumentParser:
    """Add a subcommand that also accepts ``-v`` and ``--debug`` after its name."""
    parser = subparsers.add_parser(
        name,
        help=help,
        description=description or help,
        parents=[_COMMON],
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.set_defaults(handler=handler)
    return parser


def output_path(text: str) -> str:
    """The ``type`` of an option naming a file to write: an empty name is a usage error (it
    would silently write nothing)."""
    if not text.strip():
        raise argparse.ArgumentTypeError("expected a file name, got an empty string")
    return text


def print_json(data: Any) -> None:
    """One JSON object on stdout, for tools."""
    json.dump(data, sys.stdout, indent=None, separators=(",", ":"), ensure_ascii=False)
    sys.stdout.write("\n")


def add_problem_arguments(parser: argparse.ArgumentParser) -> None:
    """Where the task comes from: ``--problem FILE`` (a ground problem file), or ``--domain
    NAME|FILE`` (grounded; a PDDL domain takes its problem with ``--problem P.pddl``), with
    ``--goal FORMULA`` and the domain cost options ``--costs``, ``--seed``, ``--copies``."""
    declare_domain_and_problem(parser, ground_problem=True)
    parser.add_argument("--goal", metavar="FORMULA", help="goal formula; overrides the file's goal")
    add_init_argument(parser)
    costs = parser.add_argument_group("domain costs (with --domain)")
    costs.add_argument("--costs", choices=("human", "paper"), default="human",
                       help="human: the domain's own action costs (default); paper: the paper's "
                            "random-cost protocol (random.seed(SEED), 1..COPIES+1 copies per action "
                            "family, costs randint(1,100))")
    costs.add_argument("--seed", type=int, default=1, help="seed of the paper costs (default 1)")
    costs.add_argument("--copies", type=int, default=0, metavar="N",
                       help="paper costs: up to N extra copies of each action family (the paper's "
                            "multiple_num; 5 in its Table 3; default 0)")


def declare_domain_and_problem(parser: argparse.ArgumentParser, *, ground_problem: bool = False,
                               default: str | None = None) -> None:
    """``--domain NAME|FILE`` and ``--problem FILE``, declared here for every command.

    ``ground_problem``: ``--problem`` alone may be a ground problem file (``plan``, ``run``,
    ...); else ``--domain`` has the ``default`` (``interpret`` and ``solve``: ``cafe``).
    """
    shown = f" (default {default})" if default else ""
    parser.add_argument("--domain", metavar="NAME|FILE", default=default,
                        help=f"a domain to ground: cafe (built in), FILE.pddl (with --problem P.pddl) "
                             f"or a native FILE.toml / FILE.json{shown}")
    parser.add_argument("--problem", metavar="FILE",
                        help=("ground problem file (JSON, DESIGN §4); " if ground_problem else "")
                        + "with --domain FILE.pddl, the PDDL problem (objects, initial state)")


def add_init_argument(parser: argparse.ArgumentParser) -> None:
    """``--init STATE``: plan from the robot's current state instead of the problem's."""
    parser.add_argument("--init", metavar="STATE",
                        help='the complete current state: the atoms that hold, space-separated '
                             '("RobotNear(Bar) Holding(Nothing)"; PDDL "(at cup kitchen)" too), @FILE to '
                             "read them from a file, - from standard input; atoms no action changes "
                             "keep the problem's values")


def read_init_argument(spec: str) -> list[StateAtom]:
    """The atoms of an ``--init`` value (text, ``@FILE`` or ``-``)."""
    from ..domain.state import parse_state

    if spec == "-":
        return parse_state(sys.stdin.read(), "<stdin>")
    if spec.startswith("@"):
        path = spec[1:]
        return parse_state(read_text_file(path, "the state", StateError), path)
    return parse_state(spec, "--init")


def init_atoms(args: argparse.Namespace) -> list[StateAtom] | None:
    """The ``--init`` atoms, read before any slow work so that a bad state fails at once."""
    spec = getattr(args, "init", None)
    return None if spec is None else read_init_argument(spec)


def apply_init(task: Task, atoms: list[StateAtom] | None, domain: Domain | None = None) -> Task:
    """The task starting in the ``--init`` state when one is given (checked against the
    domain when there is one, else against the ground task)."""
    if atoms is None:
        return task
    from ..domain.state import state_from_domain, state_from_task

    return state_from_domain(domain, task, atoms) if domain is not None else state_from_task(task, atoms)


class LoadedTask(NamedTuple):
    """What ``--problem``/``--domain`` describe: the ground task, and the domain it was ground
    from (``None`` for a ground problem file; exports and logs name predicates with it)."""

    task: Task
    domain: Domain | None


def load_task(args: argparse.Namespace) -> LoadedTask:
    """The task the arguments describe, with its domain when ``--domain`` gives one."""
    domain_spec = getattr(args, "domain", None)
    atoms = init_atoms(args)
    if domain_spec is None:
        if args.problem is None:
            raise ObteaError("give --problem FILE (a ground problem) or --domain NAME|FILE (cafe, "
                             "a .pddl domain with --problem P.pddl, or a .toml/.json domain)")
        if getattr(args, "costs", "human") != "human":
            raise ObteaError("--costs paper needs --domain (a problem file has its own costs)")
        task = read_problem(args.problem, goal=args.goal)
        if task.goal is None:
            raise ObteaError(f"{args.problem}: the problem has no 'goal'; give --goal FORMULA")
        return LoadedTask(apply_init(task, atoms), None)
    from ..domain import ground, load_domain
    from ..domain.costs import paper_cost_action_lists

    seconds = getattr(args, "time_limit", None)
    seconds = seconds if seconds is not None and 0 < seconds < float("inf") else None  # else checked later

    def too_slow() -> LimitExceededError:
        return LimitExceededError(f"reading and grounding {abbreviate(domain_spec)} took more than "
                                  f"--time-limit {seconds:g} s")

    with deadline_alarm(seconds, too_slow):  # the planning time limit bounds grounding too
        domain = load_domain(domain_spec, args.problem)
        if domain.goal is None and args.goal is None:
            raise ObteaError(f"{domain.source}: the domain has no goal; give --goal FORMULA")
        task = apply_init(ground(domain, goal=args.goal), atoms, domain)
    if args.costs == "paper":
        if args.copies < 0:
            raise ObteaError("--copies must be 0 or more")
        actions = paper_cost_action_lists(task, args.seed, 1, args.copies)[0]
        task = task.with_actions(actions)
    return LoadedTask(task, domain)


def add_limit_arguments(
    parser: argparse.ArgumentParser,
    *,
    time_limit: float | None = DEFAULT_TIME_LIMIT,
    time_help: str = "stop planning a goal after SECONDS",
) -> None:
    """``--time-limit``, ``--max-conditions`` and ``--memory-limit`` (per problem in benchmarks)."""
    group = parser.add_argument_group("limits (docs/ERRORS.md; exit code 4 when one is reached)")
    shown = "none" if time_limit is None else f"{time_limit:g}"
    group.add_argument("--time-limit", type=float, default=time_limit, metavar="SECONDS",
                       help=f"{time_help} (default {shown}; 0 = no limit)")
    group.add_argument("--max-conditions", type=int, default=DEFAULT_MAX_CONDITIONS, metavar="N",
                       help="stop a sub-goal's search once it stores N conditions, about 1 KB each "
                            f"(default {DEFAULT_MAX_CONDITIONS:,}; 0 = no limit)")
    group.add_argument("--memory-limit", type=float, metavar="MB",
                       help="address-space limit of the process in MB (default none)")


def apply_limits(args: argparse.Namespace) -> SearchLimits:
    """Check the limit options, set the memory limit of the process and return the search
    limits (benchmarks make them the default of their workers with ``limits_as_default``)."""
    seconds, conditions, memory = args.time_limit, args.max_conditions, args.memory_limit
    if seconds is not None and not seconds >= 0:
        raise ObteaError(f"--time-limit must be 0 or more seconds, not {seconds:g}")
    if conditions < 0:
        raise ObteaError(f"--max-conditions must be 0 or more, not {conditions}")
    if memory is not None:
        _limit_memory(memory)
    return SearchLimits(seconds or None, conditions or None)


def check_memory_limit(megabytes: float, least: float = 0) -> int:
    """The bytes of a ``--memory-limit`` in MB, refused unless above ``least`` MB (or equal when
    ``least`` > 0), at most :data:`MAX_MEMORY_MB` and within this system's hard limit."""
    import resource

    if not (least < megabytes if least == 0 else least <= megabytes) or not megabytes <= MAX_MEMORY_MB:
        floor = f"at least {least:g}" if least else "more than 0"
        raise ObteaError(f"--memory-limit must be {floor} and at most {MAX_MEMORY_MB:,} MB, not {megabytes:g}")
    limit = int(megabytes * 2**20)
    _, hard = resource.getrlimit(resource.RLIMIT_AS)
    if hard != resource.RLIM_INFINITY and limit > hard:
        raise ObteaError(f"--memory-limit {megabytes:g} MB is above this system's limit of {hard // 2**20} MB")
    return limit


def _limit_memory(megabytes: float) -> None:
    import resource

    limit = check_memory_limit(megabytes)
    _, hard = resource.getrlimit(resource.RLIMIT_AS)
    try:
        resource.setrlimit(resource.RLIMIT_AS, (limit, hard))
    except (ValueError, OSError) as err:
        raise ObteaError(f"--memory-limit {megabytes:g} MB cannot be set ({err})") from None
