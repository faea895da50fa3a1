//! Converting a photometry between the IES and EULUMDAT headers.
//!
//! The candela table keeps its meaning: absolute candela in every direction
//! are the same before and after, and so are the total flux and the maximum.
//! The symmetry maps one to one:
//!
//! | IES horizontal angles | EULUMDAT |
//! |---|---|
//! | one angle | Isym 1 (Mc 36, Dc 10) |
//! | 0–90 | Isym 4 |
//! | 0–180 | Isym 2 |
//! | 90–270 | Isym 3 (written C270 first, as the definition orders it) |
//! | 0–360 or 0–(360 − Δ) | Isym 0 (EULUMDAT keeps no 360° plane; IES gets one, a copy of C0) |
//!
//! Uneven spacing is written with Dc or Dg = 0. EULUMDAT → IES writes absolute
//! candela with multiplier 1 and the lamp lumens of lamp set 1. EULUMDAT holds
//! only type C: a type B or A file is resampled into type C (γ every 1.25°, C
//! every 2.5°, plus the peak direction's angles and an edge angle above the
//! horizon where the source ends there) with a warning. IES TILT data has no EULUMDAT counterpart and is
//! dropped with a warning; EULUMDAT direct ratios are not computed (written 0).
//!
//! Every value a conversion derives (candela × scale, cd/klm, mm ↔ m, sums,
//! DFF and LORL) is rounded to
//! [`DERIVED_SIGNIFICANT_DIGITS`](crate::format::lex::DERIVED_SIGNIFICANT_DIGITS)
//! significant digits, so files never carry binary noise such as
//! `420.59999999999997`; the light moves by at most 5·10⁻¹⁰ of itself. DFF
//! is written within 0–100 % and so is a LORL above 100 % by rounding (up to
//! 0.5 points); a table that really holds more than the lamp flux keeps its
//! LORL, with a warning that some readers refuse it.

use crate::error::{Result, Warning, WarningCode};
use crate::format::lex::round_derived;
use crate::model::CandelaTable;
use crate::model::{
    Header, IesHeader, IesVersion, Isym, Ityp, Keyword, LampLumens, LdtHeader, LdtLampSet,
    PhotometricType, Photometry, Symmetry, Tilt, UnitsType,
};

/// A computed LORL above 100 % by at most this many points is rounding (of
/// the table, of the integration) and is written as 100 %; a table that holds
/// more is written as it is, with a warning.
const PERCENT_ROUNDING: f64 = 0.5;

/// A computed percentage as EULUMDAT writes it: within 0–100 % (other
/// tools refuse more), at
/// [`DERIVED_SIGNIFICANT_DIGITS`](crate::format::lex::DERIVED_SIGNIFICANT_DIGITS)
/// digits.
fn percent(v: f64) -> f64 {
    round_derived(v.clamp(0.0, 100.0))
}

