//! Ratings built on the candela table: the figures data sheets quote.
//!
//! Each rating lives in its own file and reads the photometry through the
//! [`Sampler`](crate::sample::Sampler) or the stored table; none of them
//! prints, exits or panics on input.

//!
//! | module | figure |
//! |---|---|
//! | [`ugr`] | the CIE 117 / CIE 190 UGR table and the UGR at an observer |
//! | [`luminance`] | the luminance table L(C, γ) = I / A_p |
//! | [`cu`] | the coefficient-of-utilization table (IES zonal cavity method) |
//! | [`spacing`] | the IES spacing criterion |
//! | [`direct_ratio`] | the declared EULUMDAT direct ratios against the computed ones |
//! | [`bug`] | the BUG rating (IES TM-15-11) and its zone lumens |
//! | [`roadway`] | the IES roadway classification (type I–V, short/medium/long) |

pub mod bug;
pub mod cu;
#[cfg(feature = "gldf")]
pub mod declared;
pub mod direct_ratio;
pub mod luminance;
pub mod roadway;
pub mod spacing;
pub mod ugr;
