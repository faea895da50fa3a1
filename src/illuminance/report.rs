//! The `gonio grid` result: points and statistics in one illuminance unit, as JSON or CSV.

use std::io::{self, Write};

#[cfg(feature = "serde")]
use serde::Serialize;
#[cfg(feature = "serde")]
use serde::ser::{SerializeSeq, SerializeStruct, Serializer};

use super::{IntensityDistribution, Luminaire, Plane, Stats, illuminance_on_plane};
use crate::units::IlluminanceUnit;

/// One point of a horizontal grid result.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GridPoint {
    /// x, metres.
    pub x: f64,
    /// y, metres.
    pub y: f64,
    /// Illuminance in the report's unit.
    pub value: f64,
}

/// The result of `gonio grid`: points on a horizontal plane and statistics,
/// in one illuminance unit.
///
/// Serialises as ARCHITECTURE.md, *Command line*, specifies:
/// `{"points":[{"x","y","lux"}],"stats":{"min","max",
/// "avg","uniformity_u0","uniformity_ud"},"too_close_points"}` with the value
/// key `fc` instead of `lux` in footcandles.
#[derive(Debug, Clone, PartialEq)]
pub struct GridReport {
    /// Unit of the values and of min/max/avg.
    pub unit: IlluminanceUnit,
    /// Points in plane layout (x fastest).
    pub points: Vec<GridPoint>,
    /// Statistics in `unit`.
    pub stats: Stats,
    /// Points where a luminaire was nearer than [`MIN_DISTANCE_METRES`](super::MIN_DISTANCE_METRES).
    pub too_close_points: usize,
}

impl GridReport {
    /// Evaluates `plane` (normally [`Plane::horizontal`]) and converts to `unit`.
    /// Allocates the value and point vectors once each.
    #[must_use]
    pub fn evaluate<D: IntensityDistribution>(
        luminaires: &[Luminaire<D>],
        plane: &Plane,
        unit: IlluminanceUnit,
    ) -> Self {
        let result = illuminance_on_plane(luminaires, plane);
        let points = plane
            .points()
            .zip(&result.lux)
            .map(|(p, &lux)| GridPoint {
                x: p.x,
                y: p.y,
                value: unit.from_lux(lux),
            })
            .collect();
        GridReport {
            unit,
            points,
            stats: result.stats.in_unit(unit),
            too_close_points: result.too_close_points,
        }
    }

    /// Writes CSV: header `x,y,lux` (or `x,y,fc`), one row per point.
    ///
    /// # Errors
    /// Whatever the writer returns.
    pub fn write_csv<W: Write>(&self, mut w: W) -> io::Result<()> {
        writeln!(w, "x,y,{}", self.unit.key())?;
        for p in &self.points {
            writeln!(w, "{},{},{}", p.x, p.y, p.value)?;
        }
        w.flush()
    }
}

#[cfg(feature = "serde")]
struct GridPoints<'a>(&'a [GridPoint], IlluminanceUnit);

#[cfg(feature = "serde")]
impl Serialize for GridPoints<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let mut seq = s.serialize_seq(Some(self.0.len()))?;
        for p in self.0 {
            seq.serialize_element(&KeyedPoint {
                coords: &[("x", p.x), ("y", p.y)],
                key: self.1.key(),
                value: p.value,
            })?;
        }
        seq.end()
    }
}

/// A point serialised with named coordinates and a unit-named value.
#[cfg(feature = "serde")]
pub(crate) struct KeyedPoint<'a> {
    pub(crate) coords: &'a [(&'static str, f64)],
    pub(crate) key: &'static str,
    pub(crate) value: f64,
}

#[cfg(feature = "serde")]
impl Serialize for KeyedPoint<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let mut st = s.serialize_struct("Point", self.coords.len() + 1)?;
        for &(k, v) in self.coords {
            st.serialize_field(k, &v)?;
        }
        st.serialize_field(self.key, &self.value)?;
        st.end()
    }
}

#[cfg(feature = "serde")]
impl Serialize for GridReport {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let mut st = s.serialize_struct("GridReport", 3)?;
        st.serialize_field("points", &GridPoints(&self.points, self.unit))?;
        st.serialize_field("stats", &self.stats)?;
        st.serialize_field("too_close_points", &self.too_close_points)?;
        st.end()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Pose;
    use crate::illuminance::AxisRange;
    use glam::DVec3;
    use std::f64::consts::PI;

    /// Relative tolerance: the conversion is one division.
    const REL_EPS: f64 = 1e-12;

    fn close(got: f64, want: f64, what: &str) {
        crate::test_support::assert_within(got, want, REL_EPS * want.abs().max(1e-12), what);
    }

    fn isotropic(_: DVec3) -> f64 {
        1000.0 / (4.0 * PI)
    }

    fn at(h: f64) -> Pose {
        Pose::at(DVec3::new(0.0, 0.0, h))
    }

    #[test]
    fn footcandles_are_lux_over_10_7639104() {
        let lum = [Luminaire::new(isotropic, at(2.0))];
        let plane = Plane::horizontal(
            AxisRange::new(0.0, 1.0, 2),
            AxisRange::new(0.0, 0.0, 1),
            0.0,
        )
        .unwrap();
        let lx = GridReport::evaluate(&lum, &plane, IlluminanceUnit::Lux);
        let fc = GridReport::evaluate(&lum, &plane, IlluminanceUnit::Footcandle);
        for (a, b) in lx.points.iter().zip(&fc.points) {
            close(b.value, a.value / 10.763_910_4, "fc");
        }
        close(fc.stats.avg, lx.stats.avg / 10.763_910_4, "avg fc");
        close(
            fc.stats.uniformity_u0,
            lx.stats.uniformity_u0,
            "U0 unchanged",
        );
    }

    #[test]
    fn grid_json_and_csv_shape() {
        let lum = [Luminaire::new(isotropic, at(2.0))];
        let plane = Plane::horizontal(
            AxisRange::new(-1.0, 1.0, 2),
            AxisRange::new(0.0, 0.0, 1),
            0.0,
        )
        .unwrap();
        let report = GridReport::evaluate(&lum, &plane, IlluminanceUnit::Footcandle);
        let json = serde_json::to_value(&report).unwrap();
        assert_eq!(json["points"][1]["x"], 1.0);
        assert!(json["points"][0]["fc"].is_f64());
        for key in ["min", "max", "avg", "uniformity_u0", "uniformity_ud"] {
            assert!(json["stats"][key].is_f64(), "{key} in {json}");
        }
        let mut csv = Vec::new();
        report.write_csv(&mut csv).unwrap();
        let csv = String::from_utf8(csv).unwrap();
        assert!(csv.starts_with("x,y,fc\n-1,0,"), "{csv}");
        assert_eq!(csv.lines().count(), 3);
    }
}
