//! `gonio convert IN OUT` and `gonio convert --to ies|ldt -o DIR INPUTS...`.

use std::collections::HashSet;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context as _, bail};
use rayon::prelude::*;

use gonio::format::WriteOptions;
use gonio::model::{Format, IesVersion};

use super::inputs;

/// The IES edition to write.
#[derive(Debug, Clone, Copy, clap::ValueEnum)]
pub(crate) enum IesEdition {
    /// IES:LM-63-2019 (the default).
    #[value(name = "2019")]
    Lm2019,
    /// IESNA:LM-63-2002.
    #[value(name = "2002")]
    Lm2002,
}

/// A target format.
#[derive(Debug, Clone, Copy, clap::ValueEnum)]
pub(crate) enum Target {
    /// IES LM-63.
    Ies,
    /// EULUMDAT.
    Ldt,
    /// IES TM-33-23 XML.
    Tm33,
}

/// `gonio convert --help`: the two forms.
pub(crate) const LONG_ABOUT: &str = "Convert between IES LM-63, EULUMDAT and TM-33.

One file: `gonio convert IN OUT` (or `IN -o OUT`) writes the format OUT's \
extension names (.ies, .ldt, .tm33/.xml); .ies is LM-63-2019 unless \
--ies-version 2002. IN `-` reads stdin (its format told from the content, or \
--from); OUT `-` writes stdout and needs --to.

Many files: `gonio convert --to ies|ldt|tm33 --out-dir DIR INPUTS...` converts \
files and folders (searched recursively) in parallel, keeping the folder \
layout under DIR; it never writes onto an input, and two inputs that would \
share an output get -2, -3, … (a note says so). -v prints a line per file.

What a conversion changed (a type B table resampled, a TILT block dropped) is \
a `warning:` line on stderr; -q silences them.

Examples:
  gonio convert fixtures/wallwasher.ldt wallwasher.ies
  gonio convert --to ldt --out-dir converted/ catalogue/
  cat lamp.ies | gonio convert - lamp.ldt
  gonio convert fixtures/downlight.ies - --to ldt | head";

/// Arguments of `gonio convert`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {
    /// `IN OUT` (format from OUT's extension; `-` is stdin / stdout), or
    /// with `--out-dir`, any number of files and folders.
    #[arg(required = true)]
    paths: Vec<PathBuf>,
    /// The format to write: needed with `--out-dir` and for OUT `-`.
    #[arg(long, value_enum)]
    to: Option<Target>,
    /// The format of the input, instead of telling it from the extension or,
    /// for stdin, from the content.
    #[arg(long, value_enum)]
    from: Option<Target>,
    /// The output file (instead of the second path).
    #[arg(
        short = 'o',
        long = "output",
        value_name = "FILE",
        conflicts_with = "out_dir"
    )]
    output: Option<PathBuf>,
    /// Output folder for many inputs (needs `--to`).
    #[arg(long = "out-dir", value_name = "DIR")]
    out_dir: Option<PathBuf>,
    /// IES edition to write.
    #[arg(long, value_enum, default_value = "2019")]
    ies_version: IesEdition,
    /// The variant to extract when IN is a GLDF container (`gonio info`
    /// lists them).
    #[arg(long)]
    variant: Option<String>,
}

fn format_of(t: Target) -> Format {
    match t {
        Target::Ies => Format::Ies,
        Target::Ldt => Format::Ldt,
        Target::Tm33 => Format::Tm33,
    }
}

