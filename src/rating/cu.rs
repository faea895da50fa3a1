//! Coefficients of utilization (CU) by the IES zonal cavity method: the table
//! North American data sheets print, RCR 0–10 against 18 ceiling/wall
//! reflectance pairs.
//!
//! # The method
//!
//! A room is three cavities: the *ceiling cavity* above the luminaires, the
//! *room cavity* between the luminaire plane and the work plane, and the
//! *floor cavity* below the work plane. Each outer cavity is replaced by a
//! flat surface of an *effective reflectance* (ρcc for the ceiling cavity,
//! ρfc for the floor cavity; the data sheet fixes ρfc = 20 %), and the room
//! cavity's shape is one number, the room cavity ratio
//! RCR = 5·h·(L + W)/(L·W) (h the cavity height, L and W the room's sides).
//! The CU is the share of the lamp lumens that reaches the work plane, directly
//! or after any number of inter-reflections.
//!
//! 1. **Zonal fluxes.** Φ₁ … Φ₉ are the luminaire's lumens in the nine
//!    downward 10° zones of γ (0–10°, …, 80–90°), by the industry zonal
//!    method of [`crate::metrics`] ([`zone_fluxes`]); Φ_down = ΣΦ_N and Φ_up is
//!    the zone 90–180°. D = Φ_down/Φ_ref and U = Φ_up/Φ_ref, where Φ_ref is
//!    the rated lamp lumens, or, for absolute photometry (no lamp lumens),
//!    the luminaire's own flux ([`crate::metrics::total_lumens`]), so that the CU is a share
//!    of the luminaire lumens there.
//! 2. **Direct ratio.** Each zone's flux reaches the work plane directly in
//!    the proportion K_N = exp(−A_N·RCR^B_N) (the IES zonal multipliers,
//!    [`crate::metrics::zonal_direct_ratio`]), with
//!    A = 0, .041, .070, .100, .136, .190, .315, .640, 2.10 and B = 0, .98,
//!    1.05, 1.12, 1.16, 1.25, 1.25, 1.25, .80 for zones 1 … 9. The direct
//!    ratio is DR = ΣK_N·Φ_N / Φ_down (1 at RCR 0, where there are no walls).
//! 3. **Form factor.** f is the form factor between the ceiling and floor
//!    planes of the room cavity: .827 .689 .579 .489 .415 .355 .306 .265
//!    .231 .202 at RCR 1 … 10 (IES table), 1 at RCR 0. The table is IES
//!    LM-57's approximation f ≈ 0.026 + 0.503·e^(−0.270·RCR) +
//!    0.470·e^(−0.119·RCR) to three places (and close to the exact form factor
//!    of a square room's floor and ceiling); between integers (a fine RCR
//!    step) f is that approximation plus the table's offset from it
//!    interpolated linearly, so it equals the table at every integer and is
//!    smooth between.
//! 4. **Cavity coefficients.**
//!    C1 = (1−ρw)(1−f²)·RCR / (2.5ρw(1−f²) + RCR·f(1−ρw)),
//!    C2 = (1−ρcc)(1+f)/(1+ρcc·f), C3 = (1−ρfc)(1+f)/(1+ρfc·f),
//!    C0 = C1 + C2 + C3.
//! 5. **CU.** The sum of three terms,
//!
//!    ```text
//!    CU = 2.5ρw·C1·C3·(1−DR)·D / (RCR(1−ρw)(1−ρfc)C0)
//!       + ρcc·C2·C3·U / ((1−ρcc)(1−ρfc)C0)
//!       + (1 − ρfc·C3(C1+C2)/((1−ρfc)C0))·DR·D/(1−ρfc)
//!    ```
//!
//!    the first the light the walls pass on, the second the upward light the
//!    ceiling returns, the third the direct light less what the work plane
//!    reflects back up and loses. At RCR 0 (no walls) it becomes
//!    CU = (D + ρcc·U)/(1 − ρcc·ρfc).
//!
//! The table is percent (100·CU) for RCR 0, 1, …, 10 and the columns of
//! [`STANDARD_COLUMNS`] (ρcc/ρw 80/70 80/50 80/30 80/10, 70/70 70/50 70/30
//! 70/10, 50/50 50/30 50/10, 30/50 30/30 30/10, 10/50 10/30 10/10, 0/0),
//! rounded half away from zero to integers as Photometric Toolbox prints
//! them; the unrounded values are kept beside. [`CuOptions`] chooses another
//! floor cavity reflectance or a finer RCR step.
//!
//! With all reflectances 0 the CU is DR·D: only direct light counts.
//!
//! # Types B and A
//!
//! Their tables have no γ: [`zone_fluxes`] resamples them into a type C
//! table first (see [`crate::metrics`], *zonal cavity*).

