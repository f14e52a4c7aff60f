//! Closed-form Riemannian operators of a local parametrization, as pure functions of jets.
//!
//! Formulas (see the crate docs for the conventions): `G = JᵀJ` with `J = [x_s x_t]`;
//! `n = x_s × x_t / |x_s × x_t|`; `II_ab = x_ab · n`; `S = G⁻¹ II`; `K = det II / det G`;
//! `H = −tr S / 2`; principal curvatures `k1 ≥ k2` are the eigenvalues of `−S`;
//! `Γᶜ_ab = g^{cd} (x_ab · x_d)`; `∇f = J G⁻¹ (f_s, f_t)ᵀ`; `Hess_ab = f_ab − Γᶜ_ab f_c`;
//! `Δf = tr(G⁻¹ Hess)`; `div V = ∂_a Vᵃ + Γᵃ_ab Vᵇ`.
//!
//! Eigen-problems relative to the metric (`−II w = k G w`, `Hess v = λ G v`) are solved in an
//! orthonormal tangent frame, where they become ordinary symmetric 2×2 problems: with
//! `J = E L` (`E` orthonormal, `L` upper triangular) the pencil `(A, G)` is congruent to
//! `L⁻ᵀ A L⁻¹`. Applying a symmetric solver to the non-symmetric `G⁻¹ A` would be wrong.

use crate::{
    FieldJet, Matrix2, Matrix3, OperatorError, Real, SurfaceJet, Vector2, Vector3, epsilon, lit,
    symmetric_eigen2,
};

/// Principal curvatures `k1 ≥ k2` with unit principal directions in world coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PrincipalCurvatures<T: Real> {
    /// Larger principal curvature.
    pub k1: T,
    /// Smaller principal curvature.
    pub k2: T,
    /// Unit tangent direction of `k1`.
    pub d1: Vector3<T>,
    /// Unit tangent direction of `k2`, equal to `n × d1`.
    pub d2: Vector3<T>,
}

/// The shape quantities of a patch at a point, computed together.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Curvature<T: Real> {
    /// Gaussian curvature `K = k1 k2`.
    pub gaussian: T,
    /// Mean curvature `H = (k1 + k2) / 2`.
    pub mean: T,
    /// Principal curvatures and directions.
    pub principal: PrincipalCurvatures<T>,
}

/// Eigenvalues of the covariant Hessian relative to the metric, with 3D unit eigenvectors.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HessianEigen<T: Real> {
    /// Smallest eigenvalue.
    pub min: T,
    /// Largest eigenvalue.
    pub max: T,
    /// Unit tangent eigenvector of `min`.
    pub dir_min: Vector3<T>,
    /// Unit tangent eigenvector of `max`.
    pub dir_max: Vector3<T>,
}

/// Christoffel symbols of the second kind, `gamma[c][a][b] = Γᶜ_ab` (symmetric in `a, b`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Christoffel<T: Real> {
    /// `Γᶜ_ab` indexed `[c][a][b]`, with index 0 for `s` and 1 for `t`.
    pub gamma: [[[T; 2]; 2]; 2],
}

/// A tangent vector field given by its patch components `Vᵃ` and their first partials.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TangentFieldJet<T: Real> {
    /// Components `(Vˢ, Vᵗ)`: the 3D vector is `Vˢ x_s + Vᵗ x_t`.
    pub v: Vector2<T>,
    /// `dv[a][b] = ∂_b Vᵃ`.
    pub dv: [[T; 2]; 2],
}

/// All first- and second-order operators of a field at a point, computed together.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FieldOperators<T: Real> {
    /// Field value.
    pub value: T,
    /// Riemannian gradient, a tangent vector in world coordinates.
    pub gradient: Vector3<T>,
    /// Covariant Hessian components in the patch coordinates.
    pub hessian: Matrix2<T>,
    /// The same Hessian as a world-space tangent tensor (3×3, symmetric):
    /// `Σ Hess_ab g^ac g^bd x_c ⊗ x_d`, so that `uᵀ H v = Hess(u, v)` for tangent vectors
    /// `u, v` and `H n = 0` ([`JetGeometry::tangent_tensor`]).
    pub tangent_hessian: Matrix3<T>,
    /// Hessian eigenvalues and eigenvectors relative to the metric.
    pub hessian_eigen: HessianEigen<T>,
    /// Laplace–Beltrami `Δf = tr(G⁻¹ Hess)`.
    pub laplacian: T,
}

