//! The global fitting matrix `M` (`k·n × n`, CSR) and the sparse vertex operators built on the
//! same stencils, assembled without storing any pseudo-inverse.

use dg_core::{MAX_MONOMIALS, Parallelism, Real, Vector3};
use dg_mesh::VertexId;
use rayon::prelude::*;
use sprs::CsMat;

use crate::vertex::Workspace;
use crate::{FitError, MeshFit};

/// Vertices per parallel task during assembly (a fixed number: the split never shows in the
/// result).
const CHUNK: usize = 256;

/// A sparse vertex operator with the vertices where it is undefined.
///
/// Rows of an undefined vertex (failed fit, or a degenerate patch for operators that need the
/// metric) are empty (zero); those vertices are listed so the caller can see it.
///
/// ```
/// use dg_mesh::generators;
/// use mesh_fit::fit_mesh;
/// let mesh = generators::icosphere::<f64>(3, 1.0)?;
/// let lap = fit_mesh(&mesh)?.laplacian_matrix();
/// let ones = vec![1.0; mesh.n_vertices()];
/// assert!(lap.apply(&ones)?.iter().all(|x| x.abs() < 1e-9)); // Δ1 = 0
/// assert!(lap.apply(&[1.0]).is_err());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone)]
pub struct SparseOperator<T: Real> {
    /// The matrix (CSR).
    pub matrix: CsMat<T>,
    /// Vertices whose rows are zero because the operator is undefined there, increasing.
    pub undefined: Vec<VertexId>,
}

impl<T: Real> SparseOperator<T> {
    /// `y = A x` (rows in parallel, each summed in storage order: bit-identical for any
    /// thread count).
    ///
    /// # Errors
    /// [`FitError::LengthMismatch`] unless `x` has one entry per column.
    pub fn apply(&self, x: &[T]) -> Result<Vec<T>, FitError> {
        sparse_mul_vec(&self.matrix, x)
    }

    /// [`apply`](Self::apply) for a 3-row-per-vertex operator (the gradient), as vectors.
    ///
    /// # Errors
    /// As [`apply`](Self::apply).
    pub fn apply_vectors(&self, x: &[T]) -> Result<Vec<Vector3<T>>, FitError> {
        Ok(self
            .apply(x)?
            .chunks_exact(3)
            .map(|c| Vector3::new(c[0], c[1], c[2]))
            .collect())
    }

    /// Number of rows and columns.
    pub fn shape(&self) -> (usize, usize) {
        self.matrix.shape()
    }
}

/// The row combination of [`assemble_rows`]: per vertex, `R` rows `W_i` over the `k` field
/// coefficients, or the identity (the rows of `M` themselves).
pub(crate) enum RowWeights<'a, T: Real> {
    /// `W_i = I_k` (the vertex's own number of coefficients).
    Identity,
    /// `R` rows per vertex; `None` marks an undefined vertex (empty rows).
    PerVertex {
        rows: usize,
        weights: &'a (dyn Fn(usize) -> Option<[[T; MAX_MONOMIALS]; 3]> + Sync),
    },
}

