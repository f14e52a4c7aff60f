//! Shared helpers: tolerances, the f32/f64 test macro.

use dg_core::{Real, epsilon, to_f64};

/// Tolerance for results exact in exact arithmetic: `64 κ ε · scale`, with `κ` the largest
/// condition number of the fits involved (the pseudo-inverse amplifies round-off by κ).
pub fn exact_tol<T: Real>(condition: f64, scale: f64) -> f64 {
    64.0 * condition.max(1.0) * to_f64(epsilon::<T>()) * scale.max(1.0)
}

pub fn mean_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).sum::<f64>() / a.len() as f64
}

/// Observed orders `log(e_k / e_{k+1}) / log(h_k / h_{k+1})` of a ladder.
pub fn orders(h: &[f64], e: &[f64]) -> Vec<f64> {
    (1..e.len())
        .map(|k| (e[k - 1] / e[k]).ln() / (h[k - 1] / h[k]).ln())
        .collect()
}

/// Instantiates a test module once per scalar type (`R` is the scalar inside).
#[macro_export]
macro_rules! for_each_real {
    ($name:ident { $($body:item)* }) => {
        mod $name {
            mod f32 {
                #[allow(unused_imports)]
                use super::super::*;
                #[allow(dead_code)]
                type R = f32;
                $($body)*
            }
            mod f64 {
                #[allow(unused_imports)]
                use super::super::*;
                #[allow(dead_code)]
                type R = f64;
                $($body)*
            }
        }
    };
}
