//! Diagrams of light distributions: polar, Cartesian and isolux, as SVG or PNG.
//!
//! Plain data in, a picture out: the diagram types hold numbers and labels
//! only, and know nothing of file formats or samplers. Each has
//! `render_svg`, `render_png`, `render` (either, by [`ImageFormat`]) and
//! `write` (format from the file extension, written atomically).
//!
//! ```
//! use gonio::plot::{CartesianPlot, Curve, PlotOptions};
//!
//! let cosine: Vec<(f64, f64)> = (0..=90)
//!     .map(|g| (f64::from(g), 1000.0 * f64::from(g).to_radians().cos()))
//!     .collect();
//! let plot = CartesianPlot {
//!     title: "Lambertian".into(),
//!     x_label: "γ (°)".into(),
//!     y_label: "intensity (cd)".into(),
//!     curves: vec![Curve { label: "C0".into(), points: cosine, ..Curve::default() }],
//!     ..CartesianPlot::default()
//! };
//! let svg = plot.render_svg(&PlotOptions::default())?;
//! assert!(svg.contains("Lambertian"));
//! # Ok::<(), gonio::Error>(())
//! ```
//!
//! Degenerate data never panics. Curves that are empty or hold only NaN draw
//! an empty frame (rings or axes with a default scale); non-finite points are
//! skipped. Requests that cannot make a picture at all (a size out of
//! [`MIN_SIZE`]..=[`MAX_SIZE`], an isolux grid whose `values` do not match
//! `nx × ny`, fewer than 2 × 2 samples, or an empty or non-finite range) are
//! [`Error::Argument`].

mod cartesian;
pub mod contour;
pub mod diagrams;
mod frame;
mod isocandela;
mod isolux;
mod polar;
mod style;
mod ticks;

use std::cell::RefCell;
use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::{DrawingArea, DrawingBackend, IntoDrawingArea, RGBColor};
use plotters_bitmap::BitMapBackend;
use plotters_svg::SVGBackend;

pub use cartesian::{CartesianPlot, Curve, CurveStyle, Dash};
pub use diagrams::{
    DiagramSpec, Overlaid, cartesian_overlay, cartesian_plot, isocandela_plot, isolux_map,
    polar_diagram, polar_overlay,
};
pub use isocandela::{IsocandelaDiagram, isocandela_diagram};
pub use isolux::{ColourScale, IsoluxMap, LOG_FROM_RATIO, LOG_MAX_RATIO};
pub use polar::{
    AngleMarks, HIDDEN_TOLERANCE, MarkStyle, PolarCurve, PolarDiagram, PolarLayout, project,
};
pub use style::{FONT_FAMILY, Theme};

use crate::error::{Error, Result};

/// The smallest accepted width or height, in pixels.
pub const MIN_SIZE: u32 = 100;
/// The largest accepted width or height, in pixels.
pub const MAX_SIZE: u32 = 16_384;
/// The largest accepted pixel count (width × height): 64 Mpx, 192 MiB of RGB.
pub const MAX_PIXELS: u64 = 64 << 20;

/// Size and look of a rendered diagram.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct PlotOptions {
    /// Width in pixels (SVG user units). By default 1000.
    pub width: u32,
    /// Height in pixels (SVG user units). By default 1000.
    pub height: u32,
    /// Colour scheme. By default [`Theme::Light`].
    pub theme: Theme,
}

impl Default for PlotOptions {
    fn default() -> Self {
        PlotOptions {
            width: 1000,
            height: 1000,
            theme: Theme::Light,
        }
    }
}

impl PlotOptions {
    /// Options of the given size with the light theme.
    #[must_use]
    pub const fn new(width: u32, height: u32) -> Self {
        PlotOptions {
            width,
            height,
            theme: Theme::Light,
        }
    }

    /// These options with another theme.
    #[must_use]
    pub const fn with_theme(mut self, theme: Theme) -> Self {
        self.theme = theme;
        self
    }

