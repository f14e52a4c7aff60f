//! `dg render MESH (--quantity NAME | --values FILE) [--isolines N] [--glyphs metric|gradient]
//! [--view AZ,EL] [--method smooth|linear] -o OUT.png`.
//!
//! The picture is drawn on the RS tessellation of every face (`--subdivisions`), placed on the
//! blended surface with the blended operators at its vertices (`--method smooth`), or on the
//! flat faces with the baseline's interpolated vertex estimates (`--method linear`), so that
//! what happens inside the triangles is visible. Glyphs sit at Poisson disk samples.

use anyhow::{Context, Result};
use dg_cli::input::Quantity;
use dg_render::{ColourMapChoice, Projection, RenderOptions, UpAxis, View, render};

use super::field::field_values;
use crate::cli::Globals;
use crate::cli::args::{ColourMapArg, GlyphKind, RenderArgs, Up, VertexList};
use crate::cli::failure::usage;
use crate::cli::mesh_io;
use crate::cli::picture::{self, DrawSpec, Drawing, Scalar};
use crate::cli::pipeline::Fitted;
use crate::cli::progress::Progress;

/// The renderer's options from the command line.
pub fn options(args: &RenderArgs, title: String) -> RenderOptions {
    let up = match args.up {
        Up::X => UpAxis::X,
        Up::Y => UpAxis::Y,
        Up::Z => UpAxis::Z,
    };
    RenderOptions::default()
        .with_size(args.size.0, args.size.1)
        .with_view(View::new(args.view.0, args.view.1, up))
        .with_projection(Projection::default())
        .with_colour_map(match args.colour_map {
            ColourMapArg::Auto => ColourMapChoice::Auto,
            ColourMapArg::Sequential => ColourMapChoice::Sequential,
            ColourMapArg::Diverging => ColourMapChoice::Diverging,
        })
        .with_range(args.range)
        .with_isolines(usize::from(args.isolines))
        .with_title(title)
}

/// Draws a drawing with `options` and writes the PNG.
pub fn draw_png(
    drawing: &Drawing,
    options: &RenderOptions,
    out: &std::path::Path,
    globals: Globals,
) -> Result<()> {
    let scene = drawing.scene();
    let rendering = Progress::spin(globals, "rendering", || render(&scene, options))?;
    if rendering.report.non_finite_values > 0 && !globals.quiet {
        eprintln!(
            "dg: note: {} points have no finite value (drawn grey)",
            rendering.report.non_finite_values
        );
    }
    rendering.image.write_png(out)?;
    Ok(())
}

/// Runs `dg render`.
pub fn run(args: &RenderArgs, globals: Globals) -> Result<()> {
    let (scalar, sources) = match &args.quantity {
        None => (Scalar::Value, None),
        Some(q) => {
            let scalar = match q {
                Quantity::GaussianCurvature => Scalar::Gaussian,
                Quantity::MeanCurvature => Scalar::Mean,
                Quantity::Geodesic(_) => Scalar::Value,
                Quantity::Laplacian(_) => Scalar::Laplacian,
                Quantity::HessMin(_) => Scalar::HessMin,
                Quantity::HessMax(_) => Scalar::HessMax,
            };
            (scalar, q.geodesic_sources().map(|s| VertexList(s.to_vec())))
        }
    };
    if sources.is_some() && args.values.is_some() {
        return Err(usage(
            "the quantity names a geodesic field; --values would give a second field",
        ));
    }
    let needs_field = scalar.needs_field() || args.glyphs == Some(GlyphKind::Gradient);
    if needs_field && sources.is_none() && args.values.is_none() {
        return Err(usage(
            "this quantity needs a field: add --values FILE or name a distance, e.g. \
             laplacian:geodesic:0",
        ));
    }
    let loaded = mesh_io::read(&args.mesh, globals)?;
    let mesh = &loaded.mesh;
    let file = args.mesh.display().to_string();
    let field = if needs_field {
        Some(field_values(
            mesh,
            &file,
            args.values.as_deref(),
            sources.as_ref(),
            globals,
        )?)
    } else {
        None
    };
    let title = match (&args.quantity, &args.values) {
        (Some(q), _) => q.name(),
        (None, Some(path)) => path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default(),
        (None, None) => String::new(),
    };
    let fitted = Fitted::new(mesh, args.fit.preset, globals).with_context(|| file.clone())?;
    let spec = DrawSpec {
        method: args.method,
        scalar: Some(scalar),
        field: field.as_deref(),
        subdivisions: args.subdivisions.map_or_else(
            || picture::auto_subdivisions(mesh.n_faces()),
            |k| k as usize,
        ),
        glyphs: args.glyphs,
        glyph_count: args.glyph_count as usize,
    };
    let drawing = picture::draw(&fitted, &spec, globals).with_context(|| file.clone())?;
    draw_png(&drawing, &options(args, title), &args.out, globals).with_context(|| file.clone())
}
