//! What the sampler benches share: the test profile, its tables and a fixed
//! stream of pseudo-random coordinates, so that `sample` and `batch` time the
//! same lookups.
#![allow(dead_code)]

use gonio::Photometry;
use gonio::synth::{Layout, from_fn};

/// `n` evenly spaced values from `a` to `b` inclusive.
pub(crate) fn range(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| a + (b - a) * k as f64 / (n - 1).max(1) as f64)
        .collect()
}

/// A cosⁿ spot with an asymmetric side lobe, I(C, γ) in degrees.
pub(crate) fn profile(c: f64, g: f64) -> f64 {
    let (c, g) = (c.to_radians(), g.to_radians());
    1000.0 * g.cos().max(0.0).powi(6) + 100.0 * (1.0 + c.cos() * g.sin()) + 5.0
}

/// [`profile`] on the C planes `c` × the angles `g`.
pub(crate) fn table(c: Vec<f64>, g: Vec<f64>) -> Photometry {
    from_fn(&Layout::new(g, c), profile).expect("valid table")
}

/// xorshift64*: a fixed, dependency-free stream of `n` values in [−1, 1).
pub(crate) fn stream(n: usize) -> Vec<f64> {
    let mut x = 0x2545_F491_4F6C_DD1Du64;
    (0..n)
        .map(|_| {
            x ^= x >> 12;
            x ^= x << 25;
            x ^= x >> 27;
            (x.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        })
        .collect()
}