/// The first-order geometry of a non-degenerate jet, precomputed once and shared by every
/// operator: metric, its inverse, normal and an orthonormal tangent frame.
///
/// ```
/// use dg_core::{JetGeometry, LocalParametrization, Sphere, Vector3};
/// let sphere = Sphere::new(Vector3::zeros(), 2.0f64);
/// let g = JetGeometry::try_new(&sphere.jet(1.0, 0.5)).unwrap();
/// assert!((g.gaussian_curvature() - 0.25).abs() < 1e-14);
/// assert!((g.mean_curvature() - 0.5).abs() < 1e-14);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JetGeometry<T: Real> {
    jet: SurfaceJet<T>,
    metric: Matrix2<T>,
    inverse_metric: Matrix2<T>,
    normal: Vector3<T>,
    area_element: T,
    /// Orthonormal tangent frame: `e1 = x_s / |x_s|`, `e2 = n × e1`.
    e1: Vector3<T>,
    e2: Vector3<T>,
    /// `J = [e1 e2] L` with `L` upper triangular.
    l: Matrix2<T>,
    l_inv: Matrix2<T>,
}

impl<T: Real> JetGeometry<T> {
    /// Precomputes the metric data of `jet`.
    ///
    /// # Errors
    /// [`OperatorError::NonFinite`] if a component is not finite;
    /// [`OperatorError::DegenerateJet`] if `|x_s × x_t| ≤ 16 ε |x_s| |x_t|` (parallel or zero
    /// tangent vectors), so that no normal or inverse metric exists.
    pub fn try_new(jet: &SurfaceJet<T>) -> Result<Self, OperatorError> {
        if !jet.is_finite() {
            return Err(OperatorError::NonFinite);
        }
        let cross = jet.x_s.cross(&jet.x_t);
        let area_element = cross.norm();
        let (ns, nt) = (jet.x_s.norm(), jet.x_t.norm());
        let scale = ns * nt;
        // Finite inputs give a finite cross product; the comparison is then total.
        if area_element <= lit::<T>(16.0) * epsilon::<T>() * scale || !area_element.is_finite() {
            let sin_angle = if scale > T::zero() {
                area_element / scale
            } else {
                T::zero()
            };
            return Err(OperatorError::DegenerateJet {
                sin_angle: crate::to_f64(sin_angle),
            });
        }
        let normal = cross / area_element;
        let (e, f, g) = (
            jet.x_s.dot(&jet.x_s),
            jet.x_s.dot(&jet.x_t),
            jet.x_t.dot(&jet.x_t),
        );
        let metric = Matrix2::new(e, f, f, g);
        let det = area_element * area_element;
        let inverse_metric = Matrix2::new(g / det, -f / det, -f / det, e / det);
        let e1 = jet.x_s / ns;
        let e2 = normal.cross(&e1);
        let (l00, l01, l11) = (ns, e1.dot(&jet.x_t), e2.dot(&jet.x_t));
        let l = Matrix2::new(l00, l01, T::zero(), l11);
        let l_inv = Matrix2::new(
            T::one() / l00,
            -l01 / (l00 * l11),
            T::zero(),
            T::one() / l11,
        );
        Ok(Self {
            jet: *jet,
            metric,
            inverse_metric,
            normal,
            area_element,
            e1,
            e2,
            l,
            l_inv,
        })
    }

    /// The jet this geometry was built from.
    pub fn jet(&self) -> &SurfaceJet<T> {
        &self.jet
    }

    /// The point `x`.
    pub fn point(&self) -> Vector3<T> {
        self.jet.x
    }

    /// Metric tensor (first fundamental form) `G = JᵀJ`.
    pub fn metric(&self) -> Matrix2<T> {
        self.metric
    }

    /// Inverse metric `G⁻¹`.
    pub fn inverse_metric(&self) -> Matrix2<T> {
        self.inverse_metric
    }

    /// Area element `sqrt(det G) = |x_s × x_t|`.
    pub fn area_element(&self) -> T {
        self.area_element
    }

    /// Unit normal `x_s × x_t / |x_s × x_t|`.
    pub fn normal(&self) -> Vector3<T> {
        self.normal
    }

    /// Orthonormal tangent frame `(e1, e2)` with `e1 ∥ x_s` and `e1 × e2 = n`.
    pub fn tangent_frame(&self) -> (Vector3<T>, Vector3<T>) {
        (self.e1, self.e2)
    }

    /// The Jacobian applied to a parameter-space vector: `J w = w_s x_s + w_t x_t`.
    pub fn push_forward(&self, w: &Vector2<T>) -> Vector3<T> {
        self.jet.x_s * w.x + self.jet.x_t * w.y
    }

