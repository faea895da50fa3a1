//! A data-sheet summary of a photometry: what `gonio info` prints.
//!
//! Every figure is computed by the stage that owns it ([`crate::metrics`],
//! [`crate::rating`], [`crate::sample`]); this module sits above them and only
//! gathers them into one serialisable record whose field
//! names are the command-line contract (ARCHITECTURE.md, *Command line*).

use crate::model::Photometry;

/// The direction of the largest stored value.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct PeakDirection {
    /// Horizontal angle (C for type C, H for B/A), degrees.
    pub horizontal_deg: f64,
    /// Vertical angle (γ for type C, V for B/A), degrees.
    pub vertical_deg: f64,
}

/// One zone of the zonal lumen summary.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ZoneSummary {
    /// Lower bound of the zone (γ), degrees.
    pub from_deg: f64,
    /// Upper bound of the zone (γ), degrees.
    pub to_deg: f64,
    /// Flux in the zone, lumens.
    pub lumens: f64,
    /// Share of the lamp lumens, % (`null` when absolute).
    pub percent_lamp: Option<f64>,
    /// Share of the luminaire flux, %.
    pub percent_luminaire: Option<f64>,
}

/// Beam and field angles in one principal plane.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct PlaneBeam {
    /// Beam angle (50 %), degrees.
    pub beam_deg: f64,
    /// Field angle (10 %), degrees.
    pub field_deg: f64,
}

/// The roadway classification without its trace.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct RoadwaySummary {
    /// E.g. "Type II, short".
    pub label: String,
    /// Vertical class ("short", "medium", …).
    pub vertical: crate::rating::roadway::VerticalClass,
    /// Lateral type ("I" … "V").
    pub lateral: crate::rating::roadway::LateralType,
    /// The street side used, degrees of C.
    pub street_side_c_deg: f64,
    /// The maximum intensity below the horizon, cd.
    pub max_candela: f64,
    /// Its direction as type C angles `[C, γ]`, degrees.
    pub max_direction_deg: [f64; 2],
    /// The largest reach of the half-maximum trace toward the street, MH.
    pub street_reach_mh: f64,
    /// Whether the classification describes this luminaire: see
    /// [`roadway_applies`]. `gonio info` prints the class only when it does.
    pub applies: bool,
}

impl RoadwaySummary {
    /// The summary of a classification of a luminaire whose downward flux
    /// fraction is `downward_fraction`.
    #[must_use]
    pub fn new(
        r: &crate::rating::roadway::RoadwayClass,
        photometric_type: crate::model::PhotometricType,
        downward_fraction: Option<f64>,
    ) -> Self {
        RoadwaySummary {
            label: r.label(),
            vertical: r.vertical,
            lateral: r.lateral,
            street_side_c_deg: r.street_side_c_deg,
            max_candela: r.max_candela,
            max_direction_deg: r.max_direction_deg,
            street_reach_mh: r.street_reach_mh,
            applies: roadway_applies(r, photometric_type, downward_fraction),
        }
    }
}

/// The least downward flux fraction of a luminaire the roadway classification
/// is read for: most of its light must go below the horizon, as a road or
/// area luminaire's does (IES RP-8 classes the light on the road).
pub const ROADWAY_MIN_DOWNWARD_FRACTION: f64 = 0.5;

/// Whether the IES roadway classification is meaningful for a luminaire, by
/// this rule:
///
/// 1. the table is type C (a floodlight, type B, is aimed, not classed);
/// 2. at least [`ROADWAY_MIN_DOWNWARD_FRACTION`] of the flux goes downward;
/// 3. the maximum candela lands in one of the three IES vertical classes,
///    1.0–6.0 MH along the road (short, medium or long).
///
/// The IES vertical classes (IES RP-8, as in the handbook's lateral and
/// vertical light distribution tables) start at 1.0 MH: a road luminaire
/// throws its peak along the road so that luminaires spaced several mounting
/// heights apart overlap. An indoor downlight or a wall-washer peaks near the
/// nadir (below 1.0 MH, "very short") and a floodlight near the horizon
/// (beyond 6.0 MH, "very long"); the classifier still reports a class for
/// them, but it describes no road optic, so it does not apply. The rule
/// reads only the photometry: a file does not reliably declare itself
/// outdoor (neither LM-63 nor EULUMDAT has a field for it).
#[must_use]
pub fn roadway_applies(
    r: &crate::rating::roadway::RoadwayClass,
    photometric_type: crate::model::PhotometricType,
    downward_fraction: Option<f64>,
) -> bool {
    use crate::rating::roadway::VerticalClass;
    photometric_type == crate::model::PhotometricType::C
        && downward_fraction.is_some_and(|d| d >= ROADWAY_MIN_DOWNWARD_FRACTION)
        && matches!(
            r.vertical,
            VerticalClass::Short | VerticalClass::Medium | VerticalClass::Long
        )
}

