//! `gonio info`: the JSON contract fields and their values on closed-form
//! tables, absolute files, type B files, and the text data sheet.

use serde_json::Value;

use super::support::*;

#[test]
fn info_json_has_every_contract_field_with_its_type() {
    let dir = tmp();
    let d = dir.path();
    spot(d);
    for file in [
        "spot.ies",
        fixtures().join("ldt/isym0_lf.ldt").to_str().unwrap(),
    ] {
        let v = info(d, file);
        let o = v.as_object().expect("an object");
        let format = o["format"].as_str().expect("format string");
        assert!(["ies", "ldt"].contains(&format), "format {format}");
        assert!(o["standard"].is_string(), "standard");
        let t = o["photometric_type"].as_str().expect("type string");
        assert!(["C", "B", "A"].contains(&t), "photometric_type {t}");
        assert!(o["symmetry"].is_string(), "symmetry");
        assert!(o["vertical_angles"].is_u64(), "vertical_angles");
        assert!(o["horizontal_angles"].is_u64(), "horizontal_angles");
        assert!(o["lamp_lumens"].is_f64(), "lamp_lumens (relative file)");
        for key in [
            "max_candela",
            "total_lumens",
            "lor",
            "downward_fraction",
            "beam_angle_deg",
            "field_angle_deg",
        ] {
            assert!(o[key].is_number(), "`{key}` is {}", o[key]);
        }
        let code = o["cie_flux_code"].as_array().expect("flux code array");
        assert_eq!(code.len(), 5);
        assert!(code.iter().all(Value::is_number));
        assert!(
            o["zonal_lumens"].is_object() || o["zonal_lumens"].is_array(),
            "zonal_lumens"
        );
        let w = o["warnings"].as_array().expect("warnings array");
        assert!(w.iter().all(Value::is_string));
    }
    let ldt = info(d, fixtures().join("ldt/isym0_lf.ldt").to_str().unwrap());
    assert_eq!(ldt["format"], "ldt");
    assert_eq!(ldt["standard"], "EULUMDAT");
}

#[test]
fn info_json_values_of_a_warn_spot() {
    let dir = tmp();
    let d = dir.path();
    spot(d);
    let v = info(d, "spot.ies");
    assert_eq!(v["format"], "ies");
    assert_eq!(v["standard"], "LM-63-2019");
    assert_eq!(v["photometric_type"], "C");
    assert_eq!(v["vertical_angles"], 181);
    close(num(&v, "total_lumens"), 1000.0, REL, "total_lumens");
    close(num(&v, "lamp_lumens"), 1000.0, 1e-9, "lamp_lumens");
    // 2·acos(0.5^(1/s)), 2·acos(0.1^(1/s)) for s = 10.
    let beam = 2.0 * 0.5f64.powf(0.1).acos().to_degrees();
    let field = 2.0 * 0.1f64.powf(0.1).acos().to_degrees();
    near(beam, 42.17, 0.01, "closed-form beam");
    near(num(&v, "beam_angle_deg"), beam, 0.2, "beam_angle_deg");
    near(num(&v, "field_angle_deg"), field, 0.2, "field_angle_deg");
    near(num(&v, "lor"), 1.0, 2e-3, "lor");
    near(num(&v, "downward_fraction"), 1.0, 1e-9, "downward_fraction");
    // Peak Φ(s+1)/2π, to the zonal method's error on the 0.5° grid: the
    // spot is normalised so that its zonal flux is exactly the requested
    // lumens (which moves the peak by 0.013 % here), not to the closed form.
    close(
        num(&v, "max_candela"),
        1000.0 * 11.0 / (2.0 * std::f64::consts::PI),
        2e-4,
        "max_candela",
    );
}

