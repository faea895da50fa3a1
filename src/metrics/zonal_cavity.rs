//! The IES zonal cavity method's flux apparatus: the lumens of the nine
//! downward 10° zones, the zonal multipliers that turn them into a direct
//! ratio at a room cavity ratio, and the ten EULUMDAT direct ratios built on
//! them. The coefficients of utilization that use these are
//! [`crate::rating::cu`]; the check of a file's declared direct ratios is
//! [`crate::rating::direct_ratio`].
//!
//! # Zone fluxes
//!
//! Φ₁ … Φ₉ are the luminaire's lumens in the downward 10° zones of γ
//! (0–10°, …, 80–90°) by the industry zonal method ([`zone_lumens`](crate::metrics::zone_lumens));
//! Φ_down = ΣΦ_N and Φ_up is the zone 90–180°. The shares D = Φ_down/Φ_ref and
//! U = Φ_up/Φ_ref are relative to the rated lamp lumens, or, for absolute
//! photometry (no lamp lumens), to the luminaire's own flux
//! ([`total_lumens`]).
//!
//! Type B and A tables have no γ. They are first resampled through the
//! [`Sampler`](crate::sample::Sampler) (bilinear) into a type C table, γ every
//! [`RESAMPLE_GAMMA_STEP_DEG`] and C every [`RESAMPLE_C_STEP_DEG`] over the
//! whole turn, and that table's zones are integrated by the same zonal
//! method. The fine grid keeps the resampling error far below the table's
//! rounding.
//!
//! # Direct ratio
//!
//! Each zone's flux reaches the work plane directly in the proportion
//! K_N = exp(−A_N·RCR^B_N) (the IES zonal multipliers [`ZONAL_MULTIPLIER_A`]
//! and [`ZONAL_MULTIPLIER_B`]); the direct ratio is DR = ΣK_N·Φ_N / Φ_down,
//! 1 at RCR 0 where there are no walls ([`zonal_direct_ratio`]).
//!
//! # The EULUMDAT direct ratios
//!
//! For the room indices k = 0.60 … 5.00 ([`ROOM_INDICES`]), the share of the
//! luminaire's flux that reaches the work plane directly (before any
//! reflection): the IES direct ratio at RCR = 5/k (the room index
//! k = L·W/(h·(L + W)) and RCR = 5h(L + W)/(L·W) describe the same room
//! cavity), taken as a share of the whole luminaire flux,
//!
//! DR(k) = Σ K_N(5/k)·Φ_N / (Φ_down + Φ_up).
//!
//! A luminaire whose light all goes straight down has DR = 1 for every k; one
//! whose light all goes up has DR = 0. Why the whole flux, and why not the
//! CIE 52 method the producers use, is told in [`crate::rating::direct_ratio`],
//! which compares these with what a file declares.

use crate::error::{Error, Result};
use crate::metrics::{Band, integrate, total_lumens};
use crate::model::{PhotometricType, Photometry};
use crate::sample::resample_type_c;

/// The IES zonal multiplier constants A_N of the zones 0–10° … 80–90°.
pub const ZONAL_MULTIPLIER_A: [f64; 9] =
    [0.0, 0.041, 0.070, 0.100, 0.136, 0.190, 0.315, 0.640, 2.10];

/// The IES zonal multiplier exponents B_N of the zones 0–10° … 80–90°.
pub const ZONAL_MULTIPLIER_B: [f64; 9] = [0.0, 0.98, 1.05, 1.12, 1.16, 1.25, 1.25, 1.25, 0.80];

/// The γ step (degrees) of the type C table a type B or A table is resampled into.
pub const RESAMPLE_GAMMA_STEP_DEG: f64 = 0.5;

/// The C step (degrees) of the type C table a type B or A table is resampled into.
pub const RESAMPLE_C_STEP_DEG: f64 = 1.0;

/// The room indices k of the ten EULUMDAT direct ratios.
pub const ROOM_INDICES: [f64; 10] = [0.60, 0.80, 1.00, 1.25, 1.50, 2.00, 2.50, 3.00, 4.00, 5.00];

/// What the shares of [`ZoneFluxes`] (and so a CU table's percentages) are
/// relative to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum FluxReference {
    /// The rated lamp lumens (relative photometry).
    Lamp,
    /// The luminaire's own flux (absolute photometry: no lamp lumens).
    Luminaire,
}

/// The lumens that relative figures (cd/klm, a CU table's percentages) are
/// per, and which flux that is: the rated lamp lumens, or for absolute
/// photometry (no lamp lumens) the luminaire's own, [`total_lumens`].
/// `None` when that is not a positive finite number (a dark table).
///
/// ```
/// use gonio::metrics::{FluxReference, reference_lumens};
/// // The synthetic profiles are rated at their flux, as one lamp.
/// let p = gonio::synth::lambertian(1000.0, 5.0)?;
/// assert_eq!(reference_lumens(&p), Some((1000.0, FluxReference::Lamp)));
/// # Ok::<(), gonio::Error>(())
/// ```
#[must_use]
pub fn reference_lumens(p: &Photometry) -> Option<(f64, FluxReference)> {
    let (lumens, reference) = match p.lamp_lumens() {
        Some(lamp) if !p.is_absolute() => (lamp, FluxReference::Lamp),
        _ => (total_lumens(p), FluxReference::Luminaire),
    };
    (lumens.is_finite() && lumens > 0.0).then_some((lumens, reference))
}

