//! The CU table (IES zonal cavity method), the spacing criterion and the
//! EULUMDAT direct ratios against closed forms, against each other across
//! encodings of one light, and over the public corpus in `../shared/corpus`
//! (skipped with a notice when absent, unless `GONIO_REQUIRE_CORPUS=1`).

use gonio::Photometry;
use gonio::metrics::{
    FluxReference, ROOM_INDICES, ZONAL_MULTIPLIER_A, ZONAL_MULTIPLIER_B, direct_ratios, zone_fluxes,
};
use gonio::model::{Header, LampLumens, PhotometricType};
use gonio::rating::cu::{CuOptions, CuTable, STANDARD_COLUMNS, cu_table, cu_table_with};
use gonio::rating::direct_ratio::{self, DECLARED_TOLERANCE};
use gonio::rating::spacing::spacing_criterion;
use gonio::synth::{self, HorizontalRange, Layout};
use std::path::PathBuf;

const CORPUS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/corpus");

#[track_caller]
fn assert_within(got: f64, want: f64, eps: f64, what: &str) {
    let d = (got - want).abs();
    assert!(
        d <= eps,
        "{what}: got {got}, want {want}, difference {d:e} > eps {eps:e}"
    );
}

/// Every corpus file of `sub` (ies or ldt), sorted; `None` (with a notice)
/// when the corpus is absent and not required.
fn corpus_files(sub: &str) -> Option<Vec<PathBuf>> {
    let dir = PathBuf::from(CORPUS).join(sub);
    let Ok(entries) = std::fs::read_dir(&dir) else {
        if std::env::var("GONIO_REQUIRE_CORPUS").is_ok_and(|v| v == "1") {
            panic!("{} is absent and GONIO_REQUIRE_CORPUS=1", dir.display());
        }
        eprintln!("notice: {} is absent; corpus test skipped", dir.display());
        return None;
    };
    let mut files: Vec<PathBuf> = entries.map(|e| e.expect("entry").path()).collect();
    files.sort();
    Some(files)
}

fn cos_pow(g: f64, s: f64) -> f64 {
    g.to_radians().cos().max(0.0).powf(s)
}

// ---------------------------------------------------------------- CU table

#[test]
fn rcr_zero_is_the_closed_form() {
    // Isotropic: half the lamp lumens down, half up: D = U = 0.5.
    let p = synth::isotropic(1000.0, 5.0).unwrap();
    let t = cu_table(&p).unwrap();
    assert_eq!(t.rows.len(), 11);
    assert_eq!(t.columns.len(), 18);
    assert_within(t.fluxes.downward_share(), 0.5, 1e-12, "D");
    assert_within(t.fluxes.upward_share(), 0.5, 1e-12, "U");
    let row = &t.rows[0];
    assert_eq!(row.rcr, 0.0);
    assert_eq!(row.direct_ratio, 1.0);
    for (i, c) in STANDARD_COLUMNS.iter().enumerate() {
        let want = 100.0 * (0.5 + c.ceiling_cavity * 0.5) / (1.0 - c.ceiling_cavity * 0.2);
        assert_within(row.percent_exact[i], want, 1e-9, &c.label());
        assert_eq!(row.percent[i], want.round() as i64, "{}", c.label());
    }
    // 80/70: (0.5 + 0.4)/(1 − 0.16) = 107.14 %; 0/0: 50 %.
    assert_eq!(row.percent[0], 107);
    assert_eq!(row.percent[17], 50);
    // Another floor reflectance moves RCR 0 as the closed form says.
    let t = cu_table_with(
        &p,
        &CuOptions {
            floor_cavity_reflectance: 0.1,
            ..CuOptions::default()
        },
    )
    .unwrap();
    assert_within(
        t.rows[0].percent_exact[0],
        100.0 * 0.9 / 0.92,
        1e-9,
        "ρfc 0.1",
    );
}

