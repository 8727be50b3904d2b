//! The natural logarithm for one value or four in lanes ([`super::lanes`]), bit for bit alike,
//! so that the imaginary parts of the forward kinematics' angles come out of the four-lane
//! solver ([`super::fk_lanes`]) as out of the one-point solver (the C library's `log` cannot
//! be vectorised).
//!
//! The algorithm is fdlibm's `e_log.c` (Sun Microsystems, 1993): `x = 2^k (1 + f)` with
//! `sqrt(2)/2 < 1 + f < sqrt(2)`, then `ln(1 + f) = 2s + s R(s^2)` with `s = f / (2 + f)` and
//! `R` a polynomial of degree 14, and `k ln 2` added in two parts. fdlibm's shortcuts for
//! `|f| < 2^-20` and for `k = 0` are left out: the general formula gives the same values
//! there to the last place. Its error is below one unit in the last place; the tests compare
//! it with the C library's `log` at millions of points. Zero, negative, subnormal, infinite and
//! NaN arguments are passed to the C library, lane by lane.

// fdlibm's constants are kept as it prints them (more digits than a double holds).
#![allow(clippy::excessive_precision)]

use super::lanes::{self, Arithmetic, Real, WIDTH};

/// `ln 2` in two parts: the high part has its last 32 bits zero, so `k ln2_hi` is exact.
const LN2_HI: f64 = 6.931_471_803_691_238_164_90e-01;
const LN2_LO: f64 = 1.908_214_929_270_587_700_02e-10;

/// The polynomial's coefficients.
const LG: [f64; 7] = [
    6.666_666_666_666_735_130e-01,
    3.999_999_999_940_941_908e-01,
    2.857_142_874_366_239_149e-01,
    2.222_219_843_214_978_396e-01,
    1.818_357_216_161_805_012e-01,
    1.531_383_769_920_937_332e-01,
    1.479_819_860_511_658_591e-01,
];

/// `2^52`: a double of this exponent holds an integer `n < 2^52` exactly in its low bits.
const TWO_52: f64 = 4_503_599_627_370_496.0;

/// The reduction of one positive normal double `x` (its bits), all in integer arithmetic:
/// `1 + f` (the mantissa, halved where it is above about `sqrt(2)`), `k + 1023` as an integer
/// held in a double's low bits, and whether fdlibm's second form of the sum applies (the top
/// 20 bits of the mantissa from `0x6147a` to `0x6b851`, where `1 + f` is near `1.38` to
/// `1.42`).
#[inline(always)]
fn reduce_bits(bits: u64) -> (u64, u64, bool) {
    let high = bits >> 32;
    let mantissa = high & 0x000f_ffff;
    // 0x100000 where the mantissa is at least 0x6a09f (1 + f >= sqrt(2) nearly): halve it.
    let halve = (mantissa + 0x95f64) & 0x10_0000;
    let reduced = ((mantissa | (halve ^ 0x3ff0_0000)) << 32) | (bits & 0xffff_ffff);
    let biased_k = (high >> 20) + (halve >> 20);
    let second_form = (0x6147a..=0x6b851).contains(&mantissa);
    (reduced, biased_k, second_form)
}

/// Whether fdlibm's reduction covers a double of these bits: a positive normal number.
#[inline(always)]
fn covered(bits: u64) -> bool {
    // Biased exponent 1 to 2046 and the sign bit clear.
    (bits >> 52).wrapping_sub(1) < 2046
}

/// `ln x` for one value (`f64`) or four ([`Real`]), bit for bit alike.
#[inline(always)]
pub fn ln<T: Arithmetic>(x: T) -> T {
    // (Each of the three is `reduce_bits` of the same bits: the compiler computes it once.)
    let one_plus_f = x.map_bits(|bits| reduce_bits(bits).0);
    let k = x.map_bits(|bits| TWO_52.to_bits() | reduce_bits(bits).1) - (TWO_52 + 1023.0);
    let second_form = x.test_bits(|bits| reduce_bits(bits).2);
    let lg = |i: usize| T::constant(LG[i]);
    let f = one_plus_f - 1.0;
    let s = f / (f + 2.0);
    let z = s * s;
    let w = z * z;
    let t1 = w * (lg(1) + w * (lg(3) + w * lg(5)));
    let t2 = z * (lg(0) + w * (lg(2) + w * (lg(4) + w * lg(6))));
    let r = t2 + t1;
    let high = k * LN2_HI;
    let low = k * LN2_LO;
    let half_f_squared = f * f * 0.5;
    let first = high - ((s * (f - r) - low) - f);
    let second = high - ((half_f_squared - (s * (half_f_squared + r) + low)) - f);
    let value = T::choose(second_form, second, first);
    lanes::or_library(x, value, covered, f64::ln)
}

/// [`ln`] of four values at once (inlined: in code compiled for AVX2 the four are one
/// register).
#[inline(always)]
pub fn ln_each(x: [f64; WIDTH]) -> [f64; WIDTH] {
    ln(Real(x)).0
}

#[cfg(test)]
mod tests {
    use super::super::ulp_check::{Tally, XorShift, in_lanes, sweep};
    use super::*;
    use std::f64::consts::{FRAC_1_SQRT_2, SQRT_2};

    /// Within one unit in the last place of the C library's `log` (correctly rounded nearly
    /// everywhere) at millions of points: every binade from `1e-300` to `1e300`, and densely
    /// next to 1 (where the result is small and cancellation would show) and next to the
    /// reduction's boundaries; the four lanes bit for bit the one-value function; and the C
    /// library's values at zeros, negatives, subnormals, infinities and NaN.
    #[test]
    fn ln_is_within_one_ulp_of_the_c_library() {
        let draw = |r: u64, round: usize| {
            let x = match round % 3 {
                // Any positive normal double from 2^-996 to 2^996.
                0 => f64::from_bits(((r >> 12) & 0x000f_ffff_ffff_ffff) | ((27 + r % 1992) << 52)),
                // 1 +- up to 2^-10, then 2^-30.
                1 => 1.0 + ((r >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 2f64.powi(-9),
                _ => 1.0 + ((r >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 2f64.powi(-29),
            };
            [x, x * 1.5, x * FRAC_1_SQRT_2, x * SQRT_2]
        };
        let seed = XorShift(0x2545_f491_4f6c_dd1d);
        let Tally {
            worst,
            exact,
            total,
        } = sweep("ln", seed, 600_000, draw, ln_each, ln, f64::ln);
        assert!(worst <= 1);
        // Mostly the correctly rounded value (94.8 % of these points, as measured).
        assert!(exact * 10 > total * 9, "{exact} of {total} exact");
        let specials = [
            0.0,
            -0.0,
            -1.0,
            1e-310,
            f64::MIN_POSITIVE,
            f64::MAX,
            f64::INFINITY,
            f64::NEG_INFINITY,
            1.0,
            2.0,
            0.5,
        ];
        for (x, got) in in_lanes(&specials, ln_each) {
            assert_eq!(got.to_bits(), x.ln().to_bits(), "ln({x:e})");
            assert_eq!(ln(x).to_bits(), x.ln().to_bits(), "ln({x:e})");
        }
        assert!(ln(f64::NAN).is_nan() && ln_each([f64::NAN, 1.0, 1.0, 1.0])[0].is_nan());
        assert_eq!(ln(1.0).to_bits(), 0.0_f64.to_bits());
    }
}
