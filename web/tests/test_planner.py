#!/usr/bin/env python3
"""The planner in the page never freezes it: with the paper's design as the page opens, the goal
set to AM3 in the controls and "Cross the singularity" clicked (real mouse events), the
crossing is searched for in the page's web worker (web/worker.js) while the page keeps
drawing; the plan then opens and runs (the Control tab shows, with Pause), as in the native
window. A plan that takes seconds must leave no long gap between the page's animation frames
(see GAP_MS).

The test is tested: the same clicks in a page whose browser has no Worker plan on the page's
own thread, as a browser without workers would; that plan must still arrive, and the gap
measure must see the freeze.

Where the controls draw their buttons comes from the window's own egui code replayed headless
(`examples/controls_layout.rs`, built by `cargo test --release` or `cargo build --release
--example controls_layout`), as the native window's tests find them.

    python3 web/tests/test_planner.py --site target/web [--controls-layout PATH]"""

import json
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

# The page keeps drawing while the plan is made: no gap between its animation frames longer
# than GAP_MS, or than SLOW times its typical gap while planning (one of the page's own frames
# takes up to a second on a software rasteriser of a loaded machine: measured 0.4 s quiet and
# 1.0 s loaded, beside a typical 0.15 and 0.45 s); and at least FRAMES frames. Planning on the
# page's thread stands it still for the whole plan: 3.9 to 5.0 s measured.
GAP_MS = 1000
SLOW = 4
FRAMES = 5
# The controls of the page at this size show the planner's buttons without scrolling.
SIZE = "1400x1100"


def extra(parser):
    parser.add_argument(
        "--controls-layout",
        default=os.path.join(common.ROOT, "target", "release", "examples", "controls_layout"),
        help="the controls_layout example (cargo build --release --example controls_layout)")


def layouts(a):
    """The controls' texts before the clicks and after each: AM2 (opens the goal's list),
    AM3, Cross the singularity."""
    if not os.access(a.controls_layout, os.X_OK):
        raise SystemExit(f"{a.controls_layout} is missing: build it with "
                         "`cargo build --release --example controls_layout`")
    run = subprocess.run([a.controls_layout, "none", SIZE, "AM2", "AM3",
                          "Cross the singularity"], capture_output=True, text=True)
    if run.returncode != 0:
        raise SystemExit(f"controls_layout failed: {run.stderr.strip()}")
    return [json.loads(line) for line in run.stdout.splitlines()]


def find(step, text):
    found = [t for t in step["texts"] if t["text"] == text]
    if len(found) != 1:
        raise SystemExit(f"the controls draw {len(found)} texts '{text}' (replay): "
                         f"{[t['text'] for t in step['texts']]}")
    return found[0]["rect"]


def centre(rect):
    return (rect[0] + rect[2]) / 2, (rect[1] + rect[3]) / 2


def click(page, rect):
    x, y = centre(rect)
    page.browser.mouse("mouseMoved", x, y)
    page.browser.mouse("mousePressed", x, y, buttons=1, button="left")
    time.sleep(0.05)
    page.browser.mouse("mouseReleased", x, y, buttons=0, button="left")
    time.sleep(0.4)


# Every animation frame's time, from now on, in window.__frames.
COUNT_FRAMES = """(() => { window.__frames = [];
  const tick = (t) => { window.__frames.push(t); requestAnimationFrame(tick); };
  requestAnimationFrame(tick); return true; })()"""


def plan_in(page, steps, name):
    """Clicks AM2, AM3 and Cross in the page; waits until the plan's Control tab shows
    (Pause where the replay draws it). Returns (seconds from the click to the plan, the longest
    gap between animation frames meanwhile in ms, or None if the plan never came)."""
    page.evaluate(COUNT_FRAMES)
    click(page, find(steps[0], "AM2"))
    click(page, find(steps[1], "AM3"))
    before = page.still_screenshot(f"{name}-before")
    pause = find(steps[3], "Pause")
    area = [pause[0] - 4, pause[1] - 4, pause[2] - pause[0] + 8, pause[3] - pause[1] + 8]
    started = page.evaluate("performance.now()")
    click(page, find(steps[2], "Cross the singularity"))
    deadline = time.time() + 180
    arrived = None
    while time.time() < deadline:
        now = page.screenshot(f"{name}-after")
        share, _ = common.differing(before, now, os.path.join(page.a.out, f"{name}-diff.png"),
                                    crop=area)
        if share > 0.05:
            arrived = page.evaluate("performance.now()")
            break
        time.sleep(0.2)
    if arrived is None:
        return None, None, None, 0
    frames = page.evaluate(f"window.__frames.filter(t => t >= {started} && t <= {arrived})")
    times = [started] + frames + [arrived]
    gaps = sorted(((b - a, a - started) for a, b in zip(times, times[1:])), reverse=True)
    gap = gaps[0][0]
    typical = sorted(g for g, _ in gaps)[len(gaps) // 2]
    print(f"      {name}: {len(frames)} frames in {(arrived - started) / 1000:.1f} s; longest gaps "
          + ", ".join(f"{g:.0f} ms at {t / 1000:.1f} s" for g, t in gaps[:4]), flush=True)
    return (arrived - started) / 1000, gap, max(GAP_MS, SLOW * typical), len(frames)


def main():
    a = common.arguments(__doc__, extra)
    a.width, a.height = (int(v) for v in SIZE.split("x"))
    a.out = a.out or os.path.join(common.ROOT, "target", "web-tests", "planner")
    os.makedirs(a.out, exist_ok=True)
    steps = layouts(a)
    checks = common.Checks("planner")

    with common.Page(a, "webgl2") as page:
        checks.page_ready(page)
        took, gap, allowed, frames = plan_in(page, steps, "worker")
        checks.check("the plan arrives and runs (the Control tab with Pause)", took is not None,
                     f"{took:.1f} s after the click" if took else "not within 180 s")
        if took is not None:
            checks.check(f"the plan takes long enough to show a freeze (over {2 * GAP_MS} ms)",
                         took > 2 * GAP_MS / 1000, f"{took:.2f} s")
            checks.check("the page kept drawing while it planned",
                         gap <= allowed and frames >= FRAMES,
                         f"{frames} frames; longest gap {gap:.0f} ms, {allowed:.0f} ms allowed")
        checks.no_console_errors(page)

    # Without workers the same plan is made on the page's thread: it still comes, and the
    # measure above sees the page stand still meanwhile.
    with common.Page(a, "webgl2", before_load="delete window.Worker;") as page:
        checks.check("without workers, the page is ready", page.state == "ready",
                     page.state or page.message())
        took, gap, allowed, frames = plan_in(page, steps, "no-worker")
        checks.check("without workers, the plan still arrives", took is not None,
                     f"{took:.1f} s after the click" if took else "not within 180 s")
        if took is not None:
            checks.check("without workers, the measure sees the page stand still",
                         gap > allowed or frames < FRAMES,
                         f"{frames} frames; longest gap {gap:.0f} ms, {allowed:.0f} ms allowed")
        said = any("no web worker" in t for _, t in page.browser.console)
        checks.check("without workers, the console says the work runs on the page's thread",
                     said)
        checks.no_console_errors(page)
    sys.exit(checks.finish())


if __name__ == "__main__":
    main()
