//! The vertical grid of a type C table as the zonal method weighs it:
//! cos γ of every vertical angle and the solid angle per radian of C that
//! the trapezoid in cos γ gives it (½(cos γₖ₋₁ − cos γₖ₊₁), one interval at
//! either end of the table). See `crate::metrics` (flux) for the method.
//!
//! These depend on the vertical angles alone, so [`Photometry`] computes
//! them once, when it is built, instead of every flux call doing it: on a
//! table of one plane of 361 γ the cosines and weights were about 70 % of
//! `total_lumens`.
//!
//! [`Photometry`]: super::Photometry

/// The cosines and whole-sphere weights of a type C table's vertical angles
/// (empty for types B and A, whose flux weighs V by its sine).
#[derive(Clone, Default)]
pub(crate) struct VerticalWeights {
    /// `cosines[k + 1]` = cos γₖ, γ clamped into [0, 180] (an angle that is not
    /// a direction then bounds intervals of no width); one unused slot at
    /// either end, the layout [`all_weights`] reads.
    cosines: Vec<f64>,
    /// The weight of every angle for the whole sphere, as [`all_weights`]
    /// gives it.
    weights: Vec<f64>,
    /// The range of the non-zero weights when no zero lies inside it (the
    /// range in any span of angles then follows from it); `None` when one
    /// does (or all are zero), and a span's range is looked up instead.
    solid: Option<(usize, usize)>,
}

impl VerticalWeights {
    /// The weights of type C `angles` (degrees, increasing).
    pub(crate) fn of_type_c(angles: &[f64]) -> VerticalWeights {
        let nv = angles.len();
        let mut cosines = vec![0.0; nv + 2];
        cos_deg_clamped_into(angles, &mut cosines[1..=nv]);
        let mut weights = vec![0.0; nv];
        let (lo, hi) = all_weights(&cosines, 0, nv, &mut weights);
        let solid = (lo < hi && weights[lo..hi].iter().all(|&e| e != 0.0)).then_some((lo, hi));
        VerticalWeights {
            cosines,
            weights,
            solid,
        }
    }

    /// cos γₖ (clamped into [0, 180]).
    #[inline]
    pub(crate) fn cosine(&self, k: usize) -> f64 {
        self.cosines[k + 1]
    }

    /// The whole-sphere weights of angles `start..start + len`.
    #[inline]
    pub(crate) fn span(&self, start: usize, len: usize) -> Span<'_> {
        let weights = &self.weights[start..start + len];
        match self.solid {
            Some((lo, hi)) => {
                let (a, b) = (lo.max(start), hi.min(start + len));
                let live = if a < b {
                    (a - start, b - start)
                } else {
                    (0, 0)
                };
                Span {
                    weights,
                    live,
                    gapless: true,
                }
            }
            None => {
                let live = match (
                    weights.iter().position(|&e| e != 0.0),
                    weights.iter().rposition(|&e| e != 0.0),
                ) {
                    (Some(lo), Some(hi)) => (lo, hi + 1),
                    _ => (0, 0),
                };
                Span {
                    weights,
                    live,
                    gapless: false,
                }
            }
        }
    }
}

/// The whole-sphere weights of a span of angles, from
/// [`VerticalWeights::span`].
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Span<'a> {
    /// The weight of every angle of the span.
    pub(crate) weights: &'a [f64],
    /// The range of the non-zero ones (relative to the span; (0, 0) when
    /// none is): what [`all_weights`] returns for the span.
    pub(crate) live: (usize, usize),
    /// Whether every weight inside `live` is non-zero.
    pub(crate) gapless: bool,
}

impl std::fmt::Debug for VerticalWeights {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        // Derived from the angles, which the photometry prints already.
        write!(f, "VerticalWeights({} angles)", self.weights.len())
    }
}