#[test]
fn all_down_at_zero_reflectances_is_the_direct_ratio() {
    // A Lambertian downlight, all its flux below the horizontal (LOR 1): with
    // every reflectance 0 only direct light counts, so CU = DR.
    let p = synth::lambertian(1000.0, 5.0).unwrap();
    let options = CuOptions {
        floor_cavity_reflectance: 0.0,
        ..CuOptions::default()
    };
    let t = cu_table_with(&p, &options).unwrap();
    let zero = t.column(0.0, 0.0).expect("0/0 column");
    // The zonal method is exact for I linear in cosγ: zone N holds
    // Φ·(sin²γ₂ − sin²γ₁), and DR = Σ K_N · that share.
    let share = |n: usize| {
        let s = |g: f64| g.to_radians().sin().powi(2);
        s(10.0 * (n + 1) as f64) - s(10.0 * n as f64)
    };
    for row in &t.rows {
        let want: f64 = (0..9)
            .map(|n| {
                share(n) * (-ZONAL_MULTIPLIER_A[n] * row.rcr.powf(ZONAL_MULTIPLIER_B[n])).exp()
            })
            .sum();
        assert_within(
            row.direct_ratio,
            want,
            1e-9,
            &format!("DR at RCR {}", row.rcr),
        );
        assert_within(
            row.percent_exact[zero],
            100.0 * want,
            1e-9,
            &format!("CU 0/0 at RCR {}", row.rcr),
        );
    }
    // And the EULUMDAT direct ratios are the same DR at RCR = 5/k.
    let dr = direct_ratios(&p).unwrap();
    for (k, rcr) in [(2, 5.0), (3, 4.0), (6, 2.0), (9, 1.0)] {
        assert_within(
            dr[k],
            t.row(rcr).unwrap().direct_ratio,
            1e-12,
            &format!("k = {}", ROOM_INDICES[k]),
        );
    }
    // With a black ceiling and black walls the floor's reflection is lost
    // too, so the 0/0 column is DR·D whatever the floor cavity reflectance.
    let standard = cu_table(&p).unwrap();
    for row in &standard.rows {
        assert_within(
            row.percent_exact[zero],
            100.0 * row.direct_ratio,
            1e-9,
            &format!("ρfc 0.2, CU 0/0 at RCR {}", row.rcr),
        );
    }
    // The other columns do see the floor: 80/70 at RCR 1 is well above DR.
    let r1 = standard.row(1.0).unwrap();
    assert!(
        r1.percent_exact[0] > 100.0 * r1.direct_ratio + 10.0,
        "{r1:?}"
    );
}

#[test]
fn relative_and_absolute_references() {
    // The same downlight, rated with twice its flux (LOR 0.5): every cell halves.
    let layout = Layout::uniform_range(0.0, 90.0, 5.0, HorizontalRange::Single, 0.0).unwrap();
    let f = |_: f64, g: f64| 1000.0 / std::f64::consts::PI * cos_pow(g, 1.0);
    let rated = synth::from_fn_with(
        &layout,
        PhotometricType::C,
        LampLumens::Rated(2000.0),
        "LOR 0.5",
        f,
    )
    .unwrap();
    let absolute = synth::from_fn(&layout, f).unwrap();
    let (a, b) = (cu_table(&rated).unwrap(), cu_table(&absolute).unwrap());
    assert_eq!(a.fluxes.reference, FluxReference::Lamp);
    assert_eq!(b.fluxes.reference, FluxReference::Luminaire);
    assert_within(b.fluxes.reference_lumens, 1000.0, 1e-9, "luminaire lumens");
    for (ra, rb) in a.rows.iter().zip(&b.rows) {
        for (x, y) in ra.percent_exact.iter().zip(&rb.percent_exact) {
            assert_within(2.0 * x, *y, 1e-9, &format!("RCR {}", ra.rcr));
        }
    }
}

#[test]
fn fine_rcr_step_and_bad_options() {
    let p = synth::lambertian(1000.0, 5.0).unwrap();
    let fine = cu_table_with(
        &p,
        &CuOptions {
            rcr_step: 0.5,
            ..CuOptions::default()
        },
    )
    .unwrap();
    assert_eq!(fine.rows.len(), 21);
    let coarse = cu_table(&p).unwrap();
    // The integer rows agree exactly; the half rows lie between their neighbours.
    for r in &coarse.rows {
        assert_eq!(fine.row(r.rcr).unwrap().percent_exact, r.percent_exact);
    }
    for w in fine.rows.windows(3).step_by(2) {
        for c in 0..18 {
            let (a, m, b) = (
                w[0].percent_exact[c],
                w[1].percent_exact[c],
                w[2].percent_exact[c],
            );
            assert!(a >= m && m >= b, "RCR {}: {a} {m} {b}", w[1].rcr);
        }
    }
    for bad in [
        CuOptions {
            floor_cavity_reflectance: 1.0,
            ..CuOptions::default()
        },
        CuOptions {
            rcr_step: 0.0,
            ..CuOptions::default()
        },
        CuOptions {
            rcr_step: f64::NAN,
            ..CuOptions::default()
        },
    ] {
        assert!(cu_table_with(&p, &bad).is_err(), "{bad:?}");
    }
    let dark = synth::from_fn(&Layout::new(vec![0.0, 90.0], vec![0.0]), |_, _| 0.0).unwrap();
    assert!(cu_table(&dark).is_err());
}

