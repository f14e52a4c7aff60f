//! The paper's blending (§4.2, METHOD.md step 2): T0/T1 reparametrization of the three corner
//! quadrics to the triangle frame, composition in closed form, barycentric blend.

use dg_core::{
    AffineMap2, FieldJet, FieldOperators, JetGeometry, LocalField, LocalParametrization, Matrix2,
    QuadraticField, Quadric, Real, Vector2, Vector3, epsilon, lit,
};
use dg_mesh::{FaceId, VertexId};

use crate::BlendError;
use crate::frame::{MetricTensor, PointGeometry, TriangleFrame};

/// The jet of a quadratic's coefficients at the origin `(0, 0)`.
pub(crate) fn field_jet_at_origin<T: Real>(c: &[T; 6]) -> FieldJet<T> {
    let two = T::one() + T::one();
    FieldJet {
        f: c[0],
        f_s: c[1],
        f_t: c[2],
        f_ss: c[3] * two,
        f_st: c[4],
        f_tt: c[5] * two,
    }
}

/// The jets of the six basis monomials `1, s, t, s², st, t²` at the origin.
pub(crate) fn basis_jets<T: Real>() -> [FieldJet<T>; 6] {
    std::array::from_fn(|k| {
        let mut c = [T::zero(); 6];
        c[k] = T::one();
        field_jet_at_origin(&c)
    })
}

/// The affine map `T_c = T0 ∘ T1` of one corner: `(s, t) ↦ p̃ + [e0 e1] R(−θ) (s, t)`.
///
/// `p̃` is the image of the point in the corner's domain, `dir` the domain direction that `e0'`
/// is the image of (`p̃` itself, or the next edge at the vertex), `(cos θ, sin θ)` the signed angle
/// from the triangle s-axis to the matching 3D direction. `e0' = J dir / |J dir|`,
/// `e1' = n × e0'`, `e_k = J⁺ e_k'` (not normalised). `None` if the quadric is degenerate there.
pub(crate) fn corner_map<T: Real>(
    quadric: &Quadric<T>,
    p_tilde: Vector2<T>,
    dir: Vector2<T>,
    (cos, sin): (T, T),
) -> Option<AffineMap2<T>> {
    let jet = quadric.jet(p_tilde.x, p_tilde.y);
    let (xs, xt) = (jet.x_s, jet.x_t);
    // G = [[E, F], [F, G]], det G = |x_s × x_t|²; regular when |x_s × x_t| > 16 ε |x_s| |x_t|
    // (the test of `JetGeometry::try_new`, squared).
    let (e, f, g) = (xs.dot(&xs), xs.dot(&xt), xt.dot(&xt));
    let cross = xs.cross(&xt);
    let det = cross.norm_squared();
    let bound = lit::<T>(16.0) * epsilon::<T>();
    let regular = det > bound * bound * e * g;
    if !(regular && det.is_finite()) {
        return None;
    }
    let normal = cross / det.sqrt();
    let image = xs * dir.x + xt * dir.y;
    let len = image.norm();
    if !(len > T::zero() && len.is_finite()) {
        return None;
    }
    let e0p = image / len;
    let e1p = normal.cross(&e0p);
    // J⁺ v = G⁻¹ Jᵀ v.
    let pull = |v: &Vector3<T>| {
        let (a, b) = (xs.dot(v), xt.dot(v));
        Vector2::new((g * a - f * b) / det, (e * b - f * a) / det)
    };
    let (e0, e1) = (pull(&e0p), pull(&e1p));
    // [e0 e1] R(−θ), R(−θ) = [[cos, sin], [−sin, cos]].
    let linear = Matrix2::from_columns(&[e0 * cos - e1 * sin, e0 * sin + e1 * cos]);
    Some(AffineMap2::new(p_tilde, linear))
}

/// The blended patch at one surface point, with everything that does not depend on a field:
/// the three corner maps `T_c`, the blended geometry quadric and its first-order geometry.
///
/// Built once per point by [`SurfaceEvaluator::frame`](crate::SurfaceEvaluator::frame); then
/// [`geometry`](Self::geometry) and any number of [`field`](Self::field) evaluations reuse it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BlendedPoint<T: Real> {
    pub(crate) face: FaceId,
    pub(crate) vertices: [VertexId; 3],
    pub(crate) bary: [T; 3],
    pub(crate) frame: TriangleFrame<T>,
    pub(crate) maps: [AffineMap2<T>; 3],
    pub(crate) patch: Quadric<T>,
    pub(crate) geometry: JetGeometry<T>,
}

impl<T: Real> BlendedPoint<T> {
    /// Builds the blended patch at the point with weights `bary` of `face`.
    ///
    /// `p_tilde[c]` are the images of the point in the corner domains, `edge_dir[c]` the domain
    /// coordinate of the next corner (used when `p̃_c = 0`), `offsets[c][m] = v_m − v_c`.
    pub(crate) fn build(
        face: FaceId,
        vertices: [VertexId; 3],
        bary: [T; 3],
        frame: TriangleFrame<T>,
        corner_coords: &[[Vector2<T>; 3]; 3],
        positions: [Vector3<T>; 3],
        quadrics: [&Quadric<T>; 3],
    ) -> Result<Self, BlendError> {
        let mut maps = [AffineMap2::identity(); 3];
        let mut composed = [Quadric::zero(); 3];
        for c in 0..3 {
            let (j, k) = ((c + 1) % 3, (c + 2) % 3);
            let u = &corner_coords[c];
            let p_tilde = u[j] * bary[j] + u[k] * bary[k];
            // p̄ − v_c, computed from the edge vectors so that tiny weights keep their direction.
            let d =
                (positions[j] - positions[c]) * bary[j] + (positions[k] - positions[c]) * bary[k];
            let at_vertex = p_tilde == Vector2::zeros() || d == Vector3::zeros();
            let (dir, d3) = if at_vertex {
                (u[j], positions[j] - positions[c])
            } else {
                (p_tilde, d)
            };
            let corner_error = BlendError::DegenerateCorner {
                face,
                vertex: vertices[c],
            };
            let angle = frame
                .signed_angle_cos_sin(&d3)
                .ok_or_else(|| corner_error.clone())?;
            maps[c] = corner_map(quadrics[c], p_tilde, dir, angle).ok_or(corner_error)?;
            composed[c] = quadrics[c].compose_affine(&maps[c]);
        }
        let patch = Quadric::blend3(bary, [&composed[0], &composed[1], &composed[2]]);
        let geometry = JetGeometry::try_new(&patch.jet(T::zero(), T::zero()))
            .map_err(|source| BlendError::DegeneratePatch { face, source })?;
        Ok(Self {
            face,
            vertices,
            bary,
            frame,
            maps,
            patch,
            geometry,
        })
    }

