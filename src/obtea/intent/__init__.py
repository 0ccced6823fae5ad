"""Intent understanding: from a natural-language instruction to a goal formula over a domain.

:func:`interpret` is the entry point: it builds the prompt (:mod:`.prompt`), asks a language
model (:mod:`.backends`, optionally under a grammar from :mod:`.grammar` narrowed by
:mod:`.object_resolution`), checks the answer (:mod:`.checker`) and sends reflective feedback
(:mod:`.feedback`) until the goal is valid. :mod:`.evaluation` scores it on the café dataset
(:mod:`.dataset`).
"""

from .checker import CheckResult, Problem, check_goal
from .dataset import Example, cafe_instructions, demonstration_pool
from .interpreter import Attempt, Interpretation, interpret
from .prompt import build_messages

__all__ = [
    "Attempt", "CheckResult", "Example", "Interpretation", "Problem", "build_messages",
    "cafe_instructions", "check_goal", "demonstration_pool", "interpret",
]
