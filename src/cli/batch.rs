//! `gonio batch INPUTS... [--format csv|json|parquet]`: one summary row per
//! file, computed in parallel and streamed out in input order. Parquet is the
//! catalogue table of [`gonio::catalogue`], written to `-o FILE` in row
//! groups, optionally with the candela values as a long table.

use std::io::{IsTerminal as _, Write};
use std::path::PathBuf;
use std::process::ExitCode;

use gonio::format::csv_field;

use super::inputs;

/// Files computed at once before their rows are written: bounds memory for
/// catalogues of any size (a row is a few hundred bytes; each photometry is
/// dropped once its row is made) while keeping both cores busy, with one
/// pause to write per chunk (a whole 176-file corpus is one chunk).
const CHUNK: usize = 512;

/// `gonio batch --help`: what the rows hold.
pub(crate) const LONG_ABOUT: &str = "One summary row per file for whole catalogues, in parallel.

Rows come in input order; a file that cannot be read is a row too (its error \
in the `error` column) and the exit code is then 1. CSV and JSON go to \
stdout; Parquet (the catalogue table, fixed columns) to -o FILE.

Columns (--columns a,b,c chooses which, in that order; CSV numbers rounded as \
noted, JSON exact; empty / null when not applicable):
  file                path (GLDF variant rows: container!entry)
  format              ies, ldt or tm33
  luminaire           the luminaire's name
  total_lumens        luminaire flux, lm, zonal method (3 decimals)
  max_candela         largest intensity, cd (3 decimals)
  beam_angle_deg      beam angle (50 %), average of the two principal planes, ° (3 decimals)
  lor                 light output ratio, a fraction as in `info --json` (4 decimals)
  warnings            how many warnings `info` lists
  error               why the file was refused
  variant             the GLDF variant id
  field_angle_deg     field angle (10 %), average of the two principal planes, ° (3 decimals)
  lor_percent         light output ratio, % as `info` prints it (1 decimal)
  lamp_lumens         rated lamp lumens, lm (empty for absolute photometry)
  input_watts         input power, W (empty when the file states none)
  efficacy_lm_per_w   luminaire lumens per watt (3 decimals)
  cie_flux_code       N1 N2 N3 N4 N5, % rounded as `info` prints it (JSON: five numbers)
  ugr_crosswise       UGR 4H×8H, 70/50/20, spacing 0.25 H, viewed crosswise (1 decimal)
  ugr_endwise         the same viewed endwise
  bug                 IES TM-15-11 BUG rating, street side C90, e.g. B1 U0 G1
  road_class          IES roadway class, street side C90, e.g. Type II, medium \
(empty where it does not apply: see `gonio info --help`)

Default: file,format,luminaire,total_lumens,max_candela,beam_angle_deg,lor,\
warnings,error,variant,field_angle_deg,lor_percent,lamp_lumens,input_watts,\
efficacy_lm_per_w,cie_flux_code. The rating columns (ugr_*, bug, road_class) \
are computed only when asked for: they cost far more than the rest.

Examples:
  gonio batch catalogue/ > catalogue.csv
  gonio batch catalogue/ --columns file,total_lumens,ugr_crosswise,bug --format json
  gonio batch catalogue/ --format parquet -o catalogue.parquet";

/// Arguments of `gonio batch`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {
    /// Files and folders (searched recursively for .ies, .ldt, .tm33 and
    /// .gldf; a GLDF container gives one row per variant).
    #[arg(required = true)]
    inputs: Vec<PathBuf>,
    /// Output format: CSV or JSON on stdout, or Parquet to `-o FILE`.
    #[arg(long, value_enum, default_value_t)]
    format: BatchFormat,
    /// The columns of CSV and JSON rows, comma-separated, in order (the
    /// names and the default set are listed above).
    #[arg(long, value_name = "A,B,…", value_parser = parse_columns)]
    columns: Option<Columns>,
    /// The Parquet file to write (required with `--format parquet`).
    #[arg(short, long, value_name = "FILE")]
    output: Option<PathBuf>,
    /// Also write every stored candela value as a long Parquet table
    /// (path, horizontal_deg, vertical_deg, candela) to this file.
    #[arg(long, value_name = "FILE")]
    long_table: Option<PathBuf>,
}

