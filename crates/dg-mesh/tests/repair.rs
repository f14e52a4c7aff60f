//! Repair: the public test models of `data/real/` with their documented defects, the nasty
//! corpus of `data/nasty/` with the expected answer for each file, and the maps.

use dg_core::{Real, Vector3, lit, to_f64};
use dg_mesh::io::{IoError, RepairedFile, read_mesh, read_mesh_repaired, read_polygon_soup};
use dg_mesh::repair::{DEFAULT_MAX_EAR_CLIPPING_CORNERS, Element};
use dg_mesh::{
    FaceId, NonOrientable, PolygonSoup, RepairError, RepairKind, RepairOptions, TriMesh, VertexId,
    repair,
};

use crate::real_tests;

fn read<T: Real>(relative: &str, options: &RepairOptions) -> RepairedFile<T> {
    read_mesh_repaired::<T>(dg_testdata::path(relative), options)
        .unwrap_or_else(|e| panic!("{relative}: {e}"))
}

fn defaults() -> RepairOptions {
    RepairOptions::default()
}

/// The kinds of defect repaired (triangulation and unreferenced vertices aside).
fn defects(file: &RepairedFile<impl Real>) -> Vec<RepairKind> {
    file.repaired
        .report
        .actions
        .iter()
        .filter(|a| a.kind.is_defect())
        .map(|a| a.kind)
        .collect()
}

/// Checks the maps of a repair against the input soup: every kept input triangle maps to a
/// mesh face whose corners (under the permutation) are at the input corners' positions, and
/// a point inside maps to the same 3D point; values follow the vertices.
fn check_maps<T: Real>(relative: &str, file: &RepairedFile<T>) {
    let soup = read_polygon_soup::<T>(dg_testdata::path(relative))
        .unwrap()
        .soup;
    let (mesh, maps) = (&file.repaired.mesh, &file.repaired.maps);
    assert_eq!(maps.n_input_vertices(), soup.n_vertices());
    assert_eq!(maps.n_mesh_vertices(), mesh.n_vertices());
    let tol = lit::<T>(64.0) * dg_core::epsilon::<T>();
    let scale = {
        let (lo, hi) = mesh.bounding_box();
        (hi - lo).norm()
    };
    for t in 0..maps.n_input_triangles() {
        let input = maps.input_triangle(t).map(|i| soup.positions()[i as usize]);
        let Some(map) = maps.triangle_to_face(t) else {
            continue;
        };
        let corners = mesh.face_positions(map.face);
        for k in 0..3 {
            assert_eq!(
                corners[k], input[map.perm[k] as usize],
                "{relative}: triangle {t}"
            );
        }
        let bary = [lit::<T>(0.2), lit(0.3), lit(0.5)];
        let at_input = input[0] * bary[0] + input[1] * bary[1] + input[2] * bary[2];
        let point = maps.point_to_mesh(t, bary).unwrap();
        assert!((point.position(mesh) - at_input).norm() <= tol * scale);
    }
    // A function of position carried to the mesh and back: exact, no disagreement (welding is
    // exact here), NaN only for unreferenced input vertices.
    let x: Vec<T> = soup.positions().iter().map(|p| p.x).collect();
    let on_mesh = maps.values_to_mesh(&x).unwrap();
    assert!(on_mesh.disagreeing.is_empty());
    for (v, value) in on_mesh.values.iter().enumerate() {
        assert_eq!(*value, mesh.position(VertexId(v as u32)).x);
    }
    let back = maps.values_to_input(&on_mesh.values).unwrap();
    for (i, value) in back.iter().enumerate() {
        match maps.mesh_vertex(i) {
            Some(_) => assert_eq!(*value, x[i]),
            None => assert!(to_f64(*value).is_nan()),
        }
    }
    for f in 0..mesh.n_faces() {
        let t = maps.face_to_triangle(FaceId(f as u32));
        assert_eq!(maps.triangle_to_face(t).unwrap().face, FaceId(f as u32));
    }
}

