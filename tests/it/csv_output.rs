//! `--csv` of `fk`, `fk --batch`, `track`, `simulate`, `singular` and `field`, read back with
//! an independent CSV parser (the `csv` crate): the header, the original equations' residuals
//! at the written numbers, and exact agreement with the `--json` output of the same command.

use crate::common;

use common::PAPER;
use num_complex::Complex64;
use rprpr::model::{Design, ik};
use serde_json::Value;
use std::collections::HashMap;

/// A CSV table: its header and records, each record as a map from column to text.
struct Table {
    header: Vec<String>,
    rows: Vec<HashMap<String, String>>,
}

impl Table {
    fn parse(bytes: &[u8]) -> Table {
        let mut reader = csv::Reader::from_reader(bytes);
        let header: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
        let rows = reader
            .records()
            .map(|r| {
                let r = r.expect("a well-formed CSV record");
                assert_eq!(r.len(), header.len(), "a record as long as the header");
                header
                    .iter()
                    .cloned()
                    .zip(r.iter().map(String::from))
                    .collect()
            })
            .collect();
        Table { header, rows }
    }
}

/// The number in column `c` of `row`, checked to be written as the shortest decimal that
/// reads back to it (so nothing was lost in writing it).
fn f(row: &HashMap<String, String>, c: &str) -> f64 {
    let v: f64 = row[c]
        .parse()
        .unwrap_or_else(|_| panic!("{c} = '{}' is not a number", row[c]));
    let shortest = format!("{v:?}");
    let integer = format!("{v:?}").strip_suffix(".0").map(String::from);
    assert!(
        row[c] == shortest || Some(&row[c]) == integer.as_ref(),
        "{c} = '{}' is not the shortest round-trip form '{shortest}'",
        row[c]
    );
    v
}

/// The same number as JSON wrote, to the bit (serde_json reads decimals exactly with its
/// `float_roundtrip` feature, which rprpr turns on).
fn same(csv: f64, json: f64) -> bool {
    csv.to_bits() == json.to_bits()
}

use common::succeeds as ok;

fn json(args: &[&str]) -> Value {
    serde_json::from_slice(&ok(args)).unwrap()
}

/// A JSON number, or a complex `[re, im]`'s part `k`.
fn n(v: &Value) -> f64 {
    v.as_f64().unwrap()
}

/// Checks the six solution records against `fk --json`'s solutions, bit for bit, and the
/// length equations at the written numbers.
fn check_solutions(rows: &[&HashMap<String, String>], solutions: &Value, design: &Design) {
    assert_eq!(rows.len(), 6);
    for (k, row) in rows.iter().enumerate() {
        let s = &solutions[k];
        assert_eq!(f(row, "solution"), (k + 1) as f64);
        assert_eq!(row["real"], if s["real"] == true { "1" } else { "0" });
        for (column, value) in [
            ("y_re", &s["y"][0]),
            ("y_im", &s["y"][1]),
            ("phi_re", &s["phi"][0]),
            ("phi_im", &s["phi"][1]),
        ] {
            assert!(same(f(row, column), n(value)), "{column}: {row:?} {s}");
        }
        let y = Complex64::new(f(row, "y_re"), f(row, "y_im"));
        let phi = Complex64::new(f(row, "phi_re"), f(row, "phi_im"));
        let [r1, r2] = ik::relative_residuals(design, f(row, "l1"), f(row, "l2"), y, phi);
        assert!(r1.max(r2) < 1e-12, "residuals {r1:e} {r2:e} at {row:?}");
    }
}

#[test]
fn fk_csv_is_the_json_solutions_as_records() {
    let t = Table::parse(&ok(&["fk", "--l1", "0.9", "--l2", "0.5", "--csv"]));
    assert_eq!(
        t.header,
        [
            "a1", "a2", "b1", "b2", "l1", "l2", "solution", "real", "y_re", "y_im", "phi_re",
            "phi_im"
        ]
    );
    for row in &t.rows {
        assert_eq!(
            [f(row, "a1"), f(row, "a2"), f(row, "b1"), f(row, "b2")],
            PAPER.to_array()
        );
        assert_eq!((f(row, "l1"), f(row, "l2")), (0.9, 0.5));
    }
    let v = json(&["fk", "--l1", "0.9", "--l2", "0.5", "--json"]);
    check_solutions(&t.rows.iter().collect::<Vec<_>>(), &v["solutions"], &PAPER);
    common::fails_with(
        &["fk", "--l1", "0.9", "--l2", "0.5", "--csv", "--json"],
        "--json",
    );
}

