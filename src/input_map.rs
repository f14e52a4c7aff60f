//! The correspondence between the input (the arrays or the file the user gave) and the mesh
//! the surface computes on. Every public answer of [`Surface`](crate::Surface) is in the
//! input's indexing; this is the one place that translates.

use dg_core::Real;
use dg_mesh::{FaceId, SurfacePoint, TriMesh, VertexId};

use crate::error::SurfaceError;
use crate::points::FacePoint;

/// Input ↔ mesh indices.
#[derive(Debug, Clone)]
pub(crate) enum InputMap {
    /// The mesh is the input (same vertices and faces, same order).
    Identity { n_vertices: usize, n_faces: usize },
}

impl InputMap {
    pub(crate) fn identity<T: Real>(mesh: &TriMesh<T>) -> Self {
        Self::Identity {
            n_vertices: mesh.n_vertices(),
            n_faces: mesh.n_faces(),
        }
    }

    /// Vertices of the input.
    pub(crate) fn n_vertices(&self) -> usize {
        match self {
            Self::Identity { n_vertices, .. } => *n_vertices,
        }
    }

    /// Faces of the input (after triangulation).
    pub(crate) fn n_faces(&self) -> usize {
        match self {
            Self::Identity { n_faces, .. } => *n_faces,
        }
    }

    /// The mesh vertex of input vertex `v`.
    pub(crate) fn mesh_vertex(&self, v: usize) -> Result<VertexId, SurfaceError> {
        let n_vertices = self.n_vertices();
        if v >= n_vertices {
            return Err(SurfaceError::VertexOutOfRange {
                vertex: v,
                n_vertices,
            });
        }
        match self {
            Self::Identity { .. } => Ok(VertexId(v as u32)),
        }
    }

    /// The mesh point of an input face point (the weights permuted if the face was flipped),
    /// its weights checked.
    pub(crate) fn mesh_point<T: Real>(
        &self,
        mesh: &TriMesh<T>,
        p: &FacePoint<T>,
    ) -> Result<SurfacePoint<T>, SurfaceError> {
        let n_faces = self.n_faces();
        if p.face >= n_faces {
            return Err(SurfaceError::FaceOutOfRange {
                face: p.face,
                n_faces,
            });
        }
        match self {
            Self::Identity { .. } => {
                Ok(SurfacePoint::try_new(mesh, FaceId(p.face as u32), p.bary)?)
            }
        }
    }

    /// Per-vertex input values as per-mesh-vertex values.
    pub(crate) fn values_to_mesh<T: Real>(
        &self,
        values: &[T],
        what: &'static str,
    ) -> Result<Vec<T>, SurfaceError> {
        if values.len() != self.n_vertices() {
            return Err(SurfaceError::LengthMismatch {
                what,
                found: values.len(),
                expected: self.n_vertices(),
            });
        }
        match self {
            Self::Identity { .. } => Ok(values.to_vec()),
        }
    }

    /// Per-mesh-vertex results as one row per input vertex (`missing` where an input vertex
    /// has no mesh vertex).
    pub(crate) fn rows_to_input<U: Clone>(&self, rows: Vec<U>, _missing: U) -> Vec<U> {
        match self {
            Self::Identity { .. } => rows,
        }
    }
}
