//! Every operator against the closed forms of every analytic surface, at random parameters and
//! random surface parameters.

use crate::support::{unit_square, v3};
use crate::{assert_close, assert_close_vec, for_each_real};
use dg_core::strategies::{point_in, vector};
use dg_core::*;
use nalgebra::RealField;
use proptest::prelude::*;

/// Checks normal, K, H, k1, k2, principal directions, gradient, Hessian and Laplacian of an
/// ambient field at `(s, t)` against closed forms independent of the operator code.
pub fn check_surface<T: Real, S: AnalyticSurface<T>>(
    surface: &S,
    ab: (f64, f64),
    field: &Polynomial3<T>,
) {
    let (s, t) = point_in(surface.sampling_domain(), ab);
    let jet = surface.jet(s, t);
    let g = JetGeometry::try_new(&jet).expect("analytic jets are regular in the sampling box");
    let (k1, k2) = surface.exact_principal_curvatures(s, t);
    let kscale = to_f64(k1.abs().max(k2.abs()));
    assert_close_vec!(g.normal(), surface.exact_normal(s, t));
    assert_close!(
        g.gaussian_curvature(),
        surface.exact_gaussian_curvature(s, t),
        kscale * kscale
    );
    assert_close!(
        g.mean_curvature(),
        surface.exact_mean_curvature(s, t),
        kscale
    );
    let c = g.curvature();
    assert_close!(c.principal.k1, k1, kscale);
    assert_close!(c.principal.k2, k2, kscale);
    assert_close!(
        c.gaussian,
        surface.exact_gaussian_curvature(s, t),
        kscale * kscale
    );
    // Principal directions: unit, tangent, orthogonal, and normal curvature −II(w,w)/G(w,w) = k.
    let n = g.normal();
    for (d, k) in [(c.principal.d1, k1), (c.principal.d2, k2)] {
        assert_close!(d.norm(), T::one());
        assert_close!(d.dot(&n), T::zero());
        let w = g.pull_back(&d);
        let ii = g.second_fundamental_form();
        let gm = g.metric();
        let normal_curvature = -(w.transpose() * ii * w)[(0, 0)] / (w.transpose() * gm * w)[(0, 0)];
        assert_close!(normal_curvature, k, kscale);
    }
    assert_close!(c.principal.d1.dot(&c.principal.d2), T::zero());
    // Field operators of F restricted to the surface.
    let fj = field.restrict(&jet);
    let grad_f = field.gradient(&jet.x);
    let hess_f = field.hessian(&jet.x);
    let fscale = to_f64(grad_f.norm() + hess_f.norm()) * (1.0 + kscale);
    let tangential = grad_f - n * grad_f.dot(&n);
    assert_close_vec!(g.gradient(&fj), tangential, fscale);
    // Hess_ab = x_aᵀ ∇²F x_b + (∇F · n) II_ab.
    let jac = nalgebra::Matrix3x2::from_columns(&[jet.x_s, jet.x_t]);
    let expected = jac.transpose() * hess_f * jac + g.second_fundamental_form() * grad_f.dot(&n);
    let h = g.covariant_hessian(&fj);
    let hscale = fscale * to_f64(g.metric().norm());
    for (a, b) in [(0, 0), (0, 1), (1, 1)] {
        assert_close!(h[(a, b)], expected[(a, b)], hscale);
    }
    // The world-space tangent Hessian is (Jᵀ∇²F J + (∇F·n) II) pulled to world space by
    // P = J G⁻¹ (computed here from the jet, not by the library): P (·) Pᵀ, tangent and
    // symmetric, with the normal in its kernel.
    let gm = jac.transpose() * jac;
    let gi = gm.try_inverse().expect("regular jet");
    let p = jac * gi;
    let world = p * expected * p.transpose();
    let tangent_hessian = g.tangent_hessian(&fj);
    let wscale = fscale * (1.0 + to_f64(gi.norm()));
    for a in 0..3 {
        for b in 0..3 {
            assert_close!(tangent_hessian[(a, b)], world[(a, b)], wscale);
            assert_close!(tangent_hessian[(a, b)], tangent_hessian[(b, a)], wscale);
        }
    }
    assert_close!((tangent_hessian * n).norm(), T::zero(), wscale);
    assert_eq!(g.field_operators(&fj).tangent_hessian, tangent_hessian);
    // Its trace is the Laplacian.
    assert_close!(tangent_hessian.trace(), g.laplacian(&fj), wscale);
    // Δf = tr_R3 ∇²F − ∂²F/∂n² − 2H ∂F/∂n.
    let two: T = lit(2.0);
    let lap = hess_f.trace() - n.dot(&(hess_f * n)) - two * g.mean_curvature() * grad_f.dot(&n);
    assert_close!(g.laplacian(&fj), lap, fscale);
    // Hessian eigenpairs solve Hess v = λ G v with unit tangent 3D eigenvectors.
    let e = g.hessian_eigen(&fj);
    assert!(e.min <= e.max);
    for (lambda, d) in [(e.min, e.dir_min), (e.max, e.dir_max)] {
        assert_close!(d.norm(), T::one());
        let v = g.pull_back(&d);
        let residual = h * v - g.metric() * v * lambda;
        assert_close!(residual.norm(), T::zero(), hscale);
    }
    // Free functions agree with the bundled geometry.
    assert_eq!(
        operators::gaussian_curvature(&jet).unwrap(),
        g.gaussian_curvature()
    );
    assert_eq!(
        operators::laplace_beltrami(&jet, &fj).unwrap(),
        g.laplacian(&fj)
    );
    let ops = g.field_operators(&fj);
    assert_close!(ops.laplacian, g.laplacian(&fj), fscale);
}

