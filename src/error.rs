//! The error type of the one-call [`Surface`](crate::Surface).

use thiserror::Error;

/// Why a [`Surface`](crate::Surface) could not be built or could not answer.
///
/// The errors of the crates underneath are kept as they are (their `Display` is shown
/// unchanged and [`std::error::Error::source`] reaches them).
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum SurfaceError {
    /// Reading the mesh file failed.
    #[error(transparent)]
    Io(#[from] dg_mesh::io::IoError),
    /// The input could not be repaired into a manifold mesh (or, in strict mode, needed
    /// repair); also a point on an input face that repair dropped.
    #[error(transparent)]
    Repair(#[from] dg_mesh::repair::RepairError),
    /// The input does not describe a valid triangle mesh.
    #[error(transparent)]
    Mesh(#[from] dg_mesh::MeshError),
    /// The vertex fits could not be computed (e.g. invalid fit options); returned by every
    /// call that needs the fit, which is computed on first use.
    #[error(transparent)]
    Fit(#[from] mesh_fit::FitError),
    /// The blended evaluation could not be set up (also: the corner table of the fit could not
    /// be built, returned like [`SurfaceError::Fit`]).
    #[error(transparent)]
    Blend(#[from] mesh_blend::BlendError),
    /// The geodesic distances could not be computed.
    #[error(transparent)]
    Geodesic(#[from] dg_geodesic::GeodesicError),
    /// A per-vertex input does not have one entry per input vertex.
    #[error("{what} has {found} entries, the surface has {expected} vertices")]
    LengthMismatch {
        /// Which input.
        what: &'static str,
        /// Entries given.
        found: usize,
        /// Input vertices of the surface.
        expected: usize,
    },
    /// A vertex index is not a vertex of the input.
    #[error("vertex {vertex} is out of range (the surface has {n_vertices} vertices)")]
    VertexOutOfRange {
        /// The index given.
        vertex: usize,
        /// Input vertices of the surface.
        n_vertices: usize,
    },
    /// An input vertex that no face uses (there is no surface there).
    #[error("vertex {vertex} is on no face")]
    VertexNotOnSurface {
        /// The input vertex.
        vertex: usize,
    },
    /// A face index is not a face of the input.
    #[error("face {face} is out of range (the surface has {n_faces} faces)")]
    FaceOutOfRange {
        /// The index given.
        face: usize,
        /// Input faces of the surface.
        n_faces: usize,
    },
    /// A face lists an index that is negative or too large for a vertex index.
    #[error("face {face}: a vertex index is negative or too large")]
    BadIndex {
        /// The face.
        face: usize,
    },
    /// A field was fitted on another surface.
    #[error("the field was fitted on another surface")]
    ForeignField,
}
