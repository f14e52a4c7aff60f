//! `dg demo`: the real command, on its smaller built-in size (`--quick`, hidden) so that it
//! stays fast in a debug build.

use crate::common::*;

#[test]
fn demo_writes_pictures_meshes_and_a_report() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("demo");
    let stdout = ok(&dg(&["demo", "--quick", "-o", s(&out)]));
    for name in ["K", "H", "distance", "hess_min", "hess_max", "laplacian"] {
        let png = out.join(format!("{name}.png"));
        let (w, h, rgb) = decode_png(&png);
        assert!(w >= 3 * 200 && h >= 200, "three panels: {w}x{h}");
        assert!(rgb.chunks(3).any(|p| p != [255, 255, 255]));
        for ply in [format!("{name}.ply"), format!("{name}_linear.ply")] {
            let loaded = dg_mesh::io::read_mesh::<f64>(out.join(&ply)).unwrap();
            let values = loaded.vertex_property(name).expect("values in the PLY");
            assert_eq!(values.len(), loaded.mesh.n_vertices());
        }
    }
    assert!(out.join("surface.png").is_file() && out.join("surface.ply").is_file());
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    for row in [
        "| K |",
        "| H |",
        "| distance d |",
        "| Laplacian of sin(10 d) |",
    ] {
        assert!(report.contains(row), "report has {row}");
    }
    // Summary: ours beats the baseline on the curvatures (the paper's claim on K, Fig. 4).
    let ratio = |name: &str| -> f64 {
        let line = stdout.lines().find(|l| l.starts_with(name)).unwrap();
        line.split_whitespace().last().unwrap().parse().unwrap()
    };
    assert!(ratio("K ") > 1.0 && ratio("H ") > 1.0, "{stdout}");
    accuracy_section_compares_every_fit(&report, &stdout);
}

/// The accuracy section: one table per built-in shape with a row per fit; every relative
/// error finite and small on these smooth shapes; and the blend of jet4 beats linear
/// interpolation of its own vertex gradients (a degree-4 jet's gradient is exact to third
/// order, an interpolant of exact vertex gradients only to second).
fn accuracy_section_compares_every_fit(report: &str, stdout: &str) {
    assert!(report.contains("## Accuracy of every fit"), "{report}");
    let shapes = [
        "sphere_jit_",
        "ellipsoid_jit_",
        "sphere_irregular_",
        "torus_jit_",
    ];
    for shape in shapes {
        assert!(report.contains(&format!("### {shape}")), "table of {shape}");
    }
    let percent = |cell: &str| -> f64 {
        cell.trim()
            .trim_matches('*')
            .trim_end_matches('%')
            .parse::<f64>()
            .unwrap_or_else(|_| panic!("{cell:?} is a percentage"))
            / 100.0
    };
    for fit in ["jet4", "jet3", "quadric", "paper"] {
        let rows: Vec<&str> = report
            .lines()
            .filter(|l| l.starts_with(&format!("| {fit} |")))
            .collect();
        assert_eq!(rows.len(), shapes.len(), "{fit}: one row per shape");
        for row in rows {
            let cells: Vec<&str> = row.split('|').collect();
            // | fit | 8 errors | fallbacks | failed |
            for cell in &cells[2..10] {
                let e = percent(cell);
                assert!(e.is_finite() && e < 0.25, "{fit}: {row}");
            }
            assert_eq!(cells[11].trim(), "0", "no failed points: {row}");
        }
    }
    // Standard output: per shape the ∇f line, jet4 blended before jet4 interpolated.
    let gradient_lines: Vec<&str> = stdout.lines().filter(|l| l.contains(" ∇f ")).collect();
    assert_eq!(gradient_lines.len(), shapes.len(), "{stdout}");
    for line in gradient_lines {
        let cells: Vec<&str> = line.split_whitespace().collect();
        let at = cells.iter().position(|c| *c == "∇f").unwrap();
        let (smooth, linear) = (percent(cells[at + 1]), percent(cells[at + 2]));
        assert!(smooth < linear, "{line}");
    }
}

#[test]
fn demo_into_a_path_that_is_a_file_is_an_input_error() {
    let dir = tempfile::tempdir().unwrap();
    let file = write_text(dir.path(), "taken", "x");
    bad_input(&dg(&["demo", "--quick", "-o", s(&file)]), &["taken"]);
}
