//! Exact geodesic distance benchmarks: single source to every vertex.
//!
//! - `geodesic/bunny_70k/70680` on the Stanford bunny of the test data (source: vertex 4870,
//!   the top of the head), and `geodesic/bunny_280k/282720`, the same mesh Loop-subdivided
//!   once (`dg_mesh::generators::loop_subdivide`, which keeps the vertex ids);
//! - `geodesic/strip_1x10000/20000`, the flat 1 × 10000 strip (source: a corner), where
//!   precision far from the source used to blow the window count up;
//! - with `DG_BENCH_LARGE=1`, `geodesic/bunny_1m/1130880` (Loop-subdivided twice) and the
//!   icosphere of level 7 (327,680 faces): seconds per solve.
//!
//! `geodesic/...` spreads each propagation over the rayon pool (the default),
//! `geodesic_one_thread/...` runs it on the calling thread (the same result bit for bit).
//! Solver construction (`geodesic_build/...`) and solves keeping the windows for paths
//! (`geodesic_keep/...`, bunny_70k only) are timed separately. For windows per face and
//! ns per window, and the side-by-side comparison with pygeodesic, see
//! `examples/geodesic_timing.rs` and `scripts/geodesic_side_by_side.py`.

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use dg_core::Parallelism;
use dg_geodesic::{GeodesicOptions, GeodesicSolver, GeodesicSource};
use dg_mesh::{TriMesh, VertexId};

fn bench_mesh(c: &mut Criterion, name: &str, mesh: &TriMesh<f64>, source: u32, keep: bool) {
    let id = format!("{name}/{}", mesh.n_faces());
    let mut build = c.benchmark_group("geodesic_build");
    build.sample_size(10);
    build.bench_function(&id, |b| {
        b.iter(|| black_box(GeodesicSolver::new(black_box(mesh))))
    });
    build.finish();
    let solver = GeodesicSolver::new(mesh);
    let sources = [GeodesicSource::Vertex(VertexId(source))];
    for (group_name, parallelism) in [
        ("geodesic", Parallelism::Rayon),
        ("geodesic_one_thread", Parallelism::Sequential),
    ] {
        let options = GeodesicOptions::default().with_parallelism(parallelism);
        let mut group = c.benchmark_group(group_name);
        group.sample_size(10);
        group.warm_up_time(Duration::from_millis(100));
        group.measurement_time(Duration::from_secs(1));
        group.bench_function(&id, |b| {
            b.iter(|| {
                black_box(
                    solver
                        .distances_with(black_box(&sources), &options)
                        .expect("solve"),
                )
            })
        });
        group.finish();
    }
    if keep {
        let options = GeodesicOptions::default().with_keep_windows(true);
        let mut group = c.benchmark_group("geodesic_keep");
        group.sample_size(10);
        group.bench_function(&id, |b| {
            b.iter(|| black_box(solver.solve(black_box(&sources), &options).expect("solve")))
        });
        group.finish();
    }
}

fn geodesic(c: &mut Criterion) {
    let bunny = dg_mesh::io::read_mesh::<f64>(dg_testdata::path("meshes/bunny_70k.obj"))
        .expect("bunny_70k reads")
        .mesh;
    bench_mesh(c, "bunny_70k", &bunny, 4870, true);
    let strip = dg_mesh::generators::planar_grid::<f64>(10001, 2, 10000.0, 1.0).expect("strip");
    bench_mesh(c, "strip_1x10000", &strip, 0, false);
    let bunny_280k = dg_mesh::generators::loop_subdivide(&bunny).expect("subdivide");
    bench_mesh(c, "bunny_280k", &bunny_280k, 4870, false);
    if std::env::var_os("DG_BENCH_LARGE").is_none() {
        println!(
            "skipping geodesic/bunny_1m and geodesic/icosphere (seconds per solve): set \
             DG_BENCH_LARGE=1 to run them"
        );
        return;
    }
    let bunny_1m = dg_mesh::generators::loop_subdivide(&bunny_280k).expect("subdivide");
    bench_mesh(c, "bunny_1m", &bunny_1m, 4870, false);
    let sphere = dg_mesh::generators::icosphere::<f64>(7, 1.0).expect("icosphere");
    bench_mesh(c, "icosphere", &sphere, 0, false);
}

criterion_group!(benches, geodesic);
criterion_main!(benches);
