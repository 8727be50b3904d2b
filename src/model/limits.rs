//! The valid range of every physical input (docs/ranges.md, "Valid ranges").
//!
//! One table of ranges, checked by one function, shared by the scene format, the command line
//! and the window's number boxes, so that a value means the same everywhere and anything
//! outside its range is refused with a message that names the key and the range.
//!
//! Why these ranges: the model is exact algebra in double precision (paper eq. 1-4), so what
//! limits it is the spread of magnitudes. Design lengths from 1 mm to 1 km and joint lengths
//! up to [`LENGTH_FACTOR`] times the design's size keep the cubic's coefficients within about
//! twelve decimal orders of one another, leaving several correct digits in every solution;
//! beyond that the answers would be confidently wrong. The dynamics ranges keep the stiffest
//! allowed system (light, stiff, fast) within reach of the explicit integrator's minimum step
//! on the paper's designs, and every other combination is caught by the integrator's own
//! checks (see [`super::dynamics::DynamicsError`]).

/// A closed range `[min, max]` of one input, with its unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// Smallest valid value.
    pub min: f64,
    /// Largest valid value.
    pub max: f64,
    /// Unit as written after the number (`m`, `kg`, ...), empty when none.
    pub unit: &'static str,
}

/// A value outside its range.
#[derive(Debug, Clone, PartialEq)]
pub struct RangeError {
    /// The key as the user wrote it (`[dynamics] mass`, `--l1`, `l1`).
    pub key: String,
    /// The offending value.
    pub value: f64,
    /// Its valid range.
    pub range: Range,
}

impl std::fmt::Display for RangeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let Range { min, max, unit } = self.range;
        let unit = if unit.is_empty() {
            String::new()
        } else {
            format!(" {unit}")
        };
        write!(
            f,
            "{} = {} is outside its valid range {} to {}{unit}; give a value in that range (docs/ranges.md)",
            self.key,
            show(self.value),
            show(min),
            show(max)
        )
    }
}

impl std::error::Error for RangeError {}

/// A number for messages: plain decimals for everyday magnitudes, exponent notation for huge
/// and tiny ones (so `1e200` is not printed with 200 digits).
pub fn show(v: f64) -> String {
    let a = v.abs();
    if v != 0.0 && a.is_finite() && !(1e-4..1e7).contains(&a) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

impl Range {
    /// The range `[min, max]` in `unit`.
    pub const fn new(min: f64, max: f64, unit: &'static str) -> Range {
        Range { min, max, unit }
    }

    /// Checks that `value` is finite and within the range; `key` names it in the error.
    pub fn check(self, key: &str, value: f64) -> Result<f64, RangeError> {
        if self.contains(value) {
            Ok(value)
        } else {
            Err(RangeError {
                key: key.to_string(),
                value,
                range: self,
            })
        }
    }

    /// Whether `value` is finite and within the range.
    pub fn contains(self, value: f64) -> bool {
        value.is_finite() && value >= self.min && value <= self.max
    }
}

/// Base joint abscissae `a1`, `a2`, m.
pub const BASE: Range = Range::new(-1000.0, 1000.0, "m");
/// Platform lengths `b1`, `b2`, m.
pub const PLATFORM: Range = Range::new(1e-3, 1000.0, "m");
/// `a1` and `a2` must differ by at least this fraction of the design's size
/// (`max(|a1|, |a2|, b1, b2)`): closer, the cubic's leading coefficient `-Q`
/// ([`Design::elimination`](super::design::Design::elimination)) is below rounding and the
/// forward kinematics would divide by it.
pub const BASE_SEPARATION: f64 = 1e-9;
/// Joint lengths may be at most this many times the design's size.
pub const LENGTH_FACTOR: f64 = 1e3;

/// The valid range of the actuator lengths `l1`, `l2` for a design of size `scale`
/// (`Design::scale`): `0` to `LENGTH_FACTOR * scale` metres.
pub fn lengths(scale: f64) -> Range {
    Range::new(0.0, LENGTH_FACTOR * scale, "m")
}

/// The valid range of the pivot position `y` for a design of size `scale`.
pub fn slider(scale: f64) -> Range {
    Range::new(-LENGTH_FACTOR * scale, LENGTH_FACTOR * scale, "m")
}

/// Platform angle `phi` of a starting pose, rad (any angle, a few hundred turns at most).
pub const ANGLE: Range = Range::new(-1e3, 1e3, "rad");
/// Starting slider velocity, m/s.
pub const SPEED: Range = Range::new(-1e3, 1e3, "m/s");
/// Starting angular velocity, rad/s.
pub const ANGULAR_SPEED: Range = Range::new(-1e3, 1e3, "rad/s");
/// Platform mass, kg.
pub const MASS: Range = Range::new(1e-3, 1e3, "kg");
/// Slider carriage mass, kg.
pub const SLIDER_MASS: Range = Range::new(0.0, 1e3, "kg");
/// Gravitational acceleration, m/s^2 (0 is off; ten times Jupiter's at most).
pub const GRAVITY: Range = Range::new(0.0, 250.0, "m/s^2");
/// Viscous friction on the slider, N s/m.
pub const FRICTION: Range = Range::new(0.0, 1e4, "N s/m");
/// Proportional gain, N/m.
pub const KP: Range = Range::new(0.0, 1e6, "N/m");
/// Derivative gain, N s/m.
pub const KD: Range = Range::new(0.0, 1e4, "N s/m");
/// Simulated duration and keyframe times, s.
pub const TIME: Range = Range::new(0.0, 3600.0, "s");
/// Interval between recorded samples, s.
pub const SAMPLE_INTERVAL: Range = Range::new(1e-5, 0.01, "s");
/// The most samples one simulation records (`duration / sample_interval`): about 70 MB.
pub const MAX_SAMPLES: usize = 1_000_000;
/// The most frames one recording or timing run renders (an hour at 120 fps is 432,000).
pub const MAX_FRAMES: usize = 500_000;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_key_and_range() {
        let e = MASS.check("[dynamics] mass", 1e-8).unwrap_err().to_string();
        assert!(e.contains("[dynamics] mass = 1e-8"), "{e}");
        assert!(e.contains("0.001 to 1000 kg"), "{e}");
        assert!(MASS.check("m", f64::NAN).is_err());
        assert_eq!(MASS.check("m", 2.0), Ok(2.0));
    }
}