/// A quadrant-symmetric light with up and down parts.
fn quadrant_light(c: f64, g: f64) -> f64 {
    let down = 300.0 * (1.0 + 0.4 * (2.0 * c.to_radians()).cos()) * cos_pow(g, 2.0);
    let up = 40.0 * (-g.to_radians().cos()).max(0.0);
    down + up + 5.0
}

/// The type C angles of the type B direction (H, V), degrees.
fn b_to_c(h: f64, v: f64) -> (f64, f64) {
    let (h, v) = (h.to_radians(), v.to_radians());
    let d = [h.cos() * v.sin(), h.sin(), -h.cos() * v.cos()];
    let c = d[1].atan2(d[0]).to_degrees().rem_euclid(360.0);
    let g = (-d[2]).clamp(-1.0, 1.0).acos().to_degrees();
    (c, g)
}

fn range(from: f64, to: f64, step: f64) -> Vec<f64> {
    let n = ((to - from) / step).round() as usize;
    (0..=n).map(|i| from + step * i as f64).collect()
}

/// The photometry after writing it as EULUMDAT and reading it back.
fn via_ldt(p: &Photometry) -> Photometry {
    let ldt = gonio::format::to_ldt(p).unwrap();
    let text = gonio::format::ldt::to_string(&ldt).unwrap();
    gonio::format::ldt::parse(text.as_bytes()).unwrap()
}

fn isym(p: &Photometry) -> u8 {
    match p.header() {
        Header::Ldt(h) => h.isym.code(),
        Header::Ies(_) => panic!("not LDT"),
    }
}

#[track_caller]
fn assert_same_table(a: &CuTable, b: &CuTable, eps: f64, what: &str) {
    assert_eq!(a.rows.len(), b.rows.len(), "{what}");
    for (ra, rb) in a.rows.iter().zip(&b.rows) {
        for (c, (x, y)) in ra.percent_exact.iter().zip(&rb.percent_exact).enumerate() {
            assert_within(
                *x,
                *y,
                eps,
                &format!(
                    "{what}: RCR {} column {}",
                    ra.rcr,
                    STANDARD_COLUMNS[c].label()
                ),
            );
        }
    }
}

