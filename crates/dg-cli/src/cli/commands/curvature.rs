//! `dg curvature MESH [--at SAMPLES] [--method smooth|linear] [--fit NAME] [-o OUT]`.
//!
//! Without `--at`: one row per vertex from the vertex patch of `--fit` (both methods agree at
//! the vertices; the metric is the patch's in the fit's domain). With `--at`: one row per sample,
//! from the blended patch (smooth) or the interpolated vertex estimates (linear), metric in the
//! triangle frame.

use anyhow::{Context, Result};

use crate::cli::Globals;
use crate::cli::args::CurvatureArgs;
use crate::cli::mesh_io::{self, TableTarget};
use crate::cli::pipeline::{self, CURVATURE_COLUMNS, Fitted};

/// Runs `dg curvature`.
pub fn run(args: &CurvatureArgs, globals: Globals) -> Result<()> {
    let target = TableTarget::from_arg(args.out.as_deref(), args.at.is_none())?;
    let loaded = mesh_io::read(&args.mesh, globals)?;
    let mesh = &loaded.mesh;
    let file = args.mesh.display().to_string();
    let points = pipeline::sample_points(mesh, args.at.as_deref())?;
    let fitted = Fitted::new(mesh, args.fit.preset, globals).with_context(|| file.clone())?;
    let table = match &points {
        None => pipeline::vertex_curvature(&fitted),
        Some(points) => {
            let e = fitted
                .evaluate(args.method, points, &[], globals)
                .with_context(|| file.clone())?;
            pipeline::point_curvature(&e)
        }
    };
    table.note(globals);
    target.write(mesh, &CURVATURE_COLUMNS, &table.slices())
}
