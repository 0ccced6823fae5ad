"""``--retries``: the failure policy of the BehaviorTree.CPP XML that ``export``, ``plan --out``
and ``solve --out`` write (docs/EXPORTS.md "Failures")."""

from __future__ import annotations

import argparse

from ..bt.robot_runtime import RETRY_ATTEMPTS
from ..errors import ObteaError

#: The export formats the failure policy shapes.
POLICY_FORMATS = ("btcpp", "btcpp-flat")


def _retry_count(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number of retries, got {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"cannot be negative (got {value}); 0 turns the policy off")
    return value


def add_retries_argument(parser: argparse.ArgumentParser) -> None:
    """``--retries N`` (default: :data:`~obtea.bt.robot_runtime.RETRY_ATTEMPTS`)."""
    parser.add_argument(
        "--retries", type=_retry_count, metavar="N", default=None,
        help=f"BehaviorTree.CPP (.xml): the failure policy, each action tried up to N times "
             f"(RetryUntilSuccessful), never started when its effect already holds, and the reason "
             f"of a root FAILURE on the blackboard entry obtea_failure (default {RETRY_ATTEMPTS}; "
             f"0: the bare execution contract, which ends at the first failed action; not with --plain)")


def retries_of(args: argparse.Namespace) -> int:
    """The retry count the options ask for: ``--retries``, else the default (none with ``--plain``)."""
    if args.retries is not None:
        return args.retries
    return 0 if getattr(args, "plain", False) else RETRY_ATTEMPTS


def check_retries(args: argparse.Namespace, format_name: str) -> None:
    """``--retries`` given for a format or form it does not shape is an error, not ignored."""
    if args.retries is None:
        return
    if format_name not in POLICY_FORMATS:
        raise ObteaError(f"--retries is for the BehaviorTree.CPP XML formats ({', '.join(POLICY_FORMATS)}), "
                         f"not {format_name}")
    if getattr(args, "plain", False) and args.retries:
        raise ObteaError("--retries is for the execution contract form; --plain has no failure policy")


def check_out_retries(args: argparse.Namespace) -> None:
    """``plan`` / ``solve``: ``--retries`` shapes the tree ``--out`` writes, so it needs an ``.xml`` one."""
    if args.retries is None:
        return
    if not args.out:
        raise ObteaError("--retries shapes the BehaviorTree.CPP XML that --out writes; add --out tree.xml")
    from ..bt.export import format_for_path  # the exports load only when a tree is written

    check_retries(args, format_for_path(args.out))
