//! Poisson disk sampling linear in the sample count: 100k, 1M and 10M samples on a unit
//! icosphere of 20k faces.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use mesh_blend::{PoissonOptions, PoissonTarget, poisson_disk_samples};
use std::hint::black_box;
use std::time::Duration;

fn bench_poisson(c: &mut Criterion) {
    let mesh = dg_mesh::generators::icosphere::<f64>(5, 1.0).unwrap();
    let mut group = c.benchmark_group("poisson");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(10));
    for n in [100_000usize, 1_000_000, 10_000_000] {
        let options = PoissonOptions {
            target: PoissonTarget::Count(n),
            seed: 1,
            ..Default::default()
        };
        group.bench_function(BenchmarkId::new("icosphere_L5", n), |b| {
            b.iter(|| black_box(poisson_disk_samples(&mesh, &options).unwrap().points.len()))
        });
    }
    group.finish();
}

criterion_group!(benches, bench_poisson);
criterion_main!(benches);
