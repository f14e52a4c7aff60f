//! Exact geodesic distance benchmarks: single source to every vertex.
//!
//! `geodesic/icosphere/<V>` on generated unit icospheres (levels 7 and 8: 163842 and 655362
//! vertices; level 8 takes minutes per solve and only runs with `DG_BENCH_LARGE=1`) and `geodesic/bunny_70k/35342` on the
//! Stanford bunny of the test data (source: vertex 4870, the top of the head). Solver construction (`geodesic_build/...`) is timed separately.

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use dg_geodesic::{GeodesicSolver, GeodesicSource};
use dg_mesh::{TriMesh, VertexId};

fn bench_mesh(c: &mut Criterion, name: &str, mesh: &TriMesh<f64>, source: u32, samples: usize) {
    let id = format!("{name}/{}", mesh.n_vertices());
    let mut build = c.benchmark_group("geodesic_build");
    build.sample_size(10);
    build.bench_function(&id, |b| {
        b.iter(|| black_box(GeodesicSolver::new(black_box(mesh))))
    });
    build.finish();
    let solver = GeodesicSolver::new(mesh);
    let sources = [GeodesicSource::Vertex(VertexId(source))];
    let mut group = c.benchmark_group("geodesic");
    group.sample_size(samples);
    group.warm_up_time(Duration::from_millis(100));
    group.measurement_time(Duration::from_secs(1));
    group.bench_function(&id, |b| {
        b.iter(|| black_box(solver.distances(black_box(&sources)).expect("solve")))
    });
    group.finish();
}

fn geodesic(c: &mut Criterion) {
    let bunny = dg_mesh::io::read_mesh::<f64>(dg_testdata::path("meshes/bunny_70k.obj"))
        .expect("bunny_70k reads")
        .mesh;
    bench_mesh(c, "bunny_70k", &bunny, 4870, 10);
    let large = std::env::var_os("DG_BENCH_LARGE").is_some();
    for level in [7, 8] {
        if level == 8 && !large {
            println!(
                "skipping geodesic/icosphere/655362 (about 250 M windows, minutes per solve): \
                 set DG_BENCH_LARGE=1 to run it"
            );
            continue;
        }
        let mesh = dg_mesh::generators::icosphere::<f64>(level, 1.0).expect("icosphere");
        bench_mesh(c, "icosphere", &mesh, 0, 10);
    }
}

criterion_group!(benches, geodesic);
criterion_main!(benches);
