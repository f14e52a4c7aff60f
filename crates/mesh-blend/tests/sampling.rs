//! Regular sampling, Poisson disk sampling and the reconstructed mesh.

use crate::real_tests;
use crate::support::{Setup, v64};
use dg_core::{Real, lit, to_f64};
use dg_mesh::generators;
use mesh_blend::{
    BlendError, Method, PoissonOptions, PoissonTarget, poisson_disk_samples, reconstruct_mesh,
    regular_samples,
};

fn regular_sampling_covers_every_face<T: Real>() {
    let mesh = generators::icosphere::<T>(1, lit(1.0)).unwrap();
    for k in [1, 2, 5] {
        let pts = regular_samples(&mesh, k).unwrap();
        assert_eq!(pts.len(), mesh.n_faces() * (k + 1) * (k + 2) / 2);
        for p in &pts {
            let s = to_f64(p.bary[0] + p.bary[1] + p.bary[2]);
            assert!((s - 1.0).abs() < 1e-6 && p.bary.iter().all(|b| *b >= T::zero()));
        }
    }
    assert!(matches!(
        regular_samples(&mesh, 0),
        Err(BlendError::InvalidParameter { .. })
    ));
}

fn reconstruction_is_a_welded_closed_mesh<T: Real>() {
    let radius = 1.5;
    let mesh = generators::icosphere::<T>(2, lit(radius)).unwrap();
    let setup = Setup::new(mesh);
    let eval = setup.evaluator(Method::Smooth);
    let k = 4;
    let rec = reconstruct_mesh(&eval, k).unwrap();
    let (v, e, f) = (
        setup.mesh.n_vertices(),
        setup.mesh.topology().n_edges(),
        setup.mesh.n_faces(),
    );
    assert_eq!(
        rec.mesh.n_vertices(),
        v + e * (k - 1) + f * (k - 1) * (k - 2) / 2
    );
    assert_eq!(rec.mesh.n_faces(), f * k * k);
    assert_eq!(rec.mesh.topology().euler_characteristic(), 2);
    assert_eq!(rec.mesh.topology().n_boundary_edges(), 0);
    assert_eq!(rec.samples.len(), rec.mesh.n_vertices());
    // Oriented like the input: outward normals.
    for fi in 0..rec.mesh.n_faces() as u32 {
        let fid = dg_mesh::FaceId(fi);
        let c = rec
            .mesh
            .face_positions(fid)
            .iter()
            .fold(nalgebra::Vector3::zeros(), |a, p| a + v64(p))
            / 3.0;
        assert!(v64(&rec.mesh.face_normal(fid)).dot(&c) > 0.0);
    }
    // The blended vertices are closer to the sphere than the flat RS points.
    let (mut blended, mut flat) = (0f64, 0f64);
    for (p, s) in rec.mesh.positions().iter().zip(&rec.samples) {
        blended = blended.max((v64(p).norm() - radius).abs());
        flat = flat.max((v64(&s.position(&setup.mesh)).norm() - radius).abs());
    }
    println!(
        "{}: max distance to the sphere: blended {blended:.2e}, flat {flat:.2e}",
        std::any::type_name::<T>()
    );
    assert!(blended < flat / 5.0);
}

fn flat_reconstruction_is_the_regular_tessellation<T: Real>() {
    let mesh = generators::planar_delaunay::<T>(60, 2, lit(1.0), lit(1.0)).unwrap();
    let setup = Setup::new(mesh);
    let eval = setup.evaluator(Method::Smooth);
    let rec = reconstruct_mesh(&eval, 3).unwrap();
    let topo = rec.mesh.topology();
    assert_eq!(
        topo.euler_characteristic(),
        setup.mesh.topology().euler_characteristic()
    );
    assert_eq!(topo.boundary_loops().len(), 1);
    let (v, e, f) = (
        setup.mesh.n_vertices(),
        setup.mesh.topology().n_edges(),
        setup.mesh.n_faces(),
    );
    assert_eq!(rec.mesh.n_vertices(), v + 2 * e + f);
    for (p, s) in rec.mesh.positions().iter().zip(&rec.samples) {
        assert!(
            (v64(p) - v64(&s.position(&setup.mesh))).norm() <= crate::support::tol::roundoff::<T>()
        );
    }
}

