//! The robot's geometric design `{a1, a2, b1, b2}` and the quantities of the forward
//! kinematics that depend only on it and on the joint lengths (paper eqs. 2-3; docs/model.md,
//! "The robot and its conventions").

use super::lanes::Arithmetic;
use super::limits;
use serde::{Deserialize, Serialize};

/// Why a design was rejected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DesignError {
    /// A parameter is NaN or infinite.
    #[error(
        "design parameter {name} = {value} is not a finite number; give a plain decimal in metres"
    )]
    NotFinite {
        /// Parameter name (`a1`, `a2`, `b1` or `b2`).
        name: &'static str,
        /// The offending value.
        value: f64,
    },
    /// `b1` or `b2` is zero or negative.
    #[error(
        "design parameter {name} = {value} must be positive (it is a length of the platform, in metres)"
    )]
    NotPositive {
        /// Parameter name (`b1` or `b2`).
        name: &'static str,
        /// The offending value.
        value: f64,
    },
    /// A parameter is outside its valid range (docs/ranges.md, "Valid ranges").
    #[error("design parameter {0}")]
    OutOfRange(#[from] super::limits::RangeError),
    /// `a1` and `a2` are closer than [`limits::BASE_SEPARATION`] times the design's size.
    #[error(
        "design parameters a1 = {a1} and a2 = {a2} must differ by at least {limit_shown} m ({factor} times the design's size {size}), but differ by {gap} m: so close, the base joints act as one and the forward kinematics is degenerate; move them at least {limit_shown} m apart",
        gap = limits::show((.a1 - .a2).abs()),
        limit_shown = limits::show(*.limit),
        factor = limits::show(limits::BASE_SEPARATION)
    )]
    CoincidentBase {
        /// First base abscissa.
        a1: f64,
        /// Second base abscissa.
        a2: f64,
        /// The smallest allowed `|a1 - a2|`.
        limit: f64,
        /// The design's size `max(|a1|, |a2|, b1, b2)`.
        size: f64,
    },
}

/// Geometric design of a 2RPR-PR robot, in metres.
///
/// Base joints `A1 = (a1, 0)`, `A2 = (a2, 0)`; platform points at distances `b1` and `b2`
/// from the pivot that slides on the Y axis (paper Fig. 1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Design {
    /// Abscissa of the first base joint.
    pub a1: f64,
    /// Abscissa of the second base joint.
    pub a2: f64,
    /// Distance from the pivot to platform point B1.
    pub b1: f64,
    /// Distance from the pivot to platform point B2.
    pub b2: f64,
}

/// The paper's Fig. 7a design, the default everywhere.
pub const PAPER_DESIGN: Design = Design {
    a1: 0.4,
    a2: -0.2,
    b1: 0.6,
    b2: 0.5,
};

impl Default for Design {
    fn default() -> Self {
        PAPER_DESIGN
    }
}

impl Design {
    /// Builds a validated design: all finite, `b1, b2 > 0`, each within its range
    /// ([`limits::BASE`], [`limits::PLATFORM`]), and `a1`, `a2` at least
    /// [`limits::BASE_SEPARATION`] times the design's size apart.
    pub fn new(a1: f64, a2: f64, b1: f64, b2: f64) -> Result<Self, DesignError> {
        for (name, value) in [("a1", a1), ("a2", a2), ("b1", b1), ("b2", b2)] {
            if !value.is_finite() {
                return Err(DesignError::NotFinite { name, value });
            }
        }
        for (name, value) in [("b1", b1), ("b2", b2)] {
            if value <= 0.0 {
                return Err(DesignError::NotPositive { name, value });
            }
        }
        for (name, value) in [("a1", a1), ("a2", a2)] {
            limits::BASE.check(name, value)?;
        }
        for (name, value) in [("b1", b1), ("b2", b2)] {
            limits::PLATFORM.check(name, value)?;
        }
        let size = a1.abs().max(a2.abs()).max(b1).max(b2);
        let limit = limits::BASE_SEPARATION * size;
        if (a1 - a2).abs() < limit {
            return Err(DesignError::CoincidentBase {
                a1,
                a2,
                limit,
                size,
            });
        }
        Ok(Design { a1, a2, b1, b2 })
    }

    /// Re-checks a design that may have been built field by field.
    pub fn validated(self) -> Result<Self, DesignError> {
        Design::new(self.a1, self.a2, self.b1, self.b2)
    }

    /// The parameters as an array `[a1, a2, b1, b2]`.
    pub fn to_array(self) -> [f64; 4] {
        [self.a1, self.a2, self.b1, self.b2]
    }

    /// A characteristic length of the robot, used to make tolerances relative.
    pub fn scale(self) -> f64 {
        self.a1.abs().max(self.a2.abs()).max(self.b1).max(self.b2)
    }

    /// The coefficients `P, Q, R, S` of `y^2 = P + Q c` and `y s = R + S c` at joint lengths
    /// `(l1, l2)`: eliminating `y` from paper eqs. 2-3 (docs/model.md, "The robot and
    /// its conventions").
    pub fn elimination(self, l1: f64, l2: f64) -> Elimination {
        Elimination::of([self.a1, self.a2, self.b1, self.b2], l1, l2)
    }
}

/// The eliminated forward-kinematics system `y^2 = P + Q c`, `y s = R + S c`, for one joint
/// point (`f64`) or four in lanes ([`Real`](super::lanes::Real)), computed alike.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Elimination<T = f64> {
    /// Constant term of `y^2`.
    pub p: T,
    /// Coefficient of `c` in `y^2`.
    pub q: T,
    /// Constant term of `y s`.
    pub r: T,
    /// Coefficient of `c` in `y s`.
    pub s: T,
}

impl<T: Arithmetic> Elimination<T> {
    /// [`Design::elimination`] of the design `[a1, a2, b1, b2]` at `(l1, l2)`, the same
    /// operations for one value and for lanes.
    #[inline(always)]
    pub fn of([a1, a2, b1, b2]: [T; 4], l1: T, l2: T) -> Self {
        let k = b1 + b2;
        let (l1s, l2s) = (l1 * l1, l2 * l2);
        Elimination {
            p: (b2 * l1s + b1 * l2s - b2 * (b1 * b1 + a1 * a1) - b1 * (b2 * b2 + a2 * a2)) / k,
            q: b1 * 2.0 * b2 * (a1 - a2) / k,
            r: (l1s - l2s - b1 * b1 + b2 * b2 - a1 * a1 + a2 * a2) / (k * 2.0),
            s: (a1 * b1 + a2 * b2) / k,
        }
    }

    /// Coefficients `[c3, c2, c1, c0]` of the cubic in `psi = cos phi` obtained from
    /// `(P + Q psi)(1 - psi^2) = (R + S psi)^2`.
    #[inline(always)]
    pub fn cubic(self) -> [T; 4] {
        let Elimination { p, q, r, s } = self;
        [-q, -(p + s * s), q - r * 2.0 * s, p - r * r]
    }
}
