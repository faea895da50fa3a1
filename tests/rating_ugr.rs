//! UGR tables: known answers (flux scaling, symmetry, format independence)
//! and the tables Relux, DIALux and CIE 190 print for the shared reference files.

use std::path::{Path, PathBuf};

use gonio::model::{Header, UnitsType};
use gonio::rating::ugr::{
    REFLECTANCES, ROOMS_H, UgrOptions, UgrTable, guth_position_index, ugr_4h8h, ugr_table,
    ugr_table_with,
};
use gonio::synth::{self, HorizontalRange, Layout};
use gonio::{Error, Photometry};

const REFERENCE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/reference/ugr");

/// The reference folder, or `None` (with a notice) when it is absent and
/// `GONIO_REQUIRE_CORPUS` is not 1.
fn reference_dir() -> Option<PathBuf> {
    let dir = PathBuf::from(REFERENCE);
    if dir.is_dir() {
        return Some(dir);
    }
    if std::env::var("GONIO_REQUIRE_CORPUS").as_deref() == Ok("1") {
        panic!("reference folder {REFERENCE} is missing and GONIO_REQUIRE_CORPUS=1");
    }
    eprintln!("notice: {REFERENCE} is missing; reference UGR tests skipped");
    None
}

/// A reference cell: a value, or Relux's "<10.0" (below 10).
#[derive(Debug, Clone, Copy)]
enum Cell {
    Value(f64),
    Below(f64),
}

fn read_reference(path: &Path) -> Vec<[Cell; 10]> {
    let text = std::fs::read_to_string(path).unwrap();
    let rows: Vec<[Cell; 10]> = text
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|line| {
            let cells: Vec<Cell> = line
                .split(',')
                .map(|c| {
                    let c = c.trim();
                    match c.strip_prefix('<') {
                        Some(v) => Cell::Below(v.parse().unwrap()),
                        None => Cell::Value(c.parse().unwrap()),
                    }
                })
                .collect();
            cells.try_into().unwrap()
        })
        .collect();
    assert_eq!(rows.len(), 19, "{}", path.display());
    rows
}

fn cells(table: &UgrTable) -> Vec<[f64; 10]> {
    table
        .rows
        .iter()
        .map(|r| {
            std::array::from_fn(|i| {
                let v = if i < 5 {
                    r.crosswise[i]
                } else {
                    r.endwise[i - 5]
                };
                v.expect("every standard room has a UGR")
            })
        })
        .collect()
}

/// Max and mean absolute difference against a reference table; for a
/// "<X" cell the difference is how far ours is above X + 0.5 (0 if below).
fn compare(ours: &[[f64; 10]], reference: &[[Cell; 10]]) -> (f64, f64) {
    let mut max = 0.0_f64;
    let mut sum = 0.0;
    let mut n = 0;
    for (a, b) in ours.iter().zip(reference) {
        for (x, cell) in a.iter().zip(b) {
            let d = match *cell {
                Cell::Value(v) => (x - v).abs(),
                Cell::Below(v) => (x - (v + 0.5)).max(0.0),
            };
            max = max.max(d);
            sum += d;
            n += 1;
        }
    }
    (max, sum / f64::from(n))
}

fn print_table(name: &str, t: &[[f64; 10]]) {
    eprintln!("{name}:");
    for row in t {
        let line: Vec<String> = row.iter().map(|v| format!("{v:5.1}")).collect();
        eprintln!("  {}", line.join(" "));
    }
}

#[test]
fn relux_tables_within_half_a_point() {
    let Some(dir) = reference_dir() else { return };
    for n in ["01", "02", "11"] {
        let p = gonio::read(dir.join(format!("sample_{n}.ldt"))).unwrap();
        let ours = cells(&ugr_table(&p).unwrap());
        print_table(&format!("sample_{n}"), &ours);
        let relux = read_reference(&dir.join(format!("ugr_table_{n}_relux.csv")));
        let (max, mean) = compare(&ours, &relux);
        eprintln!("sample_{n} vs Relux: max {max:.2}, mean {mean:.3}");
        assert!(max <= 0.5 + 1e-9, "sample_{n} vs Relux: max {max}");
        assert!(mean <= 0.2, "sample_{n} vs Relux: mean {mean}");
    }
}