/// Output formats of `gonio batch`.
#[derive(Debug, Clone, Copy, Default, clap::ValueEnum)]
enum BatchFormat {
    /// Comma-separated values with a header line, on stdout.
    #[default]
    Csv,
    /// JSON, on stdout.
    Json,
    /// The catalogue table of `gonio::catalogue` as Parquet, to `-o FILE`.
    #[cfg(feature = "parquet")]
    Parquet,
}

/// One column of the CSV and JSON rows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Column {
    File,
    Format,
    Luminaire,
    TotalLumens,
    MaxCandela,
    BeamAngle,
    Lor,
    Warnings,
    Error,
    Variant,
    FieldAngle,
    LorPercent,
    LampLumens,
    InputWatts,
    Efficacy,
    CieFluxCode,
    UgrCrosswise,
    UgrEndwise,
    Bug,
    RoadClass,
}

/// Every column and its name (the CSV header and JSON key), in the order
/// `--help` lists them. The names are a contract: add, never rename.
const COLUMNS: [(Column, &str); 20] = [
    (Column::File, "file"),
    (Column::Format, "format"),
    (Column::Luminaire, "luminaire"),
    (Column::TotalLumens, "total_lumens"),
    (Column::MaxCandela, "max_candela"),
    (Column::BeamAngle, "beam_angle_deg"),
    (Column::Lor, "lor"),
    (Column::Warnings, "warnings"),
    (Column::Error, "error"),
    (Column::Variant, "variant"),
    (Column::FieldAngle, "field_angle_deg"),
    (Column::LorPercent, "lor_percent"),
    (Column::LampLumens, "lamp_lumens"),
    (Column::InputWatts, "input_watts"),
    (Column::Efficacy, "efficacy_lm_per_w"),
    (Column::CieFluxCode, "cie_flux_code"),
    (Column::UgrCrosswise, "ugr_crosswise"),
    (Column::UgrEndwise, "ugr_endwise"),
    (Column::Bug, "bug"),
    (Column::RoadClass, "road_class"),
];

/// How many of [`COLUMNS`] (from the first) are printed by default: the
/// figures read from the table; the ratings after them are opt-in.
const DEFAULT_COLUMNS: usize = 16;

impl Column {
    fn name(self) -> &'static str {
        COLUMNS
            .iter()
            .find(|(c, _)| *c == self)
            .map_or("", |(_, n)| n)
    }
}

/// The chosen columns (a newtype: clap reads a bare `Vec` as repeated values).
#[derive(Debug, Clone)]
struct Columns(Vec<Column>);

/// Reads `--columns a,b,c`; an unknown name is an error listing the valid ones.
fn parse_columns(text: &str) -> Result<Columns, String> {
    let mut chosen = Vec::new();
    for name in text.split(',').map(str::trim).filter(|n| !n.is_empty()) {
        let Some((c, _)) = COLUMNS.iter().find(|(_, n)| *n == name) else {
            let valid: Vec<&str> = COLUMNS.iter().map(|(_, n)| *n).collect();
            return Err(format!(
                "unknown column `{name}`; valid columns: {}",
                valid.join(", ")
            ));
        };
        chosen.push(*c);
    }
    if chosen.is_empty() {
        return Err("no column named; e.g. --columns file,total_lumens".into());
    }
    Ok(Columns(chosen))
}

/// One cell of a row.
#[derive(Debug)]
enum Cell {
    Text(Option<String>),
    /// A number and the decimals CSV prints it with.
    Number(Option<f64>, usize),
    Count(Option<usize>),
    Code(Option<[f64; 5]>),
}

impl Cell {
    fn csv(&self) -> String {
        match self {
            // Keyword text joined from `[MORE]` lines holds newlines; one row
            // per line keeps the report usable with `wc -l`, `head` and `grep`.
            Cell::Text(t) => csv_field(&one_line(t.as_deref().unwrap_or(""))),
            Cell::Number(v, d) => v.map_or(String::new(), |v| format!("{v:.d$}")),
            Cell::Count(n) => n.map_or(String::new(), |n| n.to_string()),
            Cell::Code(c) => c.map_or(String::new(), |c| {
                c.map(|v| format!("{}", v.round())).join(" ")
            }),
        }
    }

