//! The global fitting matrix `M` (`5n × n`, CSR) and the sparse vertex operators built on the
//! same stencils.

use dg_core::Real;
use dg_mesh::VertexId;
use rayon::prelude::*;
use sprs::CsMat;

use crate::MeshFit;

/// Vertices per parallel task during assembly.
const BLOCK: usize = 1024;

/// A sparse vertex operator with the vertices where it is undefined.
///
/// Rows of an undefined vertex (failed fit, or a degenerate quadric for operators that need the
/// metric) are zero; those vertices are listed so the caller can see it.
#[derive(Debug, Clone)]
pub struct SparseOperator<T: Real> {
    /// The matrix (CSR).
    pub matrix: CsMat<T>,
    /// Vertices whose rows are zero because the operator is undefined there, increasing.
    pub undefined: Vec<VertexId>,
}

/// The row combination of [`assemble_rows`]: `W_i` per vertex, or `W_i = I` (the rows of `M`
/// themselves, `R = 5`).
pub(crate) enum RowWeights<'a, T: Real, const R: usize> {
    /// `W_i = I₅` at every fitted vertex (only meaningful for `R = 5`).
    Identity,
    /// `W_i = f(i)`; `None` marks an undefined vertex (zero rows).
    PerVertex(&'a (dyn Fn(usize) -> Option<[[T; 5]; R]> + Sync)),
}

/// Assembles `R` rows per vertex: row `r` of vertex `i` is `Σ_k W_i[r][k] · (row 5i+k of M)`,
/// with `W_i` from `weights` (undefined vertex = zero rows). Entries per row are the
/// stencil of `i` and `i` itself, sorted by column; the entry at `i` is minus the sum of the
/// others (computed in stencil order). The CSR arrays are written in place, in parallel by
/// blocks into disjoint slices of preallocated buffers, each entry computed by the same
/// sequential code, so the result does not depend on the thread count. The column order of
/// a vertex is sorted once and shared by its `R` rows.
pub(crate) fn assemble_rows<T: Real, const R: usize>(
    fit: &MeshFit<T>,
    weights: RowWeights<'_, T, R>,
) -> SparseOperator<T> {
    let n = fit.n_vertices();
    // Per-vertex weights (None for undefined rows); not stored for the identity.
    let w: Vec<Option<[[T; 5]; R]>> = match weights {
        RowWeights::Identity => Vec::new(),
        RowWeights::PerVertex(f) => (0..n)
            .into_par_iter()
            .with_min_len(BLOCK)
            .map(|i| if fit.stencil_len(i) == 0 { None } else { f(i) })
            .collect(),
    };
    let identity = w.is_empty();
    let defined = |i: usize| {
        if identity {
            fit.stencil_len(i) > 0
        } else {
            w[i].is_some()
        }
    };
    let per_row: Vec<usize> = (0..n)
        .map(|i| {
            if defined(i) {
                fit.stencil_len(i) + 1
            } else {
                0
            }
        })
        .collect();
    let mut indptr = Vec::with_capacity(R * n + 1);
    indptr.push(0usize);
    let mut at = 0usize;
    for &len in &per_row {
        for _ in 0..R {
            at += len;
            indptr.push(at);
        }
    }
    let nnz = at;
    let mut indices = vec![0usize; nnz];
    let mut data = vec![T::zero(); nnz];
    // Split the output arrays into per-block slices.
    let n_blocks = n.div_ceil(BLOCK);
    let mut jobs = Vec::with_capacity(n_blocks);
    {
        let (mut rest_i, mut rest_d) = (&mut indices[..], &mut data[..]);
        for b in 0..n_blocks {
            let range = b * BLOCK..((b + 1) * BLOCK).min(n);
            let len: usize = per_row[range.clone()].iter().sum::<usize>() * R;
            let (bi, ri) = rest_i.split_at_mut(len);
            let (bd, rd) = rest_d.split_at_mut(len);
            rest_i = ri;
            rest_d = rd;
            jobs.push((range, bi, bd));
        }
    }
    jobs.into_par_iter().for_each(|(range, out_i, out_d)| {
        let mut order: Vec<u64> = Vec::new();
        let mut vals: Vec<[T; R]> = Vec::new();
        let mut pos = 0usize;
        for i in range {
            if !defined(i) {
                continue;
            }
            let stencil = fit.stencil(VertexId(i as u32));
            let cols = fit.coefficients(VertexId(i as u32));
            // Sorted column order: keys `column << 32 | stencil slot` (vertex ids and slots
            // are below 2^32); slot `u32::MAX` marks the vertex itself.
            order.clear();
            order.extend(
                stencil
                    .iter()
                    .enumerate()
                    .map(|(m, v)| (u64::from(v.0) << 32) | m as u64),
            );
            order.push(((i as u64) << 32) | u64::from(u32::MAX));
            order.sort_unstable();
            let len = order.len();
            // Rows of W_i C_i in stencil order; the vertex entry is minus their sum.
            vals.clear();
            let mut diag = [T::zero(); R];
            match w.get(i) {
                Some(Some(wi)) => {
                    for c in cols {
                        let mut v = [T::zero(); R];
                        for r in 0..R {
                            let mut acc = T::zero();
                            for k in 0..5 {
                                acc += wi[r][k] * c[k];
                            }
                            diag[r] += acc;
                            v[r] = acc;
                        }
                        vals.push(v);
                    }
                }
                _ => {
                    for c in cols {
                        let mut v = [T::zero(); R];
                        v.copy_from_slice(&c[..R]);
                        for (d, &x) in diag.iter_mut().zip(&v) {
                            *d += x;
                        }
                        vals.push(v);
                    }
                }
            }
            let rows_i = &mut out_i[pos..pos + R * len];
            let rows_d = &mut out_d[pos..pos + R * len];
            for (r, (row_i, row_d)) in rows_i
                .chunks_exact_mut(len)
                .zip(rows_d.chunks_exact_mut(len))
                .enumerate()
            {
                for ((&key, oi), od) in order.iter().zip(row_i).zip(row_d) {
                    let m = key as u32;
                    *oi = (key >> 32) as usize;
                    *od = if m == u32::MAX {
                        -diag[r]
                    } else {
                        vals[m as usize][r]
                    };
                }
            }
            pos += R * len;
        }
    });
    let undefined = (0..n)
        .filter(|&i| !defined(i))
        .map(|i| VertexId(i as u32))
        .collect();
    SparseOperator {
        matrix: CsMat::new((R * n, n), indptr, indices, data),
        undefined,
    }
}

