//! Receiving grids: evenly spaced values on an axis and points on a plane.

use glam::DVec3;

use crate::error::{Error, Result};

/// Largest number of points along one side of a [`Plane`].
pub const MAX_POINTS_PER_AXIS: usize = 10_000;

/// Largest number of points on one [`Plane`] (4096², 128 MiB of `f64`).
pub const MAX_PLANE_POINTS: usize = 4096 * 4096;

/// A plane whose `|u × v|` is at most this many m² is refused as zero-area.
pub const MIN_PLANE_AREA_M2: f64 = 1e-12;

/// `k / (n − 1)`, and 0 when `n ≤ 1`.
#[inline]
pub(crate) fn fraction(k: usize, n: usize) -> f64 {
    if n <= 1 {
        0.0
    } else {
        k as f64 / (n - 1) as f64
    }
}

/// `n` evenly spaced values from `min` to `max` inclusive (`min` alone when `n = 1`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisRange {
    /// First value.
    pub min: f64,
    /// Last value.
    pub max: f64,
    /// How many values.
    pub n: usize,
}

impl AxisRange {
    /// A range of `n` values from `min` to `max`.
    #[must_use]
    pub const fn new(min: f64, max: f64, n: usize) -> Self {
        AxisRange { min, max, n }
    }
}

impl std::str::FromStr for AxisRange {
    type Err = Error;

    /// Reads `MIN:MAX:N` (the `gonio grid --x=…` form), e.g. `-5:5:11`.
    fn from_str(s: &str) -> Result<Self> {
        let bad = || Error::Argument(format!("expected MIN:MAX:N (e.g. -5:5:11), found {s:?}"));
        let mut parts = s.split(':').map(str::trim);
        let (Some(min), Some(max), Some(n), None) =
            (parts.next(), parts.next(), parts.next(), parts.next())
        else {
            return Err(bad());
        };
        let min: f64 = min.parse().map_err(|_| bad())?;
        let max: f64 = max.parse().map_err(|_| bad())?;
        let n: usize = n.parse().map_err(|_| bad())?;
        if !(min.is_finite() && max.is_finite()) || n == 0 {
            return Err(bad());
        }
        Ok(AxisRange { min, max, n })
    }
}

/// A rectangular grid of receiving points on a plane (ARCHITECTURE.md, *Scene files*).
///
/// Points are `origin + i/(nu−1)·u + j/(nv−1)·v` for `i < nu`, `j < nv` (the
/// fraction is 0 when a count is 1); the receiving normal is `unit(u × v)`.
/// Values are laid out row-major: index `j·nu + i`, `i` (along `u`) fastest.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plane {
    origin: DVec3,
    u: DVec3,
    v: DVec3,
    nu: usize,
    nv: usize,
    normal: DVec3,
}

impl Plane {
    /// A plane from its corner, edge vectors and point counts.
    ///
    /// # Errors
    /// [`Error::Argument`] for non-finite vectors, a count of 0 or above
    /// [`MAX_POINTS_PER_AXIS`], more than [`MAX_PLANE_POINTS`] in all, or
    /// `|u × v| ≤` [`MIN_PLANE_AREA_M2`] (a zero-area plane has no normal).
    pub fn new(origin: DVec3, u: DVec3, v: DVec3, nu: usize, nv: usize) -> Result<Self> {
        let cross = u.cross(v);
        if cross.length() <= MIN_PLANE_AREA_M2 || !cross.is_finite() {
            return Err(Error::Argument(format!(
                "zero-area plane: u × v = {cross} (u = {u}, v = {v})"
            )));
        }
        Self::with_normal(origin, u, v, nu, nv, cross.normalize())
    }

    /// A horizontal grid at height `z` facing up (+z): `x` and `y` ranges
    /// inclusive. Unlike [`Plane::new`] an axis may have zero extent (a row or
    /// a single point), since the normal is known.
    ///
    /// # Errors
    /// As [`Plane::new`] for counts and non-finite values.
    pub fn horizontal(x: AxisRange, y: AxisRange, z: f64) -> Result<Self> {
        Self::with_normal(
            DVec3::new(x.min, y.min, z),
            DVec3::new(x.max - x.min, 0.0, 0.0),
            DVec3::new(0.0, y.max - y.min, 0.0),
            x.n,
            y.n,
            DVec3::Z,
        )
    }

