//! Scene files (TOML, ARCHITECTURE.md, *Scene files*): luminaires placed in a
//! room and the planes on which to compute illuminance.
//!
//! ```toml
//! [[luminaire]]
//! file = "downlight.ies"      # relative to the scene file's folder
//! position = [0.0, 0.0, 3.0]  # metres
//! rotation_deg = 0.0          # optional, default 0: counter-clockwise from above
//! tilt_deg = 0.0              # optional, default 0: nadir toward +x, before rotation
//! multiplier = 1.0            # optional, default 1: light-loss factor, 0 to 1e6
//!
//! [[plane]]
//! name = "floor"
//! origin = [-5.0, -5.0, 0.0]
//! u = [10.0, 0.0, 0.0]        # points at origin + i/(nu−1)·u + j/(nv−1)·v
//! v = [0.0, 10.0, 0.0]        # normal = unit(u × v)
//! nu = 21                     # 1 ≤ nu, nv ≤ MAX_POINTS_PER_AXIS; all planes ≤ MAX_SCENE_POINTS
//! nv = 21
//!
//! [room]                      # optional: for the observers' CIE 190 background
//! size = [8.0, 16.0]          # metres, across the line of sight, then along it
//! reflectances = [70, 50, 20] # ceiling, walls, floor, percent
//!
//! [[observer]]                # optional: a UGR at this eye (`rating::ugr`)
//! name = "desk"
//! eye = [4.0, 0.0, 1.2]       # metres
//! view = [0.0, 1.0, 0.0]      # horizontal part used
//! background_cd_per_m2 = 40.0 # optional when [room] is given
//! ```
//!
//! Reading is two steps so that this module needs no photometric reader:
//! [`SceneSpec::from_toml_str`] parses and validates the text (unknown keys,
//! missing keys, non-finite numbers, bad counts, zero-area planes and
//! duplicate plane names are refused with the line), then [`SceneSpec::build`]
//! turns each distinct luminaire file into a distribution with a loader
//! closure, e.g. `|path| Ok(Arc::new(Sampler::new(&gonio::read(path)?)))`.
//! The observers are data here; [`observer_ugrs`](crate::illuminance::observer_ugrs) rates them.
//!
//! ```
//! use std::path::Path;
//! use glam::DVec3;
//! use gonio::illuminance::SceneSpec;
//!
//! let text = r#"
//! [[luminaire]]
//! file = "downlight.ies"
//! position = [0.0, 0.0, 3.0]
//!
//! [[plane]]
//! name = "floor"
//! origin = [-1.0, -1.0, 0.0]
//! u = [2.0, 0.0, 0.0]
//! v = [0.0, 2.0, 0.0]
//! nu = 3
//! nv = 3
//! "#;
//! let spec = SceneSpec::from_toml_str(text, Path::new("rooms/demo.toml"))?;
//! assert_eq!(spec.luminaires[0].file, Path::new("rooms/downlight.ies"));
//! // A stand-in distribution: 100 cd everywhere.
//! let scene = spec.build(|_path| Ok(|_dir: DVec3| 100.0))?;
//! let floor = &scene.evaluate()[0];
//! assert_eq!(floor.points.len(), 9);
//! assert!((floor.stats.max - 100.0 / 9.0).abs() < 1e-12); // I/h² straight below
//! # Ok::<(), gonio::Error>(())
//! ```

use std::collections::HashSet;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

use glam::DVec3;
use serde::Deserialize;
use serde::Serialize;
use serde::ser::{SerializeSeq, SerializeStruct, Serializer};
use toml::Spanned;

use super::toml_doc::{LineIndex, TomlDoc};
use crate::error::{Error, Result};
use crate::format::csv_field;
use crate::geometry::Pose;
use crate::illuminance::{
    IntensityDistribution, KeyedPoint, Luminaire, MAX_POINTS_PER_AXIS, Plane, Stats,
    illuminance_on_plane,
};
use crate::model::TiltTable;
use crate::units::IlluminanceUnit;

/// Largest number of `[[luminaire]]` entries in a scene.
pub const MAX_SCENE_LUMINAIRES: usize = 10_000;

/// Largest number of `[[plane]]` entries in a scene.
pub const MAX_SCENE_PLANES: usize = 1_000;

/// The largest luminaire `multiplier` a scene accepts. A light-loss factor
/// is at most a few; the bound keeps every illuminance finite (with
/// candela at most [`MAX_CANDELA`](crate::model::MAX_CANDELA) and points no
/// nearer than 1 mm, a luminaire gives at most 10⁴² lx).
pub const MAX_SCENE_MULTIPLIER: f64 = 1e6;

