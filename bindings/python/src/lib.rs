//! Python bindings of gonio (module `gonio`), built with PyO3 (abi3) and maturin.
//!
//! The Python API is a thin layer over the Rust crate: `read` returns a
//! `Photometry` whose figures come from `gonio::metrics` and `gonio::rating`
//! (serialised with serde, so `summary()` is what `gonio info --json`
//! prints), `sample` evaluates a `gonio::Sampler` over numpy arrays with the
//! GIL released, and `batch` writes the catalogue table of
//! `gonio::catalogue` (the schema of `gonio batch --format parquet`).
//! The Python package around it is `python/gonio/` (`__init__.py`, the
//! stubs `__init__.pyi`, `py.typed`).

use std::path::PathBuf;
use std::sync::OnceLock;

use ::gonio as core;
use core::format::{ReadOptions, WriteOptions};
use core::model::{Format, IesVersion};
use numpy::{
    IntoPyArray as _, PyArray1, PyArray2, PyArrayMethods as _, PyReadonlyArray1, PyReadonlyArray2,
};
use pyo3::exceptions::{PyUserWarning, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};

pyo3::create_exception!(
    gonio,
    GonioError,
    PyValueError,
    "A file or argument gonio refuses. Attributes: file (str or None), line and column (int or None; column 0 means the whole line)."
);
pyo3::create_exception!(
    gonio,
    GonioWarning,
    PyUserWarning,
    "Something odd but survivable found while reading a file."
);

/// A gonio error as a `GonioError` with `file`, `line` and `column` set.
fn to_py(py: Python<'_>, e: &core::Error) -> PyErr {
    let err = GonioError::new_err(e.to_string());
    let (file, line, column) = match e {
        core::Error::Parse(p) => (
            p.file.as_ref().map(|f| f.display().to_string()),
            Some(p.line),
            Some(p.column),
        ),
        core::Error::Io { path, .. }
        | core::Error::TooLarge { path, .. }
        | core::Error::UnknownFormat { path }
        | core::Error::Scene { path, .. } => (Some(path.display().to_string()), None, None),
        _ => (None, None, None),
    };
    let value = err.value(py);
    // Setting attributes on a fresh exception object cannot fail in practice;
    // if it did, the exception without them is still the right one to raise.
    let _ = value.setattr("file", file);
    let _ = value.setattr("line", line);
    let _ = value.setattr("column", column);
    err
}

fn json_to_py(py: Python<'_>, value: &impl serde::Serialize) -> PyResult<Py<PyAny>> {
    static LOADS: OnceLock<Py<PyAny>> = OnceLock::new();
    let text = serde_json::to_string(value)
        .map_err(|e| GonioError::new_err(format!("serialising: {e}")))?;
    let loads = match LOADS.get() {
        Some(f) => f.clone_ref(py),
        None => {
            let f: Py<PyAny> = py.import("json")?.getattr("loads")?.unbind();
            let _ = LOADS.set(f.clone_ref(py));
            f
        }
    };
    loads.call1(py, (text,))
}

fn parse_format(name: &str) -> PyResult<Format> {
    Format::from_extension(name.trim_start_matches('.')).ok_or_else(|| {
        GonioError::new_err(format!(
            "unknown format {name:?} (expected \"ies\" or \"ldt\")"
        ))
    })
}

fn parse_ies_version(name: Option<&str>) -> PyResult<IesVersion> {
    Ok(match name.unwrap_or("2019") {
        "1986" | "LM-63-1986" => IesVersion::Lm63_1986,
        "1991" | "LM-63-1991" => IesVersion::Lm63_1991,
        "1995" | "LM-63-1995" => IesVersion::Lm63_1995,
        "2002" | "LM-63-2002" => IesVersion::Lm63_2002,
        "2019" | "LM-63-2019" => IesVersion::Lm63_2019,
        other => {
            return Err(GonioError::new_err(format!(
                "unknown IES edition {other:?} (expected 1986, 1991, 1995, 2002 or 2019)"
            )));
        }
    })
}

