//! Expanding command-line inputs (files and folders) into photometric files.

use std::path::{Path, PathBuf};

/// One input file and its path relative to the folder it was found in.
#[derive(Debug, Clone)]
pub(crate) struct Job {
    pub(crate) path: PathBuf,
    pub(crate) relative: PathBuf,
    /// Why a folder found on the way could not be searched: the job is then
    /// that folder, an error row in the report, and the rest goes on.
    pub(crate) problem: Option<String>,
}

impl Job {
    /// Reads the file with the command line's limits; a folder that could not
    /// be searched is its error.
    pub(crate) fn read(&self) -> gonio::Result<gonio::Photometry> {
        match &self.problem {
            Some(problem) => Err(gonio::Error::Io {
                path: self.path.clone(),
                source: std::io::Error::other(problem.clone()),
            }),
            None => super::read_quiet(&self.path),
        }
    }
}

/// `work` applied to every job on the rayon pool, the results in job order.
///
/// The largest files are handed out first, each thread taking the next one
/// as it finishes (longest processing time first): one large file met late
/// in input order would otherwise run alone after everything else is done.
/// In a 176-file corpus a single 1.2 MB table is a quarter of the work.
pub(crate) fn map_largest_first<T: Send>(jobs: &[Job], work: impl Fn(&Job) -> T + Sync) -> Vec<T> {
    let size = |job: &Job| {
        job.problem
            .is_none()
            .then(|| std::fs::metadata(&job.path).ok())
            .flatten()
            .map_or(0, |m| m.len())
    };
    let mut order: Vec<(u64, usize)> = jobs.iter().map(size).zip(0..).collect();
    // Largest first; equal sizes in input order (a stable order for any rerun).
    order.sort_by(|a, b| b.0.cmp(&a.0).then(a.1.cmp(&b.1)));
    let next = std::sync::atomic::AtomicUsize::new(0);
    let done: Vec<Vec<(usize, T)>> = rayon::broadcast(|_| {
        let mut mine = Vec::new();
        while let Some(&(_, i)) = order.get(next.fetch_add(1, std::sync::atomic::Ordering::Relaxed))
        {
            mine.push((i, work(&jobs[i])));
        }
        mine
    });
    let mut slots: Vec<Option<T>> = std::iter::repeat_with(|| None).take(jobs.len()).collect();
    for (i, result) in done.into_iter().flatten() {
        slots[i] = Some(result);
    }
    // Every index was taken by exactly one thread.
    slots.into_iter().flatten().collect()
}

/// Whether a file name looks photometric (.ies, .ldt, .eul, .tm33,
/// .tm33.xml, .gldf; any case). Other `.xml` files are not searched for:
/// folders hold many XML files that are not TM-33.
fn is_photometric(path: &Path) -> bool {
    let Some(ext) = path.extension().and_then(|e| e.to_str()) else {
        return false;
    };
    if ext.eq_ignore_ascii_case("xml") {
        return path
            .file_stem()
            .and_then(|s| Path::new(s).extension())
            .and_then(|e| e.to_str())
            .is_some_and(|e| e.eq_ignore_ascii_case("tm33"));
    }
    ext.eq_ignore_ascii_case("gldf") || gonio::model::Format::from_extension(ext).is_some()
}

/// The jobs of the command-line inputs, found lazily: files are taken as
/// given; folders are searched recursively for photometric files, depth
/// first with each folder's entries sorted by name (the order of the sorted
/// paths), so that only the listings of the folders on the way down are in
/// memory, never the whole catalogue.
///
/// A path that cannot be looked at (missing, no permission) is taken as a
/// file, so that reading it reports the error in that file's row instead of
/// aborting the whole run; a folder that cannot be searched is likewise one
/// error row (see [`Job::problem`]). Special files are listed like files and
/// refused when read, never opened in a way that could block.
pub(crate) struct Walk<'a> {
    inputs: std::slice::Iter<'a, PathBuf>,
    /// The input folder being searched: its root, the sorted listings still
    /// to go through on the way down, and how many files it gave.
    search: Option<Search>,
    /// Input folders that gave no photometric file, once searched.
    empty: Vec<PathBuf>,
}