/// Most points on all the planes of a scene together (4096², as many as the
/// largest single plane).
///
/// This bounds the memory of a scene: its results keep a point (x, y, z,
/// value) and an illuminance per point, 40 bytes, so at most 640 MiB, and
/// the evaluation itself one f64 per point of the plane being computed.
pub const MAX_SCENE_POINTS: usize = 4096 * 4096;

/// Most `[[observer]]` entries in a scene.
pub const MAX_SCENE_OBSERVERS: usize = 1000;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawScene {
    #[serde(default)]
    luminaire: Vec<Spanned<RawLuminaire>>,
    #[serde(default)]
    plane: Vec<Spanned<RawPlane>>,
    room: Option<Spanned<RawRoom>>,
    #[serde(default)]
    observer: Vec<Spanned<RawObserver>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawRoom {
    size: Spanned<[f64; 2]>,
    reflectances: Spanned<[i64; 3]>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawObserver {
    name: Spanned<String>,
    eye: Spanned<[f64; 3]>,
    view: Spanned<[f64; 3]>,
    background_cd_per_m2: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLuminaire {
    file: Spanned<String>,
    position: Spanned<[f64; 3]>,
    rotation_deg: Option<Spanned<f64>>,
    tilt_deg: Option<Spanned<f64>>,
    multiplier: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawPlane {
    name: Spanned<String>,
    origin: Spanned<[f64; 3]>,
    u: Spanned<[f64; 3]>,
    v: Spanned<[f64; 3]>,
    nu: Spanned<i64>,
    nv: Spanned<i64>,
}

/// One `[[luminaire]]` entry, validated.
#[derive(Debug, Clone, PartialEq)]
pub struct LuminaireSpec {
    /// The photometric file, resolved against the scene file's folder.
    pub file: PathBuf,
    /// Photometric centre, metres.
    pub position: DVec3,
    /// Turn about the vertical, degrees, counter-clockwise from above (default 0).
    pub rotation_deg: f64,
    /// Nadir tipped toward +x before the rotation, degrees (default 0).
    pub tilt_deg: f64,
    /// Light-loss factor (default 1).
    pub multiplier: f64,
    /// 1-based line of the entry in the scene file.
    pub line: u32,
}

impl LuminaireSpec {
    /// The pose `Pose::new(position, rotation_deg, tilt_deg)`.
    #[must_use]
    pub fn pose(&self) -> Pose {
        Pose::new(self.position, self.rotation_deg, self.tilt_deg)
    }
}

/// One `[[plane]]` entry, validated.
#[derive(Debug, Clone, PartialEq)]
pub struct PlaneSpec {
    /// Its name (unique in the scene).
    pub name: String,
    /// The grid of points.
    pub plane: Plane,
    /// 1-based line of the entry in the scene file.
    pub line: u32,
}

/// The `[room]` table: the room that the observers' CIE 190 background
/// luminance is derived from (`rating::ugr::background_in_room`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoomSpec {
    /// The floor's sides, metres: across the observers' line of sight, then
    /// along it.
    pub size_metres: [f64; 2],
    /// Ceiling, wall and floor reflectance, percent.
    pub reflectances_percent: [u8; 3],
    /// 1-based line of the table in the scene file.
    pub line: u32,
}

/// One `[[observer]]` entry, validated: where a UGR is computed.
#[derive(Debug, Clone, PartialEq)]
pub struct ObserverSpec {
    /// Its name (unique in the scene).
    pub name: String,
    /// The eye, metres.
    pub eye_metres: DVec3,
    /// The line of sight; only its horizontal part counts (never zero).
    pub view: DVec3,
    /// The background luminance, when given, cd/m²; else it comes from the
    /// `[room]`.
    pub background_cd_per_m2: Option<f64>,
    /// 1-based line of the entry in the scene file.
    pub line: u32,
}

/// A parsed and validated scene file whose luminaire files are not yet read.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneSpec {
    /// The scene file (used in error messages and to resolve luminaire files).
    pub path: PathBuf,
    /// The luminaires, in file order.
    pub luminaires: Vec<LuminaireSpec>,
    /// The planes, in file order.
    pub planes: Vec<PlaneSpec>,
    /// The room, when declared.
    pub room: Option<RoomSpec>,
    /// The observers, in file order.
    pub observers: Vec<ObserverSpec>,
}

impl TomlDoc<'_> {
    fn finite3(&self, what: &str, key: &str, v: &Spanned<[f64; 3]>) -> Result<DVec3> {
        let a = *v.get_ref();
        if a.iter().all(|x| x.is_finite()) {
            Ok(DVec3::from_array(a))
        } else {
            Err(self.error(
                v.span(),
                format!("{what}: `{key}` must be finite, found {a:?}"),
            ))
        }
    }

    fn finite(&self, what: &str, key: &str, v: Option<&Spanned<f64>>, default: f64) -> Result<f64> {
        match v {
            None => Ok(default),
            Some(s) if s.get_ref().is_finite() => Ok(*s.get_ref()),
            Some(s) => Err(self.error(
                s.span(),
                format!("{what}: `{key}` must be finite, found {}", s.get_ref()),
            )),
        }
    }

    fn count(&self, what: &str, key: &str, v: &Spanned<i64>) -> Result<usize> {
        let n = *v.get_ref();
        match usize::try_from(n) {
            Ok(n) if (1..=MAX_POINTS_PER_AXIS).contains(&n) => Ok(n),
            _ => Err(self.error(
                v.span(),
                format!("{what}: `{key}` must be between 1 and {MAX_POINTS_PER_AXIS}, found {n}"),
            )),
        }
    }
}

/// Validates the `[room]` table.
fn room_spec(ctx: &TomlDoc<'_>, entry: &Spanned<RawRoom>, lines: &LineIndex) -> Result<RoomSpec> {
    let r = entry.get_ref();
    let size = *r.size.get_ref();
    if !size.iter().all(|v| v.is_finite() && *v > 0.0) {
        return Err(ctx.error(
            r.size.span(),
            format!("[room]: `size` must be two positive lengths in metres, found {size:?}"),
        ));
    }
    let refl = *r.reflectances.get_ref();
    let mut percent = [0u8; 3];
    for (out, v) in percent.iter_mut().zip(refl) {
        *out = u8::try_from(v).ok().filter(|v| *v <= 100).ok_or_else(|| {
            ctx.error(
                r.reflectances.span(),
                format!(
                    "[room]: `reflectances` are ceiling, wall and floor in percent (0–100), \
                     found {refl:?}"
                ),
            )
        })?;
    }
    Ok(RoomSpec {
        size_metres: size,
        reflectances_percent: percent,
        line: lines.line(entry.span().start),
    })
}

impl SceneSpec {
    /// Parses and validates a scene. `scene_path` names the file in errors and
    /// its folder resolves relative luminaire `file`s.
    ///
    /// # Errors
    /// [`Error::Scene`] with `line N: …` naming the key: TOML syntax, unknown
    /// or missing keys, wrong types, non-finite numbers, a negative multiplier,
    /// `nu`/`nv` outside 1…[`MAX_POINTS_PER_AXIS`], a zero-area plane, a
    /// duplicate plane name, no luminaires or no planes, or more than
    /// [`MAX_SCENE_LUMINAIRES`] / [`MAX_SCENE_PLANES`], or more than
    /// [`MAX_SCENE_POINTS`] points on all planes together; a `[room]` whose
    /// sides are not positive or whose reflectances are not 0–100 %; an
    /// observer with a duplicate name, a view without a horizontal part, a
    /// background that is not positive, or neither a background nor a
    /// `[room]`, or more than [`MAX_SCENE_OBSERVERS`] of them.
    pub fn from_toml_str(text: &str, scene_path: &Path) -> Result<SceneSpec> {
        let ctx = TomlDoc {
            text,
            path: scene_path,
        };
        let raw: RawScene = ctx.parse()?;
        let whole = 0..0;
        if raw.luminaire.is_empty() {
            return Err(ctx.error(whole, "no [[luminaire]] entries"));
        }
        if raw.plane.is_empty() {
            return Err(ctx.error(whole, "no [[plane]] entries"));
        }
        if raw.luminaire.len() > MAX_SCENE_LUMINAIRES {
            return Err(ctx.error(
                raw.luminaire[MAX_SCENE_LUMINAIRES].span(),
                format!("more than {MAX_SCENE_LUMINAIRES} luminaires"),
            ));
        }
        if raw.plane.len() > MAX_SCENE_PLANES {
            return Err(ctx.error(
                raw.plane[MAX_SCENE_PLANES].span(),
                format!("more than {MAX_SCENE_PLANES} planes"),
            ));
        }
        let points: usize = raw
            .plane
            .iter()
            .map(|p| {
                let n = |c: &Spanned<i64>| usize::try_from(*c.get_ref()).unwrap_or(0);
                n(&p.get_ref().nu).saturating_mul(n(&p.get_ref().nv))
            })
            .fold(0, usize::saturating_add);
        if points > MAX_SCENE_POINTS {
            return Err(ctx.error(
                whole,
                format!(
                    "the planes hold {points} points in all, more than the limit of \
                     {MAX_SCENE_POINTS} for a scene"
                ),
            ));
        }
        let lines = LineIndex::new(text);
        let dir = scene_path.parent().unwrap_or(Path::new(""));
        let mut luminaires = Vec::with_capacity(raw.luminaire.len());
        for (k, entry) in raw.luminaire.iter().enumerate() {
            let l = entry.get_ref();
            let what = format!("[[luminaire]] #{}", k + 1);
            let file = l.file.get_ref();
            if file.trim().is_empty() {
                return Err(ctx.error(l.file.span(), format!("{what}: `file` is empty")));
            }
            let multiplier = ctx.finite(&what, "multiplier", l.multiplier.as_ref(), 1.0)?;
            if !(0.0..=MAX_SCENE_MULTIPLIER).contains(&multiplier) {
                let span = l.multiplier.as_ref().map_or(entry.span(), Spanned::span);
                return Err(ctx.error(
                    span,
                    format!(
                        "{what}: `multiplier` must be between 0 and {MAX_SCENE_MULTIPLIER:e}, \
                         found {multiplier}"
                    ),
                ));
            }
            luminaires.push(LuminaireSpec {
                file: dir.join(file),
                position: ctx.finite3(&what, "position", &l.position)?,
                rotation_deg: ctx.finite(&what, "rotation_deg", l.rotation_deg.as_ref(), 0.0)?,
                tilt_deg: ctx.finite(&what, "tilt_deg", l.tilt_deg.as_ref(), 0.0)?,
                multiplier,
                line: lines.line(entry.span().start),
            });
        }
        let mut names = HashSet::new();
        let mut planes = Vec::with_capacity(raw.plane.len());
        for entry in &raw.plane {
            let p = entry.get_ref();
            let name = p.name.get_ref().clone();
            let what = format!("[[plane]] {name:?}");
            if !names.insert(name.clone()) {
                return Err(ctx.error(p.name.span(), format!("{what}: duplicate plane name")));
            }
            let origin = ctx.finite3(&what, "origin", &p.origin)?;
            let u = ctx.finite3(&what, "u", &p.u)?;
            let v = ctx.finite3(&what, "v", &p.v)?;
            let nu = ctx.count(&what, "nu", &p.nu)?;
            let nv = ctx.count(&what, "nv", &p.nv)?;
            let plane = Plane::new(origin, u, v, nu, nv).map_err(|e| {
                let message = match e {
                    Error::Argument(m) => m,
                    other => other.to_string(),
                };
                let span = if u.cross(v).length() <= crate::illuminance::MIN_PLANE_AREA_M2 {
                    p.u.span().start..p.v.span().end
                } else {
                    entry.span()
                };
                ctx.error(span, format!("{what}: `u`, `v`: {message}"))
            })?;
            planes.push(PlaneSpec {
                name,
                plane,
                line: lines.line(entry.span().start),
            });
        }
        let room = match &raw.room {
            None => None,
            Some(entry) => Some(room_spec(&ctx, entry, &lines)?),
        };
        if raw.observer.len() > MAX_SCENE_OBSERVERS {
            return Err(ctx.error(
                raw.observer[MAX_SCENE_OBSERVERS].span(),
                format!("more than {MAX_SCENE_OBSERVERS} observers"),
            ));
        }
        let mut names = HashSet::new();
        let mut observers = Vec::with_capacity(raw.observer.len());
        for entry in &raw.observer {
            let o = entry.get_ref();
            let name = o.name.get_ref().clone();
            let what = format!("[[observer]] {name:?}");
            if !names.insert(name.clone()) {
                return Err(ctx.error(o.name.span(), format!("{what}: duplicate observer name")));
            }
            let view = ctx.finite3(&what, "view", &o.view)?;
            if view.x.hypot(view.y) < 1e-9 {
                return Err(ctx.error(
                    o.view.span(),
                    format!("{what}: `view` needs a horizontal part (the eye looks horizontally)"),
                ));
            }
            let background = match &o.background_cd_per_m2 {
                None => None,
                Some(b) if b.get_ref().is_finite() && *b.get_ref() > 0.0 => Some(*b.get_ref()),
                Some(b) => {
                    return Err(ctx.error(
                        b.span(),
                        format!(
                            "{what}: `background_cd_per_m2` must be positive and finite, found {}",
                            b.get_ref()
                        ),
                    ));
                }
            };
            if background.is_none() && room.is_none() {
                return Err(ctx.error(
                    entry.span(),
                    format!(
                        "{what}: give `background_cd_per_m2`, or declare the [room] to derive it \
                         from"
                    ),
                ));
            }
            observers.push(ObserverSpec {
                name,
                eye_metres: ctx.finite3(&what, "eye", &o.eye)?,
                view,
                background_cd_per_m2: background,
                line: lines.line(entry.span().start),
            });
        }
        Ok(SceneSpec {
            path: scene_path.to_path_buf(),
            luminaires,
            planes,
            room,
            observers,
        })
    }

    /// Reads and parses a scene file, with the default size cap of
    /// photometric files ([`crate::format::DEFAULT_MAX_FILE_BYTES`]).
    ///
    /// # Errors
    /// As [`SceneSpec::from_file_with`].
    pub fn from_file(path: &Path) -> Result<SceneSpec> {
        Self::from_file_with(path, crate::format::DEFAULT_MAX_FILE_BYTES)
    }

    /// Reads and parses a scene file of at most `max_file_bytes`.
    ///
    /// # Errors
    /// [`Error::TooLarge`] over the cap; [`Error::Io`] when it cannot be read,
    /// is not a regular file (a FIFO is refused, never waited on) or is not
    /// UTF-8; else as [`SceneSpec::from_toml_str`].
    pub fn from_file_with(path: &Path, max_file_bytes: u64) -> Result<SceneSpec> {
        let bytes = crate::format::read_file_capped(path, max_file_bytes)?;
        let text = String::from_utf8(bytes).map_err(|e| Error::Io {
            path: path.to_path_buf(),
            source: std::io::Error::new(std::io::ErrorKind::InvalidData, e.utf8_error()),
        })?;
        Self::from_toml_str(&text, path)
    }

    /// Loads each distinct luminaire file once with `load` and places the
    /// luminaires; no TILT tables (see [`SceneSpec::build_with_tilt`]).
    ///
    /// Luminaires naming the same file share clones of one `D`, so a heavy
    /// table should come as `Arc<Sampler>` (or `Arc<dyn IntensityDistribution>`).
    ///
    /// # Errors
    /// Whatever `load` returns, unchanged.
    pub fn build<D, F>(&self, mut load: F) -> Result<Scene<D>>
    where
        D: IntensityDistribution + Clone,
        F: FnMut(&Path) -> Result<D>,
    {
        self.build_with_tilt(|path| Ok((load(path)?, None)))
    }

    /// As [`SceneSpec::build`], with `load` also returning the file's lamp
    /// TILT table (`Photometry`'s `Tilt::table`).
    ///
    /// # Errors
    /// Whatever `load` returns, unchanged.
    pub fn build_with_tilt<D, F>(&self, mut load: F) -> Result<Scene<D>>
    where
        D: IntensityDistribution + Clone,
        F: FnMut(&Path) -> Result<(D, Option<TiltTable>)>,
    {
        let mut loaded: Vec<(&Path, D, Option<TiltTable>)> = Vec::new();
        let mut luminaires = Vec::with_capacity(self.luminaires.len());
        for spec in &self.luminaires {
            let k = match loaded.iter().position(|(p, ..)| *p == spec.file.as_path()) {
                Some(k) => k,
                None => {
                    let (d, tilt) = load(&spec.file)?;
                    loaded.push((spec.file.as_path(), d, tilt));
                    loaded.len() - 1
                }
            };
            let (_, d, tilt) = &loaded[k];
            luminaires.push(
                Luminaire::new(d.clone(), spec.pose())
                    .with_multiplier(spec.multiplier)
                    .with_tilt(tilt.clone()),
            );
        }
        Ok(Scene {
            luminaires,
            planes: self
                .planes
                .iter()
                .map(|p| (p.name.clone(), p.plane))
                .collect(),
        })
    }
}

/// Luminaires and named planes, ready to evaluate.
#[derive(Debug, Clone)]
pub struct Scene<D> {
    /// The luminaires.
    pub luminaires: Vec<Luminaire<D>>,
    /// The planes with their names.
    pub planes: Vec<(String, Plane)>,
}

/// One receiving point of a scene result.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ScenePoint {
    /// x, metres.
    pub x: f64,
    /// y, metres.
    pub y: f64,
    /// z, metres.
    pub z: f64,
    /// Illuminance, lux.
    pub lux: f64,
}

