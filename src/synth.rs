//! Analytic light distributions as [`Photometry`]: the oracles of the tests.
//!
//! Each profile is sampled on a [`Layout`] (vertical γ angles × stored C
//! planes, degrees) and wrapped in an IES LM-63-2002 header with
//! `[MANUFAC] gonio` and a `[LUMINAIRE]` line that names the formula.
//!
//! * [`isotropic`], [`lambertian`] and [`warn_spot`] are *relative*: one lamp
//!   whose rated lumens equal the profile's flux Φ, so LOR = 1 and
//!   [`total_lumens`](crate::metrics::total_lumens) should give Φ back.
//! * [`from_fn`] builds *absolute* photometry (lumens per lamp −1) from any
//!   function of (C, γ); [`from_fn_with`] also chooses the photometric type and
//!   the lamp lumens (this is how the tests build type B tables).
//!
//! All of these allocate the table they return.

use crate::model::CandelaTable;
use std::f64::consts::PI;

use crate::error::{Error, Result};
use crate::model::{
    Header, IesHeader, IesVersion, Keyword, LampLumens, MAX_ANGLES, PhotometricType, Photometry,
    Tilt, UnitsType,
};

/// Which stored horizontal range a [`Layout`] covers (ARCHITECTURE.md, *Symmetry*).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum HorizontalRange {
    /// One plane at C = 0 (rotational symmetry).
    Single,
    /// C 0–90 (quadrant symmetry).
    Quadrant,
    /// C 0–180 (symmetric about the C0–C180 plane).
    C0C180,
    /// C 90–270 (symmetric about the C90–C270 plane).
    C90C270,
    /// C 0–360 with the closing plane at 360.
    Full,
    /// C 0–(360 − Δ): full, without the closing plane (periodic).
    FullOpen,
}

/// The angles a synthetic table is sampled at, degrees.
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    /// Vertical angles (γ for type C, V for B/A), increasing.
    pub vertical: Vec<f64>,
    /// Horizontal angles of the stored planes (C for type C, H for B/A), increasing.
    pub horizontal: Vec<f64>,
}

impl Layout {
    /// A layout from explicit angle lists (checked when the table is built).
    #[must_use]
    pub const fn new(vertical: Vec<f64>, horizontal: Vec<f64>) -> Layout {
        Layout {
            vertical,
            horizontal,
        }
    }

    /// γ 0–180 every `v_step` degrees and the C planes of `h_range` every
    /// `h_step` degrees.
    ///
    /// A step that does not divide its range leaves a shorter last interval
    /// (the range's end is always included). Steps must be finite and in
    /// (0, 90]; `h_step` is ignored for [`HorizontalRange::Single`].
    pub fn uniform(v_step: f64, h_range: HorizontalRange, h_step: f64) -> Result<Layout> {
        Layout::uniform_range(0.0, 180.0, v_step, h_range, h_step)
    }

    /// Like [`uniform`](Self::uniform) with γ from `v_from` to `v_to`
    /// (e.g. 0–90 for a downlight, 90–180 for an uplight).
    pub fn uniform_range(
        v_from: f64,
        v_to: f64,
        v_step: f64,
        h_range: HorizontalRange,
        h_step: f64,
    ) -> Result<Layout> {
        check_step("vertical step", v_step)?;
        if !(v_from.is_finite() && v_to.is_finite() && v_from < v_to) {
            return Err(Error::Argument(format!(
                "vertical range {v_from}–{v_to} must be finite and increasing"
            )));
        }
        let vertical = steps(v_from, v_to, v_step)?;
        let horizontal = match h_range {
            HorizontalRange::Single => vec![0.0],
            other => {
                check_step("horizontal step", h_step)?;
                match other {
                    HorizontalRange::Quadrant => steps(0.0, 90.0, h_step)?,
                    HorizontalRange::C0C180 => steps(0.0, 180.0, h_step)?,
                    HorizontalRange::C90C270 => steps(90.0, 270.0, h_step)?,
                    HorizontalRange::Full => steps(0.0, 360.0, h_step)?,
                    _ => {
                        let mut h = steps(0.0, 360.0, h_step)?;
                        h.pop();
                        h
                    }
                }
            }
        };
        Ok(Layout {
            vertical,
            horizontal,
        })
    }
}

