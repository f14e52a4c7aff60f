//! The one scalar trait of the workspace.

use nalgebra::RealField;

/// The scalar type of every numeric routine in the workspace.
///
/// Blanket-implemented for every `nalgebra::RealField + Copy + Send + Sync`, so `f32` and `f64`
/// are both first-class. Do not add `num_traits::Float` as a second bound: both traits define
/// `sqrt`, `abs`, … and calls become ambiguous.
pub trait Real: RealField + Copy + Send + Sync {}

impl<T: RealField + Copy + Send + Sync> Real for T {}

/// Converts an `f64` literal to the scalar type `T` (rounding for `f32`).
///
/// ```
/// use dg_core::lit;
/// let half: f32 = lit(0.5);
/// assert_eq!(half, 0.5f32);
/// ```
#[inline(always)]
pub fn lit<T: Real>(value: f64) -> T {
    nalgebra::convert(value)
}

/// Converts a scalar back to `f64` (exact for `f32` and `f64`).
#[inline(always)]
pub fn to_f64<T: Real>(value: T) -> f64 {
    nalgebra::try_convert(value).unwrap_or(f64::NAN)
}

/// Converts a count or index to the scalar type.
#[inline(always)]
pub fn from_usize<T: Real>(value: usize) -> T {
    lit(value as f64)
}

/// Machine epsilon of `T`.
#[inline(always)]
pub fn epsilon<T: Real>() -> T {
    T::default_epsilon()
}
