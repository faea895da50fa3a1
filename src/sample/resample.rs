//! Resampling any photometry onto a type C grid through the [`Sampler`]: the
//! way the zonal methods that need γ (the zonal cavity fluxes, for one) read
//! type B and A tables.

use crate::error::{Error, Result};
use crate::model::{CandelaTable, PhotometricType, Photometry};

use super::Sampler;

/// The most values [`resample_type_c`] builds (8 MB of f64), checked before
/// anything is allocated.
pub const MAX_RESAMPLED_VALUES: usize = 1_000_000;

/// `p` resampled by the bilinear [`Sampler`] onto the type C grid of the
/// planes `c_deg` × the angles `gamma_deg` (degrees, each strictly
/// increasing), keeping the header: the values are the sampled absolute
/// candela with the header's [`candela_scale`](Photometry::candela_scale)
/// divided back out, so the result gives the same absolute candela and
/// lumens as the interpolated source.
///
/// Refuses more than [`MAX_RESAMPLED_VALUES`] values with
/// [`Error::Argument`], and angle lists that [`Photometry::new`] refuses.
/// Allocates the new table.
///
/// ```
/// use gonio::sample::resample_type_c;
/// let p = gonio::synth::lambertian(1000.0, 5.0)?;
/// let q = resample_type_c(&p, &[0.0, 30.0, 60.0, 90.0], &[0.0, 90.0])?;
/// assert_eq!(q.values().len(), 8);
/// assert!((q.candela(1, 0) - p.candela(0, 0)).abs() < 1e-9);
/// # Ok::<(), gonio::Error>(())
/// ```
pub fn resample_type_c(p: &Photometry, gamma_deg: &[f64], c_deg: &[f64]) -> Result<Photometry> {
    let n = gamma_deg.len().saturating_mul(c_deg.len());
    if n > MAX_RESAMPLED_VALUES {
        return Err(Error::Argument(format!(
            "{} × {} angles make {n} values, more than the limit of {MAX_RESAMPLED_VALUES}",
            c_deg.len(),
            gamma_deg.len()
        )));
    }
    let sampler = Sampler::new(p);
    let scale = p.candela_scale();
    let unscale = if scale != 0.0 { 1.0 / scale } else { 0.0 };
    let mut values = Vec::with_capacity(n);
    for &c in c_deg {
        values.extend(
            gamma_deg
                .iter()
                .map(|&g| sampler.intensity_cgamma(c, g) * unscale),
        );
    }
    Photometry::new(
        CandelaTable {
            photometric_type: PhotometricType::C,
            vertical_angles: gamma_deg.to_vec(),
            horizontal_angles: c_deg.to_vec(),
            values,
        },
        p.header().clone(),
    )
}
