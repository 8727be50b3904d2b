//! The CPU core: kinematics, singularities, solution tracking and dynamics.
//!
//! Pure computation on plain data; nothing here knows about GPUs, windows or files.

pub mod algebraic;
pub mod assembly;
pub mod atan2;
pub mod cube_root;
pub mod cubic;
pub mod cubic_lanes;
pub mod design;
pub mod design_map;
pub mod dynamics;
pub mod fk;
pub mod fk_lanes;
pub mod ik;
pub mod lanes;
pub mod limits;
pub mod logarithm;
pub mod math;
pub mod quadruple;
pub mod singular;
#[doc(hidden)]
pub mod stress;
pub mod tracking;
#[cfg(test)]
mod ulp_check;

pub use design::{Design, DesignError, PAPER_DESIGN};
pub use fk::{ForwardKinematics, JointError, Solution};
