//! Roots of a real cubic, accurate where a textbook closed form is not.
//!
//! The closed form (Numerical Recipes' trigonometric / Cardano split) only supplies one
//! well-separated real root. That root is polished by Newton's method, divided out (forward or
//! backward deflation, whichever is stable for its magnitude), and the remaining quadratic is
//! solved with the cancellation-free formula. Finally the quadratic's roots are polished on the
//! full cubic with guarded Newton steps that can never jump onto a neighbouring root.

use super::cube_root;
use num_complex::Complex64;

/// Evaluates `c3 x^3 + c2 x^2 + c1 x + c0` and its derivative (Horner).
#[inline]
fn eval_real(c: &[f64; 4], x: f64) -> (f64, f64) {
    let f = ((c[0] * x + c[1]) * x + c[2]) * x + c[3];
    let df = (3.0 * c[0] * x + 2.0 * c[1]) * x + c[2];
    (f, df)
}

/// Complex Horner evaluation of the cubic and its derivative.
#[inline]
fn eval_complex(c: &[f64; 4], x: Complex64) -> (Complex64, Complex64) {
    let f = ((x * c[0] + c[1]) * x + c[2]) * x + c[3];
    let df = (x * (3.0 * c[0]) + 2.0 * c[1]) * x + c[2];
    (f, df)
}

/// Newton polish of a real root, each step accepted only if it lowers `|f|` (at most four).
fn polish_real(c: &[f64; 4], x: f64) -> f64 {
    // Unbounded: only an infinite or NaN step stops it, which the residual test would reject.
    polish_real_steps(c, x, f64::INFINITY, 4)
}

/// Whether a Newton step is a few units in the last place of `x`: taken then without checking
/// that it lowers the residual (the check costs an evaluation and can change `x` by no more).
#[inline]
fn negligible(step: f64, x: f64) -> bool {
    step.abs() <= 4.0 * f64::EPSILON * x.abs()
}

/// Newton polish of a real root that never moves more than `max_step` (at most three steps).
fn polish_real_guarded(c: &[f64; 4], x: f64, max_step: f64) -> f64 {
    polish_real_steps(c, x, max_step, 3)
}

/// At most `steps` Newton steps from `x`, each shorter than `max_step` and accepted only if it
/// lowers `|f|` (or is negligible, and then the last).
#[inline]
fn polish_real_steps(c: &[f64; 4], mut x: f64, max_step: f64, steps: usize) -> f64 {
    let (mut f, mut df) = eval_real(c, x);
    for _ in 0..steps {
        if f == 0.0 || df == 0.0 {
            break;
        }
        let step = f / df;
        if !(step.abs() < max_step) {
            break;
        }
        if negligible(step, x) {
            return x - step;
        }
        let (nf, ndf) = eval_real(c, x - step);
        if !(nf.abs() < f.abs()) {
            break;
        }
        (x, f, df) = (x - step, nf, ndf);
    }
    x
}

/// Newton polish of a complex root that never moves more than `max_step`, so it cannot
/// wander onto a neighbouring root.
fn polish_complex(c: &[f64; 4], mut x: Complex64, max_step: f64) -> Complex64 {
    let (mut f, mut df) = eval_complex(c, x);
    for _ in 0..3 {
        if f.norm_sqr() == 0.0 || df.norm_sqr() == 0.0 {
            break;
        }
        let step = f / df;
        if !(step.norm_sqr() < max_step * max_step) {
            break;
        }
        let next = x - step;
        if step.norm_sqr() <= (4.0 * f64::EPSILON).powi(2) * x.norm_sqr() {
            return next;
        }
        let (nf, ndf) = eval_complex(c, next);
        if !(nf.norm_sqr() < f.norm_sqr()) {
            break;
        }
        (x, f, df) = (next, nf, ndf);
    }
    x
}

/// Chebyshev fit of `cos(acos(x) / 3)` on `[0, 1]`, highest power first; its error is below
/// `1.8e-9` there (the function is analytic on a neighbourhood of the interval: its nearest
/// singularity, where two roots of `4 t^3 - 3 t = x` meet, is at `x = -1`).
pub(super) const COS_THIRD: [f64; 9] = [
    -0.000_302_854_201_450_862_7,
    0.001_764_856_873_116_898_4,
    -0.004_929_691_172_429_747_5,
    0.009_383_330_570_705_109,
    -0.015_107_275_161_216_753,
    0.024_604_296_792_329_106,
    -0.048_104_441_452_933_48,
    0.166_666_371_144_498_67,
    0.866_025_405_599_565_2,
];

