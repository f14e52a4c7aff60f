//! Exit codes and messages: 2 for usage errors, 1 for bad input, one line, never a panic.

use crate::common::*;

#[test]
fn usage_errors_exit_with_2() {
    let dir = tempfile::tempdir().unwrap();
    let (p, f) = grid(2);
    let mesh = write_obj(dir.path(), "grid.obj", &p, &f);
    let m = s(&mesh);
    for args in [
        vec![],
        vec!["frobnicate"],
        vec!["info"],
        vec!["info", m, "extra"],
        vec!["geodesic", m],
        vec!["geodesic", m, "--source", "1,x"],
        vec!["geodesic", m, "--source-point", "1:0.5"],
        vec!["geodesic", m, "--source", "1", "-o", "out.txt"],
        vec!["geodesic", m, "--source", "1", "-o", "out.obj"],
        vec!["field", m],
        vec!["field", m, "--values", "a", "--geodesic", "1"],
        vec!["sample", m, "--regular", "2"],
        vec!["reconstruct", m, "--subdivisions", "2", "-o", "x.csv"],
        vec!["render", m, "-o", "x.png"],
        vec!["render", m, "--values", "v.txt", "-o", "x.jpg"],
        vec![
            "render", m, "--values", "v.txt", "--view", "a,b", "-o", "x.png",
        ],
        vec![
            "render", m, "--values", "v.txt", "--size", "0x10", "-o", "x.png",
        ],
        vec!["render", m, "--quantity", "curvature", "-o", "x.png"],
        vec!["--threads", "0", "info", m],
        vec!["curvature", m, "--method", "quadratic"],
    ] {
        let o = dg(&args);
        bad_usage(&o);
    }
}

#[test]
fn help_and_version_succeed() {
    let out = ok(&dg(&["--help"]));
    for command in [
        "info",
        "curvature",
        "geodesic",
        "field",
        "sample",
        "reconstruct",
        "render",
        "demo",
    ] {
        assert!(out.contains(command), "help lists {command}");
    }
    assert!(ok(&dg(&["--version"])).starts_with("dg "));
    assert!(ok(&dg(&["render", "--help"])).contains("--isolines"));
}

#[test]
fn missing_and_unknown_mesh_files_are_input_errors() {
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("nothing.obj");
    bad_input(&dg(&["info", s(&missing)]), &["nothing.obj"]);
    let txt = write_text(dir.path(), "mesh.txt", "v 0 0 0\n");
    bad_input(&dg(&["info", s(&txt)]), &["mesh.txt"]);
    let garbage = write_text(dir.path(), "g.obj", "v 0 0 zero\nf 1 2 3\n");
    bad_input(&dg(&["info", s(&garbage)]), &["g.obj", "line 1"]);
    bad_input(&dg(&["geodesic", s(&garbage), "--source", "0"]), &["g.obj"]);
}

#[test]
fn sources_outside_the_mesh_are_input_errors() {
    let dir = tempfile::tempdir().unwrap();
    let (p, f) = grid(2);
    let mesh = write_obj(dir.path(), "grid.obj", &p, &f);
    let m = s(&mesh);
    bad_input(&dg(&["geodesic", m, "--source", "9"]), &["grid.obj", "9"]);
    bad_input(
        &dg(&["geodesic", m, "--source-point", "8:0.1:0.1"]),
        &["grid.obj", "8"],
    );
    bad_input(
        &dg(&["geodesic", m, "--source-point", "0:0.9:0.9"]),
        &["grid.obj"],
    );
    bad_input(
        &dg(&["render", m, "--quantity", "geodesic:100", "-o", "x.png"]),
        &["grid.obj", "100"],
    );
}

#[test]
fn every_file_of_the_malformed_corpus_is_a_one_line_input_error() {
    let corpus = std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../dg-mesh/tests/corpus"
    ));
    if !corpus.is_dir() {
        eprintln!("skipped: no corpus at {}", corpus.display());
        return;
    }
    let mut checked = 0;
    for entry in std::fs::read_dir(corpus).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "md") {
            continue;
        }
        let name = path.file_name().unwrap().to_str().unwrap().to_string();
        // Defects the repair stage mends: repaired with a note by default, refused by --strict.
        if ["bowtie.obj", "flipped.off", "non_manifold_edge.obj"].contains(&name.as_str()) {
            let o = dg(&["geodesic", s(&path), "--source", "0"]);
            ok(&o);
            assert!(stderr(&o).contains("dg: note: "), "{name}: {}", stderr(&o));
            bad_input(
                &dg(&["geodesic", s(&path), "--source", "0", "--strict"]),
                &[&name],
            );
            checked += 1;
            continue;
        }
        bad_input(&dg(&["info", s(&path)]), &[&name]);
        bad_input(&dg(&["geodesic", s(&path), "--source", "0"]), &[&name]);
        bad_input(&dg(&["curvature", s(&path)]), &[&name]);
        checked += 1;
    }
    assert!(checked >= 20, "only {checked} corpus files");
}

