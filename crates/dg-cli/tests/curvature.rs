//! `dg curvature`: the column contract, per-vertex and per-sample rows, both methods, PLY output,
//! and the closed-form curvature of a sphere within the fits' second-order discretisation error.

use crate::common::*;

const HEADER: &str = "x,y,z,nx,ny,nz,K,H,k1,k2,d1x,d1y,d1z,d2x,d2y,d2z,g11,g12,g22";

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn row3(cols: &[Vec<f64>], first: usize, i: usize) -> [f64; 3] {
    [cols[first][i], cols[first + 1][i], cols[first + 2][i]]
}

/// Checks every row against the sphere of `radius` about the origin: finite values, K = 1/R²,
/// H = k1 = k2 = 1/R, unit outward normal, orthonormal principal frame in the tangent plane,
/// positive definite metric.
///
/// The baseline interpolates principal directions transported into the face plane and the
/// vertex normals separately, so with `in_face_plane` its directions are only O(h)-close to
/// orthogonal to its normal.
fn check_sphere_rows(cols: &[Vec<f64>], radius: f64, h: f64, in_face_plane: bool) {
    let tol = discretisation(h, radius);
    for i in 0..cols[0].len() {
        for (c, col) in cols.iter().enumerate() {
            assert!(col[i].is_finite(), "row {i} column {c} is not finite");
        }
        let p = row3(cols, 0, i);
        let n = row3(cols, 3, i);
        let (k, hm, k1, k2) = (cols[6][i], cols[7][i], cols[8][i], cols[9][i]);
        assert!((k * radius * radius - 1.0).abs() <= tol, "row {i}: K = {k}");
        assert!((hm * radius - 1.0).abs() <= tol, "row {i}: H = {hm}");
        assert!(k1 >= k2 && (k1 * radius - 1.0).abs() <= tol && (k2 * radius - 1.0).abs() <= tol);
        assert!((dot(n, n) - 1.0).abs() <= round_off(1.0), "unit normal");
        let r = dot(p, p).sqrt();
        assert!(dot(n, p) / r > 1.0 - tol, "outward normal, row {i}");
        let (d1, d2) = (row3(cols, 10, i), row3(cols, 13, i));
        assert!((dot(d1, d1) - 1.0).abs() <= round_off(1.0));
        assert!((dot(d2, d2) - 1.0).abs() <= round_off(1.0));
        assert!(
            dot(d1, d2).abs() <= round_off(1.0),
            "row {i}: d1.d2 = {}",
            dot(d1, d2)
        );
        let normal_tol = if in_face_plane {
            h / radius
        } else {
            round_off(1.0)
        };
        assert!(
            dot(d1, n).abs() <= normal_tol,
            "row {i}: d1.n = {}",
            dot(d1, n)
        );
        let (g11, g12, g22) = (cols[16][i], cols[17][i], cols[18][i]);
        assert!(
            g11 > 0.0 && g11 * g22 - g12 * g12 > 0.0,
            "metric positive definite"
        );
    }
}

#[test]
fn per_vertex_curvature_of_a_sphere_matches_the_closed_form() {
    let dir = tempfile::tempdir().unwrap();
    let radius = 2.0;
    let (mesh, p, _, h) = icosphere_file(dir.path(), 3, radius);
    let out = ok(&dg(&["curvature", s(&mesh)]));
    let cols = parse_csv(&out, HEADER);
    assert_eq!(cols[0].len(), p.len(), "one row per vertex");
    check_sphere_rows(&cols, radius, h, false);
    // At the vertices the position is the vertex itself (the quadric interpolates it).
    for (i, v) in p.iter().enumerate() {
        assert_eq!(row3(&cols, 0, i), *v);
    }
    // Both methods agree at the vertices.
    let linear = ok(&dg(&["curvature", s(&mesh), "--method", "linear"]));
    assert_eq!(linear, out);
}

