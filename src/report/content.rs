//! What a sheet says: the figures, tables and diagrams of one photometry,
//! as text ready to lay out.

use crate::error::{Error, Result};
use crate::model::{PhotometricType, Photometry};
use crate::plot::{DiagramSpec, PlotOptions};
use crate::sample::Sampler;
use crate::summary::Summary;

/// Side of the square canvas the polar, Cartesian and isocandela diagrams are
/// drawn on, in SVG pixels. Plot text scales as (side / 1000)^0.6, so a
/// smaller canvas scaled onto the page keeps the labels legible (≥ 6 pt).
pub(crate) const DIAGRAM_PX: u32 = 440;

/// Distances of the cone diagram, metres (as manufacturers show, 1–5 m).
pub const CONE_DISTANCES_M: [f64; 5] = [1.0, 2.0, 3.0, 4.0, 5.0];

/// A luminaire gets a cone diagram when at least this share of its flux goes
/// down, its beam is at most [`CONE_MAX_BEAM_DEG`] wide, and its nadir
/// intensity is at least [`CONE_MIN_NADIR_SHARE`] of its maximum (a peak on
/// the axis, as in downlights and spots).
pub const CONE_MIN_DOWNWARD: f64 = 0.9;
/// The widest beam angle (degrees) drawn as a cone.
pub const CONE_MAX_BEAM_DEG: f64 = 120.0;
/// The smallest I(0) / I_max for a cone diagram.
pub const CONE_MIN_NADIR_SHARE: f64 = 0.5;

/// A table of text cells: the first column is a label (left-aligned), the
/// others are numbers (right-aligned).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Table {
    /// Heading of the section.
    pub title: String,
    /// A line under the heading (method, units).
    pub note: Option<String>,
    /// Column groups above the header: (label, number of columns spanned),
    /// starting after the label column. Empty for none.
    pub groups: Vec<(String, usize)>,
    /// Column headings, one per column.
    pub header: Vec<String>,
    /// Rows of cells, each as long as `header`.
    pub rows: Vec<Vec<String>>,
    /// Whether the table takes the full width of the page (else a column).
    pub wide: bool,
    /// Whether the table may be left out when the sheet would otherwise need
    /// a third page (detail repeated elsewhere, such as the 10° bands).
    pub optional: bool,
}

/// One section of the sheet after the diagrams.
#[derive(Debug, Clone, PartialEq)]
pub enum Section {
    /// A table.
    Table(Table),
    /// Labelled values, one a line.
    Facts {
        /// Heading of the section.
        title: String,
        /// (label, value) lines.
        rows: Vec<(String, String)>,
    },
}

/// One distance of the cone diagram.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConeRow {
    /// Distance from the luminaire along the axis, metres.
    pub distance_m: f64,
    /// Illuminance on the axis, I(0) / d², lux.
    pub lux: f64,
    /// Beam diameter 2·d·tan(beam / 2), metres.
    pub diameter_m: f64,
}

/// The cone diagram of a downlight or spot: illuminance on the axis and beam
/// diameter at 1–5 m, for a surface square to the axis.
#[derive(Debug, Clone, PartialEq)]
pub struct Cone {
    /// The beam angle the diameters use (mean of the two planes), degrees.
    pub beam_deg: f64,
    /// Intensity on the axis (γ = 0), candela.
    pub nadir_candela: f64,
    /// One row per distance of [`CONE_DISTANCES_M`].
    pub rows: Vec<ConeRow>,
}

