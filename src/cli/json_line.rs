//! The forward-kinematics document of [`super::kinematics::fk_json`] written straight into a
//! byte buffer, for `fk --batch`: the same bytes as `serde_json::to_writer` of that document
//! (numbers by `zmij`, the formatter serde_json itself uses), without building a `Value`.

use crate::model::{Design, ForwardKinematics};
use num_complex::Complex64;
use std::io::Write;

/// A number as [`super::json::num`] prints it: zero (of either sign) as `0.0`, a non-finite
/// value as `null`, otherwise the shortest decimal that reads back to the same `f64`.
fn number(out: &mut Vec<u8>, v: f64) {
    if !v.is_finite() {
        out.extend_from_slice(b"null");
    } else if v == 0.0 {
        out.extend_from_slice(b"0.0");
    } else {
        out.extend_from_slice(zmij::Buffer::new().format_finite(v).as_bytes());
    }
}

/// `[re,im]`.
fn complex(out: &mut Vec<u8>, z: Complex64) {
    out.push(b'[');
    number(out, z.re);
    out.push(b',');
    number(out, z.im);
    out.push(b']');
}

/// Appends the compact JSON document of one solve (no newline):
/// `{"design":{..},"l1":..,"l2":..,"solutions":[..],"real_count":n}`.
pub fn write_fk(out: &mut Vec<u8>, design: &Design, r: &ForwardKinematics) {
    out.extend_from_slice(b"{\"design\":{");
    for (k, (name, v)) in [
        ("a1", design.a1),
        ("a2", design.a2),
        ("b1", design.b1),
        ("b2", design.b2),
    ]
    .into_iter()
    .enumerate()
    {
        if k > 0 {
            out.push(b',');
        }
        out.push(b'"');
        out.extend_from_slice(name.as_bytes());
        out.extend_from_slice(b"\":");
        number(out, v);
    }
    out.extend_from_slice(b"},\"l1\":");
    number(out, r.l1);
    out.extend_from_slice(b",\"l2\":");
    number(out, r.l2);
    out.extend_from_slice(b",\"solutions\":[");
    for (k, s) in r.solutions.iter().enumerate() {
        if k > 0 {
            out.push(b',');
        }
        out.extend_from_slice(b"{\"y\":");
        complex(out, s.y);
        out.extend_from_slice(b",\"phi\":");
        complex(out, s.phi);
        out.extend_from_slice(if s.real {
            b",\"real\":true}"
        } else {
            b",\"real\":false}"
        });
    }
    out.extend_from_slice(b"],\"real_count\":");
    // Writing into a Vec cannot fail.
    let _ = write!(out, "{}}}", r.real_count);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::fk;

    /// The bytes serde_json writes for the same document.
    fn reference(design: &Design, l1: f64, l2: f64) -> Vec<u8> {
        serde_json::to_vec(&super::super::json::fk(design, l1, l2)).unwrap()
    }

    #[test]
    fn same_bytes_as_serde_json() {
        let designs = [
            Design::default(),
            Design::new(0.3, -0.5, 0.7, 0.4).unwrap(),
            Design::new(-1.2, 0.0, 1e-3, 250.0).unwrap(),
            Design::new(0.4, 0.4 + 1e-6, 0.6, 0.5).unwrap(),
        ];
        let mut checked = 0;
        for d in &designs {
            let (q0, qpi) = (
                crate::model::singular::lambda_0(d),
                crate::model::singular::lambda_pi(d),
            );
            let mut points = vec![(0.0, 0.0), (q0.l1, q0.l2), (qpi.l1, qpi.l2), (1.0, 0.7)];
            for i in 0..40 {
                for j in 0..40 {
                    points.push((0.07 * i as f64 + 1e-7 * j as f64, 0.05 * j as f64 + 1e-9));
                }
            }
            for (l1, l2) in points {
                if fk::check_lengths(d, l1, l2).is_err() {
                    continue;
                }
                let mut got = Vec::new();
                write_fk(&mut got, d, &fk::solve(d, l1, l2));
                let want = reference(d, l1, l2);
                assert_eq!(
                    String::from_utf8_lossy(&got),
                    String::from_utf8_lossy(&want),
                    "at ({l1}, {l2}) with {d:?}"
                );
                checked += 1;
            }
        }
        assert!(checked > 6000, "{checked}");
    }

    #[test]
    fn signed_zero_and_non_finite_numbers() {
        for (v, want) in [
            (-0.0, "0.0"),
            (0.0, "0.0"),
            (f64::NAN, "null"),
            (f64::INFINITY, "null"),
            (1e-7, "1e-7"),
            (-2.5e300, "-2.5e+300"),
            (3.0, "3.0"),
        ] {
            let mut out = Vec::new();
            number(&mut out, v);
            assert_eq!(String::from_utf8(out).unwrap(), want);
            let reference = serde_json::to_string(&super::super::json::num(v)).unwrap();
            assert_eq!(reference, want, "serde_json prints {v} as {reference}");
        }
    }
}
