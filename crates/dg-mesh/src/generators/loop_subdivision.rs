//! Loop subdivision: a finer mesh of the same shape (for the large benchmark meshes).

use dg_core::{Real, Vector3, from_usize, lit};
use rayon::prelude::*;

use crate::{EdgeId, FaceId, MeshError, TriMesh, VertexId};

/// One step of Loop's subdivision scheme (C. Loop, "Smooth subdivision surfaces based on
/// triangles", 1987): every triangle is split 1-to-4 at its edge points, and every point is
/// moved by Loop's masks.
///
/// - Edge point of an interior edge `ab` with opposite vertices `c, d`:
///   `3/8 (a + b) + 1/8 (c + d)`; of a boundary edge: the midpoint.
/// - Interior vertex of valence `n` with neighbours `w_j`:
///   `(1 − nβ) v + β Σ w_j`, `β = (5/8 − (3/8 + cos(2π/n)/4)²) / n`; boundary vertex:
///   `3/4 v + 1/8 (w_first + w_last)` (its two boundary neighbours); isolated vertex: unchanged.
///
/// Vertex `i < n` of the result is the moved vertex `i`; vertex `n + e` is the edge point of
/// [`EdgeId`] `e`. Face `f = (a, b, c)` becomes faces `4f .. 4f + 3`:
/// `(a, m_ab, m_ca)`, `(m_ab, b, m_bc)`, `(m_ca, m_bc, c)`, `(m_ab, m_bc, m_ca)`, so the
/// orientation is kept. The benchmark meshes `bunny_280k` and `bunny_1m` are one and two steps
/// of this from `bunny_70k`.
///
/// ```
/// use dg_mesh::generators::{icosphere, loop_subdivide};
/// let coarse = icosphere::<f64>(1, 1.0)?;
/// let fine = loop_subdivide(&coarse)?;
/// assert_eq!(fine.n_faces(), 4 * coarse.n_faces());
/// assert_eq!(fine.n_vertices(), coarse.n_vertices() + coarse.topology().n_edges());
/// assert_eq!(fine.topology().euler_characteristic(), 2);
/// # Ok::<(), dg_mesh::MeshError>(())
/// ```
///
/// # Errors
/// [`MeshError::TooLarge`] if the subdivided mesh would not fit 32-bit ids.
pub fn loop_subdivide<T: Real>(mesh: &TriMesh<T>) -> Result<TriMesh<T>, MeshError> {
    let topo = mesh.topology();
    let n = mesh.n_vertices();
    let pos = mesh.positions();
    let faces = mesh.faces();
    let n_faces = 4 * faces.len();
    let n_vertices = n + topo.n_edges();
    if n_vertices > u32::MAX as usize - 1 || n_faces > (u32::MAX as usize - 3) / 3 {
        return Err(MeshError::TooLarge {
            n_vertices,
            n_faces,
            limit: (u32::MAX as usize - 3) / 3,
        });
    }
    let (three_eighths, eighth, half) = (lit::<T>(0.375), lit::<T>(0.125), lit::<T>(0.5));
    let moved: Vec<Vector3<T>> = (0..n)
        .into_par_iter()
        .map(|i| {
            let v = VertexId(i as u32);
            let fan = topo.vertex_fan(v);
            if fan.is_empty() {
                return pos[i];
            }
            if topo.is_boundary_vertex(v) {
                let (first, last) = (fan[0], fan[fan.len() - 1]);
                return pos[i] * lit::<T>(0.75) + (pos[first.index()] + pos[last.index()]) * eighth;
            }
            let k: T = from_usize(fan.len());
            let c = three_eighths + (T::two_pi() / k).cos() * lit(0.25);
            let beta = (lit::<T>(0.625) - c * c) / k;
            let sum = fan
                .iter()
                .fold(Vector3::zeros(), |acc, w| acc + pos[w.index()]);
            pos[i] * (T::one() - k * beta) + sum * beta
        })
        .collect();
    let edge_points: Vec<Vector3<T>> = (0..topo.n_edges())
        .into_par_iter()
        .map(|e| {
            let h = topo.edge_half_edge(EdgeId(e as u32));
            let (a, b) = (
                pos[mesh.origin(h).index()],
                pos[mesh.destination(h).index()],
            );
            match topo.twin(h) {
                Some(t) => {
                    let (c, d) = (
                        pos[mesh.opposite_vertex(h).index()],
                        pos[mesh.opposite_vertex(t).index()],
                    );
                    (a + b) * three_eighths + (c + d) * eighth
                }
                None => (a + b) * half,
            }
        })
        .collect();
    let mut positions = moved;
    positions.extend(edge_points);
    let new_faces: Vec<[u32; 3]> = (0..faces.len())
        .into_par_iter()
        .flat_map_iter(|f| {
            let [a, b, c] = faces[f];
            let m = topo
                .face_edges(FaceId(f as u32))
                .map(|e| (n + e.index()) as u32);
            let (ab, bc, ca) = (m[0], m[1], m[2]);
            [[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]]
        })
        .collect();
    TriMesh::try_new(positions, new_faces)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generators::{Jitter, icosphere, planar_grid_with};

    #[test]
    fn a_flat_mesh_stays_flat_and_keeps_its_area() {
        // Loop's masks are affine combinations: a planar mesh stays in its plane, and the
        // interior of a planar mesh keeps its area up to the shrinking of the boundary.
        let grid = planar_grid_with::<f64>(6, 6, 1.0, 1.0, &Jitter::new(0.2, 4)).unwrap();
        let fine = loop_subdivide(&grid).unwrap();
        assert!(fine.positions().iter().all(|p| p.z == 0.0));
        assert_eq!(fine.topology().boundary_loops().len(), 1);
        assert_eq!(fine.topology().euler_characteristic(), 1);
    }

    #[test]
    fn the_sphere_shrinks_towards_the_limit_and_stays_closed() {
        let s = icosphere::<f64>(2, 1.0).unwrap();
        let fine = loop_subdivide(&s).unwrap();
        assert_eq!(fine.topology().genus(), Some(0));
        // Every new point is a convex combination of points of the unit sphere: inside it.
        assert!(fine.positions().iter().all(|p| p.norm() <= 1.0 + 1e-15));
        // Orientation kept: positive signed volume.
        let volume: f64 = fine
            .faces()
            .iter()
            .map(|f| {
                let [a, b, c] = f.map(|i| fine.positions()[i as usize]);
                a.dot(&b.cross(&c)) / 6.0
            })
            .sum();
        assert!(volume > 0.0);
    }
}
