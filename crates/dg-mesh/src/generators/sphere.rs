//! Spheres and ellipsoids.

use super::jitter::place_without_folds;
use super::{Jitter, build, count_in, positive, total_in};
use crate::{MeshError, TriMesh};
use dg_core::Real;
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

/// Multiplicative hash of an edge key `(min << 32) | max` (the keys are distinct integers, so
/// a single multiply spreads them well; SipHash would dominate the subdivision time).
#[derive(Default)]
struct EdgeKeyHasher(u64);

impl Hasher for EdgeKeyHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0 ^ u64::from(b)).wrapping_mul(0x100_0000_01b3);
        }
    }
    fn write_u64(&mut self, key: u64) {
        self.0 = key.wrapping_mul(0x9E37_79B9_7F4A_7C15).rotate_left(29);
    }
}

/// Points and faces before conversion to a mesh.
type RawMesh = (Vec<[f64; 3]>, Vec<[u32; 3]>);

/// Largest icosphere level accepted (level 10 has 20 971 520 faces).
pub const MAX_ICOSPHERE_LEVEL: u32 = 10;

fn normalize(p: [f64; 3]) -> [f64; 3] {
    let n = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
    [p[0] / n, p[1] / n, p[2] / n]
}

/// Unit icosphere vertices (on the unit sphere) and faces at `level`.
fn unit_icosphere(level: u32) -> RawMesh {
    let t = (1.0 + 5f64.sqrt()) / 2.0;
    let mut points: Vec<[f64; 3]> = [
        [-1.0, t, 0.0],
        [1.0, t, 0.0],
        [-1.0, -t, 0.0],
        [1.0, -t, 0.0],
        [0.0, -1.0, t],
        [0.0, 1.0, t],
        [0.0, -1.0, -t],
        [0.0, 1.0, -t],
        [t, 0.0, -1.0],
        [t, 0.0, 1.0],
        [-t, 0.0, -1.0],
        [-t, 0.0, 1.0],
    ]
    .into_iter()
    .map(normalize)
    .collect();
    let mut faces: Vec<[u32; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..level {
        let mut midpoint: HashMap<u64, u32, BuildHasherDefault<EdgeKeyHasher>> =
            HashMap::with_capacity_and_hasher(faces.len() * 3 / 2, Default::default());
        let mut mid = |a: u32, b: u32, points: &mut Vec<[f64; 3]>| -> u32 {
            let key = (u64::from(a.min(b)) << 32) | u64::from(a.max(b));
            *midpoint.entry(key).or_insert_with(|| {
                let (p, q) = (points[a as usize], points[b as usize]);
                points.push(normalize([
                    (p[0] + q[0]) * 0.5,
                    (p[1] + q[1]) * 0.5,
                    (p[2] + q[2]) * 0.5,
                ]));
                (points.len() - 1) as u32
            })
        };
        let mut next = Vec::with_capacity(faces.len() * 4);
        for &[a, b, c] in &faces {
            let ab = mid(a, b, &mut points);
            let bc = mid(b, c, &mut points);
            let ca = mid(c, a, &mut points);
            next.extend_from_slice(&[[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        faces = next;
    }
    (points, faces)
}

/// Unit icosphere with jitter: each vertex moves in its tangent plane by up to
/// `amplitude × (icosphere edge length)` per tangent direction, then is projected back.
fn jittered_unit_icosphere(level: u32, jitter: &Jitter) -> Result<RawMesh, MeshError> {
    count_in(
        "level",
        level as usize,
        0,
        MAX_ICOSPHERE_LEVEL as usize,
        "an icosphere level in 0..=10",
    )?;
    let (points, faces) = unit_icosphere(level);
    if jitter.checked_amplitude()? == 0.0 {
        return Ok((points, faces));
    }
    let samples = jitter.samples(points.len())?;
    // Edge length of the level: the icosahedron's 1.0515 halves (roughly) per level.
    let h = 1.0514622242382672 / f64::from(1u32 << level);
    let placed = place_without_folds(points.len(), &faces, |i, s| {
        let p = points[i];
        // Tangent frame: e1 = normalised (p × axis) with the axis least aligned with p.
        let axis = if p[0].abs() < 0.5 {
            [1.0, 0.0, 0.0]
        } else {
            [0.0, 1.0, 0.0]
        };
        let e1 = normalize([
            p[1] * axis[2] - p[2] * axis[1],
            p[2] * axis[0] - p[0] * axis[2],
            p[0] * axis[1] - p[1] * axis[0],
        ]);
        let e2 = [
            p[1] * e1[2] - p[2] * e1[1],
            p[2] * e1[0] - p[0] * e1[2],
            p[0] * e1[1] - p[1] * e1[0],
        ];
        let [a, b] = samples[i];
        let (a, b) = (a * h * s, b * h * s);
        if s == 0.0 {
            return p;
        }
        normalize([
            p[0] + a * e1[0] + b * e2[0],
            p[1] + a * e1[1] + b * e2[1],
            p[2] + a * e1[2] + b * e2[2],
        ])
    });
    Ok((placed, faces))
}

/// Icosphere of the given radius: the icosahedron, split `level` times 1-to-4 at edge
/// midpoints, every new vertex projected onto the sphere.
///
/// `10·4^level + 2` vertices, `20·4^level` faces; every vertex lies on the sphere.
///
/// # Errors
/// [`MeshError::InvalidParameter`] if `level > 10` or `radius` is not finite and positive.
///
/// # Example
/// ```
/// let s = dg_mesh::generators::icosphere::<f32>(1, 2.0)?;
/// assert_eq!((s.n_vertices(), s.n_faces()), (42, 80));
/// # Ok::<(), dg_mesh::MeshError>(())
/// ```
pub fn icosphere<T: Real>(level: u32, radius: T) -> Result<TriMesh<T>, MeshError> {
    icosphere_with(level, radius, &Jitter::none())
}

/// [`icosphere`] with vertices jittered within the sphere (tangent displacement of up to
/// `amplitude` edge lengths, projected back radially).
///
/// # Errors
/// As [`icosphere`], and for an amplitude outside `[0, 0.45]`.
pub fn icosphere_with<T: Real>(
    level: u32,
    radius: T,
    jitter: &Jitter,
) -> Result<TriMesh<T>, MeshError> {
    let r = positive("radius", radius)?;
    let (points, faces) = jittered_unit_icosphere(level, jitter)?;
    let points: Vec<[f64; 3]> = points.iter().map(|p| p.map(|x| x * r)).collect();
    build(&points, faces)
}

/// Ellipsoid `x²/a² + y²/b² + z²/c² = 1`: the unit icosphere of `level` scaled by
/// `radii = (a, b, c)`.
///
/// # Errors
/// [`MeshError::InvalidParameter`] for a level above 10 or a radius that is not finite and
/// positive.
pub fn ellipsoid<T: Real>(radii: [T; 3], level: u32) -> Result<TriMesh<T>, MeshError> {
    ellipsoid_with(radii, level, &Jitter::none())
}

/// [`ellipsoid`] with vertices jittered within the surface (the unit sphere is jittered
/// as in [`icosphere_with`], then scaled).
///
/// # Errors
/// As [`ellipsoid`], and for an amplitude outside `[0, 0.45]`.
pub fn ellipsoid_with<T: Real>(
    radii: [T; 3],
    level: u32,
    jitter: &Jitter,
) -> Result<TriMesh<T>, MeshError> {
    let a = positive("radii[0]", radii[0])?;
    let b = positive("radii[1]", radii[1])?;
    let c = positive("radii[2]", radii[2])?;
    let (unit, faces) = jittered_unit_icosphere(level, jitter)?;
    // A linear map with positive determinant keeps every triangle's orientation, so the
    // sphere's fold repair carries over.
    let points: Vec<[f64; 3]> = unit
        .iter()
        .map(|p| [p[0] * a, p[1] * b, p[2] * c])
        .collect();
    build(&points, faces)
}

/// Latitude–longitude sphere: `n_lon` vertices on each of `n_lat − 1` rings of equal polar
/// angle steps, plus one vertex at each pole; `n_lon (n_lat − 1) + 2` vertices and
/// `2 n_lon (n_lat − 1)` faces.
///
/// Vertex `0` is the north pole `(0, 0, r)`, then the rings from north to south (azimuth
/// `φ_i = 2πi/n_lon`), and last the south pole.
///
/// # Errors
/// [`MeshError::InvalidParameter`] if `n_lon < 3`, `n_lat < 2`, or the radius is not finite
/// and positive.
pub fn uv_sphere<T: Real>(n_lon: usize, n_lat: usize, radius: T) -> Result<TriMesh<T>, MeshError> {
    uv_sphere_with(n_lon, n_lat, radius, &Jitter::none())
}

/// [`uv_sphere`] with the ring vertices jittered in `(θ, φ)` by up to `amplitude` grid steps
/// (the poles stay fixed).
///
/// # Errors
/// As [`uv_sphere`], and for an amplitude outside `[0, 0.45]`.
pub fn uv_sphere_with<T: Real>(
    n_lon: usize,
    n_lat: usize,
    radius: T,
    jitter: &Jitter,
) -> Result<TriMesh<T>, MeshError> {
    let r = positive("radius", radius)?;
    count_in("n_lon", n_lon, 3, 1 << 15, "at least 3 (and at most 32768)")?;
    count_in("n_lat", n_lat, 2, 1 << 15, "at least 2 (and at most 32768)")?;
    total_in(n_lon * (n_lat - 1) + 2)?;
    let rings = n_lat - 1;
    let n = n_lon * rings + 2;
    let south = (n - 1) as u32;
    let ring = |j: usize, i: usize| (1 + j * n_lon + (i % n_lon)) as u32;
    let mut faces = Vec::with_capacity(2 * n_lon * rings);
    for i in 0..n_lon {
        faces.push([0, ring(0, i), ring(0, i + 1)]);
    }
    for j in 0..rings - 1 {
        for i in 0..n_lon {
            let (a, b, c, d) = (
                ring(j, i),
                ring(j + 1, i),
                ring(j + 1, i + 1),
                ring(j, i + 1),
            );
            faces.push([a, b, c]);
            faces.push([a, c, d]);
        }
    }
    for i in 0..n_lon {
        faces.push([south, ring(rings - 1, i + 1), ring(rings - 1, i)]);
    }
    let samples = jitter.samples(n)?;
    let (dt, dp) = (
        std::f64::consts::PI / n_lat as f64,
        std::f64::consts::TAU / n_lon as f64,
    );
    let points = place_without_folds(n, &faces, |v, s| {
        if v == 0 {
            return [0.0, 0.0, r];
        }
        if v == n - 1 {
            return [0.0, 0.0, -r];
        }
        let (j, i) = ((v - 1) / n_lon, (v - 1) % n_lon);
        let theta = (j + 1) as f64 * dt + samples[v][0] * dt * s;
        let phi = i as f64 * dp + samples[v][1] * dp * s;
        [
            r * theta.sin() * phi.cos(),
            r * theta.sin() * phi.sin(),
            r * theta.cos(),
        ]
    });
    build(&points, faces)
}