struct Search {
    root: PathBuf,
    listings: Vec<std::vec::IntoIter<Entry>>,
    found: usize,
}

/// One entry of a folder listing.
enum Entry {
    Folder(PathBuf),
    File(PathBuf),
    /// Something that could not be looked at, and why.
    Problem(PathBuf, String),
}

impl Entry {
    fn path(&self) -> &Path {
        match self {
            Entry::Folder(p) | Entry::File(p) | Entry::Problem(p, _) => p,
        }
    }
}

impl<'a> Walk<'a> {
    /// A walk over `paths`, in their order.
    pub(crate) fn new(paths: &'a [PathBuf]) -> Self {
        Walk {
            inputs: paths.iter(),
            search: None,
            empty: Vec::new(),
        }
    }

    /// Up to `n` further jobs (fewer only at the end).
    pub(crate) fn next_chunk(&mut self, n: usize) -> Vec<Job> {
        self.by_ref().take(n).collect()
    }

    /// The input folders searched so far that held no photometric file.
    pub(crate) fn empty_folders(&self) -> &[PathBuf] {
        &self.empty
    }

    /// The next job of the folder being searched, if any is left.
    fn next_in_search(&mut self) -> Option<Job> {
        let search = self.search.as_mut()?;
        while let Some(listing) = search.listings.last_mut() {
            let Some(entry) = listing.next() else {
                search.listings.pop();
                continue;
            };
            let (path, problem) = match entry {
                Entry::Folder(dir) => {
                    let (entries, problem) = list(&dir);
                    search.listings.push(entries.into_iter());
                    match problem {
                        Some(problem) => (dir, Some(problem)),
                        None => continue,
                    }
                }
                Entry::File(file) => (file, None),
                Entry::Problem(path, why) => (path, Some(why)),
            };
            search.found += 1;
            let relative = path
                .strip_prefix(&search.root)
                .unwrap_or(&path)
                .to_path_buf();
            return Some(Job {
                path,
                relative,
                problem,
            });
        }
        let done = self.search.take()?;
        if done.found == 0 {
            self.empty.push(done.root);
        }
        None
    }
}

impl Iterator for Walk<'_> {
    type Item = Job;

    fn next(&mut self) -> Option<Job> {
        loop {
            if let Some(job) = self.next_in_search() {
                return Some(job);
            }
            let path = self.inputs.next()?;
            if path.is_dir() {
                self.search = Some(Search {
                    root: path.clone(),
                    listings: vec![vec![Entry::Folder(path.clone())].into_iter()],
                    found: 0,
                });
            } else {
                let relative = PathBuf::from(path.file_name().unwrap_or(path.as_os_str()));
                return Some(Job {
                    path: path.clone(),
                    relative,
                    problem: None,
                });
            }
        }
    }
}

/// The photometric files and subfolders of `dir`, sorted by name, and why
/// the folder could not be (wholly) searched, if it could not.
fn list(dir: &Path) -> (Vec<Entry>, Option<String>) {
    let entries = match std::fs::read_dir(dir) {
        Ok(entries) => entries,
        Err(e) => return (Vec::new(), Some(format!("folder not searched: {e}"))),
    };
    let mut found = Vec::new();
    let mut problem = None;
    for entry in entries {
        let entry = match entry {
            Ok(entry) => entry,
            Err(e) => {
                problem = Some(format!("folder not searched: {e}"));
                break;
            }
        };
        let path = entry.path();
        match entry.file_type() {
            Ok(kind) if kind.is_dir() => found.push(Entry::Folder(path)),
            Ok(_) if is_photometric(&path) => found.push(Entry::File(path)),
            Ok(_) => {}
            Err(e) => found.push(Entry::Problem(path, e.to_string())),
        }
    }
    found.sort_by(|a, b| a.path().cmp(b.path()));
    (found, problem)
}

/// Every job of `paths` at once (see [`Walk`]), for commands whose inputs
/// are a handful of files.
pub(crate) fn collect(paths: &[PathBuf]) -> Vec<Job> {
    Walk::new(paths).collect()
}

