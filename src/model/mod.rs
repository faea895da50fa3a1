//! The photometric model: one candela table, whatever file it came from.
//!
//! A [`Photometry`] keeps what the file said, once: the angles and values as
//! written, and the header of its format ([`IesHeader`] or [`LdtHeader`]) with
//! every field a writer needs to reproduce the file. What the file *means* is
//! derived on demand and never stored beside the raw values:
//!
//! * absolute candela = value × [`Photometry::candela_scale`], where the scale is
//!   - IES: candela multiplier × ballast factor × (the 12th number, but only for
//!     LM-63-1986/1991 where it is the ballast-lamp photometric factor);
//!   - EULUMDAT: conversion factor × flux of lamp set 1 / 1000 (values are cd/klm);
//! * the [`Symmetry`] follows from the stored horizontal angles;
//! * lamp lumens, metadata and the luminous opening follow from the header.
//!
//! Header counts are checked against the data by the readers and then dropped:
//! the vectors know their lengths.

use crate::error::{Error, ParseErrorKind, Result, Warning};

mod ies;
mod ldt;
mod spectrum;
pub(crate) mod vertical;

pub use ies::{
    IesHeader, IesVersion, Keyword, LampLumens, Tilt, TiltGeometry, TiltTable, UnitsType,
};
pub use ldt::{Isym, Ityp, LdtHeader, LdtLampSet};
pub use spectrum::Spectrum;

/// How the angles of a photometric table map onto directions (LM-63 field 6).
///
/// See the crate documentation for the frames.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub enum PhotometricType {
    /// Type C: vertical polar axis; C planes around it, γ from the nadir.
    /// Almost every architectural and road luminaire.
    #[default]
    C,
    /// Type B: horizontal polar axis (y); H lateral, V along the beam plane.
    /// Floodlights.
    B,
    /// Type A: horizontal polar axis (x); automotive and signal lamps.
    A,
}

impl PhotometricType {
    /// The LM-63 code: 1 for C, 2 for B, 3 for A.
    #[must_use]
    pub const fn code(self) -> u8 {
        match self {
            PhotometricType::C => 1,
            PhotometricType::B => 2,
            PhotometricType::A => 3,
        }
    }

    /// The letter used in reports: "C", "B" or "A".
    #[must_use]
    pub const fn letter(self) -> &'static str {
        match self {
            PhotometricType::C => "C",
            PhotometricType::B => "B",
            PhotometricType::A => "A",
        }
    }
}

impl TryFrom<u8> for PhotometricType {
    type Error = u8;
    /// Reads the LM-63 photometric type code (1 C, 2 B, 3 A).
    fn try_from(code: u8) -> std::result::Result<Self, u8> {
        match code {
            1 => Ok(PhotometricType::C),
            2 => Ok(PhotometricType::B),
            3 => Ok(PhotometricType::A),
            other => Err(other),
        }
    }
}

/// Which part of the sphere the stored horizontal angles cover, and how the
/// rest follows.
///
/// For type C (angles are C planes, degrees):
///
/// | variant | stored planes | everything else |
/// |---|---|---|
/// | `Rotational` | one plane | I(C, γ) = I(C₀, γ) |
/// | `Quadrant` | 0–90 | mirrored about both C0–C180 and C90–C270 |
/// | `BilateralC0C180` | 0–180 | I(C) = I(360 − C) |
/// | `BilateralC90C270` | 90–270 | I(C) = I(180 − C) |
/// | `None` | 0–360 or 0–(360 − Δ) | periodic across the seam |
///
/// For types B and A the horizontal angles are the lateral angles H:
/// `Lateral` means H 0–90 is stored and I(−H) = I(H); `None` means −90–90.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub enum Symmetry {
    /// One plane describes every plane (rotationally symmetric).
    Rotational,
    /// Symmetric about both the C0–C180 and C90–C270 planes (0–90 stored).
    Quadrant,
    /// Symmetric about the C0–C180 plane (0–180 stored).
    BilateralC0C180,
    /// Symmetric about the C90–C270 plane (90–270 stored).
    BilateralC90C270,
    /// Types B/A: symmetric about H = 0 (0–90 stored).
    Lateral,
    /// No symmetry: the full range is stored.
    None,
}

impl Symmetry {
    /// A short name for reports: `rotational`, `quadrant`, `c0-c180`,
    /// `c90-c270`, `lateral` or `none`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Symmetry::Rotational => "rotational",
            Symmetry::Quadrant => "quadrant",
            Symmetry::BilateralC0C180 => "c0-c180",
            Symmetry::BilateralC90C270 => "c90-c270",
            Symmetry::Lateral => "lateral",
            Symmetry::None => "none",
        }
    }
}

