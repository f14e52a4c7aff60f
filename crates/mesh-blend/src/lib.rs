//! # mesh-blend: nearly smooth operators at any point of a triangle mesh
//!
//! The second step of Mancinelli & Puppo, "Nearly smooth differential operators on surface
//! meshes" (§4.2): every vertex carries a patch `x_i` (and, for each scalar field, a field
//! patch `f_i`) over its parameter domain — the paper's quadric over the polar (log-map)
//! coordinates, or the degree-4 height jet over the tangent plane of `docs/METHOD.md`, any
//! [`VertexPatch`]; at a point `p̄` of a triangle the three corner patches are reparametrized to
//! the triangle frame and blended with the barycentric weights (through their 2-jets at the
//! mapped points, so the degree of the patches does not matter). The blended patch gives, in closed form, the point on the smooth surface, its normal,
//! metric, curvatures, and the gradient, Hessian and Laplacian of every field. Operators are
//! smooth inside faces and continuous across edges and vertices.
//!
//! Conventions (signs of `H`, `Δ`, orientation, world-space vectors) are those of `dg_core`.
//!
//! ## The construction (docs/METHOD.md, step 2)
//! For `p̄` in face `(v_0, v_1, v_2)` with weights `b`: the triangle frame has origin `p̄`,
//! s-axis along `v_1 − v_0`, t-axis `n_t × s`. For each corner `c`:
//! 1. `p̃_c = Σ_{m≠c} b_m u_m^(c)` (coordinates of the other corners in the domain of `c`:
//!    polar for quadrics, tangent-plane projections for jets, [`FaceCorners`]);
//!    `J = J_c(p̃_c)`, `n_c` its normal;
//! 2. `e0' = J p̃_c / |J p̃_c|`, `e1' = n_c × e0'`, `e_k = J⁺ e_k'` (not normalised: T0);
//! 3. `θ_c = atan2((s × d)·n_t, s·d)` with `d = p̄ − v_c`, the same expression for every corner;
//!    T1 is the rotation by `−θ_c`;
//! 4. `T_c(s, t) = p̃_c + [e0 e1] R(−θ_c) (s, t)ᵀ`; the 2-jet of `x_c ∘ T_c` at the origin is
//!    the jet of `x_c` at `p̃_c` reparametrized by the linear part of `T_c`; the blended jet is
//!    `Σ_c b_c` of those.
//!
//! At a vertex (`p̃_c = 0`) the direction of the edge `v_c → v_{c+1}` and its domain image are
//! used instead of `p̄ − v_c` and `p̃_c`. There is no "close to a vertex" tolerance switch.
//!
//! ## Use
//! - [`SurfaceEvaluator`]: one per mesh and [`Method`] (the blended patches or the linear
//!   baseline: interpolation of the vertex estimates, for every patch type). [`SurfaceEvaluator::frame`] does the per-point work once ([`PointFrame`]); its
//!   [`geometry`](PointFrame::geometry) and [`field`](PointFrame::field) reuse it. Batch calls
//!   ([`SurfaceEvaluator::evaluate_batch`], `frames`, `geometry_batch`) take a
//!   [`dg_core::Parallelism`] and give identical results either way, one `Result` per point.
//! - [`SparseEvaluation`]: for fixed points, CSR matrices from vertex values to values,
//!   gradients and Laplacians, built through the `k·n × n` fitting matrix of mesh-fit.
//! - [`regular_samples`] (RS), [`poisson_disk_samples`] (PS), [`reconstruct_mesh`] (Fig. 2).
//! - [`piecewise_linear_gradient`]: the per-face gradient of the linear interpolant.
//!
//! ## Example
//! A flat mesh with exact vertex quadrics of the plane and of the field `f = x² + xy`; the
//! blended operators are exact at any point.
//! ```
//! use dg_core::{QuadraticField, Quadric, Vector2, Vector3};
//! use dg_mesh::{FaceId, SurfacePoint, TriMesh};
//! use mesh_blend::{FaceCorners, Method, SurfaceEvaluator};
//!
//! // A hexagon fan around vertex 0 (valence 6), every vertex's domain = the xy-plane at it.
//! let mut positions = vec![Vector3::new(0.0, 0.0, 0.0)];
//! for k in 0..6 {
//!     let a = std::f64::consts::PI / 3.0 * k as f64;
//!     positions.push(Vector3::new(a.cos(), a.sin(), 0.0));
//! }
//! let faces = (0..6u32).map(|k| [0, 1 + k, 1 + (k + 1) % 6]).collect();
//! let mesh = TriMesh::try_new(positions, faces)?;
//! let corners = FaceCorners::try_from_fn(&mesh, |v, _, w| {
//!     let d = mesh.position(w) - mesh.position(v);
//!     Ok::<_, mesh_blend::BlendError>(Vector2::new(d.x, d.y))
//! })?;
//! let quadrics: Vec<Quadric<f64>> = mesh.positions().iter()
//!     .map(|p| Quadric::new([*p, Vector3::x(), Vector3::y(),
//!                            Vector3::zeros(), Vector3::zeros(), Vector3::zeros()]))
//!     .collect();
//! // f = x² + xy expanded about each vertex (x0, y0): exact quadratic in (s, t) = (x−x0, y−y0).
//! let field: Vec<QuadraticField<f64>> = mesh.positions().iter()
//!     .map(|p| QuadraticField::new([p.x * p.x + p.x * p.y, 2.0 * p.x + p.y, p.x, 1.0, 1.0, 0.0]))
//!     .collect();
//! let eval = SurfaceEvaluator::try_new(&mesh, &corners, &quadrics, Method::Smooth)?;
//! let p = SurfacePoint::try_new(&mesh, FaceId(2), [0.2, 0.5, 0.3])?;
//! let frame = eval.frame(&p)?;
//! let g = frame.geometry()?;
//! let x = p.position(&mesh);
//! assert!((g.position - x).norm() < 1e-14);
//! assert!(g.curvature.gaussian.abs() < 1e-14 && g.curvature.mean.abs() < 1e-14);
//! let f = frame.field(&field)?;
//! assert!((f.gradient - Vector3::new(2.0 * x.x + x.y, x.x, 0.0)).norm() < 1e-13);
//! assert!((f.laplacian - 2.0).abs() < 1e-13);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## The whole pipeline
//! Vertex fits (`mesh_fit`, default preset `jet4`), the corner table of their domains, then
//! blending:
//! ```
//! use dg_core::Parallelism;
//! use dg_mesh::generators;
//! use mesh_blend::{FaceCorners, Method, SurfaceEvaluator, regular_samples};
//! let mesh = generators::icosphere::<f64>(3, 1.0)?;
//! let fit = mesh_fit::fit_mesh(&mesh)?;
//! let corners = FaceCorners::from_patches(&mesh, fit.patches(), fit.polar())?;
//! let z: Vec<f64> = mesh.positions().iter().map(|p| p.z).collect();
//! let field = fit.fit_field(&z)?;
//! let eval = SurfaceEvaluator::try_new(&mesh, &corners, fit.patches(), Method::Smooth)?;
//! let points = regular_samples(&mesh, 3)?;
//! for r in eval.evaluate_batch(&points, &[&field], Parallelism::Rayon)? {
//!     let r = r?;
//!     assert!((r.geometry.curvature.gaussian - 1.0).abs() < 1e-2);
//!     // Δz = −2 H n_z = −2 z on the unit sphere.
//!     let p = r.geometry.position;
//!     assert!((r.fields[0].laplacian + 2.0 * p.z).abs() < 2e-2);
//! }
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## Speed of the sparse path
//! [`SparseEvaluation::assemble`] works out the column structure of a face once (the sorted
//! union of its three corners' columns, which the rows of each corner share) for the run of
//! points in that face, combines each corner's rows of the fitting matrix into the five outputs
//! in registers, adds them into a dense accumulator over the union, and writes the rows in
//! place into the final arrays; see `docs/PERFORMANCE.md` for the time per point with the
//! degree-4 stencil.
//!
//! ## Features
//! - `rand` (default): Poisson disk sampling (`poisson_disk_samples` and its options), seeded
//!   dart throwing with `rand`/`rand_chacha`. Without it the crate has no random-number
//!   dependency; regular sampling and everything else stay.
#![deny(missing_docs)]

mod blend;
mod corners;
mod error;
mod evaluator;
mod frame;
mod linear;
mod sampling;
mod sparse;

pub use blend::{BlendedPoint, VertexPatch};
pub use corners::FaceCorners;
pub use error::BlendError;
pub use evaluator::{Method, PointEvaluation, PointFrame, SurfaceEvaluator};
pub use frame::{MetricTensor, PointGeometry, TriangleFrame};
pub use linear::{LinearPoint, VertexEstimate, piecewise_linear_gradient};
#[cfg(feature = "rand")]
pub use sampling::{PoissonOptions, PoissonSamples, PoissonTarget, poisson_disk_samples};
pub use sampling::{Reconstruction, reconstruct_mesh, regular_samples};
pub use sparse::{SparseEvaluation, SparseFieldValues};

/// The examples of the crate's README, compiled and run as doctests.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctest;