    /// The face of the point.
    pub fn face(&self) -> FaceId {
        self.face
    }

    /// The barycentric weights of the point.
    pub fn bary(&self) -> [T; 3] {
        self.bary
    }

    /// The triangle frame the patch is parametrized over (origin at `p̄`).
    pub fn triangle_frame(&self) -> &TriangleFrame<T> {
        &self.frame
    }

    /// The three corner maps `T_c` from the triangle frame to the corner domains.
    pub fn corner_maps(&self) -> &[AffineMap2<T>; 3] {
        &self.maps
    }

    /// The blended geometry patch `x_p(s, t) = Σ_c b_c x_c(T_c(s, t))` over the triangle frame,
    /// origin at `p̄`.
    pub fn patch(&self) -> &Quadric<T> {
        &self.patch
    }

    /// The first-order geometry of the blended patch at the origin.
    pub fn jet_geometry(&self) -> &JetGeometry<T> {
        &self.geometry
    }

    /// Position, normal, metric tensor and curvatures of the blended patch at the origin.
    pub fn geometry(&self) -> PointGeometry<T> {
        PointGeometry {
            position: self.geometry.point(),
            normal: self.geometry.normal(),
            metric: MetricTensor::new(self.geometry.metric(), &self.frame),
            curvature: self.geometry.curvature(),
        }
    }

    /// The blended field patch `f_p(s, t) = Σ_c b_c f_c(T_c(s, t))` for one quadratic field per
    /// vertex (the fit/blend contract: constant coefficient `f_i`).
    ///
    /// # Errors
    /// [`BlendError::LengthMismatch`] if `fields` does not cover the vertices of the face.
    pub fn field_patch(
        &self,
        fields: &[QuadraticField<T>],
    ) -> Result<QuadraticField<T>, BlendError> {
        let get = |c: usize| {
            fields
                .get(self.vertices[c].index())
                .ok_or(BlendError::LengthMismatch {
                    what: "field",
                    found: fields.len(),
                    expected: self.vertices[c].index() + 1,
                })
        };
        let (f0, f1, f2) = (get(0)?, get(1)?, get(2)?);
        let composed = [
            f0.compose_affine(&self.maps[0]),
            f1.compose_affine(&self.maps[1]),
            f2.compose_affine(&self.maps[2]),
        ];
        Ok(QuadraticField::blend3(
            self.bary,
            [&composed[0], &composed[1], &composed[2]],
        ))
    }

    /// Value, 3D gradient, Hessian (triangle-frame components, eigenvalues relative to the
    /// metric, 3D eigenvectors) and Laplacian of the blended field at the point.
    ///
    /// # Errors
    /// [`BlendError::LengthMismatch`] as [`field_patch`](Self::field_patch);
    /// [`BlendError::NonFinite`] if the blended field jet is not finite.
    pub fn field(&self, fields: &[QuadraticField<T>]) -> Result<FieldOperators<T>, BlendError> {
        let jet = self.field_patch(fields)?.field_jet(T::zero(), T::zero());
        if !jet.is_finite() {
            return Err(BlendError::NonFinite { face: self.face });
        }
        Ok(self.geometry.field_operators(&jet))
    }

    /// The linear functionals of the field outputs in the per-vertex field coefficients:
    /// `w[c][o]` (a 6-vector over the coefficients `1, s, t, s², st, t²` of the field quadric of
    /// corner `c`) such that output `o` ∈ (value, ∇f_x, ∇f_y, ∇f_z, Δf) `= Σ_c w[c][o] · f_c`.
    pub fn field_functionals(&self) -> [[[T; 6]; 5]; 3] {
        // Functionals of the blended coefficients d.
        let jets = basis_jets::<T>();
        let mut ell = [[T::zero(); 6]; 5];
        for k in 0..6 {
            let g = self.geometry.gradient(&jets[k]);
            ell[0][k] = jets[k].f;
            ell[1][k] = g.x;
            ell[2][k] = g.y;
            ell[3][k] = g.z;
            ell[4][k] = self.geometry.laplacian(&jets[k]);
        }
        let mut out = [[[T::zero(); 6]; 5]; 3];
        for c in 0..3 {
            for k in 0..6 {
                let mut e = [T::zero(); 6];
                e[k] = T::one();
                let col = QuadraticField::new(e).compose_affine(&self.maps[c]).coeffs;
                for o in 0..5 {
                    let mut acc = T::zero();
                    for j in 0..6 {
                        acc += ell[o][j] * col[j];
                    }
                    out[c][o][k] = acc * self.bary[c];
                }
            }
        }
        out
    }
}
