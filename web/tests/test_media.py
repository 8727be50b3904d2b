#!/usr/bin/env python3
"""The page's pictures of itself, full screen and sharp text, in headless Chromium:

    python3 web/tests/test_media.py --site target/web [--backend webgl2|webgpu]

Checked:
- F12 (Screenshot) downloads rprpr-screenshot-1.png (CDP Browser.setDownloadBehavior into a
  folder): ImageMagick's identify reads a PNG of the canvas's size, and it shows what the
  page's own CDP screenshot shows (common.differing's measures);
- Ctrl R, a few seconds of dragging the joint point round a circle, Ctrl R again downloads
  rprpr-recording-1.webm: ffprobe reads a VP8 or VP9 video of the canvas's size with frames
  and a duration above zero;
- in a page whose browser has no MediaRecorder (removed before the page's scripts run),
  Ctrl R says that recording needs the native program, and nothing is downloaded;
- F11 puts the canvas in full screen (document.fullscreenElement) and F11 again takes it out;
  after full screen is left the browser's way (Escape: document.exitFullscreen()), F11 enters
  it again;
- at devicePixelRatio 2 the canvas's backing store is twice its CSS size, and the text is
  drawn at that resolution: the controls' text has sharper edges than the same page at
  ratio 1 scaled up twice, and egui's File button is twice as many pixels wide and high;
- no error or exception on the console.
"""

import json
import math
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

MAX_SHARE = 0.002
MAX_BLOCK = 0.25
# A recording of this long (seconds) while the scene plays.
RECORD_SECONDS = 3.0


def options(parser):
    parser.add_argument("--backend", choices=sorted(common.BACKENDS), default="webgl2")


def press(page, key, code, key_code, ctrl=False):
    """A key press and release, with Control held around it if `ctrl` (as a keyboard sends
    it: Control down, the key down and up, Control up)."""
    modifiers = 2 if ctrl else 0
    call = page.browser.call
    if ctrl:
        call("Input.dispatchKeyEvent", type="rawKeyDown", key="Control", code="ControlLeft",
             windowsVirtualKeyCode=17, modifiers=2)
    for kind in ("keyDown", "keyUp"):
        call("Input.dispatchKeyEvent", type=kind, key=key, code=code,
             windowsVirtualKeyCode=key_code, modifiers=modifiers)
    if ctrl:
        call("Input.dispatchKeyEvent", type="keyUp", key="Control", code="ControlLeft",
             windowsVirtualKeyCode=17, modifiers=0)


def downloads_into(page, folder):
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    page.browser.call("Browser.setDownloadBehavior", behavior="allow", downloadPath=folder)


def wait_for_file(folder, name, timeout):
    """The path of `name` in `folder` once the browser has finished writing it, else None."""
    path = os.path.join(folder, name)
    deadline = time.time() + timeout
    while time.time() < deadline:
        partial = [f for f in os.listdir(folder) if f.endswith(".crdownload")]
        if os.path.exists(path) and not partial and os.path.getsize(path) > 0:
            return path
        time.sleep(0.1)
    return None


def canvas_size(page):
    return page.evaluate(
        "(() => { const c = document.getElementById('rprpr');"
        " return [c.width, c.height, c.clientWidth, c.clientHeight, devicePixelRatio]; })()")


def screenshot_check(a, checks, page):
    folder = os.path.join(a.out, "downloads")
    downloads_into(page, folder)
    shown = page.still_screenshot("screen")
    press(page, "F12", "F12", 123)
    path = wait_for_file(folder, "rprpr-screenshot-1.png", 30)
    if not checks.check("F12 downloads rprpr-screenshot-1.png", path is not None,
                        f"the folder holds {os.listdir(folder)}"):
        return
    identify = subprocess.run(["identify", "-format", "%m %w %h", path],
                              capture_output=True, text=True)
    width, height = canvas_size(page)[:2]
    checks.check("the download is a PNG of the canvas's size",
                 identify.stdout.strip() == f"PNG {width} {height}",
                 f"identify: {identify.stdout.strip() or identify.stderr.strip()}; "
                 f"canvas {width} x {height}")
    share, block = common.differing(path, shown, os.path.join(a.out, "screenshot-diff.png"))
    checks.check("the downloaded screenshot shows what the screen shows",
                 share <= MAX_SHARE and block <= MAX_BLOCK,
                 f"{share:.4%} of the pixels differ, the worst 8x8 block {block:.0%}")


