//! A 10^6-case stress run of the forward kinematics: random designs and lengths, points within
//! `1e-6` of the singularity curve and within `1e-5` of the quadruple points. Prints, for each
//! kind of point, the worst relative residual of the six solutions (paper eqs. 2-3, as
//! `ik::relative_residuals` measures it), how often the real flags disagree with the real count,
//! and the real counts found.
//!
//! `cargo run --release --example fk_stress [-- CASES [JSONL]]`: with `JSONL`, the cases are also
//! written there as `rprpr fk --batch` requests, one a line in the order solved, and the real
//! count this build found for each, one a line, in `JSONL.counts`, so that another build's
//! answers can be compared line by line.

use rprpr::model::stress::{Places, Rng};
use rprpr::model::{Design, fk, ik};
use std::io::Write;

/// Worst residual, real flags count and real count of one solve.
fn check(d: &Design, l1: f64, l2: f64) -> (f64, usize, u8) {
    let r = fk::solve(d, l1, l2);
    let worst = r
        .solutions
        .iter()
        .map(|s| {
            let [a, b] = ik::relative_residuals(d, l1, l2, s.y, s.phi);
            a.max(b)
        })
        .fold(0.0, f64::max);
    let flagged = r.solutions.iter().filter(|s| s.real).count();
    (worst, flagged, r.real_count)
}

#[derive(Default)]
struct Tally {
    cases: usize,
    worst: f64,
    worst_at: (f64, f64, [f64; 4]),
    flag_mismatch: usize,
    four: usize,
}

fn main() -> std::io::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let total: usize = args
        .first()
        .map(|a| a.parse().expect("CASES: a whole number"))
        .unwrap_or(1_000_000);
    let mut jsonl = args.get(1).map(|p| {
        let requests = std::fs::File::create(p).expect("JSONL: a writable path");
        let counts = std::fs::File::create(format!("{p}.counts")).expect("a writable path");
        (
            std::io::BufWriter::new(requests),
            std::io::BufWriter::new(counts),
        )
    });
    let mut rng = Rng(13);
    let names = ["random", "singularity curve", "lambda_0", "lambda_pi"];
    let mut tallies: [Tally; 4] = Default::default();
    let started = std::time::Instant::now();
    let mut done = 0;
    while done < total {
        let d = rng.design();
        // 100 points per design and kind: the curve is sampled once per design.
        let places = Places::of(&d, 4000);
        for (kind, t) in tallies.iter_mut().enumerate() {
            for _ in 0..100 {
                let Some((l1, l2)) = rng.joint_point(kind, &places, 1e-5) else {
                    continue;
                };
                if fk::check_lengths(&d, l1, l2).is_err() {
                    continue;
                }
                let (worst, flagged, count) = check(&d, l1, l2);
                t.cases += 1;
                // A NaN residual is the worst of all.
                if worst > t.worst || worst.is_nan() {
                    t.worst = worst;
                    t.worst_at = (l1, l2, d.to_array());
                }
                t.flag_mismatch += usize::from(flagged != count as usize);
                t.four += usize::from(count == 4);
                if let Some((requests, counts)) = jsonl.as_mut() {
                    let [a1, a2, b1, b2] = d.to_array();
                    writeln!(
                        requests,
                        "{{\"design\": [{a1:?}, {a2:?}, {b1:?}, {b2:?}], \"l1\": {l1:?}, \"l2\": {l2:?}}}"
                    )?;
                    writeln!(counts, "{count}")?;
                }
                done += 1;
            }
        }
    }
    for (name, t) in names.iter().zip(&tallies) {
        let (l1, l2, d) = t.worst_at;
        println!(
            "{name:>18}: {:>7} cases, worst residual {:.2e} (at l1={l1:?} l2={l2:?} design={d:?}), {} with four real, {} real-flag mismatches",
            t.cases, t.worst, t.four, t.flag_mismatch
        );
    }
    println!("{done} cases in {:.2} s", started.elapsed().as_secs_f64());
    if let Some((mut requests, mut counts)) = jsonl {
        requests.flush()?;
        counts.flush()?;
    }
    Ok(())
}
