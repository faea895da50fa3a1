//! Regressions of issue 11, one test (or a few) per class: numbers a designer
//! can trust.
//!
//! 1. Nothing non-finite: candela scales that overflow are refused on the
//!    factor's line.
//! 2. One rule per table edge, the same in the zonal flux, the sampler and
//!    the conversions (closing C360 plane, a single vertical angle, type B/A
//!    ranges that start above 0, angles closer than the merge tolerance), and
//!    the corpus: zonal and interpolant within 1 % or a warning that says why.
//! 3. Warnings say what happens: zero factors warn, negative factors are
//!    refused, an Isym 0 half circle warns.
//! 4. Bounded resources: synth, Warn spot lumens, scene points and parse
//!    time, map memory.
//! 5. Type B → type C resampling keeps the peak and the flux.
//!
//! Corpus tests read `../shared/corpus` (or `GONIO_CORPUS`); without it they
//! print a notice and pass, unless `GONIO_REQUIRE_CORPUS=1`.

use std::path::{Path, PathBuf};
use std::time::Instant;

use gonio::Sampler;
use gonio::error::ParseErrorKind;
use gonio::metrics::{ZONAL_INTERPOLANT_TOLERANCE, total_lumens};
use gonio::model::{Format, PhotometricType, Photometry};

fn ies(text: &str) -> Result<Photometry, gonio::error::ParseError> {
    gonio::parse(text.as_bytes(), Format::Ies)
}

fn ldt_text(
    isym: u8,
    c: &[f64],
    gamma: &[f64],
    values: &[f64],
    conversion: &str,
    flux: &str,
) -> String {
    let mut l: Vec<String> = vec![
        "test".into(),
        "3".into(),
        isym.to_string(),
        c.len().to_string(),
        "0".into(),
        gamma.len().to_string(),
        "0".into(),
        "r".into(),
        "n".into(),
        "nr".into(),
        "f.ldt".into(),
        "d".into(),
    ];
    l.extend(["100", "100", "50", "100", "100", "50", "50", "50", "50"].map(String::from));
    l.extend(
        [
            "100", "80", conversion, "0", "1", "1", "LED", flux, "3000", "80", "10",
        ]
        .map(String::from),
    );
    l.extend((0..10).map(|_| "0.5".to_string()));
    l.extend(c.iter().map(f64::to_string));
    l.extend(gamma.iter().map(f64::to_string));
    l.extend(values.iter().map(f64::to_string));
    l.join("\n") + "\n"
}

fn ldt(text: &str) -> Result<Photometry, gonio::error::ParseError> {
    gonio::parse(text.as_bytes(), Format::Ldt)
}

fn warned(p: &Photometry, needle: &str) -> bool {
    p.warnings().iter().any(|w| w.message.contains(needle))
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs()).max(f64::MIN_POSITIVE)
}

// ---- 1. Nothing non-finite ------------------------------------------------

#[test]
fn candela_scales_that_overflow_are_refused_on_their_line() {
    // Finite value × finite scale = infinite candela (IES: multiplier line 3).
    let e =
        ies("IESNA:LM-63-2002\nTILT=NONE\n1 1000 1e300 2 1 1 2 0 0 0\n1e300 1 10\n0 90\n0\n10 0\n")
            .unwrap_err();
    assert!(matches!(e.kind, ParseErrorKind::NotFinite { .. }), "{e}");
    assert_eq!(e.line, 3, "{e}");
    // Finite candela whose flux would overflow (1e308 cd × 4π): refused by
    // the candela bound, on the multiplier line.
    let e =
        ies("IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 2 1 1 2 0 0 0\n1 1 10\n0 90\n0\n1e308 1e308\n")
            .unwrap_err();
    assert!(matches!(e.kind, ParseErrorKind::OutOfRange { .. }), "{e}");
    assert_eq!(e.line, 3, "{e}");
    // 1986/1991: the lamp factor is part of the scale.
    let e = ies("IESNA91\nTILT=NONE\n1 1000 1e200 2 1 1 2 0 0 0\n1 1e200 10\n0 90\n0\n10 0\n")
        .unwrap_err();
    assert_eq!(e.line, 3, "{e}");
    // EULUMDAT: conversion factor (line 24) × lamp flux.
    let e = ldt(&ldt_text(
        1,
        &[0.0],
        &[0.0, 90.0],
        &[100.0, 0.0],
        "1e300",
        "1e300",
    ))
    .unwrap_err();
    assert!(matches!(e.kind, ParseErrorKind::NotFinite { .. }), "{e}");
    assert_eq!(e.line, 24, "{e}");
    let e = ldt(&ldt_text(
        1,
        &[0.0],
        &[0.0, 90.0],
        &[1e300, 0.0],
        "1",
        "1000",
    ))
    .unwrap_err();
    assert_eq!(e.line, 24, "{e}");
    // The library constructor keeps the same bound.
    let p = ies("IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 2 1 1 2 0 0 0\n1 1 10\n0 90\n0\n1e29 0\n")
        .expect("1e29 cd is within the bound");
    let flux = total_lumens(&p);
    assert!(flux.is_finite() && flux > 0.0);
    assert!(Sampler::new(&p).total_lumens_interpolant().is_finite());
}

