//! Sampling the mesh (paper §5): regular sampling of every triangle (RS), Poisson disk sampling
//! over the surface (PS), and the reconstructed fine mesh of Fig. 2.

use std::collections::HashMap;

use dg_core::{Real, Vector3, from_usize, lit, to_f64};
use dg_mesh::{FaceId, SurfacePoint, TriMesh, VertexId};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::BlendError;
use crate::blend::VertexPatch;
use crate::evaluator::SurfaceEvaluator;

fn check_subdivisions(k: usize) -> Result<(), BlendError> {
    if (1..=1024).contains(&k) {
        Ok(())
    } else {
        Err(BlendError::InvalidParameter {
            name: "subdivisions",
            value: k as f64,
            expected: "an integer in 1..=1024",
        })
    }
}

/// The weights `(i, j, l)/k`, `i + j + l = k`, of the regular grid of one triangle, in the
/// order `j` (weight of corner 1) then `l` (corner 2); corner weights are exact.
fn grid_bary<T: Real>(k: usize, j: usize, l: usize) -> [T; 3] {
    let kk = from_usize::<T>(k);
    let b1 = from_usize::<T>(j) / kk;
    let b2 = from_usize::<T>(l) / kk;
    let b0 = from_usize::<T>(k - j - l) / kk;
    [b0, b1, b2]
}

/// Regular sampling (RS): every face tessellated by a regular grid with `k` subdivisions per
/// edge, `(k+1)(k+2)/2` points per face (points on edges and vertices appear once per face that
/// contains them).
///
/// # Errors
/// [`BlendError::InvalidParameter`] unless `1 ≤ k ≤ 1024`.
///
/// # Example
/// ```
/// let mesh = dg_mesh::generators::icosphere::<f64>(0, 1.0)?;
/// let points = mesh_blend::regular_samples(&mesh, 3)?;
/// assert_eq!(points.len(), 20 * 10);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn regular_samples<T: Real>(
    mesh: &TriMesh<T>,
    k: usize,
) -> Result<Vec<SurfacePoint<T>>, BlendError> {
    check_subdivisions(k)?;
    let mut out = Vec::with_capacity(mesh.n_faces() * (k + 1) * (k + 2) / 2);
    for f in 0..mesh.n_faces() {
        for j in 0..=k {
            for l in 0..=(k - j) {
                out.push(SurfacePoint {
                    face: FaceId(f as u32),
                    bary: grid_bary(k, j, l),
                });
            }
        }
    }
    Ok(out)
}

/// How many Poisson disk samples to draw.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PoissonTarget {
    /// About this many points: the radius starts at `sqrt(A / (2 n))` (A the mesh area) and
    /// shrinks by 10% whenever the dart throwing saturates, until `n` points are accepted.
    Count(usize),
    /// Every pair of points at least this far apart (3D distance); darts are thrown until
    /// `max_failures` consecutive rejections.
    Radius(f64),
}

/// Options of [`poisson_disk_samples`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoissonOptions {
    /// Count or radius.
    pub target: PoissonTarget,
    /// Seed of the deterministic random generator (ChaCha8).
    pub seed: u64,
    /// Consecutive rejected darts after which the sampling is considered saturated.
    pub max_failures: usize,
}

impl Default for PoissonOptions {
    fn default() -> Self {
        Self {
            target: PoissonTarget::Count(1000),
            seed: 0,
            max_failures: 1000,
        }
    }
}

/// Poisson disk samples and the radius they respect.
#[derive(Debug, Clone, PartialEq)]
pub struct PoissonSamples<T: Real> {
    /// The accepted points, sorted by face (acceptance order within a face), which is the
    /// cache-friendly order for evaluation.
    pub points: Vec<SurfacePoint<T>>,
    /// Every pair of points is at least this far apart (3D Euclidean distance on the mesh).
    pub radius: f64,
}

