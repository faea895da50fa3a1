//! **gonio** reads goniometric light profiles — IES LM-63 (1986, 1991, 1995,
//! 2002, 2019) and EULUMDAT — into one candela table, samples the intensity
//! in any direction, integrates it back to lumens, computes illuminance on
//! planes and draws goniometric diagrams.
//!
//! ```
//! use gonio::sample::Sampler;
//!
//! // A Warn spot of 1000 lm with exponent 10, as a renderer or a test would build it.
//! let p = gonio::synth::warn_spot(1000.0, 10.0, 0.5)?;
//! let total = gonio::metrics::total_lumens(&p);
//! assert!((total - 1000.0).abs() < 1e-9, "{total}"); // normalised to its zonal flux
//!
//! let beam = gonio::metrics::beam_angles(&p).expect("a lit profile");
//! assert!((beam.average_beam_deg - 42.17).abs() < 0.1);
//!
//! let sampler = Sampler::new(&p);
//! let nadir = sampler.intensity(glam::DVec3::NEG_Z);
//! // Φ(s+1)/2π, to the zonal method's error on a 0.5° grid (0.013 %).
//! assert!((nadir - 1000.0 * 11.0 / (2.0 * std::f64::consts::PI)).abs() < 0.5);
//! # Ok::<(), gonio::Error>(())
//! ```
//!
//! Reading a file is one call, [`read`]; writing one is [`write()`], which
//! converts between the formats as the extension asks.
//!
//! # Conventions
//!
//! These hold everywhere in the crate and are not repeated per function.
//!
//! * **Luminaire frame.** x points along C0, y along C90, z up; the nadir is
//!   −z. Positions and lengths are in metres.
//! * **Type C** (almost every file): the direction of (C, γ) is
//!   d = (sin γ·cos C, sin γ·sin C, −cos γ); γ = 0 is the nadir, 180° the
//!   zenith, and C turns counter-clockwise seen from above. The IES horizontal
//!   angle is the EULUMDAT C angle.
//! * **Type B** (floodlights): the polar axis is y;
//!   d(H, V) = (cos H·sin V, sin H, −cos H·cos V), so the beam axis H = V = 0
//!   is the nadir and H = ±90° are the poles; dΩ = cos H dH dV. The IES
//!   horizontal angles are H, the vertical angles V.
//! * **Type A** (automotive): the polar axis is x; see [`geometry`].
//! * **Angles** are degrees at the boundary (files, CLI, `*_deg` names) and
//!   radians inside.
//! * **Units** are in names: `lumens`, `candela`, `lux`, `metres`. Absolute
//!   candela = value as written × [`Photometry::candela_scale`]; EULUMDAT
//!   values are cd/klm.
//! * **Symmetry** is kept as stored and unfolded by the [`Sampler`]
//!   (see [`Symmetry`](model::Symmetry)); intensity outside the measured range is zero,
//!   negative values in files are kept and read as zero.
//! * **Flux** reported as `total_lumens` is the industry zonal method of
//!   [`metrics`], which reproduces Photometric Toolbox; the exact integral of the
//!   interpolant is [`Sampler::total_lumens_interpolant`](sample::Sampler::total_lumens_interpolant).
//!
//! The library never prints, never exits and never panics on input: every
//! refusal is an [`Error`], and parse errors carry the file, line and column.
#![deny(missing_docs)]

#[cfg(feature = "parquet")]
pub mod catalogue;
pub mod colour;
pub mod error;
#[cfg(feature = "export")]
pub mod export;
pub mod format;
pub mod geometry;
pub mod illuminance;
pub mod metrics;
pub mod model;
#[cfg(feature = "plot")]
pub mod plot;
pub mod rating;
#[cfg(feature = "report")]
pub mod report;
pub mod sample;
pub mod spectral;
pub mod summary;
pub mod synth;
#[cfg(test)]
mod test_support;
pub mod units;

pub use error::{Error, Result};
pub use format::{parse, read, write};
pub use model::Photometry;
pub use sample::Sampler;

// The model and everything built from it can be shared across threads.
const _: () = {
    const fn assert_send_sync<T: Send + Sync>() {}
    assert_send_sync::<Photometry>();
    // Every public sampler, so that renderers can share one across threads.
    assert_send_sync::<sample::Sampler>();
    assert_send_sync::<sample::BakedSampler>();
    assert_send_sync::<sample::Shaped<sample::Sampler>>();
    assert_send_sync::<Error>();
    assert_send_sync::<summary::Summary>();
    // The illuminance value types cross threads too (rayon, renderers).
    assert_send_sync::<geometry::Pose>();
    assert_send_sync::<illuminance::Plane>();
    assert_send_sync::<illuminance::Stats>();
    assert_send_sync::<illuminance::GridReport>();
    assert_send_sync::<illuminance::Luminaire<std::sync::Arc<dyn sample::IntensityDistribution>>>();
    #[cfg(feature = "scene")]
    assert_send_sync::<illuminance::SceneSpec>();
};

/// The README's code blocks, compiled as doctests so the README stays true.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