/// The file format a photometry was read from (or will be written as).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum Format {
    /// IES LM-63 (`.ies`).
    Ies,
    /// EULUMDAT (`.ldt`).
    Ldt,
    /// IES TM-33-23 / ATLA S001 XML (`.tm33`, `.xml`). Read into an IES
    /// header (see `format::tm33`), so a photometry read from it reports
    /// [`Format::Ies`] from [`Photometry::format`].
    Tm33,
}

impl Format {
    /// The format named by a file extension (`ies`, `ldt`, `eul`, `tm33`,
    /// `xml`; any case).
    #[must_use]
    pub fn from_extension(ext: &str) -> Option<Format> {
        match ext.to_ascii_lowercase().as_str() {
            "ies" => Some(Format::Ies),
            "ldt" | "eul" => Some(Format::Ldt),
            "tm33" | "xml" => Some(Format::Tm33),
            _ => None,
        }
    }

    /// The lower-case name: "ies", "ldt" or "tm33".
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Format::Ies => "ies",
            Format::Ldt => "ldt",
            Format::Tm33 => "tm33",
        }
    }
}

/// The format-specific header a photometry carries.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub enum Header {
    /// An IES LM-63 header.
    Ies(IesHeader),
    /// A EULUMDAT header.
    Ldt(LdtHeader),
}

/// Descriptive fields common to both formats, derived from the header.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Metadata {
    /// Manufacturer (`[MANUFAC]`; LDT line 1).
    pub manufacturer: Option<String>,
    /// Luminaire description (`[LUMINAIRE]`; LDT line 9).
    pub luminaire: Option<String>,
    /// Catalogue number (`[LUMCAT]`; LDT line 10).
    pub catalogue_number: Option<String>,
    /// Lamp description (`[LAMP]`; LDT lamp type of set 1).
    pub lamp: Option<String>,
    /// Lamp catalogue number (`[LAMPCAT]`).
    pub lamp_catalogue: Option<String>,
    /// Test report (`[TEST]`; LDT line 8).
    pub test_report: Option<String>,
    /// Test laboratory (`[TESTLAB]`).
    pub test_lab: Option<String>,
    /// Issue or test date (`[ISSUEDATE]`, `[TESTDATE]`, `[DATE]`; LDT line 12).
    pub date: Option<String>,
}

/// Size of the luminous opening in metres (negative values keep the LM-63-2002
/// convention for round and spherical shapes).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct LuminousOpening {
    /// Width, metres (perpendicular to C0–C180; LDT: luminous width, 0 = round).
    pub width_metres: f64,
    /// Length, metres (along C0–C180; LDT: luminous length or diameter).
    pub length_metres: f64,
    /// Height, metres (LDT: mean of the four luminous heights).
    pub height_metres: f64,
}

/// A goniometric light distribution as read from a file.
///
/// Values are stored plane by plane: `values[h * nv + v]` belongs to
/// horizontal angle `h` and vertical angle `v`. See the module docs for what is
/// stored and what is derived. Equality compares the data and the header,
/// not the warnings (which name lines of the file they came from).
#[derive(Debug, Clone)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Photometry {
    photometric_type: PhotometricType,
    vertical_angles: Vec<f64>,
    horizontal_angles: Vec<f64>,
    values: Vec<f64>,
    header: Header,
    warnings: Vec<crate::error::Warning>,
    /// Derived from `vertical_angles` (type C), for the flux.
    #[cfg_attr(feature = "serde", serde(skip))]
    vertical_weights: vertical::VerticalWeights,
}

impl PartialEq for Photometry {
    fn eq(&self, other: &Self) -> bool {
        self.photometric_type == other.photometric_type
            && self.vertical_angles == other.vertical_angles
            && self.horizontal_angles == other.horizontal_angles
            && self.values == other.values
            && self.header == other.header
    }
}

/// The largest number of angles gonio accepts on either axis.
///
/// Real files have at most a few thousand; the bound keeps a corrupt count
/// from driving an allocation.
pub const MAX_ANGLES: usize = 100_000;

/// The largest absolute candela gonio accepts, |value| × candela scale.
///
/// The sun seen from the earth is about 3·10²⁷ cd; a table beyond this bound
/// is corrupt. The margin to `f64::MAX` (about 10³⁰⁸) keeps every figure
/// derived from it finite: flux (≤ 4π × the peak), illuminance at any
/// distance a scene can hold, sums over the largest grids.
pub const MAX_CANDELA: f64 = 1e30;

/// The smallest rated lamp flux gonio takes as a rating (lumens): LOR,
/// cd/klm and the other ratios to it stay finite for any table within
/// [`MAX_CANDELA`]. Smaller (positive) figures read as no rating.
pub const MIN_LAMP_LUMENS: f64 = 1e-6;

