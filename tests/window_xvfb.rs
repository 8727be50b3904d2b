//! The real window under a virtual X server (xvfb-run), screenshotted, against
//! `rprpr render --panel all` of the same state. Needs `xvfb-run` and ImageMagick's `import`
//! (`./scripts/test` installs both).

use std::path::Path;
use std::process::Command;

fn bin() -> &'static str {
    env!("CARGO_BIN_EXE_rprpr")
}

fn load(path: &Path) -> image::RgbImage {
    image::open(path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()))
        .to_rgb8()
}

#[test]
fn the_window_shows_the_same_pixels_as_render_panel_all() {
    let dir = std::env::temp_dir().join(format!("rprpr-window-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (reference, shot) = (dir.join("reference.png"), dir.join("window.png"));
    let size = "1280x720";
    let status = Command::new(bin())
        .args([
            "render",
            "--panel",
            "all",
            "--preset",
            "encircle-lambda-pi",
            "--size",
            size,
            "--out",
        ])
        .arg(&reference)
        .status()
        .expect("rprpr runs");
    assert!(status.success());

    // Start the window, wait until it has drawn (the screen is no longer black), let it settle,
    // take the screenshot, close the window.
    let script = format!(
        r#""{bin}" window --preset encircle-lambda-pi --size {size} & pid=$!
for i in $(seq 1 60); do
  sleep 1
  import -window root "{shot}" 2>/dev/null || continue
  mean=$(identify -format '%[fx:mean]' "{shot}")
  if awk "BEGIN {{ exit !($mean > 0.02) }}"; then sleep 2; import -window root "{shot}"; break; fi
done
kill $pid; wait $pid 2>/dev/null; true"#,
        bin = bin(),
        shot = shot.display()
    );
    let output = Command::new("xvfb-run")
        .args(["-a", "-s", "-screen 0 1280x720x24", "bash", "-c", &script])
        .output()
        .expect("xvfb-run is installed (./scripts/test installs it)");
    assert!(
        shot.exists(),
        "no screenshot: {}",
        String::from_utf8_lossy(&output.stderr)
    );

    let (a, b) = (load(&reference), load(&shot));
    assert_eq!(a.dimensions(), b.dimensions());
    let differing = a
        .pixels()
        .zip(b.pixels())
        .filter(|(p, q)| p.0.iter().zip(q.0.iter()).any(|(x, y)| x.abs_diff(*y) > 8))
        .count();
    let share = differing as f64 / (a.width() * a.height()) as f64;
    assert!(
        share < 0.005,
        "{:.3} % of the pixels differ between the window and render --panel all",
        share * 100.0
    );
    // And the picture is not empty: the controls and the joint field are there.
    let distinct: std::collections::HashSet<[u8; 3]> = b.pixels().map(|p| p.0).collect();
    assert!(
        distinct.len() > 200,
        "the window shows a nearly uniform picture"
    );
}
