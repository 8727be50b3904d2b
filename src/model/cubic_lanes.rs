//! [`cubic::roots`](super::cubic::roots) for four cubics at once ([`super::lanes`]): the same
//! operations in the same order in every lane, so each lane's roots are bit for bit the scalar
//! function's. The scalar code's branches are both sides computed and chosen per lane, and its
//! Newton loops run until no lane is still iterating, a lane that stopped keeping its value.

use super::cube_root;
use super::cubic::{COS_THIRD, distance, normalized};
use super::lanes::{Complex, Mask, Real, WIDTH};

/// Coefficients `[c3, c2, c1, c0]` of four cubics, one per lane.
pub type Coefficients = [Real; 4];

/// `c3 x^3 + c2 x^2 + c1 x + c0` and its derivative (Horner).
#[inline(always)]
fn eval_real(c: &Coefficients, x: Real) -> (Real, Real) {
    let f = ((c[0] * x + c[1]) * x + c[2]) * x + c[3];
    let df = (3.0 * c[0] * x + 2.0 * c[1]) * x + c[2];
    (f, df)
}

/// Complex Horner evaluation of the cubic and its derivative.
#[inline(always)]
fn eval_complex(c: &Coefficients, x: Complex) -> (Complex, Complex) {
    let f = ((x.times_real(c[0]).plus_real(c[1]) * x).plus_real(c[2]) * x).plus_real(c[3]);
    let df = (x.times_real(3.0 * c[0]).plus_real(2.0 * c[1]) * x).plus_real(c[2]);
    (f, df)
}

/// Whether a Newton step is a few units in the last place of `x`.
#[inline(always)]
fn negligible(step: Real, x: Real) -> Mask {
    step.abs().le(4.0 * f64::EPSILON * x.abs())
}

/// Newton polish of a real root, each step kept only if it lowers `|f|` (at most four).
#[inline(always)]
fn polish_real(c: &Coefficients, x: Real) -> Real {
    polish_real_steps(c, x, Real::splat(f64::INFINITY), Mask::splat(true), 4)
}

/// Newton polish of a real root that never moves more than `max_step` (at most three steps),
/// in the lanes of `active` only.
#[inline(always)]
fn polish_real_guarded(c: &Coefficients, x: Real, max_step: Real, active: Mask) -> Real {
    polish_real_steps(c, x, max_step, active, 3)
}

/// `cubic`'s `polish_real_steps` in lanes, in those of `active` only.
#[inline(always)]
fn polish_real_steps(
    c: &Coefficients,
    mut x: Real,
    max_step: Real,
    mut active: Mask,
    steps: usize,
) -> Real {
    let (mut f, mut df) = eval_real(c, x);
    let zero = Real::splat(0.0);
    for _ in 0..steps {
        active = active & !(f.eq(zero) | df.eq(zero));
        if !active.any() {
            break;
        }
        let step = f / df;
        active = active & step.abs().lt(max_step);
        let next = x - step;
        let done = active & negligible(step, x);
        x = done.select(next, x);
        active = active & !done;
        if !active.any() {
            break;
        }
        let (nf, ndf) = eval_real(c, next);
        active = active & nf.abs().lt(f.abs());
        x = active.select(next, x);
        f = active.select(nf, f);
        df = active.select(ndf, df);
    }
    x
}

/// Newton polish of a complex root that never moves more than `max_step` (at most three
/// steps), in the lanes of `active` only.
#[inline(always)]
fn polish_complex(c: &Coefficients, mut x: Complex, max_step: Real, mut active: Mask) -> Complex {
    let (mut f, mut df) = eval_complex(c, x);
    let zero = Real::splat(0.0);
    let tolerance = (4.0 * f64::EPSILON).powi(2);
    for _ in 0..3 {
        active = active & !(f.norm_sqr().eq(zero) | df.norm_sqr().eq(zero));
        if !active.any() {
            break;
        }
        let step = f / df;
        active = active & step.norm_sqr().lt(max_step * max_step);
        let next = x - step;
        let done = active & step.norm_sqr().le(tolerance * x.norm_sqr());
        x = done.select_complex(next, x);
        active = active & !done;
        if !active.any() {
            break;
        }
        let (nf, ndf) = eval_complex(c, next);
        active = active & nf.norm_sqr().lt(f.norm_sqr());
        x = active.select_complex(next, x);
        f = active.select_complex(nf, f);
        df = active.select_complex(ndf, df);
    }
    x
}