/// The one angle tolerance of the crate, degrees: two angles closer than this
/// are one direction. Stored angles must be at least this far apart (the
/// sampler would merge them while the zonal method weighs both, so such a
/// table is refused), and every comparison of angles — range ends, mirror
/// planes, the closing C360 plane, merged nodes — uses it.
pub const ANGLE_TOLERANCE_DEG: f64 = 1e-6;

/// The table part of a photometry, by name: what [`Photometry::new`] checks
/// and keeps. Named fields, so that the two angle lists cannot be swapped
/// without it showing.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CandelaTable {
    /// How the angles map onto directions.
    pub photometric_type: PhotometricType,
    /// Vertical angles (type C: γ), degrees, strictly increasing.
    pub vertical_angles: Vec<f64>,
    /// Horizontal angles (type C: C planes), degrees, strictly increasing.
    pub horizontal_angles: Vec<f64>,
    /// Values as written, plane by plane: `values[h * nv + v]`.
    pub values: Vec<f64>,
}

impl Photometry {
    /// Builds a photometry, checking that the table is consistent.
    ///
    /// Refuses with [`Error::Table`] when: either angle list is empty
    /// ([`ParseErrorKind::Missing`]) or longer than [`MAX_ANGLES`]
    /// ([`ParseErrorKind::CountTooLarge`]), an angle or value is not finite
    /// ([`ParseErrorKind::NotFinite`]), angles do not increase by at least
    /// [`ANGLE_TOLERANCE_DEG`] ([`ParseErrorKind::NotIncreasing`]), type C
    /// planes span more than 360° ([`ParseErrorKind::OutOfRange`]),
    /// `values.len() != nh × nv` ([`ParseErrorKind::CountMismatch`]), or the
    /// candela scale (see [`candela_scale`](Self::candela_scale)) is negative
    /// or not finite, or a value × the scale exceeds [`MAX_CANDELA`] in
    /// magnitude ([`ParseErrorKind::Other`]).
    pub fn new(table: CandelaTable, header: Header) -> Result<Photometry> {
        let CandelaTable {
            photometric_type,
            vertical_angles,
            horizontal_angles,
            values,
        } = table;
        check_angles("vertical angles", &vertical_angles)?;
        check_angles("horizontal angles", &horizontal_angles)?;
        if photometric_type == PhotometricType::C {
            let span = horizontal_angles[horizontal_angles.len() - 1] - horizontal_angles[0];
            if span > 360.0 + ANGLE_TOLERANCE_DEG {
                return Err(Error::Table(ParseErrorKind::OutOfRange {
                    what: "horizontal angles",
                    expected: "to span at most 360° (type C planes)",
                    found: format!("a span of {span}°"),
                }));
            }
        }
        let expected = vertical_angles.len() * horizontal_angles.len();
        if values.len() != expected {
            return Err(Error::Table(ParseErrorKind::CountMismatch {
                what: "candela values (horizontal × vertical angles)",
                expected,
                found: values.len(),
            }));
        }
        if !all_finite(&values) {
            let bad = values
                .iter()
                .find(|v| !v.is_finite())
                .copied()
                .unwrap_or(f64::NAN);
            return Err(Error::Table(ParseErrorKind::NotFinite {
                what: "candela value",
                found: bad.to_string(),
            }));
        }
        check_candela_scale(&header, &values)
            .map_err(|m| Error::Table(ParseErrorKind::Other(m)))?;
        let vertical_weights = match photometric_type {
            PhotometricType::C => vertical::VerticalWeights::of_type_c(&vertical_angles),
            PhotometricType::B | PhotometricType::A => vertical::VerticalWeights::default(),
        };
        Ok(Photometry {
            photometric_type,
            vertical_angles,
            horizontal_angles,
            values,
            header,
            warnings: Vec::new(),
            vertical_weights,
        })
    }

    /// Adds warnings (for readers and converters).
    #[must_use]
    pub fn with_warnings(mut self, warnings: Vec<Warning>) -> Self {
        self.warnings.extend(warnings);
        self
    }

    /// Adds one warning.
    pub fn push_warning(&mut self, warning: Warning) {
        self.warnings.push(warning);
    }

    /// Warnings collected while reading or converting.
    #[must_use]
    pub fn warnings(&self) -> &[Warning] {
        &self.warnings
    }

    /// The photometric type.
    #[must_use]
    pub fn photometric_type(&self) -> PhotometricType {
        self.photometric_type
    }

    /// Vertical angles (γ for type C, V for B/A), degrees, increasing.
    #[must_use]
    pub fn vertical_angles(&self) -> &[f64] {
        &self.vertical_angles
    }

    /// The cosines and zonal weights of the vertical angles (type C; empty
    /// otherwise), for the flux.
    pub(crate) fn vertical_weights(&self) -> &vertical::VerticalWeights {
        &self.vertical_weights
    }

