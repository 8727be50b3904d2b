//! `atan2` in lanes ([`super::lanes`]), so that the forward kinematics' angles come out of the
//! four-lane solver ([`super::fk_lanes`]) bit for bit as out of the one-point solver, which
//! calls [`atan2`] here too (the C library's `atan2` cannot be vectorised).
//!
//! The algorithm is fdlibm's `e_atan2.c` and `s_atan.c` (Sun Microsystems, 1993; the source
//! of most C libraries' `atan`): the argument is reduced to `|t| < 0.4375` around one of the
//! points `0, 1/2, 1, 3/2, infinity`, whose arctangent is stored in two parts, and an odd
//! polynomial of degree 23 does the rest. One change: fdlibm divides `y / x` and then divides
//! again to reduce the ratio, where here the reduced argument is a single quotient of `|y|`
//! and `|x|` (one division fewer, a tenth of the time in lanes). Its error is below one unit in
//! the last place; the tests compare it with the C library's `atan2` at millions of points.
//! Every branch is both sides computed and chosen per lane.

// fdlibm's constants are kept as it prints them (more digits than a double holds).
#![allow(clippy::excessive_precision)]

use super::lanes::{Arithmetic, Real, WIDTH};

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4};

/// `atan` of the reduction points 1/2, 1, 3/2 and infinity, high parts (fdlibm's `atanhi`;
/// the second and fourth are the doubles nearest pi/4 and pi/2).
const ATAN_HI: [f64; 4] = [
    4.636_476_090_008_060_935_15e-1,
    FRAC_PI_4,
    9.827_937_232_473_290_540_82e-1,
    FRAC_PI_2,
];

/// ... and low parts.
const ATAN_LO: [f64; 4] = [
    2.269_877_745_296_168_709_24e-17,
    3.061_616_997_868_383_017_93e-17,
    1.390_331_103_123_099_845_16e-17,
    6.123_233_995_736_766_035_87e-17,
];

/// The polynomial's coefficients.
const AT: [f64; 11] = [
    3.333_333_333_333_293_180_27e-1,
    -1.999_999_999_987_648_324_76e-1,
    1.428_571_427_250_346_637_11e-1,
    -1.111_111_040_546_235_578_80e-1,
    9.090_887_133_436_506_561_96e-2,
    -7.691_876_205_044_829_994_95e-2,
    6.661_073_137_387_531_206_69e-2,
    -5.833_570_133_790_573_486_45e-2,
    4.976_877_994_615_932_360_17e-2,
    -3.653_157_274_421_691_552_70e-2,
    1.628_582_011_536_578_236_23e-2,
];

/// The double nearest pi, and what it falls short by.
const PI: f64 = std::f64::consts::PI;
const PI_LO: f64 = 1.224_646_799_147_353_177_2e-16;
const HALF_PI: f64 = FRAC_PI_2;

/// `2^1000`: arguments from here on are scaled down before their sums are taken.
const LARGE: f64 = 1.071_508_607_186_267_3e301;

