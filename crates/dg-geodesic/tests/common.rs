//! Shared helpers: test meshes, tolerances, small geometry.

#![allow(dead_code)]

use dg_core::{Real, Vector3, epsilon, lit, to_f64};
use dg_mesh::TriMesh;

/// Positions and faces of a mesh of the repository's `data/meshes`.
pub fn read_test_mesh(name: &str) -> (Vec<Vector3<f64>>, Vec<[u32; 3]>) {
    let (p, f) = dg_testdata::read_obj(&format!("meshes/{name}.obj"));
    (p.into_iter().map(Vector3::from).collect(), f)
}

/// Converts a mesh to another scalar type.
pub fn mesh_as<T: Real>(positions: &[Vector3<f64>], faces: &[[u32; 3]]) -> TriMesh<T> {
    let p = positions
        .iter()
        .map(|q| Vector3::new(lit::<T>(q.x), lit(q.y), lit(q.z)))
        .collect();
    TriMesh::try_new(p, faces.to_vec()).expect("valid mesh")
}

/// Bounding-box diagonal.
pub fn diagonal<T: Real>(mesh: &TriMesh<T>) -> f64 {
    let (lo, hi) = mesh.bounding_box();
    to_f64((hi - lo).norm())
}

/// Tolerances, all relative to a length scale of the mesh (usually its diagonal).
pub mod tol {
    use super::*;

    /// Round-off level for an exact computation: `c ε` with `c = 2^10` (window chains of a
    /// few hundred steps, each a handful of operations).
    pub fn exact<T: Real>(scale: f64) -> f64 {
        to_f64(epsilon::<T>()) * 1024.0 * scale
    }

    /// Agreement with the stored MMP reference: `1e-12 × scale` (both are exact; what is
    /// left is round-off of two different window chains).
    pub fn reference(scale: f64) -> f64 {
        1e-12 * scale
    }
}

/// Largest absolute difference of two slices (∞ if either has a NaN or one is infinite
/// where the other is not).
pub fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| {
            if x == y {
                0.0
            } else {
                let d = (x - y).abs();
                if d.is_nan() { f64::INFINITY } else { d }
            }
        })
        .fold(0.0, f64::max)
}

/// Dijkstra along edges (an upper bound of the geodesic distance).
pub fn dijkstra<T: Real>(mesh: &TriMesh<T>, source: usize) -> Vec<f64> {
    use std::cmp::Reverse;
    use std::collections::BinaryHeap;
    let n = mesh.n_vertices();
    let mut adj = vec![Vec::new(); n];
    for f in mesh.faces() {
        for i in 0..3 {
            let (a, b) = (f[i] as usize, f[(i + 1) % 3] as usize);
            let l = to_f64((mesh.positions()[a] - mesh.positions()[b]).norm());
            adj[a].push((b, l));
            adj[b].push((a, l));
        }
    }
    let mut d = vec![f64::INFINITY; n];
    let mut heap = BinaryHeap::new();
    d[source] = 0.0;
    heap.push(Reverse((0u64, source)));
    while let Some(Reverse((k, v))) = heap.pop() {
        if f64::from_bits(k) > d[v] {
            continue;
        }
        for &(w, l) in &adj[v] {
            let nd = d[v] + l;
            if nd < d[w] {
                d[w] = nd;
                heap.push(Reverse((nd.to_bits(), w)));
            }
        }
    }
    d
}

/// Converts distances to f64.
pub fn as_f64<T: Real>(d: &[T]) -> Vec<f64> {
    d.iter().map(|x| to_f64(*x)).collect()
}
