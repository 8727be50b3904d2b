#!/usr/bin/env python3
"""Touch in the page, as on a tablet: real touch events (CDP Input.dispatchTouchEvent under
Emulation.setTouchEmulationEnabled, which the page receives as pointer events of type
"touch"), each result read from the screen.

    python3 web/tests/test_touch.py --site target/web [--backend webgl2|webgpu]

Checked, on ?preset=crossing at 1280 x 800 (the page module's probe_layout says where
its joint view and y plane lie):
- a finger on the controls is egui's: dragging the l1 slider's knob moves the knob and the
  joint point along l1 only;
- a one-finger drag of the joint point (the white square of the joint view) ends with the
  square under the finger;
- a tap on another solution's marker in the y plane selects it: the white ring of the shown
  solution moves to that marker;
- two fingers spreading to twice their distance about a point of the joint view zoom it
  about that point: the joint point's distance from the fingers' centre doubles;
- two fingers moving together pan the joint view: the joint point moves with them;
- no error or exception on the console.
Each check of the views fails on a page whose window ignores touches (the square, the ring
and the view stay where they were); the slider's is egui's own handling of touches, which the
window leaves alone."""

import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

# How close (pixels) a marker must end to where it is expected.
NEAR = 4.0


def options(parser):
    parser.add_argument("--backend", choices=sorted(common.BACKENDS), default="webgl2")


def touch(page, kind, points):
    """One touch event: `points` are the fingers down after it, as (id, x, y)."""
    page.browser.call("Input.dispatchTouchEvent", type=kind,
                      touchPoints=[dict(x=x, y=y, id=i, radiusX=1, radiusY=1, force=1)
                                   for i, x, y in points])


def gesture(page, frames):
    """Fingers through `frames`: each a list of (id, x, y) down at that moment. A finger that
    appears starts, one that goes away ends; the others move."""
    down = []
    for frame in frames:
        ids = [i for i, _, _ in frame]
        was = [i for i, _, _ in down]
        gone = [p for p in down if p[0] not in ids]
        if gone:
            down = [p for p in down if p[0] in ids]
            touch(page, "touchEnd", down)
        for p in frame:
            if p[0] not in was:
                down = down + [p]
                touch(page, "touchStart", down)
        moved = [p for p in frame if p[0] in was]
        if moved and [tuple(p) for p in frame] != [tuple(p) for p in down]:
            down = list(frame)
            touch(page, "touchMove", down)
        time.sleep(0.02)
    if down:
        touch(page, "touchEnd", [])


WHITE = "u.r>0.99 && u.g>0.99 && u.b>0.99 ? 1 : 0"
# Solution markers: saturated and bright (the numbers, axes and ground are grey or dark).
SATURATED = "saturation>0.45 && lightness>0.3 && lightness<0.85 ? 1 : 0"


def joint_point(path, plot):
    """The joint point: the filled white square in the joint view's plot, as (x, y)."""
    squares = [c for c in common.components(path, plot, WHITE)
               if 40 <= c["area"] <= 400 and abs(c["w"] - c["h"]) <= 3]
    if len(squares) != 1:
        return None, squares
    return (squares[0]["cx"], squares[0]["cy"]), squares


def selection_ring(path, panel):
    """The ring around the shown solution in the y plane: a hollow white square, as (x, y)."""
    rings = [c for c in common.components(path, panel, WHITE)
             if 16 <= c["w"] <= 48 and abs(c["w"] - c["h"]) <= 3
             and c["area"] < c["w"] * c["h"] / 2]
    if len(rings) != 1:
        return None, rings
    return (rings[0]["x"] + rings[0]["w"] / 2, rings[0]["y"] + rings[0]["h"] / 2), rings


def markers(path, panel):
    """The solution markers of the y plane: (x, y) of each saturated round blob."""
    return [(c["cx"], c["cy"]) for c in common.components(path, panel, SATURATED)
            if 40 <= c["area"] <= 600 and abs(c["w"] - c["h"]) <= 3]


# egui's slider knob and rail (the dark theme's inactive widget colour).
WIDGET = ("abs(u.r-60/255)<0.002 && abs(u.g-60/255)<0.002 && abs(u.b-60/255)<0.002"
          " ? 1 : 0")


def slider_knob(path, controls):
    """The centre of the first slider's knob (l1) in the controls: the top-most round blob of
    egui's widget colour (the rails beside it are 8 pixels high)."""
    knobs = [c for c in common.components(path, controls, WIDGET)
             if 14 <= c["h"] <= 24 and 10 <= c["w"] <= 24]
    if not knobs:
        return None
    first = min(knobs, key=lambda c: c["y"])
    return first["cx"], first["cy"]


