//! The CIE flux code N1 … N5 (CIE 52), type C.
//!
//! N1, N2, N3 are the per cent of the *downward* flux within the cones about
//! the nadir of solid angle π/2, π and 3π/2 sr, i.e. γ ≤ acos(3/4) ≈ 41.41°,
//! acos(1/2) = 60° and acos(1/4) ≈ 75.52° (a cone of half-angle a holds
//! 2π(1 − cos a) sr). N4 is the downward flux fraction in per cent (downward
//! flux ÷ luminaire flux, the DFF) and N5 the LOR in per cent; absolute
//! photometry, which has no lamp flux, has N5 = 100. That is how
//! manufacturers declare it: a luminaire with LOR 54 % and all its light
//! downward is `99 100 100 100 54`.
//!
//! The cones are integrated like zonal lumens ([`crate::metrics`]), with I
//! interpolated linearly in γ at the cone edge. A Lambertian distribution
//! gives 43.75, 75, 93.75 (1 − cos²a) in the limit of fine sampling.

use std::fmt;

use crate::metrics::{Band, integrate};
use crate::model::{PhotometricType, Photometry};

/// Half-angles of the three cones, degrees: acos(3/4), acos(1/2), acos(1/4).
#[must_use]
pub fn cone_half_angles_deg() -> [f64; 3] {
    [0.75f64, 0.5, 0.25].map(|c| c.acos().to_degrees())
}

/// The five numbers of the CIE flux code, in per cent (unrounded).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct CieFluxCode {
    /// % of the downward flux within γ ≤ 41.41° (π/2 sr).
    pub n1: f64,
    /// % of the downward flux within γ ≤ 60° (π sr).
    pub n2: f64,
    /// % of the downward flux within γ ≤ 75.52° (3π/2 sr).
    pub n3: f64,
    /// Downward flux fraction in % (downward flux ÷ luminaire flux).
    pub n4: f64,
    /// LOR in % (absolute photometry: 100).
    pub n5: f64,
}

impl CieFluxCode {
    /// The five numbers as an array, N1 first.
    #[must_use]
    pub const fn to_array(self) -> [f64; 5] {
        [self.n1, self.n2, self.n3, self.n4, self.n5]
    }
}

impl fmt::Display for CieFluxCode {
    /// The code as printed in reports: five integers, e.g. `44 75 94 100 100`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [a, b, c, d, e] = self.to_array().map(f64::round);
        write!(f, "{a} {b} {c} {d} {e}")
    }
}

/// The CIE flux code of a type C table; `None` for types B and A or when
/// there is no downward flux. Does not allocate.
#[must_use]
pub fn cie_flux_code(p: &Photometry) -> Option<CieFluxCode> {
    if p.photometric_type() != PhotometricType::C {
        return None;
    }
    let [c1, c2, c3, down, up] = integrate(p, &code_bands());
    code_of(p, [c1, c2, c3], down, up)
}

/// The bands of the code: the three cones, then the lower and the upper
/// hemisphere (those of [`crate::metrics::flux_split`]).
pub(crate) fn code_bands() -> [Band; 5] {
    let [a1, a2, a3] = cone_half_angles_deg();
    [
        Band::new(f64::NEG_INFINITY, a1),
        Band::new(f64::NEG_INFINITY, a2),
        Band::new(f64::NEG_INFINITY, a3),
        Band::new(f64::NEG_INFINITY, 90.0),
        Band::new(90.0, f64::INFINITY),
    ]
}

/// The code of a type C table from the flux of its cones and hemispheres.
pub(crate) fn code_of(p: &Photometry, cones: [f64; 3], down: f64, up: f64) -> Option<CieFluxCode> {
    let [c1, c2, c3] = cones;
    if down <= 0.0 {
        return None;
    }
    let lamp = p.lamp_lumens().filter(|&l| l.is_finite() && l > 0.0);
    let n4 = 100.0 * down / (down + up);
    let n5 = lamp.map_or(100.0, |l| 100.0 * (down + up) / l);
    Some(CieFluxCode {
        n1: 100.0 * c1 / down,
        n2: 100.0 * c2 / down,
        n3: 100.0 * c3 / down,
        n4,
        n5,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::metrics as flux;
    use crate::model::LampLumens;
    use crate::synth::{self, Layout};

    /// N1–N3 of a Lambertian sampled every 0.5°, percentage points: the
    /// interpolation at the cone edge (linear in γ, not in cosγ) is the only
    /// error, measured 2e-6 points (9e-4 at 5° steps).
    const LAMBERTIAN_POINTS_EPS: f64 = 1e-5;

    #[test]
    fn lambertian_gives_the_textbook_code() {
        let p = synth::lambertian(1000.0, 0.5).unwrap();
        let code = cie_flux_code(&p).unwrap();
        for (got, want) in [(code.n1, 43.75), (code.n2, 75.0), (code.n3, 93.75)] {
            let d = (got - want).abs();
            assert!(
                d <= LAMBERTIAN_POINTS_EPS,
                "got {got}, want {want}, diff {d:e}"
            );
        }
        let dlor = flux::dlor(&p).unwrap();
        let lor = flux::lor(&p).unwrap();
        assert!(
            (code.n4 - 100.0 * dlor / lor).abs() < 1e-9,
            "N4 {} vs DLOR / LOR {}",
            code.n4,
            dlor / lor
        );
        assert!((code.n5 - 100.0).abs() < 1e-9, "N5 {}", code.n5);
        assert_eq!(code.to_string(), "44 75 94 100 100");
    }

    #[test]
    fn absolute_and_half_down_isotropic() {
        // Absolute isotropic: N4 = DFF = 50 %, N5 = 100; the cones hold
        // 1 − cos a of the lower hemisphere: 25, 50, 75 %.
        let l = Layout::uniform(5.0, crate::synth::HorizontalRange::Single, 0.0).unwrap();
        let p = synth::from_fn(&l, |_, _| 3.0).unwrap();
        let code = cie_flux_code(&p).unwrap();
        let want = [25.0, 50.0, 75.0, 50.0, 100.0];
        for (got, want) in code.to_array().into_iter().zip(want) {
            assert!(
                (got - want).abs() < 1e-9,
                "got {got}, want {want}, eps 1e-9"
            );
        }
    }

    #[test]
    fn none_without_downward_flux_or_for_type_b() {
        let up = Layout::new(vec![90.0, 180.0], vec![0.0]);
        assert!(cie_flux_code(&synth::from_fn(&up, |_, _| 1.0).unwrap()).is_none());
        let l = Layout::new(vec![-90.0, 0.0, 90.0], vec![0.0, 90.0]);
        let b = synth::from_fn_with(&l, PhotometricType::B, LampLumens::Absolute, "b", |_, _| {
            1.0
        })
        .unwrap();
        assert!(cie_flux_code(&b).is_none());
    }
}