/// The fluxes a CU table is built on.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct ZoneFluxes {
    /// Lumens in the downward 10° zones of γ 0–10°, 10–20°, …, 80–90°.
    pub zone_lumens: [f64; 9],
    /// Downward flux Φ_down: the sum of [`zone_lumens`](Self::zone_lumens).
    pub downward_lumens: f64,
    /// Upward flux Φ_up (γ 90–180°), lumens.
    pub upward_lumens: f64,
    /// The lumens the shares are relative to, Φ_ref.
    pub reference_lumens: f64,
    /// Whether Φ_ref is the lamp or the luminaire flux.
    pub reference: FluxReference,
}

impl ZoneFluxes {
    /// D = Φ_down/Φ_ref.
    #[must_use]
    pub fn downward_share(&self) -> f64 {
        self.downward_lumens / self.reference_lumens
    }

    /// U = Φ_up/Φ_ref.
    #[must_use]
    pub fn upward_share(&self) -> f64 {
        self.upward_lumens / self.reference_lumens
    }

    /// The IES direct ratio at this RCR (see [`zonal_direct_ratio`]); `None`
    /// when nothing goes down.
    #[must_use]
    pub fn direct_ratio(&self, rcr: f64) -> Option<f64> {
        zonal_direct_ratio(&self.zone_lumens, rcr)
    }
}

/// The fluxes of the zonal cavity method: the nine downward 10° zones by
/// the zonal method, the upward flux and the reference lumens (module docs).
///
/// Type B and A tables are resampled into type C first. Refuses a table that
/// is dark (no reference lumens) with [`Error::Argument`]. Allocates only for
/// types B and A.
pub fn zone_fluxes(p: &Photometry) -> Result<ZoneFluxes> {
    let resampled;
    let c = if p.photometric_type() == PhotometricType::C {
        p
    } else {
        resampled = as_type_c(p)?;
        &resampled
    };
    // The nine downward 10° zones and the upward half in one pass over the
    // table (each band is summed as `zone_lumens` sums it alone).
    let bands: [Band; 10] = std::array::from_fn(|n| match n {
        9 => Band::new(90.0, 180.0),
        _ => Band::new(10.0 * n as f64, 10.0 * n as f64 + 10.0),
    });
    let lumens = integrate(c, &bands);
    let mut zone = [0.0; 9];
    zone.copy_from_slice(&lumens[..9]);
    let downward_lumens = zone.iter().sum();
    let upward_lumens = lumens[9];
    let Some((reference_lumens, reference)) = reference_lumens(p) else {
        return Err(Error::Argument(
            "no lumens to relate the coefficients of utilization to: the table is dark".into(),
        ));
    };
    Ok(ZoneFluxes {
        zone_lumens: zone,
        downward_lumens,
        upward_lumens,
        reference_lumens,
        reference,
    })
}

/// A type B or A table resampled into type C over the whole sphere, γ every
/// [`RESAMPLE_GAMMA_STEP_DEG`], C every [`RESAMPLE_C_STEP_DEG`].
fn as_type_c(p: &Photometry) -> Result<Photometry> {
    let steps = |n: u32, step: f64| (0..n).map(move |i| f64::from(i) * step);
    let gamma: Vec<f64> = steps(361, RESAMPLE_GAMMA_STEP_DEG).collect();
    let c: Vec<f64> = steps(360, RESAMPLE_C_STEP_DEG).collect();
    resample_type_c(p, &gamma, &c)
}

/// The IES direct ratio DR = ΣK_N·Φ_N / ΣΦ_N with the zonal multipliers
/// K_N = exp(−A_N·RCR^B_N) ([`ZONAL_MULTIPLIER_A`], [`ZONAL_MULTIPLIER_B`]).
///
/// `zone_lumens` are the fluxes of the zones 0–10° … 80–90°. `None` when they
/// add up to nothing or the RCR is negative or not finite.
#[must_use]
pub fn zonal_direct_ratio(zone_lumens: &[f64; 9], rcr: f64) -> Option<f64> {
    let down: f64 = zone_lumens.iter().sum();
    if !(down > 0.0 && down.is_finite() && rcr >= 0.0 && rcr.is_finite()) {
        return None;
    }
    let direct: f64 = zone_lumens
        .iter()
        .zip(ZONAL_MULTIPLIER_A.iter().zip(&ZONAL_MULTIPLIER_B))
        .map(|(phi, (a, b))| phi * (-a * rcr.powf(*b)).exp())
        .sum();
    Some(direct / down)
}

/// The ten direct ratios from the zone fluxes of [`zone_fluxes`] (module
/// docs); all 0 when no light goes down.
#[must_use]
pub fn direct_ratios_of(fluxes: &ZoneFluxes) -> [f64; 10] {
    let total = fluxes.downward_lumens + fluxes.upward_lumens;
    ROOM_INDICES.map(|k| {
        zonal_direct_ratio(&fluxes.zone_lumens, 5.0 / k)
            .map_or(0.0, |dr| dr * fluxes.downward_lumens / total)
    })
}

/// The ten direct ratios of `p` for the room indices [`ROOM_INDICES`] (module
/// docs); all 0 only when no light goes down.
///
/// Refuses a dark table with [`Error::Argument`](crate::error::Error::Argument).
/// Allocates only for types B and A.
///
/// ```
/// // A narrow spot: all of it in the first 10° zone, whose multiplier is 1.
/// let p = gonio::synth::warn_spot(1000.0, 2000.0, 0.5)?;
/// let dr = gonio::metrics::direct_ratios(&p)?;
/// assert!(dr.iter().all(|&r| (r - 1.0).abs() < 1e-3), "{dr:?}");
/// # Ok::<(), gonio::Error>(())
/// ```
pub fn direct_ratios(p: &Photometry) -> Result<[f64; 10]> {
    Ok(direct_ratios_of(&zone_fluxes(p)?))
}