#[test]
fn dialux_tables_within_one_point() {
    let Some(dir) = reference_dir() else { return };
    for n in ["01", "02", "11"] {
        let p = gonio::read(dir.join(format!("sample_{n}.ldt"))).unwrap();
        let ours = cells(&ugr_table(&p).unwrap());
        let dialux = read_reference(&dir.join(format!("ugr_table_{n}_dialux.csv")));
        let (max, mean) = compare(&ours, &dialux);
        eprintln!("sample_{n} vs DIALux: max {max:.2}, mean {mean:.3}");
        assert!(max <= 1.0 + 1e-9, "sample_{n} vs DIALux: max {max}");
    }
}

#[test]
fn cie190_example_at_spacing_one() {
    let Some(dir) = reference_dir() else { return };
    let p = gonio::read(dir.join("sample_11.ldt")).unwrap();
    let table = ugr_table_with(&p, &UgrOptions { spacing_h: 1.0 }).unwrap();
    assert_eq!(table.spacing_h, 1.0);
    let ours = cells(&table);
    print_table("sample_11 at 1.0 H", &ours);
    let cie = read_reference(&dir.join("ugr_table_11_cie190.csv"));
    let (max, mean) = compare(&ours, &cie);
    eprintln!("sample_11 at 1.0 H vs CIE 190: max {max:.2}, mean {mean:.3}");
    assert!(max <= 0.5 + 1e-9, "vs CIE 190: max {max}");
    assert!(mean <= 0.2, "vs CIE 190: mean {mean}");
}

/// A batten-like distribution with quadrant symmetry: wider across C0 than
/// along C90, some light upward.
fn batten(c_deg: f64, g_deg: f64) -> f64 {
    let (c, g) = (c_deg.to_radians(), g_deg.to_radians());
    if g_deg <= 90.0 {
        let spread = 1.0 + 0.6 * c.cos().powi(2);
        800.0 * g.cos().max(0.0).powf(1.0 / spread) + 5.0
    } else {
        40.0 * (-g.cos()).max(0.0) + 5.0
    }
}

fn with_opening(mut p: Photometry, width: f64, length: f64, height: f64) -> Photometry {
    if let Header::Ies(h) = p.header_mut() {
        h.units = UnitsType::Metres;
        h.width = width;
        h.length = length;
        h.height = height;
    }
    p
}

fn batten_profile(range: HorizontalRange) -> Photometry {
    let layout = Layout::uniform(2.5, range, 15.0).unwrap();
    let p = synth::from_fn(&layout, batten).unwrap();
    with_opening(p, 0.1, 1.2, 0.0)
}

#[test]
fn doubling_the_flux_adds_eight_log2_to_every_cell() {
    let p = batten_profile(HorizontalRange::Quadrant);
    let layout = Layout::uniform(2.5, HorizontalRange::Quadrant, 15.0).unwrap();
    let p2 = with_opening(
        synth::from_fn(&layout, |c, g| 2.0 * batten(c, g)).unwrap(),
        0.1,
        1.2,
        0.0,
    );
    let (a, b) = (
        cells(&ugr_table(&p).unwrap()),
        cells(&ugr_table(&p2).unwrap()),
    );
    let shift = 8.0 * 2.0_f64.log10();
    for (ra, rb) in a.iter().zip(&b) {
        for (x, y) in ra.iter().zip(rb) {
            assert!((y - x - shift).abs() < 1e-9, "{x} → {y}");
        }
    }
}

