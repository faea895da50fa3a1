//! [`Sampler`]: intensity in any direction, from a table expanded once.
//!
//! # What is built
//!
//! [`Sampler::new`] expands the stored table of a [`Photometry`] into its own
//! full table of absolute candela (negative values clamped to 0) over two axes
//! `a` (horizontal) and `b` (vertical), in radians:
//!
//! | type | `a` | `b` | dΩ |
//! |---|---|---|---|
//! | C | C over [0, 2π], the seam plane 2π a copy of plane 0 | γ, the measured range within [0, π] | sinγ dγ dC |
//! | B | H, the measured range within [−π/2, π/2] | V within [−π, π] | cosH dH dV |
//! | A | H within [−π, π] | V, the measured range within [−π/2, π/2] | cosV dH dV |
//!
//! (frames and formulas in [`crate::geometry`]).
//!
//! Type C symmetry folding (stored range → any C), by [`Photometry::symmetry`]:
//! one plane: I(C) = I(C₀); 0–90: folded into the quadrant, I(180 − C),
//! I(C − 180), I(360 − C); 0–180: I(C) = I(360 − C); 90–270: I(C) = I(180 − C)
//! with the angles kept as stored; otherwise periodic (0–360 with or without
//! the closing plane, or any other range): angles are reduced modulo 360 and
//! the gap between the last stored plane and the first one + 360 is
//! interpolated like any other interval, so the seam is continuous. A closing
//! plane at 360 that repeats C0 is dropped in favour of C0.
//!
//! Types B and A: an axis whose stored angles start at 0 or above (H 0–90,
//! H 1–90, V 0–90 …) is mirrored, I(−x) = I(x).
//!
//! **Outside the measured range the intensity is exactly 0.** The range is
//! inclusive, with [`EDGE_EPS_RAD`] of slack for rounding, and there is no
//! ramp into the unmeasured part: a 0–90 type C file gives its stored value
//! at γ = 90° and 0 at γ = 90.0001°. A single stored angle on the type C
//! plane axis or the B/A latitude (type B H, type A V) is constant along its
//! whole range; a single angle on the other axis (type C γ, type B V, type A
//! H) encloses no solid angle, and the sampler is dark, as the zonal flux
//! gives 0 lm (the readers warn).
//!
//! A closing plane 360° after the first (C0 and C360) is the first plane's
//! direction: the first plane's values are used, here and in the flux.
//!
//! # Example
//!
//! ```
//! use gonio::model::{Header, IesHeader, IesVersion, LampLumens, PhotometricType};
//! use gonio::model::{CandelaTable, Photometry, Tilt, UnitsType};
//! use gonio::Sampler;
//! use glam::DVec3;
//!
//! // One plane, γ 0–90: a downlight of 100 cd at the nadir falling to 50 cd.
//! let header = Header::Ies(IesHeader {
//!     version: IesVersion::Lm63_2002, keywords: vec![], labels: vec![],
//!     tilt: Tilt::None, lamp_count: 1.0, lumens_per_lamp: LampLumens::Absolute,
//!     multiplier: 1.0, units: UnitsType::Metres, width: 0.0, length: 0.0,
//!     height: 0.0, ballast_factor: 1.0, twelfth: 1.0, input_watts: 0.0,
//! });
//! let table = CandelaTable {
//!     photometric_type: PhotometricType::C,
//!     vertical_angles: vec![0.0, 90.0],
//!     horizontal_angles: vec![0.0],
//!     values: vec![100.0, 50.0],
//! };
//! let p = Photometry::new(table, header)?;
//! let s = Sampler::new(&p);
//! assert_eq!(s.intensity(-DVec3::Z), 100.0);             // nadir
//! assert_eq!(s.intensity_cgamma(123.0, 45.0), 75.0);     // any plane
//! assert_eq!(s.intensity(DVec3::new(1.0, 0.0, 0.01)), 0.0); // above the horizon
//! let (dir, pdf) = s.sample_direction(0.25, 0.5).expect("the table has flux");
//! assert!(dir.z < 0.0 && pdf > 0.0);
//! # Ok::<(), gonio::Error>(())
//! ```
//!
//! # Interpolation
//!
//! [`Interpolation::Bilinear`] (the default) is bilinear in the two angles
//! of the cell. [`Interpolation::Smooth`] is separable monotone cubic Hermite
//! interpolation (Fritsch–Carlson with the Fritsch–Butland/Brodlie weighted
//! harmonic-mean slopes, on the real, possibly uneven, spacing): first along
//! `b` in the four neighbouring `a` columns, then along `a`. Each 1-D step is
//! monotone between its two nodes, so the result never leaves the range of
//! the cell's four corners (and is never negative); at nodes it equals the
//! data. End nodes use the one-sided secant slope, the type C `a` axis wraps
//! around the seam.
//!
//! # Cost
//!
//! A call does no allocation and no libm call: a square root and two
//! arctangents (only the polar angle for rotationally symmetric type C
//! tables) through a table-driven `atan2` (one division, the degree-6
//! Taylor polynomial about the nearest of 65 nodes, within 5·10⁻¹⁶ rad),
//! then an index per axis — `(x − x₀)/Δ` rounded by a floating-point
//! addition on evenly spaced axes, a binary search (`partition_point`)
//! otherwise — and one bounds check for the cell. The table is `na × nb` f64
//! values, and smooth mode keeps the `b` slope at every node (`na × nb`
//! more), built in [`Sampler::new`]. The importance-sampling tables (below)
//! are built on the first [`Sampler::sample_direction`] or [`Sampler::pdf`]
//! (or by [`Sampler::prepare_importance`]), so a caller that only looks up
//! intensities never pays for them.
//!
//! # Importance sampling
//!
//! A piecewise-constant 2-D distribution over the cells of the sampler's
//! full table. Cell (i, j) spans [aᵢ, aᵢ₊₁] × [bⱼ, bⱼ₊₁]; its exact solid angle
//! is Ωᵢⱼ = (Pₐ(aᵢ₊₁) − Pₐ(aᵢ))·(P_b(bⱼ₊₁) − P_b(bⱼ)) with the per-axis
//! primitive P(x) = x, −cos x (type C γ) or sin x (the B/A latitude), and its
//! weight is wᵢⱼ = (mean of the four corner intensities) × Ωᵢⱼ. A marginal
//! CDF over i and a conditional CDF over j in each column pick a cell; inside
//! it the direction is uniform in solid angle: uniform in each axis's
//! primitive (for type C uniform in C and in cosγ).
//!
//! The density with respect to solid angle is pᵢⱼ/Ωᵢⱼ with pᵢⱼ = wᵢⱼ/Σw;
//! [`Sampler::pdf`] returns the same value for any direction in the cell.
//! Because the cells follow the bilinear interpolant's cells and carry its
//! corner mean, the estimator I(ω)/p(ω) stays within the ratio of the largest
//! to the mean corner of a cell times Σw.
//!
//! Memory: //!
//! built on first use, `na` + `(na − 1) × nb` f64 of CDFs, as many u32
//! of guide tables (which make picking a cell about one step instead of a
//! binary search) and the `na + nb` primitives, about 12·na·nb bytes
//! (0.75 MiB for a 361 × 181 table).
//! A table with no flux has no distribution: sampling returns `None`.

