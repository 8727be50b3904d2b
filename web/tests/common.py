"""Shared helpers of the browser tests (web/tests/test_*.py, run by scripts/web-test): the
command line every test takes, the site served on a free port of 127.0.0.1, headless Chromium
on WebGPU or WebGL2 (web/cdp.py) with the page loaded and ready, the console's errors, checks
that print what they saw, and pictures compared with `rprpr render` (ImageMagick).

Standard library only. A test script does

    import common
    args = common.arguments(__doc__)
    checks = common.Checks("first frame")
    with common.Page(args, "webgl2", query="preset=crossing") as page:
        checks.check("ready", page.state == "ready", page.state)
        checks.no_console_errors(page)
    sys.exit(checks.finish())
"""

import argparse
import functools
import http.server
import json
import os
import shutil
import subprocess
import sys
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "web"))
import cdp  # noqa: E402

# The Chromium flags of each way the page can draw.
BACKENDS = {"webgpu": cdp.WEBGPU, "webgl2": cdp.WEBGL2}


def arguments(doc, extra=None):
    """The options every browser test takes: --site (the built site, scripts/web), --rprpr
    (the native binary, for reference renders), --out (where pictures are left), --size.
    `extra(parser)` adds a test's own. Fails with what to do if the site or the binary is
    missing."""
    parser = argparse.ArgumentParser(description=(doc or "").strip().splitlines()[0])
    parser.add_argument("--site", default=os.path.join(ROOT, "target", "web"),
                        help="the built site (scripts/web)")
    parser.add_argument("--rprpr", default=os.path.join(ROOT, "target", "release", "rprpr"),
                        help="the native binary, for reference renders")
    parser.add_argument("--out", default=None,
                        help="where screenshots and differences are left "
                             "(default target/web-tests/NAME)")
    parser.add_argument("--size", default="1280x800", help="the page's size, WIDTHxHEIGHT")
    parser.add_argument("--timeout", type=float, default=90,
                        help="seconds to wait for the page's first frame")
    if extra:
        extra(parser)
    a = parser.parse_args()
    if not os.path.exists(os.path.join(a.site, "rprpr_bg.wasm")):
        raise SystemExit(f"{a.site}/rprpr_bg.wasm is missing: build the site with scripts/web "
                         "(scripts/web --test for the tests' quick build)")
    try:
        a.width, a.height = (int(v) for v in a.size.lower().split("x"))
    except ValueError:
        raise SystemExit(f"--size {a.size!r} must be WIDTHxHEIGHT, e.g. 1280x800")
    name = os.path.splitext(os.path.basename(sys.argv[0]))[0]
    a.out = a.out or os.path.join(ROOT, "target", "web-tests", name)
    os.makedirs(a.out, exist_ok=True)
    return a


def need_rprpr(a):
    """The native binary, or an error saying how to build it."""
    if not os.access(a.rprpr, os.X_OK):
        raise SystemExit(f"{a.rprpr} is missing: cargo build --release (or pass --rprpr PATH)")
    return a.rprpr


def need_tool(name, package):
    """`name` on PATH, or an error with the line that installs it."""
    path = shutil.which(name)
    if not path:
        raise SystemExit(f"{name} is missing: apt-get install {package}")
    return path


_servers = {}


def serve(folder):
    """Serves `folder` on a free port of 127.0.0.1 in a thread (once per folder); returns the
    port."""
    folder = os.path.abspath(folder)
    if folder in _servers:
        return _servers[folder]

    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    handler = functools.partial(Quiet, directory=folder)
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    _servers[folder] = server.server_address[1]
    return _servers[folder]