fn cubic_field<T: Real>(c: [f64; 3]) -> Polynomial3<T> {
    Polynomial3::new(vec![
        (lit(1.0), [0, 0, 0]),
        (lit(c[0]), [1, 0, 0]),
        (lit(c[1]), [0, 1, 1]),
        (lit(c[2]), [2, 0, 1]),
        (lit(0.5), [0, 0, 2]),
    ])
}

macro_rules! closed_form_tests {
    ($t:ty) => {
        proptest! {
            #![proptest_config(ProptestConfig::with_cases(64))]

            #[test]
            fn plane(o in vector(2.0), u in vector(1.0), v in vector(1.0), ab in unit_square(), c in vector(1.0)) {
                let (u, v) = (v3::<$t>(u), v3::<$t>(v));
                prop_assume!(u.cross(&v).norm() > 0.1 * u.norm() * v.norm() && u.norm() > 0.1 && v.norm() > 0.1);
                check_surface(&Plane::new(v3::<$t>(o), u, v), ab, &cubic_field(c));
            }

            #[test]
            fn sphere(s in dg_core::strategies::sphere::<$t>(), ab in unit_square(), c in vector(1.0)) {
                check_surface(&s, ab, &cubic_field(c));
            }

            #[test]
            fn cylinder(base in vector(2.0), r in 0.3..3.0f64, ab in unit_square(), c in vector(1.0)) {
                check_surface(&Cylinder::<$t>::new(v3(base), lit(r)), ab, &cubic_field(c));
            }

            #[test]
            fn torus(torus in dg_core::strategies::torus::<$t>(), ab in unit_square(), c in vector(1.0)) {
                check_surface(&torus, ab, &cubic_field(c));
            }

            #[test]
            fn ellipsoid(e in dg_core::strategies::ellipsoid::<$t>(), ab in unit_square(), c in vector(1.0)) {
                check_surface(&e, ab, &cubic_field(c));
            }

            #[test]
            fn monge_patches(o in vector(1.0), a in 0.1..2.0f64, b in 0.1..2.0f64, ab in unit_square(), c in vector(1.0)) {
                let origin = v3::<$t>(o);
                for height in [
                    HeightFunction::EllipticParaboloid { a: lit(a), b: lit(b) },
                    HeightFunction::EllipticParaboloid { a: lit(-a), b: lit(-b) },
                    HeightFunction::HyperbolicParaboloid { a: lit(a), b: lit(b) },
                    HeightFunction::MonkeySaddle { a: lit(a) },
                ] {
                    check_surface(&MongePatch::new(origin, height), ab, &cubic_field(c));
                }
            }

            #[test]
            fn helicoid(pitch in 0.2..2.0f64, ab in unit_square(), c in vector(1.0)) {
                check_surface(&Helicoid::<$t>::new(lit(pitch)), ab, &cubic_field(c));
            }
        }

        #[test]
        fn geodesic_distances_in_closed_form() {
            let sphere = Sphere::<$t>::new(Vector3::zeros(), lit(2.0));
            let pole = Vector2::new(lit(0.0), lit(0.0));
            let d = sphere.exact_geodesic_distance(pole, Vector2::new(lit(1.0), lit(0.3))).unwrap();
            assert_close!(d, lit::<$t>(2.0));
            let cyl = Cylinder::<$t>::new(Vector3::zeros(), lit(1.0));
            // Going around the short way across the seam.
            let a = Vector2::new(lit(3.0), lit(0.0));
            let b = Vector2::new(lit(-3.0), lit(0.0));
            let expected = (<$t as RealField>::two_pi() - lit::<$t>(6.0)).abs();
            assert_close!(cyl.exact_geodesic_distance(a, b).unwrap(), expected);
            let plane = Plane::<$t>::xy();
            assert_close!(plane.exact_geodesic_distance(pole, Vector2::new(lit(3.0), lit(4.0))).unwrap(), lit::<$t>(5.0));
        }
    };
}

for_each_real!(closed_form_tests);