#[test]
fn bad_samples_and_values_are_one_line_input_errors() {
    let dir = tempfile::tempdir().unwrap();
    let (p, f) = grid(2);
    let mesh = write_obj(dir.path(), "grid.obj", &p, &f);
    let m = s(&mesh);
    let missing = dir.path().join("none.csv");
    bad_input(&dg(&["curvature", m, "--at", s(&missing)]), &["none.csv"]);
    let header = write_text(dir.path(), "h.csv", "f,a,b\n0,0,0\n");
    bad_input(
        &dg(&["curvature", m, "--at", s(&header)]),
        &["h.csv", "line 1"],
    );
    let face = write_text(
        dir.path(),
        "face.csv",
        "face,alpha,beta\n0,0.1,0.1\n8,0,0\n",
    );
    bad_input(
        &dg(&["curvature", m, "--at", s(&face)]),
        &["face.csv", "sample 2", "8"],
    );
    let weights = write_text(dir.path(), "w.csv", "face,alpha,beta\n0,0.9,0.9\n");
    bad_input(
        &dg(&["field", m, "--geodesic", "0", "--at", s(&weights)]),
        &["w.csv", "sample 1"],
    );
    let junk = write_text(dir.path(), "junk.csv", "face,alpha,beta\n0,zero,0\n");
    bad_input(
        &dg(&["field", m, "--geodesic", "0", "--at", s(&junk)]),
        &["junk.csv", "line 2"],
    );
    let short = write_text(dir.path(), "short.txt", "1\n2\n");
    bad_input(
        &dg(&["field", m, "--values", s(&short)]),
        &["short.txt", "9 vertices"],
    );
    bad_input(&dg(&["field", m, "--geodesic", "9"]), &["grid.obj", "9"]);
    let values = write_text(dir.path(), "v.txt", &"1\n".repeat(9));
    let nowhere = dir.path().join("no/such/out.csv");
    bad_input(
        &dg(&["field", m, "--values", s(&values), "-o", s(&nowhere)]),
        &["out.csv"],
    );
    bad_input(
        &dg(&[
            "reconstruct",
            m,
            "--subdivisions",
            "2",
            "-o",
            s(&dir.path().join("no/r.ply")),
        ]),
        &["r.ply"],
    );
    let garbage = write_text(dir.path(), "g.obj", "v 0 0 zero\nf 1 2 3\n");
    for args in [
        vec!["curvature", s(&garbage)],
        vec!["field", s(&garbage), "--geodesic", "0"],
        vec!["sample", s(&garbage), "--regular", "2", "-o", "-"],
        vec![
            "reconstruct",
            s(&garbage),
            "--subdivisions",
            "2",
            "-o",
            "r.ply",
        ],
        vec!["render", s(&garbage), "--quantity", "K", "-o", "k.png"],
    ] {
        bad_input(&dg(&args), &["g.obj", "line 1"]);
    }
}

#[test]
fn options_that_do_not_fit_together_are_usage_errors() {
    let dir = tempfile::tempdir().unwrap();
    let (p, f) = grid(2);
    let mesh = write_obj(dir.path(), "grid.obj", &p, &f);
    let m = s(&mesh);
    let samples = write_text(dir.path(), "s.csv", "face,alpha,beta\n0,0.2,0.2\n");
    let values = write_text(dir.path(), "v.txt", &"1\n".repeat(9));
    let png = dir.path().join("x.png");
    for args in [
        // Sample values cannot go into a PLY of the mesh.
        vec!["curvature", m, "--at", s(&samples), "-o", "c.ply"],
        vec![
            "field",
            m,
            "--values",
            s(&values),
            "--at",
            s(&samples),
            "-o",
            "f.ply",
        ],
        vec!["curvature", m, "-o", "c.obj"],
        vec!["sample", m, "--poisson", "3", "-o", "s.ply"],
        vec!["sample", m, "--regular", "1025", "-o", "s.csv"],
        // Field operators need a field.
        vec!["render", m, "--quantity", "laplacian", "-o", s(&png)],
        vec![
            "render",
            m,
            "--quantity",
            "K",
            "--glyphs",
            "gradient",
            "-o",
            s(&png),
        ],
        // Two fields.
        vec![
            "render",
            m,
            "--quantity",
            "hess_min:geodesic:0",
            "--values",
            s(&values),
            "-o",
            s(&png),
        ],
        vec![
            "render",
            m,
            "--quantity",
            "K",
            "--subdivisions",
            "0",
            "-o",
            s(&png),
        ],
    ] {
        bad_usage(&dg(&args));
    }
    assert!(!png.exists());
}
