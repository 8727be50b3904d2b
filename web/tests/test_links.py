#!/usr/bin/env python3
"""Links that open a state, and the page's files (issue 26), in headless Chromium:

- a `#scene=` link made by `rprpr link` from a saved scene with a non-default state (another
  design, the fourth solution shown and numbered first, the Geometry tab, the time plots, the
  light theme) opens exactly: the page's picture is `rprpr render --panel all --scene FILE`'s
  at the same size, and Ctrl S in the page downloads a scene whose state is the original's;
- File -> Copy link puts the page's own link on the clipboard, and that link opens the same
  state in a new page; where the browser refuses the clipboard, the page says so;
- damaged links (not base64url, over-long, a decompression bomb) open the paper's design and
  say why, never a blank page;
- Ctrl O's file picker and a file dropped on the page open a scene (Ctrl S gives it back), a
  picker closed without a choice leaves the scene as it was and says so, and a file over the
  scene limit is refused before it is read.

Every check fails on an exception or an error on the page's console.

    python3 web/tests/test_links.py --site target/web [--rprpr target/release/rprpr]
        [--backend webgl2|webgpu] [--controls-layout target/release/examples/controls_layout]

File and Copy link are found where the window's own egui code draws them for the linked
state (the headless replay `examples/controls_layout`).

Prints each check's result; exits 0 only when every check passed. Pictures and downloads are
left in target/web-tests/links/."""

import argparse
import base64
import functools
import json
import os
import shutil
import subprocess
import sys
import time
import tomllib
import zlib

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, ".."))
import cdp  # noqa: E402

sys.path.insert(0, here)
import common  # noqa: E402

WIDTH, HEIGHT = 1280, 800
# The design and joints of the saved state; its start is the solver's fourth solution there.
DESIGN = "0.45,-0.25,0.6,0.5"
L1, L2 = 0.9, 0.5
NUMBERING = [4, 1, 2, 3, 6, 5]
# The link limit and the inflate limit of src/scene/link.rs.
LINK_LIMIT = 64 << 10
INFLATE_LIMIT = 1 << 20
# At most this share of the pixels may differ from rprpr render by more than 3 % (as
# scripts/web-check: anti-aliased edges).
MOST_DIFFERING = 0.001

OUT = "target/web-tests/links"


class Failed(Exception):
    pass


def saved_scene(rprpr):
    """A scene file as Ctrl S writes one, with a state unlike the default: another design, the
    solver's fourth solution at (L1, L2) as the start, shown and numbered 1."""
    out = subprocess.run([rprpr, "--design", DESIGN, "fk", "--l1", str(L1), "--l2", str(L2),
                          "--json"], capture_output=True, text=True, check=True)
    solution = json.loads(out.stdout)["solutions"][NUMBERING[0] - 1]
    assert solution["real"], solution
    a1, a2, b1, b2 = DESIGN.split(",")
    return f"""name = "links-test"
description = "a saved state for the link test: another design, the fourth solution first"

[design]
a1 = {a1}
a2 = {a2}
b1 = {b1}
b2 = {b2}

[start]
y = {solution["y"][0]!r}
phi = {solution["phi"][0]!r}

[animation]
motion = "dynamics"
theme = "light"

[view]
shown = 1
numbering = {NUMBERING}
tab = "geometry"
plots = true
design_map = false
"""


def state_differences(saved, original):
    """What differs between two scene files' states (`tomllib` tables); empty if none. The
    start's pose is solved again on opening, so it is compared to 1e-9."""
    problems = []
    for key in ("name", "description"):
        if saved.get(key) != original.get(key):
            problems.append(f"{key}: {saved.get(key)!r}, not {original.get(key)!r}")
    if saved.get("design") != original.get("design"):
        problems.append(f"design: {saved.get('design')}, not {original.get('design')}")
    start, want = saved.get("start", {}), original["start"]
    for key in ("y", "phi"):
        if key not in start or abs(start[key] - want[key]) > 1e-9:
            problems.append(f"start {key}: {start.get(key)}, not {want[key]}")
    for key in ("y_dot", "phi_dot"):
        if start.get(key, 0.0) != 0.0:
            problems.append(f"start {key}: {start[key]}, not 0")
    view = saved.get("view", {})
    for key, value in original["view"].items():
        if view.get(key) != value:
            problems.append(f"view {key}: {view.get(key)!r}, not {value!r}")
    theme = saved.get("animation", {}).get("theme")
    if theme != original["animation"]["theme"]:
        problems.append(f"theme: {theme!r}, not {original['animation']['theme']!r}")
    return problems


