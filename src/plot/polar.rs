//! Polar intensity diagrams in the data-sheet layout: nadir at the bottom.
//!
//! A point is a signed angle from nadir in degrees (−180..=180) and a value.
//! Positive angles are drawn to the right of the vertical axis, negative ones
//! (the opposite half-plane, e.g. C180 of a C0–C180 curve) to the left; 0° is
//! straight down and ±180° straight up. In plot space (unit disc, y up) a
//! point `(γ, v)` lands at `(v/R · sin γ, −v/R · cos γ)`, where `R` is the
//! value of the outer ring.

use plotters::coord::Shift;
use plotters::element::{Circle, DashedPathElement, PathElement, Rectangle};
use plotters::prelude::{DrawingArea, DrawingBackend};
use plotters::style::Color;
use plotters::style::text_anchor::{HPos, VPos};

use super::frame::{self, Entry, Metrics, Stroke};
use super::style;
use super::ticks::{self, DEFAULT_TICKS};
use super::{Draw, PlotOptions, Surface, drawing_error, output_methods};
use crate::error::Result;

/// Angle between labelled radial lines, degrees.
const MAJOR_SPOKE_DEG: u32 = 30;
/// Angle between unlabelled radial lines, degrees.
const MINOR_SPOKE_DEG: u32 = 15;

/// One curve of a polar diagram, for example the C0–C180 plane: a
/// [`Curve`](super::Curve) whose points are `(signed angle from nadir in
/// degrees, value)`; negative angles are the opposite half-plane, drawn to
/// the left.
pub type PolarCurve = super::Curve;

/// A polar intensity diagram with its annotations.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PolarDiagram {
    /// Heading, e.g. the luminaire name.
    pub title: String,
    /// Second heading line, e.g. the manufacturer and file.
    pub subtitle: Option<String>,
    /// The unit of the values, `"cd"` or `"cd/klm"`, written on the rings.
    pub value_unit: String,
    /// The curves, drawn in order with the theme's colours.
    pub curves: Vec<PolarCurve>,
    /// The maximum to mark: `(signed angle in degrees, value)`.
    pub max_marker: Option<(f64, f64)>,
    /// Where the maximum is, in words for the callout, e.g. `"C 170°, γ 65°"`.
    pub max_label: Option<String>,
    /// The full beam angle (50 % of maximum), marked at ±beam/2 when
    /// [`PolarDiagram::angle_marks`] is empty.
    pub beam_angle_deg: Option<f64>,
    /// The full field angle (10 % of maximum), marked at ±field/2 when
    /// [`PolarDiagram::angle_marks`] is empty.
    pub field_angle_deg: Option<f64>,
    /// Beam and field edges of individual curves, drawn in their colours
    /// (and then in place of the symmetric pair above).
    pub angle_marks: Vec<AngleMarks>,
    /// The names of each curve's halves, `(positive side, negative side)`,
    /// e.g. `("C0", "C180")`, listed in the lower corners; by curve index.
    pub half_labels: Vec<(String, String)>,
    /// The half-width in degrees of an enlarged panel of the beam around
    /// the nadir, for beams too narrow to read on the full disc. By default
    /// none.
    pub zoom_half_deg: Option<f64>,
    /// Lines of notes below the caption (e.g. how values were normalised).
    pub notes: Vec<String>,
    /// How [`PolarDiagram::angle_marks`] are drawn. By default
    /// [`MarkStyle::Spokes`].
    pub mark_style: MarkStyle,
}

/// How the beam and field edges of the curves are drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MarkStyle {
    /// Spokes from the centre to the outer ring in the curve's colour,
    /// dashed at the beam edges and dotted at the field edges, and each
    /// curve's angles in the caption: for a few curves of one file.
    #[default]
    Spokes,
    /// Dots on the curves where they fall to 50 % (filled) and 10 % (open)
    /// of their maximum, and no angles in the caption (the notes carry
    /// them): for overlays, where a spoke per edge and curve would hide the
    /// curves.
    OnCurves,
}

/// The beam and field edges of one curve of a polar diagram.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AngleMarks {
    /// The index of the curve in [`PolarDiagram::curves`].
    pub curve: usize,
    /// The signed angles where the curve falls to 50 % of its maximum.
    pub beam_edges_deg: Option<(f64, f64)>,
    /// The signed angles where the curve falls to 10 % of its maximum.
    pub field_edges_deg: Option<(f64, f64)>,
}

/// Relative difference (of the outer ring value) below which a curve is
/// drawn over, and hidden by, an earlier one: half a percent, about a pixel
/// on a 500-pixel disc.
pub const HIDDEN_TOLERANCE: f64 = 0.005;

/// Values from which ring labels are written in thousands (`kcd`).
const KILO_FROM: f64 = 100_000.0;

/// Where a polar diagram's curves land in plot space.
#[derive(Debug, Clone, PartialEq)]
pub struct PolarLayout {
    /// The value of the outer ring, a whole number of `ring_step`s.
    pub radius_max: f64,
    /// The value between rings (a nice 1, 2, 2.5 or 5 × 10ⁿ).
    pub ring_step: f64,
    /// Each curve's points in the unit disc (y up, nadir at (0, −1)).
    pub curves: Vec<Vec<(f64, f64)>>,
}

