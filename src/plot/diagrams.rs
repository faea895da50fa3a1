//! Building diagrams from a photometry: the planes through the nadir, their
//! labels, the maximum and the beam angle.
//!
//! A plane pair (C, C + 180°) is drawn as one curve through the nadir: the
//! direction at signed angle θ from the nadir is
//! d = (sin θ·cos C, sin θ·sin C, −cos θ), θ ∈ [−180°, 180°], so θ > 0 is the
//! C side and θ < 0 the C + 180° side. The sampler evaluates every type the
//! same way, by direction: for types B and A the C0–C180 plane is the V plane
//! (H = 0) and the C90–C270 plane the H plane (V = 0).

use glam::DVec3;

use super::ticks;
use super::{AngleMarks, CartesianPlot, Curve, CurveStyle, Dash, PolarCurve, PolarDiagram};
use crate::metrics::FluxReference;
use crate::model::{PhotometricType, Photometry};
use crate::sample::Sampler;

/// Angular step of plotted curves, degrees.
pub const CURVE_STEP_DEG: f64 = 0.5;

/// What to draw and in which unit.
#[derive(Debug, Clone, PartialEq)]
pub struct DiagramSpec {
    /// C angles of the plane pairs to draw (each with its opposite). By
    /// default 0 and 90.
    pub planes_deg: Vec<f64>,
    /// Draw in cd/klm (relative to lamp lumens, or to the luminaire flux for
    /// absolute photometry) instead of cd. By default false.
    pub per_kilolumen: bool,
    /// The title; by default the luminaire name, else the file name given here.
    pub title: Option<String>,
}

impl Default for DiagramSpec {
    fn default() -> Self {
        DiagramSpec {
            planes_deg: vec![0.0, 90.0],
            per_kilolumen: false,
            title: None,
        }
    }
}

fn direction(c_deg: f64, theta_deg: f64) -> DVec3 {
    let (st, ct) = theta_deg.to_radians().sin_cos();
    let (sc, cc) = c_deg.to_radians().sin_cos();
    DVec3::new(st * cc, st * sc, -ct)
}

/// Two C angles name the same half-plane (within 0.01°).
fn same_c(a: f64, b: f64) -> bool {
    let d = (a - b).rem_euclid(360.0);
    !(0.01..=359.99).contains(&d)
}

fn plane_label(kind: PhotometricType, c_deg: f64) -> String {
    let c = c_deg.rem_euclid(360.0);
    match kind {
        PhotometricType::C => format!("C{}–C{}", fmt_deg(c), fmt_deg((c + 180.0) % 360.0)),
        _ if same_c(c, 0.0) || same_c(c, 180.0) => "V plane (H = 0°)".into(),
        _ if same_c(c, 90.0) || same_c(c, 270.0) => "H plane (V = 0°)".into(),
        _ => format!("plane at {}° from the V plane", fmt_deg(c)),
    }
}

/// The names of the two halves of the plane pair at `c_deg`: the C side
/// (positive angles) and the opposite one.
fn half_labels(kind: PhotometricType, c_deg: f64) -> (String, String) {
    let c = c_deg.rem_euclid(360.0);
    match kind {
        PhotometricType::C => (
            format!("C{}", fmt_deg(c)),
            format!("C{}", fmt_deg((c + 180.0) % 360.0)),
        ),
        _ if same_c(c, 0.0) => ("V > 0".into(), "V < 0".into()),
        _ if same_c(c, 180.0) => ("V < 0".into(), "V > 0".into()),
        _ if same_c(c, 90.0) => ("H > 0".into(), "H < 0".into()),
        _ if same_c(c, 270.0) => ("H < 0".into(), "H > 0".into()),
        _ => ("+".into(), "−".into()),
    }
}

fn fmt_deg(v: f64) -> String {
    if (v - v.round()).abs() < 1e-9 {
        format!("{}", v.round())
    } else {
        format!("{v:.1}")
    }
}

/// The factor from cd to the drawn unit, the unit's name, and a note saying
/// what the values are normalised to (none in cd).
fn unit(p: &Photometry, per_kilolumen: bool) -> (f64, &'static str, Option<String>) {
    if !per_kilolumen {
        return (1.0, "cd", None);
    }
    match crate::metrics::reference_lumens(p) {
        Some((l, FluxReference::Lamp)) => (
            1000.0 / l,
            "cd/klm",
            Some(format!(
                "cd/klm: normalised to 1000 lm of lamp flux ({} lm)",
                ticks::format_thousands(l)
            )),
        ),
        Some((l, FluxReference::Luminaire)) => (
            1000.0 / l,
            "cd/klm",
            Some(format!(
                "cd/klm normalised from absolute photometry: per 1000 lm of luminaire flux ({} lm)",
                ticks::format_thousands(l)
            )),
        ),
        None => (1.0, "cd", None),
    }
}

