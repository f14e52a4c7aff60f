//! The weighted least-squares pseudo-inverse of a stencil's design matrix.
//!
//! Rows are the scaled monomials `a_j = m(u_j / r̃)` of the stencil points (`k ≤ 14` of them),
//! multiplied by the row weights `w_j`. The pseudo-inverse columns are `p_j = w_j (WA)⁺ e_j`,
//! so that the coefficients of the data `y` are `Σ_j p_j y_j`. They are computed
//! - by Cholesky on the `k × k` normal equations `N = AᵀW²A` when `N` is positive definite and
//!   `κ(WA) ≤ ε^(−1/3)` (where squaring the condition number costs at most a third of the
//!   digits): `p_j = w_j² N⁻¹ a_j`; `κ` is estimated as `sqrt(‖N‖_F ‖N⁻¹‖_F)`, within a factor
//!   `√k` above the 2-norm value;
//! - otherwise by an SVD of `WA` (bounded iterations), treating singular values below
//!   `tol · σ_max` as zero (the minimum-norm solution for rank-deficient stencils).
//!
//! Every entry is checked to be finite before any decomposition.

use dg_core::{MAX_MONOMIALS, Real, epsilon, lit, to_f64};
use nalgebra::{DMatrix, SVD};

use crate::PseudoInverseMethod;

type Square<T> = [[T; MAX_MONOMIALS]; MAX_MONOMIALS];

/// The padded row width of the design copy in [`Lsq::normal_matrix`] (a multiple of its block
/// size, at least [`MAX_MONOMIALS`]).
const NORMAL_WIDTH: usize = 16;

/// Diagnostics of one pseudo-inverse.
#[derive(Debug, Clone, Copy)]
pub(crate) struct LsqInfo {
    pub rank: usize,
    pub condition: f64,
    pub method: PseudoInverseMethod,
}

/// Reusable buffers of the least-squares solve.
#[derive(Debug, Clone, Default)]
pub(crate) struct Lsq<T> {
    /// Row-major design values, `k` per row (unweighted).
    pub rows: Vec<T>,
    /// Row weights (empty: uniform).
    pub weights: Vec<T>,
    /// Output: `k` pseudo-inverse values per row.
    pub pinv: Vec<T>,
    /// Scratch of the normal matrix (the weighted design values).
    scratch: Vec<T>,
}

/// `N⁻¹` of a symmetric positive definite `k × k` matrix by Cholesky, into `out`; `false` when
/// a pivot is not positive (or NaN) or the inverse is not finite.
///
/// The work is done at a fixed size `K ≥ k` (the basis lengths 2, 5, 9, 14; other `k` are
/// padded with the identity, which leaves the `k × k` block alone), so that the loops have
/// known bounds.
fn cholesky_inverse<T: Real>(n: &Square<T>, k: usize, out: &mut Square<T>) -> bool {
    match k {
        0..=2 => cholesky_inverse_fixed::<T, 2>(n, k, out),
        3..=5 => cholesky_inverse_fixed::<T, 5>(n, k, out),
        6..=9 => cholesky_inverse_fixed::<T, 9>(n, k, out),
        _ => cholesky_inverse_fixed::<T, MAX_MONOMIALS>(n, k.min(MAX_MONOMIALS), out),
    }
}

