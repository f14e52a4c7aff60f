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
//! contributes one combined row per output over one sorted column list. The union of the three
//! lists, and where each corner's columns fall in it, depend on the face only: they are worked
//! out once per run of points in one face (points sorted by face share them), and per point the
//! corners' combined rows are added into a dense accumulator over the union. The row lengths
//! are known before the frames are computed, so the rows are written in place into the final
//! arrays, chunk by chunk in parallel; no sort, no merge and no copy per point.

use std::borrow::Cow;

use dg_core::{MAX_MONOMIALS, Parallelism, Real, Vector3};
use dg_mesh::{SurfacePoint, VertexId};
use rayon::prelude::*;
use sprs::CsMat;

use crate::BlendError;
use crate::blend::VertexPatch;
use crate::evaluator::{PointFrame, SurfaceEvaluator};

/// Points per parallel task of the assembly (fixed: the split never shows in the result).
const CHUNK: usize = 64;

/// The key of a point's column structure: its face's vertices and their field basis lengths.
type Key = ([VertexId; 3], [usize; 3]);

/// The column structure of one key: the sorted union of the three corners' columns and where
/// each corner's columns fall in it. Recomputed only when the key changes, so points sorted by
/// face share it.
struct Columns {
    key: Option<Key>,
    /// Every row of each corner has the same sorted columns, which hold the corner's vertex.
    shared: bool,
    /// The sorted union of the columns of the three corners' rows and of their vertices.
    union: Vec<usize>,
    /// Shared path: per corner, the slot in `union` of each of its columns.
    slots: [Vec<usize>; 3],
    /// Shared path: per corner, the position of its own vertex among its columns.
    at_v: [usize; 3],
}

impl Columns {
    fn new() -> Self {
        Self {
            key: None,
            shared: false,
            union: Vec::new(),
            slots: std::array::from_fn(|_| Vec::new()),
            at_v: [0; 3],
        }
    }

    /// Makes `self` the structure of `key`.
    fn prepare<T: Real>(&mut self, key: Key, fit: &CsMat<T>, k: usize) {
        if self.key == Some(key) {
            return;
        }
        self.key = Some(key);
        let (vertices, lens) = key;
        let indptr = fit.indptr();
        let indptr = indptr.raw_storage();
        let indices = fit.indices();
        let row = |r: usize| &indices[indptr[r]..indptr[r + 1]];
        self.shared = true;
        for c in 0..3 {
            let v = vertices[c].index();
            let rows = k * v..k * v + lens[c];
            let first = row(rows.start);
            let ok = rows.clone().skip(1).all(|r| row(r) == first)
                && first.windows(2).all(|p| p[0] < p[1]);
            match (ok, first.binary_search(&v)) {
                (true, Ok(at)) => self.at_v[c] = at,
                _ => {
                    self.shared = false;
                    break;
                }
            }
        }
        self.union.clear();
        if self.shared {
            // Merge the three sorted lists, noting where each column lands.
            let lists: [&[usize]; 3] = std::array::from_fn(|c| row(k * vertices[c].index()));
            for slots in &mut self.slots {
                slots.clear();
            }
            let mut pos = [0usize; 3];
            loop {
                let col = (0..3).filter_map(|c| lists[c].get(pos[c])).min().copied();
                let Some(col) = col else { break };
                for c in 0..3 {
                    if lists[c].get(pos[c]) == Some(&col) {
                        self.slots[c].push(self.union.len());
                        pos[c] += 1;
                    }
                }
                self.union.push(col);
            }
        } else {
            for c in 0..3 {
                let v = vertices[c].index();
                self.union.push(v);
                for r in k * v..k * v + lens[c] {
                    self.union.extend_from_slice(row(r));
                }
            }
            self.union.sort_unstable();
            self.union.dedup();
        }
    }
}

/// Scratch of one task.
struct Scratch<T> {
    columns: Columns,
    /// The five outputs over the union of the columns.
    acc: [Vec<T>; 5],
    /// The general path: `(column, five values)` to sort.
    entries: Vec<(usize, [T; 5])>,
}

impl<T: Real> Scratch<T> {
    fn new() -> Self {
        Self {
            columns: Columns::new(),
            acc: std::array::from_fn(|_| Vec::new()),
            entries: Vec::new(),
        }
    }
}

/// The rows of a run of points in the final arrays: `indices`/`value`/`laplacian` hold one
/// row per point, `grad_indices`/`gradient` three.
struct Out<'a, T> {
    indices: &'a mut [usize],
    value: &'a mut [T],
    grad_indices: &'a mut [usize],
    gradient: &'a mut [T],
    laplacian: &'a mut [T],
}