fn check_step(what: &str, step: f64) -> Result<()> {
    if step.is_finite() && step > 0.0 && step <= 90.0 {
        Ok(())
    } else {
        Err(Error::Argument(format!(
            "{what} must be in (0, 90] degrees, got {step}"
        )))
    }
}

/// The most values a synthetic table may hold (8 MB of f64): checked before
/// anything is allocated.
pub const MAX_VALUES: usize = 1_000_000;

/// `from, from + step, …, to` (the last interval may be shorter), refused
/// before allocating when that is more than [`MAX_ANGLES`] angles.
fn steps(from: f64, to: f64, step: f64) -> Result<Vec<f64>> {
    // A relative slack so that 180/0.1 does not add a sliver interval.
    let n = ((to - from) / step - 1e-9).ceil().max(1.0);
    if n.is_nan() || n >= MAX_ANGLES as f64 {
        return Err(Error::Argument(format!(
            "a step of {step}° over {from}–{to}° makes {n:.0} angles, more than the limit of \
             {MAX_ANGLES}"
        )));
    }
    let n = n as usize;
    let mut v: Vec<f64> = (0..n).map(|i| from + i as f64 * step).collect();
    v.push(to);
    Ok(v)
}

fn check_lumens(lumens: f64) -> Result<()> {
    if lumens.is_finite() && lumens > 0.0 {
        Ok(())
    } else {
        Err(Error::Argument(format!(
            "lumens must be finite and positive, got {lumens}"
        )))
    }
}

fn header(lamp: LampLumens, description: &str) -> Header {
    Header::Ies(IesHeader {
        version: IesVersion::Lm63_2002,
        keywords: vec![
            Keyword {
                key: "MANUFAC".into(),
                value: "gonio".into(),
            },
            Keyword {
                key: "LUMINAIRE".into(),
                value: description.into(),
            },
        ],
        labels: Vec::new(),
        tilt: Tilt::None,
        lamp_count: 1.0,
        lumens_per_lamp: lamp,
        multiplier: 1.0,
        units: UnitsType::Metres,
        width: 0.0,
        length: 0.0,
        height: 0.0,
        ballast_factor: 1.0,
        twelfth: 1.0,
        input_watts: 0.0,
    })
}

/// Absolute type C photometry with I = `candela(c_deg, gamma_deg)` at every
/// angle of `layout`.
///
/// Refuses with [`Error::Argument`] when the layout is not strictly increasing
/// or a value is not finite (the checks of [`Photometry::new`]).
pub fn from_fn(layout: &Layout, candela: impl FnMut(f64, f64) -> f64) -> Result<Photometry> {
    from_fn_with(
        layout,
        PhotometricType::C,
        LampLumens::Absolute,
        "synthetic (gonio::synth::from_fn)",
        candela,
    )
}

/// Photometry of any type with I = `candela(horizontal_deg, vertical_deg)`,
/// the given lamp lumens and `[LUMINAIRE]` description.
pub fn from_fn_with(
    layout: &Layout,
    photometric_type: PhotometricType,
    lamp: LampLumens,
    description: &str,
    mut candela: impl FnMut(f64, f64) -> f64,
) -> Result<Photometry> {
    if let LampLumens::Rated(lm) = lamp {
        check_lumens(lm)?;
    }
    let (nv, nh) = (layout.vertical.len(), layout.horizontal.len());
    if nv.saturating_mul(nh) > MAX_VALUES {
        return Err(Error::Argument(format!(
            "{nv} × {nh} angles make {} values, more than the limit of {MAX_VALUES}",
            nv.saturating_mul(nh)
        )));
    }
    let mut values = Vec::with_capacity(layout.vertical.len() * layout.horizontal.len());
    for &h in &layout.horizontal {
        values.extend(layout.vertical.iter().map(|&v| candela(h, v)));
    }
    Photometry::new(
        CandelaTable {
            photometric_type,
            vertical_angles: layout.vertical.clone(),
            horizontal_angles: layout.horizontal.clone(),
            values,
        },
        header(lamp, description),
    )
}