#[test]
fn every_real_model_repairs_into_a_manifold_mesh_with_its_documented_defects() {
    use RepairKind::*;
    for (name, expected) in [
        ("cow", vec![NonManifoldVerticesSplit]),
        ("teapot", vec![VerticesWelded, NonManifoldVerticesSplit]),
        (
            "suzanne",
            vec![
                VerticesWelded,
                DuplicateFacesDropped,
                NonManifoldEdgesCut,
                NonManifoldVerticesSplit,
            ],
        ),
        (
            "beetle",
            vec![NonManifoldEdgesCut, FacesFlipped, NonManifoldVerticesSplit],
        ),
        ("alligator", vec![]),
        ("woody", vec![]),
        ("homer", vec![]),
        ("rocker-arm", vec![]),
    ] {
        let relative = format!("real/{name}.obj");
        let file = read::<f64>(&relative, &defaults());
        assert_eq!(defects(&file), expected, "{name}: {}", file.repaired.report);
        check_maps(&relative, &file);
        // Strict mode refuses exactly the models with defects, naming the first.
        let strict =
            read_mesh_repaired::<f64>(dg_testdata::path(&relative), &RepairOptions::strict());
        match (expected.first(), strict) {
            (None, Ok(_)) => {}
            (
                Some(kind),
                Err(IoError::Repair {
                    source: RepairError::Refused { action },
                    ..
                }),
            ) => {
                assert_eq!(action.kind, *kind, "{name}");
            }
            (_, other) => panic!("{name}: strict gave {other:?}"),
        }
    }
}

#[test]
fn real_model_defects_have_their_documented_sizes() {
    // data/README.md: the cow has one non-manifold vertex and is closed.
    let cow = read::<f64>("real/cow.obj", &defaults());
    let before = read_polygon_soup::<f64>(dg_testdata::path("real/cow.obj"))
        .unwrap()
        .soup;
    assert_eq!(
        cow.repaired
            .report
            .count(RepairKind::NonManifoldVerticesSplit),
        1
    );
    assert_eq!(cow.repaired.mesh.n_vertices(), before.n_vertices() + 1);
    assert_eq!(cow.repaired.mesh.topology().n_boundary_edges(), 0);
    // The teapot: 403 duplicated positions.
    let teapot = read::<f64>("real/teapot.obj", &defaults());
    assert_eq!(
        teapot.repaired.report.count(RepairKind::VerticesWelded),
        403
    );
    // Suzanne: 2 duplicated positions, one duplicated face, an edge on 4 faces (3 once the
    // duplicate is gone).
    let suzanne = read::<f64>("real/suzanne.obj", &defaults());
    let r = &suzanne.repaired.report;
    assert_eq!(r.count(RepairKind::VerticesWelded), 2);
    assert_eq!(r.count(RepairKind::DuplicateFacesDropped), 1);
    assert_eq!(r.count(RepairKind::NonManifoldEdgesCut), 1);
    // The beetle: 47 edges on 3 or more faces.
    let beetle = read::<f64>("real/beetle.obj", &defaults());
    assert_eq!(
        beetle
            .repaired
            .report
            .count(RepairKind::NonManifoldEdgesCut),
        47
    );
    // Clean models come back unchanged: same arrays as the strict reader.
    for name in ["alligator", "woody", "homer", "rocker-arm"] {
        let relative = format!("real/{name}.obj");
        let strict = read_mesh::<f64>(dg_testdata::path(&relative)).unwrap().mesh;
        let repaired = read::<f64>(&relative, &defaults()).repaired;
        assert!(repaired.report.is_empty(), "{name}: {}", repaired.report);
        assert_eq!(repaired.mesh.positions(), strict.positions(), "{name}");
        assert_eq!(repaired.mesh.faces(), strict.faces(), "{name}");
    }
    let homer = read::<f64>("real/homer.obj", &defaults()).repaired.mesh;
    assert_eq!(homer.topology().genus(), Some(0));
    let rocker = read::<f64>("real/rocker-arm.obj", &defaults())
        .repaired
        .mesh;
    assert_eq!(rocker.topology().genus(), Some(1));
}

