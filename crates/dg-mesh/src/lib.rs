//! dg-mesh: triangle meshes with validated topology, polar coordinates, file formats and
//! generators.
#![deny(missing_docs)]

mod error;
pub mod generators;
mod ids;
pub mod io;
mod mesh;
pub mod polar;
mod surface_point;
mod topology;

pub use error::{BarycentricProblem, MeshError};
pub use ids::{EdgeId, FaceData, FaceId, VertexData, VertexId};
pub use mesh::{MeshReport, NEAR_DEGENERATE_ANGLE_DEGREES, TriMesh};
pub use surface_point::{SurfaceLocation, SurfacePoint, barycentric_tolerance};
pub use topology::Topology;
