//! Shortest paths are geodesics: their length is the distance, they are straight when the
//! faces they cross are unfolded, and they bend only at saddle or boundary vertices.

use crate::common::*;
use dg_core::Vector3;
use dg_geodesic::{
    GeodesicError, GeodesicField, GeodesicOptions, GeodesicPath, GeodesicSolver, GeodesicSource,
    write_paths_csv, write_paths_obj,
};
use dg_mesh::generators::{Jitter, planar_grid_with, torus_with};
use dg_mesh::{FaceId, IntrinsicGeometry, SurfacePoint, TriMesh, VertexId};

fn field(mesh: &TriMesh<f64>, sources: &[GeodesicSource<f64>]) -> GeodesicField<f64> {
    GeodesicSolver::new(mesh)
        .solve(sources, &GeodesicOptions::default().with_keep_windows(true))
        .expect("solve")
}

/// Deterministic points inside faces.
fn face_points(mesh: &TriMesh<f64>, n: usize, seed: u64) -> Vec<SurfacePoint<f64>> {
    let mut s = seed;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n)
        .map(|_| {
            let f = ((next() * mesh.n_faces() as f64) as usize).min(mesh.n_faces() - 1);
            let (a, b) = (next() * 0.9 + 0.05, next() * 0.9 + 0.05);
            let (a, b) = if a + b > 1.0 {
                (1.0 - a, 1.0 - b)
            } else {
                (a, b)
            };
            SurfacePoint {
                face: FaceId(f as u32),
                bary: [1.0 - a - b, a, b],
            }
        })
        .collect()
}

fn angle(a: Vector3<f64>, b: Vector3<f64>) -> f64 {
    a.cross(&b).norm().atan2(a.dot(&b))
}

/// Checks that `path` is a geodesic of `mesh` with the distance `d`.
fn check_geodesic(mesh: &TriMesh<f64>, path: &GeodesicPath<f64>, d: f64, what: &str) {
    let diag = diagonal(mesh);
    let len = path.length(mesh);
    assert!(
        (len - d).abs() <= tol::exact::<f64>(diag),
        "{what}: length {len} vs distance {d}"
    );
    assert!((path.distance() - d).abs() <= tol::exact::<f64>(diag));
    let x = path.positions(mesh);
    let geometry = IntrinsicGeometry::new(mesh);
    let topo = mesh.topology();
    let n = x.len();
    for k in 1..n.saturating_sub(1) {
        let (before, after) = (x[k - 1] - x[k], x[k + 1] - x[k]);
        if before.norm() < 1e-9 * diag || after.norm() < 1e-9 * diag {
            continue;
        }
        match path.vertices()[k] {
            Some(v) => {
                // Bends only where the surface has more than a straight angle.
                let saddle = geometry.angle_sum(v) > std::f64::consts::TAU * (1.0 + 1e-10);
                assert!(
                    saddle || topo.is_boundary_vertex(v),
                    "{what}: the path passes through {v}, neither a saddle nor on the boundary"
                );
            }
            None => {
                // On an edge: the two segments make supplementary angles with it.
                let p = path.points()[k];
                let fv = mesh.face_vertices(p.face);
                let ends: Vec<usize> = (0..3).filter(|i| p.bary[*i] != 0.0).collect();
                assert_eq!(ends.len(), 2, "{what}: point {k} is not on an edge");
                let e = mesh.position(fv[ends[1]]) - mesh.position(fv[ends[0]]);
                let s = angle(before, e) + angle(after, e);
                assert!(
                    (s - std::f64::consts::PI).abs() < 1e-7,
                    "{what}: bend {} at point {k} of {n}",
                    s - std::f64::consts::PI
                );
            }
        }
    }
}

fn plane() -> TriMesh<f64> {
    planar_grid_with::<f64>(14, 11, 1.0, 0.8, &Jitter::new(0.3, 9)).expect("plane")
}

