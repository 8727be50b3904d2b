//! `rprpr plan`: a verified change of assembly mode at a joint point (see `plan`).

use super::{CliError, CliResult, json};
use crate::model::Design;
use crate::plan::{self, Method, PlanError, Via};
use clap::{Args, ValueEnum};
use serde_json::json;
use std::path::PathBuf;

/// How the mode may be changed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ViaArg {
    /// By a loop around a quadruple point, never crossing a singularity.
    Encircle,
    /// By crossing the singularity curve under PD control (a reflection, paper Fig. 8).
    Cross,
    /// A loop when one exists, else a crossing.
    Any,
}

impl From<ViaArg> for Via {
    fn from(v: ViaArg) -> Self {
        match v {
            ViaArg::Encircle => Via::Encircle,
            ViaArg::Cross => Via::Cross,
            ViaArg::Any => Via::Any,
        }
    }
}

/// Arguments of `rprpr plan`.
#[derive(Debug, Args)]
pub struct PlanArgs {
    /// Start length of actuator 1, m (inside R4).
    #[arg(long)]
    l1: f64,
    /// Start length of actuator 2, m (inside R4).
    #[arg(long)]
    l2: f64,
    /// Start assembly mode, 1 to 4 (real solutions in canonical order, as `[start] mode`).
    #[arg(long, allow_hyphen_values = true)]
    from: i64,
    /// Goal assembly mode, 1 to 4.
    #[arg(long, allow_hyphen_values = true)]
    to: i64,
    /// How the mode may be changed.
    #[arg(long, value_enum, default_value = "any")]
    via: ViaArg,
    /// Write the planned scene here (TOML; `rprpr record` animates it).
    #[arg(short, long, value_name = "SCENE.toml")]
    out: Option<PathBuf>,
    /// Also write a planned loop as an `l1,l2` CSV for `rprpr track --loop`.
    #[arg(long = "loop-csv", value_name = "FILE.csv")]
    loop_csv: Option<PathBuf>,
    /// Print one JSON document.
    #[arg(long)]
    json: bool,
}

fn mode(which: &str, v: i64) -> Result<usize, CliError> {
    if (1..=4).contains(&v) {
        Ok(v as usize)
    } else {
        Err(CliError(format!(
            "--{which} {v} is not an assembly mode: give 1, 2, 3 or 4 (the real solutions at the start, in canonical order)"
        )))
    }
}

fn write(path: &std::path::Path, what: &str, text: &str) -> Result<(), CliError> {
    crate::io::staged::write(path, text.as_bytes()).map_err(|e| {
        CliError(format!(
            "cannot write the {what} to {}: {e}; give a path in a writable folder",
            path.display()
        ))
    })?;
    Ok(())
}

/// The warning for a loop smaller than the window shows.
fn tiny_warning(l: &plan::LoopPlan) -> Option<String> {
    l.too_small_to_see().then(|| {
        format!(
            "the circle's radius {:.1e} m is under one pixel of a 1080-pixel joint view ({:.1e} m): the loop is verified but invisible in the window; R4 around {} allows no circle wider than {:.1e} m",
            l.radius,
            l.visible_radius,
            plan::point_name(l.point.kind),
            l.largest_radius
        )
    })
}

fn via_name(via: Via) -> &'static str {
    match via {
        Via::Encircle => "encircle",
        Via::Cross => "cross",
        Via::Any => "any",
    }
}

/// What a refusal tried, for `--json`: one entry per method, with its search's size.
fn tried(e: &PlanError) -> serde_json::Value {
    match e {
        PlanError::Neither { encircle, cross } => {
            let mut v = tried(encircle).as_array().cloned().unwrap_or_default();
            v.extend(tried(cross).as_array().cloned().unwrap_or_default());
            serde_json::Value::Array(v)
        }
        PlanError::NoCrossing {
            candidates,
            grid,
            refined,
            reached,
            unsettled,
            ..
        } => json!([{"via": "cross", "candidates": candidates, "grid": grid, "refined": refined,
                     "reached": reached, "unsettled": unsettled, "reason": e.to_string()}]),
        PlanError::TooThin {
            point,
            circles,
            largest,
            smallest,
            ..
        } => json!([{
            "via": "encircle", "point": point, "circles": circles,
            "largest_radius": largest, "smallest_radius": smallest, "reason": e.to_string()}]),
        PlanError::NoEnclosable { .. }
        | PlanError::WrongPair { .. }
        | PlanError::LoopFailed { .. } => {
            json!([{"via": "encircle", "reason": e.to_string()}])
        }
        _ => json!([]),
    }
}