/// Assembles `R` rows per vertex: row `r` of vertex `i` holds `Σ_q W_i[r][q] p_jq` in the
/// column of each stencil point `j` and minus the sum of those in column `i`, with `p` the
/// vertex's pseudo-inverse, recomputed here. Columns sorted; all rows of a vertex share them.
/// In parallel by fixed chunks into disjoint slices of preallocated arrays: bit-identical for
/// every thread count.
pub(crate) fn assemble_rows<T: Real>(
    fit: &MeshFit<T>,
    rows_per_vertex: usize,
    weights: RowWeights<'_, T>,
) -> SparseOperator<T> {
    let n = fit.n_vertices();
    let fitted = |i: usize| fit.report(VertexId(i as u32)).is_ok();
    // Rows emitted per vertex (identity: its own coefficient count) and entries per row.
    let emitted = |i: usize| match weights {
        RowWeights::Identity => fit.patch(VertexId(i as u32)).field_basis().len(),
        RowWeights::PerVertex { rows, .. } => rows,
    };
    let defined: Vec<Option<[[T; MAX_MONOMIALS]; 3]>> = match &weights {
        RowWeights::Identity => Vec::new(),
        RowWeights::PerVertex { weights, .. } => {
            crate::vertex::map_indices(n, fit.options().parallelism, |i| {
                if fitted(i) { weights(i) } else { None }
            })
        }
    };
    let is_defined = |i: usize| match &weights {
        RowWeights::Identity => fitted(i),
        RowWeights::PerVertex { .. } => defined[i].is_some(),
    };
    let width = |i: usize| {
        if is_defined(i) {
            fit.stencil(VertexId(i as u32)).len() + 1
        } else {
            0
        }
    };
    let mut indptr = Vec::with_capacity(rows_per_vertex * n + 1);
    indptr.push(0usize);
    let mut at = 0usize;
    let mut chunk_len = Vec::with_capacity(n.div_ceil(CHUNK));
    for start in (0..n).step_by(CHUNK) {
        let before = at;
        for i in start..(start + CHUNK).min(n) {
            let (w, e) = (width(i), emitted(i));
            for r in 0..rows_per_vertex {
                if r < e {
                    at += w;
                }
                indptr.push(at);
            }
        }
        chunk_len.push(at - before);
    }
    let mut indices = vec![0usize; at];
    let mut data = vec![T::zero(); at];
    let mut jobs = Vec::with_capacity(chunk_len.len());
    {
        let (mut rest_i, mut rest_d) = (&mut indices[..], &mut data[..]);
        for (c, &len) in chunk_len.iter().enumerate() {
            let (bi, ri) = std::mem::take(&mut rest_i).split_at_mut(len);
            let (bd, rd) = std::mem::take(&mut rest_d).split_at_mut(len);
            rest_i = ri;
            rest_d = rd;
            jobs.push((c * CHUNK..((c + 1) * CHUNK).min(n), bi, bd));
        }
    }
    fit.with_context(|context| {
        let work =
            |(ws, order, vals): &mut (Workspace<T>, Vec<u64>, Vec<T>),
             (range, out_i, out_d): (std::ops::Range<usize>, &mut [usize], &mut [T])| {
                let mut pos = 0usize;
                for i in range {
                    if !is_defined(i) {
                        continue;
                    }
                    let v = VertexId(i as u32);
                    let stencil = fit.stencil(v);
                    // Sorted column order: keys `column << 32 | stencil slot`; slot `u32::MAX`
                    // marks the vertex itself.
                    order.clear();
                    order.extend(
                        stencil
                            .iter()
                            .enumerate()
                            .map(|(m, w)| (u64::from(w.0) << 32) | m as u64),
                    );
                    order.push(((i as u64) << 32) | u64::from(u32::MAX));
                    order.sort_unstable();
                    let len = order.len();
                    let e = emitted(i);
                    // Row values per stencil point (row-major, e per point); diagonal = −sum.
                    vals.clear();
                    let mut diag = [T::zero(); MAX_MONOMIALS];
                    match fit.pseudo_inverse_into(context, v, ws) {
                        Some((_, pinv, k)) => {
                            for p in pinv.chunks_exact(k) {
                                for r in 0..e {
                                    let x = match &defined.get(i) {
                                        Some(Some(wi)) => {
                                            let mut acc = T::zero();
                                            for q in 0..k {
                                                acc += wi[r][q] * p[q];
                                            }
                                            acc
                                        }
                                        _ => p[r],
                                    };
                                    diag[r] += x;
                                    vals.push(x);
                                }
                            }
                        }
                        // Unreachable for a fitted vertex (the same arithmetic as its fit); keep
                        // the structure valid with zeros.
                        None => vals.resize(stencil.len() * e, T::zero()),
                    }
                    for r in 0..e {
                        let (row_i, row_d) =
                            (&mut out_i[pos..pos + len], &mut out_d[pos..pos + len]);
                        for ((&key, oi), od) in order.iter().zip(row_i).zip(row_d) {
                            let m = key as u32;
                            *oi = (key >> 32) as usize;
                            *od = if m == u32::MAX {
                                -diag[r]
                            } else {
                                vals[m as usize * e + r]
                            };
                        }
                        pos += len;
                    }
                }
            };
        let init = || (Workspace::new(), Vec::new(), Vec::new());
        match fit.options().parallelism {
            Parallelism::Sequential => {
                let mut state = init();
                jobs.into_iter().for_each(|job| work(&mut state, job));
            }
            Parallelism::Rayon => jobs.into_par_iter().for_each_init(init, work),
        }
    });
    let undefined = (0..n)
        .filter(|&i| !is_defined(i))
        .map(|i| VertexId(i as u32))
        .collect();
    SparseOperator {
        matrix: CsMat::new((rows_per_vertex * n, n), indptr, indices, data),
        undefined,
    }
}

