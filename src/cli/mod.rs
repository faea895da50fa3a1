//! Argument definitions and dispatch for the `gonio` binary.
//!
//! One file per subcommand; each parses its arguments, calls the library and
//! writes the result. Nothing here computes photometry.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod batch;
mod bug;
mod compare;
mod convert;
mod cu;
mod export;
mod grid;
mod info;
mod inputs;
mod luminance;
mod map;
mod plot;
#[cfg(feature = "report")]
mod report;
mod road;
mod sample;
mod scene;
mod shape;
mod spectral;
mod synth;
mod table;
mod ugr;
mod units;
mod validate;

/// Goniometric light profiles: read, check, convert, sample, light and plot
/// IES LM-63 and EULUMDAT files.
#[derive(Debug, Parser)]
#[command(name = "gonio", version, about, long_about = None)]
pub(crate) struct Cli {
    /// Refuse input files larger than this many MiB.
    #[arg(long, global = true, default_value_t = 64, value_name = "MIB", help_heading = GLOBAL)]
    max_file_mib: u64,
    /// Let `TILT=<file>` name a file outside the IES file's folder (an
    /// absolute path, `..`, a symbolic link out). Off by default: such a
    /// reference is not read, and a warning says so.
    #[arg(long, global = true, help_heading = GLOBAL)]
    allow_tilt_outside: bool,
    /// Read EULUMDAT Isym 3 files as storing C90 … C270 (C90 first), as
    /// some tools write them, instead of the definition's C270 … C90.
    #[arg(long, global = true, help_heading = GLOBAL)]
    ldt_isym3_c90_first: bool,
    /// Print no `warning:` lines on stderr (errors are still printed).
    #[arg(short = 'q', long, global = true, conflicts_with = "verbose", help_heading = GLOBAL)]
    quiet: bool,
    /// Print `note:` lines on stderr as well: per-file timings and what a
    /// command did (files written, rows made, the format sniffed from stdin).
    #[arg(short = 'v', long, global = true, help_heading = GLOBAL)]
    verbose: bool,
    #[command(subcommand)]
    command: Command,
}

/// The heading under which `--help` lists the options every subcommand takes.
const GLOBAL: &str = "Global options";

/// The options every command reads with (set once from `--max-file-mib`
/// and `--ldt-isym3-c90-first`).
static READ_OPTIONS: std::sync::OnceLock<gonio::format::ReadOptions> = std::sync::OnceLock::new();

/// The read options of the command line.
pub(crate) fn read_options() -> &'static gonio::format::ReadOptions {
    READ_OPTIONS.get_or_init(gonio::format::ReadOptions::default)
}

/// Whether a path names a GLDF container (extension `.gldf`, any case).
pub(crate) fn is_gldf(path: &std::path::Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("gldf"))
}

/// Opens a GLDF container with the default caps.
pub(crate) fn read_gldf(path: &std::path::Path) -> gonio::Result<gonio::format::gldf::Gldf> {
    gonio::format::gldf::read(path)
}

/// Reads a photometric file with the command line's limits, printing its
/// reading warnings (symmetry guesses, a TILT file not read, …) on stderr as
/// `warning: FILE: …` unless `-q`.
pub(crate) fn read(path: impl AsRef<std::path::Path>) -> gonio::Result<gonio::Photometry> {
    let path = path.as_ref();
    let p = read_quiet(path)?;
    if !quiet() {
        for w in p.warnings() {
            eprintln!("warning: {}: {w}", display_name(path));
        }
    }
    Ok(p)
}

/// [`read`] without the stderr warnings, for the commands that report them in
/// their own output (`info`, `validate`, `batch`, `convert --to`, `report`).
/// The path `-` is stdin, its format told from its content.
pub(crate) fn read_quiet(path: impl AsRef<std::path::Path>) -> gonio::Result<gonio::Photometry> {
    let path = path.as_ref();
    if is_stdio(path) {
        return read_stdin(None);
    }
    gonio::format::read_with(path, read_options())
}

/// The name stdin goes by in messages.
pub(crate) const STDIN_NAME: &str = "<stdin>";

/// A path as messages name it: `<stdin>` for `-`.
pub(crate) fn display_name(path: &std::path::Path) -> String {
    if is_stdio(path) {
        STDIN_NAME.to_owned()
    } else {
        path.display().to_string()
    }
}

/// Whether a path argument is `-`: stdin for an input, stdout for an output.
pub(crate) fn is_stdio(path: &std::path::Path) -> bool {
    path.as_os_str() == "-"
}