use crate::error::{Error, Result};
use crate::metrics::{ZoneFluxes, zone_fluxes};
use crate::model::Photometry;

/// The IES form factor f of the room cavity at RCR 1 … 10.
pub const FORM_FACTOR: [f64; 10] = [
    0.827, 0.689, 0.579, 0.489, 0.415, 0.355, 0.306, 0.265, 0.231, 0.202,
];

/// The largest room cavity ratio of a table.
pub const MAX_RCR: f64 = 10.0;

/// The effective floor cavity reflectance of a standard data sheet (20 %).
pub const DEFAULT_FLOOR_CAVITY_REFLECTANCE: f64 = 0.20;

/// One column of a CU table: the effective ceiling cavity and wall
/// reflectances, as fractions 0–1.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct CeilingWall {
    /// Effective ceiling cavity reflectance ρcc, 0–1.
    pub ceiling_cavity: f64,
    /// Wall reflectance ρw, 0–1.
    pub wall: f64,
}

impl CeilingWall {
    /// The pair from percentages (80, 50 → 0.80, 0.50).
    #[must_use]
    pub const fn from_percent(ceiling_cavity: u8, wall: u8) -> CeilingWall {
        CeilingWall {
            ceiling_cavity: ceiling_cavity as f64 / 100.0,
            wall: wall as f64 / 100.0,
        }
    }

    /// The heading of the column, "80/50".
    #[must_use]
    pub fn label(&self) -> String {
        format!(
            "{}/{}",
            (100.0 * self.ceiling_cavity).round(),
            (100.0 * self.wall).round()
        )
    }
}

/// The 18 columns of a standard CU table, ρcc/ρw in percent: 80/70 80/50
/// 80/30 80/10, 70/70 70/50 70/30 70/10, 50/50 50/30 50/10, 30/50 30/30
/// 30/10, 10/50 10/30 10/10, 0/0.
pub const STANDARD_COLUMNS: [CeilingWall; 18] = [
    CeilingWall::from_percent(80, 70),
    CeilingWall::from_percent(80, 50),
    CeilingWall::from_percent(80, 30),
    CeilingWall::from_percent(80, 10),
    CeilingWall::from_percent(70, 70),
    CeilingWall::from_percent(70, 50),
    CeilingWall::from_percent(70, 30),
    CeilingWall::from_percent(70, 10),
    CeilingWall::from_percent(50, 50),
    CeilingWall::from_percent(50, 30),
    CeilingWall::from_percent(50, 10),
    CeilingWall::from_percent(30, 50),
    CeilingWall::from_percent(30, 30),
    CeilingWall::from_percent(30, 10),
    CeilingWall::from_percent(10, 50),
    CeilingWall::from_percent(10, 30),
    CeilingWall::from_percent(10, 10),
    CeilingWall::from_percent(0, 0),
];

/// Choices for [`cu_table_with`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CuOptions {
    /// Effective floor cavity reflectance ρfc, 0 ≤ ρfc < 1. By default
    /// [`DEFAULT_FLOOR_CAVITY_REFLECTANCE`] (0.20).
    pub floor_cavity_reflectance: f64,
    /// Step between the rows' RCR, in (0, 10]. By default 1 (rows RCR 0 … 10);
    /// the last row is RCR 10 even when the step does not divide it.
    pub rcr_step: f64,
}

impl Default for CuOptions {
    fn default() -> Self {
        CuOptions {
            floor_cavity_reflectance: DEFAULT_FLOOR_CAVITY_REFLECTANCE,
            rcr_step: 1.0,
        }
    }
}

/// One row of a CU table.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct CuRow {
    /// Room cavity ratio.
    pub rcr: f64,
    /// The direct ratio DR at this RCR (0 when nothing goes down).
    pub direct_ratio: f64,
    /// CU in percent per column, rounded half away from zero.
    pub percent: Vec<i64>,
    /// CU in percent per column, unrounded.
    pub percent_exact: Vec<f64>,
}

