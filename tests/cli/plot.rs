//! `gonio plot`: polar and cartesian diagrams as SVG and PNG.

use super::support::*;

#[test]
fn plot_svg_and_png() {
    let dir = tmp();
    let d = dir.path();
    let src = copy_fixture("downlight.ies", d);
    let src = src.to_str().unwrap();
    ok(d, &["plot", src, "-o", "polar.svg"]);
    let svg = assert_svg(&d.join("polar.svg"));
    assert!(svg.contains("cd"), "unit on the diagram");
    assert!(svg.contains("Recessed round LED downlight"), "title");
    ok(
        d,
        &[
            "plot",
            src,
            "-o",
            "cart.svg",
            "--kind",
            "cartesian",
            "--planes",
            "0,45,90",
            "--units",
            "cdklm",
        ],
    );
    let svg = assert_svg(&d.join("cart.svg"));
    assert!(svg.contains("cd/klm"), "per-kilolumen unit");
    ok(
        d,
        &[
            "plot",
            src,
            "-o",
            "c.png",
            "--kind",
            "cartesian",
            "--size",
            "640,480",
            "--theme",
            "dark",
        ],
    );
    assert_eq!(
        png_size(&std::fs::read(d.join("c.png")).expect("read")),
        (640, 480)
    );
    ok(d, &["plot", src, "-o", "p.png"]);
    assert_eq!(
        png_size(&std::fs::read(d.join("p.png")).expect("read")),
        (1000, 1000),
        "default size"
    );
}

#[test]
fn plot_refuses_a_bad_extension_before_any_work() {
    let dir = tmp();
    let d = dir.path();
    // The input does not exist: the extension must be the complaint.
    let line = fails(d, &["plot", "missing.ies", "-o", "out.jpg"]);
    assert!(line.contains("out.jpg"), "{line}");
    assert!(!d.join("out.jpg").exists());
    fails(
        d,
        &["plot", "missing.ies", "-o", "out.png", "--size", "0,100"],
    );
    let line = fails(
        d,
        &["plot", "missing.ies", "-o", "out.svg", "--planes", "0,nan"],
    );
    assert!(line.contains("--planes"), "{line}");
    assert!(!d.join("out.svg").exists());
}

#[test]
fn plot_takes_negative_planes() {
    let dir = tmp();
    let d = dir.path();
    let src = copy_fixture("ldt/isym0_lf.ldt", d);
    ok(
        d,
        &[
            "plot",
            src.to_str().unwrap(),
            "-o",
            "neg.svg",
            "--planes",
            "-45,45",
        ],
    );
    let svg = assert_svg(&d.join("neg.svg"));
    assert!(
        svg.contains("C315") || svg.contains("C-45") || svg.contains("−45"),
        "plane label"
    );
}

#[test]
fn plot_overlays_several_files() {
    let dir = tmp();
    let d = dir.path();
    let a = copy_fixture("downlight.ies", d);
    let b = copy_fixture("wallwasher.ldt", d);
    let (a, b) = (a.to_str().unwrap(), b.to_str().unwrap());
    ok(d, &["plot", a, b, "-o", "both.svg"]);
    let svg = assert_svg(&d.join("both.svg"));
    assert!(
        svg.contains("downlight.ies · C0–C180"),
        "legend names each file"
    );
    assert!(svg.contains("wallwasher.ldt · C0–C180"));
    ok(d, &["plot", a, b, "--kind", "cartesian", "-o", "both.png"]);
    assert_png(&d.join("both.png"));
    let line = fails(d, &["plot", a, b, "--kind", "isocandela", "-o", "x.svg"]);
    assert!(line.contains("isocandela"), "{line}");
}

#[test]
fn plot_writes_to_stdout_with_a_dash() {
    let dir = tmp();
    let d = dir.path();
    let a = copy_fixture("downlight.ies", d);
    let r = ok(d, &["plot", a.to_str().unwrap(), "-o", "-"]);
    assert!(r.stdout.starts_with("<svg"), "SVG on stdout");
    assert!(r.stdout.contains("max 952.5 cd at C 0°, γ 0°"), "callout");
    let out = gonio()
        .args([
            "plot",
            a.to_str().unwrap(),
            "-o",
            "-",
            "--image-format",
            "png",
            "--size",
            "300,200",
        ])
        .current_dir(d)
        .output()
        .unwrap();
    assert!(out.status.success());
    assert_eq!(png_size(&out.stdout), (300, 200));
    assert!(!d.join("-").exists(), "no file named -");
}

#[test]
fn plot_cartesian_covers_the_stored_angles_only() {
    let dir = tmp();
    let d = dir.path();
    // γ 0–90: the axis ends at 90°, not 180°.
    let a = copy_fixture("downlight.ies", d);
    let r = ok(
        d,
        &[
            "plot",
            a.to_str().unwrap(),
            "--kind",
            "cartesian",
            "-o",
            "-",
        ],
    );
    let texts: Vec<&str> = r.stdout.lines().map(str::trim).collect();
    assert!(texts.contains(&"90°"), "90° tick");
    assert!(texts.contains(&"0°"), "0° tick");
    assert!(!texts.contains(&"180°") && !texts.contains(&"−90°"));
    assert!(
        r.stdout
            .contains("vertical angle γ from the nadir (degrees)")
    );
}

