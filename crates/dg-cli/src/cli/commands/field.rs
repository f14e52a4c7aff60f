//! `dg field MESH (--values FILE | --geodesic V[,V...]) [--at SAMPLES] [--method smooth|linear]
//! [--fit NAME] [-o OUT]`: value, gradient, Hessian eigenvalues and Laplacian of a scalar field.

use anyhow::{Context, Result, bail};
use dg_mesh::TriMesh;

use super::geodesic;
use crate::cli::Globals;
use crate::cli::args::{FieldArgs, VertexList};
use crate::cli::mesh_io::{self, TableTarget};
use crate::cli::pipeline::{self, FIELD_COLUMNS, Fitted};

/// The vertex values of a field: read from a file (non-finite values, such as the `inf` of
/// `dg geodesic` for unreachable vertices, are kept and noted) or computed as the exact
/// geodesic distance from source vertices (every vertex must be reachable).
pub fn field_values(
    mesh: &TriMesh<f64>,
    file: &str,
    values: Option<&std::path::Path>,
    geodesic: Option<&VertexList>,
    globals: Globals,
) -> Result<Vec<f64>> {
    match (values, geodesic) {
        (Some(path), _) => {
            let values = mesh_io::read_values(path, mesh.n_vertices())?;
            let bad = dg_cli::input::count_non_finite(&values);
            if bad > 0 && !globals.quiet {
                eprintln!(
                    "dg: note: {}: {bad} values are not finite (inf or nan); the operators near \
                     those vertices are NaN",
                    path.display()
                );
            }
            Ok(values)
        }
        (None, Some(list)) => {
            let sources = geodesic::sources(mesh, std::slice::from_ref(list), &[])
                .with_context(|| file.to_string())?;
            let d =
                geodesic::distances(mesh, &sources, globals).with_context(|| file.to_string())?;
            if let Some(v) = d.iter().position(|x| !x.is_finite()) {
                bail!(
                    "{file}: vertex {v} is not connected to a source, so the distance field has no \
                     derivatives there (use dg geodesic to see the distances)"
                );
            }
            Ok(d)
        }
        (None, None) => bail!("a field is needed (--values FILE or --geodesic V[,V...])"),
    }
}

/// Runs `dg field`.
pub fn run(args: &FieldArgs, globals: Globals) -> Result<()> {
    let target = TableTarget::from_arg(args.out.as_deref(), args.at.is_none())?;
    let loaded = mesh_io::read(&args.mesh, globals)?;
    let mesh = &loaded.mesh;
    let file = args.mesh.display().to_string();
    let points = pipeline::sample_points(mesh, args.at.as_deref())?;
    let values = field_values(
        mesh,
        &file,
        args.values.as_deref(),
        args.geodesic.as_ref(),
        globals,
    )?;
    let fitted = Fitted::new(mesh, args.fit.preset, globals).with_context(|| file.clone())?;
    let table = match &points {
        None => pipeline::vertex_field(&fitted, &values),
        Some(points) => {
            let field = fitted.field(&values)?;
            let e = fitted
                .evaluate(args.method, points, &[&field], globals)
                .with_context(|| file.clone())?;
            pipeline::point_field(&e)
        }
    };
    table.note(globals);
    target.write(mesh, &FIELD_COLUMNS, &table.slices())
}
