//! Directions in the luminaire frame and the photometric angles that name them.
//!
//! # The luminaire frame
//!
//! x = C0, y = C90, z up; the nadir is −z. Every direction here is a
//! [`DVec3`] in this frame; angles are radians (the `*_deg` functions are the
//! only ones that take or return degrees).
//!
//! # Type C (vertical polar axis)
//!
//! d(C, γ) = (sinγ·cosC, sinγ·sinC, −cosγ): γ = 0 is the nadir, γ = π the
//! zenith, C turns counter-clockwise seen from above (C0 = +x, C90 = +y).
//! dΩ = sinγ dγ dC. Inverse: γ = acos(−z), C = atan2(y, x) in [0, 2π)
//! (C = 0 at the poles).
//!
//! # Type B (polar axis y)
//!
//! d(H, V) = (cosH·sinV, sinH, −cosH·cosV): the beam axis H = V = 0 is the
//! nadir, H = ±π/2 are the poles ±y, V turns about y (V = π/2 is +x).
//! Lines of constant V are the photometric planes (they contain the polar
//! axis); H is the lateral angle within a plane. dΩ = cosH dH dV. In an IES
//! file the *horizontal* angles are H and the *vertical* angles are V.
//! Inverse: H = asin(y), V = atan2(x, −z) in (−π, π] (V = 0 at the poles).
//!
//! # Type A (polar axis x)
//!
//! LM-63 gives type A a polar axis along the luminaire's major axis (length,
//! which is x = C0 here) and measures the vertical angle V from the equator,
//! V = −90° being the pole it calls photometric zero, with the planes of
//! constant H sharing the polar axis. Keeping the beam axis at the nadir as for
//! type B, the two systems differ only in which axis is the pole:
//!
//! d(H, V) = (sinV, cosV·sinH, −cosV·cosH): H = V = 0 is the nadir,
//! V = ±π/2 are the poles ±x, H turns about x (H = π/2 is +y). dΩ = cosV dH dV.
//! Near the beam axis types A and B agree (V toward +x, H toward +y).
//! Inverse: V = asin(x), H = atan2(y, −z) in (−π, π] (H = 0 at the poles).

use glam::DVec3;
use std::f64::consts::{PI, TAU};

mod atan;
mod pose;

pub use pose::{MIN_QUATERNION_NORM, Pose};

pub(crate) use atan::{
    ROUND_MAGIC, atan2, atan2_finite, azimuth, azimuth_lanes, mul_add, normal_or_above,
    polar_angle, polar_angle_lanes, wrap_tau,
};

/// A type C direction: plane angle C and polar angle γ from the nadir, radians.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CGamma {
    /// Plane angle C, counter-clockwise from +x seen from above.
    pub c: f64,
    /// Polar angle γ: 0 at the nadir, π at the zenith.
    pub gamma: f64,
}

impl CGamma {
    /// The angles (radians) as given.
    #[must_use]
    pub const fn new(c: f64, gamma: f64) -> Self {
        CGamma { c, gamma }
    }

    /// The angles from degrees.
    #[must_use]
    pub fn from_deg(c_deg: f64, gamma_deg: f64) -> Self {
        CGamma::new(c_deg.to_radians(), gamma_deg.to_radians())
    }

    /// The unit direction d(C, γ) = (sinγ·cosC, sinγ·sinC, −cosγ).
    #[must_use]
    pub fn direction(self) -> DVec3 {
        let (sg, cg) = self.gamma.sin_cos();
        let (sc, cc) = self.c.sin_cos();
        DVec3::new(sg * cc, sg * sc, -cg)
    }

    /// The angles of a direction of any length: C in [0, 2π), γ in [0, π];
    /// `None` for a zero or non-finite vector.
    #[must_use]
    pub fn from_direction(d: DVec3) -> Option<Self> {
        let len = d.length();
        if !(len > 0.0 && len.is_finite()) {
            return None;
        }
        let gamma = (-d.z / len).clamp(-1.0, 1.0).acos();
        Some(CGamma::new(wrap_tau(atan2(d.y, d.x)), gamma))
    }

    /// The same direction named canonically: C in [0, 2π), γ in [0, π]
    /// (γ beyond the zenith or below the nadir turns C by π). Non-finite
    /// angles stay non-finite.
    #[must_use]
    pub fn normalized(self) -> Self {
        let mut g = self.gamma.rem_euclid(TAU);
        let mut c = self.c;
        if g > PI {
            g = TAU - g;
            c += PI;
        }
        CGamma::new(wrap_tau(c), g)
    }

