//! `gonio cu FILE... [--format text|csv|json]`: the coefficient of
//! utilization table of each file, in the data-sheet layout (rows RCR 0–10,
//! columns ρcc/ρw), by the IES zonal cavity method.

use std::io::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;

use gonio::metrics::FluxReference;
use gonio::rating::cu::{CuOptions, CuTable, cu_table_with};

/// How `gonio cu` prints its tables.
#[derive(Debug, Clone, Copy, Default, clap::ValueEnum)]
pub(crate) enum CuFormat {
    /// The data-sheet layout, one block per file.
    #[default]
    Text,
    /// One line per file and RCR: `file,rcr,80/70,…,0/0` in integer percent.
    Csv,
    /// One JSON array with a record per file (unrounded values included).
    Json,
}

/// Arguments of `gonio cu`.
#[derive(Debug, clap::Args)]
#[command(
    after_help = "Examples:\n  gonio cu fixtures/downlight.ies\n  gonio cu catalogue/ --format csv --floor 10"
)]
pub(crate) struct Args {
    /// Photometric files (.ies, .ldt), or folders searched recursively.
    #[arg(required = true)]
    files: Vec<PathBuf>,
    /// Output format.
    #[arg(long, value_enum, default_value_t)]
    format: CuFormat,
    /// Effective floor cavity reflectance, percent.
    #[arg(long, default_value_t = 20.0, value_name = "PERCENT")]
    floor: f64,
    /// Step between the rows' room cavity ratios (1 gives RCR 0, 1, …, 10).
    #[arg(long, default_value_t = 1.0, value_name = "STEP")]
    rcr_step: f64,
}

/// One file's table, as JSON prints it.
#[derive(serde::Serialize)]
struct Record<'a> {
    file: String,
    #[serde(flatten)]
    table: &'a CuTable,
}

pub(crate) fn run(args: Args) -> anyhow::Result<ExitCode> {
    let options = CuOptions {
        floor_cavity_reflectance: args.floor / 100.0,
        rcr_step: args.rcr_step,
    };
    let files: Vec<PathBuf> = super::inputs::collect(&args.files)
        .into_iter()
        .map(|job| job.path)
        .collect();
    let mut tables = Vec::with_capacity(files.len());
    let mut refused = Vec::new();
    for path in &files {
        let table = super::read(path).map_err(|e| e.to_string()).and_then(|p| {
            cu_table_with(&p, &options).map_err(|e| format!("{}: {e}", path.display()))
        });
        match table {
            Ok(t) => tables.push((path.display().to_string(), t)),
            Err(message) => refused.push(message),
        }
    }
    let mut out = std::io::BufWriter::new(std::io::stdout().lock());
    match args.format {
        CuFormat::Text => {
            for (i, (file, t)) in tables.iter().enumerate() {
                if i > 0 {
                    writeln!(out)?;
                }
                write_sheet(&mut out, file, t)?;
            }
        }
        CuFormat::Csv => {
            write!(out, "file,rcr")?;
            for c in gonio::rating::cu::STANDARD_COLUMNS {
                write!(out, ",{}", c.label())?;
            }
            writeln!(out)?;
            for (file, t) in &tables {
                for row in &t.rows {
                    write!(out, "{},{}", csv_field(file), row.rcr)?;
                    for v in &row.percent {
                        write!(out, ",{v}")?;
                    }
                    writeln!(out)?;
                }
            }
        }
        CuFormat::Json => {
            let records: Vec<Record<'_>> = tables
                .iter()
                .map(|(file, table)| Record {
                    file: file.clone(),
                    table,
                })
                .collect();
            serde_json::to_writer(&mut out, &records)?;
            writeln!(out)?;
        }
    }
    out.flush()?;
    if let Some(first) = refused.first() {
        eprintln!("{}", super::refused_line(refused.len(), files.len(), first));
        return Ok(ExitCode::FAILURE);
    }
    Ok(ExitCode::SUCCESS)
}

/// A CSV field, quoted when it holds a comma, a quote or a line break.
fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

/// The data-sheet block: a title, the ρcc and ρw heading lines, then a row
/// per RCR; the ceiling groups are set apart by two spaces.
fn write_sheet(out: &mut impl std::io::Write, file: &str, t: &CuTable) -> std::io::Result<()> {
    let of = match t.fluxes.reference {
        FluxReference::Lamp => "lamp lumens",
        FluxReference::Luminaire => "luminaire lumens (absolute photometry)",
    };
    writeln!(out, "file  {file}")?;
    writeln!(
        out,
        "coefficients of utilization, % of {of}; zonal cavity method, \
         effective floor cavity reflectance {} %",
        (100.0 * t.floor_cavity_reflectance).round()
    )?;
    let pct = |x: f64| format!("{}", (100.0 * x).round());
    // Column positions: a group starts where the ceiling reflectance changes.
    let starts_group =
        |i: usize| i > 0 && t.columns[i].ceiling_cavity != t.columns[i - 1].ceiling_cavity;
    let (mut rcc, mut rw) = (String::from("ρcc "), String::from("ρw  "));
    for (i, c) in t.columns.iter().enumerate() {
        if starts_group(i) {
            rcc.push_str("  ");
            rw.push_str("  ");
        }
        let first = i == 0 || starts_group(i);
        rcc.push_str(&format!(
            "{:>4}",
            if first {
                pct(c.ceiling_cavity)
            } else {
                String::new()
            }
        ));
        rw.push_str(&format!("{:>4}", pct(c.wall)));
    }
    writeln!(out, "{}", rcc.trim_end())?;
    writeln!(out, "{rw}")?;
    writeln!(out, "RCR")?;
    for row in &t.rows {
        let mut line = format!("{:<4}", row.rcr);
        for (i, v) in row.percent.iter().enumerate() {
            if starts_group(i) {
                line.push_str("  ");
            }
            line.push_str(&format!("{v:>4}"));
        }
        writeln!(out, "{line}")?;
    }
    Ok(())
}