/// Illuminance on one plane of a scene, in lux.
///
/// Serialises as `{"name","points":[{"x","y","z","lux"}],"stats":{…},"too_close_points"}`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlaneResult {
    /// The plane's name.
    pub name: String,
    /// Points in plane layout (`i` along `u` fastest).
    pub points: Vec<ScenePoint>,
    /// Statistics in lux.
    pub stats: Stats,
    /// Points where a luminaire was nearer than
    /// [`MIN_DISTANCE_METRES`](crate::illuminance::MIN_DISTANCE_METRES).
    pub too_close_points: usize,
}

impl PlaneResult {
    /// Writes this plane as CSV: header `x,y,z,lux` (or `x,y,z,fc`).
    ///
    /// # Errors
    /// Whatever the writer returns.
    pub fn write_csv<W: Write>(&self, mut w: W, unit: IlluminanceUnit) -> io::Result<()> {
        writeln!(w, "x,y,z,{}", unit.key())?;
        for p in &self.points {
            writeln!(w, "{},{},{},{}", p.x, p.y, p.z, unit.from_lux(p.lux))?;
        }
        w.flush()
    }
}

impl<D: IntensityDistribution> Scene<D> {
    /// Illuminance on every plane, each plane's points in parallel; allocates
    /// one value vector and one point vector per plane.
    #[must_use]
    pub fn evaluate(&self) -> Vec<PlaneResult> {
        self.planes
            .iter()
            .map(|(name, plane)| {
                let result = illuminance_on_plane(&self.luminaires, plane);
                let points = plane
                    .points()
                    .zip(&result.lux)
                    .map(|(p, &lux)| ScenePoint {
                        x: p.x,
                        y: p.y,
                        z: p.z,
                        lux,
                    })
                    .collect();
                PlaneResult {
                    name: name.clone(),
                    points,
                    stats: result.stats,
                    too_close_points: result.too_close_points,
                }
            })
            .collect()
    }

