//! Illuminance from posed luminaires at points, along lines and on planes.
//!
//! # Formula
//!
//! For a luminaire at `p` with pose rotation `R`, a receiving point `q` with
//! unit surface normal `n`, `d = q − p`, `r = |d|`, `d̂ = d / r`:
//!
//! ```text
//! E = I(Rᵀ d̂) · max(0, n · (−d̂)) / r² · multiplier · tilt factor
//! ```
//!
//! `I` is the luminaire's intensity (cd) in its own frame, `n · (−d̂)` the cosine
//! of incidence on the *receiving* surface (not the emission angle), the
//! multiplier a light-loss factor and the tilt factor the IES TILT table read at
//! [`Pose::lamp_tilt_deg`]. Contributions of many luminaires add. Under a
//! point source at height h the horizontal illuminance is `I·cos³θ / h²`.
//!
//! ```
//! use std::f64::consts::PI;
//! use glam::DVec3;
//! use gonio::illuminance::illuminance_at;
//! use gonio::geometry::Pose;
//! use gonio::illuminance::Luminaire;
//!
//! // A 1000 lm isotropic source 2 m above the floor: E = Φ/(4π h²) below it.
//! let iso = |_: DVec3| 1000.0 / (4.0 * PI);
//! let lum = [Luminaire::new(iso, Pose::at(DVec3::new(0.0, 0.0, 2.0)))];
//! let e = illuminance_at(&lum, DVec3::ZERO, DVec3::Z);
//! assert!((e.lux - 1000.0 / (16.0 * PI)).abs() < 1e-12);
//! ```
//!
//! # Points too close
//!
//! A luminaire nearer to the point than [`MIN_DISTANCE_METRES`] contributes 0
//! and is counted in [`PointIlluminance::too_close`]; plane evaluations report
//! how many points had at least one such luminaire. No division by a tiny r²
//! happens, so results stay finite for finite intensities.
//!
//! # Distributions
//!
//! Everything is written against [`IntensityDistribution`]; closures
//! `Fn(DVec3) -> f64` implement it (also boxed), and so does `Arc<T>` for any
//! implementor, including `Arc<dyn IntensityDistribution>`. The crate's
//! `Sampler` (being written in parallel) gets a one-line impl when it is
//! merged: `impl IntensityDistribution for Sampler { fn intensity(&self, d: DVec3)
//! -> f64 { Sampler::intensity(self, d) } }`.
//!
//! # Allocation and threads
//!
//! `*_into` functions write into a caller's slice and allocate nothing per
//! point (one small `Vec` of prepared luminaires per call); grid and line
//! evaluation runs on rayon's pool. [`illuminance_on_plane`] and
//! [`GridReport::evaluate`] allocate their result vectors once.
//! [`illuminance_on_plane_into_f32`] is the `f32` path for renderers.

use glam::DVec3;
use multiversion::multiversion;
#[cfg(feature = "parallel")]
use rayon::prelude::*;
#[cfg(feature = "serde")]
use serde::Serialize;
#[cfg(not(feature = "parallel"))]
use serial::SerialChunks as _;

use crate::error::{Error, Result};
use crate::model::TiltTable;
use crate::sample::IntensityDistribution;

#[cfg(feature = "scene")]
mod observer;
mod plane;
mod pose;
mod report;
#[cfg(feature = "scene")]
mod road;
#[cfg(feature = "scene")]
mod scene;
mod stats;
#[cfg(feature = "scene")]
mod toml_doc;

use crate::geometry::Pose;
use plane::fraction;
pub use plane::{AxisRange, MAX_PLANE_POINTS, MAX_POINTS_PER_AXIS, MIN_PLANE_AREA_M2, Plane};
#[cfg(feature = "scene")]
pub(crate) use report::KeyedPoint;
pub use report::{GridPoint, GridReport};
// Road grids (EN 13201-3): every public item of road.rs, constants included.
#[cfg(feature = "scene")]
pub use observer::{SceneObserverUgr, observer_ugrs};
#[cfg(feature = "scene")]
pub use road::*;
#[cfg(feature = "scene")]
pub use scene::{
    LuminaireSpec, MAX_SCENE_LUMINAIRES, MAX_SCENE_MULTIPLIER, MAX_SCENE_OBSERVERS,
    MAX_SCENE_PLANES, MAX_SCENE_POINTS, ObserverSpec, PlaneResult, PlaneSpec, RoomSpec, Scene,
    ScenePoint, SceneReport, SceneSpec,
};
pub use stats::Stats;

/// A luminaire nearer than this (metres) to a receiving point contributes
/// nothing there and is counted as too close: 1 mm.
pub const MIN_DISTANCE_METRES: f64 = 1e-3;

/// Points per parallel work item for line and point-list evaluation.
const CHUNK_POINTS: usize = 1024;

