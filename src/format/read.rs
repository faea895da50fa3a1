//! Reading photometric files from disk or memory, with limits.
//!
//! [`read`] is the one call most users need: it caps the file size, picks the
//! format from the extension (or the content), parses, attaches the file name
//! to any error and resolves a `TILT=<file>` reference next to the IES file.
//!
//! `TILT=<file>` is data, not a way out: it is read only from inside the IES
//! file's folder (after resolving `..` and symbolic links) unless
//! [`ReadOptions::allow_tilt_outside`], and a TILT file that cannot be used
//! becomes a warning that says where and why, never what the file holds.
//! Its factors must be finite and 0 or more; a 0 warns.
//!
//! Only regular files are read: a FIFO, socket, device or folder where a file
//! is expected is an [`Error::Io`] at once, never a read that blocks. The type
//! is checked before opening, the open never waits (`O_NONBLOCK` on Unix), and
//! the opened file is checked again, so swapping a FIFO in between cannot
//! block either.

use std::io::Read as _;
use std::path::{Component, Path, PathBuf};

use crate::error::{Error, ParseError, Result, Warning, WarningCode};
use crate::model::{Format, Header, Photometry, Tilt};

/// Limits and choices for [`read_with`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ReadOptions {
    /// Largest file accepted, in bytes. By default 64 MiB: real photometric
    /// files are kilobytes, the largest a few megabytes.
    pub max_file_bytes: u64,
    /// The format, or `None` to tell it from the extension and content
    /// (the default).
    pub format: Option<Format>,
    /// Whether `TILT=<file>` may name a file outside the photometric file's
    /// folder: an absolute path, or one that leaves the folder through `..`
    /// or a symbolic link. `false` by default, so that a renderer reading
    /// untrusted files cannot be steered into reading arbitrary paths; such a
    /// reference is then not read and a warning says why.
    pub allow_tilt_outside: bool,
    /// Read EULUMDAT Isym 3 files as storing C90 … C270 (C90 first), as some
    /// tools write them, instead of the definition's C270 … C345, C0 … C90
    /// (see [`crate::format::ldt`]). Off by default.
    pub isym3_c90_first: bool,
}

impl Default for ReadOptions {
    fn default() -> Self {
        ReadOptions {
            max_file_bytes: DEFAULT_MAX_FILE_BYTES,
            format: None,
            allow_tilt_outside: false,
            isym3_c90_first: false,
        }
    }
}

impl ReadOptions {
    /// The EULUMDAT reader's share of these options.
    #[must_use]
    pub fn ldt(&self) -> crate::format::ldt::ParseOptions {
        crate::format::ldt::ParseOptions {
            isym3_c90_first: self.isym3_c90_first,
        }
    }
}

/// The default cap on input size: 64 MiB.
pub const DEFAULT_MAX_FILE_BYTES: u64 = 64 * 1024 * 1024;

/// Reads a photometric file (`.ies` or `.ldt`) with the default options.
///
/// ```no_run
/// let p = gonio::read("fixtures/downlight.ies")?;
/// println!("{} planes of {} angles", p.horizontal_angles().len(), p.vertical_angles().len());
/// # Ok::<(), gonio::Error>(())
/// ```
pub fn read(path: impl AsRef<Path>) -> Result<Photometry> {
    read_with(path, &ReadOptions::default())
}

/// Reads a photometric file with explicit options.
pub fn read_with(path: impl AsRef<Path>, options: &ReadOptions) -> Result<Photometry> {
    let path = path.as_ref();
    let bytes = read_file_capped(path, options.max_file_bytes)?;
    let format = options
        .format
        .or_else(|| {
            path.extension()
                .and_then(|e| e.to_str())
                .and_then(Format::from_extension)
        })
        .or_else(|| sniff(&bytes))
        .ok_or_else(|| Error::UnknownFormat {
            path: path.to_path_buf(),
        })?;
    let mut p = parse_with(&bytes, format, options).map_err(|e| e.with_file(path))?;
    resolve_tilt_file(&mut p, path, options);
    Ok(p)
}

/// Parses bytes in a known format. `TILT=<file>` stays unresolved.
pub fn parse(bytes: &[u8], format: Format) -> std::result::Result<Photometry, ParseError> {
    parse_with(bytes, format, &ReadOptions::default())
}

/// Parses bytes in a known format with the format-specific choices of
/// `options` (the size cap and `format` are for [`read_with`]).
/// `TILT=<file>` stays unresolved.
pub fn parse_with(
    bytes: &[u8],
    format: Format,
    options: &ReadOptions,
) -> std::result::Result<Photometry, ParseError> {
    match format {
        Format::Ies => crate::format::ies::parse(bytes),
        Format::Ldt => crate::format::ldt::parse_with(bytes, &options.ldt()),
        Format::Tm33 => crate::format::tm33::parse(bytes),
    }
}