#[test]
fn the_cli_never_prints_inf_nan_or_null_totals() {
    let dir = tempfile::tempdir().unwrap();
    let big = dir.path().join("big.ies");
    std::fs::write(
        &big,
        "IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 2 1 1 2 0 0 0\n1 1 10\n0 90\n0\n1e29 1e29\n",
    )
    .unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_gonio"))
        .args(["info", "--json"])
        .arg(&big)
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{text}");
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert!(
        v["total_lumens"].as_f64().is_some_and(f64::is_finite),
        "{text}"
    );
    for bad in ["inf", "NaN", "null"] {
        assert!(!text.contains(&format!("\"total_lumens\":{bad}")), "{text}");
    }
    // Lamp lumens and watts so small that LOR and efficacy would overflow:
    // undefined (n/a, null), with a warning, never inf.
    let tiny = dir.path().join("tiny.ies");
    std::fs::write(
        &tiny,
        "IESNA:LM-63-2002\nTILT=NONE\n1 1e-300 1 3 1 1 2 0 0 0\n1 1 1e-300\n0 45 90\n0\n1e29 1e29 0\n",
    )
    .unwrap();
    for args in [&["info"][..], &["info", "--json"][..]] {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_gonio"))
            .args(args)
            .arg(&tiny)
            .output()
            .unwrap();
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success(), "{text}");
        assert!(!text.contains("inf") && !text.contains("NaN"), "{text}");
        assert!(text.contains("below 1e-6 lm"), "{text}");
    }
    let over = dir.path().join("over.ies");
    std::fs::write(
        &over,
        "IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 2 1 1 2 0 0 0\n1 1 10\n0 90\n0\n1e308 1e308\n",
    )
    .unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_gonio"))
        .arg("info")
        .arg(&over)
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("line 3"), "{err}");
}

// ---- 2. One rule per table edge -------------------------------------------

#[test]
fn a_closing_plane_that_differs_is_read_as_c0_everywhere() {
    let body = |c360: &str| {
        format!(
            "IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 3 5 1 2 0 0 0\n1 1 10\n0 45 90\n0 90 180 270 360\n\
             100 80 0\n100 80 0\n100 80 0\n100 80 0\n{c360}\n"
        )
    };
    let differs = ies(&body("5000 5000 0")).unwrap();
    let same = ies(&body("100 80 0")).unwrap();
    assert!(warned(&differs, "C0 is used"), "{:?}", differs.warnings());
    assert_eq!(total_lumens(&differs), total_lumens(&same));
    let (a, b) = (Sampler::new(&differs), Sampler::new(&same));
    assert_eq!(a.total_lumens_interpolant(), b.total_lumens_interpolant());
    assert_eq!(a.intensity_cgamma(0.0, 0.0), 100.0);
    assert_eq!(a.intensity_cgamma(359.999, 0.0), 100.0);
    // Beam angles read the closing plane as C0 too.
    assert_eq!(
        format!("{:?}", gonio::metrics::beam_angles(&differs)),
        format!("{:?}", gonio::metrics::beam_angles(&same))
    );
    // EULUMDAT, Isym 0 listing C360 too.
    let c = [0.0, 90.0, 180.0, 270.0, 360.0];
    let g = [0.0, 45.0, 90.0];
    let mut vals = [100.0, 80.0, 0.0].repeat(4);
    let same_vals = [vals.clone(), vec![100.0, 80.0, 0.0]].concat();
    vals.extend([5000.0, 5000.0, 0.0]);
    let differs = ldt(&ldt_text(0, &c, &g, &vals, "1", "1000")).unwrap();
    let same = ldt(&ldt_text(0, &c, &g, &same_vals, "1", "1000")).unwrap();
    assert!(warned(&differs, "C0 is used"), "{:?}", differs.warnings());
    assert_eq!(total_lumens(&differs), total_lumens(&same));
    assert_eq!(
        Sampler::new(&differs).total_lumens_interpolant(),
        Sampler::new(&same).total_lumens_interpolant()
    );
}