    /// Horizontal angles of the stored planes (C for type C, H for B/A),
    /// degrees, increasing.
    #[must_use]
    pub fn horizontal_angles(&self) -> &[f64] {
        &self.horizontal_angles
    }

    /// The values as written (cd for IES, cd/klm for EULUMDAT), plane by plane.
    #[must_use]
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// The values of stored plane `h` as written.
    ///
    /// # Panics
    /// If `h >= horizontal_angles().len()`.
    #[must_use]
    pub fn plane_values(&self, h: usize) -> &[f64] {
        let nv = self.vertical_angles.len();
        &self.values[h * nv..(h + 1) * nv]
    }

    /// The format-specific header.
    #[must_use]
    pub fn header(&self) -> &Header {
        &self.header
    }

    /// The format-specific header, mutably (for editing metadata before writing).
    pub fn header_mut(&mut self) -> &mut Header {
        &mut self.header
    }

    /// The format this photometry's header belongs to.
    #[must_use]
    pub fn format(&self) -> Format {
        match self.header {
            Header::Ies(_) => Format::Ies,
            Header::Ldt(_) => Format::Ldt,
        }
    }

    /// The standard's name for reports: "LM-63-2002", "EULUMDAT", ….
    #[must_use]
    pub fn standard(&self) -> &'static str {
        match &self.header {
            Header::Ies(h) => h.version.name(),
            Header::Ldt(_) => "EULUMDAT",
        }
    }

    /// The one factor that turns a value as written into absolute candela.
    ///
    /// IES: multiplier × ballast factor × (12th number for LM-63-1986/1991).
    /// EULUMDAT: conversion factor × flux of lamp set 1 / 1000.
    #[must_use]
    pub fn candela_scale(&self) -> f64 {
        scale_of(&self.header)
    }

    /// Absolute candela at stored plane `h`, vertical index `v` (as written ×
    /// [`candela_scale`](Self::candela_scale); negative values are kept).
    ///
    /// # Panics
    /// If an index is out of range.
    #[must_use]
    pub fn candela(&self, h: usize, v: usize) -> f64 {
        self.values[h * self.vertical_angles.len() + v] * self.candela_scale()
    }

    /// Absolute candela of every stored value, plane by plane.
    pub fn candela_values(&self) -> impl ExactSizeIterator<Item = f64> + '_ {
        let scale = self.candela_scale();
        self.values.iter().map(move |v| v * scale)
    }

    /// The largest absolute candela value stored (0 for an all-dark table).
    #[must_use]
    pub fn max_candela(&self) -> f64 {
        // Rounding is monotonic: the largest product is the largest value
        // times the (positive) scale.
        let scale = self.candela_scale();
        if scale > 0.0 {
            self.largest_value() * scale
        } else {
            self.candela_values().fold(0.0, f64::max)
        }
    }

    /// The largest stored value, or 0 when none is above 0.
    pub(crate) fn largest_value(&self) -> f64 {
        largest_of(&self.values, |v| v)
    }

    /// The symmetry implied by the stored horizontal angles.
    ///
    /// Type C: one plane → rotational; last angle 90 → quadrant; 0…180 →
    /// C0–C180; 90…270 → C90–C270; anything else → none. Types B/A: first
    /// angle ≥ 0 → lateral; one plane → rotational; else none.
    #[must_use]
    pub fn symmetry(&self) -> Symmetry {
        let h = &self.horizontal_angles;
        let (first, last) = (h[0], h[h.len() - 1]);
        if h.len() == 1 {
            return Symmetry::Rotational;
        }
        let near = |a: f64, b: f64| (a - b).abs() < 1e-6;
        match self.photometric_type {
            PhotometricType::C => {
                if near(first, 0.0) && near(last, 90.0) {
                    Symmetry::Quadrant
                } else if near(first, 0.0) && near(last, 180.0) {
                    Symmetry::BilateralC0C180
                } else if near(first, 90.0) && near(last, 270.0) {
                    Symmetry::BilateralC90C270
                } else {
                    Symmetry::None
                }
            }
            PhotometricType::B | PhotometricType::A => {
                if first >= -1e-6 {
                    Symmetry::Lateral
                } else {
                    Symmetry::None
                }
            }
        }
    }

    /// Whether a type C table stores a first plane and a closing plane 360°
    /// after it (C0 and C360) whose values differ (relative 1e-9). They are
    /// one direction: the sampler, the flux and the EULUMDAT writer use the
    /// first.
    #[must_use]
    pub fn closing_plane_differs(&self) -> bool {
        const REL_EPS: f64 = 1e-9;
        let h = &self.horizontal_angles;
        let n = h.len();
        if self.photometric_type != PhotometricType::C || !closes_the_circle(h) {
            return false;
        }
        self.plane_values(0)
            .iter()
            .zip(self.plane_values(n - 1))
            .any(|(a, b)| (a - b).abs() > REL_EPS * a.abs().max(b.abs()).max(1.0))
    }

    /// Whether the photometry is absolute (IES lumens −1; EULUMDAT negative
    /// lamp count): the values are the luminaire's own and LOR is undefined.
    #[must_use]
    pub fn is_absolute(&self) -> bool {
        match &self.header {
            Header::Ies(h) => h.lumens_per_lamp == LampLumens::Absolute,
            Header::Ldt(h) => h.lamp_sets.first().is_some_and(|s| s.count < 0),
        }
    }

    /// Total rated lamp lumens, or `None` for absolute photometry or when the
    /// file gives no lamp lumens of at least [`MIN_LAMP_LUMENS`] (below it
    /// every ratio to the lamp flux could overflow; the readers warn).
    ///
    /// IES: number of lamps × lumens per lamp. EULUMDAT: flux of lamp set 1
    /// (the set the intensities are relative to).
    #[must_use]
    pub fn lamp_lumens(&self) -> Option<f64> {
        if self.is_absolute() {
            return None;
        }
        let lumens = match &self.header {
            Header::Ies(h) => match h.lumens_per_lamp {
                LampLumens::Rated(lm) => Some(lm * h.lamp_count),
                LampLumens::Absolute => None,
            },
            Header::Ldt(h) => h.lamp_sets.first().map(|s| s.flux_lumens),
        };
        lumens.filter(|&lm| lm >= MIN_LAMP_LUMENS && lm.is_finite())
    }

    /// Input power in watts (IES input watts; EULUMDAT sum over lamp sets).
    #[must_use]
    pub fn input_watts(&self) -> f64 {
        match &self.header {
            Header::Ies(h) => h.input_watts,
            Header::Ldt(h) => h.lamp_sets.iter().map(|s| s.watts).sum(),
        }
    }

    /// Descriptive metadata common to both formats.
    #[must_use]
    pub fn metadata(&self) -> Metadata {
        let own = |s: &str| {
            let t = s.trim();
            (!t.is_empty()).then(|| t.to_string())
        };
        match &self.header {
            Header::Ies(h) => {
                let kw = |k: &str| h.keyword(k).and_then(own);
                Metadata {
                    manufacturer: kw("MANUFAC"),
                    luminaire: kw("LUMINAIRE").or_else(|| free_text_name(h)),
                    catalogue_number: kw("LUMCAT")
                        .or_else(|| free_text(h, &["CATALOG NUMBER", "CATALOG", "LUMCAT"])),
                    lamp: kw("LAMP").or_else(|| free_text(h, &["LAMPS", "LAMP"])),
                    lamp_catalogue: kw("LAMPCAT"),
                    test_report: kw("TEST"),
                    test_lab: kw("TESTLAB"),
                    date: kw("ISSUEDATE")
                        .or_else(|| kw("TESTDATE"))
                        .or_else(|| kw("DATE")),
                }
            }
            Header::Ldt(h) => Metadata {
                manufacturer: own(&h.company),
                luminaire: own(&h.luminaire_name),
                catalogue_number: own(&h.luminaire_number),
                lamp: h.lamp_sets.first().and_then(|s| own(&s.lamp_type)),
                lamp_catalogue: None,
                test_report: own(&h.report_number),
                test_lab: None,
                date: own(&h.date_user),
            },
        }
    }

    /// A title for reports and plots: the luminaire, else the catalogue number,
    /// else the manufacturer, else `None`.
    #[must_use]
    pub fn title(&self) -> Option<String> {
        let m = self.metadata();
        m.luminaire.or(m.catalogue_number).or(m.manufacturer)
    }

    /// The IES TILT table, when the file has one that was read (`TILT=INCLUDE`
    /// or a TILT file that could be used); `None` for EULUMDAT.
    #[must_use]
    pub fn tilt_table(&self) -> Option<&TiltTable> {
        match &self.header {
            Header::Ies(h) => h.tilt.table(),
            Header::Ldt(_) => None,
        }
    }

    /// The luminous opening in metres.
    #[must_use]
    pub fn luminous_opening(&self) -> LuminousOpening {
        match &self.header {
            Header::Ies(h) => {
                let k = h.units.metres_per_unit();
                LuminousOpening {
                    width_metres: h.width * k,
                    length_metres: h.length * k,
                    height_metres: h.height * k,
                }
            }
            Header::Ldt(h) => LuminousOpening {
                width_metres: h.luminous_width_mm / 1000.0,
                length_metres: h.luminous_length_mm / 1000.0,
                height_metres: h.luminous_height_mm.iter().sum::<f64>() / 4000.0,
            },
        }
    }

    /// Replaces the table, keeping the header, the warnings and the checks of
    /// [`Photometry::new`].
    pub fn replace_table(&mut self, table: CandelaTable) -> Result<()> {
        let p = Photometry::new(table, self.header.clone())?;
        // Every field but the header and the warnings, named, so that a new
        // one (like the derived weights) cannot be left behind.
        let Photometry {
            photometric_type,
            vertical_angles,
            horizontal_angles,
            values,
            header: _,
            warnings: _,
            vertical_weights,
        } = p;
        self.photometric_type = photometric_type;
        self.vertical_angles = vertical_angles;
        self.horizontal_angles = horizontal_angles;
        self.values = values;
        self.vertical_weights = vertical_weights;
        Ok(())
    }
}