def decode_link(link):
    """The scene file in a link, decoded here independently of rprpr (base64url, raw
    DEFLATE)."""
    code = link.split("#", 1)[1]
    assert code.startswith("scene="), link
    code = code[len("scene="):]
    packed = base64.urlsafe_b64decode(code + "=" * (-len(code) % 4))
    return zlib.decompress(packed, -15).decode()


def differing_share(a, b, diff):
    """The share of pixels of `a` and `b` that differ by more than 3 % (ImageMagick)."""
    run = subprocess.run(["compare", "-metric", "AE", "-fuzz", "3%", a, b, diff],
                         capture_output=True, text=True)
    if run.returncode not in (0, 1):
        raise SystemExit(f"ImageMagick's compare failed ({run.stderr.strip()}): "
                         "apt-get install imagemagick")
    return int(float(run.stderr.split()[0])) / (WIDTH * HEIGHT)


class Page:
    """One headless Chromium with the page, keeping every DevTools event."""

    def __init__(self, flags, downloads):
        self.browser = cdp.Browser(flags, WIDTH, HEIGHT, 1)
        self.events = []
        keep = self.browser._event

        def event(message):
            self.events.append(message)
            keep(message)

        self.browser._event = event
        self.downloads = downloads
        os.makedirs(downloads, exist_ok=True)
        self.browser.call("Browser.setDownloadBehavior", behavior="allow",
                          downloadPath=os.path.abspath(downloads), eventsEnabled=True)

    def open(self, url):
        self.browser.open(url)
        state = self.browser.wait_for_state(60)
        if state != "ready":
            raise Failed(f"the page said {state!r}, not 'ready'; console: {self.browser.console}")
        # The canvas takes the keys (as after a click on it, without moving anything).
        self.browser.evaluate("document.getElementById('rprpr').focus()")
        time.sleep(0.3)

    def errors(self):
        """Exceptions and console errors so far."""
        found = [f"{kind}: {text}" for kind, text in self.browser.console
                 if kind in ("error", "assert")]
        found += [str(e.get("exception", {}).get("description", e.get("text")))
                  for e in self.browser.exceptions]
        return found

    def said(self, needle, timeout=20):
        """Waits for a console line holding `needle`; returns it."""
        deadline = time.time() + timeout
        while time.time() < deadline:
            for _, text in self.browser.console:
                if needle in text:
                    return text
            self.browser.evaluate("0")  # lets events in
            time.sleep(0.05)
        raise Failed(f"the console never said {needle!r}: {self.browser.console[-8:]}")

    def ctrl_key(self, key, code, key_code):
        """Ctrl and `key`, as a keyboard sends them: Control down, the key down and up,
        Control up (the page learns of Ctrl from Control's own key event)."""
        send = functools.partial(self.browser.call, "Input.dispatchKeyEvent")
        send(type="rawKeyDown", modifiers=2, key="Control", code="ControlLeft",
             windowsVirtualKeyCode=17)
        send(type="rawKeyDown", modifiers=2, key=key, code=code, windowsVirtualKeyCode=key_code)
        send(type="keyUp", modifiers=2, key=key, code=code, windowsVirtualKeyCode=key_code)
        send(type="keyUp", modifiers=0, key="Control", code="ControlLeft",
             windowsVirtualKeyCode=17)

    def click(self, x, y):
        self.browser.mouse("mouseMoved", x, y)
        self.browser.mouse("mousePressed", x, y, buttons=1, button="left")
        self.browser.mouse("mouseReleased", x, y, button="left")

    def region(self, x, y, half=12):
        """The pixels around (x, y), as a PNG."""
        clip = dict(x=x - half, y=y - half, width=2 * half, height=2 * half, scale=1)
        return self.browser.call("Page.captureScreenshot", format="png", clip=clip)["data"]

    def copy_link(self, places):
        """Opens the File menu and clicks Copy link once the menu is drawn there; `places` are
        the centres of File and Copy link ([`menu_places`])."""
        file_menu, copy = places
        before = self.region(*copy)
        self.click(*file_menu)
        deadline = time.time() + 30
        while self.region(*copy) == before:
            if time.time() > deadline:
                raise Failed(f"the File menu did not open at {file_menu}")
            time.sleep(0.05)
        time.sleep(0.2)
        self.click(*copy)

    def save(self):
        """Ctrl S; returns the downloaded scene file's text."""
        before = set(os.listdir(self.downloads))
        self.ctrl_key("s", "KeyS", 83)
        deadline = time.time() + 20
        while time.time() < deadline:
            new = [f for f in set(os.listdir(self.downloads)) - before
                   if f.endswith(".toml")]
            if new:
                path = os.path.join(self.downloads, new[0])
                time.sleep(0.2)
                with open(path) as f:
                    return new[0], f.read()
            self.browser.evaluate("0")
            time.sleep(0.05)
        raise Failed(f"Ctrl S downloaded nothing into {self.downloads}; "
                     f"console: {self.browser.console[-5:]}")

    def event(self, method, timeout=20):
        deadline = time.time() + timeout
        while time.time() < deadline:
            for e in self.events:
                if e.get("method") == method:
                    self.events.remove(e)
                    return e["params"]
            self.browser.evaluate("0")
            time.sleep(0.05)
        raise Failed(f"no {method} event")

    def close(self):
        self.browser.close()


