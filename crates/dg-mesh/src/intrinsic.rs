//! The intrinsic geometry of a triangle mesh: edge lengths, corner angles, angle sums.
//!
//! Everything that only needs the metric of the piecewise-flat surface — exact geodesics, the
//! polar (log-map) charts of vertex stars, angle defects — reads it from
//! [`IntrinsicGeometry`], indexed by the half-edges of the [`Topology`]: half-edge
//! `h = 3f + k` carries the length of its edge and the **corner angle at its origin** inside
//! its face (the angle between `h` and the reversed `h.prev()`), so a vertex's angle sum is the
//! sum over [`Topology::vertex_half_edges`].
//!
//! # Numerics
//! - From a mesh ([`IntrinsicGeometry::new`]), lengths are `|x_b − x_a|` and angles
//!   `atan2(|a × b|, a · b)` of the two edge vectors, each vector first divided by its largest
//!   component, so nothing over- or underflows: the result is invariant under scaling the mesh
//!   by `1e±100` (and beyond) up to rounding, and accurate for needles and slivers.
//! - From edge lengths alone ([`IntrinsicGeometry::try_from_edge_lengths`]), angles come from
//!   Kahan's formula for a triangle given by its sides (W. Kahan, "Miscalculating area and
//!   angles of a needle-like triangle", 2014), accurate to a few ulps even for needles; lengths
//!   are normalised by the face's longest side first.
//! - Angle sums are accumulated in counter-clockwise fan order, so they are the same for every
//!   [`Parallelism`].

use dg_core::{Parallelism, Real, Vector2, Vector3, to_f64};
use rayon::prelude::*;

use crate::{EdgeId, FaceId, HalfEdgeId, MeshError, Topology, TriMesh, VertexId};

/// Edge lengths, corner angles and vertex angle sums of a mesh (see the [module docs](self)).
///
/// ```
/// use dg_mesh::{generators, IntrinsicGeometry, HalfEdgeId, VertexId};
/// let mesh = generators::planar_grid::<f64>(4, 4, 1.0, 1.0)?;
/// let geometry = IntrinsicGeometry::new(&mesh);
/// // A flat interior vertex has an angle sum of 2π.
/// let v = VertexId(5);
/// assert!(!mesh.topology().is_boundary_vertex(v));
/// assert!((geometry.angle_sum(v) - std::f64::consts::TAU).abs() < 1e-14);
/// // The three angles of a face sum to π.
/// let s: f64 = (0..3).map(|k| geometry.corner_angle(HalfEdgeId(k))).sum();
/// assert!((s - std::f64::consts::PI).abs() < 1e-14);
/// # Ok::<(), dg_mesh::MeshError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct IntrinsicGeometry<T> {
    /// Per half-edge: the length of its edge.
    lengths: Vec<T>,
    /// Per half-edge: the corner angle at its origin inside its face, in `[0, π]`.
    angles: Vec<T>,
    /// Per vertex: the sum of its corner angles (0 for an isolated vertex).
    angle_sums: Vec<T>,
}

/// `v / max|v_i|` and `max|v_i|` (zero vector: itself and 0).
fn normalised<T: Real>(v: Vector3<T>) -> (Vector3<T>, T) {
    let m = v.x.abs().max(v.y.abs()).max(v.z.abs());
    if m > T::zero() {
        (v / m, m)
    } else {
        (v, T::zero())
    }
}

/// `|v|` without overflow or underflow of the squares.
fn length<T: Real>(v: Vector3<T>) -> T {
    let (u, m) = normalised(v);
    m * u.norm()
}

/// The angle between two vectors, `atan2(|a × b|, a · b)` on normalised copies (0 if one is
/// zero).
fn angle_between<T: Real>(a: Vector3<T>, b: Vector3<T>) -> T {
    let (a, ma) = normalised(a);
    let (b, mb) = normalised(b);
    if ma == T::zero() || mb == T::zero() {
        return T::zero();
    }
    a.cross(&b).norm().atan2(a.dot(&b))
}

