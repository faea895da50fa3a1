//! Title, legend and caption blocks shared by the diagrams, in pixels.
//!
//! Sizes scale with the canvas as `(√(width · height) / 1000)^0.6`, so a
//! 480-pixel square keeps readable 12-pixel labels while a 1000-pixel one
//! gets 18-pixel labels, and a wide strip (an isolux map of a wall, 1000 ×
//! 300) still gets 12-pixel ones rather than the 9 its short side would give.

use plotters::chart::ChartContext;
use plotters::coord::Shift;
use plotters::coord::cartesian::Cartesian2d;
use plotters::coord::types::RangedCoordf64;
use plotters::element::{Circle, DashedPathElement, PathElement, Rectangle, Text};
use plotters::prelude::{DrawingArea, DrawingBackend};
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{Color, RGBColor, TextStyle};

use super::style::{self, Palette};
use super::ticks::{self, Axis};
use super::{Curve, Dash, PlotOptions, drawing_error};
use crate::error::Result;

/// Font sizes and spacings for one canvas size.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Metrics {
    /// Canvas width in pixels.
    pub(crate) width: i32,
    /// Canvas height in pixels.
    pub(crate) height: i32,
    /// The size factor (1 at 1000 pixels).
    pub(crate) scale: f64,
    /// Device pixels per picture pixel: the thinnest line.
    ratio: i32,
}

impl Metrics {
    /// The metrics of a canvas of the size in `options`, drawn with
    /// `pixel_ratio` device pixels per pixel (2 when a PNG is rendered at
    /// twice the size and averaged down): every length scales by the ratio,
    /// so the picture is the same, only finer.
    #[must_use]
    pub(crate) fn new(options: &PlotOptions, pixel_ratio: u32) -> Self {
        let side = (f64::from(options.width) * f64::from(options.height)).sqrt();
        let device =
            |v: u32| i32::try_from(u64::from(v) * u64::from(pixel_ratio)).unwrap_or(i32::MAX);
        Metrics {
            width: device(options.width),
            height: device(options.height),
            scale: (side / 1000.0).powf(0.6) * f64::from(pixel_ratio),
            ratio: i32::try_from(pixel_ratio).unwrap_or(1).max(1),
        }
    }

    /// A line width of `px` pixels at 1000-pixel size, scaled, and never
    /// thinner than one picture pixel (the pixel ratio in device pixels).
    #[must_use]
    pub(crate) fn stroke(&self, px: f64) -> u32 {
        self.px(px).max(self.ratio).unsigned_abs()
    }

    /// A length of `px` pixels at 1000-pixel size, scaled.
    #[must_use]
    pub(crate) fn px(&self, px: f64) -> i32 {
        (px * self.scale).round() as i32
    }

    /// Title font size.
    #[must_use]
    pub(crate) fn title(&self) -> f64 {
        30.0 * self.scale
    }

    /// Subtitle and legend font size.
    #[must_use]
    pub(crate) fn label(&self) -> f64 {
        20.0 * self.scale
    }

    /// Tick label font size.
    #[must_use]
    pub(crate) fn tick(&self) -> f64 {
        18.0 * self.scale
    }

    /// Outer margin.
    #[must_use]
    pub(crate) fn margin(&self) -> i32 {
        self.px(24.0).max(6)
    }
}

/// The size of `text` in `style`, in pixels (zero when it cannot be measured).
pub(crate) fn text_size<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    text: &str,
    style: &TextStyle<'_>,
) -> (i32, i32) {
    root.estimate_text_size(text, style)
        .map(|(w, h)| {
            (
                i32::try_from(w).unwrap_or(i32::MAX),
                i32::try_from(h).unwrap_or(i32::MAX),
            )
        })
        .unwrap_or((0, 0))
}

