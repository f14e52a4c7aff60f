//! The measurements of `docs/ACCURACY.md`, our side: every preset of mesh-fit, blended
//! (`smooth`) and as linear interpolation of the same vertex estimates (`linear`), at the
//! vertices and at random points, for `K`, `H` and the gradient, world-space Hessian and
//! Laplacian of a field, on icospheres, jittered ellipsoids, irregular spheres and jittered tori
//! of increasing resolution. Relative rms errors against closed forms.
//!
//! Writes to `DIR` (default `target/accuracy`): `ours.csv` (one row per mesh, estimator, place
//! and quantity), and per mesh the OBJ, the random points with the exact values at them and
//! at the vertices, which `scripts/accuracy.py` reads to evaluate libigl (`principal_curvature`
//! r2 / r5, cotan mean curvature and Laplacian) on the same points and to write the tables.
//!
//! Run: `cargo run --release -p mesh-blend --example accuracy_report [DIR]`, then
//! `/work/peers-venv/bin/python scripts/accuracy.py [DIR]` (any Python with numpy and libigl).
//!
//! The same function, [`compare`], gives the "ours vs linear interpolation" comparison for any
//! mesh and truth; `dg demo` and `docs/PAPER.md` can call it through this example's pattern.

use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

use dg_core::{
    AmbientField, AnalyticSurface, LocalParametrization, Matrix3, Parallelism, Polynomial3, Torus,
    Vector3,
};
use dg_mesh::generators::{self, Jitter};
use dg_mesh::io::{WriteOptions, write_mesh};
use dg_mesh::{FaceId, SurfacePoint, TriMesh};
use mesh_blend::{FaceCorners, Method, SurfaceEvaluator};
use mesh_fit::{FitPreset, fit_mesh_with};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const N_POINTS: usize = 4000;
const SEED: u64 = 2024;

/// Exact values at a point of the smooth surface.
#[derive(Clone, Copy)]
struct Truth {
    k: f64,
    h: f64,
    gradient: Vector3<f64>,
    hessian: Matrix3<f64>,
    laplacian: f64,
}

/// The smooth surface a mesh samples: its normal, shape tensor and curvatures at the nearest
/// point of a position.
trait Surface: Sync {
    /// `(nearest point, unit normal, K, H, world shape tensor W)` with `W = Σ k_i d_i d_iᵀ`.
    fn at(&self, p: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>, f64, f64, Matrix3<f64>);
}

/// Ellipsoid `x²/a² + y²/b² + z²/c² = 1` (sphere when equal); radial projection.
struct Ellipsoid([f64; 3]);

impl Surface for Ellipsoid {
    fn at(&self, p: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>, f64, f64, Matrix3<f64>) {
        let [a, b, c] = self.0;
        let s = ((p.x / a).powi(2) + (p.y / b).powi(2) + (p.z / c).powi(2)).sqrt();
        let q = p / s;
        let g = Vector3::new(q.x / (a * a), q.y / (b * b), q.z / (c * c));
        let n = g.normalize();
        // Shape tensor: −∇n restricted to the tangent plane: (I − nnᵀ) diag(1/a²…) (I − nnᵀ) / |g|
        // gives the positive curvatures of a convex surface with outward normal.
        let proj = Matrix3::identity() - n * n.transpose();
        let d = Matrix3::from_diagonal(&Vector3::new(1.0 / (a * a), 1.0 / (b * b), 1.0 / (c * c)));
        let w = proj * d * proj / g.norm();
        let eig = w.symmetric_eigen();
        let mut ks: Vec<f64> = eig.eigenvalues.iter().copied().collect();
        ks.sort_by(|x, y| y.abs().partial_cmp(&x.abs()).unwrap());
        let (k1, k2) = (ks[0], ks[1]);
        (q, n, k1 * k2, (k1 + k2) / 2.0, w)
    }
}

/// Torus R = 1, r = 0.4.
struct TorusSurface(Torus<f64>);

impl Surface for TorusSurface {
    fn at(&self, p: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>, f64, f64, Matrix3<f64>) {
        let uv = self.0.parameters_of(p);
        let n = self.0.exact_normal(uv.x, uv.y);
        let (k1, k2) = self.0.exact_principal_curvatures(uv.x, uv.y);
        let jet = self.0.jet(uv.x, uv.y);
        // Principal directions of a torus: along the parallel (x_s) and the meridian (x_t).
        let (d_par, d_mer) = (jet.x_s.normalize(), jet.x_t.normalize());
        // Meridian curvature is 1/r (k1), the parallel one is k2.
        let w = d_mer * d_mer.transpose() * k1 + d_par * d_par.transpose() * k2;
        (jet.x, n, k1 * k2, (k1 + k2) / 2.0, w)
    }
}

