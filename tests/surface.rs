//! The one-call `Surface`: curvature, fields, distances and matrices against closed forms, in
//! the input's indexing, for both scalars; bad input gives errors.

use dg_core::{Parallelism, Real, lit, to_f64};
use dg_mesh::generators;
use nearly_smooth::{FacePoint, FitPreset, Source, Surface, SurfaceError, SurfaceOptions};

/// Positions and faces of a generated mesh as plain arrays (what a user has).
fn arrays<T: Real>(mesh: &dg_mesh::TriMesh<T>) -> (Vec<[T; 3]>, Vec<[usize; 3]>) {
    let positions = mesh.positions().iter().map(|p| [p.x, p.y, p.z]).collect();
    let faces = mesh.faces().iter().map(|f| f.map(|i| i as usize)).collect();
    (positions, faces)
}

/// A few points inside every `stride`-th face, away from the vertices.
fn points<T: Real>(n_faces: usize, stride: usize) -> Vec<FacePoint<T>> {
    let weights = [[0.2, 0.3, 0.5], [0.6, 0.25, 0.15], [1.0 / 3.0; 3]];
    (0..n_faces)
        .step_by(stride)
        .flat_map(|f| weights.map(|b| FacePoint::new(f, b.map(lit::<T>))))
        .collect()
}

fn sphere_curvature<T: Real>(tolerance: f64) {
    let r = 2.0;
    let (positions, faces) = arrays(&generators::icosphere::<T>(4, lit(r)).unwrap());
    let surface = Surface::from_arrays(&positions, &faces, &SurfaceOptions::default()).unwrap();
    let at_vertices = surface.vertex_curvature().unwrap();
    let at_points = surface.curvature_at(&points(faces.len(), 7)).unwrap();
    for c in [&at_vertices, &at_points] {
        assert!(c.failed.is_empty());
        for i in 0..c.len() {
            assert!((to_f64(c.gaussian[i]) * r * r - 1.0).abs() < tolerance);
            assert!((to_f64(c.mean[i]) * r - 1.0).abs() < tolerance);
            // The normal of a sphere is the position over the radius.
            let p = c.position[i].map(to_f64);
            let n = c.normal[i].map(to_f64);
            let along = (0..3).map(|k| p[k] * n[k]).sum::<f64>() / r;
            assert!((along - 1.0).abs() < tolerance);
        }
    }
    assert_eq!(at_vertices.len(), positions.len());
}

#[test]
fn sphere_curvature_at_vertices_and_points_f64() {
    sphere_curvature::<f64>(2e-3);
}

#[test]
fn sphere_curvature_at_vertices_and_points_f32() {
    sphere_curvature::<f32>(5e-3);
}

/// `jet4` reproduces a quartic field exactly on an irregular flat mesh (its model class): value,
/// gradient, Hessian and Laplacian at any point; `jet3` a cubic one.
fn flat_exactness<T: Real>(preset: FitPreset, degree: u32, tolerance: f64) {
    let mesh = generators::planar_grid_with::<T>(
        13,
        11,
        lit(1.2),
        lit(1.0),
        &generators::Jitter::new(0.3, 7),
    )
    .unwrap();
    let (positions, faces) = arrays(&mesh);
    let options = SurfaceOptions::default().with_preset(preset);
    let surface = Surface::from_arrays(&positions, &faces, &options).unwrap();
    // f = x^d + x y^(d−1) − y²: its derivatives in closed form.
    let d = degree as i32;
    let f = |x: f64, y: f64| x.powi(d) + x * y.powi(d - 1) - y * y;
    let fx = |x: f64, y: f64| d as f64 * x.powi(d - 1) + y.powi(d - 1);
    let fy = |x: f64, y: f64| (d - 1) as f64 * x * y.powi(d - 2) - 2.0 * y;
    let fxx = |x: f64, _: f64| (d * (d - 1)) as f64 * x.powi(d - 2);
    let fxy = |_: f64, y: f64| (d - 1) as f64 * y.powi(d - 2);
    let fyy = |x: f64, y: f64| ((d - 1) * (d - 2)) as f64 * x * y.powi(d - 3) - 2.0;
    let values: Vec<T> = positions
        .iter()
        .map(|p| lit(f(to_f64(p[0]), to_f64(p[1]))))
        .collect();
    let field = surface.field(&values).unwrap();
    // Faces whose three corners got the full jet (corners of the grid have too few stencil
    // points and fall back to degree 2, as documented).
    let full = |v: u32| {
        let r = surface
            .fit()
            .unwrap()
            .report(dg_mesh::VertexId(v))
            .as_ref()
            .unwrap();
        r.fallback.is_none() && r.is_full_rank()
    };
    let exact_faces: Vec<usize> = (0..faces.len())
        .filter(|&f| mesh.faces()[f].iter().all(|&v| full(v)))
        .collect();
    assert!(exact_faces.len() > faces.len() / 2);
    let pts: Vec<FacePoint<T>> = points::<T>(faces.len(), 1)
        .into_iter()
        .filter(|p| exact_faces.binary_search(&p.face).is_ok())
        .collect();
    let e = surface.evaluate_field(&field, &pts).unwrap();
    let geometry = surface.curvature_at(&pts).unwrap();
    assert!(e.failed.is_empty() && geometry.failed.is_empty());
    for i in 0..e.len() {
        let [x, y, z] = geometry.position[i].map(to_f64);
        assert!(z.abs() < tolerance, "the plane is exact: z = {z}");
        assert!(to_f64(geometry.gaussian[i]).abs() < tolerance);
        let close = |a: T, b: f64| (to_f64(a) - b).abs() < tolerance * (1.0 + b.abs());
        assert!(close(e.value[i], f(x, y)));
        assert!(close(e.gradient[i][0], fx(x, y)) && close(e.gradient[i][1], fy(x, y)));
        assert!(close(e.hessian[i][0][0], fxx(x, y)));
        assert!(close(e.hessian[i][0][1], fxy(x, y)));
        assert!(close(e.hessian[i][1][1], fyy(x, y)));
        assert!(close(e.laplacian[i], fxx(x, y) + fyy(x, y)));
    }
}

