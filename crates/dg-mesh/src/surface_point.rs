//! Points on the surface: a face and barycentric weights.

use crate::{BarycentricProblem, FaceId, MeshError, TriMesh, VertexId};
use dg_core::{Real, Vector3, epsilon, lit, to_f64};

/// Tolerance of the barycentric checks, `64 ε` of the scalar type.
pub fn barycentric_tolerance<T: Real>() -> T {
    epsilon::<T>() * lit(64.0)
}

/// A point of a mesh: face `face` and weights `bary` of its vertices
/// [`face_vertices(face)`](TriMesh::face_vertices), in that order.
///
/// The position is `Σ bary[k] · x_k`. [`SurfacePoint::try_new`] guarantees finite weights,
/// each `>= 0` and summing to 1 up to [`barycentric_tolerance`].
///
/// ```
/// use dg_mesh::{generators, FaceId, SurfacePoint, SurfaceLocation};
/// let mesh = generators::planar_grid::<f64>(3, 3, 1.0, 1.0)?;
/// let p = SurfacePoint::from_alpha_beta(&mesh, FaceId(0), 0.5, 0.0)?;
/// assert!(matches!(p.location(&mesh), SurfaceLocation::Edge { .. }));
/// let x = p.position(&mesh);
/// assert!((x.z).abs() < 1e-15);
/// # Ok::<(), dg_mesh::MeshError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfacePoint<T> {
    /// The face containing the point.
    pub face: FaceId,
    /// Weights of the face's three vertices, in the order of `face_vertices(face)`.
    pub bary: [T; 3],
}

/// Where a [`SurfacePoint`] lies, judged by exact zeros of its weights.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum SurfaceLocation {
    /// At a vertex (two weights are exactly zero).
    Vertex(VertexId),
    /// On the edge between two vertices (one weight is exactly zero), listed in the face's
    /// counter-clockwise order.
    Edge {
        /// The face of the point.
        face: FaceId,
        /// Local edge index `k` (from corner `k` to corner `k+1 mod 3`).
        local_edge: usize,
        /// The edge's endpoints.
        vertices: [VertexId; 2],
    },
    /// Strictly inside the face.
    Face(FaceId),
}

impl<T: Real> SurfacePoint<T> {
    /// Validates `bary` on `face` of `mesh`.
    ///
    /// Weights in `[−tol, 0)` (tol = [`barycentric_tolerance`]) are set to zero and the
    /// weights then divided by their sum; otherwise the weights are stored unchanged.
    ///
    /// # Errors
    /// [`MeshError::FaceOutOfRange`]; [`MeshError::InvalidBarycentric`] if a weight is not
    /// finite, below `−tol`, or the sum differs from 1 by more than `tol`.
    pub fn try_new(mesh: &TriMesh<T>, face: FaceId, bary: [T; 3]) -> Result<Self, MeshError> {
        if face.index() >= mesh.n_faces() {
            return Err(MeshError::FaceOutOfRange {
                face,
                n_faces: mesh.n_faces(),
            });
        }
        let tol = barycentric_tolerance::<T>();
        let fail = |problem| MeshError::InvalidBarycentric {
            face,
            bary: bary.map(to_f64),
            problem,
        };
        if bary.iter().any(|b| !b.is_finite()) {
            return Err(fail(BarycentricProblem::NonFinite));
        }
        if bary.iter().any(|&b| b < -tol) {
            return Err(fail(BarycentricProblem::Negative));
        }
        let sum = bary[0] + bary[1] + bary[2];
        if (sum - T::one()).abs() > tol {
            return Err(fail(BarycentricProblem::SumNotOne));
        }
        let mut bary = bary;
        if bary.iter().any(|&b| b < T::zero()) {
            for b in &mut bary {
                *b = b.max(T::zero());
            }
            let s = bary[0] + bary[1] + bary[2];
            for b in &mut bary {
                *b /= s;
            }
        }
        Ok(Self { face, bary })
    }

    /// The point with weights `(1 − α − β, α, β)`: `x = x_0 + α (x_1 − x_0) + β (x_2 − x_0)`.
    ///
    /// # Errors
    /// As [`try_new`](Self::try_new).
    pub fn from_alpha_beta(
        mesh: &TriMesh<T>,
        face: FaceId,
        alpha: T,
        beta: T,
    ) -> Result<Self, MeshError> {
        Self::try_new(mesh, face, [T::one() - alpha - beta, alpha, beta])
    }

    /// The point at vertex `v`, expressed in the first face of its fan
    /// ([`Topology::vertex_faces`](crate::Topology::vertex_faces)`(v)[0]`) with weight 1 at `v`.
    ///
    /// # Errors
    /// [`MeshError::VertexOutOfRange`], [`MeshError::IsolatedVertex`].
    pub fn at_vertex(mesh: &TriMesh<T>, v: VertexId) -> Result<Self, MeshError> {
        if v.index() >= mesh.n_vertices() {
            return Err(MeshError::VertexOutOfRange {
                vertex: v,
                n_vertices: mesh.n_vertices(),
            });
        }
        let face = *mesh
            .topology()
            .vertex_faces(v)
            .first()
            .ok_or(MeshError::IsolatedVertex { vertex: v })?;
        let mut bary = [T::zero(); 3];
        for (k, w) in mesh.face_vertices(face).into_iter().enumerate() {
            if w == v {
                bary[k] = T::one();
            }
        }
        Ok(Self { face, bary })
    }

    /// Position `Σ bary[k] x_k`.
    ///
    /// # Panics
    /// If the face is not a face of `mesh` (the point belongs to another mesh).
    pub fn position(&self, mesh: &TriMesh<T>) -> Vector3<T> {
        let [a, b, c] = mesh.face_positions(self.face);
        a * self.bary[0] + b * self.bary[1] + c * self.bary[2]
    }

    /// The vertex, edge or face interior the point lies on (exact zero weights).
    ///
    /// # Panics
    /// If the face is not a face of `mesh`.
    pub fn location(&self, mesh: &TriMesh<T>) -> SurfaceLocation {
        let fv = mesh.face_vertices(self.face);
        let zero: [bool; 3] = self.bary.map(|b| b == T::zero());
        match zero {
            [false, true, true] => SurfaceLocation::Vertex(fv[0]),
            [true, false, true] => SurfaceLocation::Vertex(fv[1]),
            [true, true, false] => SurfaceLocation::Vertex(fv[2]),
            [false, false, true] => SurfaceLocation::Edge {
                face: self.face,
                local_edge: 0,
                vertices: [fv[0], fv[1]],
            },
            [true, false, false] => SurfaceLocation::Edge {
                face: self.face,
                local_edge: 1,
                vertices: [fv[1], fv[2]],
            },
            [false, true, false] => SurfaceLocation::Edge {
                face: self.face,
                local_edge: 2,
                vertices: [fv[2], fv[0]],
            },
            _ => SurfaceLocation::Face(self.face),
        }
    }

    /// The weight of vertex `v` in this point (0 if `v` is not a vertex of the face).
    ///
    /// # Panics
    /// If the face is not a face of `mesh`.
    pub fn weight_of(&self, mesh: &TriMesh<T>, v: VertexId) -> T {
        let fv = mesh.face_vertices(self.face);
        fv.iter()
            .zip(self.bary)
            .find(|(w, _)| **w == v)
            .map_or(T::zero(), |(_, b)| b)
    }
}
