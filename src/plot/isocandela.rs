//! Isocandela diagrams on the ground, as IES roadway (RP-8) charts draw them.
//!
//! The luminaire hangs one mounting height (MH) above the ground at the
//! origin; every direction below the horizon is drawn at the ground point it
//! lands on, in MH, along the road (x) and across it (y, street side up).
//! Isocandela lines at 10, 25, 50, 75 and 90 % of the maximum are traced by
//! [`contour::isolines`] on a grid of the sampled intensity; the half-maximum
//! line is drawn heavier, with the points of the half-maximum trace and the
//! ground point of the maximum from [`crate::rating::roadway`]. The
//! classification lines are dashed along the road at 1.0 MH on the house side
//! and 1.0, 1.75 and 2.75 MH on the street side (types I–IV between them),
//! and dotted across it at ±1.0, ±2.25, ±3.75 and ±6.0 MH (short, medium,
//! long between them). MH are kept square.

use plotters::coord::Shift;
use plotters::element::{Circle, DashedPathElement, PathElement};
use plotters::prelude::{ChartBuilder, DrawingArea, DrawingBackend};
use plotters::style::Color;
use plotters::style::text_anchor::{HPos, VPos};

use super::frame::{self, Metrics};
use super::style;
use super::ticks::Axis;
use super::{Draw, PlotOptions, Surface, contour, drawing_error, output_methods};
use crate::error::{Error, Result};
use crate::rating::roadway::{RoadwayClass, roadway_class_of};
use crate::sample::Sampler;

/// The fractions of the maximum drawn as isocandela lines.
const LEVEL_FRACTIONS: [f64; 5] = [0.1, 0.25, 0.5, 0.75, 0.9];
/// Lines along the road (MH across; negative on the house side).
const LATERAL_LINES_MH: [f64; 4] = [-1.0, 1.0, 1.75, 2.75];
/// Lines across the road (MH along, each on both sides).
const VERTICAL_LINES_MH: [f64; 4] = [1.0, 2.25, 3.75, 6.0];
/// Grid step of the sampled intensity, MH.
const GRID_STEP_MH: f64 = 0.05;
/// Ticks wanted on each axis.
const AXIS_TICKS: usize = 10;

/// An isocandela diagram: plain numbers, drawn by `render_svg`, `render_png`,
/// `render` or `write`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct IsocandelaDiagram {
    /// Heading.
    pub title: String,
    /// Samples along the road.
    pub nx: usize,
    /// Samples across the road.
    pub ny: usize,
    /// First and last sample along the road, MH.
    pub along_range_mh: (f64, f64),
    /// First and last sample across the road, MH.
    pub across_range_mh: (f64, f64),
    /// `nx × ny` intensities toward the ground points, row-major: across
    /// outer, along fastest; cd, or cd/klm from [`super::isocandela_plot`]
    /// with `per_kilolumen` (the caption then says so).
    pub values: Vec<f64>,
    /// Isocandela levels, in the unit of `values`, with their labels.
    pub levels: Vec<(f64, String)>,
    /// The half-maximum level (drawn heavier), in the unit of `values`.
    pub half_max_candela: Option<f64>,
    /// Points of the half-maximum trace, MH `(along, across)`.
    pub trace: Vec<(f64, f64)>,
    /// Where the maximum candela lands, MH.
    pub max_point: Option<(f64, f64)>,
    /// The trace point that sets the lateral type, MH.
    pub reach_point: Option<(f64, f64)>,
    /// Lines shown below the diagram.
    pub caption: Vec<String>,
}

/// The isocandela diagram of a sampler with the street side centred on
/// `street_side_c_deg`, over 6.5 MH each way along the road and from 3 MH on
/// the house side to 5 MH on the street side.
///
/// Refuses a non-finite angle with [`Error::Argument`]. A luminaire that
/// sends nothing below the horizon gives an empty diagram that says so.
pub fn isocandela_diagram(
    sampler: &Sampler,
    street_side_c_deg: f64,
    title: &str,
) -> Result<IsocandelaDiagram> {
    isocandela_in(sampler, street_side_c_deg, title, 1.0, "cd")
}

