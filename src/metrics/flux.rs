//! Luminous flux of a candela table by the industry zonal method, and the
//! ratios built on it (LOR, DLOR, ULOR, DFF).
//!
//! # Method
//!
//! Φ = ∮ I dΩ with dΩ = sinγ dγ dC (type C). Per stored plane, each vertical
//! interval [γ₁, γ₂] contributes (I₁ + I₂)/2 · (cosγ₁ − cosγ₂) per radian of C
//! (the trapezoid on I against cosγ, which is exact for I linear in cosγ, so
//! isotropic and Lambertian tables integrate exactly). The planes combine by
//! the trapezoid over C on the stored range, in radians, and the symmetry
//! (ARCHITECTURE.md, *Symmetry*) extends the result to 360°:
//!
//! | stored planes | factor |
//! |---|---|
//! | one (rotational) | 2π × the plane |
//! | 0–90 (quadrant) | 4 × trapezoid over 0–90 |
//! | 0–180, 90–270 | 2 × trapezoid over the range |
//! | 0–360 (or any 360° span) | trapezoid over the range, the closing plane read as the first (its values are not used, as in the sampler) |
//! | 0–(360 − Δ) | trapezoid, plus the wrap interval from the last plane to 360 = the first plane |
//!
//! A single vertical angle encloses no solid angle: such a table gives 0 lm
//! (and the sampler is dark too; see [`crate::sample`]).
//!
//! Angles may be spaced unevenly on both axes. Vertical ranges 0–90, 90–180
//! or partial ones integrate what is stored (the intensity is zero outside).
//! Negative candela values count as 0, and so do angles that are not
//! directions (γ outside 0–180; for B/A, H beyond ±90°). A type C range wider
//! than 360° is integrated as stored. This is what Photometric Toolbox
//! reports, to about 0.01 lm.
//!
//! Type B (ARCHITECTURE.md, *Frames*: d(H, V) = (cosH·sinV, sinH, −cosH·cosV); dΩ = cosH dH
//! dV): each cell contributes the mean of its four corners × ΔV · (sinH₂ −
//! sinH₁). A stored H range starting at 0 or above is mirrored (H → −H) and a
//! V range starting at 0 or above is mirrored (V → −V): each doubles the
//! integral. A mirrored range that starts above 0 (H 1–90) also covers the gap
//! between its mirror images (−1 to 1), as one interval whose ends are both
//! the first stored angle, as the sampler interpolates it. One stored
//! H plane is taken to hold for every H (∫cosH dH over ±90° = 2).
//!
//! Type A ([`crate::geometry`]: d(H, V) = (sinV, cosV·sinH, −cosV·cosH);
//! dΩ = cosV dH dV) has V as its latitude where type B has H: its table is
//! integrated transposed, as type B (each cell: the mean of its corners × ΔH
//! · (sinV₂ − sinV₁)). The two directions differ only by swapping x and y,
//! which keeps the flux and the sign of z, so the downward/upward split of a
//! type A table is at |H| = 90°. (This one case allocates the transposed
//! table.)
//!
//! # Cost
//!
//! The integral is a weighted sum Σⱼ wⱼ Σₖ eₖ · max(Iⱼₖ, 0), with no
//! allocation and no trigonometry per call. For type C the cosines of the
//! vertical angles and the whole sphere's weights eₖ are made once, with the
//! [`Photometry`] (they depend on its angles alone), so a call is the dot
//! products; for types B and A the weights are computed per call, in a fixed
//! stack buffer. The plane weights wⱼ are a few additions each. A band of a
//! type C table (a hemisphere, a CIE cone, a zone) takes the whole sphere's
//! weights inside it and 0 outside: only the angles next to its two edges
//! are clipped, into the stack buffer.

use crate::model::CandelaTable;
use crate::model::vertical::{Span, dot4};
use std::f64::consts::TAU;

use crate::error::{Warning, WarningCode};
use crate::model::{Header, PhotometricType, Photometry, Symmetry};

/// How many vertical weights are computed at a time (on the stack).
const CHUNK: usize = 64;

/// A band of vertical angles whose flux is wanted: γ ∈ [lo, hi] for type C,
/// |V| ∈ [lo, hi] for types B and A (degrees).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Band {
    lo_deg: f64,
    hi_deg: f64,
    cos_lo: f64,
    cos_hi: f64,
}

impl Band {
    /// Every vertical angle.
    pub(crate) const ALL: Band = Band {
        lo_deg: f64::NEG_INFINITY,
        hi_deg: f64::INFINITY,
        cos_lo: 1.0,
        cos_hi: -1.0,
    };

    /// The band [lo, hi] in degrees.
    pub(crate) fn new(lo_deg: f64, hi_deg: f64) -> Band {
        Band {
            lo_deg,
            hi_deg,
            cos_lo: lo_deg.to_radians().cos(),
            cos_hi: hi_deg.to_radians().cos(),
        }
    }

    /// Whether this is [`Band::ALL`].
    fn is_all(&self) -> bool {
        self.lo_deg == f64::NEG_INFINITY && self.hi_deg == f64::INFINITY
    }

    /// Weights on I₁ and I₂ of the type C interval [g1, g2] (cosines c1, c2)
    /// clipped to the band, with I linear in γ inside the interval.
    #[inline]
    fn c_interval(&self, g1: f64, g2: f64, c1: f64, c2: f64) -> (f64, f64) {
        if g2 <= self.lo_deg || g1 >= self.hi_deg {
            return (0.0, 0.0);
        }
        if g1 >= self.lo_deg && g2 <= self.hi_deg {
            let h = 0.5 * (c1 - c2);
            return (h, h);
        }
        let (a, ca) = if g1 < self.lo_deg {
            (self.lo_deg, self.cos_lo)
        } else {
            (g1, c1)
        };
        let (b, cb) = if g2 > self.hi_deg {
            (self.hi_deg, self.cos_hi)
        } else {
            (g2, c2)
        };
        let span = g2 - g1;
        let (ta, tb) = ((a - g1) / span, (b - g1) / span);
        let d = 0.5 * (ca - cb);
        (d * (2.0 - ta - tb), d * (ta + tb))
    }

    /// Weights on the two V ends of a type B/A cell edge [v1, v2]: half the
    /// part of ΔV (radians) whose |V| lies in the band, each.
    #[inline]
    fn b_interval(&self, v1: f64, v2: f64) -> (f64, f64) {
        let overlap = |lo: f64, hi: f64| (v2.min(hi) - v1.max(lo)).max(0.0);
        let lo = self.lo_deg.max(0.0);
        let inside = if lo <= 0.0 {
            overlap(-self.hi_deg, self.hi_deg)
        } else {
            overlap(lo, self.hi_deg) + overlap(-self.hi_deg, -lo)
        };
        let h = 0.5 * inside.to_radians();
        (h, h)
    }
}