/// The label of the roadway class of `p` (read on `sampler`, street side
/// C90) when it applies by [`roadway_applies`], else `None`.
#[must_use]
pub fn applicable_roadway_class(
    p: &Photometry,
    sampler: &crate::sample::Sampler,
) -> Option<String> {
    let r = crate::rating::roadway::roadway_class_of(
        sampler,
        crate::rating::roadway::DEFAULT_STREET_SIDE_C_DEG,
    )
    .ok()
    .flatten()?;
    let down = crate::metrics::flux_split(p).downward_fraction();
    roadway_applies(&r, p.photometric_type(), down).then(|| r.label())
}

/// Everything `gonio info --json` reports about one file.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Summary {
    /// "ies" or "ldt".
    pub format: crate::model::Format,
    /// "LM-63-2002", "EULUMDAT", ….
    pub standard: &'static str,
    /// "C", "B" or "A".
    pub photometric_type: &'static str,
    /// Symmetry name (see [`crate::model::Symmetry::name`]).
    pub symmetry: &'static str,
    /// Number of vertical angles.
    pub vertical_angles: usize,
    /// Number of stored horizontal angles (planes).
    pub horizontal_angles: usize,
    /// First and last vertical angle, degrees.
    pub vertical_range_deg: [f64; 2],
    /// First and last stored horizontal angle, degrees.
    pub horizontal_range_deg: [f64; 2],
    /// Luminaire description.
    pub luminaire: Option<String>,
    /// Manufacturer.
    pub manufacturer: Option<String>,
    /// Catalogue number.
    pub catalogue_number: Option<String>,
    /// Lamp description.
    pub lamp: Option<String>,
    /// Rated lamp lumens; `null` for absolute photometry.
    pub lamp_lumens: Option<f64>,
    /// Input power, watts.
    pub input_watts: f64,
    /// Largest intensity, candela.
    pub max_candela: f64,
    /// Where the largest stored intensity is.
    pub max_candela_direction: Option<PeakDirection>,
    /// Luminaire flux by the industry zonal method, lumens.
    pub total_lumens: f64,
    /// Exact integral of the sampler's bilinear interpolant, lumens.
    pub total_lumens_interpolant: f64,
    /// Light output ratio (fraction); `null` when absolute.
    pub lor: Option<f64>,
    /// Downward light output ratio (fraction); `null` when absolute.
    pub dlor: Option<f64>,
    /// Upward light output ratio (fraction); `null` when absolute.
    pub ulor: Option<f64>,
    /// Downward flux fraction Φ_down / Φ; `null` for a dark table.
    pub downward_fraction: Option<f64>,
    /// Luminous efficacy, lm/W; `null` without input watts.
    pub efficacy_lm_per_w: Option<f64>,
    /// Average beam angle of the two principal planes, degrees.
    pub beam_angle_deg: Option<f64>,
    /// Average field angle of the two principal planes, degrees.
    pub field_angle_deg: Option<f64>,
    /// Beam and field angle in the C0–C180 plane (B/A: H = 0).
    pub beam_c0_c180: Option<PlaneBeam>,
    /// Beam and field angle in the C90–C270 plane (B/A: V = 0).
    pub beam_c90_c270: Option<PlaneBeam>,
    /// CIE flux code N1..N5, %.
    pub cie_flux_code: Option<[f64; 5]>,
    /// Zonal lumens, in the order of [`crate::metrics::zonal_lumens`]: the
    /// named cones (0–30, 0–40, …, 0–180), then the 10° bands (type C only).
    pub zonal_lumens: Option<Vec<ZoneSummary>>,
    /// Luminous opening, metres.
    pub luminous_opening_m: crate::model::LuminousOpening,
    /// UGR 4H×8H at 70/50/20, spacing 0.25 H; `null` when the method refuses
    /// the file (no luminous area, …).
    pub ugr_4h8h: Option<crate::rating::ugr::UgrFigure>,
    /// Spacing criteria (spacing / mounting height).
    pub spacing_criterion: crate::rating::spacing::SpacingCriterion,
    /// CU table by the IES zonal cavity method; `null` when refused.
    pub cu_table: Option<crate::rating::cu::CuTable>,
    /// Direct ratios at RCR 0.6 … 5 (the EULUMDAT ten); `null` when refused.
    pub direct_ratios: Option<[f64; 10]>,
    /// IES roadway class (street side C90); `null` for a luminaire that sends
    /// nothing below the horizon or when the method refuses the file. Its
    /// `applies` says whether the class describes the luminaire at all
    /// ([`roadway_applies`]).
    pub roadway_class: Option<RoadwaySummary>,
    /// Warnings from reading and from the checks, as text.
    pub warnings: Vec<String>,
}