/// Everything one sheet shows, computed once.
#[derive(Debug, Clone, PartialEq)]
pub struct Report {
    /// The heading: luminaire name, else the file name.
    pub title: String,
    /// Manufacturer and catalogue number, when known.
    pub subtitle: Option<String>,
    /// Identification lines: luminaire, manufacturer, lamp, file, format, test.
    pub identification: Vec<(String, String)>,
    /// Key figure lines: flux, LOR, efficacy, maximum, beam, flux code.
    pub key_figures: Vec<(String, String)>,
    /// The figures the sheet is made of (as `gonio info --json`).
    pub summary: Summary,
    /// The polar diagram, SVG.
    pub polar_svg: String,
    /// The Cartesian diagram, SVG.
    pub cartesian_svg: String,
    /// The isocandela diagram with the road classification, SVG (outdoor
    /// luminaires only).
    pub isocandela_svg: Option<String>,
    /// The cone diagram (downlights and spots only).
    pub cone: Option<Cone>,
    /// Tables and facts after the diagrams, in order.
    pub sections: Vec<Section>,
    /// Warnings, in plain words.
    pub warnings: Vec<String>,
}

/// Lumens: whole numbers from 100 up, one decimal below.
pub(crate) fn lm(v: f64) -> String {
    if v.abs() >= 100.0 {
        format!("{v:.0}")
    } else {
        format!("{v:.1}")
    }
}

/// A percentage with one decimal.
fn pct(v: f64) -> String {
    format!("{v:.1}")
}

/// An angle without needless decimals.
fn deg(v: f64) -> String {
    if (v - v.round()).abs() < 1e-6 {
        format!("{v:.0}")
    } else {
        format!("{v:.1}")
    }
}

fn opt(v: Option<String>) -> Option<String> {
    v.map(|s| s.split_whitespace().collect::<Vec<_>>().join(" "))
        .filter(|s| !s.is_empty())
}

/// The names of the two principal planes for the photometric type.
fn plane_names(kind: PhotometricType) -> [&'static str; 2] {
    match kind {
        PhotometricType::C => ["C0–C180", "C90–C270"],
        _ => ["V plane (H = 0)", "H plane (V = 0)"],
    }
}

