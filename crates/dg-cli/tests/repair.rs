//! Real and nasty mesh files through the repair stage: every command on the public models of
//! `data/real/`, the expected answers on `data/nasty/`, `--strict`, `--weld`/`--no-weld`,
//! `dg repair`, safe output, unreachable geodesic rows and shortest paths.

use std::path::{Path, PathBuf};

use dg_mesh::io::{read_mesh_repaired, read_polygon_soup};
use dg_mesh::repair::RepairOptions;

use crate::common::*;

/// The repaired file as the library sees it (the test's independent view of what `dg` does).
fn repaired(path: &Path) -> dg_mesh::io::RepairedFile<f64> {
    read_mesh_repaired::<f64>(path, &RepairOptions::default()).unwrap()
}

/// The `dg: note:` lines of a run's stderr.
fn notes(o: &std::process::Output) -> Vec<String> {
    stderr(o)
        .lines()
        .filter(|l| l.starts_with("dg: note: "))
        .map(str::to_string)
        .collect()
}

/// Every repair line of the library's report is one note on stderr.
fn assert_repair_notes(o: &std::process::Output, file: &Path) {
    let lines = repaired(file).repaired.report.lines();
    let notes = notes(o);
    for line in &lines {
        let n = notes.iter().filter(|n| n.ends_with(line.as_str())).count();
        assert_eq!(n, 1, "{}: note {line:?} once in {notes:?}", file.display());
    }
}

fn column(text: &str, header_prefix: &str, name: &str) -> Vec<f64> {
    let header = text.lines().next().unwrap();
    assert!(header.starts_with(header_prefix), "{header}");
    let k = header.split(',').position(|c| c == name).unwrap();
    text.lines()
        .skip(1)
        .map(|l| l.split(',').nth(k).unwrap().parse::<f64>().unwrap())
        .collect()
}

/// For each input vertex: the component of its mesh vertex (`None` on no face).
fn input_components(path: &Path) -> Vec<Option<usize>> {
    let r = repaired(path);
    let topo = r.repaired.mesh.topology();
    let maps = &r.repaired.maps;
    (0..maps.n_input_vertices())
        .map(|i| maps.mesh_vertex(i).map(|v| topo.vertex_component(v)))
        .collect()
}

/// Input vertices that some input face uses.
fn on_a_face(path: &Path) -> Vec<bool> {
    let soup = read_polygon_soup::<f64>(path).unwrap().soup;
    let mut used = vec![false; soup.n_vertices()];
    for p in soup.polygons() {
        for &v in p {
            used[v as usize] = true;
        }
    }
    used
}

const REAL: [&str; 8] = [
    "alligator",
    "beetle",
    "cow",
    "homer",
    "rocker-arm",
    "suzanne",
    "teapot",
    "woody",
];

