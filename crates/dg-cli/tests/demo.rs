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
}

#[test]
fn demo_into_a_path_that_is_a_file_is_an_input_error() {
    let dir = tempfile::tempdir().unwrap();
    let file = write_text(dir.path(), "taken", "x");
    bad_input(&dg(&["demo", "--quick", "-o", s(&file)]), &["taken"]);
}
