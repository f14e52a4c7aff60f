//! [`RepairError`]: why [`repair`](super::repair) refused.

use super::report::RepairAction;

/// Errors of [`repair`](super::repair) and of the [`RepairMaps`](super::RepairMaps) helpers.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RepairError {
    /// The soup has no polygon.
    #[error("the mesh has no faces")]
    Empty,
    /// Every face was dropped (all degenerate).
    #[error("no face is left after dropping {dropped} degenerate faces")]
    NothingLeft {
        /// Number of faces dropped.
        dropped: usize,
    },
    /// A vertex coordinate is NaN or infinite (checked before any numeric work).
    #[error("vertex {vertex} has a non-finite coordinate (axis {axis})")]
    NonFiniteCoordinate {
        /// The input vertex.
        vertex: usize,
        /// The axis (0 = x, 1 = y, 2 = z).
        axis: usize,
    },
    /// A polygon refers to a vertex that does not exist.
    #[error("polygon {polygon} refers to vertex {index}, but there are only {n_vertices} vertices")]
    IndexOutOfRange {
        /// The input polygon.
        polygon: usize,
        /// The bad index.
        index: u32,
        /// Number of vertices.
        n_vertices: usize,
    },
    /// A polygon has fewer than three corners.
    #[error("polygon {polygon} has {corners} corners (at least 3 needed)")]
    TooFewCorners {
        /// The input polygon.
        polygon: usize,
        /// Its number of corners.
        corners: usize,
    },
    /// A non-convex polygon larger than
    /// [`RepairOptions::max_ear_clipping_corners`](super::RepairOptions::max_ear_clipping_corners):
    /// ear clipping would take quadratic time. Triangulate it beforehand or raise the limit.
    #[error(
        "polygon {polygon} has {corners} corners and is not convex: more than the {limit} corners triangulated by ear clipping"
    )]
    PolygonTooLarge {
        /// The input polygon.
        polygon: usize,
        /// Its number of corners.
        corners: usize,
        /// The limit.
        limit: usize,
    },
    /// More vertices or triangles than 32-bit ids can address.
    #[error("too large: {n} elements (limit {limit})")]
    TooLarge {
        /// Number of vertices or triangles.
        n: usize,
        /// The limit.
        limit: usize,
    },
    /// The weld tolerance is not a finite number in `[0, 1)`.
    #[error("invalid weld tolerance {value}: expected a finite relative tolerance in [0, 1)")]
    InvalidTolerance {
        /// The value given.
        value: f64,
    },
    /// Strict mode: the input needs this repair.
    #[error("the mesh needs repair (strict mode): {action}")]
    Refused {
        /// The repair that would have been done.
        action: RepairAction,
    },
    /// A component cannot be oriented consistently (strict mode or
    /// [`NonOrientable::Refuse`](super::NonOrientable::Refuse)).
    #[error("a component is non-orientable: the orientation propagated from input face {face} conflicts across the edge {a}–{b}", a = edge[0], b = edge[1])]
    NonOrientable {
        /// The first input triangle of the component.
        face: usize,
        /// An input edge where the orientation conflicts.
        edge: [usize; 2],
    },
    /// The repaired triangles were refused by [`TriMesh::try_new`](crate::TriMesh::try_new)
    /// (a bug of the repair: please report it with the file).
    #[error("internal error: the repaired mesh is invalid")]
    Invalid {
        /// The validation error.
        #[source]
        source: crate::MeshError,
    },
    /// A map helper was given a face that does not exist.
    #[error("input face {face} does not exist: there are {n_faces} input faces")]
    FaceOutOfRange {
        /// The input triangle index given.
        face: usize,
        /// Number of input triangles.
        n_faces: usize,
    },
    /// A map helper was given a face that repair dropped (a repeated vertex).
    #[error("input face {face} was dropped by the repair (degenerate)")]
    FaceDropped {
        /// The input triangle index given.
        face: usize,
    },
    /// A slice has the wrong length.
    #[error("{what}: {found} values given for {expected} elements")]
    LengthMismatch {
        /// What the slice holds.
        what: &'static str,
        /// The number of elements expected.
        expected: usize,
        /// The number given.
        found: usize,
    },
}