use crate::geometry::{
    CGamma, Hv, ROUND_MAGIC, atan2_finite, azimuth, normal_or_above, polar_angle, wrap_tau,
};
mod baked;
mod batch;
mod distribution;
pub mod envmap;
mod importance;
mod resample;
mod shaped;

use crate::model::vertical::dot4;
use crate::model::{PhotometricType, Photometry, Symmetry};
pub use baked::{BakedSampler, DEFAULT_BAKED_SIZE, MAX_BAKED_SIZE};
pub use distribution::IntensityDistribution;
use glam::{DVec3, Vec3};
use importance::Distribution;
pub use resample::{MAX_RESAMPLED_VALUES, resample_type_c};
pub use shaped::{
    CookieGrid, SHAPED_FLUX_BANDS, SHAPED_FLUX_STEPS, Shaped, ShapingTerm, full_sphere_photometry,
    integrate_sphere, integrate_sphere_with_breaks, smoothstep,
};
use std::f64::consts::{FRAC_PI_2, PI, TAU};
use std::sync::OnceLock;

/// Slack (radians) when deciding whether an angle is inside the measured
/// range: angles within it of an end are evaluated at the end.
pub const EDGE_EPS_RAD: f64 = 1e-9;

/// An axis whose steps all agree with the first to this fraction of its span
/// is evenly spaced (and indexed without a search).
const UNIFORM_REL_EPS: f64 = 1e-9;

/// How the sampler interpolates between the nodes of its table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[non_exhaustive]
pub enum Interpolation {
    /// Bilinear in the two angles (the default; what
    /// [`Sampler::total_lumens_interpolant`] integrates).
    #[default]
    Bilinear,
    /// Separable monotone cubic (Fritsch–Carlson): smooth, never overshooting
    /// the neighbouring values, never negative.
    Smooth,
}

/// Which factor of dΩ an axis carries: d(x) for `Flat`, sin x dx for `Sin`
/// (type C γ), cos x dx for `Cos` (the latitude of types B and A).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Kernel {
    Flat,
    Sin,
    Cos,
}

impl Kernel {
    /// The antiderivative-like value whose differences are the measure of an
    /// interval: x, −cos x, or sin x. Always increasing on the axis's range.
    pub(crate) fn primitive(self, x: f64) -> f64 {
        match self {
            Kernel::Flat => x,
            Kernel::Sin => -x.cos(),
            Kernel::Cos => x.sin(),
        }
    }

    /// Exact integrals of the two linear hat functions over [x0, x1] against
    /// the kernel: (∫ (x1 − x)/Δ k(x) dx, ∫ (x − x0)/Δ k(x) dx).
    ///
    /// Sin: (cos x0 − (sin x1 − sin x0)/Δ, (sin x1 − sin x0)/Δ − cos x1).
    /// Cos: ((cos x0 − cos x1)/Δ − sin x0, sin x1 − (cos x0 − cos x1)/Δ).
    ///
    /// Takes each end as (x, sin x, cos x), so that a node shared by two
    /// intervals is evaluated once; the flat kernel ignores the sines.
    #[inline]
    fn hat_integrals(
        self,
        (x0, s0, c0): (f64, f64, f64),
        (x1, s1, c1): (f64, f64, f64),
    ) -> (f64, f64) {
        let d = x1 - x0;
        match self {
            Kernel::Flat => (d / 2.0, d / 2.0),
            Kernel::Sin => {
                let total = c0 - c1;
                let w1 = (s1 - s0) / d - c1;
                (total - w1, w1)
            }
            Kernel::Cos => {
                let total = s1 - s0;
                let w0 = (c0 - c1) / d - s0;
                (w0, total - w0)
            }
        }
    }
}

/// How a sampler turns a direction into its table angles.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Frame {
    /// Type C with one plane: only γ.
    Rotational,
    /// Type C: (C, γ).
    C,
    /// Type B: (H, V), polar axis y.
    B,
    /// Type A: (H, V), polar axis x.
    A,
}

/// Where a node of the full table takes its value from: stored index `i0`,
/// or the blend (1 − t)·`i0` + t·`i1` at a clipped end or across a seam.
#[derive(Debug, Clone, Copy)]
struct Src {
    i0: usize,
    i1: usize,
    t: f64,
}

impl Src {
    const fn one(i: usize) -> Src {
        Src {
            i0: i,
            i1: i,
            t: 0.0,
        }
    }
}

/// One axis of the full table: increasing node angles (radians, at least two).
#[derive(Debug, Clone)]
pub(crate) struct Axis {
    pub(crate) nodes: Vec<f64>,
    lo: f64,
    hi: f64,
    /// `lo` and `hi` widened by [`EDGE_EPS_RAD`]: what [`Axis::locate`] accepts.
    lo_slack: f64,
    hi_slack: f64,
    /// (n − 1)/(hi − lo) on evenly spaced axes, 0 otherwise.
    inv_step: f64,
    /// n − 1 as a float and n − 2 as an index: the end of the axis in steps,
    /// and the last cell.
    last_cell: f64,
    last_index: u32,
    /// The axis is a full turn whose last node repeats the first (type C `a`).
    periodic: bool,
    pub(crate) kernel: Kernel,
}

