//! `gonio road`: the EN 13201-3 field of a TOML road in text, CSV and JSON,
//! `-o FILE`, `--template`, and located errors.

use std::path::PathBuf;

use serde_json::Value;

use crate::support::{fails, fixtures, num, ok};

/// A temporary folder with the road fixtures copied in.
fn road_dir() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let fixtures = fixtures();
    for f in ["road.toml", "road.ies", "road-r.csv"] {
        std::fs::copy(fixtures.join(f), dir.path().join(f)).unwrap();
    }
    dir
}

#[test]
fn json_has_points_stats_and_lanes() {
    let dir = road_dir();
    let r = ok(dir.path(), &["road", "road.toml", "--format", "json"]);
    let v: Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(v["arrangement"], "single_sided");
    assert_eq!((v["nx"].as_u64(), v["ny"].as_u64()), (Some(10), Some(5)));
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 50);
    assert_eq!((num(&points[0], "x"), num(&points[0], "y")), (1.5, 0.7));
    let lux: Vec<f64> = points.iter().map(|p| num(p, "lux")).collect();
    let avg = lux.iter().sum::<f64>() / lux.len() as f64;
    let stats = &v["stats"];
    assert!((num(stats, "avg") - avg).abs() < 1e-9 * avg);
    let min = lux.iter().copied().fold(f64::INFINITY, f64::min);
    assert!((num(stats, "uniformity_u0") - min / avg).abs() < 1e-12);
    let lanes = v["luminance"].as_array().unwrap();
    assert_eq!(lanes.len(), 2);
    for (k, lane) in lanes.iter().enumerate() {
        assert_eq!(lane["lane"].as_u64(), Some(k as u64 + 1));
        assert_eq!(lane["points"].as_array().unwrap().len(), 60);
        assert_eq!(lane["observer"][0].as_f64(), Some(-60.0));
        assert_eq!(lane["observer"][2].as_f64(), Some(1.5));
        for key in ["lav", "uo", "ul", "ti_percent", "veiling_luminance"] {
            assert!(num(lane, key) > 0.0, "{key} in lane {k}");
        }
        // The fixture surface is Lambertian (q0 = 0.07): Lav ≈ 0.07 × E on its points.
        assert!(num(lane, "lav") > 0.05 * avg && num(lane, "lav") < 0.09 * avg);
    }
}

#[test]
fn text_summarises_and_csv_lists_points_and_figures() {
    let dir = road_dir();
    let text = ok(dir.path(), &["road", "road.toml"]).stdout;
    for want in [
        "Eav",
        "Emin",
        "U0",
        "Lav cd/m²",
        "Uo",
        "Ul",
        "TI %",
        "worst",
        "10 × 5 points",
    ] {
        assert!(text.contains(want), "{want} in\n{text}");
    }
    assert!(text.lines().any(|l| l.starts_with("1 ")), "{text}");
    assert!(text.lines().any(|l| l.starts_with("2 ")), "{text}");
    let csv = ok(dir.path(), &["road", "road.toml", "--format", "csv"]).stdout;
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("quantity,lane,x,y,value"));
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert!(rows.iter().all(|r| r.len() == 5));
    assert_eq!(rows.iter().filter(|r| r[0] == "E").count(), 50);
    assert_eq!(rows.iter().filter(|r| r[0] == "L").count(), 120);
    for q in ["Eav", "Emin", "Emax", "U0"] {
        assert_eq!(rows.iter().filter(|r| r[0] == q).count(), 1, "{q}");
    }
    for q in ["Lav", "Uo", "Ul", "TI"] {
        assert_eq!(rows.iter().filter(|r| r[0] == q).count(), 2, "{q}");
    }
    // The text's Eav is the CSV's, rounded.
    let eav: f64 = rows.iter().find(|r| r[0] == "Eav").unwrap()[4]
        .parse()
        .unwrap();
    assert!(text.contains(&format!("Eav         {eav:.2} lx")), "{text}");
}

#[test]
fn output_file_and_no_r_table() {
    let dir = road_dir();
    let d = dir.path();
    let r = ok(
        d,
        &["road", "road.toml", "--format", "json", "-o", "out.json"],
    );
    assert!(r.stdout.is_empty());
    let v: Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("out.json")).unwrap()).unwrap();
    assert_eq!(v["points"].as_array().unwrap().len(), 50);
    // Without an r-table: illuminance only.
    let text = std::fs::read_to_string(d.join("road.toml")).unwrap();
    std::fs::write(
        d.join("plain.toml"),
        text.replace("r_table = \"road-r.csv\"\n", ""),
    )
    .unwrap();
    let v: Value =
        serde_json::from_str(&ok(d, &["road", "plain.toml", "--format", "json"]).stdout).unwrap();
    assert!(v["luminance"].is_null());
    let text = ok(d, &["road", "plain.toml"]).stdout;
    assert!(text.contains("Eav") && !text.contains("Lav"), "{text}");
    // Never onto the input.
    let e = fails(d, &["road", "road.toml", "-o", "road.toml"]);
    assert!(e.contains("input"), "{e}");
}

#[test]
fn template_is_a_working_road() {
    let dir = road_dir();
    let d = dir.path();
    let t = ok(d, &["road", "--template"]).stdout;
    assert!(t.contains("[road]") && t.contains("arrangement") && t.contains('#'));
    std::fs::write(d.join("t.toml"), &t).unwrap();
    let text = ok(d, &["road", "t.toml"]).stdout;
    assert!(text.contains("Eav"), "{text}");
}

#[test]
fn errors_name_file_key_and_line() {
    let dir = road_dir();
    let d = dir.path();
    let text = std::fs::read_to_string(d.join("road.toml")).unwrap();
    let write = |name: &str, body: String| {
        let p: PathBuf = d.join(name);
        std::fs::write(&p, body).unwrap();
    };
    write("a.toml", text.replace("\"single_sided\"", "\"zigzag\""));
    let e = fails(d, &["road", "a.toml"]);
    assert!(
        e.contains("a.toml") && e.contains("line 12") && e.contains("arrangement"),
        "{e}"
    );
    write(
        "b.toml",
        text.replace("file = \"road.ies\"", "file = \"gone.ies\""),
    );
    let e = fails(d, &["road", "b.toml"]);
    assert!(
        e.contains("b.toml: line 11") && e.contains("gone.ies"),
        "{e}"
    );
    write("c.toml", text.replace("road-r.csv", "nothing.csv"));
    let e = fails(d, &["road", "c.toml"]);
    assert!(e.contains("c.toml: line 8") && e.contains("r_table"), "{e}");
    std::fs::write(d.join("bad.csv"), "beta,0,180\n0,1,oops\n").unwrap();
    write("e.toml", text.replace("road-r.csv", "bad.csv"));
    let e = fails(d, &["road", "e.toml"]);
    assert!(e.contains("bad.csv: line 2") && e.contains("oops"), "{e}");
    let e = fails(d, &["road"]);
    assert!(e.contains("required"), "{e}");
}
