//! `dg field`: the column contract, exactness on a quadratic field over a flat mesh, and the
//! closed forms of the geodesic distance on a sphere.

use crate::common::*;

const HEADER: &str = "x,y,z,f,gx,gy,gz,hess_min,hess_max,laplacian";

#[test]
fn a_quadratic_field_on_a_flat_grid_is_reproduced_exactly() {
    let dir = tempfile::tempdir().unwrap();
    let n = 8;
    let (p, f) = grid(n);
    let mesh = write_obj(dir.path(), "grid.obj", &p, &f);
    // f = x² + xy: ∇f = (2x + y, x, 0), Hess = [[2, 1], [1, 0]] (eigenvalues 1 ± √2), Δf = 2.
    let values: String = p
        .iter()
        .map(|v| format!("{}\n", v[0] * v[0] + v[0] * v[1]))
        .collect();
    let values = write_text(dir.path(), "f.txt", &values);
    // Samples in faces whose vertices are all at least two rings from the boundary.
    let inner = |v: u32| {
        let [x, y, _] = p[v as usize];
        let lo = 2.0 / n as f64 - 1e-12;
        (lo..=1.0 - lo).contains(&x) && (lo..=1.0 - lo).contains(&y)
    };
    let mut text = String::from("face,alpha,beta\n");
    let mut faces = Vec::new();
    for (i, t) in f.iter().enumerate() {
        if t.iter().all(|&v| inner(v)) {
            text.push_str(&format!("{i},0.2,0.3\n{i},0.6,0.1\n{i},0,0\n"));
            faces.push(i);
        }
    }
    assert!(faces.len() >= 20);
    let samples = write_text(dir.path(), "s.csv", &text);
    let h = 1.0 / n as f64;
    // Every fit reproduces quadratics on a plane (the paper's 1-ring quadric needs valence
    // ≥ 5: the grid's inner vertices have 6).
    for (fit, method) in ["jet4", "jet3", "quadric", "paper"]
        .into_iter()
        .flat_map(|fit| [(fit, "smooth"), (fit, "linear")])
    {
        let out = ok(&dg(&[
            "field",
            s(&mesh),
            "--values",
            s(&values),
            "--at",
            s(&samples),
            "--method",
            method,
            "--fit",
            fit,
        ]));
        let cols = parse_csv(&out, HEADER);
        assert_eq!(cols[0].len(), 3 * faces.len());
        for i in 0..cols[0].len() {
            let (x, y) = (cols[0][i], cols[1][i]);
            assert!(cols[2][i].abs() <= round_off(1.0), "{method}: flat");
            let e = |got: f64, want: f64, k: i32| {
                assert!(
                    (got - want).abs() <= derivative_round_off(k, h),
                    "{fit} {method} row {i}: {got} vs {want}"
                );
            };
            // The baseline interpolates the values linearly (not exact for a quadratic);
            // its derivatives interpolate the exact constant Hessian and linear gradient.
            if method == "smooth" {
                e(cols[3][i], x * x + x * y, 0);
            }
            e(cols[4][i], 2.0 * x + y, 1);
            e(cols[5][i], x, 1);
            e(cols[6][i], 0.0, 1);
            e(cols[7][i], 1.0 - 2f64.sqrt(), 2);
            e(cols[8][i], 1.0 + 2f64.sqrt(), 2);
            e(cols[9][i], 2.0, 2);
        }
    }
}

#[test]
fn geodesic_distance_on_a_sphere_has_a_unit_tangent_gradient() {
    let dir = tempfile::tempdir().unwrap();
    let radius = 1.0;
    let (mesh, p, _, h) = icosphere_file(dir.path(), 4, radius);
    let out = ok(&dg(&["field", s(&mesh), "--geodesic", "0"]));
    let cols = parse_csv(&out, HEADER);
    assert_eq!(cols[0].len(), p.len(), "one row per vertex");
    let src = p[0];
    let mut checked = 0;
    for i in 0..p.len() {
        assert!(cols.iter().all(|c| c[i].is_finite()), "row {i} finite");
        let q = p[i];
        let cos = (q[0] * src[0] + q[1] * src[1] + q[2] * src[2]).clamp(-1.0, 1.0);
        let d = cos.acos();
        // Away from the source and its antipode, where d is not smooth (the fit's stencil
        // reaches about two edges).
        if d < 4.0 * h || d > std::f64::consts::PI - 4.0 * h {
            continue;
        }
        checked += 1;
        let g = (cols[4][i].powi(2) + cols[5][i].powi(2) + cols[6][i].powi(2)).sqrt();
        // The field is the polyhedral distance, O(h²) from the smooth one; its derivatives
        // lose one order each.
        assert!((g - 1.0).abs() <= h, "|grad d| = {g} at {i}");
    }
    assert!(checked > p.len() / 2);
    let ply = dir.path().join("f.ply");
    ok(&dg(&["field", s(&mesh), "--geodesic", "0", "-o", s(&ply)]));
    let loaded = dg_mesh::io::read_mesh::<f64>(&ply).unwrap();
    assert_eq!(loaded.vertex_property("f"), Some(&cols[3][..]));
    assert_eq!(loaded.vertex_property("laplacian"), Some(&cols[9][..]));
}

