//! EN 13201-3 road grids: the standard's point positions, Eav against a
//! brute-force fine grid, the symmetries of opposite and staggered layouts,
//! closed forms for isotropic light, and the luminance and TI paths with
//! synthetic r-tables.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use glam::DVec3;
use gonio::geometry::Pose;
use gonio::illuminance::{
    Arrangement, CONTRIBUTION_RANGE_MH, EYE_HEIGHT_METRES, Luminaire, RTable, Road, RoadSpec,
    SCREENING_ANGLE_DEG, illuminance_transverse_positions, longitudinal_count,
    longitudinal_positions, luminance_transverse_positions, threshold_increment_percent,
    transverse_count,
};
use gonio::sample::{IntensityDistribution, Sampler};
use gonio::synth::{HorizontalRange, Layout, from_fn};

fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures")
}

/// The road-like light of `fixtures/road.ies` (cd): a downward base brighter
/// on the street side (C90), two lobes at γ ≈ 65° along the road, everything
/// fading to 0 between γ 75° and 85°. Symmetric about the C90–C270 plane
/// (I(C) = I(180° − C)), asymmetric street/house.
fn road_cd(c_deg: f64, g_deg: f64) -> f64 {
    let (c, g) = (c_deg.to_radians(), g_deg.to_radians());
    let cut = ((85.0 - g_deg) / 10.0).clamp(0.0, 1.0);
    if cut == 0.0 {
        return 0.0;
    }
    let street = c.sin().max(0.0);
    let base = 2400.0 * g.cos() * (0.7 + 0.3 * street);
    let lobe = 9600.0
        * (-((g_deg - 65.0) / 10.0).powi(2)).exp()
        * (0.35 + 0.65 * c.cos().powi(2))
        * (0.55 + 0.45 * street);
    cut * (base + lobe)
}

/// (C, γ) in degrees of a luminaire-frame direction.
fn c_gamma(d: DVec3) -> (f64, f64) {
    let g = (-d.z).clamp(-1.0, 1.0).acos().to_degrees();
    let c = d.y.atan2(d.x).to_degrees().rem_euclid(360.0);
    (c, g)
}

/// `road_cd` as a closure distribution.
fn road_like(d: DVec3) -> f64 {
    let (c, g) = c_gamma(d);
    road_cd(c, g)
}

/// Fully asymmetric (no plane of symmetry), still cut off at γ 85°.
fn lopsided(d: DVec3) -> f64 {
    let (c, _) = c_gamma(d);
    road_like(d) * (1.0 + 0.4 * c.to_radians().cos() + 0.2 * (2.0 * c.to_radians()).sin())
}

const I0: f64 = 1000.0;

fn isotropic(_: DVec3) -> f64 {
    I0
}

fn road_photometry() -> gonio::Photometry {
    // γ 0–90: the light is dark from 85° on.
    let layout = Layout::uniform_range(0.0, 90.0, 2.5, HorizontalRange::Full, 5.0).unwrap();
    from_fn(&layout, road_cd).unwrap()
}

fn spec(arrangement: &str, spacing: f64, extra: &str) -> RoadSpec {
    let text = format!(
        "[road]\nwidth = 7.0\nlanes = 2\n{extra}\n[luminaires]\nfile = \"x.ies\"\narrangement = \"{arrangement}\"\nspacing = {spacing:?}\nmounting_height = 8.0\noverhang = 1.0\ntilt_deg = 5.0\nmaintenance_factor = 0.8\n"
    );
    RoadSpec::from_toml_str(&text, Path::new("t/road.toml")).unwrap()
}

