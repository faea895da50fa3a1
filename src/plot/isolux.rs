//! Isolux maps: a colour-mapped illuminance grid with labelled contour lines.
//!
//! The field is coloured with viridis from its finite minimum to its maximum,
//! bilinearly interpolated at every pixel of a raster (every device pixel
//! of a PNG; at most [`SVG_RASTER_PIXELS`] a side, embedded as a PNG image, in
//! an SVG); isolines come from [`contour::isolines`] and are drawn in black or
//! white, whichever reads on their own colour. Metres are kept square.

use plotters::coord::Shift;
use plotters::element::{Circle, Drawable, PathElement, PointCollection, Rectangle};
use plotters::prelude::{ChartBuilder, DrawingArea, DrawingBackend, IntoDrawingArea};
use plotters::style::Color;
use plotters::style::RGBColor;
use plotters::style::text_anchor::{HPos, VPos};
use plotters_backend::DrawingErrorKind;

use super::frame::{self, Metrics};
use super::style;
use super::ticks::{self, Axis, DEFAULT_TICKS};
use super::{Draw, PlotOptions, Surface, contour, drawing_error, output_methods};
use crate::error::{Error, Result};

/// The largest side, in pixels, of the colour field embedded in an SVG.
const SVG_RASTER_PIXELS: u32 = 256;
/// The number of intervals wanted on each metre axis.
const AXIS_TICKS: usize = 8;
/// The number of automatic contour intervals wanted.
const AUTO_LEVELS: usize = 6;
/// A field whose maximum is this many times its smallest positive value
/// (two decades) gets logarithmic levels and colours.
pub const LOG_FROM_RATIO: f64 = 100.0;
/// The widest logarithmic scale, maximum ÷ low end (four decades): darker
/// values share the bottom colour.
pub const LOG_MAX_RATIO: f64 = 10_000.0;

/// An illuminance grid on a plane with luminaire positions.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct IsoluxMap {
    /// Heading.
    pub title: String,
    /// Samples along x.
    pub nx: usize,
    /// Samples along y.
    pub ny: usize,
    /// First and last sample x, metres.
    pub x_range_m: (f64, f64),
    /// First and last sample y, metres.
    pub y_range_m: (f64, f64),
    /// `nx × ny` values, row-major: y outer, x fastest.
    pub values: Vec<f64>,
    /// The unit of the values, `"lx"` or `"fc"`.
    pub unit: String,
    /// Luminaire plan positions, metres.
    pub luminaires: Vec<(f64, f64)>,
    /// A statistics line shown below the map.
    pub caption: Option<String>,
    /// Contour levels; by default nice round levels strictly between the
    /// minimum and the maximum (see [`IsoluxMap::contour_levels`]).
    pub levels: Option<Vec<f64>>,
    /// Axis titles (horizontal, vertical); by default `x (m)` and `y (m)`.
    pub axis_labels: Option<(String, String)>,
}

impl IsoluxMap {
    /// Checks that the grid can be drawn: `values.len() == nx · ny`, at least
    /// 2 × 2 samples, and finite ranges of non-zero width.
    pub fn validate(&self) -> Result<()> {
        let bad = |msg: String| Err(Error::Argument(format!("isolux map: {msg}")));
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
        for (name, (a, b)) in [("x", self.x_range_m), ("y", self.y_range_m)] {
            if !(a.is_finite() && b.is_finite() && a != b) {
                return bad(format!("{name} range {a}..{b} is empty or not finite"));
            }
        }
        Ok(())
    }

    /// The finite minimum and maximum of the values, if any value is finite.
    #[must_use]
    pub fn value_range(&self) -> Option<(f64, f64)> {
        self.values
            .iter()
            .copied()
            .filter(|v| v.is_finite())
            .fold(None, |acc, v| match acc {
                None => Some((v, v)),
                Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
            })
    }

