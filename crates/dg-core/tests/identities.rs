//! Identities: Δ1 = 0, Δx = −2Hn, div ∇f = Δf, spherical harmonics are eigenfunctions.

use crate::support::{unit_square, v3};
use crate::{assert_close, for_each_real};
use dg_core::strategies::{point_in, vector};
use dg_core::*;
use proptest::prelude::*;

/// A surface sampler: parameters in [0,1]² to a jet and a curvature scale.
type Sampler<T> = Box<dyn Fn(f64, f64) -> (SurfaceJet<T>, f64)>;

fn surfaces<T: Real>(center: Vector3<T>, r: T) -> Vec<Sampler<T>> {
    let torus = Torus::new(center, r * lit(2.0), r * lit(0.7));
    let ellipsoid = Ellipsoid::new(center, Vector3::new(r, r * lit(1.5), r * lit(0.6)));
    let saddle = MongePatch::new(center, HeightFunction::MonkeySaddle { a: r });
    let helicoid = Helicoid::new(r);
    vec![
        Box::new(move |a, b| {
            let (s, t) = point_in(torus.sampling_domain(), (a, b));
            (torus.jet(s, t), 1.0 / to_f64(r))
        }),
        Box::new(move |a, b| {
            let (s, t) = point_in(ellipsoid.sampling_domain(), (a, b));
            (ellipsoid.jet(s, t), 10.0 / to_f64(r))
        }),
        Box::new(move |a, b| {
            let (s, t) = point_in(saddle.sampling_domain(), (a, b));
            (saddle.jet(s, t), 10.0 * to_f64(r))
        }),
        Box::new(move |a, b| {
            let (s, t) = point_in(helicoid.sampling_domain(), (a, b));
            (helicoid.jet(s, t), 1.0 / to_f64(r))
        }),
    ]
}

macro_rules! identity_tests {
    ($t:ty) => {
        proptest! {
            #![proptest_config(ProptestConfig::with_cases(48))]

            #[test]
            fn laplacian_of_constant_vanishes_and_of_position_is_minus_2hn(
                center in vector(1.0), r in 0.5..2.0f64, ab in unit_square(), value in -5.0..5.0f64
            ) {
                for surface in surfaces::<$t>(v3(center), lit(r)) {
                    let (jet, scale) = surface(ab.0, ab.1);
                    let g = JetGeometry::try_new(&jet).unwrap();
                    assert_close!(g.laplacian(&FieldJet::constant(lit::<$t>(value))), lit::<$t>(0.0), scale);
                    let expected = -g.normal() * (g.mean_curvature() * lit::<$t>(2.0));
                    for axis in 0..3 {
                        let mut e = [0u32; 3];
                        e[axis] = 1;
                        let coordinate = Polynomial3::<$t>::new(vec![(lit(1.0), e)]);
                        let f = coordinate.restrict(&jet);
                        assert_close!(g.laplacian(&f), expected[axis], scale * scale);
                    }
                }
            }

            #[test]
            fn divergence_of_gradient_is_laplacian(
                center in vector(1.0), r in 0.5..2.0f64, ab in unit_square(), c in vector(1.0)
            ) {
                let field = Polynomial3::<$t>::new(vec![
                    (lit(c[0]), [2, 0, 0]), (lit(c[1]), [1, 1, 1]), (lit(c[2]), [0, 0, 3]), (lit(1.0), [0, 1, 0]),
                ]);
                for surface in surfaces::<$t>(v3(center), lit(r)) {
                    let (jet, scale) = surface(ab.0, ab.1);
                    let g = JetGeometry::try_new(&jet).unwrap();
                    let f = field.restrict(&jet);
                    let fscale = scale * scale * (1.0 + to_f64(field.hessian(&jet.x).norm() + field.gradient(&jet.x).norm()));
                    let div = g.divergence(&g.gradient_components(&f));
                    assert_close!(div, g.laplacian(&f), fscale);
                }
            }

            #[test]
            fn spherical_harmonics_are_eigenfunctions(r in 0.3..3.0f64, ab in unit_square(), l in 1u32..=4) {
                let sphere = Sphere::<$t>::new(Vector3::zeros(), lit(r));
                let (s, t) = point_in(sphere.sampling_domain(), ab);
                let jet = sphere.jet(s, t);
                let g = JetGeometry::try_new(&jet).unwrap();
                let eigenvalue = -lit::<$t>(f64::from(l * (l + 1))) / lit::<$t>(r * r);
                let (re, im) = Polynomial3::<$t>::harmonic_re_im(l);
                for y in [re, im, Polynomial3::harmonic_with_z(l)] {
                    let f = y.restrict(&jet);
                    let scale = to_f64(eigenvalue.abs()) * r.powi(l as i32) * 2f64.powi(l as i32);
                    assert_close!(g.laplacian(&f), eigenvalue * f.f, scale);
                }
            }
        }
    };
}

for_each_real!(identity_tests);
