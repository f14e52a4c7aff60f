//! Sampling the mesh (paper §5): regular sampling of every triangle (RS), Poisson disk sampling
//! over the surface (PS, in `sampling/poisson.rs`, behind the default `rand` feature), and the
//! reconstructed fine mesh of Fig. 2.

use std::collections::HashMap;

use dg_core::{Real, Vector3, from_usize};
use dg_mesh::{FaceId, SurfacePoint, TriMesh, VertexId};

#[cfg(feature = "rand")]
mod poisson;
#[cfg(feature = "rand")]
pub use poisson::{PoissonOptions, PoissonSamples, PoissonTarget, poisson_disk_samples};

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