fn real_model(name: &str) {
    let path = dg_testdata::path(&format!("real/{name}.obj"));
    let file = s(&path);
    let n_input = read_polygon_soup::<f64>(&path).unwrap().soup.n_vertices();
    let used = on_a_face(&path);
    let components = input_components(&path);

    // info lists the repair, one line per kind.
    let o = dg(&["info", file, "--fit", "paper"]);
    let out = ok(&o);
    let lines = repaired(&path).repaired.report.lines();
    if lines.is_empty() {
        assert!(out.contains("repair: none"), "{name}: {out}");
    } else {
        assert!(
            out.contains(&format!("repair: {}", lines.len())),
            "{name}: {out}"
        );
        for l in &lines {
            assert!(out.contains(l.as_str()), "{name}: {l}");
        }
    }

    // curvature: one row per input vertex, finite at every vertex on a face, the notes.
    let o = dg(&["curvature", file]);
    let text = ok(&o);
    assert_repair_notes(&o, &path);
    let k = column(&text, "x,y,z", "K");
    let h = column(&text, "x,y,z", "H");
    assert_eq!(k.len(), n_input, "{name}: rows");
    for i in 0..n_input {
        assert_eq!(
            used[i],
            k[i].is_finite() && h[i].is_finite(),
            "{name}: vertex {i}"
        );
    }

    // geodesic: finite exactly in the source's component, 0 at the source.
    let source = used.iter().position(|&u| u).unwrap();
    let o = dg(&["geodesic", file, "--source", &source.to_string()]);
    let d = column(&ok(&o), "distance", "distance");
    assert_eq!(d.len(), n_input);
    assert_eq!(d[source], 0.0);
    let c0 = components[source];
    for i in 0..n_input {
        match components[i] {
            None => assert!(d[i].is_nan(), "{name}: vertex {i} on no face"),
            c if c == c0 => assert!(d[i].is_finite() && d[i] >= 0.0, "{name}: {i}"),
            _ => assert_eq!(d[i], f64::INFINITY, "{name}: vertex {i} elsewhere"),
        }
    }
    let unreachable = d.iter().any(|x| !x.is_finite());
    let distance_note = notes(&o).iter().any(|n| n.contains("not connected"));
    assert_eq!(
        unreachable, distance_note,
        "{name}: one note iff rows are not finite"
    );

    // field --geodesic: succeeds even with other components, the value is the distance.
    let o = dg(&[
        "field",
        file,
        "--geodesic",
        &source.to_string(),
        "--fit",
        "paper",
    ]);
    let text = ok(&o);
    let f = column(&text, "x,y,z,f", "f");
    assert_eq!(f.len(), n_input);
    for i in 0..n_input {
        if d[i].is_finite() {
            assert!(
                f[i].is_nan() || (f[i] - d[i]).abs() <= 1e-9 * (1.0 + d[i]),
                "{name}: {i}"
            );
        } else {
            assert!(f[i].is_nan(), "{name}: vertex {i} with distance {}", d[i]);
        }
    }

    // render of a distance with unreachable parts.
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("d.png");
    let q = format!("geodesic:{source}");
    let o = dg(&[
        "render",
        file,
        "--quantity",
        &q,
        "--fit",
        "paper",
        "--subdivisions",
        "1",
        "--size",
        "64x48",
        "-o",
        s(&png),
    ]);
    ok(&o);
    let (w, hh, _) = decode_png(&png);
    assert_eq!((w, hh), (64, 48));
}

#[test]
fn every_command_runs_on_every_real_model() {
    // Two models at a time (the machine has two cores).
    for pair in REAL.chunks(2) {
        std::thread::scope(|scope| {
            for name in pair {
                scope.spawn(move || real_model(name));
            }
        });
    }
}

fn nasty(name: &str) -> PathBuf {
    dg_testdata::path(&format!("nasty/{name}"))
}

#[test]
fn the_welded_unit_sphere_soup_has_unit_gaussian_curvature_at_every_row() {
    let path = nasty("sphere_soup.obj");
    let o = dg(&["curvature", s(&path)]);
    let text = ok(&o);
    assert!(
        notes(&o).iter().any(|n| n.contains("weld")),
        "{:?}",
        notes(&o)
    );
    let soup = read_polygon_soup::<f64>(&path).unwrap().soup;
    let k = column(&text, "x,y,z", "K");
    let x = column(&text, "x,y,z", "x");
    assert_eq!(k.len(), soup.n_vertices(), "one row per input vertex");
    // Level-2 icosphere: mean edge h ≈ 0.3, second-order fits.
    let mesh = repaired(&path).repaired.mesh;
    let tol = 4.0 * discretisation(mesh.mean_edge_length(), 1.0);
    for (i, &ki) in k.iter().enumerate() {
        assert!((ki - 1.0).abs() < tol, "row {i}: K = {ki}");
        // The row's position is the input vertex's own.
        assert_eq!(x[i], soup.positions()[i].x);
    }
}

#[test]
fn strict_refuses_a_soup_and_the_weld_flags_change_the_welding() {
    let path = nasty("sphere_soup.obj");
    let o = dg(&["curvature", s(&path), "--strict"]);
    bad_input(&o, &["sphere_soup.obj", "strict"]);
    // Unwelded, every triangle is its own component: no vertex reaches another triangle.
    let o = dg(&["geodesic", s(&path), "--source", "0", "--no-weld"]);
    let d = column(&ok(&o), "distance", "distance");
    assert_eq!(d.iter().filter(|x| x.is_finite()).count(), 3);
    // A tolerance welds as the exact default does here (the duplicates are exact).
    let o = dg(&["geodesic", s(&path), "--source", "0", "--weld", "1e-9"]);
    let d = column(&ok(&o), "distance", "distance");
    assert!(d.iter().all(|x| x.is_finite()));
    bad_usage(&dg(&[
        "geodesic",
        s(&path),
        "--source",
        "0",
        "--weld",
        "-1",
    ]));
    bad_usage(&dg(&[
        "geodesic",
        s(&path),
        "--source",
        "0",
        "--weld",
        "0.1",
        "--no-weld",
    ]));
}

