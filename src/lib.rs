//! rprpr: a visualizer and simulator of the 2RPR-PR planar parallel robot.
//!
//! The [`model`] is the CPU core (kinematics, singularities, tracking, dynamics); [`scene`]
//! reads scene files and presets; [`plan`] plans verified changes of assembly mode as scenes;
//! [`render`] draws frames with wgpu; [`record`] writes
//! animations (GIF, animated PNG, PNG folders, MP4); [`app`] is the application (state,
//! window, offscreen frames); [`cli`] is the command line; [`io`] writes outputs that survive
//! faults and interruption; [`camera`] (the phi cylinder's camera) and [`panel`] (the panels and
//! their names) are plain data shared by scenes, the renderer and the command line;
//! [`platform`] is what differs between the native program and the web page, whose entry
//! point is `web` (built for `wasm32` only).
//! `docs/ARCHITECTURE.md` describes how they fit together.

// `!(a < b)` is deliberate throughout the numerics: unlike `a >= b` it is also true when a
// value is NaN, so a failed computation is rejected rather than accepted.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod app;
pub mod camera;
#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
pub mod io;
pub mod logging;
pub mod model;
pub mod panel;
pub mod plan;
pub mod platform;
pub mod record;
pub mod render;
pub mod scene;
#[cfg(target_arch = "wasm32")]
pub mod web;