/// What an LM-63-1986 file (no keywords) says in its free text under one of
/// `labels` ("LUMINAIRE: Stella 180", any case): the text after the colon up
/// to a tab or a run of three blanks (where a second label on the line
/// begins). `None` for later editions, whose keywords say it.
fn free_text(h: &IesHeader, labels: &[&str]) -> Option<String> {
    if h.version != IesVersion::Lm63_1986 {
        return None;
    }
    h.labels.iter().find_map(|line| {
        let (label, value) = line.split_once(':')?;
        let label = label.trim();
        if !labels.iter().any(|l| label.eq_ignore_ascii_case(l)) {
            return None;
        }
        let value = value.trim_start();
        let end = value
            .find('\t')
            .into_iter()
            .chain(value.find("   "))
            .min()
            .unwrap_or(value.len());
        let value = value[..end].trim();
        (!value.is_empty()).then(|| value.to_string())
    })
}

/// The luminaire an LM-63-1986 file names in its free text: a
/// "LUMINAIRE:" line ([`free_text`]), else the first line with a letter in
/// it, its runs of blanks collapsed. `None` for later editions.
fn free_text_name(h: &IesHeader) -> Option<String> {
    if h.version != IesVersion::Lm63_1986 {
        return None;
    }
    free_text(h, &["LUMINAIRE"]).or_else(|| {
        h.labels
            .iter()
            .find(|l| l.chars().any(char::is_alphabetic))
            .map(|l| l.split_whitespace().collect::<Vec<_>>().join(" "))
    })
}

