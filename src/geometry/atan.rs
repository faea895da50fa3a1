//! Fast arctangents for the sampler's hot path, in two forms that agree to
//! a few ulp (both within 5·10⁻¹⁶ rad of the exact angle):
//!
//! - for one direction, where latency counts, a table-driven `atan2` (one
//!   division, which runs alongside the square root of a polar angle, and a
//!   degree-6 Taylor polynomial about the nearest of 65 nodes, coefficients
//!   computed at compile time in double-double arithmetic), with the
//!   polar-angle and azimuth forms built on it;
//! - for the lanes of a batch, where throughput counts, a table-free form
//!   (a division that also reduces the argument to |t| ≤ tan(π/8), then a
//!   degree-23 odd polynomial), straight-line code that the compiler runs
//!   side by side in vector registers. A table row per lane would have to
//!   be fetched lane by lane.

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI, TAU};

/// The arctangent table has a node every 1/`ATAN_STEPS` of [0, 1].
const ATAN_STEPS: usize = 64;

/// Terms kept of the Taylor series about each node (degree 6: the first left
/// out, |h|⁷/7 with |h| ≤ 1/128, is below 3·10⁻¹⁶).
const ATAN_TERMS: usize = 7;

/// Row k: the Taylor coefficients of atan about c = k/64, lowest first,
/// atan(c + h) = Σₙ row[n]·hⁿ, and c itself in the last slot (a row is one
/// 64-byte cache line: the table is aligned to them). Computed at compile
/// time by [`atan_taylor_table`].
static ATAN_TAYLOR: CacheLines = CacheLines(atan_taylor_table());

/// Rows of eight f64 aligned to 64-byte cache lines.
#[repr(C, align(64))]
struct CacheLines([[f64; 8]; ATAN_STEPS + 1]);

/// atan x for 0 ≤ x ≤ 1, correctly rounded in practice (compile-time only):
/// Euler's series Σ tₙ, t₀ = x/(1 + x²), tₙ = tₙ₋₁·2n/(2n + 1)·x²/(1 + x²),
/// whose positive terms fall at least by half, summed in double-double
/// arithmetic ([`Dd`]) so that the rounding of its 60 terms stays below the
/// last bit.
const fn atan_euler(x: f64) -> f64 {
    let q = Dd::ONE.add(Dd::prod(x, x));
    let y = Dd::prod(x, x).div(q);
    let mut term = Dd(x, 0.0).div(q);
    let mut sum = Dd(0.0, 0.0);
    let mut n = 1;
    while n <= 60 {
        sum = sum.add(term);
        let ratio = Dd((2 * n) as f64, 0.0).div(Dd((2 * n + 1) as f64, 0.0));
        term = term.mul(y).mul(ratio);
        n += 1;
    }
    sum.0 + sum.1
}

/// A double-double number hi + lo (|lo| ≤ ½ ulp of hi), for the
/// compile-time tables only.
#[derive(Clone, Copy)]
struct Dd(f64, f64);

impl Dd {
    const ONE: Dd = Dd(1.0, 0.0);

    /// a + b exactly (Knuth's two-sum).
    const fn sum(a: f64, b: f64) -> Dd {
        let s = a + b;
        let v = s - a;
        Dd(s, (a - (s - v)) + (b - v))
    }

