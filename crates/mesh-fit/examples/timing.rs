//! Times the stages of every preset (release build): the fit (stencils, scales, patches), the
//! vertex curvatures, one field fit and the fitting matrix, on an icosphere and on the
//! valence-N bipyramid (two vertices of valence N).
//!
//! Run: `cargo run --release -p mesh-fit --example timing [LEVEL] [VALENCE]` (defaults 7 and
//! 4000).

use std::time::Instant;

use dg_mesh::{TriMesh, generators};
use mesh_fit::{FitPreset, fit_mesh_with};

fn time_presets(label: &str, mesh: &TriMesh<f64>) -> Result<(), Box<dyn std::error::Error>> {
    println!(
        "{label}: {} vertices, {} threads",
        mesh.n_vertices(),
        rayon::current_num_threads()
    );
    let z: Vec<f64> = mesh.positions().iter().map(|p| p.z).collect();
    for preset in FitPreset::ALL {
        let t = Instant::now();
        let fit = fit_mesh_with(mesh, &preset.options())?;
        let t_fit = t.elapsed();
        let t = Instant::now();
        let c = fit.vertex_curvatures();
        let t_curv = t.elapsed();
        let t = Instant::now();
        let f = fit.fit_field(&z)?;
        let t_field = t.elapsed();
        let t = Instant::now();
        let m = fit.fitting_matrix();
        let t_m = t.elapsed();
        println!(
            "  {:8} fit {:7.1} ms, curvature {:6.1} ms, field {:7.1} ms, matrix {:7.1} ms ({} nnz; {} failed, {} fields)",
            preset.name(),
            t_fit.as_secs_f64() * 1e3,
            t_curv.as_secs_f64() * 1e3,
            t_field.as_secs_f64() * 1e3,
            t_m.as_secs_f64() * 1e3,
            m.nnz(),
            c.failed.len(),
            f.len()
        );
    }
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let level = args.next().and_then(|s| s.parse().ok()).unwrap_or(7);
    let valence = args.next().and_then(|s| s.parse().ok()).unwrap_or(4000);
    time_presets(
        &format!("icosphere level {level}"),
        &generators::icosphere::<f64>(level, 1.0)?,
    )?;
    time_presets(
        &format!("bipyramid of valence {valence}"),
        &generators::bipyramid::<f64>(valence, 0.5)?,
    )?;
    Ok(())
}
