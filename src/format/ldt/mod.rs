//! EULUMDAT (`.ldt`): reading ([`parse`]) and writing ([`write()`], [`to_string`]).
//!
//! # Mapping onto the model
//!
//! * [`Photometry::horizontal_angles`](crate::model::Photometry::horizontal_angles)
//!   are the C angles of the **stored** planes, picked out of the full list of
//!   Mc C angles ([`LdtHeader::c_angles`](crate::model::LdtHeader::c_angles)) by Isym:
//!
//!   | Isym | stored planes | nominal count |
//!   |---|---|---|
//!   | 0 | all | Mc |
//!   | 1 | the first listed (normally C0) | 1 |
//!   | 2 | C0 … C180 | Mc/2 + 1 |
//!   | 3 | C270 … C345, C0 … C90, C270 first (the definition's order) | Mc/2 + 1 |
//!   | 4 | C0 … C90 | Mc/4 + 1 |
//!
//!   The planes are found **by angle**: the list must contain the bounding
//!   angles (C0 and C180 for Isym 2, …), and every listed angle between them
//!   is a stored plane. When that count differs from the nominal one, or Mc is
//!   not divisible as Isym requires (even for 2 and 3, by 4 for 4), the file
//!   is read with a warning, since other tools may count differently.
//! * **Isym 3** stores its planes as the EULUMDAT definition indexes them:
//!   the first stored plane is Mc1 = 3·Mc/4 + 1 (C270), the last Mc2 = Mc1 +
//!   Mc/2 counted round the circle (C90), so a file holds C270, C285 …
//!   C345, C0, C15 … C90 — how Relux, luxpy and eulumdat-py read it. The
//!   model keeps the equivalent planes C90 … C270 (the mirror images
//!   C → 180° − C, about the C90–C270 plane of symmetry), so the file's
//!   C270 plane is the model's C270, its C0 the model's C180 and its C90
//!   the model's C90. The writer writes the definition's order back.
//!   Some tools (eulumdat-rs and files it wrote) store C90 … C270 instead,
//!   which turns the light by 180° (street and house side swap); read
//!   those with [`ParseOptions::isym3_c90_first`]
//!   ([`ReadOptions::isym3_c90_first`](crate::format::ReadOptions::isym3_c90_first),
//!   `--ldt-isym3-c90-first` on the command line).
//! * [`Photometry::vertical_angles`](crate::model::Photometry::vertical_angles) are
//!   the Ng γ angles; values are the intensities as written (cd/klm), plane by
//!   plane, γ fastest. Absolute candela = value × conversion factor × flux of
//!   lamp set 1 / 1000 ([`Photometry::candela_scale`](crate::model::Photometry::candela_scale)).
//! * Mc and Ng are checked against the data and dropped. An Mc or Ng smaller
//!   than the data — numbers left after the intensities, which shift every
//!   plane — is refused with the line of the first extra number
//!   ([`ParseErrorKind::CountMismatch`](crate::error::ParseErrorKind::CountMismatch)),
//!   as IES refuses a long candela table. Blank lines after the data are
//!   fine, and so is trailing text that is not a number (`END`, a note):
//!   it is ignored with a warning.
//! * Dc and Dg are kept as written (0 = uneven spacing) when they agree with
//!   the listed angles. When they do not (Dc = 90 with C angles every 15°),
//!   **the list is trusted**: the file reads with a warning and the header
//!   keeps the step the list has (0 when uneven), so a file written from it
//!   is consistent. Other readers differ here — some place the planes by
//!   Dc — by up to 43 % of the peak on such files.

mod read;
mod scan;
mod write;

pub use read::{ParseOptions, parse, parse_with};
pub use write::{to_string, write};

// Writing: text fields longer than MAX_TEXT_BYTES are cut (fit_text), and
// format::to_bytes reports each cut as a warning (text_warnings).

use crate::error::{Warning, WarningCode};
use crate::model::{Isym, LdtHeader};
use std::ops::Range;