    /// The contour levels to draw: the given ones (finite, sorted, without
    /// repeats), or automatic ones strictly inside the value range — 1, 2, 5
    /// × 10ⁿ when the field spans [`LOG_FROM_RATIO`] or more (see
    /// [`IsoluxMap::log_floor`]), else about six multiples of a nice step.
    #[must_use]
    pub fn contour_levels(&self) -> Vec<f64> {
        match &self.levels {
            Some(levels) => {
                let mut l: Vec<f64> = levels.iter().copied().filter(|v| v.is_finite()).collect();
                l.sort_by(f64::total_cmp);
                l.dedup();
                l
            }
            None => match (self.value_range(), self.log_floor()) {
                (Some((_, hi)), Some(floor)) => ticks::log_levels(floor, hi),
                (Some((lo, hi)), None) => ticks::levels_between(lo, hi, AUTO_LEVELS),
                (None, _) => Vec::new(),
            },
        }
    }

    /// The low end of a logarithmic colour scale, when the field spans
    /// decades: the smallest positive value (at least the maximum ÷
    /// [`LOG_MAX_RATIO`]), if the maximum is [`LOG_FROM_RATIO`] times it or
    /// more; `None` for a linear scale.
    #[must_use]
    pub fn log_floor(&self) -> Option<f64> {
        let (_, hi) = self.value_range()?;
        let smallest = self
            .values
            .iter()
            .copied()
            .filter(|v| v.is_finite() && *v > 0.0)
            .fold(f64::INFINITY, f64::min);
        let floor = smallest.max(hi / LOG_MAX_RATIO);
        (hi > 0.0 && floor.is_finite() && hi / floor >= LOG_FROM_RATIO).then_some(floor)
    }

    /// Where `v` sits on the colour scale, 0 at the low end to 1 at the
    /// maximum: linear over the value range, or logarithmic from
    /// [`IsoluxMap::log_floor`] (values below it at 0).
    ///
    /// Each call scans the values; a loop over pixels takes
    /// [`IsoluxMap::colour_scale`] once instead.
    #[must_use]
    pub fn colour_position(&self, v: f64) -> f64 {
        self.colour_scale().position(v)
    }

    /// The colour scale of the map, computed once from its values.
    #[must_use]
    pub fn colour_scale(&self) -> ColourScale {
        ColourScale {
            range: self.value_range(),
            log_floor: self.log_floor(),
        }
    }

    /// The value at fractional grid position `(fi, fj)`, bilinearly
    /// interpolated; NaN when a neighbour is not finite.
    fn sample(&self, fi: f64, fj: f64) -> f64 {
        let i = (fi.floor().max(0.0) as usize).min(self.nx - 2);
        let j = (fj.floor().max(0.0) as usize).min(self.ny - 2);
        let (u, v) = (fi - i as f64, fj - j as f64);
        let at = |i: usize, j: usize| self.values[j * self.nx + i];
        let bottom = at(i, j) * (1.0 - u) + at(i + 1, j) * u;
        let top = at(i, j + 1) * (1.0 - u) + at(i + 1, j + 1) * u;
        bottom * (1.0 - v) + top * v
    }
}

/// The colour scale of an isolux map ([`IsoluxMap::colour_scale`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ColourScale {
    range: Option<(f64, f64)>,
    log_floor: Option<f64>,
}

impl ColourScale {
    /// Where `v` sits on the scale, 0 at the low end to 1 at the maximum
    /// (see [`IsoluxMap::colour_position`]).
    #[must_use]
    pub fn position(&self, v: f64) -> f64 {
        let Some((lo, hi)) = self.range else {
            return 0.5;
        };
        match self.log_floor {
            Some(floor) => ((v.max(floor) / floor).ln() / (hi / floor).ln()).clamp(0.0, 1.0),
            None if hi > lo => ((v - lo) / (hi - lo)).clamp(0.0, 1.0),
            None => 0.5,
        }
    }
}