/// `atan(n / d)` for `n, d >= 0`, finite and below `2^1000` (fdlibm's `atan` of the ratio,
/// without its sign handling). fdlibm divides `n / d` first and then divides again to reduce
/// the ratio; here the reduced argument is one quotient of `n` and `d` (one rounding fewer,
/// and exact numerators around 1/2 and 1, where fdlibm's subtract a rounded ratio).
#[inline(always)]
fn atan_of_ratio<T: Arithmetic>(n: T, d: T) -> T {
    let at = |k: usize| T::constant(AT[k]);
    let constant = T::constant;
    // The reduction interval of the ratio: none (below 0.4375), then around 1/2, 1, 3/2,
    // infinity.
    let small = n.below(d * 0.4375);
    let half = n.below(d * 0.6875);
    let one = n.below(d * 1.1875);
    let three_halves = n.below(d * 2.4375);
    // Of a chain of choices the first that holds wins: `pick(a, b, c, d)` is `a` around 1/2,
    // `b` around 1, `c` around 3/2 and `d` beyond.
    let pick = |a: T, b: T, c: T, e: T| {
        T::choose(half, a, T::choose(one, b, T::choose(three_halves, c, e)))
    };
    // With x = n / d: t = x, (2x - 1)/(2 + x), (x - 1)/(x + 1), (x - 1.5)/(1 + 1.5x) or -1/x.
    let numerator = T::choose(small, n, pick(n * 2.0 - d, n - d, n - d * 1.5, -d));
    let denominator = T::choose(small, d, pick(d * 2.0 + n, n + d, d + n * 1.5, n));
    let t = numerator / denominator;
    let z = t * t;
    let w = z * z;
    let s1 = z * (at(0) + w * (at(2) + w * (at(4) + w * (at(6) + w * (at(8) + w * at(10))))));
    let s2 = w * (at(1) + w * (at(3) + w * (at(5) + w * (at(7) + w * at(9)))));
    let near_zero = t - t * (s1 + s2);
    let table = |v: &[f64; 4]| {
        pick(
            constant(v[0]),
            constant(v[1]),
            constant(v[2]),
            constant(v[3]),
        )
    };
    let (hi, lo) = (table(&ATAN_HI), table(&ATAN_LO));
    let reduced = hi - ((t * (s1 + s2) - lo) - t);
    // From a ratio of 2^66 up fdlibm returns atan(infinity) (-1/x would round the sum to it
    // anyway).
    let huge = n.at_least(d * 7.378_697_629_483_820_646_4e19);
    T::choose(
        huge,
        constant(ATAN_HI[3] + ATAN_LO[3]),
        T::choose(small, near_zero, reduced),
    )
}

/// `atan2(y, x)`: the angle of `(x, y)` in `[-pi, pi]`, with fdlibm's values for zeros,
/// infinities and NaNs, for one value (`f64`) or four ([`Real`]), bit for bit alike. (fdlibm's
/// shortcuts for exponents more than 60 apart are left out: the general path gives the same
/// angle there, to the last place.)
#[inline(always)]
pub fn atan2<T: Arithmetic>(y: T, x: T) -> T {
    let constant = T::constant;
    let (y_negative, x_negative) = (y.sign_bit(), x.sign_bit());
    let (mut n, mut d) = (y.magnitude(), x.magnitude());
    // Sums of the two must not overflow: from 2^1000 on, both are scaled down (exactly, by a
    // power of two; the ratio is what counts).
    let large = n.at_least(constant(LARGE)) | d.at_least(constant(LARGE));
    if T::anywhere(large) {
        let scale = T::choose(large, constant(1.0 / LARGE), constant(1.0));
        (n, d) = (n * scale, d * scale);
    }
    let z = atan_of_ratio(n, d);
    // The quadrant.
    let right = T::choose(y_negative, -z, z);
    let left = T::choose(y_negative, (z - PI_LO) - PI, constant(PI) - (z - PI_LO));
    let general = T::choose(x_negative, left, right);

    // Zeros and infinities, as fdlibm returns them.
    let signed = |v: f64| T::choose(y_negative, constant(-v), constant(v));
    let y_zero = y.equals(constant(0.0));
    let x_zero = x.equals(constant(0.0));
    let y_infinite = y.magnitude().equals(constant(f64::INFINITY));
    let x_infinite = x.magnitude().equals(constant(f64::INFINITY));
    let mut angle = general;
    if T::anywhere(y_zero | x_zero | y_infinite | x_infinite) {
        let on_x_axis = T::choose(x_negative, signed(PI), y);
        let both_infinite = T::choose(x_negative, signed(3.0 * PI / 4.0), signed(PI / 4.0));
        let x_infinite_only = T::choose(x_negative, signed(PI), signed(0.0));
        angle = T::choose(x_infinite, x_infinite_only, angle);
        angle = T::choose(y_infinite, signed(HALF_PI), angle);
        angle = T::choose(x_infinite & y_infinite, both_infinite, angle);
        angle = T::choose(x_zero & !y_zero, signed(HALF_PI), angle);
        angle = T::choose(y_zero, on_x_axis, angle);
    }
    T::choose(x.not_a_number() | y.not_a_number(), x + y, angle)
}

