//! One propagation spread over threads equals the propagation on the calling thread, bit for
//! bit, for any number of threads (the rounds merge their work in a fixed order).

use crate::common::*;
use dg_core::{Parallelism, Real, lit};
use dg_geodesic::{GeodesicField, GeodesicOptions, GeodesicSolver, GeodesicSource};
use dg_mesh::generators::{Jitter, torus_with};
use dg_mesh::{FaceId, SurfacePoint, TriMesh, VertexId};

fn solve_in_pool<T: Real>(
    solver: &GeodesicSolver<T>,
    sources: &[GeodesicSource<T>],
    parallelism: Parallelism,
    threads: usize,
) -> GeodesicField<T> {
    let options = GeodesicOptions::default()
        .with_keep_windows(true)
        .with_parallelism(parallelism);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("thread pool");
    pool.install(|| solver.solve(sources, &options).expect("solve"))
}

fn bits<T: Real>(x: &[T]) -> Vec<u64> {
    x.iter().map(|v| dg_core::to_f64(*v).to_bits()).collect()
}

fn check_bitwise<T: Real>(mesh: &TriMesh<T>, sources: &[GeodesicSource<T>], what: &str) {
    let solver = GeodesicSolver::new(mesh);
    let reference = solve_in_pool(&solver, sources, Parallelism::Sequential, 1);
    let points: Vec<SurfacePoint<T>> = (0..mesh.n_faces())
        .step_by(97)
        .map(|f| SurfacePoint {
            face: FaceId(f as u32),
            bary: [lit(0.2), lit(0.3), lit(0.5)],
        })
        .collect();
    let inside = |field: &GeodesicField<T>| -> Vec<T> {
        points
            .iter()
            .map(|p| field.distance_at(p).expect("point"))
            .collect()
    };
    let expected = inside(&reference);
    assert!(
        reference.distances().iter().all(|d| d.is_finite()),
        "{what}"
    );
    for threads in [1, 2, 3] {
        let field = solve_in_pool(&solver, sources, Parallelism::Rayon, threads);
        assert_eq!(
            bits(field.distances()),
            bits(reference.distances()),
            "{what}: vertex distances with {threads} threads"
        );
        assert_eq!(
            field.stats(),
            reference.stats(),
            "{what}: {threads} threads"
        );
        assert_eq!(
            bits(&inside(&field)),
            bits(&expected),
            "{what}: distances inside faces with {threads} threads"
        );
    }
}

#[test]
fn one_propagation_is_bitwise_the_same_on_any_number_of_threads() {
    // The benchmark mesh, from two sources, one of them inside a face.
    let (p, f) = read_test_mesh("bunny_70k");
    let bunny = mesh_as::<f64>(&p, &f);
    let sources = [
        GeodesicSource::Vertex(VertexId(10)),
        GeodesicSource::Point(SurfacePoint {
            face: FaceId(20_000),
            bary: [0.1, 0.6, 0.3],
        }),
    ];
    check_bitwise(&bunny, &sources, "bunny_70k");
    let torus = torus_with::<f32>(1.0, 0.4, 120, 48, &Jitter::new(0.2, 5)).expect("torus");
    check_bitwise(&torus, &[GeodesicSource::Vertex(VertexId(7))], "f32 torus");
}
