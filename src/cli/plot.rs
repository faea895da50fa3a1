//! `gonio plot FILE... -o OUT.svg|png|- [--kind polar|cartesian|isocandela] [--planes C…]`.

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::bail;
use gonio::plot::{DiagramSpec, ImageFormat, Overlaid, PlotOptions};
use gonio::sample::Sampler;

use super::PlotLook;

/// The kind of diagram.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum Kind {
    /// The classic polar candela diagram, nadir at the bottom.
    #[default]
    Polar,
    /// Intensity against angle, over the angles the file stores.
    Cartesian,
    /// Isocandela lines on the ground in mounting heights, with the IES
    /// roadway classification lines (street side toward C90); one file only.
    Isocandela,
}

/// The unit of the intensity axis.
#[derive(Debug, Clone, Copy, Default, clap::ValueEnum)]
pub(crate) enum IntensityUnit {
    /// Candela.
    #[default]
    Cd,
    /// Candela per 1000 lamp lumens (per 1000 luminaire lumens for absolute
    /// photometry; the diagram says which).
    Cdklm,
}

/// The encoding of an image written to stdout (`-o -`).
#[derive(Debug, Clone, Copy, Default, clap::ValueEnum)]
pub(crate) enum ImageArg {
    /// SVG, the default.
    #[default]
    Svg,
    /// PNG.
    Png,
}

/// Where a diagram goes and in which encoding.
#[derive(Debug, Clone, clap::Args)]
pub(crate) struct ImageOutput {
    /// The encoding when `-o -` writes the picture to stdout (a file's
    /// encoding comes from its extension).
    #[arg(long, value_enum, default_value_t)]
    pub(crate) image_format: ImageArg,
}

/// Arguments of `gonio plot`.
#[derive(Debug, clap::Args)]
#[command(after_help = "Examples:\n  gonio plot downlight.ies -o polar.svg\n  \
    gonio plot a.ies b.ldt --kind cartesian -o overlay.png\n  \
    gonio plot spot.ldt -o - --image-format png > spot.png")]
pub(crate) struct Args {
    /// Photometric files (.ies or .ldt); several are overlaid, a colour
    /// each. `-` reads one of them from stdin (the format told from the
    /// content).
    #[arg(required = true)]
    files: Vec<PathBuf>,
    /// Output image: .svg or .png, or `-` for stdout (SVG unless
    /// `--image-format png`).
    #[arg(short, long)]
    output: PathBuf,
    /// Kind of diagram.
    #[arg(long, value_enum, default_value_t)]
    kind: Kind,
    /// C planes to draw, each with its opposite (e.g. `0,45,90`); the plane
    /// of the maximum is added when it is none of them.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, default_values_t = [0.0, 90.0])]
    planes: Vec<f64>,
    /// Intensity unit.
    #[arg(long, value_enum, default_value_t)]
    units: IntensityUnit,
    #[command(flatten)]
    image: ImageOutput,
    #[command(flatten)]
    look: PlotLook,
}

/// Whether `path` is `-`, standard output.
pub(crate) fn is_stdout(path: &Path) -> bool {
    path.as_os_str() == "-"
}

/// The encoding for `path`: its extension, or `image` for `-`. Checked
/// before any work, against every input.
pub(crate) fn output_format(
    path: &Path,
    image: &ImageOutput,
    inputs: &[PathBuf],
) -> anyhow::Result<ImageFormat> {
    if is_stdout(path) {
        return Ok(match image.image_format {
            ImageArg::Svg => ImageFormat::Svg,
            ImageArg::Png => ImageFormat::Png,
        });
    }
    for input in inputs {
        super::check_output_path(path, "-o", input)?;
    }
    Ok(ImageFormat::from_path(path)?)
}

/// Renders through `render` and writes the bytes to `path` atomically, or to
/// stdout for `-`.
pub(crate) fn write_image(
    path: &Path,
    format: ImageFormat,
    render: impl FnOnce(ImageFormat) -> gonio::Result<Vec<u8>>,
) -> anyhow::Result<()> {
    let bytes = render(format)?;
    if is_stdout(path) {
        let mut out = std::io::stdout().lock();
        out.write_all(&bytes)?;
        out.flush()?;
    } else {
        gonio::format::write_atomic(path, &bytes)?;
    }
    Ok(())
}

