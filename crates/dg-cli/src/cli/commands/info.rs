//! `dg info MESH [--fit NAME]`: a human-readable summary of the mesh and of its vertex fit, as
//! `key: value` lines.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::io::Write;

use anyhow::{Context, Result};
use dg_mesh::{FaceId, VertexId};

use crate::cli::Globals;
use crate::cli::args::InfoArgs;
use crate::cli::mesh_io;
use crate::cli::progress::Progress;

/// At most this many element ids are listed per warning.
const MAX_LISTED: usize = 10;

fn list<T: std::fmt::Display>(items: impl ExactSizeIterator<Item = T>) -> String {
    let n = items.len();
    let mut s: Vec<String> = items.take(MAX_LISTED).map(|x| x.to_string()).collect();
    if n > MAX_LISTED {
        s.push(format!("… ({} more)", n - MAX_LISTED));
    }
    s.join(", ")
}

/// The fit of `--fit NAME` on the mesh: its preset, failures, fallbacks by reason, capped
/// stencils and boundary vertices (from the per-vertex fit reports).
fn fit_lines(
    w: &mut String,
    mesh: &dg_mesh::TriMesh<f64>,
    args: &InfoArgs,
    globals: Globals,
) -> Result<()> {
    let preset = args.fit.preset;
    let options = preset.options();
    let fit = Progress::spin(globals, "fitting vertex patches", || {
        mesh_fit::fit_mesh_with(mesh, &options)
    })
    .with_context(|| format!("{}: cannot fit ({preset})", args.mesh.display()))?;
    let summary = fit.summary();
    writeln!(w, "fit: {preset}")?;
    writeln!(w, "fit failed vertices: {}", summary.n_failed)?;
    if let Some(first) = fit.failed_vertices().first()
        && let Err(e) = fit.report(*first)
    {
        writeln!(w, "  first: {e}")?;
    }
    writeln!(w, "fit fallbacks: {}", summary.n_fallback)?;
    writeln!(
        w,
        "  small stencil (fewer than {} points): {}",
        options.min_points, summary.n_fallback_small_stencil
    )?;
    writeln!(
        w,
        "  curved stencil (kappa rho above {}): {}",
        options.max_kappa_rho, summary.n_fallback_curved
    )?;
    writeln!(w, "  grown to the 2-ring: {}", summary.n_fallback_grown)?;
    writeln!(w, "fit capped stencils: {}", summary.n_capped)?;
    writeln!(w, "boundary vertices: {}", summary.n_boundary)?;
    Ok(())
}