    /// a·b exactly (Dekker's product, splitting at 27 bits).
    const fn prod(a: f64, b: f64) -> Dd {
        const fn split(a: f64) -> (f64, f64) {
            let c = 134_217_729.0 * a;
            let hi = c - (c - a);
            (hi, a - hi)
        }
        let p = a * b;
        let ((ah, al), (bh, bl)) = (split(a), split(b));
        Dd(p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
    }

    const fn add(self, o: Dd) -> Dd {
        let s = Dd::sum(self.0, o.0);
        Dd::sum(s.0, s.1 + self.1 + o.1)
    }

    const fn mul(self, o: Dd) -> Dd {
        let p = Dd::prod(self.0, o.0);
        Dd::sum(p.0, p.1 + self.0 * o.1 + self.1 * o.0)
    }

    /// self/o by two steps of long division.
    const fn div(self, o: Dd) -> Dd {
        let q1 = self.0 / o.0;
        let r = self.add(o.mul(Dd(-q1, 0.0)));
        let q2 = r.0 / o.0;
        let r = r.add(o.mul(Dd(-q2, 0.0)));
        Dd::sum(q1, q2 + r.0 / o.0)
    }
}

/// The rows of [`ATAN_TAYLOR`]. The derivative 1/(1 + (c + h)²) =
/// 1/(q + 2c·h + h²), q = 1 + c², has the series Σ aₙhⁿ with a₀ = 1/q and
/// q·aₙ = −2c·aₙ₋₁ − aₙ₋₂; integrated term by term, row[n + 1] = aₙ/(n + 1).
const fn atan_taylor_table() -> [[f64; 8]; ATAN_STEPS + 1] {
    let mut table = [[0.0; 8]; ATAN_STEPS + 1];
    let mut k = 0;
    while k <= ATAN_STEPS {
        let c = k as f64 / ATAN_STEPS as f64;
        let q = 1.0 + c * c;
        let row = &mut table[k];
        row[0] = atan_euler(c);
        let (mut a2, mut a1) = (0.0, 1.0 / q);
        let mut n = 0;
        while n + 1 < ATAN_TERMS {
            row[n + 1] = a1 / (n + 1) as f64;
            let a0 = -(2.0 * c * a1 + a2) / q;
            (a2, a1) = (a1, a0);
            n += 1;
        }
        row[7] = c;
        k += 1;
    }
    table
}

/// 1.5·2⁵²: adding it to a small non-negative number rounds that number to
/// an integer held in the low mantissa bits (in the default rounding mode).
pub(crate) const ROUND_MAGIC: f64 = 6_755_399_441_055_744.0;

/// The row of [`ATAN_TAYLOR`] whose node is nearest to r, for 0 ≤ r ≤ 1.
#[inline(always)]
fn atan_row(r: f64) -> &'static [f64; 8] {
    // The nearest node by the rounding of the addition (a float → integer
    // `as` would saturate, in about fifteen instructions); r ≤ 1 gives
    // k ≤ 64, and NaN some k whose row then gives NaN.
    let k = ((r * ATAN_STEPS as f64 + ROUND_MAGIC).to_bits() as usize & 127).min(ATAN_STEPS);
    &ATAN_TAYLOR.0[k]
}

/// The Taylor polynomial of row `t` at r, by Estrin's scheme (short
/// dependency chains).
#[inline(always)]
fn atan_poly(t: &[f64; 8], r: f64) -> f64 {
    let h = r - t[7];
    let h2 = h * h;
    let h4 = h2 * h2;
    let p01 = t[0] + h * t[1];
    let p23 = t[2] + h * t[3];
    let p46 = (t[4] + h * t[5]) + h2 * t[6];
    (p01 + h2 * p23) + h4 * p46
}

/// atan r for 0 ≤ r ≤ 1 (NaN gives NaN): the Taylor polynomial about the
/// nearest table node.
#[inline(always)]
fn atan_unit(r: f64) -> f64 {
    atan_poly(atan_row(r), r)
}

/// The offset and sign bit that turn atan(min/max) into the angle of the
/// half-plane y ≥ 0, by quadrant code (|y| > |x|) + 2·(x < 0): the angle is
/// offset ± atan, the sign applied by flipping the bit (a one-cycle `xor`
/// rather than a multiplication).
const OCTANT_OFFSET: [f64; 4] = [0.0, FRAC_PI_2, PI, FRAC_PI_2];
const OCTANT_NEGATE: [u64; 4] = [0, 1 << 63, 1 << 63, 0];

