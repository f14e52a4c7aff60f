//! Sparse evaluation: once the geometry at a fixed set of points is known, every field output is
//! linear in the vertex values.
//!
//! At a point, output `o` (value, `∇f` components, `Δf`) is `Σ_c w[c][o] · g_c` where `g_c` are
//! the six coefficients of the field quadric of corner `c` ([`PointFrame::field_functionals`]).
//! By the fit/blend contract `g_c = (f_c, (M f)_{5c..5c+5})`, so the row of output `o` in the
//! vertex values is `Σ_c w[c][o][0] e_c + Σ_{k=1..5} w[c][o][k] M_{5c+k−1, ·}`.

use dg_core::{Real, Vector3};
use dg_mesh::SurfacePoint;
use rayon::prelude::*;
use sprs::CsMat;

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
        // Per point: the five rows (value, ∇x, ∇y, ∇z, Δ) as sorted, merged (column, value)
        // lists; points are independent, so they are assembled in parallel and concatenated
        // in order (the same bits as a sequential assembly).
        let rows: Vec<Result<PointRows<T>, BlendError>> = frames
            .par_iter()
            .with_min_len(64)
            .map(|frame| frame.clone().map(|f| point_rows(&f, fit)))
            .collect();
        let mut failures = Vec::new();
        let mut value = RowBuilder::new(m, n);
        let mut gradient = RowBuilder::new(3 * m, n);
        let mut laplacian = RowBuilder::new(m, n);
        for (p, r) in rows.into_iter().enumerate() {
            match r {
                Ok([v, gx, gy, gz, l]) => {
                    value.push(v);
                    gradient.push(gx);
                    gradient.push(gy);
                    gradient.push(gz);
                    laplacian.push(l);
                }
                Err(e) => {
                    failures.push((p, e));
                    value.push(Vec::new());
                    for _ in 0..3 {
                        gradient.push(Vec::new());
                    }
                    laplacian.push(Vec::new());
                }
            }
        }
        Ok(Self {
            value: value.finish(),
            gradient: gradient.finish(),
            laplacian: laplacian.finish(),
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

/// The five sparse rows (value, ∇x, ∇y, ∇z, Δ) of one point, `(column, value)` sorted.
type PointRows<T> = [Vec<(usize, T)>; 5];

/// Incremental CSR construction from whole rows.
struct RowBuilder<T> {
    shape: (usize, usize),
    indptr: Vec<usize>,
    indices: Vec<usize>,
    data: Vec<T>,
}

impl<T: Real> RowBuilder<T> {
    fn new(rows: usize, cols: usize) -> Self {
        let mut indptr = Vec::with_capacity(rows + 1);
        indptr.push(0);
        Self {
            shape: (rows, cols),
            indptr,
            indices: Vec::new(),
            data: Vec::new(),
        }
    }

    fn push(&mut self, row: Vec<(usize, T)>) {
        for (j, x) in row {
            self.indices.push(j);
            self.data.push(x);
        }
        self.indptr.push(self.indices.len());
    }

    fn finish(self) -> CsMat<T> {
        CsMat::new(self.shape, self.indptr, self.indices, self.data)
    }
}

/// The five rows of one point: `Σ_c w[c][o][0] e_c + Σ_k w[c][o][k] M_{5c+k−1, ·}`, sorted by
/// column with duplicates summed.
fn point_rows<T: Real>(frame: &PointFrame<T>, fit: &CsMat<T>) -> PointRows<T> {
    let w = frame.field_functionals();
    let vertices = frame.vertices();
    let mut entries: Vec<(usize, [T; 5])> = Vec::with_capacity(96);
    for c in 0..3 {
        let v = vertices[c].index();
        entries.push((v, std::array::from_fn(|o| w[c][o][0])));
        for k in 1..6 {
            if let Some(row) = fit.outer_view(5 * v + k - 1) {
                for (col, a) in row.iter() {
                    entries.push((col, std::array::from_fn(|o| w[c][o][k] * *a)));
                }
            }
        }
    }
    entries.sort_by_key(|e| e.0);
    let mut rows: [Vec<(usize, T)>; 5] = std::array::from_fn(|_| Vec::with_capacity(entries.len()));
    let mut k = 0;
    while k < entries.len() {
        let col = entries[k].0;
        let mut sum = [T::zero(); 5];
        while k < entries.len() && entries[k].0 == col {
            for o in 0..5 {
                sum[o] += entries[k].1[o];
            }
            k += 1;
        }
        for o in 0..5 {
            if sum[o] != T::zero() {
                rows[o].push((col, sum[o]));
            }
        }
    }
    rows
}