/// Poisson disk sampling (PS) by dart throwing: faces chosen with probability proportional to
/// area, uniform points inside them, rejection of any dart closer than the radius to an accepted
/// point (3D distance, spatial hash with cells of the radius). Deterministic for a given seed.
///
/// # Errors
/// [`BlendError::InvalidParameter`] for a count of 0, a non-positive or non-finite radius,
/// `max_failures = 0`, or a mesh of zero area.
///
/// # Example
/// ```
/// use mesh_blend::{poisson_disk_samples, PoissonOptions, PoissonTarget};
/// let mesh = dg_mesh::generators::icosphere::<f64>(2, 1.0)?;
/// let opts = PoissonOptions { target: PoissonTarget::Count(200), seed: 7, ..Default::default() };
/// let s = poisson_disk_samples(&mesh, &opts)?;
/// assert_eq!(s.points.len(), 200);
/// assert_eq!(s, poisson_disk_samples(&mesh, &opts)?); // deterministic
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn poisson_disk_samples<T: Real>(
    mesh: &TriMesh<T>,
    options: &PoissonOptions,
) -> Result<PoissonSamples<T>, BlendError> {
    if options.max_failures == 0 {
        return Err(BlendError::InvalidParameter {
            name: "max_failures",
            value: 0.0,
            expected: "at least 1",
        });
    }
    // Cumulative face areas (f64 for the sampling decisions).
    let mut cumulative = Vec::with_capacity(mesh.n_faces());
    let mut total = 0.0;
    for f in 0..mesh.n_faces() {
        let a = to_f64(mesh.face_area(FaceId(f as u32)));
        total += if a.is_finite() { a } else { 0.0 };
        cumulative.push(total);
    }
    if !(total > 0.0 && total.is_finite()) {
        return Err(BlendError::InvalidParameter {
            name: "mesh area",
            value: total,
            expected: "a positive finite area",
        });
    }
    let (mut radius, count) = match options.target {
        PoissonTarget::Count(n) if n > 0 => ((total / (2.0 * n as f64)).sqrt(), Some(n)),
        PoissonTarget::Count(n) => {
            return Err(BlendError::InvalidParameter {
                name: "count",
                value: n as f64,
                expected: "at least 1",
            });
        }
        PoissonTarget::Radius(r) if r > 0.0 && r.is_finite() => (r, None),
        PoissonTarget::Radius(r) => {
            return Err(BlendError::InvalidParameter {
                name: "radius",
                value: r,
                expected: "a finite number > 0",
            });
        }
    };
    let mut rng = ChaCha8Rng::seed_from_u64(options.seed);
    let mut points: Vec<SurfacePoint<T>> = Vec::new();
    let mut positions: Vec<[f64; 3]> = Vec::new();
    'outer: loop {
        let mut grid: HashMap<[i64; 3], Vec<usize>> = HashMap::new();
        let cell = |p: &[f64; 3]| p.map(|x| (x / radius).floor() as i64);
        for (i, p) in positions.iter().enumerate() {
            grid.entry(cell(p)).or_default().push(i);
        }
        let mut failures = 0;
        while failures < options.max_failures {
            if count.is_some_and(|n| points.len() >= n) {
                break 'outer;
            }
            let u: f64 = rng.r#gen::<f64>() * total;
            let f = cumulative
                .partition_point(|&c| c <= u)
                .min(mesh.n_faces() - 1);
            let (mut a, mut b): (f64, f64) = (rng.r#gen(), rng.r#gen());
            if a + b > 1.0 {
                (a, b) = (1.0 - a, 1.0 - b);
            }
            let face = FaceId(f as u32);
            let bary = [lit::<T>(1.0 - a - b), lit::<T>(a), lit::<T>(b)];
            let x = SurfacePoint { face, bary }.position(mesh);
            let q = [to_f64(x.x), to_f64(x.y), to_f64(x.z)];
            let c = cell(&q);
            let mut ok = true;
            'search: for dx in -1..=1 {
                for dy in -1..=1 {
                    for dz in -1..=1 {
                        if let Some(list) = grid.get(&[c[0] + dx, c[1] + dy, c[2] + dz]) {
                            for &i in list {
                                let p = &positions[i];
                                let d2 = (0..3).map(|k| (p[k] - q[k]).powi(2)).sum::<f64>();
                                if d2 < radius * radius {
                                    ok = false;
                                    break 'search;
                                }
                            }
                        }
                    }
                }
            }
            if ok {
                failures = 0;
                grid.entry(c).or_default().push(positions.len());
                positions.push(q);
                points.push(SurfacePoint { face, bary });
            } else {
                failures += 1;
            }
        }
        if count.is_none() {
            break;
        }
        radius *= 0.9;
    }
    points.sort_by_key(|p| p.face);
    Ok(PoissonSamples { points, radius })
}

