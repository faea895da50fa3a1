//! Beam and field angles (IES definition) in the two principal planes.
//!
//! The beam (field) angle is the full angle, in a plane through the beam
//! axis, between the two directions where the intensity has fallen to 50 %
//! (10 %) of the maximum intensity in that plane.
//!
//! # Method
//!
//! A plane is read as one profile of a signed angle θ (degrees from the
//! nadir; positive towards C0 or C90, negative towards C180 or C270) against
//! I ≥ 0 (negative candela count as 0). Its maximum is the **plane maximum**,
//! as in LM-63 practice and Photometric Toolbox, not the nadir value. From the
//! peak sample the profile is walked outwards on each side to the first
//! sample below the threshold, and the crossing is placed by linear
//! interpolation between that sample and the previous one; the full angle is
//! the angle between the two crossings (for a peak at the nadir: the sum of
//! the two half-angles). When the walk reaches the end of the stored range
//! still above the threshold, the crossing is the last stored angle (the
//! intensity is zero beyond it; at γ = 180° both sides meet, so the full
//! angle is at most 360°).
//!
//! A spot whose peak is off the nadir therefore reports its own width around
//! its peak, and `peak_deg` says where the peak is; a batwing reports the lobe
//! that holds the maximum, unless the dip between the lobes stays above the
//! threshold. Ties for the maximum go to the sample nearest the nadir.
//!
//! # Planes
//!
//! Type C: the C0–C180 and C90–C270 planes, read from the stored planes with
//! the symmetry of ARCHITECTURE.md, *Symmetry* (quadrant: C180 = C0, C270 =
//! C90; 0–180: C270 = C90; 90–270: C0 = C180; rotational: all one plane; full:
//! linear interpolation between the neighbouring stored planes, across the seam
//! if need be). Types B and A (beam axis at the nadir): the H = 0 plane (θ = V,
//! which contains C0–C180 in the luminaire frame) and the V = 0 plane (θ = H,
//! containing C90–C270); stored ranges starting at 0 are mirrored, and an angle
//! between stored ones is interpolated linearly.
//!
//! [`angles_in_plane`] takes any profile, so a sampler can feed it directly.

use crate::model::{PhotometricType, Photometry, Symmetry};

/// The fraction of the maximum that bounds the beam angle.
pub const BEAM_FRACTION: f64 = 0.5;
/// The fraction of the maximum that bounds the field angle.
pub const FIELD_FRACTION: f64 = 0.1;

/// Beam and field angle in one plane.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct PlaneAngles {
    /// Full angle between the 50 % directions, degrees.
    pub beam_deg: f64,
    /// Full angle between the 10 % directions, degrees.
    pub field_deg: f64,
    /// Where the plane maximum is, signed degrees from the nadir (positive
    /// towards C0 / C90, or +V / +H for types B and A).
    pub peak_deg: f64,
    /// The plane maximum, cd.
    pub max_candela: f64,
}

/// Beam and field angles in both principal planes, and their averages.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct BeamAngles {
    /// In the C0–C180 plane (types B/A: H = 0).
    pub c0_c180: PlaneAngles,
    /// In the C90–C270 plane (types B/A: V = 0).
    pub c90_c270: PlaneAngles,
    /// Mean of the two beam angles, degrees.
    pub average_beam_deg: f64,
    /// Mean of the two field angles, degrees.
    pub average_field_deg: f64,
}

/// Beam and field angles of `p` (see the module docs); `None` when either
/// principal plane has no positive intensity. Does not allocate.
///
/// ```
/// // A cos¹⁰ Warn spot: beam 2·acos(0.5^(1/10)) = 42.17°.
/// let spot = gonio::synth::warn_spot(1000.0, 10.0, 0.5)?;
/// let b = gonio::metrics::beam_angles(&spot).expect("lit");
/// assert!((b.average_beam_deg - 42.17).abs() < 0.01);
/// # Ok::<(), gonio::Error>(())
/// ```
#[must_use]
pub fn beam_angles(p: &Photometry) -> Option<BeamAngles> {
    let (a, b) = match p.photometric_type() {
        // A rotational table's planes are all the stored one: the same
        // profile twice.
        PhotometricType::C if p.symmetry() == Symmetry::Rotational => {
            let a = type_c_plane(p, 0.0, 180.0)?;
            (a, a)
        }
        PhotometricType::C => (type_c_plane(p, 0.0, 180.0)?, type_c_plane(p, 90.0, 270.0)?),
        PhotometricType::B | PhotometricType::A => {
            (lateral_zero_plane(p)?, vertical_zero_plane(p)?)
        }
    };
    Some(BeamAngles {
        c0_c180: a,
        c90_c270: b,
        average_beam_deg: 0.5 * (a.beam_deg + b.beam_deg),
        average_field_deg: 0.5 * (a.field_deg + b.field_deg),
    })
}

