//! The intrinsic layer: half-edge accessors, lengths, corner angles, angle sums.

use crate::common::round_off;
use crate::real_tests;
use dg_core::{Parallelism, Real, Vector3, lit, to_f64};
use dg_mesh::generators::{self, Jitter};
use dg_mesh::{HalfEdgeId, IntrinsicGeometry, TriMesh, VertexId};

fn meshes<T: Real>() -> Vec<TriMesh<T>> {
    vec![
        generators::icosphere_with::<T>(2, T::one(), &Jitter::new(0.3, 3)).unwrap(),
        generators::torus_with::<T>(T::one(), lit(0.4), 24, 10, &Jitter::new(0.3, 5)).unwrap(),
        generators::planar_grid_with::<T>(7, 5, T::one(), lit(0.6), &Jitter::new(0.3, 9)).unwrap(),
    ]
}

/// Twins, fans and the half-edges leaving each vertex agree with the face array.
fn half_edges_agree_with_faces<T: Real>() {
    for mesh in meshes::<T>() {
        let topo = mesh.topology();
        assert_eq!(topo.n_half_edges(), 3 * mesh.n_faces());
        for i in 0..topo.n_half_edges() as u32 {
            let h = HalfEdgeId(i);
            assert_eq!(mesh.origin(h.next()), mesh.destination(h));
            assert_eq!(mesh.origin(h.prev()), mesh.opposite_vertex(h));
            match topo.twin(h) {
                Some(t) => {
                    assert_eq!(topo.twin(t), Some(h));
                    assert_eq!(
                        (mesh.origin(t), mesh.destination(t)),
                        (mesh.destination(h), mesh.origin(h))
                    );
                    assert_eq!(topo.half_edge_edge(t), topo.half_edge_edge(h));
                }
                None => assert!(topo.is_boundary_edge(topo.half_edge_edge(h))),
            }
            let e = topo.half_edge_edge(h);
            let first = topo.edge_half_edge(e);
            assert!(first == h || topo.twin(first) == Some(h));
        }
        for v in 0..mesh.n_vertices() as u32 {
            let v = VertexId(v);
            let out = topo.vertex_half_edges(v);
            assert_eq!(out.len(), topo.vertex_faces(v).len());
            for (m, h) in out.iter().enumerate() {
                assert_eq!(mesh.origin(*h), v);
                assert_eq!(mesh.destination(*h), topo.vertex_fan(v)[m]);
                assert_eq!(h.face(), topo.vertex_faces(v)[m]);
            }
        }
    }
}

/// The angles of a face sum to π, and the angle defects to 2πχ (discrete Gauss–Bonnet, exact).
fn angles_satisfy_gauss_bonnet<T: Real>() {
    for mesh in meshes::<T>() {
        let topo = mesh.topology();
        let g = IntrinsicGeometry::new(&mesh);
        for f in 0..mesh.n_faces() as u32 {
            let s: T = (0..3)
                .map(|k| g.corner_angle(HalfEdgeId(3 * f + k)))
                .fold(T::zero(), |a, b| a + b);
            assert!(
                to_f64((s - T::pi()).abs()) <= round_off::<T>(3.2, 16.0),
                "face {f}"
            );
        }
        let total: f64 = (0..mesh.n_vertices() as u32)
            .map(|v| to_f64(g.angle_defect(topo, VertexId(v))))
            .sum();
        let chi = topo.euler_characteristic() as f64;
        let n = mesh.n_vertices() as f64;
        assert!(
            (total - std::f64::consts::TAU * chi).abs() <= round_off::<T>(6.3, 16.0 * n),
            "Σ defects {total} vs 2πχ = {}",
            std::f64::consts::TAU * chi
        );
    }
}

/// Lengths are the edge lengths; the opposite corner reproduces the face's other two sides.
fn lengths_and_frames_match_positions<T: Real>() {
    for mesh in meshes::<T>() {
        let g = IntrinsicGeometry::new(&mesh);
        for i in 0..mesh.topology().n_half_edges() as u32 {
            let h = HalfEdgeId(i);
            let (a, b, c) = (
                mesh.position(mesh.origin(h)),
                mesh.position(mesh.destination(h)),
                mesh.position(mesh.opposite_vertex(h)),
            );
            let l = to_f64(g.length(h));
            assert!((l - to_f64((b - a).norm())).abs() <= round_off::<T>(l, 4.0));
            let q = g.opposite_corner(h);
            let scale = to_f64((c - a).norm().max((b - a).norm()));
            assert!(to_f64(q.y) >= 0.0);
            assert!(
                (to_f64(q.norm()) - to_f64((c - a).norm())).abs() <= round_off::<T>(scale, 16.0)
            );
            let to_b = (q - dg_core::Vector2::new(g.length(h), T::zero())).norm();
            assert!((to_f64(to_b) - to_f64((c - b).norm())).abs() <= round_off::<T>(scale, 64.0));
        }
    }
}