/// Draws `text` with its anchor `pos` at `(x, y)`.
pub(crate) fn label<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    text: &str,
    (x, y): (i32, i32),
    style: &TextStyle<'_>,
    pos: (HPos, VPos),
) -> Result<()> {
    if text.is_empty() {
        return Ok(());
    }
    let style = style.pos(Pos::new(pos.0, pos.1));
    root.draw(&Text::new(text.to_owned(), (x, y), style))
        .map_err(drawing_error)
}

/// Shrinks a font size so that `text` fits in `width` pixels (down to 60 %).
fn fitted<'a, DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    text: &str,
    make: impl Fn(f64) -> TextStyle<'a>,
    size: f64,
    width: i32,
) -> TextStyle<'a> {
    let (w, _) = text_size(root, text, &make(size));
    if w > width && w > 0 {
        make((size * f64::from(width) / f64::from(w)).max(size * 0.6))
    } else {
        make(size)
    }
}

/// Paints the background and draws the centred title and subtitle; returns
/// the y coordinate below them.
pub(crate) fn header<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    m: &Metrics,
    palette: &Palette,
    title: &str,
    subtitle: Option<&str>,
) -> Result<i32> {
    root.fill(&palette.background).map_err(drawing_error)?;
    let avail = m.width - 2 * m.margin();
    let title_style = fitted(
        root,
        title,
        |s| style::bold(s, &palette.text),
        m.title(),
        avail,
    );
    let y = stack(root, m, m.margin(), &[(title, title_style)])?;
    caption(
        root,
        m,
        palette,
        &subtitle.map(str::to_owned).into_iter().collect::<Vec<_>>(),
        y,
    )
}

/// Draws non-empty lines centred, one below the other from `top`; returns
/// the y coordinate below them.
fn stack<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    m: &Metrics,
    top: i32,
    lines: &[(&str, TextStyle<'_>)],
) -> Result<i32> {
    let mut y = top;
    for (text, style) in lines.iter().filter(|(t, _)| !t.is_empty()) {
        label(
            root,
            text,
            (m.width / 2, y),
            style,
            (HPos::Center, VPos::Top),
        )?;
        y += text_size(root, text, style).1 + m.px(8.0);
    }
    Ok(y)
}

/// Caption lines with their fitted muted styles.
fn caption_lines<'t, DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    m: &Metrics,
    palette: &Palette,
    lines: &'t [String],
) -> Vec<(&'t str, TextStyle<'static>)> {
    let avail = m.width - 2 * m.margin();
    lines
        .iter()
        .map(|t| {
            let style = fitted(
                root,
                t,
                |s| style::text(s, &palette.muted),
                m.label(),
                avail,
            );
            (t.as_str(), style)
        })
        .collect()
}

/// Legend entries for labelled curves, in their colours and dashes.
pub(crate) fn curve_entries(palette: &Palette, curves: &[Curve]) -> Vec<Entry> {
    curves
        .iter()
        .enumerate()
        .map(|(k, c)| Entry {
            label: c.label.clone(),
            color: palette.curve(c.colour_index(k)),
            stroke: c.style.dash,
            dot: None,
        })
        .collect()
}

/// How a legend entry's sample line is drawn.
pub(crate) type Stroke = Dash;

/// The on and off lengths, in device pixels, of a dash pattern, repeated
/// along the line (none for a solid line).
fn dash_pattern(m: &Metrics, dash: Dash) -> Vec<f64> {
    let px = |v: f64| f64::from(m.px(v).max(1));
    match dash {
        Dash::Dashed => vec![px(12.0), px(6.0)],
        Dash::Dotted => vec![px(3.0), px(5.0)],
        Dash::DashDot => vec![px(12.0), px(5.0), px(3.0), px(5.0)],
        _ => Vec::new(),
    }
}