#[test]
fn rotational_symmetry_looks_the_same_crosswise_and_endwise() {
    let layout = Layout::uniform(2.5, HorizontalRange::Single, 0.0).unwrap();
    let p = synth::from_fn(&layout, |_, g| batten(0.0, g)).unwrap();
    let p = with_opening(p, -0.3, -0.3, 0.0);
    let t = ugr_table(&p).unwrap();
    for row in &t.rows {
        for (a, b) in row.crosswise.iter().zip(&row.endwise) {
            let (a, b) = (a.unwrap(), b.unwrap());
            assert!((a - b).abs() < 1e-9, "{}×{}: {a} vs {b}", row.x_h, row.y_h);
        }
    }
    // The square rooms see the same grid either way; the long ones do not.
    assert_eq!(t.rows.len(), ROOMS_H.len());
    assert_eq!(t.reflectances, REFLECTANCES);
}

#[test]
fn the_batten_glares_more_crosswise_and_the_figure_is_the_4h8h_cell() {
    // Crosswise the eye looks along C0, where this batten's intensity falls
    // off more slowly (spread > 1) — it glares more there, so crosswise > endwise.
    let p = batten_profile(HorizontalRange::Quadrant);
    let t = ugr_table(&p).unwrap();
    let row = t.row(4.0, 8.0).unwrap();
    let fig = ugr_4h8h(&p).unwrap();
    assert_eq!(fig.crosswise, row.crosswise[0]);
    assert_eq!(fig.endwise, row.endwise[0]);
    assert!(
        fig.crosswise.unwrap() > fig.endwise.unwrap() + 0.5,
        "{fig:?}"
    );
}

/// The same light in every stored symmetry, IES and EULUMDAT: the same table.
#[test]
fn every_symmetry_and_both_formats_give_the_same_table() {
    let reference = cells(&ugr_table(&batten_profile(HorizontalRange::Full)).unwrap());
    for range in [
        HorizontalRange::Quadrant,
        HorizontalRange::C0C180,
        HorizontalRange::C90C270,
        HorizontalRange::Full,
        HorizontalRange::FullOpen,
    ] {
        let ies = batten_profile(range);
        let ldt = gonio::format::to_ldt(&ies).unwrap();
        assert!(matches!(ldt.header(), Header::Ldt(_)));
        for p in [&ies, &ldt] {
            let t = cells(&ugr_table(p).unwrap());
            for (ra, rb) in t.iter().zip(&reference) {
                for (x, y) in ra.iter().zip(rb) {
                    assert!((x - y).abs() < 1e-6, "{range:?}: {x} vs {y}");
                }
            }
        }
    }
    // And through text: write both formats and read them back.
    let dir = tempdir();
    let ies = batten_profile(HorizontalRange::Quadrant);
    for name in ["b.ies", "b.ldt"] {
        let path = dir.join(name);
        gonio::write(&path, &ies, &gonio::format::WriteOptions::default()).unwrap();
        let back = gonio::read(&path).unwrap();
        let t = cells(&ugr_table(&back).unwrap());
        for (ra, rb) in t.iter().zip(&reference) {
            for (x, y) in ra.iter().zip(rb) {
                // Files round the candela values they store.
                assert!((x - y).abs() < 0.01, "{name}: {x} vs {y}");
            }
        }
    }
}

fn tempdir() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("gonio-rating-ugr-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn guth_index_reads_the_table_and_its_blanks() {
    assert_eq!(guth_position_index(0.0, 0.0), Some(1.0));
    assert!((guth_position_index(1.0, 1.0).unwrap() - 7.0).abs() < 1e-12);
    // Halfway between 1.00 → 1.26 on the first row.
    assert!((guth_position_index(0.0, 0.05).unwrap() - 1.13).abs() < 1e-12);
    // Blank cells: right above the observer.
    assert_eq!(guth_position_index(0.0, 1.85), None);
    assert_eq!(guth_position_index(3.1, 0.5), None);
    assert_eq!(guth_position_index(0.5, 2.0), None);
}

#[test]
fn no_luminous_area_and_bad_spacing_are_refused() {
    let layout = Layout::uniform(5.0, HorizontalRange::Single, 0.0).unwrap();
    let p = synth::from_fn(&layout, |_, g| batten(0.0, g)).unwrap();
    assert!(matches!(ugr_table(&p), Err(Error::Argument(_))));
    let p = with_opening(p, 0.2, 0.2, 0.0);
    for s in [0.0, -1.0, f64::NAN, 1e-4] {
        assert!(matches!(
            ugr_table_with(&p, &UgrOptions { spacing_h: s }),
            Err(Error::Argument(_))
        ));
    }
}

