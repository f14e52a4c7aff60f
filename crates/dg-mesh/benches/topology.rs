//! Topology construction and polar coordinates on icospheres of 327k and 1.3M faces,
//! parallel (rayon default pool) and sequential (one-thread pool / sequential path); topology
//! construction of a bipyramid whose two apexes have valence 300k (the high-valence case,
//! `O(d log d)` per vertex).

use criterion::{BatchSize, BenchmarkId, Criterion, criterion_group, criterion_main};
use dg_core::Parallelism;
use dg_mesh::TriMesh;
use dg_mesh::generators::{self, Jitter};
use dg_mesh::polar::{PolarCoordinates, PolarOptions};
use std::hint::black_box;
use std::time::Duration;

fn meshes() -> Vec<TriMesh<f64>> {
    [7u32, 8]
        .iter()
        .map(|&level| generators::icosphere_with::<f64>(level, 1.0, &Jitter::new(0.3, 1)).unwrap())
        .collect()
}

fn bench_topology(c: &mut Criterion) {
    let meshes = meshes();
    let single = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let mut group = c.benchmark_group("topology");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(8));
    for mesh in &meshes {
        let n = mesh.n_faces();
        let input = || (mesh.positions().to_vec(), mesh.faces().to_vec());
        group.bench_function(BenchmarkId::new("icosphere/parallel", n), |b| {
            b.iter_batched(
                input,
                |(p, f)| black_box(TriMesh::try_new(p, f).unwrap()),
                BatchSize::LargeInput,
            )
        });
        group.bench_function(BenchmarkId::new("icosphere/sequential", n), |b| {
            b.iter_batched(
                input,
                |(p, f)| single.install(|| black_box(TriMesh::try_new(p, f).unwrap())),
                BatchSize::LargeInput,
            )
        });
    }
    let bipyramid = generators::bipyramid::<f64>(300_000, 0.5).unwrap();
    let input = || (bipyramid.positions().to_vec(), bipyramid.faces().to_vec());
    group.bench_function(BenchmarkId::new("bipyramid/parallel", 300_000), |b| {
        b.iter_batched(
            input,
            |(p, f)| black_box(TriMesh::try_new(p, f).unwrap()),
            BatchSize::LargeInput,
        )
    });
    group.finish();
}

fn bench_polar(c: &mut Criterion) {
    let meshes = meshes();
    let mut group = c.benchmark_group("polar");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(8));
    for mesh in &meshes {
        let n = mesh.n_faces();
        for (label, two_ring, parallelism) in [
            ("one_ring/parallel", false, Parallelism::Rayon),
            ("one_ring/sequential", false, Parallelism::Sequential),
            ("two_ring/parallel", true, Parallelism::Rayon),
            ("two_ring/sequential", true, Parallelism::Sequential),
        ] {
            let options = PolarOptions::default()
                .with_two_ring(two_ring)
                .with_parallelism(parallelism);
            group.bench_function(BenchmarkId::new(format!("icosphere/{label}"), n), |b| {
                b.iter(|| black_box(PolarCoordinates::compute_with(mesh, &options)))
            });
        }
    }
    group.finish();
}

criterion_group!(benches, bench_topology, bench_polar);
criterion_main!(benches);