/// Maps `(signed angle in degrees, value)` points into the unit disc of a
/// diagram whose outer ring is `radius_max`.
///
/// Points are ordered by angle (stable) and land at
/// `(v/R · sin γ, −v/R · cos γ)`: nadir down, positive angles right. Points
/// with a non-finite angle or value are dropped, negative values are drawn at
/// the centre, and a non-positive or non-finite `radius_max` gives no points.
#[must_use]
pub fn project(points: &[(f64, f64)], radius_max: f64) -> Vec<(f64, f64)> {
    if !(radius_max.is_finite() && radius_max > 0.0) {
        return Vec::new();
    }
    let mut sorted: Vec<(f64, f64)> = points
        .iter()
        .copied()
        .filter(|(a, v)| a.is_finite() && v.is_finite())
        .collect();
    sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
    sorted
        .into_iter()
        .map(|(a, v)| {
            let r = v.max(0.0) / radius_max;
            let (sin, cos) = a.to_radians().sin_cos();
            (r * sin, -r * cos)
        })
        .collect()
}

impl PolarDiagram {
    /// The ring scale and the projected curves.
    ///
    /// The outer ring is the largest finite value of the curves and the
    /// maximum marker, rounded up to a nice step giving at most five rings;
    /// without any positive value the scale is 0..1.
    #[must_use]
    pub fn layout(&self) -> PolarLayout {
        let peak = self
            .curves
            .iter()
            .flat_map(|c| c.points.iter().map(|p| p.1))
            .chain(self.max_marker.map(|m| m.1))
            .filter(|v| v.is_finite())
            .fold(0.0f64, f64::max);
        let peak = if peak > 0.0 { peak } else { 1.0 };
        let ring_step = ticks::nice_step(peak, DEFAULT_TICKS);
        let radius_max = ticks::ceil_to(peak, ring_step);
        let curves = self
            .curves
            .iter()
            .map(|c| project(&c.points, radius_max))
            .collect();
        PolarLayout {
            radius_max,
            ring_step,
            curves,
        }
    }

    /// The caption lines: beam and field angles (per marked curve, else the
    /// overall pair) and the maximum with where it is.
    #[must_use]
    pub fn caption(&self) -> Vec<String> {
        let angle = |a: Option<f64>| a.filter(|a| a.is_finite()).map(|a| format!("{a:.1}°"));
        let pair = |b: Option<String>, f: Option<String>| match (b, f) {
            (Some(b), Some(f)) => Some(format!("beam {b}, field {f}")),
            (Some(b), None) => Some(format!("beam {b}")),
            (None, Some(f)) => Some(format!("field {f}")),
            (None, None) => None,
        };
        let mut lines = Vec::new();
        if self.mark_style == MarkStyle::OnCurves {
            // The notes give the angles, per file.
        } else if self.angle_marks.is_empty() {
            lines.extend(pair(
                angle(self.beam_angle_deg),
                angle(self.field_angle_deg),
            ));
        } else {
            let width = |e: Option<(f64, f64)>| angle(e.map(|(a, b)| (b - a).abs()));
            let parts: Vec<String> = self
                .angle_marks
                .iter()
                .filter_map(|mk| {
                    let name = self.curves.get(mk.curve)?.label.as_str();
                    let text = pair(width(mk.beam_edges_deg), width(mk.field_edges_deg))?;
                    Some(format!("{name}: {text}"))
                })
                .collect();
            // Two to a line.
            for chunk in parts.chunks(2) {
                lines.push(chunk.join("   "));
            }
        }
        if let Some((a, v)) = self
            .max_marker
            .filter(|(a, v)| a.is_finite() && v.is_finite())
        {
            let place = self.max_label.clone().unwrap_or_else(|| format!("{a:.1}°"));
            lines.push(format!(
                "max {} {} at {place}",
                ticks::format_thousands(v),
                self.value_unit,
            ));
        }
        lines
    }

    /// For each curve, the earlier curve that hides it: the same angles and
    /// values within [`HIDDEN_TOLERANCE`] of the outer ring everywhere.
    #[must_use]
    pub fn hidden_curves(&self) -> Vec<Option<usize>> {
        let r = self.layout().radius_max;
        hidden_under(&self.curves, r * HIDDEN_TOLERANCE)
    }

    /// The marks to draw as dots: each with its curve and the curve's value
    /// at an angle (linear between its points), skipping hidden curves.
    #[allow(clippy::type_complexity)]
    fn marks_on_curves<'a>(
        &'a self,
        hidden: &'a [Option<usize>],
    ) -> impl Iterator<
        Item = (
            &'a AngleMarks,
            &'a PolarCurve,
            impl Fn(f64) -> Option<f64> + 'a,
        ),
    > + 'a {
        self.angle_marks.iter().filter_map(move |mk| {
            let c = self.curves.get(mk.curve)?;
            if hidden.get(mk.curve).is_some_and(Option::is_some) {
                return None;
            }
            Some((mk, c, move |a: f64| value_at(&c.points, a)))
        })
    }

    /// The text of ring `value` (rings `step` apart, outer ring `outer`):
    /// thousands separated, in thousands (`k` before the unit) from 100 000.
    #[must_use]
    pub fn ring_label(value: f64, step: f64, outer: f64, unit: &str) -> (String, String) {
        if outer >= KILO_FROM {
            (
                ticks::group_thousands(&ticks::format_with_step(value / 1000.0, step / 1000.0)),
                format!("k{unit}"),
            )
        } else {
            (
                ticks::group_thousands(&ticks::format_with_step(value, step)),
                unit.to_owned(),
            )
        }
    }
}