#[test]
fn fk_batch_csv_answers_every_good_line_and_reports_every_bad_one() {
    let input = concat!(
        "{\"l1\": 0.9, \"l2\": 0.5}\n",
        "not json\n",
        "{\"design\": [-1, -0.2, 0.6, 0.5], \"l1\": 1.5, \"l2\": 0.3}\n",
        "{\"l1\": -1, \"l2\": 0.5}\n",
    );
    let run = |extra: &[&str]| {
        let mut c = std::process::Command::new(env!("CARGO_BIN_EXE_rprpr"));
        c.args(["fk", "--batch"]).args(extra);
        c.stdin(std::process::Stdio::piped())
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped());
        let mut child = c.spawn().unwrap();
        use std::io::Write;
        child
            .stdin
            .take()
            .unwrap()
            .write_all(input.as_bytes())
            .unwrap();
        child.wait_with_output().unwrap()
    };
    let out = run(&["--csv"]);
    assert_eq!(out.status.code(), Some(1), "bad lines make the status 1");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("line 2: not a valid request"), "{stderr}");
    assert!(stderr.contains("line 4: "), "{stderr}");
    assert!(stderr.contains("2 of 4 input lines were bad"), "{stderr}");
    let t = Table::parse(&out.stdout);
    assert_eq!(t.header[0], "line");
    assert_eq!(
        t.rows.len(),
        12,
        "six records for each of the two good lines"
    );
    let answers: Vec<Value> = run(&[])
        .stdout
        .split(|&b| b == b'\n')
        .filter(|l| !l.is_empty())
        .map(|l| serde_json::from_slice(l).unwrap())
        .collect();
    for line in [1usize, 3] {
        let rows: Vec<_> = t
            .rows
            .iter()
            .filter(|r| r["line"] == line.to_string())
            .collect();
        let v = &answers[line - 1];
        let d = &v["design"];
        let design = Design::new(n(&d["a1"]), n(&d["a2"]), n(&d["b1"]), n(&d["b2"])).unwrap();
        assert_eq!(f(rows[0], "a1"), design.a1);
        check_solutions(&rows, &v["solutions"], &design);
    }
}

#[test]
fn track_csv_follows_every_solution_round_the_loop() {
    let args = ["track", "--loop", "examples/loop_u.csv"];
    let t = Table::parse(&ok(&[&args[..], &["--csv"]].concat()));
    assert_eq!(t.header[..3], ["step", "l1", "l2"]);
    let v = json(&[&args[..], &["--json"]].concat());
    let vertices = v["vertices"].as_u64().unwrap() as usize;
    assert_eq!(
        t.rows.len(),
        6 * (vertices + 1),
        "six records per step, back to the start"
    );
    let step = |k: usize| -> Vec<_> {
        t.rows
            .iter()
            .filter(|r| r["step"] == k.to_string())
            .collect()
    };
    check_solutions(&step(0), &v["start"], &PAPER);
    // The last step is the first vertex again: each branch ends as the solution the
    // permutation (numbered from 1) names, and as `end` says, bit for bit.
    let last = step(vertices);
    assert_eq!(
        (f(last[0], "l1"), f(last[0], "l2")),
        (f(step(0)[0], "l1"), f(step(0)[0], "l2"))
    );
    check_solutions(&last, &v["end"], &PAPER);
    let p: Vec<usize> = serde_json::from_value(v["permutation"].clone()).unwrap();
    assert_eq!(
        p,
        [4, 2, 3, 1, 6, 5],
        "loop u swaps AM1 and AM4 and the complex pair"
    );
    for (i, row) in last.iter().enumerate() {
        let ends_as = &step(0)[p[i] - 1];
        for c in ["y_re", "y_im", "phi_re", "phi_im"] {
            assert!(
                (f(row, c) - f(ends_as, c)).abs() < 1e-12,
                "{c} of branch {}",
                i + 1
            );
        }
    }
    // Every vertex of the file, in order, between the two.
    let text = std::fs::read_to_string("examples/loop_u.csv").unwrap();
    let file: Vec<[f64; 2]> = text
        .lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let (a, b) = l.split_once(',').unwrap();
            [a.trim().parse().unwrap(), b.trim().parse().unwrap()]
        })
        .collect();
    for (k, vertex) in file.iter().take(vertices).enumerate() {
        let rows = step(k);
        assert_eq!([f(rows[0], "l1"), f(rows[0], "l2")], *vertex);
        for row in rows {
            let y = Complex64::new(f(row, "y_re"), f(row, "y_im"));
            let phi = Complex64::new(f(row, "phi_re"), f(row, "phi_im"));
            let [r1, r2] = ik::relative_residuals(&PAPER, vertex[0], vertex[1], y, phi);
            assert!(r1.max(r2) < 1e-12, "step {k}: {r1:e} {r2:e}");
        }
    }
}

