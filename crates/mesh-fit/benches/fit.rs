//! Criterion benches of the vertex fit: polar coordinates + stencils + pseudo-inverses +
//! geometry quadrics (`fit_mesh`), the fitting matrix `M`, and `M f` throughput, on icospheres
//! of ~10k, ~160k and ~650k vertices (sequential and parallel side by side).

use std::hint::black_box;

use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};
use dg_mesh::generators;
use mesh_fit::{FitOptions, fit_mesh_sequential_with, fit_mesh_with, sparse_mul_vec};

fn bench_fit(c: &mut Criterion) {
    let mut group = c.benchmark_group("fit");
    group.sample_size(10);
    for level in [5u32, 7, 8] {
        let mesh = generators::icosphere::<f64>(level, 1.0).expect("icosphere");
        let n = mesh.n_vertices();
        group.throughput(Throughput::Elements(n as u64));
        for (label, options) in [("", FitOptions::default()), ("paper/", FitOptions::paper())] {
            group.bench_function(format!("{label}icosphere/{n}"), |b| {
                b.iter(|| black_box(fit_mesh_with(&mesh, &options)))
            });
            group.bench_function(format!("{label}icosphere+matrix/{n}"), |b| {
                b.iter(|| {
                    let fit = fit_mesh_with(&mesh, &options);
                    black_box(fit.fitting_matrix())
                })
            });
        }
        if level <= 7 {
            group.bench_function(format!("sequential/icosphere/{n}"), |b| {
                b.iter(|| black_box(fit_mesh_sequential_with(&mesh, &FitOptions::default())))
            });
        }
        let fit = fit_mesh_with(&mesh, &FitOptions::default());
        group.bench_function(format!("laplacian/icosphere/{n}"), |b| {
            b.iter(|| black_box(fit.laplacian_matrix()))
        });
        let m = fit.fitting_matrix();
        let f: Vec<f64> = mesh.positions().iter().map(|p| p.x * p.y + p.z).collect();
        group.throughput(Throughput::Elements(m.nnz() as u64));
        group.bench_function(format!("mul_vec/icosphere/{n}"), |b| {
            b.iter_batched(
                || f.clone(),
                |f| black_box(sparse_mul_vec(&m, &f)),
                BatchSize::LargeInput,
            )
        });
    }
    group.finish();
}

criterion_group!(benches, bench_fit);
criterion_main!(benches);