/// Where the parts of an isolux map go on a canvas.
struct Layout {
    /// The plot rectangle (metres square).
    plot: Rect,
    /// Width and height left unused beside and below the plot rectangle.
    spare: (i32, i32),
    /// Room for the y tick labels and axis name, and for the x ones.
    left_labels: i32,
    bottom_labels: i32,
}

impl IsoluxMap {
    /// Lays the map out below a header ending at `header_bottom`: y labels
    /// left, colour bar right, x labels and caption below, metres square.
    fn layout<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        m: &Metrics,
        palette: &style::Palette,
        header_bottom: i32,
    ) -> Layout {
        // Room for the unit above the colour bar.
        let unit_style = style::text(m.label(), &palette.text);
        let top = header_bottom + frame::text_size(root, "lx", &unit_style).1 + m.px(12.0);
        let caption: Vec<String> = self.caption.iter().cloned().collect();
        let caption_h = frame::caption_height(root, m, palette, &caption);
        let bottom = m.height - m.margin() - caption_h;
        let tick = style::text(m.tick(), &palette.muted);
        let (tw, th) = frame::text_size(root, "−10.0", &tick);
        let left_labels = tw + th * 2 + m.px(20.0);
        let bottom_labels = th * 3 + m.px(16.0);
        let bar_w = m.px(30.0).max(6) + tw + m.px(40.0);
        let avail_w = m.width - 2 * m.margin() - left_labels - bar_w;
        let avail_h = bottom - top - bottom_labels - m.px(10.0);
        let (xs, ys) = (
            (self.x_range_m.1 - self.x_range_m.0).abs(),
            (self.y_range_m.1 - self.y_range_m.0).abs(),
        );
        let (pw, ph) = if f64::from(avail_w) / f64::from(avail_h.max(1)) > xs / ys {
            ((f64::from(avail_h) * xs / ys) as i32, avail_h)
        } else {
            (avail_w, (f64::from(avail_w) * ys / xs) as i32)
        };
        let (pw, ph) = (pw.max(10), ph.max(10));
        let left = m.margin() + left_labels + (avail_w - pw) / 2;
        // Centre plot, axis labels and caption together.
        Layout {
            plot: (left, top + (avail_h - ph) / 2, pw, ph),
            spare: ((avail_w - pw).max(0), (avail_h - ph).max(0)),
            left_labels,
            bottom_labels,
        }
    }

    /// `options` with the canvas trimmed to the map's shape: the width or
    /// height that the plot rectangle leaves unused (a wall 12 m long and
    /// 3 m high on a square canvas leaves most of its height) is taken off,
    /// down to [`MIN_SIZE`](super::MIN_SIZE). A map with no finite size, or
    /// options that fail [`PlotOptions::validate`], come back unchanged.
    #[must_use]
    pub fn fitted(&self, options: PlotOptions) -> PlotOptions {
        if self.validate().is_err() || options.validate().is_err() || style::ensure_font().is_err()
        {
            return options;
        }
        let mut fitted = options;
        // Fonts scale with the canvas area, so the spare room moves a little
        // as the canvas shrinks: a few rounds settle it.
        for _ in 0..8 {
            let mut scratch = String::new();
            let root =
                plotters_svg::SVGBackend::with_string(&mut scratch, (fitted.width, fitted.height))
                    .into_drawing_area();
            let m = Metrics::new(&fitted, 1);
            let palette = fitted.theme.palette();
            // The header is drawn into the scratch document to learn its height.
            let Ok(header) = frame::header(&root, &m, &palette, &self.title, None) else {
                return options;
            };
            let (sw, sh) = self.layout(&root, &m, &palette, header).spare;
            // Slivers of a few pixels (rounding) are left alone.
            let trim = |side: u32, spare: i32| match u32::try_from(spare) {
                Ok(spare) if spare > side / 50 => side.saturating_sub(spare).max(super::MIN_SIZE),
                _ => side,
            };
            let next = PlotOptions {
                width: trim(fitted.width, sw),
                height: trim(fitted.height, sh),
                ..fitted
            };
            if next == fitted {
                break;
            }
            fitted = next;
        }
        fitted
    }

    /// Paints the colour field between the device pixels of the grid's
    /// corners `(x0, y0)` and `(x1, y1)`: pixel by device pixel on a bitmap,
    /// and on SVG as an embedded PNG of at most [`SVG_RASTER_PIXELS`] a
    /// side that the viewer smooths (a few hundred kB, where cells drawn as
    /// rectangles took megabytes). `colour` takes fractional grid positions;
    /// `None` (no finite value) leaves the background.
    fn draw_field<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        surface: Surface<'_>,
        (c0, c1): ((i32, i32), (i32, i32)),
        palette: &style::Palette,
        colour: impl Fn(f64, f64) -> Option<RGBColor>,
    ) -> Result<()> {
        let (left, top) = (c0.0.min(c1.0), c0.1.min(c1.1));
        let (w, h) = ((c0.0 - c1.0).unsigned_abs(), (c0.1 - c1.1).unsigned_abs());
        if w == 0 || h == 0 {
            return Ok(());
        }
        let (rw, rh) = match surface {
            Surface::Bitmap { .. } => (w, h),
            Surface::Svg { .. } => {
                let k = f64::from(w.max(h)) / f64::from(SVG_RASTER_PIXELS);
                if k > 1.0 {
                    (
                        (f64::from(w) / k).ceil() as u32,
                        (f64::from(h) / k).ceil() as u32,
                    )
                } else {
                    (w, h)
                }
            }
        };
        // Raster pixel centres as fractions of the way from corner 0 to
        // corner 1 (either may be the left or top one), then grid positions.
        let at = |px: u32, n: u32, from: i32, to: i32| {
            let t = (f64::from(px) + 0.5) / f64::from(n);
            if to > from { t } else { 1.0 - t }
        };
        let (nx, ny) = ((self.nx - 1) as f64, (self.ny - 1) as f64);
        let mut pixels = Vec::with_capacity(rw as usize * rh as usize * 4);
        for py in 0..rh {
            let fj = at(py, rh, c0.1, c1.1) * ny;
            for px in 0..rw {
                let fi = at(px, rw, c0.0, c1.0) * nx;
                match (colour(fi, fj), surface) {
                    (Some(c), _) => pixels.extend([c.0, c.1, c.2, 255]),
                    (None, Surface::Bitmap { .. }) => {
                        let b = palette.background;
                        pixels.extend([b.0, b.1, b.2, 255]);
                    }
                    (None, Surface::Svg { .. }) => pixels.extend([0, 0, 0, 0]),
                }
            }
        }
        match surface {
            Surface::Bitmap { .. } => {
                let rgb: Vec<u8> = pixels
                    .chunks_exact(4)
                    .flat_map(|p| [p[0], p[1], p[2]])
                    .collect();
                root.draw(&Blit {
                    pos: (left, top),
                    size: (w, h),
                    rgb,
                })
                .map_err(drawing_error)
            }
            Surface::Svg { rasters } => {
                let size = (w as i32, h as i32);
                rasters
                    .borrow_mut()
                    .push(super::svg_image(&pixels, (rw, rh), (left, top), size)?);
                root.draw(&Rectangle::new(
                    [(left, top), (left + size.0, top + size.1)],
                    super::RASTER_PLACEHOLDER.filled(),
                ))
                .map_err(drawing_error)
            }
        }
    }
}