#[test]
fn simulate_csv_holds_the_json_samples_exactly() {
    let args = ["simulate", "--preset", "singular-transition"];
    let t = Table::parse(&ok(&[&args[..], &["--csv"]].concat()));
    let columns = [
        "t", "y", "phi", "y_dot", "phi_dot", "l1", "l2", "l1_ref", "l2_ref",
    ];
    assert_eq!(t.header, columns);
    let v = json(&[&args[..], &["--json"]].concat());
    let samples = v["samples"].as_array().unwrap();
    assert_eq!(t.rows.len(), samples.len());
    assert_eq!(t.rows.len(), 301);
    let d: [f64; 4] = serde_json::from_value(v["params"]["design"].clone()).unwrap();
    let design = Design::new(d[0], d[1], d[2], d[3]).unwrap();
    for (row, s) in t.rows.iter().zip(samples) {
        for c in columns {
            assert!(same(f(row, c), n(&s[c])), "{c} at t = {}", row["t"]);
        }
        // The lengths are those of the pose (the inverse kinematics at the written numbers).
        let (l1, l2) = ik::inverse(&design, f(row, "y"), f(row, "phi"));
        assert!((l1 - f(row, "l1")).abs() < 1e-12 && (l2 - f(row, "l2")).abs() < 1e-12);
    }
}

#[test]
fn singular_csv_gives_the_points_and_the_curves() {
    let t = Table::parse(&ok(&["singular", "--csv"]));
    assert_eq!(t.header, ["point", "l1", "l2", "enclosable", "margin"]);
    let v = json(&["singular", "--json"]);
    for (row, key) in t.rows.iter().zip(["lambda_0", "lambda_pi"]) {
        assert_eq!(row["point"], key);
        for c in ["l1", "l2", "margin"] {
            assert!(same(f(row, c), n(&v[key][c])), "{key} {c}");
        }
        assert_eq!(row["enclosable"] == "1", v[key]["enclosable"] == true);
    }

    let t = Table::parse(&ok(&["singular", "--curves", "360", "--csv"]));
    assert_eq!(t.header, ["curve", "point", "phi", "y", "l1", "l2"]);
    let v = json(&["singular", "--curves", "360", "--json"]);
    let flat = |key: &str| -> Vec<[f64; 2]> {
        v[key]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(|c| c.as_array().unwrap().iter().map(|p| [n(&p[0]), n(&p[1])]))
            .collect()
    };
    let (task, joint) = (flat("task_curves"), flat("joint_curves"));
    assert_eq!(t.rows.len(), task.len());
    assert!(t.rows.len() > 300);
    for ((row, tp), jp) in t.rows.iter().zip(&task).zip(&joint) {
        let (phi, y) = (f(row, "phi"), f(row, "y"));
        assert!(same(phi, tp[0]) && same(y, tp[1]), "{row:?} {tp:?}");
        let (l1, l2) = (f(row, "l1"), f(row, "l2"));
        assert!(same(l1, jp[0]) && same(l2, jp[1]), "{row:?} {jp:?}");
        // On det J = 0, and mapped to its joint point by the inverse kinematics.
        let det = ik::jacobian_det_numerator(&PAPER, y, phi);
        assert!(det.abs() < 1e-12, "l1 l2 det J = {det:e} at {row:?}");
        assert_eq!(ik::inverse(&PAPER, y, phi), (l1, l2));
    }
    let curves: std::collections::BTreeSet<&str> =
        t.rows.iter().map(|r| r["curve"].as_str()).collect();
    assert_eq!(curves.len(), v["task_curves"].as_array().unwrap().len());
}

#[test]
fn field_csv_is_the_histogram() {
    let args = ["field", "--view", "0,2,0,2", "--size", "200x100"];
    let t = Table::parse(&ok(&[&args[..], &["--csv"]].concat()));
    assert_eq!(t.header, ["real_solutions", "pixels", "share"]);
    let v = json(&[&args[..], &["--json"]].concat());
    let histogram = v["real_count_histogram"].as_object().unwrap();
    assert_eq!(t.rows.len(), histogram.len());
    let mut total = 0.0;
    for row in &t.rows {
        let pixels = f(row, "pixels");
        assert_eq!(pixels, n(&histogram[&row["real_solutions"]]));
        assert_eq!(f(row, "share"), pixels / 20000.0);
        total += pixels;
    }
    assert_eq!(total, 20000.0);
}