    /// Checks the size against [`MIN_SIZE`], [`MAX_SIZE`] and [`MAX_PIXELS`].
    pub fn validate(&self) -> Result<()> {
        let in_range = |v: u32| (MIN_SIZE..=MAX_SIZE).contains(&v);
        if !in_range(self.width) || !in_range(self.height) {
            return Err(Error::Argument(format!(
                "plot: size {} × {} must be between {MIN_SIZE} and {MAX_SIZE} pixels a side",
                self.width, self.height
            )));
        }
        if u64::from(self.width) * u64::from(self.height) > MAX_PIXELS {
            return Err(Error::Argument(format!(
                "plot: size {} × {} exceeds {MAX_PIXELS} pixels",
                self.width, self.height
            )));
        }
        Ok(())
    }
}

/// An output encoding.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum ImageFormat {
    /// Scalable vector graphics (text stays text).
    Svg,
    /// Portable network graphics, 8-bit RGB.
    Png,
}

impl ImageFormat {
    /// The format named by a path's extension (`.svg` or `.png`, any case).
    ///
    /// Any other extension, or none, is [`Error::Argument`].
    pub fn from_path(path: &Path) -> Result<Self> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        match ext.as_deref() {
            Some("svg") => Ok(ImageFormat::Svg),
            Some("png") => Ok(ImageFormat::Png),
            _ => Err(Error::Argument(format!(
                "{}: unknown image format (expected .svg or .png)",
                path.display()
            ))),
        }
    }
}

/// A diagram that can paint itself on any plotters backend.
///
/// The one place where the three diagram kinds differ; everything about
/// backends, encoding and files is shared below.
pub(crate) trait Draw {
    /// Paints the whole diagram on `root`, which is already the full canvas:
    /// `options` sized, times the surface's pixel ratio a side.
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        options: &PlotOptions,
        surface: Surface<'_>,
    ) -> Result<()>;
}

/// What a diagram is drawn on, beyond its plotters backend.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Surface<'a> {
    /// A bitmap with `ratio` device pixels per picture pixel a side.
    Bitmap {
        /// Device pixels per picture pixel.
        ratio: u32,
    },
    /// An SVG document. A raster (the isolux colour field) cannot go
    /// through plotters' SVG backend without drawing every pixel as a
    /// rectangle, so it is drawn as a [`RASTER_PLACEHOLDER`] rectangle and
    /// its `<image>` element is queued here; [`render_svg`] swaps them.
    Svg {
        /// The `<image>` elements, in drawing order.
        rasters: &'a RefCell<Vec<String>>,
    },
}

impl Surface<'_> {
    /// Device pixels per picture pixel.
    pub(crate) fn pixel_ratio(self) -> u32 {
        match self {
            Surface::Bitmap { ratio } => ratio,
            Surface::Svg { .. } => 1,
        }
    }
}

/// The fill of the rectangles that stand for rasters in an SVG document
/// until [`render_svg`] replaces them (a colour no diagram uses).
pub(crate) const RASTER_PLACEHOLDER: RGBColor = RGBColor(1, 2, 3);

/// Converts a plotters failure into a crate error.
pub(crate) fn drawing_error(e: impl std::fmt::Display) -> Error {
    Error::Render(format!("plot: drawing failed: {e}"))
}

/// Renders `diagram` as an SVG document.
fn render_svg<D: Draw>(diagram: &D, options: &PlotOptions) -> Result<String> {
    options.validate()?;
    style::ensure_font()?;
    let mut svg = String::new();
    let rasters = RefCell::new(Vec::new());
    {
        let root =
            SVGBackend::with_string(&mut svg, (options.width, options.height)).into_drawing_area();
        diagram.draw(&root, options, Surface::Svg { rasters: &rasters })?;
        root.present().map_err(drawing_error)?;
    }
    embed_rasters(&svg, &rasters.into_inner())
}