/// Kahan's angle opposite side `c` of a triangle with sides `a, b, c` (any order of `a, b`),
/// or `None` if the sides violate the triangle inequality by more than rounding.
///
/// With `a ≥ b`: `μ = c − (a − b)` if `b ≥ c`, else `b − (a − c)`, and
/// `C = 2 atan(√(((a − b) + c) μ / ((a + (b + c)) ((a − c) + b))))`, parentheses as written.
fn kahan_angle<T: Real>(a: T, b: T, c: T) -> Option<T> {
    let (a, b) = if a >= b { (a, b) } else { (b, a) };
    let mu = if b >= c { c - (a - b) } else { b - (a - c) };
    let num = ((a - b) + c) * mu;
    let den = (a + (b + c)) * ((a - c) + b);
    // Slack for sides that come from rounded data: a few ulps of the longest side.
    let slack = lit_slack::<T>() * a.max(c);
    if mu < -slack || (a - c) + b < -slack {
        return None;
    }
    if den <= T::zero() {
        // c = a + b: the angle is flat.
        return Some(T::pi());
    }
    let ratio = (num / den).max(T::zero());
    Some((T::one() + T::one()) * ratio.sqrt().atan())
}

fn lit_slack<T: Real>() -> T {
    dg_core::epsilon::<T>() * dg_core::lit::<T>(8.0)
}

impl<T: Real> IntrinsicGeometry<T> {
    /// The intrinsic geometry of a mesh's positions (in parallel).
    pub fn new(mesh: &TriMesh<T>) -> Self {
        Self::new_with(mesh, Parallelism::default())
    }

    /// [`new`](Self::new) with a choice of [`Parallelism`] (the result is the same).
    pub fn new_with(mesh: &TriMesh<T>, parallelism: Parallelism) -> Self {
        let positions = mesh.positions();
        let per_face = |f: &[u32; 3]| {
            let p = f.map(|i| positions[i as usize]);
            let e = [p[1] - p[0], p[2] - p[1], p[0] - p[2]];
            let lengths = e.map(length);
            // Corner k lies between e[k] (leaving it) and −e[k+2] (arriving edge, reversed).
            let angles: [T; 3] = std::array::from_fn(|k| angle_between(e[k], -e[(k + 2) % 3]));
            (lengths, angles)
        };
        let faces = mesh.faces();
        let pairs: Vec<([T; 3], [T; 3])> = match parallelism {
            Parallelism::Sequential => faces.iter().map(per_face).collect(),
            Parallelism::Rayon => faces.par_iter().map(per_face).collect(),
        };
        Self::from_face_values(mesh.topology(), pairs, parallelism)
    }

    /// The intrinsic geometry of given edge lengths (`edge_lengths[e]` for every [`EdgeId`] of
    /// `topology`): for intrinsic triangulations, or metrics that do not come from positions.
    ///
    /// # Errors
    /// [`MeshError::LengthMismatch`] if `edge_lengths` does not have one entry per edge;
    /// [`MeshError::InvalidEdgeLengths`] for the first face whose lengths are not finite and
    /// non-negative or violate the triangle inequality (beyond rounding).
    pub fn try_from_edge_lengths(
        topology: &Topology,
        edge_lengths: &[T],
        parallelism: Parallelism,
    ) -> Result<Self, MeshError> {
        if edge_lengths.len() != topology.n_edges() {
            return Err(MeshError::LengthMismatch {
                what: "edge lengths",
                expected: topology.n_edges(),
                found: edge_lengths.len(),
            });
        }
        let per_face = |f: usize| -> Result<([T; 3], [T; 3]), MeshError> {
            let l = topology
                .face_edges(FaceId(f as u32))
                .map(|e: EdgeId| edge_lengths[e.index()]);
            let invalid = || MeshError::InvalidEdgeLengths {
                face: FaceId(f as u32),
                lengths: l.map(to_f64),
            };
            if !l.iter().all(|x| x.is_finite() && *x >= T::zero()) {
                return Err(invalid());
            }
            let m = l[0].max(l[1]).max(l[2]);
            if m == T::zero() {
                return Ok((l, [T::zero(); 3]));
            }
            let s = l.map(|x| x / m);
            // Corner k is opposite side k+1 (from corner k+1 to k+2), between sides k and k+2.
            let mut angles = [T::zero(); 3];
            for k in 0..3 {
                angles[k] =
                    kahan_angle(s[k], s[(k + 2) % 3], s[(k + 1) % 3]).ok_or_else(invalid)?;
            }
            Ok((l, angles))
        };
        let n = topology.n_faces();
        let pairs: Result<Vec<_>, MeshError> = match parallelism {
            Parallelism::Sequential => (0..n).map(per_face).collect(),
            Parallelism::Rayon => (0..n).into_par_iter().map(per_face).collect(),
        };
        Ok(Self::from_face_values(topology, pairs?, parallelism))
    }

