//! Regressions of the file-system classes of issue 11: what the library reads
//! and writes on disk. Special files are refused without blocking, `TILT=`
//! stays inside the photometric file's folder and never echoes the file it
//! names, TILT factors are finite and non-negative, scene files obey the size
//! cap, and writing leaves no temporary file behind.

use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::Duration;

use gonio::Error;
use gonio::error::ParseErrorKind;
use gonio::format::ReadOptions;
use gonio::model::Header;

mod common;
#[cfg(unix)]
use common::mkfifo;

/// Far longer than any of these reads takes; a read that blocks never ends.
const PATIENCE: Duration = Duration::from_secs(20);

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures")
        .join(name)
}

/// The downlight fixture with its `TILT=NONE` line replaced by `tilt`.
fn ies_with_tilt(tilt: &str) -> String {
    let text = std::fs::read_to_string(fixture("downlight.ies")).expect("fixture");
    assert!(text.contains("TILT=NONE"));
    text.replace("TILT=NONE", tilt)
}

const TILT_BLOCK: &str = "1\n3\n0 45 90\n1.0 0.9 0.8\n";

/// Runs `f` on another thread and fails the test if it does not return in
/// time (the thread is left blocked; the test process ends anyway).
fn within_patience<T: Send + 'static>(what: &str, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    rx.recv_timeout(PATIENCE)
        .unwrap_or_else(|_| panic!("{what} blocked for more than {PATIENCE:?}"))
}

fn read_default(path: &Path) -> gonio::Result<gonio::Photometry> {
    gonio::format::read_with(path, &ReadOptions::default())
}

fn tilt_table(p: &gonio::Photometry) -> Option<gonio::model::TiltTable> {
    match p.header() {
        Header::Ies(h) => h.tilt.table().cloned(),
        Header::Ldt(_) => None,
    }
}

fn warnings(p: &gonio::Photometry) -> String {
    p.warnings()
        .iter()
        .map(ToString::to_string)
        .collect::<Vec<_>>()
        .join("\n")
}

#[track_caller]
fn assert_not_regular(result: gonio::Result<gonio::Photometry>, kind: &str) {
    match result {
        Err(Error::Io { source, .. }) => {
            let text = source.to_string();
            assert!(
                text.contains(kind) && text.contains("not a regular file"),
                "{text}"
            );
        }
        other => panic!("expected an I/O refusal naming {kind}, got {other:?}"),
    }
}

#[cfg(unix)]
#[test]
fn a_fifo_is_refused_at_once() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("lamp.ies");
    mkfifo(&fifo);
    let result = within_patience("reading a FIFO", move || read_default(&fifo));
    assert_not_regular(result, "FIFO");
}

#[test]
fn a_folder_is_refused_as_a_folder() {
    let dir = tempfile::tempdir().unwrap();
    let folder = dir.path().join("lamp.ies");
    std::fs::create_dir(&folder).unwrap();
    assert_not_regular(read_default(&folder), "directory");
}

#[cfg(unix)]
#[test]
fn devices_are_refused_without_reading() {
    // /dev/zero would never end; the size cap would stop it, but it must not
    // even be opened for reading as a photometric file.
    for device in ["/dev/zero", "/dev/null"] {
        if Path::new(device).exists() {
            let result =
                within_patience("reading a device", move || read_default(Path::new(device)));
            assert_not_regular(result, "character device");
        }
    }
}

#[cfg(unix)]
#[test]
fn a_fifo_as_tilt_file_is_a_warning_not_a_hang() {
    let dir = tempfile::tempdir().unwrap();
    mkfifo(&dir.path().join("lamp.tilt"));
    let ies = dir.path().join("lamp.ies");
    std::fs::write(&ies, ies_with_tilt("TILT=lamp.tilt")).unwrap();
    let p = within_patience("a FIFO TILT file", move || read_default(&ies)).expect("reads");
    assert!(tilt_table(&p).is_none());
    let w = warnings(&p);
    assert!(w.contains("lamp.tilt") && w.contains("FIFO"), "{w}");
}

