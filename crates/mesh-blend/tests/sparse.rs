//! Sparse evaluation equals pointwise evaluation (both methods), and a badly shaped fitting
//! matrix is refused. Its rows do not depend on the order of the points, the thread count, the
//! failed points among them or the storage of the fitting matrix (explicit zeros).

use crate::real_tests;
use crate::support::{Setup, random_points, tol, v64};
use dg_core::Parallelism;
use dg_core::{AmbientField, Polynomial3, Real, lit, to_f64};
use dg_mesh::generators::{self, Jitter};
use dg_mesh::{FaceId, SurfacePoint};
use mesh_blend::{BlendError, Method, SparseEvaluation};
use sprs::{CsMat, TriMat};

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

/// Row `p` of `a` as sorted `(column, value)` pairs.
fn row<T: Real>(a: &CsMat<T>, p: usize) -> Vec<(usize, T)> {
    a.outer_view(p)
        .map(|r| r.iter().map(|(j, v)| (j, *v)).collect())
        .unwrap_or_default()
}

/// Whether the rows of the three operators at point `p` of `a` and `q` of `b` are the same
/// bits.
fn same_point<T: Real>(
    a: &SparseEvaluation<T>,
    p: usize,
    b: &SparseEvaluation<T>,
    q: usize,
) -> bool {
    row(&a.value, p) == row(&b.value, q)
        && row(&a.laplacian, p) == row(&b.laplacian, q)
        && (0..3).all(|o| row(&a.gradient, 3 * p + o) == row(&b.gradient, 3 * q + o))
}

fn sparse_rows_independent_of_order_threads_and_failures<T: Real>() {
    let mesh = generators::icosphere_with::<T>(2, lit(1.3), &Jitter::new(0.3, 2)).unwrap();
    let setup = Setup::new(mesh);
    let m = setup.fit.fitting_matrix();
    let eval = setup.evaluator(Method::Smooth);
    // Points sorted by face, in runs: the column structure of a face is reused.
    let mut points = random_points(&setup.mesh, 400, 9);
    points.sort_by_key(|p| p.face);
    let sorted = SparseEvaluation::assemble(&eval, &points, &m, Parallelism::Sequential).unwrap();
    assert_eq!(
        SparseEvaluation::assemble(&eval, &points, &m, Parallelism::Rayon).unwrap(),
        sorted
    );
    // Reversed order: the same rows, reversed.
    let reversed: Vec<_> = points.iter().rev().copied().collect();
    let back = SparseEvaluation::assemble(&eval, &reversed, &m, Parallelism::Rayon).unwrap();
    let n = points.len();
    assert!((0..n).all(|p| same_point(&sorted, p, &back, n - 1 - p)));
    // Failed points in between (a face out of range, NaN weights inside a valid face) get
    // empty rows and a report; the others keep their rows.
    let mut mixed = Vec::new();
    let mut failed = Vec::new();
    for (p, q) in points.iter().enumerate() {
        mixed.push(*q);
        if p % 7 == 3 {
            failed.push(mixed.len());
            mixed.push(SurfacePoint {
                face: q.face,
                bary: [lit(f64::NAN), T::one(), T::zero()],
            });
        }
        if p % 11 == 5 {
            failed.push(mixed.len());
            mixed.push(SurfacePoint {
                face: FaceId(setup.mesh.n_faces() as u32),
                bary: q.bary,
            });
        }
    }
    for parallelism in [Parallelism::Sequential, Parallelism::Rayon] {
        let s = SparseEvaluation::assemble(&eval, &mixed, &m, parallelism).unwrap();
        assert_eq!(s.failures.iter().map(|f| f.0).collect::<Vec<_>>(), failed);
        assert_eq!(s.value.rows(), mixed.len());
        let mut p = 0;
        for q in 0..mixed.len() {
            if failed.contains(&q) {
                assert!(row(&s.value, q).is_empty() && row(&s.gradient, 3 * q + 2).is_empty());
            } else {
                assert!(same_point(&sorted, p, &s, q));
                p += 1;
            }
        }
        // From frames computed beforehand: the same operators.
        let frames = eval.frames(&mixed, parallelism);
        let k = setup.fit.n_coefficients();
        let from = SparseEvaluation::assemble_from_frames(
            setup.mesh.n_vertices(),
            k,
            &frames,
            &m,
            parallelism,
        )
        .unwrap();
        assert_eq!(from, s);
    }
}

/// A fitting matrix with explicit zeros in some rows (a vertex's rows then have different
/// columns): the same operators up to rounding, the explicit columns in the rows.
fn sparse_with_explicit_zeros<T: Real>() {
    let mesh = generators::icosphere_with::<T>(2, lit(1.3), &Jitter::new(0.3, 2)).unwrap();
    let setup = Setup::new(mesh);
    let m = setup.fit.fitting_matrix();
    let n = setup.mesh.n_vertices();
    let k = m.rows() / n;
    let mut t = TriMat::new((m.rows(), n));
    for (v, (r, c)) in m.iter() {
        t.add_triplet(r, c, *v);
    }
    // Row 1 of every even vertex gets an explicit zero at the column after its last.
    for v in (0..n).step_by(2) {
        let r = k * v + 1;
        let last = m
            .outer_view(r)
            .and_then(|row| row.indices().last().copied());
        if let Some(last) = last.filter(|&c| c + 1 < n) {
            t.add_triplet(r, last + 1, T::zero());
        }
    }
    let zeros: CsMat<T> = t.to_csr();
    assert!(zeros.nnz() > m.nnz());
    let eval = setup.evaluator(Method::Smooth);
    let points = random_points(&setup.mesh, 300, 4);
    let a = SparseEvaluation::assemble(&eval, &points, &m, Parallelism::Rayon).unwrap();
    let b = SparseEvaluation::assemble(&eval, &points, &zeros, Parallelism::Sequential).unwrap();
    assert!(b.value.nnz() > a.value.nnz());
    let values: Vec<T> = setup
        .mesh
        .positions()
        .iter()
        .map(|p| p.x * p.y + p.z)
        .collect();
    let (x, y) = (a.apply(&values).unwrap(), b.apply(&values).unwrap());
    let tol = tol::roundoff::<T>();
    for p in 0..points.len() {
        assert!(tol::close(to_f64(x.value[p]), to_f64(y.value[p]), tol));
        assert!(tol::close(
            to_f64(x.laplacian[p]),
            to_f64(y.laplacian[p]),
            tol
        ));
        let d = (v64(&x.gradient[p]) - v64(&y.gradient[p])).norm();
        assert!(d <= tol * v64(&x.gradient[p]).norm().max(1.0));
    }
}

real_tests!(
    sparse_equals_pointwise,
    sparse_rows_independent_of_order_threads_and_failures,
    sparse_with_explicit_zeros
);
