//! The vertices of a half-edge (the arithmetic of [`HalfEdgeId`] plus the face array).

use dg_core::Real;

use crate::{HalfEdgeId, TriMesh, VertexId};

impl<T: Real> TriMesh<T> {
    /// The vertex half-edge `h` leaves: corner `h.corner()` of `h.face()`.
    ///
    /// ```
    /// use dg_mesh::{generators, HalfEdgeId, VertexId};
    /// let mesh = generators::icosphere::<f64>(0, 1.0)?;
    /// let h = HalfEdgeId(7);
    /// let f = mesh.faces()[2];
    /// assert_eq!(mesh.origin(h), VertexId(f[1]));
    /// assert_eq!(mesh.destination(h), VertexId(f[2]));
    /// assert_eq!(mesh.opposite_vertex(h), VertexId(f[0]));
    /// # Ok::<(), dg_mesh::MeshError>(())
    /// ```
    ///
    /// # Panics
    /// If `h` is not a half-edge of the mesh (`h.index() >= 3 · n_faces`).
    #[inline]
    pub fn origin(&self, h: HalfEdgeId) -> VertexId {
        VertexId(self.faces()[h.face().index()][h.corner()])
    }

    /// The vertex half-edge `h` points to.
    ///
    /// # Panics
    /// If `h` is not a half-edge of the mesh.
    #[inline]
    pub fn destination(&self, h: HalfEdgeId) -> VertexId {
        self.origin(h.next())
    }

    /// The vertex of `h.face()` that is not on `h`.
    ///
    /// # Panics
    /// If `h` is not a half-edge of the mesh.
    #[inline]
    pub fn opposite_vertex(&self, h: HalfEdgeId) -> VertexId {
        self.origin(h.prev())
    }
}
