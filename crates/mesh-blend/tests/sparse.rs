//! Sparse evaluation equals pointwise evaluation (both methods), and a badly shaped fitting
//! matrix is refused.

use crate::real_tests;
use crate::support::{Setup, random_points, tol, v64};
use dg_core::Parallelism;
use dg_core::{AmbientField, Polynomial3, Real, lit, to_f64};
use dg_mesh::generators::{self, Jitter};
use mesh_blend::{BlendError, Method, SparseEvaluation};

fn sparse_equals_pointwise<T: Real>() {
    let mesh = generators::icosphere_with::<T>(2, lit(1.3), &Jitter::new(0.3, 2)).unwrap();
    let setup = Setup::new(mesh);
    let poly = Polynomial3::<T>::harmonic_with_z(3);
    let values: Vec<T> = setup
        .mesh
        .positions()
        .iter()
        .map(|p| poly.value(p))
        .collect();
    let field = setup.fit.fit_field(&values).unwrap();
    let m = setup.fit.fitting_matrix();
    let points = random_points(&setup.mesh, 250, 5);
    for method in [Method::Smooth, Method::Linear] {
        let eval = setup.evaluator(method);
        let sparse = SparseEvaluation::assemble(&eval, &points, &m, Parallelism::Rayon).unwrap();
        assert!(sparse.failures.is_empty());
        assert_eq!(sparse.gradient.rows(), 3 * points.len());
        let out = sparse.apply(&values).unwrap();
        let direct = eval
            .evaluate_batch(&points, &[&field], Parallelism::Sequential)
            .unwrap();
        let t = tol::roundoff::<T>();
        for (k, d) in direct.iter().enumerate() {
            let f = &d.as_ref().unwrap().fields[0];
            assert!(
                tol::close(to_f64(out.value[k]), to_f64(f.value), t),
                "{method:?} value"
            );
            let dg = (v64(&out.gradient[k]) - v64(&f.gradient)).norm();
            assert!(
                dg <= t * v64(&f.gradient).norm().max(1.0),
                "{method:?} gradient {dg:e}"
            );
            assert!(
                tol::close(to_f64(out.laplacian[k]), to_f64(f.laplacian), t),
                "{method:?} laplacian"
            );
        }
        assert!(matches!(
            sparse.apply(&values[1..]),
            Err(BlendError::LengthMismatch { .. })
        ));
    }
    // A matrix of the wrong shape is an error.
    let eval = setup.evaluator(Method::Smooth);
    let wrong = sprs::CsMat::<T>::zero((3, setup.mesh.n_vertices()));
    assert!(matches!(
        SparseEvaluation::assemble(&eval, &points, &wrong, Parallelism::Rayon),
        Err(BlendError::FitMatrixShape { .. })
    ));
}

real_tests!(sparse_equals_pointwise);