/// The same photometry with an IES header for `version`.
///
/// An IES-headed photometry is returned as it is (the writer adapts the
/// edition); a EULUMDAT one is rebuilt with absolute candela.
pub fn to_ies(p: &Photometry, version: IesVersion) -> Result<Photometry> {
    let Header::Ldt(h) = p.header() else {
        return Ok(p.clone());
    };
    let scale = p.candela_scale();
    let mut values: Vec<f64> = p
        .values()
        .iter()
        .map(|v| round_derived(v * scale))
        .collect();
    let set = h.lamp_sets.first();
    let count = set.map_or(1, |s| s.count.unsigned_abs().max(1));
    let lumens_per_lamp = match (p.is_absolute(), set) {
        (false, Some(s)) if s.flux_lumens > 0.0 => {
            LampLumens::Rated(round_derived(s.flux_lumens / f64::from(count)))
        }
        _ => LampLumens::Absolute,
    };
    let m = p.metadata();
    let mut keywords = Vec::new();
    let mut push = |key: &str, value: Option<String>| {
        keywords.push(Keyword {
            key: key.into(),
            value: value.unwrap_or_default(),
        });
    };
    push("TEST", m.test_report.clone());
    push("TESTLAB", m.test_lab.clone());
    push("ISSUEDATE", m.date.clone());
    push("MANUFAC", m.manufacturer.clone());
    if m.catalogue_number.is_some() {
        push("LUMCAT", m.catalogue_number.clone());
    }
    if m.luminaire.is_some() {
        push("LUMINAIRE", m.luminaire.clone());
    }
    if m.lamp.is_some() {
        push("LAMP", m.lamp.clone());
    }
    push("OTHER", Some("converted from EULUMDAT by gonio".into()));
    let (mut width, mut length) = (
        round_derived(h.luminous_width_mm / 1000.0),
        round_derived(h.luminous_length_mm / 1000.0),
    );
    if width == 0.0 && length > 0.0 {
        // Round luminous area: LM-63-2002 writes a circle as negative width = length.
        width = -length;
        length = -length;
    }
    let header = IesHeader {
        version,
        keywords,
        labels: Vec::new(),
        tilt: Tilt::None,
        lamp_count: f64::from(count),
        lumens_per_lamp,
        multiplier: 1.0,
        units: UnitsType::Metres,
        width,
        length,
        height: round_derived(h.luminous_height_mm.iter().sum::<f64>() / 4000.0),
        ballast_factor: 1.0,
        twelfth: if version == IesVersion::Lm63_2019 {
            1.00001
        } else {
            1.0
        },
        input_watts: round_derived(h.lamp_sets.iter().map(|s| s.watts).sum()),
    };
    let horizontal = match p.symmetry() {
        Symmetry::Rotational => vec![0.0],
        Symmetry::None => {
            // Isym 0 stores C0 … C(360 − Dc); LM-63 lists a full circle as
            // 0 … 360, so the closing plane repeats C0 (the sampler and the
            // flux read the two as one direction either way).
            let mut h = p.horizontal_angles().to_vec();
            let last = h[h.len() - 1];
            // (Not when that would pass MAX_ANGLES: the table reads the
            // same without it.)
            if h[0].abs() < crate::model::ANGLE_TOLERANCE_DEG
                && last < 360.0 - crate::model::ANGLE_TOLERANCE_DEG
                && h.len() < crate::model::MAX_ANGLES
            {
                h.push(360.0);
                let first_plane = values[..p.vertical_angles().len()].to_vec();
                values.extend(first_plane);
            }
            h
        }
        _ => p.horizontal_angles().to_vec(),
    };
    let mut out = Photometry::new(
        CandelaTable {
            photometric_type: PhotometricType::C,
            vertical_angles: p.vertical_angles().to_vec(),
            horizontal_angles: horizontal,
            values,
        },
        Header::Ies(header),
    )?;
    out = out.with_warnings(p.warnings().to_vec());
    Ok(out)
}