/// The value of the curve through `points` (in any order) at `angle`,
/// linear between the two points around it; `None` outside them.
fn value_at(points: &[(f64, f64)], angle: f64) -> Option<f64> {
    if !angle.is_finite() {
        return None;
    }
    let mut below: Option<(f64, f64)> = None;
    let mut above: Option<(f64, f64)> = None;
    for &(a, v) in points
        .iter()
        .filter(|(a, v)| a.is_finite() && v.is_finite())
    {
        if a <= angle && below.is_none_or(|b| a > b.0) {
            below = Some((a, v));
        }
        if a >= angle && above.is_none_or(|b| a < b.0) {
            above = Some((a, v));
        }
    }
    let ((a0, v0), (a1, v1)) = (below?, above?);
    if a1 - a0 <= 0.0 {
        return Some(v0);
    }
    Some(v0 + (v1 - v0) * (angle - a0) / (a1 - a0))
}

/// For each curve, the first earlier curve with the same angles whose values
/// are all within `tolerance` of its own.
pub(crate) fn hidden_under(curves: &[super::Curve], tolerance: f64) -> Vec<Option<usize>> {
    let same = |a: &super::Curve, b: &super::Curve| {
        a.points.len() == b.points.len()
            && !a.points.is_empty()
            && a.points.iter().zip(&b.points).all(|(p, q)| {
                (p.0 - q.0).abs() < 1e-9
                    && (!(p.1.is_finite() && q.1.is_finite()) || (p.1 - q.1).abs() <= tolerance)
            })
    };
    curves
        .iter()
        .enumerate()
        .map(|(k, c)| (0..k).find(|&j| same(&curves[j], c)))
        .collect()
}

/// Legend entries for `curves`, each hidden one saying under which it lies.
pub(crate) fn entries_with_hidden(
    palette: &style::Palette,
    curves: &[super::Curve],
    hidden: &[Option<usize>],
) -> Vec<Entry> {
    let mut entries = frame::curve_entries(palette, curves);
    for (e, h) in entries.iter_mut().zip(hidden) {
        if let Some(j) = h {
            // In an overlay (`file · plane`) a curve hidden under another
            // of its own file names only the plane.
            let under = &curves[*j].label;
            let under = match (e.label.split_once(" · "), under.split_once(" · ")) {
                (Some((a, _)), Some((b, plane))) if a == b => plane,
                _ => under.as_str(),
            };
            e.label = format!("{} (hidden under {under})", e.label);
        }
    }
    entries
}

/// Pixel geometry of the disc.
struct Disc {
    cx: f64,
    cy: f64,
    radius: f64,
}

impl Disc {
    /// The pixel of a unit-disc point.
    fn pixel(&self, (x, y): (f64, f64)) -> (i32, i32) {
        (
            (self.cx + x * self.radius).round() as i32,
            (self.cy - y * self.radius).round() as i32,
        )
    }

    /// The pixel at signed angle `deg` and unit radius `r`.
    fn at(&self, deg: f64, r: f64) -> (i32, i32) {
        let (sin, cos) = deg.to_radians().sin_cos();
        self.pixel((r * sin, -r * cos))
    }
}