#[test]
fn a_clean_mesh_gives_no_note_and_strict_accepts_it() {
    let dir = tempfile::tempdir().unwrap();
    let (p, f) = octahedron();
    let path = write_obj(dir.path(), "o.obj", &p, &f);
    let o = dg(&["curvature", s(&path), "--strict"]);
    ok(&o);
    assert!(notes(&o).is_empty(), "{:?}", notes(&o));
}

#[test]
fn samples_on_a_flipped_input_face_are_the_same_points() {
    let path = nasty("flipped_face.obj");
    let soup = read_polygon_soup::<f64>(&path).unwrap().soup;
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (0.2, 0.7);
    let at = write_text(
        dir.path(),
        "at.csv",
        &format!("face,alpha,beta\n5,{a},{b}\n"),
    );
    let o = dg(&["curvature", s(&path), "--at", s(&at), "--method", "linear"]);
    let text = ok(&o);
    assert!(
        notes(&o)
            .iter()
            .any(|n| n.contains("flip") || n.contains("orient"))
    );
    let corners = soup.polygon(5);
    let w = [1.0 - a - b, a, b];
    for (axis, name) in ["x", "y", "z"].iter().enumerate() {
        let got = column(&text, "x,y,z", name)[0];
        let want: f64 = (0..3)
            .map(|k| w[k] * soup.positions()[corners[k] as usize][axis])
            .sum();
        assert!(
            (got - want).abs() < round_off(1.0),
            "{name}: {got} vs {want}"
        );
    }
    // dg sample's points are on the input's faces too: read back, they are points of the input.
    let samples = dir.path().join("s.csv");
    ok(&dg(&[
        "sample",
        s(&path),
        "--regular",
        "2",
        "-o",
        s(&samples),
    ]));
    let o = dg(&[
        "curvature",
        s(&path),
        "--at",
        s(&samples),
        "--method",
        "linear",
    ]);
    let text = ok(&o);
    let table = std::fs::read_to_string(&samples).unwrap();
    let face = column(&table, "face", "face");
    let alpha = column(&table, "face", "alpha");
    let beta = column(&table, "face", "beta");
    let x = column(&text, "x,y,z", "x");
    for i in 0..face.len() {
        let c = soup.polygon(face[i] as usize);
        let w = [1.0 - alpha[i] - beta[i], alpha[i], beta[i]];
        let want: f64 = (0..3)
            .map(|k| w[k] * soup.positions()[c[k] as usize].x)
            .sum();
        assert!((x[i] - want).abs() < round_off(1.0), "sample {i}");
    }
}

/// Two octahedra far apart plus a vertex on no face.
fn two_components(dir: &Path) -> PathBuf {
    let (p, f) = octahedron();
    let mut positions = p.clone();
    positions.extend(p.iter().map(|q| [q[0] + 10.0, q[1], q[2]]));
    positions.push([0.0, 0.0, 5.0]);
    let mut faces = f.clone();
    faces.extend(f.iter().map(|t| t.map(|v| v + 6)));
    write_obj(dir, "two.obj", &positions, &faces)
}

#[test]
fn unreachable_vertices_give_nan_rows_and_one_note() {
    let dir = tempfile::tempdir().unwrap();
    let path = two_components(dir.path());
    let o = dg(&["field", s(&path), "--geodesic", "0", "--fit", "paper"]);
    let text = ok(&o);
    let f = column(&text, "x,y,z,f", "f");
    assert_eq!(f.len(), 13);
    assert!(f[..6].iter().all(|x| x.is_finite()));
    assert!(f[6..].iter().all(|x| x.is_nan()));
    let n = notes(&o);
    assert_eq!(
        n.iter().filter(|l| l.contains("not connected")).count(),
        1,
        "{n:?}"
    );
    let png = dir.path().join("g.png");
    let o = dg(&[
        "render",
        s(&path),
        "--quantity",
        "geodesic:0",
        "--subdivisions",
        "1",
        "--size",
        "64x48",
        "--fit",
        "paper",
        "-o",
        s(&png),
    ]);
    ok(&o);
    // The unreferenced vertex: a NaN curvature row, the others finite.
    let o = dg(&["curvature", s(&nasty("unreferenced.obj"))]);
    let k = column(&ok(&o), "x,y,z", "K");
    assert_eq!(k.len(), 5);
    assert_eq!(k.iter().filter(|x| x.is_nan()).count(), 1);
}

