//! Differential operators at the vertices, from the fitted quadrics (via dg-core's closed
//! forms), and the sparse vertex operators built from the fitting matrix.
//!
//! At vertex `i` the geometry quadric's jet at the origin `(0, 0)` of its domain gives
//! [`JetGeometry`]; a fitted field's jet at the origin is `(f_i, d1, d2, 2 d3, d4, 2 d5)`.
//! Every operator that is linear in the field is therefore a fixed linear combination of the
//! five rows `5i..5i+5` of `M`, which gives the sparse operators:
//! - gradient (`3n × n`): `∇f = J G⁻¹ (f_s, f_t)ᵀ` (rows `3i..3i+3`, world coordinates);
//! - Laplace–Beltrami (`n × n`): `Δf = tr(G⁻¹ Hess f)`, `Hess_ab = f_ab − Γᶜ_ab f_c`.
//!
//! Both are evaluated with [`JetGeometry`] on unit field jets, so the formulas live in dg-core
//! only. The Laplacian is *not* symmetric (the stencils are not); its rows sum to zero
//! (`Δ1 = 0`) and it is negative semi-definite in the limit (sign convention of dg-core).

use dg_core::{
    Curvature, FieldJet, FieldOperators, JetGeometry, LocalField, LocalParametrization, Real,
    Vector3,
};
use dg_mesh::VertexId;
use rayon::prelude::*;

use crate::matrix::{RowWeights, SparseOperator, assemble_rows};
use crate::{FitError, MeshFit};

/// The jet of the field with the single coefficient `d_{k+1} = 1` at the origin.
fn unit_jet<T: Real>(k: usize) -> FieldJet<T> {
    let mut j = FieldJet::constant(T::zero());
    let two = T::one() + T::one();
    match k {
        0 => j.f_s = T::one(),
        1 => j.f_t = T::one(),
        2 => j.f_ss = two,
        3 => j.f_st = T::one(),
        _ => j.f_tt = two,
    }
    j
}

impl<T: Real> MeshFit<T> {
    /// The first-order geometry of the fitted quadric of `v` at the vertex (its domain
    /// origin): metric, normal, curvatures, and the field operators of dg-core.
    ///
    /// # Errors
    /// [`FitError::Unfitted`] when the vertex fit failed; [`FitError::Operator`] when the
    /// quadric is degenerate at the vertex.
    ///
    /// # Panics
    /// If `v` is out of range.
    ///
    /// # Example
    /// ```
    /// use dg_mesh::{generators, VertexId};
    /// use mesh_fit::fit_mesh;
    /// let mesh = generators::icosphere::<f64>(4, 1.0)?;
    /// let g = fit_mesh(&mesh).vertex_geometry(VertexId(5))?;
    /// assert!((g.gaussian_curvature() - 1.0).abs() < 1e-2);
    /// assert!((g.normal() - mesh.positions()[5]).norm() < 1e-3);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn vertex_geometry(&self, v: VertexId) -> Result<JetGeometry<T>, FitError> {
        if self.report(v).is_err() {
            return Err(FitError::Unfitted { vertex: v });
        }
        JetGeometry::try_new(&self.quadric(v).jet(T::zero(), T::zero()))
            .map_err(|source| FitError::Operator { vertex: v, source })
    }

    /// The normal of every vertex's fitted quadric (unit, world coordinates, oriented like the
    /// mesh), in parallel.
    pub fn vertex_normals(&self) -> Vec<Result<Vector3<T>, FitError>> {
        self.map_vertices(|g, _| g.normal())
    }

    /// `K`, `H`, `k1 ≥ k2` and principal directions at every vertex, in parallel.
    pub fn vertex_curvatures(&self) -> Vec<Result<Curvature<T>, FitError>> {
        self.map_vertices(|g, _| g.curvature())
    }

    /// Gradient, covariant Hessian (+ eigen-decomposition) and Laplacian of the field with
    /// vertex values `values` at every vertex, from the fitted field quadrics.
    ///
    /// # Panics
    /// If `values.len()` differs from the number of vertices.
    ///
    /// A vertex whose fitted field is not finite (a non-finite value in its stencil) gets
    /// [`FitError::NonFinite`].
    pub fn vertex_field_operators(&self, values: &[T]) -> Vec<Result<FieldOperators<T>, FitError>> {
        let fields = self.fit_field(values);
        self.map_vertices(|g, i| {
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
        .collect()
    }

    fn map_vertices<X: Send>(
        &self,
        f: impl Fn(&JetGeometry<T>, usize) -> X + Sync,
    ) -> Vec<Result<X, FitError>> {
        (0..self.n_vertices())
            .into_par_iter()
            .with_min_len(512)
            .map(|i| self.vertex_geometry(VertexId(i as u32)).map(|g| f(&g, i)))
            .collect()
    }

    /// The sparse gradient `G` (`3n × n`, CSR): rows `3i..3i+3` give the world-coordinate
    /// gradient `∇f = J G⁻¹ (f_s, f_t)ᵀ` of the fitted field at vertex `i`.
    /// Vertices without a (non-degenerate) fit have zero rows and are listed in
    /// [`SparseOperator::undefined`].
    pub fn gradient_matrix(&self) -> SparseOperator<T> {
        let weights = |i: usize| {
            let g = self.vertex_geometry(VertexId(i as u32)).ok()?;
            let mut w = [[T::zero(); 5]; 3];
            for k in 0..2 {
                let grad = g.gradient(&unit_jet(k));
                for r in 0..3 {
                    w[r][k] = grad[r];
                }
            }
            Some(w)
        };
        assemble_rows::<T, 3>(self, RowWeights::PerVertex(&weights))
    }

    /// The sparse Laplace–Beltrami operator `L` (`n × n`, CSR): row `i` gives
    /// `Δf = tr(G⁻¹ Hess f)` of the fitted field at vertex `i` (dg-core sign convention:
    /// `ΔY = −l(l+1)Y` on the unit sphere). Not symmetric; rows sum to zero.
    ///
    /// # Example
    /// ```
    /// use dg_mesh::generators;
    /// use mesh_fit::{fit_mesh, sparse_mul_vec};
    /// let mesh = generators::icosphere::<f64>(4, 1.0)?;
    /// let lap = fit_mesh(&mesh).laplacian_matrix();
    /// assert!(lap.undefined.is_empty());
    /// // Δz = −2z on the unit sphere.
    /// let z: Vec<f64> = mesh.positions().iter().map(|p| p.z).collect();
    /// let lz = sparse_mul_vec(&lap.matrix, &z);
    /// for (l, z) in lz.iter().zip(&z) {
    ///     assert!((l + 2.0 * z).abs() < 1e-2);
    /// }
    /// # Ok::<(), dg_mesh::MeshError>(())
    /// ```
    pub fn laplacian_matrix(&self) -> SparseOperator<T> {
        let weights = |i: usize| {
            let g = self.vertex_geometry(VertexId(i as u32)).ok()?;
            let mut w = [[T::zero(); 5]; 1];
            for k in 0..5 {
                w[0][k] = g.laplacian(&unit_jet(k));
            }
            Some(w)
        };
        assemble_rows::<T, 1>(self, RowWeights::PerVertex(&weights))
    }
}
