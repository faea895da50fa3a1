//! The command line never loses an input, never blocks on a special file,
//! never leaves temporary files behind, and checks its outputs before it
//! writes the first one (issue 11). The real binary, in temporary folders.

use std::io::{BufRead as _, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

#[cfg(unix)]
use crate::common::mkfifo;
use crate::support::{Run, fixtures};

fn fixture(name: &str) -> PathBuf {
    fixtures().join(name)
}

/// Far longer than any of these runs takes; one that blocks never ends.
const PATIENCE: Duration = Duration::from_secs(60);

fn gonio(dir: &Path, args: &[&str]) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_gonio"));
    c.args(args).current_dir(dir).stdin(Stdio::null());
    c
}

/// Runs `gonio ARGS` in `dir` with stdin closed, killing it and failing the test if it takes
/// longer than [`PATIENCE`] (a read blocked on a FIFO).
fn run(dir: &Path, args: &[&str]) -> Run {
    let mut child = gonio(dir, args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run gonio");
    let start = Instant::now();
    loop {
        if child.try_wait().expect("wait").is_some() {
            break;
        }
        if start.elapsed() > PATIENCE {
            let _ = child.kill();
            panic!("gonio {args:?} blocked for more than {PATIENCE:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let out = child.wait_with_output().expect("output");
    Run {
        code: out.status.code(),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

fn copy(from: &Path, to: &Path) {
    std::fs::copy(from, to).unwrap_or_else(|e| panic!("{}: {e}", to.display()));
}

fn files_in(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

// ---------------------------------------------------------------- inputs

#[test]
fn convert_never_writes_onto_an_input() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    copy(&fixture("downlight.ies"), &d.join("lamp.IES"));
    copy(&fixture("downlight.ies"), &d.join("lamp.ies"));
    copy(&fixture("wallwasher.ldt"), &d.join("x.ldt"));
    copy(&fixture("wallwasher.ldt"), &d.join("x.eul"));
    let before: Vec<Vec<u8>> = ["lamp.IES", "lamp.ies", "x.ldt", "x.eul"]
        .iter()
        .map(|n| std::fs::read(d.join(n)).unwrap())
        .collect();
    for to in ["ies", "ldt"] {
        let r = run(d, &["convert", "--to", to, "--out-dir", ".", "."]);
        assert_eq!(r.code, Some(1), "an input would be overwritten:\n{r:?}");
        assert!(
            r.stderr.contains("is the input file") && r.stdout.contains("not overwritten"),
            "{r:?}"
        );
        for (name, bytes) in ["lamp.IES", "lamp.ies", "x.ldt", "x.eul"]
            .iter()
            .zip(&before)
        {
            assert_eq!(
                &std::fs::read(d.join(name)).unwrap(),
                bytes,
                "--to {to}: input {name} changed"
            );
        }
    }
}

#[test]
fn colliding_outputs_get_distinct_names_and_a_note() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::create_dir_all(d.join("in")).unwrap();
    copy(&fixture("wallwasher.ldt"), &d.join("in/x.eul"));
    copy(&fixture("wallwasher.ldt"), &d.join("in/x.ldt"));
    // Differ only in case: one file on a case-insensitive filesystem.
    copy(&fixture("downlight.ies"), &d.join("in/Lamp.ies"));
    copy(&fixture("downlight.ies"), &d.join("in/lamp.IES"));
    let r = run(d, &["convert", "--to", "ldt", "--out-dir", "out", "in"]);
    assert_eq!(r.code, Some(0), "{r:?}");
    assert_eq!(r.stderr.matches("note:").count(), 2, "{r:?}");
    let out = files_in(&d.join("out"));
    assert_eq!(out.len(), 4, "{out:?}");
    let lower: std::collections::HashSet<String> = out.iter().map(|n| n.to_lowercase()).collect();
    assert_eq!(lower.len(), 4, "outputs differ only in case: {out:?}");
    for name in &out {
        let r = run(d, &["validate", &format!("out/{name}")]);
        assert_eq!(r.code, Some(0), "{r:?}");
    }
}

#[test]
fn convert_in_out_refuses_the_same_file() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    copy(&fixture("downlight.ies"), &d.join("a.ies"));
    let before = std::fs::read(d.join("a.ies")).unwrap();
    #[cfg(unix)]
    std::os::unix::fs::symlink("a.ies", d.join("link.ies")).unwrap();
    #[cfg(not(unix))]
    copy(&d.join("a.ies"), &d.join("link.ies"));
    for args in [
        &["convert", "a.ies", "./a.ies"][..],
        &["convert", "link.ies", "a.ies"],
        // Any single-output command: a PFM map would replace the input.
        &["map", "a.ies", "-o", "a.ies"],
    ] {
        if args[1] == "link.ies" && cfg!(not(unix)) {
            continue;
        }
        let r = run(d, args);
        assert_eq!(r.code, Some(1), "{args:?}: {r:?}");
        assert!(r.stderr.starts_with("error:"), "{r:?}");
        assert!(r.stderr.contains("input file itself"), "{r:?}");
        assert_eq!(std::fs::read(d.join("a.ies")).unwrap(), before, "{args:?}");
    }
}

// ---------------------------------------------------------- interruptions

/// A catalogue of `n` files big enough that converting it takes a while.
fn catalogue(dir: &Path, n: usize) {
    std::fs::create_dir_all(dir).unwrap();
    let source = std::fs::read(fixture("wallwasher.ldt")).unwrap();
    for i in 0..n {
        std::fs::write(dir.join(format!("lamp-{i:05}.ldt")), &source).unwrap();
    }
}

#[cfg(unix)]
fn signal(child: &std::process::Child, name: &str) {
    let status = Command::new("kill")
        .args([&format!("-{name}"), &child.id().to_string()])
        .status()
        .expect("kill");
    assert!(status.success());
}

#[cfg(unix)]
/// Every file in `out` is a complete output: named as one, never a temporary,
/// and one that reads back.
fn assert_only_complete_outputs(d: &Path, out: &Path, how: &str) -> usize {
    let names = if out.exists() {
        files_in(out)
    } else {
        Vec::new()
    };
    for name in &names {
        assert!(
            name.starts_with("lamp-") && name.ends_with(".ies") && !name.contains(".tmp"),
            "{how}: left {name} in the output folder"
        );
    }
    // Spot-check that outputs are whole (a few, to keep the test quick).
    for name in names.iter().step_by(97) {
        let r = run(d, &["validate", &out.join(name).to_string_lossy()]);
        assert_eq!(r.code, Some(0), "{how}: {name} is not whole:\n{r:?}");
    }
    names.len()
}

#[cfg(unix)]
#[test]
fn an_interrupted_conversion_leaves_no_temporary_files() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    catalogue(&d.join("in"), 3000);
    let mut interrupted = 0;
    for (i, how) in ["KILL", "TERM", "INT", "KILL", "KILL"].iter().enumerate() {
        // A fresh folder each time: every output is new, so no temporary
        // name ever exists (see `write_atomic`).
        let out = d.join(format!("out{i}"));
        let mut child = gonio(d, &["convert", "--to", "ies", "--out-dir"])
            .arg(&out)
            .arg("in")
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("spawn");
        // Wait until it is writing, then interrupt it.
        let start = Instant::now();
        while !out.exists() || files_in(&out).len() < 50 * (i + 1) {
            if child.try_wait().unwrap().is_some() || start.elapsed() > PATIENCE {
                break;
            }
            std::thread::sleep(Duration::from_millis(2));
        }
        signal(&child, how);
        let status = child.wait().unwrap();
        let written = assert_only_complete_outputs(d, &out, how);
        if !status.success() && written < 3000 {
            interrupted += 1;
        }
    }
    assert!(
        interrupted > 0,
        "no run was interrupted mid-way; test too slow?"
    );
}

#[cfg(unix)]
#[test]
fn a_killed_run_over_existing_outputs_leaves_only_recognisable_temporaries() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    catalogue(&d.join("in"), 3000);
    let r = run(d, &["convert", "--to", "ies", "--out-dir", "out", "in"]);
    assert_eq!(r.code, Some(0), "{r:?}");
    for round in 0..3 {
        // Every output now exists, so each is replaced through a temporary
        // name for the two calls of link and rename.
        let mut child = gonio(d, &["convert", "--to", "ies", "--out-dir", "out", "in"])
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("spawn");
        std::thread::sleep(Duration::from_millis(100 + 50 * round));
        let _ = child.kill(); // SIGKILL
        let _ = child.wait();
        for name in files_in(&d.join("out")) {
            let temporary = gonio::format::is_temporary_name(name.as_ref());
            assert!(
                temporary || (name.starts_with("lamp-") && name.ends_with(".ies")),
                "left {name} in the output folder"
            );
        }
    }
    // The next run clears whatever the killed ones left.
    let r = run(d, &["convert", "--to", "ies", "--out-dir", "out", "in"]);
    assert_eq!(r.code, Some(0), "{r:?}");
    if cfg!(target_os = "linux") {
        let out = files_in(&d.join("out"));
        assert_eq!(out.len(), 3000, "{:?}", &out[..out.len().min(5)]);
    }
}

#[test]
fn stale_temporaries_of_a_killed_run_are_removed() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    catalogue(&d.join("in"), 3);
    std::fs::create_dir_all(d.join("out")).unwrap();
    // What a run killed between link and rename leaves: a dead process's id.
    let stale = d.join("out/.lamp-00000.ies.gonio-4294967295-0.tmp");
    std::fs::write(&stale, b"partial").unwrap();
    let r = run(d, &["convert", "--to", "ies", "--out-dir", "out", "in"]);
    assert_eq!(r.code, Some(0), "{r:?}");
    if cfg!(target_os = "linux") {
        assert!(!stale.exists(), "stale temporary kept");
    }
    // Readers never take a temporary for an input.
    let r = run(d, &["validate", "out"]);
    assert_eq!(r.code, Some(0), "{r:?}");
    assert!(!r.stdout.contains(".tmp"), "{r:?}");
    // Commands with one output tidy its folder too.
    for (args, name) in [
        (
            &["convert", "in/lamp-00000.ldt", "out/one.ies"][..],
            "one.ies",
        ),
        (&["plot", "in/lamp-00000.ldt", "-o", "out/p.svg"], "p.svg"),
        (
            &["map", "in/lamp-00000.ldt", "-o", "out/m.pfm", "--size", "8"],
            "m.pfm",
        ),
    ] {
        let stale = d.join(format!("out/.{name}.gonio-4294967295-3.tmp"));
        std::fs::write(&stale, b"partial").unwrap();
        let r = run(d, args);
        assert_eq!(r.code, Some(0), "{args:?}: {r:?}");
        if cfg!(target_os = "linux") {
            assert!(!stale.exists(), "{args:?}: stale temporary kept");
        }
    }
}

// ----------------------------------------------------------- special files

#[cfg(unix)]
#[test]
fn fifos_are_refused_and_never_block() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::create_dir_all(d.join("cat")).unwrap();
    copy(&fixture("downlight.ies"), &d.join("cat/a.ies"));
    mkfifo(&d.join("cat/pipe.ies"));
    mkfifo(&d.join("pipe.ldt"));

    let r = run(d, &["batch", "cat"]);
    assert_eq!(r.code, Some(1), "{r:?}");
    assert_eq!(r.stdout.lines().count(), 3, "header and two rows:\n{r:?}");
    assert!(r.stdout.contains("FIFO"), "{r:?}");

    let r = run(d, &["validate", "cat", "pipe.ldt"]);
    assert_eq!(r.code, Some(1), "{r:?}");
    assert!(r.stdout.contains("ok cat/a.ies"), "{r:?}");
    assert_eq!(r.stdout.matches("refused").count(), 2, "{r:?}");

    let r = run(d, &["convert", "--to", "ldt", "--out-dir", "out", "cat"]);
    assert_eq!(r.code, Some(1), "{r:?}");
    assert_eq!(files_in(&d.join("out")), ["a.ldt"]);

    for args in [
        &["info", "pipe.ldt"][..],
        &[
            "grid",
            "pipe.ldt",
            "--height",
            "3",
            "--x=-1:1:3",
            "--y=-1:1:3",
        ],
        &["convert", "pipe.ldt", "x.ies"],
        &["plot", "pipe.ldt", "-o", "x.svg"],
    ] {
        let r = run(d, args);
        assert_eq!(r.code, Some(1), "{args:?}: {r:?}");
        assert!(r.stderr.contains("FIFO"), "{args:?}: {r:?}");
    }
}

