//! Batch evaluation: the intensity toward many directions in one call, for
//! renderers and illuminance grids.
//!
//! [`Sampler::intensity_batch`] (and its SoA and f64 forms) gives what
//! [`Sampler::intensity_f32`] gives for each direction, with the sampler's
//! frame and interpolation decided once per call instead of once per
//! direction, so the loop body is one straight path (no dispatch, no call).
//! [`BakedSampler::intensity_batch`] does the same for the baked table.
//!
//! Method: plain Rust on stable, no explicit SIMD. The baked batch and the
//! exact batch of type C tables in bilinear mode run blocks of directions
//! in passes over all lanes, each straight-line code that the compiler packs
//! into vector instructions (checked with `objdump`): the octahedral
//! coordinates and cells, or the two angles; the cells and fractions; the
//! corner reads (per lane: gathers from data-dependent rows) and the blend.
//! The directions are read into coordinate lanes straight from the caller's
//! slices, a block at a time.
//!
//! The exact batch's angles come from the table-free arctangent of
//! [`crate::geometry`] (a division and a polynomial a lane), which agrees
//! with the scalar path's table-driven one to a few ulp (both are within
//! 5·10⁻¹⁶ rad of the exact angle): the values differ by that angle times
//! the table's slope, a few 10⁻¹⁴ of the peak on 1° cells, far inside f32
//! precision (`batch_equals_scalar` allows 10⁻¹⁰). The scalar path keeps
//! the table, whose one division runs alongside the square root: for one
//! direction at a time latency counts, for a batch throughput. The baked batch runs the
//! scalar path's operations, so it gives the same bits. Every entry point is
//! compiled for baseline x86-64 and for AVX2 with FMA, and the `multiversion`
//! crate picks one on the first call. Rust never fuses a multiply and an add
//! by itself; the exact batch asks for it where the build has FMA (its
//! polynomial, ρ² and the blend, [`mul_add`]): a few percent fewer cycles, and
//! values an ulp or so from the baseline build's, which gives the bits of the
//! plain expressions. Other frames and smooth mode
//! take one direction at a time (the scalar path's values exactly). No call
//! allocates. A length mismatch is an [`Error::Argument`] and nothing is
//! written.

use glam::{DVec3, Vec3};
use multiversion::multiversion;

use super::{BakedSampler, Frame, Interpolation, Sampler};
use crate::error::{Error, Result};
use crate::geometry::{azimuth_lanes, mul_add, normal_or_above, polar_angle_lanes};

/// Directions per block of the exact batch loops (type C, bilinear).
const EXACT_LANES: usize = 8;

/// Directions per block of the baked batch loops: two AVX2 vectors of f32,
/// which keeps twice as many independent table reads in flight as one (5.2 →
/// 4.3 ns per direction on the 181 × 361 bench).
const BAKED_LANES: usize = 16;

/// ⌊f⌋ for 0 ≤ f ≤ 2²² (what `f as usize` gives there), in operations that
/// vectorise on baseline x86-64 (a float → integer `as` is a scalar
/// conversion with saturation tests per lane): adding 2²³ rounds f to an
/// integer held in the low mantissa bits, less one where that rounded up.
/// Other inputs give an unspecified value (no panic).
#[inline(always)]
fn floor_lane(f: f32) -> i32 {
    const MAGIC: f32 = 8_388_608.0;
    let r = f + MAGIC;
    let rounded = (r.to_bits() & 0x007f_ffff) as i32;
    rounded - i32::from(r - MAGIC > f)
}

/// `Err` unless every slice of a batch has the output's length.
fn check_lengths(out: usize, inputs: &[usize]) -> Result<()> {
    match inputs.iter().find(|&&n| n != out) {
        None => Ok(()),
        Some(n) => Err(Error::Argument(format!(
            "batch output holds {out} values, an input holds {n}"
        ))),
    }
}

impl Sampler {
    /// [`intensity_f32`](Self::intensity_f32) toward each of `dirs`, into
    /// `out` (the same values to f32 precision: type C bilinear lookups
    /// compute their angles with the batch arctangent, a few ulp from the
    /// scalar one, so the values differ by about 10⁻¹⁴ of the peak on 1°
    /// cells); directions of any length, zero or non-finite ones give 0.
    /// Allocates nothing.
    ///
    /// # Errors
    /// [`Error::Argument`] when `out.len() != dirs.len()` (nothing is written).
    pub fn intensity_batch(&self, dirs: &[Vec3], out: &mut [f32]) -> Result<()> {
        check_lengths(out.len(), &[dirs.len()])?;
        exact_aos(self, dirs, out);
        Ok(())
    }

