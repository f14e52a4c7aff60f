//! End to end: fit, geodesic distance, and blended evaluation of geometry and the distance field
//! at regular samples, on a jittered icosphere.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use dg_core::Parallelism;
use dg_geodesic::{GeodesicSource, exact_geodesic_distance};
use dg_mesh::VertexId;
use dg_mesh::generators::{Jitter, icosphere_with};
use mesh_blend::{FaceCorners, Method, SurfaceEvaluator, regular_samples};

fn pipeline(c: &mut Criterion) {
    let mut group = c.benchmark_group("pipeline");
    group.sample_size(10);
    for level in [5u32, 6] {
        let mesh = icosphere_with::<f64>(level, 1.0, &Jitter::new(0.25, 3)).expect("valid level");
        let n = mesh.n_vertices();
        group.bench_function(format!("fit+geodesic+blend/icosphere/{n}"), |b| {
            b.iter(|| {
                let fit = mesh_fit::fit_mesh(&mesh).expect("valid default options");
                let corners = FaceCorners::from_patches(&mesh, fit.patches(), fit.polar())
                    .expect("regular stars");
                let d = exact_geodesic_distance(&mesh, &[GeodesicSource::Vertex(VertexId(0))])
                    .expect("source");
                let field = fit.fit_field(&d).expect("one value per vertex");
                let eval =
                    SurfaceEvaluator::try_new(&mesh, &corners, fit.patches(), Method::Smooth)
                        .expect("inputs");
                let points = regular_samples(&mesh, 2).expect("k");
                black_box(
                    eval.evaluate_batch(&points, &[&field], Parallelism::Rayon)
                        .expect("fields"),
                )
            })
        });
    }
    group.finish();
}

criterion_group!(pipeline_benches, pipeline);
criterion_main!(pipeline_benches);
