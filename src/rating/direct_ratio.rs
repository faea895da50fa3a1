//! The ten direct ratios a EULUMDAT file declares, checked against the ones
//! gonio computes from its table ([`crate::metrics::direct_ratios`]: for the
//! room indices k = 0.60 … 5.00, the share of the luminaire's flux that
//! reaches the work plane directly, by the IES zonal multipliers at
//! RCR = 5/k, as a share of the whole luminaire flux).
//!
//! *Why the whole flux:* the declared ratios of real files are relative to
//! it, not to the downward flux: a corpus file with a downward fraction of
//! 0.33 declares 0.105 … 0.288, which is 0.33 × the downward-flux ratio
//! (0.32 … 0.85) to 0.01, and a floor uplight with 2 % downward declares
//! about 0.
//!
//! *Why not the CIE method:* producers compute these with the CIE 52 tables:
//! DR(k) = Σ cᵢ(k)·Fᵢ, Fᵢ the flux in the cones of π/2, π, 3π/2 and 2π sr
//! about the nadir (γ ≤ 41.4°, 60°, 75.5°, 90°) over the luminaire flux, and
//! cᵢ(k) tabulated coefficients. Those tables could not be established here
//! for the ten EULUMDAT room indices. The one open transcription found (in
//! the eulumdat-rs crate) disagrees with the declared ratios of the corpus by
//! 0.2–0.4 at small k. CIE 190's factors F_GL of the same form (the
//! `reference/ugr` folder of the shared data) come closer to the declared
//! ratios at k = 2, 3 and 4 (mostly within 0.01–0.03), but exist only for its
//! 19 rooms
//! (k = 1.0 … 4.8, one set per room shape), so not for k = 0.6, 0.8 or 5.
//! gonio's IES approximation differs from the declared ratios by 0.02–0.09
//! on most corpus files (measured by the test
//! `declared_direct_ratios_of_the_corpus` in `tests/rating_cu.rs`), and
//! [`check_declared`] therefore warns only past [`DECLARED_TOLERANCE`].

use crate::error::{Warning, WarningCode};
use crate::metrics::{ROOM_INDICES, direct_ratios};
use crate::model::{Header, Photometry};

/// How far (absolute, in direct-ratio units 0–1) a declared ratio may be from
/// the computed one before [`check_declared`] warns: the difference between
/// the producers' CIE method and this one.
pub const DECLARED_TOLERANCE: f64 = 0.10;

/// The EULUMDAT line of the first direct ratio after `lamp_sets` lamp sets.
fn first_line(lamp_sets: usize) -> u32 {
    u32::try_from(26 + 6 * lamp_sets + 1).unwrap_or(u32::MAX)
}

/// Declared against computed direct ratios of a EULUMDAT file.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct DirectRatioComparison {
    /// The ratios in the file.
    pub declared: [f64; 10],
    /// The ratios computed from the table (default method).
    pub computed: [f64; 10],
    /// The largest |declared − computed|.
    pub max_difference: f64,
}

/// Compares the direct ratios a EULUMDAT header declares with the computed
/// ones; `None` for IES input, a file that declares only zeros, or a table
/// with no light (nothing to compare).
#[must_use]
pub fn compare_declared(p: &Photometry) -> Option<DirectRatioComparison> {
    let Header::Ldt(h) = p.header() else {
        return None;
    };
    if h.direct_ratios.iter().all(|&r| r == 0.0) {
        return None;
    }
    let computed = direct_ratios(p).ok()?;
    let max_difference = h
        .direct_ratios
        .iter()
        .zip(&computed)
        .map(|(d, c)| (d - c).abs())
        // NaN (a corrupt field) counts as a difference.
        .fold(
            0.0,
            |m: f64, d| if d.is_nan() { f64::INFINITY } else { m.max(d) },
        );
    Some(DirectRatioComparison {
        declared: h.direct_ratios,
        computed,
        max_difference,
    })
}

/// A warning when the declared direct ratios of a EULUMDAT file differ from
/// the computed ones by more than [`DECLARED_TOLERANCE`] at some room index
/// (empty otherwise; see [`compare_declared`]).
#[must_use]
pub fn check_declared(p: &Photometry) -> Vec<Warning> {
    let Some(c) = compare_declared(p) else {
        return Vec::new();
    };
    if c.max_difference <= DECLARED_TOLERANCE {
        return Vec::new();
    }
    let Header::Ldt(h) = p.header() else {
        return Vec::new();
    };
    let (i, d) = c
        .declared
        .iter()
        .zip(&c.computed)
        .map(|(d, k)| (d - k).abs())
        .enumerate()
        .fold((0, 0.0), |best, (i, d)| {
            if d > best.1 || d.is_nan() {
                (i, d)
            } else {
                best
            }
        });
    vec![Warning::at(
        first_line(h.lamp_sets.len()) + i as u32,
        WarningCode::DirectRatioMismatch,
        format!(
            "direct ratio for k = {:.2} in the header is {:.3}, the table gives {:.3} \
             (difference {d:.3}, more than {DECLARED_TOLERANCE})",
            ROOM_INDICES[i], c.declared[i], c.computed[i]
        ),
    )]
}