/// [`cholesky_inverse`] at size `K`.
///
/// `N = L Lᵀ`, `N⁻¹ = L⁻ᵀ L⁻¹`. Every sum runs over its index in increasing order, one term at
/// a time; the loops are arranged so that the sums in flight are independent of each other
/// (column-oriented updates), which keeps them from waiting on one another's additions.
fn cholesky_inverse_fixed<T: Real, const K: usize>(
    n: &Square<T>,
    k: usize,
    out: &mut Square<T>,
) -> bool {
    // Pending sums `n[i][j] − Σ_{q<j} L_iq L_jq` of the not yet computed column `j`, updated
    // column by column: `acc[j][i]` for `i ≥ j` (`n` is symmetric: its row j is its column j).
    let mut acc = [[T::zero(); K]; K];
    for (j, row) in acc.iter_mut().enumerate() {
        if j < k {
            row[..k].copy_from_slice(&n[j][..k]);
        } else {
            row[j] = T::one();
        }
    }
    // `l[q][i]`: L column-major (column q holds rows i ≥ q; the rest stays zero).
    let mut l = [[T::zero(); K]; K];
    for j in 0..K {
        let d = acc[j][j];
        if d.partial_cmp(&T::zero()) != Some(core::cmp::Ordering::Greater) {
            return false;
        }
        let ljj = d.sqrt();
        let inv = T::one() / ljj;
        let col = &mut l[j];
        col[j] = ljj;
        for (c, x) in col.iter_mut().zip(&acc[j]).skip(j + 1) {
            *c = *x * inv;
        }
        let col = &l[j];
        // Subtract the new column's products from every later column's pending sums.
        for c in j + 1..K {
            let lc = col[c];
            for (t, x) in acc[c][c..].iter_mut().zip(&col[c..]) {
                *t -= *x * lc;
            }
        }
    }
    // `li[i][j]` = (L⁻¹)_ij for i ≥ j (row-major), by forward substitution,
    // `(L⁻¹)_ij = −(Σ_{q=j}^{i−1} L_iq (L⁻¹)_qj) / L_ii`, all columns `j` together so that
    // their divisions do not wait on each other: `x[j][i]` holds the pending sums.
    let mut li = [[T::zero(); K]; K];
    let mut x = [[T::zero(); K]; K];
    for q in 0..K {
        let lq = &l[q];
        let d = lq[q];
        for j in 0..q + 1 {
            let y = if j == q { T::one() / d } else { -x[j][q] / d };
            li[q][j] = y;
            for (p, a) in x[j][q + 1..].iter_mut().zip(&lq[q + 1..]) {
                *p += *a * y;
            }
        }
    }
    // `N⁻¹_rc = Σ_{q=c}^{K−1} (L⁻¹)_qr (L⁻¹)_qc` for r ≤ c, q outermost.
    let mut inv = [[T::zero(); K]; K];
    for (q, v) in li.iter().enumerate() {
        for c in 0..q + 1 {
            let y = v[c];
            for (o, a) in inv[c][..c + 1].iter_mut().zip(&v[..c + 1]) {
                *o += *a * y;
            }
        }
    }
    for c in 0..k {
        for r in 0..c {
            out[r][c] = inv[c][r];
        }
        out[c][..c + 1].copy_from_slice(&inv[c][..c + 1]);
    }
    out[..k].iter().all(|row| all_finite(&row[..k]))
}

/// `(‖a‖_F, ‖b‖_F)` of the leading `k × k` blocks, each sum in row-major order; the two sums
/// are formed side by side so that neither waits on its own additions alone.
fn frobenius_pair<T: Real>(a: &Square<T>, b: &Square<T>, k: usize) -> (T, T) {
    let (mut s, mut t) = (T::zero(), T::zero());
    for (ra, rb) in a[..k].iter().zip(&b[..k]) {
        for (&x, &y) in ra[..k].iter().zip(&rb[..k]) {
            s += x * x;
            t += y * y;
        }
    }
    (s.sqrt(), t.sqrt())
}

/// Whether every value is finite. `0 · x` is `±0` for a finite `x` and NaN for an infinite or
/// NaN one, and a sum holding a NaN stays NaN: the lanes' sums are all zero exactly when every
/// value is finite. There is no early exit, so the loop runs in vector lanes.
pub(crate) fn all_finite<T: Real>(xs: &[T]) -> bool {
    const L: usize = 8;
    let mut acc = [T::zero(); L];
    let mut chunks = xs.chunks_exact(L);
    for c in &mut chunks {
        for (a, &x) in acc.iter_mut().zip(c) {
            *a += x * T::zero();
        }
    }
    for &x in chunks.remainder() {
        acc[0] += x * T::zero();
    }
    acc.iter().all(|a| *a == T::zero())
}