/// Splits `s` into consecutive pieces of the given lengths.
fn split_lengths<X>(mut s: &mut [X], lengths: impl Iterator<Item = usize>) -> Vec<&mut [X]> {
    let mut out = Vec::new();
    for len in lengths {
        let (head, tail) = std::mem::take(&mut s).split_at_mut(len);
        out.push(head);
        s = tail;
    }
    out
}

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
    /// Assembles the operators at `points` for the evaluator's method, from the `k·n × n` CSR
    /// fitting matrix `fit` of the fit/blend contract (`mesh_fit::MeshFit::fitting_matrix`).
    /// Frames and rows are computed in parallel unless `parallelism` says otherwise (the same
    /// bits either way).
    ///
    /// Points sorted by face (as [`regular_samples`](crate::regular_samples) and
    /// [`poisson_disk_samples`](crate::poisson_disk_samples) return them) are faster: the
    /// column structure of a face is worked out once for its run of points.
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
        let mesh = evaluator.mesh();
        let patches = evaluator.patches();
        let n = mesh.n_vertices();
        let k_needed = patches
            .iter()
            .map(|p| p.field_basis().len())
            .max()
            .unwrap_or(0);
        let k = check_shape(n, k_needed, fit)?;
        let key = |p: usize| {
            let face = points[p].face;
            (face.index() < mesh.n_faces()).then(|| {
                let vertices = mesh.face_vertices(face);
                (
                    vertices,
                    vertices.map(|v| patches[v.index()].field_basis().len()),
                )
            })
        };
        let frame = |p: usize| Cow::Owned(evaluator.frame(&points[p]));
        Ok(assemble_rows(
            n,
            k,
            points.len(),
            key,
            frame,
            fit,
            parallelism,
        ))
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
        let k = check_shape(n, k_needed, fit)?;
        let key = |p: usize| {
            frames[p]
                .as_ref()
                .ok()
                .map(|f| (f.vertices(), f.field_basis_lens()))
        };
        let frame = |p: usize| Cow::Borrowed(&frames[p]);
        Ok(assemble_rows(
            n,
            k,
            frames.len(),
            key,
            frame,
            fit,
            parallelism,
        ))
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

/// `k`, the rows per vertex of `fit`, if `fit` is CSR with `n` columns and `k ≥ k_needed` rows
/// per vertex.
fn check_shape<T: Real>(n: usize, k_needed: usize, fit: &CsMat<T>) -> Result<usize, BlendError> {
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
    Ok(k)
}