/// Flux (lm) of `p` in each band, by the zonal method of the module docs.
pub(crate) fn integrate<const Z: usize>(p: &Photometry, bands: &[Band; Z]) -> [f64; Z] {
    if p.photometric_type() == PhotometricType::A {
        if let Some(t) = type_a_as_type_b(p) {
            return integrate(&t, bands);
        }
    }
    let v = p.vertical_angles();
    let h = p.horizontal_angles();
    let nv = v.len();
    let ty = p.photometric_type();
    let sym = p.symmetry();
    let scale = p.candela_scale();
    let values = p.values();
    // Type B/A: a V range that starts at 0 is mirrored to negative V.
    let v_factor = match ty {
        PhotometricType::C => 1.0,
        PhotometricType::B | PhotometricType::A => {
            if v[0] >= -crate::model::ANGLE_TOLERANCE_DEG {
                2.0
            } else {
                1.0
            }
        }
    };

    // Type C: each band's first angle ≥ lo and first > hi, for `c_band_weights`.
    let edges = bands.map(|band| {
        if band.is_all() || ty != PhotometricType::C {
            (0, nv)
        } else {
            (
                v.partition_point(|&x| x < band.lo_deg),
                v.partition_point(|&x| x <= band.hi_deg),
            )
        }
    });
    let mut total = [0.0; Z];
    let mut weights = [[0.0f64; CHUNK]; Z];
    // Type C: the cosines and the whole sphere's weights, made with the
    // photometry; the whole sphere's band reads its weights from there.
    let zonal = p.vertical_weights();
    let from_all = bands.map(|band| ty == PhotometricType::C && band.is_all());
    let cos_at = |k: usize| zonal.cosine(k);
    let mut start = 0;
    while start < nv {
        let len = CHUNK.min(nv - start);
        // The index range of non-zero weights per band, so that narrow zones
        // cost only their own width.
        let mut live = [(0usize, 0usize); Z];
        // Bands whose weights in this chunk are the whole sphere's (no edge
        // of theirs falls in it): they read those, not a row of their own.
        let mut reads_whole = from_all;
        let whole = if ty == PhotometricType::C {
            zonal.span(start, len)
        } else {
            Span::default()
        };
        for ((((row, band), live), &edges), reads_whole) in weights
            .iter_mut()
            .zip(bands)
            .zip(&mut live)
            .zip(&edges)
            .zip(&mut reads_whole)
        {
            if ty == PhotometricType::C {
                // Every band takes the whole sphere's weights where it holds
                // both intervals next to an angle.
                *live = if band.is_all() {
                    whole.live
                } else {
                    match c_band_weights(band, edges, v, &cos_at, start, whole, &mut row[..len]) {
                        ChunkWeights::Row(live) => live,
                        ChunkWeights::Whole(live) => {
                            *reads_whole = true;
                            live
                        }
                    }
                };
                continue;
            }
            // Types B and A: every angle by the clipped interval formula.
            let (mut lo, mut hi) = (len, 0);
            for (i, slot) in row[..len].iter_mut().enumerate() {
                let k = start + i;
                let mut e = 0.0;
                if k > 0 {
                    e += band.b_interval(v[k - 1], v[k]).1;
                } else if v_factor == 2.0 && nv > 1 && v[0] > 0.0 {
                    // A mirrored range that starts above 0 (V 1–90): the gap
                    // between −V₀ and V₀ is one more interval, both of whose
                    // ends are this angle (as the sampler interpolates it).
                    e += band.b_interval(-v[0], v[0]).0;
                }
                if k + 1 < nv {
                    e += band.b_interval(v[k], v[k + 1]).0;
                }
                *slot = e * v_factor;
                if e != 0.0 {
                    lo = lo.min(i);
                    hi = i + 1;
                }
            }
            *live = if lo < hi { (lo, hi) } else { (0, 0) };
        }
        // Band z's weights in this chunk, over the range it reads.
        let band_weights = |z: usize| {
            let (lo, hi) = live[z];
            let e = if reads_whole[z] {
                &whole.weights[lo..hi]
            } else {
                &weights[z][lo..hi]
            };
            (lo..hi, e)
        };
        if h.len() == 1 {
            // One plane (a rotational table) is read as it is stored.
            let w = horizontal_weight(ty, sym, h, 0);
            let plane = &values[start..start + len];
            for (z, total) in total.iter_mut().enumerate() {
                let (range, e) = band_weights(z);
                if !range.is_empty() {
                    *total += w * dot4(&plane[range], e, |i| (i * scale).max(0.0));
                }
            }
        } else {
            // Several planes are first weighted into one column,
            // Σⱼ wⱼ·max(Iⱼₖ, 0) at each angle k of the range some band reads,
            // so that each band then costs its own width once, not once per
            // plane.
            let (lo, hi) = live
                .iter()
                .filter(|(lo, hi)| lo < hi)
                .fold((len, 0), |(a, b), &(lo, hi)| (a.min(lo), b.max(hi)));
            if lo < hi {
                let mut column = [0.0f64; CHUNK];
                let sum = &mut column[lo..hi];
                for j in 0..h.len() {
                    let w = horizontal_weight(ty, sym, h, j);
                    if w == 0.0 {
                        continue;
                    }
                    let plane = &values[j * nv + start + lo..j * nv + start + hi];
                    for (c, &i) in sum.iter_mut().zip(plane) {
                        *c += w * (i * scale).max(0.0);
                    }
                }
                for (z, total) in total.iter_mut().enumerate() {
                    let (range, e) = band_weights(z);
                    if !range.is_empty() {
                        *total += dot4(&column[range], e, |c| c);
                    }
                }
            }
        }
        start += len;
    }
    total
}

/// The type C weights of `band` for the angles `start..start + row.len()`
/// of `v` and the range of non-zero ones: what [`clipped_c_weight`] gives
/// every angle, with the same bits, but with its clipping tests only for the
/// few angles next to the band's edges. An angle both of whose
/// intervals lie outside the band weighs 0; one both of whose intervals lie
/// inside weighs what it does for the whole sphere (`all`, from
/// [`all_weights`]: the same operations). With `a` the first angle ≥ lo and
/// `b` the first > hi (`edges`), interval m = [v_m, v_m+1] lies inside for
/// a ≤ m ≤ b − 2 and outside for m + 1 < a or m ≥ b, so angles up to a − 2
/// and from b + 1 on weigh 0 and angles a + 1 ..= b − 2 take `all`.
///
/// Only the weights inside the returned range are written (the sums read no
/// other): those outside it are 0, and `row` keeps whatever it held there.
/// When neither edge falls in the chunk, nothing is written: the band's
/// weights there are the whole sphere's, and [`ChunkWeights::Whole`] says so.
fn c_band_weights(
    band: &Band,
    (a, b): (usize, usize),
    v: &[f64],
    cos_at: &impl Fn(usize) -> f64,
    start: usize,
    whole: Span<'_>,
    row: &mut [f64],
) -> ChunkWeights {
    let all = whole.weights;
    let len = row.len();
    // Angle k as an index into the chunk, clamped to it.
    let local = |k: usize| k.saturating_sub(start).min(len);
    // Non-zero weights only in g0..g1; the whole sphere's in w0..w1 (empty
    // when the band holds no interval whole).
    let (g0, g1) = (local(a.saturating_sub(1)), local(b + 1));
    // Bands rise (lo < hi, so a ≤ b); kept ordered anyway, so that no band
    // can make a slice index run backwards.
    let g1 = g1.max(g0);
    let (w0, w1) = (local(a + 1), local(b.saturating_sub(1)));
    let (w0, w1) = if w0 < w1 { (w0, w1) } else { (g1, g1) };
    if g0 == w0 && w1 == g1 {
        // No clipped angle here: the whole sphere's weights on w0..w1, 0
        // outside.
        return ChunkWeights::Whole(if whole.gapless {
            let (lo, hi) = whole.live;
            let (i0, i1) = (lo.max(w0), hi.min(w1));
            if i0 < i1 { (i0, i1) } else { (0, 0) }
        } else {
            nonzero_range(&all[w0..w1], w0)
        });
    }
    row[w0..w1].copy_from_slice(&all[w0..w1]);
    for i in (g0..w0).chain(w1..g1) {
        row[i] = clipped_c_weight(band, v, cos_at, start + i);
    }
    if whole.gapless {
        let (lo, hi) = whole.live;
        // The non-zero weights of `all` are exactly lo..hi, so those of
        // w0..w1 are its part of that range: only the clipped angles at
        // either end are looked at.
        let (i0, i1) = (lo.max(w0), hi.min(w1));
        let first = (g0..w0)
            .find(|&i| row[i] != 0.0)
            .or((i0 < i1).then_some(i0))
            .or_else(|| (w1..g1).find(|&i| row[i] != 0.0));
        let last = (w1..g1)
            .rev()
            .find(|&i| row[i] != 0.0)
            .or((i0 < i1).then(|| i1 - 1))
            .or_else(|| (g0..w0).rev().find(|&i| row[i] != 0.0));
        return ChunkWeights::Row(match (first, last) {
            (Some(first), Some(last)) => (first, last + 1),
            _ => (0, 0),
        });
    }
    ChunkWeights::Row(nonzero_range(&row[g0..g1], g0))
}

/// Where a band's weights for one chunk are, with the range of the non-zero
/// ones (indices into the chunk; (0, 0) when none is).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum ChunkWeights {
    /// In the band's own row.
    Row((usize, usize)),
    /// The whole sphere's weights (the row is not written).
    Whole((usize, usize)),
}

/// The range of the non-zero entries of `span`, offset by `at`; (0, 0) when
/// none is.
fn nonzero_range(span: &[f64], at: usize) -> (usize, usize) {
    match (
        span.iter().position(|&e| e != 0.0),
        span.iter().rposition(|&e| e != 0.0),
    ) {
        (Some(lo), Some(hi)) => (at + lo, at + hi + 1),
        _ => (0, 0),
    }
}

