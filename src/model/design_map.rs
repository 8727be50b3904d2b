//! The design map: over the plane of base abscissas `(a1, a2)`, for fixed platform lengths
//! `b1, b2`, which quadruple point a real loop can encircle (docs/model.md, "The model and its
//! assumptions", "Which quadruple point can be encircled"), i.e. where a design can change
//! assembly mode without crossing a singularity.
//!
//! # The criterion
//!
//! With `Q = 2 b1 b2 (a1 - a2)/K`, `S = (a1 b1 + a2 b2)/K` and `K = b1 + b2` (the elimination
//! coefficients, which do not depend on the joint lengths), [`singular::lambda_pi`] is inside R4
//! exactly when `2Q > S^2` and [`singular::lambda_0`] exactly when `-2Q > S^2`. Multiplied by
//! `K^2 > 0`:
//!
//! - lambda_pi enclosable: `4 b1 b2 K (a1 - a2) > (a1 b1 + a2 b2)^2`,
//! - lambda_0 enclosable: `4 b1 b2 K (a2 - a1) > (a1 b1 + a2 b2)^2`.
//!
//! Each region is the inside of a parabola in the `(a1, a2)` plane, both tangent at the origin
//! to the line `a1 b1 + a2 b2 = 0`; they never overlap (the left sides have opposite signs).
//! So `a1 > a2` is necessary for lambda_pi but not sufficient: the paper's rule of thumb fails
//! in the part of the half-plane `a1 > a2` outside the parabola, where neither point can be
//! encircled. The line `a1 = a2` itself is no design at all ([`Design::new`] rejects it).
//!
//! Nothing here knows about GPUs; `shaders/design_map.wgsl` evaluates the same two margins per
//! pixel, and `rprpr design-map --bare` writes [`classify_grid`] as a PNG.

use super::design::Design;
use super::singular;
use rayon::prelude::*;

/// What can be encircled at one design point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DesignClass {
    /// lambda_pi lies inside R4: a loop around it changes assembly mode.
    LambdaPi,
    /// lambda_0 lies inside R4.
    Lambda0,
    /// Both quadruple points lie on the singularity curve; no nonsingular mode change.
    Neither,
    /// Not a design: `a1 = a2` (or within [`Design::new`]'s tolerance of it).
    Invalid,
}

impl DesignClass {
    /// The four classes, in the order of [`DesignClass::index`].
    pub const ALL: [DesignClass; 4] = [
        DesignClass::LambdaPi,
        DesignClass::Lambda0,
        DesignClass::Neither,
        DesignClass::Invalid,
    ];

    /// 0 for lambda_pi, 1 for lambda_0, 2 for neither, 3 for invalid.
    pub fn index(self) -> usize {
        match self {
            DesignClass::LambdaPi => 0,
            DesignClass::Lambda0 => 1,
            DesignClass::Neither => 2,
            DesignClass::Invalid => 3,
        }
    }

    /// A name for output: `lambda_pi`, `lambda_0`, `neither`, `invalid`.
    pub fn name(self) -> &'static str {
        match self {
            DesignClass::LambdaPi => "lambda_pi",
            DesignClass::Lambda0 => "lambda_0",
            DesignClass::Neither => "neither",
            DesignClass::Invalid => "invalid",
        }
    }
}

/// The two enclosability margins `(m_pi, m_0)` at `(a1, a2)` for platform lengths `b1, b2`:
/// `m_pi = 4 b1 b2 K (a1 - a2) - (a1 b1 + a2 b2)^2` and `m_0 = -4 b1 b2 K (a1 - a2) - (a1 b1 +
/// a2 b2)^2`. They are `K^2` times the `margin` of [`singular::lambda_pi`] and
/// [`singular::lambda_0`], so they have the same signs: positive exactly when that point can be
/// encircled.
#[inline]
pub fn margins(a1: f64, a2: f64, b1: f64, b2: f64) -> (f64, f64) {
    let k = b1 + b2;
    let t = 4.0 * b1 * b2 * k * (a1 - a2);
    let u = a1 * b1 + a2 * b2;
    let u2 = u * u;
    (t - u2, -t - u2)
}

/// The class of the design `(a1, a2, b1, b2)`; [`DesignClass::Invalid`] wherever
/// [`Design::new`] refuses it (so call it with `b1, b2 > 0`; otherwise every point is invalid).
#[inline]
pub fn classify(a1: f64, a2: f64, b1: f64, b2: f64) -> DesignClass {
    if Design::new(a1, a2, b1, b2).is_err() {
        return DesignClass::Invalid;
    }
    let (m_pi, m_0) = margins(a1, a2, b1, b2);
    if m_pi > 0.0 {
        DesignClass::LambdaPi
    } else if m_0 > 0.0 {
        DesignClass::Lambda0
    } else {
        DesignClass::Neither
    }
}

