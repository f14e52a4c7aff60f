//! `dg curvature MESH [--at SAMPLES] [--method smooth|linear] [--fit NAME] [-o OUT]`.
//!
//! Without `--at`: one row per input vertex, in input order, from the vertex patch of `--fit`
//! (both methods agree at the vertices; the metric is the patch's in the fit's domain). Welded
//! duplicates share their vertex's row, a split non-manifold vertex has the row of its primary
//! copy, a vertex on no face a NaN row. With `--at`: one row per sample on the input's faces,
//! from the blended patch (smooth) or the interpolated vertex estimates (linear), metric in the
//! triangle frame.

use anyhow::{Context, Result};

use crate::cli::Globals;
use crate::cli::args::CurvatureArgs;
use crate::cli::mesh_io::{self, TableTarget};
use crate::cli::pipeline::{self, CURVATURE_COLUMNS, Fitted};

/// Runs `dg curvature`.
pub fn run(args: &CurvatureArgs, globals: Globals) -> Result<()> {
    let mut inputs = vec![args.mesh.as_path()];
    inputs.extend(args.at.as_deref());
    let target = TableTarget::from_arg(args.out.as_deref(), args.at.is_none(), &inputs)?;
    let samples = pipeline::read_at(args.at.as_deref())?;
    let file = args.mesh.display().to_string();
    let (surface, input) = mesh_io::open_fitted(&args.mesh, args.fit.preset, args.method, globals)?;
    let maps = mesh_io::maps(&surface)?;
    let table = match (&samples, args.at.as_deref()) {
        (Some(samples), Some(at)) => {
            let points = pipeline::sample_points(&surface, samples, at)?;
            let fitted = Fitted::from_surface(&surface)?;
            let e = fitted
                .evaluate(args.method, &points, &[], globals)
                .with_context(|| file.clone())?;
            pipeline::point_curvature(&e)
        }
        _ => pipeline::vertex_curvature(&surface, maps)?,
    };
    table.note(globals);
    target.write(&input, maps, &CURVATURE_COLUMNS, &table.slices())
}
