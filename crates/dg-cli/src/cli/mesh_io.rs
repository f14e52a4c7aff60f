//! Reading and writing meshes and tables: the one place that talks to `dg_mesh::io` and to
//! the file system for outputs.
//!
//! Every mesh is read through the repair stage (`dg_mesh::repair`, options from `--strict`,
//! `--weld TOL`, `--no-weld`) into a [`nearly_smooth::Surface`], whose answers are in the
//! input's indexing; the commands that need the vertex fits compute them with [`open_fitted`]
//! (`dg geodesic` never fits). Every output file is written atomically (a temporary file beside the
//! target, renamed over it), and an output that is the same file as an input is refused before
//! any work.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use anyhow::{Context, Result};
use dg_cli::input;
use dg_cli::output::{OutputKind, write_csv};
use dg_core::Vector3;
use dg_mesh::io::{is_same_file, read_polygon_soup, write_atomically};
use dg_mesh::repair::{RepairMaps, RepairOptions, RepairReport};
use mesh_fit::{FitPreset, MeshFit};
use nearly_smooth::{Surface, SurfaceOptions};

use super::Globals;
use super::args::{Method, RepairFlags};
use super::failure::usage;
use super::progress::Progress;

/// The repair options of the command line, set once by [`configure`].
static REPAIR: OnceLock<RepairOptions> = OnceLock::new();

/// Records the repair flags of the command line (called once, before the command runs).
pub fn configure(flags: RepairFlags) {
    let mut options = RepairOptions::default().with_strict(flags.strict);
    if flags.no_weld {
        options = options.without_weld();
    } else if let Some(tol) = flags.weld {
        options = options.with_weld_tolerance(tol);
    }
    let _ = REPAIR.set(options);
}

/// The repair options of this run.
pub fn repair_options() -> RepairOptions {
    REPAIR.get().copied().unwrap_or_default()
}

/// A mesh file's own vertices (its polygons are in the surface's repair maps).
pub struct Input {
    /// Positions of the file's vertices, in file order.
    pub positions: Vec<Vector3<f64>>,
}

/// Prints one `dg: note:` line per kind of repair (unless quiet).
pub fn repair_notes(report: Option<&RepairReport>, file: &str, globals: Globals) {
    if globals.quiet {
        return;
    }
    if let Some(report) = report {
        for line in report.lines() {
            eprintln!("dg: note: {file}: {line}");
        }
    }
}

/// Reads `path` and repairs it (notes on stderr) into a surface to be fitted with `preset` on
/// first use (see [`fit`]); the surface answers in the file's own indexing.
///
/// # Errors
/// The file cannot be read or parsed, needs repair under `--strict`, or cannot be repaired
/// (errors name the file).
pub fn open(
    path: &Path,
    preset: FitPreset,
    method: Method,
    globals: Globals,
) -> Result<(Surface<f64>, Input)> {
    let file = path.display().to_string();
    let loaded = Progress::spin(globals, "reading mesh", || read_polygon_soup::<f64>(path))?;
    let input = Input {
        positions: loaded.soup.positions().to_vec(),
    };
    let options = SurfaceOptions::default()
        .with_repair(repair_options())
        .with_preset(preset)
        .with_method(method.into());
    let surface = Progress::spin(globals, "repairing", || {
        Surface::from_soup(loaded.soup, &options)
    })
    .with_context(|| file.clone())?;
    repair_notes(surface.repair_report(), &file, globals);
    Ok((surface, input))
}

/// [`open`], then the vertex fits of the surface ([`fit`]).
///
/// # Errors
/// As [`open`] and [`fit`].
pub fn open_fitted(
    path: &Path,
    preset: FitPreset,
    method: Method,
    globals: Globals,
) -> Result<(Surface<f64>, Input)> {
    let (surface, input) = open(path, preset, method, globals)?;
    fit(&surface, &path.display().to_string(), globals)?;
    Ok((surface, input))
}

/// The surface's vertex fits, computed here if they are not yet (with a progress spinner and
/// a note when some vertices could not be fitted).
///
/// # Errors
/// The surface cannot be fitted (errors name `file`).
pub fn fit<'s>(
    surface: &'s Surface<f64>,
    file: &str,
    globals: Globals,
) -> Result<&'s MeshFit<f64>> {
    let first = !surface.is_fitted();
    let fit = Progress::spin(globals, "fitting vertex patches", || surface.fit())
        .with_context(|| file.to_string())?;
    if first {
        fit_note(fit, globals);
    }
    Ok(fit)
}

/// A note when some vertices could not be fitted.
fn fit_note(fit: &MeshFit<f64>, globals: Globals) {
    let failed = fit.failed_vertices();
    if failed.is_empty() || globals.quiet {
        return;
    }
    let why = match fit.report(failed[0]) {
        Err(e) => e.to_string(),
        Ok(_) => String::new(),
    };
    eprintln!(
        "dg: note: {} vertices could not be fitted (first: {why}); values that need them are NaN",
        failed.len()
    );
}

/// The repair maps of a surface built from a file (always present for [`open`]).
pub fn maps(surface: &Surface<f64>) -> Result<&RepairMaps> {
    surface
        .repair_maps()
        .context("internal: a surface read from a file has repair maps")
}

/// Refuses an output path that is the same file as an input (before any work is done).
///
/// # Errors
/// A usage error naming both.
pub fn refuse_same(out: &Path, inputs: &[&Path]) -> Result<()> {
    for input in inputs {
        if is_same_file(out, input) {
            return Err(usage(format!(
                "{}: the output is the input file {}; refusing to overwrite it",
                out.display(),
                input.display()
            )));
        }
    }
    Ok(())
}