impl Draw for PolarDiagram {
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        options: &PlotOptions,
        surface: Surface<'_>,
    ) -> Result<()> {
        let m = Metrics::new(options, surface.pixel_ratio());
        let palette = options.theme.palette();
        let top = frame::header(root, &m, &palette, &self.title, self.subtitle.as_deref())?;
        let hidden = self.hidden_curves();
        let mut entries = entries_with_hidden(&palette, &self.curves, &hidden);
        let has_marks = !self.angle_marks.is_empty()
            || [self.beam_angle_deg, self.field_angle_deg]
                .iter()
                .any(|a| a.is_some_and(|a| a.is_finite() && a > 0.0));
        if has_marks && self.mark_style == MarkStyle::OnCurves {
            for (name, filled) in [("beam edge (50 %)", true), ("field edge (10 %)", false)] {
                entries.push(Entry {
                    label: name.to_owned(),
                    color: palette.text,
                    stroke: Stroke::Solid,
                    dot: Some(filled),
                });
            }
        } else if has_marks {
            for (name, stroke) in [("beam", Stroke::Dashed), ("field", Stroke::Dotted)] {
                entries.push(Entry {
                    label: name.to_owned(),
                    color: palette.accent,
                    stroke,
                    dot: None,
                });
            }
        }
        let mut lines = self.caption();
        lines.extend(self.notes.iter().cloned());
        let bottom = frame::footer(root, &m, &palette, &lines)?;
        let legend_h = frame::legend_height(root, &m, &palette, &entries, m.width - 2 * m.margin());
        let legend_top = bottom - legend_h - m.px(6.0);
        frame::legend(root, &m, &palette, &entries, legend_top)?;

        // The disc fills what is left, with room for the angle labels.
        let tick = style::text(m.tick(), &palette.muted);
        let (label_w, label_h) = frame::text_size(root, "180°", &tick);
        let pad = f64::from(label_w.max(label_h)) * 0.8 + f64::from(m.px(10.0));
        let area_top = f64::from(top);
        let area_bottom = f64::from(legend_top - m.px(8.0));
        let half_h = (area_bottom - area_top) / 2.0 - pad;
        let half_w = f64::from(m.width) / 2.0 - f64::from(m.margin()) - pad;
        let disc = Disc {
            cx: f64::from(m.width) / 2.0,
            cy: (area_top + area_bottom) / 2.0,
            radius: half_h.min(half_w).max(1.0),
        };
        let layout = self.layout();
        draw_grid(root, &m, &palette, &disc, &layout)?;
        if self.angle_marks.is_empty() {
            draw_angle_marks(
                root,
                &m,
                &palette,
                &disc,
                self.beam_angle_deg,
                self.field_angle_deg,
            )?;
        } else if self.mark_style == MarkStyle::Spokes {
            for mk in &self.angle_marks {
                let Some(c) = self.curves.get(mk.curve) else {
                    continue;
                };
                // A hidden curve's marks are those of the curve over it,
                // which are drawn in its colour.
                if hidden.get(mk.curve).is_some_and(Option::is_some) {
                    continue;
                }
                let colour = palette.curve(c.colour_index(mk.curve));
                for (edges, dash) in [
                    (mk.beam_edges_deg, Stroke::Dashed),
                    (mk.field_edges_deg, Stroke::Dotted),
                ] {
                    let Some((e0, e1)) = edges.filter(|(a, b)| a.is_finite() && b.is_finite())
                    else {
                        continue;
                    };
                    for e in [e0, e1] {
                        let pts = vec![disc.at(0.0, 0.0), disc.at(e, 1.0)];
                        frame::polyline(root, &m, pts, colour, m.stroke(1.5), dash)?;
                    }
                }
            }
        }

        let width = m.stroke(3.0);
        for (k, (c, pts)) in self.curves.iter().zip(&layout.curves).enumerate() {
            // A hidden curve is not drawn, so the one the legend names stays on top.
            if hidden.get(k).is_some_and(Option::is_some) {
                continue;
            }
            let pixels: Vec<(i32, i32)> = pts.iter().map(|&p| disc.pixel(p)).collect();
            let colour = palette.curve(c.colour_index(k));
            frame::polyline(root, &m, pixels, colour, width, c.style.dash)?;
        }
        if self.mark_style == MarkStyle::OnCurves {
            for (mk, c, value_at) in self.marks_on_curves(&hidden) {
                let colour = palette.curve(c.colour_index(mk.curve));
                for (edges, filled) in [(mk.beam_edges_deg, true), (mk.field_edges_deg, false)] {
                    for e in edges.into_iter().flat_map(|(a, b)| [a, b]) {
                        let Some(v) = value_at(e) else { continue };
                        let at = disc.at(e, v.max(0.0) / layout.radius_max);
                        frame::dot(root, &m, &palette, at, colour, filled)?;
                    }
                }
            }
        }
        let max = self
            .max_marker
            .filter(|(a, v)| a.is_finite() && v.is_finite());
        if let Some((a, v)) = max {
            let p = disc.at(a, v.max(0.0) / layout.radius_max);
            root.draw(&Circle::new(
                p,
                m.px(7.0).max(2),
                palette.text.stroke_width(width),
            ))
            .map_err(drawing_error)?;
        }
        draw_half_labels(root, &m, &palette, &disc, self)?;
        let zoom = self.zoom_half_deg.filter(|z| z.is_finite() && *z > 0.0);
        let ray = ring_label_ray(&layout, zoom.is_some());
        draw_ring_labels(root, &m, &palette, &disc, &layout, &self.value_unit, ray)?;
        if let Some(half) = zoom {
            draw_zoom(root, &m, &palette, &disc, self, &layout, half.min(90.0))?;
        }
        Ok(())
    }
}

/// The signed angle of the ray the ring labels go along: of the rays
/// between the spokes in the upper half, the one the curves reach least
/// (right-hand ones only when the zoomed panel takes the upper left).
fn ring_label_ray(layout: &PolarLayout, zoom: bool) -> f64 {
    let candidates: Vec<f64> = if zoom {
        // Right of the top only: the panel holds the upper left.
        vec![172.5, 157.5, 142.5, 127.5, 112.5]
    } else {
        [172.5, 157.5, 142.5, 127.5, 112.5]
            .into_iter()
            .flat_map(|a: f64| [a, -a])
            .collect()
    };
    let reach = |ray: f64| {
        let (s, c) = ray.to_radians().sin_cos();
        let dir = (s, -c);
        layout
            .curves
            .iter()
            .flatten()
            .filter(|p| {
                let r = p.0.hypot(p.1);
                r > 1e-9 && (p.0 * dir.0 + p.1 * dir.1) / r > 0.97
            })
            .map(|p| p.0.hypot(p.1))
            .fold(0.0, f64::max)
    };
    candidates
        .into_iter()
        .map(|a| (a, reach(a)))
        .fold((f64::NAN, f64::INFINITY), |best, (a, r)| {
            if r < best.1 - 0.02 { (a, r) } else { best }
        })
        .0
}