/// The assembly proper, in two passes over the points: the length of every point's row (from
/// the column structure of its key alone, `None` for a point that cannot have a frame), then,
/// in parallel over chunks of points, frames and rows written in place into the final arrays.
/// A point whose frame fails leaves a gap, closed afterwards.
fn assemble_rows<'f, T: Real>(
    n: usize,
    k: usize,
    m: usize,
    key: impl Fn(usize) -> Option<Key> + Sync,
    frame: impl Fn(usize) -> Cow<'f, Result<PointFrame<T>, BlendError>> + Sync,
    fit: &CsMat<T>,
    parallelism: Parallelism,
) -> SparseEvaluation<T> {
    let starts: Vec<usize> = (0..m).step_by(CHUNK).collect();
    let chunk = |st: usize| st..(st + CHUNK).min(m);
    let lengths = |columns: &mut Columns, st: usize| -> Vec<usize> {
        chunk(st)
            .map(|p| match key(p) {
                Some(key) => {
                    columns.prepare(key, fit, k);
                    columns.union.len()
                }
                None => 0,
            })
            .collect()
    };
    let lens: Vec<Vec<usize>> = match parallelism {
        Parallelism::Sequential => {
            let mut c = Columns::new();
            starts.iter().map(|&st| lengths(&mut c, st)).collect()
        }
        Parallelism::Rayon => starts
            .par_iter()
            .map_init(Columns::new, |c, &st| lengths(c, st))
            .collect(),
    };
    let sizes: Vec<usize> = lens.iter().map(|l| l.iter().sum()).collect();
    let total: usize = sizes.iter().sum();
    let mut indices = vec![0usize; total];
    let mut value = vec![T::zero(); total];
    let mut grad_indices = vec![0usize; 3 * total];
    let mut gradient = vec![T::zero(); 3 * total];
    let mut laplacian = vec![T::zero(); total];
    let outs: Vec<Out<'_, T>> = {
        let one = || sizes.iter().copied();
        let three = || sizes.iter().map(|s| 3 * s);
        let parts = (
            split_lengths(&mut indices, one()),
            split_lengths(&mut value, one()),
            split_lengths(&mut grad_indices, three()),
            split_lengths(&mut gradient, three()),
            split_lengths(&mut laplacian, one()),
        );
        let (a, b, c, d, e) = parts;
        a.into_iter()
            .zip(b)
            .zip(c)
            .zip(d)
            .zip(e)
            .map(
                |((((indices, value), grad_indices), gradient), laplacian)| Out {
                    indices,
                    value,
                    grad_indices,
                    gradient,
                    laplacian,
                },
            )
            .collect()
    };
    // Per chunk: the actual length of every point's row and the failures.
    type Done = (Vec<usize>, Vec<(usize, BlendError)>);
    let work = |s: &mut Scratch<T>, (st, mut out): (usize, Out<'_, T>)| -> Done {
        let mut actual = Vec::with_capacity(CHUNK);
        let mut failures = Vec::new();
        let mut at = 0;
        for (p, &bound) in chunk(st).zip(&lens[st / CHUNK]) {
            match &*frame(p) {
                Ok(f) => {
                    s.columns
                        .prepare((f.vertices(), f.field_basis_lens()), fit, k);
                    let len = s.columns.union.len();
                    debug_assert_eq!(len, bound, "the key of a frame is the key of its point");
                    point_rows(f, fit, k, s);
                    write_rows(&s.columns.union, &s.acc, &mut out, at);
                    actual.push(len);
                }
                Err(e) => {
                    failures.push((p, e.clone()));
                    actual.push(0);
                }
            }
            at += bound;
        }
        (actual, failures)
    };
    let jobs = starts.iter().copied().zip(outs);
    let done: Vec<Done> = match parallelism {
        Parallelism::Sequential => {
            let mut s = Scratch::new();
            jobs.map(|j| work(&mut s, j)).collect()
        }
        Parallelism::Rayon => jobs
            .collect::<Vec<_>>()
            .into_par_iter()
            .map_init(Scratch::new, work)
            .collect(),
    };
    let actual: Vec<usize> = done.iter().flat_map(|d| d.0.iter().copied()).collect();
    let failures: Vec<(usize, BlendError)> = done.into_iter().flat_map(|d| d.1).collect();
    let bounds = lens.iter().flatten().copied();
    if actual.iter().copied().ne(bounds.clone()) {
        // Close the gaps of the failed points (rows only move towards the front).
        let (mut from, mut to) = (0, 0);
        for (len, bound) in actual.iter().zip(bounds) {
            if *len > 0 && from != to {
                indices.copy_within(from..from + len, to);
                value.copy_within(from..from + len, to);
                laplacian.copy_within(from..from + len, to);
                grad_indices.copy_within(3 * from..3 * (from + len), 3 * to);
                gradient.copy_within(3 * from..3 * (from + len), 3 * to);
            }
            from += bound;
            to += len;
        }
        indices.truncate(to);
        grad_indices.truncate(3 * to);
        value.truncate(to);
        laplacian.truncate(to);
        gradient.truncate(3 * to);
    }
    let mut indptr = Vec::with_capacity(m + 1);
    let mut grad_indptr = Vec::with_capacity(3 * m + 1);
    indptr.push(0);
    grad_indptr.push(0);
    let mut end = 0;
    for &len in &actual {
        for _ in 0..3 {
            grad_indptr.push(grad_indptr.last().copied().unwrap_or(0) + len);
        }
        end += len;
        indptr.push(end);
    }
    SparseEvaluation {
        value: CsMat::new((m, n), indptr.clone(), indices.clone(), value),
        gradient: CsMat::new((3 * m, n), grad_indptr, grad_indices, gradient),
        laplacian: CsMat::new((m, n), indptr, indices, laplacian),
        failures,
    }
}

/// Writes one point's rows (columns `union`, outputs `acc`) at entry `at` of `out`.
fn write_rows<T: Real>(union: &[usize], acc: &[Vec<T>; 5], out: &mut Out<'_, T>, at: usize) {
    let len = union.len();
    out.indices[at..at + len].copy_from_slice(union);
    out.value[at..at + len].copy_from_slice(&acc[0]);
    for o in 0..3 {
        let g = 3 * at + o * len;
        out.grad_indices[g..g + len].copy_from_slice(union);
        out.gradient[g..g + len].copy_from_slice(&acc[1 + o]);
    }
    out.laplacian[at..at + len].copy_from_slice(&acc[4]);
}