/// A luminaire that is asymmetric in every way: brighter towards C0 than
/// C180, towards C90 than C270.
fn lopsided(c_deg: f64, g_deg: f64) -> f64 {
    let (c, g) = (c_deg.to_radians(), g_deg.to_radians());
    if g_deg > 90.0 {
        return 10.0;
    }
    600.0 * g.cos().max(0.0).sqrt() * (1.0 + 0.5 * c.cos() * g.sin() + 0.25 * c.sin() * g.sin())
        + 10.0
}

/// The luminaires of CIE 190's standard room X×Y (in H = 2 m, spacing
/// 0.25 H) as posed luminaires, for an eye at (0, 0, `eye_z`) looking along
/// +y; `rotation_deg` −90 is the crosswise view, 180 the endwise one.
fn standard_room<'a>(
    sampler: &'a gonio::Sampler,
    area: &'a gonio::rating::luminance::LuminousArea,
    x_h: f64,
    y_h: f64,
    eye_z: f64,
    rotation_deg: f64,
) -> Vec<gonio::rating::ugr::PosedLuminaire<'a>> {
    let h = 2.0;
    let s = 0.25 * h;
    let (n_half, n_deep) = ((x_h / 0.5) as usize, (y_h / 0.25) as usize);
    let mut lums = Vec::new();
    for j in 0..n_deep {
        for i in 0..n_half {
            for sign in [-1.0, 1.0] {
                let x = sign * (i as f64 + 0.5) * s;
                let pos = glam::DVec3::new(x, (j as f64 + 0.5) * s, eye_z + h);
                lums.push(gonio::rating::ugr::PosedLuminaire {
                    sampler,
                    area,
                    pose: gonio::geometry::Pose::new(pos, rotation_deg, 0.0),
                    multiplier: 1.0,
                });
            }
        }
    }
    lums
}

/// The observer UGR, with the standard room laid out as posed luminaires
/// and the table's own background, gives the table's cell: the two share
/// the formula but not the geometry code.
#[test]
fn the_observer_ugr_in_the_standard_room_is_the_table_cell() {
    use glam::DVec3;
    use gonio::rating::luminance::LuminousArea;
    use gonio::rating::ugr::ugr_at_observer;

    let layout = Layout::uniform(2.5, HorizontalRange::FullOpen, 7.5).unwrap();
    let p = with_opening(synth::from_fn(&layout, lopsided).unwrap(), 0.15, 0.6, 0.05);
    let table = ugr_table(&p).unwrap();
    assert_eq!(
        table.height_metres, 2.0,
        "standard_room lays the room out for H = 2 m"
    );
    let sampler = gonio::Sampler::new(&p);
    let area = LuminousArea::of(&p).unwrap();
    for (x_h, y_h) in [(4.0, 8.0), (2.0, 3.0), (12.0, 6.0)] {
        let row = table.row(x_h, y_h).unwrap();
        // Crosswise the luminaire's C0 axis points back at the observer
        // (world −y), endwise its C90 axis does.
        for (rotation_deg, want) in [(-90.0, row.crosswise), (180.0, row.endwise)] {
            let lums = standard_room(&sampler, &area, x_h, y_h, 0.0, rotation_deg);
            for (refl, want) in want.iter().enumerate() {
                let lb = row.background_cd_per_m2[refl].unwrap();
                let got = ugr_at_observer(&lums, DVec3::ZERO, DVec3::Y, lb).unwrap();
                let (got, want) = (got.ugr.unwrap(), want.unwrap());
                assert!(
                    (got - want).abs() < 1e-9,
                    "{x_h}×{y_h} rotation {rotation_deg}: {got} vs {want}"
                );
            }
        }
    }
    // Something to check the geometry against: the lopsided luminaire is
    // not the same crosswise and endwise.
    let row = table.row(4.0, 8.0).unwrap();
    assert!((row.crosswise[0].unwrap() - row.endwise[0].unwrap()).abs() > 0.3);
}

