//! The EULUMDAT reader.
//!
//! The header is read line by line, one value per line (ARCHITECTURE.md,
//! *EULUMDAT*); the C angles, γ angles and intensities are read as one stream
//! of whitespace-separated numbers across lines, because some writers put
//! several on a line or wrap them. Every refusal names the line (and the column
//! inside the number blocks) and what was expected there.

use super::scan::{Line, Lines, NumberError, Token, Tokens, parse_number};
use super::{MAX_LAMP_SETS, nominal_stored_planes, stored_planes};
use crate::error::{ParseError, ParseErrorKind, Warning, WarningCode, table_kind};
use crate::format::lex::decode_text;
use crate::model::CandelaTable;
use crate::model::{
    Header, Isym, Ityp, LdtHeader, LdtLampSet, MAX_ANGLES, PhotometricType, Photometry, Symmetry,
};

/// Longest excerpt of a bad token shown in an error.
const SHOWN_CHARS: usize = 40;

/// Reads a EULUMDAT file.
///
/// Accepts LF, CRLF and stray CRs, a UTF-8 BOM, UTF-8 or Latin-1/CP1252
/// text (decoded as for IES, by [`crate::format::lex::decode_text`]),
/// decimal commas, `_` in numbers, an empty numeric header line (= 0),
/// integers written `37.0`, and several numbers per line in the angle and
/// intensity blocks. Odd but survivable things (Ityp 0, Mc not divisible as
/// Isym requires, LORL/DFF outside 0–100 %, Dc/Dg disagreeing
/// with the lists (the lists are used), text after the intensities, …)
/// become warnings on the result.
///
/// # Errors
/// A [`ParseError`] with the 1-based line (and column in the number blocks)
/// when a number is malformed or not finite, numbers are left after the
/// intensities (Mc, Ng or Isym smaller than the data; trailing text that is
/// not a number is only a warning), Ityp is outside 0–3, Isym
/// outside 0–4, Mc or Ng is not a positive integer or cannot fit the rest of
/// the file, the number of lamp sets is outside 1–20 or cannot fit, angles do
/// not increase, the C angles lack the bounds of the stored planes, or the
/// intensities run out ([`ParseErrorKind::TruncatedTable`] names the plane
/// and angle).
pub fn parse(bytes: &[u8]) -> Result<Photometry, ParseError> {
    parse_with(bytes, &ParseOptions::default())
}

/// Choices for reading EULUMDAT that the file itself cannot tell.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ParseOptions {
    /// Read Isym 3 planes as stored C90 first (C90 … C270), as some tools
    /// (eulumdat-rs and files it wrote) do, instead of the definition's
    /// C270 … C345, C0 … C90 (see the [module docs](super)). Off by default:
    /// the other reading turns such a file by 180°.
    pub isym3_c90_first: bool,
}

/// Reads a EULUMDAT file with explicit options (see [`parse`]).
///
/// # Errors
/// As [`parse`].
pub fn parse_with(bytes: &[u8], options: &ParseOptions) -> Result<Photometry, ParseError> {
    Reader {
        lines: Lines::new(bytes),
        warnings: Vec::new(),
        options: *options,
    }
    .read()
}

struct Reader<'a> {
    lines: Lines<'a>,
    warnings: Vec<Warning>,
    options: ParseOptions,
}

fn error(line: u32, column: u32, kind: ParseErrorKind) -> ParseError {
    ParseError::new(line, column, kind)
}

/// A token or line excerpt for an error message.
fn shown(bytes: &[u8]) -> String {
    decode_text(bytes).chars().take(SHOWN_CHARS).collect()
}

fn is_blank(b: &u8) -> bool {
    b.is_ascii_whitespace() || *b == 0x0b
}

fn trim(bytes: &[u8]) -> (&[u8], usize) {
    let start = bytes
        .iter()
        .position(|b| !is_blank(b))
        .unwrap_or(bytes.len());
    let end = bytes
        .iter()
        .rposition(|b| !is_blank(b))
        .map_or(start, |e| e + 1);
    (&bytes[start..end], start)
}