impl Axis {
    fn new(nodes: Vec<f64>, periodic: bool, kernel: Kernel) -> Axis {
        let n = nodes.len();
        let (lo, hi) = (nodes[0], nodes[n - 1]);
        let step = (hi - lo) / (n - 1) as f64;
        let uniform = nodes
            .windows(2)
            .all(|w| ((w[1] - w[0]) - step).abs() <= UNIFORM_REL_EPS * (hi - lo));
        let inv_step = if uniform { 1.0 / step } else { 0.0 };
        Axis {
            nodes,
            lo,
            hi,
            lo_slack: lo - EDGE_EPS_RAD,
            hi_slack: hi + EDGE_EPS_RAD,
            inv_step,
            last_cell: (n - 1) as f64,
            last_index: (n - 2) as u32,
            periodic,
            kernel,
        }
    }

    pub(crate) fn len(&self) -> usize {
        self.nodes.len()
    }

    /// The cell holding `x` and the fraction across it, or `None` outside the
    /// axis (beyond [`EDGE_EPS_RAD`]) or for NaN.
    #[inline(always)]
    pub(crate) fn locate(&self, x: f64) -> Option<(usize, f64)> {
        if !self.accepts(x) {
            return None;
        }
        Some(self.locate_in(x))
    }

    /// [`Axis::locate`] for an `x` known to lie on the axis: no range test,
    /// and anything else (NaN included) is clamped onto it.
    #[inline(always)]
    fn locate_in(&self, x: f64) -> (usize, f64) {
        if self.uniform() {
            let (i, t) = self.locate_uniform(x);
            (i as usize, t)
        } else {
            let x = if x > self.lo { x } else { self.lo };
            let x = if x < self.hi { x } else { self.hi };
            let last = self.nodes.len() - 2;
            let i = self.nodes.partition_point(|&a| a <= x).clamp(1, last + 1) - 1;
            let (x0, x1) = (self.nodes[i], self.nodes[i + 1]);
            (i, ((x - x0) / (x1 - x0)).clamp(0.0, 1.0))
        }
    }

    /// Whether the nodes are evenly spaced (then [`Axis::locate_uniform`] applies).
    #[inline(always)]
    pub(crate) fn uniform(&self) -> bool {
        self.inv_step > 0.0
    }

    /// [`Axis::locate_in`] on an evenly spaced axis, in arithmetic only (no
    /// branch, no table), so that a batch can run it for several values side
    /// by side: the cell and the fraction across it.
    #[inline(always)]
    pub(crate) fn locate_uniform(&self, x: f64) -> (u32, f64) {
        // f in [0, n − 1], by `if` rather than `clamp`/`min`/`max`, which
        // would test for NaN again (and `clamp` its bounds).
        let f = (x - self.lo) * self.inv_step;
        let f = if f > 0.0 { f } else { 0.0 };
        let f = if f < self.last_cell {
            f
        } else {
            self.last_cell
        };
        // The cell by rounding f − ½ to an integer in the addition of
        // ROUND_MAGIC (an `as` conversion would saturate, in several more
        // instructions): ⌊f⌋, or f − 1 when f is an integer and the tie
        // rounds down, which is the same point as the end of the cell
        // before. The far end is the end of the last cell.
        let r = (f - 0.5) + ROUND_MAGIC;
        let i = (r.to_bits() as u32).min(self.last_index);
        (i, f - f64::from(i))
    }

    /// Whether [`Axis::locate`] accepts `x` (false for NaN).
    #[inline(always)]
    pub(crate) fn accepts(&self, x: f64) -> bool {
        // `&`, not `&&`: both comparisons, no branch.
        (x >= self.lo_slack) & (x <= self.hi_slack)
    }

    /// Node `k` for `k` in −1..=n, wrapping on periodic axes; `None` past an end.
    #[inline]
    fn neighbour(&self, k: isize) -> Option<(usize, f64)> {
        let n = self.nodes.len() as isize;
        if (0..n).contains(&k) {
            let k = k as usize;
            return Some((k, self.nodes[k]));
        }
        if !self.periodic {
            return None;
        }
        if k < 0 {
            let j = (n - 2) as usize;
            Some((j, self.nodes[j] - TAU))
        } else {
            Some((1, self.nodes[1] + TAU))
        }
    }

    /// The monotone slope dy/dx at every node of `y` (one value per node),
    /// from [`harmonic_slope`] inside, the one-sided secant at the ends.
    fn slopes(&self, y: &[f64]) -> Vec<f64> {
        let x = &self.nodes;
        let n = x.len();
        (0..n)
            .map(|k| {
                let right =
                    (k + 1 < n).then(|| (x[k + 1] - x[k], (y[k + 1] - y[k]) / (x[k + 1] - x[k])));
                let left =
                    (k > 0).then(|| (x[k] - x[k - 1], (y[k] - y[k - 1]) / (x[k] - x[k - 1])));
                match (left, right) {
                    (Some((hl, dl)), Some((hr, dr))) => harmonic_slope(hl, dl, hr, dr),
                    (Some((_, d)), None) | (None, Some((_, d))) => d,
                    (None, None) => 0.0,
                }
            })
            .collect()
    }
}

/// Per-node weights w such that Σ w f is the exact integral of the
/// piecewise-linear interpolant of f over `nodes` (radians) against `kernel`.
fn integration_weights(nodes: &[f64], kernel: Kernel) -> Vec<f64> {
    let mut w = vec![0.0; nodes.len()];
    // One sine and cosine per node (not per interval end), none when flat.
    let at = |x: f64| match kernel {
        Kernel::Flat => (x, 0.0, 0.0),
        Kernel::Sin | Kernel::Cos => (x, x.sin(), x.cos()),
    };
    let mut prev = nodes.first().map(|&x| at(x));
    for (k, &x1) in nodes.iter().enumerate().skip(1) {
        let next = at(x1);
        if let Some(p) = prev {
            let (w0, w1) = kernel.hat_integrals(p, next);
            w[k - 1] += w0;
            w[k] += w1;
        }
        prev = Some(next);
    }
    w
}