/// A distribution placed in the world, with its light-loss factor and lamp TILT table.
///
/// Generic over the distribution so the per-point lookup inlines in grid
/// loops (a closure or `Sampler` directly); a scene that shares one table
/// between many luminaires uses `D = Arc<Sampler>`, and a renderer that mixes
/// kinds uses `D = Arc<dyn IntensityDistribution>` — both implement the trait.
#[derive(Debug, Clone)]
pub struct Luminaire<D> {
    /// Intensity in the luminaire frame.
    pub distribution: D,
    /// Where it is and which way it points.
    pub pose: Pose,
    /// Light-loss factor multiplying every contribution (1 by default).
    pub multiplier: f64,
    /// Lamp tilt factors (IES `TILT=`), read at [`Pose::lamp_tilt_deg`]; none by default.
    pub tilt: Option<TiltTable>,
}

impl<D: IntensityDistribution> Luminaire<D> {
    /// A luminaire with multiplier 1 and no TILT table.
    #[must_use]
    pub const fn new(distribution: D, pose: Pose) -> Self {
        Luminaire {
            distribution,
            pose,
            multiplier: 1.0,
            tilt: None,
        }
    }

    /// Sets the light-loss factor.
    #[must_use]
    pub fn with_multiplier(mut self, multiplier: f64) -> Self {
        self.multiplier = multiplier;
        self
    }

    /// Sets the lamp TILT table.
    #[must_use]
    pub fn with_tilt(mut self, tilt: Option<TiltTable>) -> Self {
        self.tilt = tilt;
        self
    }

    /// The TILT factor for the current pose: `table.factor_at(pose.lamp_tilt_deg(geometry))`,
    /// 1 without a table.
    #[must_use]
    pub fn tilt_factor(&self) -> f64 {
        self.tilt
            .as_ref()
            .map_or(1.0, |t| t.factor_at(self.pose.lamp_tilt_deg(t.geometry)))
    }

    /// Illuminance from this luminaire alone at `point` on a surface with
    /// normal `normal` (normalised here; a zero normal receives nothing).
    #[must_use]
    pub fn illuminance(&self, point: DVec3, normal: DVec3) -> PointIlluminance {
        illuminance_at(std::slice::from_ref(self), point, normal)
    }

    fn prepared(&self) -> Prepared<'_, D> {
        Prepared {
            distribution: &self.distribution,
            pose: self.pose,
            scale: self.multiplier * self.tilt_factor(),
        }
    }
}

/// Illuminance at one point.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(Serialize))]
pub struct PointIlluminance {
    /// Illuminance, lux.
    pub lux: f64,
    /// Luminaires nearer than [`MIN_DISTANCE_METRES`], left out of `lux`.
    pub too_close: u32,
}

/// A luminaire reduced to what the inner loop needs.
struct Prepared<'a, D> {
    distribution: &'a D,
    pose: Pose,
    /// multiplier × tilt factor.
    scale: f64,
}

impl<D: IntensityDistribution> Prepared<'_, D> {
    /// One luminaire's term of `E`, or `None` when too close.
    #[inline]
    fn contribution(&self, point: DVec3, normal: DVec3) -> Option<f64> {
        let d = point - self.pose.position();
        let r2 = d.length_squared();
        if r2.is_nan() || r2 < MIN_DISTANCE_METRES * MIN_DISTANCE_METRES {
            return None;
        }
        let facing = -normal.dot(d);
        if facing.is_nan() || facing <= 0.0 {
            return Some(0.0);
        }
        let inv_r = r2.sqrt().recip();
        let local = self.pose.to_local(d * inv_r);
        let i = self.distribution.intensity(local);
        if !i.is_finite() || i <= 0.0 {
            return Some(0.0);
        }
        // cos(incidence) / r² = (facing / r) / r²: one division per term.
        Some(i * facing * (inv_r * inv_r * inv_r) * self.scale)
    }
}

/// Points per batch of [`sum_chunk`]: the local directions and weights of
/// one luminaire for this many points live on the stack (about 14 KiB).
const BATCH_POINTS: usize = 256;

