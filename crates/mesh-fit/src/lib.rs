//! # mesh-fit: patches fitted at mesh vertices, field fits and sparse operators
//!
//! Step 1 of Mancinelli & Puppo, "Nearly smooth differential operators on surface meshes"
//! (§4.1), with the conventions and the degree-4 jets of `docs/METHOD.md`: at every vertex `i`
//! a patch `x_i(s, t)` is fitted by weighted least squares over a stencil of neighbours, and
//! scalar fields given by vertex values are fitted through the same pseudo-inverse. The patches
//! are the input of the blending step (mesh-blend); on their own they give normals, curvatures
//! and differential operators at the vertices, and a sparse gradient and Laplace–Beltrami
//! operator.
//!
//! ## Presets
//! A fit is a choice of *patch*, *stencil*, *weights* and the scale `r̃`; the named presets
//! ([`FitPreset`], [`FitOptions::jet4`] …) are what the `dg` command calls `--fit NAME`:
//!
//! | name | patch (domain) | stencil | weights | fallbacks |
//! |---|---|---|---|---|
//! | **`jet4`** (default) | degree-4 height jet (tangent plane) | 3-ring | Gaussian σ = 1.5 | yes |
//! | `jet3` | degree-3 height jet (tangent plane) | 2-ring | Gaussian σ = 1.5 | yes |
//! | `quadric` | quadric (polar / log map) | 2-ring | Gaussian σ = 1 | — |
//! | `paper` | quadric (polar / log map) | 1-ring | uniform | — |
//!
//! ## The fit at vertex `i`
//! - **Scale** `r̃_i`: the mean 1-ring radius, averaged over the closed 1-ring of `i`
//!   ([`MeshFit::scale`]). Columns of the design matrix are the monomials of `u/r̃`, and the
//!   Gaussian weights are `w_j = exp(−(ρ_j / (σ r̃))²)` with `ρ_j` the domain radius of point
//!   `j`. Averaging `r̃` over the closed 1-ring (rather than the vertex's own 1-ring radius)
//!   keeps a valence-3 vertex with very short edges from getting a tiny width and too few
//!   effective rows. Everything is then invariant under scaling the mesh.
//! - **Weights** multiply the rows of the design matrix and of the right-hand side, so a
//!   squared residual carries `w_j²`.
//! - **Tangent jets** (`jet4`, `jet3`): frame `(e1, e2, n)` with `n` the area-weighted vertex
//!   normal ([`dg_mesh::TangentFrame`]); stencil points at their projections
//!   `((v_j − v_i)·e1, (v_j − v_i)·e2)` with heights `z_j = (v_j − v_i)·n`; the patch
//!   `x(s, t) = v_i + s e1 + t e2 + z(s, t) n` with `z = Σ c_ab (s/r̃)^a (t/r̃)^b`,
//!   `1 ≤ a + b ≤ D` ([`dg_core::HeightPatch`]). Stencils are `dg_mesh::RingStencils` (capped
//!   at very high valence).
//! - **Log-map quadric** (`quadric`, `paper`): the polar coordinates of `dg_mesh::polar`
//!   (1-ring, and the 2-ring placed by unfolding), vector coefficients
//!   `x(s, t) = v_i + Σ c_k q_k(s, t)` on `q = (s, t, s², st, t²)` ([`dg_core::Quadric`]).
//! - **Least squares**: Cholesky on the normal equations when well conditioned, otherwise an
//!   SVD with a relative tolerance ([`FitOptions::rank_tolerance`]); non-finite input is
//!   caught before either.
//! - **Fallbacks** of the jets of degree ≥ 3 ([`Fallback`]): a stencil of fewer than
//!   [`FitOptions::min_points`] points, or a stencil spanning too much of a curvature radius —
//!   `κ ρ > 2.5` with `κ = max(|k1|, |k2|)` of a degree-2 jet on the 2-ring and `ρ` the largest
//!   projected stencil radius — get that degree-2 jet (its coefficients padded, so the matrix
//!   layout stays uniform). **The threshold was tuned by measurement** (mean vertex errors of
//!   `jet4`, `examples/curvature_study.rs` with `MAX_KAPPA_RHO`): on `torus_jit_40x16`
//!   (`κρ` about 1.3–2.4) the quartic beats the degree-2 fallback overall (mean K error 0.157
//!   without fallbacks, 0.249 with the threshold at 1, 0.165 at 2), on `torus_jit_20x8`
//!   (`κρ` near 3) it breaks down (K 5.9 without fallbacks, 1.22 at thresholds 1–2, 1.25 at
//!   2.5, 1.30 at 3). The threshold 1 first suggested would make every vertex of the 40×16 and
//!   178 of the 80×32 torus fall back, at a loss. On such coarse meshes the log-map `quadric` is
//!   the better preset (K 0.087 / 0.29 on 40×16 / 20×8). Boundary vertices are flagged in
//!   [`FitReport::boundary`].
//! - **Diagnostics**: a [`FitReport`] per vertex (patch fitted, stencil, rows, rank,
//!   condition, method, fallback, `κρ`, boundary, cap); a vertex that cannot be fitted gets a
//!   [`FitError`] in its entry, the constant patch `v_i` and empty rows in the matrices.
//!   Nothing returns NaN silently.
//!
//! ## Fields and the global form
//! [`MeshFit::fit_field`] gives every vertex's [`dg_core::PolynomialField`]
//! `f_i + Σ_k d_k m_k` with `d = P_i (f_j − f_i)_j` (same pseudo-inverse `P_i` as the
//! geometry). [`MeshFit::fitting_matrix`] is the `k·n × n` CSR matrix `M` of those
//! coefficients (`k` = 5 for the quadric, 14 for `jet4`); [`MeshFit::gradient_matrix`]
//! (`3n × n`) and [`MeshFit::laplacian_matrix`] (`n × n`, not symmetric) combine its rows with
//! the closed-form operators of dg-core at each vertex, as [`SparseOperator`]s with a typed
//! [`apply`](SparseOperator::apply). **Memory**: the fit stores patches and stencils only; the
//! pseudo-inverses are recomputed when a field or a matrix is asked for. [`solve`] (feature
//! `solve`, on by default) is the only place where faer appears: sparse LU solves, including a
//! Poisson problem on a closed surface. `sprs` is re-exported.
//!
//! Whole-mesh work runs in parallel with rayon ([`FitOptions::parallelism`]) and is
//! bit-identical to the sequential path.
//!
//! ## Example
//! ```
//! use dg_mesh::{generators, VertexId};
//! use mesh_fit::{fit_mesh_with, FitOptions, FitPreset};
//!
//! // A jittered torus (R = 1, r = 0.4): curvatures at the vertices with the default jet4.
//! let mesh = generators::torus_with::<f64>(1.0, 0.4, 80, 32, &generators::Jitter::new(0.3, 1))?;
//! let fit = fit_mesh_with(&mesh, &FitPreset::Jet4.options())?;
//! assert_eq!(fit.summary().n_failed, 0);
//! let curvature = fit.vertex_geometry(VertexId(0))?.curvature();
//! assert!((curvature.principal.k1 - 2.5).abs() < 1e-2); // k1 = 1/r at the outer equator
//!
//! // The sparse Laplacian: rows sum to zero.
//! let lap = fit.laplacian_matrix();
//! let ones = vec![1.0; mesh.n_vertices()];
//! assert!(lap.apply(&ones)?.iter().all(|x| x.abs() < 1e-8));
//! // The paper's fit on the same mesh, for comparison.
//! let paper = fit_mesh_with(&mesh, &FitOptions::paper())?;
//! assert_eq!(paper.n_coefficients(), 5);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## Contents
//! - [`fit_mesh`], [`fit_mesh_with`], [`fit_mesh_with_polar`] → [`MeshFit`]: patches, reports,
//!   stencils, scales, field fits, matrices, vertex operators ([`VertexCurvatures`]),
//!   [`MeshFit::vertex_fit`] → [`VertexFit`].
//! - [`FitOptions`], [`FitPreset`], [`PatchKind`], [`StencilPolicy`], [`RowWeighting`];
//!   [`FitReport`], [`FitSummary`], [`Fallback`], [`FitError`].
//! - [`sparse_mul_vec`], [`SparseOperator`]; [`solve`]: [`solve_sparse`], [`solve_poisson`],
//!   [`to_faer`].
#![deny(missing_docs)]

mod error;
mod lsq;
mod matrix;
mod mesh_fit;
mod operators;
mod options;
mod report;
#[cfg(feature = "solve")]
pub mod solve;
mod vertex;

pub use error::FitError;
pub use matrix::{SparseOperator, sparse_mul_vec};
pub use mesh_fit::{
    FitSummary, MeshFit, VertexFit, VertexReport, fit_mesh, fit_mesh_with, fit_mesh_with_polar,
};
pub use operators::VertexCurvatures;
pub use options::{FitOptions, FitPreset, PatchKind, RowWeighting, StencilPolicy};
pub use report::{Fallback, FitReport, PseudoInverseMethod, StencilKind};
#[cfg(feature = "solve")]
pub use solve::{solve_poisson, solve_sparse, to_faer};
pub use sprs;

/// The examples of the crate's README, compiled and run as doctests.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctest;