/// The root of `4 t^3 - 3 t = x` (`x` in `[-1, 1]`) that the trigonometric solution calls
/// `cos(theta/3)` for `theta = acos x < pi/2` and `cos((theta + 2 pi)/3)` beyond: the one
/// farthest from the other two, `sign(x) cos(acos|x| / 3)` (the identity
/// `cos((pi - a + 2 pi)/3) = -cos(a/3)` gives the second case from the first).
///
/// A polynomial start ([`COS_THIRD`], error `< 1.8e-9`) and one Newton step on the cubic
/// `4 t^3 - 3 t - x`, whose derivative `12 t^2 - 3` is at least 6 on this branch
/// (`|t| >= cos(pi/6)`), so the step squares the error to below
/// `1e-17`, under the rounding of `t` itself. Replaces an
/// `acos` and a `cos`.
#[inline]
fn isolated_cosine(x: f64) -> f64 {
    let m = x.abs();
    let t = COS_THIRD.iter().fold(0.0, |acc, &c| acc * m + c);
    let t = t - ((4.0 * t * t - 3.0) * t - m) / (12.0 * t * t - 3.0);
    t.copysign(x)
}

/// One real root of the cubic, chosen to be well separated from the other two.
fn isolated_real_root(c: &[f64; 4]) -> f64 {
    let inv = 1.0 / c[0];
    let (a, b, d) = (c[1] * inv, c[2] * inv, c[3] * inv);
    let q = (a * a - 3.0 * b) / 9.0;
    let r = (2.0 * a * a * a - 9.0 * a * b + 27.0 * d) / 54.0;
    let shift = a / 3.0;
    if r * r < q * q * q {
        // Three real roots x_k = -2 sqrt(q) cos((theta + 2 pi k)/3) - a/3 with
        // cos theta = r / q^(3/2). k = 2 is always the middle one; k = 0 is the most isolated
        // for theta < pi/2 (at theta = 0 the other two coincide), k = 1 beyond. Only that one
        // is computed, and without trigonometry: see [`isolated_cosine`].
        let x = (r / (q * q * q).sqrt()).clamp(-1.0, 1.0);
        -2.0 * q.sqrt() * isolated_cosine(x) - shift
    } else {
        // One real root (or a multiple one): Cardano, written to avoid cancellation.
        let big = -r.signum() * cube_root::cbrt(r.abs() + (r * r - q * q * q).max(0.0).sqrt());
        let small = if big != 0.0 { q / big } else { 0.0 };
        big + small - shift
    }
}

/// Turns a pair of (nearly) equal real roots `x2, x3` that rounding has put on the real axis
/// into the complex-conjugate pair they really are, found by Newton's method from just off the
/// axis; `x1` is the third root, which the pair's iterates must stay away from.
///
/// Near a double root `m` the cubic is locally `a (x - m)^2 + a e^2`; from `m + j h` Newton's
/// step gives `m + j (h + e^2/h)/2`, Heron's iteration for `e`, which converges from any `h > 0`.
pub fn split_real_pair(
    coefficients: [f64; 4],
    x1: f64,
    x2: f64,
    x3: f64,
) -> (Complex64, Complex64) {
    let c = normalized(coefficients);
    let m = 0.5 * (x2 + x3);
    let h = (0.5 * (x2 - x3).abs()).max(1e-8 * (1.0 + m.abs()));
    let limit = 0.5 * (x1 - m).abs();
    let mut x = Complex64::new(m, h);
    let (mut best, mut best_f) = (x, eval_complex(&c, x).0.norm_sqr());
    for _ in 0..40 {
        let (f, df) = eval_complex(&c, x);
        if f.norm_sqr() == 0.0 || df.norm_sqr() == 0.0 {
            break;
        }
        let next = x - f / df;
        if !((next - m).norm() < limit) || next.im <= 0.0 {
            break;
        }
        x = next;
        let size = eval_complex(&c, x).0.norm_sqr();
        if size < best_f {
            (best, best_f) = (x, size);
        }
    }
    (best, best.conj())
}