/// Whether stored type C planes span exactly 360° (within [`ANGLE_TOLERANCE_DEG`]), so that
/// the last one is the first one's direction (the closing plane).
pub(crate) fn closes_the_circle(h: &[f64]) -> bool {
    h.len() > 1 && (h[h.len() - 1] - h[0] - 360.0).abs() < ANGLE_TOLERANCE_DEG
}

/// The candela scale of a header (see [`Photometry::candela_scale`]).
fn scale_of(header: &Header) -> f64 {
    match header {
        Header::Ies(h) => {
            let lamp_factor = if h.version.twelfth_number_is_factor() {
                h.twelfth
            } else {
                1.0
            };
            h.multiplier * h.ballast_factor * lamp_factor
        }
        Header::Ldt(h) => {
            let flux = h.lamp_sets.first().map_or(1000.0, |s| s.flux_lumens);
            h.conversion_factor * flux / 1000.0
        }
    }
}

/// The candela scale of `header` must be finite and not negative, and every
/// value × it no larger than [`MAX_CANDELA`] in magnitude: finite factors
/// can still multiply to an infinite or absurd candela, and a negative scale
/// would turn negative values (read as 0) into light. Readers call it with
/// the line of the factor; the message names the factors.
pub(crate) fn check_candela_scale(header: &Header, values: &[f64]) -> Result<(), String> {
    let scale = scale_of(header);
    let factors = match header {
        Header::Ies(h) if h.version.twelfth_number_is_factor() => {
            "multiplier × ballast factor × ballast-lamp photometric factor"
        }
        Header::Ies(_) => "multiplier × ballast factor",
        Header::Ldt(_) => "conversion factor × lamp flux / 1000",
    };
    if !(scale.is_finite() && scale >= 0.0) {
        return Err(format!(
            "candela scale ({factors}) is {scale}: it must be finite and not negative"
        ));
    }
    let peak = largest_magnitude(values);
    let cd = peak * scale;
    if cd.is_nan() || cd > MAX_CANDELA {
        return Err(format!(
            "absolute candela {peak} × {scale} ({factors}) = {cd:e} exceeds the limit of {MAX_CANDELA:e} cd"
        ));
    }
    Ok(())
}

/// The largest |v| of `values` (0 for none), ignoring NaN as `f64::max`
/// does: the same value as `fold(0.0, |m, v| m.max(v.abs()))`.
pub(crate) fn largest_magnitude(values: &[f64]) -> f64 {
    largest_of(values, f64::abs)
}

