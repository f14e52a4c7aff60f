//! `dg render MESH (--quantity NAME | --values FILE) [--isolines N] [--glyphs metric|gradient]
//! [--view AZ,EL] -o OUT.png`.

use anyhow::{Context, Result};
use dg_cli::input::Quantity;
use dg_cli::render::{
    ColourMapChoice, Projection, RenderOptions, Scene, UpAxis, Values, View, render,
};

use super::geodesic;
use super::not_yet;
use crate::cli::Globals;
use crate::cli::args::{ColourMapArg, RenderArgs, Up, VertexList};
use crate::cli::mesh_io;
use crate::cli::progress::Progress;

/// Runs `dg render`.
pub fn run(args: &RenderArgs, globals: Globals) -> Result<()> {
    if let Some(kind) = args.glyphs {
        let what = match kind {
            crate::cli::args::GlyphKind::Metric => "render --glyphs metric",
            crate::cli::args::GlyphKind::Gradient => "render --glyphs gradient",
        };
        return not_yet(what);
    }
    if let Some(q) = &args.quantity
        && !matches!(q, Quantity::Geodesic(_))
    {
        return not_yet(&format!("render --quantity {}", q.name()));
    }
    let loaded = mesh_io::read(&args.mesh, globals)?;
    let mesh = &loaded.mesh;
    let file = args.mesh.display().to_string();
    let (values, title) = match (&args.quantity, &args.values) {
        (Some(Quantity::Geodesic(list)), _) => {
            let sources = geodesic::sources(mesh, &[VertexList(list.clone())], &[])
                .with_context(|| file.clone())?;
            let d = geodesic::distances(mesh, &sources, globals).with_context(|| file.clone())?;
            (d, Quantity::Geodesic(list.clone()).name())
        }
        (_, Some(path)) => {
            let v = mesh_io::read_values(path, mesh.n_vertices())?;
            let title = path
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default();
            (v, title)
        }
        // clap requires one of the two, and other quantities returned above.
        _ => return not_yet("render of this quantity"),
    };
    let positions = mesh_io::positions_f64(mesh);
    let scene = Scene {
        positions: &positions,
        triangles: mesh.faces(),
        values: Values::PerVertex(&values),
        glyphs: &[],
    };
    let options = RenderOptions {
        width: args.size.0,
        height: args.size.1,
        view: View {
            azimuth_deg: args.view.0,
            elevation_deg: args.view.1,
            up: match args.up {
                Up::X => UpAxis::X,
                Up::Y => UpAxis::Y,
                Up::Z => UpAxis::Z,
            },
        },
        projection: Projection::default(),
        colour_map: match args.colour_map {
            ColourMapArg::Auto => ColourMapChoice::Auto,
            ColourMapArg::Sequential => ColourMapChoice::Sequential,
            ColourMapArg::Diverging => ColourMapChoice::Diverging,
        },
        range: args.range,
        isolines: usize::from(args.isolines),
        shading: true,
        colour_bar: true,
        title,
    };
    let rendering = Progress::spin(globals, "rendering", || render(&scene, &options))
        .with_context(|| file.clone())?;
    if rendering.report.non_finite_values > 0 && !globals.quiet {
        eprintln!(
            "dg: note: {} vertices have no finite value (drawn grey)",
            rendering.report.non_finite_values
        );
    }
    rendering.image.write_png(&args.out)?;
    Ok(())
}
