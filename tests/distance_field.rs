//! The paper's field experiment on a sphere, end to end: exact polyhedral distances from
//! dg-geodesic, fitted by mesh-fit, blended by mesh-blend, compared with the smooth sphere.

use dg_core::Parallelism;
use dg_core::{Real, Sphere, Vector3, to_f64};
use dg_geodesic::{GeodesicSource, exact_geodesic_distance};
use dg_mesh::{VertexId, generators};
use mesh_blend::{FaceCorners, Method, SurfaceEvaluator, regular_samples};

/// Mean errors at regular samples away from the source and its antipode:
/// `(|∇d − ∇d_exact|, |d − d_great_circle|, |Δd − cot d|)`, with the exact values of the smooth
/// unit sphere at the radial projection of the evaluated point.
fn distance_field_errors<T: Real>(level: u32, method: Method) -> (f64, f64, f64) {
    let mesh = generators::icosphere::<T>(level, T::one()).expect("valid level");
    let source = VertexId(0);
    let distances = exact_geodesic_distance(&mesh, &[GeodesicSource::Vertex(source)])
        .expect("source on the mesh");
    let fit = mesh_fit::fit_mesh(&mesh).expect("valid default options");
    let corners =
        FaceCorners::from_patches(&mesh, fit.patches(), fit.polar()).expect("regular stars");
    let field = fit.fit_field(&distances).expect("one value per vertex");
    let eval = SurfaceEvaluator::try_new(&mesh, &corners, fit.patches(), method)
        .expect("consistent inputs");
    let points = regular_samples(&mesh, 2).expect("k ≥ 1");
    let results = eval
        .evaluate_batch(&points, &[&field], Parallelism::Rayon)
        .expect("one field per vertex");
    let sphere = Sphere::new(Vector3::<T>::zeros(), T::one());
    let s = mesh.position(source);
    let (mut grad, mut value, mut lap, mut count) = (0.0, 0.0, 0.0, 0usize);
    for r in results {
        let r = r.expect("no degenerate point on an icosphere");
        let p = r.geometry.position;
        let d = to_f64(sphere.great_circle_distance(&p, &s));
        if !(0.6..std::f64::consts::PI - 0.6).contains(&d) {
            continue;
        }
        let f = &r.fields[0];
        // ∇d on the unit sphere: the unit tangent at p pointing away from the source.
        let q = p.normalize();
        let toward = s - q * s.dot(&q);
        let exact = -toward / toward.norm();
        grad += to_f64((f.gradient - exact).norm());
        value += (to_f64(f.value) - d).abs();
        lap += (to_f64(f.laplacian) - 1.0 / d.tan()).abs();
        count += 1;
    }
    assert!(count > 0);
    let n = count as f64;
    (grad / n, value / n, lap / n)
}

/// The errors shrink under refinement. Value and gradient: each level (h halves) divides them by
/// at least 2.5 (order ≥ 1.3; the polyhedral distance is within O(h²) of the smooth one and the
/// fit is second order). The Laplacian of a polyhedral distance field has no such guarantee —
/// the O(h²) polyhedral perturbation varies at the scale h, so its second derivatives are O(1)
/// in the worst case — so for it only a decrease is required and the order is printed.
fn errors_fall_under_refinement<T: Real>() {
    let levels = [2u32, 3, 4];
    let errors: Vec<_> = levels
        .iter()
        .map(|&l| distance_field_errors::<T>(l, Method::Smooth))
        .collect();
    for (l, e) in levels.iter().zip(&errors) {
        println!(
            "icosphere L{l}: mean |∇d − ∇d_exact| {:.3e}, |d − d_exact| {:.3e}, |Δd − cot d| {:.3e}",
            e.0, e.1, e.2
        );
    }
    for w in errors.windows(2) {
        assert!(
            w[1].0 < w[0].0 / 2.5,
            "gradient error did not fall: {:?}",
            errors
        );
        assert!(
            w[1].1 < w[0].1 / 2.5,
            "value error did not fall: {:?}",
            errors
        );
        assert!(
            w[1].2 < w[0].2,
            "Laplacian error did not fall: {:?}",
            errors
        );
        println!("Laplacian order {:.2}", (w[0].2 / w[1].2).log2());
    }
}

#[test]
fn sphere_distance_field_converges_f64() {
    errors_fall_under_refinement::<f64>();
}

#[test]
fn sphere_distance_field_converges_f32() {
    // f32 resolves the two coarser steps; the finest level is limited by f32 round-off in the fit.
    let coarse = distance_field_errors::<f32>(2, Method::Smooth);
    let fine = distance_field_errors::<f32>(3, Method::Smooth);
    assert!(
        fine.0 < coarse.0 / 2.5 && fine.1 < coarse.1 / 2.5 && fine.2 < coarse.2,
        "{coarse:?} → {fine:?}"
    );
}

/// Smooth blending beats linear interpolation of the vertex estimates for the gradient, which
/// the linear baseline only transports into each face plane.
#[test]
fn smooth_gradient_beats_linear_interpolation() {
    for level in [2u32, 3] {
        let smooth = distance_field_errors::<f64>(level, Method::Smooth);
        let linear = distance_field_errors::<f64>(level, Method::Linear);
        println!(
            "L{level}: gradient error smooth {:.3e}, linear {:.3e}",
            smooth.0, linear.0
        );
        assert!(
            smooth.0 < linear.0,
            "L{level}: smooth {smooth:?} vs linear {linear:?}"
        );
    }
}