impl Report {
    /// Gathers the sheet of `p`; `file_label` is the file name shown on it.
    ///
    /// Fails with [`Error::Render`] only when a diagram cannot be drawn.
    pub fn of(p: &Photometry, file_label: &str) -> Result<Report> {
        let s = Summary::of(p);
        let sampler = Sampler::new(p);
        let kind = p.photometric_type();
        let meta = p.metadata();
        let title = opt(s.luminaire.clone())
            .or_else(|| opt(s.catalogue_number.clone()))
            .unwrap_or_else(|| file_label.to_owned());
        let subtitle = {
            let parts: Vec<String> = [opt(s.manufacturer.clone()), opt(s.catalogue_number.clone())]
                .into_iter()
                .flatten()
                .collect();
            (!parts.is_empty()).then(|| parts.join(" · "))
        };

        let mut id = Vec::new();
        let push = |rows: &mut Vec<(String, String)>, k: &str, v: Option<String>| {
            if let Some(v) = opt(v) {
                rows.push((k.to_owned(), v));
            }
        };
        push(&mut id, "Luminaire", s.luminaire.clone());
        push(&mut id, "Manufacturer", s.manufacturer.clone());
        push(&mut id, "Catalogue no.", s.catalogue_number.clone());
        push(&mut id, "Lamp", s.lamp.clone());
        push(&mut id, "Lamp catalogue", meta.lamp_catalogue.clone());
        id.push(("File".into(), file_label.to_owned()));
        id.push((
            "Format".into(),
            format!(
                "{}, type {}, {} symmetry",
                s.standard, s.photometric_type, s.symmetry
            ),
        ));
        id.push((
            "Angles".into(),
            format!(
                "{} vertical ({}–{}°) × {} planes ({}–{}°)",
                s.vertical_angles,
                deg(s.vertical_range_deg[0]),
                deg(s.vertical_range_deg[1]),
                s.horizontal_angles,
                deg(s.horizontal_range_deg[0]),
                deg(s.horizontal_range_deg[1])
            ),
        ));
        push(&mut id, "Test report", meta.test_report.clone());
        push(&mut id, "Test lab", meta.test_lab.clone());
        push(&mut id, "Test date", meta.date.clone());
        let o = s.luminous_opening_m;
        // LM-63 writes a round opening as negative width and length.
        let opening = if o.width_metres == 0.0 && o.length_metres == 0.0 && o.height_metres == 0.0 {
            "point source (no size declared)".to_owned()
        } else if o.width_metres < 0.0 && o.length_metres < 0.0 {
            format!(
                "round, Ø {:.3} m, height {:.3} m",
                o.width_metres.abs(),
                o.height_metres.abs()
            )
        } else {
            format!(
                "{:.3} × {:.3} × {:.3} m (W × L × H)",
                o.width_metres.abs(),
                o.length_metres.abs(),
                o.height_metres.abs()
            )
        };
        id.push(("Luminous opening".into(), opening));

        let mut key = vec![(
            "Luminaire flux".to_owned(),
            format!("{} lm", lm(s.total_lumens)),
        )];
        key.push((
            "Lamp flux".into(),
            s.lamp_lumens
                .map_or_else(|| "absolute photometry".into(), |l| format!("{} lm", lm(l))),
        ));
        if let Some(lor) = s.lor {
            key.push(("LOR".into(), format!("{} %", pct(100.0 * lor))));
        }
        if let (Some(d), Some(u)) = (s.dlor, s.ulor) {
            key.push((
                "DLOR / ULOR".into(),
                format!("{} % / {} %", pct(100.0 * d), pct(100.0 * u)),
            ));
        }
        if let Some(d) = s.downward_fraction {
            key.push(("Downward flux".into(), format!("{} %", pct(100.0 * d))));
        }
        if s.input_watts > 0.0 {
            key.push(("Input power".into(), format!("{:.1} W", s.input_watts)));
        }
        if let Some(e) = s.efficacy_lm_per_w {
            key.push(("Efficacy".into(), format!("{e:.1} lm/W")));
        }
        let peak = s.max_candela_direction.map_or_else(String::new, |d| {
            let (h, v) = match kind {
                PhotometricType::C => ("C", "γ"),
                _ => ("H ", "V "),
            };
            format!(
                " at {h}{}°, {v}{}°",
                deg(d.horizontal_deg),
                deg(d.vertical_deg)
            )
        });
        key.push((
            "Max intensity".into(),
            format!("{:.0} cd{peak}", s.max_candela),
        ));
        let names = plane_names(kind);
        for (name, b) in names.iter().zip([s.beam_c0_c180, s.beam_c90_c270]) {
            if let Some(b) = b {
                key.push((
                    format!("Beam / field {name}"),
                    format!("{:.1}° / {:.1}°", b.beam_deg, b.field_deg),
                ));
            }
        }
        if let Some(c) = s.cie_flux_code {
            key.push((
                "CIE flux code".into(),
                c.iter()
                    .map(|v| format!("{v:.0}"))
                    .collect::<Vec<_>>()
                    .join(" "),
            ));
        }

        let options = PlotOptions::new(DIAGRAM_PX, DIAGRAM_PX);
        // The principal planes, and the plane of the maximum when it lies
        // in neither (road and wall-washer optics), as data sheets draw them.
        let mut planes = vec![0.0, 90.0];
        if let (PhotometricType::C, Some(d)) = (kind, s.max_candela_direction) {
            let c = d.horizontal_deg.rem_euclid(180.0);
            if planes.iter().all(|&q: &f64| (q - c).abs() > 1.0) {
                planes.push(c);
            }
        }
        let spec = DiagramSpec {
            planes_deg: planes.clone(),
            title: Some("Polar intensity".into()),
            ..DiagramSpec::default()
        };
        let render = |r: Result<String>| {
            r.map_err(|e| Error::Render(format!("report: a diagram could not be drawn: {e}")))
        };
        let polar_svg =
            render(crate::plot::polar_diagram(p, &sampler, &spec).render_svg(&options))?;
        let spec = DiagramSpec {
            planes_deg: planes,
            title: Some("Intensity against angle".into()),
            ..DiagramSpec::default()
        };
        let cartesian_svg =
            render(crate::plot::cartesian_plot(p, &sampler, &spec).render_svg(&options))?;

        // The sheet is an outdoor one when the road class applies, by the
        // one rule `info` and `batch` use (`summary::roadway_applies`: type
        // C, mostly downward, the peak 1–6 MH along the road).
        let road = match crate::rating::roadway::roadway_class_of(
            &sampler,
            crate::rating::roadway::DEFAULT_STREET_SIDE_C_DEG,
        ) {
            Ok(Some(c)) if crate::summary::roadway_applies(&c, kind, s.downward_fraction) => {
                Some(c)
            }
            _ => None,
        };
        let outdoor = road.is_some();
        let isocandela_svg = if outdoor {
            crate::plot::isocandela_diagram(
                &sampler,
                crate::rating::roadway::DEFAULT_STREET_SIDE_C_DEG,
                "Isocandela on the road",
            )
            .ok()
            .and_then(|d| d.render_svg(&options).ok())
        } else {
            None
        };

        let cone = cone(&s, &sampler, kind);
        let mut sections = Vec::new();
        zonal_sections(&s, &mut sections);
        if outdoor {
            outdoor_sections(p, road.as_ref(), &mut sections);
        } else {
            indoor_sections(p, &sampler, &mut sections);
        }

        let mut warnings = s.warnings.clone();
        warnings.extend(sheet_notes(&s));
        Ok(Report {
            title,
            subtitle,
            identification: id,
            key_figures: key,
            summary: s,
            polar_svg,
            cartesian_svg,
            isocandela_svg,
            cone,
            sections,
            warnings,
        })
    }
}

