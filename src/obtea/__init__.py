"""obtea: from a person's instruction to a behavior tree that reaches the goal at minimal cost.

Layers (lower never import higher): :mod:`obtea.logic` (goal formulas), :mod:`obtea.strips`
(ground tasks), :mod:`obtea.domain` (typed domains, PDDL, café), :mod:`obtea.bt` (trees,
runtime, exports), :mod:`obtea.planning` (OBTEA, BT Expansion), :mod:`obtea.intent`
(language models), :mod:`obtea.bench` (benchmarks), :mod:`obtea.cli` (the command).
"""

__version__ = "0.1.0"
