//! The joint-space reference the PD laws follow: keyframes, linear in between (paper
//! section 5).

use serde::{Deserialize, Serialize};

/// One keyframe of a joint-space reference: at time `t` the reference lengths are `(l1, l2)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Keyframe {
    /// Time in seconds.
    pub t: f64,
    /// Reference length of actuator 1, m.
    pub l1: f64,
    /// Reference length of actuator 2, m.
    pub l2: f64,
}

/// A piecewise-linear joint-space reference through keyframes sorted by time; held constant
/// before the first and after the last.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Reference {
    keyframes: Vec<Keyframe>,
}

/// Why a reference was rejected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ReferenceError {
    /// A number is NaN, infinite, or a length is negative.
    #[error("reference keyframe {index}: {what}")]
    BadValue {
        /// Zero-based keyframe index.
        index: usize,
        /// What is wrong.
        what: String,
    },
    /// Times do not increase.
    #[error(
        "reference keyframe {index}: time t = {t} is not after the previous keyframe's t = {previous}; keyframes must be in increasing time"
    )]
    NotIncreasing {
        /// Zero-based keyframe index.
        index: usize,
        /// Its time.
        t: f64,
        /// The previous keyframe's time.
        previous: f64,
    },
}

impl Reference {
    /// Builds a reference, checking that times strictly increase and lengths are valid.
    pub fn new(keyframes: Vec<Keyframe>) -> Result<Self, ReferenceError> {
        for (index, k) in keyframes.iter().enumerate() {
            if !k.t.is_finite() || !k.l1.is_finite() || !k.l2.is_finite() {
                return Err(ReferenceError::BadValue {
                    index,
                    what: format!(
                        "t, l1 and l2 must be finite numbers (got t = {}, l1 = {}, l2 = {})",
                        k.t, k.l1, k.l2
                    ),
                });
            }
            if k.l1 < 0.0 || k.l2 < 0.0 {
                return Err(ReferenceError::BadValue {
                    index,
                    what: format!(
                        "lengths must not be negative (got l1 = {}, l2 = {})",
                        k.l1, k.l2
                    ),
                });
            }
            if index > 0 && k.t <= keyframes[index - 1].t {
                return Err(ReferenceError::NotIncreasing {
                    index,
                    t: k.t,
                    previous: keyframes[index - 1].t,
                });
            }
        }
        Ok(Reference { keyframes })
    }

    /// The keyframes.
    pub fn keyframes(&self) -> &[Keyframe] {
        &self.keyframes
    }

    /// Reference lengths at time `t`, or `None` for an empty reference.
    pub fn at(&self, t: f64) -> Option<[f64; 2]> {
        let k = &self.keyframes;
        let first = k.first()?;
        // `!(t > ..)` also holds for a NaN time, which must not index before the first.
        if !(t > first.t) {
            return Some([first.l1, first.l2]);
        }
        let i = k.partition_point(|f| f.t <= t);
        if i >= k.len() {
            let last = k[k.len() - 1];
            return Some([last.l1, last.l2]);
        }
        let (a, b) = (k[i - 1], k[i]);
        let u = (t - a.t) / (b.t - a.t);
        Some([a.l1 + (b.l1 - a.l1) * u, a.l2 + (b.l2 - a.l2) * u])
    }
}
