//! What a data sheet derives from the candela table: flux and light output
//! ratios, zonal lumens, beam and field angles, the CIE flux code, and the
//! zone fluxes and direct ratios of the IES zonal cavity method. The
//! data-sheet summary that gathers them with the ratings is [`crate::summary`].
//!
//! Every figure here is computed from the table as stored, by the industry
//! zonal method ([`total_lumens`]), unless its documentation says otherwise.

mod beam;
mod flux;
mod flux_code;
mod zonal;
mod zonal_cavity;

pub use beam::{
    BEAM_FRACTION, BeamAngles, FIELD_FRACTION, PlaneAngles, angles_in_plane, beam_angles,
};
pub(crate) use flux::{Band, integrate, ratio, table_fluxes};
pub use flux::{
    FluxSplit, LDT_RATIO_TOLERANCE_POINTS, ZONAL_INTERPOLANT_TOLERANCE, check_ldt_ratios, dlor,
    downward_fraction, flux_split, lor, table_warnings, total_lumens, ulor,
};
pub use flux_code::{CieFluxCode, cie_flux_code, cone_half_angles_deg};
pub use zonal::{BAND_WIDTH_DEG, NAMED_ZONES, ZonalLumens, Zone, zonal_lumens, zone_lumens};
pub use zonal_cavity::{
    FluxReference, RESAMPLE_C_STEP_DEG, RESAMPLE_GAMMA_STEP_DEG, ROOM_INDICES, ZONAL_MULTIPLIER_A,
    ZONAL_MULTIPLIER_B, ZoneFluxes, direct_ratios, direct_ratios_of, reference_lumens,
    zonal_direct_ratio, zone_fluxes,
};