#[test]
fn a_single_vertical_angle_is_dark_everywhere() {
    let p =
        ies("IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 1 1 1 2 0 0 0\n1 1 10\n0\n0\n500\n").unwrap();
    assert!(warned(&p, "encloses no solid angle"), "{:?}", p.warnings());
    assert_eq!(total_lumens(&p), 0.0);
    let s = Sampler::new(&p);
    assert_eq!(s.total_lumens_interpolant(), 0.0);
    assert_eq!(s.intensity_cgamma(0.0, 0.0), 0.0);
    assert_eq!(s.intensity_cgamma(0.0, 30.0), 0.0);
    let pose = gonio::geometry::Pose::new(glam::DVec3::new(0.0, 0.0, 3.0), 0.0, 0.0);
    let lum = [gonio::illuminance::Luminaire::new(s.clone(), pose)];
    let e = gonio::illuminance::illuminance_at(&lum, glam::DVec3::ZERO, glam::DVec3::Z);
    assert_eq!(e.lux, 0.0, "the floor is dark, as the 0 lm says");
    // LDT Ng = 1.
    let p = ldt(&ldt_text(1, &[0.0], &[0.0], &[500.0], "1", "1000")).unwrap();
    assert!(warned(&p, "encloses no solid angle"), "{:?}", p.warnings());
    assert_eq!(total_lumens(&p), 0.0);
    assert_eq!(Sampler::new(&p).intensity_cgamma(0.0, 0.0), 0.0);
    // Type B with one V angle: dark too; one H angle spreads (both agree).
    let p =
        ies("IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 1 3 2 2 0 0 0\n1 1 10\n0\n-90 0 90\n10 10 10\n")
            .unwrap();
    assert_eq!(total_lumens(&p), 0.0);
    assert_eq!(Sampler::new(&p).total_lumens_interpolant(), 0.0);
    let p =
        ies("IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 3 1 2 2 0 0 0\n1 1 10\n-90 0 90\n0\n10 10 10\n")
            .unwrap();
    let (z, i) = (
        total_lumens(&p),
        Sampler::new(&p).total_lumens_interpolant(),
    );
    assert!(z > 0.0 && rel(z, i) < 1e-12, "{z} vs {i}");
}

#[test]
fn type_b_and_a_ranges_starting_above_zero_include_the_mirror_gap() {
    // I ≡ 100 cd on H 1–90, V −90–90 (mirrored): the front hemisphere, 200π lm,
    // in the zonal method and the interpolant alike.
    let h: Vec<String> = (1..=90).map(|x| x.to_string()).collect();
    let v: Vec<String> = (-18..=18).map(|x| (x * 5).to_string()).collect();
    let values = vec!["100"; h.len() * v.len()].join(" ");
    for ty in [2, 3] {
        let text = format!(
            "IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 {} {} {ty} 2 0 0 0\n1 1 10\n{}\n{}\n{values}\n",
            v.len(),
            h.len(),
            v.join(" "),
            h.join(" ")
        );
        let p = ies(&text).unwrap();
        assert!(warned(&p, "start at 1°"), "{:?}", p.warnings());
        let want = 200.0 * std::f64::consts::PI;
        let z = total_lumens(&p);
        let i = Sampler::new(&p).total_lumens_interpolant();
        assert!(
            rel(z, want) < 1e-9 && rel(i, want) < 1e-9,
            "type {ty}: {z} {i} vs {want}"
        );
        if ty == 2 {
            let c = gonio::format::to_ldt(&p).unwrap();
            assert!(rel(total_lumens(&c), want) < 2e-3, "{}", total_lumens(&c));
        }
    }
    // V starting above 0 (type B V 1–90, mirrored) also covers its gap.
    let v: Vec<String> = (1..=90).map(|x| x.to_string()).collect();
    let h: Vec<String> = (-18..=18).map(|x| (x * 5).to_string()).collect();
    let values = vec!["100"; h.len() * v.len()].join(" ");
    let text = format!(
        "IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 {} {} 2 2 0 0 0\n1 1 10\n{}\n{}\n{values}\n",
        v.len(),
        h.len(),
        v.join(" "),
        h.join(" ")
    );
    let p = ies(&text).unwrap();
    let want = 200.0 * std::f64::consts::PI;
    let (z, i) = (
        total_lumens(&p),
        Sampler::new(&p).total_lumens_interpolant(),
    );
    assert!(
        rel(z, want) < 1e-9 && rel(i, want) < 1e-9,
        "{z} {i} vs {want}"
    );
}

