//! Tests of the sampler: planted closed-form distributions on every layout.

use super::*;
use crate::geometry::{direction_a_deg, direction_b_deg, direction_cgamma_deg};
use crate::test_support::{assert_within as assert_close, range, table, type_c};
use proptest::prelude::*;
use std::f64::consts::PI;

/// At grid nodes the value is the stored one up to the rounding of the
/// direction round trip.
const NODE_REL_EPS: f64 = 1e-9;
/// Between nodes of a 5° grid, bilinear interpolation of the test
/// distributions (|∂²I| ≤ 100 cd/rad²) errs by at most
/// 2 · (0.0873²/8) · 100 ≈ 0.19 cd.
const BETWEEN_EPS_CD: f64 = 0.2;
/// Closed-form flux checks.
const FLUX_REL_EPS: f64 = 1e-12;

fn rad(x: f64) -> f64 {
    x.to_radians()
}

fn assert_node(got: f64, want: f64, what: &str) {
    assert_close(got, want, NODE_REL_EPS * want.abs().max(1.0), what);
}

/// The asymmetric distribution and its symmetric variants (degrees in).
fn full(c: f64, g: f64) -> f64 {
    100.0
        + 50.0 * rad(c).cos() * rad(g).sin()
        + 20.0 * rad(c).sin() * rad(g).sin()
        + 10.0 * rad(g).cos()
}
fn sym_c0_c180(c: f64, g: f64) -> f64 {
    100.0 + 50.0 * rad(c).cos() * rad(g).sin() + 10.0 * rad(g).cos()
}
fn sym_c90_c270(c: f64, g: f64) -> f64 {
    100.0 + 20.0 * rad(c).sin() * rad(g).sin() + 30.0 * rad(c).cos().abs() * rad(g).sin()
}
fn sym_quadrant(c: f64, g: f64) -> f64 {
    100.0 + 50.0 * rad(c).cos().abs() * rad(g).sin() + 20.0 * rad(c).sin().abs() * rad(g).sin()
}
/// A distribution in degrees.
type Dist = fn(f64, f64) -> f64;

fn sym_rot(_c: f64, g: f64) -> f64 {
    100.0 + 50.0 * rad(g).cos()
}

/// Checks a type C layout against `f` at every node of the 5° full grid,
/// through both `intensity_cgamma` and `intensity`, and halfway between nodes.
fn check_layout(stored_c: Vec<f64>, f: Dist, what: &str) {
    let p = type_c(stored_c, range(0.0, 180.0, 37), f);
    let s = Sampler::new(&p);
    for ci in 0..72 {
        for gi in 0..=36 {
            let (c, g) = (ci as f64 * 5.0, gi as f64 * 5.0);
            let want = f(c, g);
            assert_node(
                s.intensity_cgamma(c, g),
                want,
                &format!("{what} cgamma({c},{g})"),
            );
            let d = direction_cgamma_deg(c, g) * 3.5;
            assert_node(s.intensity(d), want, &format!("{what} dir({c},{g})"));
            if gi < 36 {
                let (cm, gm) = (c + 2.5, g + 2.5);
                let got = s.intensity(direction_cgamma_deg(cm, gm));
                assert_close(
                    got,
                    f(cm, gm),
                    BETWEEN_EPS_CD,
                    &format!("{what} mid({cm},{gm})"),
                );
            }
        }
    }
}

#[test]
fn type_c_layouts_reproduce_their_distributions() {
    check_layout(range(0.0, 360.0, 73), full, "0-360");
    check_layout(range(0.0, 355.0, 72), full, "0-355");
    check_layout(range(0.0, 180.0, 37), sym_c0_c180, "0-180");
    check_layout(range(90.0, 270.0, 37), sym_c90_c270, "90-270");
    check_layout(range(0.0, 90.0, 19), sym_quadrant, "0-90");
    check_layout(vec![0.0], sym_rot, "one plane");
}

#[test]
fn c0_is_plus_x_and_c90_is_plus_y() {
    let s = Sampler::new(&type_c(range(0.0, 355.0, 72), range(0.0, 180.0, 37), full));
    // +x tipped 30° below the horizon: C0, γ = 60.
    let down = |v: DVec3| v * 60f64.to_radians().sin() - DVec3::Z * 60f64.to_radians().cos();
    assert_node(s.intensity(down(DVec3::X)), full(0.0, 60.0), "C0 at +x");
    assert_node(s.intensity(down(DVec3::Y)), full(90.0, 60.0), "C90 at +y");
    assert_node(
        s.intensity(down(-DVec3::X)),
        full(180.0, 60.0),
        "C180 at -x",
    );
    assert_node(
        s.intensity(down(-DVec3::Y)),
        full(270.0, 60.0),
        "C270 at -y",
    );
    assert!(
        (full(0.0, 60.0) - full(90.0, 60.0)).abs() > 10.0,
        "test must tell C0 from C90"
    );
    assert_node(s.intensity(-DVec3::Z), full(0.0, 0.0), "nadir");
    assert_node(s.intensity(DVec3::Z), full(0.0, 180.0), "zenith");
}

