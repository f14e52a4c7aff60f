//! `dg geodesic MESH --source V[,V...] [--source-point F:A:B]... [-o OUT]
//! [--path-to V[,V...] --paths-out FILE]`: exact polyhedral geodesic distance to the nearest
//! source, one row per input vertex (input order), column `distance`; optionally the shortest
//! paths from some vertices back to their source.

use std::io::Write;

use anyhow::{Context, Result, bail};
use dg_cli::input::Sample;
use dg_cli::output::OutputKind;
use dg_geodesic::{GeodesicOptions, GeodesicPath, GeodesicSolver, GeodesicSource, write_paths_obj};
use dg_mesh::repair::RepairMaps;
use dg_mesh::{SurfacePoint, TriMesh, VertexId};
use nearly_smooth::{FacePoint, Source, Surface};

use crate::cli::Globals;
use crate::cli::args::{GeodesicArgs, Method, VertexList};
use crate::cli::failure::usage;
use crate::cli::mesh_io::{self, TableTarget};
use crate::cli::progress::Progress;

/// The column of the output.
pub const COLUMNS: [&str; 1] = ["distance"];

/// The header of a paths CSV file.
pub const PATHS_HEADER: &str = "path,point,face,b0,b1,b2,x,y,z,vertex";

/// The sources in the input's indexing: vertex lists and surface points `F:A:B` (face `F` of
/// the input's triangles, weights `(1-A-B, A, B)`), checked against the input's counts.
///
/// # Errors
/// A vertex or face out of range.
pub fn sources(
    surface: &Surface<f64>,
    vertices: &[VertexList],
    points: &[Sample],
) -> Result<Vec<Source<f64>>> {
    let n = surface.n_vertices();
    let mut out = Vec::new();
    for &v in vertices.iter().flat_map(|l| l.0.iter()) {
        if v as usize >= n {
            bail!("source vertex {v} is out of range (the mesh has {n} vertices)");
        }
        out.push(Source::Vertex(v as usize));
    }
    for p in points {
        if p.face as usize >= surface.n_faces() {
            bail!(
                "source point {}:{}:{}: face {} is out of range (the mesh has {} faces)",
                p.face,
                p.alpha,
                p.beta,
                p.face,
                surface.n_faces()
            );
        }
        out.push(Source::Point(FacePoint::new(
            p.face as usize,
            [1.0 - p.alpha - p.beta, p.alpha, p.beta],
        )));
    }
    Ok(out)
}

/// Exact distances from `sources` at every input vertex (`inf` where no source is reachable,
/// NaN for a vertex on no face), with one note for the unreachable vertices.
pub fn distances(
    surface: &Surface<f64>,
    sources: &[Source<f64>],
    file: &str,
    globals: Globals,
) -> Result<Vec<f64>> {
    let d = Progress::spin(globals, "geodesic distance", || {
        surface.geodesic_distances(sources)
    })
    .with_context(|| file.to_string())?;
    let unreachable = d.iter().filter(|x| x.is_infinite()).count();
    let off = d.iter().filter(|x| x.is_nan()).count();
    if (unreachable > 0 || off > 0) && !globals.quiet {
        eprintln!(
            "dg: note: {file}: {unreachable} vertices are not connected to a source (distance inf) \
             and {off} vertices are on no face (distance NaN)"
        );
    }
    Ok(d)
}

/// The sources on the surface's mesh.
fn mesh_sources(
    mesh: &TriMesh<f64>,
    maps: &RepairMaps,
    sources: &[Source<f64>],
) -> Result<Vec<GeodesicSource<f64>>> {
    sources
        .iter()
        .map(|s| match s {
            Source::Vertex(v) => maps
                .mesh_vertex(*v)
                .map(GeodesicSource::Vertex)
                .with_context(|| format!("source vertex {v} is on no face")),
            Source::Point(p) => {
                let q = maps.point_to_mesh(p.face, p.bary)?;
                Ok(GeodesicSource::Point(SurfacePoint::try_new(
                    mesh, q.face, q.bary,
                )?))
            }
        })
        .collect()
}

