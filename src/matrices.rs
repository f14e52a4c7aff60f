//! The sparse matrices of the fit, over the input vertices: the rows of each input vertex
//! (zero, and listed as undefined, for one on no face), columns reading one value per input
//! vertex.

use dg_core::Real;
use mesh_fit::SparseOperator;
use mesh_fit::sprs::CsMat;

use crate::error::SurfaceError;
use crate::surface::Surface;

impl<T: Real> Surface<T> {
    /// The `k·n × n` fitting matrix: rows `k·i .. k·(i+1)` map vertex values to the `k`
    /// coefficients of the fitted field at vertex `i` (`k` = [`mesh_fit::MeshFit::n_coefficients`]).
    ///
    /// # Errors
    /// As [`Surface::fit`] (the fit is computed on first use).
    pub fn fitting_matrix(&self) -> Result<CsMat<T>, SurfaceError> {
        let fit = self.fit()?;
        Ok(self
            .input()
            .matrix_to_input(fit.fitting_matrix(), fit.n_coefficients()))
    }

    /// The `3n × n` gradient operator at the vertices (rows `3i .. 3i+3`: the world-space
    /// gradient at vertex `i`).
    ///
    /// # Errors
    /// As [`Surface::fit`].
    pub fn gradient_matrix(&self) -> Result<SparseOperator<T>, SurfaceError> {
        Ok(self.operator_to_input(self.fit()?.gradient_matrix(), 3))
    }

    /// The `n × n` Laplace–Beltrami operator at the vertices (not symmetric).
    ///
    /// # Errors
    /// As [`Surface::fit`].
    pub fn laplacian_matrix(&self) -> Result<SparseOperator<T>, SurfaceError> {
        Ok(self.operator_to_input(self.fit()?.laplacian_matrix(), 1))
    }

    fn operator_to_input(&self, op: SparseOperator<T>, k: usize) -> SparseOperator<T> {
        let undefined: Vec<usize> = op.undefined.iter().map(|v| v.index()).collect();
        let mut per_input = vec![false; self.mesh().n_vertices()];
        for &v in &undefined {
            per_input[v] = true;
        }
        let undefined = self
            .input()
            .rows_to_input(per_input, true)
            .iter()
            .enumerate()
            .filter_map(|(i, &u)| u.then_some(dg_mesh::VertexId(i as u32)))
            .collect();
        SparseOperator {
            matrix: self.input().matrix_to_input(op.matrix, k),
            undefined,
        }
    }
}
