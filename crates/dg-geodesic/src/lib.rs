//! dg-geodesic: exact polyhedral geodesic distances on triangle meshes.
//!
//! The distance between two points of a triangle mesh is the length of the shortest path on
//! the piecewise-flat surface. This crate computes it *exactly* (to round-off) from vertex
//! sources and from points inside faces, by window propagation: Mitchell–Mount–Papadimitriou
//! windows (Surazhsky et al. 2005, "Fast exact and approximate geodesics on meshes") organised
//! the VTP way (Qin et al. 2016): a vertex-oriented priority queue, per-edge window lists and
//! pruning rules that drop every window a strictly shorter path beats. See [`GeodesicSolver`]
//! for the rules. It is not Dijkstra, fast marching or the heat method.
//!
//! Only edge lengths and connectivity are used (the algorithm is intrinsic); saddle vertices
//! (angle sum > 2π) and boundary vertices emit pseudo-sources. Vertices that no source reaches
//! (other components) get `+∞`.
//!
//! # Example
//! ```
//! use dg_core::Vector3;
//! use dg_geodesic::{GeodesicOptions, GeodesicSolver, GeodesicSource};
//! // A 1 x 2 strip of four triangles in the plane z = 0.
//! let p: Vec<Vector3<f64>> = [[0., 0.], [1., 0.], [0., 1.], [1., 1.], [0., 2.], [1., 2.]]
//!     .iter()
//!     .map(|q| Vector3::new(q[0], q[1], 0.0))
//!     .collect();
//! let f = vec![[0, 1, 3], [0, 3, 2], [2, 3, 5], [2, 5, 4]];
//! let solver = GeodesicSolver::try_from_arrays(&p, &f)?;
//! let field = solver.solve(&[GeodesicSource::Vertex(0)], &GeodesicOptions::default())?;
//! let d = field.distances();
//! assert!((d[5] - 5f64.sqrt()).abs() < 1e-14); // the straight line in the plane
//! assert!(field.stats().windows_created > 0);
//! # Ok::<(), dg_geodesic::GeodesicError>(())
//! ```
#![deny(missing_docs)]

mod connectivity;
mod error;
mod solver;

pub use error::GeodesicError;
pub use solver::{
    GeodesicField, GeodesicOptions, GeodesicSolver, GeodesicSource, GeodesicStats,
    exact_geodesic_distance_from_arrays,
};