/// The root of `4 t^3 - 3 t = x` farthest from the other two (`cubic`'s `isolated_cosine`).
#[inline(always)]
fn isolated_cosine(x: Real) -> Real {
    let m = x.abs();
    let t = COS_THIRD
        .iter()
        .fold(Real::splat(0.0), |acc, &c| acc * m + c);
    let t = t - ((4.0 * t * t - 3.0) * t - m) / (12.0 * t * t - 3.0);
    t.zip(x, f64::copysign)
}

/// One real root of each cubic, well separated from its other two (`cubic`'s
/// `isolated_real_root`).
#[inline(always)]
fn isolated_real_root(c: &Coefficients) -> Real {
    let inv = 1.0 / c[0];
    let (a, b, d) = (c[1] * inv, c[2] * inv, c[3] * inv);
    let q = (a * a - 3.0 * b) / 9.0;
    let r = (2.0 * a * a * a - 9.0 * a * b + 27.0 * d) / 54.0;
    let shift = a / 3.0;
    let three_real = (r * r).lt(q * q * q);
    let x = (r / (q * q * q).sqrt()).map(|v| v.clamp(-1.0, 1.0));
    let trigonometric = -2.0 * q.sqrt() * isolated_cosine(x) - shift;
    // Cardano, with its cube root only where a lane takes it.
    let radicand = r.abs() + (r * r - q * q * q).max(Real::splat(0.0)).sqrt();
    let root = if three_real.all() {
        Real::splat(0.0)
    } else {
        three_real.select(Real::splat(0.0), cube_root::cbrt(radicand))
    };
    let big = -r.map(f64::signum) * root;
    let small = big.ne(Real::splat(0.0)).select(q / big, Real::splat(0.0));
    three_real.select(trigonometric, big + small - shift)
}

/// `cubic`'s `normalized` in lanes: each cubic's coefficients scaled by the power of two
/// `2^-e` that brings the largest modulus into `[1, 2)`. That power is made from its exponent
/// bits, exactly the `1 / 2^e` the scalar code divides out; a lane where `2^e` or `2^-e`
/// would not be a normal number takes the scalar code's other path.
#[inline(always)]
fn normalized_lanes(c: Coefficients) -> Coefficients {
    const EXPONENT: u64 = 0x7ff0_0000_0000_0000;
    let largest = c.iter().fold(Real::splat(0.0), |m, v| m.max(v.abs()));
    // For a biased exponent E (of 2^e, e = E - 1023): 2^-e has the biased exponent 2046 - E,
    // and both are normal for E in 1..=2045.
    let exponent = largest.0.map(|v| (v.to_bits() & EXPONENT) >> 52);
    let inverse = Real(exponent.map(|e| f64::from_bits((2046_u64.wrapping_sub(e)) << 52)));
    let normal = exponent.iter().all(|&e| (1..=2045).contains(&e));
    if normal {
        return c.map(|v| v * inverse);
    }
    let scaled: [[f64; 4]; WIDTH] = std::array::from_fn(|i| normalized(c.map(|v| v.0[i])));
    std::array::from_fn(|k| Real(scaled.map(|lane| lane[k])))
}