fn road<D: IntensityDistribution + Clone>(s: RoadSpec, d: D, table: Option<RTable>) -> Road<D> {
    Road::new(s, d, None, table)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

#[test]
fn longitudinal_points_follow_the_standard() {
    for (s, n) in [
        (10.0, 10),
        (30.0, 10),
        (30.5, 11),
        (33.0, 11),
        (36.0, 12),
        (40.0, 14),
        (45.0, 15),
    ] {
        assert_eq!(longitudinal_count(s), n, "S = {s}");
        let xs = longitudinal_positions(s);
        assert_eq!(xs.len(), n);
        let d = s / n as f64;
        assert!(d <= 3.0 || s <= 30.0, "S = {s}: step {d}");
        assert!(
            (xs[0] - s / (2.0 * n as f64)).abs() < 1e-12,
            "first row at S/2N"
        );
        assert!((xs[n - 1] - (s - d / 2.0)).abs() < 1e-12, "last row");
        for w in xs.windows(2) {
            assert!((w[1] - w[0] - d).abs() < 1e-12);
        }
    }
    assert_eq!(longitudinal_positions(30.0)[0], 1.5);
    assert_eq!(longitudinal_positions(36.0)[0], 1.5);
}

#[test]
fn transverse_points_follow_the_standard() {
    // Luminance: 3 per lane at 1/6, 1/2, 5/6 of each lane.
    let ys = luminance_transverse_positions(7.0, 2);
    let want = [
        3.5 / 6.0,
        1.75,
        3.5 * 5.0 / 6.0,
        3.5 + 3.5 / 6.0,
        3.5 + 1.75,
        3.5 + 3.5 * 5.0 / 6.0,
    ];
    assert_eq!(ys.len(), 6);
    for (y, w) in ys.iter().zip(want) {
        assert!((y - w).abs() < 1e-12, "{y} vs {w}");
    }
    // Illuminance: n ≥ 3 with W/n ≤ 1.5 m, d/2 from the kerbs.
    for (w, n) in [(3.0, 3), (4.5, 3), (4.6, 4), (7.0, 5), (7.5, 5), (10.5, 7)] {
        assert_eq!(transverse_count(w), n, "W = {w}");
        let ys = illuminance_transverse_positions(w);
        let d = w / n as f64;
        assert!((ys[0] - d / 2.0).abs() < 1e-12);
        assert!((ys[n - 1] - (w - d / 2.0)).abs() < 1e-12);
    }
    let s = spec("single_sided", 36.0, "");
    let pts = s.illuminance_points();
    assert_eq!(pts.len(), 12 * 5);
    assert_eq!((pts[0].x, pts[0].y), (1.5, 0.7));
    assert_eq!(s.luminance_points().len(), 12 * 6);
}

#[test]
fn luminaires_cover_twelve_mounting_heights_each_side() {
    let h = 8.0;
    let reach = CONTRIBUTION_RANGE_MH * h;
    for arr in [
        "single_sided",
        "opposite",
        "staggered",
        "central",
        "twin_central",
    ] {
        let s = spec(arr, 30.0, "");
        let poses = s.field_poses();
        let rows = if matches!(arr, "opposite" | "staggered" | "twin_central") {
            2
        } else {
            1
        };
        // −96 … 126 m: x = −90 … 120 (8 per row); staggered far row 15 + 30k: −75 … 105 (7).
        let want = match arr {
            "staggered" => 8 + 7,
            _ => 8 * rows,
        };
        assert_eq!(poses.len(), want, "{arr}");
        for p in &poses {
            let x = p.position().x;
            assert!((-reach..=30.0 + reach).contains(&x) && p.position().z == h);
        }
        // The far row faces back across the road: its C90 points to −y.
        for p in poses
            .iter()
            .filter(|p| p.position().y > 5.0 && p.position().y < 7.0)
        {
            assert!(
                p.to_world(DVec3::Y).y < -0.9,
                "{arr}: {}",
                p.to_world(DVec3::Y)
            );
        }
        // Tilted 5° toward the road: +y from the near side, −y from the far side.
        for p in &poses {
            let toward = if p.position().y < 5.0 { 1.0 } else { -1.0 };
            let toward = if p.position().y > 7.0 { 1.0 } else { toward };
            let n = p.nadir();
            assert!(
                (n.y - toward * 5f64.to_radians().sin()).abs() < 1e-12,
                "{arr}: {n}"
            );
        }
    }
    assert_eq!(
        spec("single_sided", 30.0, "").arrangement,
        Arrangement::SingleSided
    );
}

#[test]
fn eav_agrees_with_a_fine_grid() {
    let sampler = Arc::new(Sampler::new(&road_photometry()));
    for (arr, s) in [
        ("single_sided", 30.0),
        ("single_sided", 42.0),
        ("opposite", 36.0),
        ("staggered", 30.0),
        ("central", 25.0),
    ] {
        let r = road(spec(arr, s, ""), sampler.clone(), None);
        let report = r.evaluate();
        let (nx, ny) = (200, 100);
        let pts: Vec<DVec3> = (0..ny)
            .flat_map(|j| {
                (0..nx).map(move |i| {
                    DVec3::new(
                        (i as f64 + 0.5) * s / nx as f64,
                        (j as f64 + 0.5) * 7.0 / ny as f64,
                        0.0,
                    )
                })
            })
            .collect();
        let (fine, _) = r.illuminance(&pts);
        let brute = fine.iter().sum::<f64>() / fine.len() as f64;
        let err = rel(report.stats.avg, brute);
        eprintln!(
            "{arr} S = {s}: Eav {:.4} lx, fine grid {brute:.4} lx, difference {:.3} %",
            report.stats.avg,
            100.0 * err
        );
        assert!(err < 0.01, "{arr}: Eav {} vs {brute}", report.stats.avg);
        assert!(report.stats.min > 0.0 && report.stats.uniformity_u0 <= 1.0);
    }
}

/// E at field point (i, j) of a report with nx points along.
fn e_at(report: &gonio::illuminance::RoadReport, i: usize, j: usize) -> f64 {
    report.points[j * report.nx + i].lux
}

#[test]
fn opposite_is_point_symmetric_and_mirror_symmetric_for_a_symmetric_light() {
    // Any light: a half turn about the field's centre maps the layout onto itself.
    let r = road(spec("opposite", 30.0, ""), lopsided, None).evaluate();
    let (nx, ny) = (r.nx, r.ny);
    for j in 0..ny {
        for i in 0..nx {
            let (a, b) = (e_at(&r, i, j), e_at(&r, nx - 1 - i, ny - 1 - j));
            assert!(rel(a, b) < 1e-9, "({i}, {j}): {a} vs {b}");
        }
    }
    // A light symmetric about C90–C270: mirror across the centreline, and along.
    let r = road(spec("opposite", 30.0, ""), road_like, None).evaluate();
    for j in 0..ny {
        for i in 0..nx {
            let a = e_at(&r, i, j);
            let across = e_at(&r, i, ny - 1 - j);
            let along = e_at(&r, nx - 1 - i, j);
            assert!(rel(a, across) < 1e-9, "across ({i}, {j}): {a} vs {across}");
            assert!(rel(a, along) < 1e-9, "along ({i}, {j}): {a} vs {along}");
        }
    }
    // The lopsided light is not mirror-symmetric: the test above would see it.
    let r = road(spec("opposite", 30.0, ""), lopsided, None).evaluate();
    assert!(rel(e_at(&r, 0, 0), e_at(&r, 0, ny - 1)) > 1e-3);
}

#[test]
fn staggered_symmetries() {
    // Any light: a half turn about (S/4, W/2) maps row onto row:
    // E(x, y) = E(S/2 − x, W − y), with x taken modulo S. Exact here because
    // the lights are dark beyond γ 85° (8·tan 85° < 12h).
    let r = road(spec("staggered", 30.0, ""), lopsided, None).evaluate();
    let (nx, ny) = (r.nx, r.ny);
    assert_eq!(nx % 2, 0);
    for j in 0..ny {
        for i in 0..nx {
            let k = (nx / 2 + nx - 1 - i) % nx;
            let (a, b) = (e_at(&r, i, j), e_at(&r, k, ny - 1 - j));
            assert!(rel(a, b) < 1e-9, "({i}, {j}) vs ({k}): {a} vs {b}");
        }
    }
    // Symmetric about C90–C270: the glide E(x, y) = E(x + S/2, W − y).
    let r = road(spec("staggered", 30.0, ""), road_like, None).evaluate();
    for j in 0..ny {
        for i in 0..nx {
            let k = (i + nx / 2) % nx;
            let (a, b) = (e_at(&r, i, j), e_at(&r, k, ny - 1 - j));
            assert!(rel(a, b) < 1e-9, "glide ({i}, {j}): {a} vs {b}");
        }
    }
}

#[test]
fn isotropic_light_gives_the_closed_form() {
    // One luminaire over the field's centre: E = MF·I·h/r³.
    let s = spec("central", 30.0, "");
    let (h, mf) = (8.0, 0.8);
    let mut r = road(s.clone(), isotropic, None);
    let centre = DVec3::new(15.0, 3.5, h);
    r.luminaires = vec![Luminaire::new(isotropic, Pose::at(centre)).with_multiplier(mf)];
    let report = r.evaluate();
    for p in &report.points {
        let d = DVec3::new(p.x, p.y, 0.0) - centre;
        let want = mf * I0 * h / d.length().powi(3);
        assert!(
            rel(p.lux, want) < 1e-12,
            "({}, {}): {} vs {want}",
            p.x,
            p.y,
            p.lux
        );
    }
    // The whole central row: the sum of I·h/r³ over x = 30k, −96 ≤ x ≤ 126.
    let report = road(s, isotropic, None).evaluate();
    assert_eq!(report.luminaires, 8);
    for p in &report.points {
        let want: f64 = (-3..=4)
            .map(|k| {
                let d = DVec3::new(p.x - 30.0 * f64::from(k), p.y - 4.5, -h);
                mf * I0 * h / d.length().powi(3)
            })
            .sum();
        assert!(
            rel(p.lux, want) < 1e-12,
            "({}, {}): {} vs {want}",
            p.x,
            p.y,
            p.lux
        );
    }
}

#[test]
fn constant_r_table_gives_the_closed_form_luminance() {
    // r ≡ r0·10⁻⁴ out to tan γ 100 (every contributing luminaire):
    // L = r0·10⁻⁴·MF·Σ I/h² = r0·10⁻⁴·MF·n·I0/h² at every point, for every observer.
    let r0 = 700.0;
    let table = RTable::constant(r0, 100.0).unwrap();
    let r = road(spec("opposite", 30.0, ""), isotropic, Some(table));
    let n = r.luminaires.len() as f64;
    let want = r0 * 1e-4 * 0.8 * n * I0 / 64.0;
    let report = r.evaluate();
    let lanes = report.luminance.as_ref().unwrap();
    assert_eq!(lanes.len(), 2);
    for lane in lanes {
        assert_eq!(lane.points.len(), 10 * 6);
        for p in &lane.points {
            assert!(rel(p.cd_m2, want) < 1e-12, "{} vs {want}", p.cd_m2);
        }
        assert!(rel(lane.lav, want) < 1e-12);
        assert!((lane.uo - 1.0).abs() < 1e-12 && (lane.ul - 1.0).abs() < 1e-12);
        assert!(lane.ti_percent > 0.0 && lane.ti_percent.is_finite());
        let ti = threshold_increment_percent(lane.veiling_luminance, lane.lav / 0.8);
        assert!(rel(lane.ti_percent, ti) < 1e-12);
    }
    // Cut at tan γ = 2: only luminaires within 16 m horizontally count.
    let table = RTable::constant(r0, 2.0).unwrap();
    let r = road(spec("single_sided", 30.0, ""), isotropic, Some(table));
    let report = r.evaluate();
    let lane = &report.luminance.as_ref().unwrap()[0];
    for p in &lane.points {
        let count = r
            .luminaires
            .iter()
            .filter(|l| (l.pose.position() - DVec3::new(p.x, p.y, 8.0)).length() <= 16.0)
            .count() as f64;
        let want = r0 * 1e-4 * 0.8 * count * I0 / 64.0;
        assert!(
            rel(p.cd_m2, want) < 1e-12,
            "({}, {}): {} vs {want}",
            p.x,
            p.y,
            p.cd_m2
        );
    }
}

#[test]
fn lambertian_r_table_gives_q0_times_e() {
    // r = q0·cos³γ·10⁴ is a Lambertian surface: L = q0·E, whatever β.
    let q0 = 0.07;
    let tan: Vec<f64> = (0..1000).map(|k| f64::from(k) * 0.02).collect();
    let values: Vec<f64> = tan
        .iter()
        .flat_map(|t| {
            let r = q0 * 1e4 / (1.0 + t * t).powf(1.5);
            [r, r]
        })
        .collect();
    let table = RTable::new(vec![0.0, 180.0], tan, values).unwrap();
    let r = road(spec("staggered", 30.0, ""), road_like, Some(table));
    let report = r.evaluate();
    let pts = r.spec.luminance_points();
    let (e, _) = r.illuminance(&pts);
    for lane in report.luminance.as_ref().unwrap() {
        for (p, e) in lane.points.iter().zip(&e) {
            // Linear interpolation of (1 + t²)^−1.5 every 0.02 errs by at most
            // h²/8·max|f''| = 0.0004/8·3 = 1.5e-4 of r.
            assert!(
                rel(p.cd_m2, q0 * e) < 2e-4,
                "({}, {}): {} vs {}",
                p.x,
                p.y,
                p.cd_m2,
                q0 * e
            );
        }
    }
}

#[test]
fn veiling_luminance_by_hand() {
    // One luminaire within 500 m (spacing 1000 m), isotropic.
    let s = spec("single_sided", 1000.0, "");
    let r = road(s, isotropic, None);
    let h = 8.0;
    let x0 = -(h - EYE_HEIGHT_METRES) / SCREENING_ANGLE_DEG.to_radians().tan();
    assert!((x0 + 2.75 * (h - 1.5)).abs() < 0.02, "{x0}");
    let eye = DVec3::new(x0, 1.75, EYE_HEIGHT_METRES);
    let d = DVec3::new(0.0, 1.0, h) - eye;
    let sight = DVec3::new(1f64.to_radians().cos(), 0.0, -1f64.to_radians().sin());
    let cos = d.normalize().dot(sight);
    let theta = cos.acos().to_degrees();
    let want = 10.0 * (I0 * cos / d.length_squared()) / (theta * theta);
    let got = r.veiling_luminance(eye);
    assert!(rel(got, want) < 1e-12, "{got} vs {want}");
    // Closer in, the luminaire is above the car roof's 20° and does not count.
    assert_eq!(r.veiling_luminance(DVec3::new(-5.0, 1.75, 1.5)), 0.0);
    // Beyond 500 m nothing counts.
    assert_eq!(r.veiling_luminance(DVec3::new(-600.0, 1.75, 1.5)), 0.0);
}

#[test]
fn fixture_road_is_the_synthesised_light() {
    let path = fixtures().join("road.ies");
    let p = road_photometry();
    if std::env::var_os("GONIO_REGENERATE_FIXTURES").is_some() {
        gonio::write(&path, &p, &gonio::format::WriteOptions::default()).unwrap();
    }
    let read = gonio::read(&path).unwrap();
    let (a, b) = (Sampler::new(&p), Sampler::new(&read));
    for (c, g) in [
        (0.0, 0.0),
        (90.0, 65.0),
        (270.0, 40.0),
        (10.0, 72.5),
        (135.0, 80.0),
    ] {
        let d = gonio::geometry::direction_cgamma_deg(c, g);
        let (x, y) = (a.intensity(d), b.intensity(d));
        assert!((x - y).abs() <= 1e-3 * x.max(1.0), "C{c} γ{g}: {x} vs {y}");
    }
}

#[test]
fn fixture_road_file_evaluates() {
    let path = fixtures().join("road.toml");
    let spec = RoadSpec::from_file_with(&path, 1 << 20).unwrap();
    assert_eq!(spec.file, fixtures().join("road.ies"));
    let road = spec
        .build(
            |f| Ok((Arc::new(Sampler::new(&gonio::read(f)?)), None)),
            1 << 20,
        )
        .unwrap();
    let report = road.evaluate();
    assert_eq!((report.nx, report.ny), (10, 5));
    let lanes = report
        .luminance
        .as_ref()
        .expect("the fixture has an r-table");
    for l in lanes {
        assert!(l.lav > 0.0 && l.uo > 0.0 && l.uo <= 1.0 && l.ul <= 1.0);
        assert!(
            l.ti_percent > 0.0 && l.ti_percent < 100.0,
            "TI {}",
            l.ti_percent
        );
    }
}

#[test]
fn a_hand_built_spec_out_of_range_gives_no_luminaires_not_a_hang() {
    let mut s = spec("opposite", 30.0, "");
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY, 1e-300] {
        s.spacing = bad;
        assert!(s.field_poses().is_empty(), "spacing {bad}");
        let report = road(s.clone(), isotropic, None).evaluate();
        assert!(report.luminaires == 0 && report.points.iter().all(|p| p.lux == 0.0));
    }
}

