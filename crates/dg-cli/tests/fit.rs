//! `--fit NAME`: every preset on every command that fits, the closed forms and convergence
//! orders they reach on a sphere, the fallback counts of `dg info`, and the one-line error for
//! an unknown name.

use crate::common::*;

const PRESETS: [&str; 4] = ["jet4", "jet3", "quadric", "paper"];
const CURVATURE_HEADER: &str = "x,y,z,nx,ny,nz,K,H,k1,k2,d1x,d1y,d1z,d2x,d2y,d2z,g11,g12,g22";

/// Largest relative errors of `K r²` and `H r` over the vertices of an icosphere of `radius`.
fn vertex_errors(mesh: &std::path::Path, fit: &str, radius: f64) -> (f64, f64) {
    let out = ok(&dg(&["curvature", s(mesh), "--fit", fit]));
    let cols = parse_csv(&out, CURVATURE_HEADER);
    let mut e = (0.0f64, 0.0f64);
    for i in 0..cols[0].len() {
        e.0 = e.0.max((cols[6][i] * radius * radius - 1.0).abs());
        e.1 = e.1.max((cols[7][i] * radius - 1.0).abs());
    }
    e
}

#[test]
fn every_fit_gives_the_curvature_of_a_sphere_at_its_order() {
    // K = 1/r², H = 1/r, within C (h/r)² on the coarser mesh, and the error falls with the
    // fit's order under refinement: at least 2 for the quadrics and jet3 (second-order
    // curvature), at least 3.5 for jet4 (a degree-4 jet: fourth order on a regular sphere).
    let dir = tempfile::tempdir().unwrap();
    let radius = 2.0;
    let coarse_dir = dir.path().join("c");
    let fine_dir = dir.path().join("f");
    std::fs::create_dir_all(&coarse_dir).unwrap();
    std::fs::create_dir_all(&fine_dir).unwrap();
    let (coarse, _, _, hc) = icosphere_file(&coarse_dir, 2, radius);
    let (fine, _, _, hf) = icosphere_file(&fine_dir, 3, radius);
    for fit in PRESETS {
        let (kc, hmc) = vertex_errors(&coarse, fit, radius);
        let (kf, hmf) = vertex_errors(&fine, fit, radius);
        let bound = 2.0 * discretisation(hc, radius);
        assert!(
            kc <= bound && hmc <= bound,
            "{fit}: K {kc}, H {hmc}, bound {bound}"
        );
        let order = |a: f64, b: f64| (a / b).ln() / (hc / hf).ln();
        let least = if fit == "jet4" { 3.5 } else { 1.8 };
        assert!(order(kc, kf) >= least, "{fit}: K order {}", order(kc, kf));
        assert!(
            order(hmc, hmf) >= least,
            "{fit}: H order {}",
            order(hmc, hmf)
        );
    }
    // The presets are different fits: jet4 is the most accurate on this smooth sphere.
    let (k4, _) = vertex_errors(&fine, "jet4", radius);
    for fit in ["jet3", "quadric", "paper"] {
        assert!(k4 < vertex_errors(&fine, fit, radius).0, "jet4 beats {fit}");
    }
    // The default is jet4.
    assert_eq!(
        ok(&dg(&["curvature", s(&fine)])),
        ok(&dg(&["curvature", s(&fine), "--fit", "jet4"]))
    );
}

#[test]
fn curvature_at_points_follows_the_fit() {
    let dir = tempfile::tempdir().unwrap();
    let radius = 0.5;
    let (mesh, _, f, h) = icosphere_file(dir.path(), 3, radius);
    let mut text = String::from("face,alpha,beta\n");
    for i in (0..f.len()).step_by(7) {
        text.push_str(&format!("{i},0.3,0.3\n"));
    }
    let samples = write_text(dir.path(), "s.csv", &text);
    let mut outputs = Vec::new();
    for fit in PRESETS {
        for method in ["smooth", "linear"] {
            let out = ok(&dg(&[
                "curvature",
                s(&mesh),
                "--at",
                s(&samples),
                "--fit",
                fit,
                "--method",
                method,
            ]));
            let cols = parse_csv(&out, CURVATURE_HEADER);
            for i in 0..cols[0].len() {
                let k = cols[6][i] * radius * radius;
                assert!(
                    (k - 1.0).abs() <= 2.0 * discretisation(h, radius),
                    "{fit} {method}: {k}"
                );
            }
            outputs.push(out);
        }
    }
    // Different fits give different numbers.
    for fit in 1..PRESETS.len() {
        assert_ne!(outputs[0], outputs[2 * fit], "jet4 vs {}", PRESETS[fit]);
    }
}

#[test]
fn reconstruct_and_render_take_every_fit() {
    let dir = tempfile::tempdir().unwrap();
    let radius = 1.0;
    let (mesh, _, _, h) = icosphere_file(dir.path(), 2, radius);
    for fit in PRESETS {
        let out = dir.path().join(format!("r_{fit}.ply"));
        ok(&dg(&[
            "reconstruct",
            s(&mesh),
            "--subdivisions",
            "3",
            "--fit",
            fit,
            "-o",
            s(&out),
        ]));
        // The smooth surface stays within the fit's error of the sphere.
        let rec = dg_mesh::io::read_mesh::<f64>(&out).unwrap().mesh;
        for p in rec.positions() {
            assert!(
                (p.norm() - radius).abs() <= discretisation(h, radius),
                "{fit}: |p| = {}",
                p.norm()
            );
        }
        let png = dir.path().join(format!("k_{fit}.png"));
        ok(&dg(&[
            "render",
            s(&mesh),
            "--quantity",
            "K",
            "--size",
            "64x48",
            "--fit",
            fit,
            "-o",
            s(&png),
        ]));
        assert_eq!(decode_png(&png).0, 64);
    }
}