/// The weight of type C angle k in `band` by the clipped interval formula:
/// the parts of its two intervals (one at either end of the table) that lie
/// in the band, with I linear in γ across each.
#[inline]
fn clipped_c_weight(band: &Band, v: &[f64], cos_at: &impl Fn(usize) -> f64, k: usize) -> f64 {
    let mut e = 0.0;
    if k > 0 {
        e += band.c_interval(v[k - 1], v[k], cos_at(k - 1), cos_at(k)).1;
    }
    if k + 1 < v.len() {
        e += band.c_interval(v[k], v[k + 1], cos_at(k), cos_at(k + 1)).0;
    }
    e
}

/// A type A table transposed into type B (H ↔ V), whose directions are the
/// type A ones with x and y swapped (see the module docs).
fn type_a_as_type_b(p: &Photometry) -> Option<Photometry> {
    let (v, h) = (p.vertical_angles(), p.horizontal_angles());
    let (nv, nh) = (v.len(), h.len());
    let values = p.values();
    let mut t = Vec::with_capacity(values.len());
    for k in 0..nv {
        t.extend((0..nh).map(|j| values[j * nv + k]));
    }
    Photometry::new(
        CandelaTable {
            photometric_type: PhotometricType::B,
            vertical_angles: h.to_vec(),
            horizontal_angles: v.to_vec(),
            values: t,
        },
        p.header().clone(),
    )
    .ok()
}

/// The weight of stored plane `j` in the combination over the horizontal
/// angle, symmetry extension included (radians for type C; ΔsinH for B/A).
fn horizontal_weight(ty: PhotometricType, sym: Symmetry, h: &[f64], j: usize) -> f64 {
    let n = h.len();
    if n == 1 {
        return match ty {
            PhotometricType::C => TAU,
            PhotometricType::B | PhotometricType::A => 2.0,
        };
    }
    match ty {
        PhotometricType::C => {
            let left = if j > 0 { h[j] - h[j - 1] } else { 0.0 };
            let right = if j + 1 < n { h[j + 1] - h[j] } else { 0.0 };
            let w = 0.5 * (left + right);
            let w = match sym {
                Symmetry::Quadrant => 4.0 * w,
                Symmetry::BilateralC0C180 | Symmetry::BilateralC90C270 => 2.0 * w,
                _ if crate::model::closes_the_circle(h) => {
                    // A closing plane 360° after the first is the first
                    // plane's direction: its half interval counts with the
                    // first plane's values (as the sampler reads it), and the
                    // plane itself weighs nothing.
                    if j == 0 {
                        0.5 * ((h[1] - h[0]) + (h[n - 1] - h[n - 2]))
                    } else if j == n - 1 {
                        0.0
                    } else {
                        w
                    }
                }
                _ => {
                    // Periodic: the wrap interval from the last plane to the
                    // first + 360.
                    let gap = (h[0] + 360.0 - h[n - 1]).max(0.0);
                    if j == 0 || j == n - 1 {
                        w + 0.5 * gap
                    } else {
                        w
                    }
                }
            };
            w.to_radians()
        }
        PhotometricType::B | PhotometricType::A => {
            // H beyond ±90° repeats directions (cosH < 0): clamped, it weighs 0.
            let s = |i: usize| h[i].clamp(-90.0, 90.0).to_radians().sin();
            let mirrored = h[0] >= -crate::model::ANGLE_TOLERANCE_DEG;
            let left = if j > 0 {
                s(j) - s(j - 1)
            } else if mirrored && h[0] > 0.0 {
                // A mirrored range that starts above 0 (H 1–90): the gap
                // from −H₀ to H₀ is one more interval with this plane at
                // both ends, as the sampler interpolates it.
                2.0 * s(0)
            } else {
                0.0
            };
            let right = if j + 1 < n { s(j + 1) - s(j) } else { 0.0 };
            let mirror = if mirrored { 2.0 } else { 1.0 };
            0.5 * (left + right) * mirror
        }
    }
}

/// How far (relative) the zonal total and the integral of the interpolant
/// may differ before [`table_warnings`] says the grid is too coarse.
pub const ZONAL_INTERPOLANT_TOLERANCE: f64 = 0.01;

/// Warnings about how the edges and the resolution of the table are read,
/// the same in the flux, the sampler and the conversions (the readers add
/// them to what they return):
///
/// * a single vertical angle (type C γ, type B V; type A H) encloses no solid
///   angle: 0 lm, and the sampler is dark;
/// * a mirrored type B/A range that starts above 0 (H 1–90): the gap between
///   its mirror images holds the first stored angle's values;
/// * the zonal total and the exact integral of the interpolated intensity
///   (what the sampler, the grids and the conversions use) differ by more
///   than [`ZONAL_INTERPOLANT_TOLERANCE`]: the grid is too coarse for the
///   zonal method (the zonal total is still what gonio reports).
#[must_use]
pub fn table_warnings(p: &Photometry) -> Vec<Warning> {
    let mut out = Vec::new();
    let (v, h) = (p.vertical_angles(), p.horizontal_angles());
    let ty = p.photometric_type();
    let (single, what) = match ty {
        PhotometricType::A => (h.len() == 1, "horizontal angle (H)"),
        PhotometricType::B => (v.len() == 1, "vertical angle (V)"),
        PhotometricType::C => (v.len() == 1, "vertical angle (γ)"),
    };
    if single {
        out.push(Warning::general(
            WarningCode::NoSolidAngle,
            format!(
                "only one {what}: the table encloses no solid angle and is read as dark (0 lm) \
             everywhere"
            ),
        ));
    }
    if ty != PhotometricType::C {
        for (what, a) in [("H", h), ("V", v)] {
            if a.len() > 1 && a[0] > crate::model::ANGLE_TOLERANCE_DEG {
                out.push(Warning::general(
                    WarningCode::MirroredGap,
                    format!(
                        "the {what} angles start at {0}°: mirrored to −{what}, the gap from −{0}° \
                     to {0}° takes the values at {0}°",
                        a[0]
                    ),
                ));
            }
        }
    }
    let rated = match p.header() {
        Header::Ies(h) => match h.lumens_per_lamp {
            crate::model::LampLumens::Rated(lm) => lm * h.lamp_count,
            crate::model::LampLumens::Absolute => 0.0,
        },
        Header::Ldt(h) => h.lamp_sets.first().map_or(0.0, |s| s.flux_lumens),
    };
    if !p.is_absolute() && rated > 0.0 && rated < crate::model::MIN_LAMP_LUMENS {
        out.push(Warning::general(
            WarningCode::TinyLampLumens,
            format!(
                "lamp lumens {rated:e} are below {:e} lm: read as unrated (LOR and the other \
             ratios to the lamp flux are undefined)",
                crate::model::MIN_LAMP_LUMENS
            ),
        ));
    }
    let zonal = total_lumens(p);
    let exact = crate::sample::Sampler::interpolant_flux_of(p);
    let big = zonal.max(exact);
    if big > 0.0 && (zonal - exact).abs() > ZONAL_INTERPOLANT_TOLERANCE * big {
        out.push(Warning::general(
            WarningCode::CoarseGrid,
            format!(
                "the angle grid is too coarse for the zonal method: the zonal total {zonal:.1} lm \
             (reported) and the integral of the interpolated intensity {exact:.1} lm (used for \
             samples, grids and conversions) differ by {:.1} %",
                100.0 * (exact - zonal) / zonal.max(f64::MIN_POSITIVE)
            ),
        ));
    }
    out
}

/// Total luminous flux Φ of the luminaire in lumens (absolute candela), by
/// the industry zonal method of the module docs.
///
/// Matches Photometric Toolbox to about 0.01 lm. Always ≥ 0 and finite for a
/// table [`Photometry::new`] accepts. Does not allocate (but for
/// type A, see the module docs).
///
/// ```
/// let lambertian = gonio::synth::lambertian(1000.0, 5.0)?;
/// let phi = gonio::metrics::total_lumens(&lambertian);
/// assert!((phi - 1000.0).abs() < 1e-9); // exact: I is linear in cosγ
/// # Ok::<(), gonio::Error>(())
/// ```
#[must_use]
pub fn total_lumens(p: &Photometry) -> f64 {
    integrate(p, &[Band::ALL])[0]
}

/// The luminaire flux split into the lower and upper hemispheres.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct FluxSplit {
    /// Flux below the horizontal (γ < 90° for type C), lumens.
    pub downward_lumens: f64,
    /// Flux above the horizontal (γ > 90° for type C), lumens.
    pub upward_lumens: f64,
}