pub(crate) fn run(args: Args) -> anyhow::Result<ExitCode> {
    let options = WriteOptions {
        ies_version: match args.ies_version {
            IesEdition::Lm2019 => IesVersion::Lm63_2019,
            IesEdition::Lm2002 => IesVersion::Lm63_2002,
        },
    };
    if let Some(dir) = &args.out_dir {
        let Some(target) = args.to else {
            bail!("--out-dir DIR needs --to ies|ldt|tm33");
        };
        super::check_out_dir(dir)?;
        return many(&args.paths, format_of(target), dir, &options);
    }
    let (input, output, what) = match (args.paths.as_slice(), &args.output) {
        ([input, output], None) => (input, output, "OUT"),
        ([input], Some(output)) => (input, output, "-o"),
        ([_, _, ..], Some(_)) => bail!(
            "-o names one output file; to convert several inputs into a folder use --to FORMAT --out-dir DIR"
        ),
        _ => bail!("convert takes IN OUT (or IN -o OUT), or --to FORMAT --out-dir DIR INPUTS..."),
    };
    let p = if super::is_gldf(input) {
        read_variant(input, args.variant.as_deref())?
    } else {
        if args.variant.is_some() {
            bail!(
                "--variant is for GLDF containers (.gldf); {} is not one",
                input.display()
            );
        }
        match (super::is_stdio(input), args.from) {
            (true, from) => super::read_stdin(from.map(format_of))?,
            (false, Some(from)) => gonio::format::read_with(
                input,
                &gonio::format::ReadOptions {
                    format: Some(format_of(from)),
                    ..*super::read_options()
                },
            )?,
            (false, None) => super::read_quiet(input)?,
        }
    };
    let name = if super::is_stdio(input) {
        super::STDIN_NAME.to_owned()
    } else {
        input.display().to_string()
    };
    let converted = if super::is_stdio(output) {
        let Some(target) = args.to else {
            bail!("OUT - writes to stdout: give the format with --to ies|ldt|tm33");
        };
        let (bytes, converted) = gonio::format::to_bytes(&p, format_of(target), &options)
            .with_context(|| format!("converting {name}"))?;
        super::write_stdout(&bytes)?;
        converted
    } else {
        super::check_output_path(output, what, input)?;
        let by_extension = output
            .extension()
            .and_then(|e| e.to_str())
            .and_then(Format::from_extension);
        if let (Some(to), Some(ext)) = (args.to, by_extension) {
            if format_of(to) != ext {
                bail!(
                    "--to {} and OUT {} name different formats",
                    format_of(to).name(),
                    output.display()
                );
            }
        }
        gonio::write(output, &p, &options).with_context(|| format!("converting {name}"))?
    };
    // Shown by default (the README promises them); -q silences.
    if !super::quiet() {
        for w in converted.warnings() {
            eprintln!("warning: {name}: {w}");
        }
    }
    if super::verbose() && !super::is_stdio(output) {
        eprintln!("note: wrote {}", output.display());
    }
    Ok(ExitCode::SUCCESS)
}

/// The photometry of one variant of a GLDF container; without `--variant`,
/// the only variant, or an error that lists them.
fn read_variant(input: &Path, variant: Option<&str>) -> anyhow::Result<gonio::Photometry> {
    let g = super::read_gldf(input)?;
    let id = match (variant, g.variants.as_slice()) {
        (Some(id), _) => id.to_owned(),
        (None, [only]) => only.id.clone(),
        (None, all) => {
            let ids: Vec<&str> = all.iter().map(|v| v.id.as_str()).collect();
            bail!(
                "{}: {} variants; choose one with --variant ({})",
                input.display(),
                ids.len(),
                ids.join(", ")
            );
        }
    };
    Ok(gonio::rating::declared::read_variant(&g, &id)?.photometry)
}

/// What one input of `--to` becomes.
struct Plan {
    job: inputs::Job,
    /// Where it is written, or why it is not (its output would be an input).
    output: Result<PathBuf, String>,
}

use super::file_identity as identity;

/// The canonical form of a path that may not exist yet: its deepest existing
/// ancestor canonicalized, the rest appended, in lower case so that outputs
/// which a case-insensitive filesystem would merge are compared as one.
fn output_key(path: &Path) -> String {
    let mut rest = Vec::new();
    let mut base = path;
    let canonical = loop {
        if let Ok(c) = std::fs::canonicalize(base) {
            break c;
        }
        match (base.parent(), base.file_name()) {
            (Some(parent), Some(name)) => {
                rest.push(name.to_os_string());
                base = parent;
            }
            _ => break base.to_path_buf(),
        }
    };
    let mut full = canonical;
    full.extend(rest.iter().rev());
    full.to_string_lossy().to_lowercase()
}