#[test]
fn mirrored_directions_are_equal_on_symmetric_layouts() {
    let mirror_y = |d: DVec3| DVec3::new(d.x, -d.y, d.z);
    let mirror_x = |d: DVec3| DVec3::new(-d.x, d.y, d.z);
    let cases: [(Vec<f64>, Dist, bool, bool); 3] = [
        (range(0.0, 180.0, 37), sym_c0_c180, true, false),
        (range(90.0, 270.0, 37), sym_c90_c270, false, true),
        (range(0.0, 90.0, 19), sym_quadrant, true, true),
    ];
    for (c, f, my, mx) in cases {
        let s = Sampler::new(&type_c(c, range(0.0, 180.0, 37), f));
        for k in 0..50 {
            let d = direction_cgamma_deg(k as f64 * 7.3, 3.0 + k as f64 * 3.4);
            if my {
                assert_close(s.intensity(mirror_y(d)), s.intensity(d), 1e-9, "mirror y");
            }
            if mx {
                assert_close(s.intensity(mirror_x(d)), s.intensity(d), 1e-9, "mirror x");
            }
        }
    }
}

#[test]
fn closing_plane_at_360_and_uneven_planes() {
    let c = vec![0.0, 20.0, 45.0, 90.0, 160.0, 200.0, 270.0, 300.0, 360.0];
    let s = Sampler::new(&type_c(c.clone(), range(0.0, 180.0, 37), full));
    for &ci in &c {
        assert_node(s.intensity_cgamma(ci, 40.0), full(ci, 40.0), "uneven node");
    }
    // Across the seam (300 → 360 = 0) the interpolation is linear in C.
    let want = 0.5 * (full(300.0, 40.0) + full(0.0, 40.0));
    assert_node(s.intensity_cgamma(330.0, 40.0), want, "seam midpoint");
    assert_node(s.intensity_cgamma(-30.0, 40.0), want, "negative C wraps");
}

#[test]
fn half_sphere_vertical_ranges_are_zero_outside() {
    let lower = Sampler::new(&type_c(vec![0.0], range(0.0, 90.0, 19), |_, _| 50.0));
    assert_eq!(lower.intensity_cgamma(0.0, 90.0), 50.0);
    assert_eq!(lower.intensity_cgamma(0.0, 90.001), 0.0);
    assert_eq!(lower.intensity(DVec3::new(1.0, 0.0, 1e-4)), 0.0);
    assert_eq!(lower.intensity(DVec3::Z), 0.0);
    assert_eq!(lower.intensity(DVec3::new(1.0, 0.0, -1e-4)), 50.0);
    let upper = Sampler::new(&type_c(vec![0.0], range(90.0, 180.0, 19), |_, _| 30.0));
    assert_eq!(upper.intensity_cgamma(0.0, 89.999), 0.0);
    assert_eq!(upper.intensity(-DVec3::Z), 0.0);
    assert_eq!(upper.intensity_cgamma(45.0, 90.0), 30.0);
    assert_eq!(upper.intensity(DVec3::Z), 30.0);
    // Smooth mode keeps the step.
    let p = type_c(vec![0.0], range(0.0, 90.0, 19), |_, g| 100.0 - g);
    let smooth = Sampler::with_interpolation(&p, Interpolation::Smooth);
    assert_eq!(smooth.intensity_cgamma(0.0, 90.01), 0.0);
    assert_eq!(smooth.intensity_cgamma(0.0, 90.0), 10.0);
}

fn b_full(h: f64, v: f64) -> f64 {
    100.0 + 50.0 * rad(h).sin() + 20.0 * rad(v).sin()
}
fn b_half(h: f64, v: f64) -> f64 {
    100.0 + 50.0 * rad(h).cos() + 20.0 * rad(v).sin()
}

#[test]
fn type_b_full_and_lateral_half() {
    use crate::model::PhotometricType::B;
    let s = Sampler::new(&table(
        B,
        range(-90.0, 90.0, 37),
        range(-90.0, 90.0, 37),
        b_full,
    ));
    // H toward +y, V toward +x, beam at the nadir.
    assert_node(s.intensity(-DVec3::Z), b_full(0.0, 0.0), "beam axis");
    let t = 30f64.to_radians();
    assert_node(
        s.intensity(DVec3::new(0.0, t.sin(), -t.cos())),
        b_full(30.0, 0.0),
        "H=30",
    );
    assert_node(
        s.intensity(DVec3::new(t.sin(), 0.0, -t.cos())),
        b_full(0.0, 30.0),
        "V=30",
    );
    assert_node(
        s.intensity(direction_b_deg(-45.0, 60.0)),
        b_full(-45.0, 60.0),
        "H-45 V60",
    );
    assert_node(
        s.intensity_hv(-45.0, 60.0),
        b_full(-45.0, 60.0),
        "intensity_hv",
    );
    assert_node(s.intensity(DVec3::Y), b_full(90.0, 0.0), "pole +y");
    // V = ±90 is the measured edge; behind (z > 0) is unmeasured.
    assert_eq!(s.intensity(DVec3::new(0.1, 0.0, 1.0)), 0.0);

    let half = table(B, range(0.0, 90.0, 19), range(-90.0, 90.0, 37), b_half);
    assert_eq!(half.symmetry(), crate::model::Symmetry::Lateral);
    let s = Sampler::new(&half);
    for &(h, v) in &[(30.0, 20.0), (-30.0, 20.0), (-75.0, -85.0), (0.0, 5.0)] {
        assert_node(s.intensity(direction_b_deg(h, v)), b_half(h, v), "B half");
    }
    let mid = s.intensity(direction_b_deg(-32.5, 22.5));
    assert_close(
        mid,
        b_half(-32.5, 22.5),
        BETWEEN_EPS_CD,
        "B half between nodes",
    );
}

