//! Global = local, parallel = sequential, invariance, robustness.

use crate::for_each_real;
use crate::support::exact_tol;
use dg_core::{Matrix3, Real, Vector3, lit, to_f64};
use dg_mesh::{TriMesh, VertexId, generators};
use mesh_fit::{
    FitError, FitOptions, StencilPolicy, fit_mesh, fit_mesh_sequential_with, fit_mesh_with,
    sparse_mul_vec,
};

fn jittered_torus<T: Real>() -> TriMesh<T> {
    generators::torus_with::<T>(lit(1.0), lit(0.4), 48, 20, &generators::Jitter::new(0.3, 4))
        .unwrap()
}

for_each_real!(global {
    #[test]
    fn fitting_matrix_equals_the_per_vertex_fits() {
        let mesh = jittered_torus::<R>();
        for options in [FitOptions::default(), FitOptions::paper(), FitOptions::default().with_stencil(StencilPolicy::Auto)] {
            let fit = fit_mesh_with(&mesh, &options);
            let m = fit.fitting_matrix();
            let n = mesh.n_vertices();
            assert_eq!(m.shape(), (5 * n, n));
            let h = to_f64(mesh.mean_edge_length());
            let tol = exact_tol::<R>(fit.summary().max_condition, 1.0 / (h * h));
            let f: Vec<R> = mesh.positions().iter().map(|p| p.x * p.y + p.z.sin()).collect();
            let mf = sparse_mul_vec(&m, &f);
            let fields = fit.fit_field(&f);
            for k in 0..3 {
                let coord: Vec<R> = mesh.positions().iter().map(|p| p[k]).collect();
                let mx = sparse_mul_vec(&m, &coord);
                for i in 0..n {
                    for c in 0..5 {
                        let e = to_f64(mx[5 * i + c] - fit.quadrics()[i].coeffs[c + 1][k]).abs();
                        assert!(e <= tol, "vertex {i}: geometry coefficient {c} of axis {k}: {e:e}");
                    }
                }
            }
            for i in 0..n {
                for c in 0..5 {
                    let e = to_f64(mf[5 * i + c] - fields[i].coeffs[c + 1]).abs();
                    assert!(e <= tol, "vertex {i}: field coefficient {c}: {e:e}");
                }
            }
            // Fitting the positions as a vector field gives the geometry quadrics bit for bit.
            assert_eq!(fit.fit_vector_field(mesh.positions()), fit.quadrics());
        }
    }

    #[test]
    fn parallel_equals_sequential_bit_for_bit() {
        let mesh = generators::icosphere_with::<R>(4, lit(1.0), &generators::Jitter::new(0.3, 8)).unwrap();
        for options in [FitOptions::default(), FitOptions::paper()] {
            let par = fit_mesh_with(&mesh, &options);
            let seq = fit_mesh_sequential_with(&mesh, &options);
            assert_eq!(par.quadrics(), seq.quadrics());
            assert_eq!(par.reports(), seq.reports());
            for i in 0..mesh.n_vertices() {
                let v = VertexId(i as u32);
                assert_eq!(par.stencil(v), seq.stencil(v));
                assert_eq!(par.coefficients(v), seq.coefficients(v));
            }
            assert_eq!(par.fitting_matrix(), seq.fitting_matrix());
            assert_eq!(par.laplacian_matrix().matrix, seq.laplacian_matrix().matrix);
            assert_eq!(par.gradient_matrix().matrix, seq.gradient_matrix().matrix);
        }
    }

    #[test]
    fn curvatures_are_invariant_under_rigid_motion_and_scale() {
        let mesh = jittered_torus::<R>();
        let rotation: Matrix3<R> = *nalgebra::Rotation3::from_euler_angles(0.3, -1.1, 2.0).matrix();
        let translation = Vector3::new(lit::<R>(0.5), lit(-2.0), lit(1.0));
        let lambda = 2.5;
        let moved: Vec<Vector3<R>> = mesh
            .positions()
            .iter()
            .map(|p| rotation * p * lit::<R>(lambda) + translation)
            .collect();
        let moved = mesh.try_with_positions(moved).unwrap();
        let (a, b) = (fit_mesh(&mesh), fit_mesh(&moved));
        let h = to_f64(mesh.mean_edge_length());
        // Coordinates carry round-off ε·|x|; curvature is a second difference over h.
        let size = 4.0 * lambda;
        let tol = exact_tol::<R>(a.summary().max_condition, (size / (lambda * h)).powi(2));
        let (ca, cb) = (a.vertex_curvatures(), b.vertex_curvatures());
        let (na, nb) = (a.vertex_normals(), b.vertex_normals());
        for i in 0..mesh.n_vertices() {
            let (x, y) = (ca[i].as_ref().unwrap(), cb[i].as_ref().unwrap());
            let rel = |p: R, q: R, power: i32| {
                let p = to_f64(p) / lambda.powi(power);
                (p - to_f64(q)).abs() / p.abs().max(1.0)
            };
            assert!(rel(x.gaussian, y.gaussian, 2) <= tol, "vertex {i}: K");
            assert!(rel(x.mean, y.mean, 1) <= tol, "vertex {i}: H");
            assert!(rel(x.principal.k1, y.principal.k1, 1) <= tol, "vertex {i}: k1");
            let n = rotation * na[i].as_ref().unwrap();
            assert!(to_f64((n - nb[i].as_ref().unwrap()).norm()) <= tol, "vertex {i}: normal");
        }
    }

    #[test]
    fn gradient_matrix_is_tangent_and_exact_for_linear_fields_on_a_plane() {
        let mesh = generators::planar_delaunay::<R>(200, 3, lit(1.0), lit(1.0)).unwrap();
        let fit = fit_mesh(&mesh);
        let grad = fit.gradient_matrix();
        assert!(grad.undefined.is_empty());
        let f: Vec<R> = mesh.positions().iter().map(|p| p.x * lit::<R>(2.0) - p.y * lit::<R>(0.5)).collect();
        let g = sparse_mul_vec(&grad.matrix, &f);
        let h = to_f64(mesh.mean_edge_length());
        let tol = exact_tol::<R>(fit.summary().max_condition, 1.0 / h);
        for i in 0..mesh.n_vertices() {
            if !fit.reports()[i].as_ref().unwrap().is_full_rank() {
                continue;
            }
            let e = (to_f64(g[3 * i]) - 2.0).abs() + (to_f64(g[3 * i + 1]) + 0.5).abs() + to_f64(g[3 * i + 2]).abs();
            assert!(e <= tol, "vertex {i}: gradient error {e:e}");
        }
    }

    #[test]
    fn degenerate_inputs_give_errors_or_finite_quadrics() {
        // An isolated vertex, a lone triangle, and a zero-length edge.
        let p = |x: f64, y: f64, z: f64| Vector3::new(lit::<R>(x), lit(y), lit(z));
        let positions = vec![p(0.0, 0.0, 0.0), p(1.0, 0.0, 0.0), p(0.0, 1.0, 0.0), p(5.0, 5.0, 5.0)];
        let mesh = TriMesh::try_new(positions, vec![[0, 1, 2]]).unwrap();
        for options in [FitOptions::default(), FitOptions::paper(), FitOptions::default().with_stencil(StencilPolicy::Auto)] {
            let fit = fit_mesh_with(&mesh, &options);
            assert_eq!(fit.report(VertexId(3)), &Err(FitError::IsolatedVertex { vertex: VertexId(3) }));
            assert!(matches!(fit.vertex_geometry(VertexId(3)), Err(FitError::Unfitted { .. })));
            for i in 0..3 {
                let r = fit.report(VertexId(i)).as_ref().unwrap();
                assert!(r.rank <= 2 && r.boundary);
            }
            for q in fit.quadrics() {
                assert!(q.coeffs.iter().all(|c| c.iter().all(|x| x.is_finite())));
            }
            let lap = fit.laplacian_matrix();
            assert!(lap.undefined.contains(&VertexId(3)));
            assert!(lap.matrix.data().iter().all(|x| x.is_finite()));
        }
        // Two vertices at the same place: the stencil of the pair is degenerate but finite.
        let positions = vec![p(0.0, 0.0, 0.0), p(1.0, 0.0, 0.0), p(0.0, 1.0, 0.0), p(0.0, 0.0, 0.0)];
        let mesh = TriMesh::try_new(positions, vec![[0, 1, 2], [0, 2, 3]]).unwrap();
        let fit = fit_mesh(&mesh);
        for (i, r) in fit.reports().iter().enumerate() {
            if r.is_ok() {
                assert!(fit.quadrics()[i].coeffs.iter().all(|c| c.iter().all(|x| x.is_finite())));
            }
        }
        assert!(fit.fitting_matrix().data().iter().all(|x| x.is_finite()));
    }
});

#[test]
fn non_finite_field_values_are_reported_not_returned() {
    let mesh = generators::icosphere::<f64>(2, 1.0).unwrap();
    let fit = fit_mesh(&mesh);
    let mut values: Vec<f64> = mesh.positions().iter().map(|p| p.z).collect();
    values[7] = f64::NAN;
    let ops = fit.vertex_field_operators(&values);
    assert!(matches!(ops[7], Err(FitError::NonFinite { .. })));
    for (i, op) in ops.iter().enumerate() {
        match op {
            Ok(op) => assert!(
                op.laplacian.is_finite() && op.gradient.iter().all(|x| x.is_finite()),
                "vertex {i}"
            ),
            Err(e) => assert!(matches!(e, FitError::NonFinite { .. }), "vertex {i}: {e}"),
        }
    }
    // The vertices away from vertex 7 are unaffected.
    assert!(ops.iter().filter(|o| o.is_ok()).count() > mesh.n_vertices() / 2);
}