/// The names of the curves' halves in their colours: the positive sides in
/// the lower right corner, the negative ones in the lower left.
fn draw_half_labels<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    m: &Metrics,
    palette: &style::Palette,
    disc: &Disc,
    d: &PolarDiagram,
) -> Result<()> {
    let (_, h) = frame::text_size(root, "C0", &style::text(m.tick(), &palette.text));
    let line = h + m.px(4.0);
    // One line per colour: the curves of one file in an overlay share a
    // colour, and their halves one line, in the order of their dashes.
    let mut groups: Vec<(usize, String, String)> = Vec::new();
    for (k, (pos, neg)) in d.half_labels.iter().enumerate().take(d.curves.len()) {
        let colour = d.curves[k].colour_index(k);
        match groups.last_mut() {
            Some((c, p, n)) if *c == colour => {
                p.push_str(" · ");
                p.push_str(pos);
                n.push_str(" · ");
                n.push_str(neg);
            }
            _ => groups.push((colour, pos.clone(), neg.clone())),
        }
    }
    let n = groups.len() as i32;
    // Out at the canvas's corners, clear of the angle labels near the disc
    // (overlays' lines are long), or at the disc's sides when it is narrow.
    let left = ((disc.cx - disc.radius).round() as i32).min(m.margin() * 2);
    let right = ((disc.cx + disc.radius).round() as i32).max(m.width - m.margin() * 2);
    let bottom = (disc.cy + disc.radius).round() as i32;
    for (k, (colour, pos, neg)) in groups.iter().enumerate() {
        let colour = palette.curve(*colour);
        let text = style::text(m.tick(), &colour);
        let y = bottom - (n - k as i32 - 1) * line;
        frame::label(
            root,
            &format!("{pos} →"),
            (right, y),
            &text,
            (HPos::Right, VPos::Bottom),
        )?;
        frame::label(
            root,
            &format!("← {neg}"),
            (left, y),
            &text,
            (HPos::Left, VPos::Bottom),
        )?;
    }
    Ok(())
}

/// An enlarged panel of the beam over the upper left quarter of the disc:
/// intensity against the signed angle within ±`half` degrees, on the disc's
/// value scale (its rings as the value axis, labelled as the disc's are,
/// the unit on the top one), with the beam and field edges.
fn draw_zoom<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    m: &Metrics,
    palette: &style::Palette,
    disc: &Disc,
    d: &PolarDiagram,
    layout: &PolarLayout,
    half: f64,
) -> Result<()> {
    let r = disc.radius;
    // Out to the canvas margin on the left, so that the panel covers the
    // 120° and 150° labels whole rather than leaving a digit showing.
    let angle_tick = style::text(m.tick(), &palette.muted);
    let (aw, ah) = frame::text_size(root, "150°", &angle_tick);
    let label_reach = f64::from(aw) + f64::from(ah) * 0.9 + f64::from(m.px(6.0));
    let x0 = (disc.cx - r - label_reach).max(f64::from(m.margin()));
    let x1 = disc.cx - r * 0.08;
    let (y0, y1) = (disc.cy - r * 1.02, disc.cy - r * 0.2);
    let tick = style::text(m.tick() * 0.85, &palette.muted);
    let (_, th) = frame::text_size(root, "0°", &tick);
    let th = f64::from(th);
    // The value axis: the disc's rings, every one or every other.
    let rings = ring_count(layout);
    let every = if rings > 6 { 2 } else { 1 };
    let values: Vec<(f64, String)> = (0..=rings)
        .filter(|k| k % every == 0 || *k == rings)
        .map(|k| {
            let value = f64::from(k) * layout.ring_step;
            let (text, unit) =
                PolarDiagram::ring_label(value, layout.ring_step, layout.radius_max, &d.value_unit);
            let text = if k == rings && !unit.is_empty() {
                format!("{text} {unit}")
            } else {
                text
            };
            (value, text)
        })
        .collect();
    let label_w = values
        .iter()
        .map(|(_, t)| frame::text_size(root, t, &tick).0)
        .max()
        .map_or(0.0, f64::from);
    // The plot inside the panel, with room for the labels.
    let (px0, px1) = (x0 + label_w + th * 0.8, x1 - th * 1.2);
    let (py0, py1) = (y0 + th * 1.8, y1 - th * 1.8);
    if px1 - px0 < 10.0 || py1 - py0 < 10.0 {
        return Ok(());
    }
    let rect = [
        (x0.round() as i32, y0.round() as i32),
        (x1.round() as i32, y1.round() as i32),
    ];
    root.draw(&Rectangle::new(rect, palette.background.filled()))
        .map_err(drawing_error)?;
    root.draw(&Rectangle::new(
        rect,
        palette.grid.stroke_width(m.stroke(1.0)),
    ))
    .map_err(drawing_error)?;
    let to_px = |a: f64, v: f64| {
        (
            (px0 + (a + half) / (2.0 * half) * (px1 - px0)).round() as i32,
            (py1 - (v / layout.radius_max).clamp(0.0, 1.0) * (py1 - py0)).round() as i32,
        )
    };
    for (value, text) in &values {
        let (x, y) = to_px(-half, *value);
        if *value > 0.0 {
            root.draw(&PathElement::new(
                vec![(x, y), to_px(half, *value)],
                palette.grid_minor.stroke_width(m.stroke(1.0)),
            ))
            .map_err(drawing_error)?;
        }
        frame::label(
            root,
            text,
            (x - m.px(4.0), y),
            &tick,
            (HPos::Right, VPos::Center),
        )?;
    }
    // Axis and ticks at −half, 0, +half.
    root.draw(&PathElement::new(
        vec![to_px(-half, 0.0), to_px(half, 0.0)],
        palette.text.stroke_width(m.stroke(1.0)),
    ))
    .map_err(drawing_error)?;
    for a in [-half, -half / 2.0, 0.0, half / 2.0, half] {
        let (x, y) = to_px(a, 0.0);
        root.draw(&PathElement::new(
            vec![(x, y), to_px(a, layout.radius_max)],
            palette.grid_minor.stroke_width(m.stroke(1.0)),
        ))
        .map_err(drawing_error)?;
        let step = if (half / 2.0).fract() == 0.0 {
            1.0
        } else {
            0.5
        };
        let text = format!("{}°", ticks::format_with_step(a.abs(), step));
        frame::label(
            root,
            &text,
            (x, y + m.px(4.0)),
            &tick,
            (HPos::Center, VPos::Top),
        )?;
    }
    frame::label(
        root,
        &format!("beam enlarged, ±{}°", ticks::format_with_step(half, 0.5)),
        (((px0 + px1) / 2.0) as i32, (y0 + th * 0.4) as i32),
        &tick,
        (HPos::Center, VPos::Top),
    )?;
    for mk in d
        .angle_marks
        .iter()
        .filter(|_| d.mark_style == MarkStyle::Spokes)
    {
        let Some(c) = d.curves.get(mk.curve) else {
            continue;
        };
        let colour = palette.curve(c.colour_index(mk.curve));
        for (edges, dash) in [
            (mk.beam_edges_deg, Stroke::Dashed),
            (mk.field_edges_deg, Stroke::Dotted),
        ] {
            for e in edges.into_iter().flat_map(|(a, b)| [a, b]) {
                if e.abs() <= half {
                    let pts = vec![to_px(e, 0.0), to_px(e, layout.radius_max)];
                    frame::polyline(root, m, pts, colour, m.stroke(1.0), dash)?;
                }
            }
        }
    }
    for (k, c) in d.curves.iter().enumerate() {
        let mut pts: Vec<(f64, f64)> = c
            .points
            .iter()
            .copied()
            .filter(|(a, v)| a.is_finite() && v.is_finite() && a.abs() <= half)
            .collect();
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        let pixels = pts.iter().map(|&(a, v)| to_px(a, v)).collect();
        frame::polyline(
            root,
            m,
            pixels,
            palette.curve(c.colour_index(k)),
            m.stroke(2.0),
            c.style.dash,
        )?;
    }
    if d.mark_style == MarkStyle::OnCurves {
        let hidden = d.hidden_curves();
        for (mk, c, value_at) in d.marks_on_curves(&hidden) {
            let colour = palette.curve(c.colour_index(mk.curve));
            for (edges, filled) in [(mk.beam_edges_deg, true), (mk.field_edges_deg, false)] {
                for e in edges.into_iter().flat_map(|(a, b)| [a, b]) {
                    if let Some(v) = value_at(e).filter(|_| e.abs() <= half) {
                        frame::dot(root, m, palette, to_px(e, v), colour, filled)?;
                    }
                }
            }
        }
    }
    Ok(())
}

