//! The `Surface` on inputs that need repair: answers stay in the input's indexing and mean
//! the same points.

use dg_mesh::generators;
use dg_mesh::repair::{RepairKind, RepairOptions};
use nearly_smooth::{FacePoint, Source, Surface, SurfaceError, SurfaceOptions};

/// A unit icosphere as a soup: every face with its own three vertices (as many exporters
/// write).
fn sphere_soup() -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let mesh = generators::icosphere::<f64>(3, 1.0).unwrap();
    let mut positions = Vec::new();
    let mut faces = Vec::new();
    for f in mesh.faces() {
        let base = positions.len() as u32;
        for &v in f {
            let p = mesh.positions()[v as usize];
            positions.push([p.x, p.y, p.z]);
        }
        faces.push([base, base + 1, base + 2]);
    }
    (positions, faces)
}

#[test]
fn a_welded_soup_is_the_sphere_one_row_per_input_vertex() {
    let (positions, faces) = sphere_soup();
    let surface = Surface::from_arrays(&positions, &faces, &SurfaceOptions::default()).unwrap();
    let report = surface.repair_report().unwrap();
    assert_eq!(
        report.count(RepairKind::VerticesWelded) + surface.mesh().n_vertices(),
        positions.len()
    );
    assert_eq!(surface.mesh().topology().euler_characteristic(), 2);
    let c = surface.vertex_curvature().unwrap();
    assert_eq!(c.len(), positions.len());
    assert!(c.failed.is_empty());
    assert!(c.gaussian.iter().all(|k| (k - 1.0).abs() < 0.01));
    // A point given on an input face is the same 3D point (up to the blend's offset from the
    // flat face, O(h²) on a unit sphere).
    let f = 77;
    let bary = [0.2, 0.3, 0.5];
    let at = surface.curvature_at(&[FacePoint::new(f, bary)]).unwrap();
    let flat: Vec<f64> = (0..3)
        .map(|k| {
            (0..3)
                .map(|c| bary[c] * positions[faces[f][c] as usize][k])
                .sum()
        })
        .collect();
    let offset = (0..3)
        .map(|k| (at.position[0][k] - flat[k]).powi(2))
        .sum::<f64>();
    assert!(offset.sqrt() < 0.01);
    assert!((at.mean[0] - 1.0).abs() < 0.01, "outward normals: H > 0");

    // Sparse operators over the input vertices agree with the per-vertex operators.
    let x: Vec<f64> = positions.iter().map(|p| p[0]).collect();
    let per_vertex = surface
        .field_at_vertices(&surface.field(&x).unwrap())
        .unwrap();
    let lap = surface.laplacian_matrix().unwrap();
    assert_eq!(lap.matrix.shape(), (positions.len(), positions.len()));
    let lx = lap.apply(&x).unwrap();
    for i in 0..positions.len() {
        assert!((lx[i] - per_vertex.laplacian[i]).abs() < 1e-10 * (1.0 + lx[i].abs()));
        // Δx = −2H n_x = −2x on the unit sphere.
        assert!((lx[i] + 2.0 * x[i]).abs() < 0.02);
    }
}

#[test]
fn welded_duplicates_with_different_values_take_their_mean() {
    let (positions, faces) = sphere_soup();
    let surface = Surface::from_arrays(&positions, &faces, &SurfaceOptions::default()).unwrap();
    let mut values: Vec<f64> = positions.iter().map(|p| p[2]).collect();
    assert!(
        surface
            .field(&values)
            .unwrap()
            .disagreeing_vertices()
            .is_empty()
    );
    values[0] += 1.0;
    let field = surface.field(&values).unwrap();
    assert_eq!(field.disagreeing_vertices().len(), 1);
}