#[test]
fn jet4_reproduces_quartic_fields_on_irregular_flat_meshes() {
    flat_exactness::<f64>(FitPreset::Jet4, 4, 1e-8);
    flat_exactness::<f32>(FitPreset::Jet4, 4, 1e-3);
}

#[test]
fn jet3_reproduces_cubic_fields_on_irregular_flat_meshes() {
    flat_exactness::<f64>(FitPreset::Jet3, 3, 1e-8);
}

/// On a flat grid the geodesic distance is the Euclidean one, and its field has a unit
/// gradient pointing away from the source.
#[test]
fn geodesic_field_on_a_plane_is_euclidean() {
    let mesh = generators::planar_grid::<f64>(21, 21, 1.0, 1.0).unwrap();
    let surface = Surface::from_mesh(mesh.clone(), &SurfaceOptions::default()).unwrap();
    let inside = FacePoint::new(100, [0.2, 0.3, 0.5]);
    let s = {
        let [a, b, c] = mesh.face_positions(dg_mesh::FaceId(100));
        a * 0.2 + b * 0.3 + c * 0.5
    };
    for (src, at) in [
        (Source::Vertex(220), [0.5, 0.5]),
        (Source::Point(inside), [s.x, s.y]),
    ] {
        let field = surface.geodesic_field(&[src]).unwrap();
        for (p, d) in mesh.positions().iter().zip(field.values()) {
            assert!((d - ((p.x - at[0]).hypot(p.y - at[1]))).abs() < 1e-12);
        }
        let pts = points::<f64>(mesh.n_faces(), 5);
        let e = surface.evaluate_field(&field, &pts).unwrap();
        let geometry = surface.curvature_at(&pts).unwrap();
        for i in 0..e.len() {
            let [x, y, _] = geometry.position[i];
            let r = (x - at[0]).hypot(y - at[1]);
            let interior = [x, y].iter().all(|c| (0.15..0.85).contains(c));
            if r > 0.2 && interior {
                // Smooth away from the source (and fitted two-sided away from the boundary):
                // a unit gradient, radial.
                let g = e.gradient[i];
                assert!((g[0].hypot(g[1]) - 1.0).abs() < 1e-2, "|∇d| at r = {r}");
                assert!((g[0] * (x - at[0]) + g[1] * (y - at[1])) / r > 0.99);
            }
        }
    }
}

/// The sparse operators agree with the per-vertex operators of the same fits.
#[test]
fn matrices_agree_with_vertex_operators() {
    let mesh = generators::icosphere::<f64>(3, 1.0).unwrap();
    let surface = Surface::from_mesh(mesh.clone(), &SurfaceOptions::default()).unwrap();
    let z: Vec<f64> = mesh.positions().iter().map(|p| p.z * p.z + p.x).collect();
    let at_vertices = surface
        .field_at_vertices(&surface.field(&z).unwrap())
        .unwrap();
    let lap = surface.laplacian_matrix().unwrap().apply(&z).unwrap();
    let grad = surface.gradient_matrix().unwrap().apply(&z).unwrap();
    for i in 0..z.len() {
        let scale = 1.0 + at_vertices.laplacian[i].abs();
        assert!((lap[i] - at_vertices.laplacian[i]).abs() < 1e-10 * scale);
        for k in 0..3 {
            assert!((grad[3 * i + k] - at_vertices.gradient[i][k]).abs() < 1e-10 * scale);
        }
    }
    let m = surface.fitting_matrix().unwrap();
    let k = surface.fit().unwrap().n_coefficients();
    assert_eq!(m.shape(), (k * z.len(), z.len()));
}

