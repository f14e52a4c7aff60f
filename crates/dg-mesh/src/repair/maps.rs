//! [`RepairMaps`]: between the input soup and the repaired mesh.

use std::ops::Range;

use dg_core::{Real, from_usize, lit};

use super::RepairError;
use crate::{FaceId, SurfacePoint, VertexId};

/// Where an input triangle went: a mesh face, and how its corners were reordered.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FaceMap {
    /// The mesh face (for a dropped duplicate, the kept face with the same three vertices).
    pub face: FaceId,
    /// Corner permutation: corner `k` of the mesh face is corner `perm[k]` of the input
    /// triangle, so mesh barycentric weight `k` is input weight `perm[k]`. The identity
    /// `[0, 1, 2]` unless the face was flipped (`[0, 2, 1]`) or is a re-ordered duplicate.
    pub perm: [u8; 3],
}

impl FaceMap {
    /// Whether the mesh face runs the other way round than the input triangle.
    pub fn is_flipped(&self) -> bool {
        let p = self.perm;
        // An odd permutation of three elements is a transposition.
        !matches!(p, [0, 1, 2] | [1, 2, 0] | [2, 0, 1])
    }
}

/// Values carried onto the mesh vertices by [`RepairMaps::values_to_mesh`].
#[derive(Debug, Clone, PartialEq)]
pub struct MeshValues<T> {
    /// One value per mesh vertex.
    pub values: Vec<T>,
    /// Mesh vertices whose welded input vertices carried different values (their mean is
    /// used).
    pub disagreeing: Vec<VertexId>,
}

/// The correspondence between the input soup and the repaired mesh.
///
/// *Input vertices* are the soup's vertices; *input triangles* are its polygons after
/// triangulation, numbered in polygon order (polygon `p` gives the triangles
/// [`polygon_triangles(p)`](Self::polygon_triangles)). *Mesh* vertices and faces are those of
/// [`Repaired::mesh`](super::Repaired::mesh).
///
/// A welded class of input vertices becomes one mesh vertex; a non-manifold vertex becomes one
/// mesh vertex per fan: the **primary copy** (the fan with the lowest mesh face) keeps the
/// class's mesh id, the other copies are numbered after all primary vertices. Unreferenced input
/// vertices (and those welded only to unreferenced ones) have no mesh vertex.
#[derive(Debug, Clone, PartialEq)]
pub struct RepairMaps {
    pub(crate) input_to_mesh: Vec<u32>,
    pub(crate) mesh_to_input: Vec<u32>,
    /// Welded class (its representative input vertex) of every input vertex.
    pub(crate) class_of_input: Vec<u32>,
    pub(crate) polygon_offsets: Vec<usize>,
    pub(crate) input_triangles: Vec<[u32; 3]>,
    pub(crate) triangle_to_face: Vec<Option<FaceMap>>,
    pub(crate) face_to_triangle: Vec<u32>,
}

const NONE: u32 = u32::MAX;

impl RepairMaps {
    /// Number of input vertices.
    pub fn n_input_vertices(&self) -> usize {
        self.input_to_mesh.len()
    }

    /// Number of input triangles (polygons after triangulation).
    pub fn n_input_triangles(&self) -> usize {
        self.input_triangles.len()
    }

    /// Number of mesh vertices.
    pub fn n_mesh_vertices(&self) -> usize {
        self.mesh_to_input.len()
    }

    /// The mesh vertex of an input vertex (the primary copy when it was split), `None` when it
    /// is unreferenced.
    ///
    /// # Panics
    /// If `input >= self.n_input_vertices()`.
    pub fn mesh_vertex(&self, input: usize) -> Option<VertexId> {
        let m = self.input_to_mesh[input];
        (m != NONE).then_some(VertexId(m))
    }

    /// Every mesh vertex of an input vertex: the primary copy first, then the split copies.
    ///
    /// # Panics
    /// If `input >= self.n_input_vertices()`.
    pub fn mesh_copies(&self, input: usize) -> Vec<VertexId> {
        let class = self.class_of_input[input];
        let mut out: Vec<VertexId> = self.mesh_vertex(input).into_iter().collect();
        out.extend(
            self.mesh_to_input
                .iter()
                .enumerate()
                .filter(|&(m, &i)| {
                    self.class_of_input[i as usize] == class
                        && Some(VertexId(m as u32)) != self.mesh_vertex(input)
                })
                .map(|(m, _)| VertexId(m as u32)),
        );
        out
    }

    /// The input vertex of a mesh vertex (the lowest-numbered input vertex of its welded class).
    ///
    /// # Panics
    /// If `v` is not a mesh vertex.
    pub fn input_vertex(&self, v: VertexId) -> usize {
        self.mesh_to_input[v.index()] as usize
    }

