//! Polar coordinates: isometry on flat meshes, angle rescaling, orientation, point map,
//! 2-ring contents and determinism.

use crate::common::round_off;
use crate::real_tests;
use dg_core::Parallelism;
use dg_core::{Real, Vector2, lit, to_f64};
use dg_mesh::generators::{self, Jitter};
use dg_mesh::polar::{PolarCoordinates, PolarOptions, PolarStatus};
use dg_mesh::{FaceId, MeshError, SurfacePoint, TriMesh, VertexId};
use std::collections::BTreeSet;

fn cross2<T: Real>(a: &Vector2<T>, b: &Vector2<T>) -> T {
    a.x * b.y - a.y * b.x
}

/// All stencil points of `v`: the vertex at the origin, its 1-ring and its 2-ring.
fn stencil<T: Real>(polar: &PolarCoordinates<T>, v: VertexId) -> Vec<(VertexId, Vector2<T>)> {
    let mut s = vec![(v, Vector2::zeros())];
    s.extend_from_slice(polar.one_ring(v));
    s.extend_from_slice(polar.two_ring(v));
    s
}

/// On a flat mesh every pairwise distance of the domain points equals the 3D distance, and
/// the star wedges keep their orientation.
pub fn assert_flat_isometry<T: Real>(mesh: &TriMesh<T>) {
    assert_isometry(mesh, |a, b| {
        to_f64((mesh.position(a) - mesh.position(b)).norm())
    });
}

/// Every pairwise distance of the domain points equals the intrinsic distance `dist` of a
/// developable mesh, and the star wedges keep their orientation.
pub fn assert_isometry<T: Real>(mesh: &TriMesh<T>, dist: impl Fn(VertexId, VertexId) -> f64) {
    let polar = PolarCoordinates::compute(mesh);
    let diameter = to_f64((mesh.bounding_box().1 - mesh.bounding_box().0).norm());
    let tol = round_off::<T>(diameter, 64.0);
    let mut checked = 0;
    for vi in 0..mesh.n_vertices() as u32 {
        let v = VertexId(vi);
        assert_eq!(polar.status(v), PolarStatus::Regular, "{v}");
        let s = stencil(&polar, v);
        for (i, (a, ua)) in s.iter().enumerate() {
            for (b, ub) in &s[i + 1..] {
                let d2 = to_f64((ua - ub).norm());
                let d3 = dist(*a, *b);
                assert!(
                    (d2 - d3).abs() <= tol,
                    "{v}: |{a}{b}| = {d3} in 3D, {d2} in the domain"
                );
                checked += 1;
            }
        }
        let ring = polar.one_ring(v);
        for m in 0..mesh.topology().vertex_degree(v) {
            let (ua, ub) = (ring[m].1, ring[(m + 1) % ring.len()].1);
            assert!(cross2(&ua, &ub) > T::zero(), "{v}: wedge {m} flipped");
        }
    }
    assert!(checked > 0);
}

fn flat_polar_is_isometry<T: Real>() {
    assert_flat_isometry(&generators::planar_delaunay::<T>(300, 4, T::one(), T::one()).unwrap());
    assert_flat_isometry(
        &generators::planar_grid_with::<T>(12, 9, lit(1.5), T::one(), &Jitter::new(0.35, 2))
            .unwrap(),
    );
    // A developable surface: the prism's stars are intrinsically flat, and the domain
    // distances are those of the unrolled periodic strip.
    let (n_sides, n_layers) = (12usize, 8usize);
    let prism =
        generators::prism_with::<T>(n_sides, T::one(), lit(2.0), n_layers, &Jitter::new(0.3, 1))
            .unwrap();
    let side = 2.0 * (std::f64::consts::PI / n_sides as f64).sin();
    let unrolled = |a: VertexId, b: VertexId| {
        let (ia, ib) = ((a.index() / n_layers) as i64, (b.index() / n_layers) as i64);
        let di = (ia - ib).rem_euclid(n_sides as i64);
        let di = di.min(n_sides as i64 - di) as f64;
        let dz = to_f64(prism.position(a).z - prism.position(b).z);
        ((di * side).powi(2) + dz * dz).sqrt()
    };
    assert_isometry(&prism, unrolled);
}

