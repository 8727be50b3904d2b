//! The interactive application: its state and actions ([`state`]), the mapping from pointer
//! positions to data in each panel ([`picking`]), the controls ([`ui`], egui) and the window
//! ([`window`], winit). Only `window` knows about winit.

pub mod capture;
pub mod egui_damage;
pub mod egui_layer;
pub mod frame;
pub mod input;
pub mod jobs;
pub mod numbered;
pub mod offscreen;
pub mod picking;
pub mod plan_panel;
pub mod scene_files;
pub mod screen_recorder;
pub mod state;
pub mod touch;
pub mod ui;
pub mod window;
pub mod workload;

pub use state::{AppState, Tab};