/// The illuminance at every point `point(k)`, k < `out.len()`, written to
/// `out`, one luminaire at a time through its batch lookup
/// ([`IntensityDistribution::intensity_into`]). The same terms, summed in the
/// same order, as [`illuminance_at`], so the same values. Returns the number of points with
/// a luminaire too close.
#[multiversion(targets("x86_64+avx2"))]
fn sum_chunk<D: IntensityDistribution>(
    prepared: &[Prepared<'_, D>],
    point: impl Fn(usize) -> DVec3,
    normal: DVec3,
    out: &mut [f64],
) -> usize {
    let mut close = 0;
    // The local directions, coordinate by coordinate.
    let mut lx = [0.0; BATCH_POINTS];
    let mut ly = [0.0; BATCH_POINTS];
    let mut lz = [0.0; BATCH_POINTS];
    let mut intensity = [0.0; BATCH_POINTS];
    let mut facing = [0.0; BATCH_POINTS];
    let mut inv_r3 = [0.0; BATCH_POINTS];
    let mut too_close = [false; BATCH_POINTS];
    for (c, out) in out.chunks_mut(BATCH_POINTS).enumerate() {
        let n = out.len();
        let start = c * BATCH_POINTS;
        out.fill(0.0);
        too_close[..n].fill(false);
        for p in prepared {
            let origin = p.pose.position();
            // Straight-line code with selects (no branch), so that the
            // points run side by side in vector registers: every value is
            // computed, and for points too close or not facing the facing
            // and weight are zero (so their term is dropped below) and the
            // direction is the nadir (a unit vector keeps the sampler's
            // block of directions on its vector path).
            for k in 0..n {
                let d = point(start + k) - origin;
                let r2 = d.length_squared();
                // NaN counts as too close (`|`, not `||`: no branch).
                let near = r2.is_nan() | (r2 < MIN_DISTANCE_METRES * MIN_DISTANCE_METRES);
                let f = -normal.dot(d);
                // A NaN facing is not facing.
                let lit = !near & (f > 0.0);
                let inv_r = r2.sqrt().recip();
                let dir = p.pose.to_local(d * inv_r);
                too_close[k] |= near;
                lx[k] = if lit { dir.x } else { 0.0 };
                ly[k] = if lit { dir.y } else { 0.0 };
                lz[k] = if lit { dir.z } else { -1.0 };
                facing[k] = if lit { f } else { 0.0 };
                inv_r3[k] = if lit { inv_r * inv_r * inv_r } else { 0.0 };
            }
            p.distribution
                .intensity_into_soa(&lx[..n], &ly[..n], &lz[..n], &mut intensity[..n]);
            for k in 0..n {
                let i = intensity[k];
                let term = i * facing[k] * inv_r3[k] * p.scale;
                // Adding 0 leaves the sum (never −0) as it is.
                out[k] += if i.is_finite() & (i > 0.0) & (facing[k] > 0.0) {
                    term
                } else {
                    0.0
                };
            }
        }
        close += too_close[..n].iter().filter(|&&t| t).count();
    }
    close
}

fn prepare<D: IntensityDistribution>(luminaires: &[Luminaire<D>]) -> Vec<Prepared<'_, D>> {
    luminaires.iter().map(Luminaire::prepared).collect()
}

fn unit_normal(normal: DVec3) -> DVec3 {
    normal.try_normalize().unwrap_or(DVec3::ZERO)
}

/// Illuminance at `point` (metres) on a surface with normal `normal` from all
/// `luminaires` (their contributions add). The normal is normalised; a zero
/// or non-finite normal receives nothing. Allocates nothing.
#[must_use]
pub fn illuminance_at<D: IntensityDistribution>(
    luminaires: &[Luminaire<D>],
    point: DVec3,
    normal: DVec3,
) -> PointIlluminance {
    let normal = unit_normal(normal);
    let mut out = PointIlluminance::default();
    for l in luminaires {
        match l.prepared().contribution(point, normal) {
            Some(e) => out.lux += e,
            None => out.too_close += 1,
        }
    }
    out
}

/// Illuminance (lux) at each of `points`, all with the same surface normal,
/// written to `out`; in parallel. Returns how many points had a luminaire
/// nearer than [`MIN_DISTANCE_METRES`].
///
/// # Errors
/// [`Error::Argument`] when `out` and `points` differ in length.
pub fn illuminance_at_points_into<D: IntensityDistribution>(
    luminaires: &[Luminaire<D>],
    points: &[DVec3],
    normal: DVec3,
    out: &mut [f64],
) -> Result<usize> {
    check_len(out.len(), points.len())?;
    let normal = unit_normal(normal);
    let prepared = prepare(luminaires);
    let too_close = out
        .par_chunks_mut(CHUNK_POINTS)
        .zip(points.par_chunks(CHUNK_POINTS))
        .map(|(o, p)| sum_chunk(&prepared, |k| p[k], normal, o))
        .sum();
    Ok(too_close)
}

/// `n` evenly spaced points from `a` to `b` inclusive: `a + k/(n−1)·(b − a)`,
/// just `a` when `n = 1`, none when `n = 0`.
pub fn line(a: DVec3, b: DVec3, n: usize) -> impl ExactSizeIterator<Item = DVec3> + Clone {
    (0..n).map(move |k| a + (b - a) * fraction(k, n))
}