/// The type C vertical weights of the whole sphere for the angles
/// `start..start + row.len()` of `nv`, from their cosines (`cosines[i]` is
/// the cosine of angle `start − 1 + i`), and the range of non-zero weights:
/// what the general loop of the flux integral computes for the whole sphere,
/// by the same operations (so the same bits), without its clipping tests.
/// Every interval of finite angles lies in that band, so the clipped
/// interval formula gives ½(cos γ₁ − cos γ₂) to both of its ends; the
/// interior loop is free of branches.
pub(crate) fn all_weights(
    cosines: &[f64],
    start: usize,
    nv: usize,
    row: &mut [f64],
) -> (usize, usize) {
    let len = row.len();
    let half = |a: f64, b: f64| 0.5 * (a - b);
    let weight = |i: usize| {
        let k = start + i;
        let mut e = 0.0;
        if k > 0 {
            e += half(cosines[i], cosines[i + 1]);
        }
        if k + 1 < nv {
            e += half(cosines[i + 1], cosines[i + 2]);
        }
        e
    };
    // The first and last angles of the table have one interval; the others two.
    let first = usize::from(start == 0).min(len);
    let last = if start + len == nv { len - 1 } else { len };
    let last = last.max(first);
    for (i, slot) in row.iter_mut().enumerate().take(first) {
        *slot = weight(i);
    }
    for ((slot, c), i) in row[first..last]
        .iter_mut()
        .zip(cosines[first..].windows(3))
        .zip(first..)
    {
        debug_assert!(start + i > 0 && start + i + 1 < nv);
        *slot = (0.0 + half(c[0], c[1])) + half(c[1], c[2]);
    }
    for (i, slot) in row.iter_mut().enumerate().skip(last) {
        *slot = weight(i);
    }
    match (
        row.iter().position(|&e| e != 0.0),
        row.iter().rposition(|&e| e != 0.0),
    ) {
        (Some(lo), Some(hi)) => (lo, hi + 1),
        _ => (0, 0),
    }
}

/// cos γ for γ in [0, 180] degrees, within an ulp of libm's, without its
/// general range reduction (which made the cosines most of the cost of a
/// small table: 361 `cos` calls are about 4 µs, the dot product 0.2 µs).
///
/// Method: γ = 90q + r with q the nearest of {0, 1, 2} to γ/90 and |r| ≤ 45° (the
/// subtraction is exact), x = r in radians, then cos x, −sin x or −cos x by
/// the kernel polynomials of fdlibm/musl (`__cos`, `__sin`: |error| < 1 ulp
/// on |x| ≤ π/4). Reducing in degrees also avoids the rounding of converting
/// γ itself to radians.
#[inline]
// The kernel coefficients as fdlibm publishes them.
#[allow(clippy::excessive_precision)]
pub(crate) const fn cos_deg_0_180(gamma: f64) -> f64 {
    const S1: f64 = -1.666_666_666_666_663_24e-1;
    const S2: f64 = 8.333_333_333_322_489_46e-3;
    const S3: f64 = -1.984_126_982_985_794_93e-4;
    const S4: f64 = 2.755_731_370_707_006_77e-6;
    const S5: f64 = -2.505_076_025_340_686_34e-8;
    const S6: f64 = 1.589_690_995_211_550_10e-10;
    const C1: f64 = 4.166_666_666_666_660_19e-2;
    const C2: f64 = -1.388_888_888_887_410_96e-3;
    const C3: f64 = 2.480_158_728_947_672_94e-5;
    const C4: f64 = -2.755_731_435_139_066_33e-7;
    const C5: f64 = 2.087_572_321_298_174_83e-9;
    const C6: f64 = -1.135_964_755_778_819_48e-11;
    // By comparisons, not `round` (a libm call without SSE4.1).
    let q = if gamma < 45.0 {
        0.0
    } else if gamma < 135.0 {
        1.0
    } else {
        2.0
    };
    let x = (gamma - 90.0 * q).to_radians();
    let z = x * x;
    let w = z * z;
    if q == 1.0 {
        let r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
        -(x + z * x * (S1 + z * r))
    } else {
        let r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
        let hz = 0.5 * z;
        let one = 1.0 - hz;
        let c = one + (((1.0 - one) - hz) + z * r);
        if q == 0.0 { c } else { -c }
    }
}

/// Table steps per degree of [`COS_TABLE`].
const COS_TABLE_STEPS: usize = 10;

/// (γ, [`cos_deg_0_180`]\(γ)) for γ at every tenth of a degree of [0, 180],
/// computed at compile time by the same function (floating-point arithmetic
/// is IEEE round-to-nearest in `const` evaluation too, so the entries are the
/// bits the function gives at run time). γ is stored beside its cosine (the
/// f64 nearest k/10, as a file's "0.1" parses) so that a hit is checked by
/// one comparison and one cache line.
static COS_TABLE: [(f64, f64); 180 * COS_TABLE_STEPS + 1] = cos_table();

