//! The weighted least-squares pseudo-inverse `C_i` of a stencil's design matrix.
//!
//! Rows are `a_m = (s, t, s², st, t²)` at the stencil points `u_m = (s, t)`, scaled by the
//! row weights `w_m`. Columns are scaled by the mean 1-ring radius `h`:
//! `Â = A D⁻¹`, `D = diag(h, h, h², h², h²)`, so the conditioning measures the shape of the
//! stencil and not its size (the fit is then invariant under scaling, up to round-off).
//! `C = D⁻¹ (WÂ)⁺ W`, computed
//! - by Cholesky on the 5×5 normal equations `N = ÂᵀW²Â` when `N` is positive definite and
//!   `κ(WÂ) ≤ ε^(−1/3)` (where squaring the condition number costs at most a third of the digits);
//!   `κ` is estimated as `sqrt(‖N‖_F ‖N⁻¹‖_F)`, within a factor `√5` above the 2-norm value,
//! - otherwise by an SVD of `WÂ`, treating singular values below `tol · σ_max` as zero
//!   (the minimum-norm least-squares solution for rank-deficient stencils).

use dg_core::{Real, Vector2, epsilon, lit, to_f64};
use nalgebra::{DMatrix, SVD, Vector5};

use crate::PseudoInverseMethod;

/// The outcome of one pseudo-inverse: `C` column-wise plus diagnostics.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PinvInfo {
    pub rank: usize,
    pub condition: f64,
    pub method: PseudoInverseMethod,
}

/// Scaled monomials `(ŝ, t̂, ŝ², ŝt̂, t̂²)` at `u / h`.
#[inline(always)]
fn monomials<T: Real>(u: &Vector2<T>, inv_h: T) -> Vector5<T> {
    let (s, t) = (u.x * inv_h, u.y * inv_h);
    Vector5::new(s, t, s * s, s * t, t * t)
}

/// A symmetric 5×5 matrix as plain rows (the fixed stack layout of the hot path).
type Sym5<T> = [[T; 5]; 5];

/// Frobenius norm of a 5×5 matrix.
#[inline]
fn frobenius<T: Real>(a: &Sym5<T>) -> T {
    let mut s = T::zero();
    for row in a {
        for &x in row {
            s += x * x;
        }
    }
    s.sqrt()
}

/// `sqrt(‖N‖_F ‖N⁻¹‖_F)`: an estimate of the 2-norm condition number of `WÂ` that is never
/// below it and at most `√5` times above it (cheap: `N⁻¹` is needed anyway).
fn condition_estimate<T: Real>(n: &Sym5<T>, n_inv: &Sym5<T>) -> f64 {
    to_f64((frobenius(n) * frobenius(n_inv)).sqrt())
}

/// `N⁻¹` of a symmetric positive definite 5×5 matrix by Cholesky, `N = L Lᵀ`,
/// `N⁻¹ = L⁻ᵀ L⁻¹`; `None` when a pivot is not positive (or NaN), i.e. `N` is not
/// numerically positive definite.
fn cholesky_inverse<T: Real>(n: &Sym5<T>) -> Option<Sym5<T>> {
    let mut l = [[T::zero(); 5]; 5];
    for j in 0..5 {
        let mut d = n[j][j];
        for k in 0..j {
            d -= l[j][k] * l[j][k];
        }
        if d.partial_cmp(&T::zero()) != Some(core::cmp::Ordering::Greater) {
            return None;
        }
        let ljj = d.sqrt();
        l[j][j] = ljj;
        let inv = T::one() / ljj;
        for i in j + 1..5 {
            let mut x = n[i][j];
            for k in 0..j {
                x -= l[i][k] * l[j][k];
            }
            l[i][j] = x * inv;
        }
    }
    // L⁻¹ (lower triangular), column by column.
    let mut li = [[T::zero(); 5]; 5];
    for j in 0..5 {
        li[j][j] = T::one() / l[j][j];
        for i in j + 1..5 {
            let mut x = T::zero();
            for k in j..i {
                x += l[i][k] * li[k][j];
            }
            li[i][j] = -x / l[i][i];
        }
    }
    let mut out = [[T::zero(); 5]; 5];
    for r in 0..5 {
        for c in r..5 {
            let mut x = T::zero();
            for k in c..5 {
                x += li[k][r] * li[k][c];
            }
            out[r][c] = x;
            out[c][r] = x;
        }
    }
    if out.iter().all(|row| row.iter().all(|x| x.is_finite())) {
        Some(out)
    } else {
        None
    }
}

/// Normal matrix `N = ÂᵀW²Â` of the scaled weighted design matrix.
fn normal_matrix<T: Real>(points: &[Vector2<T>], weights: &[T], inv_h: T) -> Sym5<T> {
    let mut n = [[T::zero(); 5]; 5];
    for (m, u) in points.iter().enumerate() {
        let a = monomials(u, inv_h);
        let w = if weights.is_empty() {
            T::one()
        } else {
            weights[m]
        };
        let w2 = w * w;
        // Symmetric rank-one update, upper triangle only.
        for r in 0..5 {
            let ar = a[r] * w2;
            for c in r..5 {
                n[r][c] += ar * a[c];
            }
        }
    }
    for r in 0..5 {
        for c in 0..r {
            n[r][c] = n[c][r];
        }
    }
    n
}

