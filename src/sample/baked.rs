//! A baked intensity table for renderers: one division per lookup, no
//! trigonometry.
//!
//! [`Sampler`] evaluates the file's own interpolant exactly, which costs two
//! arctangents per call. A renderer that evaluates a light millions of times
//! per frame can instead bake it once into an octahedral grid and look it up
//! with a division and a bilinear blend. The octahedral map (not the
//! equal-area one of [`crate::sample::envmap`]) sends a unit direction d to
//!
//! p = (dₓ, d_y) / (|dₓ| + |d_y| + |d_z|) for d_z ≥ 0 (upper hemisphere),
//! p = ((1 − |p_y|)·sign pₓ, (1 − |pₓ|)·sign p_y) for d_z < 0 (folded),
//!
//! a point of the square [−1, 1]²: the zenith is the centre, the nadir the
//! four corners, the horizon the inner diamond. The grid stores the sampler's
//! value at the (N + 1)² vertices of that square; both sides of every fold
//! edge are the same direction, so the bilinear blend is continuous over the
//! whole sphere.
//!
//! The price is resampling: between vertices the baked value is a blend in
//! octahedral coordinates, not in (C, γ). The error is bounded by how much
//! the distribution varies within one cell; [`BakedSampler::max_error`]
//! measures it against the exact sampler. With N = 512 a cell spans at most
//! about 0.7°, well below the angular step of photometric files.

use glam::{DVec3, Vec3};

use crate::error::{Error, Result};
use crate::sample::Sampler;

/// The default grid size N (the table holds 2·N·(N + 1) f32, 2 MiB: each
/// vertex value twice, see [`BakedSampler`]).
pub const DEFAULT_BAKED_SIZE: usize = 512;

/// Largest accepted grid size N (a 512 MiB table).
pub const MAX_BAKED_SIZE: usize = 8192;

/// An octahedral table of intensity (candela, f32) baked from a [`Sampler`].
#[derive(Debug, Clone, PartialEq)]
pub struct BakedSampler {
    pub(super) n: usize,
    pub(super) half_n: f32,
    /// The vertex values in row pairs: for each cell row j < n (v outer) and
    /// each vertex i ≤ n (u fastest), the value at (i, j) then the value at
    /// (i, j + 1), so that a cell's four corners are four adjacent floats
    /// (one cache line for seven cells in eight, against two lines for a
    /// row-by-row table). `2·n·(n + 1)` values.
    pub(super) values: Vec<f32>,
}

/// Octahedral coordinates in [−1, 1]² of a direction of any length; `None`
/// for a zero or non-finite vector.
#[inline(always)]
fn octahedral(d: Vec3) -> Option<(f32, f32)> {
    let l1 = d.x.abs() + d.y.abs() + d.z.abs();
    if !(l1 > 0.0 && l1.is_finite()) {
        return None;
    }
    let inv = 1.0 / l1;
    let (px, py) = (d.x * inv, d.y * inv);
    // Both halves, then a select: random directions would mispredict a branch.
    let (fx, fy) = ((1.0 - py.abs()).copysign(px), (1.0 - px.abs()).copysign(py));
    let upper = d.z >= 0.0;
    Some((if upper { px } else { fx }, if upper { py } else { fy }))
}

/// [`octahedral`] without the early return, for the lanes of a batch block:
/// (u, v, whether the direction is valid); u and v are unspecified (but no
/// panic) when it is not. The same operations, so the same bits.
#[inline(always)]
pub(super) fn octahedral_lanes(x: f32, y: f32, z: f32) -> (f32, f32, bool) {
    let l1 = x.abs() + y.abs() + z.abs();
    let ok = l1 > 0.0 && l1.is_finite();
    let inv = 1.0 / l1;
    let (px, py) = (x * inv, y * inv);
    let (fx, fy) = ((1.0 - py.abs()).copysign(px), (1.0 - px.abs()).copysign(py));
    let upper = z >= 0.0;
    (if upper { px } else { fx }, if upper { py } else { fy }, ok)
}

/// The unit direction of octahedral coordinates (inverse of [`octahedral`]).
fn direction(u: f64, v: f64) -> DVec3 {
    let z = 1.0 - u.abs() - v.abs();
    let (x, y) = if z >= 0.0 {
        (u, v)
    } else {
        ((1.0 - v.abs()).copysign(u), (1.0 - u.abs()).copysign(v))
    };
    DVec3::new(x, y, z).normalize()
}

impl BakedSampler {
    /// Bakes `sampler` into an N × N-cell octahedral grid.
    ///
    /// Refuses N outside 1..=[`MAX_BAKED_SIZE`] with [`Error::Argument`].
    /// Allocates the 2·N·(N + 1) table (each of the (N + 1)² vertex values
    /// held twice, so that a lookup reads one cache line) and evaluates the
    /// sampler once per vertex.
    pub fn new(sampler: &Sampler, n: usize) -> Result<BakedSampler> {
        if !(1..=MAX_BAKED_SIZE).contains(&n) {
            return Err(Error::Argument(format!(
                "baked size {n} is outside 1..={MAX_BAKED_SIZE}"
            )));
        }
        let step = 2.0 / n as f64;
        let row = n + 1;
        let mut values = vec![0.0f32; 2 * n * row];
        for j in 0..=n {
            let v = -1.0 + step * j as f64;
            for i in 0..=n {
                let u = -1.0 + step * i as f64;
                let value = sampler.intensity(direction(u, v)) as f32;
                // Vertex (i, j) is the low corner of cell row j and the high
                // one of row j − 1.
                if j < n {
                    values[2 * (j * row + i)] = value;
                }
                if j > 0 {
                    values[2 * ((j - 1) * row + i) + 1] = value;
                }
            }
        }
        Ok(BakedSampler {
            n,
            half_n: n as f32 * 0.5,
            values,
        })
    }