/// A CU table by the IES zonal cavity method (see the module docs).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct CuTable {
    /// Effective floor cavity reflectance ρfc, 0–1.
    pub floor_cavity_reflectance: f64,
    /// The columns, in order.
    pub columns: Vec<CeilingWall>,
    /// The rows, RCR increasing from 0 to 10.
    pub rows: Vec<CuRow>,
    /// The fluxes the table is built on.
    pub fluxes: ZoneFluxes,
}

impl CuTable {
    /// The row at this RCR (exact match), if the table has it.
    #[must_use]
    pub fn row(&self, rcr: f64) -> Option<&CuRow> {
        self.rows.iter().find(|r| r.rcr == rcr)
    }

    /// The index of the column with these reflectances (exact match).
    #[must_use]
    pub fn column(&self, ceiling_cavity: f64, wall: f64) -> Option<usize> {
        self.columns
            .iter()
            .position(|c| c.ceiling_cavity == ceiling_cavity && c.wall == wall)
    }
}

/// The continuous approximation of the form factor in IES LM-57,
/// f ≈ 0.026 + 0.503·e^(−0.270·RCR) + 0.470·e^(−0.119·RCR).
fn lm57_form_factor(rcr: f64) -> f64 {
    0.026 + 0.503 * (-0.270 * rcr).exp() + 0.470 * (-0.119 * rcr).exp()
}

/// The room cavity form factor f at this RCR ≥ 0 (module docs, step 3): the
/// IES table [`FORM_FACTOR`] at the integers 1 … 10, 1 at RCR 0, and between
/// them LM-57's continuous approximation plus the table's offset from it
/// (at most 0.001) interpolated linearly; beyond 10 the approximation with
/// the offset of RCR 10.
#[must_use]
pub fn form_factor(rcr: f64) -> f64 {
    let table = |i: usize| if i == 0 { 1.0 } else { FORM_FACTOR[i - 1] };
    let offset = |i: usize| table(i) - lm57_form_factor(i as f64);
    let r = rcr.max(0.0);
    let lo = (r.floor() as usize).min(FORM_FACTOR.len());
    let hi = (lo + 1).min(FORM_FACTOR.len());
    let t = if hi > lo { r - lo as f64 } else { 0.0 };
    lm57_form_factor(r) + (1.0 - t) * offset(lo) + t * offset(hi)
}

/// The coefficient of utilization (a fraction, not percent) by the zonal
/// cavity formula of the module docs (step 5).
///
/// `ceiling_cavity`, `wall` and `floor_cavity` are the reflectances ρcc, ρw,
/// ρfc (0 ≤ ρ < 1); `direct_ratio` is DR; `downward_share` and
/// `upward_share` are D and U. At `rcr` = 0 the closed form
/// (D + ρcc·U)/(1 − ρcc·ρfc).
#[must_use]
pub fn coefficient_of_utilization(
    rcr: f64,
    ceiling_cavity: f64,
    wall: f64,
    floor_cavity: f64,
    direct_ratio: f64,
    downward_share: f64,
    upward_share: f64,
) -> f64 {
    let (rcc, rw, rfc) = (ceiling_cavity, wall, floor_cavity);
    let (dr, d, u) = (direct_ratio, downward_share, upward_share);
    if rcr <= 0.0 {
        return (d + rcc * u) / (1.0 - rcc * rfc);
    }
    let f = form_factor(rcr);
    let f2 = 1.0 - f * f;
    let c1 = (1.0 - rw) * f2 * rcr / (2.5 * rw * f2 + rcr * f * (1.0 - rw));
    let c2 = (1.0 - rcc) * (1.0 + f) / (1.0 + rcc * f);
    let c3 = (1.0 - rfc) * (1.0 + f) / (1.0 + rfc * f);
    let c0 = c1 + c2 + c3;
    let walls = 2.5 * rw * c1 * c3 * (1.0 - dr) * d / (rcr * (1.0 - rw) * (1.0 - rfc) * c0);
    let ceiling = rcc * c2 * c3 * u / ((1.0 - rcc) * (1.0 - rfc) * c0);
    let direct = (1.0 - rfc * c3 * (c1 + c2) / ((1.0 - rfc) * c0)) * dr * d / (1.0 - rfc);
    walls + ceiling + direct
}

