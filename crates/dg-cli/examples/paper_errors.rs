//! The numbers of `docs/PAPER.md`: errors of ours and of linear interpolation on a coarse mesh
//! against a fine reference mesh of the same shape, at Poisson disk samples of the coarse mesh.
//!
//! ```text
//! cargo run --release -p dg-cli --example paper_errors -- COARSE FINE COARSE_SOURCES FINE_SOURCES [N [FIT]]
//! ```
//! `*_SOURCES` are comma-separated vertex lists (the first one is also the single source of
//! `sin(10 d)`); `FIT` is the fit preset of the coarse mesh (`jet4`, the default, `jet3`,
//! `quadric` or `paper`). The reference value at a coarse sample `p` is taken at the nearest
//! point `q` of the fine mesh (exhaustive closest-point search over the fine triangles): the
//! exact distance of the fine mesh interpolated linearly in `q`'s face, and its gradient and
//! Laplacian from the blended operators of the fine mesh at `q` (always fitted with `jet4`,
//! so that every coarse fit is compared with the same reference).
//!
//! Evaluation tooling for the paper page only; it is not part of the `dg` command.

use dg_core::Vector3;
use dg_geodesic::{GeodesicSolver, GeodesicSource};
use dg_mesh::io::read_mesh;
use dg_mesh::{FaceId, SurfacePoint, TriMesh, VertexId};
use mesh_blend::{
    FaceCorners, Method, PointEvaluation, PoissonOptions, PoissonTarget, SurfaceEvaluator,
    poisson_disk_samples,
};
use rayon::prelude::*;

type Error = Box<dyn std::error::Error>;