/// Output paths for every input, planned before anything is written: no
/// output is ever an input (that input is refused instead: converting it
/// would overwrite a file still to be read), and no two outputs are one file
/// even on a case-insensitive filesystem (the later one gets `-2`, `-3`, …
/// and a note on stderr says so).
fn plan(jobs: Vec<inputs::Job>, format: Format, dir: &Path) -> Vec<Plan> {
    let inputs: std::collections::HashMap<_, PathBuf> = jobs
        .iter()
        .filter_map(|job| Some((identity(&job.path)?, job.path.clone())))
        .collect();
    let input_at = |path: &Path| inputs.get(&identity(path)?).cloned();
    let mut taken: std::collections::HashMap<String, PathBuf> = std::collections::HashMap::new();
    let ext = format.name();
    jobs.into_iter()
        .map(|job| {
            if job.problem.is_some() {
                // A folder that could not be searched: its error is the row.
                let output = Err(job.read().err().map_or_else(String::new, |e| e.to_string()));
                return Plan { job, output };
            }
            let first = dir.join(job.relative.with_extension(ext));
            if let Some(input) = input_at(&first) {
                let output = Err(format!(
                    "{}: its output {} is the input file {}; not overwritten \
                     (choose another --out-dir folder)",
                    job.path.display(),
                    first.display(),
                    input.display()
                ));
                return Plan { job, output };
            }
            let stem = job
                .relative
                .file_stem()
                .unwrap_or_default()
                .to_string_lossy()
                .into_owned();
            let mut out = first.clone();
            let mut n = 1;
            while taken.contains_key(&output_key(&out)) || input_at(&out).is_some() {
                n += 1;
                out = dir.join(job.relative.with_file_name(format!("{stem}-{n}.{ext}")));
            }
            if let (true, Some(other)) = (out != first, taken.get(&output_key(&first))) {
                eprintln!(
                    "note: {} and {} would both be written to {}; {} goes to {}",
                    other.display(),
                    job.path.display(),
                    first.display(),
                    job.path.display(),
                    out.display()
                );
            }
            taken.insert(output_key(&out), job.path.clone());
            Plan {
                job,
                output: Ok(out),
            }
        })
        .collect()
}

fn many(
    paths: &[PathBuf],
    format: Format,
    dir: &Path,
    options: &WriteOptions,
) -> anyhow::Result<ExitCode> {
    let verbose = super::verbose();
    let jobs = inputs::collect_some(paths)?;
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let planned = plan(jobs, format, dir);
    // Temporary files of an earlier run that was killed (only where unnamed
    // temporary files are not available can there be any).
    let folders: HashSet<&Path> = planned
        .iter()
        .filter_map(|p| p.output.as_ref().ok()?.parent())
        .collect();
    for folder in folders {
        if folder.is_dir() {
            let _ = gonio::format::remove_stale_temporaries(folder);
        }
    }
    let results: Vec<_> = planned
        .par_iter()
        .map(|plan| {
            let input = &plan.job.path;
            let output = match &plan.output {
                Ok(output) => output,
                Err(refusal) => bail!("{refusal}"),
            };
            if let Some(parent) = output.parent() {
                std::fs::create_dir_all(parent)
                    .map_err(|e| anyhow::anyhow!("{}: {e}", parent.display()))?;
            }
            let p = plan.job.read()?;
            let converted = gonio::write(output, &p, options)
                .with_context(|| format!("converting {}", input.display()))?;
            let warnings: Vec<String> =
                converted.warnings().iter().map(|w| w.to_string()).collect();
            Ok::<_, anyhow::Error>(warnings)
        })
        .collect();
    let quiet = super::quiet();
    let mut stdout = std::io::stdout().lock();
    let mut failed = 0usize;
    let mut first = None;
    // The files' warnings, shown by default as for one file (the README
    // promises them; -q silences), after the refusal line when there is one,
    // so that stderr's first line is the error, as in every command.
    let mut warning_lines = Vec::new();
    for (plan, result) in planned.iter().zip(results) {
        match result {
            Ok(warnings) => {
                if !quiet {
                    for w in &warnings {
                        warning_lines.push(format!("warning: {}: {w}", plan.job.path.display()));
                    }
                }
                if verbose {
                    if let Ok(output) = &plan.output {
                        writeln!(
                            stdout,
                            "ok {} -> {} ({} warnings)",
                            plan.job.path.display(),
                            output.display(),
                            warnings.len()
                        )?;
                    }
                }
            }
            Err(e) => {
                failed += 1;
                let message = super::one_line(&e);
                writeln!(stdout, "refused {message}")?;
                first.get_or_insert(message);
            }
        }
    }
    let total = planned.len();
    if failed > 0 {
        let first = first.unwrap_or_default();
        eprintln!("{}", super::refused_line(failed, total, &first));
    }
    for line in &warning_lines {
        eprintln!("{line}");
    }
    if failed > 0 {
        return Ok(ExitCode::FAILURE);
    }
    if verbose {
        eprintln!("note: converted {total} files into {}", dir.display());
    }
    Ok(ExitCode::SUCCESS)
}