#[test]
fn disagreeing_welded_values_take_their_mean() {
    let path = nasty("sphere_soup.obj");
    let soup = read_polygon_soup::<f64>(&path).unwrap().soup;
    let dir = tempfile::tempdir().unwrap();
    // g = z at every vertex; the disagreeing file adds ±δ in pairs of rows of one position,
    // so each welded class still has the mean z.
    let z: Vec<f64> = soup.positions().iter().map(|p| p.z).collect();
    let mut bumped = z.clone();
    let mut seen = std::collections::HashMap::new();
    for (i, p) in soup.positions().iter().enumerate() {
        let key = [p.x.to_bits(), p.y.to_bits(), p.z.to_bits()];
        if let Some(j) = seen.remove(&key) {
            bumped[j] += 0.25;
            bumped[i] -= 0.25;
        } else {
            seen.insert(key, i);
        }
    }
    let write = |name: &str, v: &[f64]| {
        let text: String = v.iter().map(|x| format!("{x}\n")).collect();
        write_text(dir.path(), name, &text)
    };
    let a = write("g.txt", &z);
    let b = write("bumped.txt", &bumped);
    let oa = dg(&["field", s(&path), "--values", s(&a)]);
    let ob = dg(&["field", s(&path), "--values", s(&b)]);
    let (ta, tb) = (ok(&oa), ok(&ob));
    assert!(
        notes(&ob).iter().any(|n| n.contains("mean")),
        "{:?}",
        notes(&ob)
    );
    assert!(!notes(&oa).iter().any(|n| n.contains("mean")));
    for name in ["f", "gx", "laplacian"] {
        let (fa, fb) = (column(&ta, "x,y,z,f", name), column(&tb, "x,y,z,f", name));
        for i in 0..fa.len() {
            assert!((fa[i] - fb[i]).abs() < 1e-9, "{name} row {i}");
        }
    }
}

#[test]
fn outputs_that_are_inputs_are_refused_before_any_work() {
    let dir = tempfile::tempdir().unwrap();
    let (p, f) = octahedron();
    let mesh = write_obj(dir.path(), "o.obj", &p, &f);
    let ply = dir.path().join("o.ply");
    ok(&dg(&["repair", s(&mesh), "-o", s(&ply)]));
    let before = std::fs::read(&ply).unwrap();
    // The same file under another spelling.
    let other = dir.path().join(".").join("o.ply");
    for args in [
        vec!["curvature", s(&ply), "-o", s(&other)],
        vec!["geodesic", s(&ply), "--source", "0", "-o", s(&other)],
        vec!["field", s(&ply), "--geodesic", "0", "-o", s(&other)],
        vec!["repair", s(&ply), "-o", s(&other)],
        vec![
            "reconstruct",
            s(&ply),
            "--subdivisions",
            "1",
            "-o",
            s(&other),
        ],
    ] {
        let o = dg(&args);
        bad_usage(&o);
        assert_eq!(stderr(&o).lines().count(), 1, "{}", stderr(&o));
        assert!(stderr(&o).contains("input"), "{}", stderr(&o));
        assert_eq!(std::fs::read(&ply).unwrap(), before, "{args:?}");
    }
    let csv = write_text(dir.path(), "v.csv", "1\n2\n3\n4\n5\n6\n");
    let o = dg(&["field", s(&mesh), "--values", s(&csv), "-o", s(&csv)]);
    bad_usage(&o);
    assert_eq!(std::fs::read_to_string(&csv).unwrap(), "1\n2\n3\n4\n5\n6\n");
    let o = dg(&["render", s(&mesh), "--values", s(&csv), "-o", s(&csv)]);
    bad_usage(&o);
}

