#!/usr/bin/env python3
"""The page's first frame, in headless Chromium, and what a browser that cannot run it shows.

    python3 web/tests/test_first_frame.py --site target/web [--rprpr target/release/rprpr]

Checks, for the paper's design and for ?preset=crossing, on WebGPU (SwiftShader) and on WebGL2:
the page says it is ready, names the backend it drew with, shows what `rprpr render --panel
all` draws for the same state at the same size (see common.differing: at most 0.1 % of the
pixels apart by more than 3 %, and no 8 x 8 block with more than a quarter of its pixels
apart, which a missing marker or a moved curve makes), and prints no error or exception on the
console. That the comparison sees a missing marker is checked each run too: the page's own
picture with the joint point's marker painted over must fail it. Then: a browser with neither
WebGPU nor WebGL2 (Chromium with no GPU and no software rasteriser, and one whose
navigator.gpu and getContext are taken away) gets a readable message, never a blank canvas;
and a panic (a browser API that throws under the window) is shown on the page as text.

The pictures are left in target/web-tests/test_first_frame/."""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.dont_write_bytecode = True
import common  # noqa: E402

# Chromium with nothing to draw with: no GPU process and no SwiftShader behind WebGL, and no
# WebGPU flags (it then hands out no WebGPU adapter).
NO_GPU = ["--disable-gpu", "--disable-software-rasterizer"]

# A browser without either API: navigator.gpu removed, getContext giving nothing for WebGL.
NEITHER_STUB = """
Object.defineProperty(Navigator.prototype, 'gpu', { get: () => undefined, configurable: true });
const realGetContext = HTMLCanvasElement.prototype.getContext;
HTMLCanvasElement.prototype.getContext = function (kind, ...rest) {
  if (String(kind).startsWith('webgl')) return null;
  return realGetContext.call(this, kind, ...rest);
};
"""

# A browser API that throws under the window: winit sets the canvas's cursor style with
# `.expect(...)`, so a throwing setProperty('cursor') panics inside the program once the
# pointer is over something that changes the cursor (the joint point: an open hand).
CURSOR_THROWS = """
const realSetProperty = CSSStyleDeclaration.prototype.setProperty;
CSSStyleDeclaration.prototype.setProperty = function (name, ...rest) {
  if (name === 'cursor') throw new Error('stub: cursor styles are read-only here');
  return realSetProperty.call(this, name, ...rest);
};
"""

MAX_SHARE = 0.001
MAX_BLOCK = 0.25
WANTED_ADAPTER = {"webgpu": "webgpu", "webgl2": "gl"}


def joint_point_px(page, preset):
    """Where the joint view draws the joint point, from the page module's own layout."""
    layout = page.probe("probe_layout", preset, page.a.width, page.a.height, 1.0)
    x, y, w, h = layout["joint"]["rect"]
    l1_min, l1_max, l2_min, l2_max = layout["joint"]["range"]
    l1, l2 = layout["joints"]
    return (x + (l1 - l1_min) / (l1_max - l1_min) * w,
            y + (l2_max - l2) / (l2_max - l2_min) * h)


def first_frames(a, checks):
    for preset in (None, "crossing"):
        what = preset or "the paper's design"
        native = common.render(a, ["--panel", "all", "--size", a.size,
                                   *(["--preset", preset] if preset else [])],
                               f"native-{preset or 'paper'}")
        for backend in ("webgpu", "webgl2"):
            name = f"{backend}-{preset or 'paper'}"
            query = f"preset={preset}" if preset else ""
            with common.Page(a, backend, query=query) as page:
                if not checks.check(f"{name}: the page is ready", page.state == "ready",
                                    f"data-rprpr={page.state!r}; {page.message()!r}; "
                                    f"{page.errors()}"):
                    continue
                print(f"      {name}: first frame {page.seconds:.2f} s after navigation; "
                      f"{page.adapter()}", flush=True)
                adapter = page.adapter().lower()
                checks.check(f"{name}: drawn with {backend}",
                             WANTED_ADAPTER[backend] in adapter and
                             (backend != "webgl2" or "webgpu" not in adapter), adapter)
                shot = page.still_screenshot(name)
                share, block = common.differing(shot, native,
                                                os.path.join(a.out, name + "-diff.png"))
                checks.check(f"{name}: {what} as rprpr render draws it",
                             share <= MAX_SHARE and block <= MAX_BLOCK,
                             f"{share:.4%} of the pixels differ (at most {MAX_SHARE:.1%}), "
                             f"the worst 8x8 block {block:.0%} (at most {MAX_BLOCK:.0%})")
                if preset == "crossing" and backend == "webgl2":
                    missing_marker(a, checks, page, preset, shot, native)
                checks.no_console_errors(page, f" ({name})")


def missing_marker(a, checks, page, preset, shot, native):
    """The comparison must see the joint point's marker painted over in the page's picture."""
    x, y = joint_point_px(page, preset)
    painted = os.path.join(a.out, "missing-marker.png")
    colour = common.pixel_colour(shot, int(x) - 14, int(y))
    common.paint_square(shot, painted, x, y, 7, colour)
    share, block = common.differing(painted, native, os.path.join(a.out, "missing-marker-diff.png"))
    checks.check("the comparison fails a picture whose joint point marker is missing",
                 not (share <= MAX_SHARE and block <= MAX_BLOCK),
                 f"{share:.4%} of the pixels differ, the worst 8x8 block {block:.0%}")


def cannot_draw(a, checks):
    for name, flags, stub in (("no GPU, no software rasteriser", NO_GPU, None),
                              ("no navigator.gpu, no WebGL", common.BACKENDS["webgl2"],
                               NEITHER_STUB)):
        with common.Page(a, flags, before_load=stub) as page:
            text = page.message()
            checks.check(f"{name}: the page says it cannot draw",
                         page.state == "error" and "WebGPU or WebGL2" in text,
                         f"data-rprpr={page.state!r}, message {text!r}")
            shot = page.screenshot("cannot-draw-" + ("stub" if stub else "flags"))
            colours = common.drawn_somewhere(shot)
            checks.check(f"{name}: the message is on the screen, not a blank canvas",
                         colours > 2, f"{colours} colours in the screenshot")
            exceptions = [str(e.get("exception", {}).get("description", e.get("text")))
                          for e in page.browser.exceptions]
            checks.check(f"{name}: no uncaught exception", not exceptions, str(exceptions))


def panic_shown(a, checks):
    with common.Page(a, "webgl2", query="preset=encircle-lambda-pi",
                     before_load=CURSOR_THROWS) as page:
        if not checks.check("panic: the page is ready before the stub bites",
                            page.state == "ready", f"data-rprpr={page.state!r}"):
            return
        x, y = joint_point_px(page, "encircle-lambda-pi")
        page.browser.mouse("mouseMoved", x - 30, y)
        page.browser.mouse("mouseMoved", x, y)
        state = page.wait_for(("error",), 20)
        text = page.message()
        checks.check("panic: the page shows the panic as text",
                     state == "error" and "panicked" in text and "Property is read only" in text,
                     f"data-rprpr={state!r}, message {text[:300]!r}")
        page.screenshot("panic")
        logged = [t for kind, t in page.browser.console if kind == "error"]
        checks.check("panic: the panic is on the console too",
                     any("Property is read only" in t for t in logged), str(logged)[:500])


def main():
    a = common.arguments(__doc__)
    common.need_rprpr(a)
    checks = common.Checks("test_first_frame")
    first_frames(a, checks)
    cannot_draw(a, checks)
    panic_shown(a, checks)
    return checks.finish()


if __name__ == "__main__":
    sys.exit(main())