/// [`Sampler::interpolant_flux_of`] for a rotational type C table whose
/// stored γ are the full table's nodes as they stand (in order, none within
/// [`crate::model::ANGLE_TOLERANCE_DEG`] of the one before, every one in
/// [0°, 180°] once the ends are snapped): what [`clip_nodes`] would give them,
/// without the node lists the general path builds (most of the check's cost on
/// a small file). The same nodes, weights and sums in the same order, so the
/// same bits; `None` for any other table.
fn rotational_interpolant_flux(p: &Photometry) -> Option<f64> {
    let tol = crate::model::ANGLE_TOLERANCE_DEG;
    let v = p.vertical_angles();
    if p.photometric_type() != PhotometricType::C || p.horizontal_angles().len() != 1 || v.len() < 2
    {
        return None;
    }
    let mut b = Vec::with_capacity(v.len());
    for (k, &x) in v.iter().enumerate() {
        // In order and kept by the dedup (its test, on the stored angles).
        if k > 0 && !(v[k - 1].total_cmp(&x).is_le() && (x - v[k - 1]).abs() >= tol) {
            return None;
        }
        // Snapped to an end as `clip_nodes` does, then inside [0, 180].
        let x = snapped(x, 0.0, 180.0);
        if !(0.0..=180.0).contains(&x) {
            return None;
        }
        b.push(x.to_radians());
    }
    // The planes' axis is C 0° and 360°, both reading the one stored plane.
    let wa = integration_weights(&[0.0f64.to_radians(), 360.0f64.to_radians()], Kernel::Flat);
    let wb = integration_weights(&b, Kernel::Sin);
    let scale = p.candela_scale();
    let sum = dot4(&p.values()[..wb.len()], &wb, |v| plain_candela(v, scale));
    Some(wa.iter().map(|wa| wa * sum).sum::<f64>())
}

/// The full table's axes of a photometry (degrees, with the source of each
/// node) before any value is computed: what [`Sampler::with_interpolation`]
/// fills in and [`Sampler::interpolant_flux_of`] sums.
struct Expansion {
    a_src: Vec<(f64, Src)>,
    b_src: Vec<(f64, Src)>,
    a_kernel: Kernel,
    b_kernel: Kernel,
    periodic: bool,
    a_constant: bool,
}

impl Expansion {
    /// `None` for a dark table (an axis of fewer than two nodes).
    fn of(p: &Photometry) -> Option<Expansion> {
        let kind = p.photometric_type();
        let (ha, va) = (p.horizontal_angles(), p.vertical_angles());
        // A single angle spreads along its axis only where the zonal method
        // reads it so (the type C planes, the B/A latitude); on the other
        // axis it encloses no solid angle and the table is dark.
        let (a_src, b_src, a_kernel, b_kernel, periodic) = match kind {
            PhotometricType::C => (
                c_plane_nodes(ha, p.symmetry()),
                clip_nodes(own(va), 0.0, 180.0, false),
                Kernel::Flat,
                Kernel::Sin,
                true,
            ),
            PhotometricType::B => (
                mirrored_nodes(ha, 90.0, true),
                mirrored_nodes(va, 180.0, false),
                Kernel::Cos,
                Kernel::Flat,
                false,
            ),
            PhotometricType::A => (
                mirrored_nodes(ha, 180.0, false),
                mirrored_nodes(va, 90.0, true),
                Kernel::Flat,
                Kernel::Cos,
                false,
            ),
        };
        let a_constant = kind == PhotometricType::C && ha.len() == 1;
        (a_src.len() >= 2 && b_src.len() >= 2).then_some(Expansion {
            a_src,
            b_src,
            a_kernel,
            b_kernel,
            periodic,
            a_constant,
        })
    }

    /// Every value of the full table (absolute candela, finite, ≥ 0), `a`
    /// outer, `b` inner.
    #[inline]
    fn for_each_value(&self, p: &Photometry, mut f: impl FnMut(f64)) {
        let cd = self.candela(p);
        for (_, sa) in &self.a_src {
            for (_, sb) in &self.b_src {
                f(expanded(&cd, sa, sb));
            }
        }
    }

    /// The stored value (plane, angle) of `p` in absolute candela, ≥ 0.
    fn candela<'p>(&self, p: &'p Photometry) -> impl Fn(usize, usize) -> f64 + 'p {
        let nv = p.vertical_angles().len();
        let scale = p.candela_scale();
        let stored = p.values();
        move |h: usize, v: usize| (stored[h * nv + v] * scale).max(0.0)
    }

    fn a_radians(&self) -> Vec<f64> {
        self.a_src.iter().map(|(d, _)| d.to_radians()).collect()
    }

    fn b_radians(&self) -> Vec<f64> {
        self.b_src.iter().map(|(d, _)| d.to_radians()).collect()
    }
}

/// Σₖ term(k) for k < n: four partial sums over k mod 4, added as
/// (s₀ + s₁) + (s₂ + s₃), then the last n mod 4 terms in order. The one
/// order of every column sum of the full table's flux, so that the sampler
/// and [`Sampler::interpolant_flux_of`] agree to the bit; four chains of
/// additions overlap instead of waiting on one.
#[inline(always)]
fn sum4(n: usize, term: impl Fn(usize) -> f64) -> f64 {
    let body = n - n % 4;
    let mut acc = [0.0f64; 4];
    let mut k = 0;
    while k < body {
        for (l, acc) in acc.iter_mut().enumerate() {
            *acc += term(k + l);
        }
        k += 4;
    }
    let mut s = (acc[0] + acc[1]) + (acc[2] + acc[3]);
    for k in body..n {
        s += term(k);
    }
    s
}

/// Σⱼ column[j]·w[j] for each column of the `a`-major `values`, by [`sum4`].
fn column_sums<'v>(values: &'v [f64], w: &'v [f64]) -> impl Iterator<Item = f64> + 'v {
    values
        .chunks_exact(w.len().max(1))
        .map(move |col| dot4(col, w, |v| v))
}

