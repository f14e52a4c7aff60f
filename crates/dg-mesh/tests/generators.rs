//! Generators: counts, determinism, vertices on the analytic surface, no folds.

use crate::common::round_off;
use crate::real_tests;
use dg_core::{Real, Vector3, lit, to_f64};
use dg_mesh::generators::{self, Jitter};
use dg_mesh::{FaceId, MeshError, TriMesh};

fn p64<T: Real>(p: &Vector3<T>) -> [f64; 3] {
    [to_f64(p.x), to_f64(p.y), to_f64(p.z)]
}

/// Signed volume `Σ a·(b×c)/6` (positive for a closed CCW-outward mesh).
fn signed_volume<T: Real>(mesh: &TriMesh<T>) -> f64 {
    (0..mesh.n_faces() as u32)
        .map(|f| {
            let [a, b, c] = mesh
                .face_positions(FaceId(f))
                .map(|p| Vector3::new(to_f64(p.x), to_f64(p.y), to_f64(p.z)));
            a.dot(&b.cross(&c)) / 6.0
        })
        .sum()
}

/// No face of `jittered` turned over against the same face of `flat` (same connectivity).
fn assert_no_folds<T: Real>(flat: &TriMesh<T>, jittered: &TriMesh<T>) {
    assert_eq!(flat.faces(), jittered.faces());
    assert!(jittered.report().zero_area_faces.is_empty());
    for f in 0..flat.n_faces() as u32 {
        let (a, b) = (flat.face_normal(FaceId(f)), jittered.face_normal(FaceId(f)));
        assert!(a.dot(&b) > lit(0.0), "face {f} folded");
    }
}

fn counts_and_orientation<T: Real>() {
    for level in 0..4u32 {
        let m = generators::icosphere::<T>(level, lit(2.0)).unwrap();
        assert_eq!(m.n_vertices(), 10 * 4usize.pow(level) + 2);
        assert_eq!(m.n_faces(), 20 * 4usize.pow(level));
        assert!(signed_volume(&m) > 0.0);
        assert!(m.report().is_clean());
    }
    let uv = generators::uv_sphere::<T>(16, 9, T::one()).unwrap();
    assert_eq!((uv.n_vertices(), uv.n_faces()), (16 * 8 + 2, 2 * 16 * 8));
    assert!(signed_volume(&uv) > 0.0);
    let t = generators::torus::<T>(T::one(), lit(0.4), 20, 8).unwrap();
    assert_eq!((t.n_vertices(), t.n_faces()), (160, 320));
    assert!(signed_volume(&t) > 0.0);
    let e = generators::ellipsoid::<T>([lit(1.0), lit(2.0), lit(0.5)], 2).unwrap();
    assert!(signed_volume(&e) > 0.0);
    let g = generators::planar_grid::<T>(5, 4, lit(2.0), T::one()).unwrap();
    assert_eq!((g.n_vertices(), g.n_faces()), (20, 24));
    for f in 0..g.n_faces() as u32 {
        assert_eq!(g.face_normal(FaceId(f)), Vector3::z());
    }
    // Lateral surfaces: normals point away from the axis.
    for m in [
        generators::cylinder::<T>(T::one(), T::one(), 12, 5).unwrap(),
        generators::prism::<T>(24, T::one(), lit(2.0), 33).unwrap(),
    ] {
        for f in 0..m.n_faces() as u32 {
            let c = m
                .face_positions(FaceId(f))
                .iter()
                .fold(Vector3::zeros(), |s, p| s + p);
            let n = m.face_normal(FaceId(f));
            assert!(n.x * c.x + n.y * c.y > T::zero());
        }
    }
    let d = generators::planar_delaunay::<T>(500, 1, T::one(), T::one()).unwrap();
    assert!(d.report().zero_area_faces.is_empty());
    for f in 0..d.n_faces() as u32 {
        assert_eq!(d.face_normal(FaceId(f)), Vector3::z());
    }
    let area = to_f64(d.area());
    assert!(
        (area - 1.0).abs() < round_off::<T>(1.0, 4.0 * d.n_faces() as f64),
        "{area}"
    );
}

