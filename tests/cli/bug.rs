//! `gonio bug`: the BUG rating of files on the command line, in text, CSV
//! and JSON, checked against lights whose zones are known by construction.

use std::path::Path;

use gonio::Photometry;
use gonio::format::WriteOptions;
use gonio::rating::bug::{BugZone, bug_zones};
use gonio::synth::{HorizontalRange, Layout, from_fn};
use serde_json::Value;

use crate::support::{ok, run};

/// A light of `lumens` all in the back mid zone (C 182.5–357.5, γ 30–60),
/// nodes every 2.5°, its interpolant zero on the zone's edges.
fn back_mid(lumens: f64) -> Photometry {
    let layout = Layout::uniform(2.5, HorizontalRange::Full, 2.5).unwrap();
    let shape = |c: f64, g: f64| {
        if (185.0..=355.0).contains(&c) && (32.5..=57.5).contains(&g) {
            1.0
        } else {
            0.0
        }
    };
    let unit = from_fn(&layout, shape).unwrap();
    let k = lumens / bug_zones(&unit, 90.0).unwrap().lumens(BugZone::BM);
    from_fn(&layout, |c, g| k * shape(c, g)).unwrap()
}

fn write(dir: &Path, name: &str, p: &Photometry) {
    gonio::write(dir.join(name), p, &WriteOptions::default()).unwrap();
}

#[test]
fn text_csv_and_json_report_the_zones_and_the_rating() {
    let dir = tempfile::tempdir().unwrap();
    write(dir.path(), "bm.ies", &back_mid(3000.0));
    write(dir.path(), "bm.ldt", &back_mid(3000.0));

    let text = ok(dir.path(), &["bug", "bm.ies"]).stdout;
    assert!(text.contains("rating      B3 U0 G0"), "{text}");
    assert!(text.contains("B3 (BM)"), "{text}");
    let bm = text.lines().find(|l| l.starts_with("BM ")).expect(&text);
    assert!(bm.contains("3000.0") && bm.contains("100.00"), "{bm}");

    let csv = ok(dir.path(), &["bug", "bm.ies", "bm.ldt", "--format", "csv"]).stdout;
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 3, "{csv}");
    let header: Vec<&str> = lines[0].split(',').collect();
    assert_eq!(header[..5], ["file", "rating", "b", "u", "g"]);
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    for row in &lines[1..] {
        // The roadway column may be quoted with a comma: split after it.
        let f: Vec<&str> = row.split(',').collect();
        assert_eq!(f[col("rating")], "B3 U0 G0", "{row}");
        assert_eq!(f[col("b_set_by")], "BM", "{row}");
        let tail = &f[f.len() - 12..];
        let bm: f64 = tail[5].parse().unwrap();
        assert!((bm - 3000.0).abs() < 0.01, "{row}");
        let total: f64 = tail[10].parse().unwrap();
        assert!((total - 3000.0).abs() < 0.01, "{row}");
        assert_eq!(tail[11], "", "{row}");
    }

    let out = ok(dir.path(), &["bug", "bm.ies", "--format", "json"]).stdout;
    let v: Value = serde_json::from_str(&out).unwrap();
    let r = &v[0];
    assert_eq!(r["file"], "bm.ies");
    assert_eq!(r["rating"], "B3 U0 G0");
    assert!((r["bug"]["zones"]["BM"].as_f64().unwrap() - 3000.0).abs() < 1e-6);
    assert_eq!(r["bug"]["backlight"]["level"], 3);
    assert_eq!(r["bug"]["backlight"]["deciding"], serde_json::json!(["BM"]));
    assert_eq!(r["bug"]["street_side_c_deg"], 90.0);
    assert!(r["error"].is_null());
}

