//! Criterion benchmarks of mesh-blend: full operator set per point (geometry + one field),
//! sequential and parallel, both methods; sparse assembly and application, with the default
//! jet4 fit (degree-4 patches, 14 × 3-ring rows per corner in the fitting matrix).

use std::hint::black_box;

use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};
use dg_core::{Parallelism, PolynomialField, Vector3};
use dg_mesh::generators::{self, Jitter};
use dg_mesh::{FaceId, SurfacePoint, TriMesh};
use mesh_blend::{FaceCorners, Method, SparseEvaluation, SurfaceEvaluator};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

struct Input {
    mesh: TriMesh<f64>,
    corners: FaceCorners<f64>,
    fit: mesh_fit::MeshFit<f64>,
    field: Vec<PolynomialField<f64>>,
    values: Vec<f64>,
    points: Vec<SurfacePoint<f64>>,
}

fn input(level: u32, n_points: usize) -> Input {
    let mesh = generators::icosphere_with::<f64>(level, 1.0, &Jitter::new(0.25, 1)).unwrap();
    // The default preset (jet4: degree-4 patches on the 3-ring stencil).
    let fit = mesh_fit::fit_mesh(&mesh).unwrap();
    let corners = FaceCorners::from_patches(&mesh, fit.patches(), fit.polar()).unwrap();
    let source = Vector3::new(0.0, 0.6, 0.8);
    let values: Vec<f64> = mesh
        .positions()
        .iter()
        .map(|p| p.cross(&source).norm().atan2(p.dot(&source)))
        .collect();
    let field = fit.fit_field(&values).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let points = (0..n_points)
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
    Input {
        mesh,
        corners,
        fit,
        field,
        values,
        points,
    }
}

fn bench_evaluation(c: &mut Criterion) {
    let input = input(5, 100_000);
    let n = input.points.len();
    let mut group = c.benchmark_group("blend");
    group.sample_size(10);
    group.throughput(Throughput::Elements(n as u64));
    for method in [Method::Smooth, Method::Linear] {
        let eval =
            SurfaceEvaluator::try_new(&input.mesh, &input.corners, input.fit.patches(), method)
                .unwrap();
        let tag = format!("{method:?}").to_lowercase();
        for (exec, name) in [
            (Parallelism::Sequential, "sequential"),
            (Parallelism::Rayon, "parallel"),
        ] {
            let mut out = Vec::new();
            group.bench_function(format!("full/{tag}/{name}/icosphere/{n}"), |b| {
                b.iter(|| {
                    eval.evaluate_batch_into(&input.points, &[&input.field], exec, &mut out)
                        .unwrap();
                    black_box(&out);
                })
            });
        }
        group.bench_function(format!("geometry/{tag}/parallel/icosphere/{n}"), |b| {
            b.iter(|| black_box(eval.geometry_batch(&input.points, Parallelism::Rayon)))
        });
    }
    // The same points in face order (as RS sampling produces them): better cache use.
    let mut sorted = input.points.clone();
    sorted.sort_by_key(|p| p.face);
    let eval = SurfaceEvaluator::try_new(
        &input.mesh,
        &input.corners,
        input.fit.patches(),
        Method::Smooth,
    )
    .unwrap();
    for (exec, name) in [
        (Parallelism::Sequential, "sequential"),
        (Parallelism::Rayon, "parallel"),
    ] {
        let mut out = Vec::new();
        group.bench_function(
            format!("full_face_ordered/smooth/{name}/icosphere/{n}"),
            |b| {
                b.iter(|| {
                    eval.evaluate_batch_into(&sorted, &[&input.field], exec, &mut out)
                        .unwrap();
                    black_box(&out);
                })
            },
        );
    }
    // Per-point frame reuse: one frame, four fields.
    let eval = SurfaceEvaluator::try_new(
        &input.mesh,
        &input.corners,
        input.fit.patches(),
        Method::Smooth,
    )
    .unwrap();
    let frames: Vec<_> = eval
        .frames(&input.points, Parallelism::Sequential)
        .into_iter()
        .map(|f| f.unwrap())
        .collect();
    group.bench_function(
        format!("field_on_frame/smooth/sequential/icosphere/{n}"),
        |b| {
            b.iter(|| {
                for f in &frames {
                    black_box(f.field(&input.field).unwrap());
                }
            })
        },
    );
    group.finish();
}

fn bench_sparse(c: &mut Criterion) {
    let input = input(5, 100_000);
    let n = input.points.len();
    let m = input.fit.fitting_matrix();
    let eval = SurfaceEvaluator::try_new(
        &input.mesh,
        &input.corners,
        input.fit.patches(),
        Method::Smooth,
    )
    .unwrap();
    let mut group = c.benchmark_group("sparse");
    group.sample_size(10);
    group.throughput(Throughput::Elements(n as u64));
    group.bench_function(format!("assemble/smooth/icosphere/{n}"), |b| {
        b.iter(|| {
            black_box(
                SparseEvaluation::assemble(&eval, &input.points, &m, Parallelism::Rayon).unwrap(),
            )
        })
    });
    let sparse = SparseEvaluation::assemble(&eval, &input.points, &m, Parallelism::Rayon).unwrap();
    group.bench_function(format!("apply/smooth/icosphere/{n}"), |b| {
        b.iter_batched(
            || input.values.clone(),
            |v| black_box(sparse.apply(&v).unwrap()),
            BatchSize::LargeInput,
        )
    });
    group.finish();
}

criterion_group!(benches, bench_evaluation, bench_sparse);
criterion_main!(benches);