/// A goniometric light distribution as read from a file.
#[pyclass(module = "gonio", frozen)]
struct Photometry {
    inner: core::Photometry,
    sampler: OnceLock<core::Sampler>,
    file: Option<String>,
}

impl Photometry {
    fn new(inner: core::Photometry, file: Option<String>) -> Self {
        Photometry {
            inner,
            sampler: OnceLock::new(),
            file,
        }
    }

    fn sampler(&self) -> &core::Sampler {
        self.sampler.get_or_init(|| core::Sampler::new(&self.inner))
    }
}

fn warn_all(py: Python<'_>, p: &core::Photometry, file: Option<&str>) -> PyResult<()> {
    let warnings: Vec<String> = core::summary::warnings_of(p)
        .iter()
        .map(ToString::to_string)
        .collect();
    if warnings.is_empty() {
        return Ok(());
    }
    let warn = py.import("warnings")?.getattr("warn")?;
    let category = py.get_type::<GonioWarning>();
    for w in warnings {
        let text = match file {
            Some(f) => format!("{f}: {w}"),
            None => w,
        };
        warn.call1((text, &category, 2))?;
    }
    Ok(())
}

/// Reads a photometric file (a path) or parses bytes; returns a Photometry.
///
/// `format` ("ies" or "ldt") overrides the extension (paths) or the content
/// sniffing (bytes). Warnings are issued as `GonioWarning`; refusals raise
/// `GonioError` with `file`, `line` and `column`.
#[pyfunction]
#[pyo3(signature = (source, format = None, max_file_bytes = None))]
fn read(
    py: Python<'_>,
    source: &Bound<'_, PyAny>,
    format: Option<&str>,
    max_file_bytes: Option<u64>,
) -> PyResult<Photometry> {
    let format = format.map(parse_format).transpose()?;
    let (result, file) = if let Ok(bytes) = source.cast::<PyBytes>() {
        let bytes = bytes.as_bytes().to_vec();
        let result = py.detach(move || {
            let format = format
                .or_else(|| core::format::sniff(&bytes))
                .ok_or_else(|| {
                    core::Error::Argument(
                        "unknown photometric format (give format=\"ies\" or \"ldt\")".to_string(),
                    )
                })?;
            core::parse(&bytes, format).map_err(core::Error::from)
        });
        (result, None)
    } else {
        let path: PathBuf = source.extract()?;
        let options = ReadOptions {
            max_file_bytes: max_file_bytes.unwrap_or(core::format::DEFAULT_MAX_FILE_BYTES),
            format,
            ..ReadOptions::default()
        };
        let file = path.display().to_string();
        (
            py.detach(|| core::format::read_with(&path, &options)),
            Some(file),
        )
    };
    let p = result.map_err(|e| to_py(py, &e))?;
    warn_all(py, &p, file.as_deref())?;
    Ok(Photometry::new(p, file))
}

#[pymethods]
impl Photometry {
    /// The path it was read from, or None for bytes.
    #[getter]
    fn file(&self) -> Option<String> {
        self.file.clone()
    }