/// Beam and field angle of one profile of `n` samples: `sample(i)` gives the
/// signed angle θᵢ (degrees, non-decreasing in i) and the intensity (cd; values
/// below 0 count as 0). `None` when no intensity is positive or `n` is 0.
#[must_use]
pub fn angles_in_plane(n: usize, sample: impl Fn(usize) -> (f64, f64)) -> Option<PlaneAngles> {
    let at = |i: usize| {
        let (t, v) = sample(i);
        (t, v.max(0.0))
    };
    // The maximum; ties go to the sample nearest the nadir.
    let mut peak: Option<(usize, f64, f64)> = None;
    for i in 0..n {
        let (t, v) = at(i);
        let better = match peak {
            None => v > 0.0,
            Some((_, pt, pv)) => v > pv || (v == pv && t.abs() < pt.abs()),
        };
        if better {
            peak = Some((i, t, v));
        }
    }
    let (ip, peak_deg, max) = peak?;
    let width = |fraction: f64| {
        let threshold = fraction * max;
        let crossing = |step: isize| {
            let mut i = ip;
            let (mut t, mut v) = at(i);
            loop {
                let next = i as isize + step;
                if next < 0 || next as usize >= n {
                    return t;
                }
                let (tn, vn) = at(next as usize);
                if vn < threshold {
                    // v ≥ threshold > vn, so the fraction is in [0, 1).
                    return t + (v - threshold) / (v - vn) * (tn - t);
                }
                (i, t, v) = (next as usize, tn, vn);
            }
        };
        crossing(1) - crossing(-1)
    };
    Some(PlaneAngles {
        beam_deg: width(BEAM_FRACTION),
        field_deg: width(FIELD_FRACTION),
        peak_deg,
        max_candela: max,
    })
}

/// Linear interpolation weights of `x` in increasing `list`, held at the ends.
fn bracket(list: &[f64], x: f64) -> (usize, usize, f64) {
    let n = list.len();
    if n == 1 || x <= list[0] {
        return (0, 0, 0.0);
    }
    if x >= list[n - 1] {
        return (n - 1, n - 1, 0.0);
    }
    let j = list.partition_point(|&a| a <= x).clamp(1, n - 1);
    let t = (x - list[j - 1]) / (list[j] - list[j - 1]);
    (j - 1, j, t)
}

/// Which stored planes (and weight) give the type C plane at `c_deg`.
fn c_plane(p: &Photometry, c_deg: f64) -> (usize, usize, f64) {
    let h = p.horizontal_angles();
    let c = c_deg.rem_euclid(360.0);
    match p.symmetry() {
        Symmetry::Rotational => (0, 0, 0.0),
        Symmetry::Quadrant => {
            let c = if c > 180.0 { 360.0 - c } else { c };
            bracket(h, if c > 90.0 { 180.0 - c } else { c })
        }
        Symmetry::BilateralC0C180 => bracket(h, if c > 180.0 { 360.0 - c } else { c }),
        Symmetry::BilateralC90C270 => {
            let c = if c < 90.0 {
                180.0 - c
            } else if c > 270.0 {
                540.0 - c
            } else {
                c
            };
            bracket(h, c)
        }
        Symmetry::None | Symmetry::Lateral => {
            let (first, last) = (h[0], h[h.len() - 1]);
            // Bring c into [first, first + 360).
            let c = first + (c - first).rem_euclid(360.0);
            if crate::model::closes_the_circle(h) {
                // The closing plane is the first plane's direction: its
                // values are the first plane's (as in the flux and sampler).
                let n = h.len();
                let (j0, j1, t) = bracket(h, c);
                let first_for_last = |j: usize| if j == n - 1 { 0 } else { j };
                (first_for_last(j0), first_for_last(j1), t)
            } else if c <= last + crate::model::ANGLE_TOLERANCE_DEG {
                bracket(h, c)
            } else {
                // Across the seam: from the last plane to the first + 360.
                let span = first + 360.0 - last;
                (h.len() - 1, 0, ((c - last) / span).clamp(0.0, 1.0))
            }
        }
    }
}