#[cfg(unix)]
#[test]
fn a_fifo_tilt_file_or_scene_luminaire_never_blocks() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    mkfifo(&d.join("lamp.tilt"));
    let text = std::fs::read_to_string(fixture("downlight.ies"))
        .unwrap()
        .replace("TILT=NONE", "TILT=lamp.tilt");
    std::fs::write(d.join("lamp.ies"), text).unwrap();
    let r = run(d, &["validate", "-v", "lamp.ies"]);
    assert_eq!(r.code, Some(0), "{r:?}");
    assert!(r.stdout.contains("FIFO"), "{r:?}");

    mkfifo(&d.join("pipe.ies"));
    std::fs::write(
        d.join("scene.toml"),
        "[[luminaire]]\nfile = \"pipe.ies\"\nposition = [0.0, 0.0, 3.0]\n\n\
         [[plane]]\nname = \"floor\"\norigin = [-1.0, -1.0, 0.0]\nu = [2.0, 0.0, 0.0]\n\
         v = [0.0, 2.0, 0.0]\nnu = 3\nnv = 3\n",
    )
    .unwrap();
    let r = run(d, &["scene", "scene.toml"]);
    assert_eq!(r.code, Some(1), "{r:?}");
    assert!(r.stderr.contains("FIFO"), "{r:?}");

    mkfifo(&d.join("pipe.toml"));
    let r = run(d, &["scene", "pipe.toml"]);
    assert_eq!(r.code, Some(1), "{r:?}");
    assert!(r.stderr.contains("FIFO"), "{r:?}");
}

