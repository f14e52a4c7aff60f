//! `dg field MESH (--values FILE | --geodesic V[,V...]) [--at SAMPLES] [--method smooth|linear]
//! [--fit NAME] [-o OUT]`: value, gradient, Hessian eigenvalues and Laplacian of a scalar field.
//!
//! Rows: one per input vertex (input order; welded duplicates share their vertex's row, a split
//! vertex has its primary copy's) or one per sample on the input's faces. Welded duplicates
//! whose `--values` differ take their mean (with a note).

use std::path::Path;

use anyhow::Result;
use nearly_smooth::{Field, Surface};

use super::geodesic;
use crate::cli::Globals;
use crate::cli::args::{FieldArgs, VertexList};
use crate::cli::failure::usage;
use crate::cli::mesh_io::{self, TableTarget};
use crate::cli::pipeline::{self, FIELD_COLUMNS};

/// The vertex values of a field, one per input vertex: read from a file (non-finite values,
/// such as the `inf` of `dg geodesic` for unreachable vertices, are kept and noted) or computed
/// as the exact geodesic distance from source vertices (unreachable vertices are `inf`, noted,
/// and their rows NaN).
pub fn field_values(
    surface: &Surface<f64>,
    file: &str,
    values: Option<&Path>,
    geodesic: Option<&VertexList>,
    globals: Globals,
) -> Result<Vec<f64>> {
    match (values, geodesic) {
        (Some(path), _) => {
            let values = mesh_io::read_values(path, surface.n_vertices())?;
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
            let sources = geodesic::sources(surface, std::slice::from_ref(list), &[])
                .map_err(|e| e.context(file.to_string()))?;
            geodesic::distances(surface, &sources, file, globals)
        }
        (None, None) => Err(usage(
            "a field is needed (--values FILE or --geodesic V[,V...])",
        )),
    }
}

/// The field of `values` on `surface`, with a note for welded duplicates that disagree.
pub fn fit_field(surface: &Surface<f64>, values: &[f64], globals: Globals) -> Result<Field<f64>> {
    let field = surface.field(values)?;
    pipeline::disagreeing_note(&field, globals);
    Ok(field)
}

/// Runs `dg field`.
pub fn run(args: &FieldArgs, globals: Globals) -> Result<()> {
    let mut inputs = vec![args.mesh.as_path()];
    inputs.extend(args.at.as_deref());
    inputs.extend(args.values.as_deref());
    let target = TableTarget::from_arg(args.out.as_deref(), args.at.is_none(), &inputs)?;
    let samples = pipeline::read_at(args.at.as_deref())?;
    let file = args.mesh.display().to_string();
    let (surface, input) = mesh_io::open_fitted(&args.mesh, args.fit.preset, args.method, globals)?;
    let maps = mesh_io::maps(&surface)?;
    let values = field_values(
        &surface,
        &file,
        args.values.as_deref(),
        args.geodesic.as_ref(),
        globals,
    )?;
    let field = fit_field(&surface, &values, globals)?;
    let table = match (&samples, args.at.as_deref()) {
        (Some(samples), Some(at)) => {
            // Checked as the other commands check them (face, weights), errors naming the file.
            pipeline::sample_points(&surface, samples, at)?;
            let points = pipeline::face_points(samples);
            pipeline::point_field(&surface, &field, &points, globals)?
        }
        _ => pipeline::vertex_field(&surface, maps, &field)?,
    };
    table.note(globals);
    target.write(&input, maps, &FIELD_COLUMNS, &table.slices())
}