    /// The parameter-space components of a tangent vector: `J⁺ v = G⁻¹ Jᵀ v`.
    pub fn pull_back(&self, v: &Vector3<T>) -> Vector2<T> {
        self.inverse_metric * Vector2::new(self.jet.x_s.dot(v), self.jet.x_t.dot(v))
    }

    /// Second fundamental form `II_ab = x_ab · n`.
    pub fn second_fundamental_form(&self) -> Matrix2<T> {
        let n = &self.normal;
        let (l, m, nn) = (
            self.jet.x_ss.dot(n),
            self.jet.x_st.dot(n),
            self.jet.x_tt.dot(n),
        );
        Matrix2::new(l, m, m, nn)
    }

    /// Shape operator `S = G⁻¹ II` (a linear map of parameter space; not symmetric in general).
    pub fn shape_operator(&self) -> Matrix2<T> {
        self.inverse_metric * self.second_fundamental_form()
    }

    /// Gaussian curvature `K = det II / det G`.
    pub fn gaussian_curvature(&self) -> T {
        self.second_fundamental_form().determinant() / (self.area_element * self.area_element)
    }

    /// Mean curvature `H = −tr(G⁻¹ II) / 2` (positive on a sphere with outward normals).
    pub fn mean_curvature(&self) -> T {
        let ii = self.second_fundamental_form();
        let gi = &self.inverse_metric;
        let two = T::one() + T::one();
        -(gi[(0, 0)] * ii[(0, 0)] + two * gi[(0, 1)] * ii[(0, 1)] + gi[(1, 1)] * ii[(1, 1)]) / two
    }

    /// A symmetric bilinear form on parameter space, written in the orthonormal frame.
    fn in_frame(&self, a: &Matrix2<T>) -> Matrix2<T> {
        self.l_inv.transpose() * a * self.l_inv
    }

    fn frame_to_world(&self, w: &Vector2<T>) -> Vector3<T> {
        self.e1 * w.x + self.e2 * w.y
    }

    /// Principal curvatures `k1 ≥ k2` (eigenvalues of `−S`) and their unit 3D directions.
    pub fn principal_curvatures(&self) -> PrincipalCurvatures<T> {
        let minus_ii = -self.in_frame(&self.second_fundamental_form());
        let eig = symmetric_eigen2(&minus_ii);
        let d1 = self.frame_to_world(&eig.v_max);
        PrincipalCurvatures {
            k1: eig.max,
            k2: eig.min,
            d1,
            d2: self.normal.cross(&d1),
        }
    }

    /// `K`, `H` and the principal curvatures from one eigen-decomposition.
    pub fn curvature(&self) -> Curvature<T> {
        let principal = self.principal_curvatures();
        let two = T::one() + T::one();
        Curvature {
            gaussian: principal.k1 * principal.k2,
            mean: (principal.k1 + principal.k2) / two,
            principal,
        }
    }

    /// Christoffel symbols `Γᶜ_ab = g^{cd} (x_ab · x_d)`.
    pub fn christoffel(&self) -> Christoffel<T> {
        let j = &self.jet;
        let lower = |x_ab: &Vector3<T>| {
            self.inverse_metric * Vector2::new(x_ab.dot(&j.x_s), x_ab.dot(&j.x_t))
        };
        let (ss, st, tt) = (lower(&j.x_ss), lower(&j.x_st), lower(&j.x_tt));
        let mut gamma = [[[T::zero(); 2]; 2]; 2];
        for c in 0..2 {
            gamma[c] = [[ss[c], st[c]], [st[c], tt[c]]];
        }
        Christoffel { gamma }
    }

    /// Riemannian gradient `∇f = J G⁻¹ (f_s, f_t)ᵀ`, a 3D tangent vector.
    pub fn gradient(&self, f: &FieldJet<T>) -> Vector3<T> {
        self.push_forward(&(self.inverse_metric * Vector2::new(f.f_s, f.f_t)))
    }

    /// Covariant Hessian `Hess_ab = f_ab − Γᶜ_ab f_c` in patch coordinates.
    pub fn covariant_hessian(&self, f: &FieldJet<T>) -> Matrix2<T> {
        let g = self.christoffel().gamma;
        let corr = |a: usize, b: usize| g[0][a][b] * f.f_s + g[1][a][b] * f.f_t;
        let h_st = f.f_st - corr(0, 1);
        Matrix2::new(f.f_ss - corr(0, 0), h_st, h_st, f.f_tt - corr(1, 1))
    }

