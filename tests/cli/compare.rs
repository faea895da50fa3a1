//! `gonio compare`: the table of differences (text, CSV, JSON) and the
//! overlaid diagrams.

use super::support::*;

/// The two fixtures compared in the golden text.
fn pair(d: &std::path::Path) -> (String, String) {
    let a = copy_fixture("downlight.ies", d);
    let b = copy_fixture("wallwasher.ldt", d);
    (
        a.to_str().unwrap().to_owned(),
        b.to_str().unwrap().to_owned(),
    )
}

/// The row of `quantity` in `compare --format json` output.
fn row_of<'a>(v: &'a serde_json::Value, quantity: &str) -> &'a serde_json::Value {
    v["rows"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["quantity"] == quantity)
        .unwrap_or_else(|| panic!("no row {quantity}"))
}

#[test]
fn compare_prints_the_golden_table() {
    let dir = tmp();
    let d = dir.path();
    let (a, b) = pair(d);
    let r = ok(d, &["compare", &a, &b]);
    let golden = std::fs::read_to_string(fixtures().join("compare/downlight-vs-wallwasher.txt"))
        .expect("golden text");
    assert_eq!(
        r.stdout, golden,
        "regenerate with `gonio compare fixtures/downlight.ies fixtures/wallwasher.ldt` only if the change is meant"
    );
}

#[test]
fn compare_json_holds_the_figures_of_info_and_the_differences() {
    let dir = tmp();
    let d = dir.path();
    let (a, b) = pair(d);
    let v = json(&ok(d, &["compare", &a, &b, "--format", "json"]));
    assert_eq!(
        v["files"],
        serde_json::json!(["downlight.ies", "wallwasher.ldt"])
    );
    let row = |q: &str| row_of(&v, q);
    let (ia, ib) = (info(d, &a), info(d, &b));
    for (q, key) in [
        ("luminous flux", "total_lumens"),
        ("maximum intensity", "max_candela"),
        ("beam angle", "beam_angle_deg"),
        ("field angle", "field_angle_deg"),
    ] {
        let r = row(q);
        close(r["values"][0].as_f64().unwrap(), num(&ia, key), 1e-12, q);
        close(r["values"][1].as_f64().unwrap(), num(&ib, key), 1e-12, q);
    }
    let flux = row("luminous flux");
    let expected = (num(&ib, "total_lumens") / num(&ia, "total_lumens") - 1.0) * 100.0;
    close(
        flux["differences"][1].as_f64().unwrap(),
        expected,
        1e-9,
        "flux difference",
    );
    assert!(flux["differences"][0].is_null());
    assert_eq!(flux["difference"], "percent");
    let lor = row("LOR");
    close(
        lor["values"][0].as_f64().unwrap(),
        num(&ia, "lor") * 100.0,
        1e-12,
        "LOR %",
    );
    assert_eq!(lor["difference"], "absolute");
    let code = row("CIE flux code");
    assert_eq!(code["values"][0], "58 87 98 100 91");
    // Intensities at set angles are the sampler's: the downlight is
    // 952.5 cd · cos² γ.
    let i30 = row("I(C0, γ30)");
    close(
        i30["values"][0].as_f64().unwrap(),
        714.4,
        1e-9,
        "I(C0, γ30)",
    );
    let s = sample(d, &[&b, "--c", "90", "--gamma", "45"]);
    close(
        row("I(C90, γ45)")["values"][1].as_f64().unwrap(),
        s,
        1e-12,
        "I(C90, γ45)",
    );
}

#[test]
fn compare_csv_has_a_column_per_file_and_per_difference() {
    let dir = tmp();
    let d = dir.path();
    let (a, b) = pair(d);
    let rows = parse_csv(
        &ok(
            d,
            &["compare", &a, &b, "--format", "csv", "--gammas", "0,60"],
        )
        .stdout,
    );
    assert_eq!(
        rows[0],
        [
            "quantity",
            "unit",
            "downlight.ies",
            "wallwasher.ldt",
            "difference wallwasher.ldt",
            "difference"
        ]
    );
    // Six figures, then two planes × two angles.
    assert_eq!(rows.len(), 1 + 6 + 4);
    assert_eq!(rows[7][0], "I(C0, γ0)");
    assert_eq!(rows[7][2], "952.5");
}

