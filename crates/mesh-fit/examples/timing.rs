//! Times the stages of the fit on an icosphere (release build): polar coordinates, the fit
//! on precomputed polar coordinates, and the fitting matrix.
//!
//! Run: `cargo run --release -p mesh-fit --example timing [LEVEL]` (default 8, 655 362 vertices).

use std::time::Instant;

use dg_mesh::generators;
use dg_mesh::polar::PolarCoordinates;
use mesh_fit::{FitOptions, fit_mesh_with_polar};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let level = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(8);
    let mesh = generators::icosphere::<f64>(level, 1.0)?;
    println!(
        "icosphere level {level}: {} vertices, {} threads",
        mesh.n_vertices(),
        rayon::current_num_threads()
    );
    for (label, options) in [
        ("default (2-ring, Gaussian)", FitOptions::default()),
        ("paper (1-ring)", FitOptions::paper()),
    ] {
        for _ in 0..2 {
            let t = Instant::now();
            let polar = PolarCoordinates::compute(&mesh);
            let t_polar = t.elapsed();
            let t = Instant::now();
            let fit = fit_mesh_with_polar(&mesh, polar, &options);
            let t_fit = t.elapsed();
            let t = Instant::now();
            let m = fit.fitting_matrix();
            let t_m = t.elapsed();
            println!(
                "  {label}: polar {:.0} ms, fit {:.0} ms, matrix {:.0} ms ({} nnz), total {:.0} ms",
                t_polar.as_secs_f64() * 1e3,
                t_fit.as_secs_f64() * 1e3,
                t_m.as_secs_f64() * 1e3,
                m.nnz(),
                (t_polar + t_fit + t_m).as_secs_f64() * 1e3
            );
        }
    }
    Ok(())
}