/// atan2(y, x) in (−π, π], within 5·10⁻¹⁶ rad of `f64::atan2` (a couple of
/// ulp of angles near π, more in relative terms for angles near 0, where
/// the polynomial's first left-out term h⁷/7 still counts) and a few times
/// faster: one division, a 4 KiB table of Taylor polynomials and no
/// libm call. Signed zeros count as positive, so the poles (and the negated
/// zeros of −z) give 0 rather than ±π; NaN in, NaN out; infinities are
/// reduced like the quotient they make.
#[inline(always)]
#[must_use]
pub(crate) fn atan2(y: f64, x: f64) -> f64 {
    if !normal_or_above(x.abs() + y.abs()) {
        // Zeros, subnormals, infinities, NaN (and sums that overflow): the
        // library handles them.
        return (y + 0.0).atan2(x + 0.0);
    }
    atan2_finite(y, x)
}

/// Whether `x`, which is ≥ 0 or NaN, is normal and finite, in one integer
/// comparison: x − MIN_POSITIVE is then a non-negative finite float, whose
/// bits order below those of +∞, while the negative or NaN differences of all
/// other inputs order above. (Two float comparisons would do, but the
/// compiler turns them into a dozen-instruction class test.)
#[inline(always)]
#[must_use]
pub(crate) fn normal_or_above(x: f64) -> bool {
    (x - f64::MIN_POSITIVE).to_bits() < f64::INFINITY.to_bits()
}

/// The reduced argument of atan2(y, x) for finite arguments: min(|x|, |y|) /
/// max(|x|, |y|) in [0, 1] (0 when both are 0), and whether |y| > |x|.
#[inline(always)]
fn octant_ratio(y: f64, x: f64) -> (f64, bool) {
    let (ax, ay) = (x.abs(), y.abs());
    let steep = ay > ax;
    // Comparisons and selects rather than `min`/`max`, whose NaN rules cost
    // instructions that finite arguments make useless.
    let (n, d) = if steep { (ax, ay) } else { (ay, ax) };
    // d = 0 only when both are 0, and then n = 0: 0/1 rather than 0/0.
    let d = if d > 0.0 { d } else { 1.0 };
    (n / d, steep)
}

/// [`atan2`] without its guard, for finite arguments (a finite direction's
/// components and legs): x = y = 0 gives 0, and non-finite arguments give
/// unspecified angles (but no panic).
#[inline(always)]
#[must_use]
pub(crate) fn atan2_finite(y: f64, x: f64) -> f64 {
    let (r, steep) = octant_ratio(y, x);
    let a = atan_unit(r);
    let q = usize::from(steep) | usize::from(x < 0.0) << 1;
    (OCTANT_OFFSET[q] + f64::from_bits(a.to_bits() ^ OCTANT_NEGATE[q])).copysign(y + 0.0)
}

/// The polar angle atan2(ρ, w) in [0, π] from the square ρ² ≥ 0 of a leg
/// and a finite w with ρ² + w² normal (not zero, not subnormal) — what a
/// finite direction of normal length gives (γ from ρ² = x² + y² and w = −z;
/// a latitude is π/2 minus one). As [`atan2_finite`] without its zero case
/// and sign, and with the square root off the critical path: the ratio is
/// ρ·(1/|w|) or |w|·(1/ρ²)·ρ, whose divisions run alongside the square root
/// instead of after it (for about 1 ulp more rounding). Other arguments
/// give unspecified angles (but no panic).
#[inline(always)]
#[must_use]
pub(crate) fn polar_angle(rho2: f64, w: f64) -> f64 {
    let aw = w.abs();
    let steep = rho2 > aw * aw;
    let rho = rho2.sqrt();
    // The branch not taken may divide by zero; its value is dropped.
    let r = if steep {
        aw * (1.0 / rho2) * rho
    } else {
        rho * (1.0 / aw)
    };
    let a = atan_unit(r);
    let q = usize::from(steep) | usize::from(w < 0.0) << 1;
    OCTANT_OFFSET[q] + f64::from_bits(a.to_bits() ^ OCTANT_NEGATE[q])
}

