//! `rprpr simulate`: the PD-controlled dynamics of a scene.

use super::args::SceneSource;
use super::{CliResult, csv, json};
use crate::model::Design;
use clap::Args;
use serde_json::json;

/// Arguments of `rprpr simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    scene: SceneSource,
    /// Override the scene's duration, s.
    #[arg(long)]
    duration: Option<f64>,
    /// Print one JSON document.
    #[arg(long, conflicts_with = "csv")]
    json: bool,
    /// Print the samples as a CSV table, one record each (docs/cli.md, "Data as CSV").
    #[arg(long)]
    csv: bool,
}

/// `rprpr simulate`.
pub fn run(design: Option<Design>, a: SimulateArgs) -> CliResult {
    let mut scene = a.scene.load()?;
    if let Some(d) = design {
        scene = scene.with_design(d)?;
    }
    if let Some(t) = a.duration {
        if !(t.is_finite() && t > 0.0 && t <= crate::model::limits::TIME.max) {
            return Err(super::CliError(format!(
                "--duration {t} must be a number of seconds in (0, 3600]"
            )));
        }
        scene.duration = t;
    }
    let start = scene.start_state()?;
    let started = std::time::Instant::now();
    let samples = scene.simulate_from(start, crate::io::interrupt::requested)?;
    let elapsed = started.elapsed().as_secs_f64() * 1e3;
    let last = samples[samples.len() - 1];
    let end = last.state();
    let changed = scene.mode_changed(&end)?;
    let p = scene.dynamics;
    if a.csv {
        let columns = [
            "t", "y", "phi", "y_dot", "phi_dot", "l1", "l2", "l1_ref", "l2_ref",
        ];
        let mut table = csv::record(columns);
        for s in &samples {
            let values = [
                s.t, s.y, s.phi, s.y_dot, s.phi_dot, s.l1, s.l2, s.l1_ref, s.l2_ref,
            ];
            table += &csv::record(values.map(csv::num));
        }
        csv::print(&table);
        return Ok(());
    }
    if a.json {
        let rows: Vec<_> = samples
            .iter()
            .map(|s| {
                json!({"t": json::num(s.t), "y": json::num(s.y), "phi": json::num(s.phi),
                       "y_dot": json::num(s.y_dot), "phi_dot": json::num(s.phi_dot),
                       "l1": json::num(s.l1), "l2": json::num(s.l2),
                       "l1_ref": json::num(s.l1_ref), "l2_ref": json::num(s.l2_ref)})
            })
            .collect();
        json::print(&json!({
            "scene": scene.name,
            "params": {
                "design": scene.design.to_array(),
                "mass": p.mass, "slider_mass": p.slider_mass, "gravity": p.gravity,
                "friction": p.friction, "kp": p.kp, "kd": p.kd,
            },
            "samples": rows,
            "assembly_mode_changed": changed,
            "elapsed_ms": elapsed,
        }));
        return Ok(());
    }
    crate::outln!(
        "scene {}: {} s simulated in {elapsed:.2} ms ({} samples)",
        scene.name,
        scene.duration,
        samples.len()
    );
    crate::outln!("      t        y      phi       l1       l2   l1_ref   l2_ref");
    let stride = (samples.len() / 20).max(1);
    let shown = samples
        .iter()
        .enumerate()
        .filter(|(i, _)| i % stride == 0 || *i == samples.len() - 1);
    for (_, s) in shown {
        crate::outln!(
            "{:7.3} {:8.4} {:8.4} {:8.4} {:8.4} {:8.4} {:8.4}",
            s.t,
            s.y,
            s.phi,
            s.l1,
            s.l2,
            s.l1_ref,
            s.l2_ref
        );
    }
    crate::outln!(
        "assembly mode changed: {}",
        if changed { "yes" } else { "no" }
    );
    Ok(())
}