#[test]
fn one_light_encoded_every_way_gives_one_table() {
    let ranges = [
        HorizontalRange::Quadrant,
        HorizontalRange::C0C180,
        HorizontalRange::C90C270,
        HorizontalRange::Full,
        HorizontalRange::FullOpen,
    ];
    let first = Layout::uniform(2.5, ranges[0], 5.0).unwrap();
    let reference = cu_table(&synth::from_fn(&first, quadrant_light).unwrap()).unwrap();
    let mut isyms = vec![];
    for r in ranges {
        let p = synth::from_fn(&Layout::uniform(2.5, r, 5.0).unwrap(), quadrant_light).unwrap();
        let t = cu_table(&p).unwrap();
        assert_same_table(&t, &reference, 1e-9, &format!("IES {r:?}"));
        let q = via_ldt(&p);
        isyms.push(isym(&q));
        assert_same_table(
            &cu_table(&q).unwrap(),
            &reference,
            1e-6,
            &format!("LDT of {r:?}"),
        );
    }
    // A rotationally symmetric light: one plane (IES) and Isym 1 (LDT)
    // against a full table of it.
    let rot = |_: f64, g: f64| 200.0 * cos_pow(g, 3.0) + 20.0;
    let one = synth::from_fn(
        &Layout::uniform(2.5, HorizontalRange::Single, 0.0).unwrap(),
        rot,
    )
    .unwrap();
    let full = synth::from_fn(
        &Layout::uniform(2.5, HorizontalRange::Full, 15.0).unwrap(),
        rot,
    )
    .unwrap();
    let t_one = cu_table(&one).unwrap();
    assert_same_table(&cu_table(&full).unwrap(), &t_one, 1e-9, "rotational, full");
    let q = via_ldt(&one);
    isyms.push(isym(&q));
    assert_same_table(&cu_table(&q).unwrap(), &t_one, 1e-6, "rotational, LDT");
    isyms.sort_unstable();
    isyms.dedup();
    assert_eq!(isyms, [0, 1, 2, 3, 4], "every Isym was exercised");

    // Type B: the same quadrant light sampled on (H, V) every 1°.
    let b_layout = Layout::new(range(-180.0, 180.0, 1.0), range(-90.0, 90.0, 1.0));
    let b = synth::from_fn_with(
        &b_layout,
        PhotometricType::B,
        LampLumens::Absolute,
        "type B",
        |h, v| {
            let (c, g) = b_to_c(h, v);
            quadrant_light(c, g)
        },
    )
    .unwrap();
    let tb = cu_table(&b).unwrap();
    // Resampling and the coarser sampling cost a few hundredths of a point.
    assert_same_table(&tb, &reference, 0.15, "type B");
    let cells = tb
        .rows
        .iter()
        .zip(&reference.rows)
        .flat_map(|(a, b)| a.percent.iter().zip(&b.percent).map(|(x, y)| (x - y).abs()));
    let (mut same, mut total) = (0, 0);
    for d in cells {
        assert!(d <= 1, "type B cell off by {d}");
        same += usize::from(d == 0);
        total += 1;
    }
    assert!(
        same * 100 >= total * 95,
        "{same} of {total} type B cells equal"
    );
}

#[test]
fn zonal_fluxes_are_conserved() {
    // On a synthetic table with every 10° stored, the zones add up to the
    // downward flux of `flux_split` and with the upward flux to the total.
    let p = synth::from_fn(
        &Layout::uniform(2.5, HorizontalRange::C0C180, 15.0).unwrap(),
        |c, g| quadrant_light(c, g) * (1.0 + 0.2 * c.to_radians().cos()),
    )
    .unwrap();
    let z = zone_fluxes(&p).unwrap();
    let split = gonio::metrics::flux_split(&p);
    let total = gonio::metrics::total_lumens(&p);
    let sum: f64 = z.zone_lumens.iter().sum();
    assert_eq!(sum, z.downward_lumens);
    assert_within(
        sum,
        split.downward_lumens,
        1e-9 * total,
        "Σ zones vs downward",
    );
    assert_within(z.upward_lumens, split.upward_lumens, 1e-9 * total, "upward");
    for (n, zl) in z.zone_lumens.iter().enumerate() {
        let from = 10.0 * n as f64;
        assert_eq!(
            *zl,
            gonio::metrics::zone_lumens(&p, from, from + 10.0).unwrap()
        );
    }
}

#[test]
fn corpus_tables_conserve_flux_and_fall_with_rcr() {
    let (Some(ies), Some(ldt)) = (corpus_files("ies"), corpus_files("ldt")) else {
        return;
    };
    let mut tables = 0;
    for path in ies.iter().chain(&ldt) {
        let name = path.display();
        let Ok(p) = gonio::read(path) else { continue };
        let Ok(t) = cu_table(&p) else {
            assert!(
                gonio::metrics::total_lumens(&p) <= 0.0 || p.lamp_lumens().is_none(),
                "{name}: refused a lit table"
            );
            continue;
        };
        tables += 1;
        if p.photometric_type() == PhotometricType::C {
            // Where every 10° is a stored angle the zones add up to the
            // split exactly; a zone boundary inside an interval splits it
            // with I interpolated linearly in γ, which on the coarsest corpus
            // grids (22.5° steps, steep profiles) moves a few percent.
            let v = p.vertical_angles();
            let on_grid = (0..=9).all(|n| {
                let g = 10.0 * f64::from(n);
                g < v[0] || g > v[v.len() - 1] || v.iter().any(|&a| (a - g).abs() < 1e-9)
            });
            let eps = if on_grid { 1e-9 } else { 6e-2 };
            let split = gonio::metrics::flux_split(&p);
            let total = split.total().max(1e-300);
            assert_within(
                t.fluxes.downward_lumens,
                split.downward_lumens,
                eps * total,
                &format!("{name}: Σ zones vs downward"),
            );
            assert_within(
                t.fluxes.upward_lumens,
                split.upward_lumens,
                eps * total,
                &format!("{name}: upward"),
            );
        }
        for w in t.rows.windows(2) {
            for (c, col) in STANDARD_COLUMNS.iter().enumerate() {
                let (a, b) = (w[0].percent_exact[c], w[1].percent_exact[c]);
                assert!(
                    b <= a + 1e-9 && b >= 0.0 && a.is_finite(),
                    "{name}: column {} rises from RCR {} ({a}) to {} ({b})",
                    col.label(),
                    w[0].rcr,
                    w[1].rcr
                );
            }
        }
        // Brighter surroundings never lower the CU.
        for r in &t.rows {
            assert!(
                r.percent_exact[0] >= r.percent_exact[17],
                "{name}: 80/70 < 0/0"
            );
        }
    }
    eprintln!("{tables} corpus CU tables");
    assert!(tables > 100, "only {tables} tables");
}

