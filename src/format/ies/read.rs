//! Reading IES LM-63 files, every edition from 1986 to 2019.
//!
//! A file is a text header — an optional version line, `[KEYWORD] value`
//! lines (free text in 1986), a `TILT=` line and its block — followed by a
//! stream of numbers: 10 (lamps, lumens per lamp, multiplier, number of
//! vertical and horizontal angles, photometric type, units, width, length,
//! height), 3 (ballast factor, the 12th number, input watts), the vertical
//! angles, the horizontal angles and one record of candela values per
//! horizontal angle.
//!
//! The header is read line by line with nom; the numbers are read as one token
//! stream, so records may wrap anywhere and values may be separated by spaces,
//! tabs or commas. Counts are checked against what the remaining bytes could
//! hold before anything is allocated.

use crate::model::CandelaTable;
use nom::IResult;
use nom::Parser;
use nom::bytes::complete::{tag_no_case, take_till};
use nom::character::complete::{char, space0};
use nom::sequence::delimited;

use crate::error::{ParseError, ParseErrorKind, Warning, WarningCode, table_kind};
use crate::format::lex::{self, Scanner, decode_text};
use crate::model::{
    Header, IesHeader, IesVersion, Keyword, LampLumens, MAX_ANGLES, PhotometricType, Photometry,
    Tilt, UnitsType,
};

/// Reads an IES file from its bytes. A `TILT=<file>` reference is kept
/// unresolved (`table: None`); [`crate::format`] resolves it next to the file.
pub fn parse(bytes: &[u8]) -> Result<Photometry, ParseError> {
    let bytes = lex::strip_bom(bytes);
    let mut warnings = Vec::new();
    let head = read_header(bytes, &mut warnings)?;
    let mut scanner = Scanner::new(&bytes[head.numbers_offset..], head.numbers_line);
    let tilt = match head.tilt {
        TiltLine::None => Tilt::None,
        TiltLine::Include => {
            let line = scanner.next_line();
            let table = super::tilt::read_block(&mut scanner)?;
            if table.factors.contains(&0.0) {
                warnings.push(Warning::at(
                    line,
                    WarningCode::TiltFactorZero,
                    "a TILT multiplying factor is 0: no light at that tilt",
                ));
            }
            Tilt::Include(table)
        }
        TiltLine::File(name) => Tilt::File { name, table: None },
    };
    read_numbers(
        head.version,
        head.keywords,
        head.labels,
        tilt,
        scanner,
        warnings,
    )
}

/// The most lines accepted before the `TILT=` line (real files have a few
/// dozen keyword lines).
pub const MAX_HEADER_LINES: usize = 10_000;

enum TiltLine {
    None,
    Include,
    File(String),
}

struct HeaderPart {
    version: IesVersion,
    keywords: Vec<Keyword>,
    labels: Vec<String>,
    tilt: TiltLine,
    numbers_offset: usize,
    numbers_line: u32,
}

/// `[KEY] value` (the space is optional, the value may be empty).
fn keyword_line(input: &[u8]) -> IResult<&[u8], (&[u8], &[u8])> {
    let (rest, key) = delimited(char('['), take_till(|b| b == b']'), char(']')).parse(input)?;
    Ok((&[][..], (key, rest)))
}

/// `TILT = value`, any case and spacing.
fn tilt_line(input: &[u8]) -> IResult<&[u8], &[u8]> {
    let (rest, _) = (space0, tag_no_case("TILT"), space0, char('='), space0).parse(input)?;
    Ok((&[][..], rest))
}

fn version_of(first_line: &str, line: u32, warnings: &mut Vec<Warning>) -> Option<IesVersion> {
    let t = first_line.trim().to_ascii_uppercase();
    if !t.starts_with("IES") {
        return None;
    }
    let version = if t.contains("2019") {
        if t.starts_with("IESNA") {
            warnings.push(Warning::at(
                line,
                WarningCode::VersionMisspelt,
                format!("version line {t:?} should read \"IES:LM-63-2019\""),
            ));
        }
        IesVersion::Lm63_2019
    } else if t.contains("2002") {
        IesVersion::Lm63_2002
    } else if t.contains("1995") || t == "IESNA95" {
        if t == "IESNA95" {
            warnings.push(Warning::at(
                line,
                WarningCode::VersionNonStandard,
                "non-standard version line \"IESNA95\"",
            ));
        }
        IesVersion::Lm63_1995
    } else if t.contains("91") {
        IesVersion::Lm63_1991
    } else {
        warnings.push(Warning::at(
            line,
            WarningCode::VersionUnknown,
            format!("unknown version line {t:?}, read as LM-63-2002"),
        ));
        IesVersion::Lm63_2002
    };
    Some(version)
}