/// An isotropic source of `lumens`: I = Φ/4π on γ 0–180 every `step_deg`, one plane.
pub fn isotropic(lumens: f64, step_deg: f64) -> Result<Photometry> {
    check_lumens(lumens)?;
    let layout = Layout::uniform(step_deg, HorizontalRange::Single, 0.0)?;
    let i = lumens / (4.0 * PI);
    from_fn_with(
        &layout,
        PhotometricType::C,
        LampLumens::Rated(lumens),
        &format!("isotropic, {lumens} lm, I = Φ/4π"),
        |_, _| i,
    )
}

/// A Lambertian emitter of `lumens`: I = (Φ/π)·cosγ on γ 0–90 (0 above), one plane.
pub fn lambertian(lumens: f64, step_deg: f64) -> Result<Photometry> {
    check_lumens(lumens)?;
    let layout = Layout::uniform_range(0.0, 90.0, step_deg, HorizontalRange::Single, 0.0)?;
    let i0 = lumens / PI;
    from_fn_with(
        &layout,
        PhotometricType::C,
        LampLumens::Rated(lumens),
        &format!("Lambertian, {lumens} lm, I = (Φ/π)·cosγ"),
        |_, g| i0 * g.to_radians().cos().max(0.0),
    )
}

/// A Warn spot of `lumens`: I ∝ cosˢγ on γ 0–90 (0 above), one plane,
/// scaled so that its zonal flux ([`total_lumens`](crate::metrics::total_lumens))
/// is `lumens` to rounding.
///
/// The scale comes from the zonal method's definition for one rotational
/// plane, Φ = 2π Σ (I₁ + I₂)/2 · (cosγ₁ − cosγ₂), written out here rather
/// than read from `metrics`, so that the flux tests on these spots check
/// `total_lumens` against an independent sum instead of against itself.
///
/// The closed form I = Φ(s+1)/(2π)·cosˢγ integrates to Φ only in the limit
/// of a fine grid: the zonal trapezoid overestimates a narrow beam (by 6 %
/// at s = 200 on a 2.5° grid). So the table is normalised by its own zonal
/// flux, and a step too coarse for the beam is refused: the half-maximum
/// half angle acos(0.5^(1/s)) must span at least [`MIN_STEPS_PER_HALF_BEAM`]
/// steps (s = 200: 4.77°, so a step of at most 2.38°).
///
/// `exponent` s must be finite and ≥ 0 (s = 0 is a uniform hemisphere,
/// s = 1 Lambertian).
pub fn warn_spot(lumens: f64, exponent: f64, step_deg: f64) -> Result<Photometry> {
    check_lumens(lumens)?;
    if !(exponent.is_finite() && exponent >= 0.0) {
        return Err(Error::Argument(format!(
            "exponent must be finite and ≥ 0, got {exponent}"
        )));
    }
    if exponent > 0.0 && step_deg.is_finite() {
        let half = 0.5f64.powf(1.0 / exponent).acos().to_degrees();
        if half < MIN_STEPS_PER_HALF_BEAM * step_deg {
            return Err(Error::Argument(format!(
                "a step of {step_deg}° is too coarse for a Warn spot of exponent {exponent}: its \
                 half-maximum half angle is {half:.3}°, which needs a step of at most {:.4}°",
                half / MIN_STEPS_PER_HALF_BEAM
            )));
        }
    }
    let layout = Layout::uniform_range(0.0, 90.0, step_deg, HorizontalRange::Single, 0.0)?;
    let shape = |g: f64| g.to_radians().cos().max(0.0).powf(exponent);
    let i0 = lumens * (exponent + 1.0) / (2.0 * PI);
    let description = format!("Warn spot, {lumens} lm, I = Φ(s+1)/(2π)·cos^{exponent}γ");
    let raw = from_fn_with(
        &layout,
        PhotometricType::C,
        LampLumens::Rated(lumens),
        &description,
        |_, g| i0 * shape(g),
    )?;
    let zonal = one_plane_zonal_lumens(&raw);
    if !(zonal > 0.0 && zonal.is_finite()) {
        return Ok(raw);
    }
    let k = lumens / zonal;
    from_fn_with(
        &layout,
        PhotometricType::C,
        LampLumens::Rated(lumens),
        &description,
        |_, g| i0 * k * shape(g),
    )
}