/// An RGB raster copied onto a bitmap backend at `pos` (device pixels).
struct Blit {
    pos: (i32, i32),
    size: (u32, u32),
    rgb: Vec<u8>,
}

impl<'a> PointCollection<'a, (i32, i32)> for &'a Blit {
    type Point = &'a (i32, i32);
    type IntoIter = std::iter::Once<&'a (i32, i32)>;
    fn point_iter(self) -> Self::IntoIter {
        std::iter::once(&self.pos)
    }
}

impl<DB: DrawingBackend> Drawable<DB> for Blit {
    fn draw<I: Iterator<Item = (i32, i32)>>(
        &self,
        mut points: I,
        backend: &mut DB,
        _: (u32, u32),
    ) -> std::result::Result<(), DrawingErrorKind<DB::ErrorType>> {
        match points.next() {
            Some(pos) => backend.blit_bitmap(pos, self.size, &self.rgb),
            None => Ok(()),
        }
    }
}

/// The plot rectangle in pixels: left, top, width, height.
type Rect = (i32, i32, i32, i32);

impl Draw for IsoluxMap {
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        options: &PlotOptions,
        surface: Surface<'_>,
    ) -> Result<()> {
        self.validate()?;
        let m = Metrics::new(options, surface.pixel_ratio());
        let palette = options.theme.palette();
        let header_bottom = frame::header(root, &m, &palette, &self.title, None)?;
        let caption: Vec<String> = self.caption.iter().cloned().collect();
        let Layout {
            plot,
            spare: _,
            left_labels,
            bottom_labels,
        } = self.layout(root, &m, &palette, header_bottom);
        let (pw, ph) = (plot.2, plot.3);
        frame::caption(
            root,
            &m,
            &palette,
            &caption,
            plot.1 + ph + bottom_labels + m.px(10.0),
        )?;
        let range = self.value_range();

        let area = root.clone().shrink(
            (plot.0 - left_labels, plot.1),
            (
                (pw + left_labels).max(1) as u32,
                (ph + bottom_labels).max(1) as u32,
            ),
        );
        let (x0, x1) = self.x_range_m;
        let (y0, y1) = self.y_range_m;
        let mut chart = ChartBuilder::on(&area)
            .x_label_area_size(bottom_labels)
            .y_label_area_size(left_labels)
            .build_cartesian_2d(x0.min(x1)..x0.max(x1), y0.min(y1)..y0.max(y1))
            .map_err(drawing_error)?;

        // The colour map, as one raster over the plot rectangle.
        if range.is_some() {
            let corners = (
                chart.backend_coord(&(x0, y0)),
                chart.backend_coord(&(x1, y1)),
            );
            let scale = self.colour_scale();
            let colour = |fi: f64, fj: f64| {
                let v = self.sample(fi, fj);
                v.is_finite().then(|| style::viridis(scale.position(v)))
            };
            self.draw_field(root, surface, corners, &palette, colour)?;
        }

        chart
            .configure_mesh()
            .disable_mesh()
            .x_labels(0)
            .y_labels(0)
            .x_desc(self.axis_labels.as_ref().map_or("x (m)", |l| l.0.as_str()))
            .y_desc(self.axis_labels.as_ref().map_or("y (m)", |l| l.1.as_str()))
            .axis_desc_style(style::text(m.label(), &palette.text))
            .axis_style(palette.text.stroke_width(m.stroke(1.5)))
            .draw()
            .map_err(drawing_error)?;
        let axes = (
            Axis::exact(x0, x1, AXIS_TICKS),
            Axis::exact(y0, y1, AXIS_TICKS),
        );
        frame::ticks(root, &chart, &m, &palette, (&axes.0, &axes.1), "", false)?;

        // Contours, then their labels on a patch of their own colour, each
        // where it covers neither a luminaire marker nor an earlier label.
        let levels = self.contour_levels();
        let step = levels_step(&levels);
        let r = m.px(9.0).max(3);
        let mut taken: Vec<Rect> = self
            .luminaires
            .iter()
            .filter(|p| p.0.is_finite() && p.1.is_finite())
            .map(|p| {
                let c = chart.backend_coord(p);
                let gap = m.px(4.0);
                (c.0 - r - gap, c.1 - r - gap, 2 * (r + gap), 2 * (r + gap))
            })
            .collect();
        let label_style = style::text(m.tick(), &palette.text);
        let mut labels = Vec::new();
        let scale = self.colour_scale();
        for (k, &level) in levels.iter().enumerate() {
            let fill = style::viridis(scale.position(level));
            let ink = style::contrasting(fill);
            let lines = contour::isolines(
                &self.values,
                self.nx,
                self.ny,
                self.x_range_m,
                self.y_range_m,
                level,
            );
            for line in &lines {
                chart
                    .draw_series(std::iter::once(PathElement::new(
                        line.clone(),
                        ink.stroke_width(m.stroke(2.0)),
                    )))
                    .map_err(drawing_error)?;
            }
            let text = ticks::format_with_step(level, step);
            let (w, h) = frame::text_size(root, &text, &label_style);
            let pad = (h / 5).max(1);
            let (bw, bh) = (w + 2 * pad, h + 2 * pad);
            let spot = label_spots(&lines, k, self.x_range_m, self.y_range_m)
                .into_iter()
                .map(|p| {
                    let c = chart.backend_coord(&p);
                    (c, (c.0 - bw / 2, c.1 - bh / 2, bw, bh))
                })
                .find(|(_, b)| taken.iter().all(|t| !overlaps(*t, *b)));
            if let Some((pos, bx)) = spot {
                taken.push(bx);
                labels.push((pos, text, fill, ink));
            }
        }
        for (pos, text, fill, ink) in labels {
            frame::boxed_label(root, &text, pos, &style::text(m.tick(), &ink), &fill)?;
        }

        // Luminaires: a ring and a cross, dark on light.
        for &(x, y) in self
            .luminaires
            .iter()
            .filter(|p| p.0.is_finite() && p.1.is_finite())
        {
            let c = chart.backend_coord(&(x, y));
            root.draw(&Circle::new(c, r, palette.background.filled()))
                .map_err(drawing_error)?;
            root.draw(&Circle::new(c, r, palette.text.stroke_width(m.stroke(2.0))))
                .map_err(drawing_error)?;
            for (ax, ay) in [(r, 0), (0, r)] {
                let line = vec![(c.0 - ax, c.1 - ay), (c.0 + ax, c.1 + ay)];
                root.draw(&PathElement::new(
                    line,
                    palette.text.stroke_width(m.stroke(1.0)),
                ))
                .map_err(drawing_error)?;
            }
        }

        let bar: Rect = (plot.0 + pw + m.px(24.0), plot.1, m.px(30.0).max(6), ph);
        draw_colour_bar(root, &m, &palette, bar, self, &levels)
    }
}