#[test]
fn the_street_side_and_the_glare_table_are_options() {
    let dir = tempfile::tempdir().unwrap();
    write(dir.path(), "bm.ies", &back_mid(3000.0));
    let out = ok(
        dir.path(),
        &["bug", "bm.ies", "--street-side", "270", "--format", "json"],
    )
    .stdout;
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v[0]["rating"], "B0 U0 G0");
    assert!((v[0]["bug"]["zones"]["FM"].as_f64().unwrap() - 3000.0).abs() < 1e-6);
    let out = ok(
        dir.path(),
        &[
            "bug",
            "bm.ies",
            "--glare-table",
            "symmetric",
            "--format",
            "json",
        ],
    )
    .stdout;
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v[0]["bug"]["glare_table"], "symmetric");
    // An isotropic source: B0 U3 G1, circular (type V).
    gonio::write(
        dir.path().join("iso.ies"),
        &gonio::synth::isotropic(1000.0, 5.0).unwrap(),
        &WriteOptions::default(),
    )
    .unwrap();
    let text = ok(dir.path(), &["bug", "iso.ies"]).stdout;
    assert!(text.contains("B0 U3 G1"), "{text}");
    assert!(text.contains("symmetric (types V, VS)"), "{text}");
}

#[test]
fn a_refused_file_is_reported_and_the_others_still_rated() {
    let dir = tempfile::tempdir().unwrap();
    write(dir.path(), "bm.ies", &back_mid(600.0));
    std::fs::write(dir.path().join("bad.ies"), "IESNA:LM-63-2002\nnot a file\n").unwrap();
    let r = run(dir.path(), &["bug", "bm.ies", "bad.ies"]);
    assert_ne!(r.code, Some(0));
    assert!(r.stdout.contains("B1 U0 G0"), "{}", r.stdout);
    assert!(r.stdout.contains("refused"), "{}", r.stdout);
    let first = r.stderr.lines().next().unwrap_or("");
    assert!(
        first.starts_with("error:") && first.contains("bad.ies"),
        "{first}"
    );
    let r = run(dir.path(), &["bug", "missing.ldt", "--format", "csv"]);
    assert_ne!(r.code, Some(0));
    let row = r.stdout.lines().nth(1).unwrap();
    assert!(row.starts_with("missing.ldt,") && row.len() > 30, "{row}");
}

/// Two elliptic blobs on the ground at (±1.6, 0.6) MH whose half-maximum
/// contour reaches 1.4 MH on the street side: IES Type II, short.
#[cfg(feature = "plot")]
fn type_ii_short() -> Photometry {
    let layout = Layout::uniform(0.5, HorizontalRange::Full, 1.0).unwrap();
    from_fn(&layout, |c, gamma| {
        if gamma >= 89.9 {
            return 0.0;
        }
        let rho = gamma.to_radians().tan();
        let (s, co) = c.to_radians().sin_cos();
        let (x, y) = (rho * co, rho * s);
        let q = |xc: f64| ((x - xc) / 0.8).powi(2) + ((y - 0.6) / 0.8).powi(2);
        10_000.0 * (-std::f64::consts::LN_2 * q(1.6).min(q(-1.6))).exp()
    })
    .unwrap()
}

#[cfg(feature = "plot")]
#[test]
fn plot_kind_isocandela_draws_the_classification() {
    let dir = tempfile::tempdir().unwrap();
    write(dir.path(), "road.ies", &type_ii_short());
    ok(
        dir.path(),
        &["plot", "road.ies", "-o", "iso.svg", "--kind", "isocandela"],
    );
    let svg = std::fs::read_to_string(dir.path().join("iso.svg")).unwrap();
    assert!(svg.starts_with("<svg") || svg.contains("<svg"), "not SVG");
    for text in [
        "IES Type II, short",
        "reaches 1.40 MH",
        "50 %",
        "along the road (MH)",
    ] {
        assert!(svg.contains(text), "{text} missing from the SVG");
    }
    ok(
        dir.path(),
        &[
            "plot",
            "road.ies",
            "-o",
            "iso.png",
            "--kind",
            "isocandela",
            "--size",
            "640,480",
        ],
    );
    let png = std::fs::read(dir.path().join("iso.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    let be = |k: usize| u32::from_be_bytes([png[k], png[k + 1], png[k + 2], png[k + 3]]);
    assert_eq!((be(16), be(20)), (640, 480));
    // The bug command names the same class.
    let text = ok(dir.path(), &["bug", "road.ies"]).stdout;
    assert!(text.contains("IES Type II, short"), "{text}");
}