#[test]
fn a_tilt_file_next_to_the_ies_file_is_used() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("tilts")).unwrap();
    std::fs::write(dir.path().join("tilts/lamp.tilt"), TILT_BLOCK).unwrap();
    let ies = dir.path().join("lamp.ies");
    // `..` that stays inside the folder is fine.
    std::fs::write(&ies, ies_with_tilt("TILT=tilts/../tilts/lamp.tilt")).unwrap();
    let p = read_default(&ies).expect("reads");
    let table = tilt_table(&p).expect("TILT table read");
    assert_eq!(table.factors, vec![1.0, 0.9, 0.8]);
    assert!(p.warnings().is_empty(), "{}", warnings(&p));
}

/// An IES file in `dir/lamps/` whose `TILT=` names `reference`, with a valid
/// TILT file at `dir/outside.tilt`.
fn outside_case(dir: &Path, reference: &str) -> PathBuf {
    std::fs::create_dir_all(dir.join("lamps")).unwrap();
    std::fs::write(dir.join("outside.tilt"), TILT_BLOCK).unwrap();
    let ies = dir.join("lamps/lamp.ies");
    std::fs::write(&ies, ies_with_tilt(&format!("TILT={reference}"))).unwrap();
    ies
}

#[test]
fn tilt_files_outside_the_folder_are_refused_unless_allowed() {
    let dir = tempfile::tempdir().unwrap();
    let absolute = dir.path().join("outside.tilt");
    let mut references = vec![
        "../outside.tilt".to_owned(),
        absolute.to_str().unwrap().to_owned(),
    ];
    #[cfg(unix)]
    {
        std::fs::create_dir_all(dir.path().join("lamps")).unwrap();
        std::os::unix::fs::symlink(&absolute, dir.path().join("lamps/link.tilt")).unwrap();
        references.push("link.tilt".to_owned());
    }
    for reference in &references {
        let ies = outside_case(dir.path(), reference);
        let p = read_default(&ies).expect("reads");
        assert!(tilt_table(&p).is_none(), "TILT={reference} was read");
        let w = warnings(&p);
        assert!(
            w.contains("outside the photometric file's folder"),
            "TILT={reference}: {w}"
        );
        let allowed = ReadOptions {
            allow_tilt_outside: true,
            ..ReadOptions::default()
        };
        let p = gonio::format::read_with(&ies, &allowed).expect("reads");
        assert!(
            tilt_table(&p).is_some(),
            "TILT={reference} allowed: {}",
            warnings(&p)
        );
    }
}

#[test]
fn tilt_warnings_never_quote_the_tilt_file() {
    let dir = tempfile::tempdir().unwrap();
    let secret = "hunter2-SECRET";
    for (i, text) in [
        format!("{secret}\n"),
        format!("1\n2\n0 90\n1 {secret}\n"),
        format!("root:x:0:0:{secret}:/root:/bin/bash\n"),
    ]
    .iter()
    .enumerate()
    {
        let name = format!("t{i}.tilt");
        std::fs::write(dir.path().join(&name), text).unwrap();
        let ies = dir.path().join(format!("lamp{i}.ies"));
        std::fs::write(&ies, ies_with_tilt(&format!("TILT={name}"))).unwrap();
        let p = read_default(&ies).expect("reads");
        let w = warnings(&p);
        assert!(w.contains(&name) && w.contains("not used"), "{w}");
        assert!(!w.contains("hunter2") && !w.contains("root:"), "{w}");
    }
}