fn read_header(bytes: &[u8], warnings: &mut Vec<Warning>) -> Result<HeaderPart, ParseError> {
    let mut version = IesVersion::Lm63_1986;
    let mut keywords: Vec<Keyword> = Vec::new();
    let mut labels = Vec::new();
    let mut last_line = 0;
    for (number, raw, after) in lex::lines(bytes) {
        last_line = number;
        if number as usize > MAX_HEADER_LINES {
            // Each kept line costs a few dozen bytes of bookkeeping: a file of
            // millions of header lines must not turn into gigabytes of them.
            return Err(ParseError::new(
                number,
                0,
                ParseErrorKind::CountTooLarge {
                    what: "header lines before TILT=",
                    count: u64::from(number),
                    limit: MAX_HEADER_LINES as u64,
                },
            ));
        }
        let text = decode_text(raw);
        if number == 1 {
            if let Some(v) = version_of(&text, number, warnings) {
                version = v;
                continue;
            }
        }
        // Classify the line exactly as it will be kept: trimmed of Unicode
        // white space (which includes \v and, decoded from Latin-1, NBSP).
        // Testing the raw bytes instead let "\vTILT=…" become a label that
        // is written back as a TILT line.
        let trimmed = text.trim();
        if let Ok((_, value)) = tilt_line(trimmed.as_bytes()) {
            let value = decode_text(value).trim().to_string();
            let tilt = match value.to_ascii_uppercase().as_str() {
                "NONE" => TiltLine::None,
                "INCLUDE" => TiltLine::Include,
                "" => {
                    return Err(ParseError::new(
                        number,
                        0,
                        ParseErrorKind::Missing {
                            what: "value after TILT= (NONE, INCLUDE or a file name)",
                        },
                    ));
                }
                _ => TiltLine::File(value),
            };
            return Ok(HeaderPart {
                version,
                keywords,
                labels,
                tilt,
                numbers_offset: after,
                numbers_line: number + 1,
            });
        }
        match keyword_line(trimmed.as_bytes()) {
            Ok((_, (key, value))) => {
                let key = decode_text(key).trim().to_string();
                let value = decode_text(value).trim().to_string();
                if key.eq_ignore_ascii_case("MORE") {
                    if let Some(prev) = keywords.last_mut() {
                        prev.value.push('\n');
                        prev.value.push_str(&value);
                        continue;
                    }
                }
                keywords.push(Keyword { key, value });
            }
            Err(_) => {
                if trimmed.is_empty() {
                    continue;
                }
                if version != IesVersion::Lm63_1986 {
                    warnings.push(Warning::at(
                        number,
                        WarningCode::TextLineKept,
                        "text line that is not a [KEYWORD] line, kept as a label",
                    ));
                }
                labels.push(trimmed.to_string());
            }
        }
    }
    Err(ParseError::new(
        last_line.max(1),
        0,
        ParseErrorKind::Missing { what: "TILT= line" },
    ))
}

fn located(line: u32, kind: ParseErrorKind) -> ParseError {
    ParseError::new(line, 0, kind)
}

fn read_angles(
    scanner: &mut Scanner<'_>,
    n: usize,
    what: &'static str,
    expected: &'static str,
) -> Result<Vec<f64>, ParseError> {
    let mut angles = Vec::with_capacity(n);
    for _ in 0..n {
        let line = scanner.next_line();
        let a = scanner.number(expected)?;
        if let Some(&prev) = angles.last() {
            if a <= prev {
                return Err(located(
                    line,
                    ParseErrorKind::NotIncreasing {
                        what,
                        previous: prev,
                        value: a,
                    },
                ));
            }
        }
        angles.push(a);
    }
    Ok(angles)
}

