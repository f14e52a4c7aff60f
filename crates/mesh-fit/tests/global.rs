//! The global form and the API contract: `M f` equals the per-vertex fits, determinism for
//! every parallelism, length errors instead of panics, scale invariance and no NaN at 1e±100.

use crate::for_each_real;
use dg_core::{Parallelism, Real, lit, to_f64};
use dg_mesh::{TriMesh, VertexId, generators};
use mesh_fit::{FitError, FitOptions, FitPreset, fit_mesh_with, sparse_mul_vec};

fn test_mesh<T: Real>() -> TriMesh<T> {
    generators::torus_with::<T>(T::one(), lit(0.4), 30, 14, &generators::Jitter::new(0.3, 3))
        .unwrap()
}

for_each_real!(global {
    #[test]
    fn fitting_matrix_equals_the_field_fits() {
        let mesh = test_mesh::<R>();
        let values: Vec<R> = mesh.positions().iter().map(|p| p.x * p.z + p.y).collect();
        for preset in FitPreset::ALL {
            let fit = fit_mesh_with(&mesh, &preset.options()).unwrap();
            let k = fit.n_coefficients();
            let m = fit.fitting_matrix();
            assert_eq!(m.shape(), (k * mesh.n_vertices(), mesh.n_vertices()));
            let mf = sparse_mul_vec(&m, &values).unwrap();
            let fields = fit.fit_field(&values).unwrap();
            let scale = values.iter().fold(0.0f64, |a, v| a.max(to_f64(*v).abs()));
            for (i, f) in fields.iter().enumerate() {
                let kappa = fit.report(VertexId(i as u32)).as_ref().unwrap().condition;
                let tol = crate::support::exact_tol::<R>(kappa, scale * 10.0);
                for q in 0..k {
                    let expected = if q < f.basis.len() { to_f64(f.coeffs[q]) } else { 0.0 };
                    let got = to_f64(mf[k * i + q]);
                    assert!((got - expected).abs() <= tol, "{preset} v{i} c{q}: {got} vs {expected}");
                }
            }
            // Rows of every vertex sum to zero (a constant field has zero coefficients).
            let ones = vec![R::from(1u8); mesh.n_vertices()];
            let m1 = sparse_mul_vec(&m, &ones).unwrap();
            assert!(m1.iter().all(|x| to_f64(*x).abs() <= 1e-3), "{preset}");
        }
    }

    #[test]
    fn parallel_equals_sequential_bit_for_bit() {
        let mesh = test_mesh::<R>();
        let values: Vec<R> = mesh.positions().iter().map(|p| p.x - p.z * p.z).collect();
        for preset in FitPreset::ALL {
            let par = fit_mesh_with(&mesh, &preset.options()).unwrap();
            let seq = fit_mesh_with(&mesh, &preset.options().with_parallelism(Parallelism::Sequential)).unwrap();
            assert_eq!(par.patches(), seq.patches(), "{preset}");
            assert_eq!(par.reports(), seq.reports());
            for i in 0..mesh.n_vertices() as u32 {
                assert_eq!(par.stencil(VertexId(i)), seq.stencil(VertexId(i)));
            }
            assert_eq!(par.fit_field(&values).unwrap(), seq.fit_field(&values).unwrap());
            assert_eq!(par.fitting_matrix(), seq.fitting_matrix());
            assert_eq!(par.laplacian_matrix().matrix, seq.laplacian_matrix().matrix);
            assert_eq!(par.gradient_matrix().matrix, seq.gradient_matrix().matrix);
        }
    }

    #[test]
    fn wrong_lengths_are_errors() {
        let mesh = test_mesh::<R>();
        let fit = fit_mesh_with(&mesh, &FitOptions::jet4()).unwrap();
        let short = vec![R::from(1u8); 3];
        assert!(matches!(fit.fit_field(&short), Err(FitError::LengthMismatch { found: 3, .. })));
        assert!(matches!(fit.vertex_field_operators(&short), Err(FitError::LengthMismatch { .. })));
        assert!(fit.laplacian_matrix().apply(&short).is_err());
        assert!(sparse_mul_vec(&fit.fitting_matrix(), &short).is_err());
        assert!(matches!(
            fit_mesh_with(&mesh, &FitOptions::quadric().with_stencil(mesh_fit::StencilPolicy::ThreeRing)),
            Err(FitError::InvalidOptions { .. })
        ));
        assert!("nope".parse::<FitPreset>().is_err());
    }

    #[test]
    fn scaling_the_mesh_scales_curvature_and_never_gives_nan() {
        let mesh = generators::icosphere_with::<R>(3, R::from(1u8), &generators::Jitter::new(0.3, 1)).unwrap();
        let exponent = if core::mem::size_of::<R>() == 8 { 100 } else { 15 };
        for preset in FitPreset::ALL {
            let base = fit_mesh_with(&mesh, &preset.options()).unwrap().vertex_curvatures();
            for lambda in [10f64.powi(exponent), 10f64.powi(-exponent)] {
                let l = lit::<R>(lambda);
                let scaled = mesh.try_with_positions(mesh.positions().iter().map(|p| p * l).collect()).unwrap();
                let c = fit_mesh_with(&scaled, &preset.options()).unwrap().vertex_curvatures();
                assert!(c.failed.is_empty(), "{preset} at {lambda:e}");
                for i in 0..mesh.n_vertices() {
                    let (a, b) = (to_f64(c.mean[i]) * lambda, to_f64(base.mean[i]));
                    assert!(a.is_finite());
                    assert!((a - b).abs() <= 1e3 * to_f64(dg_core::epsilon::<R>()) * b.abs().max(1.0),
                            "{preset} at {lambda:e}, v{i}: {a} vs {b}");
                }
            }
        }
    }

    #[test]
    fn failed_and_isolated_vertices_are_reported_not_nan() {
        // A tetrahedron plus an isolated vertex.
        let v = |x: f64, y: f64, z: f64| dg_core::Vector3::new(lit::<R>(x), lit(y), lit(z));
        let mesh = TriMesh::try_new(
            vec![v(0., 0., 0.), v(1., 0., 0.), v(0., 1., 0.), v(0., 0., 1.), v(5., 5., 5.)],
            vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
        ).unwrap();
        for preset in FitPreset::ALL {
            let fit = fit_mesh_with(&mesh, &preset.options()).unwrap();
            assert!(matches!(fit.report(VertexId(4)), Err(FitError::IsolatedVertex { .. })));
            assert_eq!(fit.failed_vertices(), vec![VertexId(4)]);
            let c = fit.vertex_curvatures();
            assert!(c.failed.contains(&VertexId(4)));
            assert!(c.mean[4].is_nan());
            // The tetrahedron's corners have fewer points than jet4 needs: reported fallback.
            if preset == FitPreset::Jet4 {
                assert_eq!(fit.summary().n_fallback_small_stencil, 4);
            }
            let m = fit.fitting_matrix();
            let k = fit.n_coefficients();
            assert!(m.outer_view(k * 4).is_none_or(|row| row.nnz() == 0));
        }
    }
});