    /// [`Scene::evaluate`] packaged for output in `unit`.
    #[must_use]
    pub fn report(&self, unit: IlluminanceUnit) -> SceneReport {
        SceneReport {
            unit,
            planes: self.evaluate(),
        }
    }
}

/// The result of `gonio scene`, for JSON and CSV output.
///
/// JSON (ARCHITECTURE.md, *Command line*):
/// `{"planes":[{"name","points":[{"x","y","z","lux"}],
/// "stats":{"min","max","avg","uniformity_u0","uniformity_ud"},"too_close_points"}]}`;
/// in footcandles the value key is `fc` and min/max/avg are in fc.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneReport {
    /// The unit values are written in.
    pub unit: IlluminanceUnit,
    /// Per-plane results, in lux.
    pub planes: Vec<PlaneResult>,
}

impl SceneReport {
    /// Writes all planes as one CSV table `plane,x,y,z,lux` (or `…,fc`); for a
    /// file per plane use [`PlaneResult::write_csv`]. Plane names containing
    /// a comma, quote or newline are quoted.
    ///
    /// # Errors
    /// Whatever the writer returns.
    pub fn write_csv<W: Write>(&self, mut w: W) -> io::Result<()> {
        writeln!(w, "plane,x,y,z,{}", self.unit.key())?;
        for plane in &self.planes {
            let name = csv_field(&plane.name);
            for p in &plane.points {
                writeln!(
                    w,
                    "{name},{},{},{},{}",
                    p.x,
                    p.y,
                    p.z,
                    self.unit.from_lux(p.lux)
                )?;
            }
        }
        w.flush()
    }
}