#[test]
fn a_field_on_a_disconnected_mesh_has_nan_rows_where_no_source_reaches() {
    let dir = tempfile::tempdir().unwrap();
    let (mut p, mut f) = octahedron();
    let (q, g) = octahedron();
    p.extend(q.iter().map(|x| [x[0] + 5.0, x[1], x[2]]));
    f.extend(g.iter().map(|t| t.map(|v| v + 6)));
    let mesh = write_obj(dir.path(), "two.obj", &p, &f);
    let o = dg(&["field", s(&mesh), "--geodesic", "0"]);
    let c = parse_csv(&ok(&o), HEADER);
    assert!(c[3][..6].iter().all(|x| x.is_finite()));
    assert!(c[3][6..].iter().all(|x| x.is_nan()));
    assert!(stderr(&o).contains("not connected"), "{}", stderr(&o));
}

#[test]
fn laplacian_of_a_spherical_harmonic_converges_to_the_closed_form() {
    // f = xy + z on the unit sphere: Δ(xy) = −6xy (degree 2), Δz = −2z (degree 1).
    let dir = tempfile::tempdir().unwrap();
    let (mesh, p, _, h) = icosphere_file(dir.path(), 3, 1.0);
    let values: String = p
        .iter()
        .map(|v| format!("{}\n", v[0] * v[1] + v[2]))
        .collect();
    let values = write_text(dir.path(), "f.txt", &values);
    let samples = dir.path().join("s.csv");
    ok(&dg(&[
        "sample",
        s(&mesh),
        "--poisson",
        "100",
        "-o",
        s(&samples),
    ]));
    for at in [None, Some(s(&samples))] {
        let mut args = vec!["field", s(&mesh), "--values", s(&values)];
        if let Some(a) = at {
            args.extend(["--at", a]);
        }
        let cols = parse_csv(&ok(&dg(&args)), HEADER);
        // Second derivatives of a degree-l harmonic: error of order l(l+1) (h/R)².
        let tol = 6.0 * discretisation(h, 1.0);
        for i in 0..cols[0].len() {
            let r = (cols[0][i].powi(2) + cols[1][i].powi(2) + cols[2][i].powi(2)).sqrt();
            let (x, y, z) = (cols[0][i] / r, cols[1][i] / r, cols[2][i] / r);
            let exact = -6.0 * x * y - 2.0 * z;
            assert!(
                (cols[9][i] - exact).abs() <= tol,
                "row {i}: {} vs {exact}",
                cols[9][i]
            );
            assert!(cols[7][i] <= cols[8][i], "hess_min <= hess_max");
        }
    }
}