class Page:
    """Headless Chromium drawing through `backend` ("webgpu", "webgl2", or a list of flags)
    with the site's index.html (plus `?query`) open; `state` is what the page said
    (`data-rprpr`: "ready", "error", or None if it said nothing within the timeout) and
    `seconds` how long after navigation. `before_load` is JavaScript run in the page before
    its own scripts (a stub of a browser API); `fragment` follows a `#` (`scene=...`). Use as
    a context manager."""

    def __init__(self, a, backend, query="", before_load=None, scale=1.0, wait=True,
                 fragment=""):
        self.a = a
        self.backend = backend
        flags = BACKENDS[backend] if isinstance(backend, str) else list(backend)
        self.browser = cdp.Browser(flags, a.width, a.height, scale)
        try:
            if before_load:
                self.browser.call("Page.addScriptToEvaluateOnNewDocument", source=before_load)
            port = serve(a.site)
            self.url = f"http://127.0.0.1:{port}/index.html" + (f"?{query}" if query else "")
            self.url += f"#{fragment}" if fragment else ""
            started = time.time()
            self.browser.open(self.url)
            self.state = self.browser.wait_for_state(a.timeout) if wait else None
            self.seconds = time.time() - started
        except BaseException:
            self.browser.close()
            raise

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.browser.close()

    def wait_for(self, states, timeout):
        """Waits until the page's `data-rprpr` is one of `states`; returns it (None on a
        timeout)."""
        deadline = time.time() + timeout
        while time.time() < deadline:
            state = self.evaluate("document.documentElement.dataset.rprpr || null")
            if state in states:
                return state
            time.sleep(0.05)
        return None

    def evaluate(self, expression):
        """The value of a JavaScript expression in the page (a promise is awaited)."""
        return self.browser.evaluate(expression)

    def message(self):
        """The text of the page's message element (what a person reads instead of the
        canvas), or "" if it is not shown."""
        return self.evaluate(
            "(() => { const m = document.getElementById('rprpr-message');"
            " return m && m.className.includes('shown') ? m.textContent : ''; })()") or ""

    def errors(self):
        """Every error and assertion on the console and every uncaught exception so far."""
        self.browser.call("Runtime.evaluate", expression="0")  # collect pending events
        out = [t for kind, t in self.browser.console if kind in ("error", "assert")]
        out += [str(e.get("exception", {}).get("description", e.get("text")))
                for e in self.browser.exceptions]
        return out

    def adapter(self):
        """The console's line naming the adapter the page chose."""
        return next((t for _, t in self.browser.console if "adapter" in t), "no adapter line")

    def screenshot(self, name):
        """A screenshot of the page, as `--out`/NAME.png; returns the path."""
        path = os.path.join(self.a.out, name + ".png")
        self.browser.screenshot(path)
        return path

    def still_screenshot(self, name, timeout=30):
        """A screenshot once two in a row are the same (the page has finished drawing what
        it was given); returns the path, or raises after `timeout` seconds."""
        path = self.screenshot(name)
        deadline = time.time() + timeout
        while True:
            time.sleep(0.2)
            again = self.screenshot(name + ".again")
            if open(path, "rb").read() == open(again, "rb").read():
                os.remove(again)
                return path
            if time.time() > deadline:
                raise RuntimeError(f"the page kept changing for {timeout} s ({name})")
            os.replace(again, path)

    def probe(self, function, *args):
        """Calls the page module's `function` (src/web/probe.rs) with `args` and returns its
        JSON answer; raises with the module's error."""
        call = ", ".join(json.dumps(v) for v in args)
        text = self.evaluate(
            f"import('./rprpr.js').then(m => m.{function}({call}))")
        if text is None:
            raise RuntimeError(f"{function} gave no answer (is the site older than the tests?)")
        value = json.loads(text)
        if isinstance(value, dict) and "error" in value:
            raise RuntimeError(f"{function}: {value['error']}")
        return value


class Checks:
    """Named checks, each printed as it is made ("ok" or "FAIL" with what was seen);
    `finish()` prints a summary and returns the exit status (0 only if every check passed)."""

    def __init__(self, title):
        self.title = title
        self.passed = 0
        self.failed = []

    def check(self, name, ok, seen=""):
        if ok:
            self.passed += 1
            print(f"ok    {name}" + (f" ({seen})" if seen else ""), flush=True)
        else:
            self.failed.append(name)
            print(f"FAIL  {name}: {seen}", flush=True)
        return ok

    def page_ready(self, page):
        """Checks that `page` started (its `data-rprpr` is "ready"), saying what it shows if
        not; returns whether it did."""
        return self.check("the page is ready", page.state == "ready",
                          f"data-rprpr={page.state!r}; {page.message()!r}")

    def no_console_errors(self, page, what=""):
        errors = page.errors()
        return self.check(f"no error or exception on the console{what}", not errors,
                          "; ".join(errors)[:2000])

    def finish(self):
        total = self.passed + len(self.failed)
        if self.failed:
            print(f"{self.title}: {len(self.failed)} of {total} checks failed: "
                  + ", ".join(self.failed), flush=True)
            return 1
        print(f"{self.title}: all {total} checks passed", flush=True)
        return 0


def render(a, args, name):
    """`rprpr render ARGS --out OUT/NAME.png` (the native offscreen renderer); returns the
    path."""
    path = os.path.join(a.out, name + ".png")
    run = subprocess.run([need_rprpr(a), "render", *args, "--out", path],
                         capture_output=True, text=True)
    if run.returncode != 0:
        raise RuntimeError(f"rprpr render {' '.join(args)} failed: {run.stderr.strip()}")
    return path