/// Angle defect over a third of the star area: the discrete Gaussian curvature.
fn angle_defect_curvature<T: Real>(mesh: &TriMesh<T>) -> (Vec<f64>, Vec<f64>) {
    let mut defect = vec![std::f64::consts::TAU; mesh.n_vertices()];
    let mut area = vec![0.0; mesh.n_vertices()];
    for f in 0..mesh.n_faces() {
        let face = FaceId(f as u32);
        let p = mesh.face_positions(face).map(|q| q.map(to_f64));
        let a = to_f64(mesh.face_area(face));
        for (k, v) in mesh.face_vertices(face).iter().enumerate() {
            let e1 = p[(k + 1) % 3] - p[k];
            let e2 = p[(k + 2) % 3] - p[k];
            defect[v.index()] -= e1.angle(&e2);
            area[v.index()] += a / 3.0;
        }
    }
    (
        defect.iter().zip(&area).map(|(d, a)| d / a).collect(),
        defect,
    )
}

fn welded_sphere_soup_is_a_closed_unit_sphere<T: Real>() {
    let file = read::<T>("nasty/sphere_soup.obj", &defaults());
    let mesh = &file.repaired.mesh;
    let reference = read_mesh::<T>(dg_testdata::path("meshes/icosphere_L2.obj"))
        .unwrap()
        .mesh;
    assert_eq!(
        (mesh.n_vertices(), mesh.n_faces()),
        (reference.n_vertices(), reference.n_faces())
    );
    assert_eq!(mesh.topology().euler_characteristic(), 2);
    assert_eq!(mesh.topology().n_boundary_edges(), 0);
    assert_eq!(
        file.repaired.report.count(RepairKind::VerticesWelded),
        3 * mesh.n_faces() - mesh.n_vertices()
    );
    // Gauss–Bonnet exactly (total angle defect 2πχ = 4π), and K ≈ 1 at every vertex
    // (icosphere L2, h ≈ 0.3: the angle defect is within 20% at the valence-5 vertices).
    let (k, defect) = angle_defect_curvature(mesh);
    assert!((defect.iter().sum::<f64>() - 4.0 * std::f64::consts::PI).abs() < 1e-4);
    for (v, kv) in k.iter().enumerate() {
        assert!((kv - 1.0).abs() < 0.2, "vertex {v}: K = {kv}");
    }
    // Unwelded, the same soup is 320 separate triangles: the silent wrong answer of the issue.
    let unwelded = read::<T>("nasty/sphere_soup.obj", &defaults().without_weld());
    assert_eq!(unwelded.repaired.mesh.topology().n_components(), 320);
    assert!(unwelded.repaired.report.is_empty());
    check_maps("nasty/sphere_soup.obj", &file);
}

fn a_uv_seam_is_welded_into_the_closed_torus<T: Real>() {
    let file = read::<T>("nasty/uv_seam.obj", &defaults());
    let torus = read_mesh::<T>(dg_testdata::path("meshes/torus_reg_20x8.obj"))
        .unwrap()
        .mesh;
    let mesh = &file.repaired.mesh;
    assert_eq!(file.repaired.report.count(RepairKind::VerticesWelded), 8);
    assert_eq!(mesh.faces(), torus.faces());
    assert_eq!(mesh.topology().genus(), Some(1));
    // The seam copies (input vertices 160..168) carry the values of the vertices they weld to.
    let maps = &file.repaired.maps;
    for j in 0..8 {
        assert_eq!(maps.mesh_vertex(160 + j), Some(VertexId(j as u32)));
    }
}