def ffprobe(path):
    run = subprocess.run(
        ["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
         "-show_entries", "stream=codec_name,width,height,nb_read_frames",
         "-show_entries", "packet=pts_time", "-of", "json", path],
        capture_output=True, text=True)
    if run.returncode != 0:
        return None, run.stderr.strip()
    info = json.loads(run.stdout)
    stream = (info.get("streams") or [{}])[0]
    times = [float(p["pts_time"]) for p in info.get("packets", []) if "pts_time" in p]
    stream["duration"] = max(times) - min(times) if times else 0.0
    return stream, ""


def recording_check(a, checks, page):
    folder = os.path.join(a.out, "recordings")
    downloads_into(page, folder)
    press(page, "r", "KeyR", 82, ctrl=True)
    # The joint point dragged round a circle in the joint view meanwhile, so that the canvas
    # changes (an unchanged canvas gives the stream no frames).
    x, y, w, h = page.probe("probe_layout", "crossing", a.width, a.height, 1.0)["joint"]["rect"]
    steps = 24
    circle = [(round(x + w * (0.5 + 0.3 * math.cos(2 * math.pi * k / steps))),
               round(y + h * (0.5 + 0.3 * math.sin(2 * math.pi * k / steps))))
              for k in range(steps + 1)]
    page.browser.drag(circle, steps_pause=RECORD_SECONDS / steps)
    press(page, "r", "KeyR", 82, ctrl=True)
    path = wait_for_file(folder, "rprpr-recording-1.webm", 30)
    if not checks.check("Ctrl R, Ctrl R downloads rprpr-recording-1.webm", path is not None,
                        f"the folder holds {os.listdir(folder)}; console: "
                        + "; ".join(t for _, t in page.browser.console if "record" in t)):
        return
    stream, error = ffprobe(path)
    width, height = canvas_size(page)[:2]
    checks.check("ffprobe reads a VP8 or VP9 video of the canvas's size",
                 stream is not None and stream.get("codec_name") in ("vp8", "vp9")
                 and (stream.get("width"), stream.get("height")) == (width, height),
                 f"{stream or error}; canvas {width} x {height}")
    if stream is not None:
        frames = int(stream.get("nb_read_frames") or 0)
        checks.check("the video has frames and a duration",
                     frames > 1 and stream["duration"] > 0,
                     f"{frames} frames over {stream['duration']:.2f} s")


def no_recorder_check(a, checks):
    with common.Page(a, a.backend, before_load="delete window.MediaRecorder;") as page:
        if not checks.check("without MediaRecorder the page is ready", page.state == "ready",
                            f"data-rprpr={page.state!r}"):
            return
        folder = os.path.join(a.out, "no-recorder")
        downloads_into(page, folder)
        press(page, "r", "KeyR", 82, ctrl=True)
        deadline = time.time() + 10
        said = []
        while time.time() < deadline and not said:
            page.evaluate("0")
            said = [t for _, t in page.browser.console if "native program" in t]
            time.sleep(0.1)
        checks.check("without MediaRecorder, Ctrl R says recording needs the native program",
                     bool(said) and "MediaRecorder" in said[0], "; ".join(said) or "nothing said")
        time.sleep(1)
        checks.check("without MediaRecorder nothing is downloaded", not os.listdir(folder),
                     str(os.listdir(folder)))
        checks.no_console_errors(page, " (no MediaRecorder)")


def fullscreen_check(checks, page):
    element = "document.fullscreenElement ? document.fullscreenElement.id || 'some' : null"

    def wait(expected):
        deadline = time.time() + 10
        while time.time() < deadline:
            now = page.evaluate(element)
            if now == expected:
                return now
            time.sleep(0.1)
        return page.evaluate(element)

    press(page, "F11", "F11", 122)
    seen = wait("rprpr")
    checks.check("F11 puts the canvas in full screen", seen == "rprpr",
                 f"document.fullscreenElement: {seen}")
    press(page, "F11", "F11", 122)
    seen = wait(None)
    checks.check("F11 again leaves full screen", seen is None,
                 f"document.fullscreenElement: {seen}")
    # Left the browser's way (Escape, which the page never sees): F11 enters it again.
    press(page, "F11", "F11", 122)
    wait("rprpr")
    page.evaluate("(document.fullscreenElement ? document.exitFullscreen() : Promise.resolve())"
                  ".catch(e => String(e))")
    wait(None)
    press(page, "F11", "F11", 122)
    seen = wait("rprpr")
    checks.check("F11 after leaving full screen with Escape enters it again", seen == "rprpr",
                 f"document.fullscreenElement: {seen}")