#[test]
fn a_flipped_face_keeps_its_points_and_outward_normals() {
    let mesh = generators::icosphere::<f64>(3, 1.0).unwrap();
    let positions: Vec<[f64; 3]> = mesh.positions().iter().map(|p| [p.x, p.y, p.z]).collect();
    let mut faces = mesh.faces().to_vec();
    faces[10].swap(1, 2);
    let surface = Surface::from_arrays(&positions, &faces, &SurfaceOptions::default()).unwrap();
    assert_eq!(
        surface
            .repair_report()
            .unwrap()
            .count(RepairKind::FacesFlipped),
        1
    );
    let bary = [0.6, 0.3, 0.1];
    let at = surface.curvature_at(&[FacePoint::new(10, bary)]).unwrap();
    let flat: Vec<f64> = (0..3)
        .map(|k| {
            (0..3)
                .map(|c| bary[c] * positions[faces[10][c] as usize][k])
                .sum()
        })
        .collect();
    let offset = (0..3)
        .map(|k| (at.position[0][k] - flat[k]).powi(2))
        .sum::<f64>();
    assert!(offset.sqrt() < 0.01);
    let along: f64 = (0..3).map(|k| at.normal[0][k] * at.position[0][k]).sum();
    assert!(along > 0.99, "the normal points outward");
}

#[test]
fn unreferenced_vertices_get_nan_rows_and_refuse_to_be_sources() {
    let mesh = generators::icosphere::<f64>(2, 1.0).unwrap();
    let mut positions: Vec<[f64; 3]> = mesh.positions().iter().map(|p| [p.x, p.y, p.z]).collect();
    positions.push([5.0, 5.0, 5.0]);
    let lonely = positions.len() - 1;
    let faces = mesh.faces().to_vec();
    let surface = Surface::from_arrays(&positions, &faces, &SurfaceOptions::default()).unwrap();
    let c = surface.vertex_curvature().unwrap();
    assert_eq!(c.len(), positions.len());
    assert_eq!(c.failed, vec![lonely]);
    assert!(c.gaussian[lonely].is_nan());
    let d = surface.geodesic_distances(&[Source::Vertex(0)]).unwrap();
    assert!(d[lonely].is_nan() && d[..lonely].iter().all(|x| x.is_finite()));
    assert!(matches!(
        surface.geodesic_distances(&[Source::Vertex(lonely)]),
        Err(SurfaceError::VertexNotOnSurface { .. })
    ));
    let lap = surface.laplacian_matrix().unwrap();
    assert_eq!(lap.undefined.len(), 1);
    assert_eq!(lap.undefined[0].index(), lonely);
}

#[test]
fn strict_mode_refuses_what_needs_repair() {
    let (positions, faces) = sphere_soup();
    let strict = SurfaceOptions::default().with_repair(RepairOptions::strict());
    assert!(matches!(
        Surface::from_arrays(&positions, &faces, &strict),
        Err(SurfaceError::Repair(_))
    ));
    let mesh = generators::icosphere::<f64>(2, 1.0).unwrap();
    let clean: Vec<[f64; 3]> = mesh.positions().iter().map(|p| [p.x, p.y, p.z]).collect();
    let surface = Surface::from_arrays(&clean, mesh.faces(), &strict).unwrap();
    assert!(surface.repair_report().unwrap().is_clean());
}

/// Every public model of `data/real` opens, with finite curvature at every input vertex that
/// lies on a face, one row per input vertex, and finite distances within the source's
/// component.
#[test]
fn the_public_models_open_and_answer_per_input_vertex() {
    for name in dg_testdata::list("real", "obj") {
        let path = dg_testdata::path(&format!("real/{name}.obj"));
        let soup = dg_mesh::io::read_polygon_soup::<f64>(&path).unwrap().soup;
        let surface = Surface::<f64>::open(&path, &SurfaceOptions::default())
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let c = surface.vertex_curvature().unwrap();
        assert_eq!(c.len(), soup.n_vertices(), "{name}");
        let maps = surface.repair_maps().unwrap();
        for (i, k) in c.gaussian.iter().enumerate() {
            let on_face = maps.mesh_vertex(i).is_some();
            let fitted = on_face
                && surface
                    .fit()
                    .unwrap()
                    .report(maps.mesh_vertex(i).unwrap())
                    .is_ok();
            assert_eq!(k.is_finite(), fitted, "{name}: vertex {i}");
        }
        let source = (0..soup.n_vertices())
            .find(|&i| maps.mesh_vertex(i).is_some())
            .unwrap();
        let d = surface
            .geodesic_distances(&[Source::Vertex(source)])
            .unwrap();
        assert_eq!(d.len(), soup.n_vertices());
        assert_eq!(d[source], 0.0);
        assert!(d.iter().all(|x| !x.is_finite() || *x >= 0.0));
    }
}