fn a_flipped_face_is_reoriented_and_points_keep_their_position<T: Real>() {
    let file = read::<T>("nasty/flipped_face.obj", &defaults());
    let reference = read_mesh::<T>(dg_testdata::path("meshes/icosphere_L1.obj"))
        .unwrap()
        .mesh;
    let r = &file.repaired;
    assert_eq!(r.report.count(RepairKind::FacesFlipped), 1);
    assert_eq!(
        r.report.get(RepairKind::FacesFlipped).unwrap().examples,
        vec![Element::Triangle(5)]
    );
    for f in 0..reference.n_faces() {
        let face = FaceId(f as u32);
        assert_eq!(r.mesh.face_normal(face), reference.face_normal(face));
    }
    let map = r.maps.triangle_to_face(5).unwrap();
    assert!(map.is_flipped());
    assert!(!r.maps.triangle_to_face(4).unwrap().is_flipped());
    check_maps("nasty/flipped_face.obj", &file);
}

fn duplicate_and_repeated_index_faces_are_dropped<T: Real>() {
    let file = read::<T>("nasty/duplicate_face.obj", &defaults());
    let reference = read_mesh::<T>(dg_testdata::path("meshes/icosphere_L1.obj"))
        .unwrap()
        .mesh;
    assert_eq!(defects(&file), vec![RepairKind::DuplicateFacesDropped]);
    assert_eq!(file.repaired.mesh.faces(), reference.faces());
    // The dropped duplicate (input triangle 80) maps onto the kept face 7.
    assert_eq!(
        file.repaired.maps.triangle_to_face(80).unwrap().face,
        FaceId(7)
    );
    check_maps("nasty/duplicate_face.obj", &file);

    let file = read::<T>("nasty/repeated_index.obj", &defaults());
    assert_eq!(defects(&file), vec![RepairKind::DegenerateFacesDropped]);
    assert_eq!(file.repaired.mesh.n_faces(), 4);
    assert_eq!(file.repaired.mesh.topology().euler_characteristic(), 2);
    assert!(matches!(
        file.repaired
            .maps
            .point_to_mesh(4, [lit::<T>(1.0), T::zero(), T::zero()]),
        Err(RepairError::FaceDropped { face: 4 })
    ));
}

fn fins_and_bow_ties_are_cut_apart<T: Real>() {
    // The fin: the tetrahedron keeps its two faces on the edge (the first pair in input
    // order), the fin gets its own copies of the edge's vertices.
    let file = read::<T>("nasty/fin.obj", &defaults());
    let r = &file.repaired;
    assert_eq!(r.report.count(RepairKind::NonManifoldEdgesCut), 1);
    let topo = r.mesh.topology();
    assert_eq!(topo.n_components(), 2);
    assert_eq!(topo.boundary_loops().len(), 1);
    assert_eq!(topo.boundary_loops()[0].len(), 3);
    let fin = r.maps.triangle_to_face(4).unwrap().face;
    let tet_faces: Vec<FaceId> = (0..4)
        .map(|t| r.maps.triangle_to_face(t).unwrap().face)
        .collect();
    assert!(
        tet_faces
            .iter()
            .all(|&f| topo.vertex_component(r.mesh.face_vertices(f)[0])
                != topo.vertex_component(r.mesh.face_vertices(fin)[0]))
    );
    check_maps("nasty/fin.obj", &file);
    // The bow-tie: vertex 0 becomes two vertices, one per triangle.
    let file = read::<T>("nasty/bowtie.obj", &defaults());
    let r = &file.repaired;
    assert_eq!(defects(&file), vec![RepairKind::NonManifoldVerticesSplit]);
    assert_eq!(r.mesh.n_vertices(), 6);
    let copies = r.maps.mesh_copies(0);
    assert_eq!(copies.len(), 2);
    assert_eq!(copies[0], VertexId(0));
    assert_eq!(r.mesh.position(copies[0]), r.mesh.position(copies[1]));
    // values_to_input reports the primary copy's value for the split vertex.
    let values: Vec<T> = (0..6).map(|v| lit(v as f64)).collect();
    assert_eq!(r.maps.values_to_input(&values).unwrap()[0], T::zero());
    check_maps("nasty/bowtie.obj", &file);
}

