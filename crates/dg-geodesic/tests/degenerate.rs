//! Degenerate geometry: coincident and nearly coincident vertices, tiny edges, needles,
//! slivers, zero-area faces and long flat strips. Every vertex of a connected mesh must get
//! a finite distance equal (within 1e-6 × diagonal) to the distance on the cleaned mesh, and
//! flat strips must match the closed form to 1e-12 × diagonal.

use crate::common::*;
use dg_core::Vector3;
use dg_geodesic::{GeodesicOptions, GeodesicSolver, GeodesicSource};
use dg_mesh::generators::{Jitter, planar_grid, planar_grid_with, torus_with};
use dg_mesh::{SurfacePoint, TriMesh, VertexId};

type Mesh = (Vec<Vector3<f64>>, Vec<[u32; 3]>);

fn arrays(mesh: &TriMesh<f64>) -> Mesh {
    (mesh.positions().to_vec(), mesh.faces().to_vec())
}

/// Splits edge `(a, b)` at `a + t (b - a) + offset`: the two faces of the edge become four.
/// With `flip`, the diagonal from the new vertex to the opposite corner of the face of
/// `a -> b` is flipped afterwards, leaving the face `(a, m, b)`: zero area when `offset` is
/// zero (a flat angle at `m`), a sliver otherwise. Returns the new vertex.
fn split_edge(m: &mut Mesh, a: u32, b: u32, t: f64, offset: Vector3<f64>, flip: bool) -> u32 {
    let (p, f) = m;
    let new = p.len() as u32;
    let (pa, pb) = (p[a as usize], p[b as usize]);
    p.push(pa + (pb - pa) * t + offset);
    let mut out = Vec::with_capacity(f.len() + 2);
    for face in f.iter() {
        let mut done = false;
        for k in 0..3 {
            let (u, v, c) = (face[k], face[(k + 1) % 3], face[(k + 2) % 3]);
            if (u, v) == (a, b) {
                if flip {
                    out.push([a, new, b]);
                    out.push([a, b, c]);
                } else {
                    out.push([u, new, c]);
                    out.push([new, v, c]);
                }
                done = true;
            } else if (u, v) == (b, a) {
                out.push([u, new, c]);
                out.push([new, v, c]);
                done = true;
            }
        }
        if !done {
            out.push(*face);
        }
    }
    *f = out;
    new
}

fn solve(m: &Mesh, source: u32) -> Vec<f64> {
    let solver = GeodesicSolver::try_from_arrays(&m.0, &m.1).expect("valid mesh");
    solver
        .distances(&[GeodesicSource::Vertex(VertexId(source))])
        .expect("solve")
}

/// The distance on the clean mesh at a point of it (a vertex or a point of a face).
fn clean_distance_at(
    clean: &TriMesh<f64>,
    d_field: &dg_geodesic::GeodesicField<f64>,
    x: Vector3<f64>,
) -> f64 {
    // The nearest point of the nearest face (the split points lie on the surface).
    let mut best = (f64::INFINITY, None);
    for (fi, _) in clean.faces().iter().enumerate() {
        let [a, b, c] = clean.face_positions(dg_mesh::FaceId(fi as u32));
        let (u, v) = (b - a, c - a);
        let n = u.cross(&v);
        if n.norm() == 0.0 {
            continue;
        }
        let w = x - a;
        let nn = n.dot(&n);
        let beta = w.cross(&v).dot(&n) / nn;
        let gamma = u.cross(&w).dot(&n) / nn;
        let alpha = 1.0 - beta - gamma;
        let off = (w.dot(&n) / nn.sqrt()).abs();
        let inside = alpha >= -1e-6 && beta >= -1e-6 && gamma >= -1e-6;
        if inside && off < best.0 {
            let bary = [alpha.max(0.0), beta.max(0.0), gamma.max(0.0)];
            let s = bary[0] + bary[1] + bary[2];
            best = (off, Some((fi, bary.map(|q| q / s))));
        }
    }
    let (fi, bary) = best.1.expect("the point lies on the clean mesh");
    d_field
        .distance_at(&SurfacePoint {
            face: dg_mesh::FaceId(fi as u32),
            bary,
        })
        .expect("distance at")
}

/// Checks every vertex of the split mesh against the clean mesh.
fn check_against_clean(clean: &TriMesh<f64>, split: &Mesh, source: u32, what: &str) {
    let diag = diagonal(clean);
    let field = GeodesicSolver::new(clean)
        .solve(
            &[GeodesicSource::Vertex(VertexId(source))],
            &GeodesicOptions::default().with_keep_windows(true),
        )
        .expect("solve");
    let d = solve(split, source);
    let n_clean = clean.n_vertices();
    let mut worst = 0.0f64;
    for (v, dv) in d.iter().enumerate() {
        assert!(dv.is_finite(), "{what}: vertex {v} unreachable");
        let expected = if v < n_clean {
            field.distances()[v]
        } else {
            clean_distance_at(clean, &field, split.0[v])
        };
        worst = worst.max((dv - expected).abs());
    }
    println!("{what}: max deviation from the clean mesh {worst:.3e} (diag {diag:.3})");
    assert!(worst <= 1e-6 * diag, "{what}: {worst:e}");
}

