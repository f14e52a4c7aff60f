//! The validated triangle mesh and its quality report.

use crate::topology::{MAX_FACES, MAX_VERTICES};
use crate::{FaceId, MeshError, Topology, VertexId};
use dg_core::{Real, Vector3, epsilon, lit, to_f64};
use rayon::prelude::*;

/// Faces whose smallest corner angle is below this many degrees are listed in
/// [`MeshReport::near_degenerate_faces`].
pub const NEAR_DEGENERATE_ANGLE_DEGREES: f64 = 1.0;

/// A validated, consistently oriented, manifold (possibly bounded) triangle mesh.
///
/// Faces are counter-clockwise seen from outside; the face normal is `(b−a)×(c−a)` normalised
/// (the convention of the whole workspace, see dg-core's crate docs). Construction checks the
/// input and builds the [`Topology`] once; the mesh is immutable afterwards (use
/// [`try_with_positions`](Self::try_with_positions) to move the vertices of the same
/// connectivity).
///
/// ```
/// use dg_mesh::{FaceId, TriMesh};
/// use dg_core::Vector3;
/// let p = vec![Vector3::new(0.0, 0.0, 0.0), Vector3::new(1.0, 0.0, 0.0), Vector3::new(0.0, 1.0, 0.0)];
/// let mesh = TriMesh::try_new(p, vec![[0, 1, 2]])?;
/// assert_eq!(mesh.face_normal(FaceId(0)), Vector3::new(0.0, 0.0, 1.0));
/// assert!(mesh.report().is_clean());
/// # Ok::<(), dg_mesh::MeshError>(())
/// ```
#[derive(Clone, Debug)]
pub struct TriMesh<T> {
    positions: Vec<Vector3<T>>,
    faces: Vec<[u32; 3]>,
    topology: Topology,
    report: MeshReport,
}

/// What validation accepted but a careful caller should know about.
///
/// None of these makes the mesh invalid; numerical routines downstream use the lists to
/// report or skip the affected elements instead of producing silent NaN.
#[derive(Clone, Debug, PartialEq, Default)]
#[non_exhaustive]
pub struct MeshReport {
    /// Faces whose area is at round-off level: `|(b−a)×(c−a)| <= 4 ε l_max²` (`l_max` the
    /// longest edge, ε the machine epsilon of the scalar type). Their normal is undefined.
    pub zero_area_faces: Vec<FaceId>,
    /// Faces (not of zero area) whose smallest corner angle is below
    /// [`NEAR_DEGENERATE_ANGLE_DEGREES`].
    pub near_degenerate_faces: Vec<FaceId>,
    /// Vertices used by no face. They have empty fans and take no part in any stencil.
    pub isolated_vertices: Vec<VertexId>,
    /// Pairs of faces with the same three vertices (necessarily of opposite orientation,
    /// glued along all three edges), smaller id first.
    pub duplicate_faces: Vec<[FaceId; 2]>,
    /// The smallest corner angle of any face of non-zero area, in degrees (`0` if every
    /// face has zero area).
    pub min_angle_degrees: f64,
}

impl MeshReport {
    /// Whether nothing was reported (no degenerate, isolated or duplicate element).
    pub fn is_clean(&self) -> bool {
        self.zero_area_faces.is_empty()
            && self.near_degenerate_faces.is_empty()
            && self.isolated_vertices.is_empty()
            && self.duplicate_faces.is_empty()
    }

