//! Helpers: running the binary, writing meshes, checking error output.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs `dg` with `args` (no standard input).
pub fn dg(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_dg"))
        .args(args)
        .stdin(std::process::Stdio::null())
        .output()
        .expect("the dg binary runs")
}

pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Asserts success and returns standard output.
pub fn ok(o: &Output) -> String {
    assert!(
        o.status.success(),
        "dg failed with {:?}: {}",
        o.status.code(),
        stderr(o)
    );
    stdout(o)
}

/// Asserts exit code 1 with exactly one line on stderr containing every `needle`, and no panic.
pub fn bad_input(o: &Output, needles: &[&str]) {
    let err = stderr(o);
    assert_eq!(o.status.code(), Some(1), "expected exit 1, stderr: {err}");
    assert_eq!(err.lines().count(), 1, "expected one line, got: {err}");
    assert!(err.starts_with("dg: error: "), "{err}");
    for n in needles {
        assert!(err.contains(n), "{err:?} should mention {n:?}");
    }
    assert!(
        !err.contains("panicked") && !err.contains("backtrace"),
        "{err}"
    );
}

/// Asserts exit code 2 (usage error) and no panic.
pub fn bad_usage(o: &Output) {
    let err = stderr(o);
    assert_eq!(o.status.code(), Some(2), "expected exit 2, stderr: {err}");
    assert!(!err.is_empty());
    assert!(
        !err.contains("panicked") && !err.contains("backtrace"),
        "{err}"
    );
}

/// An `n × n` grid of the unit square (z = 0), vertex `j (n+1) + i` at `(i/n, j/n)`,
/// triangles counter-clockwise seen from +z.
pub fn grid(n: usize) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let mut positions = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            positions.push([i as f64 / n as f64, j as f64 / n as f64, 0.0]);
        }
    }
    let id = |i: usize, j: usize| (j * (n + 1) + i) as u32;
    let mut faces = Vec::new();
    for j in 0..n {
        for i in 0..n {
            faces.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
            faces.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    (positions, faces)
}

/// The regular octahedron with vertices `±e_i` (outward CCW faces).
pub fn octahedron() -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let p = vec![
        [1.0, 0.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.0, 0.0, -1.0],
    ];
    let f = vec![
        [0, 2, 4],
        [2, 1, 4],
        [1, 3, 4],
        [3, 0, 4],
        [2, 0, 5],
        [1, 2, 5],
        [3, 1, 5],
        [0, 3, 5],
    ];
    (p, f)
}

/// Writes an OBJ file (1-based indices) and returns its path.
pub fn write_obj(dir: &Path, name: &str, positions: &[[f64; 3]], faces: &[[u32; 3]]) -> PathBuf {
    let mut text = String::from("# written by the dg-cli tests\n");
    for p in positions {
        text.push_str(&format!("v {} {} {}\n", p[0], p[1], p[2]));
    }
    for f in faces {
        text.push_str(&format!("f {} {} {}\n", f[0] + 1, f[1] + 1, f[2] + 1));
    }
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

/// Writes an OFF file (0-based indices) and returns its path.
pub fn write_off(dir: &Path, name: &str, positions: &[[f64; 3]], faces: &[[u32; 3]]) -> PathBuf {
    let mut text = format!("OFF\n{} {} 0\n", positions.len(), faces.len());
    for p in positions {
        text.push_str(&format!("{} {} {}\n", p[0], p[1], p[2]));
    }
    for f in faces {
        text.push_str(&format!("3 {} {} {}\n", f[0], f[1], f[2]));
    }
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

/// Writes a text file and returns its path.
pub fn write_text(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

pub fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Parses a CSV table with the given header into columns.
pub fn parse_csv(text: &str, header: &str) -> Vec<Vec<f64>> {
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some(header), "header");
    let n = header.split(',').count();
    let mut columns = vec![Vec::new(); n];
    for line in lines {
        let fields: Vec<&str> = line.split(',').collect();
        assert_eq!(fields.len(), n, "row {line:?}");
        for (c, f) in fields.iter().enumerate() {
            columns[c].push(f.parse::<f64>().unwrap());
        }
    }
    columns
}

/// Round-off tolerance for distances of order `scale` computed in `f64`.
pub fn round_off(scale: f64) -> f64 {
    1e3 * f64::EPSILON * scale.max(1.0)
}

/// Round-off of a `k`-th derivative estimated from O(1) data at spacing `h` in `f64`: the
/// fits divide by `h` once per derivative.
pub fn derivative_round_off(k: i32, h: f64) -> f64 {
    1e3 * f64::EPSILON / h.powi(k)
}

/// Discretisation tolerance of a relative curvature error of the quadric fits on a smooth
/// surface: `(h / R)²` for mean edge length `h` and radius of curvature `R` (the fits
/// converge at second order).
pub fn discretisation(h: f64, radius: f64) -> f64 {
    (h / radius).powi(2)
}

/// A generated icosphere of `level` and `radius`, written as OBJ; returns the path, positions,
/// faces and mean edge length.
pub fn icosphere_file(
    dir: &Path,
    level: u32,
    radius: f64,
) -> (PathBuf, Vec<[f64; 3]>, Vec<[u32; 3]>, f64) {
    let mesh = dg_mesh::generators::icosphere::<f64>(level, radius).unwrap();
    let p: Vec<[f64; 3]> = mesh.positions().iter().map(|v| [v.x, v.y, v.z]).collect();
    let f = mesh.faces().to_vec();
    let path = write_obj(dir, "sphere.obj", &p, &f);
    (path, p, f, mesh.mean_edge_length())
}

/// Decodes a PNG into (width, height, RGB bytes).
pub fn decode_png(path: &Path) -> (u32, u32, Vec<u8>) {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    buf.truncate(info.buffer_size());
    assert_eq!(info.color_type, png::ColorType::Rgb);
    (info.width, info.height, buf)
}