/// Reads a photometry from stdin, with the same size cap as a file: in
/// `format`, or in the format its content shows (`gonio::format::sniff`).
/// Stdin is read once; a second `-` is refused. A `TILT=<file>` reference is
/// not followed (stdin has no folder to look in), and a warning says so.
pub(crate) fn read_stdin(format: Option<gonio::model::Format>) -> gonio::Result<gonio::Photometry> {
    use std::io::Read as _;
    use std::sync::atomic::{AtomicBool, Ordering};
    static TAKEN: AtomicBool = AtomicBool::new(false);
    let name = std::path::PathBuf::from(STDIN_NAME);
    let io = |source| gonio::Error::Io {
        path: name.clone(),
        source,
    };
    if TAKEN.swap(true, Ordering::SeqCst) {
        return Err(io(std::io::Error::other(
            "stdin (`-`) can be read only once per run",
        )));
    }
    let limit = read_options().max_file_bytes;
    let mut bytes = Vec::new();
    std::io::stdin()
        .lock()
        .take(limit.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > limit {
        return Err(gonio::Error::TooLarge {
            path: name,
            size_bytes: bytes.len() as u64,
            limit_bytes: limit,
        });
    }
    if bytes.iter().all(u8::is_ascii_whitespace) {
        return Err(io(std::io::Error::other(
            "stdin is empty: `-` reads a photometric file piped or redirected into gonio",
        )));
    }
    let sniffed = format.is_none();
    let Some(format) = format.or_else(|| gonio::format::sniff(&bytes)) else {
        return Err(io(std::io::Error::other(
            "cannot tell the format from the content (no TILT= line, not a EULUMDAT \
             header, not TM-33); give it with `convert --from ies|ldt`",
        )));
    };
    if sniffed && verbose() {
        eprintln!("note: {STDIN_NAME}: read as {}", format.name());
    }
    let mut p = gonio::format::parse_with(&bytes, format, read_options())
        .map_err(|e| gonio::Error::Parse(e.with_file(&name)))?;
    if let gonio::model::Header::Ies(h) = p.header() {
        if let gonio::model::Tilt::File {
            name: tilt,
            table: None,
        } = &h.tilt
        {
            let message =
                format!("TILT file {tilt:?} not used: the file came on stdin, which has no folder");
            p.push_warning(gonio::error::Warning::general(
                gonio::error::WarningCode::TiltFileUnused,
                message,
            ));
        }
    }
    Ok(p)
}

/// Writes bytes to stdout in one go (for `-o -` and `convert IN -`).
pub(crate) fn write_stdout(bytes: &[u8]) -> anyhow::Result<()> {
    use std::io::Write as _;
    let mut out = std::io::stdout().lock();
    out.write_all(bytes)?;
    out.flush()?;
    Ok(())
}

#[derive(Debug, Subcommand)]
enum Command {
    /// A data sheet of one file: flux, LOR, beam, zonal lumens (--json for the record).
    Info(info::Args),
    /// Check files; one line per file, non-zero exit if any is refused.
    Validate(validate::Args),
    /// Coefficients of utilization (IES zonal cavity method), RCR 0–10 × ρcc/ρw.
    Cu(cu::Args),
    /// Convert between IES and EULUMDAT (IN OUT, or --to FORMAT --out-dir DIR INPUTS...).
    #[command(long_about = convert::LONG_ABOUT)]
    Convert(convert::Args),
    /// Print the intensity in one direction, in candela.
    Sample(sample::Args),
    /// Write an analytic profile (isotropic, Lambertian, Warn spot) as IES or LDT.
    Synth(synth::Args),
    /// Illuminance on the floor under one luminaire, as CSV or JSON.
    Grid(grid::Args),
    /// Illuminance on the planes of a TOML scene of posed luminaires.
    #[command(long_about = scene::LONG_ABOUT)]
    Scene(scene::Args),
    /// Draw a polar or cartesian goniometric diagram (SVG or PNG) of one file or several overlaid.
    #[command(
        after_help = "Examples:\n  gonio plot fixtures/wallwasher.ldt -o polar.svg\n  gonio plot fixtures/wallwasher.ldt --kind cartesian --planes 0,45,90 -o cartesian.png\n  gonio plot fixtures/downlight.ies fixtures/wallwasher.ldt -o overlay.svg\n  gonio convert fixtures/wallwasher.ldt - --to ies | gonio plot - -o polar.png"
    )]
    Plot(plot::Args),
    /// Compare files: flux, maximum, beam, field, LOR, flux code and intensities, with overlaid diagrams.
    #[command(
        after_help = "Examples:\n  gonio compare fixtures/downlight.ies fixtures/wallwasher.ldt\n  gonio compare a.ies a-converted.ldt --format json\n  gonio compare a.ies b.ldt --kind cartesian -o overlay.png\n  gonio convert fixtures/wallwasher.ldt - --to ies | gonio compare fixtures/wallwasher.ldt -"
    )]
    Compare(compare::Args),
    /// Export an intensity map for renderers (octahedral or equirectangular PFM).
    Map(map::Args),
    /// One summary row per file for whole catalogues, in parallel.
    #[command(long_about = batch::LONG_ABOUT)]
    Batch(batch::Args),
    /// Convert a photometric value between units (lx, fc, nt, fL, …).
    Units(units::Args),
    /// The CIE UGR table (19 rooms × 5 reflectances, crosswise and endwise).
    Ugr(ugr::Args),
    /// The luminance table (C × γ, cd/m²) and its maximum.
    Luminance(luminance::Args),
    /// BUG rating (IES TM-15-11) with zone lumens, per file.
    Bug(bug::Args),
    /// EN 13201-3 road grid of a TOML road: Eav, Emin, U0; Lav, Uo, Ul, TI with an r-table.
    Road(road::Args),
    /// Engine-ready exports: pbrt-v4, equirectangular + CDFs, Unreal texture, full-grid IES.
    Export(export::Args),
    /// UberLight-style shaping (cones, superellipse, barn doors, blockers, cookie) baked into a file.
    Shape(shape::Args),
    /// Luminous efficacy of radiation (blackbody or SPD) and candela → W/sr.
    Spectral(spectral::Args),
    /// A photometric data sheet as PDF or HTML (-o FILE, or --out-dir DIR for many).
    #[cfg(feature = "report")]
    Report(report::Args),
}

