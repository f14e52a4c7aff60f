//! The baseline the paper compares against: vertex estimates interpolated linearly.
//!
//! Every vertex gets its estimates from its own quadric at the origin of its domain (normal,
//! `K`, `H`, `k1`, `k2`, and for a field its gradient, Hessian and Laplacian). Inside a face they
//! are interpolated with the barycentric weights. Tangent quantities live in different tangent
//! planes at the three corners, so each is first transported into the face plane by the minimal
//! rotation taking the vertex normal to the face normal (a length-preserving map, so traces and
//! norms are kept), then interpolated. The metric of the linear baseline is the flat metric of
//! the face (identity in the triangle frame).

use dg_core::{
    Curvature, FieldOperators, HessianEigen, JetGeometry, LocalField, LocalParametrization,
    MAX_MONOMIALS, Matrix2, Matrix3, MonomialBasis, OperatorError, PrincipalCurvatures, Real,
    Vector3, epsilon, lit, symmetric_eigen2,
};
use dg_mesh::{FaceId, TriMesh, VertexId};

use crate::BlendError;
use crate::blend::{basis_field_jets, output_functionals};
use crate::frame::{MetricTensor, PointGeometry, TriangleFrame};

/// The estimates of one vertex from its own quadric at the origin of its domain.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VertexEstimate<T: Real> {
    /// The geometry of the vertex quadric at `(0, 0)`.
    pub geometry: JetGeometry<T>,
    /// Its curvatures.
    pub curvature: Curvature<T>,
}

impl<T: Real> VertexEstimate<T> {
    /// The estimate of the vertex patch `q` at the origin of its domain.
    ///
    /// # Errors
    /// As [`JetGeometry::try_new`] for a degenerate patch.
    pub fn try_new<P: LocalParametrization<T>>(q: &P) -> Result<Self, OperatorError> {
        let geometry = JetGeometry::try_new(&q.jet(T::zero(), T::zero()))?;
        Ok(Self {
            curvature: geometry.curvature(),
            geometry,
        })
    }

    /// The field operators of the vertex field at the origin.
    pub fn field<F: LocalField<T>>(&self, f: &F) -> FieldOperators<T> {
        self.geometry
            .field_operators(&f.field_jet(T::zero(), T::zero()))
    }
}

/// The minimal rotation taking unit `a` to unit `b`, or `None` when they are opposite.
fn rotation_between<T: Real>(a: &Vector3<T>, b: &Vector3<T>) -> Option<Matrix3<T>> {
    let v = a.cross(b);
    let c = a.dot(b);
    let one_plus = T::one() + c;
    let rotatable = one_plus > lit::<T>(16.0) * epsilon::<T>();
    if !rotatable {
        return None;
    }
    let k = v.cross_matrix();
    Some(Matrix3::identity() + k + k * k / one_plus)
}

/// The linear baseline at one surface point: weights, triangle frame and the corner estimates
/// with their rotations into the face plane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearPoint<T: Real> {
    pub(crate) face: FaceId,
    pub(crate) vertices: [VertexId; 3],
    pub(crate) bary: [T; 3],
    pub(crate) frame: TriangleFrame<T>,
    pub(crate) position: Vector3<T>,
    pub(crate) positions: [Vector3<T>; 3],
    pub(crate) estimates: [VertexEstimate<T>; 3],
    pub(crate) rotations: [Matrix3<T>; 3],
    pub(crate) bases: [MonomialBasis<T>; 3],
}