/// What a reader of the sheet should know about figures it leaves out or
/// that look wrong, in words.
fn sheet_notes(s: &Summary) -> Vec<String> {
    let mut notes = Vec::new();
    if s.lamp_lumens.is_none() {
        notes.push(
            "Absolute photometry: the file gives no lamp lumens, so the LOR and the \
             % lamp columns are not defined."
                .to_owned(),
        );
    }
    if let Some(lor) = s.lor.filter(|&l| l > 1.0) {
        notes.push(format!(
            "The light output ratio is above 100 % ({:.1} %): the lamp lumens in the file \
             are probably not the rated flux of the lamps.",
            100.0 * lor
        ));
    }
    if s.efficacy_lm_per_w.is_none() {
        notes.push("The file gives no input power, so no efficacy is shown.".to_owned());
    }
    notes
}

fn cone(s: &Summary, sampler: &Sampler, kind: PhotometricType) -> Option<Cone> {
    if kind != PhotometricType::C {
        return None;
    }
    let beam = s.beam_angle_deg?;
    let nadir = sampler.intensity_cgamma(0.0, 0.0).max(0.0);
    let down = s.downward_fraction?;
    let ok = down >= CONE_MIN_DOWNWARD
        && beam > 0.0
        && beam <= CONE_MAX_BEAM_DEG
        && nadir > 0.0
        && nadir >= CONE_MIN_NADIR_SHARE * s.max_candela;
    ok.then(|| Cone {
        beam_deg: beam,
        nadir_candela: nadir,
        rows: CONE_DISTANCES_M
            .iter()
            .map(|&d| ConeRow {
                distance_m: d,
                lux: nadir / (d * d),
                diameter_m: 2.0 * d * (beam / 2.0).to_radians().tan(),
            })
            .collect(),
    })
}

