//! Four values at once, for the lane-parallel forward kinematics ([`super::fk_lanes`]).
//!
//! Every operation is the scalar one applied in each lane, in the same order (no fused
//! multiply-add, no reassociation), so a lane's value is bit for bit what the scalar code
//! computes from the same inputs; compiled for AVX2 the lanes become one vector register. The
//! complex operations are `num_complex`'s formulas, signed zeros included. A branch of the
//! scalar code becomes both sides computed and a [`Mask`] choosing per lane.

use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};

/// The number of lanes.
pub const WIDTH: usize = 4;

/// One real number per lane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Real(pub [f64; WIDTH]);

/// One truth value per lane, as a vector register holds it: every bit set for true, none for
/// false (so that choosing is a bitwise operation, which the compiler vectorises, where an
/// array of `bool` would be taken apart lane by lane).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Mask([u64; WIDTH]);

/// One complex number per lane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Complex {
    /// The real parts.
    pub re: Real,
    /// The imaginary parts.
    pub im: Real,
}

impl Real {
    /// `v` in every lane.
    #[inline(always)]
    pub fn splat(v: f64) -> Self {
        Real([v; WIDTH])
    }

    /// `f` of each lane.
    #[inline(always)]
    pub fn map(self, f: impl Fn(f64) -> f64) -> Self {
        Real(self.0.map(f))
    }

    /// `f` of each pair of lanes.
    #[inline(always)]
    pub fn zip(self, other: Real, f: impl Fn(f64, f64) -> f64) -> Self {
        Real(std::array::from_fn(|i| f(self.0[i], other.0[i])))
    }

    /// `f` of each pair of lanes, as a mask.
    #[inline(always)]
    fn test(self, other: Real, f: impl Fn(f64, f64) -> bool) -> Mask {
        Mask(std::array::from_fn(|i| {
            Mask::bits(f(self.0[i], other.0[i]))
        }))
    }

    /// Lanewise square root.
    #[inline(always)]
    pub fn sqrt(self) -> Self {
        self.map(f64::sqrt)
    }

    /// Lanewise absolute value.
    #[inline(always)]
    pub fn abs(self) -> Self {
        self.map(f64::abs)
    }

    /// Lanewise [`f64::max`] (a NaN lane takes the other value).
    #[inline(always)]
    pub fn max(self, other: Real) -> Self {
        self.zip(other, f64::max)
    }

    /// Lanewise [`f64::min`].
    #[inline(always)]
    pub fn min(self, other: Real) -> Self {
        self.zip(other, f64::min)
    }

    /// Lanewise `<`.
    #[inline(always)]
    pub fn lt(self, other: Real) -> Mask {
        self.test(other, |a, b| a < b)
    }

    /// Lanewise `<=`.
    #[inline(always)]
    pub fn le(self, other: Real) -> Mask {
        self.test(other, |a, b| a <= b)
    }

    /// Lanewise `>`.
    #[inline(always)]
    pub fn gt(self, other: Real) -> Mask {
        self.test(other, |a, b| a > b)
    }

    /// Lanewise `>=`.
    #[inline(always)]
    pub fn ge(self, other: Real) -> Mask {
        self.test(other, |a, b| a >= b)
    }

    /// Lanewise `==`.
    #[inline(always)]
    pub fn eq(self, other: Real) -> Mask {
        self.test(other, |a, b| a == b)
    }

    /// Lanewise `!=`.
    #[inline(always)]
    pub fn ne(self, other: Real) -> Mask {
        self.test(other, |a, b| a != b)
    }
}

impl Mask {
    /// The lane value of `v`.
    #[inline(always)]
    fn bits(v: bool) -> u64 {
        if v { u64::MAX } else { 0 }
    }

    /// `v` in every lane.
    #[inline(always)]
    pub fn splat(v: bool) -> Self {
        Mask([Self::bits(v); WIDTH])
    }

    /// A mask from one truth value per lane.
    #[inline(always)]
    pub fn from_lanes(v: [bool; WIDTH]) -> Self {
        Mask(v.map(Self::bits))
    }

    /// Whether lane `i` is set.
    #[inline(always)]
    pub fn lane(self, i: usize) -> bool {
        self.0[i] != 0
    }

    /// Whether any lane is set.
    #[inline(always)]
    pub fn any(self) -> bool {
        self.0.iter().fold(0, |a, &b| a | b) != 0
    }

    /// Whether every lane is set.
    #[inline(always)]
    pub fn all(self) -> bool {
        self.0.iter().fold(u64::MAX, |a, &b| a & b) == u64::MAX
    }

    /// Per lane, `yes` where set and `no` elsewhere.
    #[inline(always)]
    pub fn select(self, yes: Real, no: Real) -> Real {
        Real(std::array::from_fn(|i| {
            f64::from_bits((yes.0[i].to_bits() & self.0[i]) | (no.0[i].to_bits() & !self.0[i]))
        }))
    }

