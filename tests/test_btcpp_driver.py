"""The world file obtea writes for its BehaviorTree.CPP 4.10 driver, and running the driver
(``scripts/build-btcpp.sh``; the runs skip without it)."""

from __future__ import annotations

import pytest

from btcpp_build import requires_btcpp
from obtea.bt.btcpp_driver import Perturbation, PlannedFailure, btcpp_prefix, driver_path, run_driver, world_json
from obtea.bt.btcpp_xml import read_btcpp
from obtea.bt.export import export_tree
from obtea.domain.cafe import cafe_task, load_cafe_domain
from obtea.errors import ObteaError
from obtea.planning import plan

DOMAIN = load_cafe_domain()


def coffee(fmt: str = "btcpp"):
    task = cafe_task(goal="On(Coffee,Table2)")
    result = plan(task)
    return task, result, export_tree(result.tree, task, fmt, DOMAIN)


def test_the_world_maps_each_leaf_key_to_its_atom_or_action():
    task, result, xml_text = coffee()
    world = world_json(read_btcpp(xml_text), task, domain=DOMAIN, ticks=lambda action: 3,
                       failures=[PlannedFailure("MoveTo(Table2)", attempt=2, at_tick=2, permanent=True)],
                       perturbations=[Perturbation(4, add=("Holding(Nothing)",))], random_failures=(0.25, 7))
    nodes = {node["id"]: node for node in world["nodes"]}
    assert nodes["PutDown"] == {"id": "PutDown", "kind": "Action", "ports": ["o", "p"]}
    assert nodes["On"]["kind"] == "Condition"
    assert world["conditions"]["On(Coffee,Table2)"] == "On(Coffee,Table2)"
    put_down = world["actions"]["PutDown(Coffee,Table2)"]
    assert put_down["name"] == "PutDown(Coffee,Table2)" and put_down["ticks"] == 3
    assert "Holding(Coffee)" in put_down["pre"] and "On(Coffee,Table2)" in put_down["add"]
    assert set(result.plan) <= set(world["actions"])
    assert world["goal"] == [["On(Coffee,Table2)"]]
    assert world["failures"] == [{"action": "MoveTo(Table2)", "attempt": 2, "at_tick": 2, "permanent": True}]
    assert world["perturbations"] == [{"tick": 4, "add": ["Holding(Nothing)"], "del": []}]
    assert world["random_failures"] == {"probability": 0.25, "seed": 7}
    assert "Holding(Nothing)" in world["state"]


def test_flat_leaves_are_keyed_by_their_node_type():
    task, _result, xml_text = coffee("btcpp-flat")
    world = world_json(read_btcpp(xml_text), task, domain=DOMAIN)
    assert world["conditions"]["On_Coffee_Table2"] == "On(Coffee,Table2)"
    assert world["actions"]["PutDown_Coffee_Table2"]["name"] == "PutDown(Coffee,Table2)"


def test_a_missing_driver_is_a_clear_error(tmp_path, monkeypatch):
    monkeypatch.setenv("OBTEA_BTCPP_PREFIX", str(tmp_path))
    assert btcpp_prefix() == tmp_path and driver_path() is None
    with pytest.raises(ObteaError, match="driver is not built; run scripts/build-btcpp.sh"):
        run_driver("<root/>", {})


@requires_btcpp
def test_the_driver_runs_failures_and_perturbations():
    task, _result, xml_text = coffee()
    world = world_json(read_btcpp(xml_text), task, domain=DOMAIN, ticks=lambda action: 2,
                       failures=[PlannedFailure("Make(Coffee)", permanent=True)])
    run = run_driver(xml_text, world, max_ticks=20)
    assert run.failed == ["Make(Coffee)"] and run.status != "SUCCESS" and not run.goal_reached
    world = world_json(read_btcpp(xml_text), task, domain=DOMAIN, ticks=lambda action: 2,
                       perturbations=[Perturbation(1, add=("On(Coffee,Table2)",))])
    run = run_driver(xml_text, world)
    assert (run.status, run.ticks, run.started) == ("SUCCESS", 1, [])  # someone else delivered it
