//! The error type of the mesh core (construction, surface points, polar coordinates, generators).
//!
//! File formats report their own errors in [`crate::io`].

use crate::{FaceId, VertexId};

/// Why a set of barycentric coordinates was refused by [`crate::SurfacePoint::try_new`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum BarycentricProblem {
    /// A weight is NaN or infinite.
    NonFinite,
    /// A weight is below `-tolerance` (the point is outside the face).
    Negative,
    /// The weights do not sum to 1 within the tolerance.
    SumNotOne,
}

/// Errors of mesh construction and of the queries on a mesh.
///
/// Every variant names the offending element so that a caller can locate the problem in the
/// input. Variants are ordered like the checks in [`crate::TriMesh::try_new`]: the first failing
/// check (and within it the element with the smallest id) is reported.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum MeshError {
    /// The mesh has no faces. A triangle mesh needs at least one triangle.
    #[error("the mesh has no faces")]
    Empty,
    /// More vertices or faces than 32-bit ids (and the half-edge arrays) can address.
    #[error(
        "the mesh is too large: {n_vertices} vertices and {n_faces} faces (limit {limit} each)"
    )]
    TooLarge {
        /// Number of vertices given.
        n_vertices: usize,
        /// Number of faces given.
        n_faces: usize,
        /// Largest number of vertices or faces accepted.
        limit: usize,
    },
    /// A face refers to a vertex index `>= n_vertices`. Fix the index or add the vertex.
    #[error(
        "{face}, corner {corner}, refers to vertex index {index}, but there are only {n_vertices} vertices"
    )]
    IndexOutOfRange {
        /// The offending face.
        face: FaceId,
        /// Corner (0, 1 or 2) holding the bad index.
        corner: usize,
        /// The bad index.
        index: u32,
        /// Number of vertices of the mesh.
        n_vertices: usize,
    },
    /// A face given to [`crate::TriMesh::try_from_arrays`] holds a negative index.
    #[error("{face}, corner {corner}, holds the negative vertex index {index}")]
    NegativeIndex {
        /// The offending face.
        face: FaceId,
        /// Corner (0, 1 or 2).
        corner: usize,
        /// The index given.
        index: i128,
    },
    /// A face given to [`crate::TriMesh::try_from_arrays`] holds an index that does not fit
    /// 32-bit ids (and so is past the last vertex).
    #[error(
        "{face}, corner {corner}, refers to vertex index {index}, but there are only {n_vertices} vertices"
    )]
    IndexTooLarge {
        /// The offending face.
        face: FaceId,
        /// Corner (0, 1 or 2).
        corner: usize,
        /// The index given.
        index: i128,
        /// Number of vertices.
        n_vertices: usize,
    },
    /// A face uses the same vertex twice (a degenerate "triangle" with an edge of no length).
    #[error("{face} uses vertex {index} more than once")]
    RepeatedIndex {
        /// The offending face.
        face: FaceId,
        /// The repeated vertex index.
        index: u32,
    },
    /// A vertex coordinate is NaN or infinite.
    #[error("{vertex} has a non-finite coordinate (axis {axis})")]
    NonFiniteCoordinate {
        /// The offending vertex.
        vertex: VertexId,
        /// Coordinate axis (0 = x, 1 = y, 2 = z).
        axis: usize,
    },
    /// An edge is shared by more than two faces (a non-manifold edge).
    #[error("the edge {a}–{b} is shared by {n_faces} faces (at most 2 allowed)", a = edge[0], b = edge[1])]
    NonManifoldEdge {
        /// The edge's vertices (smaller id first).
        edge: [VertexId; 2],
        /// Number of faces containing the edge.
        n_faces: usize,
    },
    /// Two faces traverse their common edge in the same direction: one of them is flipped.
    /// Re-orient the faces consistently (counter-clockwise seen from outside).
    #[error("{face} and {other} traverse the edge {a}→{b} in the same direction (inconsistent orientation)", a = edge[0], b = edge[1])]
    InconsistentOrientation {
        /// The face with the smaller id.
        face: FaceId,
        /// The other face.
        other: FaceId,
        /// The edge as traversed by both faces.
        edge: [VertexId; 2],
    },
    /// The faces around a vertex form more than one fan (a "bow-tie" or pinched vertex).
    #[error("{vertex} is non-manifold: its faces form {n_fans} separate fans")]
    NonManifoldVertex {
        /// The offending vertex.
        vertex: VertexId,
        /// Number of separate fans of faces around it.
        n_fans: usize,
    },
    /// A face id is not a face of this mesh.
    #[error("{face} does not exist: the mesh has {n_faces} faces")]
    FaceOutOfRange {
        /// The bad id.
        face: FaceId,
        /// Number of faces of the mesh.
        n_faces: usize,
    },
    /// A vertex id is not a vertex of this mesh.
    #[error("{vertex} does not exist: the mesh has {n_vertices} vertices")]
    VertexOutOfRange {
        /// The bad id.
        vertex: VertexId,
        /// Number of vertices of the mesh.
        n_vertices: usize,
    },
    /// Barycentric coordinates that do not describe a point of the face.
    #[error("barycentric coordinates {bary:?} on {face} are invalid: {problem:?}")]
    InvalidBarycentric {
        /// The face.
        face: FaceId,
        /// The weights given (converted to `f64`).
        bary: [f64; 3],
        /// What is wrong with them.
        problem: BarycentricProblem,
    },
    /// The vertex has no face (it is isolated), so there is no surface point or star at it.
    #[error("{vertex} is isolated (no face uses it)")]
    IsolatedVertex {
        /// The isolated vertex.
        vertex: VertexId,
    },
    /// A point was mapped into the polar domain of a vertex whose star does not contain its face.
    #[error("{face} is not in the star of {vertex}")]
    FaceNotInStar {
        /// The vertex whose domain was asked for.
        vertex: VertexId,
        /// The face of the point.
        face: FaceId,
    },
    /// The face has zero area, so its normal is undefined (see [`crate::MeshReport`]).
    #[error("{face} has zero area: its normal is undefined")]
    DegenerateFace {
        /// The degenerate face.
        face: FaceId,
    },
    /// Edge lengths given for an intrinsic geometry are unusable: not finite, negative, or
    /// violating the triangle inequality on a face.
    #[error("{face} has edge lengths {lengths:?} that do not form a triangle")]
    InvalidEdgeLengths {
        /// The offending face.
        face: FaceId,
        /// Its three edge lengths (corner 0→1, 1→2, 2→0), converted to `f64`.
        lengths: [f64; 3],
    },
    /// A slice given for the elements of a mesh has the wrong length.
    #[error("{what}: {found} values given for {expected} elements")]
    LengthMismatch {
        /// What the slice holds.
        what: &'static str,
        /// The number of elements expected.
        expected: usize,
        /// The number given.
        found: usize,
    },
    /// A generator received a parameter outside its domain.
    #[error("invalid generator parameter `{name}` = {value}: expected {expected}")]
    InvalidParameter {
        /// Parameter name.
        name: &'static str,
        /// Value given (converted to `f64`).
        value: f64,
        /// What is accepted.
        expected: &'static str,
    },
}