#[cfg(unix)]
#[test]
fn an_unreadable_subfolder_is_an_error_row() {
    use std::os::unix::fs::PermissionsExt as _;
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::create_dir_all(d.join("cat/locked")).unwrap();
    copy(&fixture("downlight.ies"), &d.join("cat/a.ies"));
    copy(&fixture("downlight.ies"), &d.join("cat/locked/b.ies"));
    copy(&fixture("wallwasher.ldt"), &d.join("cat/z.ldt"));
    let locked = d.join("cat/locked");
    std::fs::set_permissions(&locked, std::fs::Permissions::from_mode(0o000)).unwrap();
    let r = if std::fs::read_dir(&locked).is_err() {
        run(d, &["batch", "cat"])
    } else {
        // Root reads any folder: run as nobody, where setpriv is there.
        std::fs::set_permissions(d, std::fs::Permissions::from_mode(0o755)).unwrap();
        let mut child = match Command::new("setpriv")
            .args(["--reuid=65534", "--regid=65534", "--clear-groups"])
            .arg(env!("CARGO_BIN_EXE_gonio"))
            .args(["batch", "cat"])
            .current_dir(d)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
        {
            Ok(child) => child,
            Err(e) => {
                eprintln!("cannot drop root to test an unreadable folder ({e}); skipping");
                return;
            }
        };
        let _ = child.stdin.take();
        let out = child.wait_with_output().unwrap();
        if matches!(out.status.code(), Some(126 | 127)) || out.stderr.starts_with(b"setpriv:") {
            eprintln!(
                "cannot run gonio as nobody ({}); skipping",
                String::from_utf8_lossy(&out.stderr).trim()
            );
            return;
        }
        Run {
            code: out.status.code(),
            stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
            stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
        }
    };
    std::fs::set_permissions(&locked, std::fs::Permissions::from_mode(0o755)).unwrap();
    assert_eq!(r.code, Some(1), "{r:?}");
    assert_eq!(r.stdout.lines().count(), 4, "{r:?}");
    assert!(
        r.stdout.contains("cat/locked") && r.stdout.contains("folder not searched"),
        "{r:?}"
    );
    assert!(r.stdout.contains("cat/a.ies,ies"), "{r:?}");
    assert!(
        r.stdout.contains("cat/z.ldt,ldt"),
        "the rest goes on:\n{r:?}"
    );
}