#[test]
fn parallel_and_sequential_agree_bit_for_bit() {
    let mesh = generators::irregular_sphere::<f64>(600, 3, 1.0).unwrap();
    let answer = |parallelism| {
        let options = SurfaceOptions::default().with_parallelism(parallelism);
        let surface = Surface::from_mesh(mesh.clone(), &options).unwrap();
        let x: Vec<f64> = mesh.positions().iter().map(|p| p.x).collect();
        let pts = points(mesh.n_faces(), 1);
        let field = surface.field(&x).unwrap();
        (
            surface.vertex_curvature().unwrap(),
            surface.curvature_at(&pts).unwrap(),
            surface.evaluate_field(&field, &pts).unwrap(),
        )
    };
    assert_eq!(answer(Parallelism::Sequential), answer(Parallelism::Rayon));
}

#[test]
fn bad_input_gives_errors() {
    let mesh = generators::icosphere::<f64>(1, 1.0).unwrap();
    let (positions, faces) = arrays(&mesh);
    let options = SurfaceOptions::default();
    let mut negative: Vec<[i64; 3]> = faces.iter().map(|f| f.map(|i| i as i64)).collect();
    negative[3][1] = -1;
    assert!(matches!(
        Surface::from_arrays(&positions, &negative, &options),
        Err(SurfaceError::BadIndex { face: 3 })
    ));
    let mut out_of_range = faces.clone();
    out_of_range[0][2] = positions.len();
    assert!(matches!(
        Surface::from_arrays(&positions, &out_of_range, &options),
        Err(SurfaceError::Repair(_))
    ));
    let mut nan = positions.clone();
    nan[2][0] = f64::NAN;
    assert!(Surface::from_arrays(&nan, &faces, &options).is_err());

    let surface = Surface::from_arrays(&positions, &faces, &options).unwrap();
    let other = Surface::from_arrays(&positions, &faces, &options).unwrap();
    assert!(matches!(
        surface.field(&[1.0, 2.0]),
        Err(SurfaceError::LengthMismatch { found: 2, .. })
    ));
    let field = other.field(&vec![0.0; positions.len()]).unwrap();
    assert!(matches!(
        surface.evaluate_field(&field, &[]),
        Err(SurfaceError::ForeignField)
    ));
    assert!(matches!(
        surface.curvature_at(&[FacePoint::new(faces.len(), [1.0, 0.0, 0.0])]),
        Err(SurfaceError::FaceOutOfRange { .. })
    ));
    assert!(matches!(
        surface.curvature_at(&[FacePoint::new(0, [0.5, 0.6, 0.1])]),
        Err(SurfaceError::Mesh(_))
    ));
    assert!(matches!(
        surface.geodesic_distances(&[Source::Vertex(positions.len())]),
        Err(SurfaceError::VertexOutOfRange { .. })
    ));
}

/// Distances equal the stored exact (MMP) references of the repository's test data.
#[test]
fn distances_match_the_stored_references() {
    let surface = Surface::<f64>::open(
        dg_testdata::path("meshes/bunny_500.obj"),
        &SurfaceOptions::default(),
    )
    .unwrap();
    let reference = dg_testdata::Csv::read("geodesic/bunny_500.csv");
    let sources = dg_testdata::geodesic_sources("bunny_500", "single");
    let d = surface
        .geodesic_distances(
            &sources
                .iter()
                .map(|&s| Source::Vertex(s as usize))
                .collect::<Vec<_>>(),
        )
        .unwrap();
    let positions = surface.mesh().positions();
    let (lo, hi) = positions
        .iter()
        .fold((positions[0], positions[0]), |(lo, hi), p| {
            (lo.inf(p), hi.sup(p))
        });
    let diagonal = (hi - lo).norm();
    let expected = reference.column("single");
    assert_eq!(d.len(), expected.len());
    for (a, b) in d.iter().zip(&expected) {
        assert!((a - b).abs() < 1e-12 * diagonal, "{a} vs {b}");
    }
}
