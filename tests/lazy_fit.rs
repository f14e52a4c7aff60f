//! The fit of a `Surface` is computed on first use: geodesic distances never need it, a surface
//! that cannot be fitted still answers them, and every call that needs the fit returns its
//! error.

use dg_core::{Real, lit};
use dg_mesh::generators;
use nearly_smooth::fit::{FitError, FitOptions};
use nearly_smooth::{FacePoint, Source, Surface, SurfaceError, SurfaceOptions};

/// Fit options that no fit implements (a non-positive curvature limit).
fn unfittable() -> SurfaceOptions {
    SurfaceOptions::default().with_fit(FitOptions::default().with_max_kappa_rho(-1.0))
}

fn is_invalid_options<T>(r: Result<T, SurfaceError>) -> bool {
    matches!(r, Err(SurfaceError::Fit(FitError::InvalidOptions { .. })))
}

fn geodesic_without_a_fit<T: Real>() {
    let mesh = generators::icosphere::<T>(3, T::one()).unwrap();
    let n = mesh.n_vertices();
    let surface = Surface::from_mesh(mesh.clone(), &unfittable()).unwrap();
    assert!(!surface.is_fitted(), "building the surface does not fit");
    let sources = [Source::Vertex(0)];
    let d = surface.geodesic_distances(&sources).unwrap();
    assert!(!surface.is_fitted(), "geodesic distances do not fit");
    // The distances do not depend on the fit: those of a surface with the default fit.
    let fitted = Surface::from_mesh(mesh, &SurfaceOptions::default()).unwrap();
    assert_eq!(d, fitted.geodesic_distances(&sources).unwrap());
    // On the polyhedron inscribed in the unit sphere: 0 at the source, and no longer than half
    // a great circle (the nearest-point map onto a convex body is 1-Lipschitz and fixes the
    // vertices, so it maps a great-circle arc to a shorter path between the same vertices).
    assert_eq!(d[0], T::zero());
    assert!(d.iter().all(|x| x.is_finite() && *x >= T::zero()));
    let half_circle = lit::<T>(std::f64::consts::PI * (1.0 + 1e-5));
    assert!(d.iter().all(|&x| x <= half_circle));

    // Every call that needs the fit returns the fit's error, every time.
    let values = vec![T::one(); n];
    let point = [FacePoint::new(0, [lit::<T>(0.2), lit(0.3), lit(0.5)])];
    for _ in 0..2 {
        assert!(is_invalid_options(surface.fit()));
        assert!(is_invalid_options(surface.corners()));
        assert!(is_invalid_options(surface.vertex_curvature()));
        assert!(is_invalid_options(surface.curvature_at(&point)));
        assert!(is_invalid_options(surface.field(&values)));
        assert!(is_invalid_options(surface.geodesic_field(&sources)));
        assert!(is_invalid_options(surface.fitting_matrix()));
        assert!(is_invalid_options(surface.gradient_matrix()));
        assert!(is_invalid_options(surface.laplacian_matrix()));
    }
    assert!(surface.is_fitted(), "the failed fit is kept");
    // The calls that do not need it still work.
    assert_eq!(surface.geodesic_distances(&sources).unwrap(), d);
    // Input errors are still found before the fit's.
    assert!(matches!(
        surface.field(&values[1..]),
        Err(SurfaceError::LengthMismatch { .. })
    ));
}

#[test]
fn geodesic_distances_need_no_fit_and_the_fit_error_comes_from_the_calls_that_need_it_f64() {
    geodesic_without_a_fit::<f64>();
}

#[test]
fn geodesic_distances_need_no_fit_and_the_fit_error_comes_from_the_calls_that_need_it_f32() {
    geodesic_without_a_fit::<f32>();
}

#[test]
fn the_fit_is_computed_once_and_does_not_depend_on_the_first_call() {
    let mesh = generators::irregular_sphere::<f64>(400, 5, 1.0).unwrap();
    let options = SurfaceOptions::default();
    let points: Vec<FacePoint<f64>> = (0..mesh.n_faces())
        .step_by(3)
        .map(|f| FacePoint::new(f, [0.2, 0.3, 0.5]))
        .collect();
    // One surface asked for points first, one fitted explicitly first.
    let lazy = Surface::from_mesh(mesh.clone(), &options).unwrap();
    let at = lazy.curvature_at(&points).unwrap();
    assert!(lazy.is_fitted());
    let eager = Surface::from_mesh(mesh.clone(), &options).unwrap();
    let fit = eager.fit().unwrap();
    assert!(
        std::ptr::eq(fit, eager.fit().unwrap()),
        "kept, not recomputed"
    );
    assert_eq!(at, eager.curvature_at(&points).unwrap());
    assert_eq!(
        lazy.vertex_curvature().unwrap(),
        eager.vertex_curvature().unwrap()
    );
    // A clone keeps the state of its surface.
    assert!(eager.clone().is_fitted());
    let unfitted = Surface::from_mesh(mesh, &options).unwrap();
    assert!(!unfitted.clone().is_fitted());
}

/// Threads asking an unfitted surface at once all get the answer of a surface fitted first
/// (whichever of their fits is kept).
#[test]
fn concurrent_first_calls_agree() {
    let mesh = generators::irregular_sphere::<f64>(300, 11, 1.0).unwrap();
    let options = SurfaceOptions::default();
    let reference = Surface::from_mesh(mesh.clone(), &options)
        .unwrap()
        .vertex_curvature()
        .unwrap();
    let surface = Surface::from_mesh(mesh, &options).unwrap();
    let answers: Vec<_> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..4)
            .map(|_| s.spawn(|| surface.vertex_curvature().unwrap()))
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert!(answers.iter().all(|c| *c == reference));
}
