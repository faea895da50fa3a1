//! `gonio scene`: TOML scenes to planes of points and statistics, CSV,
//! plots, and located errors for bad scenes.

use std::path::{Path, PathBuf};

use super::support::*;

fn office(d: &Path) -> PathBuf {
    copy_fixture("downlight.ies", d);
    copy_fixture("office.toml", d)
}

#[test]
fn scene_json_planes_points_and_stats() {
    let dir = tmp();
    let d = dir.path();
    office(d);
    let v = json(&ok(d, &["scene", "office.toml", "--format", "json"]));
    let planes = v["planes"].as_array().expect("planes");
    assert_eq!(planes.len(), 2);
    let expect = [
        ("workplane", 45 * 33, 0.8),
        ("wall_north", 49 * 12, f64::NAN),
    ];
    for (plane, (name, n, z)) in planes.iter().zip(expect) {
        assert_eq!(plane["name"], name);
        let points = plane["points"].as_array().expect("points");
        assert_eq!(points.len(), n, "{name}");
        let lux: Vec<f64> = points
            .iter()
            .map(|p| {
                for k in ["x", "y", "z"] {
                    assert!(p[k].is_number(), "{name}: {p}");
                }
                if !z.is_nan() {
                    assert_eq!(num(p, "z"), z);
                }
                num(p, "lux")
            })
            .collect();
        let s = &plane["stats"];
        let min = lux.iter().copied().fold(f64::INFINITY, f64::min);
        let max = lux.iter().copied().fold(0.0, f64::max);
        let avg = lux.iter().sum::<f64>() / lux.len() as f64;
        near(num(s, "min"), min, 1e-9, "min");
        near(num(s, "max"), max, 1e-9, "max");
        close(num(s, "avg"), avg, 1e-12, "avg");
        near(num(s, "uniformity_u0"), min / avg, 1e-12, "U0");
        near(num(s, "uniformity_ud"), min / max, 1e-12, "Ud");
    }
    // A workplane point straight below a downlight, 2 m down: at least
    // 0.8 · 952.5 / 4 from that luminaire alone.
    let below = planes[0]["points"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| num(p, "x") == 3.0 && num(p, "y") == 4.5)
        .expect("(3, 4.5)");
    assert!(num(below, "lux") > 0.8 * 952.5 / 4.0, "{below}");
}

#[test]
fn scene_csv_and_plots() {
    let dir = tmp();
    let d = dir.path();
    office(d);
    let r = ok(d, &["scene", "office.toml", "--format", "csv"]);
    let rows = parse_csv(&r.stdout);
    assert_eq!(rows[0], ["plane", "x", "y", "z", "lux"]);
    assert_eq!(rows.len(), 1 + 45 * 33 + 49 * 12);
    assert_eq!(rows[1][0], "workplane");
    assert_eq!(rows.last().unwrap()[0], "wall_north");
    ok(d, &["scene", "office.toml", "--out-dir", "maps"]);
    let mut names: Vec<String> = std::fs::read_dir(d.join("maps"))
        .expect("maps")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["wall_north.png", "workplane.png"]);
    for n in &names {
        assert_png(&d.join("maps").join(n));
    }
    // Without --size the canvas takes the plane's shape (the wall is 12 m
    // by 2.8 m); with it, the size asked for.
    let size = |n: &str| png_size(&std::fs::read(d.join("maps").join(n)).expect("read"));
    let (w, h) = size("wall_north.png");
    assert!(w == 1000 && h < 450, "wall {w} × {h}");
    ok(
        d,
        &[
            "scene",
            "office.toml",
            "--out-dir",
            "maps",
            "--size",
            "600,600",
        ],
    );
    assert_eq!(size("wall_north.png"), (600, 600));
}

/// `--plot DIR`, the folder's old name, still draws the maps, and says the
/// new one: `-o` names a file and `--out-dir` a folder.
#[test]
fn scene_plot_is_the_old_name_of_out_dir() {
    let dir = tmp();
    let d = dir.path();
    office(d);
    let r = ok(d, &["scene", "office.toml", "--plot", "old"]);
    assert!(
        r.stderr
            .contains("warning: --plot DIR is now --out-dir DIR"),
        "{r:?}"
    );
    assert_png(&d.join("old/workplane.png"));
    let help = ok(d, &["scene", "--help"]).stdout;
    assert!(help.contains("--out-dir <DIR>"), "{help}");
    assert!(!help.contains("--plot <"), "{help}");
}

#[test]
fn bad_scenes_name_the_key_and_line() {
    let dir = tmp();
    let d = dir.path();
    let scene = office(d);
    let text = std::fs::read_to_string(&scene).expect("read");
    let variant = |name: &str, from: &str, to: &str| {
        assert!(text.contains(from), "{from}");
        std::fs::write(d.join(name), text.replacen(from, to, 1)).expect("write");
    };
    variant("unknown.toml", "multiplier = 0.8", "multiplyer = 0.8");
    let line = fails(d, &["scene", "unknown.toml"]);
    assert!(
        line.contains("unknown.toml") && line.contains("line 9") && line.contains("multiplyer"),
        "{line}"
    );
    variant("missing.toml", "\"downlight.ies\"", "\"nolight.ies\"");
    let line = fails(d, &["scene", "missing.toml"]);
    assert!(
        line.contains("missing.toml") && line.contains("nolight.ies") && line.contains("line "),
        "{line}"
    );
    variant("flat.toml", "u = [11.0, 0.0, 0.0]", "u = [0.0, 0.0, 0.0]");
    let line = fails(d, &["scene", "flat.toml"]);
    assert!(
        line.contains("flat.toml") && line.contains("line ") && line.contains("zero-area"),
        "{line}"
    );
    // A broken luminaire file names the scene entry and the file's own line.
    write_broken(d, "downlight.ies");
    let line = fails(d, &["scene", "office.toml"]);
    assert!(
        line.contains("office.toml") && line.contains("downlight.ies") && line.contains("line 17"),
        "{line}"
    );
}

