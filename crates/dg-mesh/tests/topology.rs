//! Fans, neighbours, edges, boundary loops and Euler characteristics.

use crate::real_tests;
use dg_core::Real;
use dg_core::Vector3;
use dg_mesh::{EdgeId, FaceId, MeshError, TriMesh, VertexId, generators};

/// Checks every documented invariant of the fans and face neighbours of `mesh`.
pub fn check_topology_invariants<T: Real>(mesh: &TriMesh<T>) {
    let topo = mesh.topology();
    for vi in 0..mesh.n_vertices() as u32 {
        let v = VertexId(vi);
        let fan = topo.vertex_fan(v);
        let faces = topo.vertex_faces(v);
        let h = faces.len();
        if h == 0 {
            assert!(fan.is_empty() && !topo.is_boundary_vertex(v));
            continue;
        }
        let boundary = topo.is_boundary_vertex(v);
        assert_eq!(fan.len(), h + usize::from(boundary));
        for m in 0..h {
            // Face m is (v, fan[m], fan[m+1]) in the face's own CCW order.
            let next = fan[(m + 1) % fan.len()];
            let fv = mesh.face_vertices(faces[m]);
            let k = fv
                .iter()
                .position(|&w| w == v)
                .expect("face of the fan contains v");
            assert_eq!(
                [fv[(k + 1) % 3], fv[(k + 2) % 3]],
                [fan[m], next],
                "fan order at {v}"
            );
        }
    }
    // Neighbours are symmetric and share the edge in opposite directions.
    for fi in 0..mesh.n_faces() as u32 {
        let f = FaceId(fi);
        let fv = mesh.face_vertices(f);
        for k in 0..3 {
            match topo.across_edge(f, k) {
                Some((g, kg)) => {
                    assert_eq!(topo.face_neighbours(f)[k], Some(g));
                    assert_eq!(topo.across_edge(g, kg), Some((f, k)));
                    let gv = mesh.face_vertices(g);
                    assert_eq!([gv[kg], gv[(kg + 1) % 3]], [fv[(k + 1) % 3], fv[k]]);
                    assert_eq!(topo.face_edges(f)[k], topo.face_edges(g)[kg]);
                }
                None => assert!(topo.is_boundary_edge(topo.face_edges(f)[k])),
            }
        }
    }
    // Edges: each face edge appears, counts agree with the half-edge count.
    let n_boundary = (0..topo.n_edges() as u32)
        .filter(|&e| topo.is_boundary_edge(EdgeId(e)))
        .count();
    assert_eq!(n_boundary, topo.n_boundary_edges());
    assert_eq!(2 * topo.n_edges() - n_boundary, 3 * mesh.n_faces());
    // Boundary loops cover the boundary edges, consecutive vertices share a boundary edge.
    let loop_len: usize = topo.boundary_loops().iter().map(Vec::len).sum();
    assert_eq!(loop_len, n_boundary);
    for lp in topo.boundary_loops() {
        for (i, &a) in lp.iter().enumerate() {
            let b = lp[(i + 1) % lp.len()];
            assert!(topo.is_boundary_vertex(a));
            // (a, b) is a boundary edge of a face traversing a→b: fan of a starts at b.
            assert_eq!(topo.vertex_fan(a)[0], b);
        }
    }
}

fn square_fans<T: Real>() {
    let mesh = generators::planar_grid::<T>(3, 3, T::one(), T::one()).unwrap();
    check_topology_invariants(&mesh);
    let topo = mesh.topology();
    // Centre vertex (1,1) has id 4 and valence 6, all others are on the boundary.
    let c = VertexId(4);
    assert!(!topo.is_boundary_vertex(c));
    assert_eq!(topo.vertex_fan(c).len(), 6);
    assert_eq!(
        (0..9)
            .filter(|&i| topo.is_boundary_vertex(VertexId(i)))
            .count(),
        8
    );
    assert_eq!(topo.boundary_loops().len(), 1);
    assert_eq!(topo.boundary_loops()[0][0], VertexId(0));
    assert_eq!(topo.n_edges(), 16);
    assert_eq!(topo.euler_characteristic(), 1);
    assert_eq!(topo.genus(), Some(0));
}