    /// [`Self::select`] of complex lanes.
    #[inline(always)]
    pub fn select_complex(self, yes: Complex, no: Complex) -> Complex {
        Complex {
            re: self.select(yes.re, no.re),
            im: self.select(yes.im, no.im),
        }
    }
}

impl Not for Mask {
    type Output = Mask;
    #[inline(always)]
    fn not(self) -> Mask {
        Mask(self.0.map(|b| !b))
    }
}

impl BitAnd for Mask {
    type Output = Mask;
    #[inline(always)]
    fn bitand(self, other: Mask) -> Mask {
        Mask(std::array::from_fn(|i| self.0[i] & other.0[i]))
    }
}

impl BitOr for Mask {
    type Output = Mask;
    #[inline(always)]
    fn bitor(self, other: Mask) -> Mask {
        Mask(std::array::from_fn(|i| self.0[i] | other.0[i]))
    }
}

/// Lanewise binary operators of `Real` with `Real` and with `f64` on either side.
macro_rules! real_operator {
    ($trait:ident, $method:ident, $op:tt) => {
        impl $trait for Real {
            type Output = Real;
            #[inline(always)]
            fn $method(self, other: Real) -> Real {
                self.zip(other, |a, b| a $op b)
            }
        }
        impl $trait<f64> for Real {
            type Output = Real;
            #[inline(always)]
            fn $method(self, other: f64) -> Real {
                self.map(|a| a $op other)
            }
        }
        impl $trait<Real> for f64 {
            type Output = Real;
            #[inline(always)]
            fn $method(self, other: Real) -> Real {
                other.map(|b| self $op b)
            }
        }
    };
}

real_operator!(Add, add, +);
real_operator!(Sub, sub, -);
real_operator!(Mul, mul, *);
real_operator!(Div, div, /);

impl Neg for Real {
    type Output = Real;
    #[inline(always)]
    fn neg(self) -> Real {
        self.map(|a| -a)
    }
}

/// The arithmetic operators that code written once for several number types uses: the four
/// operations and negation within the type, and adding, subtracting and multiplying by an
/// `f64`. [`Arithmetic`] (`f64` and [`Real`]) and the algebraic system's
/// [`Scalar`](super::algebraic::Scalar) (`f64` and `Complex64`) both build on it.
pub trait Operators:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
{
}

impl Operators for f64 {}

impl Operators for Real {}

/// What code written once for one value (`f64`) and for four ([`Real`]) needs: arithmetic,
/// comparisons into a truth type, and choosing by it. Both do the same operations per value,
/// so the two instantiations of such code agree bit for bit ([`super::atan2`]).
pub trait Arithmetic: Operators {
    /// One truth value per value.
    type Truth: Copy
        + BitAnd<Output = Self::Truth>
        + BitOr<Output = Self::Truth>
        + Not<Output = Self::Truth>;
    /// `v` (in every lane).
    fn constant(v: f64) -> Self;
    /// The absolute value.
    fn magnitude(self) -> Self;
    /// Whether the sign bit is set (so `-0` too).
    fn sign_bit(self) -> Self::Truth;
    /// `self < other`.
    fn below(self, other: Self) -> Self::Truth;
    /// `self >= other`.
    fn at_least(self, other: Self) -> Self::Truth;
    /// `self == other`.
    fn equals(self, other: Self) -> Self::Truth;
    /// Whether it is a NaN.
    fn not_a_number(self) -> Self::Truth;
    /// `yes` where `truth` holds and `no` elsewhere.
    fn choose(truth: Self::Truth, yes: Self, no: Self) -> Self;
    /// Whether `truth` holds anywhere.
    fn anywhere(truth: Self::Truth) -> bool;
    /// The number whose bits are `f` of each value's bits (integer steps of the elementary
    /// functions, [`super::logarithm`] and [`super::cube_root`]).
    fn map_bits(self, f: impl Fn(u64) -> u64) -> Self;
    /// `f` of each value's bits, as a truth value.
    fn test_bits(self, f: impl Fn(u64) -> bool) -> Self::Truth;
    /// `f` of each value, one at a time (for rare paths, such as a C library function).
    fn map_values(self, f: impl Fn(f64) -> f64) -> Self;
}

/// `value` (computed from `x`), but `library(x)` for each value of `x` whose bits `covered`
/// rejects: the rare arguments an elementary function of our own hands to the C library
/// ([`super::logarithm`], [`super::cube_root`]).
#[inline(always)]
pub fn or_library<T: Arithmetic>(
    x: T,
    value: T,
    covered: impl Fn(u64) -> bool,
    library: impl Fn(f64) -> f64,
) -> T {
    let covered = x.test_bits(covered);
    if T::anywhere(!covered) {
        T::choose(covered, value, x.map_values(library))
    } else {
        value
    }
}

