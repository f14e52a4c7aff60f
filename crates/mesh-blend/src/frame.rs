//! The triangle frame of a face and the outputs shared by both methods.

use dg_core::{Curvature, Matrix2, Real, Vector2, Vector3, symmetric_eigen2};
use dg_mesh::{FaceId, TriMesh};

/// The orthonormal frame of a face: `s = (v1 − v0)/|v1 − v0|`, `n = (v1−v0)×(v2−v0)` normalised,
/// `t = n × s`. The blended patch at a point `p̄` of the face is parametrized over this frame
/// with origin at `p̄` (docs/METHOD.md, step 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TriangleFrame<T: Real> {
    /// Unit s-axis, along the first edge `v0 → v1`.
    pub s_axis: Vector3<T>,
    /// Unit t-axis, `n × s`.
    pub t_axis: Vector3<T>,
    /// Unit face normal.
    pub normal: Vector3<T>,
}

impl<T: Real> TriangleFrame<T> {
    /// The frame of face `f`, or `None` if the face or its first edge has zero length / area.
    ///
    /// # Panics
    /// If `f` is not a face of `mesh`.
    pub fn of_face(mesh: &TriMesh<T>, f: FaceId) -> Option<Self> {
        let [a, b, c] = mesh.face_positions(f);
        let e = b - a;
        let len = e.norm();
        let cross = e.cross(&(c - a));
        let area2 = cross.norm();
        if !(len > T::zero() && area2 > T::zero() && len.is_finite() && area2.is_finite()) {
            return None;
        }
        let s_axis = e / len;
        let normal = cross / area2;
        Some(Self {
            s_axis,
            t_axis: normal.cross(&s_axis),
            normal,
        })
    }

    /// The world vector `w_s s + w_t t` of frame components `w`.
    pub fn to_world(&self, w: &Vector2<T>) -> Vector3<T> {
        self.s_axis * w.x + self.t_axis * w.y
    }

    /// The frame components `(d·s, d·t)` of a world vector (its projection on the face plane).
    pub fn to_frame(&self, d: &Vector3<T>) -> Vector2<T> {
        Vector2::new(self.s_axis.dot(d), self.t_axis.dot(d))
    }

    /// `(cos θ, sin θ)` of the signed angle `θ = atan2((s × d)·n, s·d)` from the s-axis to `d`,
    /// or `None` if `d` has no component in the face plane.
    ///
    /// `(s × d)·n = d·(n × s) = d·t`, so this is the polar angle of `d` in the frame; cosine and
    /// sine are returned directly (`(s·d, (s×d)·n) / |(s·d, (s×d)·n)|`), which equals `cos`/`sin` of the
    /// `atan2` angle without evaluating trigonometric functions. The same expression is used for
    /// every corner.
    pub fn signed_angle_cos_sin(&self, d: &Vector3<T>) -> Option<(T, T)> {
        let x = self.s_axis.dot(d);
        let y = self.s_axis.cross(d).dot(&self.normal);
        let r = (x * x + y * y).sqrt();
        (r > T::zero() && r.is_finite()).then(|| (x / r, y / r))
    }
}

/// The metric tensor at a point: `G` in the triangle frame and its eigen-axes for glyphs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MetricTensor<T: Real> {
    /// `G = JᵀJ` of the patch over the triangle frame (identity for the linear baseline).
    pub matrix: Matrix2<T>,
    /// Eigenvalues `[λ_max, λ_min]` of `G`.
    pub eigenvalues: [T; 2],
    /// Glyph axes (paper Fig. 3): the unit eigenvector `w_k` of `G`, as a world vector in the
    /// face plane (`w_s s + w_t t`), scaled by `1/√λ_k` — the parameter step whose image on the
    /// smooth surface has unit length. Order as `eigenvalues`.
    pub axes: [Vector3<T>; 2],
}

impl<T: Real> MetricTensor<T> {
    /// The tensor of metric `g` over `frame`.
    ///
    /// `g` should be positive definite (it is for a non-degenerate patch); an axis whose
    /// eigenvalue is not positive gets length 0 instead of a NaN.
    pub fn new(g: Matrix2<T>, frame: &TriangleFrame<T>) -> Self {
        let eig = symmetric_eigen2(&g);
        let scale = |l: T| {
            if l > T::zero() {
                T::one() / l.sqrt()
            } else {
                T::zero()
            }
        };
        Self {
            matrix: g,
            eigenvalues: [eig.max, eig.min],
            axes: [
                frame.to_world(&eig.v_max) * scale(eig.max),
                frame.to_world(&eig.v_min) * scale(eig.min),
            ],
        }
    }
}

/// Shape quantities at a surface point (either method).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointGeometry<T: Real> {
    /// The point: on the blended surface (smooth) or on the mesh (linear).
    pub position: Vector3<T>,
    /// Unit normal (smooth: of the blended patch; linear: normalised interpolated vertex normal).
    pub normal: Vector3<T>,
    /// Metric tensor over the triangle frame.
    pub metric: MetricTensor<T>,
    /// `K`, `H`, `k1 ≥ k2` and principal directions (world vectors).
    pub curvature: Curvature<T>,
}