// ------------------------------------------------------- spacing criterion

/// SC = 2·tan(acos(q^(1/p))): the root of cos^p θ = q.
fn sc_closed(p: f64, q: f64) -> f64 {
    2.0 * q.powf(1.0 / p).acos().tan()
}

#[test]
fn spacing_criterion_of_analytic_profiles() {
    let eps = 2e-3;
    // Isotropic: 1 = 1/(2cos³θ) → cos³θ = 1/2 → SC = 2·tan(37.47°) = 1.533.
    let iso = spacing_criterion(&synth::isotropic(1000.0, 1.0).unwrap());
    let want = sc_closed(3.0, 0.5);
    assert_within(want, 1.5328, 1e-4, "isotropic closed form");
    assert_within(iso.c0_c180.unwrap(), want, 1e-9, "isotropic C0–C180");
    assert_within(iso.c90_c270.unwrap(), want, 1e-9, "isotropic C90–C270");
    // Diagonal: cos³θ = 1/4, reported scaled to the axis spacing (÷√2).
    let diag = sc_closed(3.0, 0.25);
    assert_within(
        iso.diagonal_along_diagonal.unwrap(),
        diag,
        1e-9,
        "isotropic diagonal",
    );
    assert_within(
        iso.diagonal.unwrap(),
        diag / 2f64.sqrt(),
        1e-9,
        "isotropic diagonal, scaled",
    );
    // Lambertian: cos⁴θ = 1/2 → 1.287; diagonal cos⁴θ = 1/4 → 45° → 2/√2.
    let lam = spacing_criterion(&synth::lambertian(1000.0, 1.0).unwrap());
    assert_within(lam.c0_c180.unwrap(), sc_closed(4.0, 0.5), eps, "Lambertian");
    assert_within(
        lam.diagonal.unwrap(),
        2f64.sqrt(),
        eps,
        "Lambertian diagonal",
    );
    // cosⁿ: cos^(n+3)θ = 1/2.
    for n in [2.0, 5.0, 10.0] {
        let sc = spacing_criterion(&synth::warn_spot(1000.0, n, 0.5).unwrap());
        assert_within(
            sc.c0_c180.unwrap(),
            sc_closed(n + 3.0, 0.5),
            eps,
            &format!("cos^{n}"),
        );
        assert_within(
            sc.diagonal_along_diagonal.unwrap(),
            sc_closed(n + 3.0, 0.25),
            eps,
            &format!("cos^{n} diagonal"),
        );
    }
}

