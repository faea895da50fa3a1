//! The conventions of Unix tools: `-` for stdin and stdout wherever one
//! input or one output is taken, `-o` always a file and `--out-dir` always a
//! folder, and the global `-q` / `-v`.

use super::support::*;

fn fixture_bytes(name: &str) -> Vec<u8> {
    std::fs::read(fixtures().join(name)).expect("fixture")
}

#[test]
fn info_and_validate_read_stdin_and_tell_the_format() {
    let dir = tmp();
    let d = dir.path();
    for (name, format) in [("downlight.ies", "ies"), ("wallwasher.ldt", "ldt")] {
        let r = run_stdin(d, &["info", "-", "--json"], &fixture_bytes(name));
        assert!(r.ok(), "{r:?}");
        let v = json(&r);
        assert_eq!(v["format"], format, "{name}");
        assert_eq!(v["file"], "<stdin>");
        let from_file = info(&fixtures(), name);
        assert_eq!(v["total_lumens"], from_file["total_lumens"], "{name}");
    }
    let r = run_stdin(d, &["validate", "-"], &fixture_bytes("downlight.ies"));
    assert!(r.ok(), "{r:?}");
    assert!(
        r.stdout.starts_with("ok <stdin>: LM-63-2002 type C"),
        "{r:?}"
    );
    // -v says what the content was read as.
    let r = run_stdin(d, &["-v", "info", "-"], &fixture_bytes("wallwasher.ldt"));
    assert!(r.stderr.contains("note: <stdin>: read as ldt"), "{r:?}");
}

#[test]
fn stdin_errors_name_stdin_and_the_line() {
    let dir = tmp();
    let d = dir.path();
    let broken = write_broken(d, "broken.ies");
    let r = run_stdin(d, &["info", "-"], &std::fs::read(broken).unwrap());
    assert_eq!(r.code, Some(1), "{r:?}");
    assert!(
        r.first_err_line().starts_with("error: <stdin>: line 17"),
        "{r:?}"
    );
    // Nothing on stdin (`cat missing.ies | gonio info -`): said so.
    let r = run_stdin(d, &["info", "-"], b"");
    assert!(
        r.first_err_line()
            .starts_with("error: <stdin>: stdin is empty"),
        "{r:?}"
    );
    let r = run_stdin(d, &["info", "-"], b"hello\nworld\n");
    assert_eq!(r.code, Some(1), "{r:?}");
    assert!(
        r.first_err_line().contains("cannot tell the format") && r.stdout.is_empty(),
        "{r:?}"
    );
}

#[test]
fn convert_reads_stdin_and_writes_stdout() {
    let dir = tmp();
    let d = dir.path();
    // stdin → file, format sniffed.
    let r = run_stdin(
        d,
        &["convert", "-", "out.ldt"],
        &fixture_bytes("downlight.ies"),
    );
    assert!(r.ok(), "{r:?}");
    close(
        num(&info(d, "out.ldt"), "total_lumens"),
        2000.0,
        2e-3,
        "converted from stdin",
    );
    // --from forces the format of stdin.
    let r = run_stdin(
        d,
        &["convert", "-", "forced.ies", "--from", "ldt"],
        &fixture_bytes("wallwasher.ldt"),
    );
    assert!(r.ok(), "{r:?}");
    let r = run_stdin(
        d,
        &["convert", "-", "wrong.ldt", "--from", "ldt"],
        &fixture_bytes("downlight.ies"),
    );
    assert_eq!(r.code, Some(1), "{r:?}");
    assert!(!d.join("wrong.ldt").exists());
    // file → stdout needs --to; the bytes are a whole EULUMDAT file.
    let input = fixtures().join("downlight.ies");
    let input = input.to_str().unwrap();
    let line = fails(d, &["convert", input, "-"]);
    assert!(line.contains("--to"), "{line}");
    let r = ok(d, &["convert", input, "-", "--to", "ldt"]);
    std::fs::write(d.join("piped.ldt"), &r.stdout).unwrap();
    close(
        num(&info(d, "piped.ldt"), "total_lumens"),
        2000.0,
        2e-3,
        "converted to stdout",
    );
    // stdin → stdout.
    let r = run_stdin(
        d,
        &["convert", "-", "-", "--to", "ies"],
        &fixture_bytes("wallwasher.ldt"),
    );
    assert!(r.ok() && r.stdout.starts_with("IES:LM-63-2019"), "{r:?}");
    // --to and an extension that disagree.
    let line = fails(d, &["convert", input, "x.ldt", "--to", "ies"]);
    assert!(line.contains("different formats"), "{line}");
}

