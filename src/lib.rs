//! # nearly-smooth
//!
//! The facade of the workspace: it re-exports every library crate under one name, so that an
//! application can depend on `nearly-smooth` alone. Each crate can also be used on its own.
//!
//! - [`core`] (`dg-core`): scalars, jets, local parametrizations, quadric patches, analytic
//!   surfaces and the closed-form Riemannian operators. Its crate docs state the conventions.
//! - [`mesh`] (`dg-mesh`): triangle meshes, topology, polar coordinates, file formats, generators.
//! - [`fit`] (`mesh-fit`): quadric fitting at vertices and the global sparse fitting matrix.
//! - [`blend`] (`mesh-blend`): the blended patch and its operators at any surface point.
//! - [`geodesic`] (`dg-geodesic`): exact polyhedral geodesic distances.
#![doc = include_str!("../README.md")]
#![deny(missing_docs)]

pub use dg_core as core;
pub use dg_geodesic as geodesic;
pub use dg_mesh as mesh;
pub use mesh_blend as blend;
pub use mesh_fit as fit;
