//! Surface points: validation of the barycentric weights, position, location.

use crate::common::round_off;
use crate::real_tests;
use dg_core::{Real, lit, to_f64};
use dg_mesh::{
    BarycentricProblem, FaceId, MeshError, SurfaceLocation, SurfacePoint, VertexId,
    barycentric_tolerance, generators,
};

fn validation<T: Real>() {
    let mesh = generators::planar_grid::<T>(3, 3, T::one(), T::one()).unwrap();
    let f = FaceId(3);
    let bad = |bary: [f64; 3]| SurfacePoint::try_new(&mesh, f, bary.map(lit::<T>)).unwrap_err();
    assert!(matches!(
        bad([f64::NAN, 0.5, 0.5]),
        MeshError::InvalidBarycentric {
            face: FaceId(3),
            problem: BarycentricProblem::NonFinite,
            ..
        }
    ));
    assert!(matches!(
        bad([f64::INFINITY, 0.0, 0.0]),
        MeshError::InvalidBarycentric {
            problem: BarycentricProblem::NonFinite,
            ..
        }
    ));
    assert!(matches!(
        bad([-0.1, 0.6, 0.5]),
        MeshError::InvalidBarycentric {
            problem: BarycentricProblem::Negative,
            ..
        }
    ));
    assert!(matches!(
        bad([0.2, 0.2, 0.2]),
        MeshError::InvalidBarycentric {
            problem: BarycentricProblem::SumNotOne,
            ..
        }
    ));
    let out = FaceId(mesh.n_faces() as u32);
    assert_eq!(
        SurfacePoint::try_new(&mesh, out, [T::one(), T::zero(), T::zero()]),
        Err(MeshError::FaceOutOfRange {
            face: out,
            n_faces: mesh.n_faces()
        })
    );
    // A tiny negative weight (within the tolerance) is clamped to zero and renormalised.
    let tol = barycentric_tolerance::<T>();
    let half: T = lit(0.5);
    let p = SurfacePoint::try_new(&mesh, f, [-tol * half, half + tol * half, half]).unwrap();
    assert_eq!(p.bary[0], T::zero());
    assert!(p.bary.iter().all(|&b| b >= T::zero()));
    assert!(
        to_f64((p.bary[0] + p.bary[1] + p.bary[2]) - T::one()).abs() <= round_off::<T>(1.0, 4.0)
    );
    // Exact weights are stored unchanged.
    let third: T = lit(1.0 / 3.0);
    let q = SurfacePoint::try_new(&mesh, f, [third, third, T::one() - third - third]).unwrap();
    assert_eq!(q.bary, [third, third, T::one() - third - third]);
}

fn position_and_location<T: Real>() {
    let mesh = generators::icosphere::<T>(1, lit(2.0)).unwrap();
    let f = FaceId(7);
    let [a, b, c] = mesh.face_positions(f);
    let fv = mesh.face_vertices(f);
    let p = SurfacePoint::from_alpha_beta(&mesh, f, lit(0.25), lit(0.5)).unwrap();
    assert_eq!(p.bary, [lit(0.25), lit(0.25), lit(0.5)]);
    let expected = a + (b - a) * lit::<T>(0.25) + (c - a) * lit::<T>(0.5);
    assert!(to_f64((p.position(&mesh) - expected).norm()) <= round_off::<T>(2.0, 8.0));
    assert_eq!(p.location(&mesh), SurfaceLocation::Face(f));
    assert_eq!(p.weight_of(&mesh, fv[2]), lit(0.5));
    let on_edge = SurfacePoint::from_alpha_beta(&mesh, f, T::zero(), lit(0.3)).unwrap();
    assert_eq!(
        on_edge.location(&mesh),
        SurfaceLocation::Edge {
            face: f,
            local_edge: 2,
            vertices: [fv[2], fv[0]]
        }
    );
    let at_corner = SurfacePoint::from_alpha_beta(&mesh, f, T::one(), T::zero()).unwrap();
    assert_eq!(at_corner.location(&mesh), SurfaceLocation::Vertex(fv[1]));
    assert_eq!(at_corner.position(&mesh), b);
    // at_vertex: weight 1 at the vertex in the first face of its fan.
    let v = VertexId(5);
    let pv = SurfacePoint::at_vertex(&mesh, v).unwrap();
    assert_eq!(pv.face, mesh.topology().vertex_faces(v)[0]);
    assert_eq!(pv.location(&mesh), SurfaceLocation::Vertex(v));
    assert_eq!(pv.position(&mesh), mesh.position(v));
    let far = VertexId(mesh.n_vertices() as u32);
    assert!(matches!(
        SurfacePoint::at_vertex(&mesh, far),
        Err(MeshError::VertexOutOfRange { .. })
    ));
}

real_tests!(validation, position_and_location);