impl Arithmetic for f64 {
    type Truth = bool;
    #[inline(always)]
    fn constant(v: f64) -> Self {
        v
    }
    #[inline(always)]
    fn magnitude(self) -> Self {
        self.abs()
    }
    #[inline(always)]
    fn sign_bit(self) -> bool {
        self.is_sign_negative()
    }
    #[inline(always)]
    fn below(self, other: Self) -> bool {
        self < other
    }
    #[inline(always)]
    fn at_least(self, other: Self) -> bool {
        self >= other
    }
    #[inline(always)]
    fn equals(self, other: Self) -> bool {
        self == other
    }
    #[inline(always)]
    fn not_a_number(self) -> bool {
        self.is_nan()
    }
    #[inline(always)]
    fn choose(truth: bool, yes: Self, no: Self) -> Self {
        if truth { yes } else { no }
    }
    #[inline(always)]
    fn anywhere(truth: bool) -> bool {
        truth
    }
    #[inline(always)]
    fn map_bits(self, f: impl Fn(u64) -> u64) -> Self {
        f64::from_bits(f(self.to_bits()))
    }
    #[inline(always)]
    fn test_bits(self, f: impl Fn(u64) -> bool) -> bool {
        f(self.to_bits())
    }
    #[inline(always)]
    fn map_values(self, f: impl Fn(f64) -> f64) -> Self {
        f(self)
    }
}

impl Arithmetic for Real {
    type Truth = Mask;
    #[inline(always)]
    fn constant(v: f64) -> Self {
        Real::splat(v)
    }
    #[inline(always)]
    fn magnitude(self) -> Self {
        self.abs()
    }
    #[inline(always)]
    fn sign_bit(self) -> Mask {
        Real::splat(1.0)
            .zip(self, f64::copysign)
            .lt(Real::splat(0.0))
    }
    #[inline(always)]
    fn below(self, other: Self) -> Mask {
        self.lt(other)
    }
    #[inline(always)]
    fn at_least(self, other: Self) -> Mask {
        self.ge(other)
    }
    #[inline(always)]
    fn equals(self, other: Self) -> Mask {
        self.eq(other)
    }
    #[inline(always)]
    fn not_a_number(self) -> Mask {
        self.ne(self)
    }
    #[inline(always)]
    fn choose(truth: Mask, yes: Self, no: Self) -> Self {
        truth.select(yes, no)
    }
    #[inline(always)]
    fn anywhere(truth: Mask) -> bool {
        truth.any()
    }
    #[inline(always)]
    fn map_bits(self, f: impl Fn(u64) -> u64) -> Self {
        self.map(|v| f64::from_bits(f(v.to_bits())))
    }
    #[inline(always)]
    fn test_bits(self, f: impl Fn(u64) -> bool) -> Mask {
        Mask::from_lanes(self.0.map(|v| f(v.to_bits())))
    }
    #[inline(always)]
    fn map_values(self, f: impl Fn(f64) -> f64) -> Self {
        self.map(f)
    }
}

impl Complex {
    /// Real lanes as complex ones with an imaginary part of `+0`.
    #[inline(always)]
    pub fn from_real(re: Real) -> Self {
        Complex {
            re,
            im: Real::splat(0.0),
        }
    }

    /// `|z|^2` as `num_complex` computes it: `re^2 + im^2`.
    #[inline(always)]
    pub fn norm_sqr(self) -> Real {
        self.re * self.re + self.im * self.im
    }

    /// The complex conjugate.
    #[inline(always)]
    pub fn conj(self) -> Self {
        Complex {
            re: self.re,
            im: -self.im,
        }
    }

    /// `v - self` for a real `v` (`num_complex`: `(v - re) + (0 - im) j`).
    #[inline(always)]
    pub fn subtracted_from(self, v: f64) -> Self {
        Complex {
            re: v - self.re,
            im: 0.0 - self.im,
        }
    }

    /// `self + v` for real lanes `v` (`num_complex`: the imaginary part unchanged).
    #[inline(always)]
    pub fn plus_real(self, v: Real) -> Self {
        Complex {
            re: self.re + v,
            im: self.im,
        }
    }

    /// `self * v` for real lanes `v`.
    #[inline(always)]
    pub fn times_real(self, v: Real) -> Self {
        Complex {
            re: self.re * v,
            im: self.im * v,
        }
    }

    /// The value in lane `i`.
    #[inline(always)]
    pub fn lane(self, i: usize) -> num_complex::Complex64 {
        num_complex::Complex64::new(self.re.0[i], self.im.0[i])
    }
}