impl FluxSplit {
    /// Downward plus upward flux, lumens.
    #[must_use]
    pub fn total(self) -> f64 {
        self.downward_lumens + self.upward_lumens
    }

    /// DFF: the downward share Φ_down / (Φ_down + Φ_up), `None` for a dark table.
    #[must_use]
    pub fn downward_fraction(self) -> Option<f64> {
        let t = self.total();
        (t > 0.0).then(|| self.downward_lumens / t)
    }
}

/// Downward and upward flux in lumens.
///
/// Type C splits at γ = 90°; an interval that straddles 90° is divided with I
/// interpolated linearly in γ (so the two parts add up to
/// [`total_lumens`] exactly whenever 90° is a stored angle, and to within the
/// interpolation otherwise). Types B and A split by the sign of the z
/// component of the direction: with the beam axis at the nadir, z < 0 exactly
/// where |V| < 90° for type B (|H| < 90° for type A, whose latitude is V), so
/// the split is at 90° there and a cell straddling it is divided in
/// proportion to ΔV (ΔH). A type B table with V within ±90° (type A: H) is
/// all downward.
#[must_use]
pub fn flux_split(p: &Photometry) -> FluxSplit {
    let [down, up] = integrate(
        p,
        &[
            Band::new(f64::NEG_INFINITY, 90.0),
            Band::new(90.0, f64::INFINITY),
        ],
    );
    FluxSplit {
        downward_lumens: down,
        upward_lumens: up,
    }
}

/// [`total_lumens`], [`flux_split`] and [`crate::metrics::cie_flux_code`] from
/// one pass over the table, with the same values (each band's sum is the
/// same sequence of operations whichever bands go with it).
pub(crate) fn table_fluxes(p: &Photometry) -> (f64, FluxSplit, Option<super::CieFluxCode>) {
    let split = |down_lumens, up_lumens| FluxSplit {
        downward_lumens: down_lumens,
        upward_lumens: up_lumens,
    };
    if p.photometric_type() == PhotometricType::C {
        let [c1, c2, c3, down, up] = super::flux_code::code_bands();
        let [all, c1, c2, c3, down, up] = integrate(p, &[Band::ALL, c1, c2, c3, down, up]);
        let code = super::flux_code::code_of(p, [c1, c2, c3], down, up);
        (all, split(down, up), code)
    } else {
        let [all, down, up] = integrate(
            p,
            &[
                Band::ALL,
                Band::new(f64::NEG_INFINITY, 90.0),
                Band::new(90.0, f64::INFINITY),
            ],
        );
        (all, split(down, up), None)
    }
}

/// LOR: luminaire flux / rated lamp flux; `None` for absolute photometry (or
/// lamp lumens ≤ 0).
#[must_use]
pub fn lor(p: &Photometry) -> Option<f64> {
    ratio(total_lumens(p), p)
}

/// DLOR: downward luminaire flux / rated lamp flux; `None` when absolute.
#[must_use]
pub fn dlor(p: &Photometry) -> Option<f64> {
    ratio(flux_split(p).downward_lumens, p)
}

/// ULOR: upward luminaire flux / rated lamp flux; `None` when absolute.
#[must_use]
pub fn ulor(p: &Photometry) -> Option<f64> {
    ratio(flux_split(p).upward_lumens, p)
}

/// DFF, the downward flux fraction Φ_down/Φ (0–1); `None` for a dark table.
///
/// Defined for absolute photometry too.
#[must_use]
pub fn downward_fraction(p: &Photometry) -> Option<f64> {
    flux_split(p).downward_fraction()
}

/// `lumens` as a share of the rated lamp flux; `None` for absolute photometry
/// (or lamp lumens ≤ 0).
pub(crate) fn ratio(lumens: f64, p: &Photometry) -> Option<f64> {
    p.lamp_lumens()
        .filter(|&lamp| lamp.is_finite() && lamp > 0.0)
        .map(|lamp| lumens / lamp)
}

/// How far (in percentage points) a EULUMDAT header's LORL or DFF may be from
/// the computed value before [`check_ldt_ratios`] warns.
pub const LDT_RATIO_TOLERANCE_POINTS: f64 = 2.0;