/// Reads a whole regular file of at most `limit` bytes, refusing larger
/// files without reading them whole and refusing anything but a regular file
/// (FIFO, socket, device, folder) without blocking on it.
///
/// This is how [`read_with`] reads photometric and TILT files; it is public so
/// that other inputs (scene files) obey the same rules.
pub fn read_file_capped(path: &Path, limit: u64) -> Result<Vec<u8>> {
    let io = |source| Error::Io {
        path: path.to_path_buf(),
        source,
    };
    // Before opening: opening a FIFO for reading blocks until a writer comes.
    let meta = std::fs::metadata(path).map_err(io)?;
    regular(&meta).map_err(io)?;
    let file = open_nonblocking(path).map_err(io)?;
    // After opening: the path may have been swapped since the first look.
    let meta = file.metadata().map_err(io)?;
    regular(&meta).map_err(io)?;
    if meta.len() > limit {
        return Err(Error::TooLarge {
            path: path.to_path_buf(),
            size_bytes: meta.len(),
            limit_bytes: limit,
        });
    }
    // Sized from the metadata: `Take` gives `read_to_end` no size hint, so an
    // empty vector would grow by doubling (a dozen reallocations and copies
    // for a 1 MB table). One spare byte lets the end-of-file read need no growth.
    let expected = usize::try_from(meta.len()).unwrap_or(0);
    let mut bytes = Vec::with_capacity(expected.saturating_add(1));
    file.take(limit.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > limit {
        return Err(Error::TooLarge {
            path: path.to_path_buf(),
            size_bytes: bytes.len() as u64,
            limit_bytes: limit,
        });
    }
    Ok(bytes)
}

/// An error unless the metadata is a regular file's, naming what it is.
pub(crate) fn regular(meta: &std::fs::Metadata) -> std::io::Result<()> {
    if meta.is_file() {
        return Ok(());
    }
    let kind = meta.file_type();
    let what = if kind.is_dir() {
        "a directory"
    } else {
        special_kind(kind)
    };
    Err(std::io::Error::new(
        std::io::ErrorKind::InvalidInput,
        format!("is {what}, not a regular file"),
    ))
}

#[cfg(unix)]
fn special_kind(kind: std::fs::FileType) -> &'static str {
    use std::os::unix::fs::FileTypeExt as _;
    if kind.is_fifo() {
        "a FIFO (named pipe)"
    } else if kind.is_socket() {
        "a socket"
    } else if kind.is_char_device() {
        "a character device"
    } else if kind.is_block_device() {
        "a block device"
    } else {
        "a special file"
    }
}

#[cfg(not(unix))]
fn special_kind(_kind: std::fs::FileType) -> &'static str {
    "a special file"
}

/// Opens for reading without ever waiting (a FIFO without writer would).
#[cfg(unix)]
pub(crate) fn open_nonblocking(path: &Path) -> std::io::Result<std::fs::File> {
    use rustix::fs::{Mode, OFlags};
    let fd = rustix::fs::open(
        path,
        OFlags::RDONLY | OFlags::NONBLOCK | OFlags::CLOEXEC | OFlags::NOCTTY,
        Mode::empty(),
    )?;
    Ok(std::fs::File::from(fd))
}

#[cfg(not(unix))]
pub(crate) fn open_nonblocking(path: &Path) -> std::io::Result<std::fs::File> {
    std::fs::File::open(path)
}

/// Tells IES, EULUMDAT and TM-33 apart by content: TM-33 is XML whose root
/// is `IESTM33-22` or `LuminaireOpticalData`, IES files have a `TILT=` line.
#[must_use]
pub fn sniff(bytes: &[u8]) -> Option<Format> {
    let head = &bytes[..bytes.len().min(64 * 1024)];
    if crate::format::tm33::looks_like_tm33(head) {
        return Some(Format::Tm33);
    }
    let has_tilt = crate::format::lex::lines(head).any(|(_, line, _)| {
        let t = line.trim_ascii_start();
        t.len() >= 4 && t[..4].eq_ignore_ascii_case(b"TILT") && t.contains(&b'=')
    });
    if has_tilt {
        return Some(Format::Ies);
    }
    // EULUMDAT: line 2 is Ityp (0–3), line 3 Isym (0–4), lines 4–7 are
    // Mc, Dc, Ng, Dg, and the header alone has 26 lines.
    let lines: Vec<&[u8]> = crate::format::lex::lines(head)
        .take(26)
        .map(|(_, l, _)| l.trim_ascii())
        .collect();
    let number = |i: usize| {
        lines.get(i).and_then(|l| {
            crate::format::lex::parse_f64(
                &l.iter()
                    .map(|&b| if b == b',' { b'.' } else { b })
                    .collect::<Vec<u8>>(),
            )
        })
    };
    let plausible = lines.len() == 26
        && number(1).is_some_and(|v| (0.0..=3.0).contains(&v))
        && number(2).is_some_and(|v| (0.0..=4.0).contains(&v))
        && (3..7).all(|i| number(i).is_some());
    plausible.then_some(Format::Ldt)
}