/// The longest text field EULUMDAT readers accept, in bytes of the written
/// (UTF-8) line: 78, so also at most 78 characters in any encoding a reader
/// assumes.
pub const MAX_TEXT_BYTES: usize = 78;

/// `text` cut to at most [`MAX_TEXT_BYTES`] bytes, at a character boundary.
#[must_use]
pub fn fit_text(text: &str) -> &str {
    if text.len() <= MAX_TEXT_BYTES {
        return text;
    }
    let mut end = MAX_TEXT_BYTES;
    while !text.is_char_boundary(end) {
        end -= 1;
    }
    &text[..end]
}

/// The text fields of a header with their names, in file order.
pub(crate) fn text_fields(h: &LdtHeader) -> Vec<(String, &str)> {
    let mut fields: Vec<(String, &str)> = [
        ("company (line 1)", &h.company),
        ("report number (line 8)", &h.report_number),
        ("luminaire name (line 9)", &h.luminaire_name),
        ("luminaire number (line 10)", &h.luminaire_number),
        ("file name (line 11)", &h.file_name),
        ("date / user (line 12)", &h.date_user),
    ]
    .into_iter()
    .map(|(what, text)| (what.to_string(), text.as_str()))
    .collect();
    for (i, s) in h.lamp_sets.iter().enumerate() {
        let n = i + 1;
        fields.push((format!("lamp set {n} type"), &s.lamp_type));
        fields.push((
            format!("lamp set {n} colour temperature"),
            &s.colour_temperature,
        ));
        fields.push((
            format!("lamp set {n} colour rendering"),
            &s.colour_rendering,
        ));
    }
    fields
}

/// Warnings for the text fields that the writer cuts to
/// [`MAX_TEXT_BYTES`], one per field.
#[must_use]
pub fn text_warnings(h: &LdtHeader) -> Vec<Warning> {
    text_fields(h)
        .into_iter()
        .filter(|(_, text)| text.len() > MAX_TEXT_BYTES)
        .map(|(what, text)| {
            Warning::general(
                WarningCode::TextTruncated,
                format!(
                    "EULUMDAT {what} is {} bytes long; written cut to {MAX_TEXT_BYTES}: {:?}",
                    text.len(),
                    fit_text(text)
                ),
            )
        })
        .collect()
}

/// The most lamp sets a EULUMDAT file may declare (line 26).
pub const MAX_LAMP_SETS: usize = 20;

/// Spacings Dc/Dg within this many degrees of the listed angles' spacing agree.
pub const SPACING_TOLERANCE_DEG: f64 = 1e-4;

/// Whether consecutive angles are all `step` apart, to [`SPACING_TOLERANCE_DEG`].
fn spaced_by(angles: &[f64], step: f64) -> bool {
    angles
        .windows(2)
        .all(|w| ((w[1] - w[0]) - step).abs() <= SPACING_TOLERANCE_DEG)
}

/// The common step of evenly spaced angles (to [`SPACING_TOLERANCE_DEG`]),
/// the Dc or Dg a writer declares; `None` for uneven angles or fewer than two.
pub(crate) fn uniform_step(angles: &[f64]) -> Option<f64> {
    let step = angles.get(1)? - angles[0];
    spaced_by(angles, step).then_some(step)
}

/// When a declared step (Dc, Dg; 0 = uneven) disagrees with the listed
/// angles, the step the list has (0 when it is uneven); `None` when they
/// agree (or there are fewer than two angles).
pub(crate) fn disagreeing_step(declared: f64, angles: &[f64]) -> Option<f64> {
    if declared == 0.0 || angles.len() < 2 || spaced_by(angles, declared) {
        return None;
    }
    Some(uniform_step(angles).unwrap_or(0.0))
}

/// The number of planes Isym stores for Mc listed C angles, by the standard's
/// count (Mc, 1, Mc/2 + 1, Mc/2 + 1, Mc/4 + 1).
#[must_use]
pub const fn nominal_stored_planes(isym: Isym, mc: usize) -> usize {
    match isym {
        Isym::None => mc,
        Isym::Vertical => 1,
        Isym::C0C180 | Isym::C90C270 => mc / 2 + 1,
        Isym::Quadrant => mc / 4 + 1,
    }
}

