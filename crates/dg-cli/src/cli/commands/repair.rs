//! `dg repair MESH -o OUT.ply|OUT.obj`: the mesh as repair leaves it (welded, polygons
//! triangulated inside themselves, degenerate and duplicate faces dropped, components
//! oriented, non-manifold vertices split and edges cut), with what was done on standard output,
//! one line per kind of repair.

use std::io::Write;

use anyhow::{Context, Result};
use dg_mesh::io::{WriteOptions, write_mesh};

use crate::cli::Globals;
use crate::cli::args::RepairArgs;
use crate::cli::mesh_io;

/// Runs `dg repair`.
pub fn run(args: &RepairArgs, globals: Globals) -> Result<()> {
    mesh_io::refuse_same(&args.out, &[args.mesh.as_path()])?;
    let quiet = Globals {
        quiet: true,
        ..globals
    };
    let loaded = mesh_io::read_repaired(&args.mesh, quiet)?;
    let repaired = &loaded.repaired;
    // Written atomically (a temporary file beside the target, renamed over it).
    write_mesh(&args.out, &repaired.mesh, &WriteOptions::new())?;
    let mut text = String::new();
    let lines = repaired.report.lines();
    if lines.is_empty() {
        text.push_str("repair: none (the mesh is written unchanged)\n");
    }
    for line in &lines {
        text.push_str(line);
        text.push('\n');
    }
    text.push_str(&format!(
        "written: {} ({} vertices, {} faces; input {} vertices, {} faces)\n",
        args.out.display(),
        repaired.mesh.n_vertices(),
        repaired.mesh.n_faces(),
        repaired.maps.n_input_vertices(),
        repaired.maps.n_input_polygons()
    ));
    let stdout = std::io::stdout();
    let mut lock = stdout.lock();
    lock.write_all(text.as_bytes()).context("standard output")?;
    lock.flush().context("standard output")?;
    Ok(())
}
