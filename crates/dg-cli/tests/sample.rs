//! `dg sample` (RS and PS point sets) and `dg reconstruct` (the smooth surface as a mesh).

use crate::common::*;

fn check_samples(cols: &[Vec<f64>], n_faces: usize) {
    for i in 0..cols[0].len() {
        let (face, a, b) = (cols[0][i], cols[1][i], cols[2][i]);
        assert!(face >= 0.0 && face.fract() == 0.0 && (face as usize) < n_faces);
        assert!(
            a >= 0.0 && b >= 0.0 && a + b <= 1.0 + round_off(1.0),
            "row {i}"
        );
    }
}

#[test]
fn regular_samples_are_the_rs_pattern_of_every_face() {
    let dir = tempfile::tempdir().unwrap();
    let (p, f) = octahedron();
    let mesh = write_obj(dir.path(), "octa.obj", &p, &f);
    for k in [1u32, 3] {
        let out = ok(&dg(&[
            "sample",
            s(&mesh),
            "--regular",
            &k.to_string(),
            "-o",
            "-",
        ]));
        let cols = parse_csv(&out, "face,alpha,beta");
        let per_face = ((k + 1) * (k + 2) / 2) as usize;
        assert_eq!(cols[0].len(), f.len() * per_face);
        check_samples(&cols, f.len());
        // Every face gets the same grid of weights (i/k, j/k).
        for (i, row) in (0..cols[0].len()).enumerate() {
            assert_eq!(cols[0][row] as usize, i / per_face);
            for w in [cols[1][row], cols[2][row]] {
                let scaled = w * f64::from(k);
                assert!((scaled - scaled.round()).abs() <= round_off(1.0));
            }
        }
    }
}

#[test]
fn poisson_samples_are_seeded_and_usable_as_evaluation_points() {
    let dir = tempfile::tempdir().unwrap();
    let (mesh, _, f, _) = icosphere_file(dir.path(), 2, 1.0);
    let a = dir.path().join("a.csv");
    let b = dir.path().join("b.csv");
    let c = dir.path().join("c.csv");
    for (path, seed) in [(&a, "5"), (&b, "5"), (&c, "6")] {
        ok(&dg(&[
            "sample",
            s(&mesh),
            "--poisson",
            "80",
            "--seed",
            seed,
            "-o",
            s(path),
        ]));
    }
    let read = |p: &std::path::Path| std::fs::read_to_string(p).unwrap();
    assert_eq!(read(&a), read(&b), "same seed, same points");
    assert_ne!(read(&a), read(&c), "another seed, other points");
    let cols = parse_csv(&read(&a), "face,alpha,beta");
    assert_eq!(cols[0].len(), 80);
    check_samples(&cols, f.len());
    let out = ok(&dg(&["field", s(&mesh), "--geodesic", "3", "--at", s(&a)]));
    assert_eq!(out.lines().count(), 81);
}

#[test]
fn reconstruction_refines_every_face_and_stays_on_a_flat_surface() {
    let dir = tempfile::tempdir().unwrap();
    let (p, f) = grid(4);
    let mesh = write_obj(dir.path(), "grid.obj", &p, &f);
    let k = 3usize;
    for ext in ["obj", "ply"] {
        let out = dir.path().join(format!("r.{ext}"));
        ok(&dg(&[
            "reconstruct",
            s(&mesh),
            "--subdivisions",
            &k.to_string(),
            "-o",
            s(&out),
        ]));
        let rec = dg_mesh::io::read_mesh::<f64>(&out).unwrap().mesh;
        assert_eq!(rec.n_faces(), f.len() * k * k);
        // Welded RS vertices: V + E (k−1) + F (k−1)(k−2)/2.
        let n_edges = 4 * 4 + 2 * 4 * 5; // diagonals + horizontal + vertical edges of a 4×4 grid
        assert_eq!(
            rec.n_vertices(),
            p.len() + n_edges * (k - 1) + f.len() * (k - 1) * (k - 2) / 2
        );
        // A plane is in the model class of the fits: the reconstruction is the same plane.
        for q in rec.positions() {
            assert!(q.z.abs() <= round_off(1.0), "flat: {q:?}");
            assert!((-round_off(1.0)..=1.0 + round_off(1.0)).contains(&q.x));
        }
    }
}

#[test]
fn reconstruction_of_a_sphere_is_closer_to_it_than_the_mesh() {
    let dir = tempfile::tempdir().unwrap();
    let (mesh, _, f, h) = icosphere_file(dir.path(), 2, 1.0);
    let out = dir.path().join("r.ply");
    ok(&dg(&[
        "reconstruct",
        s(&mesh),
        "--subdivisions",
        "4",
        "-o",
        s(&out),
    ]));
    let rec = dg_mesh::io::read_mesh::<f64>(&out).unwrap().mesh;
    assert_eq!(rec.n_faces(), f.len() * 16);
    // The flat faces' midpoints are O(h²/8) inside the sphere; the blended surface is closer.
    let mut worst_rec: f64 = 0.0;
    for q in rec.positions() {
        worst_rec = worst_rec.max((q.norm() - 1.0).abs());
    }
    assert!(worst_rec <= discretisation(h, 1.0) / 8.0, "{worst_rec}");
}
