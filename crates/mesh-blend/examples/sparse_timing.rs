//! Times the sparse assembly (`SparseEvaluation::assemble`) per point for every preset, on one
//! thread and on the pool, on a jittered icosphere of level 5 with 100 000 random points.
//!
//! Besides wall time it prints the CPU time (from `/proc`, Linux only; `-` elsewhere): on a
//! loaded machine the wall time of one thread is mostly waiting, its CPU time is not. The
//! best of three assemblies is kept. `cargo run --release -p mesh-blend --example
//! sparse_timing -- jet4` times one preset.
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
    let only: Option<FitPreset> = std::env::args().nth(1).map(|a| a.parse()).transpose()?;
    for preset in FitPreset::ALL {
        if only.is_some_and(|p| p != preset) {
            continue;
        }
        let fit = fit_mesh_with(&mesh, &preset.options())?;
        let corners = FaceCorners::from_patches(&mesh, fit.patches(), fit.polar())?;
        let m = fit.fitting_matrix();
        let eval = SurfaceEvaluator::try_new(&mesh, &corners, fit.patches(), Method::Smooth)?;
        for parallelism in [Parallelism::Sequential, Parallelism::Rayon] {
            let (mut wall, mut cpu) = (f64::INFINITY, f64::INFINITY);
            let mut s = None;
            for _ in 0..3 {
                drop(s.take());
                let (t, c) = (Instant::now(), cpu_seconds(parallelism));
                s = Some(SparseEvaluation::assemble(&eval, &points, &m, parallelism)?);
                wall = wall.min(t.elapsed().as_secs_f64());
                if let (Some(c0), Some(c1)) = (c, cpu_seconds(parallelism)) {
                    cpu = cpu.min(c1 - c0);
                }
            }
            let s = s.ok_or("no run")?;
            let per = |x: f64| {
                if x.is_finite() {
                    format!("{:.2}", x * 1e6 / n as f64)
                } else {
                    "-".to_string()
                }
            };
            println!(
                "{preset:8} {parallelism:?}: {} µs wall, {} µs CPU per point ({} nnz per value row, {} failures)",
                per(wall),
                per(cpu),
                s.value.nnz() / n,
                s.failures.len()
            );
        }
    }
    Ok(())
}

/// CPU time so far: of this thread (sequential) or of the process (the pool), from `/proc`.
fn cpu_seconds(parallelism: Parallelism) -> Option<f64> {
    match parallelism {
        // First field of schedstat: nanoseconds on a CPU.
        Parallelism::Sequential => std::fs::read_to_string("/proc/thread-self/schedstat")
            .ok()?
            .split_whitespace()
            .next()?
            .parse::<f64>()
            .ok()
            .map(|ns| ns * 1e-9),
        // utime + stime, fields 14 and 15, in clock ticks (100 per second on Linux).
        Parallelism::Rayon => {
            let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
            let after = stat.rsplit_once(')')?.1;
            let f: Vec<&str> = after.split_whitespace().collect();
            let ticks = f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?;
            Some(ticks / 100.0)
        }
    }
}