/// Every kind of diagram says when its values are normalised: cd/klm of an
/// absolute file is per 1000 lm of luminaire flux, of a relative one per
/// 1000 lamp lumens, and overlays say it per file. Diagrams in cd and lux
/// (isolux maps, compare's overlay, the report's pictures) have nothing to
/// say, and say nothing.
#[test]
fn every_diagram_says_when_values_are_normalised() {
    let dir = tmp();
    let d = dir.path();
    let abs = write_absolute(d);
    let abs = abs.to_str().unwrap();
    let rel = copy_fixture("downlight.ies", d);
    let rel = rel.to_str().unwrap();
    const ABSOLUTE: &str =
        "cd/klm normalised from absolute photometry: per 1000 lm of luminaire flux";
    const RELATIVE: &str = "cd/klm: normalised to 1000 lm of lamp flux (2200 lm)";
    let svg = |args: &[&str]| ok(d, &[args, &["-o", "-"]].concat()).stdout;
    for kind in ["polar", "cartesian", "isocandela"] {
        let normalised = svg(&["plot", abs, "--kind", kind, "--units", "cdklm"]);
        assert!(normalised.contains(ABSOLUTE), "{kind}:\n{normalised}");
        let normalised = svg(&["plot", rel, "--kind", kind, "--units", "cdklm"]);
        assert!(normalised.contains(RELATIVE), "{kind}:\n{normalised}");
        let candela = svg(&["plot", abs, "--kind", kind]);
        assert!(!candela.contains("normalised"), "{kind} in cd");
    }
    // The isocandela caption gives the maximum in the unit drawn: the
    // absolute file's 100 cd over its own flux.
    let flux = num(&info(d, abs), "total_lumens");
    let text = svg(&["plot", abs, "--kind", "isocandela", "--units", "cdklm"]);
    let want = format!("max {:.1} cd/klm lands", 100.0 * 1000.0 / flux);
    assert!(text.contains(&want), "{want}:\n{text}");
    // Overlays: one line per file, named.
    for kind in ["polar", "cartesian"] {
        let text = svg(&["plot", abs, rel, "--kind", kind, "--units", "cdklm"]);
        assert!(
            text.contains(&format!("absolute.ies: {ABSOLUTE}"))
                && text.contains(&format!("downlight.ies: {RELATIVE}")),
            "{kind} overlay:\n{text}"
        );
    }
    // compare draws in cd; isolux maps are in lux; the report in cd.
    let text = svg(&["compare", abs, rel]);
    assert!(text.contains(" cd") && !text.contains("normalised"));
    let grid = ["grid", abs, "--height", "3", "--x=-2:2:9", "--y=-2:2:9"];
    ok(d, &[&grid[..], &["--plot", "iso.svg"]].concat());
    let text = assert_svg(&d.join("iso.svg"));
    assert!(text.contains("Eavg") && text.contains(" lx") && !text.contains("normalised"));
    ok(d, &["report", abs, "-o", "sheet.html"]);
    let html = std::fs::read_to_string(d.join("sheet.html")).unwrap();
    assert!(html.contains("<svg") && !html.contains("normalised"));
}

/// A narrow, bright spot (about 2.6 million cd): the polar rings are in
/// kcd, the enlarged panel has them as its value axis, and the Cartesian
/// intensity axis groups thousands; no tick reads `2500000`.
#[test]
fn a_bright_spot_reads_in_kcd_and_grouped_thousands() {
    let dir = tmp();
    let d = dir.path();
    synth(
        d,
        &[
            "warn",
            "--lumens",
            "40000",
            "--exponent",
            "400",
            "--step",
            "0.25",
            "-o",
            "bright.ies",
        ],
    );
    let peak = sample(d, &["bright.ies", "--c", "0", "--gamma", "0"]);
    assert!((2.0e6..3.0e6).contains(&peak), "{peak}");
    let texts = |kind: &str| -> Vec<String> {
        let svg = ok(d, &["plot", "bright.ies", "--kind", kind, "-o", "-"]).stdout;
        svg.lines().map(|l| l.trim().to_owned()).collect()
    };
    let long_number = |t: &String| t.len() >= 5 && t.chars().all(|c| c.is_ascii_digit());
    let polar = texts("polar");
    assert!(polar.iter().any(|t| t.ends_with(" kcd")), "{polar:?}");
    assert!(polar.iter().any(|t| t.starts_with("beam enlarged")));
    // The panel repeats the disc's ring labels.
    let outer = polar.iter().find(|t| t.ends_with(" kcd")).unwrap();
    assert_eq!(polar.iter().filter(|t| *t == outer).count(), 2, "{outer}");
    assert!(!polar.iter().any(long_number), "{polar:?}");
    let cartesian = texts("cartesian");
    assert!(cartesian.iter().any(|t| t == "1,000,000"), "{cartesian:?}");
    assert!(!cartesian.iter().any(long_number), "{cartesian:?}");
}