#[test]
fn type_b_vertical_zero_to_ninety_is_mirrored() {
    use crate::model::PhotometricType::B;
    let f = |h: f64, v: f64| 100.0 + 50.0 * rad(h).sin() + 20.0 * rad(v).cos();
    let s = Sampler::new(&table(B, range(-90.0, 90.0, 19), range(0.0, 90.0, 10), f));
    assert_node(s.intensity_hv(20.0, -40.0), f(20.0, 40.0), "V mirrored");
    assert_node(s.intensity_hv(20.0, 40.0), f(20.0, 40.0), "V stored");
}

#[test]
fn type_a_known_directions() {
    use crate::model::PhotometricType::A;
    let f = |h: f64, v: f64| 100.0 + 20.0 * rad(h).sin() + 50.0 * rad(v).sin();
    let s = Sampler::new(&table(A, range(-90.0, 90.0, 19), range(-90.0, 90.0, 19), f));
    assert_node(s.intensity(-DVec3::Z), f(0.0, 0.0), "beam axis");
    assert_node(s.intensity(DVec3::X), f(0.0, 90.0), "pole +x is V=90");
    assert_node(s.intensity(-DVec3::X), f(0.0, -90.0), "pole -x is V=-90");
    assert_node(
        s.intensity(direction_a_deg(40.0, 30.0)),
        f(40.0, 30.0),
        "H40 V30",
    );
    assert_node(s.intensity_hv(-60.0, 50.0), f(-60.0, 50.0), "intensity_hv");
    // The type B direction of the same angles is elsewhere.
    let b_dir = s.intensity(direction_b_deg(40.0, 30.0));
    assert!(
        (b_dir - f(40.0, 30.0)).abs() > 0.5,
        "A and B frames must differ: {b_dir}"
    );
    // Lateral (H 0-90) type A mirrors H.
    let g = |h: f64, v: f64| 100.0 + 20.0 * rad(h).cos() + 50.0 * rad(v).sin();
    let s = Sampler::new(&table(A, range(0.0, 90.0, 10), range(-90.0, 90.0, 19), g));
    assert_node(
        s.intensity(direction_a_deg(-40.0, 30.0)),
        g(40.0, 30.0),
        "A mirrored H",
    );
}

#[test]
fn negative_candela_is_clamped() {
    let s = Sampler::new(&type_c(vec![0.0], range(0.0, 180.0, 3), |_, g| 10.0 - g));
    assert_eq!(s.intensity(DVec3::Z), 0.0);
    assert_eq!(s.intensity(-DVec3::Z), 10.0);
}

#[test]
fn degenerate_inputs_give_zero_or_finite() {
    let s = Sampler::new(&type_c(range(0.0, 355.0, 72), range(0.0, 180.0, 37), full));
    assert_eq!(s.intensity(DVec3::ZERO), 0.0);
    assert_eq!(s.intensity(DVec3::new(f64::NAN, 0.0, 0.0)), 0.0);
    assert_eq!(s.intensity(DVec3::new(f64::INFINITY, 0.0, 0.0)), 0.0);
    assert_eq!(s.intensity_cgamma(f64::NAN, 3.0), 0.0);
    let tiny = s.intensity(DVec3::new(1e-300, 0.0, -1e-300));
    let huge = s.intensity(DVec3::new(1e300, 0.0, -1e300));
    assert_node(tiny, full(0.0, 45.0), "tiny vector");
    assert_node(huge, full(0.0, 45.0), "huge vector");
    assert_eq!(
        s.intensity_f32(glam::Vec3::new(0.0, 0.0, -2.0)),
        full(0.0, 0.0) as f32
    );
}