fn zonal_sections(s: &Summary, out: &mut Vec<Section>) {
    let Some(z) = &s.zonal_lumens else { return };
    let row = |key: &str| -> Option<Vec<String>> {
        let zone = z
            .iter()
            .find(|zone| format!("{}-{}", zone.from_deg, zone.to_deg) == key)?;
        Some(vec![
            format!("{}°", key.replace('-', "–")),
            lm(zone.lumens),
            zone.percent_lamp.map_or_else(|| "–".into(), pct),
            zone.percent_luminaire.map_or_else(|| "–".into(), pct),
        ])
    };
    let header = vec![
        "Zone".to_owned(),
        "lm".into(),
        "% lamp".into(),
        "% luminaire".into(),
    ];
    let summary: Vec<_> = ["0-30", "0-40", "0-60", "0-90", "90-180", "0-180"]
        .iter()
        .filter_map(|k| row(k))
        .collect();
    out.push(Section::Table(Table {
        title: "Zonal lumens".into(),
        note: Some("Cones about the nadir, zonal method".into()),
        header: header.clone(),
        rows: summary,
        ..Table::default()
    }));
    let bands: Vec<_> = (0..18)
        .filter_map(|i| row(&format!("{}-{}", 10 * i, 10 * i + 10)))
        .collect();
    // Two bands a row keep the table as short as the summary beside it.
    let half = bands.len().div_ceil(2);
    let rows = (0..half)
        .map(|i| {
            let mut r = bands[i][..2].to_vec();
            r.push(bands[i][3].clone());
            if let Some(b) = bands.get(i + half) {
                r.extend([b[0].clone(), b[1].clone(), b[3].clone()]);
            } else {
                r.extend([String::new(), String::new(), String::new()]);
            }
            r
        })
        .collect();
    out.push(Section::Table(Table {
        title: "Lumens per 10° band".into(),
        note: Some("% of the luminaire flux".into()),
        header: ["Band", "lm", "%", "Band", "lm", "%"]
            .map(str::to_owned)
            .to_vec(),
        rows,
        optional: true,
        ..Table::default()
    }));
}

