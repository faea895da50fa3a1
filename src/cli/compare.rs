//! `gonio compare A B... [--format text|csv|json] [-o OVERLAY.svg|png|-]`:
//! the figures of several files side by side with their differences from
//! the first, and their diagrams overlaid.

use std::io::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;

use gonio::metrics::{FluxReference, reference_lumens};
use gonio::model::Photometry;
use gonio::plot::DiagramSpec;
use gonio::sample::Sampler;
use gonio::summary::Summary;

use super::PlotLook;
use super::plot::{ImageOutput, IntensityUnit, Kind, Loaded};
use super::table::{TableFormat, csv_field};

/// Arguments of `gonio compare`.
#[derive(Debug, clap::Args)]
#[command(after_help = "Examples:\n  gonio compare a.ies b.ldt\n  \
    gonio compare a.ies a-converted.ldt --format json\n  \
    gonio compare a.ies b.ies c.ldt -o overlay.svg --kind cartesian\n  \
    gonio compare a.ies b.ldt --units cdklm")]
pub(crate) struct Args {
    /// Two or more photometric files (.ies or .ldt); the first is the
    /// reference the differences are taken from. One of them may be `-`,
    /// read from stdin (the format told from the content).
    #[arg(required = true, num_args = 2..)]
    files: Vec<PathBuf>,
    /// How the table is printed: aligned text, CSV or JSON, on stdout.
    #[arg(long, value_enum, default_value_t)]
    format: TableFormat,
    /// Also draw the files overlaid (.svg or .png); `-` writes the picture
    /// to stdout instead of the table.
    #[arg(short, long)]
    output: Option<PathBuf>,
    /// Kind of overlay.
    #[arg(long, value_enum, default_value_t)]
    kind: Kind,
    /// C planes of the overlay and of the sampled intensities (degrees).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, default_values_t = [0.0, 90.0])]
    planes: Vec<f64>,
    /// Vertical angles γ (degrees from the nadir) of the sampled intensities,
    /// in each of `--planes` (type C angles, whatever the file's type).
    #[arg(long, value_delimiter = ',', default_values_t = [0.0, 15.0, 30.0, 45.0, 60.0, 75.0, 90.0])]
    gammas: Vec<f64>,
    /// Unit of the intensities in the table and the overlay: cd/klm
    /// compares shapes whatever the flux (per 1000 lamp lumens; per 1000
    /// luminaire lumens for absolute photometry; a row says which).
    #[arg(long, value_enum, default_value_t)]
    units: IntensityUnit,
    #[command(flatten)]
    image: ImageOutput,
    #[command(flatten)]
    look: PlotLook,
}

/// How a row's difference from the first file is given.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
enum Difference {
    /// Relative, in % of the first file's value.
    Percent,
    /// Absolute, in the row's unit (degrees, percentage points).
    Absolute,
    /// None (text values).
    None,
}

/// One compared quantity.
#[derive(Debug, serde::Serialize)]
struct Row {
    /// What it is, e.g. `luminous flux` or `I(C0, γ30)`.
    quantity: String,
    /// Its unit (`lm`, `cd`, `deg`, `%`), or empty.
    unit: &'static str,
    /// One value per file (null where it does not apply).
    values: Vec<serde_json::Value>,
    /// Per file, its value minus the first's: in % of the first's for flux
    /// and intensities, in the unit for angles and LOR; null for the first
    /// file and where either value is missing.
    differences: Vec<Option<f64>>,
    /// How `differences` are given.
    difference: Difference,
}

/// The table: files and rows.
#[derive(Debug, serde::Serialize)]
struct Comparison {
    files: Vec<String>,
    rows: Vec<Row>,
}

fn numeric(
    quantity: impl Into<String>,
    unit: &'static str,
    values: Vec<Option<f64>>,
    difference: Difference,
) -> Row {
    let first = values.first().copied().flatten();
    let differences = values
        .iter()
        .enumerate()
        .map(|(k, v)| {
            let (a, b) = (first?, (*v)?);
            if k == 0 {
                return None;
            }
            match difference {
                Difference::Percent if a != 0.0 => Some((b - a) / a * 100.0),
                Difference::Absolute => Some(b - a),
                _ => None,
            }
        })
        .collect();
    Row {
        quantity: quantity.into(),
        unit,
        values: values
            .iter()
            .map(|v| v.map_or(serde_json::Value::Null, serde_json::Value::from))
            .collect(),
        differences,
        difference,
    }
}

