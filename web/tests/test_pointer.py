#!/usr/bin/env python3
"""The mouse in the page does what it does in the native window, sent as real mouse events
over the DevTools protocol and read back from the scene file Ctrl S downloads:

- a click in the task space sets the joints by inverse kinematics;
- a click on a real solution's marker in the y plane shows that solution;
- a drag of base joint A1 changes a1 (and only a1);
- the wheel over the joint view zooms it about the point under the pointer;
- a drag across the φ cylinder's panel orbits the camera;
- a click on a real solution's sphere on the φ cylinder shows that solution;
- with the design map shown (a `#scene=` link of the preset with `design_map = true`, made by
  `rprpr link`), a click beside the design's marker sets (a1, a2) there.

What each must end in comes from the window's own mappings and state calls replayed on a
state of their own (`examples/pointer_expectations.rs`, built by `cargo test --release` or
`cargo build --release --example pointer_expectations`), as the native window's tests replay
theirs (tests/it/window_input.rs).

    python3 web/tests/test_pointer.py --site target/web [--rprpr target/release/rprpr]"""

import json
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402
from test_keys import Downloads, joints  # noqa: E402

PRESET = "encircle-lambda-pi"


def extra(parser):
    parser.add_argument(
        "--pointer-expectations",
        default=os.path.join(common.ROOT, "target", "release", "examples",
                             "pointer_expectations"),
        help="the pointer_expectations example (cargo build --release --example "
             "pointer_expectations)")


def expectations(a):
    if not os.access(a.pointer_expectations, os.X_OK):
        raise SystemExit(f"{a.pointer_expectations} is missing: build it with "
                         "`cargo build --release --example pointer_expectations`")
    run = subprocess.run([a.pointer_expectations, PRESET, f"{a.width}x{a.height}"],
                         capture_output=True, text=True)
    if run.returncode != 0:
        raise SystemExit(f"pointer_expectations failed: {run.stderr.strip()}")
    return json.loads(run.stdout)


def click(page, at):
    x, y = at
    page.browser.mouse("mouseMoved", x, y)
    time.sleep(0.1)
    page.browser.mouse("mousePressed", x, y, buttons=1, button="left")
    time.sleep(0.1)
    page.browser.mouse("mouseReleased", x, y, buttons=0, button="left")
    time.sleep(0.3)


def drag(page, start, path):
    page.browser.mouse("mouseMoved", *start)
    time.sleep(0.1)
    page.browser.drag([start] + path, 0.05)
    time.sleep(0.3)


def close(a, b, tolerance):
    return all(abs(x - y) < tolerance for x, y in zip(a, b))


def map_link(a):
    """The `#scene=` code of the preset with the design map shown."""
    text = subprocess.run([common.need_rprpr(a), "presets", PRESET, "--toml"],
                          capture_output=True, text=True, check=True).stdout
    path = os.path.join(a.out, "design-map.toml")
    with open(path, "w") as f:
        f.write(text + "\n[view]\ndesign_map = true\n")
    out = subprocess.run([common.need_rprpr(a), "link", path], capture_output=True, text=True,
                         check=True)
    return out.stdout.strip().split("#", 1)[1]


def fresh(a, query, fragment=""):
    """A page of the preset, with its keyboard focus and a downloads folder."""
    page = common.Page(a, "webgl2", query=query, fragment=fragment)
    page.evaluate("document.getElementById('rprpr').focus()")
    return page, Downloads(page, os.path.join(a.out, "downloads"))