/// Compares a EULUMDAT header's LORL (line 23) and DFF (line 22) with the
/// values computed from the table; a warning for each that differs by more
/// than [`LDT_RATIO_TOLERANCE_POINTS`] percentage points.
///
/// The difference is absolute, in percentage points (|header % − computed %|),
/// not relative: both are already percentages, and a relative test would flag
/// harmless rounding on a small DFF of a mostly upward luminaire. LORL is
/// checked only for relative photometry (absolute files have no lamp flux to
/// compare with); nothing is checked for IES headers or a dark table.
#[must_use]
pub fn check_ldt_ratios(p: &Photometry) -> Vec<Warning> {
    let Header::Ldt(h) = p.header() else {
        return Vec::new();
    };
    let split = flux_split(p);
    let mut warnings = Vec::new();
    let mut compare = |what: &str, line: u32, header: f64, computed: f64| {
        let diff = header - computed;
        // Written so that NaN (a corrupt header field) warns too.
        let within = diff.abs() <= LDT_RATIO_TOLERANCE_POINTS;
        if !within {
            warnings.push(Warning::at(
                line,
                WarningCode::RatioMismatch,
                format!(
                    "{what} in the header is {header:.2} %, the table gives {computed:.2} % \
                     ({diff:+.2} points, more than {LDT_RATIO_TOLERANCE_POINTS})"
                ),
            ));
        }
    };
    if !p.is_absolute() {
        if let Some(lor) = ratio(split.total(), p) {
            compare("LORL", 23, h.lorl_percent, 100.0 * lor);
        }
    }
    if let Some(dff) = split.downward_fraction() {
        compare("DFF", 22, h.dff_percent, 100.0 * dff);
    }
    warnings
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::vertical::{all_weights, chunk_cosines, cos_deg};
    use crate::model::{Isym, Ityp, LampLumens, LdtHeader, LdtLampSet};
    use crate::synth::{self, HorizontalRange, Layout};
    use proptest::prelude::*;
    use std::f64::consts::PI;

    /// Relative agreement between layouts that encode the same function.
    const LAYOUT_REL_EPS: f64 = 1e-9;
    /// Relative agreement with a closed form for steps ≤ 2.5° (the brief's 0.2 %).
    const CLOSED_FORM_REL_EPS: f64 = 2e-3;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs().max(1e-300)
    }

    #[track_caller]
    fn assert_rel(got: f64, want: f64, eps: f64, what: &str) {
        let r = rel(got, want);
        assert!(
            r <= eps,
            "{what}: got {got}, want {want}, relative difference {r:e} > eps {eps:e}"
        );
    }

    const ALL_RANGES: [HorizontalRange; 6] = [
        HorizontalRange::Single,
        HorizontalRange::Quadrant,
        HorizontalRange::C0C180,
        HorizontalRange::C90C270,
        HorizontalRange::Full,
        HorizontalRange::FullOpen,
    ];

    /// γ 0–180 unevenly: steps cycle through 0.4, 1 and 0.7 × `max_step`,
    /// with 90° kept as a sample.
    fn uneven_vertical(max_step: f64) -> Vec<f64> {
        let mut v = vec![0.0];
        for end in [90.0, 180.0] {
            let mut i = 0;
            loop {
                let last = *v.last().unwrap();
                let next = last + max_step * [0.4, 1.0, 0.7][i % 3];
                i += 1;
                if next >= end - 0.1 * max_step {
                    v.push(end);
                    break;
                }
                v.push(next);
            }
        }
        v
    }

    /// Every type C layout (uniform and uneven γ) whose range suits `ranges`.
    fn layouts(ranges: &[HorizontalRange], v_step: f64, h_step: f64) -> Vec<(String, Layout)> {
        let mut out = Vec::new();
        for &r in ranges {
            let uniform = Layout::uniform(v_step, r, h_step).unwrap();
            let uneven = Layout::new(uneven_vertical(v_step), uniform.horizontal.clone());
            out.push((format!("{r:?} uniform"), uniform));
            out.push((format!("{r:?} uneven"), uneven));
        }
        out
    }

    fn check_everywhere(
        ranges: &[HorizontalRange],
        v_step: f64,
        h_step: f64,
        closed_form: f64,
        f: impl Fn(f64, f64) -> f64 + Copy,
    ) {
        let mut first: Option<(String, f64)> = None;
        for (name, layout) in layouts(ranges, v_step, h_step) {
            let p = synth::from_fn(&layout, f).unwrap();
            let phi = total_lumens(&p);
            assert_rel(phi, closed_form, CLOSED_FORM_REL_EPS, &name);
            // Same vertical sampling ⇒ the layouts must agree to rounding.
            if let Some((n0, phi0)) = &first {
                if name.ends_with("uniform") {
                    assert_rel(phi, *phi0, LAYOUT_REL_EPS, &format!("{name} vs {n0}"));
                }
            } else {
                first = Some((name, phi));
            }
        }
    }

    fn cos_pow(g: f64, s: f64) -> f64 {
        g.to_radians().cos().max(0.0).powf(s)
    }

    #[test]
    fn isotropic_in_every_layout() {
        check_everywhere(&ALL_RANGES, 2.5, 15.0, 4.0 * PI * 10.0, |_, _| 10.0);
    }

    #[test]
    fn lambertian_in_every_layout() {
        check_everywhere(&ALL_RANGES, 2.5, 15.0, PI * 100.0, |_, g| {
            100.0 * cos_pow(g, 1.0)
        });
    }

    #[test]
    fn cos_power_in_every_layout() {
        // The zonal trapezoid errs by about s·Δγ²/6 relative (Δγ in radians):
        // 0.63 % for s = 20 at 2.5°, so that narrow spot is sampled at 1°.
        for (s, v_step) in [(1.0, 2.5), (5.0, 2.5), (20.0, 1.0)] {
            // ∫ cosˢγ sinγ dγ dC over the lower hemisphere = 2π/(s+1).
            let want = 50.0 * TAU / (s + 1.0);
            check_everywhere(&ALL_RANGES, v_step, 15.0, want, move |_, g| {
                50.0 * cos_pow(g, s)
            });
        }
    }

    #[test]
    fn c_varying_quadrant_symmetric_in_every_layout() {
        // I = I0·(1 + 0.5·cos2C)·cosγ (γ ≤ 90): symmetric about C0–C180 and
        // C90–C270. Φ = I0 · ∫(1 + 0.5cos2C)dC · ∫cosγ sinγ dγ = I0·2π·½ = π·I0.
        let i0 = 200.0;
        let f =
            move |c: f64, g: f64| i0 * (1.0 + 0.5 * (2.0 * c.to_radians()).cos()) * cos_pow(g, 1.0);
        check_everywhere(&ALL_RANGES[1..], 2.5, 5.0, PI * i0, f);
    }

    #[test]
    fn c_asymmetric_in_full_layouts() {
        // I = I0·(1 + 0.4·cosC + 0.3·sin(C + γ))·cosγ: no symmetry. Φ = π·I0
        // because the C-dependent terms integrate to 0 over a full turn.
        let i0 = 300.0;
        let f = move |c: f64, g: f64| {
            i0 * (1.0 + 0.4 * c.to_radians().cos() + 0.3 * (c + g).to_radians().sin())
                * cos_pow(g, 1.0)
        };
        check_everywhere(
            &[HorizontalRange::Full, HorizontalRange::FullOpen],
            2.5,
            5.0,
            PI * i0,
            f,
        );
        // And a symmetric layout must NOT reproduce it (the test can fail).
        let half = Layout::uniform(2.5, HorizontalRange::C0C180, 5.0).unwrap();
        let wrong = total_lumens(&synth::from_fn(&half, f).unwrap());
        let r = rel(wrong, PI * i0);
        assert!(
            r > 0.01,
            "a C0–C180 encoding of an asymmetric profile should differ, rel {r:e}"
        );
    }

    #[test]
    fn uneven_c_planes() {
        // Quadrant with uneven C steps (2.5° and 5°) of the cos2C profile.
        let mut h = vec![0.0];
        while *h.last().unwrap() < 90.0 {
            let last = *h.last().unwrap();
            h.push(last + if h.len() % 2 == 0 { 2.5 } else { 5.0 });
        }
        *h.last_mut().unwrap() = 90.0;
        let i0 = 200.0;
        let f =
            move |c: f64, g: f64| i0 * (1.0 + 0.5 * (2.0 * c.to_radians()).cos()) * cos_pow(g, 1.0);
        let p = synth::from_fn(&Layout::new(uneven_vertical(2.5), h), f).unwrap();
        assert_eq!(p.symmetry(), Symmetry::Quadrant);
        assert_rel(
            total_lumens(&p),
            PI * i0,
            CLOSED_FORM_REL_EPS,
            "uneven C quadrant",
        );
    }

    #[test]
    fn partial_vertical_ranges() {
        // Uplight I = I0·(−cosγ) on 90–180 only; Lambertian on 0–90 only.
        let up = Layout::uniform_range(90.0, 180.0, 2.5, HorizontalRange::Quadrant, 15.0).unwrap();
        let p = synth::from_fn(&up, |_, g| -100.0 * g.to_radians().cos()).unwrap();
        assert_rel(total_lumens(&p), PI * 100.0, 1e-12, "uplight 90–180");
        let s = flux_split(&p);
        assert!(
            s.downward_lumens.abs() < 1e-9,
            "no downward flux: {}",
            s.downward_lumens
        );
        let down = Layout::uniform_range(0.0, 90.0, 2.5, HorizontalRange::C90C270, 15.0).unwrap();
        let p = synth::from_fn(&down, |_, g| 100.0 * cos_pow(g, 1.0)).unwrap();
        assert_rel(total_lumens(&p), PI * 100.0, 1e-12, "downlight 0–90");
        // A single stored γ (no interval) carries no flux.
        let dot = synth::from_fn(&Layout::new(vec![0.0], vec![0.0]), |_, _| 5.0).unwrap();
        assert_eq!(total_lumens(&dot), 0.0);
    }

    #[test]
    fn negative_candela_counts_as_zero() {
        let l = Layout::uniform(5.0, HorizontalRange::Single, 0.0).unwrap();
        // Negative above the horizontal: as if 0 there.
        let p = synth::from_fn(&l, |_, g| 100.0 * g.to_radians().cos()).unwrap();
        assert_rel(total_lumens(&p), PI * 100.0, 1e-12, "clamped");
    }

    #[test]
    fn bands_by_edges_match_hemispheres_and_survive_a_falling_band() {
        // 10° steps: the hemispheres of a Lambertian (I = 100 cos γ below,
        // 0 above) are π·100 and 0, and a band that falls (no public call
        // makes one) gives a number, not a panic.
        let l = Layout::uniform(10.0, HorizontalRange::Single, 0.0).unwrap();
        let p = synth::from_fn(&l, |_, g| (100.0 * g.to_radians().cos()).max(0.0)).unwrap();
        let [down, up, falling] = integrate(
            &p,
            &[
                Band::new(f64::NEG_INFINITY, 90.0),
                Band::new(90.0, f64::INFINITY),
                Band::new(120.0, 30.0),
            ],
        );
        assert_rel(down, PI * 100.0, 1e-2, "down");
        // cos 90° in f64 is 6·10⁻¹⁷: the stored value at 90° is not quite 0.
        assert!(up.abs() < 1e-12, "up {up}");
        assert_eq!(down + up, total_lumens(&p));
        assert!(falling.is_finite());
    }

    fn type_b(layout: &Layout, f: impl FnMut(f64, f64) -> f64) -> Photometry {
        synth::from_fn_with(
            layout,
            PhotometricType::B,
            LampLumens::Absolute,
            "type B",
            f,
        )
        .unwrap()
    }

    fn range(from: f64, to: f64, step: f64) -> Vec<f64> {
        let n = ((to - from) / step).round() as usize;
        (0..=n).map(|i| from + step * i as f64).collect()
    }

    #[test]
    fn type_b_isotropic_and_half_tables() {
        // Isotropic over V −180–180 (full sphere): 4π·I.
        let full = Layout::new(range(-180.0, 180.0, 2.5), range(-90.0, 90.0, 2.5));
        let p = type_b(&full, |_, _| 10.0);
        // Constant I: the cell sums are exact (ΣΔV·ΔsinH = 2π·2).
        assert_rel(total_lumens(&p), 4.0 * PI * 10.0, 1e-12, "type B isotropic");
        // A floodlight f(H, V), full vs H 0–90 vs H and V 0–90.
        let f = |h: f64, v: f64| {
            1000.0 * cos_pow(h, 3.0) * cos_pow(v, 2.0) * (1.0 + 0.1 * (h / 90.0).powi(2))
        };
        let a = total_lumens(&type_b(
            &Layout::new(range(-90.0, 90.0, 2.5), range(-90.0, 90.0, 2.5)),
            f,
        ));
        let b = total_lumens(&type_b(
            &Layout::new(range(-90.0, 90.0, 2.5), range(0.0, 90.0, 2.5)),
            f,
        ));
        let c = total_lumens(&type_b(
            &Layout::new(range(0.0, 90.0, 2.5), range(0.0, 90.0, 2.5)),
            f,
        ));
        assert_rel(b, a, LAYOUT_REL_EPS, "H 0–90 vs full");
        assert_rel(c, a, LAYOUT_REL_EPS, "H, V 0–90 vs full");
        let s = flux_split(&type_b(&full, |_, _| 10.0));
        assert_rel(
            s.downward_lumens,
            s.upward_lumens,
            1e-9,
            "type B isotropic halves",
        );
    }

    #[test]
    fn type_b_corpus_pair_agrees() {
        // The table of photompy's type_b_symmetric.ies (H and V 0–90 stored),
        // against the same rows mirrored by hand to H and V −90–90. (The
        // corpus type_b_full.ies is a different distribution, not a mirror.)
        let h_half = vec![0.0, 22.5, 45.0, 67.5, 90.0];
        let rows = [
            [25000.0, 22000.0, 15000.0, 8000.0, 2000.0],
            [24000.0, 21000.0, 14500.0, 7500.0, 1800.0],
            [20000.0, 18000.0, 12000.0, 6000.0, 1500.0],
            [15000.0, 13000.0, 9000.0, 4500.0, 1000.0],
            [8000.0, 7000.0, 5000.0, 2500.0, 500.0],
        ];
        let half = type_b(&Layout::new(h_half.clone(), h_half.clone()), |h, v| {
            rows[(h / 22.5).round() as usize][(v / 22.5).round() as usize]
        });
        let full_h: Vec<f64> = (-4..=4).map(|i| 22.5 * f64::from(i)).collect();
        let full_v: Vec<f64> = (-4..=4).map(|i| 22.5 * f64::from(i)).collect();
        let full = type_b(&Layout::new(full_v, full_h), |h, v| {
            rows[(h.abs() / 22.5).round() as usize][(v.abs() / 22.5).round() as usize]
        });
        assert_rel(
            total_lumens(&half),
            total_lumens(&full),
            LAYOUT_REL_EPS,
            "photompy pair",
        );
    }

    #[test]
    fn ratios_of_isotropic_and_lambertian() {
        let iso = synth::isotropic(1000.0, 5.0).unwrap();
        let dff = downward_fraction(&iso).unwrap();
        assert!((dff - 0.5).abs() < 1e-12, "isotropic DFF {dff}, eps 1e-12");
        assert_rel(lor(&iso).unwrap(), 1.0, 1e-12, "isotropic LOR");
        assert_rel(dlor(&iso).unwrap(), 0.5, 1e-12, "isotropic DLOR");
        let lam = synth::lambertian(1000.0, 5.0).unwrap();
        assert!((downward_fraction(&lam).unwrap() - 1.0).abs() < 1e-12);
        assert_eq!(ulor(&lam), Some(0.0));
        let abs = synth::from_fn(
            &Layout::uniform(5.0, HorizontalRange::Single, 0.0).unwrap(),
            |_, _| 1.0,
        )
        .unwrap();
        assert_eq!(lor(&abs), None);
        assert_eq!(dlor(&abs), None);
        assert!((downward_fraction(&abs).unwrap() - 0.5).abs() < 1e-12);
    }

    #[test]
    fn straddling_interval_splits_by_interpolation() {
        // γ 0, 80, 100, 180 of an isotropic source: the split of the 80–100
        // interval is exact for constant I.
        let p = synth::from_fn(
            &Layout::new(vec![0.0, 80.0, 100.0, 180.0], vec![0.0]),
            |_, _| 1.0,
        )
        .unwrap();
        let s = flux_split(&p);
        assert_rel(s.downward_lumens, TAU, 1e-12, "down");
        assert_rel(s.upward_lumens, TAU, 1e-12, "up");
    }

    fn ldt(dff: f64, lorl: f64, absolute: bool) -> Photometry {
        let header = Header::Ldt(LdtHeader {
            company: "gonio".into(),
            ityp: Ityp::PointRotational,
            isym: Isym::Vertical,
            dc: 0.0,
            dg: 5.0,
            report_number: String::new(),
            luminaire_name: "test".into(),
            luminaire_number: String::new(),
            file_name: String::new(),
            date_user: String::new(),
            luminaire_length_mm: 0.0,
            luminaire_width_mm: 0.0,
            luminaire_height_mm: 0.0,
            luminous_length_mm: 0.0,
            luminous_width_mm: 0.0,
            luminous_height_mm: [0.0; 4],
            dff_percent: dff,
            lorl_percent: lorl,
            conversion_factor: 1.0,
            tilt_deg: 0.0,
            lamp_sets: vec![LdtLampSet {
                count: if absolute { -1 } else { 1 },
                lamp_type: "LED".into(),
                flux_lumens: 1000.0,
                colour_temperature: String::new(),
                colour_rendering: String::new(),
                watts: 10.0,
            }],
            direct_ratios: [0.0; 10],
            c_angles: vec![0.0],
        });
        // Lambertian of 800 lm per 1000 lm lamp: 800/π cd → cd/klm ×1 (flux 1000).
        let v: Vec<f64> = range(0.0, 180.0, 5.0);
        let values = v
            .iter()
            .map(|g| 800.0 / PI * g.to_radians().cos().max(0.0))
            .collect();
        Photometry::new(
            CandelaTable {
                photometric_type: PhotometricType::C,
                vertical_angles: v,
                horizontal_angles: vec![0.0],
                values,
            },
            header,
        )
        .unwrap()
    }

    #[test]
    fn ldt_header_ratios_are_checked() {
        assert!(check_ldt_ratios(&ldt(100.0, 80.0, false)).is_empty());
        assert!(
            check_ldt_ratios(&ldt(99.0, 81.5, false)).is_empty(),
            "within 2 points"
        );
        let w = check_ldt_ratios(&ldt(100.0, 85.0, false));
        assert_eq!(w.len(), 1, "{w:?}");
        assert_eq!(w[0].line, Some(23));
        let w = check_ldt_ratios(&ldt(90.0, 50.0, false));
        assert_eq!(w.len(), 2, "{w:?}");
        // Absolute: LORL is not compared, DFF is.
        assert!(check_ldt_ratios(&ldt(100.0, 50.0, true)).is_empty());
        assert!(check_ldt_ratios(&synth::lambertian(1.0, 5.0).unwrap()).is_empty());
    }

    /// A quadrant table expanded to 0–360 by mirroring.
    fn expand_quadrant(v: &[f64], h: &[f64], vals: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let nv = v.len();
        let mut hh = Vec::new();
        let mut out = Vec::new();
        let mut push = |c: f64, j: usize| {
            hh.push(c);
            out.extend_from_slice(&vals[j * nv..(j + 1) * nv]);
        };
        for (j, &c) in h.iter().enumerate() {
            push(c, j);
        }
        for (j, &c) in h.iter().enumerate().rev().skip(1) {
            push(180.0 - c, j);
        }
        for (j, &c) in h.iter().enumerate().skip(1) {
            push(180.0 + c, j);
        }
        for (j, &c) in h.iter().enumerate().rev().skip(1) {
            push(360.0 - c, j);
        }
        (hh, out)
    }

    fn increasing(max: f64) -> impl Strategy<Value = Vec<f64>> {
        prop::collection::vec(0.1f64..1.0, 1..12).prop_map(move |steps| {
            let total: f64 = steps.iter().sum();
            let mut acc = 0.0;
            let mut v = vec![0.0];
            for s in &steps {
                acc += s;
                v.push(max * acc / total);
            }
            *v.last_mut().unwrap() = max;
            v
        })
    }

    fn table() -> impl Strategy<Value = (Vec<f64>, Vec<f64>, Vec<f64>)> {
        (increasing(180.0), increasing(90.0)).prop_flat_map(|(v, h)| {
            let n = v.len() * h.len();
            (Just(v), Just(h), prop::collection::vec(-50.0f64..1000.0, n))
        })
    }

    fn photometry(v: Vec<f64>, h: Vec<f64>, vals: Vec<f64>) -> Photometry {
        let hdr = synth::from_fn(&Layout::new(vec![0.0], vec![0.0]), |_, _| 0.0).unwrap();
        Photometry::new(
            CandelaTable {
                photometric_type: PhotometricType::C,
                vertical_angles: v,
                horizontal_angles: h,
                values: vals,
            },
            hdr.header().clone(),
        )
        .unwrap()
    }

    /// A map from a stored C to its mirror image, degrees.
    type Mirror = fn(f64) -> f64;

    /// Mirrors stored planes to a full 0–360 table: `mirror` maps a stored C to
    /// its image (ARCHITECTURE.md, *Symmetry*); a closing plane at 360 repeats
    /// C0 if stored.
    fn expand(
        h: &[f64],
        vals: &[f64],
        nv: usize,
        mirrors: &[fn(f64) -> f64],
    ) -> (Vec<f64>, Vec<f64>) {
        let mut planes: Vec<(f64, usize)> = Vec::new();
        for (j, &c) in h.iter().enumerate() {
            for m in std::iter::once((|c| c) as Mirror).chain(mirrors.iter().copied()) {
                let a = m(c).rem_euclid(360.0);
                let a = if (a - 360.0).abs() < 1e-9 { 0.0 } else { a };
                if !planes.iter().any(|&(b, _)| (a - b).abs() < 1e-9) {
                    planes.push((a, j));
                }
            }
        }
        planes.sort_by(|a, b| a.0.total_cmp(&b.0));
        if planes[0].0 == 0.0 {
            planes.push((360.0, planes[0].1));
        }
        let hh = planes.iter().map(|p| p.0).collect();
        let out = planes
            .iter()
            .flat_map(|&(_, j)| vals[j * nv..(j + 1) * nv].iter().copied())
            .collect();
        (hh, out)
    }

    fn shifted(v: &[f64], by: f64) -> Vec<f64> {
        v.iter().map(|x| x + by).collect()
    }

    /// Mirrors a type B table stored on H ≥ 0 and V ≥ 0 (both from 0) to
    /// H and V from −max to max.
    fn mirror_b(v: &[f64], h: &[f64], vals: &[f64]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let nv = v.len();
        let full = |a: &[f64]| -> Vec<f64> {
            a.iter()
                .rev()
                .map(|x| -x)
                .chain(a.iter().skip(1).copied())
                .collect()
        };
        let (vv, hh) = (full(v), full(h));
        let idx = |n: usize, i: usize| if i < n { n - 1 - i } else { i - n + 1 };
        let mut out = Vec::new();
        for jj in 0..hh.len() {
            for kk in 0..vv.len() {
                out.push(vals[idx(h.len(), jj) * nv + idx(nv, kk)]);
            }
        }
        (vv, hh, out)
    }

    /// A band's type C weights by edges (`c_band_weights`) are the bits of
    /// the general clipped loop for every angle of the chunk from `start`.
    fn check_band_weights(v: &[f64], lo: f64, hi: f64, start: usize) -> Result<(), TestCaseError> {
        let nv = v.len();
        let band = Band::new(lo, hi);
        let start = start % nv;
        let len = CHUNK.min(nv - start);
        let cos_at = |k: usize| cos_deg(v[k].clamp(0.0, 180.0));
        // cosines[i] is angle start − 1 + i.
        let cosines = chunk_cosines(v, start, len);
        let mut all = vec![0.0; len];
        let all_live = all_weights(&cosines, start, nv, &mut all);
        // The range of the whole sphere's weights, when no zero is inside
        // it (the short cut), and not given (the scan).
        let gapless = all[all_live.0..all_live.1].iter().all(|&e| e != 0.0);
        let whole = |gapless| Span {
            weights: &all,
            live: all_live,
            gapless,
        };
        let edges = (
            v.partition_point(|&x| x < lo),
            v.partition_point(|&x| x <= hi),
        );
        let bits = |r: &[f64]| r.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        // Rows that start dirty: a weight left unwritten inside the range
        // would show.
        // A chunk that reads the whole sphere's weights leaves its row
        // as it was and takes them instead.
        let resolve =
            |found: ChunkWeights, row: &mut [f64]| -> Result<(usize, usize), TestCaseError> {
                match found {
                    ChunkWeights::Row(live) => Ok(live),
                    ChunkWeights::Whole(live) => {
                        prop_assert!(row.iter().all(|x| x.is_nan()), "a row written");
                        row.copy_from_slice(&all);
                        Ok(live)
                    }
                }
            };
        let mut scanned = vec![f64::NAN; len];
        let found = c_band_weights(&band, edges, v, &cos_at, start, whole(false), &mut scanned);
        let scanned_live = resolve(found, &mut scanned)?;
        let mut row = vec![f64::NAN; len];
        let found = c_band_weights(&band, edges, v, &cos_at, start, whole(gapless), &mut row);
        let live = resolve(found, &mut row)?;
        prop_assert_eq!(bits(&scanned[live.0..live.1]), bits(&row[live.0..live.1]));
        prop_assert_eq!(scanned_live, live);
        let want: Vec<f64> = (start..start + len)
            .map(|k| clipped_c_weight(&band, v, &cos_at, k))
            .collect();
        // Inside the range, the clipped loop's bits; outside, that loop
        // gives 0 (and `row` is not read there).
        prop_assert_eq!(
            bits(&row[live.0..live.1]),
            bits(&want[live.0..live.1]),
            "band {}..{} from {}",
            lo,
            hi,
            start
        );
        let nonzero: Vec<usize> = (0..len).filter(|&i| want[i] != 0.0).collect();
        let want_live = match (nonzero.first(), nonzero.last()) {
            (Some(&a), Some(&b)) => (a, b + 1),
            _ => (0, 0),
        };
        prop_assert_eq!(live, want_live);
        Ok(())
    }

    /// A chunk past the first whose first angles are below 0° (weight 0 for
    /// the whole sphere) and that no band edge reaches: the band reads the
    /// whole sphere's weights, from where they start.
    #[test]
    fn a_chunk_inside_a_band_starts_where_the_sphere_does() {
        let v: Vec<f64> = (0..=300).map(|k| -10.0 + 0.1 * f64::from(k)).collect();
        for (lo, hi) in [
            (f64::NEG_INFINITY, 15.0),
            (-30.0, 19.95),
            (-10.0, f64::INFINITY),
        ] {
            check_band_weights(&v, lo, hi, 64).unwrap();
        }
    }

    proptest! {
        /// A band's type C weights by edges (`c_band_weights`) are the bits of
        /// the general clipped loop for every angle of a chunk, with band
        /// ends on stored angles, between them, outside the table and
        /// infinite, on angles that leave 0–180.
        #[test]
        fn band_weights_by_edges_equal_the_clipped_loop(
            steps in prop::collection::vec(0.05f64..7.0, 1..200),
            from in -10.0f64..90.0,
            ends in (0usize..3, 0usize..3, any::<u32>(), any::<u32>(), 0.0f64..1.0, 0.0f64..1.0),
            start_pick in any::<u32>(),
        ) {
            let mut v = vec![from];
            for s in &steps {
                v.push(v[v.len() - 1] + s);
            }
            let nv = v.len();
            let end = |kind: usize, pick: u32, frac: f64, inf: f64| match kind {
                0 => inf,
                1 => v[pick as usize % nv],
                _ => v[0] - 5.0 + (v[nv - 1] - v[0] + 10.0) * frac,
            };
            let (lo, hi) = (
                end(ends.0, ends.2, ends.4, f64::NEG_INFINITY),
                end(ends.1, ends.3, ends.5, f64::INFINITY),
            );
            prop_assume!(lo < hi);
            check_band_weights(&v, lo, hi, start_pick as usize % v.len())?;
        }
    }

    proptest! {
        /// The branch-free weights of the whole sphere give the bits of the
        /// general clipped loop (a band wider than every angle), on vertical
        /// lists of up to 300 angles (several chunks), partial ranges included.
        #[test]
        fn whole_sphere_weights_equal_the_clipped_loop(
            steps in prop::collection::vec(0.01f64..1.0, 1..300),
            from in 0.0f64..90.0,
            to in 90.0f64..180.0,
            tenths in any::<bool>(),
            planes in 1usize..4,
            seed in any::<u64>(),
        ) {
            let total: f64 = steps.iter().sum();
            let mut acc = 0.0;
            let mut v = vec![from];
            for s in &steps {
                acc += s;
                let g = from + (to - from) * acc / total;
                v.push(if tenths { (g * 10.0).round() / 10.0 } else { g });
            }
            v.dedup_by(|b, a| *b - *a < 2.0 * crate::model::ANGLE_TOLERANCE_DEG);
            prop_assume!(v.windows(2).all(|w| w[1] > w[0]));
            let h: Vec<f64> = (0..planes).map(|k| 30.0 * k as f64).collect();
            let mut x = seed | 1;
            let vals: Vec<f64> = (0..v.len() * planes)
                .map(|_| {
                    x ^= x << 13;
                    x ^= x >> 7;
                    x ^= x << 17;
                    (x % 10_000) as f64 / 7.0 - 50.0
                })
                .collect();
            let p = photometry(v, h, vals);
            let [all] = integrate(&p, &[Band::ALL]);
            let [wide] = integrate(&p, &[Band::new(-1000.0, 1000.0)]);
            prop_assert_eq!(all.to_bits(), wide.to_bits(), "{} vs {}", all, wide);
        }
    }

    proptest! {
            #[test]
            fn invariant_under_bilateral_and_rotational_expansion((v, h, vals) in table()) {
                let nv = v.len();
                // The same planes read as C0–C180 (angles ×2) and C90–C270 (×2 + 90).
                let h180: Vec<f64> = h.iter().map(|c| 2.0 * c).collect();
                let h90 = shifted(&h180, 90.0);
                let cases: [(Vec<f64>, &[Mirror]); 2] = [
                    (h180, &[|c| 360.0 - c]),
                    (h90, &[|c| 180.0 - c]),
                ];
                for (stored, mirrors) in cases {
                    let half = photometry(v.clone(), stored.clone(), vals.clone());
                    let (hh, full) = expand(&stored, &vals, nv, mirrors);
                    let full = photometry(v.clone(), hh, full);
                    // (Two stored planes 90 and 270 are their own mirrors.)
                    if full.horizontal_angles().len() > 2 {
                        prop_assert_eq!(full.symmetry(), Symmetry::None);
                    }
                    let (a, b) = (total_lumens(&half), total_lumens(&full));
                    prop_assert!((a - b).abs() <= 1e-9 * a.max(1e-9), "{:?}: half {} vs full {}", half.symmetry(), a, b);
                }
                // Rotational: plane 0 alone vs that plane copied to 0–360.
                let one = photometry(v.clone(), vec![0.0], vals[..nv].to_vec());
                let ring: Vec<f64> = (0..=8).map(|i| 45.0 * f64::from(i)).collect();
                let copies = vals[..nv].repeat(ring.len());
                let (a, b) = (total_lumens(&one), total_lumens(&photometry(v, ring, copies)));
                prop_assert!((a - b).abs() <= 1e-9 * a.max(1e-9), "rotational {} vs ring {}", a, b);
            }

            #[test]
            fn type_b_mirrors_match_full_tables((v, h, vals) in (increasing(90.0), increasing(90.0)).prop_flat_map(|(v, h)| {
                let n = v.len() * h.len();
                (Just(v), Just(h), prop::collection::vec(-50.0f64..1000.0, n))
            })) {
                let (vv, hh, full) = mirror_b(&v, &h, &vals);
                let layout = type_b(&Layout::new(v, h), |_, _| 0.0);
                for ty in [PhotometricType::B, PhotometricType::A] {
                    let half = Photometry::new(
     CandelaTable { photometric_type: ty, vertical_angles: layout.vertical_angles().to_vec(), horizontal_angles: layout.horizontal_angles().to_vec(), values: vals.clone() },
     layout.header().clone(),
    ).unwrap();
                    let full = Photometry::new(
     CandelaTable { photometric_type: ty, vertical_angles: vv.clone(), horizontal_angles: hh.clone(), values: full.clone() },
     layout.header().clone(),
    ).unwrap();
                    let (a, b) = (total_lumens(&half), total_lumens(&full));
                    prop_assert!(a >= 0.0);
                    prop_assert!((a - b).abs() <= 1e-9 * a.max(1e-9), "half {:?} {} vs full {}", ty, a, b);
                }
            }

            #[test]
            fn flux_is_finite_and_non_negative(
                (v, h, vals) in table(),
                shift in -400.0f64..400.0,
                b in any::<bool>(),
            ) {
                // Any stored C range (not only the standard ones), either type.
                let ty = if b { PhotometricType::B } else { PhotometricType::C };
                let p = Photometry::new(
     CandelaTable { photometric_type: ty, vertical_angles: shifted(&v, -90.0), horizontal_angles: shifted(&h, shift), values: vals },
     photometry(vec![0.0], vec![0.0], vec![0.0]).header().clone(),
    ).unwrap();
                let phi = total_lumens(&p);
                let s = flux_split(&p);
                prop_assert!(phi.is_finite() && phi >= 0.0, "total {}", phi);
                prop_assert!(s.downward_lumens >= 0.0 && s.upward_lumens >= 0.0, "{:?}", s);
            }


            #[test]
            fn one_pass_gives_the_bits_of_each_figure(
                (v, h, vals) in table(),
                ty in prop_oneof![Just(PhotometricType::C), Just(PhotometricType::B), Just(PhotometricType::A)],
            ) {
                let v = if ty == PhotometricType::C { v } else { shifted(&v, -90.0) };
                let p = Photometry::new(
     CandelaTable { photometric_type: ty, vertical_angles: v, horizontal_angles: h, values: vals },
     photometry(vec![0.0], vec![0.0], vec![0.0]).header().clone(),
    ).unwrap();
                let (total, split, code) = table_fluxes(&p);
                prop_assert_eq!(total.to_bits(), total_lumens(&p).to_bits());
                let want = flux_split(&p);
                prop_assert_eq!(split.downward_lumens.to_bits(), want.downward_lumens.to_bits());
                prop_assert_eq!(split.upward_lumens.to_bits(), want.upward_lumens.to_bits());
                let bits = |c: Option<crate::metrics::CieFluxCode>| c.map(|c| c.to_array().map(f64::to_bits));
                prop_assert_eq!(bits(code), bits(crate::metrics::cie_flux_code(&p)));
            }

            #[test]
            fn invariant_under_quadrant_expansion((v, h, vals) in table()) {
                let (hh, full) = expand_quadrant(&v, &h, &vals);
                let q = photometry(v.clone(), h, vals);
                let f = photometry(v, hh, full);
                prop_assert_eq!(q.symmetry(), Symmetry::Quadrant);
                prop_assert_eq!(f.symmetry(), Symmetry::None);
                let (a, b) = (total_lumens(&q), total_lumens(&f));
                prop_assert!(a >= 0.0);
                prop_assert!((a - b).abs() <= 1e-9 * a.max(1e-9), "quadrant {} vs full {}", a, b);
            }

            #[test]
            fn scaling_scales_the_flux((v, h, vals) in table(), k in 0.01f64..100.0) {
                let scaled: Vec<f64> = vals.iter().map(|x| x * k).collect();
                let a = total_lumens(&photometry(v.clone(), h.clone(), vals));
                let b = total_lumens(&photometry(v, h, scaled));
                prop_assert!((b - k * a).abs() <= 1e-9 * (k * a).max(1e-9), "{} vs {}·{}", b, k, a);
            }

            #[test]
            fn synthesised_profiles_integrate_back(lm in 1.0f64..1e5, s in 0.0f64..30.0, step in 0.25f64..2.5) {
                // Isotropic and Lambertian are linear in cosγ: exact. The Warn
                // spot is scaled by synth's own one-plane zonal sum (written
                // out there, not read from here), so it must integrate to its
                // lumens to rounding as well.
                let iso = total_lumens(&synth::isotropic(lm, step).unwrap());
                prop_assert!(rel(iso, lm) < 1e-9, "isotropic {} vs {}", iso, lm);
                let lam = total_lumens(&synth::lambertian(lm, step).unwrap());
                prop_assert!(rel(lam, lm) < 1e-9, "Lambertian {} vs {}", lam, lm);
                let spot = total_lumens(&synth::warn_spot(lm, s, step).unwrap());
                prop_assert!(rel(spot, lm) < 1e-9, "cos^{} at {}°: {} vs {}", s, step, spot, lm);
            }
        }
}