/// The largest `key(v)` of `values`, or 0 when none is above 0, by four
/// running maxima by select, which the compiler vectorises (`f64::max` and
/// one running maximum do not). `k > m` is false for a NaN, so a NaN never
/// replaces a maximum, as with `f64::max`.
#[inline(always)]
fn largest_of(values: &[f64], key: impl Fn(f64) -> f64) -> f64 {
    let larger = |m: f64, k: f64| if k > m { k } else { m };
    let mut lanes = [0.0f64; 4];
    let mut chunks = values.chunks_exact(4);
    for c in &mut chunks {
        for (m, &v) in lanes.iter_mut().zip(c) {
            *m = larger(*m, key(v));
        }
    }
    let m = lanes.into_iter().fold(0.0, larger);
    chunks.remainder().iter().fold(m, |m, &v| larger(m, key(v)))
}

/// Whether every value is finite, in one pass without an early exit (the
/// compiler vectorises it): v × 0 is ±0 for a finite v and NaN otherwise.
fn all_finite(values: &[f64]) -> bool {
    let mut lanes = [0.0f64; 4];
    let mut chunks = values.chunks_exact(4);
    for c in &mut chunks {
        for (acc, &v) in lanes.iter_mut().zip(c) {
            *acc += v * 0.0;
        }
    }
    let rest: f64 = chunks.remainder().iter().map(|v| v * 0.0).sum();
    (lanes.iter().sum::<f64>() + rest) == 0.0
}

