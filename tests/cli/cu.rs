//! `gonio cu`: the real binary on files written by the tests, its output
//! checked against the library's tables and the RCR 0 closed form.

use std::path::{Path, PathBuf};

use gonio::rating::cu::{STANDARD_COLUMNS, cu_table};
use serde_json::Value;

use crate::support::{Run, run};

/// Runs `gonio ARGS` (the tests pass absolute paths).
fn gonio(args: &[&str]) -> Run {
    run(Path::new(env!("CARGO_MANIFEST_DIR")), args)
}

/// An isotropic light (half up, half down) as IES and a Lambertian
/// downlight as LDT, written into `dir`.
fn files(dir: &Path) -> (PathBuf, PathBuf) {
    let iso = dir.join("isotropic.ies");
    gonio::write(
        &iso,
        &gonio::synth::isotropic(1000.0, 5.0).unwrap(),
        &Default::default(),
    )
    .unwrap();
    let lam = dir.join("lambertian.ldt");
    gonio::write(
        &lam,
        &gonio::synth::lambertian(2000.0, 5.0).unwrap(),
        &Default::default(),
    )
    .unwrap();
    (iso, lam)
}

fn s(p: &Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

#[test]
fn text_is_the_data_sheet_layout() {
    let dir = tempfile::tempdir().unwrap();
    let (iso, _) = files(dir.path());
    let r = gonio(&["cu", s(&iso)]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    let lines: Vec<&str> = r.stdout.lines().collect();
    assert!(lines[0].ends_with("isotropic.ies"), "{}", lines[0]);
    assert!(
        lines[1].contains("% of lamp lumens") && lines[1].contains("20 %"),
        "{}",
        lines[1]
    );
    let rcc: Vec<&str> = lines[2].split_whitespace().collect();
    assert_eq!(rcc, ["ρcc", "80", "70", "50", "30", "10", "0"]);
    let rw: Vec<&str> = lines[3].split_whitespace().skip(1).collect();
    let want_rw: Vec<String> = STANDARD_COLUMNS
        .iter()
        .map(|c| format!("{}", (100.0 * c.wall).round()))
        .collect();
    assert_eq!(rw, want_rw);
    assert_eq!(lines[4], "RCR");
    let rows = &lines[5..];
    assert_eq!(rows.len(), 11);
    let table = cu_table(&gonio::read(&iso).unwrap()).unwrap();
    for (line, row) in rows.iter().zip(&table.rows) {
        let cells: Vec<i64> = line
            .split_whitespace()
            .map(|v| v.parse().unwrap())
            .collect();
        assert_eq!(cells[0] as f64, row.rcr);
        assert_eq!(cells[1..], row.percent[..], "RCR {}", row.rcr);
    }
    // RCR 0: (D + ρcc·U)/(1 − 0.2ρcc) with D = U = ½: 107 at ρcc 80, 50 at 0.
    let first: Vec<&str> = rows[0].split_whitespace().collect();
    assert_eq!(first[1], "107");
    assert_eq!(first[18], "50");
}

#[test]
fn csv_and_json_carry_every_file() {
    let dir = tempfile::tempdir().unwrap();
    let (iso, lam) = files(dir.path());
    let r = gonio(&["cu", s(&iso), s(&lam), "--format", "csv"]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    let lines: Vec<&str> = r.stdout.lines().collect();
    let head: Vec<&str> = lines[0].split(',').collect();
    assert_eq!(head.len(), 20);
    assert_eq!(head[..3], ["file", "rcr", "80/70"]);
    assert_eq!(head[19], "0/0");
    assert_eq!(lines.len(), 1 + 22);
    let lam_table = cu_table(&gonio::read(&lam).unwrap()).unwrap();
    for (line, row) in lines[12..].iter().zip(&lam_table.rows) {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f[0], s(&lam));
        assert_eq!(f[1].parse::<f64>().unwrap(), row.rcr);
        let cells: Vec<i64> = f[2..].iter().map(|v| v.parse().unwrap()).collect();
        assert_eq!(cells, row.percent);
    }

    let r = gonio(&["cu", s(&iso), s(&lam), "--format", "json"]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    let v: Value = serde_json::from_str(&r.stdout).unwrap();
    let records = v.as_array().unwrap();
    assert_eq!(records.len(), 2);
    assert_eq!(records[1]["file"], s(&lam));
    assert_eq!(records[1]["fluxes"]["reference"], "lamp");
    let rows = records[1]["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 11);
    for (row, want) in rows.iter().zip(&lam_table.rows) {
        let exact: Vec<f64> = row["percent_exact"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        // JSON keeps f64 to the last digit or so.
        for (x, y) in exact.iter().zip(&want.percent_exact) {
            assert!((x - y).abs() < 1e-9, "{x} vs {y}");
        }
        let dr = row["direct_ratio"].as_f64().unwrap();
        assert!((dr - want.direct_ratio).abs() < 1e-12, "{dr}");
    }
    // The Lambertian downlight with all its light down: 0/0 at RCR 0 is 100 %.
    assert_eq!(rows[0]["percent"][17], 100);
}

#[test]
fn options_change_rows_and_floor() {
    let dir = tempfile::tempdir().unwrap();
    let (iso, _) = files(dir.path());
    let r = gonio(&[
        "cu",
        s(&iso),
        "--rcr-step",
        "0.5",
        "--floor",
        "10",
        "--format",
        "json",
    ]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    let v: Value = serde_json::from_str(&r.stdout).unwrap();
    let t = &v[0];
    assert_eq!(t["rows"].as_array().unwrap().len(), 21);
    assert_eq!(t["rows"][1]["rcr"].as_f64(), Some(0.5));
    assert_eq!(t["floor_cavity_reflectance"].as_f64(), Some(0.1));
    // RCR 0, 80/70: (0.5 + 0.4)/(1 − 0.08) = 97.8 %.
    let x = t["rows"][0]["percent_exact"][0].as_f64().unwrap();
    assert!((x - 90.0 / 0.92).abs() < 1e-9, "{x}");
    // A step of 0.1 prints its RCRs as written: 0.3, not 0.30000000000000004.
    let r = gonio(&["cu", s(&iso), "--rcr-step", "0.1", "--format", "csv"]);
    let rcrs: Vec<String> = r
        .stdout
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap().to_string())
        .collect();
    assert_eq!(rcrs.len(), 101);
    assert_eq!(rcrs[3], "0.3");
    assert_eq!(rcrs[100], "10");
    let bad = gonio(&["cu", s(&iso), "--floor", "100"]);
    assert_ne!(bad.code, Some(0));
    assert!(bad.stderr.starts_with("error:"), "{}", bad.stderr);
}

#[test]
fn a_refused_file_is_named_and_the_rest_printed() {
    let dir = tempfile::tempdir().unwrap();
    let (iso, _) = files(dir.path());
    let missing = dir.path().join("missing.ies");
    let r = gonio(&["cu", s(&iso), s(&missing), "--format", "csv"]);
    assert_eq!(r.code, Some(1));
    assert_eq!(r.stdout.lines().count(), 1 + 11, "{}", r.stdout);
    let first = r.stderr.lines().next().unwrap_or("");
    assert!(first.starts_with("error:"), "{first}");
    assert!(first.contains("missing.ies"), "{first}");
}