/// Illuminance along [`line()`]`(a, b, out.len())` with surface normal `normal`,
/// written to `out`; in parallel. Returns the number of too-close points.
pub fn illuminance_along_line_into<D: IntensityDistribution>(
    luminaires: &[Luminaire<D>],
    a: DVec3,
    b: DVec3,
    normal: DVec3,
    out: &mut [f64],
) -> usize {
    let normal = unit_normal(normal);
    let prepared = prepare(luminaires);
    let n = out.len();
    out.par_chunks_mut(CHUNK_POINTS)
        .enumerate()
        .map(|(c, o)| {
            let point = |k: usize| a + (b - a) * fraction(c * CHUNK_POINTS + k, n);
            sum_chunk(&prepared, point, normal, o)
        })
        .sum()
}

fn check_len(got: usize, want: usize) -> Result<()> {
    if got == want {
        Ok(())
    } else {
        Err(Error::Argument(format!(
            "output slice holds {got} values, expected {want}"
        )))
    }
}

/// Illuminance on every point of `plane` (lux, layout of [`Plane`]) into `out`;
/// rows in parallel, no allocation per point. Returns the number of points
/// with a luminaire nearer than [`MIN_DISTANCE_METRES`].
///
/// # Errors
/// [`Error::Argument`] when `out.len() != plane.len()`.
pub fn illuminance_on_plane_into<D: IntensityDistribution>(
    luminaires: &[Luminaire<D>],
    plane: &Plane,
    out: &mut [f64],
) -> Result<usize> {
    plane_into(luminaires, plane, out, |lux| lux)
}

/// As [`illuminance_on_plane_into`], writing `f32` for renderers and GPU
/// upload; the sum is still formed in `f64` and rounded once per point.
///
/// # Errors
/// [`Error::Argument`] when `out.len() != plane.len()`.
pub fn illuminance_on_plane_into_f32<D: IntensityDistribution>(
    luminaires: &[Luminaire<D>],
    plane: &Plane,
    out: &mut [f32],
) -> Result<usize> {
    plane_into(luminaires, plane, out, |lux| lux as f32)
}

fn plane_into<D, T, F>(
    luminaires: &[Luminaire<D>],
    plane: &Plane,
    out: &mut [T],
    store: F,
) -> Result<usize>
where
    D: IntensityDistribution,
    T: Send,
    F: Fn(f64) -> T + Sync,
    T: Copy,
{
    check_len(out.len(), plane.len())?;
    let prepared = prepare(luminaires);
    let normal = plane.normal();
    let du = plane.u() * fraction(1, plane.nu());
    let too_close = out
        .par_chunks_mut(plane.nu())
        .enumerate()
        .map(|(j, row)| {
            let row_start = plane.origin() + plane.v() * fraction(j, plane.nv());
            // i as f64 · du, du = u/(nu−1): the same point as Plane::point
            // up to one rounding, without a division per point.
            let point = |i: usize| row_start + du * i as f64;
            let mut lux = [0.0; BATCH_POINTS];
            let mut close = 0;
            for (c, row) in row.chunks_mut(BATCH_POINTS).enumerate() {
                let lux = &mut lux[..row.len()];
                let start = c * BATCH_POINTS;
                close += sum_chunk(&prepared, |i| point(start + i), normal, lux);
                for (o, &e) in row.iter_mut().zip(lux.iter()) {
                    *o = store(e);
                }
            }
            close
        })
        .sum();
    Ok(too_close)
}

/// Illuminance values on a plane, in lux, with their statistics.
#[derive(Debug, Clone, PartialEq)]
pub struct PlaneIlluminance {
    /// Lux in the layout of [`Plane`] (index `j·nu + i`).
    pub lux: Vec<f64>,
    /// Statistics of `lux`.
    pub stats: Stats,
    /// Points where a luminaire was nearer than [`MIN_DISTANCE_METRES`].
    pub too_close_points: usize,
}

