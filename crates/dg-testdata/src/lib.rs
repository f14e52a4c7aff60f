//! The test data of the nearly-smooth workspace (the repository's `data/` folder): where it is,
//! and small readers for its OBJ and CSV files.
//!
//! Tests, benches and examples of every crate read data through this crate only, so that
//! - a missing file **fails loudly** (a panic naming the path), never a silent skip;
//! - CI can count the tests that read data: with `DG_TESTDATA_LOG=FILE` set, every access
//!   appends one line `binary test-name relative-path` to `FILE`.
//!
//! The crate depends on nothing (it returns plain arrays), so any crate of the workspace can
//! use it as a dev-dependency without a dependency cycle. It is not published: the data is
//! licensed for research and testing only (see `data/README.md`).

use std::io::Write;
use std::path::{Path, PathBuf};

/// The repository's `data/` folder.
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data")
}

/// The absolute path of `relative` inside `data/` (e.g. `"meshes/icosphere_L2.obj"`).
///
/// # Panics
/// If the file does not exist: the repository is incomplete, and the test must fail.
pub fn path(relative: &str) -> PathBuf {
    let p = root().join(relative);
    assert!(
        p.exists(),
        "test data file {} is missing (looked for {}); the repository's data/ folder must be complete",
        relative,
        p.display()
    );
    log_access(relative);
    p
}

/// Reads `relative` inside `data/` as text.
///
/// # Panics
/// If the file is missing or not UTF-8.
pub fn read_to_string(relative: &str) -> String {
    let p = path(relative);
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("cannot read {}: {e}", p.display()))
}

fn log_access(relative: &str) {
    let Some(log) = std::env::var_os("DG_TESTDATA_LOG") else {
        return;
    };
    let binary = std::env::current_exe()
        .ok()
        .and_then(|p| p.file_stem().map(|s| s.to_string_lossy().into_owned()))
        .unwrap_or_default();
    let thread = std::thread::current();
    let test = thread.name().unwrap_or("main");
    if let Ok(mut f) = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(log)
    {
        // One short write per line, so concurrent test threads do not interleave.
        let _ = f.write_all(format!("{binary} {test} {relative}\n").as_bytes());
    }
}

/// Vertex positions and triangles of an OBJ file of `data/` (its `v` and `f` lines; faces
/// 0-based). The files of `data/meshes` hold only triangles.
///
/// # Panics
/// If the file is missing or a `v`/`f` line is malformed, or a face is not a triangle.
pub fn read_obj(relative: &str) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let text = read_to_string(relative);
    let mut positions = Vec::new();
    let mut faces = Vec::new();
    for (k, line) in text.lines().enumerate() {
        let mut tokens = line.split_whitespace();
        match tokens.next() {
            Some("v") => {
                let c: Vec<f64> = tokens
                    .take(3)
                    .map(|s| s.parse().unwrap_or_else(|_| malformed(relative, k, line)))
                    .collect();
                if c.len() != 3 {
                    malformed::<()>(relative, k, line);
                }
                positions.push([c[0], c[1], c[2]]);
            }
            Some("f") => {
                let c: Vec<u32> = tokens
                    .map(|s| {
                        let i: u32 = s
                            .split('/')
                            .next()
                            .and_then(|i| i.parse().ok())
                            .unwrap_or_else(|| malformed(relative, k, line));
                        i.checked_sub(1)
                            .unwrap_or_else(|| malformed(relative, k, line))
                    })
                    .collect();
                if c.len() != 3 {
                    malformed::<()>(relative, k, line);
                }
                faces.push([c[0], c[1], c[2]]);
            }
            _ => {}
        }
    }
    (positions, faces)
}

fn malformed<X>(relative: &str, k: usize, line: &str) -> X {
    panic!("{relative}:{}: malformed line {line:?}", k + 1)
}

/// A CSV table of `data/` with one header line and numeric cells (`inf`, `nan` accepted).
#[derive(Debug, Clone)]
pub struct Csv {
    /// Column names.
    pub header: Vec<String>,
    /// Rows, one value per column.
    pub rows: Vec<Vec<f64>>,
}

impl Csv {
    /// Reads `relative` inside `data/`.
    ///
    /// # Panics
    /// If the file is missing, empty, or a cell is not a number.
    pub fn read(relative: &str) -> Self {
        let text = read_to_string(relative);
        let mut lines = text.lines();
        let header: Vec<String> = lines
            .next()
            .unwrap_or_else(|| panic!("{relative} is empty"))
            .split(',')
            .map(str::to_owned)
            .collect();
        let rows = lines
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty())
            .map(|(k, l)| {
                let row: Vec<f64> = l
                    .split(',')
                    .map(|x| {
                        x.trim().parse().unwrap_or_else(|_| {
                            panic!("{relative}:{}: {x:?} is not a number", k + 2)
                        })
                    })
                    .collect();
                assert_eq!(
                    row.len(),
                    header.len(),
                    "{relative}:{}: {} cells for {} columns",
                    k + 2,
                    row.len(),
                    header.len()
                );
                row
            })
            .collect();
        Self { header, rows }
    }

    /// The column called `name`.
    ///
    /// # Panics
    /// If there is no such column.
    pub fn column(&self, name: &str) -> Vec<f64> {
        let c = self
            .header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("no column {name:?} in {:?}", self.header));
        self.rows.iter().map(|r| r[c]).collect()
    }

    /// Whether a column called `name` exists.
    pub fn has_column(&self, name: &str) -> bool {
        self.header.iter().any(|h| h == name)
    }
}

/// The source vertices of the geodesic references (`geodesic/sources.csv`) of `mesh` for the
/// set `"single"` or `"multi"`.
///
/// # Panics
/// If the mesh or set is not listed.
pub fn geodesic_sources(mesh: &str, set: &str) -> Vec<u32> {
    let text = read_to_string("geodesic/sources.csv");
    for line in text.lines().skip(1) {
        let cols: Vec<&str> = line.split(',').collect();
        if cols.len() >= 3 && cols[0] == mesh && cols[1] == set {
            return cols[2]
                .split_whitespace()
                .map(|s| s.parse().expect("a vertex id"))
                .collect();
        }
    }
    panic!("geodesic/sources.csv lists no {set:?} sources for {mesh:?}");
}

/// The names (file stems) of the files with extension `ext` in the folder `relative` of
/// `data/`, sorted.
///
/// # Panics
/// If the folder is missing or holds no such file.
pub fn list(relative: &str, ext: &str) -> Vec<String> {
    let dir = path(relative);
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("cannot list {}: {e}", dir.display()))
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == ext))
        .filter_map(|p| p.file_stem().map(|s| s.to_string_lossy().into_owned()))
        .collect();
    names.sort();
    assert!(!names.is_empty(), "no *.{ext} files in {}", dir.display());
    names
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_data_folder_is_complete() {
        let (p, f) = read_obj("meshes/icosphere_L0.obj");
        assert_eq!((p.len(), f.len()), (12, 20));
        let csv = Csv::read("geodesic/icosphere_L0.csv");
        assert_eq!(csv.rows.len(), 12);
        assert_eq!(geodesic_sources("bunny_70k", "single"), vec![4870]);
        assert_eq!(list("real", "obj").len(), 8);
    }

    #[test]
    #[should_panic(expected = "is missing")]
    fn a_missing_file_fails_loudly() {
        path("meshes/no_such_mesh.obj");
    }
}
