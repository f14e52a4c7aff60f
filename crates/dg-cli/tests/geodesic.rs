//! `dg geodesic`: on a flat convex grid the exact geodesic distance is the Euclidean distance.

use crate::common::*;

fn euclid(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

#[test]
fn distances_from_vertices_and_points_are_euclidean_on_a_flat_grid() {
    let dir = tempfile::tempdir().unwrap();
    let (p, f) = grid(6);
    let mesh = write_obj(dir.path(), "grid.obj", &p, &f);
    // Two vertex sources and one point source inside face 17.
    let (alpha, beta) = (0.25, 0.5);
    let face = f[17];
    let q: Vec<f64> = (0..3)
        .map(|c| {
            (1.0 - alpha - beta) * p[face[0] as usize][c]
                + alpha * p[face[1] as usize][c]
                + beta * p[face[2] as usize][c]
        })
        .collect();
    let q = [q[0], q[1], q[2]];
    let out = ok(&dg(&[
        "geodesic",
        s(&mesh),
        "--source",
        "0,48",
        "--source-point",
        "17:0.25:0.5",
    ]));
    let cols = parse_csv(&out, "distance");
    assert_eq!(cols[0].len(), p.len(), "one row per vertex");
    for (v, d) in cols[0].iter().enumerate() {
        let expected = euclid(p[v], p[0])
            .min(euclid(p[v], p[48]))
            .min(euclid(p[v], q));
        assert!(
            (d - expected).abs() <= round_off(1.0),
            "vertex {v}: {d} vs {expected}"
        );
    }
}

#[test]
fn csv_ply_and_stdout_outputs_agree() {
    let dir = tempfile::tempdir().unwrap();
    let (p, f) = grid(3);
    let mesh = write_obj(dir.path(), "grid.obj", &p, &f);
    let stdout_default = ok(&dg(&["geodesic", s(&mesh), "--source", "5"]));
    let stdout_dash = ok(&dg(&["geodesic", s(&mesh), "--source", "5", "-o", "-"]));
    assert_eq!(stdout_default, stdout_dash);
    let csv = dir.path().join("d.csv");
    assert_eq!(
        ok(&dg(&["geodesic", s(&mesh), "--source", "5", "-o", s(&csv)])),
        ""
    );
    assert_eq!(std::fs::read_to_string(&csv).unwrap(), stdout_default);
    let ply = dir.path().join("d.ply");
    ok(&dg(&[
        "--quiet",
        "geodesic",
        s(&mesh),
        "--source",
        "5",
        "-o",
        s(&ply),
    ]));
    let loaded = dg_mesh::io::read_mesh::<f64>(&ply).unwrap();
    assert_eq!(loaded.mesh.n_vertices(), p.len());
    assert_eq!(loaded.mesh.faces(), &f[..]);
    let from_csv = &parse_csv(&stdout_default, "distance")[0];
    assert_eq!(loaded.vertex_property("distance"), Some(&from_csv[..]));
    // Source vertex 5 has distance exactly 0.
    assert_eq!(from_csv[5], 0.0);
}

#[test]
fn repeated_source_options_accumulate() {
    let dir = tempfile::tempdir().unwrap();
    let (p, f) = grid(3);
    let mesh = write_obj(dir.path(), "grid.obj", &p, &f);
    let a = ok(&dg(&["geodesic", s(&mesh), "--source", "0,15"]));
    let b = ok(&dg(&[
        "geodesic",
        s(&mesh),
        "--source",
        "0",
        "--source",
        "15",
    ]));
    assert_eq!(a, b);
    let only_point = ok(&dg(&["geodesic", s(&mesh), "--source-point", "0:0:0"]));
    let at_vertex = ok(&dg(&["geodesic", s(&mesh), "--source", "0"]));
    let (x, y) = (
        &parse_csv(&only_point, "distance")[0],
        &parse_csv(&at_vertex, "distance")[0],
    );
    for (a, b) in x.iter().zip(y) {
        assert!((a - b).abs() <= round_off(1.0));
    }
}

#[test]
fn unreachable_vertices_get_infinity() {
    let dir = tempfile::tempdir().unwrap();
    let (mut p, mut f) = octahedron();
    let (q, g) = octahedron();
    p.extend(q.iter().map(|x| [x[0] + 5.0, x[1], x[2]]));
    f.extend(g.iter().map(|t| t.map(|v| v + 6)));
    let mesh = write_obj(dir.path(), "two.obj", &p, &f);
    let out = dg(&["geodesic", s(&mesh), "--source", "0"]);
    let d = &parse_csv(&ok(&out), "distance")[0];
    assert!(d[..6].iter().all(|x| x.is_finite()));
    assert!(d[6..].iter().all(|x| *x == f64::INFINITY));
}

#[test]
fn thread_count_does_not_change_the_output() {
    let dir = tempfile::tempdir().unwrap();
    let (p, f) = grid(5);
    let mesh = write_obj(dir.path(), "grid.obj", &p, &f);
    let one = ok(&dg(&[
        "--threads",
        "1",
        "geodesic",
        s(&mesh),
        "--source",
        "3,20",
    ]));
    let two = ok(&dg(&[
        "geodesic",
        s(&mesh),
        "--source",
        "3,20",
        "--threads",
        "2",
    ]));
    let all = ok(&dg(&["geodesic", s(&mesh), "--source", "3,20"]));
    assert_eq!(one, two);
    assert_eq!(one, all);
}