fn test_meshes() -> Vec<(&'static str, TriMesh<f64>)> {
    vec![
        (
            "plane",
            planar_grid_with::<f64>(12, 9, 1.0, 0.7, &Jitter::new(0.3, 3)).expect("plane"),
        ),
        (
            "torus",
            torus_with::<f64>(1.0, 0.4, 24, 10, &Jitter::new(0.3, 5)).expect("torus"),
        ),
    ]
}

/// Edges `(a, b)` of the mesh, every `step`-th one, as directed in the faces.
fn some_edges(m: &Mesh, step: usize) -> Vec<(u32, u32)> {
    let mut seen = std::collections::HashSet::new();
    let mut out = Vec::new();
    for f in &m.1 {
        for k in 0..3 {
            let (a, b) = (f[k], f[(k + 1) % 3]);
            if seen.insert((a.min(b), a.max(b))) {
                out.push((a, b));
            }
        }
    }
    out.into_iter().step_by(step).collect()
}

#[test]
fn coincident_vertices() {
    for (name, clean) in test_meshes() {
        for source in [0, 37] {
            let mut m = arrays(&clean);
            for (a, b) in some_edges(&m, 29) {
                split_edge(&mut m, a, b, 0.0, Vector3::zeros(), false);
            }
            check_against_clean(
                &clean,
                &m,
                source,
                &format!("{name} coincident, source {source}"),
            );
        }
    }
}

#[test]
fn tiny_edges_and_needles() {
    for (name, clean) in test_meshes() {
        for t in [1e-8, 1.0 - 1e-8] {
            let mut m = arrays(&clean);
            for (a, b) in some_edges(&m, 23) {
                split_edge(&mut m, a, b, t, Vector3::zeros(), false);
            }
            check_against_clean(&clean, &m, 5, &format!("{name} split at {t}"));
        }
    }
}

#[test]
fn ten_percent_of_vertices_within_1e9_of_a_neighbour() {
    for (name, clean) in test_meshes() {
        let mut m = arrays(&clean);
        let n = clean.n_vertices();
        let edges = some_edges(&m, 1);
        let step = edges.len() / (n / 10).max(1);
        for (a, b) in edges.into_iter().step_by(step.max(1)) {
            let len = (m.0[b as usize] - m.0[a as usize]).norm();
            split_edge(&mut m, a, b, 1e-9 / len, Vector3::zeros(), false);
        }
        assert!(m.0.len() >= n + n / 10);
        check_against_clean(&clean, &m, 3, &format!("{name} 10% near-duplicates"));
    }
}

#[test]
fn zero_area_faces_and_slivers() {
    for (name, clean) in test_meshes() {
        for offset in [0.0, 1e-9] {
            let mut m = arrays(&clean);
            for (a, b) in some_edges(&m, 31) {
                // Off the edge but in the surface: along the face normal's cross product
                // would leave the surface, so slivers are made on the plane only.
                let off = if name == "plane" {
                    Vector3::new(0.0, 0.0, 0.0)
                        + (m.0[b as usize] - m.0[a as usize])
                            .cross(&Vector3::z())
                            .normalize()
                            * offset
                } else {
                    Vector3::zeros()
                };
                split_edge(&mut m, a, b, 0.5, off, true);
            }
            check_against_clean(
                &clean,
                &m,
                11,
                &format!("{name} flat faces, offset {offset}"),
            );
        }
    }
}

/// A flat `1 × n` strip of `2n` right triangles, source at a corner: the domain is convex,
/// so the distance is Euclidean.
fn strip_check(n: usize) {
    let mesh = planar_grid::<f64>(n + 1, 2, n as f64, 1.0).expect("strip");
    let diag = diagonal(&mesh);
    let field = GeodesicSolver::new(&mesh)
        .solve(
            &[GeodesicSource::Vertex(VertexId(0))],
            &GeodesicOptions::default(),
        )
        .expect("solve");
    let p0 = mesh.positions()[0];
    let mut worst = 0.0f64;
    for (v, d) in field.distances().iter().enumerate() {
        let exact = (mesh.positions()[v] - p0).norm();
        worst = worst.max((d - exact).abs());
    }
    let s = field.stats();
    println!(
        "strip 1x{n}: max error {worst:.3e}, {:.2} windows propagated per face",
        s.windows_propagated as f64 / mesh.n_faces() as f64
    );
    assert!(worst <= 1e-12 * diag, "strip 1x{n}: {worst:e}");
}

#[test]
fn long_flat_strips_are_euclidean() {
    for n in [10, 2000, 10000] {
        strip_check(n);
    }
}
