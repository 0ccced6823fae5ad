"""The subcommands of ``obtea`` and ``obtea bench``, declared only when one is chosen.

``obtea --help`` lists every command with its one-line help, but a command's options (and
the modules they come from: planning, intent, benchmarks, ...) are declared only when the
command is the one run, so that starting ``obtea plan`` imports nothing of ``obtea
interpret``. The help lines live here, and the modules that declare the commands take them
from here, so the listing and the commands' own help are the same text.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable

#: ``obtea``'s commands and their help lines, in the order ``obtea --help`` lists them.
COMMANDS: dict[str, str] = {
    "solve": "instruction in, behavior tree out (the whole pipeline; the default command)",
    "plan": "plan a goal into a behavior tree",
    "run": "execute the behavior tree in simulation and print the metrics",
    "view": "write (or serve) an HTML page to explore the tree and replay its run tick by tick",
    "interpret": "turn an instruction into a goal formula (language model + checkers + feedback)",
    "ground": "ground a domain and goal into a problem file (JSON) or PDDL",
    "export": "write a behavior tree as BehaviorTree.CPP XML, py_trees, Graphviz, text or JSON",
    "check": "check a BehaviorTree.CPP XML tree: grounding, goal reached, cost against the optimum, coverage",
    "domain": "show a planning domain (objects, predicates, schemas, ground counts)",
    "bench": "run the benchmarks of the paper (café, random sets, compaction, scaling)",
}

#: ``obtea bench``'s benchmarks and their help lines, in the order ``obtea bench --help`` lists them.
BENCHES: dict[str, str] = {
    "cafe": "OBTEA vs BT Expansion on the 100 café goals (the paper's Table 3)",
    "random": "OBTEA vs BT Expansion on the paper's random test sets (cases 0-9)",
    "compaction": "condition ticks against the maximum compaction depth on the café goals",
    "scaling": "planning time and explored conditions against the number of ground actions",
    "pddl": "obtea on PDDL benchmark folders, optionally against Fast Downward's optimum",
    "eai": "EAI goal interpretation (VirtualHome, BEHAVIOR): precision, recall, F1, exact match",
    "intent": "goal-interpretation accuracy (GA, IA, latency) on the café test or development set",
}

#: Declares one subcommand: calls ``add_parser`` (through :func:`~obtea.cli.common.add_command`)
#: on the subparsers it is given.
Declaration = Callable[["LazySubParsers"], object]


class LazySubParsers(argparse._SubParsersAction):
    """Subparsers whose commands are listed at once and declared when chosen.

    :meth:`add_lazy` lists a command with its help line and keeps its declaration for later;
    parsing a command line declares the chosen command first (the listing keeps its place),
    so its parser, options and help are complete. ``add_subparsers(action=LazySubParsers)``
    makes one; ``add_parser`` works as usual.
    """

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self._pending: dict[str, Declaration] = {}

    def add_lazy(self, name: str, help: str, declare: Declaration) -> None:
        """List ``name`` with ``help``; ``declare(self)`` adds its parser once it is chosen."""
        super().add_parser(name, help=help)
        self._pending[name] = declare

    def add_parser(self, name: str, **kwargs) -> argparse.ArgumentParser:
        """The parser of ``name``; for a listed command, it takes the place of the listing's."""
        if name not in self._pending:
            return super().add_parser(name, **kwargs)
        del self._pending[name]
        del self._name_parser_map[name]
        place = next(i for i, listed in enumerate(self._choices_actions) if listed.dest == name)
        del self._choices_actions[place]
        parser = super().add_parser(name, **kwargs)
        if len(self._choices_actions) > place:  # it had a help line: put it back where it was
            self._choices_actions.insert(place, self._choices_actions.pop())
        return parser

    def declare(self, name: str) -> None:
        """Declare ``name``'s parser if it is still only listed."""
        declare = self._pending.get(name)
        if declare is None:
            return
        declare(self)
        if name in self._pending:
            raise RuntimeError(f"the declaration of the command {name!r} added no parser of that name")

    def declare_all(self) -> None:
        """Declare every command still only listed (their parsers, for tools that read them all)."""
        for name in list(self._pending):
            self.declare(name)

    def __call__(self, parser: argparse.ArgumentParser, namespace: argparse.Namespace,
                 values, option_string: str | None = None) -> None:
        self.declare(values[0])
        super().__call__(parser, namespace, values, option_string)
