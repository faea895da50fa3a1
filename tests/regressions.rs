//! Inputs that once broke a reader, or classic ways to break one: each must be
//! read or refused with a located error, never panic, and never allocate for
//! counts the file cannot hold.
//!
//! Every file under `tests/regressions/` is parsed in the format its
//! extension names. Fuzzer findings are kept there as
//! `<format>-<short-description>.<ext>`; cases too large to commit are built
//! here at test time.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use gonio::Error;
use gonio::error::ParseErrorKind;
use gonio::format::ReadOptions;
use gonio::model::{Format, IesVersion};

/// Generous bound for "refused without doing the work": a refusal of a
/// 200-byte file must not take anywhere near this, even in a debug build on
/// a loaded machine; allocating and filling 10¹⁰ values would.
const QUICK: Duration = Duration::from_secs(2);

/// Bound for "linear in a 10 MB input": about 1 s in a debug build on the
/// 2-core machine; a debug-only slowdown (a `const` lookup table copied per
/// byte) once made it 2.4 s under CI's parallel test run, past a 2 s bound.
/// A pass quadratic in the token's length would take hours.
const LINEAR: Duration = Duration::from_secs(20);

fn regression_files() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/regressions");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|entry| entry.expect("directory entry").path())
        .filter(|p| p.is_file())
        .collect();
    files.sort();
    files
}

fn format_of(path: &Path) -> Format {
    path.extension()
        .and_then(|e| e.to_str())
        .and_then(Format::from_extension)
        .unwrap_or_else(|| panic!("{}: extension is neither .ies nor .ldt", path.display()))
}

/// Relative tolerance on absolute candela after writing as LM-63-2019: the
/// lamp factor of a 1986/1991 file is folded into another factor, a derived
/// value rounded to `lex::DERIVED_SIGNIFICANT_DIGITS` (10) significant
/// digits, so it moves by at most 5·10⁻¹⁰ of itself.
const CANDELA_REL_TOL: f64 = 1e-9;

/// What the `parse_ies` fuzz target asserts: an accepted file writes as
/// LM-63-2019 and re-reads with the same table and absolute candela.
fn assert_round_trip(p: &gonio::Photometry) {
    let text = gonio::format::ies::to_string(p, IesVersion::Lm63_2019).expect("writes");
    let q = gonio::parse(text.as_bytes(), Format::Ies)
        .unwrap_or_else(|e| panic!("written file does not re-read: {e}\n{text}"));
    assert_eq!(p.values(), q.values());
    for (a, b) in p.candela_values().zip(q.candela_values()) {
        let diff = (a - b).abs();
        assert!(
            diff <= CANDELA_REL_TOL * a.abs().max(b.abs()),
            "absolute candela {a} became {b} (difference {diff})"
        );
    }
}

/// What the `convert` fuzz target asserts: an accepted file converts to
/// either format, the output re-reads, and type C keeps its maximum.
fn assert_converts(p: &gonio::Photometry) {
    for target in [Format::Ies, Format::Ldt] {
        let Ok((bytes, _)) =
            gonio::format::to_bytes(p, target, &gonio::format::WriteOptions::default())
        else {
            continue;
        };
        let q = gonio::parse(&bytes, target)
            .unwrap_or_else(|e| panic!("converted {target:?} output does not re-read: {e}"));
        if p.photometric_type() == gonio::model::PhotometricType::C {
            let (a, b) = (
                gonio::Sampler::new(p).max_candela(),
                gonio::Sampler::new(&q).max_candela(),
            );
            assert!(
                (a - b).abs() <= 1e-9 * a.abs().max(1.0),
                "max {a} became {b}"
            );
        }
    }
}