/// The same photometry with a EULUMDAT header.
///
/// An LDT-headed photometry is returned as it is, except that ten zero
/// direct ratios (a placeholder many tools write) are replaced by the
/// computed ones.
pub fn to_ldt(p: &Photometry) -> Result<Photometry> {
    let Header::Ies(ies) = p.header() else {
        return Ok(with_direct_ratios(p));
    };
    let mut warnings = p.warnings().to_vec();
    let resampled;
    let p = if p.photometric_type() == PhotometricType::C {
        p
    } else {
        warnings.push(Warning::general(
            WarningCode::Resampled,
            format!(
                "type {} photometry resampled into type C (γ every 1.25°, C every 2.5°, plus \
                 the peak direction) for EULUMDAT",
                p.photometric_type().letter()
            ),
        ));
        resampled = resample_to_type_c(p)?;
        &resampled
    };
    if !matches!(ies.tilt, Tilt::None) {
        warnings.push(Warning::general(
            WarningCode::TiltDropped,
            "IES TILT data has no EULUMDAT counterpart and was dropped",
        ));
    }

    let symmetry = p.symmetry();
    let stored = p.horizontal_angles();
    let nv = p.vertical_angles().len();
    let (isym, c_angles, planes): (Isym, Vec<f64>, usize) = match symmetry {
        Symmetry::Rotational => (
            Isym::Vertical,
            (0..36).map(|i| f64::from(i) * 10.0).collect(),
            1,
        ),
        Symmetry::Quadrant => (
            Isym::Quadrant,
            full_circle(stored, |c| [c, 180.0 - c, 180.0 + c, 360.0 - c]),
            stored.len(),
        ),
        Symmetry::BilateralC0C180 => (
            Isym::C0C180,
            full_circle(stored, |c| [c, 360.0 - c, c, c]),
            stored.len(),
        ),
        Symmetry::BilateralC90C270 => (
            Isym::C90C270,
            full_circle(stored, |c| [c, (540.0 - c) % 360.0, c, c]),
            stored.len(),
        ),
        Symmetry::None | Symmetry::Lateral => {
            let last = stored[stored.len() - 1];
            let closes =
                stored.len() > 1 && (last - 360.0).abs() < crate::model::ANGLE_TOLERANCE_DEG;
            if closes && p.closing_plane_differs() {
                warnings.push(Warning::general(
                    WarningCode::ClosingPlaneDiffers,
                    "the C360 plane differs from C0; EULUMDAT keeps C0 only",
                ));
            }
            let n = if closes {
                stored.len() - 1
            } else {
                stored.len()
            };
            (Isym::None, stored[..n].to_vec(), n)
        }
    };

    let flux = crate::metrics::total_lumens(p);
    let reference_lumens = p.lamp_lumens().unwrap_or(flux);
    let per_klm = if reference_lumens > 0.0 {
        1000.0 / reference_lumens
    } else {
        1.0
    };
    let values: Vec<f64> = p
        .candela_values()
        .take(planes * nv)
        .map(|cd| round_derived(cd * per_klm))
        .collect();
    let horizontal = match symmetry {
        Symmetry::Rotational => vec![0.0],
        _ => p.horizontal_angles()[..planes].to_vec(),
    };

    // EULUMDAT holds one line per text field; IES keywords continued with
    // [MORE] are joined with line breaks, so put them on one line.
    let one_line = |s: Option<String>| {
        s.map(|s| {
            s.split(['\r', '\n'])
                .map(str::trim)
                .collect::<Vec<_>>()
                .join(" ")
        })
        .unwrap_or_default()
    };
    let m = p.metadata();
    let opening = p.luminous_opening();
    let (luminous_length_mm, luminous_width_mm) = if opening.width_metres < 0.0 {
        (opening.width_metres.abs() * 1000.0, 0.0)
    } else {
        (
            round_derived(opening.length_metres * 1000.0),
            round_derived(opening.width_metres * 1000.0),
        )
    };
    let luminous_length_mm = round_derived(luminous_length_mm);
    let height_mm = round_derived(opening.height_metres.abs() * 1000.0);
    let split = crate::metrics::flux_split(p);
    let dff_percent = if flux > 0.0 {
        percent(100.0 * split.downward_lumens / flux)
    } else {
        0.0
    };
    let lorl_percent = match p.lamp_lumens() {
        Some(lamp) if lamp > 0.0 => {
            let lorl = 100.0 * flux / lamp;
            if lorl > 100.0 + PERCENT_ROUNDING {
                // The table says so: write what it holds, and say that
                // readers may refuse it.
                warnings.push(Warning::general(
                    WarningCode::RatioAbove100,
                    format!(
                        "the table holds {lorl:.2} % of the lamp flux: EULUMDAT LORL written \
                     above 100 %, which some readers refuse"
                    ),
                ));
                round_derived(lorl)
            } else {
                percent(lorl)
            }
        }
        _ => 100.0,
    };
    let count = ies.lamp_count.round().max(1.0) as i32;
    let header = LdtHeader {
        company: one_line(m.manufacturer),
        ityp: if symmetry == Symmetry::Rotational {
            Ityp::PointRotational
        } else {
            Ityp::PointOther
        },
        isym,
        dc: crate::format::ldt::uniform_step(&c_angles).unwrap_or(0.0),
        dg: crate::format::ldt::uniform_step(p.vertical_angles()).unwrap_or(0.0),
        report_number: one_line(m.test_report),
        luminaire_name: one_line(m.luminaire),
        luminaire_number: one_line(m.catalogue_number),
        file_name: String::new(),
        date_user: one_line(m.date),
        luminaire_length_mm: luminous_length_mm,
        luminaire_width_mm: luminous_width_mm,
        luminaire_height_mm: height_mm,
        luminous_length_mm,
        luminous_width_mm,
        luminous_height_mm: [height_mm; 4],
        dff_percent,
        lorl_percent,
        conversion_factor: 1.0,
        tilt_deg: 0.0,
        lamp_sets: vec![LdtLampSet {
            count: if p.is_absolute() || p.lamp_lumens().is_none() {
                -count
            } else {
                count
            },
            lamp_type: one_line(m.lamp),
            flux_lumens: if reference_lumens > 0.0 {
                round_derived(reference_lumens)
            } else {
                1000.0
            },
            colour_temperature: String::new(),
            colour_rendering: String::new(),
            watts: round_derived(p.input_watts()),
        }],
        // Computed, not declared (zeros only for a dark table).
        direct_ratios: computed_direct_ratios(p).unwrap_or([0.0; 10]),
        c_angles,
    };
    let out = Photometry::new(
        CandelaTable {
            photometric_type: PhotometricType::C,
            vertical_angles: p.vertical_angles().to_vec(),
            horizontal_angles: horizontal,
            values,
        },
        Header::Ldt(header),
    )?;
    Ok(out.with_warnings(warnings))
}