/// The spacing of the levels, for label decimals (1 when unknown).
fn levels_step(levels: &[f64]) -> f64 {
    let smallest_gap = levels
        .windows(2)
        .map(|w| (w[1] - w[0]).abs())
        .filter(|d| *d > 0.0)
        .fold(f64::INFINITY, f64::min);
    let smallest_level = levels
        .iter()
        .map(|v| v.abs())
        .filter(|v| *v > 0.0)
        .fold(f64::INFINITY, f64::min);
    let step = smallest_gap.min(smallest_level);
    if step.is_finite() { step } else { 1.0 }
}

/// Where the label of contour number `k` may go, best first: spots along
/// each of its lines (longest first), starting at a position that turns with
/// `k` so labels of nested loops do not stack, away from the border; then,
/// for a level whose lines all hug the border (arcs in the corners of a
/// floor), spots nearer to it, so that every drawn level gets its label.
fn label_spots(
    lines: &[Vec<(f64, f64)>],
    k: usize,
    xr: (f64, f64),
    yr: (f64, f64),
) -> Vec<(f64, f64)> {
    let within = |&(x, y): &(f64, f64), margin: f64| {
        let (fx, fy) = ((x - xr.0) / (xr.1 - xr.0), (y - yr.0) / (yr.1 - yr.0));
        let span = margin..=1.0 - margin;
        span.contains(&fx) && span.contains(&fy)
    };
    let mut sorted: Vec<&Vec<(f64, f64)>> = lines.iter().filter(|l| l.len() >= 2).collect();
    sorted.sort_by_key(|l| std::cmp::Reverse(l.len()));
    let along = |line: &[(f64, f64)]| -> Vec<(f64, f64)> {
        let n = line.len();
        (0..24)
            .map(|t| {
                let frac = (0.125 + 0.29 * k as f64 + f64::from(t) / 24.0).fract();
                line[((frac * n as f64) as usize).min(n - 1)]
            })
            .collect()
    };
    let mut spots: Vec<(f64, f64)> = sorted
        .iter()
        .flat_map(|line| along(line))
        .filter(|p| within(p, BORDER_MARGIN))
        .collect();
    if spots.is_empty() {
        // Short arcs across a corner have few points, mostly on the border:
        // their segments' midpoints too.
        for line in &sorted {
            let mids = line
                .windows(2)
                .map(|w| (0.5 * (w[0].0 + w[1].0), 0.5 * (w[0].1 + w[1].1)));
            spots.extend(
                line.iter()
                    .copied()
                    .chain(mids)
                    .filter(|p| within(p, BORDER_MARGIN_NEAR)),
            );
        }
    }
    spots
}