    /// A symmetric 2-tensor given by its patch components `a_ab` as a world-space tangent
    /// tensor: `Σ a_ab g^ac g^bd x_c ⊗ x_d = P a Pᵀ` with `P = J G⁻¹` (3×2), so that
    /// `(J w)ᵀ (P a Pᵀ) (J w') = wᵀ a w'` and the normal is in its kernel. Frame choices of the
    /// patch do not show in the result.
    pub fn tangent_tensor(&self, a: &Matrix2<T>) -> Matrix3<T> {
        let gi = &self.inverse_metric;
        let p0 = self.jet.x_s * gi[(0, 0)] + self.jet.x_t * gi[(1, 0)];
        let p1 = self.jet.x_s * gi[(0, 1)] + self.jet.x_t * gi[(1, 1)];
        let p = nalgebra::Matrix3x2::from_columns(&[p0, p1]);
        p * a * p.transpose()
    }

    /// The covariant Hessian of `f` as a world-space tangent tensor (3×3):
    /// `Σ Hess_ab g^ac g^bd x_c ⊗ x_d` ([`tangent_tensor`](Self::tangent_tensor)).
    pub fn tangent_hessian(&self, f: &FieldJet<T>) -> Matrix3<T> {
        self.tangent_tensor(&self.covariant_hessian(f))
    }

    /// Eigenvalues of the generalised problem `Hess v = λ G v` with 3D unit eigenvectors.
    pub fn hessian_eigen_of(&self, hessian: &Matrix2<T>) -> HessianEigen<T> {
        let eig = symmetric_eigen2(&self.in_frame(hessian));
        HessianEigen {
            min: eig.min,
            max: eig.max,
            dir_min: self.frame_to_world(&eig.v_min),
            dir_max: self.frame_to_world(&eig.v_max),
        }
    }

    /// Eigen-decomposition of the covariant Hessian of `f` relative to the metric.
    pub fn hessian_eigen(&self, f: &FieldJet<T>) -> HessianEigen<T> {
        self.hessian_eigen_of(&self.covariant_hessian(f))
    }

    /// Laplace–Beltrami `Δf = tr(G⁻¹ Hess f)`.
    pub fn laplacian(&self, f: &FieldJet<T>) -> T {
        let h = self.covariant_hessian(f);
        let gi = &self.inverse_metric;
        let two = T::one() + T::one();
        gi[(0, 0)] * h[(0, 0)] + two * gi[(0, 1)] * h[(0, 1)] + gi[(1, 1)] * h[(1, 1)]
    }

    /// Divergence of a tangent field given by components, `∂_a Vᵃ + Γᵃ_ab Vᵇ`.
    pub fn divergence(&self, v: &TangentFieldJet<T>) -> T {
        let g = self.christoffel().gamma;
        let mut div = v.dv[0][0] + v.dv[1][1];
        for a in 0..2 {
            div += g[a][a][0] * v.v.x + g[a][a][1] * v.v.y;
        }
        div
    }

    /// The components `Vᵃ = g^{ab} f_b` of `∇f` and their first partials, from the 2-jets.
    ///
    /// `∂_c g^{ab} = −g^{ad} (∂_c g_de) g^{eb}` with `∂_c g_de = x_cd·x_e + x_d·x_ce`, so the
    /// result needs only second derivatives. Used to check `div ∇f = Δf`.
    pub fn gradient_components(&self, f: &FieldJet<T>) -> TangentFieldJet<T> {
        let j = &self.jet;
        let d1 = [j.x_s, j.x_t];
        let d2 = [[j.x_ss, j.x_st], [j.x_st, j.x_tt]];
        let df = Vector2::new(f.f_s, f.f_t);
        let ddf = Matrix2::new(f.f_ss, f.f_st, f.f_st, f.f_tt);
        let gi = &self.inverse_metric;
        let v = gi * df;
        let mut dv = [[T::zero(); 2]; 2];
        for c in 0..2 {
            let mut dg = Matrix2::zeros();
            for d in 0..2 {
                for e in 0..2 {
                    dg[(d, e)] = d2[c][d].dot(&d1[e]) + d1[d].dot(&d2[c][e]);
                }
            }
            let dgi = -(gi * dg * gi);
            let dvc = dgi * df + gi * ddf.column(c);
            for a in 0..2 {
                dv[a][c] = dvc[a];
            }
        }
        TangentFieldJet { v, dv }
    }