fn angles_rescale_to_full_turn<T: Real>() {
    let meshes = [
        generators::icosphere_with::<T>(3, lit(1.5), &Jitter::new(0.3, 3)).unwrap(),
        generators::torus_with::<T>(T::one(), lit(0.4), 24, 10, &Jitter::new(0.3, 3)).unwrap(),
    ];
    for mesh in &meshes {
        let polar = PolarCoordinates::compute(mesh);
        for vi in 0..mesh.n_vertices() as u32 {
            let v = VertexId(vi);
            let h = mesh.topology().vertex_degree(v) as f64;
            let tol = round_off::<T>(std::f64::consts::TAU, 4.0 * h);
            let scaled = to_f64(polar.angle_scale(v) * polar.angle_sum(v));
            assert!(
                (scaled - std::f64::consts::TAU).abs() <= tol,
                "{v}: σΘ = {scaled}"
            );
            // The wedges of the mapped star (angles between consecutive u_m) add up to 2π.
            let ring = polar.one_ring(v);
            let total: f64 = (0..ring.len())
                .map(|m| {
                    let (a, b) = (ring[m].1, ring[(m + 1) % ring.len()].1);
                    let w = to_f64(cross2(&a, &b).atan2(a.dot(&b)));
                    assert!(w > 0.0, "{v}: the mapped fan is not counter-clockwise");
                    w
                })
                .sum();
            assert!(
                (total - std::f64::consts::TAU).abs() <= 2.0 * tol,
                "{v}: {total}"
            );
            // Radii are the true edge lengths, and fan[0] is on the first axis.
            assert_eq!(ring[0].1.y, T::zero());
            for (w, u) in ring {
                let r = to_f64((mesh.position(*w) - mesh.position(v)).norm());
                assert!((to_f64(u.norm()) - r).abs() <= round_off::<T>(r, 4.0));
            }
        }
    }
}

fn boundary_vertices_are_not_rescaled<T: Real>() {
    let mesh = generators::planar_grid::<T>(4, 3, T::one(), T::one()).unwrap();
    let polar = PolarCoordinates::compute(&mesh);
    let topo = mesh.topology();
    for vi in 0..mesh.n_vertices() as u32 {
        let v = VertexId(vi);
        if topo.is_boundary_vertex(v) {
            assert_eq!(polar.angle_scale(v), T::one());
            // The last boundary neighbour sits at angle Θ.
            let last = polar.one_ring(v).last().unwrap().1;
            let angle = to_f64(last.y.atan2(last.x)).rem_euclid(std::f64::consts::TAU);
            let expected = to_f64(polar.angle_sum(v));
            assert!(
                (angle - expected).abs() <= round_off::<T>(std::f64::consts::TAU, 16.0),
                "{v}"
            );
        }
    }
    // Corner (0,0) (id 0) has a right angle; a side vertex has a straight angle.
    let quarter = to_f64(polar.angle_sum(VertexId(0)));
    assert!((quarter - std::f64::consts::FRAC_PI_2).abs() <= round_off::<T>(1.0, 8.0));
    let half = to_f64(polar.angle_sum(VertexId(1)));
    assert!((half - std::f64::consts::PI).abs() <= round_off::<T>(1.0, 8.0));
}

fn point_map<T: Real>() {
    let mesh = generators::icosphere_with::<T>(2, T::one(), &Jitter::new(0.3, 8)).unwrap();
    let polar = PolarCoordinates::compute(&mesh);
    let topo = mesh.topology();
    for vi in 0..mesh.n_vertices() as u32 {
        let v = VertexId(vi);
        let fan = topo.vertex_fan(v);
        let ring = polar.one_ring(v);
        for (m, &f) in topo.vertex_faces(v).iter().enumerate() {
            let fv = mesh.face_vertices(f);
            // Each corner of a star face maps to its own domain point exactly.
            for k in 0..3 {
                let mut bary = [T::zero(); 3];
                bary[k] = T::one();
                let p = SurfacePoint::try_new(&mesh, f, bary).unwrap();
                let mapped = polar.map_point(v, &p).unwrap();
                let expected = if fv[k] == v {
                    Vector2::zeros()
                } else if fv[k] == fan[m] {
                    ring[m].1
                } else {
                    assert_eq!(fv[k], fan[(m + 1) % fan.len()]);
                    ring[(m + 1) % ring.len()].1
                };
                assert_eq!(mapped, expected);
            }
            // The map is affine on the wedge: the centroid maps to the centroid.
            let third: T = lit(1.0 / 3.0);
            let p = SurfacePoint {
                face: f,
                bary: [third; 3],
            };
            let mapped = polar.map_point(v, &p).unwrap();
            let c = (ring[m].1 + ring[(m + 1) % ring.len()].1) * third;
            assert!(to_f64((mapped - c).norm()) <= round_off::<T>(1.0, 8.0));
        }
    }
    // A face outside the star is refused, as is a vertex out of range.
    let v = VertexId(0);
    let outside = (0..mesh.n_faces() as u32)
        .map(FaceId)
        .find(|&f| !mesh.face_vertices(f).contains(&v))
        .unwrap();
    let p = SurfacePoint::from_alpha_beta(&mesh, outside, lit(0.2), lit(0.2)).unwrap();
    assert_eq!(
        polar.map_point(v, &p),
        Err(MeshError::FaceNotInStar {
            vertex: v,
            face: outside
        })
    );
    let far = VertexId(mesh.n_vertices() as u32);
    assert!(matches!(
        polar.map_point(far, &p),
        Err(MeshError::VertexOutOfRange { .. })
    ));
}