#[test]
fn grid_scene_and_map_write_stdout_with_dash() {
    let dir = tmp();
    let d = dir.path();
    let file = fixtures().join("downlight.ies");
    let file = file.to_str().unwrap();
    let args = ["grid", file, "--height", "3", "--x=-1:1:3", "--y=-1:1:3"];
    let csv = ok(d, &[&args[..], &["--format", "csv"]].concat()).stdout;
    let dash = ok(d, &[&args[..], &["-o", "-"]].concat()).stdout;
    assert_eq!(dash, csv, "-o - writes the points, as --format csv");
    assert!(dash.starts_with("x,y,lux\n") && dash.lines().count() == 10);
    let json_dash = ok(d, &[&args[..], &["-o", "-", "--format", "json"]].concat());
    assert!(json(&json_dash)["points"].is_array());
    let out = gonio()
        .args(["map", file, "-o", "-", "--size", "8"])
        .current_dir(d)
        .output()
        .expect("run gonio");
    assert!(out.status.success(), "{out:?}");
    assert!(out.stdout.starts_with(b"Pf\n8 8\n"), "PFM on stdout");
    assert_eq!(out.stdout.len(), "Pf\n8 8\n-1.0\n".len() + 8 * 8 * 4);
}

#[test]
fn dash_where_stdout_cannot_be_used_is_an_error() {
    let dir = tmp();
    let d = dir.path();
    let line = fails(d, &["synth", "lambertian", "--lumens", "1000", "-o", "-"]);
    assert!(line.contains("stdout"), "{line}");
    let file = fixtures().join("downlight.ies");
    let line = fails(d, &["report", file.to_str().unwrap(), "--out-dir", "-"]);
    assert!(line.contains("--out-dir names a folder"), "{line}");
}

#[test]
fn dash_o_names_a_file_and_out_dir_a_folder() {
    let dir = tmp();
    let d = dir.path();
    std::fs::create_dir(d.join("folder")).unwrap();
    std::fs::write(d.join("plain.txt"), b"x").unwrap();
    let file = fixtures().join("downlight.ies");
    let file = file.to_str().unwrap();
    let scene = fixtures().join("office.toml").display().to_string();
    let road = fixtures().join("road.toml").display().to_string();
    // -o given a folder: the same message from every command.
    for args in [
        &["convert", file, "-o", "folder"][..],
        &["synth", "lambertian", "--lumens", "1000", "-o", "folder"],
        &["map", file, "-o", "folder"],
        &[
            "grid",
            file,
            "--height",
            "3",
            "--x=0:1:2",
            "--y=0:1:2",
            "-o",
            "folder",
        ],
        &["shape", file, "--cone-deg", "30", "-o", "folder"],
        &["plot", file, "-o", "folder"],
        &["compare", file, file, "-o", "folder"],
        &["report", file, "-o", "folder"],
        &["scene", &scene, "-o", "folder"],
        &["road", &road, "-o", "folder"],
    ] {
        let line = fails(d, args);
        assert!(
            line.contains("is a folder; -o names a file") && line.contains("--out-dir"),
            "{args:?}: {line}"
        );
    }
    // -o with several inputs: --out-dir is the way.
    let line = fails(d, &["convert", "--to", "ldt", "-o", "folder", file, file]);
    assert!(line.contains("--out-dir DIR"), "{line}");
    // --out-dir given a file.
    for args in [
        &["convert", "--to", "ldt", "--out-dir", "plain.txt", file][..],
        &["report", "--out-dir", "plain.txt", file],
        &["scene", &scene, "--out-dir", "plain.txt"],
    ] {
        let line = fails(d, args);
        assert!(
            line.contains("is a file; --out-dir names a folder"),
            "{args:?}: {line}"
        );
    }
    // --out-dir given stdout.
    let line = fails(d, &["scene", &scene, "--out-dir", "-"]);
    assert!(line.contains("--out-dir names a folder"), "{line}");
    // --out-dir needs --to.
    let line = fails(d, &["convert", "--out-dir", "folder", file]);
    assert!(line.contains("needs --to"), "{line}");
    ok(d, &["convert", file, "-o", "folder/one.ldt"]);
    assert!(d.join("folder/one.ldt").is_file());
}