#[test]
fn angles_closer_than_the_merge_tolerance_are_refused() {
    // Today 16,022 lm zonal against 628 lm in the sampler: one direction, two
    // values. Refused, naming the angles.
    let e = ies(
        "IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 3 1 1 2 0 0 0\n1 1 10\n0 1e-10 90\n0\n100 1e9 0\n",
    )
    .unwrap_err();
    assert!(e.to_string().contains("one direction"), "{e}");
    let e = ldt(&ldt_text(
        1,
        &[0.0],
        &[0.0, 1e-10, 90.0],
        &[100.0, 1e6, 0.0],
        "1",
        "1000",
    ))
    .unwrap_err();
    assert!(e.to_string().contains("one direction"), "{e}");
    // A type C range wider than a turn would fold onto itself: refused too.
    assert!(ies("IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 2 3 1 2 0 0 0\n1 1 10\n0 90\n0 180 370\n10 0 10 0 10 0\n").is_err());
    // 10⁻⁶° apart is still two directions, and both methods agree on it.
    let g: Vec<String> = ["0", "0.000001"]
        .into_iter()
        .map(String::from)
        .chain((1..=90).map(|k| k.to_string()))
        .collect();
    let v: Vec<&str> = (0..g.len())
        .map(|k| if k == 0 { "1e9" } else { "100" })
        .collect();
    let p = ies(&format!(
        "IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 {} 1 1 2 0 0 0\n1 1 10\n{}\n0\n{}\n",
        g.len(),
        g.join(" "),
        v.join(" ")
    ))
    .unwrap();
    let (z, i) = (
        total_lumens(&p),
        Sampler::new(&p).total_lumens_interpolant(),
    );
    assert!(rel(z, i) < 1e-4, "{z} {i}");
}

// ---- 3. Warnings say what happens ------------------------------------------

#[test]
fn zero_factors_warn_and_negative_factors_are_refused() {
    let file = |version: &str, mult: &str, ballast: &str, twelfth: &str, values: &str| {
        format!(
            "{version}\nTILT=NONE\n1 1000 {mult} 3 1 1 2 0 0 0\n{ballast} {twelfth} 10\n0 45 90\n0\n{values}\n"
        )
    };
    let p = ies(&file("IESNA:LM-63-2002", "1", "0", "1", "100 80 0")).unwrap();
    assert!(warned(&p, "ballast factor is 0"), "{:?}", p.warnings());
    assert_eq!(total_lumens(&p), 0.0);
    let p = ies(&file("IESNA91", "1", "1", "0", "100 80 0")).unwrap();
    assert!(
        warned(&p, "ballast-lamp photometric factor is 0"),
        "{:?}",
        p.warnings()
    );
    let p = ies(&file("IESNA:LM-63-2002", "0", "1", "1", "100 80 0")).unwrap();
    assert!(warned(&p, "0 lm"), "{:?}", p.warnings());
    // In 1995+ the 12th number is no factor: 0 is fine and silent.
    let p = ies(&file("IESNA:LM-63-1995", "1", "1", "0", "100 99 98")).unwrap();
    assert!(!warned(&p, "factor is 0"), "{:?}", p.warnings());

    let e = ies(&file("IESNA:LM-63-2002", "1", "-1", "1", "100 80 0")).unwrap_err();
    assert!(e.to_string().contains("ballast factor"), "{e}");
    assert_eq!(e.line, 4);
    let e = ies(&file("IESNA91", "1", "1", "-2", "100 80 0")).unwrap_err();
    assert_eq!(e.line, 4, "{e}");
    // A negative multiplier with negative values: "read as 0" was counted as
    // positive light (LOR 126 %). Refused now.
    let e = ies(&file("IESNA:LM-63-2002", "-1", "1", "1", "-100 -80 0")).unwrap_err();
    assert!(e.to_string().contains("candela multiplier"), "{e}");
    assert_eq!(e.line, 3);
    // Negative values with a positive scale: read as 0, flux too.
    let p = ies(&file("IESNA:LM-63-2002", "1", "1", "1", "-100 -80 0")).unwrap();
    assert!(warned(&p, "read as 0"));
    assert_eq!(total_lumens(&p), 0.0);
    assert_eq!(Sampler::new(&p).total_lumens_interpolant(), 0.0);

    // EULUMDAT: negative lamp flux (line 29) or conversion factor (24) refused,
    // zero warned.
    let g = [0.0, 45.0, 90.0];
    let e = ldt(&ldt_text(
        1,
        &[0.0],
        &g,
        &[-100.0, -80.0, 0.0],
        "1",
        "-1000",
    ))
    .unwrap_err();
    assert_eq!(e.line, 29, "{e}");
    let e = ldt(&ldt_text(
        1,
        &[0.0],
        &g,
        &[-100.0, -80.0, 0.0],
        "-1",
        "1000",
    ))
    .unwrap_err();
    assert_eq!(e.line, 24, "{e}");
    let p = ldt(&ldt_text(1, &[0.0], &g, &[100.0, 80.0, 0.0], "1", "0")).unwrap();
    assert!(warned(&p, "0 lm"), "{:?}", p.warnings());
    let p = ldt(&ldt_text(1, &[0.0], &g, &[100.0, 80.0, 0.0], "0", "1000")).unwrap();
    assert!(warned(&p, "0 lm"), "{:?}", p.warnings());
}