    /// "ies" or "ldt".
    #[getter]
    fn format(&self) -> &'static str {
        self.inner.format().name()
    }

    /// The standard: "LM-63-2002", "EULUMDAT", ….
    #[getter]
    fn standard(&self) -> &'static str {
        self.inner.standard()
    }

    /// "C", "B" or "A".
    #[getter]
    fn photometric_type(&self) -> &'static str {
        self.inner.photometric_type().letter()
    }

    /// The symmetry name.
    #[getter]
    fn symmetry(&self) -> &'static str {
        self.inner.symmetry().name()
    }

    /// Descriptive metadata (manufacturer, luminaire, catalogue_number, lamp, …) as a dict.
    #[getter]
    fn metadata(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        json_to_py(py, &self.inner.metadata())
    }

    /// Rated lamp lumens, or None for absolute photometry.
    #[getter]
    fn lamp_lumens(&self) -> Option<f64> {
        self.inner.lamp_lumens()
    }

    /// Input power, watts.
    #[getter]
    fn input_watts(&self) -> f64 {
        self.inner.input_watts()
    }

    /// Multiplier from the stored values to absolute candela.
    #[getter]
    fn candela_scale(&self) -> f64 {
        self.inner.candela_scale()
    }

    /// Vertical angles as stored, degrees (float64 array).
    #[getter]
    fn vertical_angles<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.inner.vertical_angles().to_vec().into_pyarray(py)
    }

    /// Horizontal angles (planes) as stored, degrees (float64 array).
    #[getter]
    fn horizontal_angles<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.inner.horizontal_angles().to_vec().into_pyarray(py)
    }

    /// Absolute candela, shape (horizontal, vertical): values as written × candela_scale.
    #[getter]
    fn candela<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let scale = self.inner.candela_scale();
        let nh = self.inner.horizontal_angles().len();
        let nv = self.inner.vertical_angles().len();
        let values: Vec<f64> = self.inner.values().iter().map(|v| v * scale).collect();
        let flat = values.into_pyarray(py);
        flat.reshape([nh, nv])
    }

    /// Warnings from reading and from the checks, as text.
    #[getter]
    fn warnings(&self) -> Vec<String> {
        core::summary::warnings_of(&self.inner)
            .iter()
            .map(ToString::to_string)
            .collect()
    }

    /// The data sheet as a dict: the same keys and values as `gonio info --json`.
    fn summary(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let s = py.detach(|| core::summary::Summary::of(&self.inner));
        let dict = json_to_py(py, &s)?;
        if let Some(file) = &self.file {
            // `info --json` puts the file first; dicts keep insertion order.
            let out = PyDict::new(py);
            out.set_item("file", file)?;
            out.update(dict.bind(py).cast::<PyDict>()?.as_mapping())?;
            return Ok(out.into_any().unbind());
        }
        Ok(dict)
    }

    /// Luminaire flux by the zonal method, lumens.
    fn total_lumens(&self) -> f64 {
        core::metrics::total_lumens(&self.inner)
    }

    /// Intensity in candela in N directions of the luminaire frame, an (N, 3)
    /// float64 array (need not be unit length); returns N values. Runs
    /// without the GIL.
    fn sample<'py>(
        &self,
        py: Python<'py>,
        dirs: PyReadonlyArray2<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let view = dirs.as_array();
        if view.ncols() != 3 {
            return Err(GonioError::new_err(format!(
                "dirs must have shape (N, 3), got {:?}",
                view.shape()
            )));
        }
        let sampler = self.sampler();
        let out: Vec<f64> = py.detach(|| {
            // Through the batch lookup, a stack buffer of directions at a time.
            const BATCH: usize = 512;
            let mut out = vec![0.0; view.nrows()];
            let mut buf = [glam::DVec3::ZERO; BATCH];
            for (o, rows) in out
                .chunks_mut(BATCH)
                .zip(view.axis_chunks_iter(numpy::ndarray::Axis(0), BATCH))
            {
                for (b, d) in buf.iter_mut().zip(rows.rows()) {
                    *b = glam::DVec3::new(d[0], d[1], d[2]);
                }
                // The lengths agree by construction.
                let _ = sampler.intensity_batch_f64(&buf[..o.len()], o);
            }
            out
        });
        Ok(out.into_pyarray(py))
    }

    /// Intensity in candela at arrays of (C, γ) in degrees (type C angles;
    /// equal lengths). Runs without the GIL.
    fn sample_cgamma<'py>(
        &self,
        py: Python<'py>,
        c: PyReadonlyArray1<'py, f64>,
        gamma: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (c, gamma) = (c.as_array(), gamma.as_array());
        if c.len() != gamma.len() {
            return Err(GonioError::new_err(format!(
                "c and gamma differ in length: {} and {}",
                c.len(),
                gamma.len()
            )));
        }
        let sampler = self.sampler();
        let out: Vec<f64> = py.detach(|| {
            c.iter()
                .zip(gamma.iter())
                .map(|(&c, &g)| sampler.intensity_cgamma(c, g))
                .collect()
        });
        Ok(out.into_pyarray(py))
    }

    /// Illuminance on the floor (z = 0) under the luminaire mounted at
    /// `height` metres, nadir down, C0 along +x, like `gonio grid`.
    ///
    /// `x` and `y` are (min, max, n). Returns the dict of
    /// `gonio grid --format json` plus "values", an (ny, nx) float64 array.
    #[pyo3(signature = (height, x, y, units = "lux"))]
    fn grid(
        &self,
        py: Python<'_>,
        height: f64,
        x: (f64, f64, usize),
        y: (f64, f64, usize),
        units: &str,
    ) -> PyResult<Py<PyAny>> {
        use core::geometry::Pose;
        use core::illuminance::{AxisRange, GridReport, Luminaire, Plane};
        if !height.is_finite() || height <= 0.0 {
            return Err(GonioError::new_err(
                "height must be a positive number of metres",
            ));
        }
        let unit: core::units::IlluminanceUnit =
            units.parse().map_err(|e: core::Error| to_py(py, &e))?;
        let plane = Plane::horizontal(
            AxisRange::new(x.0, x.1, x.2),
            AxisRange::new(y.0, y.1, y.2),
            0.0,
        )
        .map_err(|e| to_py(py, &e))?;
        let tilt = match self.inner.header() {
            core::model::Header::Ies(h) => h.tilt.table().cloned(),
            core::model::Header::Ldt(_) => None,
        };
        let report = py.detach(|| {
            let luminaire = Luminaire::new(
                core::Sampler::new(&self.inner),
                Pose::new(glam::DVec3::new(0.0, 0.0, height), 0.0, 0.0),
            )
            .with_tilt(tilt);
            GridReport::evaluate(&[luminaire], &plane, unit)
        });
        let dict = json_to_py(py, &report)?;
        let values: Vec<f64> = report.points.iter().map(|p| p.value).collect();
        let values = values.into_pyarray(py).reshape([y.2, x.2])?;
        dict.bind(py).set_item("values", values)?;
        Ok(dict)
    }

    /// The bytes of the file in `format` ("ies" or "ldt"; default: its own),
    /// converting the header when needed; `ies_version` is "1986" … "2019".
    #[pyo3(signature = (format = None, ies_version = None))]
    fn to_bytes<'py>(
        &self,
        py: Python<'py>,
        format: Option<&str>,
        ies_version: Option<&str>,
    ) -> PyResult<Bound<'py, PyBytes>> {
        let format = format
            .map(parse_format)
            .transpose()?
            .unwrap_or(self.inner.format());
        let options = WriteOptions {
            ies_version: parse_ies_version(ies_version)?,
        };
        let (bytes, _) =
            core::format::to_bytes(&self.inner, format, &options).map_err(|e| to_py(py, &e))?;
        Ok(PyBytes::new(py, &bytes))
    }

    /// Writes the file to `path` (format from the extension, atomically),
    /// never over the file it was read from. Returns the written Photometry.
    #[pyo3(signature = (path, ies_version = None))]
    fn write(
        &self,
        py: Python<'_>,
        path: PathBuf,
        ies_version: Option<&str>,
    ) -> PyResult<Photometry> {
        let options = WriteOptions {
            ies_version: parse_ies_version(ies_version)?,
        };
        let written = py
            .detach(|| core::write(&path, &self.inner, &options))
            .map_err(|e| to_py(py, &e))?;
        Ok(Photometry::new(written, Some(path.display().to_string())))
    }

    /// Converts to the other format's header ("ies" or "ldt"); the result's
    /// `warnings` say what the conversion changed.
    #[pyo3(signature = (format, ies_version = None))]
    fn convert(
        &self,
        py: Python<'_>,
        format: &str,
        ies_version: Option<&str>,
    ) -> PyResult<Photometry> {
        let format = parse_format(format)?;
        let version = parse_ies_version(ies_version)?;
        let p = core::format::to_format(&self.inner, format, version).map_err(|e| to_py(py, &e))?;
        Ok(Photometry::new(p, None))
    }

    /// The CIE 117 UGR table (standard rooms at the standard reflectances) as a dict.
    fn ugr_table(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let t = py
            .detach(|| core::rating::ugr::ugr_table(&self.inner))
            .map_err(|e| to_py(py, &e))?;
        json_to_py(py, &t)
    }

    /// UGR in the 4H×8H room at 70/50/20: {"crosswise": …, "endwise": …}.
    fn ugr_4h8h(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let t = core::rating::ugr::ugr_4h8h(&self.inner).map_err(|e| to_py(py, &e))?;
        json_to_py(py, &t)
    }

    /// The luminance table (cd/m² by C plane and γ) as a dict.
    fn luminance_table(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let t = core::rating::luminance::luminance_table(&self.inner).map_err(|e| to_py(py, &e))?;
        json_to_py(py, &t)
    }

    /// The coefficients of utilization (IES zonal cavity method) as a dict.
    fn cu_table(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let t = core::rating::cu::cu_table(&self.inner).map_err(|e| to_py(py, &e))?;
        json_to_py(py, &t)
    }

    /// The BUG rating (IES TM-15) with its zone lumens as a dict; "label" is e.g. "B2 U0 G1".
    fn bug_rating(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let b = core::rating::bug::bug_rating(&self.inner).map_err(|e| to_py(py, &e))?;
        let dict = json_to_py(py, &b)?;
        dict.bind(py).set_item("label", b.label())?;
        Ok(dict)
    }

    /// The catalogue row of this photometry (the `gonio batch --format parquet` columns) as a dict.
    fn catalogue_row(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let r = core::catalogue::Record::of(self.file.clone().unwrap_or_default(), &self.inner);
        json_to_py(py, &r)
    }

    fn __repr__(&self) -> String {
        format!(
            "<gonio.Photometry {} type {} {} · {} planes × {} angles>",
            self.inner.standard(),
            self.inner.photometric_type().letter(),
            self.inner.symmetry().name(),
            self.inner.horizontal_angles().len(),
            self.inner.vertical_angles().len(),
        )
    }
}

