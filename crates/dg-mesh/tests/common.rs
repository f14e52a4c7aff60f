//! Shared helpers: the tolerance rule and the per-scalar test instantiation.

use dg_core::{Real, epsilon, to_f64};

/// Round-off tolerance for a quantity of size `magnitude` computed in `ops` roundings:
/// `ops · ε_T · magnitude`. Every tolerance of the test suite comes from here.
pub fn round_off<T: Real>(magnitude: f64, ops: f64) -> f64 {
    ops * to_f64(epsilon::<T>()) * magnitude
}

/// Instantiates generic test functions `fn name<T: Real>()` once for `f32` and once for `f64`.
#[macro_export]
macro_rules! real_tests {
    ($($name:ident),* $(,)?) => {
        mod f32_tests {
            $( #[test] fn $name() { super::$name::<f32>() } )*
        }
        mod f64_tests {
            $( #[test] fn $name() { super::$name::<f64>() } )*
        }
    };
}