#[test]
fn every_regression_file_is_read_or_refused_without_panicking() {
    let files = regression_files();
    assert!(!files.is_empty(), "no regression files found");
    let mut panicked = Vec::new();
    for path in &files {
        let bytes = std::fs::read(path).expect("readable regression file");
        let format = format_of(path);
        let outcome = std::panic::catch_unwind(|| {
            let parsed = gonio::parse(&bytes, format);
            if let Ok(p) = &parsed {
                assert_eq!(
                    p.values().len(),
                    p.vertical_angles().len() * p.horizontal_angles().len()
                );
                if format == Format::Ies {
                    assert_round_trip(p);
                }
                assert_converts(p);
            }
            // The path-based entry point (size cap, sniffing, TILT file
            // lookup) must agree on acceptance.
            let read = gonio::read(path);
            assert_eq!(parsed.is_ok(), read.is_ok(), "parse and read disagree");
            parsed.map(|_| ()).map_err(|e| e.to_string())
        });
        match outcome {
            Ok(result) => eprintln!("{}: {result:?}", path.display()),
            Err(_) => panicked.push(path.display().to_string()),
        }
    }
    assert!(panicked.is_empty(), "panicked on {panicked:?}");
}

#[test]
fn files_over_the_size_cap_are_refused() {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("big.ies");
    std::fs::write(&path, vec![b'1'; 4096]).expect("write temp file");
    let options = ReadOptions {
        max_file_bytes: 1024,
        ..ReadOptions::default()
    };
    match gonio::format::read_with(&path, &options) {
        Err(Error::TooLarge {
            size_bytes,
            limit_bytes,
            ..
        }) => {
            assert_eq!((size_bytes, limit_bytes), (4096, 1024));
        }
        other => panic!("expected TooLarge, got {other:?}"),
    }
}

#[test]
fn huge_declared_angle_counts_are_refused_before_allocating() {
    let path =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/regressions/ies-huge-angle-counts.ies");
    let bytes = std::fs::read(&path).expect("regression file");
    assert!(bytes.len() < 200, "the point is a tiny file");
    let start = Instant::now();
    let e = gonio::parse(&bytes, Format::Ies).unwrap_err();
    assert!(start.elapsed() < QUICK, "took {:?}", start.elapsed());
    assert!(
        matches!(e.kind, ParseErrorKind::CountTooLarge { count, .. } if count > 99_999 * 99_999),
        "{e}"
    );
    assert_eq!(e.line, 4, "{e}");
}

#[test]
fn tilt_include_with_a_huge_pair_count_is_refused_with_its_line() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/regressions/ies-tilt-include-huge-pair-count.ies");
    let bytes = std::fs::read(&path).expect("regression file");
    let e = gonio::parse(&bytes, Format::Ies).unwrap_err();
    assert!(
        matches!(e.kind, ParseErrorKind::CountTooLarge { .. }),
        "{e}"
    );
    assert_eq!(e.line, 5, "{e}");
}

#[test]
fn infinite_absolute_candela_is_refused_on_the_multiplier_line() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/regressions/ies-candela-scale-overflow.ies");
    let e = gonio::parse(&std::fs::read(&path).expect("regression file"), Format::Ies).unwrap_err();
    assert!(matches!(e.kind, ParseErrorKind::NotFinite { .. }), "{e}");
    assert_eq!(e.line, 3, "{e}");
}

#[test]
fn a_file_that_is_only_a_bom_is_refused() {
    let e = gonio::parse(b"\xef\xbb\xbf", Format::Ies).unwrap_err();
    assert!(matches!(e.kind, ParseErrorKind::Missing { .. }), "{e}");
    assert!(gonio::parse(b"\xef\xbb\xbf", Format::Ldt).is_err());
    assert!(gonio::parse(b"", Format::Ies).is_err());
}

#[test]
fn nul_bytes_inside_numbers_are_not_numbers() {
    let path =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/regressions/ies-nul-in-numbers.ies");
    let bytes = std::fs::read(&path).expect("regression file");
    let e = gonio::parse(&bytes, Format::Ies).unwrap_err();
    assert!(matches!(e.kind, ParseErrorKind::NotANumber { .. }), "{e}");
    assert_eq!((e.line, e.column), (8, 1), "{e}");
}