    fn json(&self) -> serde_json::Value {
        match self {
            Cell::Text(t) => t.clone().into(),
            Cell::Number(v, _) => (*v).into(),
            Cell::Count(n) => (*n).into(),
            Cell::Code(c) => c.map(|c| c.to_vec()).into(),
        }
    }
}

/// One row of the report: a cell per chosen column.
struct Row {
    cells: Vec<Cell>,
    error: Option<String>,
}

/// The rows of one input: one per variant for a GLDF container (its file
/// is `container!entry`), else one.
fn rows(job: &inputs::Job, columns: &[Column]) -> Vec<Row> {
    let started = std::time::Instant::now();
    let rows = if job.problem.is_some() || !super::is_gldf(&job.path) {
        vec![row(
            job.path.display().to_string(),
            job.read(),
            None,
            columns,
        )]
    } else {
        match super::read_gldf(&job.path) {
            Ok(g) => g
                .variants
                .iter()
                .map(|v| match gonio::rating::declared::read_variant(&g, &v.id) {
                    Ok(vp) => row(vp.name, Ok(vp.photometry), Some(v.id.clone()), columns),
                    Err(e) => row(
                        job.path.display().to_string(),
                        Err(e),
                        Some(v.id.clone()),
                        columns,
                    ),
                })
                .collect(),
            Err(e) => vec![row(job.path.display().to_string(), Err(e), None, columns)],
        }
    };
    if super::verbose() {
        eprintln!(
            "note: {}: {} row(s) in {:.3} ms",
            job.path.display(),
            rows.len(),
            started.elapsed().as_secs_f64() * 1e3
        );
    }
    rows
}

/// The row of one photometry (or of its refusal): only what the chosen
/// columns need is computed (the ratings build a sampler; the table figures
/// do not).
fn row(
    file: String,
    read: gonio::Result<gonio::Photometry>,
    variant: Option<String>,
    columns: &[Column],
) -> Row {
    use Column as C;
    let wants = |set: &[Column]| columns.iter().any(|c| set.contains(c));
    let p = match read {
        Ok(p) => p,
        Err(e) => {
            let error = e.to_string();
            let cells = columns
                .iter()
                .map(|c| match c {
                    C::File => Cell::Text(Some(file.clone())),
                    C::Error => Cell::Text(Some(error.clone())),
                    C::Variant => Cell::Text(variant.clone()),
                    C::Warnings => Cell::Count(None),
                    C::CieFluxCode => Cell::Code(None),
                    C::Format | C::Luminaire | C::Bug | C::RoadClass => Cell::Text(None),
                    _ => Cell::Number(None, 0),
                })
                .collect();
            return Row {
                cells,
                error: Some(error),
            };
        }
    };
    let figures = wants(&[
        C::TotalLumens,
        C::MaxCandela,
        C::BeamAngle,
        C::Lor,
        C::FieldAngle,
        C::LorPercent,
        C::LampLumens,
        C::InputWatts,
        C::Efficacy,
        C::CieFluxCode,
    ])
    .then(|| gonio::summary::Figures::of(&p));
    let f = |get: fn(&gonio::summary::Figures) -> Option<f64>| figures.as_ref().and_then(get);
    let ugr = wants(&[C::UgrCrosswise, C::UgrEndwise])
        .then(|| gonio::rating::ugr::ugr_4h8h(&p).ok())
        .flatten();
    let sampler = wants(&[C::Bug, C::RoadClass]).then(|| gonio::Sampler::new(&p));
    let bug = match (&sampler, wants(&[C::Bug])) {
        (Some(s), true) => {
            gonio::rating::bug::bug_rating_of(s, &gonio::rating::bug::BugOptions::default())
                .ok()
                .map(|b| b.label())
        }
        _ => None,
    };
    let road = match (&sampler, wants(&[C::RoadClass])) {
        (Some(s), true) => gonio::summary::applicable_roadway_class(&p, s),
        _ => None,
    };
    let cells = columns
        .iter()
        .map(|c| match c {
            C::File => Cell::Text(Some(file.clone())),
            C::Format => Cell::Text(Some(p.format().name().to_owned())),
            C::Luminaire => Cell::Text(p.title()),
            C::TotalLumens => Cell::Number(f(|f| Some(f.total_lumens)), 3),
            C::MaxCandela => Cell::Number(f(|f| Some(f.max_candela)), 3),
            C::BeamAngle => Cell::Number(f(|f| f.beam_angle_deg), 3),
            C::Lor => Cell::Number(f(|f| f.lor), 4),
            C::Warnings => Cell::Count(Some(gonio::summary::warnings_of(&p).len())),
            C::Error => Cell::Text(None),
            C::Variant => Cell::Text(variant.clone()),
            C::FieldAngle => Cell::Number(f(|f| f.field_angle_deg), 3),
            C::LorPercent => Cell::Number(f(|f| f.lor.map(|l| 100.0 * l)), 1),
            C::LampLumens => Cell::Number(f(|f| f.lamp_lumens), 3),
            C::InputWatts => Cell::Number(f(|f| Some(f.input_watts).filter(|&w| w > 0.0)), 3),
            C::Efficacy => Cell::Number(f(|f| f.efficacy_lm_per_w), 3),
            C::CieFluxCode => Cell::Code(figures.as_ref().and_then(|f| f.cie_flux_code)),
            C::UgrCrosswise => Cell::Number(ugr.and_then(|u| u.crosswise), 1),
            C::UgrEndwise => Cell::Number(ugr.and_then(|u| u.endwise), 1),
            C::Bug => Cell::Text(bug.clone()),
            C::RoadClass => Cell::Text(road.clone()),
        })
        .collect();
    Row { cells, error: None }
}

