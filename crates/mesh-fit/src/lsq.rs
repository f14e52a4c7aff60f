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
}

/// `N⁻¹` of a symmetric positive definite `k × k` matrix by Cholesky; `None` when a pivot is not
/// positive (or NaN).
fn cholesky_inverse<T: Real>(n: &Square<T>, k: usize) -> Option<Square<T>> {
    let mut l = [[T::zero(); MAX_MONOMIALS]; MAX_MONOMIALS];
    for j in 0..k {
        let mut d = n[j][j];
        for q in 0..j {
            d -= l[j][q] * l[j][q];
        }
        if d.partial_cmp(&T::zero()) != Some(core::cmp::Ordering::Greater) {
            return None;
        }
        let ljj = d.sqrt();
        l[j][j] = ljj;
        let inv = T::one() / ljj;
        for i in j + 1..k {
            let mut x = n[i][j];
            for q in 0..j {
                x -= l[i][q] * l[j][q];
            }
            l[i][j] = x * inv;
        }
    }
    let mut li = [[T::zero(); MAX_MONOMIALS]; MAX_MONOMIALS];
    for j in 0..k {
        li[j][j] = T::one() / l[j][j];
        for i in j + 1..k {
            let mut x = T::zero();
            for q in j..i {
                x += l[i][q] * li[q][j];
            }
            li[i][j] = -x / l[i][i];
        }
    }
    let mut out = [[T::zero(); MAX_MONOMIALS]; MAX_MONOMIALS];
    for r in 0..k {
        for c in r..k {
            let mut x = T::zero();
            for q in c..k {
                x += li[q][r] * li[q][c];
            }
            out[r][c] = x;
            out[c][r] = x;
        }
    }
    out[..k]
        .iter()
        .all(|row| row[..k].iter().all(|x| x.is_finite()))
        .then_some(out)
}

fn frobenius<T: Real>(a: &Square<T>, k: usize) -> T {
    let mut s = T::zero();
    for row in &a[..k] {
        for &x in &row[..k] {
            s += x * x;
        }
    }
    s.sqrt()
}

impl<T: Real> Lsq<T> {
    pub(crate) fn new() -> Self {
        Self {
            rows: Vec::new(),
            weights: Vec::new(),
            pinv: Vec::new(),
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
        self.rows.iter().chain(&self.weights).all(|x| x.is_finite())
    }

    fn normal_matrix(&self, k: usize) -> Square<T> {
        let mut n = [[T::zero(); MAX_MONOMIALS]; MAX_MONOMIALS];
        for (j, a) in self.rows.chunks_exact(k).enumerate() {
            let w = self.weight(j);
            let w2 = w * w;
            for r in 0..k {
                let ar = a[r] * w2;
                for c in r..k {
                    n[r][c] += ar * a[c];
                }
            }
        }
        for r in 0..k {
            for c in 0..r {
                n[r][c] = n[c][r];
            }
        }
        n
    }

    /// The condition estimate of the weighted design matrix alone (`∞` when singular or with
    /// fewer rows than unknowns).
    pub(crate) fn condition(&self, k: usize) -> f64 {
        if self.rows.len() < k * k {
            return f64::INFINITY;
        }
        let n = self.normal_matrix(k);
        match cholesky_inverse(&n, k) {
            Some(ni) => to_f64((frobenius(&n, k) * frobenius(&ni, k)).sqrt()),
            None => f64::INFINITY,
        }
    }

    /// `N⁻¹` and the condition estimate when the normal equations are positive definite and
    /// `κ ≤ ε^(−1/3)` (module docs), `None` otherwise.
    fn well_conditioned_inverse(&self, k: usize) -> Option<(Square<T>, f64)> {
        let n = self.normal_matrix(k);
        let ni = cholesky_inverse(&n, k)?;
        let condition = to_f64((frobenius(&n, k) * frobenius(&ni, k)).sqrt());
        (condition <= to_f64(epsilon::<T>()).powf(-1.0 / 3.0)).then_some((ni, condition))
    }

    /// Computes the pseudo-inverse of the `k`-column design in `rows` (with `weights`) into
    /// `pinv` (`k` values per row). The caller checked [`is_finite`](Self::is_finite).
    pub(crate) fn solve(&mut self, k: usize, rank_tolerance: f64) -> LsqInfo {
        let m = self.rows.len() / k;
        self.pinv.clear();
        if m >= k
            && let Some((ni, condition)) = self.well_conditioned_inverse(k)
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
        if m >= k
            && let Some((ni, condition)) = self.well_conditioned_inverse(k)
        {
            let mut b = [[T::zero(); 3]; MAX_MONOMIALS];
            for j in 0..m {
                let a = &self.rows[j * k..(j + 1) * k];
                let w = self.weight(j);
                let w2 = w * w;
                for (q, bq) in b.iter_mut().enumerate().take(k) {
                    let aq = a[q] * w2;
                    for c in 0..r {
                        bq[c] += aq * y[j * r + c];
                    }
                }
            }
            for (q, row) in ni.iter().enumerate().take(k) {
                for c in 0..r {
                    let mut x = T::zero();
                    for p in 0..k {
                        x += row[p] * b[p][c];
                    }
                    out[q * r + c] = x;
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
