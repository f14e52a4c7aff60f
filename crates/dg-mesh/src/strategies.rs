//! [proptest] strategies for property tests on meshes (feature `proptest`): meshes that
//! sample analytic surfaces of `dg_core` (with the surface, for its closed forms), jittered
//! planes, and relabellings that must change nothing but the labels. dg-mesh's own property
//! tests use these.
//!
//! A user's property test: on any sampled sphere, every vertex is on the sphere.
//!
//! ```
//! use dg_mesh::strategies::sphere_mesh;
//! use proptest::prelude::*;
//!
//! proptest!(ProptestConfig::with_cases(8), |((mesh, sphere) in sphere_mesh::<f64>())| {
//!     for p in mesh.positions() {
//!         prop_assert!(((p - sphere.center).norm() - sphere.radius).abs() < 1e-12 * sphere.radius);
//!     }
//! });
//! ```

use dg_core::{Real, Sphere, Torus, Vector3, lit};
use proptest::prelude::*;

use crate::generators::{self, Jitter};
use crate::{MeshError, TriMesh};

/// An irregular sphere mesh (the convex hull of 100–2,000 random points of the sphere) of
/// radius in `[0.1, 10)` about the origin, with the sphere it samples.
pub fn sphere_mesh<T: Real>() -> impl Strategy<Value = (TriMesh<T>, Sphere<T>)> {
    (100usize..2000, any::<u64>(), 0.1..10.0f64).prop_map(|(n, seed, r)| {
        let mesh = generators::irregular_sphere(n, seed, lit::<T>(r))
            .expect("the parameters are in range");
        (mesh, Sphere::new(Vector3::zeros(), lit(r)))
    })
}

/// A jittered grid torus about the z axis (major radius in `[1, 5)`, minor 20–60% of it,
/// 12–40 × 6–20 vertices, jitter up to 0.3 cells), with the torus it samples.
pub fn torus_mesh<T: Real>() -> impl Strategy<Value = (TriMesh<T>, Torus<T>)> {
    (
        1.0..5.0f64,
        0.2..0.6f64,
        12usize..40,
        6usize..20,
        0.0..0.3f64,
        any::<u64>(),
    )
        .prop_map(|(big, ratio, nu, nv, amplitude, seed)| {
            let (big, small) = (lit::<T>(big), lit::<T>(big * ratio));
            let mesh = generators::torus_with(big, small, nu, nv, &Jitter::new(amplitude, seed))
                .expect("the parameters are in range");
            (mesh, Torus::new(Vector3::zeros(), big, small))
        })
}

/// A jittered planar grid of `[0, 1]²` (4–30 vertices a side, jitter up to 0.3 cells).
pub fn plane_mesh<T: Real>() -> impl Strategy<Value = TriMesh<T>> {
    (4usize..30, 4usize..30, 0.0..0.3f64, any::<u64>()).prop_map(|(nx, ny, amplitude, seed)| {
        generators::planar_grid_with(nx, ny, T::one(), T::one(), &Jitter::new(amplitude, seed))
            .expect("the parameters are in range")
    })
}

/// A relabelling of a mesh: a vertex permutation (seeded), a rotation of each face's corner
/// order and a reversal of the face order. Applied with [`Relabelling::apply`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Relabelling {
    seed: u64,
    rotations: Vec<usize>,
}

/// Any [`Relabelling`].
pub fn relabelling() -> impl Strategy<Value = Relabelling> {
    (any::<u64>(), proptest::collection::vec(0usize..3, 1..8))
        .prop_map(|(seed, rotations)| Relabelling { seed, rotations })
}

impl Relabelling {
    /// The relabelled mesh and the vertex permutation (`perm[old] = new`).
    ///
    /// # Errors
    /// None for a valid mesh (the result is the same mesh under other labels); the `Result`
    /// is the one of [`TriMesh::try_new`].
    pub fn apply<T: Real>(&self, mesh: &TriMesh<T>) -> Result<(TriMesh<T>, Vec<u32>), MeshError> {
        let n = mesh.n_vertices();
        // Fisher–Yates with a linear congruential generator: deterministic from the seed.
        let mut perm: Vec<u32> = (0..n as u32).collect();
        let mut state = self.seed;
        for i in (1..n).rev() {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            perm.swap(i, (state >> 33) as usize % (i + 1));
        }
        let mut positions = vec![Vector3::zeros(); n];
        for (old, &new) in perm.iter().enumerate() {
            positions[new as usize] = mesh.positions()[old];
        }
        let mut faces: Vec<[u32; 3]> = mesh
            .faces()
            .iter()
            .enumerate()
            .map(|(i, f)| {
                let r = self.rotations[i % self.rotations.len()];
                let g = f.map(|v| perm[v as usize]);
                [g[r], g[(r + 1) % 3], g[(r + 2) % 3]]
            })
            .collect();
        faces.reverse();
        Ok((TriMesh::try_new(positions, faces)?, perm))
    }
}