#[test]
fn info_json_isotropic_and_lambertian() {
    let dir = tmp();
    let d = dir.path();
    synth(d, &["isotropic", "--lumens", "1000", "-o", "iso.ies"]);
    synth(d, &["lambertian", "--lumens", "1000", "-o", "lam.ies"]);
    let iso = info(d, "iso.ies");
    near(num(&iso, "downward_fraction"), 0.5, 1e-6, "isotropic DFF");
    close(num(&iso, "total_lumens"), 1000.0, REL, "isotropic flux");
    let lam = info(d, "lam.ies");
    let code: Vec<f64> = lam["cie_flux_code"]
        .as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect();
    for (got, want) in code.iter().zip([43.75, 75.0, 93.75, 100.0, 100.0]) {
        near(*got, want, 0.5, "Lambertian CIE flux code");
    }
    near(num(&lam, "downward_fraction"), 1.0, 1e-9, "Lambertian DFF");
}

#[test]
fn info_json_absolute_file_has_null_lamp_lumens_and_lor() {
    let dir = tmp();
    write_absolute(dir.path());
    let v = info(dir.path(), "absolute.ies");
    assert!(
        v["lamp_lumens"].is_null(),
        "lamp_lumens {}",
        v["lamp_lumens"]
    );
    assert!(v["lor"].is_null(), "lor {}", v["lor"]);
    assert!(num(&v, "total_lumens") > 0.0);
    close(num(&v, "max_candela"), 100.0, 1e-9, "max_candela");
    // The absolute LDT fixture too (negative lamp count).
    let ldt = info(
        dir.path(),
        fixtures()
            .join("ldt/isym1_crlf_bom_latin1_absolute.ldt")
            .to_str()
            .unwrap(),
    );
    assert!(
        ldt["lamp_lumens"].is_null() && ldt["lor"].is_null(),
        "{ldt}"
    );
}

#[test]
fn info_text_is_a_data_sheet() {
    let dir = tmp();
    let r = ok(
        dir.path(),
        &["info", fixtures().join("downlight.ies").to_str().unwrap()],
    );
    assert!(
        r.stdout.contains("Recessed round LED downlight"),
        "luminaire name:\n{r:?}"
    );
    // ≈ 2000 lm (952.5 cd·cos²γ over the lower hemisphere: 2π·952.5/3).
    assert!(r.stdout.contains("2000.0 lm"), "flux:\n{r:?}");
    assert!(r.stdout.contains("90.9 %"), "LOR 2000/2200:\n{r:?}");
    assert!(
        serde_json::from_str::<Value>(&r.stdout).is_err(),
        "text, not JSON"
    );
}

/// A type B file: `photometric_type` "B", and the text sheet names its
/// principal planes H = 0 and V = 0, not C planes.
#[test]
fn info_of_a_type_b_file() {
    let dir = tmp();
    let d = dir.path();
    std::fs::write(
        d.join("b.ies"),
        "IESNA:LM-63-2002\n[TEST] B\n[LUMINAIRE] Type B test\nTILT=NONE\n\
         1 1000 1 3 2 2 2 0 0 0\n1 1 10\n-90 0 90\n0 90\n0 100 0\n0 0 0\n",
    )
    .expect("write");
    let v = info(d, "b.ies");
    assert_eq!(v["photometric_type"], "B");
    close(num(&v, "max_candela"), 100.0, 1e-12, "max_candela");
    assert!(num(&v, "total_lumens") > 0.0);
    close(
        sample(d, &["b.ies", "--dir", "0,0,-1"]),
        100.0,
        1e-9,
        "beam axis at the nadir",
    );
    let text = ok(d, &["info", "b.ies"]).stdout;
    assert!(text.contains("type B"), "{text}");
    assert!(
        text.contains("H = 0") && !text.contains("C0–C180"),
        "{text}"
    );
}

/// Two JSON values equal up to the last digits serde_json's float parsing
/// may lose.
#[track_caller]
fn same(a: &Value, b: &Value, what: &str) {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            assert!(
                (x - y).abs() <= 1e-12 * x.abs().max(y.abs()),
                "{what}: {x} vs {y}"
            );
        }
        (Value::Array(x), Value::Array(y)) => {
            assert_eq!(x.len(), y.len(), "{what}");
            x.iter().zip(y).for_each(|(x, y)| same(x, y, what));
        }
        (Value::Object(x), Value::Object(y)) => {
            assert_eq!(x.len(), y.len(), "{what}");
            for (k, v) in x {
                same(v, &y[k], &format!("{what}.{k}"));
            }
        }
        _ => assert_eq!(a, b, "{what}"),
    }
}