const fn cos_table() -> [(f64, f64); 180 * COS_TABLE_STEPS + 1] {
    let mut t = [(0.0, 0.0); 180 * COS_TABLE_STEPS + 1];
    let mut k = 0;
    while k < t.len() {
        let g = k as f64 / COS_TABLE_STEPS as f64;
        t[k] = (g, cos_deg_0_180(g));
        k += 1;
    }
    t
}

/// [`cos_deg_0_180`] (the same bits), from [`COS_TABLE`] when γ is a tenth of
/// a degree, as the vertical angles of nearly every file are: on a
/// 361-angle plane the polynomial was most of the flux's cost.
#[inline]
pub(crate) fn cos_deg(gamma: f64) -> f64 {
    // The nearest tenth by the rounding of the addition (no saturating
    // conversion); γ in [0, 180] gives k ≤ 1800, NaN some k that misses.
    let k = (gamma * COS_TABLE_STEPS as f64 + crate::geometry::ROUND_MAGIC).to_bits() as u32;
    match COS_TABLE.get(k as usize) {
        Some(&(g, c)) if g == gamma => c,
        _ => cos_deg_0_180(gamma),
    }
}

/// [`cos_deg`] of every angle clamped into [0, 180], into `out` (the same
/// bits): the table entries first, in one pass without a branch (loads,
/// compares and selects), then, only if some angle is not a tenth of a
/// degree, [`cos_deg`] of every angle again (the table where it hits, the
/// polynomial where it does not).
fn cos_deg_clamped_into(angles: &[f64], out: &mut [f64]) {
    let mut all_hit = true;
    for (o, &g) in out.iter_mut().zip(angles) {
        let g = g.clamp(0.0, 180.0);
        // As in `cos_deg`; an index past the table (NaN) reads its last
        // entry, which then misses.
        let k = (g * COS_TABLE_STEPS as f64 + crate::geometry::ROUND_MAGIC).to_bits() as u32;
        let (tg, tc) = COS_TABLE[(k as usize).min(COS_TABLE.len() - 1)];
        let hit = tg == g;
        all_hit &= hit;
        *o = tc;
    }
    if !all_hit {
        for (o, &g) in out.iter_mut().zip(angles) {
            *o = cos_deg(g.clamp(0.0, 180.0));
        }
    }
}

/// The cosines of the angles `start − 1 ..= start + len` of `v` (clamped
/// into [0, 180]; 0 past either end), laid out as [`all_weights`] reads
/// them: how the flux laid them out per chunk before they were kept, the
/// reference its tests compare with.
/// Σₖ f(xₖ)·wₖ over two slices of one length in four partial sums, k mod 4,
/// added as (s₀ + s₁) + (s₂ + s₃), then the last len mod 4 terms in order:
/// the one order of the flux sums (the zonal method's dot products and the
/// interpolant's column sums), written over chunks of four so that the loop
/// has no bounds checks, vectorises and is not bound by one chain of
/// additions.
#[inline(always)]
pub(crate) fn dot4(x: &[f64], w: &[f64], f: impl Fn(f64) -> f64) -> f64 {
    let mut acc = [0.0f64; 4];
    let (mut xc, mut wc) = (x.chunks_exact(4), w.chunks_exact(4));
    for (xv, wv) in (&mut xc).zip(&mut wc) {
        for l in 0..4 {
            acc[l] += f(xv[l]) * wv[l];
        }
    }
    let mut s = (acc[0] + acc[1]) + (acc[2] + acc[3]);
    for (x, w) in xc.remainder().iter().zip(wc.remainder()) {
        s += f(*x) * w;
    }
    s
}