/// Runs `dg info`: what repair does to the file (the `repair:` section), then the repaired
/// mesh's counts, topology, fit and warnings.
pub fn run(args: &InfoArgs, globals: Globals) -> Result<()> {
    // The repair is listed on standard output, not as notes.
    let quiet = Globals {
        quiet: true,
        ..globals
    };
    let loaded = mesh_io::read_repaired(&args.mesh, quiet)?;
    let mesh = &loaded.repaired.mesh;
    let maps = &loaded.repaired.maps;
    let repair_lines = loaded.repaired.report.lines();
    let topo = mesh.topology();
    let report = mesh.report();
    let mut out = String::new();
    let w = &mut out;
    writeln!(w, "file: {}", args.mesh.display())?;
    writeln!(
        w,
        "format: {:?} ({:?})",
        loaded.report.format, loaded.report.encoding
    )?;
    writeln!(w, "input vertices: {}", maps.n_input_vertices())?;
    writeln!(
        w,
        "input faces: {} ({} triangles)",
        maps.n_input_polygons(),
        maps.n_input_triangles()
    )?;
    if repair_lines.is_empty() {
        writeln!(w, "repair: none")?;
    } else {
        writeln!(w, "repair: {}", repair_lines.len())?;
        for line in &repair_lines {
            writeln!(w, "  {line}")?;
        }
    }
    writeln!(w, "vertices: {}", mesh.n_vertices())?;
    writeln!(w, "faces: {}", mesh.n_faces())?;
    writeln!(w, "edges: {}", topo.n_edges())?;
    writeln!(w, "boundary edges: {}", topo.n_boundary_edges())?;
    let (lo, hi) = mesh.bounding_box();
    writeln!(w, "bbox min: {} {} {}", lo.x, lo.y, lo.z)?;
    writeln!(w, "bbox max: {} {} {}", hi.x, hi.y, hi.z)?;
    let size = hi - lo;
    writeln!(w, "bbox size: {} {} {}", size.x, size.y, size.z)?;
    writeln!(w, "components: {}", topo.n_components())?;
    let loops = topo.boundary_loops();
    let lengths: Vec<usize> = loops.iter().map(Vec::len).collect();
    if loops.is_empty() {
        writeln!(w, "boundary loops: 0")?;
    } else {
        writeln!(
            w,
            "boundary loops: {} (vertices: {})",
            loops.len(),
            list(lengths.iter())
        )?;
    }
    writeln!(w, "euler characteristic: {}", topo.euler_characteristic())?;
    match topo.genus() {
        Some(g) => writeln!(w, "genus: {g}")?,
        None => writeln!(w, "genus: undefined (not one connected surface)")?,
    }
    writeln!(w, "area: {}", mesh.area())?;
    writeln!(w, "mean edge length: {}", mesh.mean_edge_length())?;
    writeln!(w, "smallest angle (degrees): {}", report.min_angle_degrees)?;
    fit_lines(w, mesh, args, globals)?;
    let mut histogram: BTreeMap<usize, usize> = BTreeMap::new();
    for v in 0..mesh.n_vertices() {
        *histogram
            .entry(topo.vertex_fan(VertexId(v as u32)).len())
            .or_default() += 1;
    }
    writeln!(w, "valence histogram:")?;
    for (valence, count) in &histogram {
        writeln!(w, "  {valence}: {count}")?;
    }
    let mut warnings = Vec::new();
    let faces = |ids: &[FaceId]| list(ids.iter().map(|f| f.0));
    if !report.zero_area_faces.is_empty() {
        warnings.push(format!(
            "{} zero-area faces: {}",
            report.zero_area_faces.len(),
            faces(&report.zero_area_faces)
        ));
    }
    if !report.near_degenerate_faces.is_empty() {
        warnings.push(format!(
            "{} near-degenerate faces (smallest angle below {}°): {}",
            report.near_degenerate_faces.len(),
            dg_mesh::NEAR_DEGENERATE_ANGLE_DEGREES,
            faces(&report.near_degenerate_faces)
        ));
    }
    if !report.isolated_vertices.is_empty() {
        warnings.push(format!(
            "{} isolated vertices: {}",
            report.isolated_vertices.len(),
            list(report.isolated_vertices.iter().map(|v| v.0))
        ));
    }
    if !report.duplicate_faces.is_empty() {
        warnings.push(format!(
            "{} duplicate face pairs: {}",
            report.duplicate_faces.len(),
            list(
                report
                    .duplicate_faces
                    .iter()
                    .map(|[a, b]| format!("{}/{}", a.0, b.0))
            )
        ));
    }
    let load = &loaded.report;
    if load.vertices_welded > 0 {
        warnings.push(format!("{} STL corners were welded", load.vertices_welded));
    }
    if load.ignored_lines > 0 {
        warnings.push(format!("{} lines were ignored", load.ignored_lines));
    }
    for p in &load.ignored_properties {
        warnings.push(format!("PLY property {p} was ignored"));
    }
    for e in &load.ignored_elements {
        warnings.push(format!("PLY element {e} was ignored"));
    }
    if warnings.is_empty() {
        writeln!(w, "warnings: none")?;
    } else {
        writeln!(w, "warnings: {}", warnings.len())?;
        for warning in &warnings {
            writeln!(w, "  {warning}")?;
        }
    }
    let stdout = std::io::stdout();
    let mut lock = stdout.lock();
    lock.write_all(out.as_bytes()).context("standard output")?;
    lock.flush().context("standard output")?;
    Ok(())
}