impl Add for Complex {
    type Output = Complex;
    #[inline(always)]
    fn add(self, o: Complex) -> Complex {
        Complex {
            re: self.re + o.re,
            im: self.im + o.im,
        }
    }
}

impl Sub for Complex {
    type Output = Complex;
    #[inline(always)]
    fn sub(self, o: Complex) -> Complex {
        Complex {
            re: self.re - o.re,
            im: self.im - o.im,
        }
    }
}

impl Mul for Complex {
    type Output = Complex;
    /// `(a c - b d) + (a d + b c) j`.
    #[inline(always)]
    fn mul(self, o: Complex) -> Complex {
        Complex {
            re: self.re * o.re - self.im * o.im,
            im: self.re * o.im + self.im * o.re,
        }
    }
}

impl Div for Complex {
    type Output = Complex;
    /// `((a c + b d) + (b c - a d) j) / (c^2 + d^2)`, `num_complex`'s textbook division.
    #[inline(always)]
    fn div(self, o: Complex) -> Complex {
        let norm_sqr = o.norm_sqr();
        let re = self.re * o.re + self.im * o.im;
        let im = self.im * o.re - self.re * o.im;
        Complex {
            re: re / norm_sqr,
            im: im / norm_sqr,
        }
    }
}

impl Mul<f64> for Complex {
    type Output = Complex;
    #[inline(always)]
    fn mul(self, v: f64) -> Complex {
        Complex {
            re: self.re * v,
            im: self.im * v,
        }
    }
}

impl Add<f64> for Complex {
    type Output = Complex;
    #[inline(always)]
    fn add(self, v: f64) -> Complex {
        Complex {
            re: self.re + v,
            im: self.im,
        }
    }
}

impl Sub<f64> for Complex {
    type Output = Complex;
    #[inline(always)]
    fn sub(self, v: f64) -> Complex {
        Complex {
            re: self.re - v,
            im: self.im,
        }
    }
}

impl Neg for Complex {
    type Output = Complex;
    #[inline(always)]
    fn neg(self) -> Complex {
        Complex {
            re: -self.re,
            im: -self.im,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_complex::Complex64;

    /// Lanes holding awkward values: signed zeros, tiny and huge magnitudes, mixed signs.
    fn samples() -> Vec<Complex64> {
        let v = [0.0, -0.0, 1.0, -2.5, 1e-300, -3e300, 0.1, 7.0 / 3.0];
        v.iter()
            .flat_map(|&a| v.iter().map(move |&b| Complex64::new(a, b)))
            .collect()
    }

    fn lanes(z: &[Complex64]) -> Complex {
        Complex {
            re: Real(std::array::from_fn(|i| z[i].re)),
            im: Real(std::array::from_fn(|i| z[i].im)),
        }
    }

    fn same(a: Complex64, b: Complex64) -> bool {
        a.re.to_bits() == b.re.to_bits() && a.im.to_bits() == b.im.to_bits()
            || (a.re.is_nan() && b.re.is_nan()) && (a.im.is_nan() || a.im == b.im)
            || (a.im.is_nan() && b.im.is_nan()) && a.re == b.re
    }

    /// Every complex operation gives, lane by lane, exactly `num_complex`'s bits (signed
    /// zeros included; NaN lanes as NaN).
    /// A lane operation and the scalar one it must equal.
    type Pairing<'a> = (Complex, &'a dyn Fn(Complex64, Complex64) -> Complex64);

    #[test]
    fn complex_lanes_are_num_complex_bit_for_bit() {
        let s = samples();
        for a in s.chunks(WIDTH).filter(|c| c.len() == WIDTH) {
            for b in s.chunks(WIDTH).filter(|c| c.len() == WIDTH) {
                let (la, lb) = (lanes(a), lanes(b));
                let k = 0.37;
                let ops: [Pairing; 8] = [
                    (la + lb, &|x, y| x + y),
                    (la - lb, &|x, y| x - y),
                    (la * lb, &|x, y| x * y),
                    (la / lb, &|x, y| x / y),
                    (la * k, &|x, _| x * k),
                    (la + k, &|x, _| x + k),
                    (la.subtracted_from(k), &|x, _| k - x),
                    (la.plus_real(Real::splat(k)), &|x, _| x + k),
                ];
                for (got, want) in ops {
                    for i in 0..WIDTH {
                        let w = want(a[i], b[i]);
                        assert!(
                            same(got.lane(i), w),
                            "{:?} {:?}: {:?} vs {w:?}",
                            a[i],
                            b[i],
                            got.lane(i)
                        );
                    }
                }
                for (i, z) in a.iter().enumerate() {
                    assert_eq!(la.norm_sqr().0[i].to_bits(), z.norm_sqr().to_bits());
                    assert!(same((-la).lane(i), -z));
                    assert!(same(la.conj().lane(i), z.conj()));
                }
            }
        }
    }
}