#[cfg(test)]
pub(crate) fn chunk_cosines(v: &[f64], start: usize, len: usize) -> Vec<f64> {
    (0..len + 2)
        .map(|i| {
            let k = (start + i).checked_sub(1);
            k.filter(|&k| k < v.len())
                .map_or(0.0, |k| cos_deg(v[k].clamp(0.0, 180.0)))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn fast_cosine_matches_libm_within_two_ulp() {
        // Every 1/1000 degree over [0, 180], the quadrant ends exactly, and
        // awkward values near them.
        let awkward = [
            0.0,
            45.0,
            90.0,
            135.0,
            180.0,
            44.999_999_999,
            89.999_999_999_9,
            1e-300,
        ];
        let grid = (0..=180_000).map(|k| f64::from(k) * 1e-3);
        for g in grid.chain(awkward) {
            let (got, want) = (cos_deg_0_180(g), g.to_radians().cos());
            // Two ulp of 1 absolutely: the reference itself rounds γ to radians.
            assert!(
                (got - want).abs() <= 2.0 * f64::EPSILON,
                "cos {g}°: {got} vs {want}"
            );
        }
        assert_eq!(cos_deg_0_180(0.0), 1.0);
        // The table gives the function's bits, on and off its tenths.
        for k in 0..=18_000 {
            for g in [f64::from(k) / 100.0, f64::from(k) * 0.01] {
                assert_eq!(cos_deg(g).to_bits(), cos_deg_0_180(g).to_bits(), "{g}");
            }
        }
        assert_eq!(cos_deg(0.1), cos_deg_0_180(0.1));
        assert_eq!(cos_deg(180.0), -1.0);
        assert_eq!(cos_deg_0_180(180.0), -1.0);
        assert_eq!(cos_deg_0_180(90.0), 0.0);
    }

    /// The weights of every span are what the per-chunk computation gave
    /// (the flux's chunks of 64 and any other), bit for bit, and so is the
    /// range of the non-zero ones, on increasing angles anywhere (outside
    /// 0–180 too) and with steps small enough that cosines tie.
    fn spans_agree(v: &[f64], len: usize) -> Result<(), TestCaseError> {
        let nv = v.len();
        let w = VerticalWeights::of_type_c(v);
        let cos_at = |k: usize| cos_deg(v[k].clamp(0.0, 180.0));
        let mut start = 0;
        while start < nv {
            let len = len.min(nv - start);
            let cosines = chunk_cosines(v, start, len);
            let mut want = vec![0.0; len];
            let want_live = all_weights(&cosines, start, nv, &mut want);
            let span = w.span(start, len);
            let (got, live) = (span.weights, span.live);
            if span.gapless {
                let inside = &got[live.0..live.1];
                prop_assert!(inside.iter().all(|&e| e != 0.0));
            }
            let bits = |r: &[f64]| r.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            prop_assert_eq!(bits(got), bits(&want), "span {}+{}", start, len);
            prop_assert_eq!(live, want_live, "span {}+{}", start, len);
            for k in start..start + len {
                prop_assert_eq!(w.cosine(k).to_bits(), cos_at(k).to_bits());
            }
            start += len;
        }
        Ok(())
    }

    #[test]
    fn spans_with_zero_weights_inside() {
        // Angles below 0 and above 180 clamp to the ends (weights 0 at both
        // ends); 1e-9° steps at 0 tie in cos (a zero weight inside).
        let tables: [&[f64]; 4] = [
            &[-10.0, -5.0, 0.0, 45.0, 90.0, 180.0, 190.0],
            &[0.0, 1e-9, 2e-9, 3e-9, 90.0, 180.0],
            &[5.0],
            &[200.0, 210.0, 220.0],
        ];
        for v in tables {
            for len in [1, 2, 3, 64] {
                spans_agree(v, len).unwrap();
            }
        }
        // Cosines only tie at the ends of 0–180, so zeros come first or last.
        assert_eq!(VerticalWeights::of_type_c(tables[0]).solid, Some((2, 6)));
        assert_eq!(VerticalWeights::of_type_c(tables[1]).solid, Some((3, 6)));
        assert_eq!(VerticalWeights::of_type_c(tables[2]).solid, None);
        assert_eq!(VerticalWeights::of_type_c(tables[3]).solid, None);
    }

    #[test]
    fn spans_look_up_the_range_around_a_zero_inside() {
        let w = VerticalWeights {
            cosines: vec![0.0; 8],
            weights: vec![0.0, 1.0, 0.0, 2.0, 3.0, 0.0],
            solid: None,
        };
        assert_eq!(w.span(0, 6).live, (1, 5));
        assert_eq!(w.span(0, 3).live, (1, 2));
        assert_eq!(w.span(2, 1).live, (0, 0));
        assert_eq!(w.span(2, 4).live, (1, 3));
        assert_eq!(w.span(5, 1).live, (0, 0));
    }

    proptest! {
        #[test]
        fn spans_match_the_chunked_weights(
            from in -20.0f64..200.0,
            steps in proptest::collection::vec(
                prop_oneof![1e-9f64..1e-6, 0.1f64..30.0, Just(0.5), Just(5.0)], 0..300),
            len in 1usize..100,
        ) {
            let mut v = vec![from];
            for s in &steps {
                v.push(v[v.len() - 1] + s);
            }
            spans_agree(&v, len)?;
        }
    }
}