    /// The angles in degrees, `(C, γ)`.
    #[must_use]
    pub fn to_deg(self) -> (f64, f64) {
        (self.c.to_degrees(), self.gamma.to_degrees())
    }
}

/// A type B or type A direction: lateral angle H and vertical angle V, radians.
///
/// Which of the two is the latitude depends on the type; see the module docs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Hv {
    /// Horizontal angle H.
    pub h: f64,
    /// Vertical angle V.
    pub v: f64,
}

impl Hv {
    /// The angles (radians) as given.
    #[must_use]
    pub const fn new(h: f64, v: f64) -> Self {
        Hv { h, v }
    }

    /// The angles from degrees.
    #[must_use]
    pub fn from_deg(h_deg: f64, v_deg: f64) -> Self {
        Hv::new(h_deg.to_radians(), v_deg.to_radians())
    }

    /// The angles in degrees, `(H, V)`.
    #[must_use]
    pub fn to_deg(self) -> (f64, f64) {
        (self.h.to_degrees(), self.v.to_degrees())
    }

    /// Type B: d(H, V) = (cosH·sinV, sinH, −cosH·cosV).
    #[must_use]
    pub fn direction_b(self) -> DVec3 {
        let (sh, ch) = self.h.sin_cos();
        let (sv, cv) = self.v.sin_cos();
        DVec3::new(ch * sv, sh, -ch * cv)
    }

    /// Type B angles of a direction of any length: H in [−π/2, π/2], V in
    /// (−π, π]; `None` for a zero or non-finite vector.
    #[must_use]
    pub fn from_direction_b(d: DVec3) -> Option<Self> {
        let len = d.length();
        if !(len > 0.0 && len.is_finite()) {
            return None;
        }
        let h = (d.y / len).clamp(-1.0, 1.0).asin();
        Some(Hv::new(h, atan2(d.x, -d.z)))
    }

    /// Type A: d(H, V) = (sinV, cosV·sinH, −cosV·cosH).
    #[must_use]
    pub fn direction_a(self) -> DVec3 {
        let (sh, ch) = self.h.sin_cos();
        let (sv, cv) = self.v.sin_cos();
        DVec3::new(sv, cv * sh, -cv * ch)
    }

    /// Type A angles of a direction of any length: V in [−π/2, π/2], H in
    /// (−π, π]; `None` for a zero or non-finite vector.
    #[must_use]
    pub fn from_direction_a(d: DVec3) -> Option<Self> {
        let len = d.length();
        if !(len > 0.0 && len.is_finite()) {
            return None;
        }
        let v = (d.x / len).clamp(-1.0, 1.0).asin();
        Some(Hv::new(atan2(d.y, -d.z), v))
    }
}

/// d(C, γ) for angles in degrees (see [`CGamma::direction`]).
#[must_use]
pub fn direction_cgamma_deg(c_deg: f64, gamma_deg: f64) -> DVec3 {
    CGamma::from_deg(c_deg, gamma_deg).direction()
}

/// `(C, γ)` in degrees of a direction (C in [0, 360), γ in [0, 180]); `None`
/// for a zero or non-finite vector.
#[must_use]
pub fn cgamma_deg(d: DVec3) -> Option<(f64, f64)> {
    CGamma::from_direction(d).map(CGamma::to_deg)
}

/// Type B d(H, V) for angles in degrees (see [`Hv::direction_b`]).
#[must_use]
pub fn direction_b_deg(h_deg: f64, v_deg: f64) -> DVec3 {
    Hv::from_deg(h_deg, v_deg).direction_b()
}