# Two renderers' pictures of the same frame differ by a few levels on anti-aliased edges: a
# pixel "differs" when a channel is more than 3 % apart (ImageMagick's -fuzz 3%). Such pixels
# lie scattered along edges, a pixel or two wide; a missing marker, a moved curve or a wrong
# pose is a solid patch. So a picture is judged by two numbers: the share of differing pixels
# over the whole, and the share within the worst 8 x 8 block (BLOCK).
FUZZ = "3%"
BLOCK = 8


def differing(a_path, b_path, diff_path, crop=None):
    """Compares two same-sized pictures, within `crop` ([x, y, w, h], pixels) if given:
    returns (the share of the pixels that differ by more than FUZZ in some channel, the
    largest such share within one BLOCK x BLOCK block). Leaves a black-and-white picture of
    where in `diff_path`."""
    need_tool("compare", "imagemagick")
    inputs = [a_path, b_path]
    if crop:
        x, y, w, h = (int(round(v)) for v in crop)
        inputs = [f"{p}[{w}x{h}+{x}+{y}]" for p in inputs]
    run = subprocess.run(["compare", "-metric", "AE", "-fuzz", FUZZ, *inputs,
                          "-compose", "src", "-highlight-color", "white",
                          "-lowlight-color", "black", diff_path],
                         capture_output=True, text=True)
    if run.returncode not in (0, 1):
        raise RuntimeError(f"ImageMagick's compare failed: {run.stderr.strip()}")
    count = int(float(run.stderr.split()[0]))
    w, h = (int(v) for v in subprocess.run(
        ["identify", "-format", "%w %h", diff_path], capture_output=True, text=True,
        check=True).stdout.split())
    # The mask averaged over blocks (padded with black, which differs nowhere, to whole
    # blocks): the brightest block is the worst.
    padded = f"{-(-w // BLOCK) * BLOCK}x{-(-h // BLOCK) * BLOCK}"
    run = subprocess.run(["convert", diff_path, "-colorspace", "gray", "-threshold", "50%",
                          "-background", "black", "-gravity", "northwest", "-extent", padded,
                          "-scale", f"{100 / BLOCK}%", "-format", "%[fx:maxima]", "info:"],
                         capture_output=True, text=True)
    if run.returncode != 0:
        raise RuntimeError(f"ImageMagick's convert failed: {run.stderr.strip()}")
    return count / (w * h), float(run.stdout.split()[0])


def pixel_colour(path, x, y):
    """The colour of one pixel, as ImageMagick names it (e.g. "srgb(11,14,19)")."""
    run = subprocess.run(["convert", path, "-format", f"%[pixel:p{{{x},{y}}}]", "info:"],
                         capture_output=True, text=True, check=True)
    return run.stdout.strip()


def paint_square(path, out, x, y, half, colour):
    """A copy of `path` with the square of half-side `half` around (x, y) filled with
    `colour`, as `out`."""
    box = f"rectangle {x - half},{y - half} {x + half},{y + half}"
    subprocess.run(["convert", path, "-fill", colour, "-draw", box, out], check=True)


def drawn_somewhere(path, crop=None):
    """How many distinct colours a picture (or a part of it) holds: a blank canvas has one."""
    need_tool("convert", "imagemagick")
    source = path
    if crop:
        x, y, w, h = (int(round(v)) for v in crop)
        source = f"{path}[{w}x{h}+{x}+{y}]"
    run = subprocess.run(["convert", source, "-format", "%k", "info:"],
                         capture_output=True, text=True, check=True)
    return int(run.stdout.split()[0])


def components(path, rect, select):
    """The connected components (8-connected, at least 20 pixels) of the pixels of `path`
    within `rect` ([x, y, w, h]) that `select` (an ImageMagick -fx expression, true where a
    pixel belongs) picks: a list of dicts with the page's bounding box (x, y, w, h), centroid
    (cx, cy) and area."""
    x, y, w, h = (int(round(v)) for v in rect)
    run = subprocess.run(
        ["convert", f"{path}[{w}x{h}+{x}+{y}]", "+repage", "-fx", select,
         "-define", "connected-components:verbose=true",
         "-define", "connected-components:area-threshold=20",
         "-connected-components", "8", "null:"],
        capture_output=True, text=True)
    if run.returncode != 0:
        raise RuntimeError(f"ImageMagick's convert failed: {run.stderr.strip()}")
    out = []
    for line in run.stdout.splitlines()[1:]:
        parts = line.split()
        if len(parts) < 5 or parts[-1] != "srgb(255,255,255)" and "gray(255)" not in parts[-1]:
            continue
        box, centroid, area = parts[1], parts[2], int(parts[3])
        size, bx, by = box.split("+")
        bw, bh = (int(v) for v in size.split("x"))
        cx, cy = (float(v) for v in centroid.split(","))
        out.append(dict(x=x + int(bx), y=y + int(by), w=bw, h=bh, cx=x + cx, cy=y + cy,
                        area=area))
    return out
