//! Accuracy report: errors of the blended operators against the linear baseline at random
//! points of icospheres and tori (regular and jittered) of increasing resolution, with observed
//! convergence orders. Writes `docs/ACCURACY.md` at the repository root.
//!
//! Run: `cargo run --release -p mesh-blend --example accuracy_report`
//! (pass an output path as the first argument to write elsewhere).

use std::fmt::Write as _;

use dg_core::{AmbientField, AnalyticSurface, LocalParametrization, Polynomial3, Torus, Vector3};
use dg_mesh::generators::{self, Jitter};
use dg_mesh::polar::PolarCoordinates;
use dg_mesh::{FaceId, SurfacePoint, TriMesh};
use mesh_blend::{Execution, FaceCorners, Method, SurfaceEvaluator, piecewise_linear_gradient};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const N_POINTS: usize = 4000;
const SEED: u64 = 2024;

/// The exact values of everything we measure at a point of the smooth surface.
struct Truth {
    normal: Vector3<f64>,
    k: f64,
    h: f64,
    /// Per field: exact gradient and Laplacian (None: point excluded for that field).
    fields: Vec<Option<(Vector3<f64>, f64)>>,
}

/// Mean and max of absolute errors.
#[derive(Default, Clone, Copy)]
struct Stat {
    sum: f64,
    max: f64,
    n: usize,
}

impl Stat {
    fn add(&mut self, e: f64) {
        self.sum += e;
        self.max = self.max.max(e);
        self.n += 1;
    }
    fn mean(&self) -> f64 {
        self.sum / self.n.max(1) as f64
    }
}

/// Quantities: K, H, normal, then (gradient, Laplacian) per field, then the per-face gradient
/// of the piecewise-linear interpolant per field (baseline only).
struct Row {
    n_vertices: usize,
    h: f64,
    ours: Vec<Stat>,
    linear: Vec<Stat>,
    face_gradient: Vec<Stat>,
}

fn random_points(mesh: &TriMesh<f64>, n: usize, seed: u64) -> Vec<SurfacePoint<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n)
        .map(|_| {
            let (mut a, mut b): (f64, f64) = (rng.r#gen(), rng.r#gen());
            if a + b > 1.0 {
                (a, b) = (1.0 - a, 1.0 - b);
            }
            SurfacePoint {
                face: FaceId(rng.gen_range(0..mesh.n_faces() as u32)),
                bary: [1.0 - a - b, a, b],
            }
        })
        .collect()
}

/// Evaluates both methods on `mesh` with vertex values of every field, and compares with
/// `truth(position)` (the exact quantities at the nearest point of the smooth surface).
fn measure(
    mesh: &TriMesh<f64>,
    values: &[Vec<f64>],
    truth: &dyn Fn(&Vector3<f64>) -> Truth,
) -> Row {
    let polar = PolarCoordinates::compute(mesh);
    let corners = FaceCorners::from_polar(mesh, &polar).expect("polar of this mesh");
    let fit = mesh_fit::fit_mesh(mesh);
    let fields: Vec<_> = values.iter().map(|v| fit.fit_field(v)).collect();
    let refs: Vec<&[_]> = fields.iter().map(|f| f.as_slice()).collect();
    let points = random_points(mesh, N_POINTS, SEED);
    let nq = 3 + 2 * values.len();
    let mut row = Row {
        n_vertices: mesh.n_vertices(),
        h: mesh.mean_edge_length(),
        ours: vec![Stat::default(); nq],
        linear: vec![Stat::default(); nq],
        face_gradient: vec![Stat::default(); values.len()],
    };
    for method in [Method::Smooth, Method::Linear] {
        let eval =
            SurfaceEvaluator::try_new(mesh, &corners, fit.quadrics(), method).expect("inputs");
        let results = eval
            .evaluate_batch(&points, &refs, Execution::Parallel)
            .expect("fields");
        let stats = if method == Method::Smooth {
            &mut row.ours
        } else {
            &mut row.linear
        };
        for (p, r) in points.iter().zip(results) {
            let Ok(r) = r else { continue };
            let t = truth(&r.geometry.position);
            stats[0].add((r.geometry.curvature.gaussian - t.k).abs());
            stats[1].add((r.geometry.curvature.mean - t.h).abs());
            stats[2].add((r.geometry.normal - t.normal).norm());
            for (q, exact) in t.fields.iter().enumerate() {
                if let Some((g, lap)) = exact {
                    stats[3 + 2 * q].add((r.fields[q].gradient - g).norm());
                    stats[4 + 2 * q].add((r.fields[q].laplacian - lap).abs());
                    if method == Method::Linear {
                        let fg = piecewise_linear_gradient(mesh, p.face, &values[q]).expect("face");
                        row.face_gradient[q].add((fg - g).norm());
                    }
                }
            }
        }
    }
    row
}