/// How far from the border (a fraction of the plot's side) contour labels
/// are placed by preference.
const BORDER_MARGIN: f64 = 0.06;
/// How near the border a label may go when its level has no line farther in.
const BORDER_MARGIN_NEAR: f64 = 0.025;

/// Whether two pixel rectangles (left, top, width, height) share any area.
fn overlaps(a: Rect, b: Rect) -> bool {
    a.0 < b.0 + b.2 && b.0 < a.0 + a.2 && a.1 < b.1 + b.3 && b.1 < a.1 + a.3
}

/// The vertical colour bar on the map's colour scale, its ticks the
/// contour levels (or the range's ends without levels), with the unit.
fn draw_colour_bar<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    m: &Metrics,
    palette: &style::Palette,
    (x, y, w, h): Rect,
    map: &IsoluxMap,
    levels: &[f64],
) -> Result<()> {
    let tick = style::text(m.tick(), &palette.muted);
    frame::label(
        root,
        &map.unit,
        (x + w / 2, y - m.px(8.0)),
        &style::text(m.label(), &palette.text),
        (HPos::Center, VPos::Bottom),
    )?;
    let Some((lo, hi)) = map.value_range() else {
        return Ok(());
    };
    let steps = h.clamp(1, 256);
    for s in 0..steps {
        let t = (f64::from(s) + 0.5) / f64::from(steps);
        let (ya, yb) = (y + h - h * s / steps, y + h - h * (s + 1) / steps);
        root.draw(&Rectangle::new(
            [(x, yb), (x + w, ya)],
            style::viridis(t).filled(),
        ))
        .map_err(drawing_error)?;
    }
    root.draw(&Rectangle::new(
        [(x, y), (x + w, y + h)],
        palette.text.stroke_width(m.stroke(1.0)),
    ))
    .map_err(drawing_error)?;
    let scale = map.colour_scale();
    let pixel = |v: f64| y + h - (scale.position(v) * f64::from(h)).round() as i32;
    let shown: Vec<f64> = levels
        .iter()
        .copied()
        .filter(|v| (lo..=hi).contains(v))
        .collect();
    let (marks, step) = if shown.is_empty() {
        let ends = if hi > lo { vec![lo, hi] } else { vec![lo] };
        (
            ends,
            ticks::nice_step((hi - lo).abs(), DEFAULT_TICKS) / 10.0,
        )
    } else {
        (shown, levels_step(levels))
    };
    let (_, th) = frame::text_size(root, "0", &tick);
    let mut last_label: Option<i32> = None;
    for v in marks {
        let py = pixel(v);
        let ink = style::contrasting(style::viridis(scale.position(v)));
        root.draw(&PathElement::new(
            vec![(x, py), (x + w, py)],
            ink.stroke_width(m.stroke(2.0)),
        ))
        .map_err(drawing_error)?;
        root.draw(&PathElement::new(
            vec![(x + w, py), (x + w + m.px(6.0), py)],
            palette.text.stroke_width(m.stroke(1.0)),
        ))
        .map_err(drawing_error)?;
        // Levels closer than a text line keep their mark but not a label.
        if last_label.is_some_and(|l| (l - py).abs() < th) {
            continue;
        }
        last_label = Some(py);
        frame::label(
            root,
            &ticks::format_with_step(v, step),
            (x + w + m.px(10.0), py),
            &tick,
            (HPos::Left, VPos::Center),
        )?;
    }
    Ok(())
}