/// The figures of a summary read straight from the stored table: flux and
/// its split, LOR, efficacy, maximum, beam and field, CIE flux code. No
/// sampler is built and no rating is computed, so this is the cheap part of
/// [`Summary::of`] (a few table passes), for callers such as `gonio batch`
/// that print only some figures of many files; [`Summary::of`] takes these
/// figures from here, so the two never disagree.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Figures {
    /// Rated lamp lumens; `None` for absolute photometry.
    pub lamp_lumens: Option<f64>,
    /// Input power, watts (0 when the file states none).
    pub input_watts: f64,
    /// Largest intensity, candela (0 for a dark table).
    pub max_candela: f64,
    /// Where the largest stored intensity is.
    pub max_candela_direction: Option<PeakDirection>,
    /// Luminaire flux by the industry zonal method, lumens.
    pub total_lumens: f64,
    /// Light output ratio (fraction); `None` when absolute.
    pub lor: Option<f64>,
    /// Downward light output ratio (fraction); `None` when absolute.
    pub dlor: Option<f64>,
    /// Upward light output ratio (fraction); `None` when absolute.
    pub ulor: Option<f64>,
    /// Downward flux fraction Φ_down / Φ; `None` for a dark table.
    pub downward_fraction: Option<f64>,
    /// Luminous efficacy, lm/W; `None` without input watts.
    pub efficacy_lm_per_w: Option<f64>,
    /// Average beam angle of the two principal planes, degrees.
    pub beam_angle_deg: Option<f64>,
    /// Average field angle of the two principal planes, degrees.
    pub field_angle_deg: Option<f64>,
    /// Beam and field angle in the C0–C180 plane (B/A: H = 0).
    pub beam_c0_c180: Option<PlaneBeam>,
    /// Beam and field angle in the C90–C270 plane (B/A: V = 0).
    pub beam_c90_c270: Option<PlaneBeam>,
    /// CIE flux code N1..N5, %.
    pub cie_flux_code: Option<[f64; 5]>,
}

impl Figures {
    /// The table figures of `p` (no sampler, no ratings, no allocation
    /// beyond the beam search's).
    #[must_use]
    pub fn of(p: &Photometry) -> Figures {
        // One pass over the table gives the total, the hemispheres (DLOR,
        // ULOR, DFF) and the CIE cones.
        let (total, split, cie_flux_code) = crate::metrics::table_fluxes(p);
        let beam = crate::metrics::beam_angles(p);
        let watts = p.input_watts();
        let plane = |a: crate::metrics::PlaneAngles| PlaneBeam {
            beam_deg: a.beam_deg,
            field_deg: a.field_deg,
        };
        Figures {
            lamp_lumens: p.lamp_lumens(),
            input_watts: watts,
            max_candela: p.max_candela().max(0.0),
            max_candela_direction: peak_direction(p),
            total_lumens: total,
            lor: crate::metrics::ratio(total, p),
            dlor: crate::metrics::ratio(split.downward_lumens, p),
            ulor: crate::metrics::ratio(split.upward_lumens, p),
            downward_fraction: split.downward_fraction(),
            // (Finite only: a tiny wattage would overflow the quotient.)
            efficacy_lm_per_w: (watts > 0.0)
                .then(|| total / watts)
                .filter(|e| e.is_finite()),
            beam_angle_deg: beam.map(|b| b.average_beam_deg),
            field_angle_deg: beam.map(|b| b.average_field_deg),
            beam_c0_c180: beam.map(|b| plane(b.c0_c180)),
            beam_c90_c270: beam.map(|b| plane(b.c90_c270)),
            cie_flux_code: cie_flux_code.map(|c| c.to_array()),
        }
    }
}

