//! # nearly-smooth
//!
//! The facade of the workspace. [`Surface`] is the one-call pipeline: build it from plain
//! arrays, a [`TriMesh`](dg_mesh::TriMesh) or a file, fitted with a preset, and ask it for
//! curvature at the vertices and at any point, fields and their operators, geodesic distances
//! and the sparse operator matrices — every answer in the input's own indexing, as plain
//! arrays. It also re-exports every library crate under one name, so that an application can
//! depend on `nearly-smooth` alone; each crate can also be used on its own.
//!
//! - [`core`] (`dg-core`): scalars, jets, local parametrizations, quadric patches, analytic
//!   surfaces and the closed-form Riemannian operators. Its crate docs state the conventions.
//! - [`mesh`] (`dg-mesh`): triangle meshes, topology, polar coordinates, file formats, generators.
//! - [`fit`] (`mesh-fit`): quadric fitting at vertices and the global sparse fitting matrix.
//! - [`blend`] (`mesh-blend`): the blended patch and its operators at any surface point.
//! - [`geodesic`] (`dg-geodesic`): exact polyhedral geodesic distances.
#![doc = include_str!("../README.md")]
#![deny(missing_docs)]

mod curvature;
mod distances;
mod error;
mod field;
mod input_map;
mod matrices;
mod options;
mod points;
mod surface;

pub use curvature::Curvatures;
pub use error::SurfaceError;
pub use field::{Field, FieldEvaluation};
pub use mesh_blend::Method;
pub use mesh_fit::FitPreset;
pub use options::SurfaceOptions;
pub use points::{FacePoint, Source};
pub use surface::Surface;

pub use dg_core as core;
pub use dg_geodesic as geodesic;
pub use dg_mesh as mesh;
pub use mesh_blend as blend;
pub use mesh_fit as fit;