/// A value for people: two decimals from 100 up, more below so that about
/// five significant digits show (`1055.55`, `12.3457`, `0.0012346`).
pub(crate) fn readable(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let decimals = (4 - v.abs().log10().floor() as i64).clamp(2, 12) as usize;
    format!("{v:.decimals$}")
}

/// Significant digits of the numbers in the CLI's CSV point output: enough
/// for every digit a measurement or a grid coordinate carries, few enough
/// that the last bits of floating-point arithmetic do not show
/// (`6.750000000000001` is written `6.75`).
pub(crate) const CSV_SIGNIFICANT_DIGITS: usize = 12;

/// A number for CSV: rounded to [`CSV_SIGNIFICANT_DIGITS`], then the shortest
/// text that reads back as that rounded value (`6.75`, `0.3`, `1250`, `-2`);
/// −0 is written `0`.
pub(crate) fn csv_number(v: f64) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    let rounded: f64 = format!("{v:.*e}", CSV_SIGNIFICANT_DIGITS - 1)
        .parse()
        .unwrap_or(v);
    if rounded == 0.0 {
        return "0".into();
    }
    format!("{rounded}")
}

/// Set once from `-q/--quiet`.
static QUIET: std::sync::OnceLock<bool> = std::sync::OnceLock::new();

/// Whether `-q/--quiet` silences the `warning:` lines.
pub(crate) fn quiet() -> bool {
    QUIET.get().copied().unwrap_or(false)
}

/// Set once from `-v/--verbose`.
static VERBOSE: std::sync::OnceLock<bool> = std::sync::OnceLock::new();

/// Whether `-v/--verbose` asks for the `note:` lines.
pub(crate) fn verbose() -> bool {
    VERBOSE.get().copied().unwrap_or(false)
}

/// Runs the parsed command line.
pub(crate) fn run(cli: Cli) -> anyhow::Result<ExitCode> {
    let _ = QUIET.set(cli.quiet);
    let _ = VERBOSE.set(cli.verbose);
    let _ = READ_OPTIONS.set(gonio::format::ReadOptions {
        max_file_bytes: cli.max_file_mib.saturating_mul(1024 * 1024),
        allow_tilt_outside: cli.allow_tilt_outside,
        isym3_c90_first: cli.ldt_isym3_c90_first,
        ..gonio::format::ReadOptions::default()
    });
    match cli.command {
        Command::Info(a) => info::run(a),
        Command::Validate(a) => validate::run(a),
        Command::Cu(a) => cu::run(a),
        Command::Convert(a) => convert::run(a),
        Command::Sample(a) => sample::run(a),
        Command::Synth(a) => synth::run(a),
        Command::Grid(a) => grid::run(a),
        Command::Scene(a) => scene::run(a),
        Command::Plot(a) => plot::run(a),
        Command::Compare(a) => compare::run(a),
        Command::Map(a) => map::run(a),
        Command::Batch(a) => batch::run(a),
        Command::Units(a) => units::run(a),
        Command::Ugr(a) => ugr::run(a),
        Command::Luminance(a) => luminance::run(a),
        Command::Bug(a) => bug::run(a),
        Command::Road(a) => road::run(a),
        Command::Export(a) => export::run(a),
        Command::Shape(a) => shape::run(a),
        Command::Spectral(a) => spectral::run(a),
        #[cfg(feature = "report")]
        Command::Report(a) => report::run(a),
    }
}

