//! The IES spacing criterion (SC): how far apart, in mounting heights, a
//! row or grid of the luminaire may be for the floor between them to be as
//! bright as under one of them.
//!
//! # The criterion
//!
//! A luminaire h above the work plane gives the point under it E₀ = I(0)/h².
//! Two luminaires a distance S apart give their midpoint, seen at θ from the
//! nadir with tanθ = S/(2h), E = [I(θ, ψ) + I(θ, ψ + 180°)]·cos³θ/h², ψ the
//! plane through both. The criterion is the spacing at which E = E₀:
//!
//! ½[I(θ, ψ) + I(θ, ψ + 180°)] = I(0)/(2cos³θ),  SC = S/h = 2·tanθ,
//!
//! solved for the two principal planes, ψ = 0 (C0–C180) and ψ = 90°
//! (C90–C270). The two halves of the plane are averaged, which is the one
//! intensity I(θ, ψ) of the usual statement for a symmetric luminaire and the
//! exact condition for an asymmetric one.
//!
//! The **diagonal** figure uses four luminaires at the corners of a square of
//! side S: the centre sees them along C45, C135, C225 and C315 at θ with
//! tanθ = S/(√2·h), and E = E₀ when
//!
//! ¼ΣI(θ, 45° + k·90°) = I(0)/(4cos³θ).
//!
//! The distance from the centre to a corner is √2·S/2; 2·tanθ is the
//! spacing *along the diagonal* over h ([`SpacingCriterion::diagonal_along_diagonal`]),
//! and the reported [`SpacingCriterion::diagonal`] is scaled to the axis
//! spacing of the square grid, S/h = √2·tanθ = (2·tanθ)/√2, so that it
//! compares directly with the other two (a Lambertian luminaire gives
//! 1.29, 1.29 and 1.41). This is a choice: Photometric Toolbox's own
//! scaling could not be established from public sources here.
//!
//! # Solving
//!
//! With g(θ) = m·cos³θ·Ī(θ) − I(0) (m = 2 for the planes, 4 for the
//! diagonal, Ī the mean over the half-planes), g(0) = (m − 1)·I(0) > 0 and
//! g(90°) = −I(0) < 0, so a root always exists when I(0) > 0. The first one
//! going out from the nadir is bracketed by steps of
//! [`BRACKET_STEP_DEG`] and refined by bisection on the [`Sampler`]'s
//! bilinear interpolant to [`BISECTION_WIDTH_DEG`]. A dark nadir (I(0) = 0,
//! e.g. a batwing with nothing straight down) has no criterion: `None`.
//! I(0) is the mean of the half-planes' intensities at γ = 0.
//!
//! Any photometric type works: the intensities are read at type C angles.

use crate::model::Photometry;
use crate::sample::Sampler;

/// Step (degrees) of the outward search that brackets the root.
pub const BRACKET_STEP_DEG: f64 = 0.25;

/// Width (degrees) of the bracket at which bisection stops.
pub const BISECTION_WIDTH_DEG: f64 = 1e-9;

/// The spacing criteria of a luminaire (spacing / mounting height).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct SpacingCriterion {
    /// In the C0–C180 plane; `None` for a dark nadir.
    pub c0_c180: Option<f64>,
    /// In the C90–C270 plane; `None` for a dark nadir.
    pub c90_c270: Option<f64>,
    /// Diagonal, scaled to the axis spacing of a square grid (√2·tanθ; module docs).
    pub diagonal: Option<f64>,
    /// Diagonal as the spacing along the diagonal over h (2·tanθ): √2 × [`diagonal`](Self::diagonal).
    pub diagonal_along_diagonal: Option<f64>,
}

/// The angle θ (degrees) where `m·cos³θ·Ī(θ) = Ī(0)`, Ī the mean intensity
/// over the planes `c_deg`; `None` when Ī(0) is not positive.
fn solve(sampler: &Sampler, c_deg: &[f64], m: f64) -> Option<f64> {
    let mean = |g: f64| {
        c_deg
            .iter()
            .map(|&c| sampler.intensity_cgamma(c, g))
            .sum::<f64>()
            / c_deg.len() as f64
    };
    let i0 = mean(0.0);
    if !(i0 > 0.0 && i0.is_finite()) {
        return None;
    }
    let g = |deg: f64| m * deg.to_radians().cos().powi(3) * mean(deg) - i0;
    let (mut lo, mut hi) = (0.0, None);
    let mut t = BRACKET_STEP_DEG;
    while t < 90.0 {
        if g(t) <= 0.0 {
            hi = Some(t);
            break;
        }
        lo = t;
        t += BRACKET_STEP_DEG;
    }
    let mut hi = hi.unwrap_or(90.0);
    while hi - lo > BISECTION_WIDTH_DEG {
        let mid = 0.5 * (lo + hi);
        if g(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

/// The spacing criteria of `p` (module docs). Never fails: a dark nadir
/// gives `None` in every field.
///
/// ```
/// // A Lambertian luminaire: cos⁴θ = 1/2 in the planes, SC = 2·tanθ ≈ 1.29.
/// let p = gonio::synth::lambertian(1000.0, 1.0)?;
/// let sc = gonio::rating::spacing::spacing_criterion(&p);
/// let want = 2.0 * 0.5f64.powf(0.25).acos().tan();
/// assert!((sc.c0_c180.unwrap() - want).abs() < 1e-3);
/// # Ok::<(), gonio::Error>(())
/// ```
#[must_use]
pub fn spacing_criterion(p: &Photometry) -> SpacingCriterion {
    spacing_criterion_of(&Sampler::new(p))
}

/// [`spacing_criterion`] from a sampler already built.
#[must_use]
pub fn spacing_criterion_of(sampler: &Sampler) -> SpacingCriterion {
    let sc = |theta: Option<f64>| theta.map(|t| 2.0 * t.to_radians().tan());
    let diagonal = sc(solve(sampler, &[45.0, 135.0, 225.0, 315.0], 4.0));
    SpacingCriterion {
        c0_c180: sc(solve(sampler, &[0.0, 180.0], 2.0)),
        c90_c270: sc(solve(sampler, &[90.0, 270.0], 2.0)),
        diagonal: diagonal.map(|d| d / std::f64::consts::SQRT_2),
        diagonal_along_diagonal: diagonal,
    }
}