/// The number of labelled rings (1 to 20).
fn ring_count(layout: &PolarLayout) -> u32 {
    (layout.radius_max / layout.ring_step)
        .round()
        .clamp(1.0, 20.0) as u32
}

/// Rings and radial lines with angle labels.
fn draw_grid<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    m: &Metrics,
    palette: &style::Palette,
    disc: &Disc,
    layout: &PolarLayout,
) -> Result<()> {
    let thin = m.stroke(1.0);
    let rings = (layout.radius_max / layout.ring_step)
        .round()
        .clamp(1.0, 20.0) as u32;
    let circle =
        |r: f64| -> Vec<(i32, i32)> { (0..=360).map(|d| disc.at(f64::from(d), r)).collect() };
    for k in 1..=rings * 2 {
        let r = f64::from(k) / f64::from(rings * 2);
        let color = if k % 2 == 0 {
            palette.grid
        } else {
            palette.grid_minor
        };
        root.draw(&PathElement::new(circle(r), color.stroke_width(thin)))
            .map_err(drawing_error)?;
    }
    for deg in (0..360).step_by(MINOR_SPOKE_DEG as usize) {
        let color = if deg % MAJOR_SPOKE_DEG == 0 {
            palette.grid
        } else {
            palette.grid_minor
        };
        let spoke = vec![disc.at(0.0, 0.0), disc.at(f64::from(deg), 1.0)];
        root.draw(&PathElement::new(spoke, color.stroke_width(thin)))
            .map_err(drawing_error)?;
    }
    // The outer ring in the text colour frames the disc.
    root.draw(&PathElement::new(
        circle(1.0),
        palette.grid.stroke_width(thin * 2),
    ))
    .map_err(drawing_error)?;

    let tick = style::text(m.tick(), &palette.muted);
    let (_, th) = frame::text_size(root, "0°", &tick);
    for deg in (0..360).step_by(MAJOR_SPOKE_DEG as usize) {
        let signed = if deg > 180 {
            f64::from(deg) - 360.0
        } else {
            f64::from(deg)
        };
        let text = format!("{}°", signed.abs());
        let (sin, cos) = signed.to_radians().sin_cos();
        let offset = f64::from(th) * 0.9 + f64::from(m.px(6.0));
        let (x, y) = disc.pixel((
            sin * (1.0 + offset / disc.radius),
            -cos * (1.0 + offset / disc.radius),
        ));
        let h = if sin > 0.3 {
            HPos::Left
        } else if sin < -0.3 {
            HPos::Right
        } else {
            HPos::Center
        };
        let (x, y) = (
            x - (sin * f64::from(th) * 0.6) as i32 * i32::from(!matches!(h, HPos::Center)),
            y,
        );
        frame::label(root, &text, (x, y), &tick, (h, VPos::Center))?;
    }
    Ok(())
}