/// 1000 cd in every direction below, from a 0.5 m × 0.5 m flat opening.
fn flat_panel_1000_cd() -> gonio::Photometry {
    let layout = Layout::uniform(5.0, HorizontalRange::Single, 0.0).unwrap();
    with_opening(
        synth::from_fn(&layout, |_, g| if g <= 90.0 { 1000.0 } else { 0.0 }).unwrap(),
        0.5,
        0.5,
        0.0,
    )
}

#[test]
fn one_luminaire_straight_ahead_by_hand() {
    use glam::DVec3;
    use gonio::geometry::Pose;
    use gonio::rating::luminance::LuminousArea;
    use gonio::rating::ugr::{PosedLuminaire, ugr_at_observer};

    // 1000 cd in every direction below, a 0.5 m × 0.5 m flat opening, 4 m
    // ahead and 2 m above the eye: H/R = 0.5 on the line of sight, p = 2.86.
    let p = flat_panel_1000_cd();
    let sampler = gonio::Sampler::new(&p);
    let area = LuminousArea::of(&p).unwrap();
    let lum = [PosedLuminaire {
        sampler: &sampler,
        area: &area,
        pose: Pose::at(DVec3::new(0.0, 4.0, 3.2)),
        multiplier: 1.0,
    }];
    let eye = DVec3::new(0.0, 0.0, 1.2);
    let got = ugr_at_observer(&lum, eye, DVec3::new(0.0, 1.0, -0.3), 40.0).unwrap();
    let r2: f64 = 16.0 + 4.0;
    let cos_g = 2.0 / r2.sqrt();
    let a_p = 0.25 * cos_g;
    let sum = 1000.0_f64.powi(2) / (a_p * r2) / 2.86_f64.powi(2);
    let want = 8.0 * (0.25 / 40.0 * sum).log10();
    assert_eq!(got.luminaires_counted, 1);
    assert!((got.ugr.unwrap() - want).abs() < 1e-9, "{got:?} vs {want}");
    // Behind the observer it does not count; a bad background is refused.
    let back = ugr_at_observer(&lum, eye, DVec3::NEG_Y, 40.0).unwrap();
    assert_eq!((back.ugr, back.luminaires_counted), (None, 0));
    assert!(matches!(
        ugr_at_observer(&lum, eye, DVec3::Y, 0.0),
        Err(Error::Argument(_))
    ));
    assert!(matches!(
        ugr_at_observer(&lum, eye, DVec3::Z, 40.0),
        Err(Error::Argument(_))
    ));
}

/// The CIE 190 background of a declared room, with the standard room laid
/// out as posed luminaires, is the table's own background, and the observer
/// UGR with it the table cell.
#[test]
fn a_declared_standard_room_gives_the_tables_background() {
    use glam::DVec3;
    use gonio::rating::luminance::LuminousArea;
    use gonio::rating::ugr::{Background, REFLECTANCES, ROOMS_H, Room, observer_ugr};

    let layout = Layout::uniform(2.5, HorizontalRange::FullOpen, 7.5).unwrap();
    let p = with_opening(synth::from_fn(&layout, lopsided).unwrap(), 0.15, 0.6, 0.05);
    let table = ugr_table(&p).unwrap();
    let h = table.height_metres;
    let sampler = gonio::Sampler::new(&p);
    let area = LuminousArea::of(&p).unwrap();
    let eye = DVec3::new(0.0, 0.0, 1.2);
    for &(x_h, y_h) in &ROOMS_H {
        let row = table.row(x_h, y_h).unwrap();
        let lums = standard_room(&sampler, &area, x_h, y_h, eye.z, -90.0);
        for (refl, reflectances_percent) in REFLECTANCES.iter().enumerate() {
            let room = Room {
                size_metres: [x_h * h, y_h * h],
                reflectances_percent: *reflectances_percent,
            };
            let (ugr, background) = observer_ugr(&lums, eye, DVec3::Y, None, Some(&room)).unwrap();
            let Background::Cie190 {
                cd_per_m2,
                height_above_eye_metres,
                room_index,
                ..
            } = background
            else {
                panic!("a room without a given background is CIE 190: {background:?}");
            };
            assert!((height_above_eye_metres - h).abs() < 1e-12);
            assert!((room_index - x_h * y_h / (x_h + y_h)).abs() < 1e-12);
            let want = row.background_cd_per_m2[refl].unwrap();
            assert!(
                ((cd_per_m2 - want) / want).abs() < 1e-9,
                "{x_h}×{y_h} set {refl}: {cd_per_m2} vs {want}"
            );
            let (got, want) = (ugr.ugr.unwrap(), row.crosswise[refl].unwrap());
            assert!((got - want).abs() < 1e-9, "{x_h}×{y_h}: {got} vs {want}");
        }
    }
}

