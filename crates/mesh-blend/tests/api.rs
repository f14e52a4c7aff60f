//! Batch = one at a time (parallel = sequential), and degenerate inputs give errors, never NaN.

use crate::real_tests;
use crate::support::{Setup, random_points};
use dg_core::Parallelism;
use dg_core::{QuadraticField, Real, lit};
use dg_mesh::generators::{self, Jitter};
use dg_mesh::{FaceId, SurfacePoint};
use mesh_blend::{BlendError, Method, SurfaceEvaluator};

fn batch_equals_pointwise<T: Real>() {
    let mesh =
        generators::torus_with::<T>(lit(1.0), lit(0.3), 24, 10, &Jitter::new(0.2, 8)).unwrap();
    let setup = Setup::new(mesh);
    let values: Vec<T> = setup
        .mesh
        .positions()
        .iter()
        .map(|p| p.x * p.y + p.z)
        .collect();
    let field = setup.fit.fit_field(&values).unwrap();
    let points = random_points(&setup.mesh, 2000, 1);
    for method in [Method::Smooth, Method::Linear] {
        let eval = setup.evaluator(method);
        let par = eval
            .evaluate_batch(&points, &[&field, &field], Parallelism::Rayon)
            .unwrap();
        let seq = eval
            .evaluate_batch(&points, &[&field, &field], Parallelism::Sequential)
            .unwrap();
        assert_eq!(par, seq);
        for (p, r) in points.iter().zip(&par).step_by(97) {
            assert_eq!(&eval.evaluate(p, &[&field, &field]), r);
            let frame = eval.frame(p).unwrap();
            assert_eq!(frame.geometry().unwrap(), r.as_ref().unwrap().geometry);
        }
        let geo = eval.geometry_batch(&points, Parallelism::Rayon);
        for (g, r) in geo.iter().zip(&par) {
            assert_eq!(g.as_ref().unwrap(), &r.as_ref().unwrap().geometry);
        }
    }
}

fn degenerate_inputs_are_errors<T: Real>() {
    let mesh = generators::icosphere::<T>(1, lit(1.0)).unwrap();
    let setup = Setup::new(mesh);
    let n = setup.mesh.n_vertices();
    // Wrong lengths.
    assert!(matches!(
        SurfaceEvaluator::try_new(
            &setup.mesh,
            &setup.corners,
            &setup.fit.patches()[1..],
            Method::Smooth
        ),
        Err(BlendError::LengthMismatch { .. })
    ));
    let eval = setup.evaluator(Method::Smooth);
    let short = vec![QuadraticField::<T>::zero(); n - 1];
    let p = SurfacePoint {
        face: FaceId(0),
        bary: [lit(0.2), lit(0.3), lit(0.5)],
    };
    assert!(matches!(
        eval.evaluate(&p, &[&short]),
        Err(BlendError::LengthMismatch { .. })
    ));
    // Face of another mesh; non-finite weights.
    let far = SurfacePoint {
        face: FaceId(10_000),
        bary: p.bary,
    };
    assert!(matches!(
        eval.frame(&far),
        Err(BlendError::FaceOutOfRange { .. })
    ));
    let nan = SurfacePoint {
        face: FaceId(0),
        bary: [T::zero() / T::zero(), lit(0.5), lit(0.5)],
    };
    assert!(matches!(
        eval.frame(&nan),
        Err(BlendError::NonFinite { .. })
    ));
    // A collapsed vertex quadric (no tangent plane): every point of its faces is an error, the
    // other points are fine, and nothing is NaN.
    let mut quadrics = setup.fit.patches().to_vec();
    quadrics[0] = dg_core::Patch::constant(quadrics[0].origin());
    for method in [Method::Smooth, Method::Linear] {
        let eval =
            SurfaceEvaluator::try_new(&setup.mesh, &setup.corners, &quadrics, method).unwrap();
        let points = random_points(&setup.mesh, 500, 2);
        let results = eval.geometry_batch(&points, Parallelism::Rayon);
        let mut n_err = 0;
        for (p, r) in points.iter().zip(&results) {
            let touches = setup.mesh.face_vertices(p.face).iter().any(|v| v.0 == 0);
            match r {
                Ok(g) => {
                    assert!(
                        !touches,
                        "{method:?}: a face of the collapsed vertex evaluated"
                    );
                    assert!(
                        g.position
                            .iter()
                            .chain(g.normal.iter())
                            .all(|x| x.is_finite())
                    );
                    assert!(g.curvature.gaussian.is_finite() && g.curvature.mean.is_finite());
                }
                Err(e) => {
                    assert!(touches, "{method:?}: unexpected error {e}");
                    n_err += 1;
                }
            }
        }
        assert!(n_err > 0);
    }
}

real_tests!(batch_equals_pointwise, degenerate_inputs_are_errors);