    fn compute<T: Real>(positions: &[Vector3<T>], faces: &[[u32; 3]], topo: &Topology) -> Self {
        // Edges are divided by their largest component first: the squared lengths and the cross
        // product then neither underflow nor overflow (scale-invariant down to 1e±300 in f64).
        let four_eps = epsilon::<T>() * lit(4.0);
        let sin_threshold: T = lit(NEAR_DEGENERATE_ANGLE_DEGREES.to_radians().sin());
        // Per face: 0 = fine, 1 = zero area, 2 = near degenerate; and sin of the smallest angle.
        let quality: Vec<(u8, T)> = faces
            .par_iter()
            .map(|f| {
                let [a, b, c] = f.map(|i| positions[i as usize]);
                let (e1, e2, _) = scaled_edges(a, b, c);
                let mut l = [e1.norm(), (e2 - e1).norm(), e2.norm()];
                l.sort_unstable_by(|x, y| x.partial_cmp(y).unwrap_or(std::cmp::Ordering::Equal));
                let cross = e1.cross(&e2).norm();
                if cross <= four_eps * l[2] * l[2] {
                    (1, T::zero())
                } else {
                    let s = cross / (l[1] * l[2]);
                    (if s < sin_threshold { 2 } else { 0 }, s)
                }
            })
            .collect();
        let flagged: Vec<(u8, FaceId)> = quality
            .par_iter()
            .enumerate()
            .filter(|(_, q)| q.0 != 0)
            .map(|(f, q)| (q.0, FaceId(f as u32)))
            .collect();
        let pick = |code: u8| -> Vec<FaceId> {
            flagged
                .iter()
                .filter(|q| q.0 == code)
                .map(|q| q.1)
                .collect()
        };
        let min_sin = quality
            .par_iter()
            .filter(|q| q.0 != 1)
            .map(|q| to_f64(q.1))
            .reduce(|| f64::INFINITY, f64::min);
        let min_angle_degrees = if min_sin.is_finite() {
            min_sin.min(1.0).asin().to_degrees()
        } else {
            0.0
        };
        let isolated_vertices = (0..topo.n_vertices() as u32)
            .into_par_iter()
            .map(VertexId)
            .filter(|&v| topo.is_isolated_vertex(v))
            .collect();
        let duplicate_faces = (0..faces.len() as u32)
            .into_par_iter()
            .filter_map(|f| {
                // Across edge 0 (v0 v1) of f lies g; g has the same vertices iff its corner
                // opposite that edge is v2 of f.
                let (g, kg) = topo.across_edge(FaceId(f), 0)?;
                let opposite = faces[g.index()][(kg + 2) % 3];
                (f < g.0 && opposite == faces[f as usize][2]).then_some([FaceId(f), g])
            })
            .collect();
        Self {
            zero_area_faces: pick(1),
            near_degenerate_faces: pick(2),
            isolated_vertices,
            duplicate_faces,
            min_angle_degrees,
        }
    }
}

/// The edges `b − a` and `c − a` divided by `s`, their largest absolute component (1 when it is
/// zero), and `s`: products of the scaled edges cannot overflow or underflow.
fn scaled_edges<T: Real>(
    a: Vector3<T>,
    b: Vector3<T>,
    c: Vector3<T>,
) -> (Vector3<T>, Vector3<T>, T) {
    let (e1, e2) = (b - a, c - a);
    let s = e1.amax().max(e2.amax());
    let s = if s > T::zero() && s.is_finite() {
        s
    } else {
        T::one()
    };
    (e1 / s, e2 / s, s)
}

fn check_positions<T: Real>(positions: &[Vector3<T>]) -> Result<(), MeshError> {
    if let Some(v) = positions
        .par_iter()
        .position_first(|p| p.iter().any(|x| !x.is_finite()))
    {
        let axis = positions[v]
            .iter()
            .position(|x| !x.is_finite())
            .unwrap_or(0);
        return Err(MeshError::NonFiniteCoordinate {
            vertex: VertexId(v as u32),
            axis,
        });
    }
    Ok(())
}

impl<T: Real> TriMesh<T> {
    /// Validates the input and builds the topology.
    ///
    /// Checks, in this order (the first failure is returned, naming the element with the
    /// smallest id): at least one face; sizes addressable by `u32` ids; every index in range;
    /// no index repeated within a face; finite coordinates; every edge in at most two faces;
    /// neighbouring faces consistently oriented; the faces around each vertex form one fan.
    /// Degenerate but valid elements are listed in [`report`](Self::report).
    ///
    /// # Errors
    /// [`MeshError::Empty`], [`MeshError::TooLarge`], [`MeshError::IndexOutOfRange`],
    /// [`MeshError::RepeatedIndex`], [`MeshError::NonFiniteCoordinate`],
    /// [`MeshError::NonManifoldEdge`], [`MeshError::InconsistentOrientation`],
    /// [`MeshError::NonManifoldVertex`].
    ///
    /// # Example
    /// ```
    /// use dg_mesh::{MeshError, TriMesh, FaceId};
    /// use dg_core::Vector3;
    /// let p = vec![Vector3::new(0.0, 0.0, 0.0), Vector3::new(1.0, 0.0, 0.0), Vector3::new(0.0, 1.0, 0.0)];
    /// let err = TriMesh::try_new(p, vec![[0, 1, 3]]).unwrap_err();
    /// assert!(matches!(err, MeshError::IndexOutOfRange { face: FaceId(0), corner: 2, index: 3, .. }));
    /// ```
    pub fn try_new(positions: Vec<Vector3<T>>, faces: Vec<[u32; 3]>) -> Result<Self, MeshError> {
        if faces.is_empty() {
            return Err(MeshError::Empty);
        }
        let n = positions.len();
        if n > MAX_VERTICES || faces.len() > MAX_FACES {
            return Err(MeshError::TooLarge {
                n_vertices: n,
                n_faces: faces.len(),
                limit: MAX_FACES.min(MAX_VERTICES),
            });
        }
        let bad_face = |f: &[u32; 3]| {
            f.iter().any(|&i| i as usize >= n) || f[0] == f[1] || f[1] == f[2] || f[2] == f[0]
        };
        if let Some(fi) = faces.par_iter().position_first(bad_face) {
            let f = faces[fi];
            let face = FaceId(fi as u32);
            if let Some(corner) = f.iter().position(|&i| i as usize >= n) {
                return Err(MeshError::IndexOutOfRange {
                    face,
                    corner,
                    index: f[corner],
                    n_vertices: n,
                });
            }
            let index = if f[0] == f[1] || f[0] == f[2] {
                f[0]
            } else {
                f[1]
            };
            return Err(MeshError::RepeatedIndex { face, index });
        }
        check_positions(&positions)?;
        let topology = Topology::build(n, &faces)?;
        let report = MeshReport::compute(&positions, &faces, &topology);
        Ok(Self {
            positions,
            faces,
            topology,
            report,
        })
    }