/// Type A d(H, V) for angles in degrees (see [`Hv::direction_a`]).
#[must_use]
pub fn direction_a_deg(h_deg: f64, v_deg: f64) -> DVec3 {
    Hv::from_deg(h_deg, v_deg).direction_a()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Round trips through trigonometry lose a few ulps.
    const ANGLE_EPS: f64 = 1e-12;
    const DIR_EPS: f64 = 1e-12;

    fn close(a: DVec3, b: DVec3) -> bool {
        let d = (a - b).length();
        if d >= DIR_EPS {
            eprintln!("{a} vs {b}: |diff| = {d:e} (eps {DIR_EPS:e})");
        }
        d < DIR_EPS
    }

    #[test]
    fn type_c_axes() {
        assert!(close(direction_cgamma_deg(0.0, 0.0), -DVec3::Z));
        assert!(close(direction_cgamma_deg(123.0, 180.0), DVec3::Z));
        assert!(close(direction_cgamma_deg(0.0, 90.0), DVec3::X));
        assert!(close(direction_cgamma_deg(90.0, 90.0), DVec3::Y));
        assert!(close(direction_cgamma_deg(270.0, 90.0), -DVec3::Y));
    }

    #[test]
    fn type_c_round_trip_including_poles_and_seam() {
        for &(c, g) in &[
            (0.0, 45.0),
            (359.999, 80.0),
            (180.0, 135.0),
            (271.0, 1e-3),
            (10.0, 179.999),
        ] {
            let (c2, g2) = cgamma_deg(direction_cgamma_deg(c, g)).unwrap();
            assert!(
                (c2 - c).abs() < 1e-9 && (g2 - g).abs() < 1e-9,
                "{c},{g} -> {c2},{g2}"
            );
        }
        // Poles: C is 0 by convention.
        assert_eq!(cgamma_deg(-DVec3::Z), Some((0.0, 0.0)));
        assert_eq!(cgamma_deg(DVec3::Z * 3.0), Some((0.0, 180.0)));
        // Just below the seam stays near 360, never negative.
        let (c, _) = cgamma_deg(DVec3::new(1.0, -1e-15, 0.0)).unwrap();
        assert!((0.0..360.0).contains(&c));
        assert!(cgamma_deg(DVec3::ZERO).is_none());
        assert!(cgamma_deg(DVec3::new(f64::NAN, 0.0, 1.0)).is_none());
    }

    #[test]
    fn cgamma_normalized_turns_c_past_the_poles() {
        let n = CGamma::from_deg(10.0, -30.0).normalized();
        let (c, g) = n.to_deg();
        assert!((c - 190.0).abs() < ANGLE_EPS * 1e3 && (g - 30.0).abs() < ANGLE_EPS * 1e3);
        let a = CGamma::from_deg(10.0, -30.0).direction();
        assert!(close(a, n.direction()));
    }

    #[test]
    fn type_b_axes_and_round_trip() {
        assert!(close(direction_b_deg(0.0, 0.0), -DVec3::Z));
        assert!(close(direction_b_deg(90.0, 0.0), DVec3::Y));
        assert!(close(direction_b_deg(-90.0, 37.0), -DVec3::Y));
        assert!(close(direction_b_deg(0.0, 90.0), DVec3::X));
        for &(h, v) in &[(10.0, 20.0), (-45.0, -170.0), (89.0, 90.0), (0.0, 180.0)] {
            let hv = Hv::from_direction_b(direction_b_deg(h, v))
                .unwrap()
                .to_deg();
            assert!(
                (hv.0 - h).abs() < 1e-9 && (hv.1 - v).abs() < 1e-9,
                "{h},{v} -> {hv:?}"
            );
        }
        assert_eq!(
            Hv::from_direction_b(DVec3::Y).unwrap().to_deg(),
            (90.0, 0.0)
        );
    }

    #[test]
    fn type_a_axes_and_round_trip() {
        assert!(close(direction_a_deg(0.0, 0.0), -DVec3::Z));
        assert!(close(direction_a_deg(0.0, 90.0), DVec3::X));
        assert!(close(direction_a_deg(33.0, -90.0), -DVec3::X));
        assert!(close(direction_a_deg(90.0, 0.0), DVec3::Y));
        for &(h, v) in &[(10.0, 20.0), (-170.0, -45.0), (90.0, 89.0), (180.0, 0.0)] {
            let hv = Hv::from_direction_a(direction_a_deg(h, v))
                .unwrap()
                .to_deg();
            assert!(
                (hv.0 - h).abs() < 1e-9 && (hv.1 - v).abs() < 1e-9,
                "{h},{v} -> {hv:?}"
            );
        }
        assert_eq!(
            Hv::from_direction_a(-DVec3::X).unwrap().to_deg(),
            (0.0, -90.0)
        );
    }

    #[test]
    fn types_a_and_b_agree_near_the_beam_axis() {
        let a = direction_a_deg(1e-4, 2e-4);
        let b = direction_b_deg(1e-4, 2e-4);
        assert!((a - b).length() < 1e-11, "{:e}", (a - b).length());
    }
}