/// `svg` with its [`RASTER_PLACEHOLDER`] rectangles replaced, in order, by
/// `images`.
fn embed_rasters(svg: &str, images: &[String]) -> Result<String> {
    let (r, g, b) = (
        RASTER_PLACEHOLDER.0,
        RASTER_PLACEHOLDER.1,
        RASTER_PLACEHOLDER.2,
    );
    let fill = format!("fill=\"#{r:02X}{g:02X}{b:02X}\"");
    let mut out = String::with_capacity(svg.len() + images.iter().map(String::len).sum::<usize>());
    let mut rest = svg;
    for image in images {
        let placeholder = rest.find(&fill).and_then(|at| {
            let start = rest[..at].rfind("<rect")?;
            let end = at + rest[at..].find("/>")? + 2;
            Some((start, end))
        });
        let Some((start, end)) = placeholder else {
            return Err(Error::Argument(
                "plot: a raster's placeholder is missing from the SVG".into(),
            ));
        };
        out.push_str(&rest[..start]);
        out.push_str(image);
        rest = &rest[end..];
    }
    out.push_str(rest);
    Ok(out)
}

/// RGBA pixels (`w` × `h`, rows top down) as an SVG `<image>` element
/// stretched over the rectangle at `(x, y)` of `size` user units, the pixels
/// embedded as a base64 PNG (viewers smooth it when they scale it up).
pub(crate) fn svg_image(
    rgba: &[u8],
    (w, h): (u32, u32),
    (x, y): (i32, i32),
    size: (i32, i32),
) -> Result<String> {
    let mut png = Vec::new();
    image::ImageEncoder::write_image(
        image::codecs::png::PngEncoder::new(&mut png),
        rgba,
        w,
        h,
        image::ExtendedColorType::Rgba8,
    )
    .map_err(|e| Error::Render(format!("plot: PNG encoding failed: {e}")))?;
    Ok(format!(
        "<image x=\"{x}\" y=\"{y}\" width=\"{}\" height=\"{}\" preserveAspectRatio=\"none\" \
         xmlns:xlink=\"http://www.w3.org/1999/xlink\" xlink:href=\"data:image/png;base64,{}\"/>\n",
        size.0,
        size.1,
        base64(&png)
    ))
}