    /// [`intensity_batch`](Self::intensity_batch) with the directions as
    /// three coordinate slices (structure of arrays): direction k is
    /// `(xs[k], ys[k], zs[k])`.
    ///
    /// # Errors
    /// [`Error::Argument`] when the four slices differ in length.
    pub fn intensity_batch_soa(
        &self,
        xs: &[f32],
        ys: &[f32],
        zs: &[f32],
        out: &mut [f32],
    ) -> Result<()> {
        check_lengths(out.len(), &[xs.len(), ys.len(), zs.len()])?;
        exact_soa(self, xs, ys, zs, out);
        Ok(())
    }

    /// [`intensity`](Self::intensity) toward each of `dirs`, in f64, into `out`
    /// (the same values to a few ulp of angle, as for
    /// [`intensity_batch`](Self::intensity_batch)): the form the illuminance
    /// grids use.
    ///
    /// # Errors
    /// [`Error::Argument`] when `out.len() != dirs.len()` (nothing is written).
    pub fn intensity_batch_f64(&self, dirs: &[DVec3], out: &mut [f64]) -> Result<()> {
        check_lengths(out.len(), &[dirs.len()])?;
        exact_f64(self, dirs, out);
        Ok(())
    }

    /// Evaluates every direction of `dirs` into `out` (as long) with the
    /// frame and interpolation fixed per arm, so that each arm compiles to
    /// its own branch-free dispatch; `FUSED` as for [`mul_add`].
    #[inline(always)]
    fn run<O, const FUSED: bool>(
        &self,
        dirs: &impl Directions,
        out: &mut [O],
        store: impl Fn(f64) -> O,
    ) {
        use Interpolation::Bilinear;
        match (self.frame, self.interpolation) {
            (Frame::Rotational, Bilinear) => {
                self.each::<O, FUSED>(Frame::Rotational, Bilinear, dirs, out, store)
            }
            (Frame::C, Bilinear) => self.each::<O, FUSED>(Frame::C, Bilinear, dirs, out, store),
            (Frame::B, Bilinear) => self.each::<O, FUSED>(Frame::B, Bilinear, dirs, out, store),
            (Frame::A, Bilinear) => self.each::<O, FUSED>(Frame::A, Bilinear, dirs, out, store),
            // Smooth mode is dominated by its sixteen-node stencil; one loop.
            (frame, interpolation) => self.each::<O, FUSED>(frame, interpolation, dirs, out, store),
        }
    }

    #[inline(always)]
    fn each<O, const FUSED: bool>(
        &self,
        frame: Frame,
        interpolation: Interpolation,
        dirs: &impl Directions,
        out: &mut [O],
        store: impl Fn(f64) -> O,
    ) {
        let mut done = 0;
        if matches!(frame, Frame::C | Frame::Rotational) && interpolation == Interpolation::Bilinear
        {
            // Blocks of EXACT_LANES directions, the tail one by one below.
            for (b, o) in out.chunks_exact_mut(EXACT_LANES).enumerate() {
                self.block_c::<O, FUSED>(frame, &dirs.lanes(b), o, &store);
            }
            done = out.len() / EXACT_LANES * EXACT_LANES;
        }
        for (k, o) in out.iter_mut().enumerate().skip(done) {
            *o = store(self.eval(frame, interpolation, dirs.at(k)));
        }
    }