fn closed_surfaces<T: Real>() {
    let cases: Vec<(TriMesh<T>, i64, i64)> = vec![
        (generators::icosphere(0, T::one()).unwrap(), 2, 0),
        (generators::icosphere(3, T::one()).unwrap(), 2, 0),
        (generators::uv_sphere(12, 7, T::one()).unwrap(), 2, 0),
        (
            generators::ellipsoid([T::one(), T::one() + T::one(), T::one()], 2).unwrap(),
            2,
            0,
        ),
        (
            generators::torus(T::one(), dg_core::lit(0.4), 20, 8).unwrap(),
            0,
            1,
        ),
        (
            generators::torus(dg_core::lit(3.0), T::one(), 7, 3).unwrap(),
            0,
            1,
        ),
    ];
    for (mesh, chi, genus) in cases {
        check_topology_invariants(&mesh);
        let topo = mesh.topology();
        assert_eq!(topo.euler_characteristic(), chi);
        assert_eq!(topo.genus(), Some(genus));
        assert_eq!(topo.n_components(), 1);
        assert!(topo.boundary_loops().is_empty());
        assert_eq!(3 * mesh.n_faces(), 2 * topo.n_edges());
    }
}

fn bounded_surfaces<T: Real>() {
    let prism = generators::prism::<T>(24, T::one(), dg_core::lit(2.0), 33).unwrap();
    let cyl = generators::cylinder::<T>(T::one(), T::one(), 10, 4).unwrap();
    for mesh in [prism, cyl] {
        check_topology_invariants(&mesh);
        let topo = mesh.topology();
        assert_eq!(topo.euler_characteristic(), 0);
        assert_eq!(topo.boundary_loops().len(), 2);
        assert_eq!(topo.genus(), Some(0));
    }
    let disc = generators::planar_delaunay::<T>(300, 3, T::one(), T::one()).unwrap();
    check_topology_invariants(&disc);
    assert_eq!(disc.topology().euler_characteristic(), 1);
    assert_eq!(disc.topology().boundary_loops().len(), 1);
}

fn parallel_build_is_deterministic<T: Real>() {
    let mesh = generators::icosphere::<T>(4, T::one()).unwrap();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let seq = pool
        .install(|| TriMesh::try_new(mesh.positions().to_vec(), mesh.faces().to_vec()).unwrap());
    let (a, b) = (mesh.topology(), seq.topology());
    for v in 0..mesh.n_vertices() as u32 {
        assert_eq!(a.vertex_fan(VertexId(v)), b.vertex_fan(VertexId(v)));
        assert_eq!(a.vertex_faces(VertexId(v)), b.vertex_faces(VertexId(v)));
    }
    assert_eq!(a.edges(), b.edges());
    assert_eq!(mesh.report(), seq.report());
}

real_tests!(
    square_fans,
    closed_surfaces,
    bounded_surfaces,
    parallel_build_is_deterministic
);

/// Valence of the high-valence fans below: far above the threshold where the construction
/// switches from scans to sorting, and large enough that a quadratic build would be slow.
const HIGH_VALENCE: usize = 50_000;

/// Rim `0..n` on the unit circle and an apex `n` above it: the cone fan `(k, k+1, apex)`.
fn cone_fan(n: usize) -> (Vec<Vector3<f64>>, Vec<[u32; 3]>) {
    let mut p: Vec<Vector3<f64>> = (0..n)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            Vector3::new(a.cos(), a.sin(), 0.0)
        })
        .collect();
    p.push(Vector3::new(0.0, 0.0, 1.0));
    let apex = n as u32;
    let f = (0..n as u32)
        .map(|k| [k, (k + 1) % n as u32, apex])
        .collect();
    (p, f)
}