fn order(a: &Row, b: &Row, qa: f64, qb: f64) -> f64 {
    (qa / qb).ln() / (a.h / b.h).ln()
}

fn table(out: &mut String, title: &str, rows: &[(String, Row)], q: usize, face: Option<usize>) {
    let _ = writeln!(out, "\n#### {title}\n");
    let mut header =
        "| mesh | V | h | ours mean | ours max | linear mean | linear max |".to_string();
    let mut rule = "|---|---:|---:|---:|---:|---:|---:|".to_string();
    if face.is_some() {
        header += " per-face mean | per-face max |";
        rule += "---:|---:|";
    }
    header += " order ours | order linear |";
    rule += "---:|---:|";
    let _ = writeln!(out, "{header}\n{rule}");
    for (k, (name, r)) in rows.iter().enumerate() {
        let (o, l) = (r.ours[q], r.linear[q]);
        let mut line = format!(
            "| {name} | {} | {:.4} | {:.3e} | {:.3e} | {:.3e} | {:.3e} |",
            r.n_vertices,
            r.h,
            o.mean(),
            o.max,
            l.mean(),
            l.max
        );
        if let Some(f) = face {
            let s = r.face_gradient[f];
            line += &format!(" {:.3e} | {:.3e} |", s.mean(), s.max);
        }
        if k > 0 && rows[k - 1].0.split(' ').next() == name.split(' ').next() {
            let p = &rows[k - 1].1;
            line += &format!(
                " {:.2} | {:.2} |",
                order(p, r, p.ours[q].mean(), o.mean()),
                order(p, r, p.linear[q].mean(), l.mean())
            );
        } else {
            line += " – | – |";
        }
        let _ = writeln!(out, "{line}");
    }
}

fn sphere_section(out: &mut String) {
    let source = Vector3::new(0.3, -0.5, 0.8).normalize();
    let (y3, _) = Polynomial3::<f64>::harmonic_re_im(3);
    let truth = |x: &Vector3<f64>| {
        let n = x.normalize();
        // Distance field d = acos(n·s): ∇d = −(s − (s·n) n)/|…|, Δd = cot d.
        let angle = n.cross(&source).norm().atan2(n.dot(&source));
        let dist = if (0.35..=std::f64::consts::PI - 0.35).contains(&angle) {
            let t = source - n * source.dot(&n);
            Some((-t.normalize(), angle.cos() / angle.sin()))
        } else {
            None
        };
        // Degree-3 harmonic on the unit sphere: ∇Y = ∇P − (∇P·n) n at the sphere point,
        // ΔY = −12 Y.
        let g = y3.gradient(&n);
        let harmonic = Some((g - n * g.dot(&n), -12.0 * y3.value(&n)));
        Truth {
            normal: n,
            k: 1.0,
            h: 1.0,
            fields: vec![dist, harmonic],
        }
    };
    let mut rows = Vec::new();
    for (tag, jitter) in [("regular", 0.0), ("jittered", 0.25)] {
        for level in 2..=5 {
            let mesh = generators::icosphere_with::<f64>(level, 1.0, &Jitter::new(jitter, 11))
                .expect("mesh");
            let values = vec![
                mesh.positions()
                    .iter()
                    .map(|p| p.cross(&source).norm().atan2(p.dot(&source)))
                    .collect(),
                mesh.positions().iter().map(|p| y3.value(p)).collect(),
            ];
            let row = measure(&mesh, &values, &truth);
            eprintln!("icosphere {tag} L{level} done");
            rows.push((format!("icosphere-{tag} L{level}"), row));
        }
    }
    let _ = writeln!(out, "\n## Unit icosphere\n");
    let _ = writeln!(
        out,
        "Fields: the exact geodesic distance `d` from `s = (0.3, −0.5, 0.8)/|·|` (points with \
         `d ∈ [0.35, π − 0.35]` only; exact `|∇d| = 1`, `Δd = cot d`) and the degree-3 harmonic \
         `Y = Re (x + iy)³` (`ΔY = −12 Y`). Jittered meshes: tangent jitter 0.25 edge lengths, seed 11. \
         Note on the normal: on a sphere the normalised interpolated vertex normals of the linear \
         baseline point exactly along `p̄` (the vertices are on the sphere and their normals are \
         radial up to the fit error), so the linear normal there measures only the vertex-normal \
         error; the torus tables are the informative comparison."
    );
    table(out, "Gaussian curvature K (exact 1)", &rows, 0, None);
    table(out, "Mean curvature H (exact 1)", &rows, 1, None);
    table(out, "Normal, |n − n_exact|", &rows, 2, None);
    table(
        out,
        "Gradient of the distance, |∇d − ∇d_exact|",
        &rows,
        3,
        Some(0),
    );
    table(
        out,
        "Laplacian of the distance, |Δd − cot d|",
        &rows,
        4,
        None,
    );
    table(out, "Gradient of Y, |∇Y − ∇Y_exact|", &rows, 5, Some(1));
    table(out, "Laplacian of Y, |ΔY + 12 Y|", &rows, 6, None);
}

