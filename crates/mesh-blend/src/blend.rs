//! The paper's blending (§4.2, `docs/METHOD.md` step 2) for any vertex patch: T0/T1
//! reparametrization of the three corner patches to the triangle frame and the barycentric
//! blend of their 2-jets at the mapped points.
//!
//! The blended patch at `p̄` is `x_p(s, t) = Σ_c b_c x_c(T_c(s, t))` with the weights frozen at
//! `p̄`; every operator needs only its 2-jet at the origin, which is
//! `Σ_c b_c · jet_c(p̃_c)` reparametrized by the linear part `A_c` of `T_c` (the chain rule for
//! an affine map). So nothing here depends on the kind or degree of the vertex patches.

use dg_core::{
    AffineMap2, FieldJet, FieldOperators, HeightPatch, JetGeometry, LocalField,
    LocalParametrization, MAX_MONOMIALS, Matrix2, MonomialBasis, Patch, Quadric, Real, SurfaceJet,
    Vector2, Vector3, epsilon, lit,
};
use dg_mesh::{FaceId, VertexId};

use crate::BlendError;
use crate::frame::{MetricTensor, PointGeometry, TriangleFrame};

/// A vertex patch the blend can use: a local parametrization whose fields (fitted in the same
/// domain) are polynomials in a known [`MonomialBasis`]. The basis is needed only to turn the
/// field outputs into sparse operators ([`SparseEvaluation`](crate::SparseEvaluation)).
pub trait VertexPatch<T: Real>: LocalParametrization<T> + Sync {
    /// The monomial basis of the scalar fields fitted in this patch's domain.
    fn field_basis(&self) -> MonomialBasis<T>;
}

impl<T: Real> VertexPatch<T> for Patch<T> {
    fn field_basis(&self) -> MonomialBasis<T> {
        Patch::field_basis(self)
    }
}

impl<T: Real> VertexPatch<T> for Quadric<T> {
    fn field_basis(&self) -> MonomialBasis<T> {
        MonomialBasis::quadratic()
    }
}

impl<T: Real> VertexPatch<T> for HeightPatch<T> {
    fn field_basis(&self) -> MonomialBasis<T> {
        self.basis
    }
}

/// The field jets of the basis monomials (and of the constant) at `(s, t)`:
/// `jets[0]` is the constant 1, `jets[1 + k]` the monomial `k`.
pub(crate) fn basis_field_jets<T: Real>(
    basis: &MonomialBasis<T>,
    s: T,
    t: T,
) -> [FieldJet<T>; MAX_MONOMIALS + 1] {
    let raw = basis.jets(s, t);
    std::array::from_fn(|k| {
        if k == 0 {
            FieldJet::constant(T::one())
        } else {
            FieldJet::from_components(raw[k - 1])
        }
    })
}