output_methods!(IsoluxMap);

#[cfg(test)]
mod tests {
    use super::*;

    /// A level drawn only as a short arc across a corner of the floor (the
    /// darkest level of four downlights) still gets a place for its label,
    /// and a line well inside keeps its spots away from the border.
    #[test]
    fn a_corner_arc_gets_a_label_spot() {
        let (xr, yr) = ((0.0, 6.0), (0.0, 6.0));
        let arc = vec![(0.405, 0.0), (0.25, 0.14), (0.14, 0.25), (0.0, 0.405)];
        let spots = label_spots(&[arc], 0, xr, yr);
        assert!(!spots.is_empty());
        for (x, y) in &spots {
            assert!(x / 6.0 >= BORDER_MARGIN_NEAR && y / 6.0 >= BORDER_MARGIN_NEAR);
        }
        let ring: Vec<(f64, f64)> = (0..=40)
            .map(|i| {
                let a = f64::from(i) * std::f64::consts::TAU / 40.0;
                (3.0 + 2.0 * a.cos(), 3.0 + 2.0 * a.sin())
            })
            .collect();
        let spots = label_spots(&[ring], 1, xr, yr);
        assert!(spots.len() > 10);
        assert!(
            spots
                .iter()
                .all(|(x, y)| (0.9..=5.1).contains(x) && (0.9..=5.1).contains(y))
        );
    }

