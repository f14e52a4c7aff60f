//! Polynomial height patches and fields against independent truth: the analytic Monge patches,
//! polynomials differentiated by `Polynomial3` (power rule in R³), rigid motions of the frame,
//! and a change of the basis scale.

use crate::support::{rotation, v3};
use crate::{assert_close, assert_close_vec, for_each_real};
use dg_core::strategies::vector;
use dg_core::*;
use proptest::prelude::*;

/// `z(s, t) = Σ c_k s^a t^b` (unscaled) as a polynomial in (x, y) of R³.
fn as_polynomial3<T: Real>(c: &[f64]) -> Polynomial3<T> {
    Polynomial3::new(
        c.iter()
            .zip(EXPONENTS)
            .map(|(&ck, (a, b))| (lit(ck), [u32::from(a), u32::from(b), 0]))
            .collect(),
    )
}

/// Coefficients of the same polynomial in the monomials of scale `h`: `c_k h^(a+b)`.
fn scaled<T: Real>(c: &[f64], h: f64) -> [T; MAX_MONOMIALS] {
    let mut out = [T::zero(); MAX_MONOMIALS];
    for (k, (&ck, (a, b))) in c.iter().zip(EXPONENTS).enumerate() {
        out[k] = lit(ck * h.powi(i32::from(a + b)));
    }
    out
}

fn identity_frame<T: Real>() -> [Vector3<T>; 3] {
    [Vector3::x(), Vector3::y(), Vector3::z()]
}

fn coefficients() -> impl Strategy<Value = Vec<f64>> {
    dg_core::strategies::coefficients(MAX_MONOMIALS, 1.0)
}