fn jitter_stays_on_surface<T: Real>() {
    let tol = round_off::<T>(1.0, 8.0);
    let j = Jitter::new(0.4, 11);
    let s = generators::icosphere_with::<T>(3, lit(2.0), &j).unwrap();
    for p in s.positions() {
        let r = p64(p);
        assert!(((r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt() - 2.0).abs() < 2.0 * tol);
    }
    assert_no_folds(&generators::icosphere::<T>(3, lit(2.0)).unwrap(), &s);
    let e = generators::ellipsoid_with::<T>([lit(1.0), lit(2.0), lit(0.5)], 3, &j).unwrap();
    for p in e.positions() {
        let r = p64(p);
        let q = r[0] * r[0] + r[1] * r[1] / 4.0 + r[2] * r[2] * 4.0;
        assert!((q - 1.0).abs() < 4.0 * tol, "{q}");
    }
    let uv = generators::uv_sphere_with::<T>(20, 11, T::one(), &j).unwrap();
    for p in uv.positions() {
        let r = p64(p);
        assert!(((r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt() - 1.0).abs() < tol);
    }
    assert_no_folds(&generators::uv_sphere::<T>(20, 11, T::one()).unwrap(), &uv);
    let (big, small) = (1.0, 0.4);
    let t = generators::torus_with::<T>(lit(big), lit(small), 40, 16, &j).unwrap();
    for p in t.positions() {
        let r = p64(p);
        let rho = (r[0] * r[0] + r[1] * r[1]).sqrt();
        let d = ((rho - big).powi(2) + r[2] * r[2]).sqrt();
        assert!((d - small).abs() < 4.0 * tol, "{d}");
    }
    assert_no_folds(
        &generators::torus::<T>(lit(big), lit(small), 40, 16).unwrap(),
        &t,
    );
    let g = generators::planar_grid_with::<T>(9, 7, lit(2.0), T::one(), &j).unwrap();
    assert_no_folds(
        &generators::planar_grid::<T>(9, 7, lit(2.0), T::one()).unwrap(),
        &g,
    );
    for v in g.topology().boundary_loops()[0].iter() {
        let r = p64(&g.position(*v));
        assert!(
            r[0] == 0.0 || r[0] == 2.0 || r[1] == 0.0 || r[1] == 1.0,
            "boundary vertex left the rectangle"
        );
    }
    assert!((to_f64(g.area()) - 2.0).abs() < round_off::<T>(2.0, 4.0 * g.n_faces() as f64));
    let c = generators::cylinder_with::<T>(T::one(), lit(2.0), 16, 6, &j).unwrap();
    for p in c.positions() {
        let r = p64(p);
        assert!(((r[0] * r[0] + r[1] * r[1]).sqrt() - 1.0).abs() < tol);
        assert!((0.0..=2.0).contains(&r[2]));
    }
    assert_no_folds(
        &generators::cylinder::<T>(T::one(), lit(2.0), 16, 6).unwrap(),
        &c,
    );
    let flat_prism = generators::prism::<T>(24, T::one(), lit(2.0), 10).unwrap();
    let pr = generators::prism_with::<T>(24, T::one(), lit(2.0), 10, &j).unwrap();
    for (a, b) in flat_prism.positions().iter().zip(pr.positions()) {
        assert_eq!(
            (a.x, a.y),
            (b.x, b.y),
            "prism vertices stay on the vertical edges"
        );
    }
    assert_no_folds(&flat_prism, &pr);
}

fn deterministic_with_seed<T: Real>() {
    let j = Jitter::new(0.3, 5);
    let a = generators::torus_with::<T>(T::one(), lit(0.3), 12, 6, &j).unwrap();
    let b = generators::torus_with::<T>(T::one(), lit(0.3), 12, 6, &j).unwrap();
    assert_eq!(a.positions(), b.positions());
    let c = generators::torus_with::<T>(T::one(), lit(0.3), 12, 6, &Jitter::new(0.3, 6)).unwrap();
    assert_ne!(a.positions(), c.positions());
    let d1 = generators::planar_delaunay::<T>(200, 9, T::one(), T::one()).unwrap();
    let d2 = generators::planar_delaunay::<T>(200, 9, T::one(), T::one()).unwrap();
    assert_eq!((d1.positions(), d1.faces()), (d2.positions(), d2.faces()));
    let d3 = generators::planar_delaunay::<T>(200, 10, T::one(), T::one()).unwrap();
    assert_ne!(d1.positions(), d3.positions());
}

#[test]
fn delaunay_is_delaunay() {
    let m = generators::planar_delaunay::<f64>(400, 17, 1.0, 1.0).unwrap();
    // Empty circumcircle: for every interior edge, the opposite vertex of the neighbour lies
    // outside (or on) the circumcircle of the face.
    let topo = m.topology();
    let mut interior_valences = std::collections::BTreeSet::new();
    for f in 0..m.n_faces() as u32 {
        let [a, b, c] = m.face_positions(FaceId(f));
        let (ax, ay, bx, by, cx, cy) = (a.x, a.y, b.x, b.y, c.x, c.y);
        let d = 2.0 * (ax * (by - cy) + bx * (cy - ay) + cx * (ay - by));
        let ux = ((ax * ax + ay * ay) * (by - cy)
            + (bx * bx + by * by) * (cy - ay)
            + (cx * cx + cy * cy) * (ay - by))
            / d;
        let uy = ((ax * ax + ay * ay) * (cx - bx)
            + (bx * bx + by * by) * (ax - cx)
            + (cx * cx + cy * cy) * (bx - ax))
            / d;
        let r2 = (ax - ux).powi(2) + (ay - uy).powi(2);
        for g in topo.face_neighbours(FaceId(f)).into_iter().flatten() {
            for p in m.face_positions(g) {
                let d2 = (p.x - ux).powi(2) + (p.y - uy).powi(2);
                assert!(d2 >= r2 * (1.0 - 1e-9), "edge of face {f} is not Delaunay");
            }
        }
    }
    for v in 0..m.n_vertices() as u32 {
        let v = dg_mesh::VertexId(v);
        if !topo.is_boundary_vertex(v) {
            interior_valences.insert(topo.vertex_fan(v).len());
        }
    }
    assert!(
        interior_valences.len() >= 3,
        "irregular valences expected: {interior_valences:?}"
    );
}

fn bad_parameters<T: Real>() {
    assert!(matches!(
        generators::planar_grid::<T>(32768, 32768, T::one(), T::one()),
        Err(MeshError::InvalidParameter {
            name: "resolution",
            ..
        })
    ));
    assert!(matches!(
        generators::icosphere::<T>(11, T::one()),
        Err(MeshError::InvalidParameter { name: "level", .. })
    ));
    assert!(matches!(
        generators::icosphere::<T>(1, lit(f64::NAN)),
        Err(MeshError::InvalidParameter { name: "radius", .. })
    ));
    assert!(matches!(
        generators::icosphere::<T>(1, lit(-1.0)),
        Err(MeshError::InvalidParameter { .. })
    ));
    assert!(matches!(
        generators::torus::<T>(T::one(), lit(2.0), 10, 10),
        Err(MeshError::InvalidParameter { name: "minor", .. })
    ));
    assert!(matches!(
        generators::torus::<T>(T::one(), lit(0.2), 2, 10),
        Err(MeshError::InvalidParameter { name: "nu", .. })
    ));
    assert!(matches!(
        generators::planar_grid::<T>(1, 3, T::one(), T::one()),
        Err(MeshError::InvalidParameter { .. })
    ));
    assert!(matches!(
        generators::planar_delaunay::<T>(0, 1, T::one(), T::one()),
        Err(MeshError::InvalidParameter { .. })
    ));
    assert!(matches!(
        generators::torus_with::<T>(T::one(), lit(0.2), 5, 5, &Jitter::new(0.9, 0)),
        Err(MeshError::InvalidParameter {
            name: "jitter.amplitude",
            ..
        })
    ));
}

real_tests!(
    counts_and_orientation,
    jitter_stays_on_surface,
    deterministic_with_seed,
    bad_parameters
);
