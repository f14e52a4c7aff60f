//! dg-mesh: triangle meshes with validated topology, polar coordinates, file formats and
//! generators.
//!
//! Everything downstream in the workspace (vertex fits, blending, geodesics, the CLI) works on
//! this crate's [`TriMesh`]. The crate is for:
//!
//! - **Building a mesh you can trust.** [`TriMesh::try_new`] refuses what the numerics cannot
//!   handle — indices out of range or repeated, NaN/∞ coordinates, edges with more than two
//!   faces, inconsistently oriented neighbours, bow-tie vertices — with a [`MeshError`] naming
//!   the offending element, and lists what is valid but suspicious (zero-area and
//!   near-degenerate faces, isolated vertices, duplicate faces) in a [`MeshReport`].
//! - **Connectivity in flat arrays.** [`Topology`] gives counter-clockwise vertex fans (for
//!   interior and boundary vertices), the faces of each fan, face neighbours, edges, boundary
//!   loops, components, Euler characteristic and genus. It is built without hashing (counting
//!   sort of half-edges by origin) and in parallel; a 1.3M-face mesh takes a fraction of a
//!   second.
//! - **Points on the surface.** [`SurfacePoint`] = face + validated barycentric weights, with
//!   its position and the vertex/edge it lies on.
//! - **Local charts.** [`polar::PolarCoordinates`] is the discrete log map of every vertex star
//!   (angle-rescaled polar coordinates of the 1-ring, the map of any point of the star, and a
//!   2-ring placed by unfolding): the stencils of the vertex quadric fits (`docs/METHOD.md`,
//!   Step 1). [`RingStencils`] gives the k-ring stencils (k = 1, 2, 3, capped at very high
//!   valence) and [`TangentFrame`] the tangent-plane domain (projections onto the plane of the
//!   area-weighted vertex normal) of the degree-4 jet fits.
//! - **Repairing real files.** [`repair()`] turns a [`PolygonSoup`] (what a file holds) into a
//!   manifold, consistently oriented [`TriMesh`] — triangulating polygons inside themselves,
//!   welding, dropping degenerate and duplicate faces, orienting, cutting non-manifold edges,
//!   splitting non-manifold vertices — with a [`RepairReport`] and the [`RepairMaps`] between
//!   input and mesh (see [`mod@repair`] for the pipeline and its guarantees).
//! - **Files.** [`io`] reads OBJ, PLY, OFF and STL (as validated meshes, polygon soups, or
//!   repaired meshes) and writes OBJ and PLY atomically.
//! - **Test surfaces.** [`generators`] makes spheres, ellipsoids, tori, planar grids, planar
//!   Delaunay meshes, cylinders and prisms, optionally jittered *within* the surface.
//!
//! # Conventions
//! Faces are counter-clockwise seen from outside and the face normal is `(b−a)×(c−a)`
//! normalised (the workspace conventions are stated once in dg-core's crate docs). A vertex
//! fan runs counter-clockwise around the normal; for a boundary vertex it starts at the
//! boundary neighbour `w` such that `v → w` is a boundary edge of the first face, and ends at
//! the other boundary neighbour. Ids are typed ([`VertexId`], [`FaceId`], [`EdgeId`]) and
//! per-element values can live in [`VertexData`] / [`FaceData`]. All numeric code is generic
//! over [`dg_core::Real`] (`f32` and `f64`).
//!
//! Breaches of the API contract (an id that is not an element of the mesh) panic with a
//! message; everything that depends on the data (a mesh, a barycentric triple, a generator
//! parameter, a file) returns a `Result`.
//!
//! # Example
//! ```
//! use dg_core::Vector3;
//! use dg_mesh::polar::PolarCoordinates;
//! use dg_mesh::generators::{self, Jitter};
//! use dg_mesh::{FaceId, MeshError, SurfacePoint, TriMesh, VertexId};
//!
//! // A tetrahedron, faces counter-clockwise seen from outside.
//! let positions = vec![
//!     Vector3::new(0.0, 0.0, 0.0),
//!     Vector3::new(1.0, 0.0, 0.0),
//!     Vector3::new(0.0, 1.0, 0.0),
//!     Vector3::new(0.0, 0.0, 1.0),
//! ];
//! let faces = vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]];
//! let tet = TriMesh::try_new(positions.clone(), faces)?;
//! let topo = tet.topology();
//! assert_eq!((topo.n_edges(), topo.euler_characteristic(), topo.genus()), (6, 2, Some(0)));
//! assert_eq!(topo.vertex_fan(VertexId(0)).len(), 3);
//!
//! // Flip one face: refused, naming the two faces and their common edge.
//! let flipped = vec![[0, 1, 2], [0, 1, 3], [0, 3, 2], [1, 2, 3]];
//! let err = TriMesh::try_new(positions, flipped).unwrap_err();
//! assert!(matches!(err, MeshError::InconsistentOrientation { face: FaceId(0), other: FaceId(1), .. }));
//!
//! // A jittered torus, its polar coordinates, and a point mapped into a vertex chart.
//! let torus = generators::torus_with::<f64>(1.0, 0.4, 24, 12, &Jitter::new(0.3, 7))?;
//! assert_eq!(torus.topology().genus(), Some(1));
//! let polar = PolarCoordinates::compute(&torus);
//! let v = VertexId(5);
//! let sigma_theta = polar.angle_scale(v) * polar.angle_sum(v);
//! assert!((sigma_theta - std::f64::consts::TAU).abs() < 1e-12);
//! let face = torus.topology().vertex_faces(v)[0];
//! let point = SurfacePoint::from_alpha_beta(&torus, face, 0.25, 0.25)?;
//! let chart_point = polar.map_point(v, &point)?;
//! assert!(chart_point.norm() > 0.0);
//! # Ok::<(), MeshError>(())
//! ```
#![deny(missing_docs)]

mod csr;
mod error;
pub mod generators;
mod halfedge;
mod ids;
pub mod intrinsic;
pub mod io;
mod mesh;
pub mod polar;
pub mod repair;
mod scratch;
pub mod stencil;
#[cfg(feature = "proptest")]
pub mod strategies;
mod surface_point;
pub mod tangent;
mod topology;

pub use csr::Csr;
pub use error::{BarycentricProblem, MeshError};
pub use ids::{EdgeId, FaceData, FaceId, HalfEdgeId, VertexData, VertexId};
pub use intrinsic::IntrinsicGeometry;
pub use mesh::{MeshReport, NEAR_DEGENERATE_ANGLE_DEGREES, TriMesh};
pub use repair::{
    Element, FaceMap, MeshValues, NonOrientable, PolygonSoup, RepairAction, RepairError,
    RepairKind, RepairMaps, RepairOptions, RepairReport, Repaired, Weld, repair,
};
pub use stencil::{DEFAULT_MAX_POINTS, RingStencils, StencilOptions};
pub use surface_point::{SurfaceLocation, SurfacePoint, barycentric_tolerance};
pub use tangent::{TangentFrame, area_weighted_normal, tangent_frames};
pub use topology::Topology;

/// The examples of the crate's README, compiled and run as doctests.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctest;
