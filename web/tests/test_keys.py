#!/usr/bin/env python3
"""The keyboard in the page does what it does in the native window (docs/window.md),
sent as real key events over the DevTools protocol and read back from what the page saves
(Ctrl S downloads the scene file, read here with Python's own TOML parser) or from the screen:

- T switches the theme and P shows the time plots;
- 1 to 6 show that solution: the saved view names it, and a real one is the pose shown, as
  `rprpr fk` solves it independently;
- a drag of the joint point, then Ctrl Z undoes it, Ctrl Shift Z and Ctrl Y redo it;
- Page Down and Page Up step through the presets in the paper's order;
- Space runs and pauses the dynamics in the Control tab (the motion saved changes while it
  runs and stands still once paused);
- Ctrl + makes the text larger on the screen and Ctrl 0 gives back the very picture of before.

    python3 web/tests/test_keys.py --site target/web [--rprpr target/release/rprpr]"""

import json
import os
import subprocess
import sys
import time
import tomllib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

CTRL, SHIFT = 2, 8


def press(page, key, code, vk, text=None, modifiers=0):
    """A key as a keyboard sends it: the modifiers' own keys first (the page learns of Ctrl
    and Shift from them), then the key down and up, then the modifiers up."""
    send = lambda **p: page.browser.call("Input.dispatchKeyEvent", **p)  # noqa: E731
    held = []
    if modifiers & CTRL:
        held.append(("Control", "ControlLeft", 17))
    if modifiers & SHIFT:
        held.append(("Shift", "ShiftLeft", 16))
    on = 0
    for k, c, v in held:
        on |= CTRL if k == "Control" else SHIFT
        send(type="rawKeyDown", modifiers=on, key=k, code=c, windowsVirtualKeyCode=v)
    down = dict(type="keyDown" if text and not modifiers else "rawKeyDown", modifiers=modifiers,
                key=key, code=code, windowsVirtualKeyCode=vk)
    if text and not modifiers:
        down["text"] = text
    send(**down)
    send(type="keyUp", modifiers=modifiers, key=key, code=code, windowsVirtualKeyCode=vk)
    for k, c, v in reversed(held):
        on &= ~(CTRL if k == "Control" else SHIFT)
        send(type="keyUp", modifiers=on, key=k, code=c, windowsVirtualKeyCode=v)
    time.sleep(0.15)


def letter(page, ch, modifiers=0):
    upper = ch.upper()
    shown = upper if modifiers & SHIFT else ch
    press(page, shown, f"Key{upper}", ord(upper), text=ch, modifiers=modifiers)


class Downloads:
    """The page's downloads, into a folder of the test's own."""

    def __init__(self, page, folder):
        self.page, self.folder = page, folder
        os.makedirs(folder, exist_ok=True)
        for f in os.listdir(folder):
            os.remove(os.path.join(folder, f))
        page.browser.call("Browser.setDownloadBehavior", behavior="allow",
                          downloadPath=os.path.abspath(folder))

    def save(self):
        """Ctrl S; the downloaded scene file, parsed."""
        for f in os.listdir(self.folder):
            os.remove(os.path.join(self.folder, f))
        letter(self.page, "s", CTRL)
        deadline = time.time() + 30
        while time.time() < deadline:
            done = [f for f in os.listdir(self.folder) if f.endswith(".toml")]
            if done:
                time.sleep(0.2)
                with open(os.path.join(self.folder, done[0])) as f:
                    return tomllib.loads(f.read())
            self.page.evaluate("0")
            time.sleep(0.05)
        raise RuntimeError(f"Ctrl S downloaded nothing within 30 s; console: "
                           f"{page_console(self.page)}")


def page_console(page):
    return [t for _, t in page.browser.console][-6:]


def solutions(a, design, l1, l2):
    """The six solutions at (l1, l2), solved by `rprpr fk` (the CLI, not the page)."""
    d = design
    run = subprocess.run([common.need_rprpr(a), "--design",
                          f"{d['a1']},{d['a2']},{d['b1']},{d['b2']}", "fk", "--l1", repr(l1),
                          "--l2", repr(l2), "--json"], capture_output=True, text=True, check=True)
    return json.loads(run.stdout)["solutions"]


def joints(scene, a):
    """The joint lengths of a saved scene's start pose, by `rprpr ik`."""
    d, s = scene["design"], scene["start"]
    run = subprocess.run([common.need_rprpr(a), "--design",
                          f"{d['a1']},{d['a2']},{d['b1']},{d['b2']}", "ik", "--y",
                          repr(s["y"]), "--phi", repr(s["phi"]), "--json"],
                         capture_output=True, text=True, check=True)
    out = json.loads(run.stdout)
    return out["l1"], out["l2"]


def to_px(joint, l1, l2):
    """Where the joint view draws (l1, l2) (web/tests/test_loops.py's mapping)."""
    x, y, w, h = joint["rect"]
    l1_min, l1_max, l2_min, l2_max = joint["range"]
    return (x + (l1 - l1_min) / (l1_max - l1_min) * w,
            y + (l2_max - l2) / (l2_max - l2_min) * h)


