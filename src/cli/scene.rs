//! `gonio scene SCENE.toml [--format csv|json] [--out-dir DIR]`: illuminance
//! on every plane of a scene of posed luminaires.

use std::collections::HashSet;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;

use anyhow::Context as _;
use gonio::illuminance::SceneSpec;
use gonio::illuminance::{SceneObserverUgr, observer_ugrs as scene_observer_ugrs};
use gonio::rating::luminance::LuminousArea;
use gonio::rating::ugr::{Background, PosedLuminaire};
use gonio::sample::Sampler;
use gonio::units::IlluminanceUnit;

use super::{PlaneRow, PlotLook, PointFormat};

/// Arguments of `gonio scene`.
#[derive(Debug, clap::Args)]
pub(crate) struct Args {
    /// The scene file (TOML; luminaire files are relative to it).
    #[arg(required_unless_present = "template")]
    scene: Option<PathBuf>,
    /// Print a commented example scene and exit.
    #[arg(long)]
    template: bool,
    /// What stdout gets: a summary table per plane (`text`), or the points
    /// as `csv` or `json`.
    #[arg(long, value_enum, default_value_t)]
    format: PointFormat,
    /// Write the points to this file (CSV, or JSON for a `.json` name or
    /// `--format json`); stdout then gets the summary table.
    #[arg(short = 'o', long = "output")]
    output: Option<PathBuf>,
    /// Unit of the values: `lux` (`lx`) or `fc` (footcandles), any case.
    #[arg(long, default_value = "lux", value_name = "lux|fc")]
    units: IlluminanceUnit,
    /// Also draw one isolux map per plane into this folder
    /// (`DIR/<plane>.png`), made when missing.
    #[arg(long = "out-dir", value_name = "DIR")]
    out_dir: Option<PathBuf>,
    /// The old name of `--out-dir`, still read (with a warning) so that
    /// scripts keep working; `-o` and `--out-dir` say file and folder.
    #[arg(
        long = "plot",
        value_name = "DIR",
        hide = true,
        conflicts_with = "out_dir"
    )]
    plot_dir: Option<PathBuf>,
    /// Image format of the maps in `--out-dir`.
    #[arg(long, default_value = "png", value_parser = ["png", "svg"])]
    plot_format: String,
    #[command(flatten)]
    look: PlotLook,
    #[command(flatten)]
    levels: super::IsoluxLevels,
}

/// `gonio scene --help`: the scene format.
pub(crate) const LONG_ABOUT: &str = "Illuminance on the planes of a TOML scene of posed luminaires.

By default prints a table per plane (points, Emin, Eavg, Emax, U0, Ud); \
--format csv|json or -o FILE gives the point data.

Scene format (TOML, metres and degrees, z up; `gonio scene --template` prints \
a commented example):

  [[luminaire]]            one per luminaire
  file = \"a.ies\"          photometric file, relative to the scene file
  position = [x, y, z]     photometric centre
  rotation_deg = 0         turn about the vertical, counter-clockwise (default 0)
  tilt_deg = 0             nadir tipped toward +x before the rotation (default 0)
  multiplier = 1           light-loss factor (default 1)

  [[plane]]                one per grid of points
  name = \"workplane\"      unique name
  origin = [x, y, z]       first corner
  u = [x, y, z]            first edge (nu points along it, ends included)
  v = [x, y, z]            second edge (nv points)
  nu = 17
  nv = 13

  [room]                   optional: the room the observers' background comes from
  size = [x, y]            floor sides, metres (across the line of sight, then along it)
  reflectances = [70, 50, 20]  ceiling, walls, floor, percent (a CIE 190 set)

  [[observer]]             optional: a UGR (CIE 117, Guth index) at this eye
  name = \"desk\"           unique name
  eye = [x, y, z]          the eye, metres
  view = [x, y, z]         line of sight (its horizontal part)
  background_cd_per_m2 = 40  optional with [room]: else CIE 190 derives it

A plane is lit from the side u × v points to; a plane facing away from every \
luminaire reads 0. Observers are listed under the planes (and in the JSON), \
with the background luminance used and whether it was given or derived.

Examples:
  gonio scene fixtures/office.toml
  gonio scene fixtures/office.toml --format csv -o office.csv
  gonio scene fixtures/office.toml --out-dir maps/ --plot-format svg";

/// The example `gonio scene --template` prints.
pub(crate) const TEMPLATE: &str = include_str!("scene_template.toml");

