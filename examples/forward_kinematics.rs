//! All six solutions of the forward kinematics at one joint point, with their residuals.
//!
//! `cargo run --release --example forward_kinematics`

use rprpr::model::{Design, fk, ik};

fn main() {
    let design = Design::new(0.4, -0.2, 0.6, 0.5).expect("a valid design");
    let (l1, l2) = (0.9, 0.5);
    let solved = fk::solve(&design, l1, l2);
    println!(
        "{} real assembly modes at (l1, l2) = ({l1}, {l2})",
        solved.real_count
    );
    for s in &solved.solutions {
        let [r1, r2] = ik::relative_residuals(&design, l1, l2, s.y, s.phi);
        println!(
            "y = {:.6}  phi = {:.6}  real: {:5}  residual {:.1e}",
            s.y,
            s.phi,
            s.real,
            r1.max(r2)
        );
    }
}