fn samples(sampler: &Sampler, c_deg: f64, scale: f64) -> Vec<(f64, f64)> {
    let n = (360.0 / CURVE_STEP_DEG).round() as usize;
    (0..=n)
        .map(|i| {
            let theta = -180.0 + CURVE_STEP_DEG * i as f64;
            (theta, sampler.intensity(direction(c_deg, theta)) * scale)
        })
        .collect()
}

fn title(p: &Photometry, spec: &DiagramSpec) -> String {
    p.title()
        .or_else(|| spec.title.clone())
        .unwrap_or_else(|| "luminous intensity distribution".into())
}

fn subtitle(p: &Photometry, spec: &DiagramSpec) -> String {
    let kind = match p.photometric_type() {
        PhotometricType::C => "type C",
        PhotometricType::B => "type B (V and H planes)",
        PhotometricType::A => "type A (V and H planes)",
    };
    let line = format!(
        "{} · {} · {} lm",
        p.standard(),
        kind,
        ticks::format_thousands(crate::metrics::total_lumens(p).round())
    );
    match (&spec.title, p.title()) {
        (Some(file), Some(_)) => format!("{file} · {line}"),
        _ => line,
    }
}

/// The direction of the largest stored value as `(C, γ)` in degrees (for
/// types B and A converted from (H, V)) and the value in cd.
fn true_maximum(p: &Photometry) -> Option<(f64, f64, f64)> {
    let nv = p.vertical_angles().len();
    let (index, &value) = p
        .values()
        .iter()
        .enumerate()
        .filter(|(_, v)| v.is_finite())
        .max_by(|a, b| a.1.total_cmp(b.1).then(b.0.cmp(&a.0)))?;
    if value <= 0.0 || nv == 0 {
        return None;
    }
    let h = p.horizontal_angles()[index / nv];
    let v = p.vertical_angles()[index % nv];
    let cd = value * p.candela_scale();
    match p.photometric_type() {
        PhotometricType::C => Some((h, v, cd)),
        kind => {
            let (h, v) = (h.to_radians(), v.to_radians());
            let d = if kind == PhotometricType::B {
                DVec3::new(h.cos() * v.sin(), h.sin(), -h.cos() * v.cos())
            } else {
                DVec3::new(v.sin(), v.cos() * h.sin(), -v.cos() * h.cos())
            };
            let gamma = (-d.z).clamp(-1.0, 1.0).acos().to_degrees();
            let c = if d.x.hypot(d.y) < 1e-12 {
                0.0
            } else {
                d.y.atan2(d.x).to_degrees().rem_euclid(360.0)
            };
            Some((c, gamma, cd))
        }
    }
}

/// Where the maximum is, in the file's own angles.
fn max_place(p: &Photometry) -> Option<String> {
    let nv = p.vertical_angles().len();
    let (index, _) = p
        .values()
        .iter()
        .enumerate()
        .filter(|(_, v)| v.is_finite())
        .max_by(|a, b| a.1.total_cmp(b.1).then(b.0.cmp(&a.0)))?;
    let h = fmt_deg(p.horizontal_angles()[index / nv]);
    let v = fmt_deg(p.vertical_angles()[index % nv]);
    Some(match p.photometric_type() {
        PhotometricType::C => format!("C {h}°, γ {v}°"),
        _ => format!("H {h}°, V {v}°"),
    })
}

/// The planes to draw: the spec's, and the plane of the maximum when it is
/// none of them (so the callout sits on a curve); the index of the curve and
/// the signed angle of the maximum on it.
fn planes_with_maximum(p: &Photometry, spec: &DiagramSpec) -> (Vec<f64>, Option<(usize, f64)>) {
    let mut planes = spec.planes_deg.clone();
    let Some((c, gamma, _)) = true_maximum(p) else {
        return (planes, None);
    };
    // On the axis every plane holds the maximum.
    let on_axis = gamma < 1e-9 || (180.0 - gamma) < 1e-9;
    let found = planes.iter().enumerate().find_map(|(k, &q)| {
        if on_axis || same_c(q, c) {
            Some((k, if (180.0 - gamma) < 1e-9 { 180.0 } else { gamma }))
        } else if same_c(q + 180.0, c) {
            Some((k, -gamma))
        } else {
            None
        }
    });
    match found {
        Some(f) => (planes, Some(f)),
        None => {
            planes.push(c.rem_euclid(360.0));
            (planes.clone(), Some((planes.len() - 1, gamma)))
        }
    }
}