/// The angles that bound the stored planes for an Isym, when there are any.
const fn bounds(isym: Isym) -> Option<(f64, f64)> {
    match isym {
        Isym::None | Isym::Vertical => None,
        Isym::C0C180 => Some((0.0, 180.0)),
        Isym::C90C270 => Some((90.0, 270.0)),
        Isym::Quadrant => Some((0.0, 90.0)),
    }
}

/// The stored planes of a file: the model's horizontal angles (increasing)
/// and whether the file lists them in the opposite order.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct StoredPlanes {
    /// The model's horizontal angles, increasing.
    pub(crate) angles: Vec<f64>,
    /// True when the file's k-th stored plane is the model's last but k
    /// (Isym 3 in the definition's order).
    pub(crate) reversed: bool,
    /// The C angles of the stored planes in the order the file lists them.
    pub(crate) file_angles: Vec<f64>,
}

/// The stored planes that Isym picks out of the full C-angle list
/// (increasing), as the model holds them.
///
/// Isym 0: all of them; Isym 1: the first; Isym 2, 4: those from the
/// bounding angle to the other (C0–C180, C0–C90), inclusive. Isym 3: the
/// file holds C270 … (the end of the list), C0 … C90 (the definition's
/// order, see the module docs), which the model keeps as their mirror images
/// 180° − C, C90 … C270; with `c90_first` the file holds C90 … C270 as they
/// are. Returns the missing bound in degrees when the list lacks it, or 0
/// for an empty list.
pub(crate) fn stored_planes(
    isym: Isym,
    c_angles: &[f64],
    c90_first: bool,
) -> Result<StoredPlanes, f64> {
    let range = stored_range(isym, c_angles)?;
    if isym != Isym::C90C270 || c90_first {
        let angles = c_angles[range].to_vec();
        return Ok(StoredPlanes {
            file_angles: angles.clone(),
            angles,
            reversed: false,
        });
    }
    // C270 … end, then start … C90, mirrored and so decreasing; the model
    // takes them in reverse. A mirror image that is on the list (as it is
    // for any list symmetric about C90–C270) is taken from the list, so
    // angles keep the digits they were written with.
    let (i90, i270) = (range.start, range.end - 1);
    let file: Vec<f64> = c_angles[i270..]
        .iter()
        .chain(&c_angles[..=i90])
        .copied()
        .collect();
    let angles: Vec<f64> = file
        .iter()
        .rev()
        .map(|&c| {
            let m = (180.0 - c).rem_euclid(360.0);
            let i = c_angles.partition_point(|&a| a < m - crate::model::ANGLE_TOLERANCE_DEG);
            c_angles
                .get(i)
                .copied()
                .filter(|&a| (a - m).abs() <= crate::model::ANGLE_TOLERANCE_DEG)
                .unwrap_or(m)
        })
        .collect();
    Ok(StoredPlanes {
        angles,
        reversed: true,
        file_angles: file,
    })
}

/// The entries from the first bound to the second (Isym 2, 3, 4), all of
/// them (Isym 0) or the first (Isym 1).
fn stored_range(isym: Isym, c_angles: &[f64]) -> Result<Range<usize>, f64> {
    if c_angles.is_empty() {
        return Err(0.0);
    }
    let Some((lo, hi)) = bounds(isym) else {
        return Ok(match isym {
            Isym::Vertical => 0..1,
            _ => 0..c_angles.len(),
        });
    };
    let find = |a: f64| {
        c_angles
            .iter()
            .position(|&c| (c - a).abs() <= crate::model::ANGLE_TOLERANCE_DEG)
            .ok_or(a)
    };
    let (i, j) = (find(lo)?, find(hi)?);
    if j < i {
        return Err(hi);
    }
    Ok(i..j + 1)
}