impl Summary {
    /// Computes the summary of a photometry: the [`Figures`] of the table,
    /// the zonal lumens, and the ratings (builds a sampler once).
    #[must_use]
    pub fn of(p: &Photometry) -> Summary {
        let f = Figures::of(p);
        let sampler = crate::sample::Sampler::new(p);
        let zonal = crate::metrics::zonal_lumens(p).ok().map(|z| {
            z.zones
                .iter()
                .map(|zone| ZoneSummary {
                    from_deg: zone.from_deg,
                    to_deg: zone.to_deg,
                    lumens: zone.lumens,
                    percent_lamp: zone.percent_lamp,
                    percent_luminaire: zone.percent_luminaire,
                })
                .collect()
        });
        let warnings = warnings_of(p).iter().map(ToString::to_string).collect();
        let m = p.metadata();
        let (v, h) = (p.vertical_angles(), p.horizontal_angles());
        let roadway_class = crate::rating::roadway::roadway_class(p)
            .ok()
            .flatten()
            .as_ref()
            .map(|r| RoadwaySummary::new(r, p.photometric_type(), f.downward_fraction));
        Summary {
            format: p.format(),
            standard: p.standard(),
            photometric_type: p.photometric_type().letter(),
            symmetry: p.symmetry().name(),
            vertical_angles: v.len(),
            horizontal_angles: h.len(),
            vertical_range_deg: [v[0], v[v.len() - 1]],
            horizontal_range_deg: [h[0], h[h.len() - 1]],
            luminaire: m.luminaire,
            manufacturer: m.manufacturer,
            catalogue_number: m.catalogue_number,
            lamp: m.lamp,
            lamp_lumens: f.lamp_lumens,
            input_watts: f.input_watts,
            max_candela: f.max_candela,
            max_candela_direction: f.max_candela_direction,
            total_lumens: f.total_lumens,
            total_lumens_interpolant: sampler.total_lumens_interpolant(),
            lor: f.lor,
            dlor: f.dlor,
            ulor: f.ulor,
            downward_fraction: f.downward_fraction,
            efficacy_lm_per_w: f.efficacy_lm_per_w,
            beam_angle_deg: f.beam_angle_deg,
            field_angle_deg: f.field_angle_deg,
            beam_c0_c180: f.beam_c0_c180,
            beam_c90_c270: f.beam_c90_c270,
            cie_flux_code: f.cie_flux_code,
            zonal_lumens: zonal,
            luminous_opening_m: p.luminous_opening(),
            ugr_4h8h: crate::rating::ugr::ugr_4h8h(p).ok(),
            spacing_criterion: crate::rating::spacing::spacing_criterion_of(&sampler),
            cu_table: crate::rating::cu::cu_table(p).ok(),
            direct_ratios: crate::metrics::direct_ratios(p).ok(),
            roadway_class,
            warnings,
        }
    }
}

/// Every warning a data sheet reports for `p`: those of reading the file,
/// then the checks of what its header declares against what its table gives
/// (the EULUMDAT light output ratios and direct ratios).
#[must_use]
pub fn warnings_of(p: &Photometry) -> Vec<crate::error::Warning> {
    let mut warnings = p.warnings().to_vec();
    warnings.extend(crate::metrics::check_ldt_ratios(p));
    warnings.extend(crate::rating::direct_ratio::check_declared(p));
    warnings
}

