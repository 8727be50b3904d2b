//! Shared helpers for the model tests.
#![allow(dead_code)]

use rprpr::model::{Design, fk, ik};

/// The largest relative residual of the six solutions at `(l1, l2)`.
pub fn worst_residual(design: &Design, l1: f64, l2: f64) -> f64 {
    let r = fk::solve(design, l1, l2);
    r.solutions
        .iter()
        .map(|s| {
            let [a, b] = ik::relative_residuals(design, l1, l2, s.y, s.phi);
            a.max(b)
        })
        .fold(0.0, f64::max)
}

/// A closed regular polygon of `n` vertices around `(cx, cy)`.
pub fn polygon(cx: f64, cy: f64, r: f64, n: usize, start: f64) -> Vec<[f64; 2]> {
    (0..n)
        .map(|k| {
            let a = start + std::f64::consts::TAU * k as f64 / n as f64;
            [cx + r * a.cos(), cy + r * a.sin()]
        })
        .collect()
}

/// Property-test configuration with `n` cases, unless `PROPTEST_CASES` asks for another number
/// (for long stress runs by hand).
pub fn cases(n: u32) -> proptest::test_runner::Config {
    let mut config = proptest::test_runner::Config::default();
    if std::env::var_os("PROPTEST_CASES").is_none() {
        config.cases = n;
    }
    // Filters (points too close to l = 0, designs on the edge of enclosability) reject a
    // share of the cases; allow that share at any case count.
    config.max_global_rejects = config.max_global_rejects.max(config.cases);
    config
}