/// The signed angles on either side of the maximum of `points` (sorted by
/// angle) where the curve falls to `fraction` of it, placed by linear
/// interpolation; the IES walk of [`crate::metrics`] on a drawn curve.
#[must_use]
fn edges(points: &[(f64, f64)], fraction: f64) -> Option<(f64, f64)> {
    let (ip, &(_, max)) = points
        .iter()
        .enumerate()
        .filter(|(_, p)| p.1.is_finite())
        .max_by(|a, b| {
            a.1.1
                .total_cmp(&b.1.1)
                .then(b.1.0.abs().total_cmp(&a.1.0.abs()))
        })?;
    if max <= 0.0 {
        return None;
    }
    let threshold = fraction * max;
    let walk = |step: isize| {
        let mut i = ip as isize;
        loop {
            let next = i + step;
            if next < 0 || next as usize >= points.len() {
                return points[i as usize].0;
            }
            let (t0, v0) = points[i as usize];
            let (t1, v1) = points[next as usize];
            if v1 < threshold {
                let f = if v0 > v1 {
                    (v0 - threshold) / (v0 - v1)
                } else {
                    0.0
                };
                return t0 + f * (t1 - t0);
            }
            i = next;
        }
    };
    Some((walk(-1), walk(1)))
}

/// The beam and field edges of curve `k`.
fn marks_of(k: usize, points: &[(f64, f64)]) -> AngleMarks {
    AngleMarks {
        curve: k,
        beam_edges_deg: edges(points, crate::metrics::BEAM_FRACTION),
        field_edges_deg: edges(points, crate::metrics::FIELD_FRACTION),
    }
}

/// The half-width of an enlarged panel for a beam whose field lies within
/// [`ZOOM_BELOW_DEG`] of the nadir on every curve: 1.5 × the widest field
/// edge, rounded up to 5°.
fn zoom_for(marks: &[AngleMarks]) -> Option<f64> {
    let widest = marks
        .iter()
        .map(|mk| {
            mk.field_edges_deg
                .map_or(f64::INFINITY, |(a, b)| a.abs().max(b.abs()))
        })
        .fold(0.0, f64::max);
    (widest > 0.0 && widest <= ZOOM_BELOW_DEG).then(|| (1.5 * widest / 5.0).ceil() * 5.0)
}

/// Field edges within this many degrees of the nadir on every curve make a
/// beam narrow enough for an enlarged panel (a 30° field is a sliver on a
/// 360° disc).
pub const ZOOM_BELOW_DEG: f64 = 15.0;

/// The polar diagram of `p`: one curve per plane pair (and one through the
/// maximum when no pair holds it), the true maximum marked and named, beam
/// and field edges per curve, and an enlarged panel for narrow beams.
#[must_use]
pub fn polar_diagram(p: &Photometry, sampler: &Sampler, spec: &DiagramSpec) -> PolarDiagram {
    let (scale, unit_name, note) = unit(p, spec.per_kilolumen);
    let kind = p.photometric_type();
    let (planes, max_on) = planes_with_maximum(p, spec);
    let curves: Vec<PolarCurve> = planes
        .iter()
        .map(|&c| PolarCurve {
            label: plane_label(kind, c),
            points: samples(sampler, c, scale),
            ..PolarCurve::default()
        })
        .collect();
    let max_marker = max_on
        .zip(true_maximum(p))
        .map(|((_, a), (_, _, v))| (a, v * scale));
    let angle_marks: Vec<AngleMarks> = curves
        .iter()
        .enumerate()
        .map(|(k, c)| marks_of(k, &c.points))
        .collect();
    let beam = crate::metrics::beam_angles(p);
    PolarDiagram {
        title: title(p, spec),
        subtitle: Some(subtitle(p, spec)),
        value_unit: unit_name.into(),
        half_labels: planes.iter().map(|&c| half_labels(kind, c)).collect(),
        zoom_half_deg: zoom_for(&angle_marks),
        curves,
        max_marker,
        max_label: max_place(p),
        beam_angle_deg: beam.map(|b| b.average_beam_deg),
        field_angle_deg: beam.map(|b| b.average_field_deg),
        angle_marks,
        notes: note.into_iter().collect(),
        mark_style: super::MarkStyle::Spokes,
    }
}