/// A 10 MB line of digits (built here, too large to commit) where the first
/// candela value should be: handled in linear time, never a panic.
#[test]
fn a_ten_megabyte_line_of_digits_is_handled() {
    let digits = vec![b'7'; 10 * 1024 * 1024];
    let with_value = |value: &[u8]| {
        let mut text =
            b"IESNA:LM-63-2002\n[TEST] t\nTILT=NONE\n1 1000 1 3 1 1 2 0 0 0\n1 1 10\n0 45 90\n0\n"
                .to_vec();
        text.extend_from_slice(value);
        text.extend_from_slice(b" 80 0\n");
        text
    };

    // 7.77…e10485759 overflows: refused as not finite, at its line.
    let start = Instant::now();
    let e = gonio::parse(&with_value(&digits), Format::Ies).unwrap_err();
    assert!(start.elapsed() < LINEAR, "took {:?}", start.elapsed());
    assert!(matches!(e.kind, ParseErrorKind::NotFinite { .. }), "{e}");
    assert_eq!((e.line, e.column), (8, 1), "{e}");

    // 0.777… is an ordinary number however many digits it has.
    let mut fraction = b"0.".to_vec();
    fraction.extend_from_slice(&digits);
    let start = Instant::now();
    let p = gonio::parse(&with_value(&fraction), Format::Ies).expect("a long fraction reads");
    assert!(start.elapsed() < LINEAR, "took {:?}", start.elapsed());
    assert_eq!(
        p.values()[0],
        7.0 / 9.0,
        "difference {}",
        p.values()[0] - 7.0 / 9.0
    );

    // The digits as a whole file, and as a header count.
    assert!(gonio::parse(&digits, Format::Ies).is_err());
    let _ = gonio::parse(&digits, Format::Ldt);
    let mut count = b"IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 ".to_vec();
    count.extend_from_slice(&digits);
    count.extend_from_slice(b" 1 1 2 0 0 0\n");
    let e = gonio::parse(&count, Format::Ies).unwrap_err();
    assert!(
        matches!(
            e.kind,
            ParseErrorKind::NotFinite { .. } | ParseErrorKind::OutOfRange { .. }
        ),
        "{e}"
    );
}

/// Review finding: a type A table with one horizontal angle integrates to 0
/// lm; it must say so rather than report a silent zero.
#[test]
fn a_type_a_table_without_a_horizontal_interval_warns_that_its_flux_is_zero() {
    let text = "IES:LM-63-2019\n[TEST] a\nTILT=NONE\n1 -1 1 3 1 3 2 0 0 0\n1 1.00001 10\n-90 0 90\n0\n100 80 50\n";
    let p = gonio::parse(text.as_bytes(), Format::Ies).expect("reads");
    assert_eq!(gonio::metrics::total_lumens(&p), 0.0);
    assert!(
        p.warnings()
            .iter()
            .any(|w| w.message.contains("no solid angle")),
        "{:?}",
        p.warnings()
    );
}

/// Review finding: an EULUMDAT file whose lamp set 1 has no flux scales its
/// cd/klm table to nothing; it must warn, naming line 29.
#[test]
fn an_ldt_lamp_set_without_flux_warns_on_its_line() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/wallwasher.ldt");
    let text = std::fs::read_to_string(path).expect("fixture");
    let mut lines: Vec<&str> = text.split("\r\n").collect();
    lines[28] = "0";
    let p = gonio::parse(lines.join("\r\n").as_bytes(), Format::Ldt).expect("reads");
    let w = p
        .warnings()
        .iter()
        .find(|w| w.message.contains("lamp set 1"))
        .unwrap_or_else(|| panic!("no warning in {:?}", p.warnings()));
    assert_eq!(w.line, Some(29));
}
