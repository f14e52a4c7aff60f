//! Shared tolerances and strategies.

use dg_core::{Matrix3, Real, Vector3, lit, to_f64};
use proptest::prelude::*;

/// Relative tolerance `4096 ε` (≈ 9e-13 for f64, 5e-4 for f32): closed-form operators on exact
/// jets lose a few hundred ulps through trigonometry, divisions by det G and 2×2 eigen-solves.
pub fn tol<T: Real>() -> f64 {
    4096.0 * to_f64(T::default_epsilon())
}

/// `|a − b| ≤ tol · max(1, |a|, |b|, scale)`.
pub fn close<T: Real>(a: T, b: T, scale: f64) -> bool {
    let (a, b) = (to_f64(a), to_f64(b));
    (a - b).abs() <= tol::<T>() * a.abs().max(b.abs()).max(scale).max(1.0)
}

/// Componentwise [`close`] for 3D vectors.
pub fn close_vec<T: Real>(a: &Vector3<T>, b: &Vector3<T>, scale: f64) -> bool {
    (0..3).all(|i| close(a[i], b[i], scale))
}

/// Asserts [`close`] with a readable message.
#[macro_export]
macro_rules! assert_close {
    ($a:expr, $b:expr) => {
        assert_close!($a, $b, 1.0)
    };
    ($a:expr, $b:expr, $scale:expr) => {{
        let (a, b) = ($a, $b);
        assert!(
            $crate::support::close(a, b, $scale),
            "{} = {:?} vs {} = {:?}",
            stringify!($a),
            a,
            stringify!($b),
            b
        );
    }};
}

/// Asserts [`close_vec`] with a readable message.
#[macro_export]
macro_rules! assert_close_vec {
    ($a:expr, $b:expr) => {
        assert_close_vec!($a, $b, 1.0)
    };
    ($a:expr, $b:expr, $scale:expr) => {{
        let (a, b) = ($a, $b);
        assert!(
            $crate::support::close_vec(&a, &b, $scale),
            "{} = {:?} vs {} = {:?}",
            stringify!($a),
            a,
            stringify!($b),
            b
        );
    }};
}

/// A rotation matrix from three angles (ZYX Euler).
pub fn rotation<T: Real>(a: f64, b: f64, c: f64) -> Matrix3<T> {
    let r = nalgebra::Rotation3::from_euler_angles(a, b, c);
    r.matrix().map(lit)
}

/// A point of `[0, 1]²`, mapped into a surface's sampling box by
/// [`dg_core::strategies::point_in`].
pub fn unit_square() -> impl Strategy<Value = (f64, f64)> {
    (0.0..1.0f64, 0.0..1.0f64)
}

/// Converts an array to a vector of `T`.
pub fn v3<T: Real>(a: [f64; 3]) -> Vector3<T> {
    Vector3::new(lit(a[0]), lit(a[1]), lit(a[2]))
}

/// Instantiates a test module once for `f32` and once for `f64`.
#[macro_export]
macro_rules! for_each_real {
    ($body:ident) => {
        mod f32_tests {
            #[allow(unused_imports)]
            use super::*;
            $body!(f32);
        }
        mod f64_tests {
            #[allow(unused_imports)]
            use super::*;
            $body!(f64);
        }
    };
}
