//! Cartesian intensity-against-angle plots.
//!
//! The x axis is the angle in degrees, stepped at 5°, 10°, 15°, 30°, 45° or
//! 90° so that ticks fall on angles a reader expects; the y axis starts at 0
//! (or the lowest value, when negative) and ends on a nice round value.

use plotters::coord::Shift;
use plotters::prelude::{ChartBuilder, DrawingArea, DrawingBackend, LineSeries};
use plotters::style::Color;

use super::frame::{self, Metrics};
use super::style;
use super::ticks::{self, Axis, DEFAULT_TICKS};
use super::{Draw, PlotOptions, Surface, drawing_error, output_methods};
use crate::error::Result;

/// Angle steps the x axis may use, degrees.
const ANGLE_STEPS: [f64; 8] = [1.0, 2.0, 5.0, 10.0, 15.0, 30.0, 45.0, 90.0];
/// The most x intervals wanted.
const MAX_ANGLE_TICKS: f64 = 12.0;

/// The dash pattern of a curve.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
#[non_exhaustive]
pub enum Dash {
    /// A solid line. The default.
    #[default]
    Solid,
    /// Long dashes.
    Dashed,
    /// Short dashes (dots).
    Dotted,
    /// Long dashes with a dot between them.
    DashDot,
}

impl Dash {
    /// The pattern for number `index` of a series of curves told apart by
    /// dash (solid, dashed, dotted, dash-dot, cycled): enough for the four
    /// half-planes of two plane pairs in a Cartesian overlay.
    #[must_use]
    pub const fn nth(index: usize) -> Dash {
        match index % 4 {
            0 => Dash::Solid,
            1 => Dash::Dashed,
            2 => Dash::Dotted,
            _ => Dash::DashDot,
        }
    }

    /// The names of the first `n` patterns of [`Dash::nth`], for a caption:
    /// `solid, dashed, dotted`.
    #[must_use]
    pub fn names(n: usize) -> String {
        const NAMES: [&str; 4] = ["solid", "dashed", "dotted", "dash-dot"];
        NAMES[..n.clamp(1, 4)].join(", ")
    }
}

/// How one curve is stroked: its colour slot and dash pattern.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub struct CurveStyle {
    /// Index into the theme's curve colours (cycled). By default `None`: the
    /// curve's own position in its diagram.
    pub colour: Option<usize>,
    /// The dash pattern. By default solid.
    pub dash: Dash,
}

/// One labelled curve of `(x, y)` points.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Curve {
    /// Legend text, e.g. `"C0"`.
    pub label: String,
    /// `(x, y)` points, drawn in order; non-finite points are skipped.
    pub points: Vec<(f64, f64)>,
    /// Colour and dash. By default the diagram's colour for the curve's
    /// position, solid.
    pub style: CurveStyle,
}

impl Curve {
    /// The colour slot of this curve when it is number `index` of its diagram.
    #[must_use]
    pub(crate) fn colour_index(&self, index: usize) -> usize {
        self.style.colour.unwrap_or(index)
    }
}

/// Intensity against angle, with labelled axes and a legend.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CartesianPlot {
    /// Heading.
    pub title: String,
    /// Second heading line, e.g. the file, its standard and its flux.
    pub subtitle: Option<String>,
    /// X-axis label with unit, e.g. `"γ (°)"`.
    pub x_label: String,
    /// Y-axis label with unit, e.g. `"intensity (cd)"`.
    pub y_label: String,
    /// The curves, drawn in order with the theme's colours.
    pub curves: Vec<Curve>,
    /// The ends of the x axis, exactly. By default the extent of the data,
    /// rounded out to whole angle steps.
    pub x_range: Option<(f64, f64)>,
    /// Lines of notes below the legend (e.g. how values were normalised).
    pub notes: Vec<String>,
}

impl CartesianPlot {
    /// The finite extent of all points, `((x_min, x_max), (y_min, y_max))`.
    fn extent(&self) -> Option<((f64, f64), (f64, f64))> {
        let pts = self
            .curves
            .iter()
            .flat_map(|c| c.points.iter())
            .filter(|(x, y)| x.is_finite() && y.is_finite());
        pts.fold(None, |acc, &(x, y)| match acc {
            None => Some(((x, x), (y, y))),
            Some(((x0, x1), (y0, y1))) => Some(((x0.min(x), x1.max(x)), (y0.min(y), y1.max(y)))),
        })
    }

    /// The axes: angles on x, values from 0 on y; 0..90 × 0..1 without data.
    fn axes(&self) -> (Axis, Axis) {
        let ((mut x0, mut x1), (y0, y1)) = self.extent().unwrap_or(((0.0, 90.0), (0.0, 1.0)));
        let fixed = self
            .x_range
            .filter(|(a, b)| a.is_finite() && b.is_finite() && a != b);
        if let Some((a, b)) = fixed {
            (x0, x1) = (a.min(b), a.max(b));
        }
        let x_span = (x1 - x0).max(f64::MIN_POSITIVE);
        let x_step = ANGLE_STEPS
            .iter()
            .copied()
            .find(|s| x_span / s <= MAX_ANGLE_TICKS)
            .unwrap_or_else(|| ticks::nice_step(x_span, MAX_ANGLE_TICKS as usize));
        let (y0, y1) = (y0.min(0.0), y1.max(0.0));
        let y_step = ticks::nice_step(if y1 > y0 { y1 - y0 } else { 1.0 }, DEFAULT_TICKS);
        let xa = match fixed {
            Some(_) => {
                let mut a = Axis::rounded(x0, x1, x_step);
                a.ticks.retain(|t| (x0 - 1e-9..=x1 + 1e-9).contains(t));
                a.min = x0;
                a.max = x1;
                a
            }
            None => Axis::rounded(x0, x1, x_step),
        };
        (xa, Axis::rounded(y0, y1, y_step))
    }