/// The affine map `T_c = T0 ∘ T1` of one corner: `(s, t) ↦ p̃ + [e0 e1] R(−θ) (s, t)`.
///
/// `jet` is the corner patch's jet at `p̃`, `dir` the domain direction that `e0'` is the image of
/// (`p̃` itself, or the next edge at the vertex), `(cos θ, sin θ)` the signed angle from the
/// triangle s-axis to the matching 3D direction. `e0' = J dir / |J dir|`, `e1' = n × e0'`,
/// `e_k = J⁺ e_k'` (not normalised). `None` if the patch is degenerate there.
pub(crate) fn corner_map<T: Real>(
    jet: &SurfaceJet<T>,
    p_tilde: Vector2<T>,
    dir: Vector2<T>,
    (cos, sin): (T, T),
) -> Option<AffineMap2<T>> {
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

/// `Σ_c w_c · jets[c]` for surface jets.
fn blend_surface_jets<T: Real>(w: [T; 3], jets: [SurfaceJet<T>; 3]) -> SurfaceJet<T> {
    let mix = |f: fn(&SurfaceJet<T>) -> Vector3<T>| {
        f(&jets[0]) * w[0] + f(&jets[1]) * w[1] + f(&jets[2]) * w[2]
    };
    SurfaceJet {
        x: mix(|j| j.x),
        x_s: mix(|j| j.x_s),
        x_t: mix(|j| j.x_t),
        x_ss: mix(|j| j.x_ss),
        x_st: mix(|j| j.x_st),
        x_tt: mix(|j| j.x_tt),
    }
}

/// `Σ_c w_c · jets[c]` for field jets.
fn blend_field_jets<T: Real>(w: [T; 3], jets: [FieldJet<T>; 3]) -> FieldJet<T> {
    let mix =
        |f: fn(&FieldJet<T>) -> T| f(&jets[0]) * w[0] + f(&jets[1]) * w[1] + f(&jets[2]) * w[2];
    FieldJet {
        f: mix(|j| j.f),
        f_s: mix(|j| j.f_s),
        f_t: mix(|j| j.f_t),
        f_ss: mix(|j| j.f_ss),
        f_st: mix(|j| j.f_st),
        f_tt: mix(|j| j.f_tt),
    }
}

/// The outputs (value, ∇f_x, ∇f_y, ∇f_z, Δf) of a field as linear functionals of its jet
/// `(f, f_s, f_t, f_ss, f_st, f_tt)` at a point of `g`: `∇f = J G⁻¹ (f_s, f_t)`,
/// `Δf = g^ab f_ab − (g^ab Γᶜ_ab) f_c` (the formulas of dg-core, expanded once per point).
pub(crate) fn output_functionals<T: Real>(g: &JetGeometry<T>) -> [[T; 6]; 5] {
    let gi = g.inverse_metric();
    let jet = g.jet();
    let gamma = g.christoffel().gamma;
    let two = T::one() + T::one();
    // P = J G⁻¹: the gradient is P (f_s, f_t).
    let p0 = jet.x_s * gi[(0, 0)] + jet.x_t * gi[(1, 0)];
    let p1 = jet.x_s * gi[(0, 1)] + jet.x_t * gi[(1, 1)];
    let trace = |c: usize| {
        gi[(0, 0)] * gamma[c][0][0]
            + two * gi[(0, 1)] * gamma[c][0][1]
            + gi[(1, 1)] * gamma[c][1][1]
    };
    let z = T::zero();
    [
        [T::one(), z, z, z, z, z],
        [z, p0.x, p1.x, z, z, z],
        [z, p0.y, p1.y, z, z, z],
        [z, p0.z, p1.z, z, z, z],
        [
            z,
            -trace(0),
            -trace(1),
            gi[(0, 0)],
            two * gi[(0, 1)],
            gi[(1, 1)],
        ],
    ]
}

/// The blended patch at one surface point, with everything that does not depend on a field:
/// the three corner maps `T_c` and the blended 2-jet with its first-order geometry.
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
    pub(crate) bases: [MonomialBasis<T>; 3],
    pub(crate) geometry: JetGeometry<T>,
}

