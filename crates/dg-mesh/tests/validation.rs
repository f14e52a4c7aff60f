//! Construction refuses each kind of bad input with the documented error, and reports the
//! degenerate-but-valid elements.

use crate::real_tests;
use dg_core::{Real, Vector3, lit};
use dg_mesh::{FaceId, MeshError, TriMesh, VertexId};

fn v<T: Real>(x: f64, y: f64, z: f64) -> Vector3<T> {
    Vector3::new(lit(x), lit(y), lit(z))
}

/// A unit square in z = 0 split into 4 triangles around a centre vertex 4.
fn square<T: Real>() -> (Vec<Vector3<T>>, Vec<[u32; 3]>) {
    let p = vec![
        v(0., 0., 0.),
        v(1., 0., 0.),
        v(1., 1., 0.),
        v(0., 1., 0.),
        v(0.5, 0.5, 0.),
    ];
    (p, vec![[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]])
}

fn empty_mesh<T: Real>() {
    assert_eq!(
        TriMesh::<T>::try_new(vec![v(0., 0., 0.)], vec![]).unwrap_err(),
        MeshError::Empty
    );
}

fn index_out_of_range<T: Real>() {
    let (p, mut f) = square::<T>();
    f[2] = [2, 3, 5];
    let err = TriMesh::try_new(p, f).unwrap_err();
    assert_eq!(
        err,
        MeshError::IndexOutOfRange {
            face: FaceId(2),
            corner: 2,
            index: 5,
            n_vertices: 5
        }
    );
}

fn repeated_index<T: Real>() {
    let (p, mut f) = square::<T>();
    f[1] = [1, 4, 1];
    let err = TriMesh::try_new(p, f).unwrap_err();
    assert_eq!(
        err,
        MeshError::RepeatedIndex {
            face: FaceId(1),
            index: 1
        }
    );
}

fn non_finite_coordinate<T: Real>() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let (mut p, f) = square::<T>();
        p[3].y = lit(bad);
        let err = TriMesh::try_new(p, f).unwrap_err();
        assert_eq!(
            err,
            MeshError::NonFiniteCoordinate {
                vertex: VertexId(3),
                axis: 1
            }
        );
    }
}

fn non_manifold_edge<T: Real>() {
    // Three triangles on the edge 0–1.
    let p = vec![
        v(0., 0., 0.),
        v(1., 0., 0.),
        v(0.5, 1., 0.),
        v(0.5, -1., 0.),
        v(0.5, 0., 1.),
    ];
    let f = vec![[0, 1, 2], [1, 0, 3], [0, 1, 4]];
    let err = TriMesh::<T>::try_new(p, f).unwrap_err();
    assert_eq!(
        err,
        MeshError::NonManifoldEdge {
            edge: [VertexId(0), VertexId(1)],
            n_faces: 3
        }
    );
}

fn bow_tie_vertex<T: Real>() {
    // Two triangles sharing only vertex 0.
    let p = vec![
        v(0., 0., 0.),
        v(1., 0., 0.),
        v(1., 1., 0.),
        v(-1., 0., 0.),
        v(-1., -1., 0.),
    ];
    let err = TriMesh::<T>::try_new(p, vec![[0, 1, 2], [0, 3, 4]]).unwrap_err();
    assert_eq!(
        err,
        MeshError::NonManifoldVertex {
            vertex: VertexId(0),
            n_fans: 2
        }
    );
}

fn closed_fans_pinched<T: Real>() {
    // Two octahedra glued at one vertex (0): each fan around 0 is closed.
    let mut p = vec![v(0., 0., 0.)];
    let mut f = Vec::new();
    for s in [1.0, -1.0] {
        let b = p.len() as u32;
        // Octahedron with top vertex at 0: equator b..b+3, bottom b+4.
        for (x, y) in [(1., 0.), (0., 1.), (-1., 0.), (0., -1.)] {
            p.push(v(x, y, -s));
        }
        p.push(v(0., 0., -2. * s));
        for k in 0..4u32 {
            let (a, c) = (b + k, b + (k + 1) % 4);
            if s > 0.0 {
                f.push([0, a, c]);
                f.push([b + 4, c, a]);
            } else {
                f.push([0, c, a]);
                f.push([b + 4, a, c]);
            }
        }
    }
    let err = TriMesh::<T>::try_new(p, f).unwrap_err();
    assert_eq!(
        err,
        MeshError::NonManifoldVertex {
            vertex: VertexId(0),
            n_fans: 2
        }
    );
}

