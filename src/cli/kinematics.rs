//! `rprpr fk`, `rprpr ik` and `rprpr singular`.

use super::{CliError, CliResult, batch, csv, json};
use crate::model::{Design, fk, ik, limits, singular};
use clap::Args;
use serde_json::{Value, json};

/// Arguments of `rprpr fk`.
#[derive(Debug, Args)]
pub struct FkArgs {
    /// Length of actuator 1, m.
    #[arg(long, required_unless_present = "batch", allow_hyphen_values = true)]
    l1: Option<f64>,
    /// Length of actuator 2, m.
    #[arg(long, required_unless_present = "batch", allow_hyphen_values = true)]
    l2: Option<f64>,
    /// Print one JSON document.
    #[arg(long, conflicts_with = "csv")]
    json: bool,
    /// Print a CSV table: the six solutions, one record each (docs/cli.md, "Data as CSV").
    #[arg(long)]
    csv: bool,
    /// Read JSON Lines `{"design": [a1, a2, b1, b2], "l1": .., "l2": ..}` on stdin and answer
    /// each with one line (the design is optional; --design is the default); with --csv, one
    /// table whose records start with the input line's number.
    #[arg(long, conflicts_with_all = ["l1", "l2"])]
    batch: bool,
}

/// Whether standard input is a regular file (`< requests.jsonl`), which a read never waits on.
fn stdin_is_a_file() -> bool {
    // A second handle to standard input (a file descriptor on Unix, a handle on Windows), as
    // a `File`, to ask for its metadata.
    #[cfg(unix)]
    let handle = {
        use std::os::fd::AsFd;
        std::io::stdin().as_fd().try_clone_to_owned()
    };
    #[cfg(windows)]
    let handle = {
        use std::os::windows::io::AsHandle;
        std::io::stdin().as_handle().try_clone_to_owned()
    };
    #[cfg(any(unix, windows))]
    return handle
        .map(std::fs::File::from)
        .and_then(|f| f.metadata())
        .is_ok_and(|m| m.is_file());
    #[cfg(not(any(unix, windows)))]
    false
}

/// `rprpr fk`.
pub fn fk(design: &Design, a: FkArgs) -> CliResult {
    if a.batch {
        let answers = if a.csv {
            batch::Answers::Csv
        } else {
            batch::Answers::JsonLines
        };
        let source = if stdin_is_a_file() {
            batch::Source::NeverWaits
        } else {
            batch::Source::MayWait
        };
        return batch::fk_lines(
            design,
            std::io::stdin().lock(),
            std::io::stdout().lock(),
            answers,
            source,
        );
    }
    let (Some(l1), Some(l2)) = (a.l1, a.l2) else {
        return Err(CliError("give both --l1 and --l2 (or --batch)".into()));
    };
    fk::check_lengths(design, l1, l2)?;
    if a.json {
        json::print(&json::fk(design, l1, l2));
        return Ok(());
    }
    if a.csv {
        csv::print(&(csv::fk_header(&[]) + &csv::fk_records(&[], design, l1, l2)));
        return Ok(());
    }
    let r = fk::solve(design, l1, l2);
    crate::outln!(
        "design a1={} a2={} b1={} b2={}   l1={l1} l2={l2}   real solutions: {}",
        design.a1,
        design.a2,
        design.b1,
        design.b2,
        r.real_count
    );
    crate::outln!("  #  real        y                              phi (rad)");
    for (i, s) in r.solutions.iter().enumerate() {
        crate::outln!(
            "  {}  {:<5}  {:>+.9} {:>+.9}j   {:>+.9} {:>+.9}j",
            i + 1,
            if s.real { "yes" } else { "no" },
            s.y.re,
            s.y.im,
            s.phi.re,
            s.phi.im
        );
    }
    if r.real_count == 0 {
        crate::outln!(
            "No real solution: outside R4 the robot cannot be assembled with these lengths."
        );
    }
    Ok(())
}

/// Arguments of `rprpr ik`.
#[derive(Debug, Args)]
pub struct IkArgs {
    /// Pivot position on the slider, m.
    #[arg(long, allow_hyphen_values = true)]
    y: f64,
    /// Platform angle, rad.
    #[arg(long, allow_hyphen_values = true)]
    phi: f64,
    /// Print one JSON document.
    #[arg(long)]
    json: bool,
}

