//! Reading and writing meshes and tables: the one place that talks to `dg_mesh::io` and to
//! the file system for outputs.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use dg_cli::input;
use dg_cli::output::{OutputKind, write_csv};
use dg_mesh::TriMesh;
use dg_mesh::io::{LoadedMesh, WriteOptions, read_mesh, write_mesh};

use super::Globals;
use super::failure::usage;
use super::progress::Progress;

/// Reads and validates a mesh (errors name the file).
pub fn read(path: &Path, globals: Globals) -> Result<LoadedMesh<f64>> {
    let loaded = Progress::spin(globals, "reading mesh", || read_mesh::<f64>(path))?;
    Ok(loaded)
}

/// Reads a vertex-values file and checks its length against the mesh.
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
    /// Interprets `-o OUT` for a table; `per_vertex` tells whether the rows are the mesh's
    /// vertices (only then may the table go into a PLY file).
    ///
    /// # Errors
    /// A usage error (exit code 2) for an extension other than `.csv`/`.ply`, or `.ply` for a
    /// table of sample points.
    pub fn from_arg(out: Option<&str>, per_vertex: bool) -> Result<Self> {
        let Some(out) = out else {
            return Ok(TableTarget::Stdout);
        };
        match OutputKind::of(out) {
            OutputKind::Stdout => Ok(TableTarget::Stdout),
            OutputKind::Csv => Ok(TableTarget::Csv(PathBuf::from(out))),
            OutputKind::Ply if per_vertex => Ok(TableTarget::Ply(PathBuf::from(out))),
            OutputKind::Ply => Err(usage(format!(
                "{out}: a PLY file holds per-vertex values only; write sample values to .csv or -"
            ))),
            OutputKind::Obj => Err(usage(format!(
                "{out}: OBJ files cannot hold vertex values; use .ply, .csv or -"
            ))),
            _ => Err(usage(format!(
                "{out}: unknown output type (expected .csv, .ply or - for standard output)"
            ))),
        }
    }

    /// Writes the table (to PLY: the columns other than the positions `x,y,z`, as vertex
    /// properties).
    pub fn write(&self, mesh: &TriMesh<f64>, names: &[&str], columns: &[&[f64]]) -> Result<()> {
        match self {
            TableTarget::Stdout => {
                let stdout = std::io::stdout();
                let mut lock = stdout.lock();
                write_csv(&mut lock, names, columns).context("standard output")?;
                lock.flush().context("standard output")?;
            }
            TableTarget::Csv(path) => {
                let name = path.display().to_string();
                let mut file =
                    fs::File::create(path).with_context(|| format!("{name}: cannot create"))?;
                write_csv(&mut file, names, columns)
                    .with_context(|| format!("{name}: cannot write"))?;
            }
            TableTarget::Ply(path) => {
                let mut options = WriteOptions::new();
                // The positions are the vertices' own; the other columns become properties.
                for (name, column) in names.iter().zip(columns) {
                    if !matches!(*name, "x" | "y" | "z") {
                        options = options.scalar_f64(*name, column);
                    }
                }
                write_mesh(path, mesh, &options)?;
            }
        }
        Ok(())
    }
}