def distance(a, b):
    return ((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2) ** 0.5


def main():
    a = common.arguments(__doc__, options)
    common.need_tool("convert", "imagemagick")
    checks = common.Checks("test_touch")
    with common.Page(a, a.backend, query="preset=crossing") as page:
        if not checks.page_ready(page):
            return checks.finish()
        page.browser.call("Emulation.setTouchEmulationEnabled", enabled=True,
                          maxTouchPoints=5)
        layout = page.probe("probe_layout", "crossing", a.width, a.height, 1.0)
        plot = layout["joint"]["rect"]
        y_plane = layout["panels"]["y"]
        shot = page.still_screenshot("start")
        start, seen = joint_point(shot, plot)
        if not checks.check("the joint point is on the screen", start is not None,
                            f"white squares in the joint view: {seen}"):
            return checks.finish()

        # A finger on the controls is egui's: dragging the l1 slider's knob changes l1 alone.
        knob = slider_knob(shot, layout["panels"]["controls"])
        if checks.check("the l1 slider's knob is on the screen", knob is not None,
                        f"knob at {knob}"):
            kx, ky = round(knob[0]), round(knob[1])
            gesture(page, [[(8, kx + 4 * k, ky)] for k in range(11)])
            shot = page.still_screenshot("slider")
            after, seen = joint_point(shot, plot)
            moved_knob = slider_knob(shot, layout["panels"]["controls"])
            checks.check("a finger dragging the l1 slider (egui's) changes l1 alone",
                         after is not None and moved_knob is not None
                         and moved_knob[0] > knob[0] + 20 and after[0] > start[0] + 5
                         and abs(after[1] - start[1]) <= 1.5,
                         f"the knob {knob} -> {moved_knob}, the joint point {start} -> {after}")
            start = after or start

        # One finger drags the joint point.
        target = (round(start[0] + 0.15 * plot[2]), round(start[1] + 0.12 * plot[3]))
        steps = 12
        path = [(1, round(start[0] + (target[0] - start[0]) * k / steps),
                 round(start[1] + (target[1] - start[1]) * k / steps)) for k in range(steps + 1)]
        gesture(page, [[p] for p in path])
        shot = page.still_screenshot("drag")
        moved, seen = joint_point(shot, plot)
        checks.check("a one-finger drag brings the joint point under the finger",
                     moved is not None and distance(moved, target) <= NEAR,
                     f"from {start} to {moved}, the finger ended at {target}; {seen}")

        # A tap on another solution's marker in the y plane selects it.
        ring, seen = selection_ring(shot, y_plane)
        found = markers(shot, y_plane)
        others = [m for m in found if ring is None or distance(m, ring) > 12]
        if checks.check("the y plane shows its ring and other solutions",
                        ring is not None and others, f"ring {ring} ({seen}); markers {found}"):
            tapped = (round(others[0][0]), round(others[0][1]))
            gesture(page, [[(2, *tapped)], [(2, tapped[0] + 1, tapped[1])], []])
            shot = page.still_screenshot("tap")
            after, seen = selection_ring(shot, y_plane)
            checks.check("a tap on a solution in the y plane selects it",
                         after is not None and distance(after, tapped) <= NEAR + 2,
                         f"the ring was at {ring}, is at {after}; tapped {tapped}; {seen}")

        # Two fingers spread to twice their distance: the view zooms about their centre.
        before, _ = joint_point(shot, plot)
        centre = (round(before[0] - 0.1 * plot[2]), round(before[1] - 0.08 * plot[3]))
        half = [20 + 2 * k for k in range(11)]  # 20 -> 40: the distance doubles
        frames = [[(3, centre[0] - h, centre[1]), (4, centre[0] + h, centre[1])] for h in half]
        gesture(page, [[frames[0][0]]] + frames)
        shot = page.still_screenshot("pinch")
        after, seen = joint_point(shot, plot)
        ratio = distance(after, centre) / distance(before, centre) if after else 0
        checks.check("a two-finger pinch zooms the joint view about the fingers' centre",
                     after is not None and abs(ratio - 2.0) < 0.1
                     and distance(after, (centre[0] + 2 * (before[0] - centre[0]),
                                          centre[1] + 2 * (before[1] - centre[1]))) <= 2 * NEAR,
                     f"the joint point {before} -> {after}, {ratio:.3f} times as far from "
                     f"{centre}; {seen}")

        # Two fingers moving together: the view pans with them.
        before = after or before
        base = (round(before[0] - 0.05 * plot[2]), round(before[1] + 0.05 * plot[3]))
        shift = (-30, 20)
        frames = [[(5, base[0] - 30 + shift[0] * k / 10, base[1] + shift[1] * k / 10),
                   (6, base[0] + 30 + shift[0] * k / 10, base[1] + shift[1] * k / 10)]
                  for k in range(11)]
        gesture(page, [[frames[0][0]]] + frames)
        shot = page.still_screenshot("pan")
        after, seen = joint_point(shot, plot)
        expected = (before[0] + shift[0], before[1] + shift[1])
        checks.check("two fingers moving together pan the joint view",
                     after is not None and distance(after, expected) <= NEAR,
                     f"the joint point {before} -> {after}, expected {expected}; {seen}")

        checks.no_console_errors(page)
    return checks.finish()


if __name__ == "__main__":
    sys.exit(main())