def edge_energy(path, crop):
    """The mean of the Sobel gradient's magnitude in a part of a picture (0..1)."""
    x, y, w, h = crop
    run = subprocess.run(
        ["convert", f"{path}[{w}x{h}+{x}+{y}]", "+repage", "-colorspace", "gray",
         "-define", "convolve:scale=!", "-morphology", "Convolve", "Sobel:>",
         "-format", "%[fx:mean]", "info:"], capture_output=True, text=True)
    if run.returncode != 0:
        raise RuntimeError(f"ImageMagick's convert failed: {run.stderr.strip()}")
    return float(run.stdout.strip())


def sharpness_check(a, checks, one):
    with common.Page(a, a.backend, query="preset=crossing", scale=2.0) as page:
        if not checks.check("at devicePixelRatio 2 the page is ready", page.state == "ready",
                            f"data-rprpr={page.state!r}"):
            return
        width, height, css_w, css_h, ratio = canvas_size(page)
        checks.check("at devicePixelRatio 2 the canvas's backing store is twice its CSS size",
                     ratio == 2 and (width, height) == (2 * css_w, 2 * css_h),
                     f"canvas {width} x {height}, CSS {css_w} x {css_h}, ratio {ratio}")
        two = page.still_screenshot("dpr2")
        checks.no_console_errors(page, " (devicePixelRatio 2)")
    # The controls' menu bar and first lines, where the text is.
    crop1 = (0, a.height // 2, a.width // 4, a.height // 5)
    up = os.path.join(a.out, "dpr1-up.png")
    subprocess.run(["convert", one, "-resize", "200%", up], check=True)
    crop2 = tuple(2 * v for v in crop1)
    sharp, blurred = edge_energy(two, crop2), edge_energy(up, crop2)
    checks.check("at devicePixelRatio 2 the text is drawn at twice the resolution",
                 sharp > 1.25 * blurred,
                 f"edge energy {sharp:.4f} against {blurred:.4f} for ratio 1 scaled up")
    small, large = menu_button(a, one, 1), menu_button(a, two, 2)
    checks.check("at devicePixelRatio 2 egui's points are two pixels: the File button is "
                 "twice as large",
                 small is not None and large is not None
                 and all(abs(b - 2 * s) <= 3 for s, b in zip(small, large)),
                 f"the File button {small} at ratio 1, {large} at ratio 2 (w, h)")


# egui's button background (the dark theme's), where the File menu's button is drawn.
BUTTON = ("abs(u.r-50/255)<0.002 && abs(u.g-50/255)<0.002 && abs(u.b-50/255)<0.002"
          " ? 1 : 0")


def menu_button(a, path, scale):
    """The size (w, h) of the first button of the controls' menu bar (File), or None."""
    w, h = a.width * scale, a.height * scale
    found = [c for c in common.components(path, (0, h // 2, w // 3, h // 2), BUTTON)
             if c["area"] > 100 * scale * scale]
    if not found:
        return None
    first = min(found, key=lambda c: (c["y"] // (4 * scale), c["x"]))
    return first["w"], first["h"]


def main():
    a = common.arguments(__doc__, options)
    common.need_tool("identify", "imagemagick")
    common.need_tool("ffprobe", "ffmpeg")
    checks = common.Checks("test_media")
    with common.Page(a, a.backend, query="preset=crossing") as page:
        if not checks.page_ready(page):
            return checks.finish()
        screenshot_check(a, checks, page)
        recording_check(a, checks, page)
        fullscreen_check(checks, page)
        checks.no_console_errors(page)
    no_recorder_check(a, checks)
    with common.Page(a, a.backend, query="preset=crossing") as page:
        one = page.still_screenshot("dpr1")
    sharpness_check(a, checks, one)
    return checks.finish()


if __name__ == "__main__":
    sys.exit(main())