macro_rules! polynomial_tests {
    ($t:ty) => {
        proptest! {
            #![proptest_config(ProptestConfig::with_cases(64))]

            /// Degrees 2–4: the jet of the height patch equals the derivatives of the same
            /// polynomial taken by `Polynomial3` (chain of power rules in R³).
            #[test]
            fn height_jet_is_the_polynomial_jet(
                c in coefficients(), degree in 2usize..=4, h in 0.1..10.0f64,
                st in [-1.0..1.0f64, -1.0..1.0]
            ) {
                let k = n_monomials(degree);
                let c = &c[..k];
                let basis = MonomialBasis::<$t>::new(degree, lit(h));
                let patch = HeightPatch::new(Vector3::zeros(), identity_frame(), basis,
                                             scaled::<$t>(c, h));
                let z = as_polynomial3::<$t>(c);
                let (s, t) = (lit::<$t>(st[0]), lit::<$t>(st[1]));
                let p = Vector3::new(s, t, lit::<$t>(0.0));
                let jet = patch.jet(s, t);
                let scale = 10.0;
                assert_close!(jet.x.z, z.derivative(&p, [0, 0, 0]), scale);
                assert_close!(jet.x_s.z, z.derivative(&p, [1, 0, 0]), scale);
                assert_close!(jet.x_t.z, z.derivative(&p, [0, 1, 0]), scale);
                assert_close!(jet.x_ss.z, z.derivative(&p, [2, 0, 0]), 10.0 * scale);
                assert_close!(jet.x_st.z, z.derivative(&p, [1, 1, 0]), 10.0 * scale);
                assert_close!(jet.x_tt.z, z.derivative(&p, [0, 2, 0]), 10.0 * scale);
                assert_close_vec!(Vector3::new(jet.x.x, jet.x.y, lit::<$t>(0.0)), p);
                // A field with the same coefficients has the same jet plus its value.
                let f = PolynomialField::new(lit(0.25), basis, patch.coeffs);
                let fj = f.field_jet(s, t);
                assert_close!(fj.f, jet.x.z + lit::<$t>(0.25), scale);
                assert_close!(fj.f_st, jet.x_st.z, 10.0 * scale);
            }

            /// The analytic Monge patches (closed-form K and H) as height patches.
            #[test]
            fn height_patch_curvature_matches_monge_closed_forms(
                a in 0.2..2.0f64, b in 0.2..2.0f64, h in 0.1..10.0f64,
                st in [-0.8..0.8f64, -0.8..0.8], kind in 0usize..3
            ) {
                let (height, c): (HeightFunction<$t>, Vec<f64>) = match kind {
                    0 => (HeightFunction::EllipticParaboloid { a: lit(a), b: lit(b) },
                          vec![0.0, 0.0, a / 2.0, 0.0, b / 2.0]),
                    1 => (HeightFunction::HyperbolicParaboloid { a: lit(a), b: lit(b) },
                          vec![0.0, 0.0, a / 2.0, 0.0, -b / 2.0]),
                    _ => (HeightFunction::MonkeySaddle { a: lit(a) },
                          vec![0.0, 0.0, 0.0, 0.0, 0.0, a, 0.0, -3.0 * a, 0.0]),
                };
                let degree = if kind == 2 { 3 } else { 2 };
                let monge = MongePatch::new(Vector3::zeros(), height);
                let patch = HeightPatch::new(Vector3::zeros(), identity_frame(),
                                             MonomialBasis::new(degree, lit(h)), scaled::<$t>(&c, h));
                let (s, t) = (lit::<$t>(st[0]), lit::<$t>(st[1]));
                let g = JetGeometry::try_new(&patch.jet(s, t)).unwrap();
                let kscale = 10.0 * (a + b).powi(2);
                assert_close!(g.gaussian_curvature(), monge.exact_gaussian_curvature(s, t), kscale);
                assert_close!(g.mean_curvature(), monge.exact_mean_curvature(s, t), kscale);
                assert_close_vec!(g.normal(), monge.exact_normal(s, t), kscale);
            }

            /// A rigid motion of the frame and origin moves the patch rigidly: scalars are
            /// unchanged, vectors rotate.
            #[test]
            fn rigid_motion_of_the_frame(
                c in coefficients(), angles in [-3.0..3.0f64, -3.0..3.0, -3.0..3.0],
                o in vector(5.0), st in [-0.5..0.5f64, -0.5..0.5]
            ) {
                let basis = MonomialBasis::<$t>::new(4, lit(0.7));
                let r = rotation::<$t>(angles[0], angles[1], angles[2]);
                let base = HeightPatch::new(Vector3::zeros(), identity_frame(), basis, scaled::<$t>(&c, 0.7));
                let frame = identity_frame::<$t>().map(|e| r * e);
                let moved = HeightPatch::new(v3(o), frame, basis, base.coeffs);
                let (s, t) = (lit::<$t>(st[0]), lit::<$t>(st[1]));
                let g0 = JetGeometry::try_new(&base.jet(s, t)).unwrap();
                let g1 = JetGeometry::try_new(&moved.jet(s, t)).unwrap();
                let scale = 100.0;
                assert_close!(g1.gaussian_curvature(), g0.gaussian_curvature(), scale);
                assert_close!(g1.mean_curvature(), g0.mean_curvature(), scale);
                assert_close_vec!(g1.normal(), r * g0.normal(), scale);
                assert_close_vec!(moved.point(s, t), r * base.point(s, t) + v3(o), scale);
            }

            /// The scale of the basis is a reparametrization of the coefficients only: the same
            /// polynomial in two scales has the same jet.
            #[test]
            fn basis_scale_changes_coefficients_not_jets(
                c in coefficients(), h1 in 0.1..10.0f64, h2 in 0.1..10.0f64,
                st in [-1.0..1.0f64, -1.0..1.0]
            ) {
                let f1 = PolynomialField::new(lit(1.0), MonomialBasis::<$t>::new(4, lit(h1)), scaled::<$t>(&c, h1));
                let f2 = PolynomialField::new(lit(1.0), MonomialBasis::<$t>::new(4, lit(h2)), scaled::<$t>(&c, h2));
                let (s, t) = (lit::<$t>(st[0]), lit::<$t>(st[1]));
                let (j1, j2) = (f1.field_jet(s, t), f2.field_jet(s, t));
                let scale = 100.0;
                assert_close!(j1.f, j2.f, scale);
                assert_close!(j1.f_s, j2.f_s, scale);
                assert_close!(j1.f_t, j2.f_t, scale);
                assert_close!(j1.f_ss, j2.f_ss, scale);
                assert_close!(j1.f_st, j2.f_st, scale);
                assert_close!(j1.f_tt, j2.f_tt, scale);
            }
        }

        #[test]
        fn lower_degrees_ignore_higher_coefficients() {
            let c = [lit::<$t>(1.0); MAX_MONOMIALS];
            let f = PolynomialField::new(lit::<$t>(0.0), MonomialBasis::new(2, lit::<$t>(1.0)), c);
            assert!(f.coeffs[5..].iter().all(|&x| x == lit::<$t>(0.0)));
            let two = lit::<$t>(2.0);
            // f = s + t + s² + st + t² at (2, 0): 2 + 4.
            assert_eq!(f.value(two, lit::<$t>(0.0)), lit(6.0));
            assert_eq!(MonomialBasis::<$t>::new(7, two).degree(), MAX_DEGREE);
            assert_eq!(MonomialBasis::<$t>::new(3, -two).scale(), lit::<$t>(1.0));
        }

        #[test]
        fn patch_enum_dispatches() {
            let h = HeightPatch::new(Vector3::zeros(), identity_frame::<$t>(),
                                     MonomialBasis::new(3, lit(2.0)), [lit::<$t>(0.0); MAX_MONOMIALS]);
            let p = Patch::from(h);
            assert_eq!(p.jet(lit(0.5), lit(0.25)), h.jet(lit(0.5), lit(0.25)));
            assert_eq!(p.field_basis().len(), 9);
            assert_eq!(Patch::<$t>::constant(Vector3::x()).origin(), Vector3::x());
            assert!(JetGeometry::try_new(&Patch::<$t>::constant(Vector3::x()).jet(lit::<$t>(0.0), lit::<$t>(0.0))).is_err());
        }
    };
}

for_each_real!(polynomial_tests);
