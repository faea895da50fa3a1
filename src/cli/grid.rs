//! `gonio grid FILE --height M --x=MIN:MAX:N --y=MIN:MAX:N`: illuminance on the
//! floor under one luminaire (at (0, 0, height), nadir down, C0 along +x, or
//! posed with `--position`, `--rotation`, `--tilt`).

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context as _, bail};
use glam::DVec3;
use gonio::geometry::Pose;
use gonio::illuminance::{AxisRange, GridReport, Luminaire, Plane};
use gonio::sample::Sampler;
use gonio::units::IlluminanceUnit;

use super::{PlaneRow, PlotLook, PointFormat};

/// Arguments of `gonio grid`.
#[derive(Debug, clap::Args)]
#[command(
    after_help = "Examples:\n  gonio grid fixtures/downlight.ies --height 3 --x=-5:5:11 --y=-5:5:11\n  gonio grid fixtures/downlight.ies --position 1,0,3 --tilt 20 --x=-5:5:21 --y=-5:5:21 --format csv\n  gonio grid fixtures/downlight.ies --height 3 --x=-5:5:11 --y=-5:5:11 -o - | head   # points on stdout\n\nCSV numbers are rounded to 12 significant digits (no float noise: 6.75, not 6.750000000000001); JSON has the exact values."
)]
pub(crate) struct Args {
    /// A photometric file (.ies or .ldt).
    file: PathBuf,
    /// Mounting height above the plane z = 0, metres (shorthand for
    /// `--position 0,0,M`).
    #[arg(
        long,
        allow_hyphen_values = true,
        required_unless_present = "position",
        conflicts_with = "position"
    )]
    height: Option<f64>,
    /// Luminaire position `X,Y,Z`, metres (the plane is z = 0).
    #[arg(long, allow_hyphen_values = true)]
    position: Option<String>,
    /// Rotation of the luminaire about the vertical, degrees,
    /// counter-clockwise from above (as `rotation_deg` in scene files).
    #[arg(long, allow_hyphen_values = true, default_value_t = 0.0)]
    rotation: f64,
    /// Tilt of the luminaire: nadir tipped toward +x before the rotation,
    /// degrees (as `tilt_deg` in scene files).
    #[arg(long, allow_hyphen_values = true, default_value_t = 0.0)]
    tilt: f64,
    /// Points along x: `MIN:MAX:N` (metres, N points, both ends included).
    #[arg(long, allow_hyphen_values = true)]
    x: AxisRange,
    /// Points along y: `MIN:MAX:N`.
    #[arg(long, allow_hyphen_values = true)]
    y: AxisRange,
    /// Unit of the values: `lux` (`lx`) or `fc` (footcandles), any case.
    #[arg(long, default_value = "lux", value_name = "lux|fc")]
    units: IlluminanceUnit,
    /// What stdout gets: a summary table (`text`), or the points as `csv`
    /// or `json`.
    #[arg(long, value_enum, default_value_t)]
    format: PointFormat,
    /// Write the points to this file (CSV, or JSON for a `.json` name or
    /// `--format json`); stdout then gets the summary table.
    #[arg(short = 'o', long = "output")]
    output: Option<PathBuf>,
    /// Also draw an isolux map (.svg or .png).
    #[arg(long)]
    plot: Option<PathBuf>,
    #[command(flatten)]
    look: PlotLook,
    #[command(flatten)]
    levels: super::IsoluxLevels,
}

pub(crate) fn run(args: Args) -> anyhow::Result<ExitCode> {
    let position = match (args.height, &args.position) {
        (Some(h), _) => {
            if !h.is_finite() || h <= 0.0 {
                bail!("--height must be a positive number of metres");
            }
            DVec3::new(0.0, 0.0, h)
        }
        (None, Some(text)) => {
            let v: Vec<f64> = text
                .split(',')
                .map(|t| t.trim().parse::<f64>())
                .collect::<Result<_, _>>()
                .map_err(|e| anyhow::anyhow!("--position {text:?}: {e}"))?;
            let &[x, y, z] = v.as_slice() else {
                bail!("--position takes three numbers X,Y,Z, got {text:?}");
            };
            let p = DVec3::new(x, y, z);
            if !p.is_finite() {
                bail!("--position must be finite");
            }
            p
        }
        (None, None) => bail!("give --height or --position"),
    };
    if !(args.rotation.is_finite() && args.tilt.is_finite()) {
        bail!("--rotation and --tilt must be finite numbers of degrees");
    }
    let options = match &args.plot {
        Some(path) => {
            super::check_output_path(path, "--plot", &args.file)?;
            gonio::plot::ImageFormat::from_path(path)?;
            // An isolux map needs a 2 × 2 grid; refuse before any CSV is written.
            if args.x.n < 2 || args.y.n < 2 {
                bail!(
                    "--plot needs at least 2 points along x and y, got {} × {}",
                    args.x.n,
                    args.y.n
                );
            }
            Some(args.look.options()?)
        }
        None => None,
    };
    // The library speaks of the plane's nu × nv; say which flags those are.
    let plane = Plane::horizontal(args.x, args.y, 0.0).context("--x/--y (nu × nv)")?;
    let p = super::read(&args.file)?;
    let tilt = p.tilt_table().cloned();
    let pose = Pose::new(position, args.rotation, args.tilt);
    let luminaire = Luminaire::new(Sampler::new(&p), pose).with_tilt(tilt);
    let luminaires = [luminaire];
    let report = GridReport::evaluate(&luminaires, &plane, args.units);
    // The plot first: a failing plot then never follows a complete report on
    // stdout, and a reader that closes stdout early (`| head`) still gets it.
    if let (Some(path), Some(options)) = (&args.plot, options) {
        let title = p.title().unwrap_or_else(|| {
            args.file
                .file_name()
                .map_or_else(String::new, |n| n.to_string_lossy().into_owned())
        });
        let map = args.levels.apply(gonio::plot::isolux_map(
            format!("{title} at {} m", position.z),
            &plane,
            report.points.iter().map(|pt| pt.value).collect(),
            super::unit_symbol(args.units),
            &[position],
            &report.stats,
        ));
        map.write(path, &args.look.isolux_options(&map, options))?;
    }
    if report.stats.max <= 0.0 && !super::quiet() {
        eprintln!(
            "warning: {}: the plane z = 0 receives no light from the luminaire at ({}, {}, {}) m{}",
            args.file.display(),
            position.x,
            position.y,
            position.z,
            if position.z <= 0.0 {
                " (it is not above the plane)"
            } else {
                ""
            }
        );
    }
    if let Some(path) = args.output.as_deref().filter(|p| !super::is_stdio(p)) {
        super::check_output_path(path, "-o", &args.file)?;
    }
    let rows = [PlaneRow {
        name: "z = 0",
        points: report.points.len(),
        stats: report.stats,
    }];
    super::emit_points(
        args.format,
        args.output.as_deref(),
        &report,
        |out| write_csv(out, &report),
        |out| super::write_plane_table(out, args.units, &rows),
    )?;
    Ok(ExitCode::SUCCESS)
}

/// The points as CSV, header `x,y,lux` (or `x,y,fc`), numbers without float
/// noise ([`super::csv_number`]).
fn write_csv(out: &mut dyn std::io::Write, report: &GridReport) -> std::io::Result<()> {
    use super::csv_number as n;
    writeln!(out, "x,y,{}", report.unit.key())?;
    for p in &report.points {
        writeln!(out, "{},{},{}", n(p.x), n(p.y), n(p.value))?;
    }
    Ok(())
}