/// Standard base64 (RFC 4648, with `=` padding).
fn base64(bytes: &[u8]) -> String {
    const DIGITS: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = u32::from(b[0]) << 16 | u32::from(b[1]) << 8 | u32::from(b[2]);
        for k in 0..4 {
            if k <= chunk.len() {
                out.push(char::from(DIGITS[(n >> (18 - 6 * k) & 63) as usize]));
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// Device pixels per PNG pixel a side: the picture is drawn this much larger
/// and averaged down, which anti-aliases lines, markers and area edges that
/// the bitmap backend draws hard-edged.
const PNG_SUPERSAMPLING: u32 = 2;

/// Renders `diagram` as encoded PNG bytes.
fn render_png<D: Draw>(diagram: &D, options: &PlotOptions) -> Result<Vec<u8>> {
    options.validate()?;
    style::ensure_font()?;
    let (w, h) = (options.width, options.height);
    // Supersample unless that would pass the pixel limit (very large canvases
    // are fine enough as they are). Bounded by MAX_PIXELS, so no overflow.
    let ratio = if u64::from(w) * u64::from(h) * u64::from(PNG_SUPERSAMPLING).pow(2) <= MAX_PIXELS {
        PNG_SUPERSAMPLING
    } else {
        1
    };
    let (dw, dh) = (w * ratio, h * ratio);
    let mut rgb = vec![0u8; dw as usize * dh as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (dw, dh)).into_drawing_area();
        diagram.draw(&root, options, Surface::Bitmap { ratio })?;
        root.present().map_err(drawing_error)?;
    }
    let rgb = downsample(&rgb, (w, h), ratio);
    let mut png = Vec::new();
    image::ImageEncoder::write_image(
        image::codecs::png::PngEncoder::new(&mut png),
        &rgb,
        w,
        h,
        image::ExtendedColorType::Rgb8,
    )
    .map_err(|e| Error::Render(format!("plot: PNG encoding failed: {e}")))?;
    Ok(png)
}

/// Averages each `ratio` × `ratio` block of an RGB image `ratio` times the
/// size `(w, h)`, in linear light (sRGB decoded and re-encoded), so that an
/// edge half covered is half as bright, not darker.
fn downsample(rgb: &[u8], (w, h): (u32, u32), ratio: u32) -> Vec<u8> {
    if ratio == 1 {
        return rgb.to_vec();
    }
    let to_linear: Vec<f32> = (0..=255u8).map(style::srgb_to_linear).collect();
    let to_srgb = style::linear_to_srgb_table();
    let (w, h, r) = (w as usize, h as usize, ratio as usize);
    let row = w * r * 3;
    let scale = (to_srgb.len() - 1) as f32 / (r * r) as f32;
    let mut out = Vec::with_capacity(w * h * 3);
    let mut sums = vec![[0.0f32; 3]; w];
    for y in 0..h {
        sums.fill([0.0; 3]);
        for line in rgb[y * r * row..(y + 1) * r * row].chunks_exact(row) {
            for (sum, block) in sums.iter_mut().zip(line.chunks_exact(3 * r)) {
                for px in block.chunks_exact(3) {
                    for (s, &v) in sum.iter_mut().zip(px) {
                        *s += to_linear[usize::from(v)];
                    }
                }
            }
        }
        for sum in &sums {
            out.extend(sum.map(|s| to_srgb[((s * scale).round() as usize).min(to_srgb.len() - 1)]));
        }
    }
    out
}

/// Renders `diagram` in `format`, as bytes.
fn render<D: Draw>(diagram: &D, format: ImageFormat, options: &PlotOptions) -> Result<Vec<u8>> {
    match format {
        ImageFormat::Svg => render_svg(diagram, options).map(String::into_bytes),
        ImageFormat::Png => render_png(diagram, options),
    }
}

/// Renders `diagram` and writes it to `path` atomically.
///
/// The picture is rendered in memory first, written to a hidden temporary file
/// in the same folder, flushed, then renamed over `path`; on any failure the
/// temporary file is removed and `path` is left as it was.
fn write<D: Draw>(diagram: &D, path: &Path, options: &PlotOptions) -> Result<()> {
    let format = ImageFormat::from_path(path)?;
    let bytes = render(diagram, format, options)?;
    crate::format::write_atomic(path, &bytes)
}

/// Adds the shared output methods to a diagram type that implements [`Draw`].
macro_rules! output_methods {
    ($ty:ty) => {
        impl $ty {
            /// Renders the diagram as an SVG document.
            ///
            /// Fails with [`Error::Argument`](crate::error::Error::Argument) when the
            /// options or the data cannot make a picture.
            pub fn render_svg(
                &self,
                options: &$crate::plot::PlotOptions,
            ) -> $crate::error::Result<String> {
                $crate::plot::render_svg(self, options)
            }

            /// Renders the diagram as encoded PNG bytes (8-bit RGB).
            ///
            /// Fails with [`Error::Argument`](crate::error::Error::Argument) when the
            /// options or the data cannot make a picture.
            pub fn render_png(
                &self,
                options: &$crate::plot::PlotOptions,
            ) -> $crate::error::Result<Vec<u8>> {
                $crate::plot::render_png(self, options)
            }

            /// Renders the diagram in `format`, as bytes.
            pub fn render(
                &self,
                format: $crate::plot::ImageFormat,
                options: &$crate::plot::PlotOptions,
            ) -> $crate::error::Result<Vec<u8>> {
                $crate::plot::render(self, format, options)
            }

            /// Renders the diagram and writes it to `path`, SVG or PNG by the
            /// extension, through a temporary file renamed into place, so a
            /// failure never leaves a partial file.
            pub fn write(
                &self,
                path: impl AsRef<std::path::Path>,
                options: &$crate::plot::PlotOptions,
            ) -> $crate::error::Result<()> {
                $crate::plot::write(self, path.as_ref(), options)
            }
        }
    };
}
pub(crate) use output_methods;

#[cfg(test)]
mod tests {
    use super::*;

    /// The diagram types are plain data: shareable across threads.
    const _: () = {
        const fn assert_send_sync<T: Send + Sync>() {}
        assert_send_sync::<PolarDiagram>();
        assert_send_sync::<CartesianPlot>();
        assert_send_sync::<IsoluxMap>();
        assert_send_sync::<PlotOptions>();
    };

    #[test]
    fn default_options_are_documented_values() {
        let o = PlotOptions::default();
        assert_eq!((o.width, o.height, o.theme), (1000, 1000, Theme::Light));
        assert!(o.validate().is_ok());
        assert!(PlotOptions::new(0, 10).validate().is_err());
        assert!(PlotOptions::new(MAX_SIZE, MAX_SIZE).validate().is_err());
        assert!(PlotOptions::new(MAX_SIZE + 1, 200).validate().is_err());
    }

    #[test]
    fn format_comes_from_the_extension() {
        assert_eq!(
            ImageFormat::from_path(Path::new("a/b.SVG")).unwrap(),
            ImageFormat::Svg
        );
        assert_eq!(
            ImageFormat::from_path(Path::new("b.png")).unwrap(),
            ImageFormat::Png
        );
        assert!(matches!(
            ImageFormat::from_path(Path::new("b.jpg")),
            Err(Error::Argument(_))
        ));
        assert!(matches!(
            ImageFormat::from_path(Path::new("b")),
            Err(Error::Argument(_))
        ));
    }

    #[test]
    fn downsampling_averages_light_not_code_values() {
        // Every uniform 2 × 2 block comes back as itself (the table is fine
        // enough for the darkest steps)...
        for v in 0..=255u8 {
            assert_eq!(downsample(&[v; 12], (1, 1), 2), vec![v; 3], "level {v}");
        }
        // ...and half black, half white is half the light: sRGB 188, not 128.
        let mut block = [0u8; 12];
        block[..6].fill(255);
        assert_eq!(downsample(&block, (1, 1), 2), vec![188; 3]);
        // Blocks map to their own pixels: a 2 × 1 image of one white and one
        // black block, rows of 4 device pixels.
        let mut two = vec![0u8; 4 * 2 * 3];
        for row in two.chunks_exact_mut(12) {
            row[..6].fill(255);
        }
        assert_eq!(downsample(&two, (2, 1), 2), vec![255, 255, 255, 0, 0, 0]);
        assert_eq!(downsample(&[7, 8, 9], (1, 1), 1), vec![7, 8, 9]);
    }

    #[test]
    fn base64_matches_rfc_4648() {
        for (plain, coded) in [
            ("", ""),
            ("f", "Zg=="),
            ("fo", "Zm8="),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg=="),
            ("fooba", "Zm9vYmE="),
            ("foobar", "Zm9vYmFy"),
        ] {
            assert_eq!(base64(plain.as_bytes()), coded, "{plain:?}");
        }
        assert_eq!(base64(&[0xff, 0xfe, 0xfd]), "//79");
    }

    #[test]
    fn rasters_replace_their_placeholders_in_order() {
        let svg = "<svg>\n<rect x=\"1\" fill=\"#010203\" stroke=\"none\"/>\n<text>a</text>\n\
                   <rect x=\"2\" fill=\"#010203\"/>\n<rect fill=\"#FFFFFF\"/>\n</svg>";
        let out = embed_rasters(
            svg,
            &["<image id=\"1\"/>".into(), "<image id=\"2\"/>".into()],
        );
        assert_eq!(
            out.unwrap(),
            "<svg>\n<image id=\"1\"/>\n<text>a</text>\n<image id=\"2\"/>\n<rect fill=\"#FFFFFF\"/>\n</svg>"
        );
        assert!(embed_rasters(svg, &["a".into(), "b".into(), "c".into()]).is_err());
        assert_eq!(embed_rasters(svg, &[]).unwrap(), svg);
    }
}