    fn from_face_values(
        topology: &Topology,
        pairs: Vec<([T; 3], [T; 3])>,
        parallelism: Parallelism,
    ) -> Self {
        let mut lengths = Vec::with_capacity(3 * pairs.len());
        let mut angles = Vec::with_capacity(3 * pairs.len());
        for (l, a) in pairs {
            lengths.extend_from_slice(&l);
            angles.extend_from_slice(&a);
        }
        let sum = |v: usize| {
            topology
                .vertex_half_edges(VertexId(v as u32))
                .iter()
                .fold(T::zero(), |acc, h| acc + angles[h.index()])
        };
        let n = topology.n_vertices();
        let angle_sums = match parallelism {
            Parallelism::Sequential => (0..n).map(sum).collect(),
            Parallelism::Rayon => (0..n).into_par_iter().map(sum).collect(),
        };
        Self {
            lengths,
            angles,
            angle_sums,
        }
    }

    /// The length of the edge of half-edge `h`.
    ///
    /// # Panics
    /// If `h` is not a half-edge of the mesh.
    #[inline]
    pub fn length(&self, h: HalfEdgeId) -> T {
        self.lengths[h.index()]
    }

    /// The corner angle at the origin of `h` inside `h.face()`, in `[0, π]`.
    ///
    /// # Panics
    /// If `h` is not a half-edge of the mesh.
    #[inline]
    pub fn corner_angle(&self, h: HalfEdgeId) -> T {
        self.angles[h.index()]
    }

    /// The sum of the corner angles at `v` (`2π` at a flat interior vertex, more at a saddle,
    /// less at a convex vertex; 0 for an isolated vertex).
    ///
    /// # Panics
    /// If `v` is not a vertex of the mesh.
    #[inline]
    pub fn angle_sum(&self, v: VertexId) -> T {
        self.angle_sums[v.index()]
    }

    /// The angle defect of `v`: `2π − Θ` inside, `π − Θ` on the boundary (the discrete
    /// Gaussian curvature; over a mesh the defects sum to `2π χ`).
    ///
    /// # Panics
    /// If `v` is not a vertex of `topology`.
    pub fn angle_defect(&self, topology: &Topology, v: VertexId) -> T {
        let full = if topology.is_boundary_vertex(v) {
            T::pi()
        } else {
            T::two_pi()
        };
        full - self.angle_sum(v)
    }

    /// The third corner of `h.face()` in the frame of `h`: the origin of `h` at `(0, 0)`, its
    /// destination at `(length(h), 0)`, the face on the side `y ≥ 0`.
    ///
    /// # Panics
    /// If `h` is not a half-edge of the mesh.
    pub fn opposite_corner(&self, h: HalfEdgeId) -> Vector2<T> {
        let l = self.length(h.prev());
        let a = self.corner_angle(h);
        Vector2::new(l * a.cos(), l * a.sin())
    }

    /// Per half-edge lengths (index = [`HalfEdgeId`]).
    pub fn lengths(&self) -> &[T] {
        &self.lengths
    }

    /// Per half-edge corner angles (index = [`HalfEdgeId`]).
    pub fn corner_angles(&self) -> &[T] {
        &self.angles
    }

    /// Per vertex angle sums (index = [`VertexId`]).
    pub fn angle_sums(&self) -> &[T] {
        &self.angle_sums
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use dg_core::{epsilon, lit};

    fn tol<T: Real>(k: f64) -> T {
        epsilon::<T>() * lit(k)
    }

    fn check_kahan<T: Real>() {
        let deg = |x: T| to_f64(x).to_degrees();
        let c = kahan_angle::<T>(lit(4.0), lit(3.0), lit(5.0)).unwrap();
        assert!((deg(c) - 90.0).abs() < 1e-4);
        let c = kahan_angle::<T>(T::one(), T::one(), T::one()).unwrap();
        assert!((c - T::pi() / lit(3.0)).abs() < tol::<T>(4.0));
        // A needle: sides 1, 1, 1e-3 (in f64 units); the small angle is 2 asin(5e-4).
        let c = kahan_angle::<T>(T::one(), T::one(), lit(1e-3)).unwrap();
        let exact: T = lit(2.0 * (5e-4f64).asin());
        assert!((c - exact).abs() <= exact * tol::<T>(8.0));
        // Flat and impossible triangles.
        assert_eq!(
            kahan_angle::<T>(T::one(), T::one(), lit(2.0)),
            Some(T::pi())
        );
        assert!(kahan_angle::<T>(T::one(), T::one(), lit(2.1)).is_none());
    }

    #[test]
    fn kahan_angles_f32() {
        check_kahan::<f32>();
    }

    #[test]
    fn kahan_angles_f64() {
        check_kahan::<f64>();
    }
}