/// What [`expanded`] gives at a plain node (one stored value `v`, no blend):
/// absolute candela, ≥ 0, and 0 for a value that is not finite.
#[inline(always)]
fn plain_candela(v: f64, scale: f64) -> f64 {
    let c = (v * scale).max(0.0);
    if c.is_finite() { c } else { 0.0 }
}

/// The full table's value at the nodes from `sa` (plane) and `sb` (angle),
/// from the stored candela `cd`: finite and ≥ 0.
#[inline(always)]
fn expanded(cd: &impl Fn(usize, usize) -> f64, sa: &Src, sb: &Src) -> f64 {
    let col = |h: usize| (1.0 - sb.t) * cd(h, sb.i0) + sb.t * cd(h, sb.i1);
    let v = (1.0 - sa.t) * col(sa.i0) + sa.t * col(sa.i1);
    if v.is_finite() { v.max(0.0) } else { 0.0 }
}

/// Intensity in any direction of one photometry; see the module docs.
///
/// Immutable once built, `Send + Sync`; share it by reference or `Arc`.
#[derive(Debug, Clone)]
pub struct Sampler {
    kind: PhotometricType,
    interpolation: Interpolation,
    pub(crate) a: Axis,
    pub(crate) b: Axis,
    /// Absolute candela, `a`-major: `values[i * nb + j]`.
    pub(crate) values: Vec<f64>,
    /// How directions become table angles (the type, with rotational type C
    /// apart so that its hot path never computes C).
    frame: Frame,
    /// Smooth mode: the monotone slope along `b` at every node, like `values`
    /// (empty in bilinear mode).
    b_slopes: Vec<f64>,
    max: f64,
    flux: f64,
    /// Importance-sampling tables, built on first use.
    dist: OnceLock<Option<Distribution>>,
}

impl Sampler {
    /// Builds the full table of `p` with bilinear interpolation.
    #[must_use]
    pub fn new(p: &Photometry) -> Sampler {
        Sampler::with_interpolation(p, Interpolation::Bilinear)
    }

    /// Builds the full table of `p` with the given interpolation.
    #[must_use]
    pub fn with_interpolation(p: &Photometry, interpolation: Interpolation) -> Sampler {
        let kind = p.photometric_type();
        let Some(x) = Expansion::of(p) else {
            return Sampler::dark(kind, interpolation);
        };
        let mut values = Vec::with_capacity(x.a_src.len() * x.b_src.len());
        x.for_each_value(p, |v| values.push(v));
        let a = Axis::new(x.a_radians(), x.periodic && !x.a_constant, x.a_kernel);
        let b = Axis::new(x.b_radians(), false, x.b_kernel);
        Sampler::from_parts(kind, interpolation, a, b, values, x.a_constant)
    }

    /// [`Sampler::new`]`(p).`[`total_lumens_interpolant`](Self::total_lumens_interpolant)
    /// without building the sampler: the same values summed in the same
    /// order (so the same bits), but no table, no maximum and no slopes are
    /// kept. What the readers' coarse-grid check needs.
    pub(crate) fn interpolant_flux_of(p: &Photometry) -> f64 {
        if let Some(flux) = rotational_interpolant_flux(p) {
            return flux;
        }
        let Some(x) = Expansion::of(p) else {
            // A dark sampler's flux.
            return 0.0;
        };
        let wa = integration_weights(&x.a_radians(), x.a_kernel);
        let wb = integration_weights(&x.b_radians(), x.b_kernel);
        let cd = x.candela(p);
        // A column that is a copy of one stored plane (the symmetry folds
        // make up to five of each) has the same values, so the same sum.
        let mut copies: Vec<Option<f64>> = vec![None; p.horizontal_angles().len()];
        let plain = |s: &Src| s.i0 == s.i1 && s.t.to_bits() == 0;
        // At plain nodes `expanded` reads one stored value c: (1 − 0)·c + 0·c
        // is c for every finite c ≥ 0 (a zero's sign aside, which no sum from
        // +0 keeps), and 0 for an infinite one. When the γ nodes are stored
        // angles in order, a plane's nodes are one run of its values.
        let nv = p.vertical_angles().len();
        let b0 = x.b_src.first().map_or(0, |(_, sb)| sb.i0);
        let run = x
            .b_src
            .iter()
            .enumerate()
            .all(|(k, (_, sb))| plain(sb) && sb.i0 == b0 + k);
        let (values, scale) = (p.values(), p.candela_scale());
        x.a_src
            .iter()
            .zip(&wa)
            .map(|((_, sa), wa)| {
                let plain = plain(sa);
                let known = if plain { copies[sa.i0] } else { None };
                let sum = known.unwrap_or_else(|| {
                    let sum = if plain && run {
                        let plane = &values[sa.i0 * nv + b0..][..wb.len()];
                        dot4(plane, &wb, |v| plain_candela(v, scale))
                    } else {
                        sum4(wb.len(), |k| expanded(&cd, sa, &x.b_src[k].1) * wb[k])
                    };
                    if plain {
                        copies[sa.i0] = Some(sum);
                    }
                    sum
                });
                wa * sum
            })
            .sum::<f64>()
    }

    fn from_parts(
        kind: PhotometricType,
        interpolation: Interpolation,
        a: Axis,
        b: Axis,
        values: Vec<f64>,
        a_constant: bool,
    ) -> Sampler {
        let max = values.iter().copied().fold(0.0, f64::max);
        let (wa, wb) = (
            integration_weights(&a.nodes, a.kernel),
            integration_weights(&b.nodes, b.kernel),
        );
        let nb = b.len();
        let flux = column_sums(&values, &wb)
            .zip(&wa)
            .map(|(sum, wa)| wa * sum)
            .sum::<f64>();
        let b_slopes = match interpolation {
            Interpolation::Bilinear => Vec::new(),
            Interpolation::Smooth => values
                .chunks_exact(nb)
                .flat_map(|col| b.slopes(col))
                .collect(),
        };
        let frame = match kind {
            PhotometricType::C if a_constant => Frame::Rotational,
            PhotometricType::C => Frame::C,
            PhotometricType::B => Frame::B,
            PhotometricType::A => Frame::A,
        };
        Sampler {
            kind,
            interpolation,
            a,
            b,
            values,
            frame,
            b_slopes,
            max,
            flux,
            dist: OnceLock::new(),
        }
    }