/// The standard CU table of `p`: RCR 0–10, the 18 [`STANDARD_COLUMNS`],
/// ρfc = 20 % (see [`cu_table_with`]).
///
/// ```
/// // All the flux of a Lambertian downlight goes down: at RCR 0 the CU is
/// // D/(1 − ρcc·ρfc) = 1/(1 − 0.8·0.2) → 119 %.
/// let p = gonio::synth::lambertian(1000.0, 5.0)?;
/// let table = gonio::rating::cu::cu_table(&p)?;
/// assert_eq!(table.rows[0].percent[0], 119);
/// assert_eq!(table.rows.len(), 11);
/// # Ok::<(), gonio::Error>(())
/// ```
pub fn cu_table(p: &Photometry) -> Result<CuTable> {
    cu_table_with(p, &CuOptions::default())
}

/// The CU table of `p` with the standard columns and the given options.
///
/// Refuses a dark table, a floor cavity reflectance outside [0, 1) or an RCR
/// step outside (0, 10] with [`Error::Argument`]. Allocates the table.
pub fn cu_table_with(p: &Photometry, options: &CuOptions) -> Result<CuTable> {
    let rfc = options.floor_cavity_reflectance;
    if !(0.0..1.0).contains(&rfc) {
        return Err(Error::Argument(format!(
            "floor cavity reflectance must be in [0, 1), got {rfc}"
        )));
    }
    let step = options.rcr_step;
    if !(step > 0.0 && step <= MAX_RCR) {
        return Err(Error::Argument(format!(
            "RCR step must be in (0, {MAX_RCR}], got {step}"
        )));
    }
    let fluxes = zone_fluxes(p)?;
    let (d, u) = (fluxes.downward_share(), fluxes.upward_share());
    let n = (MAX_RCR / step - 1e-9).ceil() as usize;
    let rows = (0..=n)
        .map(|i| {
            // Rounded to 1e-9 so that steps like 0.1 give 0.3, not 0.30000000000000004.
            let rcr = ((i as f64 * step).min(MAX_RCR) * 1e9).round() / 1e9;
            let dr = fluxes.direct_ratio(rcr).unwrap_or(0.0);
            let percent_exact: Vec<f64> = STANDARD_COLUMNS
                .iter()
                .map(|c| {
                    100.0 * coefficient_of_utilization(rcr, c.ceiling_cavity, c.wall, rfc, dr, d, u)
                })
                .collect();
            CuRow {
                rcr,
                direct_ratio: dr,
                percent: percent_exact.iter().map(|v| v.round() as i64).collect(),
                percent_exact,
            }
        })
        .collect();
    Ok(CuTable {
        floor_cavity_reflectance: rfc,
        columns: STANDARD_COLUMNS.to_vec(),
        rows,
        fluxes,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::metrics::zonal_direct_ratio;

    #[test]
    fn form_factor_is_the_table_at_integers_and_monotone_between() {
        assert_eq!(form_factor(0.0), 1.0);
        for (i, &f) in FORM_FACTOR.iter().enumerate() {
            let got = form_factor((i + 1) as f64);
            assert!((got - f).abs() < 1e-12, "RCR {}: {got} vs {f}", i + 1);
        }
        let mut last = 1.0;
        for k in 1..=200 {
            let f = form_factor(k as f64 * 0.05);
            assert!(
                f < last,
                "not decreasing at RCR {}: {f} ≥ {last}",
                k as f64 * 0.05
            );
            last = f;
        }
        // LM-57's approximation alone is within 0.001 of the IES table.
        for (i, &f) in FORM_FACTOR.iter().enumerate() {
            let a = lm57_form_factor((i + 1) as f64);
            assert!(
                (a - f).abs() < 1e-3,
                "RCR {}: approximation {a} vs {f}",
                i + 1
            );
        }
    }

    #[test]
    fn zonal_multipliers_fall_with_rcr() {
        let mut zones = [0.0; 9];
        zones[8] = 1.0;
        // Zone 9 alone: K = exp(−2.10·RCR^0.8).
        let got = zonal_direct_ratio(&zones, 5.0).unwrap();
        assert!((got - (-2.10 * 5f64.powf(0.8)).exp()).abs() < 1e-15);
        zones = [0.0; 9];
        zones[0] = 1.0;
        assert_eq!(zonal_direct_ratio(&zones, 10.0), Some(1.0));
        assert_eq!(zonal_direct_ratio(&[0.0; 9], 1.0), None);
    }
}