/// The type C plane through `c_pos` (θ > 0) and `c_neg` (θ < 0).
fn type_c_plane(p: &Photometry, c_pos: f64, c_neg: f64) -> Option<PlaneAngles> {
    let v = p.vertical_angles();
    let nv = v.len();
    let scale = p.candela_scale();
    let value = |(j0, j1, t): (usize, usize, f64), k: usize| {
        let a = p.values()[j0 * nv + k];
        let b = p.values()[j1 * nv + k];
        (a + t * (b - a)) * scale
    };
    let (pos, neg) = (c_plane(p, c_pos), c_plane(p, c_neg));
    // The profile once (the search reads most samples several times).
    let profile: Vec<(f64, f64)> = (0..nv)
        .rev()
        .map(|k| (-v[k], value(neg, k)))
        .chain((0..nv).map(|k| (v[k], value(pos, k))))
        .collect();
    angles_in_plane(profile.len(), |i| profile[i])
}

/// A profile along `axis`, mirrored to negative angles when it starts at 0.
fn mirrored_profile(axis: &[f64], value: impl Fn(usize) -> f64) -> Option<PlaneAngles> {
    let n = axis.len();
    if axis[0] >= -crate::model::ANGLE_TOLERANCE_DEG {
        angles_in_plane(2 * n, |i| {
            if i < n {
                (-axis[n - 1 - i], value(n - 1 - i))
            } else {
                (axis[i - n], value(i - n))
            }
        })
    } else {
        angles_in_plane(n, |i| (axis[i], value(i)))
    }
}

/// Types B/A, the H = 0 plane: θ = V.
fn lateral_zero_plane(p: &Photometry) -> Option<PlaneAngles> {
    let v = p.vertical_angles();
    let nv = v.len();
    let scale = p.candela_scale();
    let (j0, j1, t) = bracket(p.horizontal_angles(), 0.0);
    mirrored_profile(v, |k| {
        let a = p.values()[j0 * nv + k];
        let b = p.values()[j1 * nv + k];
        (a + t * (b - a)) * scale
    })
}