/// The stored angles of the largest value (the first, if several tie), or
/// `None` when no value is above 0.
fn peak_direction(p: &Photometry) -> Option<PeakDirection> {
    let nv = p.vertical_angles().len();
    // The largest value (above 0, `>` orders as `total_cmp` does), then its
    // first index.
    let peak = p.largest_value();
    let index = p.values().iter().position(|&v| v == peak)?;
    (peak > 0.0).then(|| PeakDirection {
        horizontal_deg: p.horizontal_angles()[index / nv],
        vertical_deg: p.vertical_angles()[index % nv],
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::synth::{self, HorizontalRange, Layout};

    /// A rotationally symmetric table with its peak on the cone γ = `peak`
    /// and `up` cd everywhere above the horizon.
    fn ring(peak: f64, up: f64) -> Photometry {
        let l = Layout::uniform(2.5, HorizontalRange::Single, 0.0).unwrap();
        synth::from_fn(&l, |_, g| {
            if g < 90.0 {
                1000.0 * (-((g - peak) / 12.0).powi(2)).exp()
            } else {
                up
            }
        })
        .unwrap()
    }

    fn applies(p: &Photometry) -> Option<bool> {
        Summary::of(p).roadway_class.map(|r| r.applies)
    }

    #[test]
    fn a_downlight_is_not_a_road_distribution() {
        // Lambertian: the peak at the nadir lands under the luminaire.
        let p = synth::lambertian(1000.0, 5.0).unwrap();
        let s = Summary::of(&p);
        let r = s.roadway_class.expect("classified");
        assert_eq!(r.vertical, crate::rating::roadway::VerticalClass::VeryShort);
        assert!(!r.applies);
    }

    #[test]
    fn a_post_top_peaking_at_60_degrees_is_type_v_short() {
        // tan 60° = 1.73 MH: short; the ring is circular: type V.
        let p = ring(60.0, 0.0);
        let r = Summary::of(&p).roadway_class.expect("classified");
        assert_eq!(r.label, "Type V, short");
        assert!(r.applies);
    }

    #[test]
    fn mostly_upward_light_or_a_grazing_peak_does_not_apply() {
        // The same ring with most of its flux above the horizon.
        assert_eq!(applies(&ring(60.0, 2000.0)), Some(false));
        // Peak at 84°: tan 84° = 9.5 MH, beyond the long class.
        assert_eq!(applies(&ring(84.0, 0.0)), Some(false));
        // Peak at 50°: 1.19 MH, just inside the short class; at 40°, 0.84 MH,
        // just short of it.
        assert_eq!(applies(&ring(50.0, 0.0)), Some(true));
        assert_eq!(applies(&ring(40.0, 0.0)), Some(false));
    }

    #[test]
    fn figures_are_the_summary_figures() {
        let p = ring(60.0, 10.0);
        let (f, s) = (Figures::of(&p), Summary::of(&p));
        assert_eq!(f.total_lumens, s.total_lumens);
        assert_eq!(f.lor, s.lor);
        assert_eq!(f.cie_flux_code, s.cie_flux_code);
        assert_eq!(f.field_angle_deg, s.field_angle_deg);
    }

    proptest::proptest! {
        /// The peak and its direction are those of the plain definitions
        /// (`f64::max` over the candela; the first of the largest values by
        /// `total_cmp`), with ties, zeros and negative values in the table.
        #[test]
        fn peak_is_the_first_largest_value(
            values in proptest::collection::vec(proptest::prop_oneof![
                proptest::strategy::Just(0.0f64),
                proptest::strategy::Just(-0.0f64),
                proptest::strategy::Just(7.5f64),
                -20.0f64..20.0,
            ], 37 * 3),
            scale in proptest::prop_oneof![proptest::strategy::Just(1.0f64), 0.01f64..100.0],
        ) {
            let l = Layout::uniform(5.0, HorizontalRange::Quadrant, 45.0).unwrap();
            let shape = synth::from_fn(&l, |_, _| 0.0).unwrap();
            let p = Photometry::new(
                crate::model::CandelaTable {
                    photometric_type: shape.photometric_type(),
                    vertical_angles: shape.vertical_angles().to_vec(),
                    horizontal_angles: shape.horizontal_angles().to_vec(),
                    values: values.iter().map(|v| v * scale).collect(),
                },
                shape.header().clone(),
            )
            .unwrap();
            let want = p.candela_values().fold(0.0, f64::max);
            proptest::prop_assert_eq!(p.max_candela(), want);
            let first = p
                .values()
                .iter()
                .enumerate()
                .max_by(|a, b| a.1.total_cmp(b.1).then(b.0.cmp(&a.0)))
                .filter(|(_, v)| **v > 0.0)
                .map(|(i, _)| i);
            let nv = p.vertical_angles().len();
            let want = first.map(|i| (p.horizontal_angles()[i / nv], p.vertical_angles()[i % nv]));
            let got = peak_direction(&p).map(|d| (d.horizontal_deg, d.vertical_deg));
            proptest::prop_assert_eq!(got, want);
        }
    }
}