/// The "on" pieces of `pixels` under the repeated on/off `pattern`,
/// measured along the line.
fn dashed_pieces(pixels: &[(i32, i32)], pattern: &[f64]) -> Vec<Vec<(i32, i32)>> {
    let mut pieces = Vec::new();
    if pattern.is_empty() || pattern.iter().any(|l| *l <= 0.0) {
        return vec![pixels.to_vec()];
    }
    let (mut k, mut left) = (0usize, pattern[0]);
    let mut current: Vec<(i32, i32)> = pixels.first().copied().into_iter().collect();
    for w in pixels.windows(2) {
        let (a, b) = (
            (f64::from(w[0].0), f64::from(w[0].1)),
            (f64::from(w[1].0), f64::from(w[1].1)),
        );
        let length = (b.0 - a.0).hypot(b.1 - a.1);
        let mut at = 0.0;
        while length - at > left {
            at += left;
            let t = at / length;
            let p = (
                (a.0 + t * (b.0 - a.0)).round() as i32,
                (a.1 + t * (b.1 - a.1)).round() as i32,
            );
            if k % 2 == 0 {
                current.push(p);
                pieces.push(std::mem::take(&mut current));
            } else {
                current = vec![p];
            }
            k = (k + 1) % pattern.len();
            left = pattern[k];
        }
        left -= length - at;
        if k % 2 == 0 {
            current.push(w[1]);
        }
    }
    if current.len() > 1 {
        pieces.push(current);
    }
    pieces
}

/// Draws a polyline of device pixels in `colour`, `width` wide, dashed as
/// `dash` asks.
pub(crate) fn polyline<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    m: &Metrics,
    pixels: Vec<(i32, i32)>,
    colour: RGBColor,
    width: u32,
    dash: Dash,
) -> Result<()> {
    let style = colour.stroke_width(width);
    match dash_pattern(m, dash).as_slice() {
        [] => root.draw(&PathElement::new(pixels, style)),
        &[on, off] => root.draw(&DashedPathElement::new(
            pixels, on as u32, off as u32, style,
        )),
        pattern => dashed_pieces(&pixels, pattern)
            .into_iter()
            .try_for_each(|piece| root.draw(&PathElement::new(piece, style))),
    }
    .map_err(drawing_error)
}

/// One legend entry: a short sample line and its label.
#[derive(Debug, Clone)]
pub(crate) struct Entry {
    /// The text.
    pub(crate) label: String,
    /// The line colour.
    pub(crate) color: RGBColor,
    /// The line kind.
    pub(crate) stroke: Stroke,
    /// A dot instead of the line, filled (`true`) or open: for marks drawn
    /// as points on the curves.
    pub(crate) dot: Option<bool>,
}

/// `entries` with every label that would not fit `width` alone on a row
/// shortened in the middle (`holg__eulu…batwing.ldt`), so that no legend
/// text runs off the canvas.
fn fitted_entries<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    m: &Metrics,
    palette: &Palette,
    entries: &[Entry],
    width: i32,
) -> Vec<Entry> {
    let style = style::text(m.label(), &palette.text);
    let room = width - (m.px(34.0) + m.px(8.0));
    entries
        .iter()
        .map(|e| {
            let mut e = e.clone();
            let chars: Vec<char> = e.label.chars().collect();
            let mut cut = 0;
            while text_size(root, &e.label, &style).0 > room && cut + 2 < chars.len() {
                cut += 1;
                let keep = chars.len() - cut;
                let head: String = chars[..keep / 2].iter().collect();
                let tail: String = chars[chars.len() - (keep - keep / 2)..].iter().collect();
                e.label = format!("{head}…{tail}");
            }
            e
        })
        .collect()
}

/// The height a centred, wrapped legend would take in `width` pixels.
pub(crate) fn legend_height<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    m: &Metrics,
    palette: &Palette,
    entries: &[Entry],
    width: i32,
) -> i32 {
    let entries = fitted_entries(root, m, palette, entries, width);
    let rows = legend_rows(root, m, palette, &entries, width);
    let line = m.px(30.0);
    rows.len() as i32 * line
}