    /// A sampler that is 0 everywhere (nothing of the table lies on the sphere).
    fn dark(kind: PhotometricType, interpolation: Interpolation) -> Sampler {
        let a = Axis::new(vec![0.0, TAU], false, Kernel::Flat);
        let b = Axis::new(vec![0.0, PI], false, Kernel::Sin);
        Sampler::from_parts(kind, interpolation, a, b, vec![0.0; 4], true)
    }

    /// The photometric type of the table (and so the meaning of its axes).
    #[must_use]
    pub fn photometric_type(&self) -> PhotometricType {
        self.kind
    }

    /// The interpolation in use.
    #[must_use]
    pub fn interpolation(&self) -> Interpolation {
        self.interpolation
    }

    /// The number of nodes of the full table, `(na, nb)`.
    #[must_use]
    pub fn grid_size(&self) -> (usize, usize) {
        (self.a.len(), self.b.len())
    }

    /// The largest intensity, cd (0 for a dark table). Neither interpolation
    /// exceeds it.
    #[must_use]
    pub fn max_candela(&self) -> f64 {
        self.max
    }

    /// The flux Φ = ∮ I dΩ of the bilinear interpolant, lumens, in closed form.
    ///
    /// Per cell, the bilinear interpolant is a sum of products of linear hat
    /// functions, so Φ = Σᵢⱼ wᵢ wⱼ Iᵢⱼ with exact one-dimensional weights: ∫ hat
    /// dC (Δ/2 per end) for C and for the flat axis of B/A, and for γ
    /// ∫ (γ − γ₀)/Δ sinγ dγ = (sinγ₁ − sinγ₀)/Δ − cosγ₁ (and its mirror),
    /// for the B/A latitude the same with cos. It is 4π for I ≡ 1 on any grid,
    /// and Φ for an isotropic Φ/4π table. It differs from the industry zonal
    /// method (see `flux`) by the interpolation error only. In
    /// [`Interpolation::Smooth`] mode it is still the bilinear integral.
    #[must_use]
    pub fn total_lumens_interpolant(&self) -> f64 {
        self.flux
    }

    /// Intensity (cd) toward a direction of any length in the luminaire frame;
    /// 0 for a zero or non-finite vector and outside the measured range.
    #[must_use]
    #[inline]
    pub fn intensity(&self, dir: DVec3) -> f64 {
        self.eval(self.frame, self.interpolation, dir)
    }

    /// [`intensity`](Self::intensity) with the frame and interpolation given,
    /// so that a batch loop that passes constants compiles one straight path
    /// (the values are the same: this is the only evaluation).
    #[inline(always)]
    pub(crate) fn eval(&self, frame: Frame, interpolation: Interpolation, dir: DVec3) -> f64 {
        match self.table_angles_in(frame, dir) {
            Some((a, b)) => self.lookup_in(frame, interpolation, a, b),
            None => 0.0,
        }
    }

    /// The table angles (a, b) of a direction of any length, radians; `None`
    /// for a zero or non-finite vector. Vectors too small or too large to
    /// square are rescaled first.
    #[inline(always)]
    pub(crate) fn table_angles(&self, dir: DVec3) -> Option<(f64, f64)> {
        self.table_angles_in(self.frame, dir)
    }

    /// [`table_angles`](Self::table_angles) in a given frame (the sampler's own).
    #[inline(always)]
    fn table_angles_in(&self, frame: Frame, dir: DVec3) -> Option<(f64, f64)> {
        let d = if normal_or_above(dir.length_squared()) {
            dir
        } else {
            rescaled(dir.x, dir.y, dir.z)?
        };
        // Every angle through the table-driven atan2 (no acos/asin: a polar
        // angle is atan2 of the two legs, so no normalisation either), of a
        // finite vector, so without the guard for infinities and NaN.
        Some(match frame {
            Frame::Rotational => (0.0, polar_angle(d.x * d.x + d.y * d.y, -d.z)),
            Frame::C => {
                let c = azimuth(d.y, d.x);
                (c, polar_angle(d.x * d.x + d.y * d.y, -d.z))
            }
            // Latitudes are π/2 less the polar angle from their pole.
            Frame::B => (
                FRAC_PI_2 - polar_angle(d.x * d.x + d.z * d.z, d.y),
                atan2_finite(d.x, -d.z),
            ),
            Frame::A => (
                atan2_finite(d.y, -d.z),
                FRAC_PI_2 - polar_angle(d.y * d.y + d.z * d.z, d.x),
            ),
        })
    }

    /// [`intensity`](Self::intensity) for renderers working in f32 (computed
    /// in f64).
    #[must_use]
    #[inline]
    pub fn intensity_f32(&self, dir: Vec3) -> f32 {
        self.intensity(dir.as_dvec3()) as f32
    }

    /// Intensity (cd) at type C angles in degrees, whatever the file's type:
    /// the direction d(C, γ) of [`crate::geometry`]. Any angles are accepted
    /// (γ < 0 or > 180 turns C by 180); non-finite angles give 0. For a type C
    /// table the angles are used directly, so grid nodes give the stored
    /// value exactly.
    #[must_use]
    pub fn intensity_cgamma(&self, c_deg: f64, gamma_deg: f64) -> f64 {
        if !(c_deg.is_finite() && gamma_deg.is_finite()) {
            return 0.0;
        }
        let cg = CGamma::from_deg(c_deg, gamma_deg);
        if self.kind != PhotometricType::C {
            return self.intensity(cg.direction());
        }
        let n = cg.normalized();
        let c = if self.frame == Frame::Rotational {
            0.0
        } else {
            wrap_tau(n.c)
        };
        self.lookup(c, n.gamma)
    }