#[test]
fn the_scene_file_obeys_max_file_mib() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    copy(&fixture("downlight.ies"), &d.join("downlight.ies"));
    let mut text = std::fs::read_to_string(fixture("office.toml")).unwrap();
    let padding = "# padding to grow the scene file past one MiB\n";
    text.push_str(&padding.repeat(2 * 1024 * 1024 / padding.len()));
    std::fs::write(d.join("big.toml"), text).unwrap();
    let r = run(d, &["scene", "big.toml", "--max-file-mib", "1"]);
    assert_eq!(r.code, Some(1), "{r:?}");
    assert!(r.stderr.contains("limit"), "{r:?}");
    assert!(r.stdout.is_empty(), "{r:?}");
}

#[test]
fn allow_tilt_outside_lets_the_tilt_file_leave_its_folder() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::create_dir_all(d.join("lamps")).unwrap();
    std::fs::write(d.join("shared.tilt"), "1\n2\n0 90\n1 0.5\n").unwrap();
    let text = std::fs::read_to_string(fixture("downlight.ies"))
        .unwrap()
        .replace("TILT=NONE", "TILT=../shared.tilt");
    std::fs::write(d.join("lamps/lamp.ies"), text).unwrap();
    let r = run(d, &["validate", "-v", "lamps/lamp.ies"]);
    assert_eq!(r.code, Some(0), "{r:?}");
    assert!(r.stdout.contains("outside"), "{r:?}");
    assert!(r.stdout.contains("--allow-tilt-outside"), "{r:?}");
    let r = run(
        d,
        &["validate", "-v", "--allow-tilt-outside", "lamps/lamp.ies"],
    );
    assert_eq!(r.code, Some(0), "{r:?}");
    assert!(!r.stdout.contains("warning"), "{r:?}");
}