/// Ring values along the signed angle `ray` (between two spokes), on boxes
/// of the background colour so curves drawn earlier do not hide them; the
/// outer value carries the unit, in thousands when the rings are large.
fn draw_ring_labels<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    m: &Metrics,
    palette: &style::Palette,
    disc: &Disc,
    layout: &PolarLayout,
    unit: &str,
    ray: f64,
) -> Result<()> {
    let tick = style::text(m.tick(), &palette.muted);
    let rings = ring_count(layout);
    for k in 1..=rings {
        let value = f64::from(k) * layout.ring_step;
        let (mut text, unit) =
            PolarDiagram::ring_label(value, layout.ring_step, layout.radius_max, unit);
        if k == rings && !unit.is_empty() {
            text = format!("{text} {unit}");
        }
        let pos = disc.at(ray, f64::from(k) / f64::from(rings));
        frame::boxed_label(root, &text, pos, &tick, &palette.background)?;
    }
    Ok(())
}

/// Dashed spokes at ±beam/2 and dotted ones at ±field/2, to the outer ring.
fn draw_angle_marks<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    m: &Metrics,
    palette: &style::Palette,
    disc: &Disc,
    beam: Option<f64>,
    field: Option<f64>,
) -> Result<()> {
    let marks = [(beam, m.px(12.0), m.px(6.0)), (field, m.px(3.0), m.px(5.0))];
    for (angle, dash, gap) in marks {
        let Some(full) = angle.filter(|a| a.is_finite() && *a > 0.0) else {
            continue;
        };
        let half = (full / 2.0).min(180.0);
        for side in [half, -half] {
            let pts = vec![disc.at(0.0, 0.0), disc.at(side, 1.0)];
            let style = palette.accent.stroke_width(m.stroke(2.0));
            root.draw(&DashedPathElement::new(pts, dash.max(1), gap.max(1), style))
                .map_err(drawing_error)?;
        }
    }
    Ok(())
}

output_methods!(PolarDiagram);

#[cfg(test)]
mod tests {
    use super::*;

    fn cos_n(n: i32, peak: f64) -> Vec<(f64, f64)> {
        (-90..=90)
            .map(|g| {
                let g = f64::from(g);
                (g, peak * g.to_radians().cos().max(0.0).powi(n))
            })
            .collect()
    }

    /// The half-width (|x| extent) of projected points.
    fn spread(points: &[(f64, f64)]) -> f64 {
        points.iter().map(|p| p.0.abs()).fold(0.0, f64::max)
    }

    #[test]
    fn nadir_is_down_and_positive_angles_right() {
        let p = project(&[(0.0, 1.0), (90.0, 1.0), (-90.0, 0.5), (180.0, 1.0)], 1.0);
        let close =
            |a: (f64, f64), b: (f64, f64)| (a.0 - b.0).abs() < 1e-12 && (a.1 - b.1).abs() < 1e-12;
        assert!(close(p[0], (-0.5, 0.0)), "{:?}", p[0]);
        assert!(close(p[1], (0.0, -1.0)), "{:?}", p[1]);
        assert!(close(p[2], (1.0, 0.0)), "{:?}", p[2]);
        assert!(close(p[3], (0.0, 1.0)), "{:?}", p[3]);
    }

    #[test]
    fn spot_projects_narrower_than_cosine() {
        let d = PolarDiagram {
            curves: vec![
                PolarCurve {
                    label: "spot".into(),
                    points: cos_n(30, 1000.0),
                    ..PolarCurve::default()
                },
                PolarCurve {
                    label: "cosine".into(),
                    points: cos_n(1, 1000.0),
                    ..PolarCurve::default()
                },
            ],
            ..PolarDiagram::default()
        };
        let layout = d.layout();
        assert_eq!(layout.radius_max, 1000.0);
        let (spot, wide) = (spread(&layout.curves[0]), spread(&layout.curves[1]));
        // cos γ · sin γ peaks at 0.5; cos³⁰ γ · sin γ at about 0.17.
        assert!(spot < 0.2 && wide > 0.49, "spot {spot}, cosine {wide}");
    }

    #[test]
    fn asymmetric_planes_project_differently() {
        let c0: Vec<(f64, f64)> = (-90..=90)
            .map(|g| (f64::from(g), 100.0 + f64::from(g.max(0))))
            .collect();
        let c90: Vec<(f64, f64)> = (-90..=90).map(|g| (f64::from(g), 100.0)).collect();
        let a = project(&c0, 200.0);
        let b = project(&c90, 200.0);
        assert_eq!(a.len(), b.len());
        let right_a = a.last().unwrap().0;
        let right_b = b.last().unwrap().0;
        assert!(
            (right_a - 0.95).abs() < 1e-12 && (right_b - 0.5).abs() < 1e-12,
            "{right_a} {right_b}"
        );
        // The left halves agree: the asymmetry is one-sided.
        assert!((a[0].0 - b[0].0).abs() < 1e-12);
    }

    #[test]
    fn rings_are_nice_and_degenerate_data_is_safe() {
        let mut d = PolarDiagram {
            curves: vec![PolarCurve {
                label: "x".into(),
                points: vec![(0.0, 1234.0)],
                ..PolarCurve::default()
            }],
            ..PolarDiagram::default()
        };
        let l = d.layout();
        assert_eq!((l.ring_step, l.radius_max), (250.0, 1250.0));
        d.curves[0].points = vec![(f64::NAN, 1.0), (0.0, f64::INFINITY), (0.0, -5.0)];
        let l = d.layout();
        assert_eq!((l.ring_step, l.radius_max), (0.2, 1.0));
        assert_eq!(l.curves[0], vec![(0.0, 0.0)]);
        assert!(project(&[(0.0, 1.0)], 0.0).is_empty());
        assert!(project(&[(0.0, 1.0)], f64::NAN).is_empty());
    }