    /// [`eval`](Sampler::eval) of a type C frame (with or without planes)
    /// in bilinear mode for one block of directions (x, y, z lanes), in
    /// passes over all lanes: the angles (by the batch arctangent, so to a
    /// few ulp of the scalar ones), the cells, the corners and the blend.
    /// Every pass but the table reads is arithmetic only, which the compiler
    /// packs into vector registers. A block with a direction too short or
    /// too long to square (or not finite) goes the scalar way.
    #[inline(always)]
    fn block_c<O, const FUSED: bool>(
        &self,
        frame: Frame,
        [x, y, z]: &[[f64; EXACT_LANES]; 3],
        out: &mut [O],
        store: &impl Fn(f64) -> O,
    ) {
        // ρ² = x² + y², shared by the length test and the polar angle.
        let fma = mul_add::<FUSED>;
        let rho2: [f64; EXACT_LANES] = std::array::from_fn(|k| fma(x[k], x[k], y[k] * y[k]));
        let normal =
            (0..EXACT_LANES).fold(true, |all, k| all & normal_or_above(rho2[k] + z[k] * z[k]));
        if !normal {
            for (k, o) in out.iter_mut().enumerate() {
                let d = DVec3::new(x[k], y[k], z[k]);
                *o = store(self.eval(frame, Interpolation::Bilinear, d));
            }
            return;
        }
        // Pass 1: the angles, in the batch form of the arctangent (a division
        // and a polynomial a lane, no table).
        let b = polar_angle_lanes::<EXACT_LANES, FUSED>(&rho2, &z.map(|z| -z));
        let a = if frame == Frame::C {
            azimuth_lanes::<EXACT_LANES, FUSED>(y, x)
        } else {
            [0.0; EXACT_LANES]
        };
        // Pass 2: cells and fractions, γ range test (as `lookup_in`).
        let mut inside = [false; EXACT_LANES];
        let mut j = [0u32; EXACT_LANES];
        let mut tb = [0.0; EXACT_LANES];
        let mut i = [0u32; EXACT_LANES];
        let mut ta = [0.0; EXACT_LANES];
        for k in 0..EXACT_LANES {
            inside[k] = self.b.accepts(b[k]);
        }
        self.b.locate_lanes(&b, &mut j, &mut tb);
        if frame == Frame::C {
            self.a.locate_lanes(&a, &mut i, &mut ta);
        }
        // Pass 3: the corners (a gather per lane), then the blend.
        let nb = self.b.len();
        let mut v = [[0.0; EXACT_LANES]; 4];
        for k in 0..EXACT_LANES {
            let r0 = i[k] as usize * nb + j[k] as usize;
            if frame == Frame::C {
                // The four corners lie in one slice: one bounds check, not four.
                let t = &self.values[r0..r0 + nb + 2];
                (v[0][k], v[1][k], v[2][k], v[3][k]) = (t[0], t[1], t[nb], t[nb + 1]);
            } else {
                let t = &self.values[r0..r0 + 2];
                (v[0][k], v[1][k]) = (t[0], t[1]);
            }
        }
        // (1 − t)·a + t·b, the scalar path's blend; with FMA a + t·(b − a),
        // one rounding from it, in two instructions instead of four.
        let lerp = |t: f64, a: f64, b: f64| {
            if FUSED {
                t.mul_add(b - a, a)
            } else {
                (1.0 - t) * a + t * b
            }
        };
        for k in 0..EXACT_LANES {
            let c0 = lerp(tb[k], v[0][k], v[1][k]);
            let value = if frame == Frame::C {
                let c1 = lerp(tb[k], v[2][k], v[3][k]);
                lerp(ta[k], c0, c1)
            } else {
                c0
            };
            out[k] = store(if inside[k] { value } else { 0.0 });
        }
    }
}

impl super::Axis {
    /// [`Axis::locate_in`](super::Axis) for every lane: on an evenly spaced
    /// axis in straight-line arithmetic, otherwise by search lane by lane.
    #[inline(always)]
    fn locate_lanes(
        &self,
        x: &[f64; EXACT_LANES],
        cell: &mut [u32; EXACT_LANES],
        t: &mut [f64; EXACT_LANES],
    ) {
        if self.uniform() {
            for k in 0..EXACT_LANES {
                (cell[k], t[k]) = self.locate_uniform(x[k]);
            }
        } else {
            for k in 0..EXACT_LANES {
                let (c, f) = self.locate_in(x[k]);
                (cell[k], t[k]) = (c as u32, f);
            }
        }
    }
}

impl BakedSampler {
    /// [`intensity_f32`](Self::intensity_f32) toward each of `dirs`, into
    /// `out` (the same values). Allocates nothing.
    ///
    /// # Errors
    /// [`Error::Argument`] when `out.len() != dirs.len()` (nothing is written).
    pub fn intensity_batch(&self, dirs: &[Vec3], out: &mut [f32]) -> Result<()> {
        check_lengths(out.len(), &[dirs.len()])?;
        baked_aos(self, dirs, out);
        Ok(())
    }