/// [`isocandela_diagram`] with the values in another unit: candela times
/// `scale`, called `unit` in the caption (cd/klm for
/// [`super::isocandela_plot`]). The classification is read in candela and
/// does not depend on the unit.
pub(crate) fn isocandela_in(
    sampler: &Sampler,
    street_side_c_deg: f64,
    title: &str,
    scale: f64,
    unit: &str,
) -> Result<IsocandelaDiagram> {
    let class = roadway_class_of(sampler, street_side_c_deg)?;
    let (along, across) = ((-6.5, 6.5), (-3.0, 5.0));
    let n = |r: (f64, f64)| ((r.1 - r.0) / GRID_STEP_MH).round() as usize + 1;
    let (nx, ny) = (n(along), n(across));
    let (sy, sx) = street_side_c_deg.to_radians().sin_cos();
    // Along the road: toward C = street − 90°; across: toward the street.
    let (ax, ay, cx, cy) = (sy, -sx, sx, sy);
    let mut values = Vec::with_capacity(nx * ny);
    for j in 0..ny {
        let y = across.0 + (across.1 - across.0) * j as f64 / (ny - 1) as f64;
        for i in 0..nx {
            let x = along.0 + (along.1 - along.0) * i as f64 / (nx - 1) as f64;
            let d = glam::DVec3::new(x * ax + y * cx, x * ay + y * cy, -1.0);
            values.push(sampler.intensity(d) * scale);
        }
    }
    let pt = |g: crate::rating::roadway::GroundPoint| (g.along_mh, g.across_mh);
    let (levels, caption) = match &class {
        Some(c) => (
            LEVEL_FRACTIONS
                .iter()
                .map(|f| (f * c.max_candela * scale, format!("{:.0} %", 100.0 * f)))
                .collect(),
            caption_of(c, scale, unit),
        ),
        None => (Vec::new(), vec!["no light below the horizon".to_owned()]),
    };
    Ok(IsocandelaDiagram {
        title: title.to_owned(),
        nx,
        ny,
        along_range_mh: along,
        across_range_mh: across,
        values,
        levels,
        half_max_candela: class.as_ref().map(|c| c.half_max_candela * scale),
        trace: class
            .as_ref()
            .map(|c| c.trace.iter().copied().map(pt).collect())
            .unwrap_or_default(),
        max_point: class.as_ref().map(|c| pt(c.max_point)),
        reach_point: class.as_ref().and_then(|c| c.reach_point.map(pt)),
        caption,
    })
}

fn caption_of(c: &RoadwayClass, scale: f64, unit: &str) -> Vec<String> {
    vec![
        format!(
            "IES {} · max {} {unit} lands {:.2} MH along, {:.2} MH across",
            c.label(),
            super::ticks::format_thousands(c.max_candela * scale),
            c.max_point.along_mh.abs(),
            c.max_point.across_mh
        ),
        format!(
            "half-maximum trace reaches {:.2} MH on the street side within {}–{} MH along the road",
            c.street_reach_mh, c.range_mh[0], c.range_mh[1]
        ),
    ]
}

impl IsocandelaDiagram {
    /// Checks that the grid can be drawn: `values.len() == nx · ny`, at least
    /// 2 × 2 samples, and finite ranges of non-zero width.
    pub fn validate(&self) -> Result<()> {
        let bad = |msg: String| Err(Error::Argument(format!("isocandela diagram: {msg}")));
        if self.nx < 2 || self.ny < 2 {
            return bad(format!(
                "needs at least 2 × 2 samples, got {} × {}",
                self.nx, self.ny
            ));
        }
        if self.nx.checked_mul(self.ny) != Some(self.values.len()) {
            return bad(format!(
                "{} values for a {} × {} grid",
                self.values.len(),
                self.nx,
                self.ny
            ));
        }
        for (name, (a, b)) in [
            ("along", self.along_range_mh),
            ("across", self.across_range_mh),
        ] {
            if !(a.is_finite() && b.is_finite() && a < b) {
                return bad(format!("{name} range {a}..{b} is empty or not finite"));
            }
        }
        Ok(())
    }
}

