"""How fast the viewer page is with a large tree, in headless Chromium.

Builds a 10 101-node tree whose one tick visits every node (tests/viewer_helpers.py), writes
its page, loads it and times, inside the page (``performance.now()``): the first render (the
100 groups folded), unfolding everything (rendering all 10 101 rows), folding it again,
unfolding again (rows already built), one replay step that recolours every node, and a
search. ``--screenshot FILE`` also saves a picture of the café example mid-replay (the one in
docs/VIEWER.md).

    .venv/bin/python benchmarks/viewer_speed.py --repeat 5
    .venv/bin/python benchmarks/viewer_speed.py --screenshot docs/img/viewer.png
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))

from obtea.bt.runlog import record_run, run_log  # noqa: E402
from obtea.cli.common import load_task  # noqa: E402
from obtea.viewer import render_page, view_from_runlog  # noqa: E402
from obtea.viewer.browser import find_chromium, open_chromium  # noqa: E402
from viewer_helpers import large_tree  # noqa: E402

MEASURE = """
const v = obteaViewer, t = {firstRender: v.timings.firstRender};
let t0 = performance.now(); v.expandAll(); document.body.offsetHeight; t.expandAll = performance.now() - t0;
t0 = performance.now(); v.collapseAll(); document.body.offsetHeight; t.collapseAll = performance.now() - t0;
t0 = performance.now(); v.expandAll(); document.body.offsetHeight; t.expandAgain = performance.now() - t0;
t0 = performance.now(); v.step(0); v.step(1); document.body.offsetHeight; t.stepAll = performance.now() - t0;
t0 = performance.now(); const found = v.search("Act2499"); document.body.offsetHeight; t.search = performance.now() - t0;
t.found = found; t.rendered = v.rendered();
return t;
"""


def screenshot(driver, path: Path, workdir: Path) -> None:
    """The café example, planned and run, shown at tick 3 with a search for ``PickUp``."""
    args = argparse.Namespace(domain="cafe", problem=None, goal="On(Coffee,Table1) & (Active(AC) | Closed(Curtain))",
                              costs="human", seed=1, copies=0)
    from obtea.planning import plan

    task = load_task(args)
    trace = record_run(plan(task).tree, task)
    page = workdir / "cafe.html"
    page.write_text(render_page(view_from_runlog(run_log(trace, "Bring a coffee to table one and cool the room"))))
    driver.set_window_size(1400, 820)
    driver.get(page.as_uri())
    driver.execute_script("obteaViewer.step(3)")
    path.parent.mkdir(parents=True, exist_ok=True)
    driver.save_screenshot(str(path))
    print(f"wrote {path}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeat", type=int, default=3, help="page loads to time (default 3)")
    parser.add_argument("--screenshot", type=Path, metavar="FILE.png", help="also save the café screenshot")
    args = parser.parse_args(argv)
    if find_chromium() is None:
        print("error: chromium, chromedriver or selenium is missing (see install.sh)", file=sys.stderr)
        return 1
    task, tree = large_tree()
    view = view_from_runlog(run_log(record_run(tree, task)))
    driver = open_chromium()
    try:
        with tempfile.TemporaryDirectory() as tmp:
            workdir = Path(tmp)
            page = workdir / "large.html"
            page.write_text(render_page(view), encoding="utf-8")
            print(f"page: {len(view['kind'])} nodes, {page.stat().st_size // 1024} KiB")
            runs = []
            for _ in range(args.repeat):
                driver.get(page.as_uri())
                runs.append(driver.execute_script(MEASURE))
            assert all(run["rendered"] == len(view["kind"]) and run["found"] == 1 for run in runs)
            print(f"{'ms (median of ' + str(args.repeat) + ')':<22} value")
            for key in ("firstRender", "expandAll", "collapseAll", "expandAgain", "stepAll", "search"):
                print(f"{key:<22} {statistics.median(run[key] for run in runs):8.1f}")
            if args.screenshot:
                screenshot(driver, args.screenshot, workdir)
    finally:
        driver.quit()
    return 0


if __name__ == "__main__":
    sys.exit(main())