fn read_numbers(
    version: IesVersion,
    keywords: Vec<Keyword>,
    labels: Vec<String>,
    tilt: Tilt,
    mut s: Scanner<'_>,
    mut warnings: Vec<Warning>,
) -> Result<Photometry, ParseError> {
    let line = s.next_line();
    let lamp_count = s.number("number of lamps")?;
    if lamp_count < 0.0 {
        return Err(located(
            line,
            ParseErrorKind::OutOfRange {
                what: "number of lamps",
                expected: "zero or more",
                found: lamp_count.to_string(),
            },
        ));
    }
    let line = s.next_line();
    let lumens = s.number("lumens per lamp")?;
    let lumens_per_lamp = if (lumens + 1.0).abs() < 1e-9 {
        LampLumens::Absolute
    } else if lumens < 0.0 {
        warnings.push(Warning::at(
            line,
            WarningCode::NegativeLampLumens,
            format!("lumens per lamp {lumens} is negative; read as absolute photometry (-1)"),
        ));
        LampLumens::Absolute
    } else {
        LampLumens::Rated(lumens)
    };
    let multiplier_line = s.next_line();
    let multiplier = s.number("candela multiplier")?;
    check_factor(
        "candela multiplier",
        multiplier,
        multiplier_line,
        &mut warnings,
    )?;
    let nv_line = s.next_line();
    let nv = s.integer("number of vertical angles", 1..=MAX_ANGLES as i64)? as usize;
    let nh_line = s.next_line();
    let nh = s.integer("number of horizontal angles", 1..=MAX_ANGLES as i64)? as usize;
    let line = s.next_line();
    let code = s.integer("photometric type (1, 2 or 3)", 1..=3)?;
    let photometric_type = PhotometricType::try_from(code as u8).map_err(|c| {
        located(
            line,
            ParseErrorKind::OutOfRange {
                what: "photometric type",
                expected: "1 (C), 2 (B) or 3 (A)",
                found: c.to_string(),
            },
        )
    })?;
    let units = match s.integer("units type (1 feet, 2 metres)", 1..=2)? {
        1 => UnitsType::Feet,
        _ => UnitsType::Metres,
    };
    let width = s.number("luminous width")?;
    let length = s.number("luminous length")?;
    let height = s.number("luminous height")?;
    let ballast_line = s.next_line();
    let ballast_factor = s.number("ballast factor")?;
    check_factor(
        "ballast factor",
        ballast_factor,
        ballast_line,
        &mut warnings,
    )?;
    let twelfth_line = s.next_line();
    let twelfth = s.number(match version {
        IesVersion::Lm63_1986 | IesVersion::Lm63_1991 => "ballast-lamp photometric factor",
        IesVersion::Lm63_2019 => "file generation type",
        _ => "future use number (12th)",
    })?;
    if version.twelfth_number_is_factor() {
        check_factor(
            "ballast-lamp photometric factor",
            twelfth,
            twelfth_line,
            &mut warnings,
        )?;
    }
    let input_watts = s.number("input watts")?;

    // Each number needs at least one byte and a separator: refuse counts the
    // rest of the file cannot hold before allocating for them.
    let needed = (nv as u64) * (nh as u64) + nv as u64 + nh as u64;
    let room = (s.remaining() as u64).div_ceil(2);
    if needed > room {
        return Err(located(
            nv_line.min(nh_line),
            ParseErrorKind::CountTooLarge {
                what: "angle counts (vertical × horizontal candela values)",
                count: needed,
                limit: room,
            },
        ));
    }

    let angles_line = s.next_line();
    let vertical = read_angles(&mut s, nv, "vertical angles", "vertical angle")?;
    let horizontal = read_angles(&mut s, nh, "horizontal angles", "horizontal angle")?;
    check_ranges(photometric_type, &vertical, &horizontal, &mut warnings)
        .map_err(|kind| located(angles_line, kind))?;

    let total = nv * nh;
    // Filled in place (no capacity test a value, as `push` makes); the zeros
    // come from the allocator's zeroed pages.
    let mut values = vec![0.0; total];
    read_table(&mut s, &mut values)?;
    // Counted after the loop, in a pass the compiler vectorises, rather than
    // one compare and add per value inside the scanner's loop.
    let negative = values.iter().filter(|v| **v < 0.0).count();
    if negative > 0 {
        warnings.push(Warning::general(
            WarningCode::NegativeCandela,
            format!("{negative} negative candela values (kept, read as 0 when evaluated)"),
        ));
    }
    read_trailer(&mut s, total, &mut warnings)?;
    crate::format::check_absolute_candela(
        "absolute candela (value × multiplier × ballast factor)",
        &values,
        multiplier * ballast_factor * {
            if version.twelfth_number_is_factor() {
                twelfth
            } else {
                1.0
            }
        },
    )
    .map_err(|kind| located(multiplier_line, kind))?;

    let header = IesHeader {
        version,
        keywords,
        labels,
        tilt,
        lamp_count,
        lumens_per_lamp,
        multiplier,
        units,
        width,
        length,
        height,
        ballast_factor,
        twelfth,
        input_watts,
    };
    let p = Photometry::new(
        CandelaTable {
            photometric_type,
            vertical_angles: vertical,
            horizontal_angles: horizontal,
            values,
        },
        Header::Ies(header),
    )
    .map_err(|e| located(s.line(), table_kind(e)))?;
    if p.closing_plane_differs() {
        warnings.push(Warning::general(
            WarningCode::ClosingPlaneDiffers,
            "the C360 plane differs from C0; C0 is used for both (they are one direction)",
        ));
    }
    warnings.extend(crate::metrics::table_warnings(&p));
    Ok(p.with_warnings(warnings))
}