fn torus_section(out: &mut String) {
    let torus = Torus::new(Vector3::zeros(), 1.0, 0.4);
    let truth = |x: &Vector3<f64>| {
        let uv = torus.parameters_of(x);
        let n = torus.exact_normal(uv.x, uv.y);
        let h = torus.exact_mean_curvature(uv.x, uv.y);
        // f = z: ∇z = e_z − n_z n, Δz = −2 H n_z (Δx = −2 H n).
        let g = Vector3::z() - n * n.z;
        let _ = torus.point(uv.x, uv.y);
        Truth {
            normal: n,
            k: torus.exact_gaussian_curvature(uv.x, uv.y),
            h,
            fields: vec![Some((g, -2.0 * h * n.z))],
        }
    };
    let mut rows = Vec::new();
    for (tag, jitter) in [("regular", 0.0), ("jittered", 0.3)] {
        for (nu, nv) in [(20, 8), (40, 16), (80, 32), (160, 64)] {
            let mesh = generators::torus_with::<f64>(1.0, 0.4, nu, nv, &Jitter::new(jitter, 13))
                .expect("mesh");
            let values = vec![mesh.positions().iter().map(|p| p.z).collect()];
            let row = measure(&mesh, &values, &truth);
            eprintln!("torus {tag} {nu}x{nv} done");
            rows.push((format!("torus-{tag} {nu}x{nv}"), row));
        }
    }
    let _ = writeln!(out, "\n## Torus R = 1, r = 0.4\n");
    let _ = writeln!(
        out,
        "Exact values at the nearest point of the torus (`Torus::parameters_of`). Field `f = z` \
         (`∇z = e_z − n_z n`, `Δz = −2 H n_z`). Jittered meshes: (u, v) jitter 0.3 cells, seed 13."
    );
    table(out, "Gaussian curvature K", &rows, 0, None);
    table(out, "Mean curvature H", &rows, 1, None);
    table(out, "Normal, |n − n_exact|", &rows, 2, None);
    table(out, "Gradient of z", &rows, 3, Some(0));
    table(out, "Laplacian of z", &rows, 4, None);
}

fn main() {
    let path = std::env::args().nth(1).unwrap_or_else(|| {
        concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/ACCURACY.md").to_string()
    });
    let mut out = String::new();
    let _ = writeln!(out, "# Accuracy of the blended operators (mesh-blend)\n");
    let _ = writeln!(
        out,
        "Generated by `cargo run --release -p mesh-blend --example accuracy_report` (deterministic: \
         fixed seeds). {N_POINTS} random points per mesh (uniform in a random face, seed {SEED}), the \
         same points for both methods. **ours** = blended quadrics (paper §4.2, METHOD.md step 2); \
         **linear** = vertex estimates from the same quadrics interpolated with barycentric weights \
         (vectors rotated into the face plane); **per-face** = gradient of the piecewise-linear \
         interpolant. Vertex quadrics and field fits: `mesh_fit::fit_mesh` with default options. \
         Errors are absolute, against the exact value at the nearest point of the smooth surface to \
         the evaluated position (the blended point for ours, the point on the mesh for linear). \
         `h` = mean edge length; order = log(mean error ratio)/log(h ratio) between consecutive rows. \
         f64 throughout."
    );
    sphere_section(&mut out);
    torus_section(&mut out);
    if let Some(dir) = std::path::Path::new(&path).parent() {
        let _ = std::fs::create_dir_all(dir);
    }
    std::fs::write(&path, out).expect("write the report");
    eprintln!("wrote {path}");
}