#[test]
fn compare_draws_an_overlay_to_a_file_or_stdout() {
    let dir = tmp();
    let d = dir.path();
    let (a, b) = pair(d);
    let r = ok(d, &["compare", &a, &b, "-o", "overlay.svg"]);
    assert!(
        r.stdout.starts_with("quantity"),
        "the table is still printed"
    );
    let svg = assert_svg(&d.join("overlay.svg"));
    assert!(
        svg.contains("downlight.ies · C0–C180"),
        "legend names the files"
    );
    assert!(svg.contains("wallwasher.ldt · C90–C270"));
    // Each file's halves, its beam and field edges as dots, its angles in
    // the notes (the wall-washer's as `info` gives them).
    let texts: Vec<&str> = svg.lines().map(str::trim).collect();
    assert_eq!(texts.iter().filter(|t| **t == "C0 · C90 →").count(), 2);
    assert!(texts.contains(&"beam edge (50 %)") && texts.contains(&"field edge (10 %)"));
    assert!(
        texts.contains(
            &"wallwasher.ldt: beam / field C0–C180 57.6° / 121.8°, C90–C270 66.7° / 143.9°"
        ),
        "{texts:?}"
    );
    let r = ok(d, &["compare", &a, &b, "-o", "-", "--kind", "cartesian"]);
    assert!(
        r.stdout.starts_with("<svg"),
        "{}",
        &r.stdout[..60.min(r.stdout.len())]
    );
    assert!(r.stdout.contains("wallwasher.ldt · C90"));
    let out = gonio()
        .args(["compare", &a, &b, "-o", "-", "--image-format", "png"])
        .current_dir(d)
        .output()
        .unwrap();
    assert!(out.status.success());
    assert_eq!(png_size(&out.stdout), (1000, 1000));
}

#[test]
fn compare_needs_two_files_and_sane_angles() {
    let dir = tmp();
    let d = dir.path();
    let (a, b) = pair(d);
    let r = run(d, &["compare", &a]);
    assert!(!r.ok());
    let line = fails(d, &["compare", &a, &b, "--gammas", "200"]);
    assert!(line.contains("--gammas"), "{line}");
    let line = fails(d, &["compare", &a, &b, "-o", "x.jpg"]);
    assert!(line.contains("x.jpg"), "{line}");
}

#[test]
fn compare_in_cd_per_klm_divides_by_each_files_reference_flux() {
    let dir = tmp();
    let d = dir.path();
    let (a, b) = pair(d);
    // An isotropic 1000 lm source (1000/4π cd/klm everywhere), and a file
    // with absolute photometry, whose reference is its own flux.
    synth(d, &["isotropic", "--lumens", "1000", "-o", "iso.ies"]);
    let absolute = write_absolute(d);
    let absolute = absolute.to_str().unwrap();
    let args = ["compare", &a, &b, "iso.ies", absolute, "--units", "cdklm"];
    let v = json(&ok(d, &[&args[..], &["--format", "json"]].concat()));
    let row = |q: &str| row_of(&v, q);
    let (ia, ib) = (info(d, &a), info(d, &b));
    let per_klm = |i: &serde_json::Value| 1000.0 / num(i, "lamp_lumens");
    let max = row("maximum intensity");
    assert_eq!(max["unit"], "cd/klm");
    close(
        max["values"][0].as_f64().unwrap(),
        num(&ia, "max_candela") * per_klm(&ia),
        1e-12,
        "downlight maximum",
    );
    close(
        max["values"][1].as_f64().unwrap(),
        num(&ib, "max_candela") * per_klm(&ib),
        1e-12,
        "wallwasher maximum",
    );
    let iso = 1000.0 / (4.0 * std::f64::consts::PI);
    close(max["values"][2].as_f64().unwrap(), iso, 1e-9, "isotropic");
    let flux = num(&info(d, absolute), "total_lumens");
    close(
        max["values"][3].as_f64().unwrap(),
        100.0 * 1000.0 / flux,
        1e-12,
        "absolute photometry per its own flux",
    );
    // The downlight stores 714.4 cd at 30° (952.5 cd · cos² γ, rounded),
    // against 2200 lamp lumens.
    let i30 = row("I(C0, γ30)");
    assert_eq!(i30["unit"], "cd/klm");
    close(
        i30["values"][0].as_f64().unwrap(),
        714.4 / 2.2,
        1e-9,
        "downlight at 30°",
    );
    close(
        i30["values"][2].as_f64().unwrap(),
        iso,
        1e-9,
        "isotropic at 30°",
    );
    // The flux stays in lumens; the reference row says which flux.
    close(
        row("luminous flux")["values"][0].as_f64().unwrap(),
        num(&ia, "total_lumens"),
        1e-12,
        "flux",
    );
    let reference = &row("cd/klm relative to")["values"];
    assert_eq!(reference[0], "lamps, 2200 lm");
    assert_eq!(reference[1], "lamps, 1500 lm");
    assert_eq!(reference[2], "lamps, 1000 lm");
    assert_eq!(reference[3], format!("luminaire, {flux:.1} lm"));
    // In candela (the default) there is no reference row.
    let plain = json(&ok(d, &["compare", &a, &b, "--format", "json"]));
    assert!(
        plain["rows"]
            .as_array()
            .unwrap()
            .iter()
            .all(|r| r["quantity"] != "cd/klm relative to" && r["unit"] != "cd/klm")
    );
    // The overlay is drawn in cd/klm too, and says what each file is per.
    ok(d, &[&args[..], &["-o", "overlay.svg"]].concat());
    let svg = std::fs::read_to_string(d.join("overlay.svg")).unwrap();
    assert!(svg.contains("cd/klm"), "overlay unit");
    assert!(svg.contains("absolute photometry"), "overlay note");
}
