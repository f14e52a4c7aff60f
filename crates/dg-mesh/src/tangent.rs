//! The tangent-plane domain of a vertex: projections onto the plane of its area-weighted normal.
//!
//! The normal of vertex `i` is the sum of the incident faces' `(b − a) × (c − a)` (area
//! weights), normalised; `e1` is the projection of the edge to the first fan neighbour onto the
//! plane, normalised, and `e2 = n × e1` (so `(e1, e2, n)` is right-handed and the chart is
//! oriented like the mesh). A point `p` gets the domain coordinates
//! `((p − v_i)·e1, (p − v_i)·e2)` and the height `(p − v_i)·n` ([`TangentFrame::local`]).
//! The map is linear, so a surface point with weights `b` in a face of the star maps to
//! `Σ_m b_m u_m`, the same rule as the polar chart's (this is the corner-coordinate contract
//! of the blend for the tangent-plane fits; `docs/METHOD.md`).
//!
//! Products of coordinates are formed after dividing the edge vectors by their largest
//! component, so the frame is the same at any scale (`1e±100` in `f64`).
//!
//! ```
//! use dg_core::Vector3;
//! use dg_mesh::{generators, TangentFrame, VertexId};
//! let mesh = generators::planar_grid::<f64>(4, 4, 1.0, 1.0)?;
//! let frame = TangentFrame::at_vertex(&mesh, VertexId(5)).expect("a regular star");
//! assert!((frame.normal - Vector3::z()).norm() < 1e-15);
//! let p = mesh.position(VertexId(6));
//! let local = frame.local(&p);
//! assert!(local.z.abs() < 1e-15); // a flat star has zero heights
//! # Ok::<(), dg_mesh::MeshError>(())
//! ```

use dg_core::{Parallelism, Real, Vector2, Vector3};
use rayon::prelude::*;

use crate::{TriMesh, VertexId};

/// An orthonormal right-handed frame at a vertex: origin, tangent pair and normal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TangentFrame<T: Real> {
    /// The vertex position.
    pub origin: Vector3<T>,
    /// First tangent axis.
    pub e1: Vector3<T>,
    /// Second tangent axis, `n × e1`.
    pub e2: Vector3<T>,
    /// Unit area-weighted vertex normal.
    pub normal: Vector3<T>,
}

/// `v / m` with `m` the largest absolute component (the zero vector stays zero).
fn normalised<T: Real>(v: Vector3<T>) -> Vector3<T> {
    let m = v.x.abs().max(v.y.abs()).max(v.z.abs());
    if m > T::zero() { v / m } else { v }
}

/// The unit vector along `v`, or `None` for a zero or non-finite vector.
fn unit<T: Real>(v: Vector3<T>) -> Option<Vector3<T>> {
    let v = normalised(v);
    let len = v.norm();
    (len > T::zero() && len.is_finite()).then(|| v / len)
}

/// The area-weighted normal of `v`: `Σ (b − a) × (c − a)` over its faces, normalised; `None`
/// for an isolated vertex or when the sum vanishes.
///
/// # Panics
/// If `v` is not a vertex of `mesh`.
pub fn area_weighted_normal<T: Real>(mesh: &TriMesh<T>, v: VertexId) -> Option<Vector3<T>> {
    let faces = mesh.topology().vertex_faces(v);
    // Scale all edge vectors by one factor (the largest coordinate difference in the star) so
    // that the cross products neither over- nor underflow and keep their relative weights.
    let mut scale = T::zero();
    for &f in faces {
        let [a, b, c] = mesh.face_positions(f);
        for d in [b - a, c - a] {
            scale = scale.max(d.x.abs()).max(d.y.abs()).max(d.z.abs());
        }
    }
    if scale <= T::zero() || !scale.is_finite() {
        return None;
    }
    let inv = T::one() / scale;
    let mut sum = Vector3::zeros();
    for &f in faces {
        let [a, b, c] = mesh.face_positions(f);
        sum += ((b - a) * inv).cross(&((c - a) * inv));
    }
    unit(sum)
}

impl<T: Real> TangentFrame<T> {
    /// The frame at `v` (module docs), or `None` for an isolated vertex, a vanishing normal, or
    /// a star whose every edge is parallel to the normal.
    ///
    /// # Panics
    /// If `v` is not a vertex of `mesh`.
    pub fn at_vertex(mesh: &TriMesh<T>, v: VertexId) -> Option<Self> {
        let normal = area_weighted_normal(mesh, v)?;
        let origin = mesh.position(v);
        let fan = mesh.topology().vertex_fan(v);
        let e1 = fan.iter().find_map(|&w| {
            let d = normalised(mesh.position(w) - origin);
            unit(d - normal * normal.dot(&d))
        })?;
        Some(Self {
            origin,
            e1,
            e2: normal.cross(&e1),
            normal,
        })
    }

    /// The frame with the given origin and normal, `e1` the projection of `towards` onto the
    /// plane (or, if that vanishes, of the coordinate axis least aligned with the normal).
    /// `None` if `normal` is zero or not finite.
    pub fn from_normal(
        origin: Vector3<T>,
        normal: Vector3<T>,
        towards: Vector3<T>,
    ) -> Option<Self> {
        let normal = unit(normal)?;
        let project = |d: Vector3<T>| {
            let d = normalised(d);
            unit(d - normal * normal.dot(&d))
        };
        let e1 = project(towards).or_else(|| {
            let a = normal.map(|c| c.abs());
            let axis = if a.x <= a.y && a.x <= a.z {
                Vector3::x()
            } else if a.y <= a.z {
                Vector3::y()
            } else {
                Vector3::z()
            };
            project(axis)
        })?;
        Some(Self {
            origin,
            e1,
            e2: normal.cross(&e1),
            normal,
        })
    }

    /// `((p − o)·e1, (p − o)·e2, (p − o)·n)`: tangent-plane coordinates and height of `p`.
    pub fn local(&self, p: &Vector3<T>) -> Vector3<T> {
        let d = p - self.origin;
        Vector3::new(d.dot(&self.e1), d.dot(&self.e2), d.dot(&self.normal))
    }

    /// The tangent-plane coordinates `((p − o)·e1, (p − o)·e2)` of `p`.
    pub fn project(&self, p: &Vector3<T>) -> Vector2<T> {
        let d = p - self.origin;
        Vector2::new(d.dot(&self.e1), d.dot(&self.e2))
    }

    /// `[e1, e2, n]`.
    pub fn axes(&self) -> [Vector3<T>; 3] {
        [self.e1, self.e2, self.normal]
    }
}

/// The tangent frame of every vertex (`None` where [`TangentFrame::at_vertex`] has none), in
/// parallel or not (same result).
pub fn tangent_frames<T: Real>(
    mesh: &TriMesh<T>,
    parallelism: Parallelism,
) -> Vec<Option<TangentFrame<T>>> {
    let frame = |i: usize| TangentFrame::at_vertex(mesh, VertexId(i as u32));
    match parallelism {
        Parallelism::Sequential => (0..mesh.n_vertices()).map(frame).collect(),
        Parallelism::Rayon => (0..mesh.n_vertices())
            .into_par_iter()
            .with_min_len(1024)
            .map(frame)
            .collect(),
    }
}
