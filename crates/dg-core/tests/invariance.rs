//! Invariance under reparametrization, rigid motion and scaling.

use crate::support::{rotation, unit_square, v3};
use crate::{assert_close, assert_close_vec, for_each_real};
use dg_core::strategies::{point_in, vector};
use dg_core::*;
use proptest::prelude::*;

macro_rules! invariance_tests {
    ($t:ty) => {
        proptest! {
            #![proptest_config(ProptestConfig::with_cases(64))]

            /// `x ∘ A` has the same K, H, normal, gradient, Laplacian and Hessian eigenvalues when
            /// `det A > 0`; with `det A < 0` the normal and H flip and the rest stays.
            #[test]
            fn affine_reparametrization(
                ab in unit_square(), m in [-2.0..2.0f64, -2.0..2.0f64, -2.0..2.0f64, -2.0..2.0f64],
                axes in [0.5..2.0f64, 0.5..2.0f64, 0.5..2.0f64], c in vector(1.0)
            ) {
                let a = Matrix2::<$t>::new(lit(m[0]), lit(m[1]), lit(m[2]), lit(m[3]));
                let det = to_f64(a.determinant());
                prop_assume!(det.abs() > 0.2);
                let surface = Ellipsoid::<$t>::new(Vector3::zeros(), v3(axes));
                let (s, t) = point_in(surface.sampling_domain(), ab);
                let inv = a.try_inverse().unwrap();
                // Choose the new parameters so that they land on (s, t).
                let origin = Vector2::new(s, t) - a * Vector2::new(lit(0.3), lit(-0.2));
                let re = Reparametrized::new(surface, AffineMap2::new(origin, a));
                let (u, v) = (lit::<$t>(0.3), lit::<$t>(-0.2));
                let field = Polynomial3::<$t>::new(vec![(lit(c[0]), [2, 0, 0]), (lit(c[1]), [0, 1, 1]), (lit(c[2]), [0, 0, 1])]);
                let (j0, j1) = (surface.jet(s, t), re.jet(u, v));
                let (g0, g1) = (JetGeometry::try_new(&j0).unwrap(), JetGeometry::try_new(&j1).unwrap());
                let (f0, f1) = (field.restrict(&j0), field.restrict(&j1));
                // Field jets transform by the chain rule, just like restriction does.
                assert_close!(f0.reparametrize(&a).f_st, f1.f_st, 10.0);
                let sign: $t = if det > 0.0 { lit(1.0) } else { lit(-1.0) };
                let cond = to_f64(a.norm() * inv.norm()).powi(2);
                assert_close_vec!(g1.normal(), g0.normal() * sign, cond);
                assert_close!(g1.gaussian_curvature(), g0.gaussian_curvature(), 4.0 * cond);
                assert_close!(g1.mean_curvature(), g0.mean_curvature() * sign, 2.0 * cond);
                assert_close_vec!(g1.gradient(&f1), g0.gradient(&f0), 4.0 * cond);
                assert_close!(g1.laplacian(&f1), g0.laplacian(&f0), 20.0 * cond);
                let (e0, e1) = (g0.hessian_eigen(&f0), g1.hessian_eigen(&f1));
                assert_close!(e1.min, e0.min, 20.0 * cond);
                assert_close!(e1.max, e0.max, 20.0 * cond);
            }

            /// A similarity `λR x + b`: vectors rotate, `K` scales by `1/λ²`, `H` by `1/λ`, and a
            /// field given on the parameters has gradient scaled by `1/λ` and Laplacian by `1/λ²`.
            #[test]
            fn rigid_motion_and_scale(
                ab in unit_square(), angles in vector(3.0), shift in vector(5.0), lambda in 0.2..5.0f64,
                big in 1.0..2.0f64, ratio in 0.2..0.7f64, d in [-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64]
            ) {
                let torus = Torus::<$t>::new(Vector3::zeros(), lit(big), lit(big * ratio));
                let rot = rotation::<$t>(angles[0], angles[1], angles[2]);
                let moved = Transformed::new(torus, rot, v3(shift), lit::<$t>(lambda));
                let (s, t) = point_in(torus.sampling_domain(), ab);
                let field = QuadraticField::new(d.map(lit::<$t>));
                let fj = field.field_jet(s, t);
                let (g0, g1) = (JetGeometry::try_new(&torus.jet(s, t)).unwrap(), JetGeometry::try_new(&moved.jet(s, t)).unwrap());
                let l: $t = lit(lambda);
                assert_close_vec!(g1.point(), moved.transform_point(&g0.point()), 10.0 * lambda);
                assert_close_vec!(g1.normal(), rot * g0.normal());
                assert_close!(g1.gaussian_curvature(), g0.gaussian_curvature() / (l * l), 1.0 / (lambda * lambda));
                assert_close!(g1.mean_curvature(), g0.mean_curvature() / l, 1.0 / lambda);
                let (p0, p1) = (g0.principal_curvatures(), g1.principal_curvatures());
                assert_close!(p1.k1, p0.k1 / l, 1.0 / lambda);
                assert_close!(p1.k2, p0.k2 / l, 1.0 / lambda);
                let fscale = 10.0 / lambda.min(1.0).powi(2);
                assert_close_vec!(g1.gradient(&fj), rot * g0.gradient(&fj) / l, fscale);
                assert_close!(g1.laplacian(&fj), g0.laplacian(&fj) / (l * l), fscale);
                let (e0, e1) = (g0.hessian_eigen(&fj), g1.hessian_eigen(&fj));
                assert_close!(e1.max, e0.max / (l * l), fscale);
                assert_close!(e1.min, e0.min / (l * l), fscale);
            }
        }
    };
}

for_each_real!(invariance_tests);
