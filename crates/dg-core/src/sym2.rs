//! Eigen-decomposition of symmetric 2×2 matrices in closed form.

use crate::{Matrix2, Real, Vector2};

/// Eigenvalues `max ≥ min` of a symmetric 2×2 matrix with unit eigenvectors.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SymmetricEigen2<T: Real> {
    /// The larger eigenvalue.
    pub max: T,
    /// The smaller eigenvalue.
    pub min: T,
    /// Unit eigenvector of `max`.
    pub v_max: Vector2<T>,
    /// Unit eigenvector of `min`: `v_max` turned by +90°.
    pub v_min: Vector2<T>,
}

/// Eigen-decomposition of the symmetric matrix `[[a, b], [b, c]]` (only the upper triangle of `m`
/// is read).
///
/// Uses `λ = (a+c)/2 ± hypot((a−c)/2, b)` and picks, for the eigenvector, the expression without
/// cancellation; for an isotropic matrix any direction is an eigenvector and `(1, 0)` is returned.
///
/// ```
/// use dg_core::{Matrix2, symmetric_eigen2};
/// let e = symmetric_eigen2(&Matrix2::new(2.0f64, 1.0, 1.0, 2.0));
/// assert!((e.max - 3.0).abs() < 1e-15 && (e.min - 1.0).abs() < 1e-15);
/// ```
pub fn symmetric_eigen2<T: Real>(m: &Matrix2<T>) -> SymmetricEigen2<T> {
    let two = T::one() + T::one();
    let (a, b, c) = (m[(0, 0)], m[(0, 1)], m[(1, 1)]);
    let mean = (a + c) / two;
    let half_diff = (a - c) / two;
    let radius = half_diff.hypot(b);
    let raw = if half_diff >= T::zero() {
        Vector2::new(half_diff + radius, b)
    } else {
        Vector2::new(b, radius - half_diff)
    };
    let norm = raw.norm();
    let v_max = if norm > T::zero() {
        raw / norm
    } else {
        Vector2::new(T::one(), T::zero())
    };
    SymmetricEigen2 {
        max: mean + radius,
        min: mean - radius,
        v_max,
        v_min: Vector2::new(-v_max.y, v_max.x),
    }
}