/// The ratings in `info --json` are the library's own figures, and the text
/// sheet shows them (issue 12, for issues 13–15).
#[test]
fn info_shows_the_ratings_the_library_computes() {
    let dir = tmp();
    let d = dir.path();
    for file in [
        fixtures().join("downlight.ies"),
        fixtures().join("streetlight.ies"),
        fixtures().join("ldt/isym0_lf.ldt"),
    ] {
        let name = file.to_str().unwrap();
        let p = gonio::read(&file).expect("read");
        let v = info(d, name);
        let lib = |x: serde_json::Result<Value>| x.expect("serialise");
        let ugr = gonio::rating::ugr::ugr_4h8h(&p).ok();
        same(&v["ugr_4h8h"], &lib(serde_json::to_value(ugr)), name);
        let sc = gonio::rating::spacing::spacing_criterion(&p);
        same(
            &v["spacing_criterion"],
            &lib(serde_json::to_value(sc)),
            name,
        );
        let cu = gonio::rating::cu::cu_table(&p).ok();
        same(&v["cu_table"], &lib(serde_json::to_value(&cu)), name);
        let dr = gonio::metrics::direct_ratios(&p).ok();
        same(&v["direct_ratios"], &lib(serde_json::to_value(dr)), name);
        let road = gonio::rating::roadway::roadway_class(&p).expect("road");
        match road {
            Some(r) => {
                assert_eq!(v["roadway_class"]["label"], r.label(), "{name}");
                close(
                    num(&v["roadway_class"], "street_reach_mh"),
                    r.street_reach_mh,
                    1e-12,
                    "street reach",
                );
            }
            None => assert!(v["roadway_class"].is_null(), "{name}"),
        }
        let text = ok(d, &["info", name]).stdout;
        assert!(text.contains("UGR 4H×8H"), "{text}");
        assert!(text.contains("spacing crit."), "{text}");
        if let Some(u) = ugr.and_then(|u| u.crosswise) {
            assert!(text.contains(&format!("{u:.1} crosswise")), "{text}");
        }
        if let Some(r) = gonio::rating::roadway::roadway_class(&p).expect("road") {
            let applies = v["roadway_class"]["applies"] == true;
            assert!(
                text.contains(&format!("road class     {}", r.label())) == applies,
                "{text}"
            );
        }
    }
}