/// The comparison of `summaries` (with their samplers) at the angles asked,
/// intensities in cd, or in cd/klm when `per_kilolumen` (then `photometries`
/// give each file's reference flux, and a file without one, a dark table,
/// has no intensity values).
fn compare(
    names: Vec<String>,
    photometries: &[Photometry],
    summaries: &[Summary],
    samplers: &[Sampler],
    angles: (&[f64], &[f64]),
    per_kilolumen: bool,
) -> Comparison {
    let (planes, gammas) = angles;
    // Each file's reference flux, only when asked for: for absolute
    // photometry it is one more integration of the table.
    let references: Vec<_> = if per_kilolumen {
        photometries.iter().map(reference_lumens).collect()
    } else {
        Vec::new()
    };
    // The factor from cd to the table's intensity unit, per file.
    let scales: Vec<Option<f64>> = if per_kilolumen {
        references
            .iter()
            .map(|r| r.map(|(lumens, _)| 1000.0 / lumens))
            .collect()
    } else {
        vec![Some(1.0); summaries.len()]
    };
    let intensity_unit = if per_kilolumen { "cd/klm" } else { "cd" };
    let each = |f: &dyn Fn(&Summary) -> Option<f64>| summaries.iter().map(f).collect::<Vec<_>>();
    let mut rows = vec![
        numeric(
            "luminous flux",
            "lm",
            each(&|s| Some(s.total_lumens)),
            Difference::Percent,
        ),
        numeric(
            "maximum intensity",
            intensity_unit,
            summaries
                .iter()
                .zip(&scales)
                .map(|(s, k)| k.map(|k| s.max_candela * k))
                .collect(),
            Difference::Percent,
        ),
        numeric(
            "beam angle",
            "deg",
            each(&|s| s.beam_angle_deg),
            Difference::Absolute,
        ),
        numeric(
            "field angle",
            "deg",
            each(&|s| s.field_angle_deg),
            Difference::Absolute,
        ),
        numeric(
            "LOR",
            "%",
            each(&|s| s.lor.map(|l| l * 100.0)),
            Difference::Absolute,
        ),
    ];
    rows.push(Row {
        quantity: "CIE flux code".into(),
        unit: "",
        values: summaries
            .iter()
            .map(|s| {
                s.cie_flux_code.map_or(serde_json::Value::Null, |c| {
                    serde_json::Value::from(
                        c.iter()
                            .map(|n| format!("{n:.0}"))
                            .collect::<Vec<_>>()
                            .join(" "),
                    )
                })
            })
            .collect(),
        differences: vec![None; summaries.len()],
        difference: Difference::None,
    });
    if per_kilolumen {
        rows.push(Row {
            quantity: "cd/klm relative to".into(),
            unit: "",
            values: references
                .iter()
                .map(|r| {
                    serde_json::Value::from(match r {
                        Some((lm, FluxReference::Lamp)) => format!("lamps, {lm} lm"),
                        Some((lm, FluxReference::Luminaire)) => format!("luminaire, {lm:.1} lm"),
                        None => "none: dark table".to_owned(),
                    })
                })
                .collect(),
            differences: vec![None; summaries.len()],
            difference: Difference::None,
        });
    }
    for &c in planes {
        for &g in gammas {
            rows.push(numeric(
                format!("I(C{}, γ{})", deg(c), deg(g)),
                intensity_unit,
                samplers
                    .iter()
                    .zip(&scales)
                    .map(|(s, k)| k.map(|k| s.intensity_cgamma(c, g) * k))
                    .collect(),
                Difference::Percent,
            ));
        }
    }
    Comparison { files: names, rows }
}

/// An angle without a needless `.0`.
fn deg(v: f64) -> String {
    if (v - v.round()).abs() < 1e-9 {
        format!("{}", v.round())
    } else {
        format!("{v}")
    }
}

/// A value as the text table shows it: one decimal.
fn cell(v: &serde_json::Value) -> String {
    match v {
        serde_json::Value::Number(n) => n.as_f64().map_or_else(String::new, |x| format!("{x:.1}")),
        serde_json::Value::String(s) => s.clone(),
        _ => "–".into(),
    }
}

/// A difference as the text table shows it, signed, with its unit.
fn delta(d: Option<f64>, how: Difference, unit: &str) -> String {
    let Some(d) = d else {
        return String::new();
    };
    let d = if d.abs() < 0.05 { 0.0 } else { d };
    let sign = if d > 0.0 {
        "+"
    } else if d < 0.0 {
        "−"
    } else {
        "±"
    };
    let unit = match (how, unit) {
        (Difference::Percent, _) => " %",
        (_, "%") => " pp",
        (_, "deg") => "°",
        _ => "",
    };
    format!("{sign}{:.1}{unit}", d.abs())
}