    /// Every field operator at once (one Christoffel evaluation).
    pub fn field_operators(&self, f: &FieldJet<T>) -> FieldOperators<T> {
        let hessian = self.covariant_hessian(f);
        let gi = &self.inverse_metric;
        let two = T::one() + T::one();
        FieldOperators {
            value: f.f,
            gradient: self.gradient(f),
            hessian,
            tangent_hessian: self.tangent_tensor(&hessian),
            hessian_eigen: self.hessian_eigen_of(&hessian),
            laplacian: gi[(0, 0)] * hessian[(0, 0)]
                + two * gi[(0, 1)] * hessian[(0, 1)]
                + gi[(1, 1)] * hessian[(1, 1)],
        }
    }

    /// The factor `L` of `J = [e1 e2] L` (upper triangular): maps parameter vectors to
    /// orthonormal-frame coordinates.
    pub fn frame_factor(&self) -> Matrix2<T> {
        self.l
    }
}

macro_rules! free_fn {
    ($(#[$doc:meta])* $name:ident -> $out:ty = $method:ident) => {
        $(#[$doc])*
        ///
        /// # Errors
        /// As [`JetGeometry::try_new`] for a degenerate or non-finite jet.
        pub fn $name<T: Real>(jet: &SurfaceJet<T>) -> Result<$out, OperatorError> {
            JetGeometry::try_new(jet).map(|g| g.$method())
        }
    };
    ($(#[$doc:meta])* $name:ident (field) -> $out:ty = $method:ident) => {
        $(#[$doc])*
        ///
        /// # Errors
        /// As [`JetGeometry::try_new`] for a degenerate or non-finite jet, and
        /// [`OperatorError::NonFinite`] for a non-finite field jet.
        pub fn $name<T: Real>(jet: &SurfaceJet<T>, field: &FieldJet<T>) -> Result<$out, OperatorError> {
            if !field.is_finite() {
                return Err(OperatorError::NonFinite);
            }
            JetGeometry::try_new(jet).map(|g| g.$method(field))
        }
    };
}

/// Metric tensor `G = JᵀJ` (defined even for a degenerate jet).
pub fn metric<T: Real>(jet: &SurfaceJet<T>) -> Matrix2<T> {
    let (e, f, g) = (
        jet.x_s.dot(&jet.x_s),
        jet.x_s.dot(&jet.x_t),
        jet.x_t.dot(&jet.x_t),
    );
    Matrix2::new(e, f, f, g)
}

free_fn!(/// Inverse metric `G⁻¹`.
    inverse_metric -> Matrix2<T> = inverse_metric);
free_fn!(/// Area element `sqrt(det G)`.
    area_element -> T = area_element);
free_fn!(/// Unit normal `x_s × x_t / |x_s × x_t|`.
    unit_normal -> Vector3<T> = normal);
free_fn!(/// Second fundamental form `II_ab = x_ab · n`.
    second_fundamental_form -> Matrix2<T> = second_fundamental_form);
free_fn!(/// Shape operator `S = G⁻¹ II`.
    shape_operator -> Matrix2<T> = shape_operator);
free_fn!(/// Gaussian curvature `K = det II / det G`.
    gaussian_curvature -> T = gaussian_curvature);
free_fn!(/// Mean curvature `H = −tr S / 2`.
    mean_curvature -> T = mean_curvature);
free_fn!(/// Principal curvatures `k1 ≥ k2` and 3D principal directions.
    principal_curvatures -> PrincipalCurvatures<T> = principal_curvatures);
free_fn!(/// Christoffel symbols `Γᶜ_ab`.
    christoffel_symbols -> Christoffel<T> = christoffel);
free_fn!(/// Riemannian gradient of a field, a 3D tangent vector.
    gradient (field) -> Vector3<T> = gradient);
free_fn!(/// Covariant Hessian components `f_ab − Γᶜ_ab f_c`.
    covariant_hessian (field) -> Matrix2<T> = covariant_hessian);
free_fn!(/// Hessian eigenvalues relative to the metric, with 3D eigenvectors.
    hessian_eigen (field) -> HessianEigen<T> = hessian_eigen);
free_fn!(/// Covariant Hessian as a world-space tangent tensor `Σ Hess_ab g^ac g^bd x_c ⊗ x_d`.
    tangent_hessian (field) -> Matrix3<T> = tangent_hessian);
free_fn!(/// Laplace–Beltrami `Δf = tr(G⁻¹ Hess f)`.
    laplace_beltrami (field) -> T = laplacian);

/// Divergence of a tangent field given by patch components, `∂_a Vᵃ + Γᵃ_ab Vᵇ`.
///
/// # Errors
/// As [`JetGeometry::try_new`].
pub fn divergence<T: Real>(
    jet: &SurfaceJet<T>,
    field: &TangentFieldJet<T>,
) -> Result<T, OperatorError> {
    JetGeometry::try_new(jet).map(|g| g.divergence(field))
}