/// Plane names that sanitise to one file name still get one map each.
#[test]
fn scene_plots_of_similar_names_do_not_overwrite() {
    let dir = tmp();
    let d = dir.path();
    copy_fixture("downlight.ies", d);
    let plane = |name: &str| {
        format!(
            "[[plane]]\nname = \"{name}\"\norigin = [-1.0, -1.0, 0.0]\nu = [2.0, 0.0, 0.0]\n\
             v = [0.0, 2.0, 0.0]\nnu = 3\nnv = 3\n\n"
        )
    };
    std::fs::write(
        d.join("s.toml"),
        format!(
            "[[luminaire]]\nfile = \"downlight.ies\"\nposition = [0.0, 0.0, 3.0]\n\n{}{}{}",
            plane("desk a"),
            plane("desk_a"),
            plane("Desk/A")
        ),
    )
    .expect("write");
    ok(
        d,
        &[
            "scene",
            "s.toml",
            "--out-dir",
            "maps",
            "--plot-format",
            "svg",
        ],
    );
    let mut names: Vec<String> = std::fs::read_dir(d.join("maps"))
        .expect("maps")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["Desk_A-3.svg", "desk_a-2.svg", "desk_a.svg"]);
    for n in &names {
        assert_svg(&d.join("maps").join(n));
    }
}

/// By default `scene` prints one summary row per plane; `--template` prints a
/// commented scene that runs; `--help` documents the format.
#[test]
fn scene_summary_template_and_help() {
    let dir = tmp();
    let d = dir.path();
    office(d);
    let text = ok(d, &["scene", "office.toml"]).stdout;
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 3, "{text}");
    assert!(
        lines[0].contains("Emin lx") && lines[0].contains("U0"),
        "{text}"
    );
    assert!(
        lines[1].starts_with("workplane") && lines[1].contains("1485"),
        "{text}"
    );
    assert!(
        lines[2].starts_with("wall_north") && lines[2].contains("588"),
        "{text}"
    );
    let csv = ok(d, &["scene", "office.toml", "--format", "csv"]).stdout;
    let r = ok(d, &["scene", "office.toml", "-o", "points.csv"]);
    assert_eq!(r.stdout, text);
    assert_eq!(std::fs::read_to_string(d.join("points.csv")).unwrap(), csv);

    let template = ok(d, &["scene", "--template"]).stdout;
    assert!(template.lines().any(|l| l.starts_with('#')), "{template}");
    std::fs::write(d.join("t.toml"), &template).unwrap();
    let r = ok(d, &["scene", "t.toml"]).stdout;
    assert!(
        r.lines().nth(1).is_some_and(|l| l.starts_with("workplane")),
        "{r}"
    );

    let help = ok(d, &["scene", "--help"]).stdout;
    for key in [
        "[[luminaire]]",
        "rotation_deg",
        "tilt_deg",
        "[[plane]]",
        "nu",
        "--template",
    ] {
        assert!(help.contains(key), "{key}: {help}");
    }
}

/// No silent zeros: a plane facing away from every luminaire and a luminaire
/// behind every plane are warned about; `-q` silences the warnings.
#[test]
fn scene_warns_about_planes_facing_away_and_idle_luminaires() {
    let dir = tmp();
    let d = dir.path();
    copy_fixture("downlight.ies", d);
    // The floor's normal u × v = x × (−y) = −z points down, away from the
    // luminaire above.
    std::fs::write(
        d.join("away.toml"),
        "[[luminaire]]\nfile = \"downlight.ies\"\nposition = [0.0, 0.0, 3.0]\n\n\
         [[plane]]\nname = \"floor\"\norigin = [-1.0, 1.0, 0.0]\nu = [2.0, 0.0, 0.0]\n\
         v = [0.0, -2.0, 0.0]\nnu = 3\nnv = 3\n",
    )
    .unwrap();
    let r = ok(d, &["scene", "away.toml"]);
    assert!(
        r.stderr.contains("warning:") && r.stderr.contains("`floor` faces away"),
        "{r:?}"
    );
    assert!(r.stderr.contains("line 1: luminaire"), "{r:?}");
    let q = ok(d, &["scene", "away.toml", "-q"]);
    assert!(q.stderr.is_empty(), "{q:?}");
    // The same floor the right way up: lit, no warning about it.
    std::fs::write(
        d.join("up.toml"),
        "[[luminaire]]\nfile = \"downlight.ies\"\nposition = [0.0, 0.0, 3.0]\n\n\
         [[plane]]\nname = \"floor\"\norigin = [-1.0, -1.0, 0.0]\nu = [2.0, 0.0, 0.0]\n\
         v = [0.0, 2.0, 0.0]\nnu = 3\nnv = 3\n",
    )
    .unwrap();
    let r = ok(d, &["scene", "up.toml"]);
    assert!(!r.stderr.contains("warning"), "{r:?}");
    // A second luminaire under that floor is behind it and lights nothing.
    let text = std::fs::read_to_string(d.join("up.toml")).unwrap().replace(
        "[[plane]]",
        "[[luminaire]]\nfile = \"downlight.ies\"\nposition = [0.0, 0.0, -1.0]\n\n[[plane]]",
    );
    std::fs::write(d.join("below.toml"), text).unwrap();
    let r = ok(d, &["scene", "below.toml"]);
    assert!(
        r.stderr.contains("line 5: luminaire") && r.stderr.contains("behind every plane"),
        "{r:?}"
    );
    assert!(!r.stderr.contains("line 1:"), "{r:?}");
}