/// Entries grouped into rows that fit `width`, each with its pixel width.
fn legend_rows<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    m: &Metrics,
    palette: &Palette,
    entries: &[Entry],
    width: i32,
) -> Vec<Vec<(usize, i32)>> {
    let style = style::text(m.label(), &palette.text);
    let sample = m.px(34.0) + m.px(8.0);
    let gap = m.px(28.0);
    let mut rows: Vec<Vec<(usize, i32)>> = Vec::new();
    let mut used = 0;
    for (k, e) in entries.iter().enumerate() {
        let w = sample + text_size(root, &e.label, &style).0;
        match rows.last_mut() {
            Some(row) if used + gap + w <= width => {
                used += gap + w;
                row.push((k, w));
            }
            _ => {
                used = w;
                rows.push(vec![(k, w)]);
            }
        }
    }
    rows
}

/// Draws a centred, wrapped legend with its top at `top`; returns the y
/// coordinate below it.
pub(crate) fn legend<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    m: &Metrics,
    palette: &Palette,
    entries: &[Entry],
    top: i32,
) -> Result<i32> {
    let width = m.width - 2 * m.margin();
    let entries = fitted_entries(root, m, palette, entries, width);
    let style = style::text(m.label(), &palette.text);
    let line = m.px(30.0);
    let gap = m.px(28.0);
    let sample = m.px(34.0);
    let mut y = top + line / 2;
    for row in legend_rows(root, m, palette, &entries, width) {
        let total: i32 = row.iter().map(|(_, w)| w).sum::<i32>() + gap * (row.len() as i32 - 1);
        let mut x = (m.width - total) / 2;
        for (k, w) in row {
            let e = &entries[k];
            match e.dot {
                None => {
                    let pts = vec![(x, y), (x + sample, y)];
                    polyline(root, m, pts, e.color, m.stroke(3.0), e.stroke)?;
                }
                Some(filled) => dot(root, m, palette, (x + sample / 2, y), e.color, filled)?,
            }
            label(
                root,
                &e.label,
                (x + sample + m.px(8.0), y),
                &style,
                (HPos::Left, VPos::Center),
            )?;
            x += w + gap;
        }
        y += line;
    }
    Ok(y - line / 2)
}

/// A mark dot at `at`: filled in `colour`, or a ring of it on the
/// background.
pub(crate) fn dot<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    m: &Metrics,
    palette: &Palette,
    at: (i32, i32),
    colour: RGBColor,
    filled: bool,
) -> Result<()> {
    let r = m.px(5.5).max(2);
    if filled {
        root.draw(&Circle::new(at, r, colour.filled()))
    } else {
        root.draw(&Circle::new(at, r, palette.background.filled()))
            .and_then(|()| root.draw(&Circle::new(at, r, colour.stroke_width(m.stroke(2.0)))))
    }
    .map_err(drawing_error)
}

/// The height of the caption block that [`caption`] would draw.
pub(crate) fn caption_height<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    m: &Metrics,
    palette: &Palette,
    lines: &[String],
) -> i32 {
    caption_lines(root, m, palette, lines)
        .iter()
        .filter(|(t, _)| !t.is_empty())
        .map(|(t, style)| text_size(root, t, style).1 + m.px(8.0))
        .sum()
}

/// Draws centred caption lines from `top` down; returns the y below them.
pub(crate) fn caption<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    m: &Metrics,
    palette: &Palette,
    lines: &[String],
    top: i32,
) -> Result<i32> {
    stack(root, m, top, &caption_lines(root, m, palette, lines))
}

/// Draws caption lines at the bottom of the canvas; returns the top of the
/// block.
pub(crate) fn footer<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    m: &Metrics,
    palette: &Palette,
    lines: &[String],
) -> Result<i32> {
    let top = m.height - m.margin() - caption_height(root, m, palette, lines);
    caption(root, m, palette, lines, top)?;
    Ok(top)
}