    /// The loop of [`intensity_batch`](Self::intensity_batch).
    #[inline(always)]
    fn run_aos(&self, dirs: &[Vec3], out: &mut [f32]) {
        let mut blocks = dirs.chunks_exact(BAKED_LANES);
        let mut outs = out.chunks_exact_mut(BAKED_LANES);
        for (d, o) in (&mut blocks).zip(&mut outs) {
            let (x, y, z) = (
                std::array::from_fn(|k| d[k].x),
                std::array::from_fn(|k| d[k].y),
                std::array::from_fn(|k| d[k].z),
            );
            self.block(&x, &y, &z, o);
        }
        for (o, &d) in outs.into_remainder().iter_mut().zip(blocks.remainder()) {
            *o = self.intensity_f32(d);
        }
    }

    /// [`intensity_batch`](Self::intensity_batch) with the directions as
    /// three coordinate slices: direction k is `(xs[k], ys[k], zs[k])`.
    ///
    /// # Errors
    /// [`Error::Argument`] when the four slices differ in length.
    pub fn intensity_batch_soa(
        &self,
        xs: &[f32],
        ys: &[f32],
        zs: &[f32],
        out: &mut [f32],
    ) -> Result<()> {
        check_lengths(out.len(), &[xs.len(), ys.len(), zs.len()])?;
        baked_soa(self, xs, ys, zs, out);
        Ok(())
    }

    /// The loop of [`intensity_batch_soa`](Self::intensity_batch_soa).
    #[inline(always)]
    fn run_soa(&self, xs: &[f32], ys: &[f32], zs: &[f32], out: &mut [f32]) {
        let (mut bx, mut by, mut bz) = (
            xs.chunks_exact(BAKED_LANES),
            ys.chunks_exact(BAKED_LANES),
            zs.chunks_exact(BAKED_LANES),
        );
        let mut outs = out.chunks_exact_mut(BAKED_LANES);
        for (((x, y), z), o) in (&mut bx).zip(&mut by).zip(&mut bz).zip(&mut outs) {
            let block = |s: &[f32]| -> [f32; BAKED_LANES] { std::array::from_fn(|k| s[k]) };
            self.block(&block(x), &block(y), &block(z), o);
        }
        let rest = bx
            .remainder()
            .iter()
            .zip(by.remainder())
            .zip(bz.remainder());
        for (o, ((&x, &y), &z)) in outs.into_remainder().iter_mut().zip(rest) {
            *o = self.intensity_f32(Vec3::new(x, y, z));
        }
    }

    /// [`intensity_f32`](Self::intensity_f32) for one block of directions
    /// `(x[k], y[k], z[k])`, into `out` (`BAKED_LANES` long): the same
    /// operations in two passes, first the cells and fractions of every lane
    /// in straight-line code (no branch, no call: the compiler runs the lanes
    /// side by side in vector registers), then the fetch and blend per lane.
    #[inline(always)]
    fn block(
        &self,
        x: &[f32; BAKED_LANES],
        y: &[f32; BAKED_LANES],
        z: &[f32; BAKED_LANES],
        out: &mut [f32],
    ) {
        let (n, half_n) = (self.n, self.half_n);
        let nf = n as f32;
        let last = (n - 1) as i32;
        let mut cell = [0i32; BAKED_LANES];
        let mut tu = [0.0f32; BAKED_LANES];
        let mut tv = [0.0f32; BAKED_LANES];
        let mut valid = [false; BAKED_LANES];
        for k in 0..BAKED_LANES {
            let (u, v, ok) = super::baked::octahedral_lanes(x[k], y[k], z[k]);
            let fu = ((u + 1.0) * half_n).clamp(0.0, nf);
            let fv = ((v + 1.0) * half_n).clamp(0.0, nf);
            let i = floor_lane(fu).min(last);
            let j = floor_lane(fv).min(last);
            tu[k] = fu - i as f32;
            tv[k] = fv - j as f32;
            cell[k] = j * (n as i32 + 1) + i;
            valid[k] = ok;
        }
        for k in 0..BAKED_LANES {
            // Through u32 (a valid cell is not negative), so that c + 4 cannot
            // overflow: one bounds test a lane instead of two (4.4 → 3.9 ns
            // per direction on the AoS bench).
            let c = if valid[k] {
                2 * cell[k] as u32 as usize
            } else {
                0
            };
            // The four corners, adjacent in the row-pair table.
            let t = &self.values[c..c + 4];
            let lo = t[0] + tu[k] * (t[2] - t[0]);
            let hi = t[1] + tu[k] * (t[3] - t[1]);
            out[k] = if valid[k] {
                lo + tv[k] * (hi - lo)
            } else {
                0.0
            };
        }
    }