/// The five outputs of one point over `s.columns.union` (prepared for its key), into `s.acc`.
fn point_rows<T: Real>(frame: &PointFrame<T>, fit: &CsMat<T>, k: usize, s: &mut Scratch<T>) {
    let Scratch {
        columns,
        acc,
        entries,
    } = s;
    let w = frame.field_functionals();
    let vertices = frame.vertices();
    let lens = frame.field_basis_lens();
    for a in acc.iter_mut() {
        a.clear();
        a.resize(columns.union.len(), T::zero());
    }
    if !columns.shared {
        general_rows(&w, &vertices, &lens, fit, k, entries, acc);
        return;
    }
    let indptr = fit.indptr();
    let indptr = indptr.raw_storage();
    let data = fit.data();
    for c in 0..3 {
        let v = vertices[c].index();
        let rows = k * v..k * v + lens[c];
        // The corner's rows are consecutive in the CSR arrays, all of the same length.
        let width = columns.slots[c].len();
        let start = indptr[rows.start];
        let corner = Corner {
            block: &data[start..start + width * rows.len()],
            width,
            w: std::array::from_fn(|o| &w[c][o][1..=rows.len()]),
            at_v: columns.at_v[c],
            w_value: std::array::from_fn(|o| w[c][o][0]),
            slots: &columns.slots[c],
        };
        corner.add_to(acc);
    }
}

/// One corner's share of a point's rows.
struct Corner<'a, T> {
    /// Its rows of the fitting matrix, `width` values each.
    block: &'a [T],
    width: usize,
    /// Per output, the weights of its rows.
    w: [&'a [T]; 5],
    /// The position of the corner's own vertex among its columns and the weights of its value.
    at_v: usize,
    w_value: [T; 5],
    /// The slots of its columns in the union.
    slots: &'a [usize],
}

impl<T: Real> Corner<'_, T> {
    /// `acc[o][slot_j] += Σ_q w[o][q] · block[q · width + j]` (+ `w_value[o]` at column
    /// `at_v`, added to the corner's sum first): summed over `q` in order, the bits of five
    /// separate row combinations. Four columns at a time, so that the twenty partial sums stay
    /// in registers and each matrix entry is read once.
    fn add_to(&self, acc: &mut [Vec<T>; 5]) {
        const B: usize = 4;
        let (block, width, w) = (self.block, self.width, &self.w);
        let rows = w[0].len();
        let mut finish = |j: usize, a: [T; 5]| {
            let mut a = a;
            if j == self.at_v {
                for o in 0..5 {
                    a[o] += self.w_value[o];
                }
            }
            let slot = self.slots[j];
            for o in 0..5 {
                acc[o][slot] += a[o];
            }
        };
        let mut j0 = 0;
        while j0 + B <= width {
            let mut a = [[T::zero(); B]; 5];
            for q in 0..rows {
                let x = &block[q * width + j0..q * width + j0 + B];
                for o in 0..5 {
                    let wq = w[o][q];
                    for t in 0..B {
                        a[o][t] += wq * x[t];
                    }
                }
            }
            for t in 0..B {
                finish(j0 + t, std::array::from_fn(|o| a[o][t]));
            }
            j0 += B;
        }
        for j in j0..width {
            let mut a = [T::zero(); 5];
            for q in 0..rows {
                let x = block[q * width + j];
                for o in 0..5 {
                    a[o] += w[o][q] * x;
                }
            }
            finish(j, a);
        }
    }
}

/// The general path (rows of a vertex with different columns): collect, sort, sum, over the
/// sorted union of the columns (which `acc` spans).
fn general_rows<T: Real>(
    w: &[[[T; MAX_MONOMIALS + 1]; 5]; 3],
    vertices: &[VertexId; 3],
    lens: &[usize; 3],
    fit: &CsMat<T>,
    k: usize,
    entries: &mut Vec<(usize, [T; 5])>,
    acc: &mut [Vec<T>; 5],
) {
    entries.clear();
    for c in 0..3 {
        let v = vertices[c].index();
        entries.push((v, std::array::from_fn(|o| w[c][o][0])));
        for q in 0..lens[c] {
            if let Some(row) = fit.outer_view(k * v + q) {
                for (col, a) in row.iter() {
                    entries.push((col, std::array::from_fn(|o| w[c][o][1 + q] * *a)));
                }
            }
        }
    }
    entries.sort_by_key(|e| e.0);
    let mut i = 0;
    let mut slot = 0;
    while i < entries.len() {
        let col = entries[i].0;
        while i < entries.len() && entries[i].0 == col {
            for o in 0..5 {
                acc[o][slot] += entries[i].1[o];
            }
            i += 1;
        }
        slot += 1;
    }
}
