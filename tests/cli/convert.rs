//! `gonio convert`: one file and many, the edition asked for, the flux
//! kept, and no output left behind by a failure.

use super::support::*;

#[test]
fn convert_round_trip_keeps_flux_and_writes_the_asked_edition() {
    let dir = tmp();
    let d = dir.path();
    let src = copy_fixture("downlight.ies", d);
    let src = src.to_str().unwrap();
    ok(d, &["convert", src, "dl.ldt"]);
    ok(d, &["convert", "dl.ldt", "back.ies"]);
    ok(
        d,
        &["convert", "--ies-version", "2002", "dl.ldt", "back2002.ies"],
    );
    let flux = |f: &str| num(&info(d, f), "total_lumens");
    let original = flux(src);
    assert_eq!(info(d, "dl.ldt")["format"], "ldt");
    close(flux("dl.ldt"), original, 2e-3, "IES → LDT flux");
    close(flux("back.ies"), original, 2e-3, "IES → LDT → IES flux");
    let first = |f: &str| {
        std::fs::read_to_string(d.join(f))
            .expect("read")
            .lines()
            .next()
            .unwrap_or("")
            .to_owned()
    };
    assert_eq!(first("back.ies"), "IES:LM-63-2019");
    assert_eq!(first("back2002.ies"), "IESNA:LM-63-2002");
}

#[test]
fn convert_many_converts_the_good_and_leaves_nothing_for_the_bad() {
    let dir = tmp();
    let input = dir.path().join("in");
    let out = dir.path().join("out");
    std::fs::create_dir(&input).expect("mkdir");
    copy_fixture("downlight.ies", &input);
    copy_fixture("ldt/isym0_lf.ldt", &input);
    copy_fixture("ldt/isym4_wrapped_crlf.ldt", &input);
    write_broken(&input, "broken.ies");
    let r = run(
        dir.path(),
        &["convert", "--to", "ldt", "--out-dir", "out", "in"],
    );
    assert!(r.code.is_some_and(|c| c != 0), "{r:?}");
    assert!(
        r.stdout.contains("broken.ies"),
        "the bad file is reported:\n{r:?}"
    );
    let line = r.first_err_line();
    assert!(
        line.starts_with("error:") && line.contains("broken.ies") && line.contains("line 17"),
        "{r:?}"
    );
    let mut names: Vec<String> = std::fs::read_dir(&out)
        .expect("out dir")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        ["downlight.ldt", "isym0_lf.ldt", "isym4_wrapped_crlf.ldt"],
        "no partial or temporary file for the bad input"
    );
    for n in &names {
        let v = info(&out, n);
        assert_eq!(v["format"], "ldt", "{n}");
    }
    close(
        num(&info(&out, "downlight.ldt"), "total_lumens"),
        num(&info(&input, "downlight.ies"), "total_lumens"),
        2e-3,
        "converted flux",
    );
}

#[test]
fn convert_many_to_ies_succeeds_when_all_read() {
    let dir = tmp();
    let ldt = fixtures().join("ldt");
    let r = ok(
        dir.path(),
        &[
            "convert",
            "--to",
            "ies",
            "--out-dir",
            "out",
            ldt.to_str().unwrap(),
        ],
    );
    // Only warnings (coarse grids), each naming its file.
    assert!(
        r.stderr.lines().all(|l| l.starts_with("warning: ")),
        "{r:?}"
    );
    let count = std::fs::read_dir(dir.path().join("out"))
        .expect("out")
        .count();
    assert_eq!(count, std::fs::read_dir(&ldt).expect("ldt").count());
}

#[test]
fn failing_conversion_never_overwrites_the_output() {
    let dir = tmp();
    let d = dir.path();
    write_broken(d, "broken.ies");
    std::fs::write(d.join("keep.ldt"), b"KNOWN BYTES").expect("write");
    fails(d, &["convert", "broken.ies", "keep.ldt"]);
    assert_eq!(
        std::fs::read(d.join("keep.ldt")).expect("read"),
        b"KNOWN BYTES"
    );
    // Nor a bad output extension.
    std::fs::write(d.join("keep.txt"), b"KNOWN BYTES").expect("write");
    let good = fixtures().join("downlight.ies");
    let line = fails(d, &["convert", good.to_str().unwrap(), "keep.txt"]);
    assert!(line.contains("keep.txt"), "{line}");
    assert_eq!(
        std::fs::read(d.join("keep.txt")).expect("read"),
        b"KNOWN BYTES"
    );
    let leftovers: Vec<_> = std::fs::read_dir(d)
        .expect("dir")
        .map(|e| e.expect("entry").file_name())
        .filter(|n| n.to_string_lossy().ends_with(".tmp"))
        .collect();
    assert!(leftovers.is_empty(), "temporary files left: {leftovers:?}");
}

/// Conversion warnings (a type B table resampled into EULUMDAT) are shown on
/// stderr by default; `-q` silences them.
#[test]
fn convert_shows_warnings_by_default_and_q_silences_them() {
    let dir = tmp();
    let d = dir.path();
    std::fs::write(
        d.join("b.ies"),
        "IESNA:LM-63-2002\n[TEST] B\n[LUMINAIRE] Type B test\nTILT=NONE\n\
         1 1000 1 3 2 2 2 0 0 0\n1 1 10\n-90 0 90\n0 90\n0 100 0\n0 0 0\n",
    )
    .expect("write");
    let r = ok(d, &["convert", "b.ies", "b.ldt"]);
    assert!(r.stderr.contains("warning: b.ies: "), "{r:?}");
    let q = ok(d, &["convert", "-q", "b.ies", "b2.ldt"]);
    assert!(q.stderr.is_empty(), "{q:?}");
    // A folder conversion shows each file's warnings too.
    std::fs::create_dir(d.join("in")).expect("mkdir");
    std::fs::copy(d.join("b.ies"), d.join("in/b.ies")).expect("copy");
    let r = ok(d, &["convert", "--to", "ldt", "--out-dir", "out", "in"]);
    let line = format!(
        "warning: {}: type B photometry resampled",
        d.join("in/b.ies").display()
    );
    let line = line.replace(&format!("{}/", d.display()), "");
    assert!(r.stderr.contains(&line), "{line}\n{r:?}");
    assert!(d.join("out/b.ldt").is_file());
    let q = ok(
        d,
        &["-q", "convert", "--to", "ldt", "--out-dir", "out2", "in"],
    );
    assert!(q.stderr.is_empty(), "{q:?}");
}