/// The offsets and sign bits of [`azimuth`], by quadrant code
/// (|y| > |x|) + 2·(x < 0) + 4·(y < 0): below the x axis the angle is
/// 2π − (offset ± atan).
const AZIMUTH_OFFSET: [f64; 8] = [
    0.0,
    FRAC_PI_2,
    PI,
    FRAC_PI_2,
    TAU,
    TAU - FRAC_PI_2,
    PI,
    TAU - FRAC_PI_2,
];
const AZIMUTH_NEGATE: [u64; 8] = [0, 1 << 63, 1 << 63, 0, 1 << 63, 0, 0, 1 << 63];

/// The azimuth atan2(y, x) reduced into [0, 2π] (2π only when y < 0
/// rounds away), for finite arguments; x = y = 0 gives 0. One table lookup
/// folds the octant, the sign of y and the turn into [0, 2π]. Non-finite
/// arguments give unspecified angles (but no panic).
#[inline(always)]
#[must_use]
pub(crate) fn azimuth(y: f64, x: f64) -> f64 {
    let (r, steep) = octant_ratio(y, x);
    let a = atan_unit(r);
    let q = usize::from(steep) | usize::from(x < 0.0) << 1 | usize::from(y < 0.0) << 2;
    AZIMUTH_OFFSET[q] + f64::from_bits(a.to_bits() ^ AZIMUTH_NEGATE[q])
}

// The batch form: no table, selects rather than branches.

/// tan(π/8) = √2 − 1: a ratio above it is reduced through
/// atan r = π/4 + atan((r − 1)/(r + 1)), into [−tan(π/8), tan(π/8)].
const TAN_PI_8: f64 = 0.41421356237309503;

/// atan t = t + t·s·P(s), s = t², for |t| ≤ tan(π/8): the coefficients of P,
/// lowest first. P is the degree-10 Chebyshev fit of (atan t − t)/t³ over
/// that range, within 3·10⁻¹⁷ of it; `docs/atan_coefficients.py` computes it
/// in 60-digit arithmetic and checks [`atan_ratio`] against the exact
/// arctangent (2.3 ulp at worst, 1.3·10⁻¹⁶ rad).
const ATAN_P: [f64; 11] = [
    -0.3333333333333333,
    0.1999999999999552,
    -0.14285714284666542,
    0.11111111015256361,
    -0.09090904578123903,
    0.07692183190826087,
    -0.06664511447381948,
    0.0585814891280221,
    -0.0508544973794026,
    0.03923165829558719,
    -0.01917688711906226,
];

/// a·b + c: one rounding when `FUSED` (a build with an FMA unit, where it is
/// one instruction instead of two), else two, as `a * b + c` gives. The
/// batch angles and blends take it, so the two builds differ by an ulp or so
/// in places, and the unfused build gives the bits of the plain expressions.
#[inline(always)]
pub(crate) fn mul_add<const FUSED: bool>(a: f64, b: f64, c: f64) -> f64 {
    if FUSED { a.mul_add(b, c) } else { a * b + c }
}

/// atan(n/d) for 0 ≤ n ≤ d, d > 0 (and d below 8·10³⁰⁷, so that n + d is
/// finite), in [0, π/4]; NaN gives NaN. One division, which also does the
/// reduction above tan(π/8) (atan(n/d) = π/4 + atan((n − d)/(n + d))), then
/// the polynomial by Estrin's scheme (short dependency chains), its products
/// and sums fused when `FUSED` ([`mul_add`]).
#[inline(always)]
fn atan_ratio<const FUSED: bool>(n: f64, d: f64) -> f64 {
    let above = n > TAN_PI_8 * d;
    let (num, den, offset) = if above {
        (n - d, n + d, FRAC_PI_4)
    } else {
        (n, d, 0.0)
    };
    let t = num / den;
    let s = t * t;
    let (s2, c) = (s * s, &ATAN_P);
    let s4 = s2 * s2;
    let s8 = s4 * s4;
    let fma = mul_add::<FUSED>;
    let q0 = fma(s2, fma(s, c[3], c[2]), fma(s, c[1], c[0]));
    let q1 = fma(s2, fma(s, c[7], c[6]), fma(s, c[5], c[4]));
    let q2 = fma(s2, c[10], fma(s, c[9], c[8]));
    let p = fma(s8, q2, fma(s4, q1, q0));
    offset + fma(t * s, p, t)
}