/// The error and its causes on one line, skipping a cause whose text the
/// message before it already ends with (library errors include their cause).
pub(crate) fn one_line(e: &anyhow::Error) -> String {
    let mut line = String::new();
    for cause in e.chain() {
        let text = cause.to_string().replace(['\n', '\r'], " ");
        if line.ends_with(&text) {
            continue;
        }
        if !line.is_empty() {
            line.push_str(": ");
        }
        line.push_str(&text);
    }
    line
}

/// Whether an error is a closed stdout (e.g. piped into `head`), which is not
/// a failure.
pub(crate) fn is_broken_pipe(e: &anyhow::Error) -> bool {
    let pipe = std::io::ErrorKind::BrokenPipe;
    e.chain().any(|c| {
        c.downcast_ref::<std::io::Error>()
            .is_some_and(|io| io.kind() == pipe)
            || c.downcast_ref::<serde_json::Error>()
                .is_some_and(|j| j.io_error_kind() == Some(pipe))
    })
}

/// Checks an output file's path before anything is computed or written: its
/// folder exists, it is not itself a folder, and it is not the input file
/// (which writing would destroy), so that a run never fails on its last
/// output after printing the others. Temporary files that a killed earlier
/// run left in that folder are removed on the way (best effort).
pub(crate) fn check_output_path(
    path: &std::path::Path,
    what: &str,
    input: &std::path::Path,
) -> anyhow::Result<()> {
    if is_stdio(path) {
        anyhow::bail!("{what} -: this command cannot write to stdout; name a file");
    }
    let folder = match path.parent() {
        Some(f) if !f.as_os_str().is_empty() => f,
        _ => std::path::Path::new("."),
    };
    if !folder.is_dir() {
        anyhow::bail!(
            "{what} {}: folder {} does not exist",
            path.display(),
            folder.display()
        );
    }
    if path.is_dir() || path.as_os_str().to_string_lossy().ends_with(['/', '\\']) {
        anyhow::bail!(
            "{what} {}: is a folder; {what} names a file (a folder of outputs is --out-dir DIR)",
            path.display()
        );
    }
    if let (Some(a), Some(b)) = (file_identity(input), file_identity(path)) {
        if a == b {
            anyhow::bail!(
                "{what} {} is the input file itself; write to another path",
                path.display()
            );
        }
    }
    let _ = gonio::format::remove_stale_temporaries(folder);
    Ok(())
}

/// Checks an `--out-dir` argument: a folder, or a path where one can be
/// made; an existing file there is refused, as `-` (stdout is one stream,
/// not a folder).
pub(crate) fn check_out_dir(dir: &std::path::Path) -> anyhow::Result<()> {
    if is_stdio(dir) {
        anyhow::bail!("--out-dir -: --out-dir names a folder; stdout is not one");
    }
    if dir.exists() && !dir.is_dir() {
        anyhow::bail!(
            "--out-dir {}: is a file; --out-dir names a folder (a single output is -o FILE)",
            dir.display()
        );
    }
    Ok(())
}

/// What tells files apart ([`file_identity`]): device and inode on Unix.
#[cfg(unix)]
pub(crate) type FileIdentity = (u64, u64);

/// What tells files apart ([`file_identity`]): the canonical path.
#[cfg(not(unix))]
pub(crate) type FileIdentity = std::path::PathBuf;

/// Which file a path is, following links: device and inode on Unix, the
/// canonical path elsewhere. `None` when nothing is there.
#[cfg(unix)]
pub(crate) fn file_identity(path: &std::path::Path) -> Option<FileIdentity> {
    use std::os::unix::fs::MetadataExt as _;
    std::fs::metadata(path).ok().map(|m| (m.dev(), m.ino()))
}