/// The catalogue table of `paths` as Parquet bytes: one row per file, the
/// schema of `gonio batch --format parquet` (`gonio.batch` reads them into a
/// pyarrow Table). Refused files are rows with `error` set; nothing raises
/// for a bad file. Runs without the GIL, files in parallel.
#[pyfunction]
fn batch_parquet<'py>(py: Python<'py>, paths: Vec<PathBuf>) -> PyResult<Bound<'py, PyBytes>> {
    let bytes = py
        .detach(|| -> core::Result<Vec<u8>> {
            use rayon::prelude::*;
            let options = ReadOptions::default();
            let mut writer = core::catalogue::CatalogueWriter::new(Vec::new())?;
            for chunk in paths.chunks(256) {
                let rows: Vec<_> = chunk
                    .par_iter()
                    .map(|p| core::catalogue::Record::read(p, &options))
                    .collect();
                for r in rows {
                    writer.push(r)?;
                }
            }
            writer.finish()
        })
        .map_err(|e| to_py(py, &e))?;
    Ok(PyBytes::new(py, &bytes))
}

/// The catalogue row of one file as a dict (what `batch` writes per file);
/// never raises for a bad file: the row's "error" says why.
#[pyfunction]
fn catalogue_row(py: Python<'_>, path: PathBuf) -> PyResult<Py<PyAny>> {
    let r = py.detach(|| core::catalogue::Record::read(&path, &ReadOptions::default()));
    json_to_py(py, &r)
}

/// The module `gonio`.
#[pymodule(name = "_gonio")]
fn gonio_module(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Photometry>()?;
    m.add_function(wrap_pyfunction!(read, m)?)?;
    m.add_function(wrap_pyfunction!(batch_parquet, m)?)?;
    m.add_function(wrap_pyfunction!(catalogue_row, m)?)?;
    m.add("GonioError", m.py().get_type::<GonioError>())?;
    m.add("GonioWarning", m.py().get_type::<GonioWarning>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