#[test]
fn flux_of_unit_intensity_is_four_pi_on_any_grid() {
    let one = |_: f64, _: f64| 1.0;
    let grids: Vec<(Vec<f64>, Vec<f64>)> = vec![
        (range(0.0, 355.0, 72), range(0.0, 180.0, 37)),
        (
            range(0.0, 360.0, 5),
            vec![0.0, 3.0, 10.0, 47.0, 90.0, 91.0, 150.0, 180.0],
        ),
        (vec![0.0, 10.0, 90.0, 100.0, 250.0], range(0.0, 180.0, 7)),
        (
            range(0.0, 180.0, 7),
            vec![0.0, 1.0, 2.0, 60.0, 179.0, 180.0],
        ),
        (range(90.0, 270.0, 5), range(0.0, 180.0, 19)),
        (vec![0.0, 30.0, 90.0], range(0.0, 180.0, 19)),
        (vec![0.0], vec![0.0, 5.0, 180.0]),
    ];
    for (c, g) in grids {
        let s = Sampler::new(&type_c(c.clone(), g.clone(), one));
        assert_close(
            s.total_lumens_interpolant(),
            4.0 * PI,
            FLUX_REL_EPS * 4.0 * PI,
            &format!("{c:?} x {g:?}"),
        );
    }
    for kind in [PhotometricType::B, PhotometricType::A] {
        for (h, v) in [
            (range(-90.0, 90.0, 19), range(-90.0, 90.0, 13)),
            (
                vec![0.0, 5.0, 40.0, 90.0],
                vec![-180.0, -20.0, 0.0, 60.0, 180.0],
            ),
        ] {
            let (h, v) = if kind == PhotometricType::A {
                (v, h)
            } else {
                (h, v)
            };
            // Types B/A over ±90 × ±90 cover half the sphere; × ±180 all of it.
            let p = table(kind, h.clone(), v.clone(), one);
            let s = Sampler::new(&p);
            let lon_full = if kind == PhotometricType::B {
                v[0] == -180.0
            } else {
                h[0] == -180.0
            };
            let want = if lon_full { 4.0 * PI } else { 2.0 * PI };
            assert_close(
                s.total_lumens_interpolant(),
                want,
                FLUX_REL_EPS * want,
                &format!("{kind:?} {h:?} {v:?}"),
            );
        }
    }
    // A lower hemisphere only: 2π.
    let s = Sampler::new(&type_c(vec![0.0], range(0.0, 90.0, 4), one));
    assert_close(
        s.total_lumens_interpolant(),
        2.0 * PI,
        FLUX_REL_EPS * 2.0 * PI,
        "0-90",
    );
}

#[test]
fn isotropic_table_integrates_to_its_flux() {
    let phi = 1234.5;
    let g = vec![0.0, 2.5, 5.0, 20.0, 33.0, 90.0, 120.0, 177.0, 180.0];
    let s = Sampler::new(&type_c(vec![0.0, 45.0, 90.0], g, |_, _| phi / (4.0 * PI)));
    assert_close(
        s.total_lumens_interpolant(),
        phi,
        FLUX_REL_EPS * phi,
        "isotropic",
    );
    assert_close(s.max_candela(), phi / (4.0 * PI), 1e-12, "max");
}

#[test]
fn flux_of_a_linear_profile_is_exact() {
    // I = γ (radians) is reproduced exactly by the bilinear interpolant, and
    // ∫₀^π γ sinγ dγ = π, so Φ = 2π².
    let s = Sampler::new(&type_c(vec![0.0], vec![0.0, 17.0, 90.0, 180.0], |_, g| {
        g.to_radians()
    }));
    let want = 2.0 * PI * PI;
    assert_close(s.total_lumens_interpolant(), want, 1e-12 * want, "I = γ");
}

#[test]
fn uniform_axes_use_the_fast_path() {
    let s = Sampler::new(&type_c(range(0.0, 355.0, 72), range(0.0, 180.0, 37), full));
    assert!(s.a.inv_step > 0.0 && s.b.inv_step > 0.0);
    let s = Sampler::new(&type_c(vec![0.0, 10.0, 90.0], vec![0.0, 1.0, 90.0], full));
    assert!(s.a.inv_step == 0.0 && s.b.inv_step == 0.0);
    assert_eq!(s.grid_size(), (9, 3));
}

#[test]
fn smooth_equals_bilinear_at_nodes_and_is_smooth_between() {
    let c = vec![0.0, 15.0, 20.0, 90.0, 180.0, 185.0, 300.0];
    let p = type_c(c.clone(), range(0.0, 180.0, 19), full);
    let bl = Sampler::new(&p);
    let sm = Sampler::with_interpolation(&p, Interpolation::Smooth);
    assert_eq!(sm.interpolation(), Interpolation::Smooth);
    for &ci in &c {
        for gi in 0..19 {
            let g = gi as f64 * 10.0;
            assert_node(
                sm.intensity_cgamma(ci, g),
                bl.intensity_cgamma(ci, g),
                "node",
            );
        }
    }
    // A cubic-exact case: on a uniform grid a linear profile stays linear.
    let lin = type_c(vec![0.0], range(0.0, 180.0, 19), |_, g| 200.0 - g);
    let sm = Sampler::with_interpolation(&lin, Interpolation::Smooth);
    assert_close(
        sm.intensity_cgamma(0.0, 33.0),
        167.0,
        1e-9,
        "linear stays linear",
    );
}

fn arb_table() -> impl Strategy<Value = Photometry> {
    let c_layout = prop_oneof![
        Just(range(0.0, 350.0, 36)),
        Just(range(0.0, 180.0, 7)),
        Just(range(90.0, 270.0, 7)),
        Just(range(0.0, 90.0, 4)),
        Just(vec![0.0]),
        Just(vec![0.0, 10.0, 100.0, 200.0, 359.0]),
    ];
    let g_layout = prop_oneof![
        Just(range(0.0, 180.0, 10)),
        Just(range(0.0, 90.0, 7)),
        Just(vec![0.0, 1.0, 30.0, 31.0, 120.0, 180.0]),
    ];
    (c_layout, g_layout).prop_flat_map(|(c, g)| {
        let n = c.len() * g.len();
        prop::collection::vec(-50.0..1000.0f64, n).prop_map(move |vals| {
            let mut values = vals.into_iter();
            type_c(c.clone(), g.clone(), |_, _| values.next().unwrap_or(0.0))
        })
    })
}