struct PlaneOut<'a>(&'a PlaneResult, IlluminanceUnit);
struct PointsOut<'a>(&'a [ScenePoint], IlluminanceUnit);

impl Serialize for PointsOut<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let mut seq = s.serialize_seq(Some(self.0.len()))?;
        for p in self.0 {
            seq.serialize_element(&KeyedPoint {
                coords: &[("x", p.x), ("y", p.y), ("z", p.z)],
                key: self.1.key(),
                value: self.1.from_lux(p.lux),
            })?;
        }
        seq.end()
    }
}

impl Serialize for PlaneOut<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let mut st = s.serialize_struct("PlaneResult", 4)?;
        st.serialize_field("name", &self.0.name)?;
        st.serialize_field("points", &PointsOut(&self.0.points, self.1))?;
        st.serialize_field("stats", &self.0.stats.in_unit(self.1))?;
        st.serialize_field("too_close_points", &self.0.too_close_points)?;
        st.end()
    }
}

impl Serialize for SceneReport {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let planes: Vec<PlaneOut<'_>> =
            self.planes.iter().map(|p| PlaneOut(p, self.unit)).collect();
        let mut st = s.serialize_struct("SceneReport", 1)?;
        st.serialize_field("planes", &planes)?;
        st.end()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    const OFFICE: &str = include_str!("../../fixtures/office.toml");

