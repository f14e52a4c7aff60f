//! # mesh-fit: quadric fitting at mesh vertices
//!
//! Step 1 of Mancinelli & Puppo, "Nearly smooth differential operators on surface meshes"
//! (§4.1), with the conventions of the workspace's METHOD.md: at every vertex `i` a quadratic
//! patch `x_i(s, t)` is fitted by least squares in the vertex's polar (discrete log-map) domain,
//! and scalar or vector fields given by vertex values are fitted through the same
//! pseudo-inverse. The quadrics are the input of the blending step (mesh-blend); on their own
//! they give normals, curvatures and differential operators at the vertices, and a sparse
//! gradient and Laplace–Beltrami operator.
//!
//! ## The fit
//! - **Domain**: the polar coordinates of `dg_mesh::polar` (the contract shared with
//!   mesh-blend): the 1-ring at `u_m = r_m (cos θ_m, sin θ_m)` with the angles rescaled by
//!   `σ = 2π/Θ` inside; the 2-ring placed by unfolding across the mapped 1-ring edges. Boundary
//!   vertices use `σ = 1` (no rescaling: the star is an exact isometry on flat and developable
//!   meshes) and a one-sided stencil; the fit then extrapolates beyond the boundary, which is
//!   reported in [`FitReport::boundary`].
//! - **Design matrix** on the basis `(s, t, s², st, t²)`, one row per stencil point, rows weighted
//!   ([`RowWeighting`]) and columns scaled by the mean 1-ring radius `r̄`, so conditioning
//!   measures the stencil's shape and the fit is invariant under scaling.
//! - **Pseudo-inverse `C_i`**: Cholesky on the 5×5 normal equations when they are well
//!   conditioned, otherwise an SVD with a relative tolerance ([`FitOptions::rank_tolerance`])
//!   giving the minimum-norm solution ([`PseudoInverseMethod`]).
//! - **Geometry quadric**: constant coefficient `v_i` (it interpolates the vertex), the other
//!   five `C_i (x_m − v_i)_m`. A field: `f_i` and `C_i (f_m − f_i)_m`.
//! - **Diagnostics**: a [`FitReport`] per vertex (stencil kind and size, rank, condition
//!   number, method, fallback); a vertex that cannot be fitted (isolated, collapsed star,
//!   overflow) gets a [`FitError`] in its report entry, the constant quadric `v_i` and zero rows
//!   in the matrices. Nothing returns NaN silently.
//!
//! ## Stencils and the default, from measurements
//! [`StencilPolicy::OneRing`] is the paper's stencil; [`StencilPolicy::Auto`] grows it to the
//! 2-ring where it has fewer than 5 points or is ill-conditioned; [`StencilPolicy::TwoRing`]
//! always uses the 2-ring. Mean absolute errors at the vertices of the shared test meshes
//! (`data/curvature`, closed-form truth), `K` / `H`:
//!
//! | mesh | paper (1-ring, uniform) | 2-ring, uniform | **2-ring, Gaussian (default)** | libigl r=2 | libigl r=5 |
//! |---|---|---|---|---|---|
//! | torus_jit_40x16 | 0.179 / 0.072 | 0.263 / 0.187 | **0.088 / 0.053** | 0.382 / 0.200 | 1.00 / 0.534 |
//! | torus_jit_160x64 | 0.057 / 0.017 | 0.042 / 0.014 | **0.013 / 0.0039** | 0.046 / 0.015 | 0.116 / 0.066 |
//! | torus_reg_160x64 | 0.0038 / 0.0028 | 0.015 / 0.011 | **0.0050 / 0.0032** | 0.017 / 0.010 | 0.097 / 0.056 |
//! | icosphere_L5 | 0.00071 / 0.00036 | 0.0022 / 0.0011 | **0.00074 / 0.00037** | 0.0025 / 0.0013 | 0.013 / 0.0067 |
//!
//! On irregular meshes the 2-ring with Gaussian row weights `exp(−(r/r̄)²)` is 2–4× more
//! accurate than the paper's 1-ring and 3–9× more accurate than libigl; on regular meshes the
//! 1-ring is up to 25% better. Irregular meshes are the common case, so the default is
//! [`StencilPolicy::TwoRing`] with [`RowWeighting::Gaussian`]; [`FitOptions::paper`] gives
//! the paper's fit. The table comes from `examples/curvature_study.rs`.
//!
//! ## Global form
//! [`MeshFit::fitting_matrix`] is the `5n × n` CSR matrix `M`: rows `5i..5i+5` hold `C_i` in
//! the stencil columns and minus its row sums in column `i`, so `M f` stacks every vertex's
//! field coefficients and `M X` the geometry coefficients. [`MeshFit::gradient_matrix`]
//! (`3n × n`) and [`MeshFit::laplacian_matrix`] (`n × n`, not symmetric) combine those rows
//! with the closed-form operators of dg-core at each vertex. [`solve`] is the only place where
//! faer appears: sparse LU solves, including a Poisson problem on a closed surface.
//!
//! Whole-mesh work runs in parallel with rayon and is bit-identical to the sequential path
//! ([`fit_mesh_sequential_with`]).
//!
//! ## Example
//! ```
//! use dg_mesh::{generators, VertexId};
//! use mesh_fit::{fit_mesh, sparse_mul_vec, FitOptions, StencilKind};
//!
//! // A jittered torus (R = 1, r = 0.4): curvatures at the vertices.
//! let mesh = generators::torus_with::<f64>(1.0, 0.4, 80, 32, &generators::Jitter::new(0.3, 1))?;
//! let fit = fit_mesh(&mesh);
//! assert_eq!(fit.summary().n_failed, 0);
//! let v = VertexId(0);
//! assert_eq!(fit.report(v).as_ref().unwrap().stencil, StencilKind::TwoRing);
//! let curvature = fit.vertex_geometry(v)?.curvature();
//! assert!((curvature.principal.k1 - 2.5).abs() < 0.2); // k1 = 1/r
//!
//! // Fit a field and apply the sparse Laplacian: rows sum to zero.
//! let lap = fit.laplacian_matrix();
//! let ones = vec![1.0; mesh.n_vertices()];
//! assert!(sparse_mul_vec(&lap.matrix, &ones).iter().all(|x| x.abs() < 1e-9));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## Contents
//! - [`fit_mesh`], [`fit_mesh_with`], [`fit_mesh_with_polar`], [`fit_mesh_sequential_with`] →
//!   [`MeshFit`]: quadrics, reports, stencils, field fits, matrices, vertex operators.
//! - [`fit_vertex_quadric`], [`fit_vertex_quadric_with`] → [`VertexFit`]: one vertex, with its
//!   domain points and `C_i`.
//! - [`FitOptions`], [`StencilPolicy`], [`RowWeighting`]; [`FitReport`], [`FitSummary`],
//!   [`FitError`].
//! - [`sparse_mul_vec`], [`SparseOperator`]; [`solve`]: [`solve_sparse`], [`solve_poisson`],
//!   [`to_faer`].
#![deny(missing_docs)]

mod error;
mod matrix;
mod mesh_fit;
mod operators;
mod options;
mod pseudo_inverse;
mod report;
pub mod solve;
mod stencil;
mod vertex;

pub use error::FitError;
pub use matrix::{SparseOperator, sparse_mul_vec};
pub use mesh_fit::{
    FitSummary, MeshFit, VertexReport, fit_mesh, fit_mesh_sequential_with, fit_mesh_with,
    fit_mesh_with_polar,
};
pub use options::{FitOptions, RowWeighting, StencilPolicy};
pub use report::{Fallback, FitReport, PseudoInverseMethod, StencilKind};
pub use solve::{solve_poisson, solve_sparse, to_faer};
pub use vertex::{VertexFit, fit_vertex_quadric, fit_vertex_quadric_with};
