//! IES roadway classification: vertical class (short, medium, long) and
//! lateral type (I, II, III, IV, V, VS) of a luminaire that lights the ground.
//!
//! # Geometry
//!
//! The luminaire hangs one mounting height (MH) above flat ground; every
//! length here is in MH. The road runs along the luminaire's C0–C180 plane
//! turned so that the street side is centred on `street_side_c_deg`
//! (default 90°: street toward C90, road along C0–C180, as in
//! [`crate::rating::bug`]). A direction d below the horizon lands at the
//! ground point (dₓ, d_y)/(−d_z); its coordinates are **along** the road
//! (the component toward C = street − 90°) and **across** it (toward the
//! street side, positive on the street, negative on the house side).
//!
//! # The reading implemented
//!
//! 1. **Maximum candela.** The largest intensity among the table's nodes
//!    below the horizon (γ < 90°; the bilinear interpolant has its maxima at
//!    nodes). When several nodes tie (to 1 part in 10⁹), the one that lands
//!    farthest along the road is taken; a rotationally symmetric table (one
//!    plane) lands its peak cone along the road. Its ground point is
//!    [`RoadwayClass::max_point`].
//! 2. **Vertical class** from |along| of that point: short 1.0–2.25 MH,
//!    medium 2.25–3.75, long 3.75–6.0 (lower ends inclusive); below 1.0 is
//!    reported as very short, beyond 6.0 as very long (outside the three
//!    classes; their lateral range is 0–1.0 and 6.0 out to the edge of the
//!    scan).
//! 3. **Half-maximum trace.** The ground curve where I = Imax/2, found as
//!    every crossing of Imax/2 along rays from the point under the
//!    luminaire, every [`RAY_STEP_DEG`] of azimuth, sampled every
//!    [`GAMMA_STEP_DEG`] of γ up to [`GAMMA_MAX_DEG`] and refined by bisection,
//!    plus its crossings of the lines across the road at the two ends of the
//!    vertical class's range (both directions along the road), so the
//!    trace's extent inside the range is found where the range cuts it.
//!    Where the half-maximum area runs past γ = [`GAMMA_MAX_DEG`] on a ray,
//!    the trace is closed by the ray's end point (28.6 MH out).
//! 4. **Types V and VS first.** Along each ray the outermost crossing gives
//!    the outer radius ρ(φ) of the half-maximum area. If every ray has one and
//!    min ρ / max ρ ≥ [`CIRCULAR_MIN_RATIO`], the type is V (circular). Else,
//!    if ρ(φ) fits a square centred under the luminaire (ρ·max(|cos(φ − θ)|,
//!    |sin(φ − θ)|) constant for some orientation θ) within
//!    [`SQUARE_TOLERANCE`] everywhere, the type is VS.
//! 5. **Types I–IV** from the **street reach**: the largest *across* of the
//!    trace points whose |along| lies in the vertical class's range: up to
//!    1.0 MH type I, up to 1.75 type II, up to 2.75 type III, beyond type IV
//!    (the boundaries belong to the narrower type). Only the street side
//!    counts; a trace that stays on the house side is type I.
//!
//! A luminaire that sends nothing below the horizon has no classification
//! (`None`).
//!
//! # Example
//!
//! ```
//! use gonio::rating::roadway::{LateralType, roadway_class};
//!
//! // A Lambertian downlight: its half-maximum area is the disc γ ≤ 60°
//! // (radius tan 60° ≈ 1.73 MH) round the nadir, so it is circular.
//! let p = gonio::synth::lambertian(1000.0, 5.0)?;
//! let c = roadway_class(&p)?.expect("it lights the ground");
//! assert_eq!(c.lateral, LateralType::V);
//! assert!((c.trace[0].along_mh.hypot(c.trace[0].across_mh) - 3f64.sqrt()).abs() < 0.01);
//! # Ok::<(), gonio::Error>(())
//! ```

use std::fmt;

/// The default C angle (degrees) of the middle of the street side: C90.
pub const DEFAULT_STREET_SIDE_C_DEG: f64 = 90.0;

use glam::DVec3;

use crate::error::{Error, Result};
use crate::geometry::{CGamma, Hv};
use crate::model::{PhotometricType, Photometry};
use crate::sample::Sampler;