/// Fills `values` with the candela table's numbers.
fn read_table(s: &mut Scanner<'_>, values: &mut [f64]) -> Result<(), ParseError> {
    s.fill_numbers(values, "candela value")
        .map_err(|stop| match stop {
            lex::Shortfall::Ended { found, line } => located(
                line,
                ParseErrorKind::CountMismatch {
                    what: "candela values (the file ends early)",
                    expected: values.len(),
                    found,
                },
            ),
            lex::Shortfall::Invalid(e) => e,
        })
}

/// A factor of the candela scale (multiplier, ballast factor, 1986/1991
/// ballast-lamp factor): a negative one is refused (it would turn negative
/// values, which read as 0, into light and all light into nothing); 0 warns,
/// because every intensity then scales to 0 cd.
fn check_factor(
    what: &'static str,
    value: f64,
    line: u32,
    warnings: &mut Vec<Warning>,
) -> Result<(), ParseError> {
    if value < 0.0 {
        return Err(located(
            line,
            ParseErrorKind::OutOfRange {
                what,
                expected: "zero or more (a negative factor has no meaning)",
                found: value.to_string(),
            },
        ));
    }
    if value == 0.0 {
        warnings.push(Warning::at(
            line,
            WarningCode::ZeroFactor,
            format!("{what} is 0: every intensity scales to 0 cd, the luminaire gives 0 lm"),
        ));
    }
    Ok(())
}

/// After the table: blanks, `END`, or trailing text are fine; more numbers
/// mean the declared counts are wrong.
fn read_trailer(
    s: &mut Scanner<'_>,
    total: usize,
    warnings: &mut Vec<Warning>,
) -> Result<(), ParseError> {
    let mut extra = 0usize;
    let mut first_line = 0;
    while let Some(tok) = s.next_token() {
        if tok.text.eq_ignore_ascii_case(b"END") {
            break;
        }
        match lex::parse_f64(tok.text) {
            Some(_) => {
                if extra == 0 {
                    first_line = tok.line;
                }
                extra += 1;
            }
            None => {
                warnings.push(Warning::at(
                    tok.line,
                    WarningCode::TrailingText,
                    format!("text {:?} after the candela table ignored", tok.display()),
                ));
                break;
            }
        }
    }
    if extra > 0 {
        return Err(located(
            first_line,
            ParseErrorKind::CountMismatch {
                what: "candela values (more numbers than the declared angle counts)",
                expected: total,
                found: total + extra,
            },
        ));
    }
    Ok(())
}

