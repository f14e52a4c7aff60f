//! Solves a Poisson problem `Δu = b` on the unit sphere with the fitted (non-symmetric)
//! Laplacian and faer's sparse LU, and compares with the closed-form solution.
//!
//! `b = −l(l+1) Y` for a degree-`l` spherical harmonic `Y` has the mean-zero solution `u = Y`.
//! On a closed surface the constants are in the kernel of `Δ`, so the system is bordered
//! with the constraint `Σ a_i u_i = 0` (see `mesh_fit::solve_poisson`).
//!
//! Run: `cargo run --release -p mesh-fit --example poisson`.

use dg_core::{AmbientField, Polynomial3};
use dg_mesh::generators;
use mesh_fit::{fit_mesh, solve_poisson};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let l = 3;
    let (y, _) = Polynomial3::<f64>::harmonic_re_im(l);
    println!(
        "Poisson problem Δu = −{}·Y on the unit icosphere, Y = Re (x + iy)^{l}",
        l * (l + 1)
    );
    let mut previous: Option<(f64, f64)> = None;
    for level in 2..=6 {
        let mesh = generators::icosphere::<f64>(level, 1.0)?;
        let start = std::time::Instant::now();
        let fit = fit_mesh(&mesh)?;
        let lap = fit.laplacian_matrix().matrix;
        let fitted = start.elapsed();
        let exact: Vec<f64> = mesh.positions().iter().map(|p| y.value(p)).collect();
        let b: Vec<f64> = exact.iter().map(|v| -f64::from(l * (l + 1)) * v).collect();
        let start = std::time::Instant::now();
        let (u, lambda) = solve_poisson(&lap, &b, &vec![1.0; mesh.n_vertices()])?;
        let solved = start.elapsed();
        let mean = exact.iter().sum::<f64>() / exact.len() as f64;
        let err = u
            .iter()
            .zip(&exact)
            .fold(0.0f64, |m, (u, e)| m.max((u - (e - mean)).abs()));
        let h = mesh.mean_edge_length();
        let order = previous.map(|(h0, e0)| (e0 / err).ln() / (h0 / h).ln());
        println!(
            "  {:>6} vertices: max |u − Y| = {err:.3e}, λ = {lambda:.1e}, order {}, fit {:.1} ms, solve {:.1} ms",
            mesh.n_vertices(),
            order.map_or("-".to_owned(), |o| format!("{o:.2}")),
            fitted.as_secs_f64() * 1e3,
            solved.as_secs_f64() * 1e3
        );
        previous = Some((h, err));
    }
    Ok(())
}
