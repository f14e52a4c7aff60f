//! Degenerate jets give an error value, never NaN.

use crate::for_each_real;
use dg_core::*;

macro_rules! degenerate_tests {
    ($t:ty) => {
        #[test]
        fn parallel_or_zero_tangents_are_errors() {
            let z = Vector3::<$t>::zeros();
            let e = Vector3::<$t>::x();
            for (x_s, x_t) in [(z, e), (e, z), (e, e * lit::<$t>(-2.0)), (z, z)] {
                let jet = SurfaceJet {
                    x: z,
                    x_s,
                    x_t,
                    x_ss: e,
                    x_st: z,
                    x_tt: e,
                };
                assert!(matches!(
                    JetGeometry::try_new(&jet),
                    Err(OperatorError::DegenerateJet { .. })
                ));
                assert!(operators::mean_curvature(&jet).is_err());
                assert!(operators::laplace_beltrami(&jet, &FieldJet::constant(lit(1.0))).is_err());
            }
        }

        #[test]
        fn sphere_pole_is_degenerate_not_nan() {
            let sphere = Sphere::<$t>::new(Vector3::zeros(), lit(1.0));
            let err = JetGeometry::try_new(&sphere.jet(lit(0.0), lit(0.3))).unwrap_err();
            assert!(
                matches!(err, OperatorError::DegenerateJet { .. }),
                "{err:?}"
            );
        }

        #[test]
        fn non_finite_inputs_are_errors() {
            let sphere = Sphere::<$t>::new(Vector3::zeros(), lit(1.0));
            let mut jet = sphere.jet(lit(1.0), lit(0.3));
            jet.x_st.y = <$t>::NAN;
            assert_eq!(
                JetGeometry::try_new(&jet).unwrap_err(),
                OperatorError::NonFinite
            );
            let good = sphere.jet(lit(1.0), lit(0.3));
            let mut f = FieldJet::constant(lit::<$t>(1.0));
            f.f_tt = <$t>::INFINITY;
            assert_eq!(
                operators::gradient(&good, &f).unwrap_err(),
                OperatorError::NonFinite
            );
        }
    };
}

for_each_real!(degenerate_tests);