impl Draw for IsocandelaDiagram {
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        options: &PlotOptions,
        surface: Surface<'_>,
    ) -> Result<()> {
        self.validate()?;
        let m = Metrics::new(options, surface.pixel_ratio());
        let palette = options.theme.palette();
        let top = frame::header(root, &m, &palette, &self.title, None)? + m.px(10.0);
        let caption_h = frame::caption_height(root, &m, &palette, &self.caption);
        let tick = style::text(m.tick(), &palette.muted);
        let (tw, th) = frame::text_size(root, "−6.5", &tick);
        let left_labels = tw + th * 2 + m.px(20.0);
        let bottom_labels = th * 3 + m.px(16.0);
        let right_labels = frame::text_size(root, "III", &tick).0 + m.px(16.0);
        let avail_w = m.width - 2 * m.margin() - left_labels - right_labels;
        let avail_h = m.height - top - m.margin() - caption_h - bottom_labels - m.px(10.0);
        let (x0, x1) = self.along_range_mh;
        let (y0, y1) = self.across_range_mh;
        let (xs, ys) = (x1 - x0, y1 - y0);
        let (pw, ph) = if f64::from(avail_w) / f64::from(avail_h.max(1)) > xs / ys {
            ((f64::from(avail_h) * xs / ys) as i32, avail_h)
        } else {
            (avail_w, (f64::from(avail_w) * ys / xs) as i32)
        };
        let (pw, ph) = (pw.max(10), ph.max(10));
        let left = m.margin() + left_labels + (avail_w - pw) / 2;
        let plot_top = top + (avail_h - ph).max(0) / 2;
        frame::caption(
            root,
            &m,
            &palette,
            &self.caption,
            plot_top + ph + bottom_labels + m.px(10.0),
        )?;
        let area = root.clone().shrink(
            (left - left_labels, plot_top),
            (
                (pw + left_labels).max(1) as u32,
                (ph + bottom_labels).max(1) as u32,
            ),
        );
        let mut chart = ChartBuilder::on(&area)
            .x_label_area_size(bottom_labels)
            .y_label_area_size(left_labels)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(drawing_error)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_labels(0)
            .y_labels(0)
            .x_desc("along the road (MH)")
            .y_desc("across the road, street side up (MH)")
            .axis_desc_style(style::text(m.label(), &palette.text))
            .axis_style(palette.text.stroke_width(m.stroke(1.5)))
            .draw()
            .map_err(drawing_error)?;
        let axes = (
            Axis::exact(x0, x1, AXIS_TICKS),
            Axis::exact(y0, y1, AXIS_TICKS),
        );
        frame::ticks(root, &chart, &m, &palette, (&axes.0, &axes.1), "", false)?;

        // The road reference line and the classification lines.
        let px = |x: f64, y: f64| chart.backend_coord(&(x, y));
        let thin = palette.grid.stroke_width(m.stroke(1.0));
        root.draw(&PathElement::new(vec![px(x0, 0.0), px(x1, 0.0)], thin))
            .map_err(drawing_error)?;
        for &y in LATERAL_LINES_MH.iter().filter(|y| (y0..=y1).contains(*y)) {
            root.draw(&DashedPathElement::new(
                vec![px(x0, y), px(x1, y)],
                m.px(12.0),
                m.px(6.0),
                palette.accent.stroke_width(m.stroke(1.5)),
            ))
            .map_err(drawing_error)?;
        }
        for (name, lo, hi) in [
            ("I", -1.0, 1.0),
            ("II", 1.0, 1.75),
            ("III", 1.75, 2.75),
            ("IV", 2.75, y1),
        ] {
            let (lo, hi) = (f64::max(lo, y0), f64::min(hi, y1));
            if hi > lo {
                let (r, y) = px(x1, 0.5 * (lo + hi));
                frame::label(
                    root,
                    name,
                    (r + m.px(8.0), y),
                    &tick,
                    (HPos::Left, VPos::Center),
                )?;
            }
        }
        for &x in &VERTICAL_LINES_MH {
            for x in [-x, x].into_iter().filter(|x| (x0..=x1).contains(x)) {
                root.draw(&DashedPathElement::new(
                    vec![px(x, y0), px(x, y1)],
                    m.px(3.0),
                    m.px(5.0),
                    palette.accent.stroke_width(m.stroke(1.5)),
                ))
                .map_err(drawing_error)?;
            }
        }
        for (name, lo, hi) in [("S", 1.0, 2.25), ("M", 2.25, 3.75), ("L", 3.75, 6.0)] {
            for sign in [-1.0, 1.0] {
                let x = sign * 0.5 * (lo + hi);
                if (x0..=x1).contains(&x) {
                    let (cx, t) = px(x, y1);
                    frame::label(
                        root,
                        name,
                        (cx, t + m.px(6.0)),
                        &tick,
                        (HPos::Center, VPos::Top),
                    )?;
                }
            }
        }

        // Isocandela lines, the half maximum heavier, each labelled where
        // the label is farthest from the marks and the labels placed before.
        let range = (self.along_range_mh, self.across_range_mh);
        let mut taken: Vec<(f64, f64)> = [Some((0.0, 0.0)), self.max_point, self.reach_point]
            .into_iter()
            .flatten()
            .collect();
        for (level, text) in &self.levels {
            let half = self
                .half_max_candela
                .is_some_and(|h| (h - level).abs() <= 1e-9 * h.abs());
            let colour = if half {
                palette.curve(1)
            } else {
                palette.curve(0)
            };
            let width = if half { 3.0 } else { 1.5 };
            let lines = contour::isolines(&self.values, self.nx, self.ny, range.0, range.1, *level);
            for line in &lines {
                let pixels: Vec<(i32, i32)> = line.iter().map(|&(x, y)| px(x, y)).collect();
                root.draw(&PathElement::new(
                    pixels,
                    colour.stroke_width(m.stroke(width)),
                ))
                .map_err(drawing_error)?;
            }
            if let Some(at) = label_place(&lines, &taken, range) {
                taken.push(at);
                frame::boxed_label(
                    root,
                    text,
                    px(at.0, at.1),
                    &style::text(m.tick(), &colour),
                    &palette.background,
                )?;
            }
        }
        // The trace points, the maximum and the deciding point.
        let dot = m.px(2.5).max(1);
        let inside = |(x, y): (f64, f64)| (x0..=x1).contains(&x) && (y0..=y1).contains(&y);
        for &(x, y) in self.trace.iter().filter(|&&p| inside(p)) {
            root.draw(&Circle::new(px(x, y), dot, palette.curve(1).filled()))
                .map_err(drawing_error)?;
        }
        if let Some((x, y)) = self.reach_point.filter(|&p| inside(p)) {
            root.draw(&Circle::new(
                px(x, y),
                m.px(9.0).max(3),
                palette.curve(1).stroke_width(m.stroke(2.5)),
            ))
            .map_err(drawing_error)?;
        }
        if let Some((x, y)) = self.max_point.filter(|&p| inside(p)) {
            root.draw(&Circle::new(
                px(x, y),
                m.px(7.0).max(3),
                palette.curve(0).filled(),
            ))
            .map_err(drawing_error)?;
        }
        // The luminaire: a ring and a cross at the origin.
        let c = px(0.0, 0.0);
        let r = m.px(9.0).max(3);
        root.draw(&Circle::new(c, r, palette.background.filled()))
            .map_err(drawing_error)?;
        root.draw(&Circle::new(c, r, palette.text.stroke_width(m.stroke(2.0))))
            .map_err(drawing_error)?;
        for (ax, ay) in [(r, 0), (0, r)] {
            root.draw(&PathElement::new(
                vec![(c.0 - ax, c.1 - ay), (c.0 + ax, c.1 + ay)],
                palette.text.stroke_width(m.stroke(1.0)),
            ))
            .map_err(drawing_error)?;
        }
        Ok(())
    }
}