    /// [`intensity`](Self::intensity) toward each of `dirs` (f64 in and out,
    /// f32 inside, as the table holds it), into `out`.
    ///
    /// # Errors
    /// [`Error::Argument`] when `out.len() != dirs.len()` (nothing is written).
    pub fn intensity_batch_f64(&self, dirs: &[DVec3], out: &mut [f64]) -> Result<()> {
        check_lengths(out.len(), &[dirs.len()])?;
        for (o, &d) in out.iter_mut().zip(dirs) {
            *o = self.intensity(d);
        }
        Ok(())
    }
}

/// The directions of a batch in the layout the caller holds them: a block
/// of lanes at a time for the vector passes (read straight from the
/// caller's slices, one bounds check a block), one at a time for the rest.
trait Directions {
    /// Directions `EXACT_LANES·b ..` as x, y and z lanes in f64.
    fn lanes(&self, b: usize) -> [[f64; EXACT_LANES]; 3];
    /// Direction k in f64.
    fn at(&self, k: usize) -> DVec3;
}

/// One block of a slice, `EXACT_LANES` long.
#[inline(always)]
fn block_of<T>(s: &[T], b: usize) -> &[T] {
    &s[b * EXACT_LANES..(b + 1) * EXACT_LANES]
}

/// The x, y and z lanes of one block, from a getter per coordinate.
#[inline(always)]
fn lanes_of<C: Into<f64>>(
    x: impl Fn(usize) -> C,
    y: impl Fn(usize) -> C,
    z: impl Fn(usize) -> C,
) -> [[f64; EXACT_LANES]; 3] {
    [
        std::array::from_fn(|k| x(k).into()),
        std::array::from_fn(|k| y(k).into()),
        std::array::from_fn(|k| z(k).into()),
    ]
}

/// A direction the caller holds whole: `Vec3` or `DVec3`, read as f64.
trait Direction {
    /// The coordinates in f64, one at a time (so that a block's lanes are
    /// built coordinate by coordinate).
    fn coord(&self, axis: usize) -> f64;
    /// The direction in f64.
    fn dvec3(&self) -> DVec3;
}

impl Direction for Vec3 {
    #[inline(always)]
    fn coord(&self, axis: usize) -> f64 {
        f64::from(self[axis])
    }
    #[inline(always)]
    fn dvec3(&self) -> DVec3 {
        self.as_dvec3()
    }
}

impl Direction for DVec3 {
    #[inline(always)]
    fn coord(&self, axis: usize) -> f64 {
        self[axis]
    }
    #[inline(always)]
    fn dvec3(&self) -> DVec3 {
        *self
    }
}

/// Directions one `Vec3` or `DVec3` each.
struct Aos<'a, T>(&'a [T]);

impl<T: Direction> Directions for Aos<'_, T> {
    #[inline(always)]
    fn lanes(&self, b: usize) -> [[f64; EXACT_LANES]; 3] {
        let d = block_of(self.0, b);
        lanes_of(|k| d[k].coord(0), |k| d[k].coord(1), |k| d[k].coord(2))
    }
    #[inline(always)]
    fn at(&self, k: usize) -> DVec3 {
        self.0[k].dvec3()
    }
}

/// Directions as three coordinate slices of f32 or f64.
struct Soa<'a, T>([&'a [T]; 3]);

impl<T: Copy + Into<f64>> Directions for Soa<'_, T> {
    #[inline(always)]
    fn lanes(&self, b: usize) -> [[f64; EXACT_LANES]; 3] {
        let [x, y, z] = self.0;
        let (x, y, z) = (block_of(x, b), block_of(y, b), block_of(z, b));
        lanes_of(|k| x[k], |k| y[k], |k| z[k])
    }
    #[inline(always)]
    fn at(&self, k: usize) -> DVec3 {
        let [x, y, z] = self.0.map(|s| s[k].into());
        DVec3::new(x, y, z)
    }
}

// The batch loops, each compiled for baseline x86-64 and for AVX2 with FMA
// (four f64 or eight f32 lanes per instruction instead of two or four, and a
// product and a sum in one), chosen at run time on the first call. The exact
// batch fuses its polynomial and blends where the build has FMA
// ([`mul_add`]); the baked batch runs the scalar path's operations in both.

/// Whether the selected build of a multiversioned function has FMA.
macro_rules! fused {
    () => {
        multiversion::target::selected_target!().supports_feature_str("fma")
    };
}

