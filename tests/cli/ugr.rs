//! End-to-end tests of `gonio ugr` and `gonio luminance`: the real binary on
//! files written in a temporary folder, output parsed and checked against the
//! library and closed-form answers.

use std::path::Path;

use gonio::model::{Header, UnitsType};
use gonio::rating::ugr::ugr_table;
use gonio::synth::{self, HorizontalRange, Layout};
use serde_json::Value;

use crate::support::{ok, run};

/// A Lambertian disc of 0.3 m diameter, 1000 cd at the nadir, as IES and LDT.
fn write_disc(dir: &Path) {
    let layout = Layout::uniform(5.0, HorizontalRange::Single, 0.0).unwrap();
    let mut p = synth::from_fn(&layout, |_, g| {
        if g <= 90.0 {
            1000.0 * g.to_radians().cos()
        } else {
            0.0
        }
    })
    .unwrap();
    if let Header::Ies(h) = p.header_mut() {
        h.units = UnitsType::Metres;
        h.width = -0.3;
        h.length = -0.3;
    }
    let opts = gonio::format::WriteOptions::default();
    gonio::write(dir.join("disc.ies"), &p, &opts).unwrap();
    gonio::write(dir.join("disc.ldt"), &p, &opts).unwrap();
    // And one with no luminous area.
    let bare = synth::lambertian(1000.0, 5.0).unwrap();
    gonio::write(dir.join("bare.ies"), &bare, &opts).unwrap();
}

#[test]
fn ugr_json_matches_the_library_and_the_formats_agree() {
    let dir = tempfile::tempdir().unwrap();
    write_disc(dir.path());
    let r = ok(
        dir.path(),
        &["ugr", "disc.ies", "disc.ldt", "--format", "json"],
    );
    let v: Value = serde_json::from_str(&r.stdout).unwrap();
    let files = v.as_array().unwrap();
    assert_eq!(files.len(), 2);
    let lib = ugr_table(&gonio::read(dir.path().join("disc.ies")).unwrap()).unwrap();
    for f in files {
        assert_eq!(f["spacing_h"], 0.25);
        let rows = f["rows"].as_array().unwrap();
        assert_eq!(rows.len(), 19);
        for (row, lib_row) in rows.iter().zip(&lib.rows) {
            for (i, want) in lib_row.crosswise.iter().enumerate() {
                let got = row["crosswise"][i].as_f64().unwrap();
                assert!((got - want.unwrap()).abs() < 0.01, "{got} vs {want:?}");
                // Round: crosswise = endwise.
                let end = row["endwise"][i].as_f64().unwrap();
                assert!((got - end).abs() < 1e-9);
            }
        }
        let fig = &f["ugr_4h8h_70_50_20"];
        let want = lib.row(4.0, 8.0).unwrap().crosswise[0].unwrap();
        assert!((fig["crosswise"].as_f64().unwrap() - want).abs() < 0.01);
    }
}

#[test]
fn ugr_text_and_csv_have_the_data_sheet_layout() {
    let dir = tempfile::tempdir().unwrap();
    write_disc(dir.path());
    let text = ok(dir.path(), &["ugr", "disc.ies"]).stdout;
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines[0].contains("spacing 0.25 H"), "{text}");
    assert!(lines[1].starts_with("ceiling") && lines[1].contains("70"));
    let rooms: Vec<&str> = lines
        .iter()
        .filter(|l| l.contains("H×"))
        .map(|l| l.split_whitespace().next().unwrap())
        .collect();
    assert_eq!(rooms.len(), 19);
    assert_eq!(rooms[0], "2H×2H");
    assert_eq!(rooms[10], "4H×8H");
    assert_eq!(rooms[18], "12H×8H");
    let first: Vec<&str> = lines.iter().find(|l| l.starts_with("2H×2H")).unwrap()[8..]
        .split_whitespace()
        .collect();
    assert_eq!(first.len(), 10);

    let csv = ok(
        dir.path(),
        &["ugr", "disc.ldt", "--format", "csv", "--spacing", "1"],
    )
    .stdout;
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 20);
    assert!(lines[0].starts_with("file,x_h,y_h,crosswise_70_50_20,"));
    assert!(lines[0].ends_with("endwise_30_30_20"));
    assert_eq!(lines[1].split(',').count(), 13);
    assert!(lines[1].starts_with("disc.ldt,2,2,"));
}

#[test]
fn luminance_of_a_lambertian_disc_is_intensity_over_area() {
    let dir = tempfile::tempdir().unwrap();
    write_disc(dir.path());
    let r = ok(dir.path(), &["luminance", "disc.ies", "--format", "json"]);
    let v: Value = serde_json::from_str(&r.stdout).unwrap();
    let t = &v[0];
    assert_eq!(t["c_deg"].as_array().unwrap().len(), 24);
    assert_eq!(t["gamma_deg"].as_array().unwrap().len(), 5);
    let want = 1000.0 / (std::f64::consts::PI * 0.15 * 0.15);
    for row in t["cd_per_m2"].as_array().unwrap() {
        for cell in row.as_array().unwrap() {
            let got = cell.as_f64().unwrap();
            assert!((got - want).abs() < 1e-6 * want, "{got} vs {want}");
        }
    }
    let text = ok(
        dir.path(),
        &[
            "luminance",
            "disc.ldt",
            "--c-step",
            "90",
            "--gamma",
            "0:60:30",
        ],
    )
    .stdout;
    assert!(text.contains("C0") && text.contains("C270") && !text.contains("C360"));
    assert!(text.lines().any(|l| l.starts_with("30°")), "{text}");
    assert!(text.contains(&format!("max    {want:.0} cd/m²")), "{text}");
    let csv = ok(dir.path(), &["luminance", "disc.ldt", "--format", "csv"]).stdout;
    assert!(csv.starts_with("file,gamma_deg,c0,c15,"));
    assert_eq!(csv.lines().count(), 6);
}

#[test]
fn a_file_without_luminous_area_is_refused_and_the_others_still_print() {
    let dir = tempfile::tempdir().unwrap();
    write_disc(dir.path());
    for cmd in ["ugr", "luminance"] {
        let r = run(dir.path(), &[cmd, "bare.ies"]);
        assert_eq!(r.code, Some(1));
        let first = r.stderr.lines().next().unwrap();
        assert!(first.starts_with("error: bare.ies"), "{first}");
        assert!(first.contains("no luminous area"), "{first}");

        let r = run(dir.path(), &[cmd, "disc.ies", "bare.ies"]);
        assert_eq!(r.code, Some(1));
        assert!(r.stdout.contains("disc.ies"));
        assert!(
            r.stderr
                .starts_with("error: 1 of 2 files refused, first bare.ies"),
            "{}",
            r.stderr
        );
    }
    let r = run(dir.path(), &["ugr", "disc.ies", "--spacing", "0"]);
    assert_eq!(r.code, Some(1));
    assert!(r.stderr.starts_with("error:"), "{}", r.stderr);
}