/// `rprpr plan`.
pub fn run(design: &Design, a: PlanArgs) -> CliResult {
    let (from, to) = (mode("from", a.from)?, mode("to", a.to)?);
    if !(a.l1.is_finite() && a.l2.is_finite() && a.l1 > 0.0 && a.l2 > 0.0) {
        return Err(CliError(format!(
            "--l1 {} --l2 {}: actuator lengths must be positive finite numbers of metres",
            a.l1, a.l2
        )));
    }
    crate::model::fk::check_lengths(design, a.l1, a.l2)?;
    let start = [a.l1, a.l2];
    let began = std::time::Instant::now();
    let via: Via = a.via.into();
    let planned = match plan::plan(design, start, from, to, via) {
        Ok(p) => p,
        Err(e) => {
            // Advice only when it has been planned and verified (see `plan::checked_hint`).
            let hint = plan::checked_hint(design, start, from, to, via, &e);
            let message = match &hint {
                Some(h) => format!("{e} — {h}"),
                None => e.to_string(),
            };
            if a.json {
                json::print(&json!({
                    "planned": false,
                    "design": json::design(design),
                    "start": start,
                    "from": from,
                    "to": to,
                    "via": via_name(via),
                    "reason": e.to_string(),
                    "tried": tried(&e),
                    "hint": hint,
                }));
            }
            return Err(CliError(message));
        }
    };
    let elapsed = began.elapsed().as_secs_f64() * 1e3;
    if let Some(path) = &a.out {
        write(path, "scene", &crate::scene::to_toml(&planned.scene))?;
    }
    if let Some(path) = &a.loop_csv {
        let Method::Loop(l) = &planned.method else {
            return Err(CliError(
                "--loop-csv needs a planned loop, but this plan crosses the singularity; use --via encircle, or drop --loop-csv and confirm with `rprpr simulate`".into(),
            ));
        };
        let mut csv = String::from("l1,l2\n");
        for p in &l.path {
            csv.push_str(&format!("{:?},{:?}\n", p[0], p[1]));
        }
        write(path, "loop", &csv)?;
    }
    let (am_from, am_to) = (plan::mode_name(from), plan::mode_name(to));
    if a.json {
        let method = match &planned.method {
            Method::Loop(l) => json!({
                "kind": "encircle",
                "point": plan::point_name(l.point.kind),
                "centre": [l.point.l1, l.point.l2],
                "margin": l.point.margin,
                "radius": l.radius,
                "largest_radius": l.largest_radius,
                "approach": l.approach,
                "path_vertices": l.path.len(),
                "permutation": l.permutation.map(|p| p + 1),
                "swapped": l.swapped,
                "forced_steps": l.forced_steps,
                "steps": l.steps,
                "visible_radius": l.visible_radius,
                "warning": tiny_warning(l),
            }),
            Method::Cross(c) => json!({
                "kind": "cross",
                "direction_rad": c.direction,
                "crossing": c.crossing,
                "turn": c.turn,
                "overshoot": c.overshoot,
                "turn_time": c.turn_time,
                "duration": c.duration,
                "params": {"mass": c.params.mass, "gravity": c.params.gravity,
                           "friction": c.params.friction, "kp": c.params.kp, "kd": c.params.kd},
                "end_mode": c.end_mode,
                "end_joint_error": c.end_joint_error,
                "end_speed": c.end_speed,
                "candidates": c.candidates,
                "successes": c.successes,
            }),
        };
        json::print(&json!({
            "planned": true,
            "numbering": "1-based: modes, solutions and permutation entries count from 1",
            "design": json::design(design),
            "start": start,
            "from": from,
            "to": to,
            "method": method,
            "loop_refusal": planned.loop_refusal.as_ref().map(|e| e.to_string()),
            "scene": a.out.as_ref().map(|p| p.display().to_string()),
            "elapsed_ms": elapsed,
        }));
        return Ok(());
    }
    crate::outln!(
        "plan {am_from} -> {am_to} at ({}, {}) ({elapsed:.1} ms)",
        a.l1,
        a.l2
    );
    if let Some(e) = &planned.loop_refusal {
        crate::outln!("no loop: {e}");
    }
    match &planned.method {
        Method::Loop(l) => {
            let name = plan::point_name(l.point.kind);
            crate::outln!("encircle {name} without crossing a singularity:");
            crate::outln!(
                "  circle around ({:.6}, {:.6}), radius {:.4e} m (largest found with every sample in R4, searching up to 0.4 x the design size: {:.4e} m; margin {:.4})",
                l.point.l1,
                l.point.l2,
                l.radius,
                l.largest_radius,
                l.point.margin
            );
            crate::outln!(
                "  approach: {} ({} vertices), then the circle ({} vertices), back the same way",
                if l.approach.len() == 2 {
                    "straight"
                } else {
                    "searched inside R4"
                },
                l.approach.len(),
                l.circle_vertices
            );
            let perm: Vec<usize> = l.permutation.iter().map(|p| p + 1).collect();
            crate::outln!(
                "verified by the tracker: permutation {perm:?} (solution i ends as solution p_i), {am_from} <-> {am_to} swapped, {} steps, {} forced",
                l.steps,
                l.forced_steps
            );
            if let Some(w) = tiny_warning(l) {
                crate::outln!("warning: {w}");
            }
        }
        Method::Cross(c) => {
            crate::outln!(
                "cross the singularity curve (a PD reference reflected at it, paper Fig. 8):"
            );
            crate::outln!(
                "  towards {:.1} deg: meets the curve at ({:.4}, {:.4}), turns {:.3} m beyond at t = {:.2} s, back at the start at t = {:.2} s",
                c.direction.to_degrees(),
                c.crossing[0],
                c.crossing[1],
                c.overshoot,
                c.turn_time,
                2.0 * c.turn_time
            );
            crate::outln!(
                "  kp {} N/m, kd {} N s/m, friction {}, gravity {}; {} s simulated",
                c.params.kp,
                c.params.kd,
                c.params.friction,
                c.params.gravity,
                c.duration
            );
            crate::outln!(
                "verified by simulation: ends in {} (speed {:.1e} m/s, joints {:.4} m from the start: the PD steady-state error); {} of {} candidates worked",
                plan::mode_name(c.end_mode),
                c.end_speed,
                c.end_joint_error,
                c.successes,
                c.candidates
            );
        }
    }
    if let Some(path) = &a.out {
        let check = match (&planned.method, &a.loop_csv) {
            (Method::Loop(_), Some(csv)) => format!("`rprpr track --loop {}`", csv.display()),
            (Method::Loop(_), None) => "`rprpr track --loop` (with --loop-csv)".to_string(),
            (Method::Cross(_), _) => format!("`rprpr simulate {}`", path.display()),
        };
        crate::outln!(
            "scene written to {}: record it with `rprpr record {} --out plan.gif`, confirm with {check}",
            path.display(),
            path.display()
        );
    }
    Ok(())
}
