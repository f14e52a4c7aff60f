//! dg-core: local parametrizations and closed-form Riemannian operators.
#![deny(missing_docs)]

pub mod real;

pub use nalgebra::{Matrix2, Matrix3, Vector2, Vector3};
pub use real::{Real, epsilon, from_usize, lit, to_f64};
