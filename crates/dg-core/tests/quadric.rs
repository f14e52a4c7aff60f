//! Quadrics: closed-form affine composition against direct evaluation, jets, blending.

use crate::support::v3;
use crate::{assert_close, assert_close_vec, for_each_real};
use dg_core::*;
use proptest::prelude::*;

fn coefficients() -> impl Strategy<Value = [[f64; 3]; 6]> {
    dg_core::strategies::quadric_coefficients(2.0)
}

fn map<T: Real>(m: [f64; 6]) -> AffineMap2<T> {
    AffineMap2::new(
        Vector2::new(lit(m[0]), lit(m[1])),
        Matrix2::new(lit(m[2]), lit(m[3]), lit(m[4]), lit(m[5])),
    )
}

macro_rules! quadric_tests {
    ($t:ty) => {
        proptest! {
            #![proptest_config(ProptestConfig::with_cases(128))]

            #[test]
            fn composition_equals_evaluation_of_the_composite(
                c in coefficients(), m in [-2.0..2.0f64, -2.0..2.0, -2.0..2.0, -2.0..2.0, -2.0..2.0, -2.0..2.0],
                uv in [-1.0..1.0f64, -1.0..1.0]
            ) {
                let q = Quadric::new(c.map(v3::<$t>));
                let a = map::<$t>(m);
                let composed = q.compose_affine(&a);
                let uv = Vector2::new(lit::<$t>(uv[0]), lit(uv[1]));
                let st = a.apply(uv);
                let scale = 100.0;
                assert_close_vec!(composed.eval(uv.x, uv.y), q.eval(st.x, st.y), scale);
                // Derivatives follow the chain rule.
                let direct = q.jet(st.x, st.y).reparametrize(&a.linear);
                let j = composed.jet(uv.x, uv.y);
                assert_close_vec!(j.x_s, direct.x_s, scale);
                assert_close_vec!(j.x_t, direct.x_t, scale);
                assert_close_vec!(j.x_ss, direct.x_ss, scale);
                assert_close_vec!(j.x_st, direct.x_st, scale);
                assert_close_vec!(j.x_tt, direct.x_tt, scale);
                // The scalar field composes the same way.
                let f = QuadraticField::new(c.map(|v| lit::<$t>(v[0])));
                assert_close!(f.compose_affine(&a).eval(uv.x, uv.y), f.eval(st.x, st.y), scale);
                let fd = f.field_jet(st.x, st.y).reparametrize(&a.linear);
                let fj = f.compose_affine(&a).field_jet(uv.x, uv.y);
                assert_close!(fj.f_s, fd.f_s, scale);
                assert_close!(fj.f_st, fd.f_st, scale);
            }

            #[test]
            fn blending_is_linear_in_the_coefficients(
                c0 in coefficients(), c1 in coefficients(), c2 in coefficients(), w in [0.0..1.0f64, 0.0..1.0f64],
                st in [-1.0..1.0f64, -1.0..1.0]
            ) {
                let q = [c0, c1, c2].map(|c| Quadric::new(c.map(v3::<$t>)));
                let weights = [lit::<$t>(1.0 - w[0] - w[1]), lit(w[0]), lit(w[1])];
                let blended = Quadric::blend3(weights, [&q[0], &q[1], &q[2]]);
                let general = Quadric::linear_combination(&[(weights[0], &q[0]), (weights[1], &q[1]), (weights[2], &q[2])]);
                let (s, t) = (lit::<$t>(st[0]), lit::<$t>(st[1]));
                let expected = q[0].eval(s, t) * weights[0] + q[1].eval(s, t) * weights[1] + q[2].eval(s, t) * weights[2];
                assert_close_vec!(blended.eval(s, t), expected, 10.0);
                assert_close_vec!(general.eval(s, t), expected, 10.0);
            }

            /// The quadric with the coefficients of the paraboloid graph is that Monge patch.
            #[test]
            fn quadric_reproduces_a_paraboloid_graph(a in -2.0..2.0f64, b in -2.0..2.0f64, st in [-1.0..1.0f64, -1.0..1.0]) {
                let z = Vector3::<$t>::zeros();
                let q = Quadric::new([z, Vector3::x(), Vector3::y(), Vector3::z() * lit::<$t>(a / 2.0), z, Vector3::z() * lit::<$t>(b / 2.0)]);
                let graph = MongePatch::new(z, HeightFunction::EllipticParaboloid { a: lit::<$t>(a), b: lit(b) });
                let (s, t) = (lit::<$t>(st[0]), lit::<$t>(st[1]));
                let (jq, jg) = (q.jet(s, t), graph.jet(s, t));
                assert_close_vec!(jq.x, jg.x);
                assert_close_vec!(jq.x_s, jg.x_s);
                assert_close_vec!(jq.x_tt, jg.x_tt);
                assert_close!(JetGeometry::try_new(&jq).unwrap().gaussian_curvature(), graph.exact_gaussian_curvature(s, t), 4.0);
            }
        }

        #[test]
        fn symmetric_eigen_solves_the_eigen_equation() {
            for (a, b, c) in [(2.0, 1.0, 2.0), (1.0, 0.0, 1.0), (-3.0, 0.5, 7.0), (1e-3, -4.0, 0.0), (5.0, 0.0, -5.0)] {
                let m = Matrix2::<$t>::new(lit(a), lit(b), lit(b), lit(c));
                let e = symmetric_eigen2(&m);
                assert!(e.max >= e.min);
                assert_close_vec!((m * e.v_max).push(lit(0.0)), (e.v_max * e.max).push(lit(0.0)), 10.0);
                assert_close_vec!((m * e.v_min).push(lit(0.0)), (e.v_min * e.min).push(lit(0.0)), 10.0);
                assert_close!(e.v_max.norm(), lit::<$t>(1.0));
            }
        }
    };
}

for_each_real!(quadric_tests);