fn column(offset: usize) -> u32 {
    u32::try_from(offset + 1).unwrap_or(u32::MAX)
}

fn number_error(e: NumberError, what: &'static str, text: &[u8]) -> ParseErrorKind {
    match e {
        NumberError::Syntax => ParseErrorKind::NotANumber {
            expected: what,
            found: shown(text),
        },
        NumberError::NotFinite => ParseErrorKind::NotFinite {
            what,
            found: shown(text),
        },
    }
}

fn out_of_range(
    what: &'static str,
    expected: &'static str,
    found: impl ToString,
) -> ParseErrorKind {
    ParseErrorKind::OutOfRange {
        what,
        expected,
        found: found.to_string(),
    }
}

impl<'a> Reader<'a> {
    fn line(&mut self, what: &'static str) -> Result<Line<'a>, ParseError> {
        let due = self.lines.line_number();
        self.lines
            .next_line()
            .ok_or_else(|| error(due, 0, ParseErrorKind::UnexpectedEof { expected: what }))
    }

    fn text(&mut self, what: &'static str) -> Result<String, ParseError> {
        Ok(decode_text(self.line(what)?.text))
    }

    /// One number on a line of its own; empty = 0; spaces inside are
    /// dropped with a warning.
    fn number(&mut self, what: &'static str) -> Result<(f64, u32), ParseError> {
        let line = self.line(what)?;
        let number = line.number;
        let (text, start) = trim(line.text);
        if text.is_empty() {
            return Ok((0.0, number));
        }
        let parsed = if text.iter().any(is_blank) {
            let joined: Vec<u8> = text.iter().copied().filter(|b| !is_blank(b)).collect();
            let warning = format!("{what}: spaces inside the number {:?} ignored", shown(text));
            self.warnings
                .push(Warning::at(number, WarningCode::SpacesInNumber, warning));
            parse_number(&joined)
        } else {
            // The word-at-a-time scanner on the input from here on (a short
            // line alone is too short for it), when it reads exactly the
            // line's number; otherwise the general parser on the text.
            match crate::format::lex::decimal_prefix(&line.rest[start..]) {
                Some((value, len)) if len == text.len() => Ok(value),
                _ => parse_number(text),
            }
        };
        parsed
            .map(|v| (v, number))
            .map_err(|e| error(number, column(start), number_error(e, what, text)))
    }

    /// A number that must be an integer (`37.0` is fine).
    fn integer(&mut self, what: &'static str) -> Result<(i64, u32), ParseError> {
        let (v, line) = self.number(what)?;
        // 2⁵³: every integer up to here is exact in f64.
        if v.fract() != 0.0 || v.abs() > 9_007_199_254_740_992.0 {
            return Err(error(line, 0, out_of_range(what, "an integer", v)));
        }
        Ok((v as i64, line))
    }

    fn read(mut self) -> Result<Photometry, ParseError> {
        let company = self.text("company (line 1)")?;
        let (ityp_code, line) = self.integer("Ityp")?;
        let ityp = u8::try_from(ityp_code)
            .ok()
            .and_then(|c| Ityp::try_from(c).ok())
            .ok_or_else(|| error(line, 0, out_of_range("Ityp", "0, 1, 2 or 3", ityp_code)))?;
        if ityp == Ityp::Unspecified {
            self.warnings.push(Warning::at(
                line,
                WarningCode::ItypUnspecified,
                "Ityp 0 (type not specified) is not in the standard",
            ));
        }
        let (isym_code, isym_line) = self.integer("Isym")?;
        let isym = u8::try_from(isym_code)
            .ok()
            .and_then(|c| Isym::try_from(c).ok())
            .ok_or_else(|| {
                error(
                    isym_line,
                    0,
                    out_of_range("Isym", "0, 1, 2, 3 or 4", isym_code),
                )
            })?;
        let (mc, mc_line) = self.count("Mc (number of C planes)")?;
        let (dc, _) = self.number("Dc (distance between C planes)")?;
        let (ng, ng_line) = self.count("Ng (number of γ angles)")?;
        let (dg, _) = self.number("Dg (distance between γ angles)")?;
        let report_number = self.text("measurement report number")?;
        let luminaire_name = self.text("luminaire name")?;
        let luminaire_number = self.text("luminaire number")?;
        let file_name = self.text("file name")?;
        let date_user = self.text("date / user")?;
        let luminaire_length_mm = self.number("luminaire length")?.0;
        let luminaire_width_mm = self.number("luminaire width")?.0;
        let luminaire_height_mm = self.number("luminaire height")?.0;
        let luminous_length_mm = self.number("luminous area length")?.0;
        let luminous_width_mm = self.number("luminous area width")?.0;
        let mut luminous_height_mm = [0.0; 4];
        for h in &mut luminous_height_mm {
            *h = self.number("luminous area height")?.0;
        }
        let (dff_percent, dff_line) = self.number("DFF (downward flux fraction)")?;
        let (lorl_percent, lorl_line) = self.number("LORL (light output ratio)")?;
        self.plausible_percent("DFF", dff_percent, dff_line);
        self.plausible_percent("LORL", lorl_percent, lorl_line);
        let (conversion_factor, cf_line) = self.number("conversion factor")?;
        // A negative factor would turn negative intensities (read as 0)
        // into light: refused. 0 scales everything to nothing: said so.
        if conversion_factor < 0.0 {
            let kind = out_of_range(
                "conversion factor",
                "zero or more (a negative factor has no meaning)",
                conversion_factor,
            );
            return Err(error(cf_line, 0, kind));
        }
        if conversion_factor == 0.0 {
            let msg = "conversion factor is 0: every intensity scales to 0 cd, \
                       the luminaire gives 0 lm";
            self.warnings
                .push(Warning::at(cf_line, WarningCode::ConversionFactor, msg));
        }
        let tilt_deg = self.number("tilt during measurement")?.0;
        // Lamp set 1's flux is five lines after the conversion factor (tilt,
        // number of sets, count, type, flux).
        let flux_line = cf_line + 5;
        let lamp_sets = self.lamp_sets()?;
        if let Some(first) = lamp_sets.first() {
            if first.flux_lumens < 0.0 {
                let kind = out_of_range(
                    "flux of lamp set 1",
                    "zero or more lumens (a negative flux has no meaning)",
                    first.flux_lumens,
                );
                return Err(error(flux_line, 0, kind));
            }
            if first.flux_lumens == 0.0 {
                let msg = "lamp set 1 has a flux of 0 lm: the cd/klm intensities scale to \
                           0 cd, the luminaire gives 0 lm";
                self.warnings
                    .push(Warning::at(flux_line, WarningCode::NoLampFlux, msg));
            }
        }
        let mut direct_ratios = [0.0; 10];
        for r in &mut direct_ratios {
            *r = self.number("direct ratio")?.0;
        }
        if ityp == Ityp::PointRotational && isym != Isym::Vertical {
            let msg = format!("Ityp 1 (rotationally symmetric) with Isym {}", isym.code());
            self.warnings
                .push(Warning::at(isym_line, WarningCode::ItypIsymMismatch, msg));
        }
        self.check_divisibility(isym, mc, isym_line);

        let mut tokens = self.lines.clone().into_tokens();
        check_fits(&tokens, isym, (mc, mc_line), (ng, ng_line))?;
        let c_start = tokens.line();
        let c_angles = read_angles(&mut tokens, "C angle", mc, (0.0, 360.0))?;
        let gamma_line = tokens.line();
        let vertical = read_angles(&mut tokens, "γ angle", ng, (0.0, 180.0))?;
        let dc = self.spacing("Dc", dc, &c_angles, c_start);
        let dg = self.spacing("Dg", dg, &vertical, gamma_line);

        let planes =
            stored_planes(isym, &c_angles, self.options.isym3_c90_first).map_err(|missing| {
                let kind = out_of_range(
                    "C angles",
                    "to include the bounds of the stored planes (Isym 2: C0 and C180, \
                 3: C90 and C270, 4: C0 and C90)",
                    format!("no C{missing} among {} angles", c_angles.len()),
                );
                error(c_start, 0, kind)
            })?;
        let nominal = nominal_stored_planes(isym, mc);
        if planes.angles.len() != nominal {
            let msg = format!(
                "Isym {} stores {nominal} planes for Mc {mc}, but the C angles give {} \
                 (reading {}; other tools may count differently)",
                isym.code(),
                planes.angles.len(),
                planes.angles.len()
            );
            self.warnings
                .push(Warning::at(c_start, WarningCode::StoredPlaneCount, msg));
        }
        if isym == Isym::C90C270 && self.options.isym3_c90_first {
            self.warnings.push(Warning::at(
                isym_line,
                WarningCode::Isym3Order,
                "Isym 3: stored planes read C90 first (C90…C270), as asked; the \
                 EULUMDAT definition stores C270…C345, C0…C90",
            ));
        }
        let mut values = read_values(&mut tokens, &planes.file_angles, &vertical)?;
        if planes.reversed {
            reverse_planes(&mut values, vertical.len());
        }
        let scale =
            conversion_factor * lamp_sets.first().map_or(1000.0, |s| s.flux_lumens) / 1000.0;
        crate::format::check_absolute_candela(
            "absolute candela (value × conversion factor × lamp flux / 1000)",
            &values,
            scale,
        )
        .map_err(|kind| error(cf_line, 0, kind))?;
        let horizontal = planes.angles;
        self.trailer(&mut tokens, values.len())?;

        let header = LdtHeader {
            company,
            ityp,
            isym,
            dc,
            dg,
            report_number,
            luminaire_name,
            luminaire_number,
            file_name,
            date_user,
            luminaire_length_mm,
            luminaire_width_mm,
            luminaire_height_mm,
            luminous_length_mm,
            luminous_width_mm,
            luminous_height_mm,
            dff_percent,
            lorl_percent,
            conversion_factor,
            tilt_deg,
            lamp_sets,
            direct_ratios,
            c_angles,
        };
        let p = Photometry::new(
            CandelaTable {
                photometric_type: PhotometricType::C,
                vertical_angles: vertical,
                horizontal_angles: horizontal,
                values,
            },
            Header::Ldt(header),
        )
        .map_err(|e| error(c_start, 0, table_kind(e)))?;
        if isym == Isym::None && p.symmetry() != Symmetry::None {
            let c = p.horizontal_angles();
            let msg = format!(
                "Isym 0 (no symmetry), but the C angles cover only C{}–C{}: read as {} \
                 symmetric, as the angles imply",
                c[0],
                c[c.len() - 1],
                p.symmetry().name()
            );
            self.warnings
                .push(Warning::at(isym_line, WarningCode::PartialCircle, msg));
        }
        if p.closing_plane_differs() {
            self.warnings.push(Warning::at(
                c_start,
                WarningCode::ClosingPlaneDiffers,
                "the C360 plane differs from C0; C0 is used for both (they are one direction)",
            ));
        }
        self.warnings.extend(crate::metrics::table_warnings(&p));
        Ok(p.with_warnings(self.warnings))
    }

    /// After the intensities: blanks are fine, and so is text that is not a
    /// number (ignored with a warning); more numbers mean Mc, Ng or Isym is
    /// smaller than the data, which shifts every plane, and are refused at
    /// the first one's line.
    fn trailer(&mut self, tokens: &mut Tokens<'_>, total: usize) -> Result<(), ParseError> {
        let mut extra = 0usize;
        let mut first = None;
        while let Some(token) = tokens.next_token() {
            if parse_number(token.text).is_err() {
                if extra == 0 {
                    let msg = format!("text {:?} after the intensities ignored", shown(token.text));
                    self.warnings
                        .push(Warning::at(token.line, WarningCode::TrailingText, msg));
                }
                break;
            }
            first.get_or_insert((token.line, token.column));
            extra += 1;
        }
        match first {
            Some((line, column)) => Err(error(
                line,
                column,
                ParseErrorKind::CountMismatch {
                    what: "intensities (more numbers than Mc, Ng and Isym call for: \
                           a count smaller than the data shifts every plane)",
                    expected: total,
                    found: total + extra,
                },
            )),
            None => Ok(()),
        }
    }

    /// Mc or Ng: a positive integer no larger than [`MAX_ANGLES`].
    fn count(&mut self, what: &'static str) -> Result<(usize, u32), ParseError> {
        let (n, line) = self.integer(what)?;
        if n <= 0 {
            return Err(error(line, 0, out_of_range(what, "at least 1", n)));
        }
        let n = n.unsigned_abs();
        if n > MAX_ANGLES as u64 {
            let kind = ParseErrorKind::CountTooLarge {
                what,
                count: n,
                limit: MAX_ANGLES as u64,
            };
            return Err(error(line, 0, kind));
        }
        Ok((n as usize, line))
    }

    fn lamp_sets(&mut self) -> Result<Vec<LdtLampSet>, ParseError> {
        let (n, line) = self.integer("number of lamp sets")?;
        if !(1..=MAX_LAMP_SETS as i64).contains(&n) {
            return Err(error(
                line,
                0,
                out_of_range("number of lamp sets", "1 to 20", n),
            ));
        }
        // Six lines per set and ten direct ratios must follow.
        let n = n as usize;
        let room = self.lines.remaining_lines_up_to(6 * n + 10);
        if room < 6 * n + 10 {
            let kind = ParseErrorKind::CountTooLarge {
                what: "lamp sets (6 lines each, then 10 direct ratios)",
                count: n as u64,
                limit: (room.saturating_sub(10) / 6) as u64,
            };
            return Err(error(line, 0, kind));
        }
        let mut sets = Vec::with_capacity(n);
        for _ in 0..n {
            let (count, count_line) = self.integer("number of lamps")?;
            let count = i32::try_from(count).map_err(|_| {
                error(
                    count_line,
                    0,
                    out_of_range("number of lamps", "a 32-bit integer", count),
                )
            })?;
            sets.push(LdtLampSet {
                count,
                lamp_type: self.text("type of lamps")?,
                flux_lumens: self.number("total luminous flux of lamps")?.0,
                colour_temperature: self.text("colour temperature")?,
                colour_rendering: self.text("colour rendering")?,
                watts: self.number("wattage including ballast")?.0,
            });
        }
        Ok(sets)
    }

    fn plausible_percent(&mut self, what: &str, value: f64, line: u32) {
        if !(0.0..=100.0).contains(&value) {
            let msg = format!("{what} {value} % is outside 0–100 %");
            self.warnings
                .push(Warning::at(line, WarningCode::PercentRange, msg));
        }
    }

    fn check_divisibility(&mut self, isym: Isym, mc: usize, line: u32) {
        let divisor = match isym {
            Isym::C0C180 | Isym::C90C270 => 2,
            Isym::Quadrant => 4,
            Isym::None | Isym::Vertical => return,
        };
        if mc % divisor != 0 {
            let msg = format!(
                "Isym {} needs Mc divisible by {divisor}, found Mc {mc}; \
                 the stored planes are taken from the C angles",
                isym.code()
            );
            self.warnings
                .push(Warning::at(line, WarningCode::IsymDivisibility, msg));
        }
    }

    /// Dc/Dg ≠ 0 promise evenly spaced lists. When the list disagrees, the
    /// list is used: warn, and keep the step the list has (0 when it is
    /// uneven), so that the model and anything written from it agree.
    fn spacing(&mut self, what: &str, declared: f64, angles: &[f64], line: u32) -> f64 {
        let Some(actual) = super::disagreeing_step(declared, angles) else {
            return declared;
        };
        let found = if actual == 0.0 {
            "unevenly spaced".to_string()
        } else {
            format!("{actual}° apart")
        };
        let msg = format!(
            "{what} is {declared}° but the listed angles are {found}; the list is used \
             ({what} read as {actual})"
        );
        self.warnings
            .push(Warning::at(line, WarningCode::SpacingMismatch, msg));
        actual
    }
}

/// Refuses Mc and Ng that the rest of the file cannot hold, before anything
/// is allocated: every number needs at least one byte and a separator.
fn check_fits(
    tokens: &Tokens<'_>,
    isym: Isym,
    (mc, mc_line): (usize, u32),
    (ng, ng_line): (usize, u32),
) -> Result<(), ParseError> {
    let room = (tokens.remaining_bytes() as u64).div_ceil(2);
    if mc as u64 > room {
        let kind = ParseErrorKind::CountTooLarge {
            what: "Mc (C angles the rest of the file can hold)",
            count: mc as u64,
            limit: room,
        };
        return Err(error(mc_line, 0, kind));
    }
    let planes = nominal_stored_planes(isym, mc) as u64;
    let needed = mc as u64 + ng as u64 + planes * ng as u64;
    if needed > room {
        let kind = ParseErrorKind::CountTooLarge {
            what: "numbers for Mc C angles, Ng γ angles and the intensities",
            count: needed,
            limit: room,
        };
        return Err(error(ng_line, 0, kind));
    }
    Ok(())
}

fn number_token(token: Token<'_>, what: &'static str) -> Result<f64, ParseError> {
    parse_number(token.text)
        .map_err(|e| error(token.line, token.column, number_error(e, what, token.text)))
}

/// `n` strictly increasing angles within `range` (degrees) from the token
/// stream: C angles lie in 0–360, γ angles in 0–180, as for IES type C.
fn read_angles(
    tokens: &mut Tokens<'_>,
    what: &'static str,
    n: usize,
    range: (f64, f64),
) -> Result<Vec<f64>, ParseError> {
    let mut angles: Vec<f64> = Vec::with_capacity(n);
    for _ in 0..n {
        let (number, line, column) = tokens.next_plain_number_at().ok_or_else(|| {
            error(
                tokens.line(),
                0,
                ParseErrorKind::UnexpectedEof { expected: what },
            )
        })?;
        let value = match number {
            Ok(v) => v,
            Err(token) => number_token(token, what)?,
        };
        if !(range.0 - crate::model::ANGLE_TOLERANCE_DEG
            ..=range.1 + crate::model::ANGLE_TOLERANCE_DEG)
            .contains(&value)
        {
            let kind = ParseErrorKind::OutOfRange {
                what,
                expected: if range.1 > 180.0 {
                    "within 0–360°"
                } else {
                    "within 0–180°"
                },
                found: value.to_string(),
            };
            return Err(error(line, column, kind));
        }
        if let Some(&previous) = angles.last() {
            if value <= previous {
                let kind = ParseErrorKind::NotIncreasing {
                    what,
                    previous,
                    value,
                };
                return Err(error(line, column, kind));
            }
        }
        angles.push(value);
    }
    Ok(angles)
}

/// Reverses the order of the planes of `ng` values each.
fn reverse_planes(values: &mut [f64], ng: usize) {
    if ng == 0 {
        return;
    }
    let n = values.len() / ng;
    for k in 0..n / 2 {
        let (head, tail) = values.split_at_mut((n - 1 - k) * ng);
        head[k * ng..(k + 1) * ng].swap_with_slice(&mut tail[..ng]);
    }
}

/// The intensities of the stored planes, plane by plane, γ fastest.
fn read_values(
    tokens: &mut Tokens<'_>,
    horizontal: &[f64],
    vertical: &[f64],
) -> Result<Vec<f64>, ParseError> {
    let ng = vertical.len();
    let total = horizontal.len() * ng;
    // Bounded by what the rest of the file can hold (a number and a blank
    // each), whatever the counts say; past that bound (a corrupt count) the
    // slots come one at a time, until the input ends.
    let mut values = vec![0.0; total.min(tokens.remaining_bytes() / 2 + 1)];
    let mut k = 0;
    while k < total {
        if k == values.len() {
            values.push(0.0);
        }
        let (read, stop) = tokens.fill_plain_numbers(&mut values[k..]);
        k += read;
        match stop {
            Some(token) => {
                values[k] = number_token(token, "intensity")?;
                k += 1;
            }
            None if k < values.len() => {
                let kind = ParseErrorKind::TruncatedTable {
                    expected: total,
                    found: k,
                    plane_deg: horizontal[k / ng],
                    angle_deg: vertical[k % ng],
                };
                return Err(error(tokens.line(), 0, kind));
            }
            None => {}
        }
    }
    Ok(values)
}
