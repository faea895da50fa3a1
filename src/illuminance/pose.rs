//! Poses in a lighting scene: [`Pose`] itself lives in [`crate::geometry`]
//! (the ratings place luminaires too); what only illuminance needs, the lamp
//! tilt angle that indexes an IES TILT table, is here.

use glam::DVec3;

use crate::geometry::Pose;
use crate::model::TiltGeometry;

impl Pose {
    /// The lamp tilt angle, degrees, that an IES TILT table of `geometry` is
    /// indexed by (LM-63 "lamp-to-luminaire geometry").
    ///
    /// The photometric attitude is nadir straight down; in the scene convention
    /// the luminaire tilts about its C90 axis, so a horizontal lamp that stays
    /// horizontal (geometry 2) lies along C90 and one that tilts with the
    /// luminaire (geometry 3) lies along C0. With `R` the pose rotation and
    /// `ẑ` the world vertical:
    ///
    /// - 1, vertical lamp (along the luminaire z axis): angle between the lamp
    ///   axis and the vertical, `acos(R ẑ · ẑ)`, 0…180°.
    /// - 2, horizontal lamp along C90, tilt axis parallel to it: the turn of
    ///   the lamp about its own axis, the angle between `R ẑ` and the part of
    ///   `ẑ` perpendicular to the lamp axis `L = R ŷ`; 0…180°. (A lamp turned
    ///   vertical has no such turn; 90° is used.)
    /// - 3, horizontal lamp along C0, tilt axis perpendicular to it: the lamp
    ///   axis `L = R x̂` out of horizontal, `asin(|L · ẑ|)`, 0…90°.
    ///
    /// LM-63 does not say in which C-plane a horizontal lamp lies; the choice
    /// above follows from tilting about C90, so a luminaire posed with
    /// [`Pose::from_rotation`] about another axis should be aimed with that in mind.
    ///
    /// For `Pose::new(_, ρ, τ)` with |τ| ≤ 90° all three give |τ|: the angle the
    /// luminaire is tilted from its photometric attitude. Geometries 1 and 2
    /// also give |τ| up to 180°.
    #[must_use]
    pub fn lamp_tilt_deg(&self, geometry: TiltGeometry) -> f64 {
        let (x_axis, y_axis, z_axis) = (
            self.to_world(DVec3::X),
            self.to_world(DVec3::Y),
            self.to_world(DVec3::Z),
        );
        let angle = match geometry {
            TiltGeometry::Vertical => z_axis.z.clamp(-1.0, 1.0).acos(),
            TiltGeometry::HorizontalParallel => {
                let lamp = y_axis;
                let perp = DVec3::Z - lamp * lamp.z;
                match perp.try_normalize() {
                    Some(p) => z_axis.dot(p).clamp(-1.0, 1.0).acos(),
                    None => std::f64::consts::FRAC_PI_2,
                }
            }
            TiltGeometry::HorizontalPerpendicular => x_axis.z.abs().clamp(0.0, 1.0).asin(),
        };
        angle.to_degrees()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{DMat3, DQuat};

    /// Rotations here are built from sines and cosines of exact angles: 1e-12.
    const EPS: f64 = 1e-12;

    fn close_vec(a: DVec3, b: DVec3) {
        let d = (a - b).length();
        assert!(d < EPS, "{a} vs {b}: difference {d}, eps {EPS}");
    }

    #[test]
    fn rotation_turns_c0_toward_plus_y() {
        let pose = Pose::new(DVec3::ZERO, 90.0, 0.0);
        close_vec(pose.to_world(DVec3::X), DVec3::Y);
        close_vec(pose.to_local(DVec3::Y), DVec3::X);
        close_vec(pose.nadir(), -DVec3::Z);
    }

    #[test]
    fn tilt_tips_nadir_toward_plus_x_before_rotation() {
        let t = 30f64.to_radians();
        let pose = Pose::new(DVec3::ZERO, 0.0, 30.0);
        close_vec(pose.nadir(), DVec3::new(t.sin(), 0.0, -t.cos()));
        // Tilt first, then rotate: the tipped nadir is turned to +y.
        let pose = Pose::new(DVec3::ZERO, 90.0, 30.0);
        close_vec(pose.nadir(), DVec3::new(0.0, t.sin(), -t.cos()));
    }

    #[test]
    fn to_local_inverts_to_world() {
        let pose = Pose::new(DVec3::new(1.0, 2.0, 3.0), 37.0, 21.0);
        let d = DVec3::new(0.3, -0.4, 0.5);
        close_vec(pose.to_local(pose.to_world(d)), d);
    }

    #[test]
    fn from_rotation_matches_new_and_refuses_zero() {
        let q = DQuat::from_rotation_z(0.5) * DQuat::from_rotation_y(-0.2);
        let a = Pose::from_rotation(DVec3::ZERO, q * 3.0).unwrap();
        let b = Pose::new(DVec3::ZERO, 0.5f64.to_degrees(), 0.2f64.to_degrees());
        close_vec(a.to_world(DVec3::X), b.to_world(DVec3::X));
        close_vec(a.to_world(DVec3::Z), b.to_world(DVec3::Z));
        assert!(Pose::from_rotation(DVec3::ZERO, DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)).is_err());
        assert!(
            Pose::from_rotation(DVec3::ZERO, DQuat::from_xyzw(f64::NAN, 0.0, 0.0, 1.0)).is_err()
        );
    }

    #[test]
    fn lamp_tilt_equals_luminaire_tilt_for_scene_poses() {
        for geometry in [
            TiltGeometry::Vertical,
            TiltGeometry::HorizontalParallel,
            TiltGeometry::HorizontalPerpendicular,
        ] {
            for (rot, tilt) in [(0.0, 0.0), (45.0, 30.0), (200.0, -60.0), (10.0, 90.0)] {
                let got = Pose::new(DVec3::ZERO, rot, tilt).lamp_tilt_deg(geometry);
                let want = f64::abs(tilt);
                assert!(
                    (got - want).abs() < 1e-9,
                    "{geometry:?} rot {rot} tilt {tilt}: {got}"
                );
            }
        }
        // Geometry 3 folds past 90°: the lamp is 60° out of horizontal at τ = 120°.
        let g3 =
            Pose::new(DVec3::ZERO, 0.0, 120.0).lamp_tilt_deg(TiltGeometry::HorizontalPerpendicular);
        assert!((g3 - 60.0).abs() < 1e-9, "{g3}");
        let g1 = Pose::new(DVec3::ZERO, 0.0, 120.0).lamp_tilt_deg(TiltGeometry::Vertical);
        assert!((g1 - 120.0).abs() < 1e-9, "{g1}");
    }

    #[test]
    fn rotated_turns_position_and_axes() {
        let q = DMat3::from_rotation_z(std::f64::consts::FRAC_PI_2);
        let pose = Pose::new(DVec3::new(1.0, 0.0, 2.0), 0.0, 0.0).rotated(q);
        close_vec(pose.position(), DVec3::new(0.0, 1.0, 2.0));
        close_vec(pose.to_world(DVec3::X), DVec3::Y);
    }
}
