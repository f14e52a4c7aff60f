//! Sparse evaluation: once the geometry at a fixed set of points is known, every field output is
//! linear in the vertex values.
//!
//! At a point, output `o` (value, `∇f` components, `Δf`) is `Σ_c Σ_k w[c][o][k] g_ck` where
//! `g_c0 = f_c` is the value of corner `c` and `g_c(1+q)` its field coefficient `q`
//! ([`PointFrame::field_functionals`]). By the fit/blend contract the coefficients are rows of
//! the `k·n × n` fitting matrix, `g_c(1+q) = (M f)_{k c + q}`, so the row of output `o` in the
//! vertex values is `Σ_c (w[c][o][0] e_c + Σ_q w[c][o][1+q] M_{k c + q, ·})`.
//!
//! The rows of one vertex in `M` share their columns (its stencil and itself), so each corner
//! contributes one combined row per output over one sorted column list, and the three lists are
//! merged: no sort per point.

use dg_core::{MAX_MONOMIALS, Parallelism, Real, Vector3};
use dg_mesh::SurfacePoint;
use rayon::prelude::*;
use sprs::CsMat;

use crate::BlendError;
use crate::blend::VertexPatch;
use crate::evaluator::{PointFrame, SurfaceEvaluator};

/// Points per parallel task of the assembly (fixed: the split never shows in the result).
const CHUNK: usize = 64;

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

/// The rows of a chunk of points: one shared column list per point, five value lists.
struct ChunkRows<T> {
    /// Per point: its number of entries (0 for a failed point).
    lens: Vec<usize>,
    indices: Vec<usize>,
    values: [Vec<T>; 5],
}

impl<T> ChunkRows<T> {
    fn new() -> Self {
        Self {
            lens: Vec::new(),
            indices: Vec::new(),
            values: std::array::from_fn(|_| Vec::new()),
        }
    }
}

/// Scratch of one task.
struct Scratch<T> {
    /// Per corner: sorted columns and the five combined rows.
    cols: [Vec<usize>; 3],
    vals: [[Vec<T>; 5]; 3],
    /// The general path: `(column, five values)` to sort.
    entries: Vec<(usize, [T; 5])>,
}

impl<T: Real> Scratch<T> {
    fn new() -> Self {
        Self {
            cols: std::array::from_fn(|_| Vec::new()),
            vals: std::array::from_fn(|_| std::array::from_fn(|_| Vec::new())),
            entries: Vec::new(),
        }
    }
}

impl<T: Real> SparseEvaluation<T> {
    /// Assembles the operators at `points` for the evaluator's method, from the `k·n × n` CSR
    /// fitting matrix `fit` of the fit/blend contract (`mesh_fit::MeshFit::fitting_matrix`).
    /// Frames and rows are computed in parallel unless `parallelism` says otherwise (the same
    /// bits either way).
    ///
    /// # Errors
    /// [`BlendError::FitMatrixShape`] if `fit` is not CSR with `n` columns and a multiple of
    /// `n` rows at least the largest field basis of the patches. Points whose frame fails are
    /// listed in [`failures`](Self::failures) instead of aborting the assembly.
    pub fn assemble<P: VertexPatch<T>>(
        evaluator: &SurfaceEvaluator<'_, T, P>,
        points: &[SurfacePoint<T>],
        fit: &CsMat<T>,
        parallelism: Parallelism,
    ) -> Result<Self, BlendError> {
        let n = evaluator.mesh().n_vertices();
        let k_needed = evaluator
            .patches()
            .iter()
            .map(|p| p.field_basis().len())
            .max()
            .unwrap_or(0);
        let frames = evaluator.frames(points, parallelism);
        Self::assemble_from_frames(n, k_needed, &frames, fit, parallelism)
    }