/// Which file a path is: its canonical path. `None` when nothing is there.
#[cfg(not(unix))]
pub(crate) fn file_identity(path: &std::path::Path) -> Option<FileIdentity> {
    std::fs::canonicalize(path).ok()
}

/// The stderr line closing a many-file command where some files were refused:
/// the count, and the first refusal so that the first line of stderr names a
/// file and a line as every other error does (ARCHITECTURE.md, *Command line*).
pub(crate) fn refused_line(refused: usize, total: usize, first: &str) -> String {
    format!("error: {refused} of {total} files refused, first {first}")
}

/// CSV or JSON on stdout.
#[derive(Debug, Clone, Copy, Default, clap::ValueEnum)]
pub(crate) enum OutputFormat {
    /// Comma-separated values with a header line.
    #[default]
    Csv,
    /// JSON.
    Json,
}

/// Writes a report to stdout: CSV through `csv`, or the report as one JSON
/// line.
pub(crate) fn emit<T: serde::Serialize>(
    format: OutputFormat,
    report: &T,
    csv: impl FnOnce(&mut dyn std::io::Write) -> std::io::Result<()>,
) -> anyhow::Result<()> {
    use std::io::Write as _;
    let mut out = std::io::BufWriter::new(std::io::stdout().lock());
    match format {
        OutputFormat::Csv => csv(&mut out)?,
        OutputFormat::Json => {
            serde_json::to_writer(&mut out, report)?;
            writeln!(out)?;
        }
    }
    out.flush()?;
    Ok(())
}

/// Output of `grid` and `scene`: a summary table for people, or the points.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum PointFormat {
    /// A table per plane: points, Emin, Eavg, Emax, U0, Ud.
    #[default]
    Text,
    /// Comma-separated point values with a header line.
    Csv,
    /// The report (points and statistics) as one JSON line.
    Json,
}

/// One row of the human summary of `grid` and `scene`.
pub(crate) struct PlaneRow<'a> {
    pub(crate) name: &'a str,
    pub(crate) points: usize,
    pub(crate) stats: gonio::illuminance::Stats,
}