    fn with_normal(
        origin: DVec3,
        u: DVec3,
        v: DVec3,
        nu: usize,
        nv: usize,
        normal: DVec3,
    ) -> Result<Self> {
        if !(origin.is_finite() && u.is_finite() && v.is_finite()) {
            return Err(Error::Argument(format!(
                "plane vectors must be finite: origin {origin}, u {u}, v {v}"
            )));
        }
        for (name, n) in [("nu", nu), ("nv", nv)] {
            if n == 0 || n > MAX_POINTS_PER_AXIS {
                return Err(Error::Argument(format!(
                    "{name} must be between 1 and {MAX_POINTS_PER_AXIS}, found {n}"
                )));
            }
        }
        if nu * nv > MAX_PLANE_POINTS {
            return Err(Error::Argument(format!(
                "plane of {nu} × {nv} points exceeds the limit of {MAX_PLANE_POINTS}"
            )));
        }
        Ok(Plane {
            origin,
            u,
            v,
            nu,
            nv,
            normal,
        })
    }

    /// The corner point (i = j = 0).
    #[must_use]
    pub const fn origin(&self) -> DVec3 {
        self.origin
    }

    /// The edge along which `i` runs.
    #[must_use]
    pub const fn u(&self) -> DVec3 {
        self.u
    }

    /// The edge along which `j` runs.
    #[must_use]
    pub const fn v(&self) -> DVec3 {
        self.v
    }

    /// Points along `u`.
    #[must_use]
    pub const fn nu(&self) -> usize {
        self.nu
    }

    /// Points along `v`.
    #[must_use]
    pub const fn nv(&self) -> usize {
        self.nv
    }

    /// The receiving surface's unit normal, `unit(u × v)`.
    #[must_use]
    pub const fn normal(&self) -> DVec3 {
        self.normal
    }

    /// Number of points, `nu · nv`.
    #[must_use]
    pub const fn len(&self) -> usize {
        self.nu * self.nv
    }

    /// Never true: a plane has at least one point.
    #[must_use]
    pub const fn is_empty(&self) -> bool {
        false
    }

    /// Point `(i, j)`: `origin + i/(nu−1)·u + j/(nv−1)·v`.
    #[must_use]
    #[inline]
    pub fn point(&self, i: usize, j: usize) -> DVec3 {
        self.origin + self.u * fraction(i, self.nu) + self.v * fraction(j, self.nv)
    }

    /// All points in layout order (`i` fastest).
    pub fn points(&self) -> impl ExactSizeIterator<Item = DVec3> + '_ {
        (0..self.len()).map(move |k| self.point(k % self.nu, k / self.nu))
    }

    /// The same plane moved by `offset`.
    #[must_use]
    pub fn translated(mut self, offset: DVec3) -> Self {
        self.origin += offset;
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Pose;
    use crate::illuminance::{Luminaire, illuminance_on_plane_into};

    #[test]
    fn plane_layout_and_refusals() {
        let p = Plane::new(
            DVec3::ZERO,
            DVec3::new(2.0, 0.0, 0.0),
            DVec3::new(0.0, 3.0, 0.0),
            3,
            2,
        )
        .unwrap();
        let pts: Vec<DVec3> = p.points().collect();
        assert_eq!(pts[1], DVec3::new(1.0, 0.0, 0.0));
        assert_eq!(pts[3], DVec3::new(0.0, 3.0, 0.0));
        let single = Plane::new(DVec3::ONE, DVec3::X, DVec3::Y, 1, 1).unwrap();
        assert_eq!(single.point(0, 0), DVec3::ONE);
        assert!(Plane::new(DVec3::ZERO, DVec3::X, DVec3::X * 2.0, 2, 2).is_err());
        assert!(Plane::new(DVec3::ZERO, DVec3::X, DVec3::Y, 0, 2).is_err());
        assert!(Plane::new(DVec3::ZERO, DVec3::X, DVec3::Y, MAX_POINTS_PER_AXIS + 1, 1).is_err());
        assert!(Plane::new(DVec3::ZERO, DVec3::X * f64::NAN, DVec3::Y, 2, 2).is_err());
        let mut out = [0.0; 5];
        let lum = [Luminaire::new(|_: DVec3| 1.0, Pose::at(DVec3::Z))];
        assert!(illuminance_on_plane_into(&lum, &p, &mut out).is_err());
    }

    #[test]
    fn axis_range_from_str() {
        assert_eq!(
            "-5:5:11".parse::<AxisRange>().unwrap(),
            AxisRange::new(-5.0, 5.0, 11)
        );
        assert_eq!(
            " 0 : 2.5 : 1 ".parse::<AxisRange>().unwrap(),
            AxisRange::new(0.0, 2.5, 1)
        );
        for bad in [
            "", "1:2", "1:2:3:4", "a:2:3", "0:1:0", "0:1:-2", "nan:1:2", "0:inf:2",
        ] {
            assert!(bad.parse::<AxisRange>().is_err(), "{bad:?}");
        }
    }
}
