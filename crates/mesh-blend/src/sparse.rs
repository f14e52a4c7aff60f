//! Sparse evaluation: once the geometry at a fixed set of points is known, every field output is
//! linear in the vertex values.
//!
//! At a point, output `o` (value, `∇f` components, `Δf`) is `Σ_c w[c][o] · g_c` where `g_c` are
//! the six coefficients of the field quadric of corner `c` ([`PointFrame::field_functionals`]).
//! By the fit/blend contract `g_c = (f_c, (M f)_{5c..5c+5})`, so the row of output `o` in the
//! vertex values is `Σ_c w[c][o][0] e_c + Σ_{k=1..5} w[c][o][k] M_{5c+k−1, ·}`.

use dg_core::{Real, Vector3};
use dg_mesh::SurfacePoint;
use sprs::{CsMat, TriMat};

use crate::BlendError;
use crate::evaluator::{Execution, PointFrame, SurfaceEvaluator};

/// Sparse operators mapping vertex values to field outputs at `m` fixed points.
#[derive(Debug, Clone, PartialEq)]
pub struct SparseEvaluation<T: Real> {
    /// `m × n`: field values.
    pub value: CsMat<T>,
    /// `3m × n`: gradient, rows `3p, 3p+1, 3p+2` are the x, y, z components at point `p`.
    pub gradient: CsMat<T>,
    /// `m × n`: Laplace–Beltrami.
    pub laplacian: CsMat<T>,
    /// Points whose frame failed, with the reason; their rows are empty.
    pub failures: Vec<(usize, BlendError)>,
}

/// The outputs of [`SparseEvaluation::apply`].
#[derive(Debug, Clone, PartialEq)]
pub struct SparseFieldValues<T: Real> {
    /// Values at the points.
    pub value: Vec<T>,
    /// Gradients at the points.
    pub gradient: Vec<Vector3<T>>,
    /// Laplacians at the points.
    pub laplacian: Vec<T>,
}

fn spmv<T: Real>(a: &CsMat<T>, x: &[T]) -> Vec<T> {
    a.outer_iterator()
        .map(|row| row.iter().fold(T::zero(), |acc, (j, v)| acc + *v * x[j]))
        .collect()
}

impl<T: Real> SparseEvaluation<T> {
    /// Assembles the operators at `points` for the evaluator's method, from the `5n × n` CSR
    /// fitting matrix `fit` of the fit/blend contract. Frames are computed in parallel.
    ///
    /// # Errors
    /// [`BlendError::FitMatrixShape`] if `fit` is not `5n × n` CSR. Points whose frame fails
    /// are listed in [`failures`](Self::failures) instead of aborting the assembly.
    pub fn assemble(
        evaluator: &SurfaceEvaluator<'_, T>,
        points: &[SurfacePoint<T>],
        fit: &CsMat<T>,
    ) -> Result<Self, BlendError> {
        let frames = evaluator.frames(points, Execution::Parallel);
        Self::assemble_from_frames(evaluator.mesh().n_vertices(), &frames, fit)
    }

    /// As [`assemble`](Self::assemble), from frames computed beforehand (one per point).
    ///
    /// # Errors
    /// [`BlendError::FitMatrixShape`].
    pub fn assemble_from_frames(
        n: usize,
        frames: &[Result<PointFrame<T>, BlendError>],
        fit: &CsMat<T>,
    ) -> Result<Self, BlendError> {
        if fit.rows() != 5 * n || fit.cols() != n || !fit.is_csr() {
            return Err(BlendError::FitMatrixShape {
                rows: fit.rows(),
                cols: fit.cols(),
                storage: if fit.is_csr() { "CSR" } else { "CSC" },
                expected_rows: 5 * n,
                expected_cols: n,
            });
        }
        let m = frames.len();
        let mut value = TriMat::new((m, n));
        let mut gradient = TriMat::new((3 * m, n));
        let mut laplacian = TriMat::new((m, n));
        let mut failures = Vec::new();
        for (p, frame) in frames.iter().enumerate() {
            let frame = match frame {
                Ok(f) => f,
                Err(e) => {
                    failures.push((p, e.clone()));
                    continue;
                }
            };
            let w = frame.field_functionals();
            let vertices = frame.vertices();
            for c in 0..3 {
                let v = vertices[c].index();
                let mut emit = |o: usize, col: usize, x: T| {
                    if x != T::zero() {
                        match o {
                            0 => value.add_triplet(p, col, x),
                            1..=3 => gradient.add_triplet(3 * p + o - 1, col, x),
                            _ => laplacian.add_triplet(p, col, x),
                        }
                    }
                };
                for o in 0..5 {
                    emit(o, v, w[c][o][0]);
                }
                for k in 1..6 {
                    if let Some(row) = fit.outer_view(5 * v + k - 1) {
                        for (col, a) in row.iter() {
                            for o in 0..5 {
                                emit(o, col, w[c][o][k] * *a);
                            }
                        }
                    }
                }
            }
        }
        Ok(Self {
            value: value.to_csr(),
            gradient: gradient.to_csr(),
            laplacian: laplacian.to_csr(),
            failures,
        })
    }

    /// Applies the three operators to vertex values `f` (one per vertex).
    ///
    /// # Errors
    /// [`BlendError::LengthMismatch`] if `f.len()` is not the number of columns.
    pub fn apply(&self, f: &[T]) -> Result<SparseFieldValues<T>, BlendError> {
        if f.len() != self.value.cols() {
            return Err(BlendError::LengthMismatch {
                what: "values",
                found: f.len(),
                expected: self.value.cols(),
            });
        }
        let g = spmv(&self.gradient, f);
        Ok(SparseFieldValues {
            value: spmv(&self.value, f),
            gradient: g
                .chunks_exact(3)
                .map(|c| Vector3::new(c[0], c[1], c[2]))
                .collect(),
            laplacian: spmv(&self.laplacian, f),
        })
    }
}