impl<T: Real> MeshFit<T> {
    /// The global fitting matrix `M` (`k·n × n`, CSR, `k` =
    /// [`n_coefficients`](Self::n_coefficients)): rows `k·i..k·i+k` hold the field
    /// coefficients of vertex `i` in its field basis as linear functions of the vertex values
    /// (the pseudo-inverse in the stencil columns, minus its row sums in column `i`), so
    /// `M f` stacks every vertex's [`fit_field`](Self::fit_field) coefficients. A vertex that
    /// fell back to a lower degree fills its first rows only (the others are empty); rows of a
    /// failed vertex are empty.
    ///
    /// Assembled in parallel (unless the options say otherwise) without storing any
    /// pseudo-inverse; identical to a sequential assembly.
    ///
    /// # Example
    /// ```
    /// use dg_mesh::generators;
    /// use mesh_fit::{fit_mesh, sparse_mul_vec};
    /// let mesh = generators::icosphere::<f64>(2, 1.0)?;
    /// let fit = fit_mesh(&mesh)?;
    /// let k = fit.n_coefficients();
    /// let m = fit.fitting_matrix();
    /// assert_eq!((k, m.shape()), (14, (14 * mesh.n_vertices(), mesh.n_vertices())));
    /// let z: Vec<f64> = mesh.positions().iter().map(|p| p.z).collect();
    /// let mz = sparse_mul_vec(&m, &z)?;
    /// for (i, f) in fit.fit_field(&z)?.iter().enumerate() {
    ///     for q in 0..f.basis.len() {
    ///         assert!((mz[k * i + q] - f.coeffs[q]).abs() < 1e-12);
    ///     }
    /// }
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn fitting_matrix(&self) -> CsMat<T> {
        assemble_rows(self, self.n_coefficients(), RowWeights::Identity).matrix
    }
}

/// `y = A x` for a CSR matrix, in parallel over rows (each row summed in storage order, so the
/// result does not depend on the thread count). Generic over [`Real`] with no further bounds.
///
/// # Errors
/// [`FitError::LengthMismatch`] if `x.len()` differs from the number of columns, or the matrix
/// is not CSR (reported as a mismatch of `"CSR matrix"`).
pub fn sparse_mul_vec<T: Real>(a: &CsMat<T>, x: &[T]) -> Result<Vec<T>, FitError> {
    if !a.is_csr() {
        return Err(FitError::InvalidOptions {
            reason: "sparse_mul_vec needs a CSR matrix",
        });
    }
    if x.len() != a.cols() {
        return Err(FitError::LengthMismatch {
            what: "vector",
            expected: a.cols(),
            found: x.len(),
        });
    }
    let indptr = a.indptr();
    let indptr = indptr.raw_storage();
    let base = indptr.first().copied().unwrap_or(0);
    let (indices, data) = (a.indices(), a.data());
    Ok((0..a.rows())
        .into_par_iter()
        .with_min_len(4096)
        .map(|r| {
            let mut acc = T::zero();
            for p in indptr[r] - base..indptr[r + 1] - base {
                acc += data[p] * x[indices[p]];
            }
            acc
        })
        .collect())
}
