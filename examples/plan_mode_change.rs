//! Plans mode changes on the paper's designs and times them (median of 7 runs each):
//! `cargo run --release --example plan_mode_change`.

use rprpr::model::Design;
use rprpr::plan::{self, Method, Via};

fn main() {
    let cases = [
        (
            "Fig. 7a, loop",
            rprpr::model::PAPER_DESIGN,
            [1.0, 0.45],
            1,
            4,
            Via::Any,
        ),
        (
            "Fig. 7a, crossing",
            rprpr::model::PAPER_DESIGN,
            [1.2, 0.5],
            1,
            2,
            Via::Any,
        ),
        (
            "Fig. 7b, loop",
            Design::new(-1.0, -0.2, 0.6, 0.5).unwrap(),
            [1.2, 0.5],
            2,
            3,
            Via::Any,
        ),
        (
            "Fig. 7d, crossing",
            Design::new(-0.18, -0.2, 0.6, 0.5).unwrap(),
            [1.2, 0.5],
            1,
            2,
            Via::Any,
        ),
        (
            "margin 0.02, loop",
            Design::new(-0.153, -0.2, 0.6, 0.5).unwrap(),
            [0.457, 0.69],
            1,
            4,
            Via::Encircle,
        ),
    ];
    for (label, design, start, from, to, via) in cases {
        let mut times = Vec::new();
        let mut outcome = String::new();
        for _ in 0..7 {
            let began = std::time::Instant::now();
            let result = plan::plan(&design, start, from, to, via);
            times.push(began.elapsed().as_secs_f64() * 1e3);
            outcome = match result {
                Ok(p) => match p.method {
                    Method::Loop(l) => format!(
                        "loop around {} (radius {:.2e} m, {} vertices, permutation {:?})",
                        plan::point_name(l.point.kind),
                        l.radius,
                        l.path.len(),
                        l.permutation
                    ),
                    Method::Cross(c) => format!(
                        "crossing, {:.0} deg, {:.3} m beyond the curve, ends in AM{} ({} of {} candidates)",
                        c.direction.to_degrees(),
                        c.overshoot,
                        c.end_mode,
                        c.successes,
                        c.candidates
                    ),
                },
                Err(e) => format!("refused: {e}"),
            };
        }
        times.sort_by(f64::total_cmp);
        println!(
            "{label}: AM{from} -> AM{to}: {outcome}; median {:.1} ms",
            times[3]
        );
    }
}