/// From edge lengths alone (Kahan's formula) the same angles as from positions.
fn edge_lengths_give_the_same_geometry<T: Real>() {
    for mesh in meshes::<T>() {
        let topo = mesh.topology();
        let from_mesh = IntrinsicGeometry::new(&mesh);
        let lengths: Vec<T> = (0..topo.n_edges() as u32)
            .map(|e| from_mesh.length(topo.edge_half_edge(dg_mesh::EdgeId(e))))
            .collect();
        let from_lengths =
            IntrinsicGeometry::try_from_edge_lengths(topo, &lengths, Parallelism::Rayon).unwrap();
        assert_eq!(from_lengths.lengths(), from_mesh.lengths());
        // The report's smallest angle bounds the conditioning of angles from lengths.
        let sin_min = mesh.report().min_angle_degrees.to_radians().sin();
        for (a, b) in from_mesh
            .corner_angles()
            .iter()
            .zip(from_lengths.corner_angles())
        {
            assert!(
                to_f64((*a - *b).abs()) <= round_off::<T>(1.0, 64.0 / sin_min),
                "{a:?} vs {b:?}"
            );
        }
    }
}

/// Scaling by 1e±100 (f64) changes lengths by the factor and angles by rounding only.
#[test]
fn scale_invariant_at_extreme_scales() {
    let mesh = generators::icosphere_with::<f64>(2, 1.0, &Jitter::new(0.3, 3)).unwrap();
    let base = IntrinsicGeometry::new(&mesh);
    for s in [1e100, 1e-100, 1e150, 1e-150] {
        let scaled = mesh
            .try_with_positions(mesh.positions().iter().map(|p| p * s).collect())
            .unwrap();
        let g = IntrinsicGeometry::new(&scaled);
        for (a, b) in base.corner_angles().iter().zip(g.corner_angles()) {
            assert!((a - b).abs() <= round_off::<f64>(1.0, 16.0), "scale {s}");
        }
        for (a, b) in base.lengths().iter().zip(g.lengths()) {
            assert!(
                (a * s - b).abs() <= round_off::<f64>(b.abs(), 8.0),
                "scale {s}"
            );
        }
    }
}

/// Sequential and parallel builds are identical; wrong inputs are refused, not panicking.
#[test]
fn parallel_equals_sequential_and_bad_lengths_are_errors() {
    let mesh = generators::torus_with::<f64>(1.0, 0.4, 40, 16, &Jitter::new(0.3, 1)).unwrap();
    assert_eq!(
        IntrinsicGeometry::new_with(&mesh, Parallelism::Sequential),
        IntrinsicGeometry::new_with(&mesh, Parallelism::Rayon)
    );
    let topo = mesh.topology();
    assert!(matches!(
        IntrinsicGeometry::try_from_edge_lengths(topo, &[1.0; 3], Parallelism::Rayon),
        Err(dg_mesh::MeshError::LengthMismatch { .. })
    ));
    let mut lengths = vec![1.0; topo.n_edges()];
    lengths[0] = 2.5; // longer than the other two sides together
    assert!(matches!(
        IntrinsicGeometry::try_from_edge_lengths(topo, &lengths, Parallelism::Rayon),
        Err(dg_mesh::MeshError::InvalidEdgeLengths { .. })
    ));
    lengths[0] = f64::NAN;
    assert!(IntrinsicGeometry::try_from_edge_lengths(topo, &lengths, Parallelism::Rayon).is_err());
}

/// Angle sums: 2π at flat interior vertices; a cone point has the sum of its wedges.
#[test]
fn angle_sums_of_flat_and_cone_vertices() {
    let grid = generators::planar_grid_with::<f64>(6, 6, 1.0, 1.0, &Jitter::new(0.3, 2)).unwrap();
    let g = IntrinsicGeometry::new(&grid);
    let topo = grid.topology();
    for v in 0..grid.n_vertices() as u32 {
        let v = VertexId(v);
        if !topo.is_boundary_vertex(v) {
            assert!((g.angle_sum(v) - std::f64::consts::TAU).abs() <= round_off::<f64>(6.3, 32.0));
        }
    }
    // A pyramid apex over a square: four wedges of known angle.
    let h = 0.5f64;
    let p = vec![
        Vector3::new(0.0, 0.0, h),
        Vector3::new(1.0, 0.0, 0.0),
        Vector3::new(0.0, 1.0, 0.0),
        Vector3::new(-1.0, 0.0, 0.0),
        Vector3::new(0.0, -1.0, 0.0),
    ];
    let pyramid = TriMesh::try_new(p, vec![[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]]).unwrap();
    let g = IntrinsicGeometry::new(&pyramid);
    let side = (1.0 + h * h).sqrt();
    let wedge = 2.0 * ((2f64.sqrt() / 2.0) / side).asin();
    assert!((g.angle_sum(VertexId(0)) - 4.0 * wedge).abs() <= round_off::<f64>(6.3, 16.0));
}

real_tests!(
    half_edges_agree_with_faces,
    angles_satisfy_gauss_bonnet,
    lengths_and_frames_match_positions,
    edge_lengths_give_the_same_geometry,
);