pub(crate) fn run(args: Args) -> anyhow::Result<ExitCode> {
    if args.template {
        print!("{TEMPLATE}");
        return Ok(ExitCode::SUCCESS);
    }
    let Some(scene_path) = args.scene.clone() else {
        anyhow::bail!("give a scene file, or --template for an example");
    };
    let options = args.look.options()?;
    let out_dir = match (&args.out_dir, &args.plot_dir) {
        (Some(dir), _) => Some(dir.clone()),
        (None, Some(dir)) => {
            if !super::quiet() {
                eprintln!(
                    "warning: --plot DIR is now --out-dir DIR (-o names a file, --out-dir a folder)"
                );
            }
            Some(dir.clone())
        }
        (None, None) => None,
    };
    if let Some(dir) = &out_dir {
        super::check_out_dir(dir)?;
    }
    if let Some(path) = args.output.as_deref().filter(|p| !super::is_stdio(p)) {
        super::check_output_path(path, "-o", &scene_path)?;
    }
    let spec = SceneSpec::from_file_with(&scene_path, super::read_options().max_file_bytes)?;
    // The library hands the loader's error back unchanged; remember which
    // file failed so the message can name the scene entry that asked for it.
    let mut failed = None;
    // The luminous areas, for the observers' UGR (only when there are some).
    let mut areas = Vec::new();
    let built = spec.build_with_tilt(|path| {
        let loaded = super::read(path).map(|p| {
            if !spec.observers.is_empty() {
                areas.push((path.to_path_buf(), LuminousArea::of(&p)));
            }
            let tilt = p.tilt_table().cloned();
            (Arc::new(Sampler::new(&p)), tilt)
        });
        if loaded.is_err() {
            failed = Some(path.to_path_buf());
        }
        loaded
    });
    let scene = match built {
        Ok(scene) => scene,
        Err(e) => {
            let entry = failed.and_then(|path| spec.luminaires.iter().find(|l| l.file == path));
            return Err(match entry {
                Some(l) => anyhow::Error::new(e).context(format!(
                    "{}: line {}: [[luminaire]] `file`",
                    scene_path.display(),
                    l.line
                )),
                None => e.into(),
            });
        }
    };
    if let Some(dir) = &out_dir {
        // Before the evaluation: a folder that cannot be made fails now.
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        let _ = gonio::format::remove_stale_temporaries(dir);
    }
    let report = scene.report(args.units);
    warn_dark(&scene_path, &scene, &report, &spec);
    let observers = observer_ugrs(&spec, &scene, &areas)?;
    // The plots first: a failing plot then never follows a complete report on
    // stdout, and a reader that closes stdout early (`| head`) still gets them.
    if let Some(dir) = &out_dir {
        let positions: Vec<_> = scene.luminaires.iter().map(|l| l.pose.position()).collect();
        let mut used = HashSet::new();
        for (result, (name, plane)) in report.planes.iter().zip(&scene.planes) {
            let values = result
                .points
                .iter()
                .map(|pt| args.units.from_lux(pt.lux))
                .collect();
            let stats = result.stats.in_unit(args.units);
            let map = args.levels.apply(gonio::plot::isolux_map(
                format!("{name} ({})", scene_path.display()),
                plane,
                values,
                super::unit_symbol(args.units),
                &positions,
                &stats,
            ));
            let file = unique_file_name(name, &mut used);
            let options = args.look.isolux_options(&map, options);
            map.write(dir.join(format!("{file}.{}", args.plot_format)), &options)?;
        }
    }
    let rows: Vec<PlaneRow<'_>> = report
        .planes
        .iter()
        .map(|r| PlaneRow {
            name: &r.name,
            points: r.points.len(),
            stats: r.stats.in_unit(args.units),
        })
        .collect();
    let json = SceneJson {
        report: &report,
        observers: &observers,
    };
    super::emit_points(
        args.format,
        args.output.as_deref(),
        &json,
        |out| write_csv(out, &report),
        |out| {
            super::write_plane_table(out, args.units, &rows)?;
            write_observer_table(out, &observers)
        },
    )?;
    Ok(ExitCode::SUCCESS)
}

/// The JSON of a scene: the planes, and the observers when there are some.
#[derive(serde::Serialize)]
struct SceneJson<'a> {
    #[serde(flatten)]
    report: &'a gonio::illuminance::SceneReport,
    #[serde(skip_serializing_if = "<[_]>::is_empty")]
    observers: &'a [SceneObserverUgr],
}

/// The UGR of each `[[observer]]`, from the loaded luminaires and their
/// luminous areas (a luminaire without one makes the observers fail: CIE
/// 117 needs its luminance).
fn observer_ugrs(
    spec: &SceneSpec,
    scene: &gonio::illuminance::Scene<Arc<Sampler>>,
    areas: &[(PathBuf, gonio::Result<LuminousArea>)],
) -> anyhow::Result<Vec<SceneObserverUgr>> {
    if spec.observers.is_empty() {
        return Ok(Vec::new());
    }
    let mut posed = Vec::with_capacity(scene.luminaires.len());
    for (l, entry) in scene.luminaires.iter().zip(&spec.luminaires) {
        let area = match areas.iter().find(|(p, _)| *p == entry.file) {
            Some((_, Ok(area))) => area,
            Some((_, Err(e))) => anyhow::bail!(
                "{}: line {}: [[luminaire]] {}: the observers' UGR needs its luminous area: {e}",
                spec.path.display(),
                entry.line,
                entry.file.display()
            ),
            None => anyhow::bail!("internal: luminaire {} not loaded", entry.file.display()),
        };
        posed.push(PosedLuminaire {
            sampler: &l.distribution,
            area,
            pose: l.pose,
            multiplier: l.multiplier,
        });
    }
    Ok(scene_observer_ugrs(spec, &posed)?)
}