fn flat_point_map_is_isometric<T: Real>() {
    let mesh = generators::planar_delaunay::<T>(150, 12, T::one(), T::one()).unwrap();
    let polar = PolarCoordinates::compute(&mesh);
    let tol = round_off::<T>(2.0, 32.0);
    for vi in 0..mesh.n_vertices() as u32 {
        let v = VertexId(vi);
        for &f in mesh.topology().vertex_faces(v) {
            let p = SurfacePoint::from_alpha_beta(&mesh, f, lit(0.3), lit(0.25)).unwrap();
            let mapped = polar.map_point(v, &p).unwrap();
            let x = p.position(&mesh);
            for (w, u) in stencil(&polar, v) {
                let d3 = to_f64((x - mesh.position(w)).norm());
                let d2 = to_f64((mapped - u).norm());
                assert!((d2 - d3).abs() <= tol, "{v}");
            }
        }
    }
}

fn two_ring_contents<T: Real>() {
    for mesh in [
        generators::torus_with::<T>(T::one(), lit(0.4), 16, 8, &Jitter::new(0.3, 4)).unwrap(),
        generators::planar_delaunay::<T>(120, 5, T::one(), T::one()).unwrap(),
    ] {
        let polar = PolarCoordinates::compute(&mesh);
        let topo = mesh.topology();
        for vi in 0..mesh.n_vertices() as u32 {
            let v = VertexId(vi);
            let ring: BTreeSet<VertexId> = topo.vertex_fan(v).iter().copied().collect();
            let mut expected = BTreeSet::new();
            for &a in &ring {
                for &f in topo.vertex_faces(a) {
                    for w in mesh.face_vertices(f) {
                        if w != v && !ring.contains(&w) {
                            expected.insert(w);
                        }
                    }
                }
            }
            let got: Vec<VertexId> = polar.two_ring(v).iter().map(|p| p.0).collect();
            let got_set: BTreeSet<VertexId> = got.iter().copied().collect();
            assert_eq!(
                got.len(),
                got_set.len(),
                "{v}: a 2-ring vertex placed twice"
            );
            assert_eq!(got_set, expected, "{v}");
            for (_, u) in polar.two_ring(v) {
                assert!(u.iter().all(|x| x.is_finite()));
            }
        }
    }
    // Regular grid: the centre has valence 6 and 12 second neighbours.
    let grid = generators::planar_grid::<T>(7, 7, T::one(), T::one()).unwrap();
    let polar = PolarCoordinates::compute(&grid);
    assert_eq!(polar.two_ring(VertexId(24)).len(), 12);
    let light =
        PolarCoordinates::compute_with(&grid, &PolarOptions::default().with_two_ring(false));
    assert!(!light.has_two_ring() && light.two_ring(VertexId(24)).is_empty());
    assert_eq!(light.one_ring(VertexId(24)), polar.one_ring(VertexId(24)));
}

fn parallel_equals_sequential<T: Real>() {
    let mesh =
        generators::torus_with::<T>(T::one(), lit(0.3), 60, 30, &Jitter::new(0.3, 9)).unwrap();
    let par = PolarCoordinates::compute(&mesh);
    let seq = PolarCoordinates::compute_with(
        &mesh,
        &PolarOptions::default().with_parallelism(Parallelism::Sequential),
    );
    for vi in 0..mesh.n_vertices() as u32 {
        let v = VertexId(vi);
        assert_eq!(par.one_ring(v), seq.one_ring(v));
        assert_eq!(par.two_ring(v), seq.two_ring(v));
        assert_eq!(par.angle_sum(v), seq.angle_sum(v));
        assert_eq!(par.status(v), seq.status(v));
    }
}