#[test]
fn geodesic_csv_output_reads_back_as_values() {
    // `dg geodesic -o d.csv` writes the header `distance` and shortest round-trip numbers, so
    // `dg field --values d.csv` sees exactly the distances `dg field --geodesic` computes.
    let dir = tempfile::tempdir().unwrap();
    let (mesh, _, _, _) = icosphere_file(dir.path(), 2, 1.0);
    let csv = dir.path().join("d.csv");
    ok(&dg(&[
        "geodesic",
        s(&mesh),
        "--source",
        "0,5",
        "-o",
        s(&csv),
    ]));
    let direct = ok(&dg(&["field", s(&mesh), "--geodesic", "0,5"]));
    let read_back = dg(&["field", s(&mesh), "--values", s(&csv)]);
    assert_eq!(ok(&read_back), direct);
    assert_eq!(stderr(&read_back), "", "no note for finite values");
    // The same file as a spreadsheet saves it: a byte-order mark and CRLF line ends.
    let text = std::fs::read_to_string(&csv).unwrap();
    let bom = write_text(
        dir.path(),
        "bom.csv",
        &format!("\u{feff}{}", text.replace('\n', "\r\n")),
    );
    assert_eq!(ok(&dg(&["field", s(&mesh), "--values", s(&bom)])), direct);
    // Standard output of dg geodesic is the same table.
    let piped = write_text(
        dir.path(),
        "piped.csv",
        &ok(&dg(&["geodesic", s(&mesh), "--source", "0,5"])),
    );
    assert_eq!(ok(&dg(&["field", s(&mesh), "--values", s(&piped)])), direct);
    // dg render reads the same file.
    let png = dir.path().join("d.png");
    ok(&dg(&[
        "render",
        s(&mesh),
        "--values",
        s(&csv),
        "--size",
        "64x48",
        "-o",
        s(&png),
    ]));
    assert_eq!(decode_png(&png).0, 64);
    // A samples file written by dg sample, saved with a byte-order mark, gives the same rows.
    let samples = dir.path().join("s.csv");
    ok(&dg(&[
        "sample",
        s(&mesh),
        "--regular",
        "2",
        "-o",
        s(&samples),
    ]));
    let text = std::fs::read_to_string(&samples).unwrap();
    let bom_samples = write_text(dir.path(), "s_bom.csv", &format!("\u{feff}{text}"));
    let at = |file: &std::path::Path| {
        ok(&dg(&[
            "field",
            s(&mesh),
            "--values",
            s(&csv),
            "--at",
            s(file),
        ]))
    };
    assert_eq!(at(&bom_samples), at(&samples));
}

#[test]
fn infinite_distances_read_back_give_nan_only_where_they_reach() {
    // Two octahedra, the source on the first: dg geodesic writes `inf` for the second. Read
    // back as a field, the first component's operators are finite and the second's NaN,
    // with a note, and the command succeeds.
    let dir = tempfile::tempdir().unwrap();
    let (mut p, mut f) = octahedron();
    let (q, g) = octahedron();
    p.extend(q.iter().map(|x| [x[0] + 5.0, x[1], x[2]]));
    f.extend(g.iter().map(|t| t.map(|v| v + 6)));
    let mesh = write_obj(dir.path(), "two.obj", &p, &f);
    let csv = dir.path().join("d.csv");
    ok(&dg(&["geodesic", s(&mesh), "--source", "4", "-o", s(&csv)]));
    assert!(std::fs::read_to_string(&csv).unwrap().contains("inf"));
    let o = dg(&["field", s(&mesh), "--values", s(&csv), "--fit", "quadric"]);
    let cols = parse_csv(&ok(&o), HEADER);
    for i in 0..12 {
        let finite = cols[3..].iter().all(|c| c[i].is_finite());
        assert_eq!(finite, i < 6, "row {i}");
    }
    // At the source the distance is 0 and its neighbours are one edge (√2) away.
    assert_eq!(cols[3][4], 0.0);
    assert!((cols[3][0] - 2f64.sqrt()).abs() <= round_off(1.0));
    let err = stderr(&o);
    assert!(err.contains("6 values are not finite"), "{err}");
    assert!(err.contains("d.csv"), "{err}");
    // Quiet silences the notes, not the result.
    let quiet = dg(&["--quiet", "field", s(&mesh), "--values", s(&csv)]);
    assert!(quiet.status.success() && stderr(&quiet).is_empty());
    // A NaN written by hand behaves the same; a word that is not a number is still an error.
    let mut text = String::from("f\n");
    for i in 0..12 {
        text.push_str(if i == 7 { "NaN\n" } else { "1\n" });
    }
    let nan = write_text(dir.path(), "nan.txt", &text);
    let cols = parse_csv(&ok(&dg(&["field", s(&mesh), "--values", s(&nan)])), HEADER);
    assert!(cols[9][0].is_finite() && cols[9][7].is_nan());
    let bad = write_text(dir.path(), "bad.txt", &text.replace("NaN", "n/a"));
    bad_input(
        &dg(&["field", s(&mesh), "--values", s(&bad)]),
        &["bad.txt", "line 9"],
    );
}