/// Line breaks (CR, LF, CRLF) in a text field as single spaces.
fn one_line(s: &str) -> String {
    s.split(['\r', '\n'])
        .filter(|part| !part.is_empty())
        .collect::<Vec<_>>()
        .join(" ")
}

fn write_csv_row(out: &mut impl Write, r: &Row) -> std::io::Result<()> {
    let cells: Vec<String> = r.cells.iter().map(Cell::csv).collect();
    writeln!(out, "{}", cells.join(","))
}

/// A row as one JSON object, keys in column order.
fn write_json_row(out: &mut impl Write, columns: &[Column], r: &Row) -> std::io::Result<()> {
    write!(out, "{{")?;
    for (i, (c, cell)) in columns.iter().zip(&r.cells).enumerate() {
        if i > 0 {
            write!(out, ",")?;
        }
        write!(out, "\"{}\":", c.name())?;
        serde_json::to_writer(&mut *out, &cell.json())?;
    }
    write!(out, "}}")
}

/// A progress bar on a terminal (hidden otherwise). The total is not known
/// up front: folders are searched as the run goes.
fn progress_bar() -> indicatif::ProgressBar {
    let progress = if std::io::stderr().is_terminal() {
        indicatif::ProgressBar::no_length()
    } else {
        indicatif::ProgressBar::hidden()
    };
    progress.set_style(
        indicatif::ProgressStyle::with_template("{spinner} {pos} files {elapsed} ({per_sec})")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_spinner()),
    );
    progress
}

/// The first chunk of jobs, or the error of a run that finds nothing in the
/// folders it was given.
fn first_chunk(walk: &mut inputs::Walk<'_>) -> anyhow::Result<Vec<inputs::Job>> {
    // A chunk shorter than CHUNK ends the walk, so an empty one is all of it.
    let chunk = walk.next_chunk(CHUNK);
    match inputs::nothing_found(!chunk.is_empty(), walk.empty_folders()) {
        Some(e) => Err(e),
        None => Ok(chunk),
    }
}