#[test]
fn paths_on_the_plane_are_straight_segments() {
    let mesh = plane();
    let diag = diagonal(&mesh);
    let s = 40u32;
    let f = field(&mesh, &[GeodesicSource::Vertex(VertexId(s))]);
    let p0 = mesh.position(VertexId(s));
    for q in face_points(&mesh, 40, 3) {
        let path = f.trace_path(&q).expect("path");
        let x = path.positions(&mesh);
        let d = (q.position(&mesh) - p0).norm();
        check_geodesic(&mesh, &path, d, "plane");
        // Every point lies on the segment from the query to the source.
        let dir = (p0 - x[0]).normalize();
        for y in &x {
            assert!((y - x[0]).cross(&dir).norm() < 1e-12 * diag);
        }
        assert_eq!(path.vertices().last(), Some(&Some(VertexId(s))));
        assert_eq!(path.vertices().iter().flatten().count(), 1);
    }
    // From a vertex and to a point source.
    let path = f.trace_path_from_vertex(VertexId(150)).expect("path");
    check_geodesic(&mesh, &path, f.distances()[150], "plane vertex");
    let src = SurfacePoint {
        face: FaceId(77),
        bary: [0.2, 0.3, 0.5],
    };
    let f = field(&mesh, &[GeodesicSource::Point(src)]);
    for q in face_points(&mesh, 10, 5) {
        let path = f.trace_path(&q).expect("path");
        let d = (q.position(&mesh) - src.position(&mesh)).norm();
        check_geodesic(&mesh, &path, d, "plane point source");
        let end = path.positions(&mesh)[path.points().len() - 1];
        assert!((end - src.position(&mesh)).norm() < 1e-12 * diag);
    }
}

#[test]
fn paths_on_curved_meshes_are_geodesics() {
    let torus = torus_with::<f64>(1.0, 0.4, 36, 14, &Jitter::new(0.3, 5)).expect("torus");
    let (p, f) = read_test_mesh("bunny_500");
    let bunny = mesh_as::<f64>(&p, &f);
    for (name, mesh, source) in [("torus", torus, 3u32), ("bunny_500", bunny, 17)] {
        let fd = field(&mesh, &[GeodesicSource::Vertex(VertexId(source))]);
        for q in face_points(&mesh, 60, 11) {
            let path = fd.trace_path(&q).expect("path");
            let d = fd.distance_at(&q).expect("distance");
            check_geodesic(&mesh, &path, d, name);
        }
        for v in (0..mesh.n_vertices() as u32).step_by(7) {
            let path = fd.trace_path_from_vertex(VertexId(v)).expect("path");
            check_geodesic(&mesh, &path, fd.distances()[v as usize], name);
        }
    }
}

#[test]
fn path_errors_and_writers() {
    let mesh = plane();
    let solver = GeodesicSolver::new(&mesh);
    let src = [GeodesicSource::Vertex(VertexId(0))];
    let bare = solver.solve(&src, &GeodesicOptions::default()).unwrap();
    let q = face_points(&mesh, 1, 1)[0];
    assert_eq!(bare.trace_path(&q), Err(GeodesicError::WindowsNotKept));
    let capped = solver
        .solve(
            &src,
            &GeodesicOptions::default()
                .with_keep_windows(true)
                .with_max_distance(0.1),
        )
        .unwrap();
    let far = SurfacePoint::at_vertex(&mesh, VertexId(mesh.n_vertices() as u32 - 1)).unwrap();
    assert_eq!(capped.trace_path(&far), Err(GeodesicError::Unreachable));
    let f = field(&mesh, &src);
    let paths: Vec<_> = face_points(&mesh, 3, 7)
        .iter()
        .map(|q| f.trace_path(q).unwrap())
        .collect();
    let mut csv = Vec::new();
    write_paths_csv(&mut csv, &mesh, &paths).unwrap();
    let csv = String::from_utf8(csv).unwrap();
    let n_points: usize = paths.iter().map(|p| p.points().len()).sum();
    assert_eq!(csv.lines().count(), 1 + n_points);
    assert!(csv.starts_with("path,point,face,b0,b1,b2,x,y,z,vertex"));
    let mut obj = Vec::new();
    write_paths_obj(&mut obj, &mesh, &paths).unwrap();
    let obj = String::from_utf8(obj).unwrap();
    assert_eq!(
        obj.lines().filter(|l| l.starts_with("v ")).count(),
        n_points
    );
    assert_eq!(obj.lines().filter(|l| l.starts_with("l ")).count(), 3);
}