/// The isocandela diagram of `p` (street side toward `street_side_c_deg`)
/// in the unit the spec asks for: candela, or cd/klm with a caption line
/// saying what the values were normalised to (1000 lamp lumens, or the
/// luminaire flux for absolute photometry), as the polar and Cartesian
/// diagrams say it. The title is the luminaire's, else the spec's.
///
/// Refuses a non-finite angle with [`crate::Error::Argument`].
pub fn isocandela_plot(
    p: &Photometry,
    sampler: &Sampler,
    street_side_c_deg: f64,
    spec: &DiagramSpec,
) -> crate::error::Result<super::IsocandelaDiagram> {
    let (scale, unit_name, note) = unit(p, spec.per_kilolumen);
    let mut d = super::isocandela::isocandela_in(
        sampler,
        street_side_c_deg,
        &title(p, spec),
        scale,
        unit_name,
    )?;
    d.caption.extend(note);
    Ok(d)
}

/// One file of an overlay: its photometry, sampler and legend name.
#[derive(Debug, Clone, Copy)]
pub struct Overlaid<'a> {
    /// The legend name, e.g. the file name.
    pub name: &'a str,
    /// The photometry.
    pub photometry: &'a Photometry,
    /// Its sampler.
    pub sampler: &'a Sampler,
}

/// Polar curves of several files on one disc: a colour per file, a dash per
/// plane, named `file · plane`, each file's halves named in its colour; the
/// highest maximum marked; every curve's beam and field edges as dots on it
/// ([`MarkStyle::OnCurves`](super::MarkStyle::OnCurves)), with each file's
/// angles in the notes; an enlarged panel when every beam is narrow.
#[must_use]
pub fn polar_overlay(files: &[Overlaid<'_>], spec: &DiagramSpec) -> PolarDiagram {
    let mut d = PolarDiagram {
        title: spec.title.clone().unwrap_or_else(|| "comparison".into()),
        mark_style: super::MarkStyle::OnCurves,
        ..PolarDiagram::default()
    };
    let mut best: Option<(f64, f64, String)> = None;
    let mut units = Vec::new();
    for (i, f) in files.iter().enumerate() {
        let (scale, unit_name, note) = unit(f.photometry, spec.per_kilolumen);
        units.push(unit_name);
        d.notes.extend(note.map(|n| format!("{}: {n}", f.name)));
        let kind = f.photometry.photometric_type();
        let (planes, max_on) = planes_with_maximum(f.photometry, spec);
        let first = d.curves.len();
        for (j, &c) in planes.iter().enumerate() {
            d.curves.push(PolarCurve {
                label: format!("{} · {}", f.name, plane_label(kind, c)),
                points: samples(f.sampler, c, scale),
                style: CurveStyle {
                    colour: Some(i),
                    dash: Dash::nth(j),
                },
            });
            d.half_labels.push(half_labels(kind, c));
        }
        if let (Some((_, a)), Some((_, _, v))) = (max_on, true_maximum(f.photometry)) {
            let v = v * scale;
            if best.as_ref().is_none_or(|b| v > b.1) {
                let place = max_place(f.photometry).unwrap_or_default();
                best = Some((a, v, format!("{place} ({})", f.name)));
            }
        }
        let marks: Vec<AngleMarks> = (first..d.curves.len())
            .map(|k| marks_of(k, &d.curves[k].points))
            .collect();
        let width = |e: Option<(f64, f64)>| e.map(|(a, b)| format!("{:.1}°", (b - a).abs()));
        let beams: Vec<String> = marks
            .iter()
            .zip(&planes)
            .filter_map(|(mk, &q)| {
                let text = match (width(mk.beam_edges_deg), width(mk.field_edges_deg)) {
                    (Some(b), Some(f)) => format!("{b} / {f}"),
                    (Some(b), None) => b,
                    _ => return None,
                };
                Some(format!("{} {text}", plane_label(kind, q)))
            })
            .collect();
        if !beams.is_empty() {
            d.notes.insert(
                i.min(d.notes.len()),
                format!("{}: beam / field {}", f.name, beams.join(", ")),
            );
        }
        d.angle_marks.extend(marks);
    }
    d.zoom_half_deg = zoom_for(&d.angle_marks);
    units.dedup();
    d.value_unit = if units.len() == 1 {
        units[0].into()
    } else {
        "cd".into()
    };
    if let Some((a, v, place)) = best {
        d.max_marker = Some((a, v));
        d.max_label = Some(place);
    }
    let per_file = curves_per_file(&d.curves, files.len());
    d.subtitle = Some(format!(
        "{} files, planes in dashes: {}",
        files.len(),
        Dash::names(per_file)
    ));
    d
}

/// The most curves any one of `files` files has in an overlay (a file's
/// curves share its colour slot).
fn curves_per_file(curves: &[Curve], files: usize) -> usize {
    (0..files)
        .map(|i| curves.iter().filter(|c| c.style.colour == Some(i)).count())
        .max()
        .unwrap_or(1)
}

/// The signed-angle range of the plane at `c_deg` that `p` stores: for type
/// C the stored γ range of each half; for types B and A, the V or H range
/// (mirrored when it starts at 0), else ±90°.
fn stored_range(p: &Photometry, c_deg: f64) -> (f64, f64) {
    let v = p.vertical_angles();
    let h = p.horizontal_angles();
    let span = |a: &[f64]| (a[0], a[a.len() - 1]);
    let mirrored = |(lo, hi): (f64, f64)| if lo.abs() < 1e-9 { (-hi, hi) } else { (lo, hi) };
    match p.photometric_type() {
        PhotometricType::C => span(v),
        PhotometricType::B if same_c(c_deg, 0.0) || same_c(c_deg, 180.0) => mirrored(span(v)),
        PhotometricType::B if same_c(c_deg, 90.0) || same_c(c_deg, 270.0) => mirrored(span(h)),
        PhotometricType::A if same_c(c_deg, 0.0) || same_c(c_deg, 180.0) => mirrored(span(h)),
        PhotometricType::A if same_c(c_deg, 90.0) || same_c(c_deg, 270.0) => mirrored(span(v)),
        _ => (-90.0, 90.0),
    }
}

/// Points from `lo` to `hi` every [`CURVE_STEP_DEG`], both ends included.
fn steps(lo: f64, hi: f64) -> impl Iterator<Item = f64> {
    let n = ((hi - lo) / CURVE_STEP_DEG).ceil().max(1.0) as usize;
    (0..=n).map(move |i| (lo + CURVE_STEP_DEG * i as f64).min(hi))
}

/// The Cartesian curves of `p`: for type C each half-plane on its own
/// (C0, C180, C90, C270 …) against γ over the stored range; for types B and
/// A each plane against its signed angle over its stored range.
fn cartesian_curves(p: &Photometry, sampler: &Sampler, planes: &[f64], scale: f64) -> Vec<Curve> {
    let kind = p.photometric_type();
    let mut curves = Vec::new();
    for &c in planes {
        let (lo, hi) = stored_range(p, c);
        if kind == PhotometricType::C {
            for half in [c, c + 180.0] {
                let half = half.rem_euclid(360.0);
                if curves.iter().any(|(q, _): &(f64, Curve)| same_c(*q, half)) {
                    continue;
                }
                let points = steps(lo, hi)
                    .map(|g| (g, sampler.intensity_cgamma(half, g) * scale))
                    .collect();
                let curve = Curve {
                    label: format!("C{}", fmt_deg(half)),
                    points,
                    ..Curve::default()
                };
                curves.push((half, curve));
            }
        } else {
            let points = steps(lo, hi)
                .map(|t| (t, sampler.intensity(direction(c, t)) * scale))
                .collect();
            let curve = Curve {
                label: plane_label(kind, c),
                points,
                ..Curve::default()
            };
            curves.push((c.rem_euclid(360.0), curve));
        }
    }
    curves.into_iter().map(|(_, c)| c).collect()
}

fn x_label(kind: PhotometricType) -> &'static str {
    match kind {
        PhotometricType::C => "vertical angle γ from the nadir (degrees)",
        _ => "angle from the beam axis: V in the V plane, H in the H plane (degrees)",
    }
}