def motion(scene):
    s = scene["start"]
    return (s["y"], s["phi"], s.get("y_dot", 0.0), s.get("phi_dot", 0.0))


def main():
    a = common.arguments(__doc__)
    checks = common.Checks("keys")
    with common.Page(a, "webgl2", query="preset=encircle-lambda-pi") as page:
        checks.page_ready(page)
        page.evaluate("document.getElementById('rprpr').focus()")
        downloads = Downloads(page, os.path.join(a.out, "downloads"))
        first = downloads.save()
        checks.check("Ctrl S downloads the preset", first.get("name") == "encircle-lambda-pi",
                     first.get("name"))

        l1, l2 = joints(first, a)
        six = solutions(a, first["design"], l1, l2)
        for k in range(1, 7):
            press(page, str(k), f"Digit{k}", 48 + k, text=str(k))
            saved = downloads.save()
            shown = saved.get("view", {}).get("shown")
            ok, seen = shown == k, f"shown = {shown}"
            s = six[k - 1]
            if ok and s["real"]:
                pose = (saved["start"]["y"], saved["start"]["phi"])
                ok = abs(pose[0] - s["y"][0]) < 1e-6 and abs(pose[1] - s["phi"][0]) < 1e-6
                seen += f", pose {pose} against rprpr fk's ({s['y'][0]}, {s['phi'][0]})"
            checks.check(f"key {k} shows solution {k}" + (" (real)" if s["real"] else ""),
                         ok, seen)
        press(page, "1", "Digit1", 49, text="1")

        # A drag of the joint point straight up, where the page lays out its joint view (the
        # page module's own layout, as the native tests replay theirs).
        joint = page.probe("probe_layout", "encircle-lambda-pi", a.width, a.height, 1.0)["joint"]
        x0, y0 = (round(v) for v in to_px(joint, l1, l2))
        page.browser.drag([(x0, y0)] + [(x0, y0 - 5 * i) for i in range(1, 7)], 0.05)
        time.sleep(0.3)
        dragged = joints(downloads.save(), a)
        checks.check("the drag moved the joints", abs(dragged[1] - l2) > 0.01, f"{dragged}")
        letter(page, "z", CTRL)
        undone = joints(downloads.save(), a)
        checks.check("Ctrl Z undoes the drag", abs(undone[1] - l2) < 1e-3, f"{undone}")
        letter(page, "z", CTRL | SHIFT)
        redone = joints(downloads.save(), a)
        checks.check("Ctrl Shift Z redoes it", abs(redone[1] - dragged[1]) < 1e-9, f"{redone}")
        letter(page, "z", CTRL)
        letter(page, "y", CTRL)
        redone = joints(downloads.save(), a)
        checks.check("Ctrl Y redoes it", abs(redone[1] - dragged[1]) < 1e-9, f"{redone}")

        letter(page, "t")
        theme = downloads.save().get("animation", {}).get("theme")
        checks.check("T switches to the light theme", theme == "light", theme)
        letter(page, "p")
        plots = downloads.save().get("view", {}).get("plots")
        checks.check("P shows the time plots", plots is True, plots)

        press(page, "PageDown", "PageDown", 34)
        name = downloads.save().get("name")
        checks.check("Page Down opens the next preset", name == "beside-lambda-pi", name)
        press(page, "PageUp", "PageUp", 33)
        press(page, "PageUp", "PageUp", 33)
        name = downloads.save().get("name")
        checks.check("Page Up goes back, and back again", name == "crossing", name)

        before = page.still_screenshot("text-1")
        press(page, "=", "Equal", 187, modifiers=CTRL)
        larger = page.still_screenshot("text-larger")
        share, _ = common.differing(before, larger, os.path.join(a.out, "text-diff.png"))
        checks.check("Ctrl + changes the picture (larger text)", share > 0.01,
                     f"{100 * share:.1f} % of the pixels changed")
        press(page, "0", "Digit0", 48, modifiers=CTRL)
        back = page.still_screenshot("text-back")
        share, _ = common.differing(before, back, os.path.join(a.out, "text-back-diff.png"))
        checks.check("Ctrl 0 gives back the picture of before", share == 0,
                     f"{100 * share:.2f} % of the pixels differ")
        checks.no_console_errors(page)

    with common.Page(a, "webgl2", query="preset=singular-transition") as page:
        checks.check("the Fig. 8 page is ready", page.state == "ready",
                     page.state or page.message())
        page.evaluate("document.getElementById('rprpr').focus()")
        downloads = Downloads(page, os.path.join(a.out, "downloads-space"))
        start = motion(downloads.save())
        press(page, " ", "Space", 32, text=" ")
        time.sleep(1.5)
        press(page, " ", "Space", 32, text=" ")
        paused = motion(downloads.save())
        checks.check("Space runs the dynamics (the motion changed)", paused != start,
                     f"{start} -> {paused}")
        time.sleep(1.0)
        still = motion(downloads.save())
        checks.check("Space again pauses them (the motion stands still)", still == paused,
                     f"{paused} -> {still}")
        checks.no_console_errors(page)
    sys.exit(checks.finish())


if __name__ == "__main__":
    main()