    /// Validates plain arrays: positions as `[T; 3]` and faces with indices of any integer
    /// type (`u32`, `i64`, `usize`, …), as they come from other libraries. Negative indices
    /// and indices that do not fit `u32` are errors, not wrapped; then as [`try_new`](Self::try_new).
    ///
    /// # Errors
    /// [`MeshError::NegativeIndex`], [`MeshError::IndexTooLarge`] and the errors of
    /// [`try_new`](Self::try_new).
    ///
    /// ```
    /// use dg_mesh::{MeshError, TriMesh};
    /// let p = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
    /// let mesh = TriMesh::try_from_arrays(&p, &[[0i64, 1, 2]])?;
    /// assert_eq!(mesh.n_faces(), 1);
    /// let err = TriMesh::try_from_arrays(&p, &[[0i64, -1, 2]]).unwrap_err();
    /// assert!(matches!(err, MeshError::NegativeIndex { corner: 1, index: -1, .. }));
    /// # Ok::<(), MeshError>(())
    /// ```
    pub fn try_from_arrays<I>(positions: &[[T; 3]], faces: &[[I; 3]]) -> Result<Self, MeshError>
    where
        I: Copy + TryInto<i128>,
    {
        let n = positions.len();
        let mut converted = Vec::with_capacity(faces.len());
        for (f, face) in faces.iter().enumerate() {
            let mut out = [0u32; 3];
            for (corner, &index) in face.iter().enumerate() {
                let face_id = FaceId(u32::try_from(f).unwrap_or(u32::MAX));
                let wide: i128 = index.try_into().unwrap_or(i128::MAX);
                if wide < 0 {
                    return Err(MeshError::NegativeIndex {
                        face: face_id,
                        corner,
                        index: wide,
                    });
                }
                out[corner] = u32::try_from(wide).map_err(|_| MeshError::IndexTooLarge {
                    face: face_id,
                    corner,
                    index: wide,
                    n_vertices: n,
                })?;
            }
            converted.push(out);
        }
        let positions = positions
            .iter()
            .map(|p| Vector3::new(p[0], p[1], p[2]))
            .collect();
        Self::try_new(positions, converted)
    }

    /// The same connectivity with new vertex positions (for example a rigid motion or a
    /// scaling); the topology is reused, the report recomputed.
    ///
    /// # Errors
    /// [`MeshError::NonFiniteCoordinate`].
    ///
    /// # Panics
    /// If `positions.len() != self.n_vertices()` (a contract breach).
    pub fn try_with_positions(&self, positions: Vec<Vector3<T>>) -> Result<Self, MeshError> {
        assert_eq!(
            positions.len(),
            self.n_vertices(),
            "try_with_positions: {} positions given for {} vertices",
            positions.len(),
            self.n_vertices()
        );
        check_positions(&positions)?;
        let report = MeshReport::compute(&positions, &self.faces, &self.topology);
        Ok(Self {
            positions,
            faces: self.faces.clone(),
            topology: self.topology.clone(),
            report,
        })
    }

    /// Vertex positions (index = [`VertexId`]).
    pub fn positions(&self) -> &[Vector3<T>] {
        &self.positions
    }