/// A EULUMDAT file whose declared direct ratios differ from the table's gets
/// the library's warning in the summary.
#[test]
fn info_warns_about_declared_direct_ratios() {
    let dir = tmp();
    let file = fixtures().join("ldt/isym0_lf.ldt");
    let p = gonio::read(&file).expect("read");
    let want = gonio::rating::direct_ratio::check_declared(&p);
    assert!(!want.is_empty(), "the fixture declares other ratios");
    let v = info(dir.path(), file.to_str().unwrap());
    let got: Vec<&str> = v["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|w| w.as_str().unwrap())
        .collect();
    for w in want {
        assert!(got.contains(&w.to_string().as_str()), "{got:?}");
    }
}

/// `zonal_lumens` is an ordered array of zones; the text uses plain words
/// and names the angles of the maximum.
#[test]
fn info_zonal_lumens_is_an_ordered_array_and_the_text_is_plain() {
    let dir = tmp();
    let d = dir.path();
    let file = fixtures().join("ldt/isym0_lf.ldt");
    let p = gonio::read(&file).expect("read");
    let z = gonio::metrics::zonal_lumens(&p).expect("zonal");
    let v = info(d, file.to_str().unwrap());
    let arr = v["zonal_lumens"].as_array().expect("an array");
    assert_eq!(arr.len(), z.zones.len());
    for (got, want) in arr.iter().zip(&z.zones) {
        assert_eq!(num(got, "from_deg"), want.from_deg);
        assert_eq!(num(got, "to_deg"), want.to_deg);
        close(num(got, "lumens"), want.lumens, 1e-12, "zone lumens");
        assert!(got.get("percent_lamp").is_some() && got.get("percent_luminaire").is_some());
    }
    assert_eq!(v["symmetry"], "none", "JSON keeps the symmetry names");
    let text = ok(d, &["info", file.to_str().unwrap()]).stdout;
    assert!(text.contains("no symmetry"), "{text}");
    assert!(text.contains("at C 0°, γ 0°"), "{text}");
    // The zone table's columns line up: every row as wide as the header.
    let rows: Vec<&str> = text
        .lines()
        .skip_while(|l| !l.starts_with("zonal lumens"))
        .take(7)
        .collect();
    let width = rows[0].chars().count();
    assert!(rows.iter().all(|r| r.chars().count() == width), "{rows:#?}");
}

/// The IES road class is printed only for a road distribution; an indoor
/// downlight says n/a and why, and `--json` keeps the classifier's answer
/// with `applies: false`.
#[test]
fn road_class_only_for_road_distributions() {
    let d = fixtures();
    let text = ok(&d, &["info", "downlight.ies"]).stdout;
    assert!(
        text.contains(
            "road class     n/a (not a road distribution: its maximum, at γ 0°, lands within 1 MH of the nadir)"
        ),
        "{text}"
    );
    let v = info(&d, "downlight.ies");
    assert_eq!(v["roadway_class"]["applies"], false);
    assert_eq!(v["roadway_class"]["vertical"], "very-short");
    let v = info(&d, "streetlight.ies");
    assert_eq!(
        v["roadway_class"]["applies"], true,
        "{}",
        v["roadway_class"]
    );
    let label = v["roadway_class"]["label"].as_str().unwrap();
    let text = ok(&d, &["info", "streetlight.ies"]).stdout;
    assert!(
        text.contains(&format!("road class     {label} (street side C90°)")),
        "{text}"
    );
}

/// LM-63-1986 files have no keywords: `info` names the luminaire from their
/// free text, a "LUMINAIRE:" line when there is one, else the first line
/// with a letter; "CATALOG NUMBER:" and "LAMPS:" lines fill those fields.
#[test]
fn a_1986_file_is_named_by_its_free_text() {
    let d = tmp();
    let table = "TILT=NONE\n1 1000 1 3 1 1 2 0 0 0\n1 1 100\n0 45 90\n0\n100 70 0\n";
    let labelled = "     REPORT NUMBER: T1                  DATE:  11-02-2021\n     \
                    CATALOG NUMBER: AB-12\n     LUMINAIRE: Wall light  wide\tX\n     LAMPS: LED 10 W\n";
    std::fs::write(d.path().join("labelled.ies"), format!("{labelled}{table}")).unwrap();
    std::fs::write(
        d.path().join("plain.ies"),
        format!("-\n  Stella  180-HST   spot\nERCO\n{table}"),
    )
    .unwrap();
    let v = info(d.path(), "labelled.ies");
    assert_eq!(v["standard"], "LM-63-1986", "{v}");
    assert_eq!(v["luminaire"], "Wall light  wide", "{v}");
    assert_eq!(v["catalogue_number"], "AB-12", "{v}");
    assert_eq!(v["lamp"], "LED 10 W", "{v}");
    let v = info(d.path(), "plain.ies");
    assert_eq!(v["luminaire"], "Stella 180-HST spot", "{v}");
    assert_eq!(v["catalogue_number"], Value::Null, "{v}");
    let text = ok(d.path(), &["info", "plain.ies"]).stdout;
    assert!(
        text.lines()
            .any(|l| l.starts_with("luminaire") && l.ends_with("Stella 180-HST spot")),
        "{text}"
    );
}