/// Azimuth step of the rays of the half-maximum trace, degrees.
pub const RAY_STEP_DEG: f64 = 0.5;
/// γ step along a ray before bisection, degrees.
pub const GAMMA_STEP_DEG: f64 = 0.25;
/// The farthest γ a ray reaches, degrees (tan 88° ≈ 28.6 MH).
pub const GAMMA_MAX_DEG: f64 = 88.0;
/// Type V when the outer half-maximum radius varies less than this ratio.
pub const CIRCULAR_MIN_RATIO: f64 = 0.9;
/// Type VS when the outer radius is within this fraction of a square.
pub const SQUARE_TOLERANCE: f64 = 0.1;

/// Step (MH) of the scan across the road at the ends of the class range.
const ACROSS_STEP_MH: f64 = 0.02;
/// Bisection steps on a crossing.
const BISECTIONS: u32 = 40;

/// Where the maximum candela lands along the road.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum VerticalClass {
    /// Below 1.0 MH (outside the three IES classes).
    VeryShort,
    /// 1.0–2.25 MH.
    Short,
    /// 2.25–3.75 MH.
    Medium,
    /// 3.75–6.0 MH.
    Long,
    /// Beyond 6.0 MH (outside the three IES classes).
    VeryLong,
}

impl VerticalClass {
    /// The class of a distance along the road, MH.
    #[must_use]
    pub fn of_distance_mh(along_mh: f64) -> VerticalClass {
        let d = along_mh.abs();
        if d < 1.0 {
            VerticalClass::VeryShort
        } else if d < 2.25 {
            VerticalClass::Short
        } else if d < 3.75 {
            VerticalClass::Medium
        } else if d <= 6.0 {
            VerticalClass::Long
        } else {
            VerticalClass::VeryLong
        }
    }

    /// The range along the road (MH) in which the lateral type is read.
    #[must_use]
    pub fn range_mh(self) -> (f64, f64) {
        match self {
            VerticalClass::VeryShort => (0.0, 1.0),
            VerticalClass::Short => (1.0, 2.25),
            VerticalClass::Medium => (2.25, 3.75),
            VerticalClass::Long => (3.75, 6.0),
            VerticalClass::VeryLong => (6.0, GAMMA_MAX_DEG.to_radians().tan()),
        }
    }

    /// `very short`, `short`, `medium`, `long` or `very long`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            VerticalClass::VeryShort => "very short",
            VerticalClass::Short => "short",
            VerticalClass::Medium => "medium",
            VerticalClass::Long => "long",
            VerticalClass::VeryLong => "very long",
        }
    }
}

/// The IES lateral distribution type.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub enum LateralType {
    /// Street reach up to 1.0 MH.
    I,
    /// Up to 1.75 MH.
    II,
    /// Up to 2.75 MH.
    III,
    /// Beyond 2.75 MH.
    IV,
    /// Circular symmetry.
    V,
    /// Square symmetry.
    VS,
}

impl LateralType {
    /// The type of a street reach (MH) of an asymmetric trace.
    #[must_use]
    pub fn of_reach_mh(reach_mh: f64) -> LateralType {
        if reach_mh <= 1.0 {
            LateralType::I
        } else if reach_mh <= 1.75 {
            LateralType::II
        } else if reach_mh <= 2.75 {
            LateralType::III
        } else {
            LateralType::IV
        }
    }

    /// `I`, `II`, `III`, `IV`, `V` or `VS`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            LateralType::I => "I",
            LateralType::II => "II",
            LateralType::III => "III",
            LateralType::IV => "IV",
            LateralType::V => "V",
            LateralType::VS => "VS",
        }
    }
}