/// The error of a run that found nothing although it was given folders: an
/// error naming them. `None` when something was found or no folder was given.
pub(crate) fn nothing_found(found_any: bool, empty: &[PathBuf]) -> Option<anyhow::Error> {
    (!found_any && !empty.is_empty()).then(|| {
        anyhow::anyhow!(
            "no photometric files (.ies, .ldt, .eul, .tm33, .gldf) in {}",
            list_paths(empty)
        )
    })
}

/// A warning on stderr (unless quiet) for each input folder without a
/// photometric file in a run that found files elsewhere.
pub(crate) fn warn_empty(empty: &[PathBuf]) {
    for folder in empty.iter().filter(|_| !super::quiet()) {
        eprintln!(
            "warning: {}: no photometric files (.ies, .ldt, .eul, .tm33, .gldf) in this folder",
            folder.display()
        );
    }
}

fn list_paths(v: &[PathBuf]) -> String {
    v.iter()
        .map(|p| p.display().to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

/// [`collect`], refusing a run that finds nothing: when every input is a
/// folder with no photometric file in it, an error naming them; a folder with
/// none among other inputs is a warning on stderr (unless quiet).
pub(crate) fn collect_some(paths: &[PathBuf]) -> anyhow::Result<Vec<Job>> {
    let mut walk = Walk::new(paths);
    let jobs: Vec<Job> = walk.by_ref().collect();
    if let Some(e) = nothing_found(!jobs.is_empty(), walk.empty_folders()) {
        return Err(e);
    }
    warn_empty(walk.empty_folders());
    Ok(jobs)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn touch(root: &Path, relative: &str) {
        let path = root.join(relative);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, b"").unwrap();
    }

    #[test]
    fn the_lazy_walk_gives_the_sorted_paths_and_finds_empty_folders() {
        let d = tempfile::tempdir().unwrap();
        let root = d.path().join("cat");
        // "b/" sorts before "b.ies" by component; "B.LDT" before "a" by byte.
        for f in [
            "b.ies",
            "b/c.ldt",
            "b/a/z.IES",
            "a.ldt",
            "B.LDT",
            "notes.txt",
            "x.tm33.xml",
            "other.xml",
            "deep/er/still/one.eul",
        ] {
            touch(&root, f);
        }
        std::fs::create_dir_all(root.join("nothing/here")).unwrap();
        let empty = d.path().join("empty");
        std::fs::create_dir_all(empty.join("sub")).unwrap();
        let single = root.join("a.ldt");
        let inputs = vec![root.clone(), empty.clone(), single.clone()];

        let mut walk = Walk::new(&inputs);
        let got: Vec<PathBuf> = walk.by_ref().map(|j| j.path).collect();
        let mut want: Vec<PathBuf> = [
            "b.ies",
            "b/c.ldt",
            "b/a/z.IES",
            "a.ldt",
            "B.LDT",
            "x.tm33.xml",
            "deep/er/still/one.eul",
        ]
        .iter()
        .map(|f| root.join(f))
        .collect();
        want.sort();
        want.push(single);
        assert_eq!(got, want);
        assert_eq!(walk.empty_folders(), [empty]);
        let relative: Vec<PathBuf> = collect(&inputs[..1])
            .into_iter()
            .map(|j| j.relative)
            .collect();
        assert_eq!(relative[0], Path::new("B.LDT"));
        assert_eq!(relative[2], Path::new("b/a/z.IES"));
    }

    #[test]
    fn chunks_partition_the_walk() {
        let d = tempfile::tempdir().unwrap();
        for i in 0..10 {
            touch(d.path(), &format!("{}/{i}.ies", i % 3));
        }
        let inputs = vec![d.path().to_path_buf()];
        let all = collect(&inputs);
        let mut walk = Walk::new(&inputs);
        let mut chunked = Vec::new();
        loop {
            let chunk = walk.next_chunk(4);
            let done = chunk.len() < 4;
            chunked.extend(chunk);
            if done {
                break;
            }
        }
        let paths = |v: &[Job]| v.iter().map(|j| j.path.clone()).collect::<Vec<_>>();
        assert_eq!(paths(&chunked), paths(&all));
        assert_eq!(all.len(), 10);
    }
}
