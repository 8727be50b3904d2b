//! rprpr's integration tests, as one test binary: one module per subject, and `common` with the
//! helpers they share. One binary links the crate and its dependencies once, where one binary per
//! file linked them 29 times (see docs/ARCHITECTURE.md, "Tests").
//!
//! Run one subject with `cargo test --release --test it window_input::`, or one test by a part
//! of its name. Each module's own documentation says what it checks and how.

mod common;

mod app_render;
mod app_state;
mod cli;
mod cli_conventions;
mod csv_output;
mod design_map;
mod doc_links;
mod doc_transcripts;
mod dynamics;
mod forward_kinematics;
mod hardening;
mod label_layout;
mod links;
mod plan;
mod record;
mod render_cli;
mod render_drafts;
mod render_field;
mod render_phi;
mod render_properties;
mod render_robot;
mod render_snapshots;
mod scenes;
mod singularities;
mod tracking;
mod vector;
mod vector_markers;
mod window_input;
mod window_storm;
mod window_xvfb;