/// The union of the curves' x extents.
fn x_extent(curves: &[Curve]) -> Option<(f64, f64)> {
    curves
        .iter()
        .flat_map(|c| c.points.iter().map(|p| p.0))
        .filter(|x| x.is_finite())
        .fold(None, |acc, x| match acc {
            None => Some((x, x)),
            Some((a, b)) => Some((f64::min(a, x), f64::max(b, x))),
        })
}

/// Intensity against angle over the data's own range: type C half-planes
/// against γ, types B and A planes against their signed angle; the plane of
/// the maximum added as for [`polar_diagram`].
#[must_use]
pub fn cartesian_plot(p: &Photometry, sampler: &Sampler, spec: &DiagramSpec) -> CartesianPlot {
    let (scale, unit_name, note) = unit(p, spec.per_kilolumen);
    let (planes, _) = planes_with_maximum(p, spec);
    let curves = cartesian_curves(p, sampler, &planes, scale);
    let mut notes: Vec<String> = max_place(p)
        .into_iter()
        .map(|place| {
            format!(
                "max {} {unit_name} at {place}",
                ticks::format_thousands(p.max_candela().max(0.0) * scale)
            )
        })
        .collect();
    notes.extend(note);
    CartesianPlot {
        title: title(p, spec),
        subtitle: Some(subtitle(p, spec)),
        x_label: x_label(p.photometric_type()).into(),
        y_label: format!("luminous intensity ({unit_name})"),
        x_range: x_extent(&curves),
        curves,
        notes,
    }
}