#[test]
fn negative_tilt_factors_never_give_negative_lux() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("neg.tilt"), "1\n2\n0 90\n-1 -1\n").unwrap();
    let text = std::fs::read_to_string(fixture("downlight.ies"))
        .unwrap()
        .replace("TILT=NONE", "TILT=neg.tilt");
    std::fs::write(d.join("lamp.ies"), text).unwrap();
    let r = run(
        d,
        &[
            "grid",
            "lamp.ies",
            "--height",
            "2",
            "--x=-1:1:3",
            "--y=-1:1:3",
            "--format",
            "csv",
        ],
    );
    assert_eq!(r.code, Some(0), "{r:?}");
    for line in r.stdout.lines().skip(1) {
        let lux: f64 = line.rsplit(',').next().unwrap().parse().unwrap();
        assert!(lux >= 0.0, "{line}");
    }
}

// ------------------------------------------------------ outputs checked first

#[test]
fn a_bad_plot_path_fails_before_any_output() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    copy(&fixture("downlight.ies"), &d.join("a.ies"));
    copy(&fixture("downlight.ies"), &d.join("downlight.ies"));
    copy(&fixture("office.toml"), &d.join("office.toml"));
    std::fs::write(d.join("a-file"), b"").unwrap();
    let grid = ["grid", "a.ies", "--height", "3", "--x=-2:2:5", "--y=-2:2:5"];
    for plot in ["missing/x.png", "x.txt", "."] {
        let mut args = grid.to_vec();
        args.extend(["--plot", plot]);
        let r = run(d, &args);
        assert_eq!(r.code, Some(1), "{args:?}: {r:?}");
        assert!(
            r.stdout.is_empty(),
            "{args:?}: output before the failure:\n{r:?}"
        );
    }
    // A plot folder that cannot be made (a file is in the way).
    let r = run(d, &["scene", "office.toml", "--out-dir", "a-file/maps"]);
    assert_eq!(r.code, Some(1), "{r:?}");
    assert!(r.stdout.is_empty(), "{r:?}");
    for args in [
        &["plot", "a.ies", "-o", "missing/x.svg"][..],
        &["map", "a.ies", "-o", "missing/x.pfm"],
    ] {
        let r = run(d, args);
        assert_eq!(r.code, Some(1), "{args:?}: {r:?}");
        assert!(r.stderr.contains("does not exist"), "{args:?}: {r:?}");
    }
}

#[test]
fn the_plot_is_written_when_stdout_closes_early() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    copy(&fixture("downlight.ies"), &d.join("a.ies"));
    copy(&fixture("downlight.ies"), &d.join("downlight.ies"));
    copy(&fixture("office.toml"), &d.join("office.toml"));
    // Far more CSV than a pipe buffer holds, so writing it meets a closed pipe.
    for (args, plot) in [
        (
            vec![
                "grid",
                "a.ies",
                "--height",
                "3",
                "--x=-4:4:300",
                "--y=-4:4:300",
                "--plot",
                "g.png",
            ],
            d.join("g.png"),
        ),
        (
            vec![
                "scene",
                "office.toml",
                "--out-dir",
                "maps",
                "--plot-format",
                "svg",
            ],
            d.join("maps"),
        ),
    ] {
        let mut child = gonio(d, &args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("spawn");
        let mut first = String::new();
        BufReader::new(child.stdout.take().unwrap())
            .read_line(&mut first)
            .unwrap();
        // The reader is gone here, as with `| head -1`.
        let out = child.wait_with_output().unwrap();
        assert!(!first.is_empty());
        assert_eq!(
            out.status.code(),
            Some(0),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(plot.exists(), "{args:?}: plot not written");
        if plot.is_dir() {
            assert!(!files_in(&plot).is_empty(), "{args:?}: no maps");
        }
    }
}