#[test]
fn observer_backgrounds_refuse_what_cie_190_does_not_cover() {
    use glam::DVec3;
    use gonio::geometry::Pose;
    use gonio::rating::luminance::LuminousArea;
    use gonio::rating::ugr::{Background, PosedLuminaire, Room, observer_ugr};

    let p = flat_panel_1000_cd();
    let sampler = gonio::Sampler::new(&p);
    let area = LuminousArea::of(&p).unwrap();
    let lum = |m: f64| PosedLuminaire {
        sampler: &sampler,
        area: &area,
        pose: Pose::at(DVec3::new(0.0, 4.0, 3.2)),
        multiplier: m,
    };
    let eye = DVec3::new(0.0, 0.0, 1.2);
    let room = |size_metres, reflectances_percent| Room {
        size_metres,
        reflectances_percent,
    };
    let message = |r: gonio::Result<_>| match r {
        Err(gonio::Error::Argument(m)) => m,
        other => panic!("expected a refusal, got {other:?}"),
    };
    // k = 64/(16·2) = 2: inside. 60/40/20 is not a CIE 190 set.
    let ok = room([8.0, 8.0], [70, 50, 20]);
    let m = message(observer_ugr(
        &[lum(1.0)],
        eye,
        DVec3::Y,
        None,
        Some(&room([8.0, 8.0], [60, 40, 20])),
    ));
    assert!(m.contains("60/40/20") && m.contains("70/50/20"), "{m}");
    // k = 1/(2·2) = 0.25 and k = 400/(40·2) = 5: outside the tables.
    for size in [[1.0, 1.0], [20.0, 20.0]] {
        let m = message(observer_ugr(
            &[lum(1.0)],
            eye,
            DVec3::Y,
            None,
            Some(&room(size, [70, 50, 20])),
        ));
        assert!(m.contains("outside CIE 190"), "{m}");
    }
    let m = message(observer_ugr(&[lum(1.0)], eye, DVec3::Y, None, None));
    assert!(m.contains("background"), "{m}");
    let m = message(observer_ugr(
        &[lum(1.0)],
        DVec3::new(0.0, 0.0, 4.0),
        DVec3::Y,
        None,
        Some(&ok),
    ));
    assert!(m.contains("above the eye"), "{m}");
    // A given background wins over the room, and is reported as given.
    let (_, b) = observer_ugr(&[lum(1.0)], eye, DVec3::Y, Some(25.0), Some(&ok)).unwrap();
    assert_eq!(b, Background::Given { cd_per_m2: 25.0 });
    // Halving the light halves the background and the luminance: with the
    // room's own background, UGR drops by 8·log10(2) (L² over L_b).
    let (full, b1) = observer_ugr(&[lum(1.0)], eye, DVec3::Y, None, Some(&ok)).unwrap();
    let (half, b2) = observer_ugr(&[lum(0.5)], eye, DVec3::Y, None, Some(&ok)).unwrap();
    assert!((b2.cd_per_m2() / b1.cd_per_m2() - 0.5).abs() < 1e-12);
    let drop = full.ugr.unwrap() - half.ugr.unwrap();
    assert!((drop - 8.0 * 2f64.log10()).abs() < 1e-9, "{drop}");
}