#[test]
fn negative_tilt_factors_are_refused() {
    // Inside the file: a located refusal.
    let text = ies_with_tilt("TILT=INCLUDE\n1\n3\n0 45 90\n1 -1 0.5");
    let e = gonio::parse(text.as_bytes(), gonio::model::Format::Ies).unwrap_err();
    assert!(matches!(e.kind, ParseErrorKind::OutOfRange { .. }), "{e}");
    assert_eq!(e.line, 15, "{e}");
    // In a TILT file: not used, and a warning says why.
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("neg.tilt"), "1\n2\n0 90\n-1 -1\n").unwrap();
    let ies = dir.path().join("lamp.ies");
    std::fs::write(&ies, ies_with_tilt("TILT=neg.tilt")).unwrap();
    let p = read_default(&ies).expect("reads");
    assert!(tilt_table(&p).is_none());
    assert!(warnings(&p).contains("0 or more"), "{}", warnings(&p));
    // Non-finite factors were already refused; keep it so.
    let text = ies_with_tilt("TILT=INCLUDE\n1\n2\n0 90\n1 inf");
    assert!(gonio::parse(text.as_bytes(), gonio::model::Format::Ies).is_err());
}

#[test]
fn zero_tilt_factors_warn() {
    let text = ies_with_tilt("TILT=INCLUDE\n1\n3\n0 45 90\n1 0.5 0");
    let p = gonio::parse(text.as_bytes(), gonio::model::Format::Ies).expect("reads");
    assert!(warnings(&p).contains("factor is 0"), "{}", warnings(&p));
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("zero.tilt"), "1\n2\n0 90\n1 0\n").unwrap();
    let ies = dir.path().join("lamp.ies");
    std::fs::write(&ies, ies_with_tilt("TILT=zero.tilt")).unwrap();
    let p = read_default(&ies).expect("reads");
    assert!(tilt_table(&p).is_some());
    assert!(warnings(&p).contains("is 0"), "{}", warnings(&p));
}

#[test]
fn scene_files_obey_the_size_cap() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("big.toml");
    let mut text = String::from("# padding\n");
    while text.len() < 4096 {
        text.push_str("# more padding to grow the file past the cap\n");
    }
    std::fs::write(&scene, &text).unwrap();
    match gonio::illuminance::SceneSpec::from_file_with(&scene, 1024) {
        Err(Error::TooLarge { limit_bytes, .. }) => assert_eq!(limit_bytes, 1024),
        other => panic!("expected TooLarge, got {other:?}"),
    }
}

#[cfg(unix)]
#[test]
fn a_fifo_scene_file_is_refused_at_once() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("scene.toml");
    mkfifo(&fifo);
    let result = within_patience("reading a FIFO scene", move || {
        gonio::illuminance::SceneSpec::from_file(&fifo)
    });
    assert!(
        matches!(&result, Err(Error::Io { source, .. }) if source.to_string().contains("FIFO")),
        "{result:?}"
    );
}

#[test]
fn writing_leaves_only_the_target() {
    let dir = tempfile::tempdir().unwrap();
    let p = gonio::read(fixture("downlight.ies")).unwrap();
    for _ in 0..3 {
        // New target, then existing targets (replaced through a rename).
        gonio::write(dir.path().join("a.ldt"), &p, &Default::default()).unwrap();
        gonio::write(dir.path().join("b.ies"), &p, &Default::default()).unwrap();
    }
    let mut names: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    names.sort();
    assert_eq!(names, ["a.ldt", "b.ies"]);
    assert!(gonio::read(dir.path().join("a.ldt")).is_ok());
}

#[test]
fn stale_temporaries_are_recognised_and_removed() {
    let dir = tempfile::tempdir().unwrap();
    // What a writer killed between its link and its rename leaves behind.
    let stale = dir.path().join(".lamp.ldt.gonio-4294967295-7.tmp");
    std::fs::write(&stale, b"partial").unwrap();
    std::fs::write(dir.path().join("keep.ldt"), b"x").unwrap();
    assert!(gonio::format::is_temporary_name(stale.file_name().unwrap()));
    assert!(!gonio::format::is_temporary_name("keep.ldt".as_ref()));
    if cfg!(target_os = "linux") {
        assert_eq!(
            gonio::format::remove_stale_temporaries(dir.path()).unwrap(),
            1
        );
        assert!(!stale.exists());
    }
    assert!(dir.path().join("keep.ldt").exists());
}