/// The class of a validated design, by way of [`singular`]'s own quadruple points (slower than
/// [`classify`]; the reference the tests hold it to).
pub fn classify_design(design: &Design) -> DesignClass {
    if singular::lambda_pi(design).enclosable {
        DesignClass::LambdaPi
    } else if singular::lambda_0(design).enclosable {
        DesignClass::Lambda0
    } else {
        DesignClass::Neither
    }
}

/// A rectangle of the `(a1, a2)` plane: `a1` from `a1_min` to `a1_max` (left to right), `a2`
/// from `a2_min` to `a2_max` (bottom to top), metres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DesignRect {
    /// Left edge.
    pub a1_min: f64,
    /// Right edge.
    pub a1_max: f64,
    /// Bottom edge.
    pub a2_min: f64,
    /// Top edge.
    pub a2_max: f64,
}

impl DesignRect {
    /// The centre of pixel `(col, row)` of a `width` x `height` grid over this rectangle, row 0
    /// at the top (largest a2), as `(a1, a2)`.
    #[inline]
    pub fn pixel_centre(&self, width: usize, height: usize, col: usize, row: usize) -> [f64; 2] {
        let dx = (self.a1_max - self.a1_min) / width as f64;
        let dy = (self.a2_max - self.a2_min) / height as f64;
        [
            self.a1_min + (col as f64 + 0.5) * dx,
            self.a2_max - (row as f64 + 0.5) * dy,
        ]
    }
}

/// The classes at the pixel centres of a `width` x `height` grid over `rect`, row by row from
/// the top (see [`DesignRect::pixel_centre`]), on all cores.
pub fn classify_grid(
    rect: &DesignRect,
    b1: f64,
    b2: f64,
    width: usize,
    height: usize,
) -> Vec<DesignClass> {
    let mut out = vec![DesignClass::Invalid; width * height];
    if width == 0 {
        return out;
    }
    out.par_chunks_mut(width)
        .enumerate()
        .for_each(|(row, line)| {
            for (col, cell) in line.iter_mut().enumerate() {
                let [a1, a2] = rect.pixel_centre(width, height, col, row);
                *cell = classify(a1, a2, b1, b2);
            }
        });
    out
}

/// Shares of a classified grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Summary {
    /// Grid points in each class, indexed by [`DesignClass::index`].
    pub counts: [usize; 4],
    /// Grid points with `a1 > a2`.
    pub a1_above: usize,
    /// Of those, the points where lambda_pi can not be encircled: where the paper's rule of
    /// thumb (`a1 > a2` gives lambda_pi) fails.
    pub rule_fails: usize,
}

impl Summary {
    /// The share (0..1) of the whole grid in `class`.
    pub fn share(&self, class: DesignClass) -> f64 {
        let total: usize = self.counts.iter().sum();
        if total == 0 {
            0.0
        } else {
            self.counts[class.index()] as f64 / total as f64
        }
    }

    /// The share (0..1) of the `a1 > a2` points where lambda_pi can not be encircled; `None`
    /// when no grid point has `a1 > a2`.
    pub fn rule_failure_share(&self) -> Option<f64> {
        (self.a1_above > 0).then(|| self.rule_fails as f64 / self.a1_above as f64)
    }
}

