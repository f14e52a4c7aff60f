//! Times the sparse assembly (`SparseEvaluation::assemble`) per point for every preset, on one
//! thread and on the pool, on a jittered icosphere of level 5 with 100 000 random points.
//!
//! Run: `cargo run --release -p mesh-blend --example sparse_timing`.

use std::time::Instant;

use dg_core::Parallelism;
use dg_mesh::generators::{self, Jitter};
use dg_mesh::{FaceId, SurfacePoint};
use mesh_blend::{FaceCorners, Method, SparseEvaluation, SurfaceEvaluator};
use mesh_fit::{FitPreset, fit_mesh_with};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mesh = generators::icosphere_with::<f64>(5, 1.0, &Jitter::new(0.25, 1))?;
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let n = 100_000;
    let mut points: Vec<SurfacePoint<f64>> = (0..n)
        .map(|_| {
            let (mut a, mut b): (f64, f64) = (rng.r#gen(), rng.r#gen());
            if a + b > 1.0 {
                (a, b) = (1.0 - a, 1.0 - b);
            }
            SurfacePoint {
                face: FaceId(rng.gen_range(0..mesh.n_faces() as u32)),
                bary: [1.0 - a - b, a, b],
            }
        })
        .collect();
    points.sort_by_key(|p| p.face);
    for preset in FitPreset::ALL {
        let fit = fit_mesh_with(&mesh, &preset.options())?;
        let corners = FaceCorners::from_patches(&mesh, fit.patches(), fit.polar())?;
        let m = fit.fitting_matrix();
        let eval = SurfaceEvaluator::try_new(&mesh, &corners, fit.patches(), Method::Smooth)?;
        for parallelism in [Parallelism::Sequential, Parallelism::Rayon] {
            let t = Instant::now();
            let s = SparseEvaluation::assemble(&eval, &points, &m, parallelism)?;
            let dt = t.elapsed().as_secs_f64();
            println!(
                "{preset:8} {parallelism:?}: {:.2} µs per point ({} nnz per value row, {} failures)",
                dt * 1e6 / n as f64,
                s.value.nnz() / n,
                s.failures.len()
            );
        }
    }
    Ok(())
}