/// Closest point of triangle `(a, b, c)` to `p`, as barycentric weights (Ericson, "Real-Time
/// Collision Detection", §5.1.5, by Voronoi regions).
fn closest_on_triangle(
    p: Vector3<f64>,
    a: Vector3<f64>,
    b: Vector3<f64>,
    c: Vector3<f64>,
) -> [f64; 3] {
    let (ab, ac, ap) = (b - a, c - a, p - a);
    let (d1, d2) = (ab.dot(&ap), ac.dot(&ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return [1.0, 0.0, 0.0];
    }
    let bp = p - b;
    let (d3, d4) = (ab.dot(&bp), ac.dot(&bp));
    if d3 >= 0.0 && d4 <= d3 {
        return [0.0, 1.0, 0.0];
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = d1 / (d1 - d3);
        return [1.0 - v, v, 0.0];
    }
    let cp = p - c;
    let (d5, d6) = (ab.dot(&cp), ac.dot(&cp));
    if d6 >= 0.0 && d5 <= d6 {
        return [0.0, 0.0, 1.0];
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = d2 / (d2 - d6);
        return [1.0 - w, 0.0, w];
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return [0.0, 1.0 - w, w];
    }
    let denom = 1.0 / (va + vb + vc);
    let (v, w) = (vb * denom, vc * denom);
    [1.0 - v - w, v, w]
}

fn nearest_point(mesh: &TriMesh<f64>, p: Vector3<f64>) -> SurfacePoint<f64> {
    let mut best = (f64::INFINITY, FaceId(0), [1.0, 0.0, 0.0]);
    for f in 0..mesh.n_faces() {
        let face = FaceId(f as u32);
        let [a, b, c] = mesh.face_positions(face);
        // Cheap rejection: the triangle's bounding sphere about a.
        let r = (b - a).norm().max((c - a).norm());
        let da = (p - a).norm() - r;
        if da > 0.0 && da * da > best.0 {
            continue;
        }
        let w = closest_on_triangle(p, a, b, c);
        let q = a * w[0] + b * w[1] + c * w[2];
        let d = (q - p).norm_squared();
        if d < best.0 {
            best = (d, face, w);
        }
    }
    SurfacePoint {
        face: best.1,
        bary: best.2,
    }
}

fn vertices(list: &str) -> Result<Vec<VertexId>, Error> {
    Ok(list
        .split(',')
        .map(|t| t.trim().parse::<u32>().map(VertexId))
        .collect::<Result<_, _>>()?)
}

fn distances(mesh: &TriMesh<f64>, sources: &[VertexId]) -> Result<Vec<f64>, Error> {
    let s: Vec<GeodesicSource<f64>> = sources.iter().map(|&v| GeodesicSource::Vertex(v)).collect();
    Ok(GeodesicSolver::new(mesh).distances(&s)?)
}

struct Setup {
    mesh: TriMesh<f64>,
    corners: FaceCorners<f64>,
    fit: mesh_fit::MeshFit<f64>,
}

impl Setup {
    fn new(mesh: TriMesh<f64>, preset: mesh_fit::FitPreset) -> Result<Self, Error> {
        let fit = mesh_fit::fit_mesh_with(&mesh, &preset.options())?;
        let corners = FaceCorners::from_patches(&mesh, fit.patches(), fit.polar())?;
        Ok(Self { mesh, corners, fit })
    }
    fn eval(
        &self,
        method: Method,
        points: &[SurfacePoint<f64>],
        fields: &[&[f64]],
    ) -> Result<Vec<Option<PointEvaluation<f64>>>, Error> {
        let e = SurfaceEvaluator::try_new(&self.mesh, &self.corners, self.fit.patches(), method)?;
        let q: Vec<Vec<dg_core::PolynomialField<f64>>> = fields
            .iter()
            .map(|f| self.fit.fit_field(f).expect("one value per vertex"))
            .collect();
        let refs: Vec<&[dg_core::PolynomialField<f64>]> = q.iter().map(Vec::as_slice).collect();
        Ok(
            e.evaluate_batch(points, &refs, dg_core::Parallelism::Rayon)?
                .into_iter()
                .map(Result::ok)
                .collect(),
        )
    }
}

fn lerp(mesh: &TriMesh<f64>, p: &SurfacePoint<f64>, v: &[f64]) -> f64 {
    let fv = mesh.face_vertices(p.face);
    (0..3).map(|k| p.bary[k] * v[fv[k].index()]).sum()
}

#[derive(Default)]
struct Stat(Vec<f64>);

impl Stat {
    fn add(&mut self, e: f64) {
        if e.is_finite() {
            self.0.push(e.abs());
        }
    }
    fn mean(&self) -> f64 {
        self.0.iter().sum::<f64>() / self.0.len().max(1) as f64
    }
    fn median(&self) -> f64 {
        let mut v = self.0.clone();
        v.sort_by(f64::total_cmp);
        v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
    }
}

fn main() -> Result<(), Error> {
    let args: Vec<String> = std::env::args().collect();
    if args.len() < 5 {
        return Err("usage: paper_errors COARSE FINE COARSE_SOURCES FINE_SOURCES [N [FIT]]".into());
    }
    let preset: mesh_fit::FitPreset = args.get(6).map_or(Ok(Default::default()), |s| s.parse())?;
    let coarse = Setup::new(read_mesh::<f64>(&args[1])?.mesh, preset)?;
    let fine = Setup::new(read_mesh::<f64>(&args[2])?.mesh, mesh_fit::FitPreset::Jet4)?;
    let (cs, fs) = (vertices(&args[3])?, vertices(&args[4])?);
    let n: usize = args.get(5).map_or(Ok(1000), |s| s.parse())?;
    let h = coarse.mesh.mean_edge_length();
    // Points closer to a kink of the distance than the coarse stencil's reach are "near".
    let reach = preset.options().stencil.rings() as f64 * h;

    let d_c = distances(&coarse.mesh, &cs)?;
    let d_f = distances(&fine.mesh, &fs)?;
    let single_c = distances(&coarse.mesh, &cs[..1])?;
    let single_f = distances(&fine.mesh, &fs[..1])?;
    let sin = |d: &[f64]| d.iter().map(|x| (10.0 * x).sin()).collect::<Vec<_>>();
    let (f_c, f_f) = (sin(&single_c), sin(&single_f));
    // Per-source fine distances, for the distance to the cut locus of the 3-source field.
    let per_source: Vec<Vec<f64>> = fs
        .iter()
        .map(|&s| distances(&fine.mesh, &[s]))
        .collect::<Result<_, _>>()?;

    let samples = poisson_disk_samples(
        &coarse.mesh,
        &PoissonOptions {
            target: PoissonTarget::Count(n),
            seed: 11,
            ..PoissonOptions::default()
        },
    )?
    .points;
    let refs: Vec<SurfacePoint<f64>> = samples
        .par_iter()
        .map(|p| nearest_point(&fine.mesh, p.position(&coarse.mesh)))
        .collect();
    let gaps: Vec<(f64, f64)> = refs
        .iter()
        .map(|q| {
            let mut d: Vec<f64> = per_source.iter().map(|v| lerp(&fine.mesh, q, v)).collect();
            d.sort_by(f64::total_cmp);
            (d[0], d[1] - d[0])
        })
        .collect();
    let reference = fine.eval(Method::Smooth, &refs, &[&d_f, &f_f])?;
    let mut projection = Stat::default();
    for (p, q) in samples.iter().zip(&refs) {
        projection.add((p.position(&coarse.mesh) - q.position(&fine.mesh)).norm());
    }
    println!(
        "fit {preset}; coarse: {} faces, mean edge h = {h:.4}; fine: {} faces; {} samples; coarse→fine projection distance mean {:.2e}, max {:.2e}",
        coarse.mesh.n_faces(),
        fine.mesh.n_faces(),
        samples.len(),
        projection.mean(),
        projection.0.iter().copied().fold(0.0, f64::max)
    );
    println!("| quantity | points | ours mean | ours median | linear mean | linear median |");
    println!("|---|---|---|---|---|---|");
    let mut rows: Vec<(&str, bool, Stat, Stat)> = vec![
        ("d (3 sources)", false, Stat::default(), Stat::default()),
        ("∇d, all points", false, Stat::default(), Stat::default()),
        (
            "∇d, away from sources and cut locus",
            true,
            Stat::default(),
            Stat::default(),
        ),
        (
            "Δd, away from sources and cut locus",
            true,
            Stat::default(),
            Stat::default(),
        ),
        (
            "Δ sin(10 d₁), away from the source",
            true,
            Stat::default(),
            Stat::default(),
        ),
    ];
    for (k, method) in [Method::Smooth, Method::Linear].into_iter().enumerate() {
        let ev = coarse.eval(method, &samples, &[&d_c, &f_c])?;
        for (i, e) in ev.iter().enumerate() {
            let (Some(e), Some(r)) = (e, &reference[i]) else {
                continue;
            };
            let (d_ref, gap) = gaps[i];
            let away = d_ref > reach && gap > reach;
            let single_ref = lerp(&fine.mesh, &refs[i], &single_f);
            let stat = |row: &mut (&str, bool, Stat, Stat), e: f64| {
                if k == 0 { row.2.add(e) } else { row.3.add(e) }
            };
            stat(
                &mut rows[0],
                e.fields[0].value - lerp(&fine.mesh, &refs[i], &d_f),
            );
            stat(
                &mut rows[1],
                (e.fields[0].gradient - r.fields[0].gradient).norm(),
            );
            if away {
                stat(
                    &mut rows[2],
                    (e.fields[0].gradient - r.fields[0].gradient).norm(),
                );
                stat(&mut rows[3], e.fields[0].laplacian - r.fields[0].laplacian);
            }
            if single_ref > reach {
                stat(&mut rows[4], e.fields[1].laplacian - r.fields[1].laplacian);
            }
        }
    }
    for (name, _, a, b) in &rows {
        println!(
            "| {name} | {} | {:.3e} | {:.3e} | {:.3e} | {:.3e} |",
            a.0.len(),
            a.mean(),
            a.median(),
            b.mean(),
            b.median()
        );
    }
    let mut scale = Stat::default();
    let mut lscale = Stat::default();
    for r in reference.iter().flatten() {
        scale.add(r.fields[0].laplacian);
        lscale.add(r.fields[1].laplacian);
    }
    println!(
        "reference magnitudes: median |Δd| = {:.3e}, median |Δ sin(10 d₁)| = {:.3e}",
        scale.median(),
        lscale.median()
    );
    Ok(())
}