/// The observers' table under the planes': UGR, the luminaires counted and
/// the background with where it came from.
fn write_observer_table(
    out: &mut dyn std::io::Write,
    observers: &[SceneObserverUgr],
) -> std::io::Result<()> {
    if observers.is_empty() {
        return Ok(());
    }
    let width = observers
        .iter()
        .map(|o| o.name.chars().count())
        .chain([8])
        .max()
        .unwrap_or(8);
    writeln!(out)?;
    writeln!(
        out,
        "{:<width$}  {:>5}  {:>10}  {:>15}  background from",
        "observer", "UGR", "luminaires", "Lb cd/m²"
    )?;
    for o in observers {
        let ugr = o
            .result
            .ugr
            .map_or_else(|| "—".to_string(), |u| format!("{u:.1}"));
        let source = match o.background {
            Background::Given { .. } => "given".to_string(),
            Background::Cie190 {
                room,
                height_above_eye_metres,
                room_index,
                ..
            } => {
                let [x, y] = room.size_metres;
                let [c, w, f] = room.reflectances_percent;
                format!(
                    "CIE 190: room {x} × {y} m, {c}/{w}/{f}, H {height_above_eye_metres:.2} m, \
                     k {room_index:.2}"
                )
            }
        };
        writeln!(
            out,
            "{:<width$}  {:>5}  {:>10}  {:>15.1}  {source}",
            o.name,
            ugr,
            o.result.luminaires_counted,
            o.background.cd_per_m2()
        )?;
    }
    Ok(())
}

/// No silent zeros: a plane that faces away from every luminaire, a plane
/// that gets no light at all, and a luminaire behind every plane are warned
/// about on stderr (the numbers stay as computed).
fn warn_dark<D>(
    file: &std::path::Path,
    scene: &gonio::illuminance::Scene<D>,
    report: &gonio::illuminance::SceneReport,
    spec: &SceneSpec,
) {
    if super::quiet() {
        return;
    }
    // A plane is flat: a luminaire is in front of all its points or none.
    let in_front = |pos: glam::DVec3, plane: &gonio::illuminance::Plane| {
        plane.normal().dot(pos - plane.origin()) > 0.0
    };
    for ((name, plane), result) in scene.planes.iter().zip(&report.planes) {
        let facing = scene
            .luminaires
            .iter()
            .any(|l| in_front(l.pose.position(), plane));
        if !facing {
            eprintln!(
                "warning: {}: plane `{name}` faces away from every luminaire (its normal u × v \
                 points away from them), so it reads 0; swap u and v to light its other side",
                file.display()
            );
        } else if result.stats.max <= 0.0 {
            eprintln!(
                "warning: {}: plane `{name}` receives no light from any luminaire",
                file.display()
            );
        }
    }
    for (l, entry) in scene.luminaires.iter().zip(&spec.luminaires) {
        let lights_some = scene
            .planes
            .iter()
            .any(|(_, plane)| in_front(l.pose.position(), plane));
        if !lights_some {
            eprintln!(
                "warning: {}: line {}: luminaire {} is behind every plane and lights none",
                file.display(),
                entry.line,
                entry.file.display()
            );
        }
    }
}

/// A file stem for a plane's map: the name with anything but letters, digits,
/// `-` and `_` as `_`, `plane` if that leaves nothing, and `-2`, `-3`, … when
/// two names would otherwise share a file ("a b" and "a_b").
fn unique_file_name(name: &str, used: &mut HashSet<String>) -> String {
    let mut safe: String = name
        .chars()
        .map(|c| {
            if c.is_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if safe.is_empty() {
        safe = "plane".into();
    }
    let mut candidate = safe.clone();
    let mut n = 1;
    while !used.insert(candidate.to_lowercase()) {
        n += 1;
        candidate = format!("{safe}-{n}");
    }
    candidate
}

/// All planes as one CSV table `plane,x,y,z,lux` (or `…,fc`), numbers
/// without float noise ([`super::csv_number`]).
fn write_csv(
    out: &mut dyn std::io::Write,
    report: &gonio::illuminance::SceneReport,
) -> std::io::Result<()> {
    use super::csv_number as n;
    writeln!(out, "plane,x,y,z,{}", report.unit.key())?;
    for plane in &report.planes {
        let name = gonio::format::csv_field(&plane.name);
        for p in &plane.points {
            writeln!(
                out,
                "{name},{},{},{},{}",
                n(p.x),
                n(p.y),
                n(p.z),
                n(report.unit.from_lux(p.lux))
            )?;
        }
    }
    Ok(())
}
