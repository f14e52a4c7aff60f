//! Criterion benches of the vertex fit per preset (`fit/<preset>/icosphere/N`, sequential and
//! parallel side by side), the fitting matrix, `M f` throughput, and the valence-4000
//! bipyramid (polar charts + fit: the high-valence stress case).

use std::hint::black_box;

use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};
use dg_core::Parallelism;
use dg_mesh::generators;
use mesh_fit::{FitPreset, fit_mesh_with, sparse_mul_vec};

fn bench_fit(c: &mut Criterion) {
    let mut group = c.benchmark_group("fit");
    group.sample_size(10);
    for level in [5u32, 7] {
        let mesh = generators::icosphere::<f64>(level, 1.0).expect("icosphere");
        let n = mesh.n_vertices();
        group.throughput(Throughput::Elements(n as u64));
        for preset in FitPreset::ALL {
            let options = preset.options();
            group.bench_function(format!("{preset}/icosphere/{n}"), |b| {
                b.iter(|| black_box(fit_mesh_with(&mesh, &options).expect("valid options")))
            });
            if level == 5 {
                let sequential = options.with_parallelism(Parallelism::Sequential);
                group.bench_function(format!("{preset}/sequential/icosphere/{n}"), |b| {
                    b.iter(|| black_box(fit_mesh_with(&mesh, &sequential).expect("valid options")))
                });
            }
            let fit = fit_mesh_with(&mesh, &options).expect("valid options");
            group.bench_function(format!("{preset}/matrix/icosphere/{n}"), |b| {
                b.iter(|| black_box(fit.fitting_matrix()))
            });
            if level == 5 {
                let m = fit.fitting_matrix();
                let f: Vec<f64> = mesh.positions().iter().map(|p| p.x * p.y + p.z).collect();
                group.bench_function(format!("{preset}/mul_vec/icosphere/{n}"), |b| {
                    b.iter_batched(
                        || f.clone(),
                        |f| black_box(sparse_mul_vec(&m, &f)),
                        BatchSize::LargeInput,
                    )
                });
            }
        }
    }
    let fan = generators::bipyramid::<f64>(4000, 0.5).expect("bipyramid");
    for preset in FitPreset::ALL {
        let options = preset.options();
        group.bench_function(format!("{preset}/bipyramid/4000"), |b| {
            b.iter(|| black_box(fit_mesh_with(&fan, &options).expect("valid options")))
        });
    }
    group.finish();
}

criterion_group!(benches, bench_fit);
criterion_main!(benches);
