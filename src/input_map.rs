//! The correspondence between the input (the arrays or the file the user gave) and the mesh
//! the surface computes on. Every public answer of [`Surface`](crate::Surface) is in the
//! input's indexing; this is the one place that translates.

use dg_core::{Real, from_usize};
use dg_mesh::repair::RepairMaps;
use dg_mesh::{FaceId, SurfacePoint, TriMesh, VertexId};
use mesh_fit::sprs::{CsMat, TriMat};

use crate::error::SurfaceError;
use crate::points::FacePoint;

/// Input ↔ mesh indices.
#[derive(Debug, Clone)]
pub(crate) enum InputMap {
    /// The mesh is the input (same vertices and faces, same order).
    Identity { n_vertices: usize, n_faces: usize },
    /// The mesh is the repaired input.
    Repaired(Box<RepairMaps>),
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
            Self::Repaired(maps) => maps.n_input_vertices(),
        }
    }

    /// Faces of the input (after triangulation).
    pub(crate) fn n_faces(&self) -> usize {
        match self {
            Self::Identity { n_faces, .. } => *n_faces,
            Self::Repaired(maps) => maps.n_input_triangles(),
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
            Self::Repaired(maps) => maps
                .mesh_vertex(v)
                .ok_or(SurfaceError::VertexNotOnSurface { vertex: v }),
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
        let on_mesh = match self {
            Self::Identity { .. } => SurfacePoint {
                face: FaceId(p.face as u32),
                bary: p.bary,
            },
            Self::Repaired(maps) => maps.point_to_mesh(p.face, p.bary)?,
        };
        Ok(SurfacePoint::try_new(mesh, on_mesh.face, on_mesh.bary)?)
    }

    /// Per-vertex input values as per-mesh-vertex values (welded duplicates that disagree:
    /// their mean), with the input vertices whose welded duplicates disagreed.
    pub(crate) fn values_to_mesh<T: Real>(
        &self,
        values: &[T],
        what: &'static str,
    ) -> Result<(Vec<T>, Vec<usize>), SurfaceError> {
        if values.len() != self.n_vertices() {
            return Err(SurfaceError::LengthMismatch {
                what,
                found: values.len(),
                expected: self.n_vertices(),
            });
        }
        match self {
            Self::Identity { .. } => Ok((values.to_vec(), Vec::new())),
            Self::Repaired(maps) => {
                let on_mesh = maps.values_to_mesh(values)?;
                let disagreeing = on_mesh
                    .disagreeing
                    .iter()
                    .map(|&v| maps.input_vertex(v))
                    .collect();
                Ok((on_mesh.values, disagreeing))
            }
        }
    }

    /// Per-mesh-vertex results as one row per input vertex (`missing` where an input vertex
    /// has no mesh vertex).
    /// Welded duplicates get the row of their common vertex, a split (non-manifold) vertex the
    /// row of its primary copy ([`RepairMaps::values_to_input`]).
    pub(crate) fn rows_to_input<U: Clone>(&self, rows: Vec<U>, missing: U) -> Vec<U> {
        match self {
            Self::Identity { .. } => rows,
            Self::Repaired(maps) => (0..maps.n_input_vertices())
                .map(|i| match maps.mesh_vertex(i) {
                    Some(m) => rows[m.index()].clone(),
                    None => missing.clone(),
                })
                .collect(),
        }
    }

    /// A matrix over the mesh vertices (`k` rows per mesh vertex, one column per mesh vertex)
    /// as one over the input vertices: the rows of each input vertex's mesh vertex (zero for
    /// an input vertex on no face), and columns that read input values as
    /// [`values_to_mesh`](Self::values_to_mesh) does (the mean over welded duplicates).
    pub(crate) fn matrix_to_input<T: Real>(&self, m: CsMat<T>, k: usize) -> CsMat<T> {
        let Self::Repaired(maps) = self else {
            return m;
        };
        let n_in = maps.n_input_vertices();
        // Input vertices sharing one primary mesh vertex are one welded class.
        let mut class: Vec<Vec<usize>> = vec![Vec::new(); maps.n_mesh_vertices()];
        for i in 0..n_in {
            if let Some(v) = maps.mesh_vertex(i) {
                class[v.index()].push(i);
            }
        }
        let members = |mesh_vertex: usize| {
            let primary = maps.mesh_vertex(maps.input_vertex(VertexId(mesh_vertex as u32)));
            primary.map_or(&[][..], |p| class[p.index()].as_slice())
        };
        let mut out = TriMat::new((k * n_in, n_in));
        for i in 0..n_in {
            let Some(v) = maps.mesh_vertex(i) else {
                continue;
            };
            for r in 0..k {
                let Some(row) = m.outer_view(k * v.index() + r) else {
                    continue;
                };
                for (j, &a) in row.iter() {
                    let cols = members(j);
                    let w = a / from_usize::<T>(cols.len().max(1));
                    for &c in cols {
                        out.add_triplet(k * i + r, c, w);
                    }
                }
            }
        }
        out.to_csr()
    }
}
