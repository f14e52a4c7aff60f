//! Errors of the geodesic solver.

use thiserror::Error;

/// Why a geodesic computation could not be set up or run.
///
/// Every variant names the offending element so that the caller can repair the input.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum GeodesicError {
    /// The raw arrays do not form a valid mesh (indices out of range, repeated vertices,
    /// non-finite coordinates, non-manifold or inconsistently oriented edges).
    #[error("invalid mesh")]
    InvalidMesh(#[from] dg_mesh::MeshError),
    /// A vertex source index is `>= n_vertices`.
    #[error("source vertex {vertex} is out of range (the mesh has {n_vertices} vertices)")]
    SourceVertexOutOfRange {
        /// The requested vertex.
        vertex: usize,
        /// Number of vertices of the mesh.
        n_vertices: usize,
    },
    /// A surface-point source or query names a face `>= n_faces`.
    #[error("face {face} is out of range (the mesh has {n_faces} faces)")]
    FaceOutOfRange {
        /// The requested face.
        face: usize,
        /// Number of faces of the mesh.
        n_faces: usize,
    },
    /// Barycentric coordinates are non-finite, clearly negative or do not sum to one.
    #[error("invalid barycentric coordinates {bary:?} in face {face}")]
    InvalidBarycentrics {
        /// The face.
        face: usize,
        /// The offending coordinates (as `f64`).
        bary: [f64; 3],
    },
    /// No source was given.
    #[error("no source was given")]
    NoSources,
    /// `max_distance` is negative or NaN.
    #[error("max_distance must be a non-negative number, got {value}")]
    InvalidMaxDistance {
        /// The offending value (as `f64`).
        value: f64,
    },
    /// [`GeodesicField::distance_at`](crate::GeodesicField::distance_at) was called on a
    /// field solved without `keep_windows`.
    #[error(
        "the field was solved without keep_windows; re-solve with GeodesicOptions::with_keep_windows(true)"
    )]
    WindowsNotKept,
    /// A path was asked for from a point that no source reaches (another component, or
    /// beyond the distance cap).
    #[error("no source reaches the point")]
    Unreachable,
    /// The tracing of a path did not reach a source (a defect of the solver on this mesh).
    #[error("the shortest path could not be traced back to a source")]
    PathNotTraced,
}
