//! `dg geodesic MESH --source V[,V...] [--source-point F:A:B]... [-o OUT]`: exact polyhedral
//! geodesic distance to the nearest source, one row per vertex, column `distance`.

use anyhow::{Context, Result, bail};
use dg_cli::input::Sample;
use dg_geodesic::{GeodesicSolver, GeodesicSource};
use dg_mesh::{FaceId, SurfacePoint, TriMesh, VertexId};

use crate::cli::Globals;
use crate::cli::args::{GeodesicArgs, VertexList};
use crate::cli::mesh_io::{self, TableTarget};
use crate::cli::progress::Progress;

/// The column of the output.
pub const COLUMNS: [&str; 1] = ["distance"];

/// Builds the source list from vertex lists and surface points `F:A:B`, checked against the
/// mesh.
///
/// # Errors
/// A vertex out of range, or a surface point whose face does not exist or whose weights are
/// not inside the face.
pub fn sources(
    mesh: &TriMesh<f64>,
    vertices: &[VertexList],
    points: &[Sample],
) -> Result<Vec<GeodesicSource<f64>>> {
    let n = mesh.n_vertices();
    let mut sources = Vec::new();
    for &v in vertices.iter().flat_map(|l| l.0.iter()) {
        if v as usize >= n {
            bail!("source vertex {v} is out of range (the mesh has {n} vertices)");
        }
        sources.push(GeodesicSource::Vertex(VertexId(v)));
    }
    for p in points {
        let point = SurfacePoint::from_alpha_beta(mesh, FaceId(p.face), p.alpha, p.beta)
            .with_context(|| format!("source point {}:{}:{}", p.face, p.alpha, p.beta))?;
        sources.push(GeodesicSource::Point(point));
    }
    Ok(sources)
}

/// Exact distances on `mesh` from `sources`.
pub fn distances(
    mesh: &TriMesh<f64>,
    sources: &[GeodesicSource<f64>],
    globals: Globals,
) -> Result<Vec<f64>> {
    let d = Progress::spin(globals, "geodesic distance", || {
        GeodesicSolver::new(mesh).distances(sources)
    })?;
    Ok(d)
}

/// Runs `dg geodesic`.
pub fn run(args: &GeodesicArgs, globals: Globals) -> Result<()> {
    let target = TableTarget::from_arg(args.out.as_deref(), true)?;
    let loaded = mesh_io::read(&args.mesh, globals)?;
    let file = args.mesh.display().to_string();
    let sources =
        sources(&loaded.mesh, &args.source, &args.source_point).with_context(|| file.clone())?;
    let d = distances(&loaded.mesh, &sources, globals).with_context(|| file.clone())?;
    let unreachable = d.iter().filter(|x| !x.is_finite()).count();
    if unreachable > 0 && !globals.quiet {
        eprintln!("dg: note: {unreachable} vertices are not connected to a source (distance inf)");
    }
    target.write(&loaded.mesh, &COLUMNS, &[&d])
}
