//! Irregular closed test surfaces: a sphere through random points and a high-valence bipyramid.

#[cfg(feature = "rand")]
use std::collections::HashMap;

#[cfg(feature = "rand")]
use super::delaunay::triangulate;
use super::{build, count_in, positive};
use crate::{MeshError, TriMesh};
use dg_core::Real;
#[cfg(feature = "rand")]
use rand::{Rng, SeedableRng};
#[cfg(feature = "rand")]
use rand_chacha::ChaCha8Rng;

/// A sphere of radius `radius` triangulated through `n_points` seeded uniformly random points:
/// their convex hull (the spherical Delaunay triangulation), built by a stereographic
/// projection from the first point and a planar Delaunay triangulation of the others, the
/// edges of whose convex hull are coned to the first point.
///
/// The result is strongly irregular: valences from 3 up, short edges and slivers, the worst
/// case for vertex fits (vertex `0` is the projection pole, the rest in sampling order).
///
/// # Errors
/// [`MeshError::InvalidParameter`] unless `8 <= n_points <= 10⁷` and `radius` is finite and
/// positive; [`MeshError`] from validation if round-off broke the triangulation (not seen for
/// any seed in the tests).
///
/// # Example
/// ```
/// let m = dg_mesh::generators::irregular_sphere::<f64>(500, 3, 2.0)?;
/// assert_eq!(m.n_vertices(), 500);
/// assert_eq!(m.topology().euler_characteristic(), 2);
/// assert!(m.positions().iter().all(|p| (p.norm() - 2.0).abs() < 1e-14));
/// # Ok::<(), dg_mesh::MeshError>(())
/// ```
#[cfg(feature = "rand")]
pub fn irregular_sphere<T: Real>(
    n_points: usize,
    seed: u64,
    radius: T,
) -> Result<TriMesh<T>, MeshError> {
    let r = positive("radius", radius)?;
    count_in("n_points", n_points, 8, 10_000_000, "between 8 and 10^7")?;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut unit: Vec<[f64; 3]> = Vec::with_capacity(n_points);
    while unit.len() < n_points {
        // Uniform on the sphere: z uniform in [−1, 1], azimuth uniform (Archimedes).
        let z: f64 = rng.gen_range(-1.0..1.0);
        let phi: f64 = rng.gen_range(0.0..std::f64::consts::TAU);
        let rho = (1.0 - z * z).max(0.0).sqrt();
        unit.push([rho * phi.cos(), rho * phi.sin(), z]);
    }
    // Rotate the first point to the north pole (a reflection-free rotation about the axis
    // n × p), project the others from it.
    let p0 = unit[0];
    let rotate = rotation_to_north(p0);
    let rotated: Vec<[f64; 3]> = unit.iter().map(|p| rotate(*p)).collect();
    let plane: Vec<[f64; 2]> = rotated[1..]
        .iter()
        .map(|p| {
            let d = (1.0 - p[2]).max(f64::MIN_POSITIVE);
            [p[0] / d, p[1] / d]
        })
        .collect();
    let mut faces: Vec<[u32; 3]> = Vec::with_capacity(2 * n_points);
    // Seen from +z the plane looks at the sphere from inside: flip to face outwards.
    for t in triangulate(&plane) {
        faces.push([t[0] + 1, t[2] + 1, t[1] + 1]);
    }
    // The boundary edges of the planar triangulation, coned to the pole.
    let mut directed: HashMap<(u32, u32), ()> = HashMap::with_capacity(3 * faces.len());
    for f in &faces {
        for k in 0..3 {
            directed.insert((f[k], f[(k + 1) % 3]), ());
        }
    }
    let mut boundary: Vec<(u32, u32)> = directed
        .keys()
        .filter(|(a, b)| !directed.contains_key(&(*b, *a)))
        .copied()
        .collect();
    boundary.sort_unstable();
    for (a, b) in boundary {
        faces.push([b, a, 0]);
    }
    let points: Vec<[f64; 3]> = unit
        .iter()
        .map(|p| [p[0] * r, p[1] * r, p[2] * r])
        .collect();
    build(&points, faces)
}

/// The rotation taking the unit vector `p` to `(0, 0, 1)` (identity-like at the pole, a
/// half-turn about the x-axis at the south pole).
#[cfg(feature = "rand")]
fn rotation_to_north(p: [f64; 3]) -> impl Fn([f64; 3]) -> [f64; 3] {
    // Rodrigues with axis k = p × z / |p × z| and angle acos(p·z).
    let (c, k) = {
        let k = [p[1], -p[0], 0.0];
        let s = (k[0] * k[0] + k[1] * k[1]).sqrt();
        if s < 1e-12 {
            (p[2].signum(), [1.0, 0.0, 0.0])
        } else {
            (p[2], [k[0] / s, k[1] / s, 0.0])
        }
    };
    let s = (1.0 - c * c).max(0.0).sqrt();
    move |v: [f64; 3]| {
        let kv = [
            k[1] * v[2] - k[2] * v[1],
            k[2] * v[0] - k[0] * v[2],
            k[0] * v[1] - k[1] * v[0],
        ];
        let kd = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
        std::array::from_fn(|i| v[i] * c + kv[i] * s + k[i] * kd * (1.0 - c))
    }
}

/// A closed bipyramid: `valence` vertices on the unit circle in `z = 0` (vertices
/// `0..valence`) and two apexes `(0, 0, ±height)` (vertices `valence`, `valence + 1`), each of
/// valence `valence`; rim vertices have valence 4. The high-valence stress case of the vertex
/// charts and fits (a rim vertex has the whole rim in its 2-ring).
///
/// # Errors
/// [`MeshError::InvalidParameter`] unless `3 <= valence <= 10⁷` and `height` is finite and
/// positive.
///
/// # Example
/// ```
/// let m = dg_mesh::generators::bipyramid::<f64>(4000, 0.5)?;
/// assert_eq!(m.topology().vertex_fan(dg_mesh::VertexId(4000)).len(), 4000);
/// assert_eq!(m.topology().genus(), Some(0));
/// # Ok::<(), dg_mesh::MeshError>(())
/// ```
pub fn bipyramid<T: Real>(valence: usize, height: T) -> Result<TriMesh<T>, MeshError> {
    let h = positive("height", height)?;
    let n = count_in("valence", valence, 3, 10_000_000, "between 3 and 10^7")?;
    let mut points: Vec<[f64; 3]> = (0..n)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            [a.cos(), a.sin(), 0.0]
        })
        .collect();
    points.push([0.0, 0.0, h]);
    points.push([0.0, 0.0, -h]);
    let (top, bottom) = (n as u32, n as u32 + 1);
    let mut faces = Vec::with_capacity(2 * n);
    for k in 0..n as u32 {
        let next = (k + 1) % n as u32;
        faces.push([k, next, top]);
        faces.push([next, k, bottom]);
    }
    build(&points, faces)
}