fn write_text(out: &mut dyn std::io::Write, c: &Comparison) -> std::io::Result<()> {
    let mut header = vec!["quantity".to_owned(), "unit".to_owned()];
    header.extend(c.files.iter().cloned());
    header.extend(c.files.iter().skip(1).map(|f| format!("Δ {f}")));
    let mut lines = vec![header];
    for r in &c.rows {
        let mut line = vec![r.quantity.clone(), r.unit.to_owned()];
        line.extend(r.values.iter().map(cell));
        line.extend(
            r.differences
                .iter()
                .skip(1)
                .map(|d| delta(*d, r.difference, r.unit)),
        );
        lines.push(line);
    }
    let columns = lines[0].len();
    let widths: Vec<usize> = (0..columns)
        .map(|k| {
            lines
                .iter()
                .map(|l| l[k].chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect();
    for l in &lines {
        let mut text = String::new();
        for (k, (field, w)) in l.iter().zip(&widths).enumerate() {
            let pad = w - field.chars().count();
            if k < 2 {
                text.push_str(field);
                text.push_str(&" ".repeat(pad));
            } else {
                text.push_str(&" ".repeat(pad));
                text.push_str(field);
            }
            if k + 1 < columns {
                text.push_str("  ");
            }
        }
        writeln!(out, "{}", text.trim_end())?;
    }
    Ok(())
}

fn write_csv(out: &mut dyn std::io::Write, c: &Comparison) -> std::io::Result<()> {
    let mut header = vec!["quantity".to_owned(), "unit".to_owned()];
    header.extend(c.files.iter().map(|f| csv_field(f)));
    header.extend(
        c.files
            .iter()
            .skip(1)
            .map(|f| csv_field(&format!("difference {f}"))),
    );
    header.push("difference".into());
    writeln!(out, "{}", header.join(","))?;
    for r in &c.rows {
        let mut line = vec![csv_field(&r.quantity), r.unit.to_owned()];
        line.extend(r.values.iter().map(|v| match v {
            serde_json::Value::Null => String::new(),
            serde_json::Value::String(s) => csv_field(s),
            other => other.to_string(),
        }));
        line.extend(
            r.differences
                .iter()
                .skip(1)
                .map(|d| d.map_or_else(String::new, |d| format!("{d}"))),
        );
        line.push(
            match r.difference {
                Difference::Percent => "percent",
                Difference::Absolute => "absolute",
                Difference::None => "",
            }
            .into(),
        );
        writeln!(out, "{}", line.join(","))?;
    }
    Ok(())
}

pub(crate) fn run(args: Args) -> anyhow::Result<ExitCode> {
    super::plot::check_one_stdin(&args.files)?;
    let image = match &args.output {
        Some(path) => Some((
            path,
            super::plot::output_format(path, &args.image, &args.files)?,
            args.look.options()?,
        )),
        None => None,
    };
    super::plot::check_planes(&args.planes)?;
    if let Some(g) = args.gammas.iter().find(|g| !(0.0..=180.0).contains(*g)) {
        anyhow::bail!("--gammas: every γ must be between 0 and 180 degrees, got {g}");
    }
    let loaded = Loaded::read(&args.files)?;
    let (photometries, samplers, names) = (&loaded.photometries, &loaded.samplers, &loaded.names);
    let summaries: Vec<Summary> = photometries.iter().map(Summary::of).collect();
    let per_kilolumen = matches!(args.units, IntensityUnit::Cdklm);
    let table = compare(
        names.clone(),
        photometries,
        &summaries,
        samplers,
        (&args.planes, &args.gammas),
        per_kilolumen,
    );
    let to_stdout = args.output.as_deref().is_some_and(super::plot::is_stdout);
    if let Some((path, format, options)) = image {
        let files = loaded.overlaid();
        let spec = DiagramSpec {
            planes_deg: args.planes.clone(),
            per_kilolumen,
            title: Some("comparison".into()),
        };
        super::plot::write_overlay(path, format, args.kind, &files, &spec, &options)?;
    }
    if to_stdout {
        return Ok(ExitCode::SUCCESS);
    }
    let mut out = std::io::BufWriter::new(std::io::stdout().lock());
    match args.format {
        TableFormat::Text => write_text(&mut out, &table)?,
        TableFormat::Csv => write_csv(&mut out, &table)?,
        TableFormat::Json => {
            serde_json::to_writer_pretty(&mut out, &table)?;
            writeln!(out)?;
        }
    }
    out.flush()?;
    Ok(ExitCode::SUCCESS)
}