#[test]
fn curvature_at_samples_with_both_methods() {
    let dir = tempfile::tempdir().unwrap();
    let radius = 2.0;
    let (mesh, _, f, h) = icosphere_file(dir.path(), 3, radius);
    let samples = dir.path().join("s.csv");
    ok(&dg(&[
        "sample",
        s(&mesh),
        "--poisson",
        "120",
        "--seed",
        "4",
        "-o",
        s(&samples),
    ]));
    let smooth = ok(&dg(&["curvature", s(&mesh), "--at", s(&samples)]));
    let cols = parse_csv(&smooth, HEADER);
    assert_eq!(cols[0].len(), 120, "one row per sample");
    check_sphere_rows(&cols, radius, h, false);
    // The blended surface lies close to the sphere: O(h²) relative.
    for i in 0..120 {
        let p = row3(&cols, 0, i);
        let r = dot(p, p).sqrt();
        assert!((r / radius - 1.0).abs() <= discretisation(h, radius));
    }
    let csv = dir.path().join("lin.csv");
    ok(&dg(&[
        "curvature",
        s(&mesh),
        "--at",
        s(&samples),
        "--method",
        "linear",
        "-o",
        s(&csv),
    ]));
    let lin = parse_csv(&std::fs::read_to_string(&csv).unwrap(), HEADER);
    check_sphere_rows(&lin, radius, h, true);
    // The baseline's points are on the flat faces and its metric is that of the face frame.
    let rows = parse_csv(
        &std::fs::read_to_string(&samples).unwrap(),
        "face,alpha,beta",
    );
    let mesh_positions = dg_mesh::io::read_mesh::<f64>(&mesh).unwrap().mesh;
    for i in 0..120 {
        assert_eq!((lin[16][i], lin[17][i], lin[18][i]), (1.0, 0.0, 1.0));
        let face = f[rows[0][i] as usize];
        let (a, b) = (rows[1][i], rows[2][i]);
        let x: Vec<f64> = (0..3)
            .map(|c| {
                let q = |v: u32| mesh_positions.positions()[v as usize][c];
                (1.0 - a - b) * q(face[0]) + a * q(face[1]) + b * q(face[2])
            })
            .collect();
        for c in 0..3 {
            assert!((lin[c][i] - x[c]).abs() <= round_off(radius));
        }
    }
}

#[test]
fn ply_output_carries_the_columns_as_vertex_properties() {
    let dir = tempfile::tempdir().unwrap();
    let (mesh, p, f, _) = icosphere_file(dir.path(), 2, 1.0);
    let csv = ok(&dg(&["curvature", s(&mesh)]));
    let cols = parse_csv(&csv, HEADER);
    let ply = dir.path().join("c.ply");
    ok(&dg(&["curvature", s(&mesh), "-o", s(&ply)]));
    let loaded = dg_mesh::io::read_mesh::<f64>(&ply).unwrap();
    assert_eq!(loaded.mesh.n_vertices(), p.len());
    assert_eq!(loaded.mesh.faces(), &f[..]);
    for (k, name) in HEADER.split(',').enumerate().skip(3) {
        assert_eq!(
            loaded.vertex_property(name),
            Some(&cols[k][..]),
            "property {name}"
        );
    }
}

#[test]
fn thread_count_does_not_change_the_tables() {
    let dir = tempfile::tempdir().unwrap();
    let (mesh, _, _, _) = icosphere_file(dir.path(), 2, 1.0);
    let samples = dir.path().join("s.csv");
    ok(&dg(&[
        "sample",
        s(&mesh),
        "--regular",
        "2",
        "-o",
        s(&samples),
    ]));
    for cmd in [
        vec!["curvature", s(&mesh), "--at", s(&samples)],
        vec!["field", s(&mesh), "--geodesic", "1,7", "--at", s(&samples)],
        vec!["field", s(&mesh), "--geodesic", "4", "--method", "linear"],
    ] {
        let mut one = vec!["--threads", "1"];
        one.extend(&cmd);
        let mut two = vec!["--threads", "2"];
        two.extend(&cmd);
        assert_eq!(ok(&dg(&one)), ok(&dg(&two)), "{cmd:?}");
    }
}