    /// As [`assemble`](Self::assemble), from frames computed beforehand (one per point);
    /// `k_needed` is the largest field basis of the vertex patches.
    ///
    /// # Errors
    /// [`BlendError::FitMatrixShape`].
    pub fn assemble_from_frames(
        n: usize,
        k_needed: usize,
        frames: &[Result<PointFrame<T>, BlendError>],
        fit: &CsMat<T>,
        parallelism: Parallelism,
    ) -> Result<Self, BlendError> {
        let k = fit.rows().checked_div(n).unwrap_or(0);
        if fit.cols() != n || !fit.is_csr() || k * n != fit.rows() || k < k_needed {
            return Err(BlendError::FitMatrixShape {
                rows: fit.rows(),
                cols: fit.cols(),
                storage: if fit.is_csr() { "CSR" } else { "CSC" },
                expected_rows: k_needed.max(k) * n,
                expected_cols: n,
            });
        }
        let m = frames.len();
        let work = |scratch: &mut Scratch<T>, start: usize| {
            let mut out = ChunkRows::new();
            for frame in &frames[start..(start + CHUNK).min(m)] {
                let before = out.indices.len();
                if let Ok(f) = frame {
                    point_rows(f, fit, k, scratch, &mut out);
                }
                out.lens.push(out.indices.len() - before);
            }
            out
        };
        let starts: Vec<usize> = (0..m).step_by(CHUNK).collect();
        let chunks: Vec<ChunkRows<T>> = match parallelism {
            Parallelism::Sequential => {
                let mut s = Scratch::new();
                starts.into_iter().map(|st| work(&mut s, st)).collect()
            }
            Parallelism::Rayon => starts
                .into_par_iter()
                .map_init(Scratch::new, |s, st| work(s, st))
                .collect(),
        };
        let nnz: usize = chunks.iter().map(|c| c.indices.len()).sum();
        let mut value = RowBuilder::new(m, n, nnz);
        let mut gradient = RowBuilder::new(3 * m, n, 3 * nnz);
        let mut laplacian = RowBuilder::new(m, n, nnz);
        for c in &chunks {
            let mut at = 0;
            for &len in &c.lens {
                let idx = &c.indices[at..at + len];
                value.push(idx, &c.values[0][at..at + len]);
                for o in 1..4 {
                    gradient.push(idx, &c.values[o][at..at + len]);
                }
                laplacian.push(idx, &c.values[4][at..at + len]);
                at += len;
            }
        }
        let failures = frames
            .iter()
            .enumerate()
            .filter_map(|(p, f)| f.as_ref().err().map(|e| (p, e.clone())))
            .collect();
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

/// Incremental CSR construction from whole rows.
struct RowBuilder<T> {
    shape: (usize, usize),
    indptr: Vec<usize>,
    indices: Vec<usize>,
    data: Vec<T>,
}

impl<T: Real> RowBuilder<T> {
    fn new(rows: usize, cols: usize, nnz: usize) -> Self {
        let mut indptr = Vec::with_capacity(rows + 1);
        indptr.push(0);
        Self {
            shape: (rows, cols),
            indptr,
            indices: Vec::with_capacity(nnz),
            data: Vec::with_capacity(nnz),
        }
    }

    fn push(&mut self, indices: &[usize], values: &[T]) {
        self.indices.extend_from_slice(indices);
        self.data.extend_from_slice(values);
        self.indptr.push(self.indices.len());
    }

    fn finish(self) -> CsMat<T> {
        CsMat::new(self.shape, self.indptr, self.indices, self.data)
    }
}

/// The five rows of one point appended to `out` (one shared sorted column list).
fn point_rows<T: Real>(
    frame: &PointFrame<T>,
    fit: &CsMat<T>,
    k: usize,
    s: &mut Scratch<T>,
    out: &mut ChunkRows<T>,
) {
    let w = frame.field_functionals();
    let vertices = frame.vertices();
    let lens = frame.field_basis_lens();
    let indptr = fit.indptr();
    let indptr = indptr.raw_storage();
    let (indices, data) = (fit.indices(), fit.data());
    let mut shared = true;
    for c in 0..3 {
        let v = vertices[c].index();
        let rows = k * v..k * v + lens[c];
        let first = &indices[indptr[rows.start]..indptr[rows.start + 1]];
        shared &= rows
            .clone()
            .all(|r| &indices[indptr[r]..indptr[r + 1]] == first)
            && first.windows(2).all(|p| p[0] < p[1]);
        if !shared {
            break;
        }
        // Combined rows over the corner's columns (which hold column v: the diagonal entry of
        // the fitting matrix), plus the corner's own value term at column v.
        let Ok(at_v) = first.binary_search(&v) else {
            shared = false;
            break;
        };
        let cols = &mut s.cols[c];
        cols.clear();
        cols.extend_from_slice(first);
        for o in 0..5 {
            let vals = &mut s.vals[c][o];
            vals.clear();
            vals.resize(first.len(), T::zero());
            for (q, r) in rows.clone().enumerate() {
                let wq = w[c][o][1 + q];
                let row = &data[indptr[r]..indptr[r + 1]];
                for (x, &a) in vals.iter_mut().zip(row) {
                    *x += wq * a;
                }
            }
            vals[at_v] += w[c][o][0];
        }
    }
    if shared {
        merge3(s, out);
    } else {
        general_rows(&w, &vertices, &lens, fit, k, s, out);
    }
}

/// Merges the three corners' sorted column lists, summing the values of shared columns.
fn merge3<T: Real>(s: &Scratch<T>, out: &mut ChunkRows<T>) {
    let mut pos = [0usize; 3];
    loop {
        let mut col = usize::MAX;
        for c in 0..3 {
            if let Some(&x) = s.cols[c].get(pos[c]) {
                col = col.min(x);
            }
        }
        if col == usize::MAX {
            break;
        }
        let mut sum = [T::zero(); 5];
        for c in 0..3 {
            if s.cols[c].get(pos[c]) == Some(&col) {
                for o in 0..5 {
                    sum[o] += s.vals[c][o][pos[c]];
                }
                pos[c] += 1;
            }
        }
        out.indices.push(col);
        for o in 0..5 {
            out.values[o].push(sum[o]);
        }
    }
}

/// The general path (rows of a vertex with different columns): collect, sort, sum.
fn general_rows<T: Real>(
    w: &[[[T; MAX_MONOMIALS + 1]; 5]; 3],
    vertices: &[dg_mesh::VertexId; 3],
    lens: &[usize; 3],
    fit: &CsMat<T>,
    k: usize,
    s: &mut Scratch<T>,
    out: &mut ChunkRows<T>,
) {
    s.entries.clear();
    for c in 0..3 {
        let v = vertices[c].index();
        s.entries.push((v, std::array::from_fn(|o| w[c][o][0])));
        for q in 0..lens[c] {
            if let Some(row) = fit.outer_view(k * v + q) {
                for (col, a) in row.iter() {
                    s.entries
                        .push((col, std::array::from_fn(|o| w[c][o][1 + q] * *a)));
                }
            }
        }
    }
    s.entries.sort_by_key(|e| e.0);
    let mut i = 0;
    while i < s.entries.len() {
        let col = s.entries[i].0;
        let mut sum = [T::zero(); 5];
        while i < s.entries.len() && s.entries[i].0 == col {
            for o in 0..5 {
                sum[o] += s.entries[i].1[o];
            }
            i += 1;
        }
        out.indices.push(col);
        for o in 0..5 {
            out.values[o].push(sum[o]);
        }
    }
}