#[test]
fn twin_central_adds_the_other_carriageway_arm() {
    // Isotropic light, reserve 2 m: rows at y = 7 − 1 = 6 and y = 7 + 2 + 1 = 10.
    let s = spec("twin_central", 30.0, "median_width = 2.0");
    assert_eq!(s.median_width, 2.0);
    let ys: Vec<f64> = s.field_poses().iter().map(|p| p.position().y).collect();
    assert!(ys.iter().all(|&y| y == 6.0 || y == 10.0), "{ys:?}");
    // The arm over the other carriageway faces away (C90 toward +y).
    let other = s
        .field_poses()
        .into_iter()
        .find(|p| p.position().y == 10.0)
        .unwrap();
    assert!(other.to_world(DVec3::Y).y > 0.9);
    let report = road(s, isotropic, None).evaluate();
    for p in &report.points {
        let want: f64 = [6.0, 10.0]
            .iter()
            .flat_map(|&y| {
                (-3..=4).map(move |k| {
                    let d = DVec3::new(p.x - 30.0 * f64::from(k), p.y - y, -8.0);
                    0.8 * I0 * 8.0 / d.length().powi(3)
                })
            })
            .sum();
        assert!(
            rel(p.lux, want) < 1e-12,
            "({}, {}): {} vs {want}",
            p.x,
            p.y,
            p.lux
        );
    }
    let m = RoadSpec::from_toml_str(
        &gonio::illuminance::ROAD_TEMPLATE.replace("# median_width = 2.0", "median_width = -1.0"),
        Path::new("t.toml"),
    )
    .unwrap_err()
    .to_string();
    assert!(m.contains("line 9") && m.contains("median_width"), "{m}");
}
