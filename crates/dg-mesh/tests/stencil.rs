//! k-ring stencils, the cap, the tangent-plane frames and the irregular generators.

use std::collections::BTreeSet;

use crate::common::round_off;
use crate::real_tests;
use dg_core::{Parallelism, Real, Vector3, lit, to_f64};
use dg_mesh::generators::{self, Jitter};
use dg_mesh::{RingStencils, StencilOptions, TangentFrame, TriMesh, VertexId};

/// The vertices within `k` hops of `v`, by repeated expansion of sets (independent of the
/// breadth-first search under test).
fn rings_by_sets<T: Real>(mesh: &TriMesh<T>, v: VertexId, k: usize) -> BTreeSet<u32> {
    let mut reached: BTreeSet<u32> = [v.0].into();
    for _ in 0..k {
        let mut next = reached.clone();
        for &a in &reached {
            next.extend(mesh.topology().vertex_fan(VertexId(a)).iter().map(|w| w.0));
        }
        reached = next;
    }
    reached.remove(&v.0);
    reached
}

fn rings_are_the_hop_neighbourhoods<T: Real>() {
    let torus =
        generators::torus_with::<T>(T::one(), lit(0.4), 20, 10, &Jitter::new(0.3, 5)).unwrap();
    let open = generators::planar_delaunay::<T>(150, 3, T::one(), T::one()).unwrap();
    for mesh in [&torus, &open] {
        let stencils = RingStencils::compute(mesh, &StencilOptions::default());
        assert_eq!(stencils.rings(), 3);
        for vi in 0..mesh.n_vertices() as u32 {
            let v = VertexId(vi);
            assert!(!stencils.is_capped(v));
            for k in 1..=3 {
                let got: BTreeSet<u32> = stencils.within(v, k).iter().map(|w| w.0).collect();
                assert_eq!(got.len(), stencils.within(v, k).len(), "no repeats");
                assert_eq!(got, rings_by_sets(mesh, v, k), "{v}, {k} rings");
            }
            // The 1-ring comes in fan order.
            assert_eq!(stencils.within(v, 1), mesh.topology().vertex_fan(v));
            let boundary = mesh.topology().is_boundary_vertex(v)
                || stencils
                    .stencil(v)
                    .iter()
                    .any(|&w| mesh.topology().is_boundary_vertex(w));
            assert_eq!(stencils.touches_boundary(v), boundary);
        }
    }
}

fn fewer_rings_are_prefixes<T: Real>() {
    let mesh = generators::icosphere_with::<T>(2, T::one(), &Jitter::new(0.3, 2)).unwrap();
    let three = RingStencils::compute(&mesh, &StencilOptions::default());
    let two = RingStencils::compute(&mesh, &StencilOptions::default().with_rings(2));
    for vi in 0..mesh.n_vertices() as u32 {
        let v = VertexId(vi);
        assert_eq!(two.stencil(v), three.within(v, 2));
        assert_eq!(two.within(v, 3), two.stencil(v));
    }
}

/// On the bipyramid every rim vertex reaches the whole rim in two hops: the stencil is cut to
/// the cap, keeping the 1-ring and the nearest further points (no dropped point is nearer
/// than a kept one of the 2-ring).
fn high_valence_stencils_are_capped_to_the_nearest<T: Real>() {
    let n = 500;
    let mesh = generators::bipyramid::<T>(n, lit(0.3)).unwrap();
    let cap = 40;
    let stencils = RingStencils::compute(&mesh, &StencilOptions::default().with_max_points(cap));
    let v = VertexId(7);
    assert!(stencils.is_capped(v));
    assert_eq!(stencils.stencil(v).len(), cap);
    let x = mesh.position(v);
    let dist = |w: u32| to_f64((mesh.position(VertexId(w)) - x).norm());
    let kept: BTreeSet<u32> = stencils.stencil(v).iter().map(|w| w.0).collect();
    let all = rings_by_sets(&mesh, v, 2);
    let one: BTreeSet<u32> = rings_by_sets(&mesh, v, 1);
    assert!(one.is_subset(&kept));
    let kept_max = kept.difference(&one).map(|&w| dist(w)).fold(0.0, f64::max);
    for w in all.difference(&kept) {
        assert!(dist(*w) >= kept_max * (1.0 - round_off::<T>(1.0, 16.0)));
    }
    // The apexes (1-ring) stay, and the ring counts describe the kept points.
    assert_eq!(stencils.within(v, 1).len(), 4);
    // An apex's 1-ring alone exceeds the cap: it is cut at ring 1.
    let apex = VertexId(n as u32);
    assert!(stencils.is_capped(apex));
    assert_eq!(stencils.stencil(apex).len(), cap);
}

