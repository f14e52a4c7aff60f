//! Errors of the fitting crate.

use dg_core::OperatorError;
use dg_mesh::VertexId;
use thiserror::Error;

/// Why a vertex could not be fitted, an operator could not be evaluated at it, or a sparse solve
/// failed.
///
/// Fitting a whole mesh never aborts on one bad vertex: [`MeshFit`](crate::MeshFit) stores one
/// `Result<FitReport, FitError>` per vertex, and the failed vertex gets the constant quadric
/// `x(s, t) = v_i` and zero rows in the fitting matrix, so nothing downstream sees NaN.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum FitError {
    /// The vertex belongs to no face, so it has no neighbours and no parameter domain.
    /// Remove isolated vertices (see `dg_mesh::MeshReport::isolated_vertices`) or ignore them.
    #[error("{vertex} is isolated: it belongs to no face")]
    IsolatedVertex {
        /// The vertex.
        vertex: VertexId,
    },
    /// Every stencil point lies at the vertex itself in the parameter domain (all 1-ring
    /// neighbours coincide with the vertex), so there is no length scale to fit on. Happens on
    /// collapsed geometry; weld duplicate vertices first.
    #[error("{vertex}: every stencil point coincides with the vertex (zero 1-ring radius)")]
    DegenerateStencil {
        /// The vertex.
        vertex: VertexId,
    },
    /// A design-matrix entry or a fitted coefficient is not finite (a non-finite field value,
    /// or coordinates beyond the range of the scalar type). Caught before any decomposition.
    /// Check the field or rescale the input.
    #[error("{vertex}: non-finite value in the fit")]
    NonFinite {
        /// The vertex.
        vertex: VertexId,
    },
    /// The fitted quadric is degenerate at the vertex (`x_s × x_t ≈ 0`), so normal, curvature
    /// and the differential operators are undefined there. Happens when the pseudo-inverse had
    /// rank < 2 in its linear part, for example a stencil on one line.
    #[error("{vertex}: operator undefined on the fitted quadric: {source}")]
    Operator {
        /// The vertex.
        vertex: VertexId,
        /// What the closed-form operator reported.
        source: OperatorError,
    },
    /// The vertex fit itself failed earlier (its report entry holds the reason), so operators
    /// at it are undefined.
    #[error("{vertex} has no fit (see its report entry)")]
    Unfitted {
        /// The vertex.
        vertex: VertexId,
    },
    /// A sparse linear system could not be factorised or solved (structurally or numerically
    /// singular). For a Poisson problem on a closed surface pin or border the system (see
    /// [`solve_poisson`](crate::solve_poisson)).
    #[error("sparse solve failed: {reason}")]
    Solve {
        /// What faer reported.
        reason: String,
    },
    /// A sparse solve produced a non-finite value (a numerically singular system).
    #[error("sparse solve produced a non-finite value")]
    NonFiniteSolution,
    /// A per-vertex slice (field values, weights) or a vector does not have the length the
    /// mesh or the matrix needs. Pass one value per vertex (or per column).
    #[error("{what} has {found} entries, {expected} expected")]
    LengthMismatch {
        /// Which input.
        what: &'static str,
        /// The length needed.
        expected: usize,
        /// The length given.
        found: usize,
    },
    /// A combination of [`FitOptions`](crate::FitOptions) that no fit implements (see
    /// [`FitOptions::validate`](crate::FitOptions::validate)). Start from a preset.
    #[error("invalid fit options: {reason}")]
    InvalidOptions {
        /// What is wrong.
        reason: &'static str,
    },
    /// A preset name that is none of `jet4`, `jet3`, `quadric`, `paper`.
    #[error("unknown fit preset `{name}` (expected jet4, jet3, quadric or paper)")]
    UnknownPreset {
        /// The name given.
        name: String,
    },
}