/// Computes the columns `c_m` (5 coefficients each) of `C` for the stencil `points` with
/// weights `weights` (empty slice = uniform) and length scale `h > 0`, writing them to `out`.
///
/// `condition_only` skips the pseudo-inverse and only returns the diagnostics (used by the
/// automatic stencil policy to decide whether to grow).
pub(crate) fn pseudo_inverse_into<T: Real>(
    points: &[Vector2<T>],
    weights: &[T],
    h: T,
    rank_tolerance: f64,
    out: &mut Vec<[T; 5]>,
) -> PinvInfo {
    out.clear();
    let k = points.len();
    let inv_h = T::one() / h;
    let weight = |m: usize| {
        if weights.is_empty() {
            T::one()
        } else {
            weights[m]
        }
    };
    let d_inv = Vector5::new(inv_h, inv_h, inv_h * inv_h, inv_h * inv_h, inv_h * inv_h);

    if k >= 5 {
        let n = normal_matrix(points, weights, inv_h);
        let limit = to_f64(epsilon::<T>()).powf(-1.0 / 3.0);
        if let Some(n_inv) = cholesky_inverse(&n) {
            let condition = condition_estimate(&n, &n_inv);
            if condition <= limit {
                // Rows of D⁻¹ N⁻¹, so that c_m = w_m² D⁻¹ N⁻¹ a_m is one 5×5 product.
                let mut s = n_inv;
                for (r, row) in s.iter_mut().enumerate() {
                    for x in row.iter_mut() {
                        *x *= d_inv[r];
                    }
                }
                out.reserve(k);
                for (m, u) in points.iter().enumerate() {
                    let a = monomials(u, inv_h);
                    let w2 = weight(m) * weight(m);
                    let mut c = [T::zero(); 5];
                    for (cr, row) in c.iter_mut().zip(&s) {
                        let mut x = T::zero();
                        for q in 0..5 {
                            x += row[q] * a[q];
                        }
                        *cr = x * w2;
                    }
                    out.push(c);
                }
                return PinvInfo {
                    rank: 5,
                    condition,
                    method: PseudoInverseMethod::NormalEquations,
                };
            }
        }
    }
    svd_pseudo_inverse_into(points, &weight, inv_h, &d_inv, rank_tolerance, out)
}

fn svd_pseudo_inverse_into<T: Real>(
    points: &[Vector2<T>],
    weight: &dyn Fn(usize) -> T,
    inv_h: T,
    d_inv: &Vector5<T>,
    rank_tolerance: f64,
    out: &mut Vec<[T; 5]>,
) -> PinvInfo {
    let k = points.len();
    let mut a = DMatrix::<T>::zeros(k, 5);
    for (m, u) in points.iter().enumerate() {
        let row = monomials(u, inv_h) * weight(m);
        for c in 0..5 {
            a[(m, c)] = row[c];
        }
    }
    let Some(svd) = SVD::try_new(a, true, true, epsilon::<T>(), 0) else {
        // The iteration did not converge: report rank 0 and the zero pseudo-inverse.
        out.extend(std::iter::repeat_n([T::zero(); 5], k));
        return PinvInfo {
            rank: 0,
            condition: f64::INFINITY,
            method: PseudoInverseMethod::Svd,
        };
    };
    let (Some(u), Some(v_t)) = (svd.u.as_ref(), svd.v_t.as_ref()) else {
        out.extend(std::iter::repeat_n([T::zero(); 5], k));
        return PinvInfo {
            rank: 0,
            condition: f64::INFINITY,
            method: PseudoInverseMethod::Svd,
        };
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
    let condition = if rank == 5 {
        to_f64(sigma_max / sigma_min)
    } else {
        f64::INFINITY
    };
    for m in 0..k {
        let mut c = Vector5::<T>::zeros();
        for (r, &s) in sv.iter().enumerate() {
            if s > tol && s > T::zero() {
                let f = u[(m, r)] / s;
                for q in 0..5 {
                    c[q] += v_t[(r, q)] * f;
                }
            }
        }
        let c = c.component_mul(d_inv) * weight(m);
        out.push([c[0], c[1], c[2], c[3], c[4]]);
    }
    PinvInfo {
        rank,
        condition,
        method: PseudoInverseMethod::Svd,
    }
}

/// The condition estimate of the scaled weighted design matrix alone (for the automatic
/// stencil policy), `∞` for fewer than 5 points or a singular normal matrix.
pub(crate) fn design_condition<T: Real>(points: &[Vector2<T>], weights: &[T], h: T) -> f64 {
    if points.len() < 5 {
        return f64::INFINITY;
    }
    let n = normal_matrix(points, weights, T::one() / h);
    match cholesky_inverse(&n) {
        Some(n_inv) => condition_estimate(&n, &n_inv),
        None => f64::INFINITY,
    }
}
