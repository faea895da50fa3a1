//! Where the integration tests find the data that lives outside the
//! repository: the public corpus of real files (`../shared/corpus`, with its
//! `SOURCES.tsv`) and the reference tables of other tools
//! (`../shared/reference`).
//!
//! Every test that reads either folder goes through these helpers, so the
//! rule for a missing folder is written once:
//!
//! - the folder is there: the helpers return its files;
//! - it is missing: they print a notice on stderr and return nothing, so the
//!   test passes without checking anything — **unless** the environment
//!   variable `GONIO_REQUIRE_CORPUS=1` is set (CI sets it), in which case they
//!   panic, and a missing corpus fails the run instead of passing vacuously.
//!
//! `GONIO_CORPUS` and `GONIO_REFERENCE` point at the folders when they are
//! elsewhere; by default they are looked for beside the repository
//! (`../shared/…`) and, for a git worktree one level deeper, at
//! `../../shared/…`.
//!
//! It also holds the one file-system helper two test crates share,
//! [`mkfifo`].
//!
//! Each test crate includes this module with `mod common;` (from a folder
//! test such as `tests/cli/`: `#[path = "../common/mod.rs"] mod common;`) and
//! uses a part of it, hence the `dead_code` allowance.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// The environment variable that turns a missing corpus or reference folder
/// into a test failure.
pub(crate) const REQUIRE_VAR: &str = "GONIO_REQUIRE_CORPUS";

/// Whether `GONIO_REQUIRE_CORPUS` asks for the shared data (set to anything
/// but empty or `0`).
pub(crate) fn required() -> bool {
    std::env::var_os(REQUIRE_VAR).is_some_and(|v| !v.is_empty() && v != "0")
}

/// Reports that shared test data is missing: a notice, or a panic when
/// [`required`].
#[track_caller]
fn missing(what: &str) {
    if required() {
        panic!("{what}, and {REQUIRE_VAR} is set: the tests need it");
    }
    eprintln!(
        "notice: {what}; tests that need it are skipped (set {REQUIRE_VAR}=1 to fail instead)"
    );
}

/// The first existing folder among `$var` (if set) or `../shared/<name>` and
/// `../../shared/<name>` beside the manifest; `None` after [`missing`].
#[track_caller]
fn shared_dir(var: &str, name: &str) -> Option<PathBuf> {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    let candidates = match std::env::var_os(var) {
        Some(dir) => vec![PathBuf::from(dir)],
        None => vec![
            manifest.join("../shared").join(name),
            manifest.join("../../shared").join(name),
        ],
    };
    if let Some(dir) = candidates.iter().find(|d| d.is_dir()) {
        return Some(dir.clone());
    }
    missing(&format!(
        "{} not found (set {var} to its location)",
        candidates[0].display()
    ));
    None
}

/// The public corpus folder (`GONIO_CORPUS`, else `../shared/corpus`), or
/// `None` with a notice when it is missing (a panic under
/// `GONIO_REQUIRE_CORPUS=1`).
#[track_caller]
pub(crate) fn corpus_dir() -> Option<PathBuf> {
    shared_dir("GONIO_CORPUS", "corpus")
}

/// The reference tables of other tools (`GONIO_REFERENCE`, else
/// `../shared/reference`), or `None` with a notice when missing (a panic
/// under `GONIO_REQUIRE_CORPUS=1`).
#[track_caller]
pub(crate) fn reference_dir() -> Option<PathBuf> {
    shared_dir("GONIO_REFERENCE", "reference")
}

/// Every corpus file whose extension is `ext` (any case), in any subfolder,
/// sorted by path. Empty when the corpus is missing (see [`corpus_dir`]);
/// under `GONIO_REQUIRE_CORPUS=1` a corpus without such files panics too.
#[track_caller]
pub(crate) fn corpus_files(ext: &str) -> Vec<PathBuf> {
    let Some(dir) = corpus_dir() else {
        return Vec::new();
    };
    let mut files = Vec::new();
    collect(&dir, ext, &mut files);
    files.sort();
    if files.is_empty() {
        missing(&format!("{} holds no .{ext} files", dir.display()));
    }
    files
}

fn collect(dir: &Path, ext: &str, files: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for path in entries.filter_map(|e| e.ok().map(|e| e.path())) {
        if path.is_dir() {
            collect(&path, ext, files);
        } else if path
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| e.eq_ignore_ascii_case(ext))
        {
            files.push(path);
        }
    }
}

/// One row of the corpus's `SOURCES.tsv`: the file it describes and its
/// columns by header name.
pub(crate) struct Source {
    /// The file, joined onto the corpus folder.
    pub(crate) path: PathBuf,
    /// The row's `file` column as written (`ies/…`, `ldt/…`).
    pub(crate) file: String,
    columns: Vec<(String, String)>,
}

impl Source {
    /// The value of column `name`, or `""` when the row or the header lacks it.
    pub(crate) fn get(&self, name: &str) -> &str {
        self.columns
            .iter()
            .find(|(k, _)| k == name)
            .map_or("", |(_, v)| v.as_str())
    }

    /// Whether the row marks the file MALFORMED (in any column).
    pub(crate) fn malformed(&self) -> bool {
        self.columns.iter().any(|(_, v)| v.contains("MALFORMED"))
    }

    /// Whether the file's extension is `ext` (any case).
    pub(crate) fn has_extension(&self, ext: &str) -> bool {
        self.path
            .extension()
            .is_some_and(|x| x.eq_ignore_ascii_case(ext))
    }
}

/// The rows of the corpus's `SOURCES.tsv`, in file order. Empty with a
/// notice when the corpus or its `SOURCES.tsv` is missing (a panic under
/// `GONIO_REQUIRE_CORPUS=1`).
#[track_caller]
pub(crate) fn corpus_sources() -> Vec<Source> {
    let Some(dir) = corpus_dir() else {
        return Vec::new();
    };
    let tsv_path = dir.join("SOURCES.tsv");
    let Ok(tsv) = std::fs::read_to_string(&tsv_path) else {
        missing(&format!("{} not found", tsv_path.display()));
        return Vec::new();
    };
    let mut lines = tsv.lines();
    let header: Vec<&str> = lines.next().unwrap_or("").split('\t').collect();
    let rows: Vec<Source> = lines
        .filter(|l| !l.trim().is_empty())
        .filter_map(|l| {
            let fields: Vec<&str> = l.split('\t').collect();
            let columns: Vec<(String, String)> = header
                .iter()
                .zip(&fields)
                .map(|(k, v)| ((*k).to_owned(), (*v).to_owned()))
                .collect();
            let file = columns.iter().find(|(k, _)| k == "file")?.1.clone();
            Some(Source {
                path: dir.join(&file),
                file,
                columns,
            })
        })
        .collect();
    if rows.is_empty() {
        missing(&format!("{} lists no files", tsv_path.display()));
    }
    rows
}

/// Creates a named pipe at `path` (mode 0644), for the tests that check
/// special files are refused without blocking.
#[cfg(unix)]
pub(crate) fn mkfifo(path: &Path) {
    rustix::fs::mkfifoat(
        rustix::fs::CWD,
        path,
        rustix::fs::Mode::from_raw_mode(0o644),
    )
    .expect("mkfifo");
}