def main():
    a = common.arguments(__doc__, extra)
    want = expectations(a)
    checks = common.Checks("pointer")
    query = f"preset={PRESET}"

    page, downloads = fresh(a, query)
    with page:
        checks.page_ready(page)
        click(page, want["task_click"]["at"])
        saved = downloads.save()
        got = joints(saved, a)
        checks.check("a click in the task space sets the joints by inverse kinematics",
                     close(got, want["task_click"]["joints"], 1e-6),
                     f"joints {got}, inverse kinematics of the click "
                     f"{want['task_click']['joints']}")
        checks.no_console_errors(page, " (task space)")

    page, downloads = fresh(a, query)
    with page:
        click(page, want["y_click"]["at"])
        start = downloads.save()["start"]
        got = (start["y"], start["phi"])
        checks.check(f"a click on solution {want['y_click']['solution']}'s marker in the y "
                     "plane shows it", close(got, want["y_click"]["pose"], 1e-6),
                     f"pose {got}, the solution's {want['y_click']['pose']}")
        checks.no_console_errors(page, " (y plane)")

    page, downloads = fresh(a, query)
    with page:
        d = want["a1_drag"]
        drag(page, d["from"], d["path"])
        design = downloads.save()["design"]
        # Within a quarter of a pixel's metres: the page may take the moves in other frames
        # than the replay, and the view follows the design between them.
        quarter_pixel = 0.25 * (d["a1"] - d["was"]) / (d["path"][-1][0] - d["from"][0])
        checks.check("a drag of base joint A1 changes a1 as the window's mapping gives",
                     abs(design["a1"] - d["a1"]) < quarter_pixel
                     and design["a1"] > d["was"] + 1e-3,
                     f"a1 = {design['a1']}, expected {d['a1']} (was {d['was']})")
        checks.check("the drag leaves a2 alone", design["a2"] == d["a2"],
                     f"a2 = {design['a2']}, was {d['a2']}")
        checks.no_console_errors(page, " (base joint)")

    page, downloads = fresh(a, query)
    with page:
        w, o = want["wheel"], want["orbit"]
        x, y = w["at"]
        page.browser.mouse("mouseMoved", x, y)
        time.sleep(0.1)
        for _ in range(3):
            page.browser.mouse("mouseWheel", x, y, delta_y=-100)
            time.sleep(0.15)
        drag(page, o["from"], o["path"])
        saved = downloads.save()
        view = saved.get("view", {})
        got = view.get("joint_range")
        steps = next((n + 1 for n, r in enumerate(w["ranges"])
                      if got and close(got, r, 1e-9)), None)
        checks.check("three wheel steps zoom the joint view about the pointer",
                     steps is not None,
                     f"joint range {got}: {steps} zoom steps of 10 % about the pointer"
                     if steps else f"joint range {got}, none of {w['ranges']}")
        camera = (saved.get("animation", {}).get("camera") or [{}])[0]
        checks.check("a drag across the cylinder's panel orbits it",
                     abs(camera.get("yaw", 1e9) - o["yaw"]) < 1e-4
                     and abs(camera.get("pitch", 1e9) - o["pitch"]) < 1e-4,
                     f"yaw {camera.get('yaw')} pitch {camera.get('pitch')}, "
                     f"expected {o['yaw']} {o['pitch']}")
        checks.no_console_errors(page, " (wheel and orbit)")
    page, downloads = fresh(a, query)
    with page:
        c = want["sphere_click"]
        click(page, c["at"])
        start = downloads.save()["start"]
        got = (start["y"], start["phi"])
        checks.check(f"a click on solution {c['solution']}'s sphere on the cylinder shows it",
                     close(got, c["pose"], 1e-6), f"pose {got}, the solution's {c['pose']}")
        checks.no_console_errors(page, " (cylinder)")

    page, downloads = fresh(a, "", fragment=map_link(a))
    with page:
        c = want["map_click"]
        page.still_screenshot("design-map", timeout=120)
        click(page, c["at"])
        saved = downloads.save()
        d = saved["design"]
        got = [d["a1"], d["a2"], d["b1"], d["b2"]]
        checks.check("a click in the design map sets the design there",
                     saved.get("view", {}).get("design_map") is True
                     and close(got, c["design"], 1e-9) and abs(got[0] - c["was"][0]) > 1e-3
                     and got[2:] == c["was"][2:],
                     f"design {got}, clicked {c['design']} (was {c['was']})")
        checks.no_console_errors(page, " (design map)")
    sys.exit(checks.finish())


if __name__ == "__main__":
    main()