/// All three roots of four cubics `c[0] x^3 + c[1] x^2 + c[2] x + c[3]`, lane by lane those of
/// [`cubic::roots`](super::cubic::roots).
#[inline(always)]
pub fn roots(coefficients: Coefficients) -> [Complex; 3] {
    let c = normalized_lanes(coefficients);

    let r = polish_real(&c, isolated_real_root(&c));

    // Deflation, backward for a large root and forward for a small one.
    let backward = (c[0] * r * r * r).abs().gt(c[3].abs());
    let inv = 1.0 / r;
    let b0 = -c[3] * inv;
    let b1 = (b0 - c[2]) * inv;
    let b2 = (b1 - c[1]) * inv;
    let f1 = c[1] + c[0] * r;
    let f0 = c[2] + f1 * r;
    let (e2, e1, e0) = (
        backward.select(b2, c[0]),
        backward.select(b1, f1),
        backward.select(b0, f0),
    );

    // The quadratic e2 x^2 + e1 x + e0 without cancellation.
    let zero = Real::splat(0.0);
    let disc = e1 * e1 - 4.0 * e2 * e0;
    let real_pair = disc.ge(zero);
    let qq = -0.5 * (e1 + e1.map(f64::signum) * disc.sqrt());
    let nonzero = qq.ne(zero);
    let real2 = nonzero.select(qq / e2, zero);
    let real3 = nonzero.select(e0 / qq, zero);
    let re = -e1 / (2.0 * e2);
    let im = (-disc).sqrt() / (2.0 * e2).abs();
    let x2 = Complex {
        re: real_pair.select(real2, re),
        im: real_pair.select(zero, im),
    };
    let x3 = Complex {
        re: real_pair.select(real3, re),
        im: real_pair.select(zero, -im),
    };

    // Guarded polish on the full cubic.
    let floor = Real::splat(f64::MIN_POSITIVE);
    let on_axis = x2.im.eq(zero);
    let (a, b) = (x2.re, x3.re);
    let gap_a = ((a - b).abs().min((a - r).abs()) / 3.0).max(floor);
    let gap_b = ((a - b).abs().min((b - r).abs()) / 3.0).max(floor);
    let p2 = polish_real_guarded(&c, a, gap_a, on_axis);
    let p3 = polish_real_guarded(&c, b, gap_b, on_axis);
    // (The distance only where the complex polish uses it.)
    let (dx, dy) = (x2.re - r, x2.im);
    let sum = dx * dx + dy * dy;
    // (`cubic::is_normal_sum` in lanes.)
    let normal = sum.ge(Real::splat(f64::MIN_POSITIVE)) & sum.lt(Real::splat(f64::INFINITY));
    let to_r = if (normal | on_axis).all() {
        on_axis.select(zero, sum.sqrt())
    } else {
        Real(std::array::from_fn(|i| {
            if on_axis.lane(i) {
                0.0
            } else {
                distance(dx.0[i], dy.0[i])
            }
        }))
    };
    let gap = ((2.0 * x2.im.abs()).min(to_r) / 3.0).max(floor);
    let pc = polish_complex(&c, x2, gap, !on_axis);
    [
        Complex::from_real(r),
        on_axis.select_complex(Complex::from_real(p2), pc),
        on_axis.select_complex(Complex::from_real(p3), pc.conj()),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::cubic;

    /// Cubics of every kind, lane by lane against the scalar roots, bit for bit: three real
    /// roots (distinct, double, triple), one real and a complex pair (near and far), huge and
    /// tiny coefficients, a vanishing constant term.
    #[test]
    fn lane_roots_are_the_scalar_roots_bit_for_bit() {
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let mut cases: Vec<[f64; 4]> = vec![
            [1.0, -3.0, 3.0, -1.0],
            [1.0, 0.0, -1.0, 0.0],
            [1.0, -2.0, 1.0, 0.0],
            [2.0, 0.0, 0.0, -16.0],
            [1e-8, 1.0, -2.0, 1.0],
            [1.0, 1e8, 1.0, 1e-8],
            [-1.0, 0.5, 0.25, 0.0],
            // Largest coefficients whose power of two, or its inverse, is not a normal
            // number (normalised by division), mixed in groups with ordinary ones.
            [1e-310, 2e-310, -1e-310, 3e-311],
            [1.0, -3.0, 2.0, 0.5],
            [1.5e308, -1e308, 1e307, 2.0],
            [3e-308, 1e-308, -2e-308, 1e-309],
            [1e300, 1.0, -1.0, 1e290],
        ];
        for _ in 0..40_000 {
            let scale = 10f64.powf(6.0 * next());
            cases.push([next(), next() * scale, next(), next() / scale]);
            // A double root m, perturbed: (x - m)^2 (x - k) + e.
            let (m, k, e) = (next(), 3.0 * next(), 1e-12 * next());
            cases.push([1.0, -(2.0 * m + k), m * m + 2.0 * m * k, -m * m * k + e]);
        }
        for chunk in cases.chunks(WIDTH).filter(|c| c.len() == WIDTH) {
            let c: Coefficients =
                std::array::from_fn(|k| Real(std::array::from_fn(|i| chunk[i][k])));
            let got = roots(c);
            for (i, coefficients) in chunk.iter().enumerate() {
                let want = cubic::roots(*coefficients);
                for k in 0..3 {
                    let g = got[k].lane(i);
                    assert!(
                        g.re.to_bits() == want[k].re.to_bits()
                            && g.im.to_bits() == want[k].im.to_bits()
                            || g.re.is_nan() && want[k].re.is_nan(),
                        "{coefficients:?}: root {k} {g:?} vs {:?}",
                        want[k]
                    );
                }
            }
        }
    }
}