/// The largest TILT file read (real ones are a few hundred bytes).
const MAX_TILT_FILE_BYTES: u64 = 1024 * 1024;

/// Loads the table of `TILT=<file>` from the IES file's folder; a file that
/// cannot be used becomes a warning that names it but never quotes it.
fn resolve_tilt_file(p: &mut Photometry, ies_path: &Path, options: &ReadOptions) {
    let Header::Ies(h) = p.header() else { return };
    let Tilt::File { name, table: None } = &h.tilt else {
        return;
    };
    let name = name.clone();
    let folder = ies_path.parent().unwrap_or(Path::new(""));
    let outcome = tilt_path(folder, &name, options.allow_tilt_outside).and_then(|tilt_path| {
        let bytes = read_file_capped(&tilt_path, options.max_file_bytes.min(MAX_TILT_FILE_BYTES))
            .map_err(|e| match e {
            // The OS error without the path: the name is said once, below.
            Error::Io { source, .. } => source.to_string(),
            other => other.to_string(),
        })?;
        crate::format::ies::parse_tilt_file(&bytes).map_err(|e| describe_without_content(&e))
    });
    match outcome {
        Ok(table) => {
            if let Some(i) = table.factors.iter().position(|&f| f == 0.0) {
                p.push_warning(Warning::general(
                    WarningCode::TiltFactorZero,
                    format!(
                    "TILT file {name:?}: multiplying factor {} of {} is 0: no light at that tilt",
                    i + 1,
                    table.factors.len()
                )));
            }
            if let Header::Ies(h) = p.header_mut() {
                h.tilt = Tilt::File {
                    name,
                    table: Some(table),
                };
            }
        }
        Err(reason) => p.push_warning(Warning::general(
            WarningCode::TiltFileUnused,
            format!("TILT file {name:?} not used: {reason}"),
        )),
    }
}

/// Where `TILT=<name>` points: inside `folder`, or anywhere when `allow_outside`.
/// The check is on the resolved path, so `..` and symbolic links that lead
/// out of the folder are refused as much as an absolute path is.
fn tilt_path(
    folder: &Path,
    name: &str,
    allow_outside: bool,
) -> std::result::Result<PathBuf, String> {
    let name_path = Path::new(name);
    let outside = "it is outside the photometric file's folder (allow with \
                   ReadOptions::allow_tilt_outside, or --allow-tilt-outside)";
    let joined = folder.join(name_path);
    if allow_outside {
        return Ok(joined);
    }
    let escapes = name_path
        .components()
        .any(|c| matches!(c, Component::RootDir | Component::Prefix(_)));
    if escapes || name_path.is_absolute() {
        return Err(outside.into());
    }
    let folder_real = std::fs::canonicalize(if folder.as_os_str().is_empty() {
        Path::new(".")
    } else {
        folder
    })
    .map_err(|e| format!("its folder cannot be resolved: {e}"))?;
    let real = std::fs::canonicalize(&joined).map_err(|e| e.to_string())?;
    if !real.starts_with(&folder_real) {
        return Err(outside.into());
    }
    Ok(real)
}

/// A TILT file's parse error without the text it found there: the location
/// and what was expected, so that a warning never echoes another file.
fn describe_without_content(e: &ParseError) -> String {
    use crate::error::ParseErrorKind as K;
    let what = match &e.kind {
        K::UnexpectedEof { expected } => format!("ends where {expected} was expected"),
        K::NotANumber { expected, .. } => format!("expected {expected}, found something else"),
        K::NotFinite { what, .. } => format!("{what} is not finite"),
        K::OutOfRange { what, expected, .. } => format!("{what} must be {expected}"),
        K::NotIncreasing { what, .. } => format!("{what} must increase"),
        K::CountTooLarge { what, .. } => format!("{what} is larger than the file can hold"),
        _ => "not a valid TILT block".into(),
    };
    format!("line {}: {what}", e.line)
}