    /// Faces as vertex index triples, counter-clockwise seen from outside (index = [`FaceId`]).
    pub fn faces(&self) -> &[[u32; 3]] {
        &self.faces
    }

    /// Number of vertices (including isolated ones).
    pub fn n_vertices(&self) -> usize {
        self.positions.len()
    }

    /// Number of faces.
    pub fn n_faces(&self) -> usize {
        self.faces.len()
    }

    /// Position of vertex `v`.
    ///
    /// # Panics
    /// If `v` is not a vertex of the mesh.
    pub fn position(&self, v: VertexId) -> Vector3<T> {
        self.positions[v.index()]
    }

    /// The three vertices of face `f`, counter-clockwise.
    ///
    /// # Panics
    /// If `f` is not a face of the mesh.
    pub fn face_vertices(&self, f: FaceId) -> [VertexId; 3] {
        self.faces[f.index()].map(VertexId)
    }

    /// The three corner positions of face `f`.
    ///
    /// # Panics
    /// If `f` is not a face of the mesh.
    pub fn face_positions(&self, f: FaceId) -> [Vector3<T>; 3] {
        self.faces[f.index()].map(|i| self.positions[i as usize])
    }

    /// The connectivity.
    pub fn topology(&self) -> &Topology {
        &self.topology
    }

    /// Degenerate, isolated and duplicate elements found during construction.
    pub fn report(&self) -> &MeshReport {
        &self.report
    }

    /// Componentwise minimum and maximum of the vertex positions (isolated vertices included).
    pub fn bounding_box(&self) -> (Vector3<T>, Vector3<T>) {
        let first = self
            .positions
            .first()
            .copied()
            .unwrap_or_else(Vector3::zeros);
        self.positions
            .iter()
            .fold((first, first), |(lo, hi), p| (lo.inf(p), hi.sup(p)))
    }

    /// Unit normal `(b−a)×(c−a) / |(b−a)×(c−a)|` of face `f`.
    ///
    /// For a face listed in [`MeshReport::zero_area_faces`] the normal is undefined and the
    /// **zero vector** is returned; use [`try_face_normal`](Self::try_face_normal) to get an
    /// error instead.
    ///
    /// # Panics
    /// If `f` is not a face of the mesh.
    pub fn face_normal(&self, f: FaceId) -> Vector3<T> {
        self.try_face_normal(f).unwrap_or_else(|_| Vector3::zeros())
    }

    /// Unit normal of face `f`, or an error for a face of zero area.
    ///
    /// # Errors
    /// [`MeshError::DegenerateFace`] when the cross product is zero or its norm is not a normal
    /// floating-point number.
    ///
    /// # Panics
    /// If `f` is not a face of the mesh.
    pub fn try_face_normal(&self, f: FaceId) -> Result<Vector3<T>, MeshError> {
        let [a, b, c] = self.face_positions(f);
        let (e1, e2, _) = scaled_edges(a, b, c);
        let n = e1.cross(&e2);
        let len = n.norm();
        let unit = n / len;
        if len > T::zero() && unit.iter().all(|x| x.is_finite()) {
            Ok(unit)
        } else {
            Err(MeshError::DegenerateFace { face: f })
        }
    }

    /// Area `|(b−a)×(c−a)| / 2` of face `f` (computed on scaled edges, so it neither
    /// underflows nor overflows while the area itself is representable).
    ///
    /// # Panics
    /// If `f` is not a face of the mesh.
    pub fn face_area(&self, f: FaceId) -> T {
        let [a, b, c] = self.face_positions(f);
        let (e1, e2, s) = scaled_edges(a, b, c);
        e1.cross(&e2).norm() * lit(0.5) * s * s
    }

    /// Total surface area.
    pub fn area(&self) -> T {
        (0..self.n_faces() as u32)
            .map(|f| self.face_area(FaceId(f)))
            .fold(T::zero(), |a, b| a + b)
    }

    /// Mean length of the edges (a mesh size `h` for tolerances and stencil radii).
    pub fn mean_edge_length(&self) -> T {
        let edges = self.topology.edges();
        let sum = edges
            .iter()
            .map(|e| (self.position(e[1]) - self.position(e[0])).norm())
            .fold(T::zero(), |a, b| a + b);
        sum / lit(edges.len().max(1) as f64)
    }

    /// Length of the longest edge.
    pub fn max_edge_length(&self) -> T {
        self.topology
            .edges()
            .iter()
            .map(|e| (self.position(e[1]) - self.position(e[0])).norm())
            .fold(T::zero(), |a, b| a.max(b))
    }
}