/// The shortest paths from input vertices `to` back to the nearest of `sources`, on the
/// surface's mesh; vertices that no source reaches are left out with a note.
pub fn paths(
    surface: &Surface<f64>,
    sources: &[Source<f64>],
    to: &[VertexList],
    globals: Globals,
) -> Result<Vec<GeodesicPath<f64>>> {
    let mesh = surface.mesh();
    let maps = mesh_io::maps(surface)?;
    let n = surface.n_vertices();
    let on_mesh = mesh_sources(mesh, maps, sources)?;
    let field = Progress::spin(globals, "geodesic paths", || {
        GeodesicSolver::new(mesh).solve(
            &on_mesh,
            &GeodesicOptions::default().with_keep_windows(true),
        )
    })?;
    let mut out = Vec::new();
    let mut skipped = Vec::new();
    for &v in to.iter().flat_map(|l| l.0.iter()) {
        if v as usize >= n {
            bail!("path vertex {v} is out of range (the mesh has {n} vertices)");
        }
        let Some(m) = maps.mesh_vertex(v as usize) else {
            skipped.push(v);
            continue;
        };
        match field.trace_path_from_vertex(m) {
            Ok(p) => out.push(p),
            Err(dg_geodesic::GeodesicError::Unreachable) => skipped.push(v),
            Err(e) => return Err(e).with_context(|| format!("path from vertex {v}")),
        }
    }
    if !skipped.is_empty() && !globals.quiet {
        eprintln!(
            "dg: note: {} path vertices are not reached by a source and have no path (first: vertex {})",
            skipped.len(),
            skipped[0]
        );
    }
    Ok(out)
}

/// Writes paths as CSV: one row per point, on the input's triangles (weights in the input's
/// corner order), with its position and the input vertex it lies at (empty if none).
fn write_paths_csv(
    w: &mut dyn Write,
    mesh: &TriMesh<f64>,
    maps: &RepairMaps,
    paths: &[GeodesicPath<f64>],
) -> std::io::Result<()> {
    writeln!(w, "{PATHS_HEADER}")?;
    for (i, path) in paths.iter().enumerate() {
        let x = path.positions(mesh);
        for (k, p) in path.points().iter().enumerate() {
            let t = maps.face_to_triangle(p.face);
            let mut b = [0.0; 3];
            match maps.triangle_to_face(t) {
                Some(map) => {
                    for (m, &c) in map.perm.iter().enumerate() {
                        b[c as usize] = p.bary[m];
                    }
                }
                None => b = p.bary,
            }
            let v = path.vertices()[k].map_or(String::new(), |v: VertexId| {
                maps.input_vertex(v).to_string()
            });
            writeln!(
                w,
                "{i},{k},{t},{},{},{},{},{},{},{v}",
                b[0], b[1], b[2], x[k].x, x[k].y, x[k].z
            )?;
        }
    }
    Ok(())
}

/// Runs `dg geodesic`.
pub fn run(args: &GeodesicArgs, globals: Globals) -> Result<()> {
    let target = TableTarget::from_arg(args.out.as_deref(), true, &[args.mesh.as_path()])?;
    if let Some(out) = &args.paths_out {
        let name = out.display().to_string();
        if !matches!(OutputKind::of(&name), OutputKind::Csv | OutputKind::Obj) {
            return Err(usage(format!(
                "{name}: paths are written as .csv (surface points) or .obj (polylines)"
            )));
        }
        mesh_io::refuse_same(out, &[args.mesh.as_path()])?;
        if let Some(o) = &args.out
            && std::path::Path::new(o) == out.as_path()
        {
            return Err(usage(format!(
                "{name}: -o and --paths-out name the same file"
            )));
        }
    }
    let file = args.mesh.display().to_string();
    let (surface, input) = mesh_io::open(&args.mesh, Default::default(), Method::Smooth, globals)?;
    let maps = mesh_io::maps(&surface)?;
    let sources =
        sources(&surface, &args.source, &args.source_point).with_context(|| file.clone())?;
    let d = distances(&surface, &sources, &file, globals)?;
    if let Some(out) = &args.paths_out {
        let paths =
            paths(&surface, &sources, &args.path_to, globals).with_context(|| file.clone())?;
        let mesh = surface.mesh();
        if OutputKind::of(&out.display().to_string()) == OutputKind::Obj {
            mesh_io::write_file(out, |w| write_paths_obj(w, mesh, &paths))?;
        } else {
            mesh_io::write_file(out, |w| write_paths_csv(w, mesh, maps, &paths))?;
        }
    }
    target.write(&input, maps, &COLUMNS, &[&d])
}