#[test]
fn failed_runs_and_failed_writes_leave_the_old_file_intact() {
    let dir = tempfile::tempdir().unwrap();
    let (p, f) = octahedron();
    let mesh = write_obj(dir.path(), "o.obj", &p, &f);
    let out = write_text(dir.path(), "out.csv", "old\n");
    // A failure after the output was named: the old file stays.
    let o = dg(&["geodesic", s(&mesh), "--source", "99", "-o", s(&out)]);
    bad_input(&o, &["99"]);
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "old\n");
    // A write that fails at the rename (the target is a non-empty directory): the target is
    // intact and no temporary file is left beside it.
    let target = dir.path().join("busy.csv");
    std::fs::create_dir(&target).unwrap();
    std::fs::write(target.join("keep"), "x").unwrap();
    let o = dg(&["curvature", s(&mesh), "-o", s(&target)]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(target.join("keep")).unwrap(), "x");
    // Success replaces the file; nothing but the outputs remains in the folder.
    ok(&dg(&["curvature", s(&mesh), "-o", s(&out)]));
    assert!(std::fs::read_to_string(&out).unwrap().starts_with("x,y,z"));
    let mut names: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["busy.csv", "o.obj", "out.csv"]);
}

#[test]
fn dg_repair_writes_the_repaired_mesh_and_its_report() {
    let dir = tempfile::tempdir().unwrap();
    for name in [
        "sphere_soup.obj",
        "duplicate_face.obj",
        "fin.obj",
        "octagon.obj",
    ] {
        let path = nasty(name);
        let out = dir.path().join(format!("{name}.ply"));
        let o = dg(&["repair", s(&path), "-o", s(&out)]);
        let text = ok(&o);
        let r = repaired(&path);
        for l in r.repaired.report.lines() {
            assert!(text.contains(&l), "{name}: {l}");
        }
        // The written mesh is the repaired one, and it is clean for --strict (without welding:
        // the copies of a cut edge or split vertex share their positions).
        let back = read_polygon_soup::<f64>(&out).unwrap().soup;
        assert_eq!(back.n_vertices(), r.repaired.mesh.n_vertices());
        assert_eq!(back.n_polygons(), r.repaired.mesh.n_faces());
        let o = dg(&["curvature", s(&out), "--strict", "--no-weld"]);
        ok(&o);
    }
}

#[test]
fn ply_tables_carry_the_input_vertices_and_triangles() {
    let path = nasty("sphere_soup.obj");
    let soup = read_polygon_soup::<f64>(&path).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("k.ply");
    ok(&dg(&["curvature", s(&path), "-o", s(&out)]));
    let back = read_polygon_soup::<f64>(&out).unwrap();
    assert_eq!(back.soup.positions(), soup.soup.positions());
    let polys: Vec<Vec<u32>> = back.soup.polygons().map(<[u32]>::to_vec).collect();
    let want: Vec<Vec<u32>> = soup.soup.polygons().map(<[u32]>::to_vec).collect();
    assert_eq!(polys, want);
    let k = back
        .vertex_properties
        .iter()
        .find(|p| p.name == "K")
        .expect("a K property");
    assert_eq!(k.values.len(), soup.soup.n_vertices());
}