    /// The ends of the drawn x axis, as [`CartesianPlot::x_range`] asks or
    /// the data's extent rounded out to whole angle steps.
    #[must_use]
    pub fn x_axis_range(&self) -> (f64, f64) {
        let (x, _) = self.axes();
        (x.min, x.max)
    }
}

impl Draw for CartesianPlot {
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        options: &PlotOptions,
        surface: Surface<'_>,
    ) -> Result<()> {
        let m = Metrics::new(options, surface.pixel_ratio());
        let palette = options.theme.palette();
        let top = frame::header(root, &m, &palette, &self.title, self.subtitle.as_deref())?;
        let entries = frame::curve_entries(&palette, &self.curves);
        let notes_top = frame::footer(root, &m, &palette, &self.notes)?;
        let legend_h = frame::legend_height(root, &m, &palette, &entries, m.width - 2 * m.margin());
        let legend_top = notes_top - legend_h - m.px(4.0);
        frame::legend(root, &m, &palette, &entries, legend_top)?;

        let (xa, ya) = self.axes();
        let tick_style = style::text(m.tick(), &palette.muted);
        let y_label_w = ya
            .ticks
            .iter()
            .map(|&v| frame::text_size(root, &ticks::format_with_step(v, ya.step), &tick_style).0)
            .max()
            .unwrap_or(0);
        let area = root.margin(
            top,
            m.height - legend_top + m.px(10.0),
            m.margin(),
            m.margin() * 2,
        );
        let mut chart = ChartBuilder::on(&area)
            .x_label_area_size(m.px(70.0))
            .y_label_area_size(y_label_w + m.px(60.0))
            .margin(m.px(10.0))
            .build_cartesian_2d(xa.min..xa.max, ya.min..ya.max)
            .map_err(drawing_error)?;
        // Ticks and grid are drawn by `frame::ticks` rather than by plotters,
        // which only steps by 1, 2 and 5: angles read better at 15°, 30°, 45°.
        chart
            .configure_mesh()
            .disable_mesh()
            .x_labels(0)
            .y_labels(0)
            .x_desc(self.x_label.clone())
            .y_desc(self.y_label.clone())
            .axis_desc_style(style::text(m.label(), &palette.text))
            .axis_style(palette.text.stroke_width(m.stroke(1.5)))
            .draw()
            .map_err(drawing_error)?;
        frame::ticks(root, &chart, &m, &palette, (&xa, &ya), "°", true)?;
        let width = m.stroke(3.0);
        for (k, c) in self.curves.iter().enumerate() {
            let colour = palette.curve(c.colour_index(k));
            if c.style.dash == Dash::Solid {
                let pts = c
                    .points
                    .iter()
                    .copied()
                    .filter(|(x, y)| x.is_finite() && y.is_finite());
                chart
                    .draw_series(LineSeries::new(pts, colour.stroke_width(width)))
                    .map_err(drawing_error)?;
            } else {
                let pixels: Vec<(i32, i32)> = c
                    .points
                    .iter()
                    .filter(|(x, y)| x.is_finite() && y.is_finite())
                    .map(|&(x, y)| chart.backend_coord(&(x.clamp(xa.min, xa.max), y)))
                    .collect();
                frame::polyline(root, &m, pixels, colour, width, c.style.dash)?;
            }
        }
        Ok(())
    }
}

output_methods!(CartesianPlot);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axes_follow_the_data_with_angle_steps() {
        let p = CartesianPlot {
            curves: vec![Curve {
                label: "a".into(),
                points: vec![(0.0, 10.0), (90.0, 1234.0), (f64::NAN, 1e9)],
                ..Curve::default()
            }],
            ..CartesianPlot::default()
        };
        let (x, y) = p.axes();
        assert_eq!((x.min, x.max, x.step), (0.0, 90.0, 10.0));
        assert_eq!((y.min, y.max, y.step), (0.0, 1250.0, 250.0));
        assert_eq!(y.ticks.len(), 6);
    }

    #[test]
    fn empty_and_single_point_data_give_a_usable_frame() {
        let (x, y) = CartesianPlot::default().axes();
        assert_eq!((x.min, x.max, y.min, y.max), (0.0, 90.0, 0.0, 1.0));
        let p = CartesianPlot {
            curves: vec![Curve {
                label: "a".into(),
                points: vec![(30.0, 0.0)],
                ..Curve::default()
            }],
            ..CartesianPlot::default()
        };
        let (x, y) = p.axes();
        assert!(x.max > x.min && y.max > y.min, "{x:?} {y:?}");
    }

    #[test]
    fn a_fixed_x_range_is_kept_exactly_with_ticks_inside() {
        let p = CartesianPlot {
            curves: vec![Curve {
                label: "a".into(),
                points: vec![(-72.5, 1.0), (72.5, 2.0)],
                ..Curve::default()
            }],
            x_range: Some((-72.5, 72.5)),
            ..CartesianPlot::default()
        };
        let (x, _) = p.axes();
        assert_eq!((x.min, x.max), (-72.5, 72.5));
        assert_eq!(x.ticks.first(), Some(&-60.0));
        assert_eq!(x.ticks.last(), Some(&60.0));
        assert_eq!(p.x_axis_range(), (-72.5, 72.5));
    }
}