fn a_non_convex_octagon_keeps_area_seven_and_its_normal<T: Real>() {
    let file = read::<T>("nasty/octagon.obj", &defaults());
    let mesh = &file.repaired.mesh;
    assert_eq!(
        file.repaired.report.count(RepairKind::PolygonsEarClipped),
        1
    );
    assert_eq!(mesh.n_faces(), 6);
    assert!((to_f64(mesh.area()) - 7.0).abs() < 1e-5);
    for f in 0..6 {
        assert_eq!(
            mesh.face_normal(FaceId(f)),
            Vector3::new(T::zero(), T::zero(), T::one())
        );
    }
    // The strict reader triangulates the same way.
    let strict = read_mesh::<T>(dg_testdata::path("nasty/octagon.obj"))
        .unwrap()
        .mesh;
    assert!((to_f64(strict.area()) - 7.0).abs() < 1e-5);
}

fn a_moebius_strip_is_cut_or_refused<T: Real>() {
    let file = read::<T>("nasty/mobius.obj", &defaults());
    let r = &file.repaired;
    assert!(r.report.count(RepairKind::NonOrientableEdgesCut) >= 1);
    assert_eq!(r.mesh.n_faces(), 16);
    let refuse = defaults().with_non_orientable(NonOrientable::Refuse);
    for options in [refuse, RepairOptions::strict()] {
        let err =
            read_mesh_repaired::<T>(dg_testdata::path("nasty/mobius.obj"), &options).unwrap_err();
        assert!(err.to_string().contains("non-orientable"), "{err}");
        assert!(matches!(
            err,
            IoError::Repair {
                source: RepairError::NonOrientable { .. },
                ..
            }
        ));
    }
}

fn unreferenced_vertices_are_removed_and_get_nan<T: Real>() {
    let file = read::<T>("nasty/unreferenced.obj", &defaults());
    let r = &file.repaired;
    assert_eq!(r.report.count(RepairKind::UnreferencedVerticesRemoved), 1);
    assert!(r.report.is_clean());
    assert_eq!(r.mesh.n_vertices(), 4);
    assert_eq!(r.maps.mesh_vertex(4), None);
    let back = r.maps.values_to_input(&[T::one(); 4]).unwrap();
    assert_eq!(back.len(), 5);
    assert!(to_f64(back[4]).is_nan() && back[..4].iter().all(|&x| x == T::one()));
    assert!(RepairOptions::strict().strict);
    assert!(
        read_mesh_repaired::<T>(
            dg_testdata::path("nasty/unreferenced.obj"),
            &RepairOptions::strict()
        )
        .is_ok()
    );
}

fn a_valence_4000_fan_reads_clean<T: Real>() {
    let file = read::<T>("nasty/fan_4000.obj", &defaults());
    assert!(file.repaired.report.is_empty());
    assert_eq!(
        file.repaired.mesh.topology().vertex_degree(VertexId(0)),
        4000
    );
}

fn encodings_and_line_ends<T: Real>() {
    let err = read_mesh::<T>(dg_testdata::path("nasty/utf16.obj")).unwrap_err();
    assert!(err.to_string().contains("UTF-16"), "{err}");
    let err = read_mesh::<T>(dg_testdata::path("nasty/random.obj")).unwrap_err();
    assert!(err.to_string().contains("binary data"), "{err}");
    let cr = read_mesh::<T>(dg_testdata::path("nasty/cr_only.obj"))
        .unwrap()
        .mesh;
    assert_eq!((cr.n_vertices(), cr.n_faces()), (4, 4));
    let stl = read_mesh::<T>(dg_testdata::path("nasty/upper_solid.stl")).unwrap();
    assert_eq!(stl.report.encoding, dg_mesh::io::Encoding::Ascii);
    assert_eq!((stl.mesh.n_vertices(), stl.mesh.n_faces()), (4, 4));
    assert_eq!(stl.mesh.topology().euler_characteristic(), 2);
}

