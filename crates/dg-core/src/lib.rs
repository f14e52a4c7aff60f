//! # dg-core: local parametrizations and closed-form Riemannian operators
//!
//! The foundation of the *nearly-smooth* workspace (Mancinelli & Puppo, "Nearly smooth
//! differential operators on surface meshes"). A surface is known locally through a
//! parametrization `x(s, t)`; once its 2-jet (position, first and second derivatives) is known at
//! a point, every differential quantity up to second order follows in closed form. This crate
//! holds those closed forms, the quadratic patches the method fits and blends, and analytic
//! surfaces with known answers. It knows nothing about meshes.
//!
//! ## Conventions (stated once for the whole workspace)
//! - Faces are counter-clockwise seen from outside; a face normal is `(b−a)×(c−a)` normalised.
//!   A local parametrization is oriented like the mesh: `x_s × x_t` points like the face normal.
//! - Metric `G = JᵀJ`, `J = [x_s x_t]`; normal `n = x_s×x_t / |x_s×x_t|`;
//!   second fundamental form `II_ab = x_ab · n`; shape operator `S = G⁻¹ II`.
//! - Curvature signs: a sphere of radius `R` with outward normals has `H = k1 = k2 = +1/R`.
//!   `k1 ≥ k2` are the eigenvalues of `−S`, `H = −tr(S)/2 = (k1+k2)/2`,
//!   `K = k1 k2 = det II / det G`.
//! - Laplace–Beltrami `Δf = div ∇f` is negative semi-definite: on the unit sphere a degree-`l`
//!   spherical harmonic has `ΔY = −l(l+1) Y`, and for the position `Δx = −2H n`.
//! - Christoffel symbols `Γᶜ_ab = g^{cd} (x_ab · x_d)`; covariant Hessian
//!   `Hess_ab = f_ab − Γᶜ_ab f_c`, whose eigenvalues solve `Hess v = λ G v`; `Δf = tr(G⁻¹Hess)`.
//! - Every vector that leaves the library (gradient, principal directions, normal, eigenvectors)
//!   is a 3D vector in world coordinates, never components in a private frame.
//! - Operators never return NaN for a bad jet: [`JetGeometry::try_new`] returns
//!   [`OperatorError`] when `x_s × x_t` (nearly) vanishes or an input is not finite.
//!
//! ## Example
//! ```
//! use dg_core::{AnalyticSurface, AmbientField, JetGeometry, LocalParametrization, Polynomial3,
//!               Sphere, Vector3};
//! // A degree-2 harmonic on the sphere of radius 2: ΔY = −l(l+1)/R² Y.
//! let sphere = Sphere::new(Vector3::zeros(), 2.0);
//! let (y, _) = Polynomial3::<f64>::harmonic_re_im(2);
//! let jet = sphere.jet(0.9, 0.4);
//! let geometry = JetGeometry::try_new(&jet)?;
//! let field = y.restrict(&jet);
//! assert!((geometry.laplacian(&field) + 6.0 / 4.0 * field.f).abs() < 1e-12);
//! assert!((geometry.mean_curvature() - sphere.exact_mean_curvature(0.9, 0.4)).abs() < 1e-14);
//! # Ok::<(), dg_core::OperatorError>(())
//! ```
//!
//! ## Contents
//! - [`Real`], [`lit`]: the one scalar trait (`f32` and `f64`) and the literal helper.
//! - [`Parallelism`]: the one parallelism choice of every options struct in the workspace.
//! - [`SurfaceJet`], [`FieldJet`]: 2-jets; [`LocalParametrization`], [`LocalField`]: the traits.
//! - [`Quadric`], [`QuadraticField`], [`AffineMap2`]: quadratic patches and their closed-form
//!   affine reparametrization and blending (the paper's patch in log-map coordinates).
//! - [`HeightPatch`], [`PolynomialField`], [`MonomialBasis`]: polynomial height patches and
//!   scalar fields of degree 2, 3 and 4 over a tangent frame, in scaled monomials
//!   `(s/h)^a (t/h)^b` (the degree-4 jets of `docs/METHOD.md`); [`Patch`]: either kind of
//!   vertex patch, chosen at run time.
//! - [`JetGeometry`] and the free functions of [`operators`]: metric, normal, curvatures,
//!   Christoffel symbols, gradient, Hessian, Laplacian, divergence.
//! - [`surfaces`]: plane, sphere, cylinder, torus, ellipsoid, Monge patches, helicoid, with exact
//!   truth; [`Transformed`] and [`Reparametrized`] for invariance tests.
//! - [`ambient`]: functions on R³ restricted to patches (harmonic polynomials, distances).
#![deny(missing_docs)]

pub mod ambient;
pub mod error;
pub mod jet;
pub mod operators;
pub mod parallelism;
pub mod param;
pub mod patch;
pub mod polynomial;
pub mod quadric;
pub mod real;
#[cfg(feature = "proptest")]
pub mod strategies;
pub mod surfaces;
pub mod sym2;

pub use ambient::{AmbientField, EuclideanDistance, Polynomial3};
pub use error::OperatorError;
pub use jet::{FieldJet, SurfaceJet};
pub use nalgebra::{Matrix2, Matrix3, Vector2, Vector3};
pub use operators::{
    Christoffel, Curvature, FieldOperators, HessianEigen, JetGeometry, PrincipalCurvatures,
    TangentFieldJet,
};
pub use parallelism::Parallelism;
pub use param::{LocalField, LocalParametrization};
pub use patch::Patch;
pub use polynomial::{
    EXPONENTS, HeightPatch, MAX_DEGREE, MAX_MONOMIALS, MonomialBasis, PolynomialField, n_monomials,
};
pub use quadric::{AffineMap2, QuadraticField, Quadric};
pub use real::{Real, epsilon, from_usize, lit, to_f64};
pub use surfaces::{
    AnalyticSurface, Cylinder, Ellipsoid, HeightFunction, Helicoid, MongePatch, Plane,
    Reparametrized, Sphere, Torus, Transformed,
};
pub use sym2::{SymmetricEigen2, symmetric_eigen2};

/// The examples of the crate's README, compiled and run as doctests.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctest;
