#!/usr/bin/env python3
"""The page draws the window's other states as the native renderer does, not only its first
frame: a scene file's state opened by a `#scene=` link (made by `rprpr link`), compared with
`rprpr render --panel all SCENE` at the same size (common.differing, as test_first_frame):

- the design map in place of the task space (Fig. 7's map of the design plane);
- the time plots shown, in the light theme;
- the robot's caption and the Geometry tab of a design preset.

A check is shown to be able to fail: the design map's picture is also compared with the
task space's (the same scene without the map), which must differ.

    python3 web/tests/test_views.py --site target/web [--rprpr target/release/rprpr]"""

import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

MAX_SHARE = 0.001
MAX_BLOCK = 0.25

# (name, preset it starts from, lines added to its [view] table, its theme)
STATES = [
    ("design-map", "design-a1-gt-a2", ["design_map = true"], None),
    ("plots-light", "encircle-lambda-pi", ["plots = true", 'tab = "control"'], "light"),
    ("geometry", "design-a1-lt-a2", ['tab = "geometry"'], None),
]


def scene_file(a, name, preset, view, theme):
    """The preset as a scene file, with `view` lines in [view] and the theme; returns its
    path."""
    text = subprocess.run([common.need_rprpr(a), "presets", preset, "--toml"],
                          capture_output=True, text=True, check=True).stdout
    lines = text.splitlines()
    extra = []
    if theme:
        extra.append(f'theme = "{theme}"')
    if "[animation]" in lines:
        i = lines.index("[animation]") + 1
        lines[i:i] = extra
        extra = []
    if "[view]" in lines:
        i = lines.index("[view]") + 1
        lines[i:i] = view
    else:
        lines += ["", "[animation]", *extra, "", "[view]", *view] if extra else \
            ["", "[view]", *view]
    path = os.path.join(a.out, f"{name}.toml")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def link(a, path):
    out = subprocess.run([common.need_rprpr(a), "link", path], capture_output=True, text=True)
    if out.returncode != 0:
        raise SystemExit(f"rprpr link {path} failed: {out.stderr.strip()}")
    return out.stdout.strip().split("#", 1)[1]


def same(a, shot, native, name):
    share, block = common.differing(shot, native, os.path.join(a.out, name + "-diff.png"))
    return (share <= MAX_SHARE and block <= MAX_BLOCK,
            f"{share:.4%} of the pixels differ (at most {MAX_SHARE:.1%}), the worst 8x8 block "
            f"{block:.0%} (at most {MAX_BLOCK:.0%})")


def main():
    a = common.arguments(__doc__)
    checks = common.Checks("views")
    shots = {}
    for name, preset, view, theme in STATES:
        path = scene_file(a, name, preset, view, theme)
        native = common.render(a, ["--panel", "all", "--size", a.size, path], f"native-{name}")
        with common.Page(a, "webgl2", fragment=link(a, path)) as page:
            if not checks.check(f"{name}: the page is ready", page.state == "ready",
                                f"{page.state!r}; {page.message()!r}; {page.errors()}"):
                continue
            shot = page.still_screenshot(name, timeout=120)
            shots[name] = shot
            ok, seen = same(a, shot, native, name)
            checks.check(f"{name}: the page draws it as rprpr render does", ok, seen)
            checks.no_console_errors(page, f" ({name})")
    if "design-map" in shots:
        path = scene_file(a, "no-map", "design-a1-gt-a2", [], None)
        native = common.render(a, ["--panel", "all", "--size", a.size, path], "native-no-map")
        ok, seen = same(a, shots["design-map"], native, "design-map-vs-task")
        checks.check("the comparison tells the design map from the task space", not ok, seen)
    sys.exit(checks.finish())


if __name__ == "__main__":
    main()