/// Cartesian curves of several files on one plot: a colour per file, a dash
/// per half-plane (or plane), named `file · plane`, over the union of the
/// files' ranges.
#[must_use]
pub fn cartesian_overlay(files: &[Overlaid<'_>], spec: &DiagramSpec) -> CartesianPlot {
    let mut curves = Vec::new();
    let mut notes = Vec::new();
    let mut units = Vec::new();
    let mut kinds = Vec::new();
    for (i, f) in files.iter().enumerate() {
        let (scale, unit_name, note) = unit(f.photometry, spec.per_kilolumen);
        units.push(unit_name);
        kinds.push(f.photometry.photometric_type());
        notes.extend(note.map(|n| format!("{}: {n}", f.name)));
        for (j, mut c) in cartesian_curves(f.photometry, f.sampler, &spec.planes_deg, scale)
            .into_iter()
            .enumerate()
        {
            c.label = format!("{} · {}", f.name, c.label);
            c.style = CurveStyle {
                colour: Some(i),
                dash: Dash::nth(j),
            };
            curves.push(c);
        }
    }
    units.dedup();
    kinds.dedup();
    let unit_name = if units.len() == 1 { units[0] } else { "cd" };
    let x_label = match kinds.as_slice() {
        [k] => x_label(*k),
        _ => "angle from the nadir or the beam axis (degrees)",
    };
    let per_file = curves_per_file(&curves, files.len());
    CartesianPlot {
        title: spec.title.clone().unwrap_or_else(|| "comparison".into()),
        subtitle: Some(format!(
            "{} files, planes in dashes: {}",
            files.len(),
            Dash::names(per_file)
        )),
        x_label: x_label.into(),
        y_label: format!("luminous intensity ({unit_name})"),
        x_range: x_extent(&curves),
        curves,
        notes,
    }
}

/// An isolux map of illuminance computed on `plane` (values in plane
/// layout, `i` along u fastest, already in `unit_name`).
///
/// Axes are distances along u and v in metres; for a plane whose u and v
/// run along +x and +y they are the world x and y. Luminaire positions are
/// projected onto the plane along its normal.
#[must_use]
pub fn isolux_map(
    title: String,
    plane: &crate::illuminance::Plane,
    values: Vec<f64>,
    unit_name: &str,
    luminaires: &[DVec3],
    stats: &crate::illuminance::Stats,
) -> super::IsoluxMap {
    let (u, v) = (plane.u(), plane.v());
    let (lu, lv) = (u.length(), v.length());
    let (ud, vd) = (u / lu.max(f64::MIN_POSITIVE), v / lv.max(f64::MIN_POSITIVE));
    // An axis of the plane that runs along +x, +y or +z is labelled and
    // offset in world coordinates; any other direction by its distance.
    let world = |dir: DVec3, fallback: &str| -> (String, f64) {
        let o = plane.origin();
        if dir.abs_diff_eq(DVec3::X, 1e-9) {
            ("x (m)".into(), o.x)
        } else if dir.abs_diff_eq(DVec3::Y, 1e-9) {
            ("y (m)".into(), o.y)
        } else if dir.abs_diff_eq(DVec3::Z, 1e-9) {
            ("height z (m)".into(), o.z)
        } else {
            (format!("along {fallback} (m)"), 0.0)
        }
    };
    let ((x_label, x0), (y_label, y0)) = (world(ud, "u"), world(vd, "v"));
    let marks = luminaires
        .iter()
        .map(|l| {
            let d = *l - plane.origin();
            (x0 + d.dot(ud), y0 + d.dot(vd))
        })
        .filter(|&(x, y)| {
            x >= x0 - 1e-9 && x <= x0 + lu + 1e-9 && y >= y0 - 1e-9 && y <= y0 + lv + 1e-9
        })
        .collect();
    super::IsoluxMap {
        title,
        nx: plane.nu(),
        ny: plane.nv(),
        x_range_m: (x0, x0 + lu),
        y_range_m: (y0, y0 + lv),
        values,
        unit: unit_name.into(),
        luminaires: marks,
        caption: Some(format!(
            "Emin {:.1} {unit_name}   Eavg {:.1} {unit_name}   Emax {:.1} {unit_name}   U0 {:.2}   Ud {:.2}",
            stats.min, stats.avg, stats.max, stats.uniformity_u0, stats.uniformity_ud
        )),
        levels: None,
        axis_labels: Some((x_label, y_label)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn planes_pass_through_the_nadir_with_the_c_side_positive() {
        let p = crate::synth::from_fn(
            &crate::synth::Layout::uniform(5.0, crate::synth::HorizontalRange::Full, 15.0).unwrap(),
            |c, g| {
                if g <= 90.0 {
                    100.0 + 50.0 * c.to_radians().cos() * g.to_radians().sin()
                } else {
                    0.0
                }
            },
        )
        .unwrap();
        let s = Sampler::new(&p);
        let d = polar_diagram(&p, &s, &DiagramSpec::default());
        assert_eq!(d.curves[0].label, "C0–C180");
        assert_eq!(d.curves[1].label, "C90–C270");
        let at = |curve: &PolarCurve, theta: f64| {
            curve
                .points
                .iter()
                .find(|(t, _)| (t - theta).abs() < 1e-9)
                .unwrap()
                .1
        };
        // C0 side (θ = +60) is brighter than the C180 side (θ = −60).
        let c0 = &d.curves[0];
        assert!((at(c0, 60.0) - (100.0 + 50.0 * 60f64.to_radians().sin())).abs() < 1.0);
        assert!((at(c0, -60.0) - (100.0 - 50.0 * 60f64.to_radians().sin())).abs() < 1.0);
        assert!((at(c0, 0.0) - 100.0).abs() < 1e-6);
        // Nothing above the horizon.
        assert_eq!(at(c0, 120.0), 0.0);
    }

    #[test]
    fn isolux_axes_follow_the_plane() {
        use crate::illuminance::{Plane, Stats};
        let stats = Stats::of(&[1.0; 6]);
        let wall = Plane::new(
            DVec3::new(2.0, 9.0, 0.0),
            DVec3::new(4.0, 0.0, 0.0),
            DVec3::new(0.0, 0.0, 2.8),
            3,
            2,
        )
        .unwrap();
        let lum = [DVec3::new(3.0, 8.0, 2.8)];
        let m = isolux_map("w".into(), &wall, vec![1.0; 6], "lx", &lum, &stats);
        assert_eq!(m.axis_labels, Some(("x (m)".into(), "height z (m)".into())));
        assert_eq!((m.x_range_m, m.y_range_m), ((2.0, 6.0), (0.0, 2.8)));
        // The luminaire projects onto the wall at x = 3, z = 2.8.
        assert_eq!(m.luminaires, vec![(3.0, 2.8)]);
        let slanted = Plane::new(DVec3::ZERO, DVec3::new(1.0, 1.0, 0.0), DVec3::Z, 2, 2).unwrap();
        let m = isolux_map(
            "s".into(),
            &slanted,
            vec![1.0; 4],
            "lx",
            &[],
            &Stats::of(&[1.0; 4]),
        );
        assert_eq!(
            m.axis_labels,
            Some(("along u (m)".into(), "height z (m)".into()))
        );
        assert!((m.x_range_m.1 - 2f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn isocandela_in_cd_per_klm_scales_values_and_levels_and_says_so() {
        let p = crate::synth::warn_spot(2000.0, 4.0, 1.0).unwrap();
        let s = Sampler::new(&p);
        let street = crate::rating::roadway::DEFAULT_STREET_SIDE_C_DEG;
        let cd = isocandela_plot(&p, &s, street, &DiagramSpec::default()).unwrap();
        let spec = DiagramSpec {
            per_kilolumen: true,
            ..DiagramSpec::default()
        };
        let klm = isocandela_plot(&p, &s, street, &spec).unwrap();
        let f = 1000.0 / p.lamp_lumens().unwrap();
        for (a, b) in cd.values.iter().zip(&klm.values) {
            assert!((a * f - b).abs() <= 1e-9 * a.abs().max(1.0), "{a} {b}");
        }
        for (a, b) in cd.levels.iter().zip(&klm.levels) {
            assert!((a.0 * f - b.0).abs() <= 1e-9 * a.0, "{a:?} {b:?}");
            assert_eq!(a.1, b.1);
        }
        assert!(klm.caption.iter().any(|c| c.contains("lamp flux")));
        assert!(klm.caption[0].contains("cd/klm"), "{:?}", klm.caption);
        assert!(!cd.caption.iter().any(|c| c.contains("normalised")));
        assert_eq!(cd.trace, klm.trace);
    }

    /// Each file's curves have their halves named and their own beam and
    /// field edges, drawn as dots; a curve hidden under another of its file
    /// gets no dots, and the legend names only the plane it lies under.
    #[test]
    fn overlays_name_every_files_halves_and_mark_every_curve() {
        let a = crate::synth::warn_spot(1000.0, 2.0, 1.0).unwrap();
        let b = crate::synth::from_fn(
            &crate::synth::Layout::uniform(2.5, crate::synth::HorizontalRange::Full, 15.0).unwrap(),
            |c, g| {
                // cos² γ in C0–C180, cos¹⁰ γ in C90–C270.
                let n = 2.0 + 8.0 * c.to_radians().sin().powi(2);
                500.0 * g.to_radians().cos().max(0.0).powf(n)
            },
        )
        .unwrap();
        let (sa, sb) = (Sampler::new(&a), Sampler::new(&b));
        let files = [
            Overlaid {
                name: "a.ies",
                photometry: &a,
                sampler: &sa,
            },
            Overlaid {
                name: "b.ies",
                photometry: &b,
                sampler: &sb,
            },
        ];
        let d = polar_overlay(&files, &DiagramSpec::default());
        assert_eq!(d.mark_style, crate::plot::MarkStyle::OnCurves);
        assert_eq!(d.half_labels.len(), d.curves.len());
        assert_eq!(d.half_labels[2], ("C0".to_owned(), "C180".to_owned()));
        assert_eq!(d.half_labels[3], ("C90".to_owned(), "C270".to_owned()));
        // Every curve's edges, each from its own points.
        assert_eq!(d.angle_marks.len(), d.curves.len());
        for (k, mk) in d.angle_marks.iter().enumerate() {
            assert_eq!(mk.curve, k);
            let want = edges(&d.curves[k].points, crate::metrics::BEAM_FRACTION);
            assert_eq!(mk.beam_edges_deg, want, "curve {k}");
        }
        let (a0, a1) = d.angle_marks[0].beam_edges_deg.unwrap();
        let beam_a = crate::metrics::beam_angles(&a).unwrap().average_beam_deg;
        assert!(((a1 - a0) - beam_a).abs() < 0.5, "{a0} {a1} {beam_a}");
        // b is wider in C0–C180 than in C90–C270.
        let width = |k: usize| {
            let (x, y) = d.angle_marks[k].beam_edges_deg.unwrap();
            y - x
        };
        assert!(width(2) > width(3) + 5.0, "{} {}", width(2), width(3));
        // The Cartesian overlay tells a file's four half-planes apart.
        let c = cartesian_overlay(&files, &DiagramSpec::default());
        let dashes: Vec<crate::plot::Dash> = c.curves[..4].iter().map(|c| c.style.dash).collect();
        assert!(
            (0..4).all(|i| (0..i).all(|j| dashes[i] != dashes[j])),
            "{dashes:?}"
        );
        assert!(
            c.subtitle
                .as_deref()
                .is_some_and(|s| s.ends_with("solid, dashed, dotted, dash-dot")),
            "{:?}",
            c.subtitle
        );
        // The angles go to the notes, per file, not to the caption.
        assert!(d.caption().iter().all(|l| !l.contains("beam")));
        assert!(
            d.notes
                .iter()
                .any(|n| n.starts_with("a.ies: beam / field C0–C180"))
        );
        assert!(
            d.notes
                .iter()
                .any(|n| n.starts_with("b.ies: beam / field C0–C180"))
        );
        // The drawing: each file's halves on one line in its colour, the
        // dot legend, and a's second plane (the same as its first) hidden.
        let svg = d.render_svg(&crate::plot::PlotOptions::default()).unwrap();
        let lines: Vec<&str> = svg.lines().map(str::trim).collect();
        assert_eq!(lines.iter().filter(|l| **l == "C0 · C90 →").count(), 2);
        assert_eq!(lines.iter().filter(|l| **l == "← C180 · C270").count(), 2);
        assert!(lines.contains(&"beam edge (50 %)") && lines.contains(&"field edge (10 %)"));
        assert!(
            lines.contains(&"a.ies · C90–C270 (hidden under C0–C180)"),
            "{lines:?}"
        );
        // Dots: two beam and two field edges for each of the three drawn
        // curves, filled ones in the curves' colours.
        let dots = svg.matches("<circle").count();
        assert!(dots >= 12, "{dots} circles");
    }

    #[test]
    fn per_kilolumen_divides_by_lamp_lumens() {
        let p = crate::synth::isotropic(2000.0, 5.0).unwrap();
        let s = Sampler::new(&p);
        let spec = DiagramSpec {
            per_kilolumen: true,
            ..DiagramSpec::default()
        };
        let d = polar_diagram(&p, &s, &spec);
        assert_eq!(d.value_unit, "cd/klm");
        let v = d.curves[0].points[100].1;
        let expected = 1000.0 / (4.0 * std::f64::consts::PI);
        assert!((v - expected).abs() < 1e-6 * expected, "{v} vs {expected}");
    }
}