    /// The grid size N.
    #[must_use]
    pub fn size(&self) -> usize {
        self.n
    }

    /// Intensity in candela towards `dir` (luminaire frame, any length; zero
    /// or non-finite → 0), in f32 as the table holds it: the renderer's hot
    /// path. No allocation, no trigonometry. The same name and precision as
    /// [`Sampler::intensity_f32`].
    #[must_use]
    // Always: the batch loops (`intensity_batch`) must not call it.
    #[inline(always)]
    pub fn intensity_f32(&self, dir: Vec3) -> f32 {
        let Some((u, v)) = octahedral(dir) else {
            return 0.0;
        };
        let n = self.n;
        let fu = ((u + 1.0) * self.half_n).clamp(0.0, n as f32);
        let fv = ((v + 1.0) * self.half_n).clamp(0.0, n as f32);
        let i = (fu as usize).min(n - 1);
        let j = (fv as usize).min(n - 1);
        let (tu, tv) = (fu - i as f32, fv - j as f32);
        let k = 2 * (j * (n + 1) + i);
        // The four corners: (i, j), (i, j + 1), (i + 1, j), (i + 1, j + 1).
        let t = &self.values[k..k + 4];
        let lo = t[0] + tu * (t[2] - t[0]);
        let hi = t[1] + tu * (t[3] - t[1]);
        lo + tv * (hi - lo)
    }

    /// [`intensity_f32`](Self::intensity_f32) for f64 directions, as
    /// [`Sampler::intensity`] takes them.
    #[must_use]
    #[inline]
    pub fn intensity(&self, dir: DVec3) -> f64 {
        f64::from(self.intensity_f32(dir.as_vec3()))
    }

    /// The largest difference from the exact sampler over `samples`
    /// directions spread evenly over the sphere (a Fibonacci lattice), in
    /// candela.
    #[must_use]
    pub fn max_error(&self, sampler: &Sampler, samples: usize) -> f64 {
        let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
        (0..samples)
            .map(|k| {
                let z = 1.0 - 2.0 * (k as f64 + 0.5) / samples as f64;
                let r = (1.0 - z * z).sqrt();
                let (s, c) = (golden * k as f64).sin_cos();
                let d = DVec3::new(r * c, r * s, z);
                (self.intensity(d) - sampler.intensity(d)).abs()
            })
            .fold(0.0, f64::max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::synth::{HorizontalRange, Layout, from_fn};

    #[test]
    fn octahedral_round_trips() {
        for &(u, v) in &[
            (0.0, 0.0),
            (0.3, -0.2),
            (0.9, 0.05),
            (-0.7, 0.6),
            (1.0, 0.0),
            (0.5, -0.5),
        ] {
            let d = direction(u, v);
            let (pu, pv) = octahedral(d.as_vec3()).unwrap();
            assert!(
                (f64::from(pu) - u).abs() < 1e-6 && (f64::from(pv) - v).abs() < 1e-6,
                "{u},{v} → {pu},{pv}"
            );
        }
        assert_eq!(octahedral(Vec3::ZERO), None);
        assert_eq!(octahedral(Vec3::splat(f32::NAN)), None);
    }

    #[test]
    fn isotropic_bakes_to_a_constant() {
        let p = crate::synth::isotropic(1000.0, 5.0).unwrap();
        let s = Sampler::new(&p);
        let b = BakedSampler::new(&s, 64).unwrap();
        let expected = 1000.0 / (4.0 * std::f64::consts::PI);
        for d in [
            Vec3::NEG_Z,
            Vec3::Z,
            Vec3::X,
            Vec3::new(0.3, -0.8, 0.1),
            Vec3::new(-1.0, -1.0, -1.0),
        ] {
            let v = f64::from(b.intensity_f32(d));
            assert!((v - expected).abs() < 1e-4 * expected, "{d}: {v}");
        }
    }

    #[test]
    fn baked_follows_the_exact_sampler_and_keeps_orientation() {
        // Asymmetric: brighter towards C0 (+x) below the horizon.
        let layout = Layout::uniform(5.0, HorizontalRange::Full, 15.0).unwrap();
        let p = from_fn(&layout, |c, g| {
            let cg = g.to_radians().cos();
            if cg > 0.0 {
                500.0 * cg * (1.0 + 0.5 * c.to_radians().cos() * g.to_radians().sin())
            } else {
                0.0
            }
        })
        .unwrap();
        let s = Sampler::new(&p);
        let b = BakedSampler::new(&s, DEFAULT_BAKED_SIZE).unwrap();
        let err = b.max_error(&s, 20_000);
        // A cell of the 512 grid spans < 0.7°; the distribution changes by at
        // most ~10 cd per degree here.
        assert!(err < 10.0, "max error {err} cd");
        let toward_c0 = b.intensity_f32(Vec3::new(1.0, 0.0, -1.0));
        let toward_c180 = b.intensity_f32(Vec3::new(-1.0, 0.0, -1.0));
        assert!(
            toward_c0 > toward_c180 * 1.5,
            "{toward_c0} vs {toward_c180}"
        );
        assert_eq!(b.intensity_f32(Vec3::Z), 0.0);
        assert!(BakedSampler::new(&s, 0).is_err());
    }
}
