"""``obtea view``: the page's data, the self-contained page, the local server, and the page
itself in headless Chromium (loads without console errors, replays to the end, searches,
folds a 10 000-node tree)."""

from __future__ import annotations

import threading
import urllib.error
import urllib.request
from pathlib import Path

import pytest

from export_helpers import EXAMPLES, coffee_task, coffee_tree
from obtea.bt import tree_size
from obtea.bt.runlog import record_run, run_log
from obtea.cli.main import main
from obtea.viewer import make_server, render_page, view_from_btlog, view_from_runlog
from obtea.viewer.browser import find_chromium, open_chromium
from viewer_helpers import large_tree

COFFEE = str(EXAMPLES / "coffee.json")


def coffee_view(instruction: str | None = "Bring me a coffee") -> dict:
    task = coffee_task()
    return view_from_runlog(run_log(record_run(coffee_tree(task), task), instruction))


def test_the_view_holds_the_tree_and_every_tick() -> None:
    view = coffee_view()
    task = coffee_task()
    assert len(view["kind"]) == tree_size(coffee_tree(task)).nodes == 23
    assert view["parent"][0] == -1 and all(0 <= p < i for i, p in enumerate(view["parent"]) if i)
    assert [t["act"] for t in view["ticks"]][:5] == execute_actions()
    assert view["ticks"][-1]["tc"] == 29 and view["ticks"][-1]["st"] == 2
    assert view["dnf"] == [["On(Coffee,Table1)"], ["On(Tea,Table1)"]]
    assert view["hint"][0] == "On(Coffee,Table1)"  # a fallback is shown with what it makes hold
    assert 0 not in view["fold"] and view["fold"]  # composites below the root start folded


def execute_actions() -> list[str]:
    task = coffee_task()
    return record_run(coffee_tree(task), task).execution.metrics.actions


def test_the_page_is_self_contained_and_escapes_the_data() -> None:
    page = render_page(coffee_view(instruction="</script><script>alert(1)</script>"))
    assert "default-src 'none'" in page  # the browser may fetch nothing
    assert " src=" not in page and " href=" not in page and "@import" not in page
    assert page.count("</script>") == 2  # the data block and the program: the label did not break out
    assert "__DATA__" not in page and "__JS__" not in page and "__CSS__" not in page


def test_the_server_answers_on_localhost_only() -> None:
    server = make_server("<p>hello</p>", port=0)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        host, port = server.server_address[:2]
        assert host == "127.0.0.1"
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/") as response:
            assert response.read() == b"<p>hello</p>"
        with pytest.raises(urllib.error.HTTPError, match="404"):
            urllib.request.urlopen(f"http://127.0.0.1:{port}/other")
    finally:
        server.shutdown()
        server.server_close()


def test_view_command_writes_the_page_and_reads_logs(tmp_path: Path, capsys) -> None:
    page, log = tmp_path / "coffee.html", tmp_path / "run.jsonl"
    assert main(["view", "--problem", COFFEE, "--out", str(page), "--instruction", "coffee please"]) == 0
    assert "coffee please" in page.read_text()
    assert main(["run", "--problem", COFFEE, "--log", str(log), "--log", str(tmp_path / "run.btlog")]) == 0
    assert main(["view", "--log", str(log), "--out", str(tmp_path / "from-log.html")]) == 0
    assert main(["view", "--log", str(tmp_path / "run.btlog"), "--out", str(tmp_path / "btlog.html")]) == 0
    capsys.readouterr()
    assert main(["view", "--log", str(log), "--problem", COFFEE]) == 1
    assert capsys.readouterr().err.startswith("error: --log shows a recorded run")


def test_a_btlog_view_has_one_tick_per_root_start(tmp_path: Path) -> None:
    from obtea.bt.runlog import read_btlog, write_log

    task = coffee_task()
    trace = record_run(coffee_tree(task), task)
    write_log(tmp_path / "run.btlog", trace, start_usec=0)
    view = view_from_btlog(read_btlog(tmp_path / "run.btlog"))
    assert len(view["ticks"]) == len(trace.ticks)
    assert [t["act"] for t in view["ticks"]] == [t.action for t in trace.ticks]
    assert [t["st"] for t in view["ticks"]] == [1] * 5 + [2]
    assert {view["kind"][i] for i in view["fold"]} == {"subtree"}



def test_bad_logs_and_options_of_view_are_one_line_errors(tmp_path: Path, capsys) -> None:
    """A log that names its tree wrongly, a sub-tree instance that includes itself (the page
    would be built forever) and a port out of range are one ``error:`` line with the file."""
    from obtea.bt.runlog import BtLog, BtStatus, Transition, write_btlog

    looped = tmp_path / "loop.btlog"
    write_btlog(looped, BtLog('<root BTCPP_format="4"><BehaviorTree ID="M" _fullpath="">'
                              '<SubTree ID="M" _fullpath="" _uid="1"/></BehaviorTree></root>', 0,
                              [Transition(0, 1, BtStatus.RUNNING)]))
    broken = tmp_path / "broken.btlog"
    write_btlog(broken, BtLog("<root", 0))
    binary = tmp_path / "binary.jsonl"
    binary.write_bytes(b'{"type": "header"}\n\xff\n')
    cases = [
        (["--log", str(looped)], f"error: {looped}: the log's tree XML shows the tree instance '' twice"),
        (["--log", str(broken)], f"error: {broken}: the log's tree XML does not parse"),
        (["--log", str(binary)], f"error: {binary}:2:1: the log is not UTF-8 text (byte 0xff)"),
        (["--problem", COFFEE, "--serve", "--port", "70000"], "error: --port must be 0 to 65535, not 70000"),
    ]
    for argv, message in cases:
        assert main(["view", *argv, "--out", str(tmp_path / "page.html")]) == 1
        err = capsys.readouterr().err
        assert err.startswith(message) and err.count("\n") == 1, err


