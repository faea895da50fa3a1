//! `gonio report FILE -o sheet.pdf|sheet.html [--paper a4|letter]` and
//! `gonio report --out-dir DIR [--format pdf|html] FILES…`: photometric data
//! sheets, one per file, many files in parallel.

use std::collections::HashSet;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context as _, bail};
use gonio::report::{Paper, Report, ReportFormat, ReportOptions};
use rayon::prelude::*;

use super::inputs;

/// Paper size.
#[derive(Debug, Clone, Copy, Default, clap::ValueEnum)]
pub(crate) enum PaperArg {
    /// ISO A4 (210 × 297 mm).
    #[default]
    A4,
    /// US Letter (8.5 × 11 in).
    Letter,
}

/// Document format of `--out-dir` reports.
#[derive(Debug, Clone, Copy, Default, clap::ValueEnum)]
pub(crate) enum FormatArg {
    /// PDF.
    #[default]
    Pdf,
    /// One self-contained HTML file.
    Html,
}

/// Arguments of `gonio report`.
#[derive(Debug, clap::Args)]
#[command(
    after_help = "Examples:\n  gonio report fixtures/wallwasher.ldt -o wallwasher.pdf\n  gonio report fixtures/downlight.ies -o downlight.html --paper letter\n  gonio report --out-dir sheets/ --format html catalogue/"
)]
pub(crate) struct Args {
    /// Photometric files (.ies, .ldt); with --out-dir also folders.
    #[arg(required = true)]
    inputs: Vec<PathBuf>,
    /// The report of one file: .pdf or .html.
    #[arg(short, long, conflicts_with = "out_dir")]
    output: Option<PathBuf>,
    /// Write one report per input file into this folder.
    #[arg(long, value_name = "DIR")]
    out_dir: Option<PathBuf>,
    /// Document format with --out-dir.
    #[arg(long, value_enum, default_value_t, requires = "out_dir")]
    format: FormatArg,
    /// Paper size.
    #[arg(long, value_enum, default_value_t)]
    paper: PaperArg,
}

fn options(args: &Args) -> ReportOptions {
    ReportOptions {
        paper: match args.paper {
            PaperArg::A4 => Paper::A4,
            PaperArg::Letter => Paper::Letter,
        },
    }
}

fn label(path: &Path) -> String {
    path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    )
}

pub(crate) fn run(args: Args) -> anyhow::Result<ExitCode> {
    let options = options(&args);
    match (&args.output, &args.out_dir) {
        (Some(output), None) => {
            let [input] = args.inputs.as_slice() else {
                bail!("-o writes the report of one file; use --out-dir DIR for several");
            };
            super::check_output_path(output, "-o", input)?;
            ReportFormat::from_path(output)?;
            let p = super::read(input)?;
            Report::of(&p, &label(input))?
                .write(output, &options)
                .with_context(|| format!("writing {}", output.display()))?;
            Ok(ExitCode::SUCCESS)
        }
        (None, Some(dir)) => {
            super::check_out_dir(dir)?;
            many(&args, dir, &options)
        }
        _ => bail!("give -o FILE.pdf|FILE.html for one file or --out-dir DIR for several"),
    }
}

/// The output of each job: the relative path with the new extension, made
/// unique with `-2`, `-3`… when two inputs would share it.
fn plan(jobs: &[inputs::Job], dir: &Path, ext: &str) -> Vec<PathBuf> {
    let mut taken = HashSet::new();
    jobs.iter()
        .map(|job| {
            let first = dir.join(job.relative.with_extension(ext));
            let stem = job
                .relative
                .file_stem()
                .unwrap_or_default()
                .to_string_lossy()
                .into_owned();
            let mut out = first;
            let mut n = 1;
            while !taken.insert(out.clone()) {
                n += 1;
                out = dir.join(job.relative.with_file_name(format!("{stem}-{n}.{ext}")));
            }
            out
        })
        .collect()
}

fn one(job: &inputs::Job, output: &Path, options: &ReportOptions) -> Result<(), String> {
    let p = job.read().map_err(|e| e.to_string())?;
    if let Some(parent) = output.parent() {
        std::fs::create_dir_all(parent).map_err(|e| format!("{}: {e}", parent.display()))?;
    }
    Report::of(&p, &label(&job.path))
        .and_then(|r| r.write(output, options))
        .map_err(|e| format!("{}: {e}", job.path.display()))
}

fn many(args: &Args, dir: &Path, options: &ReportOptions) -> anyhow::Result<ExitCode> {
    let jobs = inputs::collect(&args.inputs);
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let _ = gonio::format::remove_stale_temporaries(dir);
    let ext = match args.format {
        FormatArg::Pdf => ReportFormat::Pdf,
        FormatArg::Html => ReportFormat::Html,
    }
    .extension();
    let outputs = plan(&jobs, dir, ext);
    let results: Vec<Result<(), String>> = jobs
        .par_iter()
        .zip(&outputs)
        .map(|(job, out)| one(job, out, options))
        .collect();
    let mut stdout = std::io::BufWriter::new(std::io::stdout().lock());
    let mut refused = 0usize;
    let mut first = None;
    for ((job, out), result) in jobs.iter().zip(&outputs).zip(results) {
        match result {
            Ok(()) => writeln!(stdout, "ok {} -> {}", job.path.display(), out.display())?,
            Err(message) => {
                refused += 1;
                writeln!(stdout, "refused {message}")?;
                first.get_or_insert(message);
            }
        }
    }
    stdout.flush()?;
    if refused > 0 {
        let first = first.unwrap_or_default();
        eprintln!("{}", super::refused_line(refused, jobs.len(), &first));
        return Ok(ExitCode::FAILURE);
    }
    Ok(ExitCode::SUCCESS)
}
