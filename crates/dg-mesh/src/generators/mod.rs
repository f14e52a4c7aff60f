//! Deterministic mesh generators for tests, benchmarks and demos.
//!
//! Every generator returns a validated [`TriMesh`] with faces counter-clockwise
//! seen from outside, and has a `_with` variant taking a [`Jitter`]: a seeded random
//! displacement of the vertices **within the analytic surface** (in its parameter domain), so
//! that closed-form truth (curvatures, distances) stays valid at every vertex. Jitter never
//! folds a triangle: after displacing, any face whose orientation turned by more than ~78°
//! against the unjittered face (`n_new · n_old < 0.2 |n_new| |n_old|`) has the displacement of
//! its vertices halved, repeatedly, until none is left.
//!
//! Positions are computed in `f64` and rounded once to `T`, so vertices lie on the analytic
//! surface to the round-off of `T`.
//!
//! | generator | surface | boundary |
//! |---|---|---|
//! | [`icosphere`] | sphere (1-to-4 split of the icosahedron, projected) | none |
//! | [`uv_sphere`] | sphere (latitude/longitude grid, one vertex per pole) | none |
//! | [`ellipsoid`] | ellipsoid `x²/a² + y²/b² + z²/c² = 1` (scaled icosphere) | none |
//! | [`torus`] | torus `((R + r cos v) cos u, (R + r cos v) sin u, r sin v)` | none |
//! | [`planar_grid`] | rectangle `[0,w]×[0,h]` in `z = 0` | one loop |
//! | [`planar_delaunay`] | rectangle, Delaunay triangulation of random points | one loop |
//! | [`cylinder`] | open cylinder of radius `ρ`, `z ∈ [0, h]` | two loops |
//! | [`prism`] | open lateral surface of a regular `n`-gon prism | two loops |
//! | [`irregular_sphere`] | sphere through random points (their convex hull) | none |
//! | [`bipyramid`] | two cones on a regular `n`-gon (two vertices of valence `n`) | none |
//!
//! [`loop_subdivide`] refines any mesh by one step of Loop subdivision (the large benchmark
//! meshes are the test bunny subdivided once and twice).
//!
//! ```
//! use dg_mesh::generators::{self, Jitter};
//! let sphere = generators::icosphere::<f64>(2, 1.0)?;
//! assert_eq!((sphere.n_vertices(), sphere.n_faces()), (162, 320));
//! assert_eq!(sphere.topology().euler_characteristic(), 2);
//! let jittered = generators::icosphere_with::<f64>(2, 1.0, &Jitter::new(0.3, 7))?;
//! for p in jittered.positions() {
//!     assert!((p.norm() - 1.0).abs() < 1e-15);
//! }
//! # Ok::<(), dg_mesh::MeshError>(())
//! ```

#[cfg(feature = "rand")]
mod delaunay;
mod grid;
mod irregular;
mod jitter;
mod loop_subdivision;
mod sphere;

#[cfg(feature = "rand")]
pub use delaunay::planar_delaunay;
pub use grid::{
    cylinder, cylinder_with, planar_grid, planar_grid_with, prism, prism_with, torus, torus_with,
};
pub use irregular::bipyramid;
#[cfg(feature = "rand")]
pub use irregular::irregular_sphere;
pub use jitter::Jitter;
pub use loop_subdivision::loop_subdivide;
pub use sphere::{
    MAX_ICOSPHERE_LEVEL, ellipsoid, ellipsoid_with, icosphere, icosphere_with, uv_sphere,
    uv_sphere_with,
};

use crate::{MeshError, TriMesh};
use dg_core::{Real, Vector3, lit, to_f64};

/// Checks that a scalar parameter is finite and positive.
pub(crate) fn positive<T: Real>(name: &'static str, value: T) -> Result<f64, MeshError> {
    let v = to_f64(value);
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(MeshError::InvalidParameter {
            name,
            value: v,
            expected: "a finite number > 0",
        })
    }
}

/// Checks that a count is at least `min` and at most `max`.
pub(crate) fn count_in(
    name: &'static str,
    value: usize,
    min: usize,
    max: usize,
    expected: &'static str,
) -> Result<usize, MeshError> {
    if (min..=max).contains(&value) {
        Ok(value)
    } else {
        Err(MeshError::InvalidParameter {
            name,
            value: value as f64,
            expected,
        })
    }
}

/// Largest number of vertices a grid generator makes (`2^26`, about 67 million), so that a
/// typo in a resolution gives an error instead of exhausting memory.
pub const MAX_GENERATED_VERTICES: usize = 1 << 26;

/// Checks the vertex count `n` of a grid generator.
pub(crate) fn total_in(n: usize) -> Result<usize, MeshError> {
    if n <= MAX_GENERATED_VERTICES {
        Ok(n)
    } else {
        Err(MeshError::InvalidParameter {
            name: "resolution",
            value: n as f64,
            expected: "at most 2^26 vertices in total",
        })
    }
}

/// Rounds `f64` positions to `T` and builds the mesh.
pub(crate) fn build<T: Real>(
    points: &[[f64; 3]],
    faces: Vec<[u32; 3]>,
) -> Result<TriMesh<T>, MeshError> {
    let positions = points
        .iter()
        .map(|p| Vector3::new(lit(p[0]), lit(p[1]), lit(p[2])))
        .collect();
    TriMesh::try_new(positions, faces)
}
