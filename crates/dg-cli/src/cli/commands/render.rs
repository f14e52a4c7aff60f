//! `dg render MESH (--quantity NAME | --values FILE) [--isolines N] [--glyphs metric|gradient]
//! [--view AZ,EL] [--method smooth|linear] -o OUT.png`.
//!
//! The picture is drawn on the RS tessellation of every face (`--subdivisions`), placed on the
//! blended surface with the blended operators at its vertices (`--method smooth`), or on the
//! flat faces with the baseline's interpolated vertex estimates (`--method linear`), so that
//! what happens inside the triangles is visible. Glyphs sit at Poisson disk samples.

use anyhow::{Context, Result};
use dg_cli::input::Quantity;
use dg_render::{ColourMapChoice, Glyph, Projection, RenderOptions, UpAxis, View, render};

use super::field::{field_values, fit_field};
use super::geodesic;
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
    mesh_io::write_file(out, |w| {
        rendering
            .image
            .encode_png(&mut *w)
            .map_err(std::io::Error::other)
    })?;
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
    if !args.paths_to.is_empty() && sources.is_none() {
        return Err(usage(
            "--paths-to draws shortest paths to the sources of --quantity geodesic:S (or \
             laplacian:geodesic:S, ...)",
        ));
    }
    let mut inputs = vec![args.mesh.as_path()];
    inputs.extend(args.values.as_deref());
    mesh_io::refuse_same(&args.out, &inputs)?;
    let file = args.mesh.display().to_string();
    let (surface, _input) =
        mesh_io::open_fitted(&args.mesh, args.fit.preset, args.method, globals)?;
    let maps = mesh_io::maps(&surface)?;
    let mesh = surface.mesh();
    let field = if needs_field {
        let values = field_values(
            &surface,
            &file,
            args.values.as_deref(),
            sources.as_ref(),
            globals,
        )?;
        // The notes about welded duplicates; the picture draws on the surface's mesh.
        fit_field(&surface, &values, globals)?;
        Some(maps.values_to_mesh(&values)?.values)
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
    let fitted = Fitted::from_surface(&surface)?;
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
    let mut drawing = picture::draw(&fitted, &spec, globals).with_context(|| file.clone())?;
    if let Some(list) = &sources
        && !args.paths_to.is_empty()
    {
        let sources = geodesic::sources(&surface, std::slice::from_ref(list), &[])
            .with_context(|| file.clone())?;
        let paths = geodesic::paths(&surface, &sources, &args.paths_to, globals)
            .with_context(|| file.clone())?;
        drawing.glyphs.extend(path_glyphs(mesh, &paths));
    }
    draw_png(&drawing, &options(args, title), &args.out, globals).with_context(|| file.clone())
}

/// Shortest paths as segments: each segment of a polyline is a cross with one axis (the
/// renderer's glyphs are the one line primitive a scene takes).
fn path_glyphs(
    mesh: &dg_mesh::TriMesh<f64>,
    paths: &[dg_geodesic::GeodesicPath<f64>],
) -> Vec<Glyph> {
    let mut glyphs = Vec::new();
    for path in paths {
        let x = path.positions(mesh);
        for s in x.windows(2) {
            let mid = (s[0] + s[1]) * 0.5;
            let half = (s[1] - s[0]) * 0.5;
            glyphs.push(Glyph::cross(
                [mid.x, mid.y, mid.z],
                [[half.x, half.y, half.z], [0.0; 3]],
            ));
        }
    }
    glyphs
}