/// The test field `F = x y + z²/2 + x` restricted to the surface.
fn field() -> Polynomial3<f64> {
    Polynomial3::new(vec![(1.0, [1, 1, 0]), (0.5, [0, 0, 2]), (1.0, [1, 0, 0])])
}

fn truth(surface: &dyn Surface, p: &Vector3<f64>) -> Truth {
    let (q, n, k, h, w) = surface.at(p);
    let f = field();
    let (g, hess) = (f.gradient(&q), f.hessian(&q));
    let proj = Matrix3::identity() - n * n.transpose();
    // Hess f = Π ∇²F Π − (∇F·n) W (W with positive curvatures for an outward normal), and
    // Δf = tr Hess f.
    let hessian = proj * hess * proj - w * g.dot(&n);
    Truth {
        k,
        h,
        gradient: proj * g,
        hessian,
        laplacian: hessian.trace(),
    }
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

/// Relative rms error `sqrt(Σ|e|² / Σ|t|²)` accumulators for K, H, ∇f, Hess f, Δf.
#[derive(Default, Clone, Copy)]
struct Errors {
    err: [f64; 5],
    scale: [f64; 5],
    failed: usize,
}

impl Errors {
    fn add(&mut self, k: f64, h: f64, g: &Vector3<f64>, hs: &Matrix3<f64>, l: f64, t: &Truth) {
        let e = [
            (k - t.k).powi(2),
            (h - t.h).powi(2),
            (g - t.gradient).norm_squared(),
            (hs - t.hessian).norm_squared(),
            (l - t.laplacian).powi(2),
        ];
        let s = [
            t.k * t.k,
            t.h * t.h,
            t.gradient.norm_squared(),
            t.hessian.norm_squared(),
            t.laplacian * t.laplacian,
        ];
        for q in 0..5 {
            self.err[q] += e[q];
            self.scale[q] += s[q];
        }
    }
    fn relative(&self) -> [f64; 5] {
        std::array::from_fn(|q| (self.err[q] / self.scale[q].max(f64::MIN_POSITIVE)).sqrt())
    }
}

/// Ours on one mesh: per preset, the vertex estimates and both methods at the points.
/// Returns `(preset, place, errors, fallbacks)`.
fn compare(
    mesh: &TriMesh<f64>,
    surface: &dyn Surface,
    points: &[SurfacePoint<f64>],
) -> Vec<(FitPreset, &'static str, Errors, usize)> {
    let f = field();
    let values: Vec<f64> = mesh.positions().iter().map(|p| f.value(p)).collect();
    let mut out = Vec::new();
    for preset in FitPreset::ALL {
        let fit = fit_mesh_with(mesh, &preset.options()).expect("valid preset");
        let fallbacks = fit.summary().n_fallback;
        let fields = fit.fit_field(&values).expect("one value per vertex");
        // At the vertices.
        let curv = fit.vertex_curvatures();
        let ops = fit
            .vertex_field_operators(&values)
            .expect("one value per vertex");
        let mut at_vertices = Errors::default();
        for (i, p) in mesh.positions().iter().enumerate() {
            match &ops[i] {
                Ok(o) if !curv.gaussian[i].is_nan() => at_vertices.add(
                    curv.gaussian[i],
                    curv.mean[i],
                    &o.gradient,
                    &o.tangent_hessian,
                    o.laplacian,
                    &truth(surface, p),
                ),
                _ => at_vertices.failed += 1,
            }
        }
        out.push((preset, "vertices", at_vertices, fallbacks));
        let corners =
            FaceCorners::from_patches(mesh, fit.patches(), fit.polar()).expect("fit domains");
        for (method, place) in [(Method::Smooth, "smooth"), (Method::Linear, "linear")] {
            let eval = SurfaceEvaluator::try_new(mesh, &corners, fit.patches(), method)
                .expect("consistent inputs");
            let results = eval
                .evaluate_batch(points, &[&fields], Parallelism::Rayon)
                .expect("one field per vertex");
            let mut e = Errors::default();
            for r in results {
                match r {
                    Ok(r) => {
                        let o = &r.fields[0];
                        let c = &r.geometry.curvature;
                        let t = truth(surface, &r.geometry.position);
                        e.add(
                            c.gaussian,
                            c.mean,
                            &o.gradient,
                            &o.tangent_hessian,
                            o.laplacian,
                            &t,
                        );
                    }
                    Err(_) => e.failed += 1,
                }
            }
            out.push((preset, place, e, fallbacks));
        }
    }
    out
}

/// Writes the mesh, the points (face, weights, exact values at the linear point's projection)
/// and the exact values at the vertices, for the libigl side.
fn export(
    dir: &Path,
    name: &str,
    mesh: &TriMesh<f64>,
    surface: &dyn Surface,
    points: &[SurfacePoint<f64>],
) {
    write_mesh(dir.join(format!("{name}.obj")), mesh, &WriteOptions::new()).expect("write mesh");
    let row = |t: &Truth| {
        format!(
            "{},{},{},{},{},{}",
            t.k, t.h, t.gradient.x, t.gradient.y, t.gradient.z, t.laplacian
        )
    };
    let mut s = String::from("face,b0,b1,b2,K,H,gx,gy,gz,lap\n");
    for p in points {
        let x = p.position(mesh);
        let _ = writeln!(
            s,
            "{},{},{},{},{}",
            p.face.0,
            p.bary[0],
            p.bary[1],
            p.bary[2],
            row(&truth(surface, &x))
        );
    }
    fs::write(dir.join(format!("{name}.points.csv")), s).expect("write points");
    let mut s = String::from("K,H,gx,gy,gz,lap,f\n");
    let f = field();
    for p in mesh.positions() {
        let _ = writeln!(s, "{},{}", row(&truth(surface, p)), f.value(p));
    }
    fs::write(dir.join(format!("{name}.vertices.csv")), s).expect("write vertices");
}

fn main() {
    let dir = PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "target/accuracy".into()),
    );
    fs::create_dir_all(&dir).expect("output directory");
    let unit = Ellipsoid([1.0, 1.0, 1.0]);
    let ellipsoid = Ellipsoid([1.2, 1.0, 0.8]);
    let torus = TorusSurface(Torus::new(Vector3::zeros(), 1.0, 0.4));
    let mut meshes: Vec<(String, TriMesh<f64>, &dyn Surface)> = Vec::new();
    for level in 3..=5 {
        meshes.push((
            format!("icosphere_L{level}"),
            generators::icosphere(level, 1.0).expect("level"),
            &unit,
        ));
    }
    for level in 3..=5 {
        let m = generators::ellipsoid_with([1.2, 1.0, 0.8], level, &Jitter::new(0.3, 5))
            .expect("level");
        meshes.push((format!("ellipsoid_jit_L{level}"), m, &ellipsoid));
    }
    for n in [2900, 11600] {
        meshes.push((
            format!("sphere_irregular_{n}"),
            generators::irregular_sphere(n, 1, 1.0).expect("n"),
            &unit,
        ));
    }
    for (nu, nv) in [(40, 16), (80, 32), (160, 64)] {
        let name = format!("torus_jit_{nu}x{nv}");
        let (p, f) = dg_testdata::read_obj(&format!("meshes/{name}.obj"));
        let m = TriMesh::try_new(p.into_iter().map(Vector3::from).collect(), f).expect("test mesh");
        meshes.push((name, m, &torus));
    }
    let mut csv = String::from(
        "mesh,vertices,h,preset,place,K,H,gradient,hessian,laplacian,failed,fallbacks\n",
    );
    for (name, mesh, surface) in &meshes {
        let points = random_points(mesh, N_POINTS, SEED);
        export(&dir, name, mesh, *surface, &points);
        for (preset, place, e, fallbacks) in compare(mesh, *surface, &points) {
            let r = e.relative();
            let _ = writeln!(
                csv,
                "{name},{},{},{preset},{place},{},{},{},{},{},{},{fallbacks}",
                mesh.n_vertices(),
                mesh.mean_edge_length(),
                r[0],
                r[1],
                r[2],
                r[3],
                r[4],
                e.failed
            );
        }
        eprintln!("{name} done");
    }
    fs::write(dir.join("ours.csv"), csv).expect("write ours.csv");
}
