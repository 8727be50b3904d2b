//! JSON shapes of the command line's output.

use crate::model::{Design, Solution};
use num_complex::Complex64;
use serde_json::{Value, json};

/// A number for output, with negative zero printed as zero.
pub fn num(v: f64) -> Value {
    json!(if v == 0.0 { 0.0 } else { v })
}

/// A complex number as `[re, im]`.
pub fn complex(z: Complex64) -> Value {
    json!([num(z.re), num(z.im)])
}

/// `{"a1": .., "a2": .., "b1": .., "b2": ..}`.
pub fn design(d: &Design) -> Value {
    json!({"a1": num(d.a1), "a2": num(d.a2), "b1": num(d.b1), "b2": num(d.b2)})
}

/// `{"y": [re, im], "phi": [re, im], "real": bool}`.
pub fn solution(s: &Solution) -> Value {
    json!({"y": complex(s.y), "phi": complex(s.phi), "real": s.real})
}

/// The six solutions as an array.
pub fn solutions(s: &[Solution; 6]) -> Value {
    Value::Array(s.iter().map(solution).collect())
}

/// The JSON document of one forward-kinematics solve (`fk --json`, each line of `fk --batch`):
/// `{"design", "l1", "l2", "solutions", "real_count"}`.
pub fn fk(design: &Design, l1: f64, l2: f64) -> Value {
    let r = crate::model::fk::solve(design, l1, l2);
    json!({
        "design": self::design(design),
        "l1": num(l1),
        "l2": num(l2),
        "solutions": solutions(&r.solutions),
        "real_count": r.real_count,
    })
}

/// Prints one JSON document on stdout (a write failure is reported when the program ends).
pub fn print(v: &Value) {
    crate::outln!(
        "{}",
        serde_json::to_string_pretty(v).unwrap_or_else(|_| "null".into())
    );
}