/// [`atan2`] of four pairs at once (inlined: in code compiled for AVX2 the four are one
/// register).
#[inline(always)]
pub fn atan2_each(y: [f64; WIDTH], x: [f64; WIDTH]) -> [f64; WIDTH] {
    atan2(Real(y), Real(x)).0
}

/// [`atan2_each`] for callers compiled without AVX2: on a CPU that has it, a copy compiled for
/// it (the same values).
#[inline]
pub fn atan2_each_detected(y: [f64; WIDTH], x: [f64; WIDTH]) -> [f64; WIDTH] {
    #[cfg(target_arch = "x86_64")]
    if std::is_x86_feature_detected!("avx2") {
        #[target_feature(enable = "avx2")]
        fn with_avx2(y: [f64; WIDTH], x: [f64; WIDTH]) -> [f64; WIDTH] {
            atan2_each(y, x)
        }
        // SAFETY: the CPU has AVX2, as just checked.
        return unsafe { with_avx2(y, x) };
    }
    atan2_each(y, x)
}

#[cfg(test)]
mod tests {
    use super::super::ulp_check::{Tally, XorShift, ulps};
    use super::*;

    /// Within one unit in the last place of the C library's `atan2` (correctly rounded
    /// nearly everywhere) at millions of points of every size and quadrant, and exactly its
    /// values at zeros, infinities and NaNs.
    #[test]
    fn atan2_is_within_one_ulp_of_the_c_library() {
        let mut rng = XorShift(0x9e37_79b9_7f4a_7c15);
        let mut tally = Tally::default();
        for _ in 0..500_000 {
            let r = rng.next_bits();
            // Magnitudes from 1e-20 to 1e20 and near 1, both signs.
            let magnitude = |bits: u64| {
                let e = (bits % 140) as i32 - 70;
                let m = 1.0 + (bits >> 12) as f64 / (1u64 << 52) as f64;
                m * 2f64.powi(e)
            };
            let sign = |bit: u64| if bit & 1 == 0 { 1.0 } else { -1.0 };
            let (y, x) = (
                sign(r >> 63) * magnitude(r),
                sign(r >> 62) * magnitude(rng.next_bits()),
            );
            let ys = [y, -y, x, 0.5 * y];
            let xs = [x, x, y, -x];
            tally.check(
                atan2_each(ys, xs),
                std::array::from_fn(|i| ys[i].atan2(xs[i])),
                std::array::from_fn(|i| atan2(ys[i], xs[i])),
                |i| format!("atan2({:e}, {:e})", ys[i], xs[i]),
            );
        }
        assert!(tally.worst <= 1);
        let specials = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            1e-310,
            1e300,
            1e308,
            -f64::MAX,
            f64::MIN_POSITIVE,
        ];
        for &y in &specials {
            for &x in &specials {
                let (got, want) = (atan2(y, x), y.atan2(x));
                assert!(ulps(got, want) <= 1, "atan2({y}, {x}) = {got} vs {want}");
                assert_eq!(
                    got.is_sign_negative(),
                    want.is_sign_negative(),
                    "atan2({y}, {x})"
                );
            }
        }
        assert!(atan2(f64::NAN, 1.0).is_nan() && atan2(1.0, f64::NAN).is_nan());
        // The angles the forward kinematics relies on: exactly pi on the negative axis.
        assert_eq!(atan2(0.0, -1.0), std::f64::consts::PI);
        assert_eq!(atan2(-0.0, -1.0), -std::f64::consts::PI);
    }
}
