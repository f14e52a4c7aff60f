//! Differential operators at the vertices, from the fitted patches (via dg-core's closed
//! forms), and the sparse vertex operators built on the fitting matrix's rows.
//!
//! At vertex `i` the patch's jet at the origin of its domain gives [`JetGeometry`]; a fitted
//! field's jet at the origin is a fixed linear function of its coefficients (only the linear
//! and quadratic monomials are non-zero there). Every operator that is linear in the field is
//! therefore a fixed combination of the rows of `M` of vertex `i`:
//! - gradient (`3n × n`): `∇f = J G⁻¹ (f_s, f_t)ᵀ` (rows `3i..3i+3`, world coordinates);
//! - Laplace–Beltrami (`n × n`): `Δf = tr(G⁻¹ Hess f)`, `Hess_ab = f_ab − Γᶜ_ab f_c`.
//!
//! Both are evaluated with [`JetGeometry`] on unit field jets, so the formulas live in dg-core
//! only. The Laplacian is *not* symmetric (the stencils are not); its rows sum to zero
//! (`Δ1 = 0`) and it is negative semi-definite in the limit (sign convention of dg-core).

use dg_core::{
    FieldJet, FieldOperators, JetGeometry, LocalField, LocalParametrization, MAX_MONOMIALS,
    MonomialBasis, Real, Vector3,
};
use dg_mesh::VertexId;

use crate::matrix::{RowWeights, SparseOperator, assemble_rows};
use crate::vertex::map_indices;
use crate::{FitError, MeshFit};

/// The jets at the origin of the monomials of `basis`.
fn unit_jets<T: Real>(basis: &MonomialBasis<T>) -> [FieldJet<T>; MAX_MONOMIALS] {
    let jets = basis.jets(T::zero(), T::zero());
    std::array::from_fn(|k| FieldJet::from_components(jets[k]))
}

/// Curvatures and normals of every vertex as plain arrays (NaN in the rows of `failed`).
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct VertexCurvatures<T: Real> {
    /// Gaussian curvature `K`.
    pub gaussian: Vec<T>,
    /// Mean curvature `H` (positive on a sphere with outward normals).
    pub mean: Vec<T>,
    /// Larger principal curvature `k1`.
    pub k1: Vec<T>,
    /// Smaller principal curvature `k2`.
    pub k2: Vec<T>,
    /// Unit principal direction of `k1` (world coordinates).
    pub d1: Vec<Vector3<T>>,
    /// Unit principal direction of `k2`, `n × d1`.
    pub d2: Vec<Vector3<T>>,
    /// Unit normal of the fitted patch.
    pub normal: Vec<Vector3<T>>,
    /// Vertices without curvature (failed fit or degenerate patch), increasing.
    pub failed: Vec<VertexId>,
}