/// One `R × C` block of the normal matrix at `(r0, c0)`: `N_rc = Σ_j (a_jr w_j²) a_jc` over
/// the padded rows (16 design values, then 16 weighted ones) in row order, the `R·C` sums in
/// registers. Entries outside the leading `k × k` are not stored.
#[inline(always)]
fn normal_block<T: Real, const R: usize, const C: usize>(
    rows: &[T],
    r0: usize,
    c0: usize,
    k: usize,
    n: &mut Square<T>,
) {
    const W: usize = NORMAL_WIDTH;
    let zero_r = [T::zero(); R];
    let zero_c = [T::zero(); C];
    let mut acc = [[T::zero(); C]; R];
    for row in rows.chunks_exact(2 * W) {
        let a: &[T; C] = row[c0..c0 + C].try_into().unwrap_or(&zero_c);
        let ar: &[T; R] = row[W + r0..W + r0 + R].try_into().unwrap_or(&zero_r);
        for u in 0..R {
            for t in 0..C {
                acc[u][t] += ar[u] * a[t];
            }
        }
    }
    for u in 0..R.min(k - r0) {
        for t in 0..C.min(k - c0) {
            n[r0 + u][c0 + t] = acc[u][t];
        }
    }
}

impl<T: Real> Lsq<T> {
    pub(crate) fn new() -> Self {
        Self {
            rows: Vec::new(),
            weights: Vec::new(),
            pinv: Vec::new(),
            scratch: Vec::new(),
        }
    }

    fn weight(&self, j: usize) -> T {
        if self.weights.is_empty() {
            T::one()
        } else {
            self.weights[j]
        }
    }

    /// Whether every design value and weight is finite.
    pub(crate) fn is_finite(&self) -> bool {
        all_finite(&self.rows) && all_finite(&self.weights)
    }

    /// `N = AᵀW²A`: `N_rc = Σ_j (a_jr w_j²) a_jc`, summed over the rows `j` in order, one
    /// term at a time. The upper triangle is computed in 4 × 4 blocks whose sixteen sums stay
    /// in registers over all the rows (the design is copied once, padded to 16 columns).
    fn normal_matrix(&mut self, k: usize) -> Square<T> {
        const B: usize = 4;
        const W: usize = NORMAL_WIDTH;
        let m = self.rows.len() / k;
        // Per row: 16 design values, then 16 values `a_jr w_j²`, as the sums use them.
        // The buffer only grows, and its padding is never cleared: a padded column only
        // feeds sums that are not stored.
        let mut padded = std::mem::take(&mut self.scratch);
        if padded.len() < 2 * W * m {
            padded.resize(2 * W * m, T::zero());
        }
        for (j, (a, out)) in self
            .rows
            .chunks_exact(k)
            .zip(padded.chunks_exact_mut(2 * W))
            .enumerate()
        {
            let w = self.weight(j);
            let w2 = w * w;
            let (plain, weighted) = out.split_at_mut(W);
            plain[..k].copy_from_slice(a);
            for (x, &y) in weighted.iter_mut().zip(a) {
                *x = y * w2;
            }
        }
        let mut n = [[T::zero(); MAX_MONOMIALS]; MAX_MONOMIALS];
        // Blocks of 4 rows and columns; a last block of one or two is 2 wide, so that at most
        // one padded row or column is summed (the copy is 16 wide: every block stays inside).
        let rows = &padded[..2 * W * m];
        for r0 in (0..k).step_by(B) {
            for c0 in (r0..k).step_by(B) {
                match (k - r0 > 2, k - c0 > 2) {
                    (true, true) => normal_block::<T, B, B>(rows, r0, c0, k, &mut n),
                    (true, false) => normal_block::<T, B, 2>(rows, r0, c0, k, &mut n),
                    (false, true) => normal_block::<T, 2, B>(rows, r0, c0, k, &mut n),
                    (false, false) => normal_block::<T, 2, 2>(rows, r0, c0, k, &mut n),
                }
            }
        }
        self.scratch = padded;
        for r in 0..k {
            for c in 0..r {
                n[r][c] = n[c][r];
            }
        }
        n
    }