#[test]
fn shortest_paths_on_a_plane_are_straight_and_as_long_as_the_distance() {
    let dir = tempfile::tempdir().unwrap();
    let (p, f) = grid(6);
    let mesh = write_obj(dir.path(), "g.obj", &p, &f);
    let targets = [48usize, 6, 20];
    let list = targets.map(|t| t.to_string()).join(",");
    let csv = dir.path().join("paths.csv");
    let o = dg(&[
        "geodesic",
        s(&mesh),
        "--source",
        "0",
        "--path-to",
        &list,
        "--paths-out",
        s(&csv),
    ]);
    let d = column(&ok(&o), "distance", "distance");
    let text = std::fs::read_to_string(&csv).unwrap();
    let path_col = column(&text, "path,point", "path");
    let xs = [
        column(&text, "path,point", "x"),
        column(&text, "path,point", "y"),
        column(&text, "path,point", "z"),
    ];
    for (k, &t) in targets.iter().enumerate() {
        let rows: Vec<usize> = (0..path_col.len())
            .filter(|&i| path_col[i] == k as f64)
            .collect();
        let pt = |i: usize| [xs[0][i], xs[1][i], xs[2][i]];
        let first = pt(rows[0]);
        let last = pt(*rows.last().unwrap());
        assert_eq!(first, p[t], "path {k} starts at its vertex");
        assert_eq!(last, p[0], "path {k} ends at the source");
        let mut length = 0.0;
        for w in rows.windows(2) {
            let (a, b) = (pt(w[0]), pt(w[1]));
            length += ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt();
            // Collinear with the source: the cross product with the target direction is 0.
            let cross = a[0] * first[1] - a[1] * first[0];
            assert!(cross.abs() < round_off(1.0), "path {k} bends");
        }
        assert!(
            (length - d[t]).abs() < round_off(1.0),
            "path {k}: {length} vs {}",
            d[t]
        );
    }
    // OBJ polylines: one `l` line per path.
    let obj = dir.path().join("paths.obj");
    ok(&dg(&[
        "geodesic",
        s(&mesh),
        "--source",
        "0",
        "--path-to",
        &list,
        "--paths-out",
        s(&obj),
    ]));
    let text = std::fs::read_to_string(&obj).unwrap();
    assert_eq!(text.lines().filter(|l| l.starts_with("l ")).count(), 3);
    bad_usage(&dg(&[
        "geodesic",
        s(&mesh),
        "--source",
        "0",
        "--path-to",
        "3",
    ]));
    bad_usage(&dg(&[
        "geodesic",
        s(&mesh),
        "--source",
        "0",
        "--path-to",
        "3",
        "--paths-out",
        "p.txt",
    ]));
}

#[test]
fn render_draws_the_paths() {
    let dir = tempfile::tempdir().unwrap();
    let (p, f) = grid(6);
    let mesh = write_obj(dir.path(), "g.obj", &p, &f);
    let plain = dir.path().join("a.png");
    let with = dir.path().join("b.png");
    let base = [
        "render",
        s(&mesh),
        "--quantity",
        "geodesic:0",
        "--view",
        "0,90",
        "--size",
        "96x96",
        "--subdivisions",
        "1",
        "--fit",
        "paper",
    ];
    let mut a = base.to_vec();
    a.extend(["-o", s(&plain)]);
    ok(&dg(&a));
    let mut b = base.to_vec();
    b.extend(["--paths-to", "48,6", "-o", s(&with)]);
    ok(&dg(&b));
    let (_, _, pa) = decode_png(&plain);
    let (_, _, pb) = decode_png(&with);
    let changed = pa
        .chunks(3)
        .zip(pb.chunks(3))
        .filter(|(x, y)| x != y)
        .count();
    assert!(changed > 20, "the paths change {changed} pixels");
    let mut c = base.to_vec();
    c[3] = "K";
    c.extend(["--paths-to", "48", "-o", s(&with)]);
    bad_usage(&dg(&c));
}

#[test]
fn path_points_are_on_the_input_faces_of_a_flipped_file() {
    let path = nasty("flipped_face.obj");
    let soup = read_polygon_soup::<f64>(&path).unwrap().soup;
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("p.csv");
    let to: Vec<String> = (1..soup.n_vertices()).map(|v| v.to_string()).collect();
    ok(&dg(&[
        "geodesic",
        s(&path),
        "--source",
        "0",
        "--path-to",
        &to.join(","),
        "--paths-out",
        s(&csv),
    ]));
    let text = std::fs::read_to_string(&csv).unwrap();
    let col = |n: &str| column(&text, "path,point", n);
    let (face, b) = (col("face"), [col("b0"), col("b1"), col("b2")]);
    let x = [col("x"), col("y"), col("z")];
    assert!(face.contains(&5.0), "some path crosses the flipped face");
    for i in 0..face.len() {
        let c = soup.polygon(face[i] as usize);
        for axis in 0..3 {
            let want: f64 = (0..3)
                .map(|k| b[k][i] * soup.positions()[c[k] as usize][axis])
                .sum();
            assert!((x[axis][i] - want).abs() < round_off(1.0), "row {i}");
        }
    }
}