    /// The input triangles of polygon `p`.
    ///
    /// # Panics
    /// If `p` is not an input polygon.
    pub fn polygon_triangles(&self, p: usize) -> Range<usize> {
        self.polygon_offsets[p]..self.polygon_offsets[p + 1]
    }

    /// Number of input polygons.
    pub fn n_input_polygons(&self) -> usize {
        self.polygon_offsets.len() - 1
    }

    /// The input vertices of input triangle `t`, in input order.
    ///
    /// # Panics
    /// If `t >= self.n_input_triangles()`.
    pub fn input_triangle(&self, t: usize) -> [u32; 3] {
        self.input_triangles[t]
    }

    /// The mesh face of input triangle `t`, `None` when it was dropped as degenerate.
    ///
    /// # Panics
    /// If `t >= self.n_input_triangles()`.
    pub fn triangle_to_face(&self, t: usize) -> Option<FaceMap> {
        self.triangle_to_face[t]
    }

    /// The input triangle a mesh face comes from.
    ///
    /// # Panics
    /// If `f` is not a mesh face.
    pub fn face_to_triangle(&self, f: FaceId) -> usize {
        self.face_to_triangle[f.index()] as usize
    }

    /// The mesh point of a point given on an input triangle by barycentric weights (input
    /// corner order): the same 3D position.
    ///
    /// # Errors
    /// [`RepairError::FaceOutOfRange`], [`RepairError::FaceDropped`]. The weights are not
    /// validated (use [`SurfacePoint::try_new`] on the result to check them).
    pub fn point_to_mesh<T: Real>(
        &self,
        triangle: usize,
        bary: [T; 3],
    ) -> Result<SurfacePoint<T>, RepairError> {
        let map = self
            .triangle_to_face
            .get(triangle)
            .ok_or(RepairError::FaceOutOfRange {
                face: triangle,
                n_faces: self.input_triangles.len(),
            })?
            .ok_or(RepairError::FaceDropped { face: triangle })?;
        Ok(SurfacePoint {
            face: map.face,
            bary: map.perm.map(|k| bary[k as usize]),
        })
    }

    /// Per-input-vertex values carried to the mesh vertices: each mesh vertex gets the value of
    /// its welded class (the mean when the welded input vertices disagree) (split copies get the same value); classes whose values
    /// differ are listed in [`MeshValues::disagreeing`].
    ///
    /// # Errors
    /// [`RepairError::LengthMismatch`] unless one value per input vertex is given.
    pub fn values_to_mesh<T: Real>(&self, values: &[T]) -> Result<MeshValues<T>, RepairError> {
        if values.len() != self.n_input_vertices() {
            return Err(RepairError::LengthMismatch {
                what: "values per input vertex",
                expected: self.n_input_vertices(),
                found: values.len(),
            });
        }
        let n = self.n_input_vertices();
        let mut sum = vec![T::zero(); n];
        let mut count = vec![0usize; n];
        let mut first: Vec<Option<T>> = vec![None; n];
        let mut differ = vec![false; n];
        for (i, &x) in values.iter().enumerate() {
            let c = self.class_of_input[i] as usize;
            sum[c] += x;
            count[c] += 1;
            match first[c] {
                None => first[c] = Some(x),
                Some(y) => {
                    differ[c] |=
                        !(x == y || (x.partial_cmp(&x).is_none() && y.partial_cmp(&y).is_none()))
                }
            }
        }
        let mut out = Vec::with_capacity(self.n_mesh_vertices());
        let mut disagreeing = Vec::new();
        for (m, &i) in self.mesh_to_input.iter().enumerate() {
            let c = self.class_of_input[i as usize] as usize;
            if differ[c] {
                out.push(sum[c] / from_usize::<T>(count[c]));
                disagreeing.push(VertexId(m as u32));
            } else {
                // Equal values are passed on exactly (a mean could round).
                out.push(first[c].unwrap_or_else(T::zero));
            }
        }
        Ok(MeshValues {
            values: out,
            disagreeing,
        })
    }

    /// Per-mesh-vertex values carried back to the input vertices, in input order: an input
    /// vertex gets the value of its mesh vertex — for a split (non-manifold) vertex, the value
    /// of its **primary copy** (the fan with the lowest mesh face); welded duplicates all get the
    /// value of their common vertex; unreferenced input vertices get NaN.
    ///
    /// # Errors
    /// [`RepairError::LengthMismatch`] unless one value per mesh vertex is given.
    pub fn values_to_input<T: Real>(&self, values: &[T]) -> Result<Vec<T>, RepairError> {
        if values.len() != self.n_mesh_vertices() {
            return Err(RepairError::LengthMismatch {
                what: "values per mesh vertex",
                expected: self.n_mesh_vertices(),
                found: values.len(),
            });
        }
        Ok(self
            .input_to_mesh
            .iter()
            .map(|&m| {
                if m == NONE {
                    lit::<T>(f64::NAN)
                } else {
                    values[m as usize]
                }
            })
            .collect())
    }
}