fn check_angles(what: &'static str, angles: &[f64]) -> Result<()> {
    if angles.is_empty() {
        return Err(Error::Table(ParseErrorKind::Missing { what }));
    }
    if angles.len() > MAX_ANGLES {
        return Err(Error::Table(ParseErrorKind::CountTooLarge {
            what,
            count: angles.len() as u64,
            limit: MAX_ANGLES as u64,
        }));
    }
    if let Some(bad) = angles.iter().find(|a| !a.is_finite()) {
        return Err(Error::Table(ParseErrorKind::NotFinite {
            what,
            found: bad.to_string(),
        }));
    }
    if let Some(w) = angles.windows(2).find(|w| w[1] <= w[0]) {
        return Err(Error::Table(ParseErrorKind::NotIncreasing {
            what,
            previous: w[0],
            value: w[1],
        }));
    }
    if let Some(w) = angles
        .windows(2)
        .find(|w| w[1] - w[0] < ANGLE_TOLERANCE_DEG)
    {
        return Err(Error::Table(ParseErrorKind::OutOfRange {
            what,
            expected: "at least 1e-6° apart (closer angles are one direction)",
            found: format!("{} and {}", w[0], w[1]),
        }));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    proptest::proptest! {
        /// The lane-wise scans give the plain folds' answers on any values,
        /// NaN, infinities and zeros of either sign included.
        #[test]
        fn scans_match_the_plain_folds(values in proptest::collection::vec(proptest::prop_oneof![
            proptest::num::f64::ANY,
            proptest::strategy::Just(-0.0f64),
            proptest::strategy::Just(f64::NAN),
            proptest::strategy::Just(f64::INFINITY),
            -1e3f64..1e3,
        ], 0..23)) {
            let want = values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            proptest::prop_assert_eq!(largest_magnitude(&values).to_bits(), want.to_bits());
            proptest::prop_assert_eq!(all_finite(&values), values.iter().all(|v| v.is_finite()));
        }
    }

    /// The flux weights made with the photometry follow a replaced table:
    /// its new vertical grid, and its new type.
    #[test]
    fn a_replaced_table_brings_its_own_flux_weights() {
        let table = |p: &Photometry| CandelaTable {
            photometric_type: p.photometric_type(),
            vertical_angles: p.vertical_angles().to_vec(),
            horizontal_angles: p.horizontal_angles().to_vec(),
            values: p.values().to_vec(),
        };
        // γ 0–90 every 5° replaced by γ 0–180 every 10° (1000 lm either way,
        // exactly: I is linear in cos γ).
        let iso = crate::synth::isotropic(1000.0, 10.0).unwrap();
        let mut p = crate::synth::lambertian(1000.0, 5.0).unwrap();
        p.replace_table(table(&iso)).unwrap();
        let fresh = crate::metrics::total_lumens(&iso);
        assert_eq!(crate::metrics::total_lumens(&p).to_bits(), fresh.to_bits());
        assert!((fresh - 1000.0).abs() < 1e-9);
        let split = crate::metrics::flux_split(&p);
        assert!((split.downward_lumens - 500.0).abs() < 1e-9);
        // The same values as type B (V −90–90): no type C weights, and the
        // flux of a fresh type B photometry.
        let as_b = CandelaTable {
            photometric_type: PhotometricType::B,
            vertical_angles: (0..19).map(|k| -90.0 + 10.0 * f64::from(k)).collect(),
            ..table(&iso)
        };
        let b = Photometry::new(as_b.clone(), p.header().clone()).unwrap();
        p.replace_table(as_b).unwrap();
        assert_eq!(
            crate::metrics::total_lumens(&p).to_bits(),
            crate::metrics::total_lumens(&b).to_bits()
        );
        // I over V −90–90 and every H: half the sphere, 500 lm.
        assert!((crate::metrics::total_lumens(&p) - 500.0).abs() < 1e-6);
    }

    fn ies_header(version: IesVersion) -> IesHeader {
        IesHeader {
            version,
            keywords: vec![Keyword {
                key: "LUMINAIRE".into(),
                value: "Test".into(),
            }],
            labels: vec![],
            tilt: Tilt::None,
            lamp_count: 2.0,
            lumens_per_lamp: LampLumens::Rated(500.0),
            multiplier: 2.0,
            units: UnitsType::Feet,
            width: 1.0,
            length: 2.0,
            height: 0.0,
            ballast_factor: 0.5,
            twelfth: 3.0,
            input_watts: 10.0,
        }
    }

    fn table(h: Vec<f64>, version: IesVersion) -> Photometry {
        let n = h.len() * 2;
        Photometry::new(
            CandelaTable {
                photometric_type: PhotometricType::C,
                vertical_angles: vec![0.0, 90.0],
                horizontal_angles: h,
                values: vec![1.0; n],
            },
            Header::Ies(ies_header(version)),
        )
        .unwrap()
    }

    #[test]
    fn twelfth_number_scales_only_old_editions() {
        assert_eq!(table(vec![0.0], IesVersion::Lm63_1991).candela_scale(), 3.0);
        assert_eq!(table(vec![0.0], IesVersion::Lm63_1995).candela_scale(), 1.0);
        assert_eq!(table(vec![0.0], IesVersion::Lm63_2019).candela_scale(), 1.0);
    }

    #[test]
    fn symmetry_follows_horizontal_angles() {
        let v = IesVersion::Lm63_2002;
        assert_eq!(table(vec![0.0], v).symmetry(), Symmetry::Rotational);
        assert_eq!(
            table(vec![0.0, 45.0, 90.0], v).symmetry(),
            Symmetry::Quadrant
        );
        assert_eq!(
            table(vec![0.0, 180.0], v).symmetry(),
            Symmetry::BilateralC0C180
        );
        assert_eq!(
            table(vec![90.0, 270.0], v).symmetry(),
            Symmetry::BilateralC90C270
        );
        assert_eq!(table(vec![0.0, 345.0], v).symmetry(), Symmetry::None);
        assert_eq!(table(vec![0.0, 360.0], v).symmetry(), Symmetry::None);
    }

    #[test]
    fn derived_quantities() {
        let p = table(vec![0.0], IesVersion::Lm63_2002);
        assert_eq!(p.lamp_lumens(), Some(1000.0));
        assert!((p.luminous_opening().length_metres - 0.6096).abs() < 1e-12);
        assert_eq!(p.title().as_deref(), Some("Test"));
    }

    #[test]
    fn new_refuses_inconsistent_tables() {
        let h = || Header::Ies(ies_header(IesVersion::Lm63_2002));
        let c = PhotometricType::C;
        assert!(
            Photometry::new(
                CandelaTable {
                    photometric_type: c,
                    vertical_angles: vec![0.0, 0.0],
                    horizontal_angles: vec![0.0],
                    values: vec![1.0; 2]
                },
                h(),
            )
            .is_err()
        );
        assert!(
            Photometry::new(
                CandelaTable {
                    photometric_type: c,
                    vertical_angles: vec![0.0, 90.0],
                    horizontal_angles: vec![0.0],
                    values: vec![1.0; 3]
                },
                h(),
            )
            .is_err()
        );
        assert!(
            Photometry::new(
                CandelaTable {
                    photometric_type: c,
                    vertical_angles: vec![],
                    horizontal_angles: vec![0.0],
                    values: vec![]
                },
                h(),
            )
            .is_err()
        );
        assert!(
            Photometry::new(
                CandelaTable {
                    photometric_type: c,
                    vertical_angles: vec![0.0],
                    horizontal_angles: vec![0.0],
                    values: vec![f64::NAN]
                },
                h(),
            )
            .is_err()
        );
    }

    #[test]
    fn tilt_factor_interpolates_and_clamps() {
        let t = TiltTable {
            geometry: TiltGeometry::Vertical,
            angles_deg: vec![0.0, 45.0, 90.0],
            factors: vec![1.0, 0.8, 0.5],
        };
        assert_eq!(t.factor_at(-5.0), 1.0);
        assert!((t.factor_at(22.5) - 0.9).abs() < 1e-12);
        assert_eq!(t.factor_at(120.0), 0.5);
    }
}