    fn map(nx: usize, ny: usize, values: Vec<f64>) -> IsoluxMap {
        IsoluxMap {
            nx,
            ny,
            x_range_m: (-1.0, 1.0),
            y_range_m: (-1.0, 1.0),
            values,
            unit: "lx".into(),
            ..IsoluxMap::default()
        }
    }

    #[test]
    fn validation_names_the_problem() {
        assert!(map(2, 2, vec![1.0; 4]).validate().is_ok());
        for bad in [
            map(1, 1, vec![1.0]),
            map(2, 2, vec![1.0; 3]),
            map(0, 0, vec![]),
        ] {
            assert!(matches!(bad.validate(), Err(Error::Argument(_))));
        }
        let mut zero = map(2, 2, vec![1.0; 4]);
        zero.x_range_m = (1.0, 1.0);
        assert!(matches!(zero.validate(), Err(Error::Argument(_))));
    }

    #[test]
    fn automatic_levels_are_nice_and_inside() {
        let m = map(2, 2, vec![3.0, 97.0, 50.0, f64::NAN]);
        assert_eq!(m.value_range(), Some((3.0, 97.0)));
        assert_eq!(m.contour_levels(), vec![20.0, 40.0, 60.0, 80.0]);
        let given = IsoluxMap {
            levels: Some(vec![5.0, f64::NAN]),
            ..m
        };
        assert_eq!(given.contour_levels(), vec![5.0]);
        assert!(map(2, 2, vec![f64::NAN; 4]).contour_levels().is_empty());
    }

    #[test]
    fn bilinear_sampling_interpolates_corners() {
        let m = map(2, 2, vec![0.0, 1.0, 2.0, 3.0]);
        assert!((m.sample(0.5, 0.5) - 1.5).abs() < 1e-12);
        assert!((m.sample(1.0, 1.0) - 3.0).abs() < 1e-12);
    }
}