impl<T: Real> LinearPoint<T> {
    pub(crate) fn build(
        face: FaceId,
        vertices: [VertexId; 3],
        bary: [T; 3],
        frame: TriangleFrame<T>,
        positions: [Vector3<T>; 3],
        estimates: [VertexEstimate<T>; 3],
        bases: [MonomialBasis<T>; 3],
    ) -> Result<Self, BlendError> {
        let mut rotations = [Matrix3::identity(); 3];
        for c in 0..3 {
            rotations[c] = rotation_between(&estimates[c].geometry.normal(), &frame.normal).ok_or(
                BlendError::OppositeNormals {
                    face,
                    vertex: vertices[c],
                },
            )?;
        }
        let position = positions[0] * bary[0] + positions[1] * bary[1] + positions[2] * bary[2];
        Ok(Self {
            face,
            vertices,
            bary,
            frame,
            position,
            positions,
            estimates,
            rotations,
            bases,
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

    /// The triangle frame.
    pub fn triangle_frame(&self) -> &TriangleFrame<T> {
        &self.frame
    }

    fn lerp(&self, values: [T; 3]) -> T {
        values[0] * self.bary[0] + values[1] * self.bary[1] + values[2] * self.bary[2]
    }

    /// A blend of three 3×3 tangent tensors, rotated into the face plane.
    fn blend_world(&self, tensors: [Matrix3<T>; 3]) -> Matrix3<T> {
        let mut sum = Matrix3::zeros();
        for c in 0..3 {
            let r = &self.rotations[c];
            sum += r * tensors[c] * r.transpose() * self.bary[c];
        }
        sum
    }

    /// A world tangent tensor of the face plane as frame components.
    fn frame_components(&self, sum: &Matrix3<T>) -> Matrix2<T> {
        let (s, t) = (&self.frame.s_axis, &self.frame.t_axis);
        let (a, b, d) = (s.dot(&(sum * s)), s.dot(&(sum * t)), t.dot(&(sum * t)));
        Matrix2::new(a, b, b, d)
    }

    /// Position `p̄` on the mesh, normalised interpolated vertex normal, flat metric, and the
    /// interpolated `K`, `H`, `k1`, `k2`; principal directions are the eigenvectors of the
    /// interpolated (rotated) shape tensors `k1 d1 d1ᵀ + k2 d2 d2ᵀ` in the face plane, with
    /// `d2 = n_t × d1`.
    ///
    /// # Errors
    /// [`BlendError::DegeneratePatch`] if the interpolated normal vanishes.
    pub fn geometry(&self) -> Result<PointGeometry<T>, BlendError> {
        let mut normal = Vector3::zeros();
        for c in 0..3 {
            normal += self.estimates[c].geometry.normal() * self.bary[c];
        }
        let len = normal.norm();
        if !(len > T::zero() && len.is_finite()) {
            return Err(BlendError::DegeneratePatch {
                face: self.face,
                source: OperatorError::DegenerateJet { sin_angle: 0.0 },
            });
        }
        let cv = self.estimates.map(|e| e.curvature);
        let tensors = cv.map(|k| {
            let p = &k.principal;
            p.d1 * p.d1.transpose() * p.k1 + p.d2 * p.d2.transpose() * p.k2
        });
        let eig = symmetric_eigen2(&self.frame_components(&self.blend_world(tensors)));
        let d1 = self.frame.to_world(&eig.v_max);
        Ok(PointGeometry {
            position: self.position,
            normal: normal / len,
            metric: MetricTensor::new(Matrix2::identity(), &self.frame),
            curvature: Curvature {
                gaussian: self.lerp(cv.map(|k| k.gaussian)),
                mean: self.lerp(cv.map(|k| k.mean)),
                principal: PrincipalCurvatures {
                    k1: self.lerp(cv.map(|k| k.principal.k1)),
                    k2: self.lerp(cv.map(|k| k.principal.k2)),
                    d1,
                    d2: self.frame.normal.cross(&d1),
                },
            },
        })
    }

    fn corner_fields<'f, F>(&self, fields: &'f [F]) -> Result<[&'f F; 3], BlendError> {
        let get = |c: usize| {
            fields
                .get(self.vertices[c].index())
                .ok_or(BlendError::LengthMismatch {
                    what: "field",
                    found: fields.len(),
                    expected: self.vertices[c].index() + 1,
                })
        };
        Ok([get(0)?, get(1)?, get(2)?])
    }

    /// Interpolated vertex field estimates: value `Σ b_c f_c`, gradient `Σ b_c R_c ∇f_c` (rotated
    /// into the face plane), Hessian `Σ b_c R_c Hess_c R_cᵀ` as triangle-frame components (its
    /// eigenvalues and 3D eigenvectors in the face plane), Laplacian `Σ b_c Δf_c`.
    ///
    /// # Errors
    /// [`BlendError::LengthMismatch`] if `fields` does not cover the face's vertices;
    /// [`BlendError::NonFinite`] for a non-finite result.
    pub fn field<F: LocalField<T>>(&self, fields: &[F]) -> Result<FieldOperators<T>, BlendError> {
        let f = self.corner_fields(fields)?;
        let ops: [FieldOperators<T>; 3] = std::array::from_fn(|c| self.estimates[c].field(f[c]));
        let mut gradient = Vector3::zeros();
        for c in 0..3 {
            gradient += self.rotations[c] * ops[c].gradient * self.bary[c];
        }
        let tensors: [Matrix3<T>; 3] = std::array::from_fn(|c| ops[c].tangent_hessian);
        let tangent_hessian = self.blend_world(tensors);
        let hessian = self.frame_components(&tangent_hessian);
        let eig = symmetric_eigen2(&hessian);
        let out = FieldOperators {
            value: self.lerp(ops.map(|o| o.value)),
            gradient,
            hessian,
            tangent_hessian,
            hessian_eigen: HessianEigen {
                min: eig.min,
                max: eig.max,
                dir_min: self.frame.to_world(&eig.v_min),
                dir_max: self.frame.to_world(&eig.v_max),
            },
            laplacian: self.lerp(ops.map(|o| o.laplacian)),
        };
        let finite = out.value.is_finite()
            && out.laplacian.is_finite()
            && out.gradient.iter().all(|x| x.is_finite())
            && out.hessian.iter().all(|x| x.is_finite());
        if finite {
            Ok(out)
        } else {
            Err(BlendError::NonFinite { face: self.face })
        }
    }

    /// The gradient of the piecewise-linear interpolant of the vertex values `f_c` (the values
    /// of `fields` at their domain origins) on this face: constant on the face, in its plane.
    ///
    /// # Errors
    /// [`BlendError::LengthMismatch`] as [`field`](Self::field).
    pub fn piecewise_linear_gradient<F: LocalField<T>>(
        &self,
        fields: &[F],
    ) -> Result<Vector3<T>, BlendError> {
        let f = self.corner_fields(fields)?;
        let z = T::zero();
        Ok(face_gradient(
            &self.positions,
            &self.frame,
            [f[0].value(z, z), f[1].value(z, z), f[2].value(z, z)],
        ))
    }

    /// Linear functionals of (value, ∇f_x, ∇f_y, ∇f_z, Δf) in the corner field coefficients,
    /// as [`BlendedPoint::field_functionals`](crate::BlendedPoint::field_functionals).
    pub fn field_functionals(&self) -> [[[T; MAX_MONOMIALS + 1]; 5]; 3] {
        let mut out = [[[T::zero(); MAX_MONOMIALS + 1]; 5]; 3];
        for c in 0..3 {
            let g = &self.estimates[c].geometry;
            let e = output_functionals(g);
            let b = self.bary[c];
            let jets = basis_field_jets(&self.bases[c], T::zero(), T::zero());
            for (k, j) in jets.iter().enumerate().take(self.bases[c].len() + 1) {
                let v = [j.f, j.f_s, j.f_t, j.f_ss, j.f_st, j.f_tt];
                let mut o = [T::zero(); 5];
                for (oo, e_o) in o.iter_mut().zip(&e) {
                    for d in 0..6 {
                        *oo += e_o[d] * v[d];
                    }
                }
                // The gradient is transported into the face plane like the field outputs.
                let grad = self.rotations[c] * Vector3::new(o[1], o[2], o[3]);
                out[c][0][k] = o[0] * b;
                out[c][1][k] = grad.x * b;
                out[c][2][k] = grad.y * b;
                out[c][3][k] = grad.z * b;
                out[c][4][k] = o[4] * b;
            }
        }
        out
    }
}

/// `∇f = Σ_c f_c (n × e_c) / (2A)` with `e_c` the edge opposite corner `c`, oriented
/// counter-clockwise (`e_0 = v_2 − v_1`, …): the gradient of the linear interpolant on a face.
pub(crate) fn face_gradient<T: Real>(
    positions: &[Vector3<T>; 3],
    frame: &TriangleFrame<T>,
    values: [T; 3],
) -> Vector3<T> {
    let [a, b, c] = positions;
    let twice_area = (b - a).cross(&(c - a)).dot(&frame.normal);
    let edges = [c - b, a - c, b - a];
    let mut g = Vector3::zeros();
    for k in 0..3 {
        g += frame.normal.cross(&edges[k]) * values[k];
    }
    g / twice_area
}

/// The gradient of the piecewise-linear interpolant of per-vertex `values` on face `f`.
///
/// # Errors
/// [`BlendError::LengthMismatch`] if `values` is not one per vertex, [`BlendError::FaceOutOfRange`],
/// [`BlendError::DegenerateFace`] for a zero-area face.
///
/// # Example
/// ```
/// use dg_mesh::{FaceId, TriMesh};
/// use nalgebra::Vector3;
/// let mesh = TriMesh::try_new(
///     vec![Vector3::zeros(), Vector3::x(), Vector3::y()], vec![[0u32, 1, 2]])?;
/// // f = 2x + 3y.
/// let g = mesh_blend::piecewise_linear_gradient(&mesh, FaceId(0), &[0.0, 2.0, 3.0])?;
/// assert!((g - Vector3::new(2.0, 3.0, 0.0)).norm() < 1e-15);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn piecewise_linear_gradient<T: Real>(
    mesh: &TriMesh<T>,
    f: FaceId,
    values: &[T],
) -> Result<Vector3<T>, BlendError> {
    if values.len() != mesh.n_vertices() {
        return Err(BlendError::LengthMismatch {
            what: "values",
            found: values.len(),
            expected: mesh.n_vertices(),
        });
    }
    if f.index() >= mesh.n_faces() {
        return Err(BlendError::FaceOutOfRange {
            face: f,
            n_faces: mesh.n_faces(),
        });
    }
    let frame = TriangleFrame::of_face(mesh, f).ok_or(BlendError::DegenerateFace { face: f })?;
    let fv = mesh.face_vertices(f);
    Ok(face_gradient(
        &mesh.face_positions(f),
        &frame,
        fv.map(|v| values[v.index()]),
    ))
}