fn flipped_face<T: Real>() {
    let (p, mut f) = square::<T>();
    f[2] = [3, 2, 4];
    let err = TriMesh::try_new(p, f).unwrap_err();
    assert!(
        matches!(err, MeshError::InconsistentOrientation { face: FaceId(1), other: FaceId(2), edge } if edge == [VertexId(2), VertexId(4)]),
        "{err:?}"
    );
}

fn report_contents<T: Real>() {
    // Square + isolated vertex 5 + a sliver (zero-area) face on a separate strip
    // + a duplicated (opposite) face pair.
    let mut p = square::<T>().0;
    let f0 = square::<T>().1;
    p.push(v(5., 5., 5.)); // 5: isolated
    p.extend([v(10., 0., 0.), v(11., 0., 0.), v(12., 0., 0.)]); // 6,7,8 collinear
    p.extend([v(20., 0., 0.), v(21., 0., 0.), v(20., 0.001, 0.)]); // 9,10,11 thin (min angle ~0.06°)
    p.extend([v(30., 0., 0.), v(31., 0., 0.), v(30., 1., 0.)]); // 12,13,14 pillow
    let mut f = f0;
    f.push([6, 7, 8]);
    f.push([9, 10, 11]);
    f.push([12, 13, 14]);
    f.push([12, 14, 13]);
    let mesh = TriMesh::try_new(p, f).unwrap();
    let r = mesh.report();
    assert_eq!(r.zero_area_faces, vec![FaceId(4)]);
    assert_eq!(r.near_degenerate_faces, vec![FaceId(5)]);
    assert_eq!(r.isolated_vertices, vec![VertexId(5)]);
    assert_eq!(
        dg_mesh::SurfacePoint::at_vertex(&mesh, VertexId(5)),
        Err(MeshError::IsolatedVertex {
            vertex: VertexId(5)
        })
    );
    assert_eq!(r.duplicate_faces, vec![[FaceId(6), FaceId(7)]]);
    assert!(!r.is_clean());
    let expected = (0.001f64).atan().to_degrees();
    assert!(
        (r.min_angle_degrees - expected).abs() < 1e-3 * expected,
        "{}",
        r.min_angle_degrees
    );
    // The zero-area face has no normal; the others are unit.
    assert!(mesh.try_face_normal(FaceId(4)).is_err());
    assert_eq!(mesh.face_normal(FaceId(4)), Vector3::zeros());
    let n = mesh.face_normal(FaceId(0));
    assert_eq!(n, v(0., 0., 1.));
    // Components: square, isolated vertex, collinear strip, thin face, pillow.
    assert_eq!(mesh.topology().n_components(), 5);
    assert_eq!(mesh.topology().genus(), None);
}

fn clean_report_and_accessors<T: Real>() {
    let (p, f) = square::<T>();
    let mesh = TriMesh::try_new(p, f).unwrap();
    assert!(mesh.report().is_clean());
    assert_eq!(mesh.report().min_angle_degrees.round(), 45.0);
    assert_eq!(mesh.bounding_box(), (v(0., 0., 0.), v(1., 1., 0.)));
    assert_eq!(
        mesh.face_vertices(FaceId(1)),
        [VertexId(1), VertexId(2), VertexId(4)]
    );
    assert_eq!(mesh.area(), lit(1.0));
    // try_with_positions keeps the topology and validates the coordinates.
    let moved: Vec<_> = mesh.positions().iter().map(|q| q * lit::<T>(2.0)).collect();
    let big = mesh.try_with_positions(moved).unwrap();
    assert_eq!(big.area(), lit(4.0));
    let mut bad = mesh.positions().to_vec();
    bad[0].x = lit(f64::NAN);
    assert!(matches!(
        mesh.try_with_positions(bad),
        Err(MeshError::NonFiniteCoordinate {
            vertex: VertexId(0),
            axis: 0
        })
    ));
}

fn errors_name_elements<T: Real>() {
    let (p, mut f) = square::<T>();
    f[0] = [0, 1, 9];
    let msg = TriMesh::try_new(p, f).unwrap_err().to_string();
    assert!(msg.contains("face 0") && msg.contains("9"), "{msg}");
}

real_tests!(
    empty_mesh,
    index_out_of_range,
    repeated_index,
    non_finite_coordinate,
    non_manifold_edge,
    bow_tie_vertex,
    closed_fans_pinched,
    flipped_face,
    report_contents,
    clean_report_and_accessors,
    errors_name_elements,
);