#[test]
fn an_isym_0_half_circle_warns_that_it_is_mirrored() {
    let c: Vec<f64> = (0..=12).map(|k| f64::from(k) * 15.0).collect();
    let g = [0.0, 45.0, 90.0];
    let vals: Vec<f64> = c.iter().flat_map(|_| [100.0, 80.0, 0.0]).collect();
    let p = ldt(&ldt_text(0, &c, &g, &vals, "1", "1000")).unwrap();
    assert!(warned(&p, "Isym 0 (no symmetry)"), "{:?}", p.warnings());
    assert!(warned(&p, "c0-c180"), "{:?}", p.warnings());
    // A full circle is silent about it.
    let c: Vec<f64> = (0..24).map(|k| f64::from(k) * 15.0).collect();
    let vals: Vec<f64> = c.iter().flat_map(|_| [100.0, 80.0, 0.0]).collect();
    let p = ldt(&ldt_text(0, &c, &g, &vals, "1", "1000")).unwrap();
    assert!(!warned(&p, "Isym 0 (no symmetry)"), "{:?}", p.warnings());
}

// ---- 4. Bounded resources -------------------------------------------------

#[test]
fn synth_counts_before_allocating() {
    let t = Instant::now();
    assert!(gonio::synth::isotropic(1000.0, 1e-9).is_err());
    assert!(gonio::synth::warn_spot(1000.0, 10.0, 1e-9).is_err());
    let layout = gonio::synth::Layout::new(
        (0..50_000).map(f64::from).collect(),
        (0..50_000).map(|k| f64::from(k) * 0.001).collect(),
    );
    assert!(gonio::synth::from_fn(&layout, |_, _| 1.0).is_err());
    assert!(t.elapsed().as_secs_f64() < 5.0);
}

#[test]
fn warn_spots_integrate_to_their_lumens_or_are_refused() {
    for s in [0.0, 1.0, 10.0, 200.0, 1000.0, 1e6] {
        for step in [0.01, 0.1, 0.5, 1.0, 2.5] {
            match gonio::synth::warn_spot(1000.0, s, step) {
                Ok(p) => {
                    let phi = total_lumens(&p);
                    assert!(rel(phi, 1000.0) < 1e-3, "s = {s}, step {step}: {phi} lm");
                }
                Err(e) => {
                    let half = 0.5f64.powf(1.0 / s).acos().to_degrees();
                    assert!(half < 2.0 * step, "s = {s}, step {step}: {e}");
                    assert!(e.to_string().contains("too coarse"), "{e}");
                }
            }
        }
    }
    // The cases of the issue: refused at the CLI's default step, exact on a fine one.
    assert!(gonio::synth::warn_spot(1000.0, 200.0, 2.5).is_err());
    let p = gonio::synth::warn_spot(1000.0, 200.0, 1.0).unwrap();
    assert!(rel(total_lumens(&p), 1000.0) < 1e-9);
}