impl<T: Real> BlendedPoint<T> {
    /// Builds the blended patch at the point with weights `bary` of `face`.
    ///
    /// `corner_coords[c][m]` is the domain coordinate of face vertex `m` in the domain of
    /// corner `c`, `positions` the face's vertex positions.
    pub(crate) fn build<P: VertexPatch<T>>(
        face: FaceId,
        vertices: [VertexId; 3],
        bary: [T; 3],
        frame: TriangleFrame<T>,
        corner_coords: &[[Vector2<T>; 3]; 3],
        positions: [Vector3<T>; 3],
        patches: [&P; 3],
    ) -> Result<Self, BlendError> {
        let mut maps = [AffineMap2::identity(); 3];
        let mut jets = [SurfaceJet {
            x: Vector3::zeros(),
            x_s: Vector3::zeros(),
            x_t: Vector3::zeros(),
            x_ss: Vector3::zeros(),
            x_st: Vector3::zeros(),
            x_tt: Vector3::zeros(),
        }; 3];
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
            let jet = patches[c].jet(p_tilde.x, p_tilde.y);
            maps[c] = corner_map(&jet, p_tilde, dir, angle).ok_or(corner_error)?;
            jets[c] = jet.reparametrize(&maps[c].linear);
        }
        let blended = blend_surface_jets(bary, jets);
        let geometry = JetGeometry::try_new(&blended)
            .map_err(|source| BlendError::DegeneratePatch { face, source })?;
        Ok(Self {
            face,
            vertices,
            bary,
            frame,
            maps,
            bases: patches.map(|p| p.field_basis()),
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

    /// The 2-jet at the origin of the blended patch `x_p(s, t) = Σ_c b_c x_c(T_c(s, t))` over
    /// the triangle frame.
    pub fn jet(&self) -> &SurfaceJet<T> {
        self.geometry.jet()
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

    /// The 2-jet at the origin of the blended field `f_p(s, t) = Σ_c b_c f_c(T_c(s, t))` for one
    /// field patch per vertex (fitted in the same domains as the vertex patches).
    ///
    /// # Errors
    /// [`BlendError::LengthMismatch`] if `fields` does not cover the vertices of the face.
    pub fn field_jet<F: LocalField<T>>(&self, fields: &[F]) -> Result<FieldJet<T>, BlendError> {
        let mut jets = [FieldJet::constant(T::zero()); 3];
        for c in 0..3 {
            let f = fields
                .get(self.vertices[c].index())
                .ok_or(BlendError::LengthMismatch {
                    what: "field",
                    found: fields.len(),
                    expected: self.vertices[c].index() + 1,
                })?;
            let o = self.maps[c].origin;
            jets[c] = f.field_jet(o.x, o.y).reparametrize(&self.maps[c].linear);
        }
        Ok(blend_field_jets(self.bary, jets))
    }

    /// Value, 3D gradient, Hessian (triangle-frame components, world-space tangent tensor,
    /// eigenvalues relative to the metric with 3D eigenvectors) and Laplacian of the blended
    /// field at the point.
    ///
    /// # Errors
    /// [`BlendError::LengthMismatch`] as [`field_jet`](Self::field_jet);
    /// [`BlendError::NonFinite`] if the blended field jet is not finite.
    pub fn field<F: LocalField<T>>(&self, fields: &[F]) -> Result<FieldOperators<T>, BlendError> {
        let jet = self.field_jet(fields)?;
        if !jet.is_finite() {
            return Err(BlendError::NonFinite { face: self.face });
        }
        Ok(self.geometry.field_operators(&jet))
    }

    /// The linear functionals of the field outputs in the per-vertex field coefficients:
    /// `w[c][o][0]` multiplies the value `f_c` of corner `c`'s field and `w[c][o][1 + k]` its
    /// coefficient of monomial `k` (the corner's field basis), so that output
    /// `o` ∈ (value, ∇f_x, ∇f_y, ∇f_z, Δf) `= Σ_c Σ_k w[c][o][k] · coefficient_k(f_c)`.
    pub fn field_functionals(&self) -> [[[T; MAX_MONOMIALS + 1]; 5]; 3] {
        let e = output_functionals(&self.geometry);
        // The jet components each output uses (the value only its value, the gradient only the
        // first derivatives): zero weights add nothing to the sums and are skipped.
        let mut used = [[0usize; 6]; 5];
        let mut n_used = [0usize; 5];
        for (o, e_o) in e.iter().enumerate() {
            for (d, &x) in e_o.iter().enumerate() {
                if x != T::zero() {
                    used[o][n_used[o]] = d;
                    n_used[o] += 1;
                }
            }
        }
        let mut out = [[[T::zero(); MAX_MONOMIALS + 1]; 5]; 3];
        for c in 0..3 {
            let o = self.maps[c].origin;
            let jets = basis_field_jets(&self.bases[c], o.x, o.y);
            let b = self.bary[c];
            for (k, jet) in jets.iter().enumerate().take(self.bases[c].len() + 1) {
                let j = jet.reparametrize(&self.maps[c].linear);
                let v = [j.f, j.f_s, j.f_t, j.f_ss, j.f_st, j.f_tt];
                for (o, (row, e_o)) in out[c].iter_mut().zip(&e).enumerate() {
                    let mut acc = T::zero();
                    for &d in &used[o][..n_used[o]] {
                        acc += e_o[d] * v[d];
                    }
                    row[k] = acc * b;
                }
            }
        }
        out
    }

    /// The corners' field bases.
    pub(crate) fn bases(&self) -> &[MonomialBasis<T>; 3] {
        &self.bases
    }
}
