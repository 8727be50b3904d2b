//! A nonsingular change of assembly mode: track the six solutions once around lambda_pi
//! (the paper's Fig. 6, loop u) and once around a loop beside it (loop v).
//!
//! `cargo run --release --example encircle_lambda_pi`

use rprpr::model::{Design, singular, tracking::Tracker};

fn octagon(cx: f64, cy: f64, r: f64, start: f64) -> Vec<[f64; 2]> {
    (0..8)
        .map(|k| {
            let a = start + std::f64::consts::TAU * k as f64 / 8.0;
            [cx + r * a.cos(), cy + r * a.sin()]
        })
        .collect()
}

fn main() {
    let design = Design::default();
    let lpi = singular::lambda_pi(&design);
    println!(
        "lambda_pi = ({}, {}), enclosable: {}",
        lpi.l1, lpi.l2, lpi.enclosable
    );
    let half_pi = std::f64::consts::FRAC_PI_2;
    for (name, polygon) in [
        ("u", octagon(lpi.l1, lpi.l2, 0.25, -half_pi)),
        ("v", octagon(1.0, 0.3, 0.15, half_pi)),
    ] {
        let result = match Tracker::around_loop(design, &polygon) {
            Ok(result) => result,
            Err(e) => {
                eprintln!("loop {name}: {e}");
                continue;
            }
        };
        println!(
            "loop {name}: permutation {:?}, assembly modes changed: {}",
            result.permutation, result.changed
        );
    }
}