/// The chart of a mesh scaled by `λ` is the chart scaled by `λ` (angles unchanged), at
/// `λ = 1e±100` in f64 and `1e±15` in f32: no overflow, no NaN.
fn scale_invariance<T: Real>() {
    let mesh =
        generators::torus_with::<T>(T::one(), lit(0.3), 24, 12, &Jitter::new(0.3, 4)).unwrap();
    let base = PolarCoordinates::compute(&mesh);
    let exponent = if dg_core::to_f64(dg_core::epsilon::<T>()) < 1e-10 {
        100
    } else {
        15
    };
    for lambda in [
        lit::<T>(10f64.powi(exponent)),
        lit::<T>(10f64.powi(-exponent)),
    ] {
        let scaled = mesh
            .try_with_positions(mesh.positions().iter().map(|p| p * lambda).collect())
            .unwrap();
        let polar = PolarCoordinates::compute(&scaled);
        for vi in 0..mesh.n_vertices() as u32 {
            let v = VertexId(vi);
            assert_eq!(polar.status(v), base.status(v));
            let tol = lit::<T>(64.0) * dg_core::epsilon::<T>();
            assert!((polar.angle_sum(v) - base.angle_sum(v)).abs() <= tol * base.angle_sum(v));
            for (ring, base_ring) in [
                (polar.one_ring(v), base.one_ring(v)),
                (polar.two_ring(v), base.two_ring(v)),
            ] {
                assert_eq!(ring.len(), base_ring.len());
                for ((w, u), (bw, bu)) in ring.iter().zip(base_ring) {
                    assert_eq!(w, bw);
                    let expected = bu * lambda;
                    assert!(u.iter().all(|x| x.is_finite()));
                    assert!(
                        (u - expected).norm() <= lit::<T>(1e3) * tol * expected.norm().max(lambda)
                    );
                }
            }
        }
    }
}

/// A bipyramid with two apexes of valence 600: every rim vertex sees the whole rim in its
/// 2-ring; the placement stops at the cap and keeps the nearest placed entries; the apex's
/// 1-ring is the whole rim.
fn high_valence_two_ring_is_capped<T: Real>() {
    let n = 600;
    let mesh = generators::bipyramid::<T>(n, T::one()).unwrap();
    let cap = 50;
    let polar =
        PolarCoordinates::compute_with(&mesh, &PolarOptions::default().with_max_two_ring(cap));
    let apex = VertexId(n as u32);
    assert_eq!(polar.one_ring(apex).len(), n);
    assert_eq!(polar.status(apex), PolarStatus::Regular);
    let rim = VertexId(0);
    assert_eq!(polar.one_ring(rim).len(), 4);
    assert!(polar.is_two_ring_capped(rim));
    let two = polar.two_ring(rim);
    assert_eq!(two.len(), cap);
    // The capped placement is a prefix of the full one (same passes, same coordinates), and
    // keeps the nearest of what it placed: never farther than the first `cap` placed entries.
    let full =
        PolarCoordinates::compute_with(&mesh, &PolarOptions::default().with_max_two_ring(10 * n));
    assert!(!full.is_two_ring_capped(rim));
    assert_eq!(full.two_ring(rim).len(), n - 3);
    for (w, u) in two {
        let (_, full_u) = full
            .two_ring(rim)
            .iter()
            .find(|(k, _)| k == w)
            .expect("placed");
        assert_eq!(u, full_u);
    }
    let radius = |entries: &[(VertexId, Vector2<T>)]| {
        entries
            .iter()
            .map(|(_, u)| u.norm())
            .fold(T::zero(), |a, b| a.max(b))
    };
    assert!(radius(two) <= radius(&full.two_ring(rim)[..cap]));
    // In placement order.
    let order = |w: &VertexId| full.two_ring(rim).iter().position(|(k, _)| k == w);
    assert!(two.windows(2).all(|p| order(&p[0].0) < order(&p[1].0)));
}

fn degenerate_and_isolated<T: Real>() {
    // A square fan plus an isolated vertex and a zero-area sliver.
    let v = |x: f64, y: f64| dg_core::Vector3::new(lit::<T>(x), lit(y), T::zero());
    let p = vec![
        v(0., 0.),
        v(1., 0.),
        v(1., 1.),
        v(0., 1.),
        v(0.5, 0.5),
        v(7., 7.),
        v(3., 0.),
        v(4., 0.),
        v(5., 0.),
    ];
    let f = vec![[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4], [6, 7, 8]];
    let mesh = TriMesh::try_new(p, f).unwrap();
    let polar = PolarCoordinates::compute(&mesh);
    assert_eq!(polar.status(VertexId(4)), PolarStatus::Regular);
    assert_eq!(polar.status(VertexId(5)), PolarStatus::Isolated);
    assert!(polar.one_ring(VertexId(5)).is_empty());
    assert_eq!(
        polar.degenerate_vertices(),
        vec![VertexId(6), VertexId(7), VertexId(8)]
    );
    for w in 6..9 {
        for (_, u) in polar.one_ring(VertexId(w)) {
            assert!(u.iter().all(|x| x.is_finite()));
        }
        assert!(polar.angle_scale(VertexId(w)).is_finite());
    }
}

real_tests!(
    flat_polar_is_isometry,
    angles_rescale_to_full_turn,
    boundary_vertices_are_not_rescaled,
    point_map,
    flat_point_map_is_isometric,
    two_ring_contents,
    parallel_equals_sequential,
    scale_invariance,
    high_valence_two_ring_is_capped,
    degenerate_and_isolated,
);