#[test]
fn an_unknown_fit_is_one_line_listing_the_fits() {
    let dir = tempfile::tempdir().unwrap();
    let (mesh, _, _, _) = icosphere_file(dir.path(), 1, 1.0);
    let m = s(&mesh);
    for args in [
        vec!["curvature", m, "--fit", "jet5"],
        vec!["field", m, "--geodesic", "0", "--fit", "Jet4"],
        vec![
            "render",
            m,
            "--quantity",
            "K",
            "--fit",
            "cubic",
            "-o",
            "x.png",
        ],
        vec![
            "reconstruct",
            m,
            "--subdivisions",
            "2",
            "--fit",
            "",
            "-o",
            "x.ply",
        ],
        vec!["demo", "--fit", "quartic", "-o", "x"],
        vec!["info", m, "--fit", "paper2"],
    ] {
        let o = dg(&args);
        bad_usage(&o);
        let err = stderr(&o);
        assert_eq!(err.lines().count(), 1, "one line: {err}");
        assert!(
            err.starts_with("dg: error: ") && err.contains("--fit"),
            "{err}"
        );
        for name in PRESETS {
            assert!(err.contains(name), "{err} lists {name}");
        }
        assert!(ok(&dg(&[args[0], "--help"])).contains("--fit"));
    }
    // No value at all is a usage error too; commands that do not fit do not take --fit.
    bad_usage(&dg(&["curvature", m, "--fit"]));
    bad_usage(&dg(&["geodesic", m, "--source", "0", "--fit", "jet4"]));
}

fn info_value(out: &str, key: &str) -> usize {
    out.lines()
        .find_map(|l| l.trim_start().strip_prefix(key))
        .and_then(|rest| rest.rsplit(": ").next())
        .unwrap_or_else(|| panic!("no {key:?} line in {out}"))
        .parse()
        .unwrap()
}

/// `(fit name, failed, fallbacks, small stencil, curved stencil, grown, boundary)`.
fn info_fit(mesh: &std::path::Path, fit: &str) -> (String, [usize; 6]) {
    let out = ok(&dg(&["info", s(mesh), "--fit", fit]));
    let name = out
        .lines()
        .find_map(|l| l.strip_prefix("fit: "))
        .unwrap()
        .to_string();
    let counts = [
        info_value(&out, "fit failed vertices"),
        info_value(&out, "fit fallbacks"),
        info_value(&out, "small stencil"),
        info_value(&out, "curved stencil"),
        info_value(&out, "grown to the 2-ring"),
        info_value(&out, "boundary vertices"),
    ];
    (name, counts)
}

#[test]
fn info_counts_fallbacks_by_reason_and_boundary_vertices() {
    let dir = tempfile::tempdir().unwrap();
    // The octahedron: every stencil holds the 5 other vertices, fewer than the 20 points
    // jet4 needs and the 12 of jet3, so every vertex falls back; the quadrics never do.
    let (p, f) = octahedron();
    let octa = write_obj(dir.path(), "octa.obj", &p, &f);
    assert_eq!(info_fit(&octa, "jet4"), ("jet4".into(), [0, 6, 6, 0, 0, 0]));
    assert_eq!(info_fit(&octa, "jet3"), ("jet3".into(), [0, 6, 6, 0, 0, 0]));
    for fit in ["quadric", "paper"] {
        assert_eq!(info_fit(&octa, fit), (fit.into(), [0; 6]));
    }
    // The default is jet4.
    let default = ok(&dg(&["info", s(&octa)]));
    assert!(default.contains("fit: jet4\n"));
    // A flat grid: the 4n boundary vertices are flagged by every fit; the reasons add up to
    // the fallbacks, and no flat stencil is curved.
    let n = 6;
    let (p, f) = grid(n);
    let grid_mesh = write_obj(dir.path(), "grid.obj", &p, &f);
    for fit in PRESETS {
        let (_, [failed, total, small, curved, grown, boundary]) = info_fit(&grid_mesh, fit);
        assert_eq!((failed, boundary, curved), (0, 4 * n, 0), "{fit}");
        assert_eq!(small + curved + grown, total, "{fit}");
        if fit == "jet4" {
            // The grid's diagonals run along (1, 1), so the k-ring of the corner (0, 0) is
            // max(i, j) ≤ k: its 3-ring has 4² − 1 = 15 points, fewer than 20.
            assert!(small > 0);
        }
    }
    // A fine sphere: every 3-ring is large and spans a small part of the radius: no fallback.
    let (sphere, _, _, _) = icosphere_file(dir.path(), 3, 1.0);
    assert_eq!(info_fit(&sphere, "jet4"), ("jet4".into(), [0; 6]));
}