#[test]
fn spacing_criterion_per_plane_every_encoding() {
    // Exponent 1 in the C0–C180 plane, 4 in C90–C270 (sin²C varies it),
    // a mean exponent in the diagonal: each plane has its own criterion.
    let f = |c: f64, g: f64| 500.0 * cos_pow(g, 1.0 + 3.0 * c.to_radians().sin().powi(2));
    let want_c0 = sc_closed(4.0, 0.5);
    let want_c90 = sc_closed(7.0, 0.5);
    let want_diag = sc_closed(5.5, 0.25) / 2f64.sqrt();
    for r in [
        HorizontalRange::Quadrant,
        HorizontalRange::C90C270,
        HorizontalRange::FullOpen,
    ] {
        let p = synth::from_fn(&Layout::uniform(0.5, r, 2.5).unwrap(), f).unwrap();
        for (what, p) in [("IES", p.clone()), ("LDT", via_ldt(&p))] {
            let sc = spacing_criterion(&p);
            let name = format!("{what} {r:?}");
            assert_within(
                sc.c0_c180.unwrap(),
                want_c0,
                2e-3,
                &format!("{name} C0–C180"),
            );
            assert_within(
                sc.c90_c270.unwrap(),
                want_c90,
                2e-3,
                &format!("{name} C90–C270"),
            );
            assert_within(
                sc.diagonal.unwrap(),
                want_diag,
                2e-3,
                &format!("{name} diagonal"),
            );
        }
    }
    let b = synth::from_fn_with(
        &Layout::new(range(-90.0, 90.0, 0.5), range(-90.0, 90.0, 0.5)),
        PhotometricType::B,
        LampLumens::Absolute,
        "type B",
        |h, v| {
            let (c, g) = b_to_c(h, v);
            f(c, g)
        },
    )
    .unwrap();
    let sc = spacing_criterion(&b);
    assert_within(sc.c0_c180.unwrap(), want_c0, 5e-3, "type B C0–C180");
    assert_within(sc.c90_c270.unwrap(), want_c90, 5e-3, "type B C90–C270");
}

#[test]
fn asymmetric_halves_are_averaged() {
    // The halves of the C0–C180 plane differ: I(C0, θ) = I₀ and
    // I(C180, θ) = I₀·cosθ. Two luminaires light their midpoint from both
    // halves, so their mean decides.
    let f = |c: f64, g: f64| {
        let cos_c = c.to_radians().cos();
        100.0 * (0.5 * (1.0 + cos_c) + 0.5 * (1.0 - cos_c) * cos_pow(g, 1.0))
    };
    let p = synth::from_fn(
        &Layout::uniform_range(0.0, 90.0, 0.25, HorizontalRange::C0C180, 5.0).unwrap(),
        f,
    )
    .unwrap();
    let sc = spacing_criterion(&p).c0_c180.unwrap();
    // ½(1 + cosθ) = 1/(2cos³θ) ⇔ cos³θ + cos⁴θ = 1, solved by bisection here.
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    for _ in 0..100 {
        let m = 0.5 * (lo + hi);
        if m.powi(3) + m.powi(4) < 1.0 {
            lo = m;
        } else {
            hi = m;
        }
    }
    let want = 2.0 * lo.acos().tan();
    assert_within(sc, want, 2e-3, "mean of the two halves");
    // Each half alone would give 1.533 (constant) or 1.287 (cosine).
    assert!(
        (sc - 1.533).abs() > 0.05 && (sc - 1.287).abs() > 0.05,
        "{sc}"
    );
}

#[test]
fn dark_nadir_has_no_spacing_criterion() {
    // A batwing with nothing straight down.
    let p = synth::from_fn(
        &Layout::uniform_range(0.0, 90.0, 1.0, HorizontalRange::Single, 0.0).unwrap(),
        |_, g| 100.0 * g.to_radians().sin().powi(2) * cos_pow(g, 1.0),
    )
    .unwrap();
    let sc = spacing_criterion(&p);
    assert_eq!(sc.c0_c180, None);
    assert_eq!(sc.c90_c270, None);
    assert_eq!(sc.diagonal, None);
    // An uplight, too.
    let up = synth::from_fn(
        &Layout::uniform_range(90.0, 180.0, 5.0, HorizontalRange::Single, 0.0).unwrap(),
        |_, _| 10.0,
    )
    .unwrap();
    assert_eq!(spacing_criterion(&up).c0_c180, None);
}

// ----------------------------------------------------------- direct ratios