/// Counts the classes of `grid` (from [`classify_grid`] with the same `rect` and size), and
/// where the rule of thumb fails.
pub fn summarize(rect: &DesignRect, grid: &[DesignClass], width: usize, height: usize) -> Summary {
    let mut s = Summary {
        counts: [0; 4],
        a1_above: 0,
        rule_fails: 0,
    };
    if width == 0 {
        return s;
    }
    for (i, class) in grid.iter().enumerate() {
        s.counts[class.index()] += 1;
        let [a1, a2] = rect.pixel_centre(width, height, i % width, i / width);
        if a1 > a2 && *class != DesignClass::Invalid {
            s.a1_above += 1;
            if *class != DesignClass::LambdaPi {
                s.rule_fails += 1;
            }
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small deterministic generator (no dev-dependency needed here).
    fn lcg(state: &mut u64) -> f64 {
        *state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (*state >> 11) as f64 / (1u64 << 53) as f64
    }

    #[test]
    fn closed_form_agrees_with_singular_on_random_designs() {
        let mut seed = 7u64;
        let mut seen = [0usize; 4];
        for _ in 0..200_000 {
            let a1 = 4.0 * lcg(&mut seed) - 2.0;
            let a2 = 4.0 * lcg(&mut seed) - 2.0;
            let b1 = 0.05 + 1.5 * lcg(&mut seed);
            let b2 = 0.05 + 1.5 * lcg(&mut seed);
            let d = Design::new(a1, a2, b1, b2).unwrap();
            let class = classify(a1, a2, b1, b2);
            seen[class.index()] += 1;
            let (m_pi, m_0) = margins(a1, a2, b1, b2);
            let (p, z) = (singular::lambda_pi(&d), singular::lambda_0(&d));
            let k2 = (b1 + b2).powi(2);
            // Same quantity up to the factor K^2 and rounding.
            let tol = 1e-12 * (1.0 + a1.abs() + a2.abs()).powi(2) * (b1 + b2).powi(2);
            assert!((m_pi - k2 * p.margin).abs() < tol * k2, "{d:?}");
            assert!((m_0 - k2 * z.margin).abs() < tol * k2, "{d:?}");
            if m_pi.abs() > tol && m_0.abs() > tol {
                assert_eq!(class, classify_design(&d), "{d:?}");
                assert_eq!(class == DesignClass::LambdaPi, p.enclosable);
                assert_eq!(class == DesignClass::Lambda0, z.enclosable);
            }
        }
        // Every real class occurs.
        assert!(
            seen[0] > 1000 && seen[1] > 1000 && seen[2] > 1000,
            "{seen:?}"
        );
    }

    #[test]
    fn the_papers_designs_and_the_rule_of_thumb() {
        assert_eq!(classify(0.4, -0.2, 0.6, 0.5), DesignClass::LambdaPi);
        assert_eq!(classify(-1.0, -0.2, 0.6, 0.5), DesignClass::Lambda0);
        // a1 > a2, yet lambda_pi lies on the curve.
        assert_eq!(classify(1.0, 0.8, 0.6, 0.5), DesignClass::Neither);
        let d = Design::new(1.0, 0.8, 0.6, 0.5).unwrap();
        assert!(!singular::lambda_pi(&d).enclosable && !singular::lambda_0(&d).enclosable);
        assert_eq!(classify(0.3, 0.3, 0.6, 0.5), DesignClass::Invalid);
        assert_eq!(classify(0.3, 0.2, -0.6, 0.5), DesignClass::Invalid);
    }

    #[test]
    fn boundary_is_the_parabola() {
        // On the lambda_pi boundary m_pi = 0: pick u, then d = u^2 / (4 b1 b2 K).
        let (b1, b2) = (0.6, 0.5);
        let k = b1 + b2;
        for u in [-0.5, -0.1, 0.2, 0.7] {
            let d = u * u / (4.0 * b1 * b2 * k);
            // a1 - a2 = d and a1 b1 + a2 b2 = u.
            let a2 = (u - b1 * d) / k;
            let a1 = a2 + d;
            let (m_pi, _) = margins(a1, a2, b1, b2);
            assert!(m_pi.abs() < 1e-12, "{m_pi}");
            // Just inside (larger d) and just outside.
            assert_eq!(classify(a1 + 1e-6, a2, b1, b2), DesignClass::LambdaPi);
            assert_eq!(classify(a1 - 1e-6, a2, b1, b2), DesignClass::Neither);
        }
    }

    #[test]
    fn grid_rows_run_from_the_top_and_summary_counts_the_rule() {
        let rect = DesignRect {
            a1_min: -2.0,
            a1_max: 2.0,
            a2_min: -2.0,
            a2_max: 2.0,
        };
        let (w, h) = (64, 48);
        let grid = classify_grid(&rect, 0.6, 0.5, w, h);
        for (i, c) in grid.iter().enumerate() {
            let [a1, a2] = rect.pixel_centre(w, h, i % w, i / w);
            assert_eq!(*c, classify(a1, a2, 0.6, 0.5));
        }
        // Top-left corner: a1 = -2, a2 = 2, lambda_0; bottom-right: lambda_pi.
        assert_eq!(grid[0], DesignClass::Lambda0);
        assert_eq!(grid[w * h - 1], DesignClass::LambdaPi);
        let s = summarize(&rect, &grid, w, h);
        assert_eq!(s.counts.iter().sum::<usize>(), w * h);
        let fails = grid
            .iter()
            .enumerate()
            .filter(|(i, c)| {
                let [a1, a2] = rect.pixel_centre(w, h, i % w, i / w);
                a1 > a2 && **c == DesignClass::Neither
            })
            .count();
        assert_eq!(s.rule_fails, fails);
        assert!(s.rule_fails > 0 && s.rule_fails < s.a1_above);
        let share: f64 = DesignClass::ALL.iter().map(|c| s.share(*c)).sum();
        assert!((share - 1.0).abs() < 1e-12);
    }
}