impl<T: Real> MeshFit<T> {
    /// The global fitting matrix `M` (`5n × n`, CSR): rows `5i..5i+5` hold the coefficients of
    /// `(s, t, s², st, t²)` of vertex `i`, i.e. `C_i` in the stencil columns and minus the row
    /// sums of `C_i` in column `i`. `M f` stacks every vertex's five non-constant field
    /// coefficients `C_i (f_m − f_i)_m`; `M X` (X one coordinate of the positions) the geometry
    /// coefficients. Rows of a failed vertex are empty (zero).
    ///
    /// Assembled in parallel; the result is identical to a sequential assembly.
    ///
    /// # Example
    /// ```
    /// use dg_mesh::generators;
    /// use mesh_fit::{fit_mesh, sparse_mul_vec};
    /// let mesh = generators::icosphere::<f64>(2, 1.0)?;
    /// let fit = fit_mesh(&mesh);
    /// let m = fit.fitting_matrix();
    /// assert_eq!(m.shape(), (5 * mesh.n_vertices(), mesh.n_vertices()));
    /// let z: Vec<f64> = mesh.positions().iter().map(|p| p.z).collect();
    /// let mz = sparse_mul_vec(&m, &z);
    /// let fields = fit.fit_field(&z);
    /// for (i, f) in fields.iter().enumerate() {
    ///     for k in 0..5 {
    ///         assert!((mz[5 * i + k] - f.coeffs[k + 1]).abs() < 1e-12);
    ///     }
    /// }
    /// # Ok::<(), dg_mesh::MeshError>(())
    /// ```
    pub fn fitting_matrix(&self) -> sprs::CsMat<T> {
        assemble_rows::<T, 5>(self, RowWeights::Identity).matrix
    }
}

/// `y = A x` for a CSR matrix, in parallel over rows (each row summed in storage order, so the
/// result does not depend on the thread count).
///
/// # Panics
/// If `A` is not CSR or `x.len()` differs from its number of columns (contract breaches).
pub fn sparse_mul_vec<T: Real>(a: &CsMat<T>, x: &[T]) -> Vec<T> {
    assert!(a.is_csr(), "sparse_mul_vec: the matrix must be CSR");
    assert_eq!(
        x.len(),
        a.cols(),
        "sparse_mul_vec: vector of length {} for {} columns",
        x.len(),
        a.cols()
    );
    let indptr = a.indptr();
    let indptr = indptr.raw_storage();
    let base = indptr.first().copied().unwrap_or(0);
    let (indices, data) = (a.indices(), a.data());
    (0..a.rows())
        .into_par_iter()
        .with_min_len(4096)
        .map(|r| {
            let mut acc = T::zero();
            for p in indptr[r] - base..indptr[r + 1] - base {
                acc += data[p] * x[indices[p]];
            }
            acc
        })
        .collect()
}