fn check_ranges(
    kind: PhotometricType,
    vertical: &[f64],
    horizontal: &[f64],
    warnings: &mut Vec<Warning>,
) -> Result<(), ParseErrorKind> {
    const EPS: f64 = crate::model::ANGLE_TOLERANCE_DEG;
    let (v0, v1) = (vertical[0], vertical[vertical.len() - 1]);
    let (h0, h1) = (horizontal[0], horizontal[horizontal.len() - 1]);
    let outside = |what: &'static str, expected: &'static str, found: f64| {
        Err(ParseErrorKind::OutOfRange {
            what,
            expected,
            found: found.to_string(),
        })
    };
    let near = |a: f64, b: f64| (a - b).abs() < EPS;
    match kind {
        PhotometricType::C => {
            if v0 < -EPS || v1 > 180.0 + EPS {
                return outside(
                    "vertical angle",
                    "within 0–180° for type C",
                    if v0 < 0.0 { v0 } else { v1 },
                );
            }
            if h0 < -EPS || h1 > 360.0 + EPS {
                return outside(
                    "horizontal angle",
                    "within 0–360° for type C",
                    if h0 < 0.0 { h0 } else { h1 },
                );
            }
            if !(near(v0, 0.0) || near(v0, 90.0)) || !(near(v1, 90.0) || near(v1, 180.0)) {
                warnings.push(Warning::general(
                    WarningCode::VerticalRange,
                    format!(
                    "vertical angles run {v0}–{v1}°; LM-63 expects 0–90, 90–180 or 0–180 (zero assumed outside)"
                )));
            }
            let standard_end = [0.0, 90.0, 180.0, 360.0].iter().any(|&e| near(h1, e)) || h1 > 180.0;
            if !(near(h0, 0.0) || (near(h0, 90.0) && near(h1, 270.0))) || !standard_end {
                warnings.push(Warning::general(
                    WarningCode::HorizontalRange,
                    format!("horizontal angles run {h0}–{h1}°, not an LM-63 symmetry range"),
                ));
            }
        }
        PhotometricType::B | PhotometricType::A => {
            // A single H plane of type B is read as holding for every H, but
            // the other axis (V for B, H for A) must span an interval, or the
            // table encloses no solid angle.
            let spanning = if kind == PhotometricType::B {
                vertical
            } else {
                horizontal
            };
            if spanning.len() == 1 {
                warnings.push(Warning::general(
                    WarningCode::NoSolidAngle,
                    format!(
                    "type {} table with a single {} angle encloses no solid angle: its flux is 0",
                    kind.letter(),
                    if kind == PhotometricType::B {
                        "vertical"
                    } else {
                        "horizontal"
                    }
                )));
            }
            if v0 < -90.0 - EPS || v1 > 90.0 + EPS {
                return outside(
                    "vertical angle",
                    "within −90–90° for types A and B",
                    if v0 < -90.0 { v0 } else { v1 },
                );
            }
            if h0 < -90.0 - EPS || h1 > 90.0 + EPS {
                return outside(
                    "horizontal angle",
                    "within −90–90° for types A and B",
                    if h0 < -90.0 { h0 } else { h1 },
                );
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const MINIMAL: &str = "IESNA:LM-63-2002\n[TEST] T1\n[MANUFAC] Acme\n[MORE] Lighting\nTILT=NONE\n\
        1 1000 1 3 1 1 2 0 0 0\n1 1 10\n0 45 90\n0\n100 80 0\n";

    #[test]
    fn reads_a_minimal_file() {
        let p = parse(MINIMAL.as_bytes()).unwrap();
        let Header::Ies(h) = p.header() else { panic!() };
        assert_eq!(h.version, IesVersion::Lm63_2002);
        assert_eq!(h.keyword("MANUFAC"), Some("Acme\nLighting"));
        assert_eq!(p.vertical_angles(), &[0.0, 45.0, 90.0]);
        assert_eq!(p.horizontal_angles(), &[0.0]);
        assert_eq!(p.values(), &[100.0, 80.0, 0.0]);
        assert_eq!(p.lamp_lumens(), Some(1000.0));
        // Three angles 45° apart are too coarse for the zonal method (it and
        // the interpolant differ by more than 1 %), which is the one warning.
        let w = p.warnings();
        assert!(w.len() == 1 && w[0].message.contains("too coarse"), "{w:?}");
    }

    #[test]
    fn tolerates_commas_crlf_wrapping_and_no_final_newline() {
        let text = "IESNA91\r\n[TEST]x\r\ntilt = none\r\n1,-1,2.0,3,2,1,2,0,0,0,1,1,0\r\n0,45\r\n90 0\r\n180 100,90\r\n80 50 40 30";
        let p = parse(text.as_bytes()).unwrap();
        assert!(p.is_absolute());
        assert_eq!(p.horizontal_angles(), &[0.0, 180.0]);
        assert_eq!(p.values(), &[100.0, 90.0, 80.0, 50.0, 40.0, 30.0]);
        assert_eq!(p.candela(0, 0), 200.0);
    }

    #[test]
    fn lm63_1986_has_labels_and_a_lamp_factor() {
        let text =
            "Made by hand\nSpot\nTILT=NONE\n1 1000 1 2 1 1 1 0 0 0\n1 0.5 10\n0 90\n0\n10 0\n";
        let p = parse(text.as_bytes()).unwrap();
        let Header::Ies(h) = p.header() else { panic!() };
        assert_eq!(h.version, IesVersion::Lm63_1986);
        assert_eq!(h.labels, vec!["Made by hand", "Spot"]);
        assert_eq!(p.candela(0, 0), 5.0);
    }

    #[test]
    fn endless_headers_are_refused_at_the_limit() {
        let text = "IESNA:LM-63-2002\n".to_string() + &"[A] b\n".repeat(MAX_HEADER_LINES + 5);
        let e = parse(text.as_bytes()).unwrap_err();
        assert_eq!(e.line as usize, MAX_HEADER_LINES + 1, "{e}");
        assert!(
            matches!(e.kind, ParseErrorKind::CountTooLarge { .. }),
            "{e}"
        );
    }

    #[test]
    fn refusals_name_their_line() {
        let cases: &[(&str, u32)] = &[
            // non-numeric candela value on line 8
            (
                "IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 3 1 1 2 0 0 0\n1 1 10\n0 45 90\n0\n\n100 x 0\n",
                8,
            ),
            // decreasing vertical angles on line 5
            (
                "IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 3 1 1 2 0 0 0\n1 1 10\n0 90 45\n0\n100 80 0\n",
                5,
            ),
            // unknown photometric type on line 3
            (
                "IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 3 1 4 2 0 0 0\n1 1 10\n0 45 90\n0\n100 80 0\n",
                3,
            ),
            // NaN on line 7
            (
                "IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 3 1 1 2 0 0 0\n1 1 10\n0 45 90\n0\nNaN 80 0\n",
                7,
            ),
            // short candela record: file ends on line 7
            (
                "IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 3 1 1 2 0 0 0\n1 1 10\n0 45 90\n0\n100 80",
                7,
            ),
            // long candela record: extra number on line 8
            (
                "IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 3 1 1 2 0 0 0\n1 1 10\n0 45 90\n0\n100 80 0\n7\n",
                8,
            ),
            // counts that cannot fit, on line 3
            (
                "IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 90000 90000 1 2 0 0 0\n1 1 10\n0\n",
                3,
            ),
            // unknown photometric type first on its line (line 4, not 3)
            (
                "IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 3 1\n4 2 0 0 0\n1 1 10\n0 45 90\n0\n100 80 0\n",
                4,
            ),
            // decreasing vertical angle first on its line (line 6, not 5)
            (
                "IESNA:LM-63-2002\nTILT=NONE\n1 1000 1 3 1 1 2 0 0 0\n1 1 10\n0 90\n45\n0\n100 80 0\n",
                6,
            ),
            // multiplier × ballast factor overflows: named on the multiplier's line
            (
                "IESNA:LM-63-2002\nTILT=NONE\n1 1000\n1e300 2 1 1 2 0 0 0\n1e300 1 10\n0 90\n0\n10 0\n",
                4,
            ),
            // no TILT line
            ("IESNA:LM-63-2002\n[TEST] a\n[MANUFAC] b\n", 3),
        ];
        for (text, line) in cases {
            let e = parse(text.as_bytes()).unwrap_err();
            assert_eq!(e.line, *line, "{e} in\n{text}");
        }
    }
}
