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
running at once; after N failures the branch fails and the fallback goes on. What the XML
cannot do is plan again when no branch applies: the root fails with the reason, and the
program that ticks it replans (``obtea plan --init ...``).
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
#: What it writes (BehaviorTree.CPP script string: no quotes inside).
FAILURE_REASON = ("no branch of the tree applies in the state reached: an action failed every retry, or the "
                  "state is one the tree does not cover; plan again from this state")


def retried_action_parent(writer: _Writer, action: Action, parent: ET.Element, retries: int) -> ET.Element:
    """Write the guard and the retry of ``action`` under ``parent``; return the element the
    action's ``KeepRunningUntilFailure`` goes into."""
    sequence = ET.SubElement(parent, "ReactiveSequence", {"name": f"{action.name} unless done"})
    writer.write_condition(effect_literals(action, writer.task.mutex_groups), ET.SubElement(sequence, "Inverter"))
    return ET.SubElement(sequence, "RetryUntilSuccessful", {"num_attempts": str(retries)})


def failure_script() -> dict[str, str]:
    """The goal guard's attribute that writes :data:`FAILURE_REASON` to the blackboard."""
    return {"_onFailure": f"{FAILURE_KEY} := '{FAILURE_REASON}'"}