#[multiversion(targets("x86_64+avx2+fma"))]
fn exact_aos(s: &Sampler, dirs: &[Vec3], out: &mut [f32]) {
    const FUSED: bool = fused!();
    s.run::<_, FUSED>(&Aos(dirs), out, |v| v as f32);
}

#[multiversion(targets("x86_64+avx2+fma"))]
fn exact_soa(s: &Sampler, xs: &[f32], ys: &[f32], zs: &[f32], out: &mut [f32]) {
    const FUSED: bool = fused!();
    s.run::<_, FUSED>(&Soa([xs, ys, zs]), out, |v| v as f32);
}

#[multiversion(targets("x86_64+avx2+fma"))]
fn exact_f64(s: &Sampler, dirs: &[DVec3], out: &mut [f64]) {
    const FUSED: bool = fused!();
    s.run::<_, FUSED>(&Aos(dirs), out, |v| v);
}

/// The directions `(xs[k], ys[k], zs[k])` in f64, for the grids
/// ([`IntensityDistribution::intensity_into_soa`](super::IntensityDistribution::intensity_into_soa)).
#[multiversion(targets("x86_64+avx2+fma"))]
pub(super) fn exact_soa_f64(s: &Sampler, xs: &[f64], ys: &[f64], zs: &[f64], out: &mut [f64]) {
    const FUSED: bool = fused!();
    s.run::<_, FUSED>(&Soa([xs, ys, zs]), out, |v| v);
}

#[multiversion(targets("x86_64+avx2"))]
fn baked_aos(b: &BakedSampler, dirs: &[Vec3], out: &mut [f32]) {
    b.run_aos(dirs, out);
}

#[multiversion(targets("x86_64+avx2"))]
fn baked_soa(b: &BakedSampler, xs: &[f32], ys: &[f32], zs: &[f32], out: &mut [f32]) {
    b.run_soa(xs, ys, zs, out);
}

#[cfg(test)]
mod tests {
    use super::{Aos, DVec3, Sampler, floor_lane};
    use crate::test_support::{XorShift, range, type_c};

    /// Both builds' forms of the exact batch (plain and fused: the one this
    /// machine does not pick is otherwise never run) against the scalar path,
    /// on a full, a half and a rotational table with a steep peak.
    #[test]
    fn fused_and_plain_batches_agree_with_the_scalar_path() {
        let mut rng = XorShift(0x9e37_79b9_7f4a_7c15);
        let mut next = || 2.0 * rng.next_f64() - 1.0;
        let dirs: Vec<DVec3> = (0..4099)
            .map(|k| DVec3::new(next(), next(), next()) * 10f64.powi(k % 7 - 3))
            .collect();
        for planes in [range(0.0, 360.0, 361), range(0.0, 180.0, 37), vec![0.0]] {
            let p = type_c(planes, range(0.0, 180.0, 181), |c, g| {
                1000.0 * g.to_radians().cos().max(0.0).powi(40) + 50.0 + c * 0.1
            });
            let s = Sampler::new(&p);
            let slack = 1e-10 * s.max_candela();
            let (mut plain, mut fused) = (vec![0.0; dirs.len()], vec![0.0; dirs.len()]);
            s.run::<_, false>(&Aos(&dirs[..]), &mut plain, |v| v);
            s.run::<_, true>(&Aos(&dirs[..]), &mut fused, |v| v);
            for (k, &d) in dirs.iter().enumerate() {
                let want = s.intensity(d);
                assert!(
                    (plain[k] - want).abs() <= slack,
                    "plain {d}: {} vs {want}",
                    plain[k]
                );
                assert!(
                    (fused[k] - want).abs() <= slack,
                    "fused {d}: {} vs {want}",
                    fused[k]
                );
            }
        }
    }

    #[test]
    fn floor_lane_is_the_truncating_conversion_on_its_range() {
        let mut f = 0.0f32;
        while f <= 4_200_000.0 {
            // The neighbouring floats by their bits (`next_up` is newer than
            // the crate's minimum Rust).
            let up = f32::from_bits(f.to_bits() + 1);
            let below_next = f32::from_bits((f + 1.0).to_bits() - 1);
            for g in [f, up, f + 0.5, below_next] {
                if g <= 4_194_304.0 {
                    assert_eq!(floor_lane(g), g as i32, "{g}");
                }
            }
            f = if f < 1100.0 { f + 0.25 } else { f * 1.01 + 1.0 };
        }
    }
}
