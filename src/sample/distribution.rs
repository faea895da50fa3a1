//! [`IntensityDistribution`]: intensity as a function of direction, the
//! interface illuminance, shaping and plots consume, implemented by both
//! samplers, closures and `Arc`s of them.

use std::sync::Arc;

use glam::DVec3;

/// Luminous intensity as a function of direction.
///
/// `dir` is a unit vector from the luminaire in its own frame (x = C0, y = C90,
/// z up, nadir −z); the result is in candela. Negative and non-finite results
/// are treated as 0 by the illuminance functions.
pub trait IntensityDistribution: Send + Sync {
    /// Intensity in candela toward the unit direction `dir` (luminaire frame).
    fn intensity(&self, dir: DVec3) -> f64;

    /// [`intensity`](Self::intensity) toward each of `dirs`, into `out`
    /// (`out.len() == dirs.len()`; extra elements of the longer slice are
    /// left alone). By default one call per direction; the samplers run
    /// their batch lookups. The grids call this once per chunk of points.
    fn intensity_into(&self, dirs: &[DVec3], out: &mut [f64]) {
        for (o, &d) in out.iter_mut().zip(dirs) {
            *o = self.intensity(d);
        }
    }

    /// [`intensity_into`](Self::intensity_into) with the directions as three
    /// coordinate slices, `(x[k], y[k], z[k])`, which the grids fill in
    /// vector registers (`out.len()` values; every slice at least that
    /// long). By default one call per direction; the exact sampler runs its
    /// batch lookup.
    fn intensity_into_soa(&self, x: &[f64], y: &[f64], z: &[f64], out: &mut [f64]) {
        for (((o, &x), &y), &z) in out.iter_mut().zip(x).zip(y).zip(z) {
            *o = self.intensity(DVec3::new(x, y, z));
        }
    }
}

impl<F> IntensityDistribution for F
where
    F: Fn(DVec3) -> f64 + Send + Sync,
{
    #[inline]
    fn intensity(&self, dir: DVec3) -> f64 {
        self(dir)
    }
}

impl<T: IntensityDistribution + ?Sized> IntensityDistribution for Arc<T> {
    #[inline]
    fn intensity(&self, dir: DVec3) -> f64 {
        (**self).intensity(dir)
    }

    #[inline]
    fn intensity_into(&self, dirs: &[DVec3], out: &mut [f64]) {
        (**self).intensity_into(dirs, out);
    }

    #[inline]
    fn intensity_into_soa(&self, x: &[f64], y: &[f64], z: &[f64], out: &mut [f64]) {
        (**self).intensity_into_soa(x, y, z, out);
    }
}

/// The sampler of a photometric file is the distribution renderers and tools
/// use: bilinear (or smooth) lookup on the full sphere, in candela.
impl IntensityDistribution for super::Sampler {
    #[inline]
    fn intensity(&self, dir: DVec3) -> f64 {
        super::Sampler::intensity(self, dir)
    }

    #[inline]
    fn intensity_into(&self, dirs: &[DVec3], out: &mut [f64]) {
        let n = dirs.len().min(out.len());
        // The lengths agree by construction, so this cannot refuse.
        let _ = super::Sampler::intensity_batch_f64(self, &dirs[..n], &mut out[..n]);
    }

    #[inline]
    fn intensity_into_soa(&self, x: &[f64], y: &[f64], z: &[f64], out: &mut [f64]) {
        let n = x.len().min(y.len()).min(z.len()).min(out.len());
        super::batch::exact_soa_f64(self, &x[..n], &y[..n], &z[..n], &mut out[..n]);
    }
}

impl IntensityDistribution for super::BakedSampler {
    #[inline]
    fn intensity(&self, dir: DVec3) -> f64 {
        super::BakedSampler::intensity(self, dir)
    }

    #[inline]
    fn intensity_into(&self, dirs: &[DVec3], out: &mut [f64]) {
        let n = dirs.len().min(out.len());
        // The lengths agree by construction, so this cannot refuse.
        let _ = super::BakedSampler::intensity_batch_f64(self, &dirs[..n], &mut out[..n]);
    }
}