    /// Intensity (cd) at type B or A angles (H, V) in degrees: the table's own
    /// frame for a type B or A table, the type B frame for a type C table.
    /// Angles in the canonical ranges (latitude within ±90°, the other within
    /// ±180°) are used directly; others go through the direction. Non-finite
    /// angles give 0.
    #[must_use]
    pub fn intensity_hv(&self, h_deg: f64, v_deg: f64) -> f64 {
        let hv = Hv::from_deg(h_deg, v_deg);
        let lat_ok = |x: f64| (-FRAC_PI_2..=FRAC_PI_2).contains(&x);
        let lon_ok = |x: f64| (-PI..=PI).contains(&x);
        match self.kind {
            PhotometricType::B if lat_ok(hv.h) && lon_ok(hv.v) => self.lookup(hv.h, hv.v),
            PhotometricType::A if lat_ok(hv.v) && lon_ok(hv.h) => self.lookup(hv.h, hv.v),
            PhotometricType::A => self.intensity(hv.direction_a()),
            _ => self.intensity(hv.direction_b()),
        }
    }

    /// The interpolated value at table angles (a, b), radians. For a type C
    /// table `a` must lie in [0, 2π] (which every caller reduces it into).
    #[inline(always)]
    pub(crate) fn lookup(&self, a: f64, b: f64) -> f64 {
        self.lookup_in(self.frame, self.interpolation, a, b)
    }

    /// [`lookup`](Self::lookup) in a given frame and interpolation (the
    /// sampler's own).
    #[inline(always)]
    fn lookup_in(&self, frame: Frame, interpolation: Interpolation, a: f64, b: f64) -> f64 {
        let Some((j, tb)) = self.b.locate(b) else {
            return 0.0;
        };
        let (i, ta) = match frame {
            // One column: `a` plays no part.
            Frame::Rotational => return self.column(interpolation, j, tb),
            // The plane axis of type C is the whole turn [0, 2π].
            Frame::C => self.a.locate_in(a),
            Frame::A | Frame::B => match self.a.locate(a) {
                Some(c) => c,
                None => return 0.0,
            },
        };
        match interpolation {
            Interpolation::Bilinear => self.bilinear(i, ta, j, tb),
            Interpolation::Smooth => self.smooth(i, ta, j, tb),
        }
    }

    /// The first (for a rotational table, the only) `a` column at cell `j`
    /// and fraction `tb` along `b`.
    #[inline(always)]
    fn column(&self, interpolation: Interpolation, j: usize, tb: f64) -> f64 {
        match interpolation {
            Interpolation::Bilinear => {
                let v = &self.values[j..j + 2];
                (1.0 - tb) * v[0] + tb * v[1]
            }
            Interpolation::Smooth => {
                let hb = self.b.nodes[j + 1] - self.b.nodes[j];
                self.smooth_column(0, j, hb, tb)
            }
        }
    }

    #[inline(always)]
    fn bilinear(&self, i: usize, ta: f64, j: usize, tb: f64) -> f64 {
        let nb = self.b.len();
        // The four corners lie in one slice: one bounds check, not four.
        let r0 = i * nb + j;
        let v = &self.values[r0..r0 + nb + 2];
        let c0 = (1.0 - tb) * v[0] + tb * v[1];
        let c1 = (1.0 - tb) * v[nb] + tb * v[nb + 1];
        (1.0 - ta) * c0 + ta * c1
    }

    fn smooth(&self, i: usize, ta: f64, j: usize, tb: f64) -> f64 {
        let hb = self.b.nodes[j + 1] - self.b.nodes[j];
        let column = |k: usize| self.smooth_column(k, j, hb, tb);
        let a = &self.a;
        let al = a.neighbour(i as isize - 1);
        let ar = a.neighbour(i as isize + 2);
        monotone_cubic(
            al.map(|(k, x)| (x, column(k))),
            (a.nodes[i], column(i)),
            (a.nodes[i + 1], column(i + 1)),
            ar.map(|(k, x)| (x, column(k))),
            ta,
        )
    }

    /// Column `k` (a fixed `a` node) along `b` in cell `j`, with the
    /// precomputed slopes.
    #[inline(always)]
    fn smooth_column(&self, k: usize, j: usize, hb: f64, tb: f64) -> f64 {
        let r = k * self.b.len() + j;
        let (y, m) = (&self.values, &self.b_slopes);
        hermite(y[r], y[r + 1], m[r] * hb, m[r + 1] * hb, tb)
    }

    /// The importance-sampling distribution, if the table carries any flux;
    /// built on the first call.
    pub(crate) fn distribution(&self) -> Option<&Distribution> {
        self.dist
            .get_or_init(|| Distribution::new(&self.a, &self.b, &self.values))
            .as_ref()
    }

    /// Builds the importance-sampling tables now rather than on the first
    /// [`Sampler::sample_direction`] or [`Sampler::pdf`], so that no later
    /// call allocates (renderers call it once before their sampling loop).
    pub fn prepare_importance(&self) {
        let _ = self.distribution();
    }
}

/// Monotone cubic Hermite on [x1, x2] at fraction `t`, slopes from the
/// neighbours (Fritsch–Carlson conditions through the Fritsch–Butland/Brodlie
/// harmonic mean; the one-sided secant at an end). The result is clamped to
/// [min(y1, y2), max(y1, y2)], which the slopes already guarantee up to
/// rounding.
#[inline(always)]
fn monotone_cubic(
    left: Option<(f64, f64)>,
    (x1, y1): (f64, f64),
    (x2, y2): (f64, f64),
    right: Option<(f64, f64)>,
    t: f64,
) -> f64 {
    let h = x2 - x1;
    let d = (y2 - y1) / h;
    let m1 = left.map_or(d, |(x0, y0)| {
        harmonic_slope(x1 - x0, (y1 - y0) / (x1 - x0), h, d)
    });
    let m2 = right.map_or(d, |(x3, y3)| {
        harmonic_slope(h, d, x3 - x2, (y3 - y2) / (x3 - x2))
    });
    hermite(y1, y2, m1 * h, m2 * h, t)
}

/// The cubic Hermite on [0, 1] through y1, y2 with end tangents d1, d2
/// (slopes × interval), clamped to [min(y1, y2), max(y1, y2)].
#[inline(always)]
fn hermite(y1: f64, y2: f64, d1: f64, d2: f64, t: f64) -> f64 {
    let t2 = t * t;
    let t3 = t2 * t;
    let h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
    let h10 = t3 - 2.0 * t2 + t;
    let h01 = 3.0 * t2 - 2.0 * t3;
    let h11 = t3 - t2;
    let y = h00 * y1 + h10 * d1 + h01 * y2 + h11 * d2;
    // Tangents of values near f64::MAX can overflow to NaN: fall back to linear.
    let y = if y.is_nan() { y1 + t * (y2 - y1) } else { y };
    y.clamp(y1.min(y2), y1.max(y2))
}