fn poisson_samples_respect_the_radius<T: Real>() {
    let mesh = generators::icosphere::<T>(2, lit(1.0)).unwrap();
    let opts = PoissonOptions {
        target: PoissonTarget::Count(300),
        seed: 11,
        ..Default::default()
    };
    let s = poisson_disk_samples(&mesh, &opts).unwrap();
    assert_eq!(s.points.len(), 300);
    assert!(
        s.points.windows(2).all(|w| w[0].face <= w[1].face),
        "sorted by face"
    );
    assert_eq!(s, poisson_disk_samples(&mesh, &opts).unwrap());
    let other = poisson_disk_samples(&mesh, &PoissonOptions { seed: 12, ..opts }).unwrap();
    assert_ne!(s.points, other.points);
    let x: Vec<_> = s.points.iter().map(|p| v64(&p.position(&mesh))).collect();
    let rounding = 64.0 * to_f64(dg_core::epsilon::<T>());
    for i in 0..x.len() {
        for j in 0..i {
            assert!(
                (x[i] - x[j]).norm() >= s.radius - rounding,
                "points {i} and {j} too close"
            );
        }
    }
    // A radius target saturates the surface: no point of a fine regular sampling is farther
    // than 2r from every sample (maximality of dart throwing, up to the failure budget).
    let r = 0.15;
    let s = poisson_disk_samples(
        &mesh,
        &PoissonOptions {
            target: PoissonTarget::Radius(r),
            seed: 3,
            max_failures: 5000,
        },
    )
    .unwrap();
    let x: Vec<_> = s.points.iter().map(|p| v64(&p.position(&mesh))).collect();
    for q in regular_samples(&mesh, 3).unwrap() {
        let q = v64(&q.position(&mesh));
        assert!(x.iter().any(|p| (p - q).norm() < 2.0 * r));
    }
    assert!(matches!(
        poisson_disk_samples(
            &mesh,
            &PoissonOptions {
                target: PoissonTarget::Radius(-1.0),
                ..opts
            }
        ),
        Err(BlendError::InvalidParameter { .. })
    ));
    assert!(matches!(
        poisson_disk_samples(
            &mesh,
            &PoissonOptions {
                target: PoissonTarget::Count(0),
                ..opts
            }
        ),
        Err(BlendError::InvalidParameter { .. })
    ));
}

/// Every pair of `points` at least `radius` apart, up to the rounding of recomputed positions.
fn assert_min_distance<T: Real>(mesh: &dg_mesh::TriMesh<T>, s: &mesh_blend::PoissonSamples<T>) {
    let x: Vec<_> = s.points.iter().map(|p| v64(&p.position(mesh))).collect();
    let rounding = 64.0 * to_f64(dg_core::epsilon::<T>()) * s.radius;
    for i in 0..x.len() {
        for j in 0..i {
            assert!(
                (x[i] - x[j]).norm() >= s.radius - rounding,
                "points {i} and {j} too close"
            );
        }
    }
}

fn poisson_samples_on_a_torus_respect_the_radius<T: Real>() {
    // Many samples on a surface that curves in every direction: every configuration of the
    // cells and bricks around a dart occurs.
    let mesh = generators::torus::<T>(lit(1.0), lit(0.4), 48, 24).unwrap();
    let opts = PoissonOptions {
        target: PoissonTarget::Count(4000),
        seed: 5,
        ..Default::default()
    };
    let s = poisson_disk_samples(&mesh, &opts).unwrap();
    assert_eq!(s.points.len(), 4000);
    assert_eq!(s, poisson_disk_samples(&mesh, &opts).unwrap());
    assert_min_distance(&mesh, &s);
}

#[test]
fn poisson_bricks_that_share_a_key_only_add_candidates() {
    // Two triangles 2²³ radii apart: the spatial hash packs brick coordinates modulo 2²¹, so
    // their bricks share keys. Both must still be sampled to saturation and at the radius.
    let far = f64::from(1u32 << 23);
    let p = [
        [0.0, 0.0, 0.0],
        [40.0, 0.0, 0.0],
        [0.0, 40.0, 0.0],
        [far, 0.0, 0.0],
        [far + 40.0, 0.0, 0.0],
        [far, 40.0, 0.0],
    ];
    let mesh = dg_mesh::TriMesh::<f64>::try_from_arrays(&p, &[[0u32, 1, 2], [3, 4, 5]]).unwrap();
    let r = 1.0;
    let s = poisson_disk_samples(
        &mesh,
        &PoissonOptions {
            target: PoissonTarget::Radius(r),
            seed: 2,
            max_failures: 5000,
        },
    )
    .unwrap();
    assert_min_distance(&mesh, &s);
    // Saturation: the disks of radius r around the samples cover each triangle, so each
    // holds at least (area / π r²) of them up to the boundary; ask for half of that.
    let area = 800.0;
    for f in [0, 1] {
        let n = s.points.iter().filter(|p| p.face.0 == f).count();
        assert!(
            n as f64 >= 0.5 * area / (std::f64::consts::PI * r * r),
            "face {f}: {n} samples"
        );
    }
}

real_tests!(
    poisson_samples_on_a_torus_respect_the_radius,
    regular_sampling_covers_every_face,
    reconstruction_is_a_welded_closed_mesh,
    flat_reconstruction_is_the_regular_tessellation,
    poisson_samples_respect_the_radius
);
