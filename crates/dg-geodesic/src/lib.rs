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
//! use dg_mesh::{FaceId, SurfacePoint, TriMesh, VertexId};
//! // A 1 x 2 strip of four triangles in the plane z = 0.
//! let p: Vec<Vector3<f64>> = [[0., 0.], [1., 0.], [0., 1.], [1., 1.], [0., 2.], [1., 2.]]
//!     .iter()
//!     .map(|q| Vector3::new(q[0], q[1], 0.0))
//!     .collect();
//! let f = vec![[0, 1, 3], [0, 3, 2], [2, 3, 5], [2, 5, 4]];
//! let mesh = TriMesh::try_new(p, f)?;
//! let solver = GeodesicSolver::new(&mesh);
//! let mut options = GeodesicOptions::default();
//! options.keep_windows = true; // for distances inside faces
//! let field = solver.solve(&[GeodesicSource::Vertex(VertexId(0))], &options)?;
//! let d = field.distances();
//! assert!((d[5] - 5f64.sqrt()).abs() < 1e-14); // the straight line in the plane
//! assert!(field.stats().windows_created > 0);
//! // Inside face 2 (corners 2, 3, 5), at its centroid (2/3, 4/3):
//! let q = SurfacePoint { face: FaceId(2), bary: [1.0 / 3.0; 3] };
//! let expected = (4.0f64 / 9.0 + 16.0 / 9.0).sqrt();
//! assert!((field.distance_at(&q)? - expected).abs() < 1e-14);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![deny(missing_docs)]

mod connectivity;
mod error;
mod solver;

pub use error::GeodesicError;
pub use solver::{
    GeodesicField, GeodesicOptions, GeodesicSolver, GeodesicSource, GeodesicStats,
    exact_geodesic_distance, exact_geodesic_distance_with,
};