/// Writes the summary table of `grid` and `scene`, values in `unit`.
pub(crate) fn write_plane_table(
    out: &mut dyn std::io::Write,
    unit: gonio::units::IlluminanceUnit,
    rows: &[PlaneRow<'_>],
) -> std::io::Result<()> {
    let u = unit_symbol(unit);
    let width = rows
        .iter()
        .map(|r| r.name.chars().count())
        .chain([5])
        .max()
        .unwrap_or(5);
    writeln!(
        out,
        "{:<width$}  {:>7}  {:>10}  {:>10}  {:>10}  {:>6}  {:>6}",
        "plane",
        "points",
        format!("Emin {u}"),
        format!("Eavg {u}"),
        format!("Emax {u}"),
        "U0",
        "Ud"
    )?;
    for r in rows {
        writeln!(
            out,
            "{:<width$}  {:>7}  {:>10.1}  {:>10.1}  {:>10.1}  {:>6.3}  {:>6.3}",
            r.name,
            r.points,
            r.stats.min,
            r.stats.avg,
            r.stats.max,
            r.stats.uniformity_u0,
            r.stats.uniformity_ud
        )?;
    }
    Ok(())
}

/// Writes the output of `grid`/`scene`: with `-o FILE` the points go to the
/// file (JSON for `--format json` or a `.json` name, else CSV) and the table
/// to stdout; without, `--format` chooses what stdout gets.
pub(crate) fn emit_points<T: serde::Serialize>(
    format: PointFormat,
    output: Option<&std::path::Path>,
    report: &T,
    csv: impl FnOnce(&mut dyn std::io::Write) -> std::io::Result<()>,
    table: impl FnOnce(&mut dyn std::io::Write) -> std::io::Result<()>,
) -> anyhow::Result<()> {
    use anyhow::Context as _;
    use std::io::Write as _;
    if output.is_some_and(is_stdio) {
        // `-o -`: the points on stdout, as `--format csv|json` gives them.
        let format = match format {
            PointFormat::Json => OutputFormat::Json,
            PointFormat::Csv | PointFormat::Text => OutputFormat::Csv,
        };
        return emit(format, report, csv);
    }
    if let Some(path) = output {
        let json = format == PointFormat::Json
            || path
                .extension()
                .and_then(|e| e.to_str())
                .is_some_and(|e| e.eq_ignore_ascii_case("json"));
        let mut bytes = Vec::new();
        if json {
            serde_json::to_writer(&mut bytes, report)?;
            bytes.push(b'\n');
        } else {
            csv(&mut bytes)?;
        }
        gonio::format::write_atomic(path, &bytes)
            .with_context(|| format!("writing {}", path.display()))?;
        let mut out = std::io::BufWriter::new(std::io::stdout().lock());
        table(&mut out)?;
        out.flush()?;
        return Ok(());
    }
    match format {
        PointFormat::Csv => emit(OutputFormat::Csv, report, csv),
        PointFormat::Json => emit(OutputFormat::Json, report, csv),
        PointFormat::Text => {
            let mut out = std::io::BufWriter::new(std::io::stdout().lock());
            table(&mut out)?;
            out.flush()?;
            Ok(())
        }
    }
}

/// Colour theme of plots.
#[derive(Debug, Clone, Copy, Default, clap::ValueEnum)]
pub(crate) enum ThemeArg {
    /// Dark lines on white.
    #[default]
    Light,
    /// Light lines on a dark background.
    Dark,
}

/// Size and theme of plots, shared by `plot`, `grid --plot` and `scene --out-dir`.
#[derive(Debug, Clone, clap::Args)]
pub(crate) struct PlotLook {
    /// Image size in pixels, `W,H` (e.g. `640,480`). By default 1000,1000,
    /// with isolux maps then trimmed to the shape of their plane.
    #[arg(long, value_name = "W,H", value_parser = parse_size)]
    size: Option<(u32, u32)>,
    /// Colour theme.
    #[arg(long, value_enum, default_value_t)]
    theme: ThemeArg,
}

impl PlotLook {
    /// The plot options these arguments ask for.
    pub(crate) fn options(&self) -> anyhow::Result<gonio::plot::PlotOptions> {
        let theme = match self.theme {
            ThemeArg::Light => gonio::plot::Theme::Light,
            ThemeArg::Dark => gonio::plot::Theme::Dark,
        };
        let (w, h) = self.size.unwrap_or((1000, 1000));
        let options = gonio::plot::PlotOptions::new(w, h).with_theme(theme);
        options.validate()?;
        Ok(options)
    }

    /// The options for `map`: as asked with `--size`, otherwise the default
    /// canvas trimmed to the map's shape.
    pub(crate) fn isolux_options(
        &self,
        map: &gonio::plot::IsoluxMap,
        options: gonio::plot::PlotOptions,
    ) -> gonio::plot::PlotOptions {
        if self.size.is_some() {
            options
        } else {
            map.fitted(options)
        }
    }
}

/// Contour levels of isolux maps, shared by `grid --plot` and `scene --out-dir`.
#[derive(Debug, Clone, clap::Args)]
pub(crate) struct IsoluxLevels {
    /// Contour levels of the isolux map, in its unit (e.g. `50,100,200,500`).
    /// By default nice values across the range, 1-2-5 per decade when it
    /// spans two decades or more.
    #[arg(long, value_delimiter = ',', value_name = "E,...", value_parser = parse_level)]
    levels: Option<Vec<f64>>,
}

impl IsoluxLevels {
    /// `map` with the levels asked for, if any.
    pub(crate) fn apply(&self, mut map: gonio::plot::IsoluxMap) -> gonio::plot::IsoluxMap {
        if let Some(levels) = &self.levels {
            map.levels = Some(levels.clone());
        }
        map
    }
}

/// Reads one `--levels` value: a finite, non-negative number.
fn parse_level(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && v >= 0.0 => Ok(v),
        _ => Err(format!(
            "expected a non-negative illuminance, found {text:?}"
        )),
    }
}

/// Reads `--size W,H`. (clap's `value_delimiter` with `num_args = 2` wanted
/// two separate arguments and refused the documented `640,480`.)
fn parse_size(text: &str) -> Result<(u32, u32), String> {
    let bad = || format!("expected W,H in pixels (e.g. 640,480), found {text:?}");
    let (w, h) = text.split_once([',', 'x']).ok_or_else(bad)?;
    let w = w.trim().parse().map_err(|_| bad())?;
    let h = h.trim().parse().map_err(|_| bad())?;
    Ok((w, h))
}

/// The symbol of an illuminance unit on plots.
pub(crate) fn unit_symbol(unit: gonio::units::IlluminanceUnit) -> &'static str {
    match unit {
        gonio::units::IlluminanceUnit::Lux => "lx",
        gonio::units::IlluminanceUnit::Footcandle => "fc",
    }
}