/// The coefficients scaled so that the largest has a modulus in `[1, 2)`: by a power of two,
/// so exactly, with multiplications instead of divisions.
#[inline]
pub(super) fn normalized(coefficients: [f64; 4]) -> [f64; 4] {
    let largest = coefficients.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    // 2^floor(log2 largest): the exponent bits alone.
    let power = f64::from_bits(largest.to_bits() & 0x7ff0_0000_0000_0000);
    let inverse = 1.0 / power;
    if power.is_normal() && inverse.is_normal() {
        coefficients.map(|v| v * inverse)
    } else {
        // Zero, subnormal or huge: divide as before.
        coefficients.map(|v| v / largest)
    }
}

/// `|(dx, dy)|` for the polish's guard: the square root of the sum of squares where that sum
/// is a normal number, `hypot` otherwise (sizes that overflow or underflow). The guard needs
/// no last-place accuracy, and this form is the same in lanes ([`super::cubic_lanes`]),
/// where `hypot` cannot be vectorised.
#[inline(always)]
pub(super) fn distance(dx: f64, dy: f64) -> f64 {
    let sum = dx * dx + dy * dy;
    if is_normal_sum(sum) {
        sum.sqrt()
    } else {
        dx.hypot(dy)
    }
}

/// Whether a sum of squares is finite and not below the smallest normal number.
#[inline(always)]
pub(super) fn is_normal_sum(sum: f64) -> bool {
    (f64::MIN_POSITIVE..f64::INFINITY).contains(&sum)
}