real_tests!(
    the_parallel_weld_repairs_a_generated_soup_like_one_thread,
    welded_sphere_soup_is_a_closed_unit_sphere,
    a_uv_seam_is_welded_into_the_closed_torus,
    a_flipped_face_is_reoriented_and_points_keep_their_position,
    duplicate_and_repeated_index_faces_are_dropped,
    fins_and_bow_ties_are_cut_apart,
    a_non_convex_octagon_keeps_area_seven_and_its_normal,
    a_moebius_strip_is_cut_or_refused,
    unreferenced_vertices_are_removed_and_get_nan,
    a_valence_4000_fan_reads_clean,
    encodings_and_line_ends,
    arrays_with_any_index_type_are_validated,
);

#[test]
fn huge_and_tiny_spheres_repair_like_the_unit_sphere() {
    let unit = read_mesh::<f64>(dg_testdata::path("meshes/icosphere_L2.obj"))
        .unwrap()
        .mesh;
    for (name, scale) in [
        ("nasty/sphere_1e100.obj", 1e100),
        ("nasty/sphere_1e-100.obj", 1e-100),
    ] {
        let r = read::<f64>(name, &defaults().with_weld_tolerance(1e-9)).repaired;
        assert!(r.report.is_empty(), "{name}: {}", r.report);
        assert_eq!(r.mesh.faces(), unit.faces());
        assert!(r.mesh.report().zero_area_faces.is_empty(), "{name}");
        assert!(r.mesh.report().near_degenerate_faces.is_empty(), "{name}");
        for (p, q) in r.mesh.positions().iter().zip(unit.positions()) {
            assert!((p / scale - q).norm() < 1e-15);
        }
        // A soup of the scaled sphere welds exactly as the unit one would.
        let soup = PolygonSoup::from_triangles(
            unit.faces()
                .iter()
                .flat_map(|f| f.map(|i| unit.positions()[i as usize] * scale))
                .collect(),
            &(0..unit.n_faces() as u32)
                .map(|f| [3 * f, 3 * f + 1, 3 * f + 2])
                .collect::<Vec<_>>(),
        );
        let welded = repair(soup, &defaults().with_weld_tolerance(1e-9)).unwrap();
        assert_eq!(welded.mesh.n_vertices(), unit.n_vertices());
        assert_eq!(welded.mesh.topology().euler_characteristic(), 2);
    }
}

#[test]
fn huge_polygons_are_fanned_when_convex_and_refused_when_not() {
    let n = 300_000usize;
    let circle = |k: usize, r: f64| {
        let t = std::f64::consts::TAU * k as f64 / n as f64;
        Vector3::new(r * t.cos(), r * t.sin(), 0.0)
    };
    let mut soup = PolygonSoup::new((0..n).map(|k| circle(k, 1.0)).collect());
    soup.push_polygon(&(0..n as u32).collect::<Vec<_>>());
    let r = repair(soup, &defaults()).unwrap();
    assert_eq!(r.mesh.n_faces(), n - 2);
    assert_eq!(r.report.count(RepairKind::PolygonsFanTriangulated), 1);
    // A star (every other corner pulled in) is not convex: refused at once, naming the limit.
    let mut star = PolygonSoup::new(
        (0..n)
            .map(|k| circle(k, if k % 2 == 0 { 1.0 } else { 0.9 }))
            .collect(),
    );
    star.push_polygon(&(0..n as u32).collect::<Vec<_>>());
    let err = repair(star, &defaults()).unwrap_err();
    assert_eq!(
        err,
        RepairError::PolygonTooLarge {
            polygon: 0,
            corners: n,
            limit: DEFAULT_MAX_EAR_CLIPPING_CORNERS
        }
    );
}

