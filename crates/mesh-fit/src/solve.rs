//! The sprs → faer hand-off: sparse LU solves with the (non-symmetric) fitted operators.
//!
//! This is the only module that touches faer. Matrices are converted to faer's compressed
//! column format in `f64` (the solve precision for every scalar type), factorised with faer's
//! sparse LU with partial pivoting (the fitted Laplacian is not symmetric, so Cholesky or CG do
//! not apply), and the solution converted back to `T`.

use dg_core::{Real, lit, to_f64};
use faer::Mat;
use faer::prelude::Solve;
use faer::sparse::{SparseColMat, Triplet};
use sprs::CsMat;

use crate::FitError;

/// Converts an sprs matrix (CSR or CSC) to a faer compressed-column matrix in `f64`.
///
/// # Errors
/// [`FitError::Solve`] if faer refuses the structure (index overflow).
pub fn to_faer<T: Real>(a: &CsMat<T>) -> Result<SparseColMat<usize, f64>, FitError> {
    let triplets: Vec<Triplet<usize, usize, f64>> = a
        .iter()
        .map(|(v, (r, c))| Triplet::new(r, c, to_f64(*v)))
        .collect();
    SparseColMat::try_new_from_triplets(a.rows(), a.cols(), &triplets).map_err(|e| {
        FitError::Solve {
            reason: format!("{e:?}"),
        }
    })
}

fn lu_solve(a: &SparseColMat<usize, f64>, rhs: &[f64]) -> Result<Vec<f64>, FitError> {
    let lu = a.sp_lu().map_err(|e| FitError::Solve {
        reason: format!("{e:?}"),
    })?;
    let mut b = Mat::<f64>::zeros(rhs.len(), 1);
    for (i, &x) in rhs.iter().enumerate() {
        b[(i, 0)] = x;
    }
    let x = lu.solve(&b);
    let out: Vec<f64> = (0..rhs.len()).map(|i| x[(i, 0)]).collect();
    if out.iter().all(|v| v.is_finite()) {
        Ok(out)
    } else {
        Err(FitError::NonFiniteSolution)
    }
}

/// Solves `A x = b` for a square sparse matrix with faer's sparse LU (in `f64`).
///
/// # Errors
/// [`FitError::Solve`] if the factorisation fails, [`FitError::NonFiniteSolution`] if the
/// matrix is numerically singular.
///
/// [`FitError::LengthMismatch`] if `A` is not square or `b.len()` differs from its size.
pub fn solve_sparse<T: Real>(a: &CsMat<T>, b: &[T]) -> Result<Vec<T>, FitError> {
    if a.rows() != a.cols() {
        return Err(FitError::LengthMismatch {
            what: "matrix columns (a square matrix)",
            expected: a.rows(),
            found: a.cols(),
        });
    }
    if b.len() != a.rows() {
        return Err(FitError::LengthMismatch {
            what: "right-hand side",
            expected: a.rows(),
            found: b.len(),
        });
    }
    let fa = to_faer(a)?;
    let rhs: Vec<f64> = b.iter().map(|&x| to_f64(x)).collect();
    Ok(lu_solve(&fa, &rhs)?.into_iter().map(lit).collect())
}

/// Solves the Poisson problem `L u = b` on a closed surface, with the normalisation
/// `Σ_i a_i u_i = 0`.
///
/// On a closed surface `L` (here the fitted Laplacian, rows summing to zero) has the constants
/// in its kernel, so `L u = b` alone is singular and solvable only for compatible `b`. The
/// bordered system
///
/// ```text
/// [ L   1 ] [ u ]   [ b ]
/// [ aᵀ  0 ] [ λ ] = [ 0 ]
/// ```
///
/// is non-singular (the kernel of `L` is spanned by `1`, `aᵀ1 ≠ 0`, and `1 ∉ range L`); it
/// pins the free constant through `aᵀ u = 0` and absorbs the incompatible part of `b` in the
/// scalar `λ` (returned, ≈ 0 for compatible data such as `b = Δf` of a smooth `f`). `a` is any
/// positive weight vector, typically vertex areas or ones.
///
/// # Errors
/// As [`solve_sparse`]; [`FitError::LengthMismatch`] if the lengths of `b` and `a` differ from
/// the size of `L`.
///
/// # Example
/// ```
/// use dg_mesh::generators;
/// use mesh_fit::{fit_mesh, solve_poisson};
/// let mesh = generators::icosphere::<f64>(3, 1.0)?;
/// let lap = fit_mesh(&mesh)?.laplacian_matrix().matrix;
/// // Δz = −2z on the unit sphere: solve Δu = −2z and get u ≈ z back.
/// let z: Vec<f64> = mesh.positions().iter().map(|p| p.z).collect();
/// let b: Vec<f64> = z.iter().map(|z| -2.0 * z).collect();
/// let (u, lambda) = solve_poisson(&lap, &b, &vec![1.0; z.len()])?;
/// assert!(lambda.abs() < 1e-2);
/// for (u, z) in u.iter().zip(&z) {
///     assert!((u - z).abs() < 1e-2);
/// }
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn solve_poisson<T: Real>(
    laplacian: &CsMat<T>,
    b: &[T],
    a: &[T],
) -> Result<(Vec<T>, T), FitError> {
    let n = laplacian.rows();
    for (what, found) in [
        ("Laplacian columns", laplacian.cols()),
        ("right-hand side", b.len()),
        ("weights", a.len()),
    ] {
        if found != n {
            return Err(FitError::LengthMismatch {
                what,
                expected: n,
                found,
            });
        }
    }
    let mut triplets: Vec<Triplet<usize, usize, f64>> = laplacian
        .iter()
        .map(|(v, (r, c))| Triplet::new(r, c, to_f64(*v)))
        .collect();
    for i in 0..n {
        triplets.push(Triplet::new(i, n, 1.0));
        triplets.push(Triplet::new(n, i, to_f64(a[i])));
    }
    let fa = SparseColMat::try_new_from_triplets(n + 1, n + 1, &triplets).map_err(|e| {
        FitError::Solve {
            reason: format!("{e:?}"),
        }
    })?;
    let mut rhs: Vec<f64> = b.iter().map(|&x| to_f64(x)).collect();
    rhs.push(0.0);
    let x = lu_solve(&fa, &rhs)?;
    let lambda = lit(x[n]);
    Ok((x[..n].iter().map(|&v| lit(v)).collect(), lambda))
}