fn scene_dir() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("a.ies"),
        "IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 3 1 1 2 0 0 0\n1 1 10\n0 45 90\n0\n100 80 0\n",
    )
    .unwrap();
    dir
}

#[test]
fn scenes_cap_their_points_before_allocating() {
    let mut text = String::from("[[luminaire]]\nfile = \"a.ies\"\nposition = [0, 0, 3]\n");
    for k in 0..8 {
        text.push_str(&format!(
            "[[plane]]\nname = \"p{k}\"\norigin = [0, 0, 0]\nu = [1, 0, 0]\nv = [0, 1, 0]\nnu = 4096\nnv = 4096\n"
        ));
    }
    let dir = scene_dir();
    let e = gonio::illuminance::SceneSpec::from_toml_str(&text, &dir.path().join("s.toml"))
        .unwrap_err();
    assert!(e.to_string().contains("points"), "{e}");
    // One plane of 4096² is still allowed.
    let one = text
        .split("[[plane]]")
        .take(2)
        .collect::<Vec<_>>()
        .join("[[plane]]");
    assert!(gonio::illuminance::SceneSpec::from_toml_str(&one, &dir.path().join("s.toml")).is_ok());
    assert_eq!(gonio::illuminance::MAX_SCENE_POINTS, 4096 * 4096);
}

#[test]
fn scene_parsing_is_linear_in_the_file_size() {
    let build = |n: usize| {
        let mut t = String::new();
        for k in 0..n {
            t.push_str(&format!(
                "[[luminaire]]\nfile = \"a.ies\"\nposition = [{k}.0, 0.0, 3.0]\nrotation_deg = 0.0\n\n"
            ));
        }
        t.push_str("[[plane]]\nname = \"f\"\norigin = [0, 0, 0]\nu = [1, 0, 0]\nv = [0, 1, 0]\nnu = 2\nnv = 2\n");
        t
    };
    let dir = scene_dir();
    let path = dir.path().join("s.toml");
    let time = |n: usize| {
        let text = build(n);
        let t = Instant::now();
        let spec = gonio::illuminance::SceneSpec::from_toml_str(&text, &path).unwrap();
        assert_eq!(spec.luminaires.len(), n);
        assert_eq!(spec.luminaires[n - 1].line as usize, 5 * (n - 1) + 1);
        t.elapsed().as_secs_f64()
    };
    let small = time(1_000).max(1e-3);
    let large = time(10_000);
    // Quadratic line counting made 10× the entries 100× slower (116 s for
    // 10,000 luminaires in release); linear is about 10×. Generous for debug
    // builds and shared machines.
    assert!(
        large < 30.0 * small + 0.5,
        "1,000: {small} s, 10,000: {large} s"
    );
}

#[test]
fn map_states_and_enforces_its_memory_bound() {
    let dir = scene_dir();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_gonio"))
        .arg("map")
        .arg(dir.path().join("a.ies"))
        .args(["--kind", "equirect", "--size", "16384", "-o"])
        .arg(dir.path().join("m.pfm"))
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("MiB"), "{err}");
    assert!(!dir.path().join("m.pfm").exists());
}

// ---- Corpus -----------------------------------------------------------------

fn corpus_files() -> Option<Vec<PathBuf>> {
    let root = std::env::var_os("GONIO_CORPUS").map_or_else(
        || Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/corpus"),
        PathBuf::from,
    );
    let mut files: Vec<PathBuf> = ["ies", "ldt"]
        .iter()
        .filter_map(|d| std::fs::read_dir(root.join(d)).ok())
        .flatten()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.extension()
                .and_then(|x| x.to_str())
                .and_then(Format::from_extension)
                .is_some()
        })
        .collect();
    if files.is_empty() {
        assert!(
            std::env::var("GONIO_REQUIRE_CORPUS").as_deref() != Ok("1"),
            "GONIO_REQUIRE_CORPUS=1 but no corpus at {}",
            root.display()
        );
        eprintln!(
            "notice: no corpus at {}, corpus checks skipped",
            root.display()
        );
        return None;
    }
    files.sort();
    Some(files)
}

