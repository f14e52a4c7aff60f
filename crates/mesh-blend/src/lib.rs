//! # mesh-blend: nearly smooth operators at any point of a triangle mesh
//!
//! The second step of Mancinelli & Puppo, "Nearly smooth differential operators on surface
//! meshes" (§4.2): every vertex carries a quadric `x_i` (and, for each scalar field, a quadratic
//! `f_i`) over its polar (discrete log-map) domain; at a point `p̄` of a triangle the three
//! corner quadrics are reparametrized to the triangle frame and blended with the barycentric
//! weights. The blended patch gives, in closed form, the point on the smooth surface, its normal,
//! metric, curvatures, and the gradient, Hessian and Laplacian of every field. Operators are
//! smooth inside faces and continuous across edges and vertices.
//!
//! Conventions (signs of `H`, `Δ`, orientation, world-space vectors) are those of `dg_core`.
//!
//! ## The construction (METHOD.md, step 2)
//! For `p̄` in face `(v_0, v_1, v_2)` with weights `b`: the triangle frame has origin `p̄`,
//! s-axis along `v_1 − v_0`, t-axis `n_t × s`. For each corner `c`:
//! 1. `p̃_c = Σ_{m≠c} b_m u_m^(c)` (polar coordinates of the other corners in the domain of
//!    `c`, [`FaceCorners`]); `J = J_c(p̃_c)`, `n_c` its normal;
//! 2. `e0' = J p̃_c / |J p̃_c|`, `e1' = n_c × e0'`, `e_k = J⁺ e_k'` (not normalised: T0);
//! 3. `θ_c = atan2((s × d)·n_t, s·d)` with `d = p̄ − v_c`, the same expression for every corner;
//!    T1 is the rotation by `−θ_c`;
//! 4. `T_c(s, t) = p̃_c + [e0 e1] R(−θ_c) (s, t)ᵀ`; `x_c ∘ T_c` by
//!    [`Quadric::compose_affine`](dg_core::Quadric::compose_affine).
//!
//! At a vertex (`p̃_c = 0`) the direction of the edge `v_c → v_{c+1}` and its domain image are
//! used instead of `p̄ − v_c` and `p̃_c`. There is no "close to a vertex" tolerance switch.
//!
//! ## Use
//! - [`SurfaceEvaluator`]: one per mesh and [`Method`] (the blended quadrics or the linear
//!   baseline). [`SurfaceEvaluator::frame`] does the per-point work once ([`PointFrame`]); its
//!   [`geometry`](PointFrame::geometry) and [`field`](PointFrame::field) reuse it. Batch calls
//!   ([`SurfaceEvaluator::evaluate_batch`], `frames`, `geometry_batch`) run in parallel or
//!   sequentially with identical results, one `Result` per point.
//! - [`SparseEvaluation`]: for fixed points, CSR matrices from vertex values to values,
//!   gradients and Laplacians, built through the `5n × n` fitting matrix.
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
//! Polar coordinates (`dg_mesh::polar`), vertex fits (`mesh_fit`), then blending:
//! ```
//! use dg_mesh::{generators, polar::PolarCoordinates};
//! use mesh_blend::{Execution, FaceCorners, Method, SurfaceEvaluator, regular_samples};
//! let mesh = generators::icosphere::<f64>(3, 1.0)?;
//! let polar = PolarCoordinates::compute(&mesh);
//! let corners = FaceCorners::from_polar(&mesh, &polar)?;
//! let fit = mesh_fit::fit_mesh(&mesh);
//! let z: Vec<f64> = mesh.positions().iter().map(|p| p.z).collect();
//! let field = fit.fit_field(&z);
//! let eval = SurfaceEvaluator::try_new(&mesh, &corners, fit.quadrics(), Method::Smooth)?;
//! let points = regular_samples(&mesh, 3)?;
//! for r in eval.evaluate_batch(&points, &[&field], Execution::Parallel)? {
//!     let r = r?;
//!     assert!((r.geometry.curvature.gaussian - 1.0).abs() < 0.02);
//!     // Δz = −2 H n_z = −2 z on the unit sphere.
//!     let p = r.geometry.position;
//!     assert!((r.fields[0].laplacian + 2.0 * p.z).abs() < 0.1);
//! }
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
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
pub use sampling::{
    PoissonOptions, PoissonSamples, PoissonTarget, Reconstruction, poisson_disk_samples,
    reconstruct_mesh, regular_samples,
};
pub use sparse::{SparseEvaluation, SparseFieldValues};
