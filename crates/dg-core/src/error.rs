//! Errors of the closed-form operators.

use thiserror::Error;

/// Why an operator could not be evaluated on a jet.
///
/// Operators never return NaN for a bad jet: they return one of these values instead, so that the
/// caller can see where the parametrization breaks down.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
#[non_exhaustive]
pub enum OperatorError {
    /// The tangent vectors `x_s`, `x_t` are (nearly) parallel or zero, so the metric is singular
    /// and there is no normal. `sin_angle` is `|x_s × x_t| / (|x_s| |x_t|)` (0 for a zero vector).
    /// Happens at the poles of a latitude–longitude sphere, on a collapsed quadric, or for a
    /// blended patch whose three corner patches disagree wildly. Evaluate nearby or fix the input.
    #[error("degenerate jet: x_s and x_t are (nearly) parallel, sin(angle) = {sin_angle:e}")]
    DegenerateJet {
        /// `|x_s × x_t| / (|x_s| |x_t|)`, or 0 when a tangent vector vanishes.
        sin_angle: f64,
    },
    /// A jet component (surface or field) is not finite.
    #[error("non-finite value in the jet")]
    NonFinite,
}