fn stencils_do_not_depend_on_parallelism<T: Real>() {
    let mesh = generators::irregular_sphere::<T>(3000, 11, T::one()).unwrap();
    let options = StencilOptions::default().with_max_points(30);
    let a = RingStencils::compute(&mesh, &options);
    let b = RingStencils::compute(&mesh, &options.with_parallelism(Parallelism::Sequential));
    assert_eq!(a, b);
}

fn tangent_frames_are_orthonormal_and_scale_invariant<T: Real>() {
    let mesh = generators::icosphere_with::<T>(3, lit(2.0), &Jitter::new(0.3, 8)).unwrap();
    let h = to_f64(mesh.mean_edge_length());
    let exponent = if to_f64(dg_core::epsilon::<T>()) < 1e-10 {
        100
    } else {
        15
    };
    let lambda = lit::<T>(10f64.powi(exponent));
    let big = mesh
        .try_with_positions(mesh.positions().iter().map(|p| p * lambda).collect())
        .unwrap();
    for vi in 0..mesh.n_vertices() as u32 {
        let v = VertexId(vi);
        let f = TangentFrame::at_vertex(&mesh, v).unwrap();
        let tol = round_off::<T>(1.0, 64.0);
        for (a, b, expected) in [
            (f.e1, f.e1, 1.0),
            (f.e2, f.e2, 1.0),
            (f.normal, f.normal, 1.0),
            (f.e1, f.e2, 0.0),
            (f.e1, f.normal, 0.0),
            (f.e2, f.normal, 0.0),
        ] {
            assert!((to_f64(a.dot(&b)) - expected).abs() <= tol);
        }
        assert!((f.e1.cross(&f.e2) - f.normal).norm() <= lit(tol));
        // The area-weighted normal of a sphere is radial up to O(h²).
        let radial = mesh.position(v).normalize();
        assert!(to_f64((f.normal - radial).norm()) < h * h);
        // Scaled mesh: same axes, scaled coordinates.
        let g = TangentFrame::at_vertex(&big, v).unwrap();
        assert!((g.normal - f.normal).norm() <= lit(tol));
        assert!((g.e1 - f.e1).norm() <= lit(tol));
        let w = mesh.topology().vertex_fan(v)[1];
        let (a, b) = (f.local(&mesh.position(w)), g.local(&big.position(w)));
        assert!((b / lambda - a).norm() <= lit(tol * 2.0));
        assert!(b.iter().all(|x| x.is_finite()));
    }
    // Flat mesh: the frame is the plane's, every height is zero.
    let flat = generators::planar_delaunay::<T>(80, 4, T::one(), T::one()).unwrap();
    for vi in 0..flat.n_vertices() as u32 {
        let f = TangentFrame::at_vertex(&flat, VertexId(vi)).unwrap();
        assert!((f.normal - Vector3::z()).norm() <= lit(round_off::<T>(1.0, 16.0)));
    }
}

fn irregular_generators_are_closed_surfaces<T: Real>() {
    let sphere = generators::irregular_sphere::<T>(2900, 1, lit(1.5)).unwrap();
    assert_eq!(sphere.n_vertices(), 2900);
    assert_eq!(sphere.topology().euler_characteristic(), 2);
    assert_eq!(sphere.topology().n_boundary_edges(), 0);
    for p in sphere.positions() {
        assert!((to_f64(p.norm()) - 1.5).abs() <= round_off::<T>(1.5, 8.0));
    }
    // Outward orientation: the signed volume is positive.
    let volume: f64 = (0..sphere.n_faces() as u32)
        .map(|f| {
            let [a, b, c] = sphere.face_positions(dg_mesh::FaceId(f));
            to_f64(a.dot(&b.cross(&c)))
        })
        .sum();
    assert!(volume > 0.0);
    // Random points give low valences.
    let min_valence = (0..sphere.n_vertices() as u32)
        .map(|v| sphere.topology().vertex_degree(VertexId(v)))
        .min()
        .unwrap();
    assert!(min_valence <= 4);
    let bipyramid = generators::bipyramid::<T>(64, T::one()).unwrap();
    assert_eq!(bipyramid.topology().genus(), Some(0));
    assert_eq!(bipyramid.topology().vertex_degree(VertexId(64)), 64);
    assert!(generators::irregular_sphere::<T>(3, 1, T::one()).is_err());
    assert!(generators::bipyramid::<T>(2, T::one()).is_err());
}

real_tests!(
    rings_are_the_hop_neighbourhoods,
    fewer_rings_are_prefixes,
    high_valence_stencils_are_capped_to_the_nearest,
    stencils_do_not_depend_on_parallelism,
    tangent_frames_are_orthonormal_and_scale_invariant,
    irregular_generators_are_closed_surfaces,
);