pub(crate) fn run(args: Args) -> anyhow::Result<ExitCode> {
    let mut walk = inputs::Walk::new(&args.inputs);
    let format = match args.format {
        BatchFormat::Csv => super::OutputFormat::Csv,
        BatchFormat::Json => super::OutputFormat::Json,
        #[cfg(feature = "parquet")]
        BatchFormat::Parquet => {
            if args.columns.is_some() {
                anyhow::bail!(
                    "--columns chooses CSV and JSON columns; the Parquet catalogue has a fixed schema"
                );
            }
            return parquet::run(&args, walk);
        }
    };
    if args.output.is_some() || args.long_table.is_some() {
        anyhow::bail!("-o and --long-table go with --format parquet; CSV and JSON go to stdout");
    }
    let columns: Vec<Column> = match &args.columns {
        Some(Columns(c)) => c.clone(),
        None => COLUMNS[..DEFAULT_COLUMNS].iter().map(|(c, _)| *c).collect(),
    };
    let started = std::time::Instant::now();
    let mut chunk = first_chunk(&mut walk)?;
    let progress = progress_bar();
    let mut out = std::io::BufWriter::new(std::io::stdout().lock());
    match format {
        super::OutputFormat::Csv => {
            let names: Vec<&str> = columns.iter().map(|c| c.name()).collect();
            writeln!(out, "{}", names.join(","))?;
        }
        super::OutputFormat::Json => write!(out, "[")?,
    }
    let mut refused = 0usize;
    let mut first_error = None;
    let mut first = true;
    let mut count = 0usize;
    let mut files = 0usize;
    while !chunk.is_empty() {
        files += chunk.len();
        // Rows are formatted where they are computed, on the pool (the
        // decimals of 16 columns take microseconds a row); only their bytes
        // are written here.
        let rows = inputs::map_largest_first(&chunk, |job| {
            rows(job, &columns)
                .into_iter()
                .map(|r| {
                    let mut text = Vec::new();
                    match format {
                        super::OutputFormat::Csv => write_csv_row(&mut text, &r),
                        super::OutputFormat::Json => write_json_row(&mut text, &columns, &r),
                    }
                    .map(|()| (r.error, text))
                })
                .collect::<Vec<_>>()
        });
        for row in rows.into_iter().flatten() {
            let (error, text) = row?;
            count += 1;
            if let Some(e) = error {
                refused += 1;
                first_error.get_or_insert(e);
            }
            if matches!(format, super::OutputFormat::Json) {
                if !first {
                    write!(out, ",")?;
                }
                writeln!(out)?;
            }
            out.write_all(&text)?;
            first = false;
        }
        out.flush()?;
        progress.inc(chunk.len() as u64);
        chunk = walk.next_chunk(CHUNK);
    }
    if matches!(format, super::OutputFormat::Json) {
        writeln!(out, "\n]")?;
    }
    out.flush()?;
    progress.finish_and_clear();
    inputs::warn_empty(walk.empty_folders());
    if super::verbose() {
        eprintln!(
            "note: {count} rows from {files} inputs in {:.1} ms",
            started.elapsed().as_secs_f64() * 1e3
        );
    }
    if refused > 0 {
        let first = first_error.unwrap_or_default();
        eprintln!("{}", super::refused_line(refused, files, &first));
        return Ok(ExitCode::FAILURE);
    }
    Ok(ExitCode::SUCCESS)
}

/// `--format parquet`: the catalogue table, streamed to `-o FILE`.
#[cfg(feature = "parquet")]
mod parquet {
    use std::path::{Path, PathBuf};
    use std::process::ExitCode;

    use gonio::catalogue::{CatalogueWriter, LongTableWriter, Record};

    use super::{CHUNK, inputs};

    /// A file written under a temporary name beside its destination and
    /// renamed onto it once complete, so a failed run leaves no half file.
    struct Output {
        tmp: PathBuf,
        path: PathBuf,
    }

    impl Output {
        fn create(
            path: &Path,
            what: &str,
        ) -> anyhow::Result<(Output, std::io::BufWriter<std::fs::File>)> {
            crate::cli::check_output_path(path, what, Path::new(""))?;
            let name = path.file_name().unwrap_or_default().to_string_lossy();
            let tmp = path.with_file_name(format!(".{name}.{}.partial", std::process::id()));
            let file = std::fs::File::create(&tmp)
                .map_err(|e| anyhow::anyhow!("{what} {}: {e}", tmp.display()))?;
            Ok((
                Output {
                    tmp,
                    path: path.to_path_buf(),
                },
                std::io::BufWriter::new(file),
            ))
        }