impl fmt::Display for VerticalClass {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl fmt::Display for LateralType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A point on the ground, in mounting heights.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct GroundPoint {
    /// Along the road (toward C = street − 90°), MH.
    pub along_mh: f64,
    /// Across the road, positive toward the street side, MH.
    pub across_mh: f64,
}

/// The roadway classification of a luminaire and the evidence for it.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct RoadwayClass {
    /// Vertical class.
    pub vertical: VerticalClass,
    /// Lateral type.
    pub lateral: LateralType,
    /// The street side used, degrees of C.
    pub street_side_c_deg: f64,
    /// The maximum intensity below the horizon, cd.
    pub max_candela: f64,
    /// Its direction as type C angles `[C, γ]`, degrees.
    pub max_direction_deg: [f64; 2],
    /// Where it lands on the ground.
    pub max_point: GroundPoint,
    /// The level of the trace, cd (half the maximum).
    pub half_max_candela: f64,
    /// The range along the road in which the lateral type was read, MH.
    pub range_mh: [f64; 2],
    /// The largest *across* of the trace within that range, MH.
    pub street_reach_mh: f64,
    /// The trace point that has it (`None` when no trace point lies in the range).
    pub reach_point: Option<GroundPoint>,
    /// min/max of the outer half-maximum radius over all azimuths (`None` when
    /// some ray never reaches half the maximum).
    pub roundness: Option<f64>,
    /// The largest relative deviation of the outer radius from the best
    /// centred square (`None` as for `roundness`).
    pub square_deviation: Option<f64>,
    /// The half-maximum trace: points on the ground where I = Imax/2, in
    /// order of azimuth about the point under the luminaire.
    pub trace: Vec<GroundPoint>,
}

impl RoadwayClass {
    /// E.g. `Type II, short`.
    #[must_use]
    pub fn label(&self) -> String {
        format!("Type {}, {}", self.lateral.name(), self.vertical.name())
    }
}

impl fmt::Display for RoadwayClass {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.label())
    }
}

/// The classification with the street toward C90; `None` for a luminaire
/// that sends nothing below the horizon.
pub fn roadway_class(p: &Photometry) -> Result<Option<RoadwayClass>> {
    roadway_class_with(p, DEFAULT_STREET_SIDE_C_DEG)
}

/// The classification with the street side centred on `street_side_c_deg`.
///
/// Refuses a non-finite angle with [`Error::Argument`].
pub fn roadway_class_with(p: &Photometry, street_side_c_deg: f64) -> Result<Option<RoadwayClass>> {
    roadway_class_of(&Sampler::new(p), street_side_c_deg)
}

/// The road frame: unit vectors along and across the road in the
/// luminaire's horizontal plane.
#[derive(Debug, Clone, Copy)]
struct Road {
    along: (f64, f64),
    across: (f64, f64),
}

impl Road {
    fn new(street_side_c_deg: f64) -> Road {
        let (sy, sx) = street_side_c_deg.to_radians().sin_cos();
        Road {
            along: (sy, -sx),
            across: (sx, sy),
        }
    }

    /// The ground point of luminaire-frame ground coordinates (x, y).
    fn point(self, x: f64, y: f64) -> GroundPoint {
        GroundPoint {
            along_mh: x * self.along.0 + y * self.along.1,
            across_mh: x * self.across.0 + y * self.across.1,
        }
    }

    /// The luminaire-frame direction toward a ground point.
    fn direction(self, g: GroundPoint) -> DVec3 {
        DVec3::new(
            g.along_mh * self.along.0 + g.across_mh * self.across.0,
            g.along_mh * self.along.1 + g.across_mh * self.across.1,
            -1.0,
        )
    }
}

