//! Property tests: arbitrary index soups never panic, and relabelling a valid mesh (vertex
//! permutation, face permutation, rotation of each face's corner order) changes nothing but
//! the labels.

use crate::topology::check_topology_invariants;
use dg_core::Vector3;
use dg_mesh::polar::PolarCoordinates;
use dg_mesh::strategies::{plane_mesh, relabelling, torus_mesh};
use dg_mesh::{TriMesh, VertexId, generators};
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Random faces over a few vertices: `try_new` returns `Ok` or an error, never panics,
    /// and whatever it accepts satisfies every topology invariant and has finite polar
    /// coordinates.
    #[test]
    fn random_index_soup_never_panics(
        n_vertices in 1usize..12,
        faces in prop::collection::vec([0u32..13, 0u32..13, 0u32..13], 0..24),
        coords in prop::collection::vec(-1.0f64..1.0, 36),
    ) {
        let positions: Vec<Vector3<f64>> =
            (0..n_vertices).map(|i| Vector3::new(coords[3 * i], coords[3 * i + 1], coords[3 * i + 2])).collect();
        if let Ok(mesh) = TriMesh::try_new(positions, faces) {
            check_topology_invariants(&mesh);
            let polar = PolarCoordinates::compute(&mesh);
            for v in 0..mesh.n_vertices() as u32 {
                for (_, u) in polar.one_ring(VertexId(v)).iter().chain(polar.two_ring(VertexId(v))) {
                    prop_assert!(u.iter().all(|x| x.is_finite()));
                }
            }
        }
    }

    /// Relabelling a torus or a disc keeps χ, genus, boundary loops, valences and the
    /// polar angle sums.
    #[test]
    fn relabelling_is_invariant(seed in 0u64..1000, which in 0usize..2, relabel in relabelling()) {
        let mesh = if which == 0 {
            generators::torus::<f64>(1.0, 0.4, 9, 5).unwrap()
        } else {
            generators::planar_delaunay::<f64>(40, seed, 1.0, 1.0).unwrap()
        };
        let n = mesh.n_vertices();
        let (relabelled, perm) = relabel.apply(&mesh).unwrap();
        check_topology_invariants(&relabelled);
        let (a, b) = (mesh.topology(), relabelled.topology());
        prop_assert_eq!(a.euler_characteristic(), b.euler_characteristic());
        prop_assert_eq!(a.genus(), b.genus());
        prop_assert_eq!(a.n_edges(), b.n_edges());
        prop_assert_eq!(a.boundary_loops().len(), b.boundary_loops().len());
        let (pa, pb) = (PolarCoordinates::compute(&mesh), PolarCoordinates::compute(&relabelled));
        for old in 0..n {
            let (va, vb) = (VertexId(old as u32), VertexId(perm[old]));
            prop_assert_eq!(a.vertex_fan(va).len(), b.vertex_fan(vb).len());
            prop_assert_eq!(a.is_boundary_vertex(va), b.is_boundary_vertex(vb));
            prop_assert!((pa.angle_sum(va) - pb.angle_sum(vb)).abs() < 1e-13);
            // The fans are the same cycle up to the starting neighbour (exactly the same
            // sequence for boundary vertices).
            let fa: Vec<u32> = a.vertex_fan(va).iter().map(|w| perm[w.index()]).collect();
            let fb: Vec<u32> = b.vertex_fan(vb).iter().map(|w| w.0).collect();
            if a.is_boundary_vertex(va) {
                prop_assert_eq!(&fa, &fb);
            } else {
                let shift = fb.iter().position(|&w| w == fa[0]).unwrap();
                let rotated: Vec<u32> = (0..fb.len()).map(|k| fb[(k + shift) % fb.len()]).collect();
                prop_assert_eq!(&fa, &rotated);
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    /// Sampled tori: genus 1, and every vertex on the torus it samples (implicit equation).
    #[test]
    fn sampled_tori_lie_on_their_torus((mesh, torus) in torus_mesh::<f64>()) {
        prop_assert_eq!(mesh.topology().genus(), Some(1));
        for p in mesh.positions() {
            let ring = (p.x.hypot(p.y) - torus.major).hypot(p.z);
            prop_assert!((ring - torus.minor).abs() < 1e-12 * torus.major);
        }
    }

    /// Jittered planes are flat discs: every interior vertex has an angle sum of 2π.
    #[test]
    fn sampled_planes_are_flat(mesh in plane_mesh::<f64>()) {
        prop_assert_eq!(mesh.topology().euler_characteristic(), 1);
        let intrinsic = dg_mesh::IntrinsicGeometry::new(&mesh);
        for v in 0..mesh.n_vertices() as u32 {
            if !mesh.topology().is_boundary_vertex(VertexId(v)) {
                let sum = intrinsic.angle_sum(VertexId(v));
                prop_assert!((sum - std::f64::consts::TAU).abs() < 1e-12);
            }
        }
    }
}