/// The offset of a half-plane angle by quadrant code (as [`OCTANT_OFFSET`]):
/// π/2 when steep, else π when left, else 0.
#[inline(always)]
fn half_plane_offset(steep: bool, left: bool) -> f64 {
    if steep {
        FRAC_PI_2
    } else if left {
        PI
    } else {
        0.0
    }
}

/// offset + a, or offset − a when `negate` (by the sign bit).
#[inline(always)]
fn signed_offset(offset: f64, negate: bool, a: f64) -> f64 {
    offset + f64::from_bits(a.to_bits() ^ u64::from(negate) << 63)
}

/// [`polar_angle`] of every lane, ρ² and w by lane, in the batch form: the
/// same angle to a few ulp (not the same bits), with a square root and one
/// division a lane; `FUSED` as for [`mul_add`].
#[inline(always)]
pub(crate) fn polar_angle_lanes<const L: usize, const FUSED: bool>(
    rho2: &[f64; L],
    w: &[f64; L],
) -> [f64; L] {
    std::array::from_fn(|k| {
        let (rho, aw) = (rho2[k].sqrt(), w[k].abs());
        let steep = rho > aw;
        let (n, d) = if steep { (aw, rho) } else { (rho, aw) };
        let left = w[k] < 0.0;
        signed_offset(
            half_plane_offset(steep, left),
            steep != left,
            atan_ratio::<FUSED>(n, d),
        )
    })
}

/// [`azimuth`] of every lane, y and x by lane, in the batch form (as
/// [`polar_angle_lanes`]): below the x axis 2π − the half-plane angle.
#[inline(always)]
pub(crate) fn azimuth_lanes<const L: usize, const FUSED: bool>(
    y: &[f64; L],
    x: &[f64; L],
) -> [f64; L] {
    std::array::from_fn(|k| {
        let (ax, ay) = (x[k].abs(), y[k].abs());
        let steep = ay > ax;
        let (n, d) = if steep { (ax, ay) } else { (ay, ax) };
        // d = 0 only when both are 0, and then n = 0: 0/1 rather than 0/0.
        let d = if d > 0.0 { d } else { 1.0 };
        let (left, below) = (x[k] < 0.0, y[k] < 0.0);
        let half = half_plane_offset(steep, left);
        // 2π − 0, π/2 or π: exact, or the rounding of 3π/2.
        let offset = if below { TAU - half } else { half };
        signed_offset(offset, (steep != left) != below, atan_ratio::<FUSED>(n, d))
    })
}