/// [`roadway_class_with`] on an existing sampler. The peak is read from its
/// table nodes and the trace through [`Sampler::intensity`], so a sampler in
/// smooth mode traces its smooth interpolant.
pub fn roadway_class_of(s: &Sampler, street_side_c_deg: f64) -> Result<Option<RoadwayClass>> {
    if !street_side_c_deg.is_finite() {
        return Err(Error::Argument(format!(
            "street side must be a finite C angle, got {street_side_c_deg}"
        )));
    }
    let road = Road::new(street_side_c_deg);
    let Some((max, dir, max_point)) = peak(s, road) else {
        return Ok(None);
    };
    let half = 0.5 * max;
    let vertical = VerticalClass::of_distance_mh(max_point.along_mh);
    let (lo, hi) = vertical.range_mh();

    let (mut trace, outer) = ray_trace(s, road, half);
    for end in [lo, hi] {
        for sign in [1.0, -1.0] {
            if end == 0.0 && sign < 0.0 {
                continue;
            }
            across_crossings(s, road, half, sign * end, &mut trace);
        }
    }
    // By angle, then distance: the keys once per point rather than twice per
    // comparison (the same stable sort on the same keys, so the same order).
    let mut keyed: Vec<((f64, f64), GroundPoint)> = trace
        .into_iter()
        .map(|g| {
            (
                (g.across_mh.atan2(g.along_mh), g.along_mh.hypot(g.across_mh)),
                g,
            )
        })
        .collect();
    keyed.sort_by(|(a, _), (b, _)| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let trace: Vec<GroundPoint> = keyed.into_iter().map(|(_, g)| g).collect();

    let slack = 1e-9;
    let reach_point = trace
        .iter()
        .filter(|g| (lo - slack..=hi + slack).contains(&g.along_mh.abs()))
        .copied()
        .max_by(|p, q| p.across_mh.total_cmp(&q.across_mh));
    let street_reach_mh = reach_point.map_or(max_point.across_mh, |g| g.across_mh);

    let (roundness, square_deviation) = match &outer {
        Some(rho) => (Some(roundness_of(rho)), Some(square_deviation_of(rho))),
        None => (None, None),
    };
    let lateral = if roundness.is_some_and(|r| r >= CIRCULAR_MIN_RATIO) {
        LateralType::V
    } else if square_deviation.is_some_and(|d| d <= SQUARE_TOLERANCE) {
        LateralType::VS
    } else {
        LateralType::of_reach_mh(street_reach_mh)
    };
    let (c, g) = crate::geometry::cgamma_deg(dir).unwrap_or((0.0, 0.0));
    Ok(Some(RoadwayClass {
        vertical,
        lateral,
        street_side_c_deg,
        max_candela: max,
        max_direction_deg: [c, g],
        max_point,
        half_max_candela: half,
        range_mh: [lo, hi],
        street_reach_mh,
        reach_point,
        roundness,
        square_deviation,
        trace,
    }))
}

/// The largest intensity among the table nodes below the horizon, its
/// direction and its ground point (ties: the farthest along the road); `None`
/// when it is 0.
fn peak(s: &Sampler, road: Road) -> Option<(f64, DVec3, GroundPoint)> {
    let (a, b) = (&s.a, &s.b);
    let nb = b.len();
    let kind = s.photometric_type();
    let rotational =
        kind == PhotometricType::C && a.len() == 2 && s.values[..nb] == s.values[nb..2 * nb];
    let dir = |x: f64, y: f64| match kind {
        PhotometricType::C => CGamma::new(x, y).direction(),
        PhotometricType::B => Hv::new(x, y).direction_b(),
        PhotometricType::A => Hv::new(x, y).direction_a(),
    };
    let below = |d: DVec3| -d.z > 1e-12 * d.length();
    let mut max = 0.0_f64;
    for (i, &x) in a.nodes.iter().enumerate() {
        for (j, &y) in b.nodes.iter().enumerate() {
            let v = s.values[i * nb + j];
            if v > max && below(dir(x, y)) {
                max = v;
            }
        }
    }
    if max <= 0.0 || !max.is_finite() {
        return None;
    }
    let tie = max * (1.0 - 1e-9);
    let mut best: Option<(f64, DVec3, GroundPoint)> = None;
    for (i, &x) in a.nodes.iter().enumerate() {
        for (j, &y) in b.nodes.iter().enumerate() {
            let d = dir(x, y);
            if s.values[i * nb + j] < tie || !below(d) {
                continue;
            }
            let (gx, gy) = (d.x / -d.z, d.y / -d.z);
            let g = if rotational {
                GroundPoint {
                    along_mh: gx.hypot(gy),
                    across_mh: 0.0,
                }
            } else {
                road.point(gx, gy)
            };
            if best.is_none_or(|(_, _, b)| g.along_mh.abs() > b.along_mh.abs()) {
                best = Some((max, d, g));
            }
        }
    }
    best
}

/// Every crossing of `half` along rays from the nadir, and the outer radius
/// of each ray (`None` when some ray never reaches `half`).
///
/// A rotationally symmetric table has the same crossings on every ray, so
/// it is scanned once.
fn ray_trace(s: &Sampler, road: Road, half: f64) -> (Vec<GroundPoint>, Option<Vec<f64>>) {
    let rays = (360.0 / RAY_STEP_DEG).round() as usize;
    let nb = s.b.len();
    let rotational = s.photometric_type() == PhotometricType::C
        && s.a.len() == 2
        && s.values[..nb] == s.values[nb..2 * nb];
    let first = rotational.then(|| ray_crossings(s, 0.0, half));
    let mut trace = Vec::new();
    let mut outer = Some(Vec::with_capacity(rays));
    for r in 0..rays {
        let c = r as f64 * RAY_STEP_DEG;
        let scanned;
        let (radii, ray_outer) = match &first {
            Some(once) => once,
            None => {
                scanned = ray_crossings(s, c, half);
                &scanned
            }
        };
        let (sc, cc) = c.to_radians().sin_cos();
        trace.extend(radii.iter().map(|&rho| road.point(rho * cc, rho * sc)));
        match (ray_outer, outer.as_mut()) {
            (Some(rho), Some(o)) => o.push(*rho),
            _ => outer = None,
        }
    }
    (trace, outer)
}

/// The ground radii (tan γ) where the intensity along the ray at `c_deg`
/// crosses `half`, nearest first, and the outermost radius at which it
/// leaves the half-maximum area (cut at [`GAMMA_MAX_DEG`] when it does not).
fn ray_crossings(s: &Sampler, c_deg: f64, half: f64) -> (Vec<f64>, Option<f64>) {
    let steps = (GAMMA_MAX_DEG / GAMMA_STEP_DEG).round() as usize;
    let f = |g: f64| s.intensity_cgamma(c_deg, g) >= half;
    let mut radii = Vec::new();
    let mut prev = f(0.0);
    let mut ray_outer: Option<f64> = None;
    for k in 1..=steps {
        let g1 = k as f64 * GAMMA_STEP_DEG;
        let now = f(g1);
        if now != prev {
            let g = bisect(&f, g1 - GAMMA_STEP_DEG, g1, prev);
            let rho = g.to_radians().tan();
            radii.push(rho);
            if prev {
                ray_outer = Some(rho);
            }
        }
        prev = now;
    }
    if prev {
        // The half-maximum area runs past the scan: cut it at its edge.
        let rho = GAMMA_MAX_DEG.to_radians().tan();
        radii.push(rho);
        ray_outer = Some(rho);
    }
    (radii, ray_outer)
}

/// The point in [x0, x1] where `inside` changes from `at_x0`, by bisection.
fn bisect(inside: &impl Fn(f64) -> bool, mut x0: f64, mut x1: f64, at_x0: bool) -> f64 {
    for _ in 0..BISECTIONS {
        let m = 0.5 * (x0 + x1);
        if inside(m) == at_x0 {
            x0 = m;
        } else {
            x1 = m;
        }
    }
    0.5 * (x0 + x1)
}

/// Crossings of `half` on the line across the road at `along` (MH).
fn across_crossings(s: &Sampler, road: Road, half: f64, along: f64, trace: &mut Vec<GroundPoint>) {
    let far = GAMMA_MAX_DEG.to_radians().tan();
    let n = (2.0 * far / ACROSS_STEP_MH).ceil() as usize;
    let at = |y: f64| {
        road.direction(GroundPoint {
            along_mh: along,
            across_mh: y,
        })
    };
    let inside = |y: f64| s.intensity(at(y)) >= half;
    // The scan's points in one batch lookup (the same values as one by
    // one); the bisections look up their own.
    let dirs: Vec<DVec3> = (0..=n)
        .map(|k| at(-far + k as f64 * ACROSS_STEP_MH))
        .collect();
    let mut candela = vec![0.0; dirs.len()];
    // The lengths agree by construction, so this cannot refuse.
    let _ = s.intensity_batch_f64(&dirs, &mut candela);
    let mut prev = candela[0] >= half;
    for (k, &cd) in candela.iter().enumerate().skip(1) {
        let y1 = -far + k as f64 * ACROSS_STEP_MH;
        let now = cd >= half;
        if now != prev {
            let y = bisect(&inside, y1 - ACROSS_STEP_MH, y1, prev);
            trace.push(GroundPoint {
                along_mh: along,
                across_mh: y,
            });
        }
        prev = now;
    }
}

fn roundness_of(rho: &[f64]) -> f64 {
    let (lo, hi) = rho.iter().fold((f64::INFINITY, 0.0_f64), |(lo, hi), &r| {
        (lo.min(r), hi.max(r))
    });
    if hi > 0.0 { lo / hi } else { 0.0 }
}

/// The smallest and largest of `r[k]·w[k]` (∞ and 0 for none), by four
/// running pairs (no dependency from one product to the next).
fn extremes(r: &[f64], w: &[f64]) -> (f64, f64) {
    let mut lo = [f64::INFINITY; 4];
    let mut hi = [0.0_f64; 4];
    let mut rc = r.chunks_exact(4);
    let mut wc = w.chunks_exact(4);
    for (r4, w4) in (&mut rc).zip(&mut wc) {
        for l in 0..4 {
            let x = r4[l] * w4[l];
            lo[l] = lo[l].min(x);
            hi[l] = hi[l].max(x);
        }
    }
    for (&r1, &w1) in rc.remainder().iter().zip(wc.remainder()) {
        let x = r1 * w1;
        lo[0] = lo[0].min(x);
        hi[0] = hi[0].max(x);
    }
    (
        lo[0].min(lo[1]).min(lo[2].min(lo[3])),
        hi[0].max(hi[1]).max(hi[2].max(hi[3])),
    )
}

/// The smallest, over square orientations every degree, of the largest
/// relative deviation of the outer radius from a centred square.
///
/// `rho` holds one radius per ray, every [`RAY_STEP_DEG`] round the turn.
/// A centred square's radius along φ is proportional to 1 / max(|cos φ|,
/// |sin φ|); the profile max(|cos|, |sin|) is tabulated once at the ray
/// angles, and a square turned by t° reads it shifted by t / [`RAY_STEP_DEG`]
/// rays.
fn square_deviation_of(rho: &[f64]) -> f64 {
    let n = rho.len();
    let profile: Vec<f64> = (0..n)
        .map(|m| {
            let phi = (m as f64 * RAY_STEP_DEG).to_radians();
            phi.cos().abs().max(phi.sin().abs())
        })
        .collect();
    let rays_per_degree = (1.0 / RAY_STEP_DEG).round() as usize;
    let mut best = f64::INFINITY;
    for t in 0..90 {
        // φ = k·step − t°: ray k reads the profile at (k − shift) modulo
        // the turn, in two runs without a modulo. The smallest and largest
        // product are exact whatever the order, so four running pairs.
        let shift = (t * rays_per_degree) % n.max(1);
        let (lo, hi) = extremes(&rho[..shift], &profile[n - shift..]);
        let (lo2, hi2) = extremes(&rho[shift..], &profile[..n - shift]);
        let (lo, hi) = (lo.min(lo2), hi.max(hi2));
        // The half side that minimises the largest relative deviation.
        let a = 0.5 * (lo + hi);
        if a > 0.0 {
            best = best.min((hi - a) / a);
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::synth::{HorizontalRange, Layout, from_fn};

    /// The one-ray shortcut for a rotational table gives exactly the trace
    /// of scanning every ray.
    #[test]
    fn rotational_tables_trace_one_ray_for_all() {
        let layout = Layout::uniform(2.5, HorizontalRange::Single, 0.0).unwrap();
        // A batwing: half maximum crossed twice along each ray.
        let p = from_fn(&layout, |_, g| {
            let g = g.to_radians();
            if g < std::f64::consts::FRAC_PI_2 {
                100.0 + 900.0 * (2.0 * g).sin().powi(2)
            } else {
                0.0
            }
        })
        .unwrap();
        let s = Sampler::new(&p);
        let road = Road::new(DEFAULT_STREET_SIDE_C_DEG);
        let half = 0.5 * s.max_candela();
        let (trace, outer) = ray_trace(&s, road, half);
        let rays = (360.0 / RAY_STEP_DEG).round() as usize;
        let mut want = Vec::new();
        for r in 0..rays {
            let c = r as f64 * RAY_STEP_DEG;
            let (radii, _) = ray_crossings(&s, c, half);
            let (sc, cc) = c.to_radians().sin_cos();
            want.extend(radii.iter().map(|&rho| road.point(rho * cc, rho * sc)));
        }
        assert_eq!(trace.len(), want.len());
        assert!(trace.len() >= 2 * rays, "two crossings per ray");
        for (a, b) in trace.iter().zip(&want) {
            assert!((a.along_mh - b.along_mh).abs() < 1e-12);
            assert!((a.across_mh - b.across_mh).abs() < 1e-12);
        }
        assert_eq!(outer.map(|o| o.len()), Some(rays));
    }
}