/// Where to label an isocandela line: of the points of its longest piece
/// (a dozen along it, away from the frame's edges), the one farthest from
/// the `taken` points (the luminaire, the marked points, earlier labels), MH.
fn label_place(
    lines: &[Vec<(f64, f64)>],
    taken: &[(f64, f64)],
    ((x0, x1), (y0, y1)): ((f64, f64), (f64, f64)),
) -> Option<(f64, f64)> {
    let line = lines
        .iter()
        .filter(|l| !l.is_empty())
        .max_by_key(|l| l.len())?;
    let margin = 0.3;
    let inside = |&(x, y): &(f64, f64)| {
        x > x0 + margin && x < x1 - margin && y > y0 + margin && y < y1 - margin
    };
    let clearance = |p: (f64, f64)| {
        taken
            .iter()
            .map(|q| (p.0 - q.0).hypot(p.1 - q.1))
            .fold(f64::INFINITY, f64::min)
    };
    let candidates: Vec<(f64, f64)> = (0..12)
        .map(|i| line[(line.len() * (2 * i + 1) / 24).min(line.len() - 1)])
        .filter(inside)
        .collect();
    let pool = if candidates.is_empty() {
        vec![line[line.len() / 2]]
    } else {
        candidates
    };
    pool.into_iter()
        .max_by(|a, b| clearance(*a).total_cmp(&clearance(*b)))
}

output_methods!(IsocandelaDiagram);

#[cfg(test)]
mod tests {
    use super::*;

    /// A label goes where it is clear of the marks and the labels before it.
    #[test]
    fn labels_keep_clear_of_marks_and_each_other() {
        let circle: Vec<(f64, f64)> = (0..=240)
            .map(|i| {
                let a = f64::from(i) * std::f64::consts::TAU / 240.0;
                (2.0 * a.cos(), 1.0 + 1.5 * a.sin())
            })
            .collect();
        let frame = ((-6.5, 6.5), (-3.0, 5.0));
        let lines = vec![circle];
        // The maximum on the right of the ring: the label goes to its left.
        let at = label_place(&lines, &[(2.0, 1.0)], frame).unwrap();
        assert!(at.0 < -1.5, "{at:?}");
        // With that taken too, the next label keeps clear of both.
        let next = label_place(&lines, &[(2.0, 1.0), at], frame).unwrap();
        let gap = |p: (f64, f64), q: (f64, f64)| (p.0 - q.0).hypot(p.1 - q.1);
        assert!(
            gap(next, at) > 1.5 && gap(next, (2.0, 1.0)) > 1.5,
            "{next:?}"
        );
        assert!(label_place(&[], &[], frame).is_none());
    }
}
