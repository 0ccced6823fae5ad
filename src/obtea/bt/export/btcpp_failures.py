"""The failure policy of :mod:`obtea.bt.robot_runtime` in BehaviorTree.CPP XML.

``to_btcpp_xml(..., retries=N)`` writes each action of the contract form as::

    <ReactiveSequence name="PutDown(Coffee,Table2) unless done">
      <Inverter>                                   the effect does not hold yet: no spurious start
        <On o="Coffee" p="Table2" .../>
      </Inverter>
      <RetryUntilSuccessful num_attempts="N">      a failed attempt: RUNNING, tried again
        <KeepRunningUntilFailure>                  the contract: a finished action re-decides
          <PutDown o="Coffee" p="Table2" .../>

and puts on the goal guard an ``_onFailure`` script that writes why the root failed to the
blackboard entry :data:`FAILURE_KEY`. The effect tested is what the action adds and the
negation of what it deletes, as :func:`~obtea.bt.robot_runtime.changes_nothing` does, less
the deletions the task's mutex groups imply from the adds
(:func:`~obtea.bt.robot_runtime.effect_literals`).
``RetryUntilSuccessful`` tries a failed start again on the next tick and a failure after
running at once; after N failures the branch fails and the fallback goes on.

Its count restarts whenever the tree leaves the branch and comes back (the café's
``MoveTo(Coffee)`` branch does), so the bound is kept on the root blackboard instead, as
:mod:`~obtea.bt.robot_runtime` keeps it: every action leaf counts its failures since its last
success in ``@obtea_failures_<i>`` (``_onFailure`` / ``_onSuccess``), and the N-th one
records its name in ``@``:data:`GIVEN_UP_KEY`. From then on no action starts (each leaf's
``_failureIf``) and the ``ScriptCondition`` the goal guard ticks before the plan fails, so
the root fails with the reason naming the action (:func:`given_up_reason`). ``MainTree``
is a ``Sequence`` whose first child, a ``Script``, sets the entries once, before the guard's
first tick. What the XML cannot do is plan again: the root fails with the reason, and the
program that ticks it replans (``obtea plan --init ...``), without that action when one was
given up on.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from typing import TYPE_CHECKING

from ...strips import Action
from ..robot_runtime import effect_literals

if TYPE_CHECKING:
    from .btcpp import _Writer

#: The blackboard entry the root's ``_onFailure`` script writes.
FAILURE_KEY = "obtea_failure"
#: The root blackboard entry naming the action given up on ('' while there is none).
GIVEN_UP_KEY = "obtea_given_up"
#: The name of the ``Script`` that sets the policy's entries before the first tick.
INIT_NAME = "no action given up on yet"
#: The name of the ``ScriptCondition`` the goal guard ticks before the plan.
GATE_NAME = "no action given up on"
#: What it writes when no branch applies (BehaviorTree.CPP script string: no quotes inside).
FAILURE_REASON = ("no branch of the tree applies in the state reached: an action failed every retry, or the "
                  "state is one the tree does not cover; plan again from this state")


def retried_action_parent(writer: _Writer, action: Action, parent: ET.Element, retries: int) -> ET.Element:
    """Write the guard and the retry of ``action`` under ``parent``; return the element the
    action's ``KeepRunningUntilFailure`` goes into."""
    sequence = ET.SubElement(parent, "ReactiveSequence", {"name": f"{action.name} unless done"})
    writer.write_condition(effect_literals(action, writer.task.mutex_groups), ET.SubElement(sequence, "Inverter"))
    return ET.SubElement(sequence, "RetryUntilSuccessful", {"num_attempts": str(retries)})


def given_up_reason(action_name: str, retries: int) -> str:
    """What the root writes to :data:`FAILURE_KEY` when ``action_name`` was given up on."""
    return f"{_script_text(action_name)}{_given_up_suffix(retries)}"


def _given_up_suffix(retries: int) -> str:
    return f" failed {retries} times in a row; plan again from this state without it"


def _script_text(text: str) -> str:
    """``text`` as the inside of a BehaviorTree.CPP script string (which has no escapes)."""
    return text.replace("'", "")


def failure_script(retries: int) -> dict[str, str]:
    """The goal guard's attribute that writes the reason of a root FAILURE to the blackboard:
    :func:`given_up_reason` when an action was given up on, else :data:`FAILURE_REASON`."""
    given_up = f"@{GIVEN_UP_KEY}"
    return {"_onFailure": f"{FAILURE_KEY} := ({given_up} == '') ? '{FAILURE_REASON}' : "
                          f"{given_up} .. '{_given_up_suffix(retries)}'"}


def counted_action(leaf: ET.Element, action: Action, counter: int, retries: int) -> None:
    """Give the action's leaf the scripts that count its failures in ``@obtea_failures_<counter>``
    across every entry of its branch, and keep it from starting once an action is given up on."""
    count, given_up = f"@{_counter_key(counter)}", f"@{GIVEN_UP_KEY}"
    leaf.set("_failureIf", f"{given_up} != ''")
    leaf.set("_onSuccess", f"{count} := 0")
    leaf.set("_onFailure", f"{count} += 1; {given_up} := ({given_up} == '' && {count} >= {retries}) ? "
                           f"'{_script_text(action.name)}' : {given_up}")


def _counter_key(counter: int) -> str:
    return f"obtea_failures_{counter}"


def policy_main(main: ET.Element) -> tuple[ET.Element, ET.Element]:
    """``MainTree``'s ``Sequence`` and its ``Script`` (filled by :func:`set_counters` once the
    actions are known); the goal guard goes into the sequence after it."""
    sequence = ET.SubElement(main, "Sequence", {"name": "failure policy"})
    return sequence, ET.SubElement(sequence, "Script", {"name": INIT_NAME})


def given_up_gate(guard: ET.Element) -> ET.Element:
    """The goal guard's second child: the plan runs only while no action is given up on.
    Returns the element the plan's ``ForceFailure`` goes into."""
    gate = ET.SubElement(guard, "ReactiveSequence", {"name": "unless an action was given up on"})
    ET.SubElement(gate, "ScriptCondition", {"name": GATE_NAME, "code": f"@{GIVEN_UP_KEY} == ''"})
    return gate


def set_counters(script: ET.Element, counters: int) -> None:
    """The ``Script`` that starts every count at 0 and no action given up on."""
    script.set("code", "; ".join([f"@{GIVEN_UP_KEY} := ''"]
                                 + [f"@{_counter_key(n)} := 0" for n in range(1, counters + 1)]))
