//! The error type of mesh-blend.

use dg_core::OperatorError;
use dg_mesh::{FaceId, MeshError, VertexId};
use thiserror::Error;

/// Why a blended (or linear baseline) evaluation, an assembly or a sampling could not be done.
///
/// Evaluation never returns NaN: a point whose blended patch is degenerate gets one of these
/// values instead, and batch functions report one result per point.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum BlendError {
    /// A per-vertex input (quadrics, fields, values) does not have one entry per vertex.
    /// Pass exactly one quadric / field / value per vertex of the mesh.
    #[error("{what} has {found} entries, the mesh has {expected} vertices")]
    LengthMismatch {
        /// Which input.
        what: &'static str,
        /// Number of entries given.
        found: usize,
        /// Number of vertices of the mesh.
        expected: usize,
    },
    /// The face-corner coordinate table was built for a mesh with another number of faces.
    #[error("the corner coordinate table has {found} faces, the mesh has {expected}")]
    CornerTableMismatch {
        /// Faces in the table.
        found: usize,
        /// Faces in the mesh.
        expected: usize,
    },
    /// A surface point names a face that is not in the mesh (it belongs to another mesh).
    #[error("{face} is not a face of the mesh ({n_faces} faces)")]
    FaceOutOfRange {
        /// The face of the point.
        face: FaceId,
        /// Number of faces of the mesh.
        n_faces: usize,
    },
    /// A barycentric weight or a domain coordinate is not finite.
    #[error("non-finite input at {face}")]
    NonFinite {
        /// The face of the point.
        face: FaceId,
    },
    /// The face has zero area, so the triangle frame (s-axis, normal) is undefined.
    #[error("{face} is degenerate (zero area or zero-length first edge): no triangle frame")]
    DegenerateFace {
        /// The degenerate face.
        face: FaceId,
    },
    /// The quadric of a corner is degenerate at the mapped point (`x_s × x_t ≈ 0`, or the
    /// radial direction has zero image `J p̃ = 0`), so the frame `T0` does not exist.
    #[error("the quadric of {vertex} is degenerate at the image of a point of {face}")]
    DegenerateCorner {
        /// The face of the point.
        face: FaceId,
        /// The corner whose quadric failed.
        vertex: VertexId,
    },
    /// The blended patch (or a vertex patch, for the linear baseline) has no tangent plane at
    /// the point; `source` says why. Evaluate elsewhere or fix the vertex quadrics.
    #[error("degenerate patch at a point of {face}: {source}")]
    DegeneratePatch {
        /// The face of the point.
        face: FaceId,
        /// The operator error of the jet.
        source: OperatorError,
    },
    /// Linear baseline: a vertex normal points against the face normal, so it cannot be rotated
    /// into the face plane (the minimal rotation is undefined).
    #[error("the normal of {vertex} is opposite to the normal of {face}")]
    OppositeNormals {
        /// The face.
        face: FaceId,
        /// The vertex.
        vertex: VertexId,
    },
    /// A corner's patch is a log-map quadric but no polar coordinates were given to place the
    /// other corners in its domain. Pass the fit's polar coordinates.
    #[error("the quadric of {vertex} needs polar coordinates for its corner coordinates")]
    MissingPolar {
        /// The vertex.
        vertex: VertexId,
    },
    /// The fitting matrix does not have the `k·n × n` CSR layout of the fit/blend contract
    /// (`k` at least the largest field basis of the patches).
    #[error(
        "fitting matrix is {rows} × {cols} ({storage}), expected {expected_rows} × {expected_cols} CSR"
    )]
    FitMatrixShape {
        /// Rows given.
        rows: usize,
        /// Columns given.
        cols: usize,
        /// "CSR" or "CSC".
        storage: &'static str,
        /// `k·n`.
        expected_rows: usize,
        /// `n`.
        expected_cols: usize,
    },
    /// A sampling or reconstruction parameter is out of its domain.
    #[error("invalid parameter `{name}` = {value}: expected {expected}")]
    InvalidParameter {
        /// Parameter name.
        name: &'static str,
        /// The value (as `f64`).
        value: f64,
        /// What is accepted.
        expected: &'static str,
    },
    /// A mesh operation (surface point or reconstructed mesh validation) failed.
    #[error(transparent)]
    Mesh(#[from] MeshError),
}