# --- in the browser -----------------------------------------------------------------------------

browser_missing = find_chromium() is None


@pytest.fixture(scope="module")
def browser():
    if browser_missing:
        pytest.skip("headless Chromium is not available (chromium, chromium-driver, selenium; see install.sh)")
    driver = open_chromium()
    yield driver
    driver.quit()


def load(browser, tmp_path: Path, view: dict):
    path = tmp_path / "view.html"
    path.write_text(render_page(view), encoding="utf-8")
    browser.get(path.as_uri())
    browser.get_log("browser")  # start each page with an empty console record
    return browser


def console_errors(browser) -> list[str]:
    return [entry["message"] for entry in browser.get_log("browser") if entry["level"] in ("SEVERE", "WARNING")]


def text(browser, element_id: str) -> str:
    return browser.find_element("id", element_id).text


@pytest.mark.slow
def test_page_loads_cleanly_and_replays_to_the_end(browser, tmp_path: Path) -> None:
    path = tmp_path / "view.html"
    path.write_text(render_page(coffee_view()), encoding="utf-8")
    browser.get(path.as_uri())
    assert console_errors(browser) == []
    assert text(browser, "instruction").endswith("Bring me a coffee")
    assert text(browser, "tick-label") == "tick 1 / 6"
    assert text(browser, "action") == "MoveTo(CoffeeStation)"
    # the running action is shown: follow unfolds the active path down to it
    running = browser.find_elements("css selector", "#tree .row.st-1")
    assert running and running[-1].text.endswith("MoveTo(CoffeeStation)") and running[-1].is_displayed()
    for _ in range(5):
        browser.find_element("id", "next").click()
    assert text(browser, "tick-label") == "tick 6 / 6"
    assert text(browser, "root-status") == "success" and text(browser, "total-cost") == "29"
    assert "On(Coffee,Table1)" in text(browser, "state")
    browser.find_element("id", "next").click()  # past the end: stays there
    assert text(browser, "tick-label") == "tick 6 / 6"
    browser.find_element("id", "first").click()
    assert text(browser, "total-cost") == "0" and text(browser, "root-status") == "—"
    browser.find_element("id", "last").click()
    assert text(browser, "action") == "—" and text(browser, "tick-label") == "tick 6 / 6"
    assert console_errors(browser) == []


def test_search_finds_and_reveals_folded_nodes(browser, tmp_path: Path) -> None:
    load(browser, tmp_path, coffee_view())
    browser.execute_script("document.getElementById('follow').checked = false; obteaViewer.collapseAll()")
    box = browser.find_element("id", "search")
    box.send_keys("PickUp\n")
    assert text(browser, "search-count") == "1 of 1"
    current = browser.find_element("css selector", "#tree .row.current")
    assert current.is_displayed() and current.text.endswith("PickUp(Coffee)")
    box.clear()
    box.send_keys("MoveTo(CoffeeStation)\n")
    assert text(browser, "search-count") == "1 of 2"  # the same sub-tree, at two places
    box.send_keys("\n")
    assert text(browser, "search-count") == "2 of 2"
    assert console_errors(browser) == []


@pytest.mark.slow
def test_a_ten_thousand_node_tree_renders_and_folds(browser, tmp_path: Path) -> None:
    task, tree = large_tree()
    trace = record_run(tree, task)
    view = view_from_runlog(run_log(trace))
    assert len(view["kind"]) == 10_101 and len(view["ticks"]) == 1
    load(browser, tmp_path, view)
    viewer = "return obteaViewer."
    assert browser.execute_script(viewer + "nodes") == 10_101
    assert browser.execute_script(viewer + "rendered()") == 101  # the groups start folded
    browser.execute_script("obteaViewer.expandAll()")
    assert browser.execute_script(viewer + "rendered()") == 10_101
    assert browser.execute_script(viewer + "visible()") == 10_101
    assert browser.execute_script("return document.querySelectorAll('#tree .row.st-3').length") == 10_101
    browser.execute_script("obteaViewer.collapseAll()")
    assert browser.execute_script(viewer + "visible()") == 101
    assert console_errors(browser) == []


def test_a_behaviortree_cpp_log_without_halts_shows_each_tick(tmp_path: Path) -> None:
    """BehaviorTree.CPP ticking the contract form in an ordinary loop (never halted): the root
    stays RUNNING, and the viewer still finds each tick and the action started in it."""
    pytest.importorskip("behaviortreepy")
    from export_helpers import run_flat_btcpp
    from obtea.bt.export.btcpp import to_btcpp_xml
    from obtea.bt.runlog import read_btlog

    task = coffee_task()
    path = tmp_path / "robot.btlog"
    run = run_flat_btcpp(to_btcpp_xml(coffee_tree(task), task, flat=True), task, halt=False, log_path=str(path))
    view = view_from_btlog(read_btlog(path))
    assert len(view["ticks"]) == run.steps
    assert [t["act"] for t in view["ticks"] if t["act"]] == run.actions
    assert [t["st"] for t in view["ticks"]][-1] == 2


def test_solve_writes_the_viewer_page_with_the_instruction(tmp_path: Path, capsys) -> None:
    data = Path(__file__).parent / "data" / "intent"
    page = tmp_path / "coffee.html"
    instruction = "Could you please bring me a coffee at table one?"
    code = main(["solve", instruction, "--pipeline", "legacy", "--backend", "replay",
                 "--transcript", str(data / "embedded-coffee.jsonl"), "--view", str(page)])
    assert code == 0 and f"viewer page written to {page}" in capsys.readouterr().out
    text = page.read_text()
    assert instruction in text and '"goal":"On(Coffee,Table1)"' in text
