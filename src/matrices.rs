//! The sparse matrices of the fit, over the input vertices.

use dg_core::Real;
use mesh_fit::SparseOperator;
use mesh_fit::sprs::CsMat;

use crate::surface::Surface;

impl<T: Real> Surface<T> {
    /// The `k·n × n` fitting matrix: rows `k·i .. k·(i+1)` map vertex values to the `k`
    /// coefficients of the fitted field at vertex `i` (`k` = [`mesh_fit::MeshFit::n_coefficients`]).
    pub fn fitting_matrix(&self) -> CsMat<T> {
        self.fit().fitting_matrix()
    }

    /// The `3n × n` gradient operator at the vertices (rows `3i .. 3i+3`: the world-space
    /// gradient at vertex `i`).
    pub fn gradient_matrix(&self) -> SparseOperator<T> {
        self.fit().gradient_matrix()
    }

    /// The `n × n` Laplace–Beltrami operator at the vertices (not symmetric).
    pub fn laplacian_matrix(&self) -> SparseOperator<T> {
        self.fit().laplacian_matrix()
    }
}