#[test]
fn direct_ratios_zero_only_for_upward_light() {
    let up = synth::from_fn(
        &Layout::uniform_range(90.0, 180.0, 5.0, HorizontalRange::Single, 0.0).unwrap(),
        |_, _| 10.0,
    )
    .unwrap();
    assert_eq!(direct_ratios(&up).unwrap(), [0.0; 10]);
    // Isotropic: half the flux goes down, and the ratios rise with k below ½.
    let iso = direct_ratios(&synth::isotropic(1000.0, 5.0).unwrap()).unwrap();
    for w in iso.windows(2) {
        assert!(w[0] > 0.0 && w[0] < w[1] && w[1] < 0.5, "{iso:?}");
    }
    // The share is of the whole flux: twice the downward-flux ratio of a
    // luminaire that sends half of its light down.
    let lam = synth::lambertian(1000.0, 5.0).unwrap();
    let z = zone_fluxes(&lam).unwrap();
    let dr = direct_ratios(&lam).unwrap();
    for (i, k) in ROOM_INDICES.iter().enumerate() {
        assert_within(
            dr[i],
            z.direct_ratio(5.0 / k).unwrap(),
            1e-12,
            &format!("k {k}"),
        );
    }
    let half = synth::from_fn(
        &Layout::uniform(5.0, HorizontalRange::Single, 0.0).unwrap(),
        |_, g| 1000.0 / std::f64::consts::PI * g.to_radians().cos().abs(),
    )
    .unwrap();
    let dh = direct_ratios(&half).unwrap();
    for i in 0..10 {
        assert_within(
            2.0 * dh[i],
            dr[i],
            1e-9,
            &format!("half up, k {}", ROOM_INDICES[i]),
        );
    }
}

/// An LDT photometry of a Lambertian downlight declaring `declared`.
fn ldt_declaring(declared: [f64; 10]) -> Photometry {
    let mut p = gonio::format::to_ldt(&synth::lambertian(1000.0, 5.0).unwrap()).unwrap();
    if let Header::Ldt(h) = p.header_mut() {
        h.direct_ratios = declared;
    }
    p
}

#[test]
fn declared_direct_ratios_warn_past_the_method_difference() {
    let computed = direct_ratios(&ldt_declaring([0.0; 10])).unwrap();
    assert!(direct_ratio::compare_declared(&ldt_declaring([0.0; 10])).is_none());
    let near = computed.map(|r| r + 0.09);
    assert!(direct_ratio::check_declared(&ldt_declaring(near)).is_empty());
    let mut far = computed;
    far[4] += 0.2;
    let w = direct_ratio::check_declared(&ldt_declaring(far));
    assert_eq!(w.len(), 1, "{w:?}");
    // One lamp set: the ratios start on line 33; k = 1.50 is the fifth.
    assert_eq!(w[0].line, Some(37), "{}", w[0]);
    assert!(w[0].message.contains("k = 1.50"), "{}", w[0]);
    let c = direct_ratio::compare_declared(&ldt_declaring(far)).unwrap();
    assert_within(c.max_difference, 0.2, 1e-9, "max difference");
    // IES input has nothing declared.
    assert!(direct_ratio::compare_declared(&synth::lambertian(1.0, 5.0).unwrap()).is_none());
}

#[test]
fn declared_direct_ratios_of_the_corpus() {
    let Some(files) = corpus_files("ldt") else {
        return;
    };
    let mut diffs = vec![];
    let mut warned = 0;
    for path in &files {
        let Ok(p) = gonio::read(path) else { continue };
        let Some(c) = direct_ratio::compare_declared(&p) else {
            continue;
        };
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let warns = !direct_ratio::check_declared(&p).is_empty();
        warned += usize::from(warns);
        eprintln!(
            "{:6.3} {} {name}",
            c.max_difference,
            if warns { "warn" } else { "    " }
        );
        diffs.push(c.max_difference);
    }
    diffs.sort_by(f64::total_cmp);
    let n = diffs.len();
    assert!(n >= 20, "only {n} corpus files declare direct ratios");
    let median = diffs[n / 2];
    let within = diffs.iter().filter(|&&d| d <= DECLARED_TOLERANCE).count();
    let tenths: Vec<usize> = (1..=10)
        .map(|i| diffs.iter().filter(|&&d| d <= 0.02 * i as f64).count())
        .collect();
    eprintln!(
        "{n} files declare direct ratios; max |declared − computed| per file: median {median:.3}, \
         max {:.3}; within 0.02, 0.04 … 0.20: {tenths:?}; {warned} warn",
        diffs[n - 1]
    );
    assert!(median <= 0.07, "median {median}");
    assert!(
        within * 10 >= n * 7,
        "only {within} of {n} within {DECLARED_TOLERANCE}"
    );
    assert_eq!(warned, n - within);
    // The file with an uplight share of two thirds declares ratios relative
    // to the whole flux, which the computed ones match.
    let sample10 = files
        .iter()
        .find(|f| f.ends_with("123VincentB__eulumdat-py__sample10.ldt"));
    if let Some(f) = sample10 {
        let c = direct_ratio::compare_declared(&gonio::read(f).unwrap()).unwrap();
        assert!(c.max_difference < 0.02, "{c:?}");
    }
}

