//! dg-geodesic: exact polyhedral geodesic distances on triangle meshes.
//!
//! The geodesic distance between two points of a triangle mesh is the length of the shortest
//! path on the piecewise-flat surface. This crate computes it *exactly* — equal to the true
//! polyhedral distance up to round-off, not an approximation such as Dijkstra on edges, fast
//! marching or the heat method — from vertex sources and from points of faces, to every
//! vertex ([`GeodesicSolver::distances`]) and, with [`GeodesicOptions::with_keep_windows`], to any
//! point inside a face ([`GeodesicField::distance_at`]), with the shortest path from any
//! surface point back to its source ([`GeodesicField::trace_path`], [`GeodesicPath`]; CSV
//! and OBJ polylines with [`write_paths_csv`] and [`write_paths_obj`]).
//!
//! # Conventions
//! - Distances are in mesh units; several sources give the minimum over the sources;
//!   vertices no source reaches (other components) get `+∞`; with
//!   [`GeodesicOptions::with_max_distance`] vertices beyond the cap get `+∞` and all others their
//!   exact distance.
//! - Only edge lengths and connectivity are used (the algorithm is intrinsic), read from
//!   dg-mesh's [`dg_mesh::IntrinsicGeometry`] and [`dg_mesh::Topology`]:
//!   [`GeodesicSolver::new`] (or [`GeodesicSolver::new_with`] and a
//!   [`dg_core::Parallelism`]) takes a validated [`dg_mesh::TriMesh`],
//!   [`GeodesicSolver::from_intrinsic`] a mesh's connectivity with given lengths and angles,
//!   [`GeodesicSolver::try_from_arrays`] raw positions and counter-clockwise triangles.
//! - Generic over [`dg_core::Real`] (`f32` and `f64`); tolerances are relative to edge
//!   lengths (`τ L`, `τ = 0.01 √ε`), and "a ray reaches this vertex" also to the size of the
//!   unfolded source image (`τ (L + |s|)`: the rounding of an unfolding grows with its
//!   distance). Differences of two windows' distances are formed without cancellation.
//! - Degenerate geometry propagates: coincident and nearly coincident vertices, 1e-8 edges,
//!   needles, slivers and zero-area faces give finite distances equal to those of the cleaned
//!   mesh (vertices at the ends of edges shorter than `√ε` times their face emit
//!   pseudo-sources, as their corner angles say nothing), and a flat 1 × 10000 strip matches
//!   the Euclidean distance; no NaN, no panic.
//!
//! # Algorithm
//! Mitchell–Mount–Papadimitriou *windows* (Surazhsky et al. 2005): a window on an edge is an
//! interval together with the unfolded image `s` of its (pseudo-)source and that source's
//! distance `σ`, so that the distance it carries to a point `x` of the interval is
//! `σ + |x − s|` along a straight ray in the unfolding. Windows are organised the VTP way
//! (Qin et al. 2016): a vertex-oriented priority queue keyed by `(smallest pending distance,
//! vertex id)` with stale-entry checks; one list of pending windows per vertex (those waiting
//! on the edges opposite it); popping vertex `c` crosses all of them, first updating `d(c)`
//! and then creating at most two children per window. Every pruning rule drops only rays that a
//! strictly shorter real path beats:
//! - *endpoint walk*: `d(P) + |P x| < σ + |x − s|` for an endpoint `P` of the window's edge;
//!   as `σ + |x − s| − |P x|` is monotone along the edge, the beaten part is an end interval
//!   whose boundary solves a linear equation, so windows are trimmed or dropped exactly;
//! - *pairwise checks* of overlapping windows waiting on the same edge, in one sweep over
//!   the half-edge's windows sorted by start when it is propagated (`O(k log k)`): a
//!   window whose source is as far from the other's as its distance is longer (a
//!   pseudo-source and the window whose ray through that vertex set its distance) is
//!   nowhere shorter, by the triangle inequality, and loses the overlap; otherwise the
//!   sign of the difference is settled from slope bounds where it can be, else the two
//!   distance functions meet at the roots of a quadratic (factored coefficients, Newton
//!   polishing far from the sources; for equal source distances, at the one root of a
//!   linear equation); beaten end pieces are cut from both. An overlap
//!   narrower than 10⁴ tolerances (about 1.5·10⁻⁶ of the edge) that covers less than half of
//!   either window is left to both: keeping a piece is always exact;
//! - *one angle, two sides*: a window that is not the best one at `c` through the same edge
//!   keeps only the rays on its own side of the best ray `z → c`; rays crossing it are beaten
//!   at the crossing point (triangle inequality);
//! - a distance cap and degenerate (zero-width) windows.
//!
//! Saddle vertices (angle sum > 2π) and reflex boundary vertices (angle sum > π) become
//! pseudo-sources (`σ = d(v)`) once their distance is settled; at flat and convex vertices no
//! shortest path bends, so they emit nothing. A pseudo-source emits only in the directions
//! in which a shortest path through it can go on: one that turns by less than π on either
//! side is shortened by cutting that corner inside the (flat) star of the vertex, so beyond
//! a saddle whose path arrives at angle `ψ` (around the vertex, of angle sum `Θ`) the windows
//! cover only `[ψ + π, ψ + Θ − π]`, a wedge as wide as the angle excess, and beyond a reflex
//! boundary vertex the directions at least π from `ψ`. The other directions are carried by
//! the windows passing beside the vertex, up to the same bounds. The arrival of a distance
//! is kept with it (the direction back along the last segment, from the first offer of the
//! final value in task order, so it does not depend on the number of threads); vertex
//! sources, vertices reached from a point source and stars that are not one fan of faces
//! emit in every direction. The working memory is the pending windows only
//! ([`GeodesicStats::peak_windows`], ~48 bytes each for `f64`) plus `O(V + F)`.
//!
//! # Parallel rounds
//! One propagation runs in *rounds* ([`GeodesicStats::rounds`]): every queue entry within half
//! a mean edge length of the smallest key is taken at once; the popped vertices cross their
//! windows in parallel (each task owns its vertex's pending windows and best rays), then the
//! new windows are trimmed by their edges' endpoint distances and inserted, in parallel over
//! ranges of vertex ids; each range keeps its own queue, and the next round pops the ranges
//! whose smallest key is due (in parallel for a large front) and merges what they pop in the
//! order of a single queue. Vertex distances only decrease (an atomic minimum), every decision
//! reads values fixed for its phase, and results are merged in task order, so the distances,
//! windows and statistics are the same bit for bit on any number of threads and with
//! [`dg_core::Parallelism::Sequential`] ([`GeodesicOptions::with_parallelism`]). The label-
//! correcting queue keeps the result exact whatever the order of work; taking half an edge
//! length at a time changes the windows propagated by about 0.1% on the benchmark bunny.
//!
//! # Shortest paths
//! With [`GeodesicOptions::with_keep_windows`] the propagated windows are kept (the interval,
//! source image and distance of each, 48 bytes for `f64`; nothing else of the propagation).
//! [`GeodesicField::trace_path`] walks back from a surface point: in each face it finds what
//! gives the point its distance (a window through one of the face's edges, a corner, a
//! point source; windows win ties within the tolerance), follows that straight ray to the
//! next edge or vertex and continues there, until it reaches a source. The path bends only
//! at saddle and boundary vertices (on degenerate meshes also at the ends of degenerate
//! edges, where rays are not tracked), and its length is the distance.
//!
//! # Layout
//! `geometry` packs the frames of the half-edges from dg-mesh's intrinsic layer; `window`
//! holds the window algebra (pure functions: distances, ties of two windows, trimming,
//! the child windows of a face crossing); `engine` the propagation in rounds; `api` the public
//! types; `path` the tracing of shortest paths.
//!
//! # References
//! - J. S. B. Mitchell, D. M. Mount, C. H. Papadimitriou, "The discrete geodesic problem",
//!   SIAM J. Comput. 16(4), 1987.
//! - V. Surazhsky, T. Surazhsky, D. Kirsanov, S. Gortler, H. Hoppe, "Fast exact and
//!   approximate geodesics on meshes", ACM TOG 24(3), 2005.
//! - Y. Qin, X. Han, H. Yu, Y. Yu, J. Zhang, "Fast and exact discrete geodesic computation
//!   based on triangle-oriented wavefront propagation", ACM TOG 35(4), 2016.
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
//! let options = GeodesicOptions::default().with_keep_windows(true); // for points in faces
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

mod api;
mod engine;
mod error;
mod geometry;
mod path;
mod window;

pub use api::{
    GeodesicField, GeodesicOptions, GeodesicSolver, GeodesicSource, GeodesicStats,
    exact_geodesic_distance, exact_geodesic_distance_with,
};
pub use error::GeodesicError;
pub use path::{GeodesicPath, write_paths_csv, write_paths_obj};

/// The example of the crate's README, compiled and run as a doctest.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctest;
