"""The prompt that asks a language model for a goal formula, built from the domain.

It follows the paper's prompt (condition predicates with typed domains, objects grouped by
type, few-shot demonstrations, rules for the output) as a chat conversation::

    system: rules · [Condition Predicates] · [Objects] · [Examples]
    user:   Instruction: <the person's words>

Everything that does not depend on the instruction comes first and byte-for-byte the same, so
a backend that caches the evaluated prompt prefix re-evaluates only the demonstrations (when
they are retrieved per instruction) and the instruction itself. Goals are written in the
dataset syntax (``On_Coffee_Table1``), which is what the grammar and the demonstrations use.
"""

from __future__ import annotations

from collections.abc import Sequence

from ..domain.model import Domain, type_names
from ..logic import parse_goal, to_text
from .dataset import DIFFICULTIES, Example
from .grammar import goal_parameter_types, goal_predicates

Message = dict

SYSTEM_RULES = """\
You translate what a person asks a service robot into a goal: a logical formula over the \
conditions the robot can make true.
[Condition Predicates] lists the conditions; the type of each argument is written in angle \
brackets. [Objects] lists the objects of each type.{examples}
Rules:
1. Write a condition as the predicate and its arguments joined by underscores, for example \
On_Coffee_Table1. Use only the listed predicates, and for each argument an object of its type.
2. Combine conditions with & (and), | (or) and ~ (not); ~ binds tightest, then &, then |; use \
parentheses to group.
3. The goal is reached when the formula holds, so ask for everything the person wants and \
nothing else; alternatives the person accepts are joined with |.
4. Output only the formula, on one line, without any explanation."""


def type_label(type_expr: str) -> str:
    """How a type is named in the prompt: ``<item>``; a union ``a|b`` is ``<a or b>``."""
    return f"<{' or '.join(type_names(type_expr))}>"


def predicate_lines(domain: Domain) -> list[str]:
    """One line per goal predicate: ``On_<item>_<place>``, and its description where it has one
    (parameter names in the description replaced by the type labels).

    Static predicates (fixed by the initial state) are left out, and an argument shows the
    predicate's goal type where it has one, as in the grammar.
    """
    lines = []
    for name in goal_predicates(domain):
        predicate = domain.predicates[name]
        labels = [type_label(kind) for kind in goal_parameter_types(domain, name)]
        line = "_".join([name, *labels])
        description = predicate.description
        for parameter, label in sorted(zip(predicate.parameters, labels), key=lambda pl: -len(pl[0].name)):
            description = description.replace(f"?{parameter.name.lstrip('?')}", label)
        lines.append(f"{line}: {description}" if description else line)
    return lines


#: A sub-type with more objects than this is referred to by its label instead of listed inline.
INLINE_SUBTYPE = 8


def object_lines(domain: Domain) -> list[str]:
    """``<type> = A, B, …`` for every type a goal argument can take.

    A large sub-type is referred to by its label (``<location> = <item> + <place>``, with its
    own line first); the objects of small sub-types are listed inline (``Table1`` among the
    places), so a reader finds every object of a type on that type's line.
    """
    children: dict[str, list[str]] = {}
    for name, parent in domain.types.items():
        if parent is not None and parent != name:
            children.setdefault(parent, []).append(name)
    lines: list[str] = []
    done: set[str] = set()

    def describe(type_name: str) -> None:
        if type_name in done:
            return
        done.add(type_name)
        referred = [child for child in children.get(type_name, [])
                    if len(domain.objects_of_type(child)) > INLINE_SUBTYPE]
        for child in referred:
            describe(child)
        elsewhere = {obj for child in referred for obj in domain.objects_of_type(child)}
        inline = [obj for obj in domain.objects_of_type(type_name) if obj not in elsewhere]
        parts = [type_label(child) for child in referred] + ([", ".join(inline)] if inline else [])
        lines.append(f"{type_label(type_name)} = {' + '.join(parts)}")

    for name in goal_predicates(domain):
        for kind in goal_parameter_types(domain, name):
            for member in type_names(kind):
                if domain.objects_of_type(member):
                    describe(member)
    return lines


def demonstration_text(example: Example, domain: Domain) -> str:
    """``Instruction: …`` and ``Goal: …`` with the goal re-printed in the dataset syntax."""
    goal = to_text(parse_goal(example.goal, domain.predicate_names()), style="dataset")
    return f"Instruction: {example.instruction}\nGoal: {goal}"


def system_text(domain: Domain, demonstrations: Sequence[Example] = ()) -> str:
    """The system turn: rules, the domain's predicates and objects, and the demonstrations."""
    examples = " [Examples] shows instructions with their goals." if demonstrations else ""
    sections = [
        SYSTEM_RULES.format(examples=examples),
        "[Condition Predicates]\n" + "\n".join(predicate_lines(domain)),
        "[Objects]\n" + "\n".join(object_lines(domain)),
    ]
    if demonstrations:
        sections.append(
            "[Examples]\n" + "\n\n".join(demonstration_text(example, domain) for example in demonstrations)
        )
    return "\n\n".join(sections)


def build_messages(instruction: str, domain: Domain, demonstrations: Sequence[Example] = ()) -> list[Message]:
    """The chat messages asking for the goal of ``instruction`` (no answer turn yet)."""
    return [
        {"role": "system", "content": system_text(domain, demonstrations)},
        {"role": "user", "content": f"Instruction: {instruction.strip()}"},
    ]


def fixed_demonstrations(pool: Sequence[Example], k: int, difficulty: str | None = None) -> list[Example]:
    """The first ``k`` demonstrations, as the paper does (the same ones for every instruction).

    With a ``difficulty`` they are the first ``k`` of that difficulty (the paper's 0/1/5 per
    difficulty); without one they alternate easy, medium, hard, so a few shots show every
    kind of goal.
    """
    if k <= 0:
        return []
    if difficulty is not None:
        return [example for example in pool if example.difficulty == difficulty][:k]
    by_difficulty = {d: [e for e in pool if e.difficulty == d] for d in DIFFICULTIES}
    others = [e for e in pool if e.difficulty not in DIFFICULTIES]
    chosen: list[Example] = []
    for index in range(max((len(v) for v in by_difficulty.values()), default=0)):
        for difficulty_name in DIFFICULTIES:
            group = by_difficulty[difficulty_name]
            if index < len(group):
                chosen.append(group[index])
    return (chosen + others)[:k]
