//! The cube root for one value or four in lanes ([`super::lanes`]), bit for bit alike, so that
//! Cardano's formula gives the cubic's roots in the four-lane solver ([`super::cubic_lanes`])
//! as in the one-cubic solver ([`super::cubic`]); a library's `cbrt` cannot be vectorised.
//!
//! The algorithm is fdlibm's `s_cbrt.c` as FreeBSD and musl keep it (Sun Microsystems, 1993;
//! Bruce Evans): an estimate to 5 bits from the exponent bits divided by 3, a polynomial step
//! to about 23 bits, rounding that to 22 bits (so the next square is exact), and one Newton
//! step. Its error is below 0.667 units in the last place; the tests compare it with the
//! library's `cbrt`. Zero, subnormal, infinite and NaN arguments go to the library, lane by
//! lane.

// fdlibm's constants are kept as it prints them (more digits than a double holds).
#![allow(clippy::excessive_precision)]

use super::lanes::{self, Arithmetic, Real, WIDTH};

/// `(1023 - 1023/3 - 0.03306235651) * 2^20`: the bias of the exponent's estimate.
const B1: u64 = 715_094_163;

/// The polynomial approximating `1 / cbrt(r)` to about 23 bits.
const P: [f64; 5] = [
    1.875_951_824_271_770_096_43,
    -1.884_979_795_433_771_698_75,
    1.621_429_720_105_354_466_140,
    -0.758_397_934_778_766_047_437,
    0.145_996_192_886_612_446_982,
];

/// Whether the estimate covers a double of these bits: a normal finite number, either sign.
#[inline(always)]
fn covered(bits: u64) -> bool {
    let high = (bits >> 32) & 0x7fff_ffff;
    (0x0010_0000..0x7ff0_0000).contains(&high)
}

/// The first estimate of `cbrt` of a double of these bits: its sign, and a third of its
/// exponent (with the top mantissa bits) plus [`B1`] in the high word.
#[inline(always)]
fn estimate_bits(bits: u64) -> u64 {
    let high = (bits >> 32) & 0x7fff_ffff;
    (bits & (1 << 63)) | ((high / 3 + B1) << 32)
}

/// `t` rounded to 22 significant bits, away from zero in its last bit and a half, so that
/// `t * t` is exact.
#[inline(always)]
fn to_22_bits(bits: u64) -> u64 {
    bits.wrapping_add(0x8000_0000) & 0xffff_ffff_c000_0000
}

/// The real cube root of `x`, for one value (`f64`) or four ([`Real`]), bit for bit alike.
#[inline(always)]
pub fn cbrt<T: Arithmetic>(x: T) -> T {
    let p = |i: usize| T::constant(P[i]);
    let t = x.map_bits(estimate_bits);
    // One step of a polynomial in r = t^3 / x: about 23 bits.
    let r = (t * t) * (t / x);
    let t = t * ((p(0) + r * (p(1) + r * p(2))) + ((r * r) * r) * (p(3) + r * p(4)));
    // Rounded so that t^2 is exact, then one Newton step (of order 3 in the error's terms).
    let t = t.map_bits(to_22_bits);
    let s = t * t;
    let r = x / s;
    let w = t + t;
    let r = (r - t) / (w + r);
    let root = t + t * r;
    lanes::or_library(x, root, covered, f64::cbrt)
}

/// [`cbrt`] of four values at once (inlined: in code compiled for AVX2 the four are one
/// register).
#[inline(always)]
pub fn cbrt_each(x: [f64; WIDTH]) -> [f64; WIDTH] {
    cbrt(Real(x)).0
}

#[cfg(test)]
mod tests {
    use super::super::ulp_check::{Tally, XorShift, in_lanes, sweep, ulps};
    use super::*;

    /// Within one unit in the last place of the library's correctly rounded `cbrt` at
    /// millions of points of every binade and both signs, and mostly equal to it; the four
    /// lanes bit for bit the one-value function; the library's values at zeros, subnormals,
    /// infinities and NaN; and exact cubes give their root exactly.
    #[test]
    fn cbrt_is_within_one_ulp_of_the_library() {
        let draw = |r: u64, _| {
            let x = f64::from_bits((r & 0x800f_ffff_ffff_ffff) | ((1 + (r >> 20) % 2045) << 52));
            [x, -x * 0.37, x * 8.0, x * 1e-3]
        };
        let seed = XorShift(0x9e37_79b9_7f4a_7c15);
        let Tally {
            worst,
            exact,
            total,
        } = sweep("cbrt", seed, 500_000, draw, cbrt_each, cbrt, f64::cbrt);
        assert!(worst <= 1);
        assert!(exact * 10 > total * 9, "{exact} of {total} exact");
        let specials = [
            0.0,
            -0.0,
            1e-310,
            -4e-320,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MAX,
            f64::MIN_POSITIVE,
        ];
        for (x, got) in in_lanes(&specials, cbrt_each) {
            assert!(ulps(got, x.cbrt()) <= 1, "cbrt({x:e})");
            assert_eq!(cbrt(x).to_bits(), got.to_bits(), "cbrt({x:e})");
        }
        assert!(cbrt(f64::NAN).is_nan());
        for k in [1.0, 2.0, 3.0, 10.0, 1e5, 0.5, 0.125] {
            assert_eq!(cbrt(k * k * k), k);
            assert_eq!(cbrt(-k * k * k), -k);
        }
    }
}