/// A fine mesh whose vertices are blended positions of a regular tessellation (paper Fig. 2).
#[derive(Debug, Clone)]
pub struct Reconstruction<T: Real> {
    /// The reconstructed mesh, `n_faces · k²` triangles, oriented like the input.
    pub mesh: TriMesh<T>,
    /// For each vertex of `mesh`, the point of the input mesh it was evaluated at.
    pub samples: Vec<SurfacePoint<T>>,
}

/// Tessellates every face with `k` subdivisions per edge, welds the samples shared by
/// neighbouring faces (mesh vertices by id, edge samples by edge and position along it), and
/// places every vertex at the evaluator's position (the blended surface for
/// [`Method::Smooth`](crate::Method::Smooth)). Positions are evaluated in parallel.
///
/// # Errors
/// [`BlendError::InvalidParameter`] unless `1 ≤ k ≤ 1024`; the first failing point's error if
/// a position cannot be evaluated; [`BlendError::Mesh`] if the result is not a valid mesh.
pub fn reconstruct_mesh<T: Real, P: VertexPatch<T>>(
    evaluator: &SurfaceEvaluator<'_, T, P>,
    k: usize,
) -> Result<Reconstruction<T>, BlendError> {
    check_subdivisions(k)?;
    let mesh = evaluator.mesh();
    let topo = mesh.topology();
    let mut samples: Vec<SurfacePoint<T>> = Vec::new();
    let mut vertex_index: HashMap<VertexId, u32> = HashMap::new();
    let mut edge_index: HashMap<(u32, usize), u32> = HashMap::new();
    let mut faces = Vec::with_capacity(mesh.n_faces() * k * k);
    let mut local = vec![0u32; (k + 1) * (k + 2) / 2];
    // Row-major index of (j, l), j + l ≤ k: row j starts after Σ_{r<j} (k + 1 − r) entries.
    let slot = |j: usize, l: usize| j * (k + 1) - (j * j.saturating_sub(1)) / 2 + l;
    for f in 0..mesh.n_faces() {
        let face = FaceId(f as u32);
        let fv = mesh.face_vertices(face);
        let edges = topo.face_edges(face);
        for j in 0..=k {
            for l in 0..=(k - j) {
                let i = k - j - l;
                let bary = grid_bary::<T>(k, j, l);
                let point = SurfacePoint { face, bary };
                let steps = [i, j, l];
                let zeros: Vec<usize> = (0..3).filter(|&c| steps[c] == 0).collect();
                let new_sample = |samples: &mut Vec<SurfacePoint<T>>| {
                    samples.push(point);
                    (samples.len() - 1) as u32
                };
                let id = match zeros.len() {
                    2 => {
                        let c = (0..3).find(|&c| steps[c] == k).expect("one full weight");
                        *vertex_index
                            .entry(fv[c])
                            .or_insert_with(|| new_sample(&mut samples))
                    }
                    1 => {
                        // On local edge e from corner e to corner e+1 (the zero corner is e+2).
                        let e = (zeros[0] + 1) % 3;
                        let [a, _] = topo.edge_vertices(edges[e]);
                        // Steps from the edge's first canonical vertex.
                        let from_a = if a == fv[e] {
                            steps[(e + 1) % 3]
                        } else {
                            steps[e]
                        };
                        *edge_index
                            .entry((edges[e].0, from_a))
                            .or_insert_with(|| new_sample(&mut samples))
                    }
                    _ => new_sample(&mut samples),
                };
                local[slot(j, l)] = id;
            }
        }
        // Grid triangles, oriented like the face: corner order (0, 1, 2) ↔ steps along
        // (j: towards corner 1, l: towards corner 2).
        for j in 0..k {
            for l in 0..(k - j) {
                let a = local[slot(j, l)];
                let b = local[slot(j + 1, l)];
                let c = local[slot(j, l + 1)];
                faces.push([a, b, c]);
                if j + l + 1 < k {
                    let d = local[slot(j + 1, l + 1)];
                    faces.push([b, d, c]);
                }
            }
        }
    }
    let positions = evaluator.geometry_batch(&samples, dg_core::Parallelism::Rayon);
    let positions = positions
        .into_iter()
        .map(|g| g.map(|g| g.position))
        .collect::<Result<Vec<Vector3<T>>, _>>()?;
    let mesh = TriMesh::try_new(positions, faces)?;
    Ok(Reconstruction { mesh, samples })
}