fn indoor_sections(p: &Photometry, sampler: &Sampler, out: &mut Vec<Section>) {
    use crate::rating::{cu, luminance, spacing, ugr};
    let sc = spacing::spacing_criterion_of(sampler);
    let sc_rows: Vec<(String, String)> = [
        ("C0–C180", sc.c0_c180),
        ("C90–C270", sc.c90_c270),
        ("Diagonal", sc.diagonal),
    ]
    .into_iter()
    .filter_map(|(k, v)| v.map(|v| (format!("SC {k}"), format!("{v:.2}"))))
    .collect();
    let sc_ok = p.photometric_type() == PhotometricType::C && !sc_rows.is_empty();

    if let Ok(t) = ugr::ugr_table(p) {
        let combos: Vec<String> = t
            .reflectances
            .iter()
            .map(|r| format!("{}/{}/{}", r[0], r[1], r[2]))
            .collect();
        let mut header = vec!["Room X × Y".to_owned()];
        header.extend(combos.iter().cloned());
        header.extend(combos.iter().cloned());
        let f = |v: &Option<f64>| v.map_or_else(|| "–".into(), |v| format!("{v:.1}"));
        let rows = t
            .rows
            .iter()
            .map(|r| {
                let mut row = vec![format!("{}H × {}H", deg(r.x_h), deg(r.y_h))];
                row.extend(r.crosswise.iter().map(f));
                row.extend(r.endwise.iter().map(f));
                row
            })
            .collect();
        out.push(Section::Table(Table {
            title: "UGR table (CIE 190)".into(),
            note: Some(format!(
                "Uncorrected UGR, spacing {} H; reflectances ceiling/walls/floor in %",
                t.spacing_h
            )),
            groups: vec![("Viewed crosswise".into(), 5), ("Viewed endwise".into(), 5)],
            header,
            rows,
            wide: true,
            optional: false,
        }));
    }
    if let Ok(t) = cu::cu_table(p) {
        let mut header = vec!["RCR".to_owned()];
        header.extend(t.columns.iter().map(cu::CeilingWall::label));
        let rows = t
            .rows
            .iter()
            .map(|r| {
                let mut row = vec![deg(r.rcr)];
                row.extend(r.percent.iter().map(ToString::to_string));
                row
            })
            .collect();
        out.push(Section::Table(Table {
            title: "Coefficients of utilization (%)".into(),
            note: Some(format!(
                "IES zonal cavity method, floor cavity reflectance {:.0} %",
                100.0 * t.floor_cavity_reflectance
            )),
            groups: vec![("ρcc / ρw (%)".into(), t.columns.len())],
            header,
            rows,
            wide: true,
            optional: false,
        }));
    }
    let grid = luminance::LuminanceGrid {
        c_deg: (0..8).map(|i| 45.0 * f64::from(i)).collect(),
        gamma_deg: (0..9).map(|i| 45.0 + 5.0 * f64::from(i)).collect(),
    };
    if let (Ok(t), Ok(standard)) = (
        luminance::luminance_table_on(p, &grid),
        luminance::luminance_table(p),
    ) {
        let mut header = vec!["γ".to_owned()];
        header.extend(t.c_deg.iter().map(|c| format!("C{}", deg(*c))));
        let rows = t
            .gamma_deg
            .iter()
            .zip(&t.cd_per_m2)
            .map(|(g, vals)| {
                let mut row = vec![format!("{}°", deg(*g))];
                row.extend(vals.iter().map(|v| format!("{v:.0}")));
                row
            })
            .collect();
        out.push(Section::Table(Table {
            title: "Luminance (cd/m²)".into(),
            note: Some(format!(
                "Maximum at γ 65–85°: {:.0} cd/m²",
                standard.max_cd_per_m2
            )),
            header,
            rows,
            ..Table::default()
        }));
    }
    if sc_ok {
        out.push(Section::Facts {
            title: "Spacing criterion (S/H)".into(),
            rows: sc_rows,
        });
    }
}

