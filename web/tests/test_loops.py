#!/usr/bin/env python3
"""Fig. 6's loops drawn by hand in the page: a mouse drag of the joint point around λπ (loop
u, ?preset=encircle-lambda-pi) ends in the swapped assembly mode, and one beside it (loop v,
?preset=beside-lambda-pi) does not. Read from the screen, as the native window's tests do.

    python3 web/tests/test_loops.py --site target/web [--rprpr target/release/rprpr]
                                    [--backend webgl2|webgpu] [--expect-swap PRESET ...]

For each loop: the page module says where its joint view lies (probe_layout) and the preset's
own loop becomes a path of whole pixels, no step longer than 4; the mouse drags the joint
point along it (Input.dispatchMouseEvent: real pointer events). The same pixels replayed on a
fresh state of the page's module (probe_replay, as the native tests replay theirs on an
AppState) give the state the page should show, as a scene file, and the state of a press and
release at the same end point without the loop ("unchanged"). Checked:
- the tracker's verdict: the shown solution's pose after the loop differs from the start
  (the mode swapped) for the presets in --expect-swap (default: encircle-lambda-pi) and is
  the start's for the others;
- the screen, once still, shows in its robot view, task space, φ cylinder and y plane what
  `rprpr render --panel all` draws for the replayed scene (common.differing's measures);
- the screen's robot view differs from a render of the unchanged state where the mode
  swapped, and matches it where it did not;
- no error or exception on the console.
`--expect-swap beside-lambda-pi` (a wrong expectation) must fail."""

import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.dont_write_bytecode = True
import common  # noqa: E402

LOOPS = ("encircle-lambda-pi", "beside-lambda-pi")
COMPARED = ("robot", "task", "phi", "y")
# Within one panel edges weigh more than over the whole window (the φ cylinder's spheres and
# rims: 0.10 % of its pixels differ between the page and rprpr render); the 8 x 8 blocks are
# what tells a different picture (a marker elsewhere fills blocks entirely).
MAX_SHARE = 0.005
MAX_BLOCK = 0.25


def options(parser):
    parser.add_argument("--backend", choices=sorted(common.BACKENDS), default="webgl2")
    parser.add_argument("--expect-swap", nargs="*", default=["encircle-lambda-pi"],
                        choices=LOOPS, help="the presets whose loop must swap the mode")


def to_px(joint, l1, l2):
    x, y, w, h = joint["rect"]
    l1_min, l1_max, l2_min, l2_max = joint["range"]
    return (x + (l1 - l1_min) / (l1_max - l1_min) * w,
            y + (l2_max - l2) / (l2_max - l2_min) * h)


def pixel_loop(joint, vertices):
    """The loop through `vertices` (l1, l2) as whole pixels, no step longer than 4 pixels;
    the press point first (tests/it/window_input.rs's pixel_loop)."""
    out = []
    for (a1, a2), (b1, b2) in zip(vertices, vertices[1:]):
        ax, ay = to_px(joint, a1, a2)
        bx, by = to_px(joint, b1, b2)
        n = max(1, int(-(-((bx - ax) ** 2 + (by - ay) ** 2) ** 0.5 // 4)))
        for i in range(n):
            t = i / n
            p = [round(ax + t * (bx - ax)), round(ay + t * (by - ay))]
            if not out or out[-1] != p:
                out.append(p)
    end = [round(v) for v in to_px(joint, *vertices[-1])]
    if out[-1] != end:
        out.append(end)
    return out


def one_loop(a, checks, name, swaps):
    with common.Page(a, a.backend, query=f"preset={name}") as page:
        if not checks.check(f"{name}: the page is ready", page.state == "ready",
                            f"data-rprpr={page.state!r}; {page.message()!r}"):
            return
        layout = page.probe("probe_layout", name, a.width, a.height, 1.0)
        pixels = pixel_loop(layout["joint"], layout["path"])
        replayed = page.probe("probe_replay", name, a.width, a.height, json.dumps(pixels))
        unchanged = page.probe("probe_replay", name, a.width, a.height,
                               json.dumps([pixels[0], pixels[-1]]))
        start, shown = replayed["start"], replayed["shown"]
        moved = max(abs(shown[0] - start[0]), abs(shown[1] - start[1]))
        if swaps:
            checks.check(f"{name}: the tracker swaps the mode around the loop", moved > 0.05,
                         f"(y, phi) {start} -> {shown}")
        else:
            checks.check(f"{name}: the tracker keeps the mode around the loop", moved < 0.02,
                         f"(y, phi) {start} -> {shown}")
        x, y = pixels[0]
        page.browser.mouse("mouseMoved", x, y)
        page.browser.mouse("mousePressed", x, y, buttons=1, button="left")
        for x, y in pixels[1:]:
            page.browser.mouse("mouseMoved", x, y, buttons=1, button="left")
            time.sleep(0.008)
        page.browser.mouse("mouseReleased", x, y, buttons=0, button="left")
        # The pointer off the views, so that no hover highlight is in the picture.
        page.browser.mouse("mouseMoved", a.width - 2, a.height - 2)
        shot = page.still_screenshot(f"{name}-after")
        paths = {}
        for what, state in (("replayed", replayed), ("unchanged", unchanged)):
            scene = os.path.join(a.out, f"{name}-{what}.toml")
            with open(scene, "w") as f:
                f.write(state["scene"])
            paths[what] = common.render(a, [scene, "--panel", "all", "--size", a.size],
                                        f"{name}-{what}")
        for panel in COMPARED:
            rect = layout["panels"].get(panel)
            if not checks.check(f"{name}: the window has a {panel} view", rect is not None,
                                str(sorted(layout["panels"]))):
                continue
            share, block = common.differing(shot, paths["replayed"],
                                            os.path.join(a.out, f"{name}-{panel}-diff.png"),
                                            crop=rect)
            checks.check(f"{name}: the {panel} view shows the replayed state",
                         share <= MAX_SHARE and block <= MAX_BLOCK,
                         f"{share:.4%} of its pixels differ, the worst 8x8 block {block:.0%}")
        share, block = common.differing(shot, paths["unchanged"],
                                        os.path.join(a.out, f"{name}-unchanged-diff.png"),
                                        crop=layout["panels"]["robot"])
        same = share <= MAX_SHARE and block <= MAX_BLOCK
        if swaps:
            checks.check(f"{name}: the robot view is not the start's mode", not same,
                         f"{share:.4%} of its pixels differ from the unchanged state's")
        else:
            checks.check(f"{name}: the robot view is the start's mode", same,
                         f"{share:.4%} of its pixels differ from the unchanged state's, "
                         f"the worst 8x8 block {block:.0%}")
        checks.no_console_errors(page, f" ({name})")


def main():
    a = common.arguments(__doc__, options)
    common.need_rprpr(a)
    checks = common.Checks("test_loops")
    for name in LOOPS:
        one_loop(a, checks, name, name in a.expect_swap)
    return checks.finish()


if __name__ == "__main__":
    sys.exit(main())