#[test]
fn corpus_zonal_and_interpolant_agree_or_warn() {
    let Some(files) = corpus_files() else { return };
    let mut failures = Vec::new();
    let (mut read, mut warned_files, mut worst) = (0, 0, 0.0f64);
    for f in &files {
        let Ok(p) = gonio::read(f) else { continue };
        read += 1;
        let z = total_lumens(&p);
        let i = Sampler::new(&p).total_lumens_interpolant();
        assert!(z.is_finite() && i.is_finite(), "{}", f.display());
        let d = rel(z, i);
        if warned(&p, "too coarse for the zonal method") {
            warned_files += 1;
        } else {
            worst = worst.max(d);
            if d > ZONAL_INTERPOLANT_TOLERANCE {
                failures.push(format!("{}: zonal {z} vs interpolant {i}", f.display()));
            }
        }
    }
    eprintln!(
        "{read} corpus files read; {warned_files} warn that the grid is too coarse; \
         largest difference without a warning {:.3} %",
        100.0 * worst
    );
    assert!(read > 100, "{read}");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn corpus_type_b_and_a_resampling_keeps_peak_and_flux() {
    let Some(files) = corpus_files() else { return };
    let mut n = 0;
    for f in &files {
        let Ok(p) = gonio::read(f) else { continue };
        if p.photometric_type() == PhotometricType::C {
            continue;
        }
        n += 1;
        let c = gonio::format::to_ldt(&p).unwrap();
        let peak = rel(c.max_candela(), p.max_candela());
        assert!(
            peak < 5e-3,
            "{}: peak off by {:.3} %",
            f.display(),
            100.0 * peak
        );
        // The resampled table reproduces the interpolant (what the sampler
        // returns) within 0.2 %; against the zonal total it adds the source's
        // own zonal/interpolant difference (within 1 % or warned).
        let (zc, zs) = (total_lumens(&c), total_lumens(&p));
        let is = Sampler::new(&p).total_lumens_interpolant();
        assert!(
            rel(zc, is) < 2e-3,
            "{}: {zc} vs interpolant {is}",
            f.display()
        );
        assert!(
            rel(zc, zs) < 2e-3 + rel(zs, is),
            "{}: {zc} vs zonal {zs}",
            f.display()
        );
        // And it reads back as written.
        let bytes =
            gonio::format::to_bytes(&c, Format::Ldt, &gonio::format::WriteOptions::default());
        if let Ok((bytes, _)) = bytes {
            let back = gonio::parse(&bytes, Format::Ldt).unwrap();
            assert!(
                rel(back.max_candela(), p.max_candela()) < 5e-3,
                "{}",
                f.display()
            );
        }
    }
    eprintln!("{n} type B/A corpus files resampled");
}

#[test]
fn scene_illuminance_stays_finite_at_the_bounds() {
    let dir = scene_dir();
    std::fs::write(
        dir.path().join("big.ies"),
        "IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 2 1 1 2 0 0 0\n1 1 10\n0 180\n0\n1e29 1e29\n",
    )
    .unwrap();
    let path = dir.path().join("s.toml");
    let scene = |multiplier: &str| {
        format!(
            "[[luminaire]]\nfile = \"big.ies\"\nposition = [0, 0, 0.002]\nmultiplier = {multiplier}\n\
             [[plane]]\nname = \"f\"\norigin = [-0.01, -0.01, 0]\nu = [0.02, 0, 0]\nv = [0, 0.02, 0]\nnu = 5\nnv = 5\n"
        )
    };
    let e = gonio::illuminance::SceneSpec::from_toml_str(&scene("1e300"), &path).unwrap_err();
    assert!(e.to_string().contains("multiplier"), "{e}");
    let spec = gonio::illuminance::SceneSpec::from_toml_str(&scene("1e6"), &path).unwrap();
    let built = spec
        .build(|p| Ok(std::sync::Arc::new(Sampler::new(&gonio::read(p)?))))
        .unwrap();
    for plane in built.evaluate() {
        assert!(plane.points.iter().all(|p| p.lux.is_finite()));
        assert!(plane.stats.max.is_finite() && plane.stats.max > 0.0);
    }
}

#[test]
fn unit_conversions_never_return_inf() {
    use gonio::units::{Unit, convert};
    let (fc, lx): (Unit, Unit) = ("fc".parse().unwrap(), "lx".parse().unwrap());
    assert!(convert(1e308, fc, lx).is_err());
    assert!(convert(f64::INFINITY, lx, lx).is_err());
    assert!((convert(10.7639104, lx, fc).unwrap() - 1.0).abs() < 1e-12);
}