    /// The condition estimate of the weighted design matrix alone (`∞` when singular or with
    /// fewer rows than unknowns).
    pub(crate) fn condition(&mut self, k: usize) -> f64 {
        if self.rows.len() < k * k {
            return f64::INFINITY;
        }
        let n = self.normal_matrix(k);
        let mut ni = [[T::zero(); MAX_MONOMIALS]; MAX_MONOMIALS];
        if cholesky_inverse(&n, k, &mut ni) {
            let (fa, fb) = frobenius_pair(&n, &ni, k);
            to_f64((fa * fb).sqrt())
        } else {
            f64::INFINITY
        }
    }

    /// `N⁻¹` (into `ni`) and the condition estimate when the normal equations are positive
    /// definite and `κ ≤ ε^(−1/3)` (module docs), `None` otherwise.
    fn well_conditioned_inverse(&mut self, k: usize, ni: &mut Square<T>) -> Option<f64> {
        let n = self.normal_matrix(k);
        if !cholesky_inverse(&n, k, ni) {
            return None;
        }
        let (fa, fb) = frobenius_pair(&n, ni, k);
        let condition = to_f64((fa * fb).sqrt());
        (condition <= to_f64(epsilon::<T>()).powf(-1.0 / 3.0)).then_some(condition)
    }

    /// Computes the pseudo-inverse of the `k`-column design in `rows` (with `weights`) into
    /// `pinv` (`k` values per row). The caller checked [`is_finite`](Self::is_finite).
    pub(crate) fn solve(&mut self, k: usize, rank_tolerance: f64) -> LsqInfo {
        let m = self.rows.len() / k;
        self.pinv.clear();
        let mut ni = [[T::zero(); MAX_MONOMIALS]; MAX_MONOMIALS];
        if m >= k
            && let Some(condition) = self.well_conditioned_inverse(k, &mut ni)
        {
            self.pinv.reserve(m * k);
            for j in 0..m {
                let a = &self.rows[j * k..(j + 1) * k];
                let w = self.weight(j);
                let w2 = w * w;
                for row in &ni[..k] {
                    let mut x = T::zero();
                    for q in 0..k {
                        x += row[q] * a[q];
                    }
                    self.pinv.push(x * w2);
                }
            }
            return LsqInfo {
                rank: k,
                condition,
                method: PseudoInverseMethod::NormalEquations,
            };
        }
        self.svd(k, m, rank_tolerance)
    }

    /// The least-squares coefficients of `r` right-hand sides `y` (row-major, `r` per row)
    /// without forming the pseudo-inverse when the normal equations are used:
    /// `c = N⁻¹ Σ_j w_j² a_j y_jᵀ` (`k × r`, row-major, into `out`). Falls back to the
    /// pseudo-inverse (SVD) like [`solve`](Self::solve). The caller checked finiteness.
    pub(crate) fn solve_rhs(
        &mut self,
        k: usize,
        y: &[T],
        r: usize,
        rank_tolerance: f64,
        out: &mut [T],
    ) -> LsqInfo {
        let m = self.rows.len() / k;
        out[..k * r].iter_mut().for_each(|x| *x = T::zero());
        let mut ni = [[T::zero(); MAX_MONOMIALS]; MAX_MONOMIALS];
        if m >= k
            && let Some(condition) = self.well_conditioned_inverse(k, &mut ni)
        {
            // `b = Σ_j (a_j w_j²) y_jᵀ` (the weighted design values of `normal_matrix`,
            // left in the scratch), then `c = N⁻¹ b` with the rows of the symmetric `N⁻¹`:
            // both sums in order, the sums of different entries side by side.
            let mut b = [[T::zero(); MAX_MONOMIALS]; 3];
            let rows = self.scratch.chunks_exact(2 * NORMAL_WIDTH).take(m);
            for (j, row) in rows.enumerate() {
                let wa = &row[NORMAL_WIDTH..NORMAL_WIDTH + k];
                for (c, bc) in b.iter_mut().enumerate().take(r) {
                    let yc = y[j * r + c];
                    for (x, &a) in bc.iter_mut().zip(wa) {
                        *x += a * yc;
                    }
                }
            }
            for (c, bc) in b.iter().enumerate().take(r) {
                let mut x = [T::zero(); MAX_MONOMIALS];
                for (p, row) in ni.iter().enumerate().take(k) {
                    let bp = bc[p];
                    for (xq, &n) in x.iter_mut().zip(&row[..k]) {
                        *xq += n * bp;
                    }
                }
                for q in 0..k {
                    out[q * r + c] = x[q];
                }
            }
            return LsqInfo {
                rank: k,
                condition,
                method: PseudoInverseMethod::NormalEquations,
            };
        }
        let info = self.svd(k, m, rank_tolerance);
        for j in 0..m {
            for q in 0..k {
                let p = self.pinv[j * k + q];
                for c in 0..r {
                    out[q * r + c] += p * y[j * r + c];
                }
            }
        }
        info
    }

