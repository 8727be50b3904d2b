//! The cases of the forward kinematics' stress runs, which `examples/fk_stress.rs` and the
//! four-lane solver's bit-for-bit test ([`super::fk_lanes`]) both draw: random designs from
//! the property tests' ranges, and joint points of four kinds (anywhere, next to the
//! singularity curve, next to each quadruple point); and the fixed spread of joint points the
//! benchmarks time ([`spread`]: `benches/model.rs`, `benches/batch.rs` and the page's own in
//! `web::probe`). Not an interface: hidden from the documentation, public only so that the
//! example and the benchmarks can use it.

use super::Design;
use super::singular;
use std::f64::consts::PI;

/// `n` joint points spread over the paper design's interesting region, `l1` in `[0.05, 2.05)`
/// and `l2` in `[0.05, 1.55)`, in a fixed scrambled order (multiples of two primes modulo `n`).
pub fn spread(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            (
                0.05 + 2.0 * ((i * 7919) % n) as f64 / n as f64,
                0.05 + 1.5 * ((i * 104_729) % n) as f64 / n as f64,
            )
        })
        .collect()
}

/// SplitMix64: a small deterministic generator, so every run checks the same cases.
pub struct Rng(pub u64);

impl Rng {
    /// The next value, uniform in `[0, 1)` (53 random bits).
    pub fn next_unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A value uniform in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_unit()
    }

    /// A valid design from the property tests' ranges: `a1, a2` in `[-1.5, 1.5)`, `b1, b2` in
    /// `[0.05, 1.5)`.
    pub fn design(&mut self) -> Design {
        loop {
            let (a1, a2) = (self.uniform(-1.5, 1.5), self.uniform(-1.5, 1.5));
            let (b1, b2) = (self.uniform(0.05, 1.5), self.uniform(0.05, 1.5));
            if let Ok(d) = Design::new(a1, a2, b1, b2) {
                return d;
            }
        }
    }

    /// A joint point of one of the [`Places`]' kinds: 0 anywhere in `[0, 3.5)^2`; 1 within
    /// `1e-6` of the singularity curve (`None` where the design has none); 2 and 3 within
    /// `quadruple_radius` of `lambda_0` and `lambda_pi`. Lengths below zero are clipped to
    /// zero; they are not checked against the design's valid range.
    pub fn joint_point(
        &mut self,
        kind: usize,
        places: &Places,
        quadruple_radius: f64,
    ) -> Option<(f64, f64)> {
        Some(match kind {
            0 => (self.uniform(0.0, 3.5), self.uniform(0.0, 3.5)),
            1 if places.curve.is_empty() => return None,
            1 => {
                let point = places.curve[(self.next_unit() * places.curve.len() as f64) as usize];
                self.around(point, -1e-6, 1e-6)
            }
            _ => {
                let q = if kind == 2 {
                    places.lambda_0
                } else {
                    places.lambda_pi
                };
                self.around(q, 0.0, quadruple_radius)
            }
        })
    }

    /// A point at a distance drawn from `[r_lo, r_hi)` from `[l1, l2]` in a random direction,
    /// its coordinates clipped at zero.
    fn around(&mut self, [l1, l2]: [f64; 2], r_lo: f64, r_hi: f64) -> (f64, f64) {
        let (r, a) = (self.uniform(r_lo, r_hi), self.uniform(0.0, 2.0 * PI));
        ((l1 + r * a.cos()).max(0.0), (l2 + r * a.sin()).max(0.0))
    }
}

/// The places of one design that the stress runs draw joint points next to.
pub struct Places {
    /// Points of the joint-space singularity curves, all branches together.
    pub curve: Vec<[f64; 2]>,
    /// The quadruple point `lambda_0`, `[l1, l2]`.
    pub lambda_0: [f64; 2],
    /// The quadruple point `lambda_pi`, `[l1, l2]`.
    pub lambda_pi: [f64; 2],
}

impl Places {
    /// The places of `design`, its curve sampled with `curve_samples` points a branch (as
    /// [`singular::joint_space_curves`] takes them).
    pub fn of(design: &Design, curve_samples: usize) -> Places {
        let (q0, qpi) = (singular::lambda_0(design), singular::lambda_pi(design));
        Places {
            curve: singular::joint_space_curves(design, curve_samples)
                .into_iter()
                .flatten()
                .collect(),
            lambda_0: [q0.l1, q0.l2],
            lambda_pi: [qpi.l1, qpi.l2],
        }
    }
}