#[test]
fn converted_ldt_files_carry_the_direct_ratios() {
    // IES → EULUMDAT writes the computed ratios in place of zeros, to the
    // three decimals EULUMDAT files give them, and they survive the file.
    let p = synth::isotropic(1000.0, 5.0).unwrap();
    let want = direct_ratios(&p).unwrap();
    let q = via_ldt(&p);
    let Header::Ldt(h) = q.header() else {
        panic!("not LDT")
    };
    for (got, want) in h.direct_ratios.iter().zip(&want) {
        assert_within(*got, *want, 5e-4 + 1e-12, "written direct ratio");
        assert_eq!(*got, (*got * 1000.0).round() / 1000.0, "three decimals");
    }
    assert!(
        h.direct_ratios.iter().all(|&r| r > 0.05),
        "{:?}",
        h.direct_ratios
    );
    // And the file read back agrees with itself: no warning.
    assert!(direct_ratio::check_declared(&q).is_empty());
}

#[test]
fn ldt_rewritten_from_ldt_zeros_gets_the_computed_ratios() {
    // fixtures/wallwasher.ldt declares ten zeros (as many tools write them);
    // rewriting it as EULUMDAT fills them in, and keeps declared ones.
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/wallwasher.ldt");
    let p = gonio::read(&path).unwrap();
    let Header::Ldt(h) = p.header() else {
        panic!("not LDT")
    };
    assert!(
        h.direct_ratios.iter().all(|&r| r == 0.0),
        "the fixture has zeros"
    );
    let want = direct_ratios(&p).unwrap();
    let q = gonio::format::to_ldt(&p).unwrap();
    let Header::Ldt(written) = q.header() else {
        panic!("not LDT")
    };
    for (got, want) in written.direct_ratios.iter().zip(&want) {
        assert_within(*got, *want, 5e-4 + 1e-12, "rewritten direct ratio");
    }
    // A file that declares its ratios keeps them as declared.
    let declared = gonio::format::to_ldt(&q).unwrap();
    let Header::Ldt(again) = declared.header() else {
        panic!("not LDT")
    };
    assert_eq!(again.direct_ratios, written.direct_ratios);
    let mut odd = q.clone();
    if let Header::Ldt(h) = odd.header_mut() {
        h.direct_ratios[0] = 0.123;
    }
    let Header::Ldt(kept) = gonio::format::to_ldt(&odd).unwrap().header().clone() else {
        panic!("not LDT")
    };
    assert_eq!(kept.direct_ratios[0], 0.123);
}

#[test]
fn corpus_spacing_criteria_are_finite_where_the_nadir_is_lit() {
    let (Some(ies), Some(ldt)) = (corpus_files("ies"), corpus_files("ldt")) else {
        return;
    };
    let (mut lit, mut dark) = (0, 0);
    for path in ies.iter().chain(&ldt) {
        let name = path.display();
        let Ok(p) = gonio::read(path) else { continue };
        let sampler = gonio::Sampler::new(&p);
        let nadir = sampler.intensity(glam::DVec3::NEG_Z);
        let sc = spacing_criterion(&p);
        match sc.c0_c180 {
            Some(_) => lit += 1,
            None => dark += 1,
        }
        for (what, v) in [
            ("C0–C180", sc.c0_c180),
            ("C90–C270", sc.c90_c270),
            ("diagonal", sc.diagonal),
        ] {
            if let Some(v) = v {
                assert!(v.is_finite() && v > 0.0, "{name}: {what} SC {v}");
            }
        }
        if let (Some(d), Some(a)) = (sc.diagonal, sc.diagonal_along_diagonal) {
            assert_within(
                a,
                d * 2f64.sqrt(),
                1e-12,
                &format!("{name}: diagonal scaling"),
            );
        }
        if nadir <= 0.0 {
            assert_eq!(sc.c0_c180, None, "{name}: dark nadir");
        }
    }
    eprintln!("{lit} corpus files with a spacing criterion, {dark} with a dark nadir");
    assert!(lit > 100, "{lit}");
}