/// [`illuminance_on_plane_into`] into a new vector (allocated once) plus statistics.
#[must_use]
pub fn illuminance_on_plane<D: IntensityDistribution>(
    luminaires: &[Luminaire<D>],
    plane: &Plane,
) -> PlaneIlluminance {
    let mut lux = vec![0.0; plane.len()];
    // The length matches by construction.
    let too_close_points = illuminance_on_plane_into(luminaires, plane, &mut lux).unwrap_or(0);
    let stats = Stats::of(&lux);
    PlaneIlluminance {
        lux,
        stats,
        too_close_points,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::TiltGeometry;
    use std::f64::consts::PI;

    /// Relative tolerance against closed forms: the only error is rounding.
    const REL_EPS: f64 = 1e-10;

    fn close(got: f64, want: f64, what: &str) {
        crate::test_support::assert_within(got, want, REL_EPS * want.abs().max(1e-12), what);
    }

    const FLUX: f64 = 1000.0;

    fn isotropic(dir: DVec3) -> f64 {
        let _ = dir;
        FLUX / (4.0 * PI)
    }

    /// Warn spot: I = Φ(s+1)/(2π)·cosˢγ below the horizon, cosγ = −dir.z.
    fn warn(s: f64) -> impl Fn(DVec3) -> f64 + Send + Sync + Copy {
        move |dir: DVec3| {
            let c = -dir.z;
            if c > 0.0 {
                FLUX * (s + 1.0) / (2.0 * PI) * c.powf(s)
            } else {
                0.0
            }
        }
    }

    /// Asymmetric: twice as bright toward C0 as toward C180.
    fn asymmetric(dir: DVec3) -> f64 {
        100.0 * (1.0 + dir.x.max(0.0))
    }

    fn at(h: f64) -> Pose {
        Pose::at(DVec3::new(0.0, 0.0, h))
    }

    #[test]
    fn isotropic_on_horizontal_plane_is_cos_cubed() {
        let h = 2.5;
        let lum = [Luminaire::new(isotropic, at(h))];
        let plane = Plane::horizontal(
            AxisRange::new(-4.0, 4.0, 9),
            AxisRange::new(-3.0, 3.0, 7),
            0.0,
        )
        .unwrap();
        let res = illuminance_on_plane(&lum, &plane);
        for (p, &e) in plane.points().zip(&res.lux) {
            let r2 = p.x * p.x + p.y * p.y + h * h;
            let cos = h / r2.sqrt();
            close(
                e,
                FLUX * cos.powi(3) / (4.0 * PI * h * h),
                &format!("E at {p}"),
            );
        }
        assert_eq!(res.too_close_points, 0);
    }

    #[test]
    fn warn_spot_on_horizontal_plane() {
        let (h, s) = (3.0, 10.0);
        let lum = [Luminaire::new(warn(s), at(h))];
        for x in [0.0, 0.5, 1.0, 2.0, 4.0] {
            let p = DVec3::new(x, 0.3 * x, 0.0);
            let r2 = p.length_squared() + h * h;
            let cos = h / r2.sqrt();
            let want = FLUX * (s + 1.0) / (2.0 * PI) * cos.powf(s) * cos / r2;
            close(
                illuminance_at(&lum, p, DVec3::Z).lux,
                want,
                &format!("x = {x}"),
            );
        }
    }

    #[test]
    fn vertical_plane_facing_the_source() {
        // Wall at x = 2 facing −x (toward the source at the origin).
        let lum = [Luminaire::new(isotropic, Pose::IDENTITY)];
        let plane = Plane::new(
            DVec3::new(2.0, -1.0, -1.0),
            DVec3::new(0.0, 0.0, 2.0),
            DVec3::new(0.0, 2.0, 0.0),
            3,
            3,
        )
        .unwrap();
        assert!(
            (plane.normal() - DVec3::new(-1.0, 0.0, 0.0)).length() < 1e-15,
            "{}",
            plane.normal()
        );
        let res = illuminance_on_plane(&lum, &plane);
        for (p, &e) in plane.points().zip(&res.lux) {
            let r2 = p.length_squared();
            let cos = 2.0 / r2.sqrt();
            close(e, FLUX / (4.0 * PI) * cos / r2, &format!("wall at {p}"));
        }
        // The back of the wall receives nothing.
        let back = illuminance_at(&lum, DVec3::new(2.0, 0.0, 0.0), DVec3::X);
        assert_eq!(back.lux, 0.0);
    }

    #[test]
    fn tilted_plane_follows_the_cosine_law() {
        let lum = [Luminaire::new(isotropic, at(2.0))];
        let e0 = illuminance_at(&lum, DVec3::ZERO, DVec3::Z).lux;
        for deg in [10.0f64, 30.0, 60.0, 89.0] {
            let a = deg.to_radians();
            let n = DVec3::new(a.sin(), 0.0, a.cos());
            close(
                illuminance_at(&lum, DVec3::ZERO, n).lux,
                e0 * a.cos(),
                &format!("{deg}°"),
            );
        }
    }

    #[test]
    fn inverse_square_along_a_line() {
        // Points straight below, normal facing the source: E = I / r².
        let lum = [Luminaire::new(isotropic, at(10.0))];
        let (a, b) = (DVec3::new(0.0, 0.0, 9.0), DVec3::new(0.0, 0.0, 1.0));
        let mut out = [0.0; 9];
        assert_eq!(
            illuminance_along_line_into(&lum, a, b, DVec3::Z, &mut out),
            0
        );
        for (p, &e) in line(a, b, 9).zip(&out) {
            let r = 10.0 - p.z;
            close(e, FLUX / (4.0 * PI) / (r * r), &format!("r = {r}"));
        }
        close(out[0] / out[8], 81.0, "E(1 m)/E(9 m)");
    }

    #[test]
    fn two_luminaires_add() {
        let one = Luminaire::new(isotropic, Pose::at(DVec3::new(-1.0, 0.0, 2.0)));
        let two = Luminaire::new(isotropic, Pose::at(DVec3::new(1.5, 0.5, 3.0)));
        let p = DVec3::new(0.2, 0.1, 0.0);
        let sum = one.illuminance(p, DVec3::Z).lux + two.illuminance(p, DVec3::Z).lux;
        close(illuminance_at(&[one, two], p, DVec3::Z).lux, sum, "sum");
    }

    #[test]
    fn rotation_turns_c0_from_plus_x_to_plus_y() {
        let h = 2.0;
        let plain = [Luminaire::new(asymmetric, at(h))];
        let turned = [Luminaire::new(
            asymmetric,
            Pose::new(DVec3::new(0.0, 0.0, h), 90.0, 0.0),
        )];
        let px = DVec3::new(2.0, 0.0, 0.0);
        let py = DVec3::new(0.0, 2.0, 0.0);
        fn e<D: IntensityDistribution>(l: &[Luminaire<D>], p: DVec3) -> f64 {
            illuminance_at(l, p, DVec3::Z).lux
        }
        // Unrotated: +x side brighter than +y side.
        assert!(e(&plain, px) > 1.5 * e(&plain, py));
        // Rotated 90°: the bright side is now +y, and exactly the old +x value.
        close(e(&turned, py), e(&plain, px), "rotated +y vs plain +x");
        close(e(&turned, px), e(&plain, py), "rotated +x vs plain +y");
    }

    #[test]
    fn tilt_toward_plus_x_moves_the_peak_toward_plus_x() {
        let h = 3.0;
        let tilt = 30.0f64;
        let lum = [Luminaire::new(
            warn(20.0),
            Pose::new(DVec3::new(0.0, 0.0, h), 0.0, tilt),
        )];
        let line_pts: Vec<DVec3> =
            line(DVec3::new(-5.0, 0.0, 0.0), DVec3::new(5.0, 0.0, 0.0), 201).collect();
        let mut out = vec![0.0; line_pts.len()];
        illuminance_at_points_into(&lum, &line_pts, DVec3::Z, &mut out).unwrap();
        let (k, _) =
            out.iter().enumerate().fold(
                (0, f64::MIN),
                |best, (k, &e)| if e > best.1 { (k, e) } else { best },
            );
        let x_peak = line_pts[k].x;
        // The beam axis hits x = h·tan 30° = 1.73 m; the cos/r² factor pulls the
        // illuminance peak a little back toward the nadir, so it lies in (0, 1.74).
        assert!(
            x_peak > 0.5 && x_peak < h * tilt.to_radians().tan() + 0.01,
            "peak at {x_peak}"
        );
        let mirror = 200 - k;
        assert!(
            out[k] > 2.0 * out[mirror],
            "peak {} vs mirror {}",
            out[k],
            out[mirror]
        );
    }

    #[test]
    fn multiplier_scales_linearly() {
        let p = DVec3::new(0.7, -0.2, 0.0);
        let base = Luminaire::new(warn(5.0), at(2.0));
        let e1 = base.illuminance(p, DVec3::Z).lux;
        let e2 = base
            .clone()
            .with_multiplier(0.8)
            .illuminance(p, DVec3::Z)
            .lux;
        close(e2, 0.8 * e1, "0.8 × E");
    }

    #[test]
    fn tilt_table_factor_is_applied_at_the_luminaire_tilt() {
        let table = TiltTable {
            geometry: TiltGeometry::Vertical,
            angles_deg: vec![0.0, 30.0, 90.0],
            factors: vec![1.0, 0.5, 0.2],
        };
        let pose = Pose::new(DVec3::new(0.0, 0.0, 3.0), 15.0, 30.0);
        let plain = Luminaire::new(warn(4.0), pose);
        let tilted = plain.clone().with_tilt(Some(table));
        close(tilted.tilt_factor(), 0.5, "factor at 30°");
        let p = DVec3::new(1.0, 0.5, 0.0);
        close(
            tilted.illuminance(p, DVec3::Z).lux,
            0.5 * plain.illuminance(p, DVec3::Z).lux,
            "E halved",
        );
    }

    #[test]
    fn tilt_factor_follows_the_geometry() {
        let table = |geometry| TiltTable {
            geometry,
            angles_deg: vec![0.0, 90.0, 180.0],
            factors: vec![1.0, 0.1, 1.0],
        };
        // 45° of tilt: factor 1 − 0.9·45/90 = 0.55 for every geometry at |τ| ≤ 90°.
        let pose = Pose::new(DVec3::new(0.0, 0.0, 3.0), 30.0, 45.0);
        for g in [
            TiltGeometry::Vertical,
            TiltGeometry::HorizontalParallel,
            TiltGeometry::HorizontalPerpendicular,
        ] {
            let l = Luminaire::new(isotropic, pose).with_tilt(Some(table(g)));
            close(l.tilt_factor(), 0.55, &format!("{g:?}"));
        }
        // Upside down (τ = 180°): a vertical lamp is base-up instead of base-down
        // (factor 1 again), a horizontal lamp that tilts is back to horizontal (0°, factor 1).
        let flipped = Pose::new(DVec3::ZERO, 0.0, 180.0);
        let l = Luminaire::new(isotropic, flipped).with_tilt(Some(table(TiltGeometry::Vertical)));
        close(l.tilt_factor(), 1.0, "vertical, flipped");
        let l = Luminaire::new(isotropic, flipped)
            .with_tilt(Some(table(TiltGeometry::HorizontalPerpendicular)));
        close(l.tilt_factor(), 1.0, "perpendicular, flipped");
        let l = Luminaire::new(isotropic, Pose::new(DVec3::ZERO, 0.0, 90.0))
            .with_tilt(Some(table(TiltGeometry::HorizontalPerpendicular)));
        close(l.tilt_factor(), 0.1, "perpendicular, 90°");
    }

    #[test]
    fn f32_output_matches_f64() {
        let lum = [Luminaire::new(
            warn(8.0),
            Pose::new(DVec3::new(0.2, 0.1, 2.5), 20.0, 15.0),
        )];
        let plane = Plane::horizontal(
            AxisRange::new(-3.0, 3.0, 31),
            AxisRange::new(-2.0, 2.0, 21),
            0.0,
        )
        .unwrap();
        let (mut a, mut b) = (vec![0.0f64; plane.len()], vec![0.0f32; plane.len()]);
        illuminance_on_plane_into(&lum, &plane, &mut a).unwrap();
        illuminance_on_plane_into_f32(&lum, &plane, &mut b).unwrap();
        // One rounding to f32: relative error ≤ 2⁻²⁴ ≈ 6e-8.
        for (x, y) in a.iter().zip(&b) {
            let d = (x - f64::from(*y)).abs();
            assert!(
                d <= 6e-8 * x.abs(),
                "{x} vs {y}: difference {d}, eps 6e-8 rel"
            );
        }
    }

    #[test]
    fn too_close_is_flagged_not_infinite() {
        let lum = [
            Luminaire::new(isotropic, at(1.0)),
            Luminaire::new(isotropic, at(3.0)),
        ];
        let e = illuminance_at(&lum, DVec3::new(0.0, 0.0, 1.0 - 1e-4), DVec3::Z);
        assert_eq!(e.too_close, 1);
        // Only the far luminaire counts: 2 m − 0.1 mm away, facing it.
        let r: f64 = 2.0 + 1e-4;
        close(e.lux, FLUX / (4.0 * PI) / (r * r), "far luminaire only");
        let exact = illuminance_at(&lum, DVec3::new(0.0, 0.0, 1.0), DVec3::Z);
        assert_eq!(exact.too_close, 1);
        assert!(exact.lux.is_finite());
    }

    mod props {
        use super::*;
        use proptest::prelude::*;

        fn v3(r: f64) -> impl Strategy<Value = DVec3> {
            (-r..r, -r..r, -r..r).prop_map(|(x, y, z)| DVec3::new(x, y, z))
        }

        proptest! {
            #[test]
            fn illuminance_is_non_negative_and_finite(
                pos in v3(10.0), rot in -360.0..360.0f64, tilt in -180.0..180.0f64,
                point in v3(10.0), normal in v3(1.0),
            ) {
                let lum = [Luminaire::new(asymmetric, Pose::new(pos, rot, tilt))];
                let e = illuminance_at(&lum, point, normal);
                prop_assert!(e.lux >= 0.0 && e.lux.is_finite(), "{e:?}");
            }

            #[test]
            fn finite_at_tiny_distances(offset in v3(2e-3), normal in v3(1.0)) {
                let lum = [Luminaire::new(warn(3.0), at(1.0))];
                let e = illuminance_at(&lum, DVec3::new(0.0, 0.0, 1.0) + offset, normal);
                prop_assert!(e.lux.is_finite() && e.lux >= 0.0, "{e:?}");
                prop_assert_eq!(e.too_close == 1, offset.length() < MIN_DISTANCE_METRES);
            }

            /// The batched point lists (luminaire by luminaire through the
            /// sampler's batch lookup, points in vector lanes) give what
            /// [`illuminance_at`] gives point by point, with the same
            /// too-close count and the same unlit points: points behind the
            /// surface, beside a luminaire and on every side of a turned and
            /// tilted table. The geometry is the same arithmetic; the batch
            /// lookup's angles agree with the scalar ones to a few ulp, so
            /// the sums agree to 10⁻⁹ (the profile never falls below 50 cd,
            /// so no term's relative error can exceed 10⁻⁹).
            #[test]
            fn batched_points_equal_point_by_point(
                poses in prop::collection::vec((v3(3.0), -360.0..360.0f64, -180.0..180.0f64), 1..4),
                points in prop::collection::vec(v3(4.0), 1..300),
                normal in v3(1.0), near in 0usize..4,
            ) {
                let layout = crate::synth::Layout::uniform(
                    7.5, crate::synth::HorizontalRange::FullOpen, 15.0,
                ).unwrap();
                let p = crate::synth::from_fn(&layout, |c, g| {
                    100.0 + 50.0 * c.to_radians().cos() + g
                }).unwrap();
                let sampler = std::sync::Arc::new(crate::Sampler::new(&p));
                let lum: Vec<_> = poses
                    .iter()
                    .map(|&(pos, rot, tilt)| Luminaire::new(sampler.clone(), Pose::new(pos, rot, tilt)))
                    .collect();
                // Some points within a millimetre of the first luminaire.
                let mut points = points;
                for k in 0..near.min(points.len()) {
                    points[k] = lum[0].pose.position() + DVec3::splat(1e-4 * k as f64);
                }
                let mut out = vec![0.0; points.len()];
                let close = illuminance_at_points_into(&lum, &points, normal, &mut out).unwrap();
                let mut want_close = 0;
                for (k, &q) in points.iter().enumerate() {
                    let e = illuminance_at(&lum, q, normal);
                    want_close += usize::from(e.too_close > 0);
                    prop_assert!(
                        (out[k] - e.lux).abs() <= 1e-9 * e.lux,
                        "point {} at {}: {} vs {}", k, q, out[k], e.lux
                    );
                    prop_assert_eq!(out[k] == 0.0, e.lux == 0.0, "unlit point {} at {}", k, q);
                }
                prop_assert_eq!(close, want_close);
            }

            #[test]
            fn moving_scene_together_changes_nothing(
                shift in v3(20.0), turn in -180.0..180.0f64, tilt in -60.0..60.0f64,
                x in -3.0..3.0f64, y in -3.0..3.0f64,
            ) {
                let pose = Pose::new(DVec3::new(0.3, -0.2, 2.5), 10.0, tilt);
                let plane = Plane::new(DVec3::new(x, y, 0.0), DVec3::new(2.0, 0.5, 0.0), DVec3::new(-0.5, 1.0, 0.3), 3, 3).unwrap();
                let base = illuminance_on_plane(&[Luminaire::new(warn(6.0), pose)], &plane);
                // Same translation.
                let moved = illuminance_on_plane(
                    &[Luminaire::new(warn(6.0), pose.translated(shift))],
                    &plane.translated(shift),
                );
                // Same rotation about the vertical (the closure is symmetric about
                // its own axis, so this is the only thing the pose change does).
                let q = glam::DMat3::from_rotation_z(turn.to_radians());
                let turned_plane = Plane::new(q * plane.origin(), q * plane.u(), q * plane.v(), 3, 3).unwrap();
                let turned = illuminance_on_plane(&[Luminaire::new(warn(6.0), pose.rotated(q))], &turned_plane);
                for k in 0..plane.len() {
                    let (a, b, c) = (base.lux[k], moved.lux[k], turned.lux[k]);
                    let eps = 1e-9 * a.max(1.0);
                    prop_assert!((a - b).abs() <= eps, "translated: {a} vs {b}, eps {eps}");
                    prop_assert!((a - c).abs() <= eps, "rotated: {a} vs {c}, eps {eps}");
                }
            }
        }
    }
}

/// Without the `parallel` feature the same chunked loops run on the calling
/// thread: `par_chunks` and `par_chunks_mut` become the slice's own chunk
/// iterators, so the code above reads the same either way.
#[cfg(not(feature = "parallel"))]
mod serial {
    pub(super) trait SerialChunks<T> {
        fn par_chunks(&self, n: usize) -> std::slice::Chunks<'_, T>;
        fn par_chunks_mut(&mut self, n: usize) -> std::slice::ChunksMut<'_, T>;
    }

    impl<T> SerialChunks<T> for [T] {
        fn par_chunks(&self, n: usize) -> std::slice::Chunks<'_, T> {
            self.chunks(n)
        }
        fn par_chunks_mut(&mut self, n: usize) -> std::slice::ChunksMut<'_, T> {
            self.chunks_mut(n)
        }
    }
}