/// An angle reduced into [0, 2π) (an input of −0 or one rounding to 2π gives 0).
#[must_use]
pub(crate) fn wrap_tau(a: f64) -> f64 {
    let r = a.rem_euclid(TAU);
    if r >= TAU { 0.0 } else { r }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fast_atan2_matches_the_library() {
        /// A few ulps of π.
        const ATAN_EPS: f64 = 2e-15;
        let mut worst: f64 = 0.0;
        let mut x = 0x1234_5678_9abc_def0u64;
        for k in 0..200_000i32 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let u = (x >> 11) as f64 / (1u64 << 53) as f64;
            let v = ((x >> 3) & 0xffff_ffff) as f64 / 4294967296.0;
            let (a, b) = ((u - 0.5) * 10f64.powi(k % 7 - 3), v - 0.5);
            worst = worst.max((atan2(a, b) - a.atan2(b)).abs());
            worst = worst.max((atan2(b, a) - b.atan2(a)).abs());
            worst = worst.max((atan2_finite(a, b) - a.atan2(b)).abs());
            worst = worst.max((polar_angle(a * a, b) - a.abs().atan2(b)).abs());
            worst = worst.max((azimuth(a, b) - a.atan2(b).rem_euclid(TAU)).abs());
        }
        assert!(
            worst < ATAN_EPS,
            "worst |atan2 - std| = {worst:e} (eps {ATAN_EPS:e})"
        );
        assert_eq!(atan2(0.0, 1.0), 0.0);
        assert_eq!(atan2(1.0, 1.0), std::f64::consts::FRAC_PI_4);
        assert_eq!(atan2(-0.0, -0.0), 0.0);
        assert_eq!(atan2(0.0, -1.0), PI);
        assert!((atan2(-1e-300, -1.0) + PI).abs() < 1e-15);
        assert!(atan2(f64::NAN, 1.0).is_nan());
        assert_eq!(atan2(f64::INFINITY, 1.0), FRAC_PI_2);
        // The unguarded form: 0 at the origin, the library's value for
        // subnormal legs, exact at the octant boundaries.
        assert_eq!(atan2_finite(0.0, 0.0), 0.0);
        assert_eq!(atan2_finite(-0.0, -0.0), 0.0);
        assert!((atan2_finite(1e-310, 3e-310) - 1e-310f64.atan2(3e-310)).abs() < ATAN_EPS);
        assert_eq!(atan2_finite(2.0, 2.0), std::f64::consts::FRAC_PI_4);
        assert_eq!(atan2_finite(1.0, 0.0), FRAC_PI_2);
        assert_eq!(atan2_finite(0.0, -1.0), PI);
        assert_eq!(azimuth(0.0, 0.0), 0.0);
        assert_eq!(azimuth(-0.0, -0.0), 0.0);
        assert_eq!(azimuth(0.0, -1.0), PI);
        assert_eq!(azimuth(-1.0, 0.0), 1.5 * PI);
        assert_eq!(azimuth(-1.0, 1.0), 1.75 * PI);
        assert!((azimuth(-1e-300, 1.0) - TAU).abs() < ATAN_EPS);
        assert_eq!(polar_angle(0.0, 1.0), 0.0);
        assert_eq!(polar_angle(0.0, -1.0), PI);
        assert_eq!(polar_angle(1.0, 0.0), FRAC_PI_2);
        assert_eq!(polar_angle(1.0, -0.0), FRAC_PI_2);
        assert_eq!(polar_angle(4.0, -2.0), 0.75 * PI);
        assert!((polar_angle(1e-320, 1.0) - 1e-320f64.sqrt().atan2(1.0)).abs() < 1e-175);
    }

    #[test]
    fn arctangent_table_is_exact_at_its_nodes() {
        for (k, row) in ATAN_TAYLOR.0.iter().enumerate() {
            let c = k as f64 / ATAN_STEPS as f64;
            assert_eq!(row[7], c);
            let want = c.atan();
            assert!(
                (row[0] - want).abs() <= f64::EPSILON * want,
                "atan({c}) = {} in the table, {want} by libm",
                row[0]
            );
            // The slope is the derivative 1/(1 + c²).
            assert!((row[1] - 1.0 / (1.0 + c * c)).abs() <= f64::EPSILON);
        }
        assert_eq!(atan_unit(0.0), 0.0);
        assert!(atan_unit(f64::NAN).is_nan());
    }

    #[test]
    fn reduced_arctangent_matches_the_library_on_both_sides_of_its_split() {
        reduced_arctangent_matches::<false>();
        // Fused: the FMA build's form (software `mul_add` where the machine
        // has none: slower, the same values).
        reduced_arctangent_matches::<true>();
    }

    fn reduced_arctangent_matches<const FUSED: bool>() {
        let atan_ratio = atan_ratio::<FUSED>;
        // Every 2⁻¹⁶ of [0, 1], and the neighbours of the split at tan(π/8).
        let split = [
            f64::from_bits(TAN_PI_8.to_bits() - 1),
            TAN_PI_8,
            f64::from_bits(TAN_PI_8.to_bits() + 1),
        ];
        let grid = (0..=1u32 << 16).map(|k| f64::from(k) / f64::from(1u32 << 16));
        for r in grid.chain(split) {
            let (got, want) = (atan_ratio(r, 1.0), r.atan());
            // A few ulp: the reduction's subtraction and division round.
            assert!(
                (got - want).abs() <= 4.0 * f64::EPSILON * want,
                "atan({r}) = {got}, libm {want}"
            );
            // The scale of the pair does not matter beyond rounding.
            assert!((atan_ratio(r * 3e-300, 3e-300) - want).abs() <= 4.0 * f64::EPSILON * want);
        }
        assert_eq!(atan_ratio(0.0, 1.0), 0.0);
        assert_eq!(atan_ratio(1.0, 1.0), FRAC_PI_4);
        assert_eq!(atan_ratio(5.0, 5.0), FRAC_PI_4);
        assert!(atan_ratio(f64::NAN, 1.0).is_nan());
        assert!(atan_ratio(1.0, f64::NAN).is_nan());
    }

    #[test]
    fn batch_angles_agree_with_the_scalar_ones() {
        batch_angles_agree::<false>();
        batch_angles_agree::<true>();
    }

    fn batch_angles_agree<const FUSED: bool>() {
        let polar_angle_lanes = polar_angle_lanes::<8, FUSED>;
        let azimuth_lanes = azimuth_lanes::<8, FUSED>;
        /// Both forms are within 5·10⁻¹⁶ rad of the exact angle.
        const EPS: f64 = 1e-15;
        let mut x = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        for block in 0..20_000 {
            let scale = 10f64.powi(block % 9 - 4);
            let (a, b): ([f64; 8], [f64; 8]) = (
                std::array::from_fn(|_| next() * scale),
                std::array::from_fn(|_| next()),
            );
            let rho2 = a.map(|a| a * a);
            let (polar, azim) = (polar_angle_lanes(&rho2, &b), azimuth_lanes(&a, &b));
            for k in 0..8 {
                let p = polar_angle(rho2[k], b[k]);
                assert!(
                    (polar[k] - p).abs() < EPS,
                    "polar {} {}: {} vs {p}",
                    a[k],
                    b[k],
                    polar[k]
                );
                assert!((polar[k] - a[k].abs().atan2(b[k])).abs() < EPS);
                let z = azimuth(a[k], b[k]);
                assert!(
                    (azim[k] - z).abs() < EPS,
                    "azimuth {} {}: {} vs {z}",
                    a[k],
                    b[k],
                    azim[k]
                );
                assert!((azim[k] - a[k].atan2(b[k]).rem_euclid(TAU)).abs() < EPS);
            }
        }
        // The exact angles at the axes and diagonals, as the scalar forms give.
        let (rho2, w) = (
            [0.0, 0.0, 1.0, 1.0, 4.0, 4.0, 1.0, 1.0],
            [1.0, -1.0, 0.0, -0.0, 2.0, -2.0, 1.0, -1.0],
        );
        let want = [
            0.0,
            PI,
            FRAC_PI_2,
            FRAC_PI_2,
            FRAC_PI_4,
            0.75 * PI,
            FRAC_PI_4,
            0.75 * PI,
        ];
        assert_eq!(polar_angle_lanes(&rho2, &w), want);
        assert_eq!(want, std::array::from_fn(|k| polar_angle(rho2[k], w[k])));
        let (y, x) = (
            [0.0, -0.0, 0.0, -1.0, -1.0, 1.0, 2.0, -2.0],
            [0.0, -0.0, -1.0, 0.0, 1.0, 0.0, 2.0, -2.0],
        );
        let want = [
            0.0,
            0.0,
            PI,
            1.5 * PI,
            1.75 * PI,
            FRAC_PI_2,
            FRAC_PI_4,
            1.25 * PI,
        ];
        assert_eq!(azimuth_lanes(&y, &x), want);
        assert_eq!(want, std::array::from_fn(|k| azimuth(y[k], x[k])));
    }
}