def menu_places(controls_layout, scene_path):
    """The centres of the File menu's button and of its Copy link item, in CSS pixels, where
    the window's own egui code draws them for the scene at WIDTH x HEIGHT (the headless replay
    `examples/controls_layout`, as test_planner.py finds its buttons)."""
    if not os.access(controls_layout, os.X_OK):
        raise SystemExit(f"{controls_layout} is missing: build it with "
                         "`cargo build --release --example controls_layout`")
    run = subprocess.run([controls_layout, scene_path, f"{WIDTH}x{HEIGHT}", "File"],
                         capture_output=True, text=True)
    if run.returncode != 0:
        raise SystemExit(f"controls_layout failed: {run.stderr.strip()}")
    before, after = [json.loads(line) for line in run.stdout.splitlines()]

    def centre(step, text):
        found = [t["rect"] for t in step["texts"] if t["text"] == text]
        if len(found) != 1:
            raise SystemExit(f"the controls draw {len(found)} texts '{text}' (replay)")
        left, top, right, bottom = found[0]
        return round((left + right) / 2), round((top + bottom) / 2)

    return centre(before, "File"), centre(after, "Copy link")


def check_saved(page, original, label):
    name, text = page.save()
    with open(os.path.join(OUT, f"{label}-saved.toml"), "w") as f:
        f.write(text)
    problems = state_differences(tomllib.loads(text), original)
    if problems:
        raise Failed(f"the page saved ({name}) another state: " + "; ".join(problems))
    return name


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--site", default="target/web")
    parser.add_argument("--rprpr", default="target/release/rprpr")
    parser.add_argument("--backend", choices=["webgl2", "webgpu"], default="webgl2")
    parser.add_argument(
        "--controls-layout",
        default=os.path.join(common.ROOT, "target", "release", "examples", "controls_layout"),
        help="the controls_layout example (cargo build --release --example controls_layout)")
    a = parser.parse_args()
    if not os.path.exists(os.path.join(a.site, "rprpr_bg.wasm")):
        raise SystemExit(f"{a.site}/rprpr_bg.wasm is missing: run scripts/web first")
    if not os.access(a.rprpr, os.X_OK):
        raise SystemExit(f"{a.rprpr} is missing: run cargo build --release first")
    flags = cdp.WEBGPU if a.backend == "webgpu" else cdp.WEBGL2
    shutil.rmtree(OUT, ignore_errors=True)
    os.makedirs(OUT)
    scene_path = os.path.abspath(os.path.join(OUT, "links-test.toml"))
    with open(scene_path, "w") as f:
        f.write(saved_scene(a.rprpr))
    with open(scene_path, "rb") as f:
        original = tomllib.load(f)
    native = os.path.join(OUT, "native.png")
    subprocess.run([a.rprpr, "render", "--panel", "all", "--size", f"{WIDTH}x{HEIGHT}",
                    "--scene", scene_path, "--out", native], check=True)
    places = menu_places(a.controls_layout, scene_path)
    port = common.serve(a.site)
    base = f"http://127.0.0.1:{port}/index.html"
    link = subprocess.run([a.rprpr, "link", scene_path, "--base", base], capture_output=True,
                          text=True, check=True).stdout.strip()

    results = []

    def check(name, body):
        page = Page(flags, os.path.join(OUT, f"downloads-{name}"))
        try:
            detail = body(page)
            errors = page.errors()
            if errors:
                raise Failed(f"errors on the console: {errors}")
            results.append((name, True, detail))
        except (Failed, AssertionError, RuntimeError, ConnectionError) as e:
            results.append((name, False, f"{e}; console errors: {page.errors()}"))
        finally:
            page.close()
        ok, detail = results[-1][1], results[-1][2]
        print(f"{'ok  ' if ok else 'FAIL'} {name}: {detail}", flush=True)

    def picture_matches(page, label):
        shot = os.path.join(OUT, f"{label}.png")
        page.browser.screenshot(shot)
        share = differing_share(native, shot, os.path.join(OUT, f"{label}-diff.png"))
        if share > MOST_DIFFERING:
            raise Failed(f"{share:.3%} of the pixels differ from rprpr render --scene "
                         f"(at most {MOST_DIFFERING:.1%}); see {OUT}/{label}-diff.png")
        return share

    def link_opens_exactly(page):
        page.open(link)
        share = picture_matches(page, "link")
        name = check_saved(page, original, "link")
        return (f"{len(link)}-character link; {share:.3%} of the pixels differ from rprpr "
                f"render; Ctrl S downloaded {name} with the same state")

    def copy_link(page):
        origin = f"http://127.0.0.1:{port}"
        page.browser.call("Browser.grantPermissions", origin=origin,
                          permissions=["clipboardReadWrite", "clipboardSanitizedWrite"])
        page.open(link)
        page.copy_link(places)
        said = page.said("link copied")
        copied = page.browser.evaluate("navigator.clipboard.readText()")
        if not isinstance(copied, str) or not copied.startswith(base + "#scene="):
            raise Failed(f"the clipboard holds {str(copied)[:120]!r}, not a link to {base}")
        problems = state_differences(tomllib.loads(decode_link(copied)), original)
        if problems:
            raise Failed("the copied link holds another state: " + "; ".join(problems))
        # The link in a new page, of a browser of its own.
        other = Page(flags, os.path.join(OUT, "downloads-copied"))
        try:
            other.open(copied)
            share = picture_matches(other, "copied")
            errors = other.errors()
        finally:
            other.close()
        if errors:
            raise Failed(f"errors on the console of the new page: {errors}")
        return (f"{said!r}; the clipboard's link holds the state; opened again, "
                f"{share:.3%} of the pixels differ from rprpr render")

    def copy_refused(page):
        origin = f"http://127.0.0.1:{port}"
        for name in ("clipboard-write", "clipboard-read"):
            page.browser.call("Browser.setPermission", origin=origin, setting="denied",
                              permission={"name": name})
        page.open(link)
        page.copy_link(places)
        said = page.said("the browser refused to put the link on the clipboard")
        return f"{said!r}"

    def bad_link(code, needle):
        def body(page):
            page.open(f"{base}#scene={code}")
            said = page.said(needle)
            if "cannot open the link" not in said:
                raise Failed(f"the page said {said!r}")
            _, text = page.save()
            design = tomllib.loads(text).get("design")
            if design != {"a1": 0.4, "a2": -0.2, "b1": 0.6, "b2": 0.5}:
                raise Failed(f"the page opened the design {design}, not the paper's")
            return f"opened the paper's design and said {said!r}"
        return body

    bomb = zlib.compressobj(9, zlib.DEFLATED, -15)
    bomb = bomb.compress(bytes(40 << 20)) + bomb.flush()
    bomb = base64.urlsafe_b64encode(bomb).decode().rstrip("=")
    assert len(bomb) < LINK_LIMIT

    def picker(page):
        page.open(base)
        page.browser.call("Page.setInterceptFileChooserDialog", enabled=True)
        # A file over the scene limit is refused before it is read.
        big = os.path.abspath(os.path.join(OUT, "big.toml"))
        with open(big, "wb") as f:
            f.truncate((16 << 20) + 1)
        # A picker closed without a choice: the browser's `cancel` on the page's own file
        # input (the one the intercepted picker belongs to); the scene stays as it was.
        page.ctrl_key("o", "KeyO", 79)
        chooser = page.event("Page.fileChooserOpened")
        node = page.browser.call("DOM.resolveNode", backendNodeId=chooser["backendNodeId"])
        page.browser.call("Runtime.callFunctionOn", objectId=node["object"]["objectId"],
                          functionDeclaration="function () { "
                          "this.dispatchEvent(new Event('cancel')); }")
        cancelled = page.said("no file was chosen; the scene is as it was")
        page.ctrl_key("o", "KeyO", 79)
        chooser = page.event("Page.fileChooserOpened")
        page.browser.call("DOM.setFileInputFiles", files=[big],
                          backendNodeId=chooser["backendNodeId"])
        refused = page.said(f"big.toml is {(16 << 20) + 1} bytes, more than the {16 << 20} bytes")
        page.ctrl_key("o", "KeyO", 79)
        chooser = page.event("Page.fileChooserOpened")
        page.browser.call("DOM.setFileInputFiles", files=[scene_path],
                          backendNodeId=chooser["backendNodeId"])
        said = page.said("opened links-test.toml")
        name = check_saved(page, original, "picker")
        return (f"cancelled: {cancelled!r}; refused {refused!r}; {said!r}; Ctrl S downloaded "
                f"{name} with the same state")

    def drop(page):
        page.open(base)
        x, y = WIDTH // 2, HEIGHT // 2
        data = dict(items=[], files=[scene_path], dragOperationsMask=1)
        for kind in ("dragEnter", "dragOver", "drop"):
            page.browser.call("Input.dispatchDragEvent", type=kind, x=x, y=y, data=data)
        said = page.said("opened links-test.toml")
        name = check_saved(page, original, "drop")
        return f"{said!r}; Ctrl S downloaded {name} with the same state"

    check("a #scene= link opens the saved state exactly", link_opens_exactly)
    check("Copy link copies a link that opens the same state", copy_link)
    check("a refused clipboard is said in the status line", copy_refused)
    check("a link that is not base64url", bad_link("not*base64", "not valid base64url"))
    check("an over-long link", bad_link("A" * (LINK_LIMIT + 1), "65537 characters long"))
    check("a decompression bomb", bad_link(bomb, f"more than {INFLATE_LIMIT} bytes"))
    check("Ctrl O's file picker opens a scene file", picker)
    check("a scene file dropped on the page opens", drop)

    failed = [name for name, ok, _ in results if not ok]
    print(f"{len(results) - len(failed)} of {len(results)} checks passed"
          + (f"; failed: {', '.join(failed)}" if failed else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
