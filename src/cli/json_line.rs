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

/// The shortest decimals of the magnitudes one document has formatted: its 24 numbers of
/// solutions come in partner pairs `(y, phi)`, `(-y, -phi)` and conjugate pairs, so they have
/// about eight distinct magnitudes. Each is formatted once, then copied. Kept from document to
/// document (only `count` is reset), so that its table is not cleared each time.
#[derive(Debug)]
struct Magnitudes {
    /// `|v|.to_bits()` of each magnitude formatted.
    bits: [u64; 24],
    /// Its decimal, padded: copied whole (one fixed-size move), then cut to its length.
    digits: [[u8; MAGNITUDE_BYTES]; 24],
    len: [u8; 24],
    count: usize,
}

/// Room for the longest shortest decimal of a positive `f64` (`2.2250738585072014e-308` has
/// 23 bytes).
const MAGNITUDE_BYTES: usize = 32;

impl Default for Magnitudes {
    fn default() -> Self {
        Magnitudes {
            bits: [0; 24],
            digits: [[0; MAGNITUDE_BYTES]; 24],
            len: [0; 24],
            count: 0,
        }
    }
}

impl Magnitudes {
    /// [`number`], with the digits of a magnitude seen before copied instead of formatted.
    #[inline]
    fn number(&mut self, out: &mut Vec<u8>, v: f64) {
        if !v.is_finite() || v == 0.0 {
            return number(out, v);
        }
        if v < 0.0 {
            out.push(b'-');
        }
        let key = v.abs().to_bits();
        if let Some(k) = self.bits[..self.count].iter().position(|&b| b == key) {
            let end = out.len() + usize::from(self.len[k]);
            out.extend_from_slice(&self.digits[k]);
            out.truncate(end);
            return;
        }
        let mut buffer = zmij::Buffer::new();
        let text = buffer.format_finite(v.abs()).as_bytes();
        // Into the output from zmij's buffer, not from the table just written: reading those
        // bytes back in wider blocks than they were stored in stalls the store forwarding.
        out.extend_from_slice(text);
        if self.count < self.bits.len() {
            let k = self.count;
            self.digits[k][..text.len()].copy_from_slice(text);
            (self.bits[k], self.len[k], self.count) = (key, text.len() as u8, k + 1);
        }
    }

    /// `[re,im]`.
    fn complex(&mut self, out: &mut Vec<u8>, z: Complex64) {
        out.push(b'[');
        self.number(out, z.re);
        out.push(b',');
        self.number(out, z.im);
        out.push(b']');
    }
}

/// Appends the compact JSON document of one solve (no newline):
/// `{"design":{..},"l1":..,"l2":..,"solutions":[..],"real_count":n}` (the batch keeps its
/// design prefix with [`write_fk_with`]).
#[cfg(test)]
pub fn write_fk(out: &mut Vec<u8>, design: &Design, r: &ForwardKinematics) {
    write_fk_with(out, &mut FkWriter::default(), design, r);
}

/// The start of a document up to the value of `l1`, `{"design":{..},"l1":`, for the design
/// last asked for: a run of requests with one design (the usual batch) formats it once.
#[derive(Debug, Default)]
struct DesignPrefix {
    /// The design's bits, where `bytes` holds its prefix.
    design: Option<[u64; 4]>,
    bytes: Vec<u8>,
}

impl DesignPrefix {
    /// The prefix of `design`, formatted unless it is the last one's.
    fn of(&mut self, design: &Design) -> &[u8] {
        let key = design.to_array().map(f64::to_bits);
        if self.design != Some(key) {
            self.bytes.clear();
            write_design(&mut self.bytes, design);
            self.design = Some(key);
        }
        &self.bytes
    }
}

/// `{"design":{"a1":..,"a2":..,"b1":..,"b2":..},"l1":`.
fn write_design(out: &mut Vec<u8>, design: &Design) {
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
}

/// What [`write_fk_with`] keeps from one document to the next: the last design's prefix, and
/// the table of a document's magnitudes.
#[derive(Debug, Default)]
pub struct FkWriter {
    prefix: DesignPrefix,
    magnitudes: Magnitudes,
}

/// [`write_fk`] with the design's part and the table of magnitudes kept in `writer`.
pub fn write_fk_with(
    out: &mut Vec<u8>,
    writer: &mut FkWriter,
    design: &Design,
    r: &ForwardKinematics,
) {
    out.extend_from_slice(writer.prefix.of(design));
    number(out, r.l1);
    out.extend_from_slice(b",\"l2\":");
    number(out, r.l2);
    out.extend_from_slice(b",\"solutions\":[");
    let magnitudes = &mut writer.magnitudes;
    magnitudes.count = 0;
    for (k, s) in r.solutions.iter().enumerate() {
        if k > 0 {
            out.push(b',');
        }
        out.extend_from_slice(b"{\"y\":");
        magnitudes.complex(out, s.y);
        out.extend_from_slice(b",\"phi\":");
        magnitudes.complex(out, s.phi);
        out.extend_from_slice(if s.real {
            b",\"real\":true}"
        } else {
            b",\"real\":false}"
        });
    }
    out.extend_from_slice(b"],\"real_count\":");
    if r.real_count < 10 {
        out.extend_from_slice(&[b'0' + r.real_count, b'}']);
    } else {
        // Writing into a Vec cannot fail.
        let _ = write!(out, "{}}}", r.real_count);
    }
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

    /// One writer kept across requests whose designs change (and change back, and differ only
    /// in the sign of a zero), and whose magnitudes change, writes what fresh documents do.
    #[test]
    fn kept_writer_writes_the_same_bytes() {
        let designs = [
            Design::default(),
            Design::default(),
            Design::new(0.3, -0.5, 0.7, 0.4).unwrap(),
            Design::new(0.0, -0.5, 0.7, 0.4).unwrap(),
            Design::new(-0.0, -0.5, 0.7, 0.4).unwrap(),
            Design::default(),
        ];
        let mut writer = FkWriter::default();
        for (k, d) in designs.iter().cycle().take(40).enumerate() {
            let r = fk::solve(d, 0.5 + 0.05 * k as f64, 0.6);
            let (mut kept, mut fresh) = (Vec::new(), Vec::new());
            write_fk_with(&mut kept, &mut writer, d, &r);
            write_fk(&mut fresh, d, &r);
            assert_eq!(
                String::from_utf8(kept).unwrap(),
                String::from_utf8(fresh).unwrap()
            );
        }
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