impl<T: Real> MeshFit<T> {
    /// The first-order geometry of the fitted patch of `v` at the vertex (its domain origin):
    /// metric, normal, curvatures, and the field operators of dg-core.
    ///
    /// # Errors
    /// [`FitError::Unfitted`] when the vertex fit failed; [`FitError::Operator`] when the
    /// patch is degenerate at the vertex.
    ///
    /// # Panics
    /// If `v` is out of range.
    ///
    /// # Example
    /// ```
    /// use dg_mesh::{generators, VertexId};
    /// use mesh_fit::fit_mesh;
    /// let mesh = generators::icosphere::<f64>(4, 1.0)?;
    /// let g = fit_mesh(&mesh)?.vertex_geometry(VertexId(5))?;
    /// assert!((g.gaussian_curvature() - 1.0).abs() < 1e-3);
    /// assert!((g.normal() - mesh.positions()[5]).norm() < 1e-4);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn vertex_geometry(&self, v: VertexId) -> Result<JetGeometry<T>, FitError> {
        if self.report(v).is_err() {
            return Err(FitError::Unfitted { vertex: v });
        }
        JetGeometry::try_new(&self.patch(v).jet(T::zero(), T::zero()))
            .map_err(|source| FitError::Operator { vertex: v, source })
    }

    /// The normal of every vertex's fitted patch (unit, world coordinates, oriented like the
    /// mesh), one result per vertex.
    pub fn vertex_normals(&self) -> Vec<Result<Vector3<T>, FitError>> {
        self.map_vertices(|g, _| g.normal())
    }

    /// `K`, `H`, `k1 ≥ k2`, principal directions and normals at every vertex as plain arrays,
    /// with the list of vertices where they are undefined (NaN there).
    ///
    /// ```
    /// use dg_mesh::generators;
    /// use mesh_fit::fit_mesh;
    /// let mesh = generators::icosphere::<f64>(3, 2.0)?;
    /// let c = fit_mesh(&mesh)?.vertex_curvatures();
    /// assert!(c.failed.is_empty());
    /// assert!(c.mean.iter().all(|h| (h - 0.5).abs() < 1e-3));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn vertex_curvatures(&self) -> VertexCurvatures<T> {
        let all = self.map_vertices(|g, _| (g.curvature(), g.normal()));
        let n = all.len();
        let nan = dg_core::lit::<T>(f64::NAN);
        let nan3 = Vector3::new(nan, nan, nan);
        let mut out = VertexCurvatures {
            gaussian: Vec::with_capacity(n),
            mean: Vec::with_capacity(n),
            k1: Vec::with_capacity(n),
            k2: Vec::with_capacity(n),
            d1: Vec::with_capacity(n),
            d2: Vec::with_capacity(n),
            normal: Vec::with_capacity(n),
            failed: Vec::new(),
        };
        for (i, r) in all.into_iter().enumerate() {
            match r {
                Ok((c, normal)) => {
                    out.gaussian.push(c.gaussian);
                    out.mean.push(c.mean);
                    out.k1.push(c.principal.k1);
                    out.k2.push(c.principal.k2);
                    out.d1.push(c.principal.d1);
                    out.d2.push(c.principal.d2);
                    out.normal.push(normal);
                }
                Err(_) => {
                    for a in [&mut out.gaussian, &mut out.mean, &mut out.k1, &mut out.k2] {
                        a.push(nan);
                    }
                    for a in [&mut out.d1, &mut out.d2, &mut out.normal] {
                        a.push(nan3);
                    }
                    out.failed.push(VertexId(i as u32));
                }
            }
        }
        out
    }

    /// Gradient, covariant Hessian (2×2 in the patch coordinates, 3×3 in world space, and its
    /// eigen-decomposition) and Laplacian of the field with vertex values `values` at every
    /// vertex, from the fitted fields. A vertex whose fitted field is not finite (a non-finite
    /// value in its stencil) gets [`FitError::NonFinite`].
    ///
    /// # Errors
    /// [`FitError::LengthMismatch`] unless `values` has one entry per vertex.
    pub fn vertex_field_operators(
        &self,
        values: &[T],
    ) -> Result<Vec<Result<FieldOperators<T>, FitError>>, FitError> {
        let fields = self.fit_field(values)?;
        Ok(self
            .map_vertices(|g, i| {
                let jet = fields[i].field_jet(T::zero(), T::zero());
                if jet.is_finite() {
                    Ok(g.field_operators(&jet))
                } else {
                    Err(FitError::NonFinite {
                        vertex: VertexId(i as u32),
                    })
                }
            })
            .into_iter()
            .map(|r| r.and_then(|x| x))
            .collect())
    }

    /// The rows `W_i` of a linear vertex operator over the field coefficients of vertex `i`:
    /// `set(geometry, unit jet of monomial q, W, q)` fills column `q`; `None` where the vertex
    /// has no geometry.
    fn operator_rows(
        &self,
        i: usize,
        set: impl Fn(&JetGeometry<T>, &FieldJet<T>, &mut [[T; MAX_MONOMIALS]; 3], usize),
    ) -> Option<[[T; MAX_MONOMIALS]; 3]> {
        let v = VertexId(i as u32);
        let g = self.vertex_geometry(v).ok()?;
        let basis = self.patch(v).field_basis();
        let mut w = [[T::zero(); MAX_MONOMIALS]; 3];
        for (q, jet) in unit_jets(&basis).iter().enumerate().take(basis.len()) {
            set(&g, jet, &mut w, q);
        }
        Some(w)
    }

    fn map_vertices<X: Send>(
        &self,
        f: impl Fn(&JetGeometry<T>, usize) -> X + Sync,
    ) -> Vec<Result<X, FitError>> {
        map_indices(self.n_vertices(), self.options().parallelism, |i| {
            self.vertex_geometry(VertexId(i as u32)).map(|g| f(&g, i))
        })
    }

    /// The sparse gradient (`3n × n`, CSR): rows `3i..3i+3` give the world-coordinate
    /// gradient `∇f = J G⁻¹ (f_s, f_t)ᵀ` of the fitted field at vertex `i`. Vertices without a
    /// (non-degenerate) fit have zero rows and are listed in [`SparseOperator::undefined`].
    pub fn gradient_matrix(&self) -> SparseOperator<T> {
        let weights = |i: usize| {
            self.operator_rows(i, |g, jet, w, q| {
                let grad = g.gradient(jet);
                for r in 0..3 {
                    w[r][q] = grad[r];
                }
            })
        };
        assemble_rows(
            self,
            3,
            RowWeights::PerVertex {
                rows: 3,
                weights: &weights,
            },
        )
    }

    /// The sparse Laplace–Beltrami operator (`n × n`, CSR): row `i` gives
    /// `Δf = tr(G⁻¹ Hess f)` of the fitted field at vertex `i` (dg-core sign convention:
    /// `ΔY = −l(l+1)Y` on the unit sphere). Not symmetric; rows sum to zero.
    ///
    /// # Example
    /// ```
    /// use dg_mesh::generators;
    /// use mesh_fit::fit_mesh;
    /// let mesh = generators::icosphere::<f64>(4, 1.0)?;
    /// let lap = fit_mesh(&mesh)?.laplacian_matrix();
    /// assert!(lap.undefined.is_empty());
    /// // Δz = −2z on the unit sphere.
    /// let z: Vec<f64> = mesh.positions().iter().map(|p| p.z).collect();
    /// for (l, z) in lap.apply(&z)?.iter().zip(&z) {
    ///     assert!((l + 2.0 * z).abs() < 1e-3);
    /// }
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn laplacian_matrix(&self) -> SparseOperator<T> {
        let weights = |i: usize| self.operator_rows(i, |g, jet, w, q| w[0][q] = g.laplacian(jet));
        assemble_rows(
            self,
            1,
            RowWeights::PerVertex {
                rows: 1,
                weights: &weights,
            },
        )
    }
}
