//! # mesh-fit: quadric fitting at mesh vertices
//!
//! TODO user guide.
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