/// Draws `text` on a filled box of `fill`, centred at `(x, y)`.
pub(crate) fn boxed_label<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    text: &str,
    (x, y): (i32, i32),
    style: &TextStyle<'_>,
    fill: &RGBColor,
) -> Result<()> {
    let (w, h) = text_size(root, text, style);
    let pad = (h / 5).max(1);
    root.draw(&Rectangle::new(
        [
            (x - w / 2 - pad, y - h / 2 - pad),
            (x + w / 2 + pad, y + h / 2 + pad),
        ],
        fill.filled(),
    ))
    .map_err(drawing_error)?;
    label(root, text, (x, y), style, (HPos::Center, VPos::Center))
}

/// Tick marks and labels on the bottom and left axes of `chart`, with grid
/// lines across the plot when `grid` is set; `x_suffix` follows x labels.
pub(crate) fn ticks<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    chart: &ChartContext<'_, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    m: &Metrics,
    palette: &Palette,
    (xa, ya): (&Axis, &Axis),
    x_suffix: &str,
    grid: bool,
) -> Result<()> {
    let style = style::text(m.tick(), &palette.muted);
    let grid_style = palette.grid_minor.stroke_width(m.stroke(1.0));
    let mark_style = palette.text.stroke_width(m.stroke(1.5));
    let (mark, gap) = (m.px(6.0).max(2), m.px(10.0).max(3));
    for &x in &xa.ticks {
        let (px, bottom) = chart.backend_coord(&(x, ya.min));
        if grid {
            let (_, top) = chart.backend_coord(&(x, ya.max));
            root.draw(&PathElement::new(vec![(px, bottom), (px, top)], grid_style))
                .map_err(drawing_error)?;
        }
        root.draw(&PathElement::new(
            vec![(px, bottom), (px, bottom + mark)],
            mark_style,
        ))
        .map_err(drawing_error)?;
        let text = format!("{}{x_suffix}", ticks::format_with_step(x, xa.step));
        label(
            root,
            &text,
            (px, bottom + gap),
            &style,
            (HPos::Center, VPos::Top),
        )?;
    }
    for &y in &ya.ticks {
        let (left, py) = chart.backend_coord(&(xa.min, y));
        if grid {
            let (right, _) = chart.backend_coord(&(xa.max, y));
            root.draw(&PathElement::new(vec![(left, py), (right, py)], grid_style))
                .map_err(drawing_error)?;
        }
        root.draw(&PathElement::new(
            vec![(left - mark, py), (left, py)],
            mark_style,
        ))
        .map_err(drawing_error)?;
        let text = ticks::group_thousands(&ticks::format_with_step(y, ya.step));
        label(
            root,
            &text,
            (left - gap, py),
            &style,
            (HPos::Right, VPos::Center),
        )?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A dash-dot line is cut into the pattern's "on" pieces, measured
    /// along the line across its corners.
    #[test]
    fn dashed_pieces_follow_the_pattern_along_the_line() {
        // An L: 60 px right, then 30 px down.
        let line = [(0, 0), (60, 0), (60, 30)];
        let pieces = dashed_pieces(&line, &[12.0, 5.0, 3.0, 5.0]);
        let length = |p: &[(i32, i32)]| -> f64 {
            p.windows(2)
                .map(|w| f64::from(w[1].0 - w[0].0).hypot(f64::from(w[1].1 - w[0].1)))
                .sum()
        };
        // Period 25 over 90 px: on 0–12, 17–20, 25–37, 42–45, 50–62 (across
        // the corner), 67–70, 75–87.
        let lengths: Vec<f64> = pieces.iter().map(|p| length(p)).collect();
        assert_eq!(lengths.len(), 7, "{pieces:?}");
        for (got, want) in lengths.iter().zip([12.0, 3.0, 12.0, 3.0, 12.0, 3.0, 12.0]) {
            assert!((got - want).abs() <= 1.5, "{lengths:?}");
        }
        assert_eq!(pieces[4], vec![(50, 0), (60, 0), (60, 2)]);
        // No pattern: the line itself.
        assert_eq!(dashed_pieces(&line, &[]), vec![line.to_vec()]);
    }
}