#[test]
fn input_errors_are_caught_before_numeric_work() {
    let p = vec![
        Vector3::new(0.0, 0.0, 0.0),
        Vector3::new(1.0, 0.0, 0.0),
        Vector3::new(0.0, f64::NAN, 0.0),
    ];
    let soup = PolygonSoup::from_triangles(p.clone(), &[[0, 1, 2]]);
    assert_eq!(
        repair(soup, &defaults()).unwrap_err(),
        RepairError::NonFiniteCoordinate { vertex: 2, axis: 1 }
    );
    let soup = PolygonSoup::from_triangles(p.clone(), &[[0, 1, 3]]);
    assert!(matches!(
        repair(soup, &defaults()).unwrap_err(),
        RepairError::IndexOutOfRange { index: 3, .. }
    ));
    assert_eq!(
        repair(PolygonSoup::new(p), &defaults()).unwrap_err(),
        RepairError::Empty
    );
    let finite = vec![
        Vector3::new(0.0, 0.0, 0.0),
        Vector3::new(1.0, 0.0, 0.0),
        Vector3::new(0.0, 1.0, 0.0),
    ];
    let soup = PolygonSoup::from_triangles(finite, &[[0, 1, 1]]);
    assert_eq!(
        repair(soup, &defaults()).unwrap_err(),
        RepairError::NothingLeft { dropped: 1 }
    );
    let ok = PolygonSoup::from_triangles(vec![Vector3::new(0.0, 0.0, 0.0); 3], &[[0, 1, 2]]);
    assert!(matches!(
        repair(ok, &defaults().with_weld_tolerance(f64::NAN)).unwrap_err(),
        RepairError::InvalidTolerance { .. }
    ));
}

#[test]
fn the_report_has_one_line_per_kind_and_is_empty_for_a_clean_mesh() {
    let file = read::<f64>("real/suzanne.obj", &defaults());
    let text = file.repaired.report.to_string();
    assert_eq!(text.lines().count(), file.repaired.report.actions.len());
    assert!(
        text.lines()
            .any(|l| l.starts_with("1 duplicate face dropped")),
        "{text}"
    );
    let clean = read::<f64>("real/homer.obj", &defaults());
    assert_eq!(clean.repaired.report.to_string(), "");
}

#[test]
fn a_closed_component_is_turned_outward() {
    // The tetrahedron with every face reversed: consistent, but inward.
    let file = read::<f64>("nasty/repeated_index.obj", &defaults());
    let tet = &file.repaired.mesh;
    let soup = PolygonSoup::from_triangles(
        tet.positions().to_vec(),
        &tet.faces()
            .iter()
            .map(|f| [f[0], f[2], f[1]])
            .collect::<Vec<_>>(),
    );
    let r = repair(soup, &defaults()).unwrap();
    assert_eq!(r.report.count(RepairKind::FacesFlipped), 4);
    assert_eq!(r.mesh.faces(), tet.faces());
}

fn arrays_with_any_index_type_are_validated<T: Real>() {
    let p: Vec<[T; 3]> = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
    ]
    .iter()
    .map(|q| q.map(lit::<T>))
    .collect();
    let tet = [[0u8, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]];
    let a = TriMesh::try_from_arrays(&p, &tet).unwrap();
    let b = TriMesh::try_from_arrays(&p, &tet.map(|f| f.map(i64::from))).unwrap();
    let c = TriMesh::try_from_arrays(&p, &tet.map(|f| f.map(usize::from))).unwrap();
    assert_eq!(a.faces(), b.faces());
    assert_eq!(a.faces(), c.faces());
    assert_eq!(a.topology().euler_characteristic(), 2);
    use dg_mesh::MeshError;
    assert!(matches!(
        TriMesh::try_from_arrays(&p, &[[0i32, 1, -2]]).unwrap_err(),
        MeshError::NegativeIndex {
            corner: 2,
            index: -2,
            ..
        }
    ));
    assert!(matches!(
        TriMesh::try_from_arrays(&p, &[[0u64, 1, 1 << 40]]).unwrap_err(),
        MeshError::IndexTooLarge { corner: 2, .. }
    ));
    assert!(matches!(
        TriMesh::try_from_arrays(&p, &[[0i64, 1, 4]]).unwrap_err(),
        MeshError::IndexOutOfRange { index: 4, .. }
    ));
}

