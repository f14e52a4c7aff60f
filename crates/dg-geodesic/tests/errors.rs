//! Typed errors for bad input; nothing panics.

use dg_core::Vector3;
use dg_geodesic::{GeodesicError, GeodesicOptions, GeodesicSolver, GeodesicSource};
use dg_mesh::generators::icosphere;
use dg_mesh::{FaceId, SurfacePoint, VertexId};

#[test]
fn bad_sources_and_options_are_reported() {
    let mesh = icosphere::<f64>(1, 1.0).unwrap();
    let solver = GeodesicSolver::new(&mesh);
    let n = mesh.n_vertices();
    assert!(matches!(
        solver.distances(&[GeodesicSource::Vertex(VertexId(n as u32))]),
        Err(GeodesicError::SourceVertexOutOfRange { vertex, .. }) if vertex == n
    ));
    assert!(matches!(
        solver.distances(&[]),
        Err(GeodesicError::NoSources)
    ));
    let point = |face: u32, bary: [f64; 3]| {
        GeodesicSource::Point(SurfacePoint {
            face: FaceId(face),
            bary,
        })
    };
    assert!(matches!(
        solver.distances(&[point(10_000, [1.0, 0.0, 0.0])]),
        Err(GeodesicError::FaceOutOfRange { face: 10_000, .. })
    ));
    for bary in [[0.5, 0.6, -0.1], [f64::NAN, 0.5, 0.5], [0.2, 0.2, 0.2]] {
        assert!(matches!(
            solver.distances(&[point(3, bary)]),
            Err(GeodesicError::InvalidBarycentrics { face: 3, .. })
        ));
    }
    for cap in [-1.0, f64::NAN] {
        let options = GeodesicOptions::default().with_max_distance(cap);
        assert!(matches!(
            solver.distances_with(&[GeodesicSource::Vertex(VertexId(0))], &options),
            Err(GeodesicError::InvalidMaxDistance { .. })
        ));
    }
    let field = solver
        .solve(
            &[GeodesicSource::Vertex(VertexId(0))],
            &GeodesicOptions::default(),
        )
        .unwrap();
    let q = SurfacePoint {
        face: FaceId(0),
        bary: [1.0 / 3.0; 3],
    };
    assert_eq!(field.distance_at(&q), Err(GeodesicError::WindowsNotKept));
}

#[test]
fn bad_raw_arrays_are_reported() {
    let p = vec![
        Vector3::new(0.0, 0.0, 0.0),
        Vector3::new(1.0, 0.0, 0.0),
        Vector3::new(0.0, 1.0, 0.0),
    ];
    use dg_mesh::MeshError;
    assert!(matches!(
        GeodesicSolver::try_from_arrays(&p, &[[0, 1, 3]]),
        Err(GeodesicError::InvalidMesh(MeshError::IndexOutOfRange {
            index: 3,
            ..
        }))
    ));
    assert!(matches!(
        GeodesicSolver::try_from_arrays(&p, &[[0, 1, 1]]),
        Err(GeodesicError::InvalidMesh(MeshError::RepeatedIndex { .. }))
    ));
    assert!(matches!(
        GeodesicSolver::try_from_arrays(&p, &[[0, 1, 2], [0, 1, 2]]),
        Err(GeodesicError::InvalidMesh(
            MeshError::InconsistentOrientation { .. } | MeshError::NonManifoldEdge { .. }
        ))
    ));
    let mut q = p.clone();
    q[2].x = f64::INFINITY;
    let err = GeodesicSolver::try_from_arrays(&q, &[[0, 1, 2]]).unwrap_err();
    assert!(matches!(
        err,
        GeodesicError::InvalidMesh(MeshError::NonFiniteCoordinate { .. })
    ));
    // The mesh error is kept as the source.
    assert!(std::error::Error::source(&err).is_some());
}