/// Writes a file atomically with `write`, naming the file in errors.
pub fn write_file(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<()> {
    write_atomically(path, |w| write(w))?;
    Ok(())
}

/// Reads a vertex-values file and checks its length against the input's vertices.
pub fn read_values(path: &Path, n_vertices: usize) -> Result<Vec<f64>> {
    let name = path.display().to_string();
    let text = fs::read_to_string(path).with_context(|| format!("{name}: cannot read"))?;
    let values = input::parse_vertex_values(&text).with_context(|| name.clone())?;
    input::check_value_count(&values, n_vertices).with_context(|| name.clone())?;
    Ok(values)
}

/// Reads a samples file (`face,alpha,beta`); faces and weights are checked against the mesh
/// by the caller.
pub fn read_samples(path: &Path) -> Result<Vec<input::Sample>> {
    let name = path.display().to_string();
    let text = fs::read_to_string(path).with_context(|| format!("{name}: cannot read"))?;
    input::parse_samples(&text).with_context(|| name.clone())
}

/// Where a table goes, decided before any work is done.
#[derive(Debug)]
pub enum TableTarget {
    /// CSV on standard output.
    Stdout,
    /// A CSV file.
    Csv(PathBuf),
    /// A PLY file with the columns as vertex properties.
    Ply(PathBuf),
}

impl TableTarget {
    /// Interprets `-o OUT` for a table; `per_vertex` tells whether the rows are the input's
    /// vertices (only then may the table go into a PLY file). `inputs` are the files the
    /// command reads: the output may be none of them.
    ///
    /// # Errors
    /// A usage error (exit code 2) for an extension other than `.csv`/`.ply`, `.ply` for a
    /// table of sample points, or an output that is an input.
    pub fn from_arg(out: Option<&str>, per_vertex: bool, inputs: &[&Path]) -> Result<Self> {
        let Some(out) = out else {
            return Ok(TableTarget::Stdout);
        };
        let target = match OutputKind::of(out) {
            OutputKind::Stdout => return Ok(TableTarget::Stdout),
            OutputKind::Csv => TableTarget::Csv(PathBuf::from(out)),
            OutputKind::Ply if per_vertex => TableTarget::Ply(PathBuf::from(out)),
            OutputKind::Ply => {
                return Err(usage(format!(
                    "{out}: a PLY file holds per-vertex values only; write sample values to .csv or -"
                )));
            }
            OutputKind::Obj => {
                return Err(usage(format!(
                    "{out}: OBJ files cannot hold vertex values; use .ply, .csv or -"
                )));
            }
            _ => {
                return Err(usage(format!(
                    "{out}: unknown output type (expected .csv, .ply or - for standard output)"
                )));
            }
        };
        refuse_same(Path::new(out), inputs)?;
        Ok(target)
    }

    /// Writes the table (to PLY: the input's vertices and triangulated faces, with the columns
    /// other than the positions `x,y,z` as vertex properties).
    pub fn write(
        &self,
        input: &Input,
        maps: &RepairMaps,
        names: &[&str],
        columns: &[&[f64]],
    ) -> Result<()> {
        match self {
            TableTarget::Stdout => {
                let stdout = std::io::stdout();
                let mut lock = stdout.lock();
                write_csv(&mut lock, names, columns).context("standard output")?;
                lock.flush().context("standard output")?;
            }
            TableTarget::Csv(path) => write_file(path, |w| write_csv(w, names, columns))?,
            TableTarget::Ply(path) => {
                let properties: Vec<(&str, &[f64])> = names
                    .iter()
                    .zip(columns)
                    .filter(|(n, _)| !matches!(**n, "x" | "y" | "z"))
                    .map(|(n, c)| (*n, *c))
                    .collect();
                write_file(path, |w| write_input_ply(w, input, maps, &properties))?;
            }
        }
        Ok(())
    }
}

/// Writes the input's vertices (with one double property per column) and its triangles (input
/// order, polygons as their triangles) as an ASCII PLY file.
pub fn write_input_ply(
    w: &mut dyn Write,
    input: &Input,
    maps: &RepairMaps,
    properties: &[(&str, &[f64])],
) -> std::io::Result<()> {
    let n_triangles = maps.n_input_triangles();
    writeln!(w, "ply\nformat ascii 1.0\ncomment written by dg")?;
    writeln!(w, "element vertex {}", input.positions.len())?;
    writeln!(w, "property double x\nproperty double y\nproperty double z")?;
    for (name, _) in properties {
        writeln!(w, "property double {name}")?;
    }
    writeln!(w, "element face {n_triangles}")?;
    writeln!(w, "property list uchar int vertex_indices\nend_header")?;
    let mut line = String::new();
    for (i, p) in input.positions.iter().enumerate() {
        line.clear();
        line.push_str(&format!("{} {} {}", p.x, p.y, p.z));
        for (_, column) in properties {
            line.push(' ');
            line.push_str(&column.get(i).copied().unwrap_or(f64::NAN).to_string());
        }
        writeln!(w, "{line}")?;
    }
    for t in 0..n_triangles {
        let [a, b, c] = maps.input_triangle(t);
        writeln!(w, "3 {a} {b} {c}")?;
    }
    Ok(())
}

/// Reads and repairs `path` without fitting (notes on stderr), keeping the reader's report.
///
/// # Errors
/// As [`open`], fitting aside.
pub fn read_repaired(path: &Path, globals: Globals) -> Result<dg_mesh::io::RepairedFile<f64>> {
    let file = path.display().to_string();
    let repaired = Progress::spin(globals, "reading and repairing mesh", || {
        dg_mesh::io::read_mesh_repaired::<f64>(path, &repair_options())
    })?;
    repair_notes(Some(&repaired.repaired.report), &file, globals);
    Ok(repaired)
}