/// Converts to the header of `format` (IES as `version`).
pub fn to_format(
    p: &Photometry,
    format: crate::model::Format,
    version: IesVersion,
) -> Result<Photometry> {
    match format {
        crate::model::Format::Ies => to_ies(p, version),
        crate::model::Format::Ldt => to_ldt(p),
        // TM-33 is written from an IES header (see `format::tm33`).
        crate::model::Format::Tm33 => to_ies(p, version),
    }
}

/// An EULUMDAT photometry as written: its declared direct ratios when it has
/// any, else (all ten zero, as many tools write them) the computed ones,
/// so that no EULUMDAT file gonio writes carries placeholder zeros.
fn with_direct_ratios(p: &Photometry) -> Photometry {
    let mut out = p.clone();
    if let Header::Ldt(h) = out.header_mut() {
        if h.direct_ratios.iter().all(|&r| r == 0.0) {
            if let Some(r) = computed_direct_ratios(p) {
                h.direct_ratios = r;
            }
        }
    }
    out
}

/// The ten direct ratios of `p`, to the three decimals EULUMDAT files give
/// them; `None` for a dark table (no flux to share out).
fn computed_direct_ratios(p: &Photometry) -> Option<[f64; 10]> {
    crate::metrics::direct_ratios(p)
        .ok()
        .map(|r| r.map(|x| (x * 1000.0).round() / 1000.0))
}

/// The C angles of the whole circle implied by the stored planes and their
/// mirror images, sorted, without duplicates and without 360.
fn full_circle(stored: &[f64], images: impl Fn(f64) -> [f64; 4]) -> Vec<f64> {
    let mut all: Vec<f64> = stored
        .iter()
        .flat_map(|&c| images(c))
        .map(|c| c.rem_euclid(360.0))
        .collect();
    all.sort_by(f64::total_cmp);
    all.dedup_by(|a, b| (*a - *b).abs() < crate::model::ANGLE_TOLERANCE_DEG);
    if all
        .last()
        .is_some_and(|&c| (c - 360.0).abs() < crate::model::ANGLE_TOLERANCE_DEG)
    {
        all.pop();
    }
    all
}