/// `rprpr ik`.
pub fn ik(design: &Design, a: IkArgs) -> CliResult {
    for (name, v) in [("--y", a.y), ("--phi", a.phi)] {
        if !v.is_finite() {
            return Err(CliError(format!("{name} {v} is not a finite number")));
        }
    }
    limits::slider(design.scale()).check("--y", a.y)?;
    limits::ANGLE.check("--phi", a.phi)?;
    let (l1, l2) = ik::inverse(design, a.y, a.phi);
    let j = ik::jacobian(design, a.y, a.phi);
    let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
    if a.json {
        json::print(&json!({
            "l1": json::num(l1),
            "l2": json::num(l2),
            "jacobian": [[json::num(j[0][0]), json::num(j[0][1])], [json::num(j[1][0]), json::num(j[1][1])]],
            "det_jacobian": json::num(det),
        }));
    } else {
        crate::outln!("l1 = {l1:.12}\nl2 = {l2:.12}\ndet J = {det:.6e}");
    }
    Ok(())
}

/// Arguments of `rprpr singular`.
#[derive(Debug, Args)]
pub struct SingularArgs {
    /// Print one JSON document.
    #[arg(long, conflicts_with = "csv")]
    json: bool,
    /// Print a CSV table: the two quadruple points, or with --curves the curves' points
    /// (docs/cli.md, "Data as CSV").
    #[arg(long)]
    csv: bool,
    /// Also output the singularity curves, sampled at this many angles.
    #[arg(long, value_name = "SAMPLES")]
    curves: Option<usize>,
}

fn quadruple_json(q: &singular::QuadruplePoint) -> Value {
    json!({"l1": json::num(q.l1), "l2": json::num(q.l2), "enclosable": q.enclosable, "margin": json::num(q.margin)})
}

/// `rprpr singular`.
pub fn singular(design: &Design, a: SingularArgs) -> CliResult {
    let (l0, lpi) = (singular::lambda_0(design), singular::lambda_pi(design));
    if let Some(n) = a.curves
        && !(8..=1_000_000).contains(&n)
    {
        return Err(CliError(format!(
            "--curves {n}: give between 8 and 1000000 samples"
        )));
    }
    if a.csv {
        csv::print(&match a.curves {
            Some(n) => curves_csv(design, n),
            None => quadruples_csv(&l0, &lpi),
        });
        return Ok(());
    }
    if a.json {
        let mut doc = json!({"lambda_0": quadruple_json(&l0), "lambda_pi": quadruple_json(&lpi)});
        if let Some(n) = a.curves {
            let pts = |c: Vec<Vec<[f64; 2]>>| -> Value {
                c.into_iter()
                    .map(|line| {
                        line.into_iter()
                            .map(|[u, v]| json!([json::num(u), json::num(v)]))
                            .collect::<Value>()
                    })
                    .collect()
            };
            doc["joint_curves"] = pts(singular::joint_space_curves(design, n));
            doc["task_curves"] = pts(singular::task_space_curves(design, n));
        }
        json::print(&doc);
        return Ok(());
    }
    for (name, q) in [("lambda_0 ", l0), ("lambda_pi", lpi)] {
        crate::outln!(
            "{name} = ({:.6}, {:.6})  {}",
            q.l1,
            q.l2,
            if q.enclosable {
                "inside R4: a real loop can encircle it and change assembly mode"
            } else {
                "on the singularity curve: no real loop can encircle it"
            }
        );
    }
    Ok(())
}

/// `singular --csv`: `point,l1,l2,enclosable,margin`, one record per quadruple point.
fn quadruples_csv(l0: &singular::QuadruplePoint, lpi: &singular::QuadruplePoint) -> String {
    let mut table = csv::record(["point", "l1", "l2", "enclosable", "margin"]);
    for (name, q) in [("lambda_0", l0), ("lambda_pi", lpi)] {
        table += &csv::record([
            name.to_string(),
            csv::num(q.l1),
            csv::num(q.l2),
            csv::flag(q.enclosable).to_string(),
            csv::num(q.margin),
        ]);
    }
    table
}

/// `singular --curves N --csv`: `curve,point,phi,y,l1,l2`, one record per sample. The joint
/// curves are the task curves' images under the inverse kinematics, point for point, so each
/// record holds a pose on `det J = 0` and the joint point it maps to.
fn curves_csv(design: &Design, n: usize) -> String {
    let task = singular::task_space_curves(design, n);
    let joint = singular::joint_space_curves(design, n);
    let mut table = csv::record(["curve", "point", "phi", "y", "l1", "l2"]);
    for (c, (t, j)) in task.iter().zip(&joint).enumerate() {
        for (k, ([phi, y], [l1, l2])) in t.iter().zip(j).enumerate() {
            table += &csv::record([
                (c + 1).to_string(),
                (k + 1).to_string(),
                csv::num(*phi),
                csv::num(*y),
                csv::num(*l1),
                csv::num(*l2),
            ]);
        }
    }
    table
}