/// The node slope between secants `dl` (interval `hl`) and `dr` (interval
/// `hr`): 0 at an extremum, else the weighted harmonic mean
/// (w1 + w2)/(w1/dl + w2/dr), w1 = 2hr + hl, w2 = hr + 2hl, which stays within
/// 3× either secant and so keeps both intervals monotone.
#[inline]
fn harmonic_slope(hl: f64, dl: f64, hr: f64, dr: f64) -> f64 {
    // Also 0 for NaN secants.
    if dl * dr <= 0.0 || (dl * dr).is_nan() {
        return 0.0;
    }
    let w1 = 2.0 * hr + hl;
    let w2 = hr + 2.0 * hl;
    // (w1 + w2)/(w1/dl + w2/dr) with one division.
    (w1 + w2) * dl * dr / (w1 * dr + w2 * dl)
}

/// A direction too short or too long to square, scaled so that its largest
/// component is ±1; `None` for zero, infinite or NaN vectors. (Components
/// rather than a `DVec3`, which would be passed through memory and so make
/// every caller spill its direction, cold path or not.)
#[cold]
#[inline(never)]
fn rescaled(x: f64, y: f64, z: f64) -> Option<DVec3> {
    let dir = DVec3::new(x, y, z);
    let m = dir.abs().max_element();
    (dir.is_finite() && m > 0.0).then(|| dir / m)
}

fn own(angles: &[f64]) -> Vec<(f64, usize)> {
    angles.iter().copied().zip(0..).collect()
}

/// The full type C plane axis over [0, 360] (degrees) with the source of
/// each node, by the folding rules of the module docs.
fn c_plane_nodes(c: &[f64], symmetry: Symmetry) -> Vec<(f64, Src)> {
    if c.len() == 1 {
        return vec![(0.0, Src::one(0)), (360.0, Src::one(0))];
    }
    let mut ext: Vec<(f64, usize)> = Vec::with_capacity(c.len() * 5);
    let mut add = |f: &dyn Fn(f64) -> f64| ext.extend(c.iter().zip(0..).map(|(&x, k)| (f(x), k)));
    match symmetry {
        Symmetry::Quadrant => {
            add(&|x| x);
            add(&|x| 180.0 - x);
            add(&|x| 180.0 + x);
            add(&|x| 360.0 - x);
            add(&|x| -x);
        }
        Symmetry::BilateralC0C180 => {
            add(&|x| x);
            add(&|x| 360.0 - x);
            add(&|x| -x);
        }
        Symmetry::BilateralC90C270 => {
            add(&|x| x);
            add(&|x| 180.0 - x);
            add(&|x| 540.0 - x);
        }
        _ => {
            let r = |x: f64| {
                let r = x.rem_euclid(360.0);
                if 360.0 - r < crate::model::ANGLE_TOLERANCE_DEG {
                    0.0
                } else {
                    r
                }
            };
            add(&|x| r(x));
            add(&|x| r(x) - 360.0);
            add(&|x| r(x) + 360.0);
        }
    }
    clip_nodes(ext, 0.0, 360.0, false)
}

/// A type B/A axis: mirrored (I(−x) = I(x)) when the stored angles start at
/// 0 or above, then clipped to [−limit, limit] degrees. A single angle spans
/// the whole axis when `spread` (the latitude), else it leaves one node (a
/// dark table).
fn mirrored_nodes(angles: &[f64], limit: f64, spread: bool) -> Vec<(f64, Src)> {
    let mut ext = own(angles);
    if angles.len() > 1 && angles[0] >= -crate::model::ANGLE_TOLERANCE_DEG {
        ext.extend(angles.iter().zip(0..).map(|(&x, k)| (-x, k)));
    }
    clip_nodes(ext, -limit, limit, spread && angles.len() == 1)
}

/// `x`, or the end `lo` or `hi` it lies within
/// [`crate::model::ANGLE_TOLERANCE_DEG`] of.
#[inline]
fn snapped(x: f64, lo: f64, hi: f64) -> f64 {
    if (x - lo).abs() < crate::model::ANGLE_TOLERANCE_DEG {
        lo
    } else if (x - hi).abs() < crate::model::ANGLE_TOLERANCE_DEG {
        hi
    } else {
        x
    }
}

/// Sorts nodes (keeping the first of nodes closer than [`crate::model::ANGLE_TOLERANCE_DEG`]),
/// keeps those in [lo, hi] and adds interpolated nodes where the stored range
/// crosses an end. A single stored angle (`constant`) spans the whole range.
fn clip_nodes(mut ext: Vec<(f64, usize)>, lo: f64, hi: f64, constant: bool) -> Vec<(f64, Src)> {
    if constant {
        let k = ext.first().map_or(0, |e| e.1);
        return vec![(lo, Src::one(k)), (hi, Src::one(k))];
    }
    // Stable, so a list already in order (the measured angles) is left as
    // it is: the test saves the sort.
    if !ext.is_sorted_by(|x, y| x.0.total_cmp(&y.0).is_le()) {
        ext.sort_by(|x, y| x.0.total_cmp(&y.0));
    }
    ext.dedup_by(|later, earlier| (later.0 - earlier.0).abs() < crate::model::ANGLE_TOLERANCE_DEG);
    for e in &mut ext {
        e.0 = snapped(e.0, lo, hi);
    }
    let mut out = Vec::with_capacity(ext.len() + 2);
    for (k, &(x, s)) in ext.iter().enumerate() {
        if let Some(&(xp, sp)) = k.checked_sub(1).map(|p| &ext[p]) {
            for end in [lo, hi] {
                if xp < end && end < x {
                    let t = (end - xp) / (x - xp);
                    out.push((end, Src { i0: sp, i1: s, t }));
                }
            }
        }
        if (lo..=hi).contains(&x) {
            out.push((x, Src::one(s)));
        }
    }
    out
}

#[cfg(test)]
mod tests;
