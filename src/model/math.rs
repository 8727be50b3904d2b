//! The transcendental functions of the dynamics, the inverse kinematics and the planner, from
//! `libm` (a port of musl's C library to Rust): the same bits on every system.
//!
//! `f64::sin` and its kin call the system's C library, whose last bit differs between glibc
//! (Linux), Windows' runtime and macOS. A simulation carries such a bit into every later step,
//! so `rprpr simulate` printed other digits on Windows than on Linux. With these it prints the
//! same on each, and the same as the web page, whose standard library computes with this
//! `libm` already. (The forward kinematics have their own `atan2`, cube root and logarithm,
//! and square roots are exact everywhere.)

/// `(sin x, cos x)`.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

/// `sin x`.
#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

/// `cos x`.
#[inline]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// The angle of `(x, y)`, in (−π, π].
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

/// `√(x² + y²)` without overflow or underflow on the way.
#[inline]
pub fn hypot(x: f64, y: f64) -> f64 {
    libm::hypot(x, y)
}

/// `x` to the power `y`.
#[inline]
pub fn pow(x: f64, y: f64) -> f64 {
    libm::pow(x, y)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn agree_with_the_system_library_to_an_ulp() {
        // Both are faithful (within an ulp of the true value), so they are within two ulps of
        // each other; at these points, all of them exactly representable, the values are
        // also known in closed form.
        let close = |a: f64, b: f64| (a - b).abs() <= 2.0 * f64::EPSILON * b.abs().max(1e-300);
        for i in -200..=200 {
            let x = f64::from(i) * 0.0371;
            let (s, c) = sin_cos(x);
            assert!(close(s, x.sin()) && close(c, x.cos()), "sin_cos({x})");
            assert!(close(sin(x), x.sin()) && close(cos(x), x.cos()));
            assert!(close(atan2(x, 0.7), x.atan2(0.7)), "atan2({x}, 0.7)");
            assert!(close(hypot(x, 1.3), x.hypot(1.3)), "hypot({x}, 1.3)");
            assert!(close(
                pow(x.abs() + 1e-3, -0.2),
                (x.abs() + 1e-3).powf(-0.2)
            ));
        }
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        assert_eq!(hypot(3.0, 4.0), 5.0);
    }
}