        fn commit(&self, file: std::io::BufWriter<std::fs::File>) -> anyhow::Result<()> {
            let file = file.into_inner().map_err(|e| e.into_error())?;
            file.sync_all()?;
            std::fs::rename(&self.tmp, &self.path)?;
            Ok(())
        }
    }

    impl Drop for Output {
        fn drop(&mut self) {
            // Gone already after a successful rename.
            let _ = std::fs::remove_file(&self.tmp);
        }
    }

    /// Refuses an input that is one of the outputs (`-o` or `--long-table`
    /// naming a file that is also read), which the final rename would replace.
    fn check_not_an_output(
        job: &inputs::Job,
        outputs: &[(&'static str, &Path, crate::cli::FileIdentity)],
    ) -> anyhow::Result<()> {
        if outputs.is_empty() {
            return Ok(());
        }
        let input = crate::cli::file_identity(&job.path);
        if let Some((what, path, _)) = outputs.iter().find(|o| input.as_ref() == Some(&o.2)) {
            anyhow::bail!(
                "{what} {} is the input file {}; write to another path",
                path.display(),
                job.path.display()
            );
        }
        Ok(())
    }

    pub(super) fn run(args: &super::Args, mut walk: inputs::Walk<'_>) -> anyhow::Result<ExitCode> {
        let Some(output) = &args.output else {
            anyhow::bail!("--format parquet writes a file: give it with -o FILE");
        };
        let mut chunk = super::first_chunk(&mut walk)?;
        // Outputs that exist already could be inputs too (checked per file,
        // as the folders are searched).
        let existing: Vec<(&'static str, &Path, crate::cli::FileIdentity)> = [
            ("-o", Some(output.as_path())),
            ("--long-table", args.long_table.as_deref()),
        ]
        .into_iter()
        .filter_map(|(what, path)| {
            let path = path?;
            Some((what, path, crate::cli::file_identity(path)?))
        })
        .collect();
        let (out, file) = Output::create(output, "-o")?;
        let mut writer = CatalogueWriter::new(file)?;
        let mut long = match &args.long_table {
            Some(path) => {
                let (out, file) = Output::create(path, "--long-table")?;
                Some((out, LongTableWriter::new(file)?))
            }
            None => None,
        };
        let options = crate::cli::read_options();
        let progress = super::progress_bar();
        let mut refused = 0usize;
        let mut files = 0usize;
        let mut first_error = None;
        while !chunk.is_empty() {
            files += chunk.len();
            for job in &chunk {
                check_not_an_output(job, &existing)?;
            }
            let rows = inputs::map_largest_first(&chunk, |job| match job.problem {
                Some(_) => match job.read() {
                    Err(e) => (Record::refused(job.path.display().to_string(), &e), None),
                    Ok(p) => (Record::of(job.path.display().to_string(), &p), Some(p)),
                },
                None => Record::read_keeping(&job.path, options),
            });
            for (record, table) in rows {
                if let Some(e) = &record.error {
                    refused += 1;
                    first_error.get_or_insert_with(|| e.clone());
                }
                if let (Some((_, long)), Some(p)) = (long.as_mut(), table.as_ref()) {
                    long.push(&record.path, p)?;
                }
                writer.push(record)?;
            }
            progress.inc(chunk.len() as u64);
            chunk = walk.next_chunk(CHUNK);
        }
        out.commit(writer.finish()?)?;
        if let Some((out, long)) = long {
            out.commit(long.finish()?)?;
        }
        progress.finish_and_clear();
        inputs::warn_empty(walk.empty_folders());
        if refused > 0 {
            let first = first_error.unwrap_or_default();
            eprintln!("{}", crate::cli::refused_line(refused, files, &first));
            return Ok(ExitCode::FAILURE);
        }
        Ok(ExitCode::SUCCESS)
    }
}