    #[test]
    fn caption_names_beam_field_and_maximum() {
        let d = PolarDiagram {
            value_unit: "cd".into(),
            max_marker: Some((0.0, 1234.0)),
            beam_angle_deg: Some(42.24),
            field_angle_deg: Some(74.8),
            ..PolarDiagram::default()
        };
        assert_eq!(
            d.caption(),
            vec!["beam 42.2°, field 74.8°", "max 1234 cd at 0.0°"]
        );
    }

    #[test]
    fn caption_gives_each_marked_plane_and_where_the_maximum_is() {
        let d = PolarDiagram {
            value_unit: "cd".into(),
            curves: vec![
                PolarCurve {
                    label: "C0–C180".into(),
                    ..PolarCurve::default()
                },
                PolarCurve {
                    label: "C90–C270".into(),
                    ..PolarCurve::default()
                },
            ],
            max_marker: Some((65.0, 13_147.0)),
            max_label: Some("C 170°, γ 65°".into()),
            angle_marks: vec![
                AngleMarks {
                    curve: 0,
                    beam_edges_deg: Some((-10.0, 20.0)),
                    field_edges_deg: Some((-30.0, 40.0)),
                },
                AngleMarks {
                    curve: 1,
                    beam_edges_deg: Some((-5.0, 5.0)),
                    field_edges_deg: None,
                },
            ],
            ..PolarDiagram::default()
        };
        assert_eq!(
            d.caption(),
            vec![
                "C0–C180: beam 30.0°, field 70.0°   C90–C270: beam 10.0°",
                "max 13,147 cd at C 170°, γ 65°"
            ]
        );
    }

    #[test]
    fn ring_labels_group_thousands_or_go_to_kilo() {
        assert_eq!(
            PolarDiagram::ring_label(2_500_000.0, 500_000.0, 2_500_000.0, "cd"),
            ("2500".to_owned(), "kcd".to_owned())
        );
        assert_eq!(
            PolarDiagram::ring_label(20_000.0, 5000.0, 25_000.0, "cd"),
            ("20,000".to_owned(), "cd".to_owned())
        );
        assert_eq!(
            PolarDiagram::ring_label(250.0, 250.0, 1250.0, "cd"),
            ("250".to_owned(), "cd".to_owned())
        );
    }

    #[test]
    fn the_enlarged_panel_has_the_rings_as_its_value_axis() {
        let spot = |zoom| PolarDiagram {
            value_unit: "cd".into(),
            curves: vec![PolarCurve {
                label: "C0–C180".into(),
                points: cos_n(400, 2_400_000.0),
                ..PolarCurve::default()
            }],
            zoom_half_deg: zoom,
            ..PolarDiagram::default()
        };
        let count = |d: &PolarDiagram, text: &str| {
            let svg = d.render_svg(&PlotOptions::default()).unwrap();
            svg.lines().filter(|l| l.trim() == text).count()
        };
        let (plain, zoomed) = (spot(None), spot(Some(10.0)));
        assert_eq!(plain.layout().ring_step, 500_000.0);
        // The disc labels its rings once; the panel again, in kcd with the
        // unit on the top one, and its zero.
        for (text, disc) in [("2500 kcd", 1), ("2000", 1), ("500", 1), ("0", 0)] {
            assert_eq!(count(&plain, text), disc, "{text}");
            assert_eq!(count(&zoomed, text), disc + 1, "{text}");
        }
    }

    /// The spokes of a hidden curve are not drawn over those of the curve
    /// that hides it (they are the same edges, in another colour).
    #[test]
    fn a_hidden_curve_draws_no_spokes() {
        let curve = |label: &str| PolarCurve {
            label: label.into(),
            points: cos_n(2, 1000.0),
            ..PolarCurve::default()
        };
        let marks = |k| AngleMarks {
            curve: k,
            beam_edges_deg: Some((-45.0, 45.0)),
            field_edges_deg: Some((-70.0, 70.0)),
        };
        let d = PolarDiagram {
            value_unit: "cd".into(),
            curves: vec![curve("C0–C180"), curve("C90–C270")],
            angle_marks: vec![marks(0), marks(1)],
            ..PolarDiagram::default()
        };
        let svg = d.render_svg(&PlotOptions::default()).unwrap();
        let palette = super::super::Theme::Light.palette();
        let hex =
            |c: plotters::style::RGBColor| format!("stroke=\"#{:02X}{:02X}{:02X}\"", c.0, c.1, c.2);
        let strokes = |c| svg.lines().filter(|l| l.contains(&hex(c))).count();
        // The first curve: itself, its four spokes and its legend sample;
        // the hidden one: only its legend sample.
        assert!(
            strokes(palette.curve(0)) >= 6,
            "{}",
            strokes(palette.curve(0))
        );
        assert_eq!(strokes(palette.curve(1)), 1);
    }

    #[test]
    fn a_curve_equal_to_an_earlier_one_is_hidden_under_it() {
        let a = cos_n(2, 1000.0);
        let mut b = a.clone();
        b[10].1 += 4.0; // 0.4 % of the 1000 cd ring: within tolerance
        let mut c = a.clone();
        c[90].1 -= 100.0;
        let curve = |label: &str, points| PolarCurve {
            label: label.into(),
            points,
            ..PolarCurve::default()
        };
        let d = PolarDiagram {
            curves: vec![curve("a", a), curve("b", b), curve("c", c)],
            ..PolarDiagram::default()
        };
        assert_eq!(d.hidden_curves(), vec![None, Some(0), None]);
    }
}
