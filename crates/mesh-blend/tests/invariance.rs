//! Invariance: cyclic relabelling of face corners (catches a corner-dependent sign of θ),
//! rigid motions (scalars unchanged, vectors rotated) and uniform scaling (curvatures scale by
//! 1/λ, gradients by 1/λ, Laplacians by 1/λ²).

use crate::real_tests;
use crate::support::{Setup, random_points, tol, v64};
use dg_core::{AmbientField, Matrix3, Polynomial3, Real, Vector3, lit, to_f64};
use dg_mesh::generators::{self, Jitter};
use dg_mesh::{SurfacePoint, TriMesh};
use mesh_blend::{Method, PointEvaluation};

fn test_mesh<T: Real>() -> TriMesh<T> {
    generators::torus_with::<T>(lit(1.0), lit(0.45), 18, 9, &Jitter::new(0.3, 23)).unwrap()
}

fn field_values<T: Real>(mesh: &TriMesh<T>) -> Vec<T> {
    let (re, _) = Polynomial3::<T>::harmonic_re_im(2);
    let z = Polynomial3::<T>::harmonic_with_z(2);
    mesh.positions()
        .iter()
        .map(|p| re.value(p) + z.value(p))
        .collect()
}

fn evaluate_all<T: Real>(
    setup: &Setup<T>,
    values: &[T],
    points: &[SurfacePoint<T>],
    method: Method,
) -> Vec<PointEvaluation<T>> {
    let field = setup.fit.fit_field(values).unwrap();
    let eval = setup.evaluator(method);
    eval.evaluate_batch(points, &[&field], dg_core::Parallelism::Rayon)
        .unwrap()
        .into_iter()
        .map(|r| r.unwrap())
        .collect()
}

/// Compares two evaluations: scalars scaled by `scale^power`, vectors mapped by `rot` and
/// scaled.
fn assert_equivalent<T: Real>(
    a: &PointEvaluation<T>,
    b: &PointEvaluation<T>,
    rot: &Matrix3<f64>,
    lambda: f64,
    what: &str,
) {
    let t = tol::roundoff::<T>();
    let close = |x: f64, y: f64, name: &str| {
        assert!(tol::close(x, y, t), "{what}: {name} {x} vs {y}");
    };
    let vclose = |x: Vector3<f64>, y: Vector3<f64>, name: &str| {
        assert!(
            (x - y).norm() <= t * x.norm().max(1.0),
            "{what}: {name} {x:?} vs {y:?}"
        );
    };
    let (ga, gb) = (&a.geometry, &b.geometry);
    vclose(rot * v64(&ga.normal), v64(&gb.normal), "normal");
    close(
        to_f64(ga.curvature.gaussian) / (lambda * lambda),
        to_f64(gb.curvature.gaussian),
        "K",
    );
    close(
        to_f64(ga.curvature.mean) / lambda,
        to_f64(gb.curvature.mean),
        "H",
    );
    close(
        to_f64(ga.curvature.principal.k1) / lambda,
        to_f64(gb.curvature.principal.k1),
        "k1",
    );
    close(
        to_f64(ga.curvature.principal.k2) / lambda,
        to_f64(gb.curvature.principal.k2),
        "k2",
    );
    let (fa, fb) = (&a.fields[0], &b.fields[0]);
    close(to_f64(fa.value), to_f64(fb.value), "value");
    vclose(
        rot * v64(&fa.gradient) / lambda,
        v64(&fb.gradient),
        "gradient",
    );
    close(
        to_f64(fa.laplacian) / (lambda * lambda),
        to_f64(fb.laplacian),
        "laplacian",
    );
    close(
        to_f64(fa.hessian_eigen.min) / (lambda * lambda),
        to_f64(fb.hessian_eigen.min),
        "hess min",
    );
    close(
        to_f64(fa.hessian_eigen.max) / (lambda * lambda),
        to_f64(fb.hessian_eigen.max),
        "hess max",
    );
}

fn cyclic_relabelling<T: Real>() {
    let mesh = test_mesh::<T>();
    let values = field_values(&mesh);
    let points = random_points(&mesh, 300, 41);
    // Rotate the corners of face f by f mod 3 places.
    let shift = |f: usize| f % 3;
    let faces: Vec<[u32; 3]> = mesh
        .faces()
        .iter()
        .enumerate()
        .map(|(f, v)| std::array::from_fn(|c| v[(c + shift(f)) % 3]))
        .collect();
    let relabelled = TriMesh::try_new(mesh.positions().to_vec(), faces).unwrap();
    let moved: Vec<SurfacePoint<T>> = points
        .iter()
        .map(|p| SurfacePoint {
            face: p.face,
            bary: std::array::from_fn(|c| p.bary[(c + shift(p.face.index())) % 3]),
        })
        .collect();
    let a = Setup::new(mesh);
    let b = Setup::new(relabelled);
    for method in [Method::Smooth, Method::Linear] {
        let ea = evaluate_all(&a, &values, &points, method);
        let eb = evaluate_all(&b, &values, &moved, method);
        for (x, y) in ea.iter().zip(&eb) {
            assert!(
                (v64(&x.geometry.position) - v64(&y.geometry.position)).norm()
                    <= tol::roundoff::<T>()
            );
            assert_equivalent(
                x,
                y,
                &Matrix3::identity(),
                1.0,
                &format!("relabelled {method:?}"),
            );
        }
    }
}

fn rigid_motion_and_scale<T: Real>() {
    let mesh = test_mesh::<T>();
    let values = field_values(&mesh);
    let points = random_points(&mesh, 300, 43);
    let rot = nalgebra::Rotation3::from_euler_angles(0.3, -1.1, 2.0).into_inner();
    let shift = Vector3::new(0.4, -2.0, 1.5);
    for lambda in [1.0, 2.5] {
        let moved_positions = mesh
            .positions()
            .iter()
            .map(|p| {
                let q = (rot * v64(p) + shift) * lambda;
                Vector3::new(lit::<T>(q.x), lit(q.y), lit(q.z))
            })
            .collect();
        let moved = TriMesh::try_new(moved_positions, mesh.faces().to_vec()).unwrap();
        let a = Setup::new(mesh.clone());
        let b = Setup::new(moved);
        for method in [Method::Smooth, Method::Linear] {
            let ea = evaluate_all(&a, &values, &points, method);
            let eb = evaluate_all(&b, &values, &points, method);
            for (x, y) in ea.iter().zip(&eb) {
                let want = (rot * v64(&x.geometry.position) + shift) * lambda;
                assert!(
                    (want - v64(&y.geometry.position)).norm()
                        <= tol::roundoff::<T>() * lambda * 4.0
                );
                assert_equivalent(x, y, &rot, lambda, &format!("moved λ={lambda} {method:?}"));
            }
        }
    }
}

real_tests!(cyclic_relabelling, rigid_motion_and_scale);