/// The soup with every polygon on its own copies of its corners (what an STL file holds).
fn unwelded<T: Real>(soup: &PolygonSoup<T>) -> PolygonSoup<T> {
    let mut positions = Vec::with_capacity(soup.n_corners());
    let mut polygons = Vec::with_capacity(soup.n_polygons());
    for poly in soup.polygons() {
        let first = positions.len() as u32;
        positions.extend(poly.iter().map(|&i| soup.positions()[i as usize]));
        polygons.push((first..positions.len() as u32).collect::<Vec<_>>());
    }
    let mut out = PolygonSoup::new(positions);
    for poly in &polygons {
        out.push_polygon(poly);
    }
    out
}

/// Repairs `soup` on the calling thread and on rayon pools of 1, 2 and 3 threads (more than
/// the machine may have, on purpose): the same mesh (positions bit for bit), report and maps.
/// Returns the number of vertices welded.
fn repairs_alike<T: Real>(what: &str, soup: &PolygonSoup<T>) -> usize {
    let one_thread = defaults().with_parallelism(dg_core::Parallelism::Sequential);
    let reference = repair(soup.clone(), &one_thread).unwrap_or_else(|e| panic!("{what}: {e}"));
    let bits = |mesh: &TriMesh<T>| -> Vec<[u64; 3]> {
        mesh.positions()
            .iter()
            .map(|p| [p.x, p.y, p.z].map(|c| to_f64(c).to_bits()))
            .collect()
    };
    for threads in [1, 2, 3] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let options = defaults();
        assert!(options.parallelism.is_parallel());
        let parallel = pool
            .install(|| repair(soup.clone(), &options))
            .unwrap_or_else(|e| panic!("{what}, {threads} threads: {e}"));
        let context = format!("{what}, {threads} threads");
        assert_eq!(bits(&parallel.mesh), bits(&reference.mesh), "{context}");
        assert_eq!(parallel.mesh.faces(), reference.mesh.faces(), "{context}");
        assert_eq!(parallel.report, reference.report, "{context}");
        assert_eq!(parallel.maps, reference.maps, "{context}");
    }
    reference.report.count(RepairKind::VerticesWelded)
}

#[test]
fn the_parallel_weld_repairs_the_real_models_like_one_thread() {
    // Every file of data/real/ (the eight documented models at least).
    let mut names: Vec<String> = std::fs::read_dir(dg_testdata::path("real"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert!(names.len() >= 8, "data/real/: {names:?}");
    for name in names {
        let relative = format!("real/{name}");
        let soup = read_polygon_soup::<f64>(dg_testdata::path(&relative))
            .unwrap()
            .soup;
        repairs_alike(&relative, &soup);
        // Unwelded, every corner is welded to the first copy of its vertex (several chunks of
        // the parallel weld on the larger models).
        let apart = unwelded(&soup);
        let welded = repairs_alike(&format!("{relative}, unwelded"), &apart);
        let kept = apart.n_vertices() - welded;
        assert!(
            kept <= soup.n_vertices(),
            "{relative}: {kept} vertices kept"
        );
    }
}

fn the_parallel_weld_repairs_a_generated_soup_like_one_thread<T: Real>() {
    // A jittered torus, unwelded: 3 copies of each of 46,080 triangles' corners.
    let torus = dg_mesh::generators::torus_with::<T>(
        lit(1.0),
        lit(0.4),
        160,
        72,
        &dg_mesh::generators::Jitter::new(0.3, 4),
    )
    .unwrap();
    let soup = unwelded(&PolygonSoup::from_triangles(
        torus.positions().to_vec(),
        torus.faces(),
    ));
    let welded = repairs_alike("torus 160×72, unwelded", &soup);
    // Welding gives back the torus' own vertices.
    assert_eq!(soup.n_vertices() - welded, torus.n_vertices());
}
