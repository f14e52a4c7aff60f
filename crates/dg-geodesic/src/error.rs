//! Errors of the geodesic solver.

use thiserror::Error;

/// Why a geodesic computation could not be set up or run.
///
/// Every variant names the offending element so that the caller can repair the input.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum GeodesicError {
    /// A face refers to a vertex index `>= n_vertices`. Fix the face list.
    #[error("face {face} refers to vertex {vertex}, but the mesh has {n_vertices} vertices")]
    FaceIndexOutOfRange {
        /// The face.
        face: usize,
        /// The out-of-range vertex index.
        vertex: u32,
        /// Number of vertices of the mesh.
        n_vertices: usize,
    },
    /// A face uses the same vertex twice. Remove the face.
    #[error("face {face} repeats vertex {vertex}")]
    RepeatedVertexInFace {
        /// The face.
        face: usize,
        /// The repeated vertex.
        vertex: u32,
    },
    /// A vertex coordinate is NaN or infinite.
    #[error("vertex {vertex} has a non-finite coordinate")]
    NonFiniteCoordinate {
        /// The vertex.
        vertex: usize,
    },
    /// An edge is shared by more than two faces, or two faces traverse it in the same
    /// direction (inconsistent orientation). Window propagation needs an oriented manifold.
    #[error("edge ({a}, {b}) is non-manifold or inconsistently oriented (face {face})")]
    NonManifoldEdge {
        /// First vertex of the directed edge.
        a: u32,
        /// Second vertex of the directed edge.
        b: u32,
        /// A face that uses the edge a second time in the same direction or a third time.
        face: usize,
    },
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
        "the field was solved without keep_windows; re-solve with GeodesicOptions::keep_windows = true"
    )]
    WindowsNotKept,
}