/// Resamples any photometry onto a type C grid (γ 0–180 every 1.25°, C
/// 0–357.5 every 2.5°), keeping the IES header with its scale folded into the
/// values. On the corpus the resampled flux is within 0.1 % of the source's
/// interpolant (what the sampler returns), which is within 1 % of its zonal
/// total unless the reader warned that the grid is too coarse.
///
/// Two kinds of angle are added to the grid so that the resampled table keeps
/// the peak within 0.5 % and the flux of the interpolated source within
/// 0.2 %:
///
/// * the C and γ of the stored peak's direction, where the peak value itself
///   is written (at a type B/A pole, where several stored values meet in one
///   direction, the interpolant would give their blend);
/// * where the source ends at the horizon (type B V or type A H ±90°, lit at
///   γ = 90° and dark above it), γ = 90° + [`EDGE_STEP_DEG`], so that the
///   edge is not smeared over a whole 1.25° interval.
fn resample_to_type_c(p: &Photometry) -> Result<Photometry> {
    let sampler = crate::sample::Sampler::new(p);
    let mut vertical: Vec<f64> = (0..=144).map(|i| f64::from(i) * 1.25).collect();
    let mut horizontal: Vec<f64> = (0..144).map(|i| f64::from(i) * 2.5).collect();
    let peak = peak_direction(p);
    if let Some((c, g, _)) = peak {
        insert_angle(&mut horizontal, c);
        insert_angle(&mut vertical, g);
    }
    let lit_at = |g: f64| {
        horizontal
            .iter()
            .any(|&c| sampler.intensity_cgamma(c, g) > 0.0)
    };
    if lit_at(90.0) && !lit_at(90.0 + 1e-4) {
        insert_angle(&mut vertical, 90.0 + EDGE_STEP_DEG);
    }
    let scale = p.candela_scale();
    let unscale = if scale != 0.0 { 1.0 / scale } else { 0.0 };
    let mut values = Vec::with_capacity(vertical.len() * horizontal.len());
    for &c in &horizontal {
        for &g in &vertical {
            let mut cd = sampler.intensity_cgamma(c, g);
            if let Some((pc, pg, peak_cd)) = peak {
                let same = |a: f64, b: f64| (a - b).abs() < 1e-9;
                let at_pole = same(pg, 0.0) || same(pg, 180.0);
                if same(g, pg) && (same(c, pc) || at_pole) {
                    cd = cd.max(peak_cd);
                }
            }
            values.push(round_derived(cd * unscale));
        }
    }
    Photometry::new(
        CandelaTable {
            photometric_type: PhotometricType::C,
            vertical_angles: vertical,
            horizontal_angles: horizontal,
            values,
        },
        p.header().clone(),
    )
}

/// The γ step added above the horizon where a resampled source ends there.
const EDGE_STEP_DEG: f64 = 0.01;

/// The type C angles (C in [0, 360), γ in [0, 180], degrees, rounded to
/// 10⁻⁶°) of the direction of the largest stored value, and that value in
/// candela; `None` for a dark table.
fn peak_direction(p: &Photometry) -> Option<(f64, f64, f64)> {
    let nv = p.vertical_angles().len();
    let (k, cd) = p.candela_values().enumerate().fold(
        None,
        |best: Option<(usize, f64)>, (k, v)| match best {
            Some((_, b)) if b >= v => best,
            _ if v > 0.0 => Some((k, v)),
            _ => best,
        },
    )?;
    let (h, v) = (p.horizontal_angles()[k / nv], p.vertical_angles()[k % nv]);
    let dir = match p.photometric_type() {
        PhotometricType::C => crate::geometry::direction_cgamma_deg(h, v),
        PhotometricType::B => crate::geometry::direction_b_deg(h, v),
        PhotometricType::A => crate::geometry::direction_a_deg(h, v),
    };
    let cg = crate::geometry::CGamma::from_direction(dir)?;
    let round = |x: f64| (x * 1e6).round() / 1e6;
    let c = round(cg.c.to_degrees()).rem_euclid(360.0);
    let g = round(cg.gamma.to_degrees()).clamp(0.0, 180.0);
    Some((if c >= 360.0 { 0.0 } else { c }, g, cd))
}

/// Inserts `x` into the sorted `angles` unless it is already there (within
/// 10⁻⁴°, well above the minimum step of a table).
fn insert_angle(angles: &mut Vec<f64>, x: f64) {
    let at = angles.partition_point(|&a| a < x);
    let near = |i: usize| angles.get(i).is_some_and(|&a| (a - x).abs() < 1e-4);
    if !(near(at) || (at > 0 && near(at - 1))) {
        angles.insert(at, x);
    }
}