    fn office_path() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/office.toml")
    }

    fn parse(text: &str) -> Result<SceneSpec> {
        SceneSpec::from_toml_str(text, Path::new("rooms/test.toml"))
    }

    fn message(text: &str) -> String {
        match parse(text) {
            Err(Error::Scene { path, message }) => {
                assert_eq!(path, Path::new("rooms/test.toml"));
                message
            }
            other => panic!("expected a scene error, got {other:?}"),
        }
    }

    const LUM: &str = "[[luminaire]]\nfile = \"a.ies\"\nposition = [0, 0, 3]\n";
    const PLANE: &str = "[[plane]]\nname = \"floor\"\norigin = [0, 0, 0]\nu = [1, 0, 0]\nv = [0, 1, 0]\nnu = 2\nnv = 2\n";

    #[test]
    fn parses_the_office_fixture() {
        let spec = SceneSpec::from_toml_str(OFFICE, &office_path()).unwrap();
        assert_eq!(spec.luminaires.len(), 12);
        let dir = office_path().parent().unwrap().to_path_buf();
        assert!(
            spec.luminaires
                .iter()
                .all(|l| l.file == dir.join("downlight.ies"))
        );
        assert!(spec.luminaires.iter().all(|l| l.position.z == 2.8));
        let names: Vec<&str> = spec.planes.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, ["workplane", "wall_north"]);
        // The wall faces into the room (−y from y = 9).
        let wall = &spec.planes[1].plane;
        assert!(
            (wall.normal() + DVec3::Y).length() < 1e-12,
            "{}",
            wall.normal()
        );
        assert!(spec.luminaires[0].line > 0);
    }

    #[test]
    fn defaults_and_relative_files() {
        let spec = parse(&format!("{LUM}{PLANE}")).unwrap();
        let l = &spec.luminaires[0];
        assert_eq!((l.rotation_deg, l.tilt_deg, l.multiplier), (0.0, 0.0, 1.0));
        assert_eq!(l.file, Path::new("rooms/a.ies"));
        assert_eq!(l.line, 1);
        assert_eq!(spec.planes[0].line, 4);
    }

    #[test]
    fn unknown_key_names_key_and_line() {
        let m = message(&format!("{LUM}colour = \"red\"\n{PLANE}"));
        assert!(m.starts_with("line 4:") && m.contains("colour"), "{m}");
    }

    #[test]
    fn missing_file_names_key() {
        let m = message(&format!("[[luminaire]]\nposition = [0, 0, 3]\n{PLANE}"));
        assert!(
            m.starts_with("line 1:") && m.contains("missing field `file`"),
            "{m}"
        );
        assert!(m.contains("[[luminaire]]"), "{m}");
    }

    #[test]
    fn zero_area_plane_names_line() {
        let text = format!("{LUM}{}", PLANE.replace("v = [0, 1, 0]", "v = [2, 0, 0]"));
        let m = message(&text);
        assert!(
            m.starts_with("line 7:") && m.contains("zero-area") && m.contains("floor"),
            "{m}"
        );
    }

    #[test]
    fn nu_zero_names_key_and_line() {
        let m = message(&format!("{LUM}{}", PLANE.replace("nu = 2", "nu = 0")));
        assert!(
            m.starts_with("line 9:") && m.contains("`nu`") && m.contains("found 0"),
            "{m}"
        );
        let m = message(&format!("{LUM}{}", PLANE.replace("nv = 2", "nv = 99999")));
        assert!(m.starts_with("line 10:") && m.contains("`nv`"), "{m}");
    }

    #[test]
    fn other_refusals() {
        assert!(message(PLANE).contains("no [[luminaire]]"));
        assert!(message(LUM).contains("no [[plane]]"));
        let m = message(&format!("{LUM}multiplier = -1.0\n{PLANE}"));
        assert!(m.starts_with("line 4:") && m.contains("multiplier"), "{m}");
        let m = message(&format!("{LUM}tilt_deg = nan\n{PLANE}"));
        assert!(m.starts_with("line 4:") && m.contains("tilt_deg"), "{m}");
        let m = message(&format!("{LUM}{PLANE}{PLANE}"));
        assert!(m.contains("duplicate"), "{m}");
        let m = message(&format!("{LUM}{PLANE}nu = 3\n"));
        assert!(m.starts_with("line "), "{m}");
        let m = message(&format!("{LUM}{}", PLANE.replace("nu = 2", "nu = 2.5")));
        assert!(m.starts_with("line 9:") && m.contains("`nu = 2.5`"), "{m}");
        let m = message(&format!("{}{PLANE}", LUM.replace("[0, 0, 3]", "[0, 3]")));
        assert!(m.starts_with("line 3:") && m.contains("position"), "{m}");
        let m = message("[[luminaire]\n");
        assert!(m.starts_with("line 1:"), "{m}");
    }

    #[test]
    fn build_loads_each_file_once_and_evaluates() {
        let spec = SceneSpec::from_toml_str(OFFICE, &office_path()).unwrap();
        let mut calls = 0;
        let iso = |_: DVec3| 2000.0 / (4.0 * PI);
        let scene = spec
            .build(|path| {
                calls += 1;
                assert!(path.ends_with("downlight.ies"));
                Ok(iso)
            })
            .unwrap();
        assert_eq!(calls, 1);
        let results = scene.evaluate();
        assert_eq!(results.len(), 2);
        let floor = &results[0];
        assert_eq!(floor.points.len(), spec.planes[0].plane.len());
        // Hand check of one point: the sum of Φ/(4π)·h/r³ over the 12 luminaires.
        let p = floor.points[0];
        let q = DVec3::new(p.x, p.y, p.z);
        let want: f64 = spec
            .luminaires
            .iter()
            .map(|l| {
                let d = q - l.position;
                2000.0 / (4.0 * PI) * (-d.z) / d.length().powi(3) * l.multiplier
            })
            .sum();
        let diff = (p.lux - want).abs();
        assert!(
            diff < 1e-9 * want,
            "first point {} vs {want}: difference {diff}, eps 1e-9 rel",
            p.lux
        );
        assert!(floor.stats.min > 0.0 && floor.stats.uniformity_u0 <= 1.0);
    }

    /// The office's luminaire file is written by hand: check its counts and
    /// that the zonal flux of its table is the ~2000 lm the stand-in assumes.
    #[test]
    fn downlight_fixture_is_consistent() {
        let text = include_str!("../../fixtures/downlight.ies");
        assert!(text.starts_with("IESNA:LM-63-2002\r\n"));
        let (_, numbers) = text.split_once("TILT=NONE").expect("TILT line");
        let n: Vec<f64> = numbers
            .split_whitespace()
            .map(|t| t.parse().unwrap())
            .collect();
        let (nv, nh) = (n[3] as usize, n[4] as usize);
        assert_eq!((nv, nh, n[5], n[6]), (19, 1, 1.0, 2.0));
        assert_eq!(n.len(), 13 + nv + nh + nv * nh);
        let gamma = &n[13..13 + nv];
        let cd = &n[13 + nv + nh..];
        // Zonal method: Σ (I₁+I₂)/2 · (cosγ₁ − cosγ₂) · 2π.
        let flux: f64 = (0..nv - 1)
            .map(|k| {
                let (g1, g2) = (gamma[k].to_radians(), gamma[k + 1].to_radians());
                (cd[k] + cd[k + 1]) / 2.0 * (g1.cos() - g2.cos()) * 2.0 * PI
            })
            .sum();
        assert!((flux - 2000.0).abs() < 2.0, "flux {flux} lm, want 2000 ± 2");
        // The stand-in of examples/office.rs: 952.5 cd · cos²γ.
        for (g, i) in gamma.iter().zip(cd) {
            let want = 952.5 * g.to_radians().cos().powi(2);
            assert!((i - want).abs() < 0.06, "γ {g}: {i} vs {want}, eps 0.06 cd");
        }
    }

    #[test]
    fn build_passes_loader_errors_through() {
        let spec = parse(&format!("{LUM}{PLANE}")).unwrap();
        let err = spec
            .build(|path| -> Result<fn(DVec3) -> f64> {
                Err(Error::Io {
                    path: path.to_path_buf(),
                    source: io::Error::new(io::ErrorKind::NotFound, "gone"),
                })
            })
            .unwrap_err();
        assert!(err.to_string().contains("a.ies"), "{err}");
    }

    #[test]
    fn report_json_and_csv_shape() {
        let spec = parse(&format!("{LUM}{PLANE}")).unwrap();
        let scene = spec.build(|_| Ok(|_: DVec3| 100.0)).unwrap();
        let report = scene.report(IlluminanceUnit::Lux);
        let json = serde_json::to_value(&report).unwrap();
        let plane = &json["planes"][0];
        assert_eq!(plane["name"], "floor");
        for key in ["x", "y", "z", "lux"] {
            assert!(plane["points"][3][key].is_f64(), "{key} in {plane}");
        }
        for key in ["min", "max", "avg", "uniformity_u0", "uniformity_ud"] {
            assert!(plane["stats"][key].is_f64(), "{key}");
        }
        let fc = serde_json::to_value(scene.report(IlluminanceUnit::Footcandle)).unwrap();
        let (lx, f) = (
            plane["points"][0]["lux"].as_f64().unwrap(),
            fc["planes"][0]["points"][0]["fc"].as_f64().unwrap(),
        );
        assert!((f - lx / 10.763_910_4).abs() < 1e-12 * lx, "{f} vs {lx}");
        let mut csv = Vec::new();
        report.write_csv(&mut csv).unwrap();
        let csv = String::from_utf8(csv).unwrap();
        assert!(csv.starts_with("plane,x,y,z,lux\nfloor,0,0,0,"), "{csv}");
        let mut one = Vec::new();
        report.planes[0]
            .write_csv(&mut one, IlluminanceUnit::Lux)
            .unwrap();
        assert!(
            String::from_utf8(one)
                .unwrap()
                .starts_with("x,y,z,lux\n0,0,0,")
        );
    }
}