fn arb_dir() -> impl Strategy<Value = DVec3> {
    (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

proptest! {
    #[test]
    fn intensity_is_finite_and_non_negative(p in arb_table(), d in arb_dir(),
            smooth in any::<bool>()) {
        let mode = if smooth { Interpolation::Smooth } else { Interpolation::Bilinear };
        let s = Sampler::with_interpolation(&p, mode);
        let i = s.intensity(d);
        prop_assert!(i.is_finite() && i >= 0.0, "{i}");
        prop_assert!(i <= s.max_candela() * (1.0 + 1e-12));
    }

    #[test]
    fn locate_finds_the_cell_and_fraction(n in 2usize..400, uneven in any::<bool>(),
            lo in -4.0..1.0f64, span in 0.01..7.0f64, u in 0.0..=1.0f64) {
        // Evenly spaced (the rounding-trick index) or squeezed toward the
        // start (the binary search).
        let nodes: Vec<f64> = (0..n)
            .map(|k| {
                let f = k as f64 / (n - 1) as f64;
                lo + span * if uneven { f * f } else { f }
            })
            .collect();
        let axis = Axis::new(nodes.clone(), false, Kernel::Flat);
        prop_assert_eq!(axis.inv_step > 0.0, !uneven || n == 2);
        for x in [lo + u * span, nodes[(u * (n - 1) as f64) as usize]] {
            let (i, t) = axis.locate(x).expect("on the axis");
            prop_assert!(i + 1 < n && (0.0..=1.0).contains(&t), "cell {i}, t {t}");
            let back = nodes[i] + t * (nodes[i + 1] - nodes[i]);
            prop_assert!((back - x).abs() <= 1e-12 * span.max(1.0), "{back} for {x}");
        }
        prop_assert!(axis.locate(lo - 1e-6).is_none());
        prop_assert!(axis.locate(lo + span + 1e-6).is_none());
        prop_assert!(axis.locate(f64::NAN).is_none());
    }

    #[test]
    fn smooth_stays_within_the_four_neighbours(p in arb_table(), d in arb_dir()) {
        let s = Sampler::with_interpolation(&p, Interpolation::Smooth);
        let Some((a, b)) = s.table_angles(d) else { return Ok(()); };
        let (Some((i, _)), Some((j, _))) = (s.a.locate(a), s.b.locate(b)) else {
            prop_assert_eq!(s.intensity(d), 0.0);
            return Ok(());
        };
        let i = if s.frame == Frame::Rotational { 0 } else { i };
        let nb = s.b.len();
        let corners = [s.values[i * nb + j], s.values[i * nb + j + 1],
            s.values[(i + 1) * nb + j], s.values[(i + 1) * nb + j + 1]];
        let lo = corners.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = corners.iter().copied().fold(0.0, f64::max);
        let v = s.intensity(d);
        prop_assert!(v >= lo && v <= hi, "{v} outside [{lo}, {hi}]");
    }

    #[test]
    fn seam_is_continuous(p in arb_table(), g in 0.0..180.0f64, smooth in any::<bool>()) {
        let mode = if smooth { Interpolation::Smooth } else { Interpolation::Bilinear };
        let s = Sampler::with_interpolation(&p, mode);
        const SEAM_EPS_DEG: f64 = 1e-7;
        let below = s.intensity_cgamma(360.0 - SEAM_EPS_DEG, g);
        let above = s.intensity_cgamma(SEAM_EPS_DEG, g);
        // Secants are at most 1050 cd per 1° cell and monotone slopes at most
        // 3× that, so 2e-7° apart differ by < 1e-3 cd.
        prop_assert!((below - above).abs() < 1e-3, "{below} vs {above}");
        let dir_below = s.intensity(DVec3::new(1.0, -1e-12, -0.3));
        let dir_above = s.intensity(DVec3::new(1.0, 1e-12, -0.3));
        prop_assert!((dir_below - dir_above).abs() < 1e-3);
    }

    #[test]
    fn symmetric_tables_mirror(vals in prop::collection::vec(0.0..500.0f64, 7 * 10),
            d in arb_dir()) {
        let mut it = vals.clone().into_iter();
        let p = type_c(range(0.0, 180.0, 7), range(0.0, 180.0, 10), |_, _| it.next().unwrap_or(0.0));
        let s = Sampler::new(&p);
        let m = DVec3::new(d.x, -d.y, d.z);
        prop_assert!((s.intensity(d) - s.intensity(m)).abs() < 1e-9 * (1.0 + s.intensity(d)));
        let mut it = vals.into_iter();
        let p = type_c(range(90.0, 270.0, 7), range(0.0, 180.0, 10), |_, _| it.next().unwrap_or(0.0));
        let s = Sampler::new(&p);
        let m = DVec3::new(-d.x, d.y, d.z);
        prop_assert!((s.intensity(d) - s.intensity(m)).abs() < 1e-9 * (1.0 + s.intensity(d)));
    }

    #[test]
    fn any_finite_direction_gives_a_finite_value(x in any::<f64>(), y in any::<f64>(),
            z in any::<f64>()) {
        let s = Sampler::new(&type_c(range(0.0, 355.0, 72), range(0.0, 180.0, 37), full));
        let v = s.intensity(DVec3::new(x, y, z));
        prop_assert!(v.is_finite() && v >= 0.0);
    }
}

fn arb_hv_table() -> impl Strategy<Value = Photometry> {
    let kind = prop_oneof![Just(PhotometricType::B), Just(PhotometricType::A)];
    let h = prop_oneof![
        Just(range(-90.0, 90.0, 7)),
        Just(range(0.0, 90.0, 4)),
        Just(vec![0.0, 3.0, 50.0]),
        Just(vec![0.0]),
    ];
    let v = prop_oneof![Just(range(-90.0, 90.0, 9)), Just(range(0.0, 90.0, 5))];
    (kind, h, v).prop_flat_map(|(kind, h, v)| {
        let n = h.len() * v.len();
        prop::collection::vec(-50.0..1000.0f64, n).prop_map(move |vals| {
            let mut values = vals.into_iter();
            table(kind, h.clone(), v.clone(), |_, _| {
                values.next().unwrap_or(0.0)
            })
        })
    })
}

proptest! {
    #[test]
    fn type_b_and_a_are_finite_non_negative_and_bounded(p in arb_hv_table(), d in arb_dir(),
            smooth in any::<bool>()) {
        let mode = if smooth { Interpolation::Smooth } else { Interpolation::Bilinear };
        let s = Sampler::with_interpolation(&p, mode);
        let i = s.intensity(d);
        prop_assert!(i.is_finite() && i >= 0.0 && i <= s.max_candela() * (1.0 + 1e-12), "{i}");
        // A mirrored H axis gives equal values at ±H.
        if p.horizontal_angles()[0] == 0.0 && p.horizontal_angles().len() > 1 {
            let (h, v) = (17.0, 23.0);
            prop_assert!((s.intensity_hv(h, v) - s.intensity_hv(-h, v)).abs() < 1e-9 * (1.0 + i));
        }
    }
}

#[test]
fn odd_ranges_are_clipped_and_wrapped() {
    // γ beyond [0, 180] is cut at the ends by linear interpolation.
    let p = type_c(vec![0.0], vec![-10.0, 10.0, 170.0, 190.0], |_, g| 100.0 + g);
    let s = Sampler::new(&p);
    assert_eq!(s.grid_size(), (2, 4));
    assert_node(s.intensity_cgamma(0.0, 0.0), 100.0, "clipped at the nadir");
    assert_node(
        s.intensity_cgamma(0.0, 180.0),
        280.0,
        "clipped at the zenith",
    );
    let one = Sampler::new(&type_c(
        vec![0.0],
        vec![-10.0, 10.0, 170.0, 190.0],
        |_, _| 1.0,
    ));
    assert_close(
        one.total_lumens_interpolant(),
        4.0 * PI,
        FLUX_REL_EPS * 4.0 * PI,
        "clipped 4π",
    );
    // Planes stored from −180 are reduced modulo 360.
    let f = |c: f64, _: f64| 100.0 + 50.0 * rad(c).cos() + 20.0 * rad(c).sin();
    let s = Sampler::new(&type_c(
        vec![-180.0, -90.0, 0.0, 90.0],
        range(0.0, 180.0, 3),
        f,
    ));
    for c in [0.0, 90.0, 180.0, 270.0] {
        assert_node(s.intensity_cgamma(c, 90.0), f(c, 90.0), "reduced plane");
    }
    // Angles entirely off the sphere leave nothing to sample.
    let off = Sampler::new(&type_c(vec![0.0], vec![190.0, 200.0], |_, _| 5.0));
    assert_eq!(off.intensity(DVec3::Z), 0.0);
    assert_eq!(off.total_lumens_interpolant(), 0.0);
    assert!(off.sample_direction(0.5, 0.5).is_none());
}

#[test]
fn huge_values_stay_finite_in_both_modes() {
    // The largest candela a table may hold (MAX_CANDELA; beyond it
    // Photometry::new refuses, where this test once used f64::MAX / 4).
    let big = crate::model::MAX_CANDELA;
    let p = type_c(range(0.0, 180.0, 5), range(0.0, 180.0, 5), |c, g| {
        if (c + g) as i64 % 90 == 0 { big } else { 0.0 }
    });
    for mode in [Interpolation::Bilinear, Interpolation::Smooth] {
        let s = Sampler::with_interpolation(&p, mode);
        for k in 0..200 {
            let v = s.intensity_cgamma(k as f64 * 1.7, k as f64 * 0.9);
            assert!(v.is_finite() && v >= 0.0, "{mode:?}: {v}");
        }
        assert!(
            s.sample_direction(0.5, 0.5)
                .is_none_or(|(d, p)| d.is_finite() && p.is_finite())
        );
    }
}

/// Directions for the batch tests: random ones, plus the axes, zero,
/// non-finite, tiny and huge vectors (which take the rescaling path).
fn arb_dirs() -> impl Strategy<Value = Vec<Vec3>> {
    let special = prop_oneof![
        Just(Vec3::ZERO),
        Just(Vec3::NEG_Z),
        Just(Vec3::Z),
        Just(Vec3::X),
        Just(Vec3::NEG_Y),
        Just(Vec3::new(f32::NAN, 0.0, -1.0)),
        Just(Vec3::new(0.0, f32::INFINITY, -1.0)),
        Just(Vec3::new(1e-30, -2e-30, -1e-30)),
        Just(Vec3::new(3e30, 1e30, -2e30)),
    ];
    let random = arb_dir().prop_map(|d| d.as_vec3());
    prop::collection::vec(prop_oneof![4 => random, 1 => special], 0..80)
}

fn arb_any_table() -> impl Strategy<Value = Photometry> {
    prop_oneof![arb_table(), arb_hv_table()]
}

proptest! {
    /// The batch lookups give the scalar path's values in every layout
    /// (rotational, quadrant, both bilateral, full, uneven), types C, B and
    /// A, both interpolations; AoS, SoA and f64 forms alike. The exact batch
    /// computes its angles with the table-free arctangent, which agrees with
    /// the scalar one to a few ulp, so the values agree to 10⁻¹⁰ of the peak
    /// (and the f32 ones to that plus their own rounding); the baked batch
    /// runs the scalar operations, so it gives the same bits.
    #[test]
    fn batch_equals_scalar(p in arb_any_table(), dirs in arb_dirs(), smooth in any::<bool>()) {
        let mode = if smooth { Interpolation::Smooth } else { Interpolation::Bilinear };
        let s = Sampler::with_interpolation(&p, mode);
        let mut out = vec![-1.0f32; dirs.len()];
        s.intensity_batch(&dirs, &mut out).unwrap();
        let (xs, ys, zs): (Vec<f32>, Vec<f32>, Vec<f32>) =
            (dirs.iter().map(|d| d.x).collect(), dirs.iter().map(|d| d.y).collect(),
             dirs.iter().map(|d| d.z).collect());
        let mut soa = vec![-1.0f32; dirs.len()];
        s.intensity_batch_soa(&xs, &ys, &zs, &mut soa).unwrap();
        let d64: Vec<DVec3> = dirs.iter().map(|d| d.as_dvec3()).collect();
        let mut out64 = vec![-1.0f64; dirs.len()];
        s.intensity_batch_f64(&d64, &mut out64).unwrap();
        let slack = 1e-10 * s.max_candela().max(1.0);
        for (k, d) in dirs.iter().enumerate() {
            let want = s.intensity(d64[k]);
            let slack32 = slack + f64::from(f32::EPSILON) * want.abs();
            prop_assert!((out64[k] - want).abs() <= slack, "f64 {} at {}: {} vs {}", k, d, out64[k], want);
            prop_assert!((f64::from(out[k]) - want).abs() <= slack32, "{} at {}: {} vs {}", k, d, out[k], want);
            prop_assert!((f64::from(soa[k]) - want).abs() <= slack32, "soa {} at {}: {} vs {}", k, d, soa[k], want);
        }
        let baked = BakedSampler::new(&s, 16).unwrap();
        baked.intensity_batch(&dirs, &mut out).unwrap();
        baked.intensity_batch_soa(&xs, &ys, &zs, &mut soa).unwrap();
        baked.intensity_batch_f64(&d64, &mut out64).unwrap();
        for (k, d) in dirs.iter().enumerate() {
            let want = baked.intensity_f32(*d);
            prop_assert_eq!(out[k].to_bits(), want.to_bits(), "baked {} at {}", k, d);
            prop_assert_eq!(soa[k].to_bits(), want.to_bits(), "baked soa {}", k);
            prop_assert_eq!(out64[k].to_bits(), baked.intensity(d64[k]).to_bits());
        }
    }
}

#[test]
fn batch_refuses_mismatched_lengths_and_writes_nothing() {
    let p = type_c(vec![0.0], range(0.0, 180.0, 10), |_, _| 100.0);
    let s = Sampler::new(&p);
    let baked = BakedSampler::new(&s, 8).unwrap();
    let dirs = [Vec3::NEG_Z; 3];
    let mut out = [7.0f32; 2];
    assert!(matches!(
        s.intensity_batch(&dirs, &mut out),
        Err(crate::error::Error::Argument(_))
    ));
    assert!(baked.intensity_batch(&dirs, &mut out).is_err());
    let xs = [0.0f32; 2];
    assert!(
        s.intensity_batch_soa(&xs, &xs, &[0.0; 1], &mut out)
            .is_err()
    );
    assert!(
        baked
            .intensity_batch_soa(&xs, &[0.0; 3], &xs, &mut out)
            .is_err()
    );
    assert!(
        s.intensity_batch_f64(&[DVec3::NEG_Z], &mut [0.0; 2])
            .is_err()
    );
    assert_eq!(out, [7.0; 2]);
    // Matching lengths write the scalar values (100 cd at the nadir).
    s.intensity_batch_soa(&xs, &xs, &[-1.0; 2], &mut out)
        .unwrap();
    assert_eq!(out, [100.0; 2]);
    s.intensity_batch(&[], &mut []).unwrap();
}

/// Negative zeros and negative values (read as 0) take the check's dot
/// product path and still give the sampler's bits, dark tables included.
#[test]
fn interpolant_flux_of_keeps_the_samplers_bits_on_signed_zeros() {
    let planes = vec![0.0, 90.0, 180.0, 270.0, 360.0];
    let gamma: Vec<f64> = (0..=18).map(|k| 10.0 * f64::from(k)).collect();
    let cases: [fn(f64, f64) -> f64; 3] = [
        |_, _| -0.0,
        |c, g| if (c + g) % 20.0 == 0.0 { -0.0 } else { -1.0 },
        |c, g| if g < 90.0 { 100.0 + c } else { -0.0 },
    ];
    for f in cases {
        let p = type_c(planes.clone(), gamma.clone(), f);
        let want = Sampler::new(&p).total_lumens_interpolant();
        assert_eq!(Sampler::interpolant_flux_of(&p).to_bits(), want.to_bits());
    }
}

/// Rotational tables take the check's own path when their γ are the full
/// table's nodes (ends within the tolerance of 0° and 180° included), and
/// the general one otherwise; both give the sampler's bits.
#[test]
fn rotational_interpolant_flux_keeps_the_samplers_bits() {
    let f = |_: f64, g: f64| 500.0 * g.to_radians().cos().max(0.0) + 20.0 + g;
    let nudged = |mut g: Vec<f64>| {
        let n = g.len();
        g[0] = 4e-7;
        g[n - 1] = 180.0 - 4e-7;
        g
    };
    let fast = [
        range(0.0, 180.0, 19),
        range(0.0, 90.0, 19),
        range(0.0, 180.0, 181),
        range(90.0, 180.0, 7),
        nudged(range(0.0, 180.0, 37)),
        vec![0.0, 0.5, 2.0, 7.5, 30.0, 65.0, 90.0],
    ];
    let general = [range(-20.0, 200.0, 23), range(0.0, 190.0, 20)];
    for (gamma, takes_fast) in fast
        .into_iter()
        .map(|g| (g, true))
        .chain(general.into_iter().map(|g| (g, false)))
    {
        let p = type_c(vec![0.0], gamma.clone(), f);
        let want = Sampler::new(&p).total_lumens_interpolant();
        assert_eq!(
            rotational_interpolant_flux(&p).is_some(),
            takes_fast,
            "{gamma:?}"
        );
        assert_eq!(
            Sampler::interpolant_flux_of(&p).to_bits(),
            want.to_bits(),
            "{gamma:?}"
        );
    }
}

/// Stored γ below 0° and above 180° are not directions: the full table's γ
/// nodes start at a later stored angle (a run that does not start at the
/// first value), and the check still gives the sampler's bits and the flux
/// of the same table stored from 0° to 180°.
#[test]
fn interpolant_flux_of_skips_the_angles_outside_0_to_180() {
    let planes = vec![0.0, 90.0, 180.0, 270.0, 360.0];
    let f = |c: f64, g: f64| 100.0 + c + 3.0 * g;
    let wide = type_c(planes.clone(), range(-20.0, 200.0, 23), f);
    let inside = type_c(planes, range(0.0, 180.0, 19), f);
    let want = Sampler::new(&wide).total_lumens_interpolant();
    assert_eq!(
        Sampler::interpolant_flux_of(&wide).to_bits(),
        want.to_bits()
    );
    let same = Sampler::interpolant_flux_of(&inside);
    assert!((want - same).abs() <= 1e-12 * same, "{want} vs {same}");
}

proptest! {
    /// The readers' coarse-grid check sums the same values in the same order
    /// as the sampler: the same flux, bit for bit, in every layout and type.
    #[test]
    fn interpolant_flux_of_equals_the_samplers(p in arb_any_table()) {
        let want = Sampler::new(&p).total_lumens_interpolant();
        prop_assert_eq!(Sampler::interpolant_flux_of(&p).to_bits(), want.to_bits());
    }

    /// Each column's sum is four partial sums over k mod 4, joined as
    /// (s₀ + s₁) + (s₂ + s₃), then the rest in order, bit for bit (zeros of
    /// either sign included, and columns of 1 to 3 values).
    #[test]
    fn column_sums_are_four_partial_sums(
        (w, values) in (1usize..40, 1usize..11).prop_flat_map(|(nb, na)| {
            let value = prop_oneof![Just(0.0f64), Just(-0.0f64), -1e3f64..1e6];
            (
                prop::collection::vec(value.clone(), nb),
                prop::collection::vec(value, nb * na),
            )
        }),
    ) {
        let n = w.len();
        let want: Vec<u64> = values
            .chunks_exact(n)
            .map(|col| {
                let terms: Vec<f64> = col.iter().zip(&w).map(|(v, w)| v * w).collect();
                let body = n - n % 4;
                let part = |l: usize| terms[..body].iter().skip(l).step_by(4).fold(0.0, |s, t| s + t);
                let head = (part(0) + part(1)) + (part(2) + part(3));
                terms[body..].iter().fold(head, |s, t| s + t).to_bits()
            })
            .collect();
        let got: Vec<u64> = column_sums(&values, &w).map(f64::to_bits).collect();
        prop_assert_eq!(got, want);
    }
}