/// The zonal flux of a one-plane (rotational) table with candela scale 1:
/// 2π Σ over the γ intervals of (I₁ + I₂)/2 · (cosγ₁ − cosγ₂).
fn one_plane_zonal_lumens(p: &Photometry) -> f64 {
    let gamma = p.vertical_angles();
    let values = p.plane_values(0);
    let band: f64 = gamma
        .windows(2)
        .zip(values.windows(2))
        .map(|(g, i)| 0.5 * (i[0] + i[1]) * (g[0].to_radians().cos() - g[1].to_radians().cos()))
        .sum();
    2.0 * PI * band
}

/// How many table steps the half-maximum half angle of a [`warn_spot`] must
/// span at least.
pub const MIN_STEPS_PER_HALF_BEAM: f64 = 2.0;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Symmetry;

    #[test]
    fn layouts_have_the_stored_ranges() {
        use HorizontalRange::*;
        let cases = [
            (Single, Symmetry::Rotational, 0.0, 0.0),
            (Quadrant, Symmetry::Quadrant, 0.0, 90.0),
            (C0C180, Symmetry::BilateralC0C180, 0.0, 180.0),
            (C90C270, Symmetry::BilateralC90C270, 90.0, 270.0),
            (Full, Symmetry::None, 0.0, 360.0),
            (FullOpen, Symmetry::None, 0.0, 345.0),
        ];
        for (range, sym, first, last) in cases {
            let l = Layout::uniform(5.0, range, 15.0).unwrap();
            assert_eq!(l.vertical.len(), 37);
            assert_eq!(l.horizontal[0], first, "{range:?}");
            assert_eq!(*l.horizontal.last().unwrap(), last, "{range:?}");
            let p = from_fn(&l, |_, _| 1.0).unwrap();
            assert_eq!(p.symmetry(), sym, "{range:?}");
            assert!(p.is_absolute());
        }
    }

    #[test]
    fn uneven_division_keeps_the_end() {
        assert_eq!(steps(0.0, 10.0, 4.0).unwrap(), vec![0.0, 4.0, 8.0, 10.0]);
        assert_eq!(steps(0.0, 180.0, 0.1).unwrap().len(), 1801);
        // Counted before allocating: 1.8·10¹¹ angles are refused, not built.
        assert!(steps(0.0, 180.0, 1e-9).is_err());
        assert!(isotropic(1000.0, 1e-9).is_err());
    }

    #[test]
    fn arguments_are_validated() {
        assert!(isotropic(0.0, 5.0).is_err());
        assert!(isotropic(f64::NAN, 5.0).is_err());
        assert!(isotropic(1000.0, 0.0).is_err());
        assert!(isotropic(1000.0, 91.0).is_err());
        assert!(lambertian(-1.0, 5.0).is_err());
        assert!(warn_spot(1000.0, -0.5, 5.0).is_err());
        assert!(warn_spot(1000.0, f64::INFINITY, 5.0).is_err());
        assert!(Layout::uniform(5.0, HorizontalRange::Full, f64::NAN).is_err());
        assert!(warn_spot(1000.0, 0.0, 90.0).is_ok());
    }

    #[test]
    fn profiles_have_their_peak_values_and_lamp_lumens() {
        let p = lambertian(1000.0, 5.0).unwrap();
        assert_eq!(p.lamp_lumens(), Some(1000.0));
        assert!((p.candela(0, 0) - 1000.0 / PI).abs() < 1e-12);
        assert!(p.candela(0, 18).abs() < 1e-12, "I(90°) = 0");
        // Normalised by its own zonal flux: the peak is the closed form's to
        // within the zonal method's error on this grid (1.3 % at s = 10, 5°).
        let s = warn_spot(1000.0, 10.0, 5.0).unwrap();
        let closed = 1000.0 * 11.0 / (2.0 * PI);
        assert!((s.candela(0, 0) - closed).abs() < 0.015 * closed);
        assert!((one_plane_zonal_lumens(&s) - 1000.0).abs() < 1e-9);
        let i = isotropic(4.0 * PI, 10.0).unwrap();
        assert!(i.candela_values().all(|v| (v - 1.0).abs() < 1e-12));
        let title = i.title().unwrap();
        assert!(title.starts_with("isotropic"), "{title}");
    }
}