    fn svd(&mut self, k: usize, m: usize, rank_tolerance: f64) -> LsqInfo {
        let failed = |this: &mut Self| {
            this.pinv.clear();
            this.pinv.resize(m * k, T::zero());
            LsqInfo {
                rank: 0,
                condition: f64::INFINITY,
                method: PseudoInverseMethod::Svd,
            }
        };
        if m == 0 {
            return failed(self);
        }
        let mut a = DMatrix::<T>::zeros(m, k);
        for j in 0..m {
            let w = self.weight(j);
            for c in 0..k {
                a[(j, c)] = self.rows[j * k + c] * w;
            }
        }
        // Bounded iterations: the input is finite, so this converges; the bound guards
        // against a stall instead of hanging.
        let Some(svd) = SVD::try_new(a, true, true, epsilon::<T>(), 1000) else {
            return failed(self);
        };
        let (Some(u), Some(v_t)) = (svd.u.as_ref(), svd.v_t.as_ref()) else {
            return failed(self);
        };
        let sv = &svd.singular_values;
        let sigma_max = sv.iter().fold(T::zero(), |acc, &s| acc.max(s));
        let tol_rel = rank_tolerance.max(32.0 * to_f64(epsilon::<T>()));
        let tol = sigma_max * lit::<T>(tol_rel);
        let mut rank = 0;
        let mut sigma_min = sigma_max;
        for &s in sv.iter() {
            if s > tol && s > T::zero() {
                rank += 1;
                sigma_min = sigma_min.min(s);
            }
        }
        let condition = if rank == k {
            to_f64(sigma_max / sigma_min)
        } else {
            f64::INFINITY
        };
        self.pinv.clear();
        self.pinv.resize(m * k, T::zero());
        for j in 0..m {
            let w = self.weight(j);
            for (r, &s) in sv.iter().enumerate() {
                if s > tol && s > T::zero() {
                    let f = u[(j, r)] / s * w;
                    for q in 0..k {
                        self.pinv[j * k + q] += v_t[(r, q)] * f;
                    }
                }
            }
        }
        LsqInfo {
            rank,
            condition,
            method: PseudoInverseMethod::Svd,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::all_finite;

    fn check<T: dg_core::Real>() {
        let big = dg_core::lit::<T>(1e30);
        for len in [0usize, 1, 7, 8, 9, 17, 40] {
            let mut xs: Vec<T> = (0..len)
                .map(|i| dg_core::lit::<T>(i as f64 - 3.5) * big)
                .collect();
            assert!(all_finite(&xs));
            for bad in [
                T::one() / T::zero(),
                -(T::one() / T::zero()),
                T::zero() / T::zero(),
            ] {
                for at in 0..len {
                    let keep = xs[at];
                    xs[at] = bad;
                    assert!(!all_finite(&xs), "len {len}, bad value at {at}");
                    xs[at] = keep;
                }
            }
        }
    }

    #[test]
    fn finiteness_of_every_position_f64() {
        check::<f64>();
    }

    #[test]
    fn finiteness_of_every_position_f32() {
        check::<f32>();
    }
}