#[test]
fn verbose_adds_notes_and_quiet_silences_warnings() {
    let dir = tmp();
    let d = dir.path();
    let input = batch_folder(d);
    let r = ok(d, &["-v", "batch", input.to_str().unwrap()]);
    let notes: Vec<&str> = r
        .stderr
        .lines()
        .filter(|l| l.starts_with("note: "))
        .collect();
    assert!(
        notes
            .iter()
            .any(|l| l.contains("downlight.ies") && l.ends_with(" ms")),
        "per-file timing:\n{r:?}"
    );
    assert!(
        notes.last().is_some_and(|l| l.contains("rows from")),
        "{r:?}"
    );
    // Without -v, no notes.
    let r = ok(d, &["batch", input.to_str().unwrap()]);
    assert!(r.stderr.is_empty(), "{r:?}");
    // -v on convert --out-dir: one ok line per file.
    let r = ok(
        d,
        &["convert", "--to", "ies", "--out-dir", "out", "in", "-v"],
    );
    assert_eq!(
        r.stdout.lines().filter(|l| l.starts_with("ok ")).count(),
        6,
        "{r:?}"
    );
    // -q and -v together make no sense.
    let r = run(d, &["-q", "-v", "batch", "in"]);
    assert_eq!(r.code, Some(2), "{r:?}");
}

/// `plot -` and `compare … -` read stdin: the same picture and table as the
/// file gives, the file called `<stdin>`; a second `-` is refused before
/// anything is read.
#[test]
fn plot_and_compare_read_stdin() {
    let dir = tmp();
    let d = dir.path();
    let a = fixtures().join("downlight.ies");
    let a = a.to_str().unwrap();
    let b = fixtures().join("wallwasher.ldt");
    let b = b.to_str().unwrap();
    // plot -: a PNG of the requested size, an SVG with the file's title.
    let r = run_stdin(
        d,
        &["plot", "-", "-o", "p.png", "--size", "400,300"],
        &fixture_bytes("wallwasher.ldt"),
    );
    assert!(r.ok(), "{r:?}");
    assert_eq!(
        png_size(&std::fs::read(d.join("p.png")).unwrap()),
        (400, 300)
    );
    let r = run_stdin(
        d,
        &["plot", "-", "-o", "p.svg"],
        &fixture_bytes("downlight.ies"),
    );
    assert!(r.ok(), "{r:?}");
    let svg = assert_svg(&d.join("p.svg"));
    assert!(svg.contains("Recessed round LED downlight"), "title");
    // Overlay with stdin as one of the files, and stdin to stdout.
    let r = run_stdin(
        d,
        &["plot", a, "-", "-o", "-"],
        &fixture_bytes("wallwasher.ldt"),
    );
    assert!(r.ok() && r.stdout.starts_with("<svg"), "{r:?}");
    assert!(r.stdout.contains("&lt;stdin&gt;") || r.stdout.contains("<stdin>"));
    // compare: the values of the file, under the name <stdin>.
    let from_files = json(&ok(d, &["compare", a, b, "--format", "json"]));
    let r = run_stdin(
        d,
        &["compare", a, "-", "--format", "json"],
        &fixture_bytes("wallwasher.ldt"),
    );
    assert!(r.ok(), "{r:?}");
    let from_stdin = json(&r);
    assert_eq!(
        from_stdin["files"],
        serde_json::json!(["downlight.ies", "<stdin>"])
    );
    assert_eq!(from_stdin["rows"], from_files["rows"]);
    // stdin first: the reference.
    let r = run_stdin(d, &["compare", "-", b], &fixture_bytes("downlight.ies"));
    assert!(r.ok(), "{r:?}");
    assert!(
        r.stdout.lines().next().unwrap().contains("<stdin>"),
        "{r:?}"
    );
    // At most one `-`.
    for args in [
        &["compare", "-", "-"][..],
        &["plot", "-", "-", "-o", "x.svg"],
    ] {
        let r = run_stdin(d, args, &fixture_bytes("downlight.ies"));
        assert_eq!(r.code, Some(1), "{args:?}: {r:?}");
        assert!(
            r.first_err_line()
                .starts_with("error: `-` (stdin) can be given once"),
            "{args:?}: {r:?}"
        );
    }
    assert!(!d.join("x.svg").exists());
}