/// All three roots of `c[0] x^3 + c[1] x^2 + c[2] x + c[3]`, with `c[0] != 0`.
///
/// Real roots are returned with an imaginary part of exactly zero, and a complex pair as
/// exact conjugates. The first root returned is always real.
pub fn roots(coefficients: [f64; 4]) -> [Complex64; 3] {
    let c = normalized(coefficients);

    let r = polish_real(&c, isolated_real_root(&c));

    // Divide out (x - r). Removing a root larger than the others is stable from the constant
    // term up (backward deflation: errors are divided by r); removing a smaller one is stable
    // from the leading term down (forward deflation). |x2 x3| = |c0 / (c3 r)|.
    // |r| > sqrt|x2 x3| written without the division and the root: |c3 r^3| > |c0|.
    let (e2, e1, e0) = if (c[0] * r * r * r).abs() > c[3].abs() {
        let inv = 1.0 / r;
        let e0 = -c[3] * inv;
        let e1 = (e0 - c[2]) * inv;
        ((e1 - c[1]) * inv, e1, e0)
    } else {
        let e1 = c[1] + c[0] * r;
        (c[0], e1, c[2] + e1 * r)
    };

    // Quadratic e2 x^2 + e1 x + e0 without cancellation.
    let disc = e1 * e1 - 4.0 * e2 * e0;
    let (x2, x3) = if disc >= 0.0 {
        let qq = -0.5 * (e1 + e1.signum() * disc.sqrt());
        if qq == 0.0 {
            (Complex64::new(0.0, 0.0), Complex64::new(0.0, 0.0))
        } else {
            (Complex64::new(qq / e2, 0.0), Complex64::new(e0 / qq, 0.0))
        }
    } else {
        let re = -e1 / (2.0 * e2);
        let im = (-disc).sqrt() / (2.0 * e2).abs();
        (Complex64::new(re, im), Complex64::new(re, -im))
    };

    // Guarded polish on the full cubic: a step may not exceed a third of the distance to the
    // nearest other root.
    let floor = f64::MIN_POSITIVE;
    if x2.im == 0.0 {
        let (a, b) = (x2.re, x3.re);
        let gap_a = ((a - b).abs().min((a - r).abs()) / 3.0).max(floor);
        let gap_b = ((a - b).abs().min((b - r).abs()) / 3.0).max(floor);
        let p2 = polish_real_guarded(&c, a, gap_a);
        let p3 = polish_real_guarded(&c, b, gap_b);
        [
            Complex64::new(r, 0.0),
            Complex64::new(p2, 0.0),
            Complex64::new(p3, 0.0),
        ]
    } else {
        let gap = ((2.0 * x2.im.abs()).min(distance(x2.re - r, x2.im)) / 3.0).max(floor);
        let p2 = polish_complex(&c, x2, gap);
        [Complex64::new(r, 0.0), p2, p2.conj()]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(expected: [f64; 3]) {
        check_within(expected, 1e-7);
    }

    /// Roots agree to `tolerance` (relative); a cluster of `k` roots is only determined to
    /// about `eps^(1/k)`.
    fn check_within(expected: [f64; 3], tolerance: f64) {
        let [r1, r2, r3] = expected;
        let c = [
            2.0,
            -2.0 * (r1 + r2 + r3),
            2.0 * (r1 * r2 + r2 * r3 + r1 * r3),
            -2.0 * r1 * r2 * r3,
        ];
        let mut got: Vec<f64> = roots(c).iter().map(|z| z.re).collect();
        got.sort_by(f64::total_cmp);
        let mut want = expected.to_vec();
        want.sort_by(f64::total_cmp);
        for (g, w) in got.iter().zip(&want) {
            assert!(
                (g - w).abs() < tolerance * (1.0 + w.abs()),
                "{got:?} vs {want:?}"
            );
        }
    }

    #[test]
    fn distinct_and_clustered_real_roots() {
        check([1.0, 2.0, 3.0]);
        check([-0.5, 0.25, 1e6]);
        check([0.3, 0.3 + 1e-9, -2.0]);
        check([0.0, 1.0, -1.0]);
    }

    /// The trigonometric solution that [`isolated_cosine`] replaces.
    fn cosine_by_trigonometry(x: f64) -> f64 {
        let theta = x.acos();
        if theta < std::f64::consts::FRAC_PI_2 {
            (theta / 3.0).cos()
        } else {
            ((theta + 2.0 * std::f64::consts::PI) / 3.0).cos()
        }
    }

    #[test]
    fn isolated_cosine_matches_trigonometry() {
        let mut xs: Vec<f64> = (0..=20_000).map(|i| -1.0 + i as f64 / 10_000.0).collect();
        // The ends (the other two roots meet at x = +-1), zero and its neighbours.
        for k in 1..60 {
            let e = 0.5_f64.powi(k);
            xs.extend([1.0 - e, -1.0 + e, e, -e]);
        }
        xs.extend([1.0, -1.0, f64::MIN_POSITIVE, -f64::MIN_POSITIVE]);
        for x in xs {
            let t = isolated_cosine(x);
            let residual = (4.0 * t * t - 3.0) * t - x;
            assert!(
                residual.abs() <= 1.2e-15,
                "x = {x:e}: residual {residual:e}"
            );
            // At |x| ~ 0 both ends of the branch are equally isolated, and acos rounds to pi/2.
            if x.abs() > 1e-12 {
                let want = cosine_by_trigonometry(x);
                assert!((t - want).abs() <= 6e-16, "x = {x:e}: {t} vs {want}");
            }
            assert!(t.abs() >= 0.866 && t.abs() <= 1.0, "x = {x:e}: {t}");
        }
    }

    #[test]
    fn multiple_and_nearly_multiple_roots() {
        check_within([1.0, 1.0, 1.0], 2e-5);
        check_within([1.0, 1.0, 1.0 + 1e-5], 2e-5);
        check([-0.7, 0.2, 0.2 + 1e-10]);
        check([-0.7, -0.7 + 1e-12, 0.2]);
        check([0.999, 1.0, 1.001]);
        check([-1.0, -1.0, 0.5]);
        for i in (0..200).filter(|i| !(120..140).contains(i)) {
            // a = 0.3 would make a triple root: checked above.
            let a = -1.0 + i as f64 / 100.0;
            check([a, 0.3, 0.3 + 1e-9 * i as f64]);
            check([a, -a, 2.0 * a + 0.5]);
        }
    }

    #[test]
    fn complex_pair_is_conjugate() {
        // (x - 2)(x^2 + 1)
        let z = roots([1.0, -2.0, 1.0, -2.0]);
        assert_eq!(z[0].im, 0.0);
        assert!((z[0].re - 2.0).abs() < 1e-14);
        assert_eq!(z[1], z[2].conj());
        assert!((z[1].im.abs() - 1.0).abs() < 1e-14 && z[1].re.abs() < 1e-14);
    }
}