/// Types B/A, the V = 0 plane: θ = H.
fn vertical_zero_plane(p: &Photometry) -> Option<PlaneAngles> {
    let nv = p.vertical_angles().len();
    let scale = p.candela_scale();
    let (k0, k1, t) = bracket(p.vertical_angles(), 0.0);
    mirrored_profile(p.horizontal_angles(), |j| {
        let a = p.values()[j * nv + k0];
        let b = p.values()[j * nv + k1];
        (a + t * (b - a)) * scale
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::LampLumens;
    use crate::synth::{self, HorizontalRange, Layout};

    /// Beam/field error of a cosˢ profile sampled every 0.5°, degrees: the
    /// linear interpolation of the crossing (measured: 0.0036° for the s = 10
    /// field, 0.013° for the s = 50 field).
    const HALF_DEGREE_STEP_EPS_DEG: f64 = 0.05;

    fn beam_of_cos_power(s: f64) -> f64 {
        2.0 * 0.5f64.powf(1.0 / s).acos().to_degrees()
    }

    fn field_of_cos_power(s: f64) -> f64 {
        2.0 * 0.1f64.powf(1.0 / s).acos().to_degrees()
    }

    #[track_caller]
    fn assert_deg(got: f64, want: f64, eps: f64, what: &str) {
        let d = (got - want).abs();
        assert!(
            d <= eps,
            "{what}: got {got}°, want {want}°, |difference| {d:e} > eps {eps}"
        );
    }

    fn cos_pow(x_deg: f64, s: f64) -> f64 {
        x_deg.to_radians().cos().max(0.0).powf(s)
    }

    #[test]
    fn warn_spot_matches_the_closed_form() {
        assert_deg(beam_of_cos_power(10.0), 42.17, 0.005, "closed-form beam");
        assert_deg(field_of_cos_power(10.0), 74.82, 0.005, "closed-form field");
        for s in [2.0, 10.0, 50.0] {
            let b = beam_angles(&synth::warn_spot(1000.0, s, 0.5).unwrap()).unwrap();
            let eps = HALF_DEGREE_STEP_EPS_DEG;
            assert_deg(
                b.c0_c180.beam_deg,
                beam_of_cos_power(s),
                eps,
                "beam C0–C180",
            );
            assert_deg(
                b.c90_c270.field_deg,
                field_of_cos_power(s),
                eps,
                "field C90–C270",
            );
            assert_eq!(b.c0_c180, b.c90_c270, "rotational: equal planes");
            assert_eq!(b.c0_c180.peak_deg.abs(), 0.0);
        }
    }

    #[test]
    fn every_layout_gives_the_same_angles() {
        let f = |_: f64, g: f64| 100.0 * cos_pow(g, 10.0);
        let want = beam_angles(
            &synth::from_fn(
                &Layout::uniform(0.5, HorizontalRange::Single, 0.0).unwrap(),
                f,
            )
            .unwrap(),
        )
        .unwrap();
        for r in [
            HorizontalRange::Quadrant,
            HorizontalRange::C0C180,
            HorizontalRange::C90C270,
            HorizontalRange::Full,
            HorizontalRange::FullOpen,
        ] {
            let p = synth::from_fn(&Layout::uniform(0.5, r, 7.0).unwrap(), f).unwrap();
            let got = beam_angles(&p).unwrap();
            assert_deg(
                got.average_beam_deg,
                want.average_beam_deg,
                1e-9,
                &format!("{r:?}"),
            );
            assert_deg(
                got.average_field_deg,
                want.average_field_deg,
                1e-9,
                &format!("{r:?}"),
            );
        }
    }

    #[test]
    fn elliptical_spot_differs_between_planes() {
        // Exponent 10 along C0–C180, 40 along C90–C270 (symmetric in both).
        let f = |c: f64, g: f64| {
            let (sc, cc) = c.to_radians().sin_cos();
            100.0 * cos_pow(g, 10.0 * cc * cc + 40.0 * sc * sc)
        };
        for r in [
            HorizontalRange::Quadrant,
            HorizontalRange::C0C180,
            HorizontalRange::C90C270,
            HorizontalRange::Full,
            HorizontalRange::FullOpen,
        ] {
            let p = synth::from_fn(&Layout::uniform(0.5, r, 15.0).unwrap(), f).unwrap();
            let b = beam_angles(&p).unwrap();
            let eps = HALF_DEGREE_STEP_EPS_DEG;
            assert_deg(
                b.c0_c180.beam_deg,
                beam_of_cos_power(10.0),
                eps,
                &format!("{r:?} C0"),
            );
            assert_deg(
                b.c90_c270.beam_deg,
                beam_of_cos_power(40.0),
                eps,
                &format!("{r:?} C90"),
            );
            let avg = 0.5 * (beam_of_cos_power(10.0) + beam_of_cos_power(40.0));
            assert_deg(b.average_beam_deg, avg, eps, "average");
        }
    }

    #[test]
    fn interpolates_between_and_across_stored_planes() {
        // I = cosˢ⁽ᶜ⁾γ with s(C) = 10 + 30·sin²C. Planes every 20°: with offset
        // 0, C90 and C270 lie midway between planes of equal s (80/100,
        // 260/280); with offset 10, C0 lies across the seam midway between 350
        // and 10 and C180 between 170 and 190. Midway between equal profiles
        // the interpolation is exact, so the closed form holds.
        let s_of = |c: f64| 10.0 + 30.0 * c.to_radians().sin().powi(2);
        let vertical = Layout::uniform(0.5, HorizontalRange::Single, 0.0)
            .unwrap()
            .vertical;
        let eps = HALF_DEGREE_STEP_EPS_DEG;
        for offset in [0.0, 10.0] {
            let h: Vec<f64> = (0..18).map(|i| offset + 20.0 * f64::from(i)).collect();
            let l = Layout::new(vertical.clone(), h);
            let p = synth::from_fn(&l, |c, g| 100.0 * cos_pow(g, s_of(c))).unwrap();
            let b = beam_angles(&p).unwrap();
            let (s0, s90) = if offset == 0.0 {
                (s_of(0.0), s_of(80.0))
            } else {
                (s_of(10.0), s_of(90.0))
            };
            assert_deg(
                b.c0_c180.beam_deg,
                beam_of_cos_power(s0),
                eps,
                &format!("C0, offset {offset}"),
            );
            assert_deg(
                b.c90_c270.beam_deg,
                beam_of_cos_power(s90),
                eps,
                &format!("C90, offset {offset}"),
            );
            assert!(
                b.c0_c180.beam_deg > b.c90_c270.beam_deg + 10.0,
                "the planes differ"
            );
        }
    }

    #[test]
    fn maximum_is_the_plane_maximum() {
        // C0 side twice as bright as C180: the beam is the C0 lobe's own,
        // since C180 (50 % of the maximum at its peak, ≥ threshold only at the
        // nadir sample) falls below at once.
        let l = Layout::uniform(0.5, HorizontalRange::C0C180, 90.0).unwrap();
        let p = synth::from_fn(&l, |c, g| {
            let a = if c < 90.0 {
                2.0
            } else if c < 180.0 {
                1.5
            } else {
                1.0
            };
            a * cos_pow(g, 10.0)
        })
        .unwrap();
        let b = beam_angles(&p).unwrap().c0_c180;
        assert_eq!(b.max_candela, 2.0);
        let half = 0.5 * beam_of_cos_power(10.0);
        assert_deg(b.beam_deg, half, HALF_DEGREE_STEP_EPS_DEG, "one-sided beam");
    }

    #[test]
    fn off_nadir_spot_keeps_its_width() {
        // A cos¹⁰ spot about an axis tilted 10° towards C0.
        let axis = [10f64.to_radians().sin(), 0.0, -10f64.to_radians().cos()];
        let f = |c: f64, g: f64| {
            let (sg, cg) = g.to_radians().sin_cos();
            let (sc, cc) = c.to_radians().sin_cos();
            let cos_psi = sg * cc * axis[0] + sg * sc * axis[1] - cg * axis[2];
            100.0 * cos_psi.max(0.0).powi(10)
        };
        let p = synth::from_fn(
            &Layout::uniform(0.5, HorizontalRange::C0C180, 5.0).unwrap(),
            f,
        )
        .unwrap();
        let b = beam_angles(&p).unwrap();
        assert_deg(b.c0_c180.peak_deg, 10.0, 1e-9, "peak");
        assert_deg(
            b.c0_c180.beam_deg,
            beam_of_cos_power(10.0),
            HALF_DEGREE_STEP_EPS_DEG,
            "tilted beam",
        );
        assert!(b.c90_c270.max_candela < b.c0_c180.max_candela);
    }

    #[test]
    fn flat_profiles_and_dark_tables() {
        // Isotropic: never falls, the plane spans the whole circle.
        let b = beam_angles(&synth::isotropic(1000.0, 5.0).unwrap()).unwrap();
        assert_deg(b.c0_c180.beam_deg, 360.0, 1e-9, "isotropic");
        // Uniform hemisphere 0–90: zero beyond 90, crossings at ±90.
        let b = beam_angles(&synth::warn_spot(1000.0, 0.0, 5.0).unwrap()).unwrap();
        assert_deg(b.c90_c270.field_deg, 180.0, 1e-9, "hemisphere");
        let dark = synth::from_fn(
            &Layout::uniform(5.0, HorizontalRange::Full, 30.0).unwrap(),
            |_, _| -1.0,
        )
        .unwrap();
        assert!(beam_angles(&dark).is_none());
        assert!(angles_in_plane(0, |_| (0.0, 1.0)).is_none());
    }

    #[test]
    fn type_b_planes() {
        // I = (cosH·cosV)¹⁰ = cos¹⁰ of the angle from the beam axis.
        let axis: Vec<f64> = (0..=180).map(|i| 0.5 * f64::from(i)).collect();
        let l = Layout::new(axis.clone(), axis);
        let p = synth::from_fn_with(&l, PhotometricType::B, LampLumens::Absolute, "b", |h, v| {
            1000.0 * (cos_pow(h, 1.0) * cos_pow(v, 1.0)).powi(10)
        })
        .unwrap();
        let b = beam_angles(&p).unwrap();
        let eps = HALF_DEGREE_STEP_EPS_DEG;
        assert_deg(b.c0_c180.beam_deg, beam_of_cos_power(10.0), eps, "H = 0");
        assert_deg(b.c90_c270.field_deg, field_of_cos_power(10.0), eps, "V = 0");
    }
}