fn outdoor_sections(
    p: &Photometry,
    road: Option<&crate::rating::roadway::RoadwayClass>,
    out: &mut Vec<Section>,
) {
    use crate::rating::bug;
    if let Some(c) = road {
        out.push(Section::Facts {
            title: "IES roadway classification".into(),
            rows: vec![
                ("Class".into(), c.label()),
                (
                    "Max intensity".into(),
                    format!(
                        "{:.0} cd at C{}°, γ{}°",
                        c.max_candela,
                        deg(c.max_direction_deg[0]),
                        deg(c.max_direction_deg[1])
                    ),
                ),
                (
                    "Max point".into(),
                    format!(
                        "{:.2} MH along, {:.2} MH across",
                        c.max_point.along_mh, c.max_point.across_mh
                    ),
                ),
                (
                    "Half-max street reach".into(),
                    format!("{:.2} MH", c.street_reach_mh),
                ),
                (
                    "Street side".into(),
                    format!("toward C{}", deg(c.street_side_c_deg)),
                ),
            ],
        });
    }
    if let Ok(r) = bug::bug_rating(p) {
        out.push(Section::Facts {
            title: "BUG rating (IES TM-15-11)".into(),
            rows: vec![
                ("Rating".into(), r.label()),
                ("Backlight".into(), format!("B{}", r.backlight.level)),
                ("Uplight".into(), format!("U{}", r.uplight.level)),
                ("Glare".into(), format!("G{}", r.glare.level)),
            ],
        });
        let mut header = vec!["Zone".to_owned()];
        let mut row = vec!["lm".to_owned()];
        for (zone, lumens) in r.zones.iter() {
            header.push(zone.to_string());
            row.push(lm(lumens));
        }
        out.push(Section::Table(Table {
            title: "BUG zone lumens".into(),
            note: Some("Street side toward C90".into()),
            header,
            rows: vec![row],
            wide: true,
            ..Table::default()
        }));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_spot_gets_a_cone_with_e_over_d_squared_and_the_beam_diameter() {
        let p = crate::synth::warn_spot(1000.0, 10.0, 1.0).unwrap();
        let r = Report::of(&p, "spot.ies").unwrap();
        let cone = r.cone.expect("a spot has a cone diagram");
        let i0 = Sampler::new(&p).intensity_cgamma(0.0, 0.0);
        assert_eq!(cone.rows.len(), CONE_DISTANCES_M.len());
        for row in &cone.rows {
            let d = row.distance_m;
            assert!((row.lux - i0 / (d * d)).abs() < 1e-9);
            let want = 2.0 * d * (cone.beam_deg / 2.0).to_radians().tan();
            assert!((row.diameter_m - want).abs() < 1e-9);
        }
        // cos¹⁰: beam 2·acos(0.5^(1/10)) = 42.17° (ARCHITECTURE.md).
        assert!((cone.beam_deg - 42.17).abs() < 0.2, "{}", cone.beam_deg);
    }

    /// The sheet is outdoor (isocandela diagram, road class, BUG) exactly
    /// when `info` says the road class applies: one rule, not two.
    #[test]
    fn the_sheet_is_outdoor_where_info_says_the_road_class_applies() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures");
        let mut outdoor = Vec::new();
        for name in [
            "downlight.ies",
            "wallwasher.ldt",
            "streetlight.ies",
            "road.ies",
        ] {
            let p = crate::format::read(dir.join(name)).unwrap();
            let r = Report::of(&p, name).unwrap();
            let applies = r.summary.roadway_class.as_ref().is_some_and(|c| c.applies);
            assert_eq!(r.isocandela_svg.is_some(), applies, "{name}");
            if applies {
                outdoor.push(name);
            }
        }
        assert_eq!(outdoor, ["streetlight.ies", "road.ies"]);
        // A wall-washer's class (very short) describes no road optic.
        let p = crate::format::read(dir.join("wallwasher.ldt")).unwrap();
        let r = Report::of(&p, "wallwasher.ldt").unwrap();
        assert!(r.summary.roadway_class.is_some_and(|c| !c.applies));
    }

    #[test]
    fn an_isotropic_source_gets_no_cone_and_its_flux_is_on_the_sheet() {
        let p = crate::synth::isotropic(1000.0, 5.0).unwrap();
        let r = Report::of(&p, "iso.ies").unwrap();
        assert!(r.cone.is_none());
        assert!(
            r.key_figures.iter().any(|(k, v)| k == "Luminaire flux"
                && v == &format!("{} lm", lm(r.summary.total_lumens)))
        );
        assert!(!r.title.is_empty());
    }

    #[test]
    fn sheets_fit_two_pages_on_both_papers_and_names_pick_the_format() {
        use crate::report::{Paper, ReportFormat, ReportOptions};
        let p = crate::synth::warn_spot(1000.0, 4.0, 2.5).unwrap();
        let r = Report::of(&p, "spot.ies").unwrap();
        for paper in [Paper::A4, Paper::Letter] {
            let pages = r.render_svg_pages(&ReportOptions { paper }).unwrap();
            assert!((1..=2).contains(&pages.len()));
            let (w, _) = paper.size_pt();
            assert!(pages[0].contains(&format!("width=\"{w}pt\"")));
        }
        let path = std::path::Path::new;
        assert_eq!(
            ReportFormat::from_path(path("a.PDF")).unwrap(),
            ReportFormat::Pdf
        );
        assert_eq!(
            ReportFormat::from_path(path("a.htm")).unwrap(),
            ReportFormat::Html
        );
        assert!(matches!(
            r.write(path("/nonexistent/a.txt"), &ReportOptions::default()),
            Err(Error::Argument(_))
        ));
    }
}