/// The legend name of an input: its file name, `<stdin>` for `-`.
pub(crate) fn name_of(path: &Path) -> String {
    if super::is_stdio(path) {
        return super::STDIN_NAME.to_owned();
    }
    path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    )
}

/// The files of an overlay, read: each photometry, its sampler and its
/// legend name ([`name_of`]), in the order given.
pub(crate) struct Loaded {
    pub(crate) photometries: Vec<gonio::Photometry>,
    pub(crate) samplers: Vec<Sampler>,
    pub(crate) names: Vec<String>,
}

impl Loaded {
    /// Reads `files`; the first refusal is the error.
    pub(crate) fn read(files: &[PathBuf]) -> gonio::Result<Loaded> {
        let photometries = files
            .iter()
            .map(super::read)
            .collect::<gonio::Result<Vec<_>>>()?;
        Ok(Loaded {
            samplers: photometries.iter().map(Sampler::new).collect(),
            names: files.iter().map(|f| name_of(f)).collect(),
            photometries,
        })
    }

    /// The overlay entries, one per file.
    pub(crate) fn overlaid(&self) -> Vec<Overlaid<'_>> {
        self.photometries
            .iter()
            .zip(&self.samplers)
            .zip(&self.names)
            .map(|((p, s), n)| Overlaid {
                name: n,
                photometry: p,
                sampler: s,
            })
            .collect()
    }
}

/// Refuses a second `-` among `inputs` before anything is read: stdin is
/// one stream, read once.
pub(crate) fn check_one_stdin(inputs: &[PathBuf]) -> anyhow::Result<()> {
    if inputs.iter().filter(|p| super::is_stdio(p)).count() > 1 {
        bail!("`-` (stdin) can be given once: stdin is one stream, read once");
    }
    Ok(())
}

/// Checks `--planes`.
pub(crate) fn check_planes(planes: &[f64]) -> anyhow::Result<()> {
    if let Some(c) = planes.iter().find(|c| !c.is_finite()) {
        bail!("--planes: every C angle must be a finite number of degrees, got {c}");
    }
    Ok(())
}

pub(crate) fn run(args: Args) -> anyhow::Result<ExitCode> {
    check_one_stdin(&args.files)?;
    let format = output_format(&args.output, &args.image, &args.files)?;
    let options: PlotOptions = args.look.options()?;
    check_planes(&args.planes)?;
    if args.files.len() > 1 && args.kind == Kind::Isocandela {
        bail!("--kind isocandela draws one file; give one, or use polar or cartesian");
    }
    let loaded = Loaded::read(&args.files)?;
    let (photometries, samplers) = (&loaded.photometries, &loaded.samplers);
    let per_kilolumen = matches!(args.units, IntensityUnit::Cdklm);
    if let [p] = photometries.as_slice() {
        let sampler = &samplers[0];
        let spec = DiagramSpec {
            planes_deg: args.planes,
            per_kilolumen,
            title: Some(loaded.names[0].clone()),
        };
        return write_image(&args.output, format, |f| match args.kind {
            Kind::Polar => gonio::plot::polar_diagram(p, sampler, &spec).render(f, &options),
            Kind::Cartesian => gonio::plot::cartesian_plot(p, sampler, &spec).render(f, &options),
            Kind::Isocandela => gonio::plot::isocandela_plot(
                p,
                sampler,
                gonio::rating::roadway::DEFAULT_STREET_SIDE_C_DEG,
                &spec,
            )?
            .render(f, &options),
        })
        .map(|()| ExitCode::SUCCESS);
    }
    let files = loaded.overlaid();
    let spec = DiagramSpec {
        planes_deg: args.planes,
        per_kilolumen,
        title: None,
    };
    write_overlay(&args.output, format, args.kind, &files, &spec, &options)?;
    Ok(ExitCode::SUCCESS)
}

/// Draws the overlay of `files` as `kind` (polar unless cartesian) to `path`.
pub(crate) fn write_overlay(
    path: &Path,
    format: ImageFormat,
    kind: Kind,
    files: &[Overlaid<'_>],
    spec: &DiagramSpec,
    options: &PlotOptions,
) -> anyhow::Result<()> {
    write_image(path, format, |f| match kind {
        Kind::Cartesian => gonio::plot::cartesian_overlay(files, spec).render(f, options),
        _ => gonio::plot::polar_overlay(files, spec).render(f, options),
    })
}