#[test]
fn high_valence_bipyramid_has_twins_and_fans() {
    let n = HIGH_VALENCE;
    let mesh = generators::bipyramid::<f64>(n, 0.5).unwrap();
    check_topology_invariants(&mesh);
    let topo = mesh.topology();
    let (top, bottom) = (VertexId(n as u32), VertexId(n as u32 + 1));
    // Closed sphere: no boundary, E = 3F/2, genus 0.
    assert_eq!(topo.n_boundary_edges(), 0);
    assert_eq!(topo.n_edges(), 3 * n);
    assert_eq!(topo.genus(), Some(0));
    assert!(!topo.is_boundary_vertex(top) && !topo.is_boundary_vertex(bottom));
    // Top faces (k, k+1, top) are faces 2k: the fan of the top apex runs 0, 1, .., n-1; the
    // bottom faces (k+1, k, bottom) turn the other way, starting in face 1 at rim vertex 1.
    let rim: Vec<VertexId> = (0..n as u32).map(VertexId).collect();
    assert_eq!(topo.vertex_fan(top), &rim[..]);
    let down: Vec<VertexId> = (0..n as u32)
        .map(|m| VertexId((n as u32 + 1 - m) % n as u32))
        .collect();
    assert_eq!(topo.vertex_fan(bottom), &down[..]);
    // Every top face meets the next top face across its edge (k+1, top) and the bottom face
    // below it across its rim edge (k, k+1).
    for k in 0..n {
        let f = FaceId(2 * k as u32);
        assert_eq!(
            topo.face_neighbours(f),
            [
                Some(FaceId(2 * k as u32 + 1)),
                Some(FaceId((2 * ((k + 1) % n)) as u32)),
                Some(FaceId((2 * ((k + n - 1) % n)) as u32)),
            ]
        );
    }
}

#[test]
fn high_valence_cone_has_boundary_rim() {
    let n = HIGH_VALENCE;
    let (p, f) = cone_fan(n);
    let mesh = TriMesh::try_new(p, f).unwrap();
    check_topology_invariants(&mesh);
    let topo = mesh.topology();
    let apex = VertexId(n as u32);
    // A disc: the apex is interior, the rim is one boundary loop of n edges.
    assert!(!topo.is_boundary_vertex(apex));
    assert_eq!(topo.vertex_degree(apex), n);
    assert_eq!(topo.n_boundary_edges(), n);
    assert_eq!(topo.boundary_loops().len(), 1);
    assert_eq!(topo.euler_characteristic(), 1);
    assert!((0..n as u32).all(|k| topo.is_boundary_vertex(VertexId(k))));
    let rim: Vec<VertexId> = (0..n as u32).map(VertexId).collect();
    assert_eq!(topo.vertex_fan(apex), &rim[..]);
}

#[test]
fn high_valence_defects_are_the_first_ones() {
    let n = HIGH_VALENCE;
    let top = n as u32;
    // A third face on rim edge (0, 1): the smallest bad half-edge is 0→1 of face 0.
    let mesh = generators::bipyramid::<f64>(n, 0.5).unwrap();
    let mut faces = mesh.faces().to_vec();
    faces.push([0, 1, top]);
    let err = TriMesh::try_new(mesh.positions().to_vec(), faces).unwrap_err();
    assert_eq!(
        err,
        MeshError::NonManifoldEdge {
            edge: [VertexId(0), VertexId(1)],
            n_faces: 3
        }
    );
    // Top face 2k flipped to (k+1, k, top): its k→top runs parallel to k→top of face 2k-2,
    // the smallest bad half-edge (3 (2k-2) + 1).
    let k = n as u32 / 2;
    let mut faces = mesh.faces().to_vec();
    faces[2 * k as usize] = [k + 1, k, top];
    let err = TriMesh::try_new(mesh.positions().to_vec(), faces).unwrap_err();
    assert_eq!(
        err,
        MeshError::InconsistentOrientation {
            face: FaceId(2 * k - 2),
            other: FaceId(2 * k),
            edge: [VertexId(k), VertexId(top)],
        }
    );
    // Two cones sharing their apex: one vertex with two closed fans.
    let (mut p, mut f) = cone_fan(n);
    let apex = n as u32;
    let second: Vec<Vector3<f64>> = p[..n].iter().map(|q| q * 2.0 + Vector3::z()).collect();
    p.extend(second);
    let m = n as u32 + 1;
    f.extend((0..n as u32).map(|k| [m + k, m + (k + 1) % n as u32, apex]));
    let err = TriMesh::try_new(p, f).unwrap_err();
    assert_eq!(
        err,
        MeshError::NonManifoldVertex {
            vertex: VertexId(apex),
            n_fans: 2
        }
    );
}
