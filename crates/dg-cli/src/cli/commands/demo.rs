//! `dg demo [-o DIR]`: the paper's pipeline on a built-in shape with closed-form truth.
//!
//! The shape is the sphere of radius `R = 1/2` (a unit bounding box, the paper's scale for
//! `sin(10 d)`): a coarse mesh (a jittered icosphere, 320 faces) and a fine reference mesh (the
//! level-5 icosphere, 20 480 faces). On the sphere every quantity has a closed form —
//! `K = 1/R²`, `H = 1/R`, the geodesic distance is the great-circle distance, its gradient is
//! the unit tangent pointing away from the nearest source, its Hessian eigenvalues are
//! `{0, c}` with `c = cot(d/R)/R`, and `Δ sin(ω d) = −ω² sin(ω d) + ω cos(ω d) c` — so the
//! report compares ours and the linear baseline against the truth, not against another
//! estimate.
//!
//! Pictures: three panels each — ours (blended, on the RS reconstruction), the linear
//! baseline (vertex estimates interpolated, on the coarse faces), and the fine reference
//! (exact polyhedral distance and vertex estimates on the fine mesh).

use std::fmt::Write as _;
use std::path::Path;

use anyhow::{Context, Result};
use dg_core::{Sphere, Vector3};
use dg_geodesic::{GeodesicSolver, GeodesicSource};
use dg_mesh::generators::{self, Jitter};
use dg_mesh::io::{WriteOptions, write_mesh};
use dg_mesh::{TriMesh, VertexId};
use dg_render::{ColourMapChoice, Projection, RenderOptions, UpAxis, View};
use mesh_blend::{PointEvaluation, PoissonOptions, PoissonTarget, poisson_disk_samples};
use mesh_fit::FitPreset;

use crate::cli::Globals;
use crate::cli::accuracy;
use crate::cli::args::{DemoArgs, GlyphKind, Method};
use crate::cli::picture::{self, DrawSpec, Drawing, Scalar};
use crate::cli::pipeline::{self, Fitted};
use crate::cli::progress::Progress;

/// Sizes of one run of the demo.
struct Sizes {
    coarse_level: u32,
    fine_level: u32,
    subdivisions: usize,
    width: u32,
    height: u32,
    samples: usize,
    glyphs: usize,
}

impl Sizes {
    fn new(quick: bool) -> Self {
        if quick {
            Self {
                coarse_level: 2,
                fine_level: 3,
                subdivisions: 3,
                width: 240,
                height: 200,
                samples: 300,
                glyphs: 40,
            }
        } else {
            Self {
                coarse_level: 2,
                fine_level: 5,
                subdivisions: 12,
                width: 520,
                height: 440,
                samples: 4000,
                glyphs: 160,
            }
        }
    }
}

/// Points on the unit sphere the three sources are closest to.
const SOURCE_DIRECTIONS: [[f64; 3]; 3] = [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, -1.0, 0.0]];
/// The radius of the sphere.
const RADIUS: f64 = 0.5;
/// The frequency of the field `sin(ω d)`.
const OMEGA: f64 = 10.0;
/// Points closer than `rings` coarse mean edge lengths (geodesically) to a source are left
/// out of the field statistics, and points whose two nearest sources differ in distance by
/// less than that (near the cut locus, where the distance is not differentiable) out of the
/// derivative statistics: a fit on the k-ring reaches about k edges, so closer to a kink no
/// smooth fit can represent the field.
fn exclusion_edges(preset: FitPreset) -> f64 {
    preset.options().stencil.rings() as f64
}

fn nearest_vertex(mesh: &TriMesh<f64>, p: Vector3<f64>) -> VertexId {
    let mut best = (f64::INFINITY, 0);
    for (i, q) in mesh.positions().iter().enumerate() {
        let d = (q - p).norm_squared();
        if d < best.0 {
            best = (d, i);
        }
    }
    VertexId(best.1 as u32)
}

/// Closed-form truth on the unit sphere at the radial projection of `p`.
struct Truth {
    d: f64,
    gap: f64,
    gradient: Vector3<f64>,
    hess_min: f64,
    hess_max: f64,
    laplacian_sin: f64,
}

fn truth(p: &Vector3<f64>, sources: &[Vector3<f64>]) -> Truth {
    let sphere = Sphere::new(Vector3::zeros(), RADIUS);
    let mut d: Vec<(f64, usize)> = sources
        .iter()
        .enumerate()
        .map(|(i, s)| (sphere.great_circle_distance(p, s), i))
        .collect();
    d.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (dist, i) = d[0];
    let gap = d.get(1).map_or(f64::INFINITY, |x| x.0 - dist);
    let x = p.normalize();
    let s = sources[i].normalize();
    // ∇d = −(s − (s·x) x) / sin(d/R): unit, tangent, pointing away from the source.
    let angle = dist / RADIUS;
    let tangential = s - x * s.dot(&x);
    let gradient = -tangential / angle.sin();
    let cot = angle.cos() / angle.sin() / RADIUS;
    Truth {
        d: dist,
        gap,
        gradient,
        hess_min: cot.min(0.0),
        hess_max: cot.max(0.0),
        laplacian_sin: -OMEGA * OMEGA * (OMEGA * dist).sin() + OMEGA * (OMEGA * dist).cos() * cot,
    }
}

/// Mean absolute and root-mean-square error.
#[derive(Clone, Copy, Default)]
struct Stat {
    n: usize,
    sum: f64,
    sum_sq: f64,
}

impl Stat {
    fn add(&mut self, e: f64) {
        if e.is_finite() {
            self.n += 1;
            self.sum += e.abs();
            self.sum_sq += e * e;
        }
    }
    fn mean(&self) -> f64 {
        self.sum / self.n.max(1) as f64
    }
    fn rms(&self) -> f64 {
        (self.sum_sq / self.n.max(1) as f64).sqrt()
    }
}

/// Errors of one method at the sample points, against the closed forms.
#[derive(Default)]
struct Errors {
    k: Stat,
    h: Stat,
    d: Stat,
    gradient: Stat,
    hess_min: Stat,
    hess_max: Stat,
    laplacian: Stat,
}

fn errors(
    evaluations: &[Result<PointEvaluation<f64>, mesh_blend::BlendError>],
    points_on_mesh: &[Vector3<f64>],
    sources: &[Vector3<f64>],
    exclusion: f64,
) -> (Errors, usize) {
    let mut e = Errors::default();
    let mut failed = 0;
    for (ev, p) in evaluations.iter().zip(points_on_mesh) {
        let Ok(ev) = ev else {
            failed += 1;
            continue;
        };
        let t = truth(p, sources);
        e.k.add(ev.geometry.curvature.gaussian - 1.0 / (RADIUS * RADIUS));
        e.h.add(ev.geometry.curvature.mean - 1.0 / RADIUS);
        if t.d < exclusion {
            continue;
        }
        let (d, f) = (&ev.fields[0], &ev.fields[1]);
        e.d.add(d.value - t.d);
        if t.gap < exclusion || t.d > std::f64::consts::PI * RADIUS - exclusion {
            continue;
        }
        e.gradient.add((d.gradient - t.gradient).norm());
        e.hess_min.add(d.hessian_eigen.min - t.hess_min);
        e.hess_max.add(d.hessian_eigen.max - t.hess_max);
        e.laplacian.add(f.laplacian - t.laplacian_sin);
    }
    (e, failed)
}

fn render_options(
    sizes: &Sizes,
    title: &str,
    range: Option<(f64, f64)>,
    isolines: usize,
) -> RenderOptions {
    RenderOptions::default()
        .with_size(sizes.width, sizes.height)
        .with_view(View::new(35.0, 25.0, UpAxis::Z))
        .with_projection(Projection::default())
        .with_colour_map(ColourMapChoice::Auto)
        .with_range(range)
        .with_isolines(isolines)
        .with_title(title)
}

/// A common colour range for the panels: the 1st to 99th percentile of their finite values.
fn common_range(drawings: &[&Drawing]) -> Option<(f64, f64)> {
    let mut v: Vec<f64> = drawings
        .iter()
        .filter_map(|d| d.values.as_ref())
        .flatten()
        .copied()
        .filter(|x| x.is_finite())
        .collect();
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    let at = |q: f64| v[((v.len() - 1) as f64 * q).round() as usize];
    let (lo, hi) = (at(0.01), at(0.99));
    if lo < hi {
        Some((lo, hi))
    } else {
        let pad = if lo == 0.0 { 1.0 } else { 0.05 * lo.abs() };
        Some((lo - pad, hi + pad))
    }
}

fn panel(drawing: &Drawing, options: &RenderOptions) -> Result<dg_render::Image> {
    let scene = drawing.scene();
    Ok(dg_render::render(&scene, options)?.image)
}

fn write_ply(path: &Path, drawing: &Drawing, name: &str) -> Result<()> {
    let positions = drawing
        .positions
        .iter()
        .map(|p| Vector3::new(p[0], p[1], p[2]))
        .collect();
    let mesh = TriMesh::try_new(positions, drawing.triangles.clone())
        .context("the tessellation is not a valid mesh")?;
    let mut options = WriteOptions::new();
    if let Some(v) = &drawing.values {
        options = options.scalar_f64(name, v);
    }
    write_mesh(path, &mesh, &options)?;
    Ok(())
}

/// One figure: three drawings side by side with a common colour range, and PLY files of ours
/// and of the baseline.
struct Figure<'a> {
    name: &'a str,
    title: &'a str,
    ours: Drawing,
    linear: Drawing,
    fine: Drawing,
    isolines: usize,
}

fn write_figure(dir: &Path, sizes: &Sizes, fig: &Figure) -> Result<()> {
    let range = common_range(&[&fig.ours, &fig.linear, &fig.fine]);
    let options = render_options(sizes, fig.title, range, fig.isolines);
    let panels = vec![
        ("ours (smooth)".to_string(), panel(&fig.ours, &options)?),
        (
            "linear interpolation".to_string(),
            panel(&fig.linear, &options)?,
        ),
        ("fine reference".to_string(), panel(&fig.fine, &options)?),
    ];
    let image = dg_render::side_by_side(&panels)?;
    let png = dir.join(format!("{}.png", fig.name));
    image.write_png(&png)?;
    write_ply(&dir.join(format!("{}.ply", fig.name)), &fig.ours, fig.name)?;
    write_ply(
        &dir.join(format!("{}_linear.ply", fig.name)),
        &fig.linear,
        fig.name,
    )?;
    Ok(())
}

/// Name, title, scalar, whether the field is `sin(ω d)`, glyphs, isolines.
type FigureSpec = (
    &'static str,
    &'static str,
    Option<Scalar>,
    bool,
    Option<GlyphKind>,
    usize,
);

/// Runs `dg demo`.
pub fn run(args: &DemoArgs, globals: Globals) -> Result<()> {
    let start = std::time::Instant::now();
    let sizes = Sizes::new(args.quick);
    let dir = &args.out;
    std::fs::create_dir_all(dir).with_context(|| format!("{}: cannot create", dir.display()))?;
    let coarse =
        generators::icosphere_with::<f64>(sizes.coarse_level, RADIUS, &Jitter::new(0.3, 7))?;
    let fine = generators::icosphere::<f64>(sizes.fine_level, RADIUS)?;

    // Sources: coarse vertices nearest to three directions, and the fine vertices nearest to
    // those; the truth uses the coarse source positions (they lie on the sphere).
    let coarse_sources: Vec<VertexId> = SOURCE_DIRECTIONS
        .iter()
        .map(|d| nearest_vertex(&coarse, Vector3::from(*d) * RADIUS))
        .collect();
    let source_points: Vec<Vector3<f64>> =
        coarse_sources.iter().map(|&v| coarse.position(v)).collect();
    let fine_sources: Vec<VertexId> = source_points
        .iter()
        .map(|p| nearest_vertex(&fine, *p))
        .collect();
    let distance = |mesh: &TriMesh<f64>, sources: &[VertexId]| -> Result<Vec<f64>> {
        let s: Vec<GeodesicSource<f64>> =
            sources.iter().map(|&v| GeodesicSource::Vertex(v)).collect();
        Ok(GeodesicSolver::new(mesh).distances(&s)?)
    };
    let d_coarse = distance(&coarse, &coarse_sources)?;
    let d_fine = distance(&fine, &fine_sources)?;
    let sin = |d: &[f64]| d.iter().map(|x| (OMEGA * x).sin()).collect::<Vec<f64>>();
    let (f_coarse, f_fine) = (sin(&d_coarse), sin(&d_fine));

    let quiet = Globals {
        show_progress: false,
        quiet: true,
    };
    let (coarse_surface, fine_surface) = (
        pipeline::built_in_surface(&coarse, args.fit.preset)?,
        pipeline::built_in_surface(&fine, args.fit.preset)?,
    );
    let cf = Fitted::from_surface(&coarse_surface)?;
    let ff = Fitted::from_surface(&fine_surface)?;
    let k = sizes.subdivisions;
    let draw = |fitted: &Fitted, method, scalar, field: Option<&[f64]>, k, glyphs| {
        picture::draw(
            fitted,
            &DrawSpec {
                method,
                scalar,
                field,
                subdivisions: k,
                glyphs,
                glyph_count: sizes.glyphs,
            },
            quiet,
        )
    };
    let triple = |scalar: Option<Scalar>,
                  coarse_field: Option<&[f64]>,
                  fine_field: Option<&[f64]>,
                  glyphs: Option<GlyphKind>|
     -> Result<(Drawing, Drawing, Drawing)> {
        Ok((
            draw(&cf, Method::Smooth, scalar, coarse_field, k, glyphs)?,
            draw(&cf, Method::Linear, scalar, coarse_field, k, glyphs)?,
            draw(&ff, Method::Linear, scalar, fine_field, 1, glyphs)?,
        ))
    };
    let figures: [FigureSpec; 7] = [
        ("surface", "", None, false, Some(GlyphKind::Metric), 0),
        ("K", "K", Some(Scalar::Gaussian), false, None, 0),
        ("H", "H", Some(Scalar::Mean), false, None, 0),
        (
            "distance",
            "d",
            Some(Scalar::Value),
            false,
            Some(GlyphKind::Gradient),
            12,
        ),
        (
            "hess_min",
            "hess min of d",
            Some(Scalar::HessMin),
            false,
            None,
            0,
        ),
        (
            "hess_max",
            "hess max of d",
            Some(Scalar::HessMax),
            false,
            None,
            0,
        ),
        (
            "laplacian",
            "lap sin(10d)",
            Some(Scalar::Laplacian),
            true,
            None,
            0,
        ),
    ];
    Progress::spin(globals, "drawing the figures", || -> Result<()> {
        for (name, title, scalar, use_sin, glyphs, isolines) in figures {
            let (cfield, ffield) = if use_sin {
                (&f_coarse, &f_fine)
            } else {
                (&d_coarse, &d_fine)
            };
            let (ours, linear, fine_d) = triple(scalar, Some(cfield), Some(ffield), glyphs)
                .with_context(|| format!("figure {name}"))?;
            write_figure(
                dir,
                &sizes,
                &Figure {
                    name,
                    title,
                    ours,
                    linear,
                    fine: fine_d,
                    isolines,
                },
            )
            .with_context(|| format!("figure {name}"))?;
        }
        Ok(())
    })?;

    // Errors at Poisson disk samples of the coarse mesh.
    let samples = poisson_disk_samples(
        &coarse,
        &PoissonOptions {
            target: PoissonTarget::Count(sizes.samples),
            seed: 3,
            ..PoissonOptions::default()
        },
    )?
    .points;
    let on_mesh: Vec<Vector3<f64>> = samples.iter().map(|p| p.position(&coarse)).collect();
    let (dq, fq) = (cf.field(&d_coarse)?, cf.field(&f_coarse)?);
    let preset = args.fit.preset;
    let exclusion = exclusion_edges(preset) * coarse.mean_edge_length();
    let mut rows = Vec::new();
    for method in [Method::Smooth, Method::Linear] {
        let ev = cf.evaluator(method)?.evaluate_batch(
            &samples,
            &[&dq, &fq],
            dg_core::Parallelism::Rayon,
        )?;
        rows.push(errors(&ev, &on_mesh, &source_points, exclusion));
    }
    // Every fit on every built-in shape, blended and interpolated.
    let cases = accuracy::cases(args.quick)?;
    let n_points = if args.quick { 300 } else { 4000 };
    let accuracy_rows = Progress::spin(globals, "comparing the fits", || {
        cases
            .iter()
            .map(|c| accuracy::compare(c, n_points))
            .collect::<Result<Vec<_>>>()
    })?;
    let elapsed = start.elapsed().as_secs_f64();
    let mut report = report_text(
        &Setting {
            coarse: &coarse,
            fine: &fine,
            preset,
            n_samples: samples.len(),
            k,
            exclusion,
        },
        &rows,
    );
    report.push_str(&accuracy::report_section(&cases, &accuracy_rows, n_points));
    let _ = writeln!(report, "Run time: {elapsed:.1} s.");
    let path = dir.join("report.md");
    std::fs::write(&path, &report).with_context(|| format!("{}: cannot write", path.display()))?;
    print!("{}", accuracy::summary(&cases, &accuracy_rows));
    println!("\ngeodesic distance on the sphere, fit {preset}:");
    print!("{}", summary_table(&rows));
    println!(
        "pictures, meshes and report.md in {} ({elapsed:.1} s)",
        dir.display()
    );
    Ok(())
}

fn lines(rows: &[(Errors, usize)]) -> Vec<(&'static str, Stat, Stat)> {
    let (a, b) = (&rows[0].0, &rows[1].0);
    vec![
        ("K", a.k, b.k),
        ("H", a.h, b.h),
        ("distance d", a.d, b.d),
        ("gradient of d (|error vector|)", a.gradient, b.gradient),
        ("Hessian min eigenvalue of d", a.hess_min, b.hess_min),
        ("Hessian max eigenvalue of d", a.hess_max, b.hess_max),
        ("Laplacian of sin(10 d)", a.laplacian, b.laplacian),
    ]
}

fn summary_table(rows: &[(Errors, usize)]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{:<32} {:>12} {:>12} {:>7}",
        "mean |error| vs closed form", "ours", "linear", "ratio"
    );
    for (name, a, b) in lines(rows) {
        let _ = writeln!(
            s,
            "{:<32} {:>12.3e} {:>12.3e} {:>7.2}",
            name,
            a.mean(),
            b.mean(),
            b.mean() / a.mean()
        );
    }
    s
}

/// What the sphere section of the report describes.
struct Setting<'a> {
    coarse: &'a TriMesh<f64>,
    fine: &'a TriMesh<f64>,
    preset: FitPreset,
    n_samples: usize,
    k: usize,
    exclusion: f64,
}

fn report_text(setting: &Setting, rows: &[(Errors, usize)]) -> String {
    let Setting {
        coarse,
        fine,
        preset,
        n_samples,
        k,
        exclusion,
    } = *setting;
    let rings = exclusion_edges(preset);
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# dg demo: nearly smooth operators on a sphere of radius {RADIUS}\n"
    );
    let _ = writeln!(
        s,
        "Coarse mesh: jittered icosphere, {} vertices, {} faces (mean edge {:.3}). Fine reference: \
         icosphere, {} vertices, {} faces. Ours is drawn on the RS reconstruction ({k}×{k} per \
         face); the baseline interpolates the vertex estimates linearly. Fit: `{preset}` \
         (`dg demo --fit NAME` chooses another; the accuracy section below compares them \
         all).\n",
        coarse.n_vertices(),
        coarse.n_faces(),
        coarse.mean_edge_length(),
        fine.n_vertices(),
        fine.n_faces(),
    );
    let _ = writeln!(
        s,
        "Field: `d` = exact polyhedral geodesic distance (dg-geodesic) on the coarse mesh from \
         three vertices (nearest to +z, +x, −y), fitted and blended; the fine panels use the \
         fine vertices nearest to the same points.\n"
    );
    let _ = writeln!(
        s,
        "Errors at {n_samples} Poisson disk samples of the coarse mesh against the closed forms \
         on the sphere (R = {RADIUS}) at the radial projection of each sample: K = 1/R², \
         H = 1/R, d = great-circle distance, ∇d = unit tangent away from the nearest source, \
         Hessian eigenvalues {{0, c}} with c = cot(d/R)/R, Δ sin(10d) = −100 sin(10d) + \
         10 cos(10d) c. Points within {exclusion:.3} ({rings} mean edge lengths, the reach of \
         the fit's stencil) of a source are left out of the field rows; points where the two nearest \
         sources differ by less than {exclusion:.3} (near the cut locus, where d is not \
         differentiable) are left out of the derivative rows. Evaluations that failed: ours {}, \
         linear {}.\n",
        rows[0].1, rows[1].1
    );
    let _ = writeln!(
        s,
        "| quantity | ours mean | ours rms | linear mean | linear rms | points |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|");
    for (name, a, b) in lines(rows) {
        let _ = writeln!(
            s,
            "| {name} | {:.3e} | {:.3e} | {:.3e} | {:.3e} | {} |",
            a.mean(),
            a.rms(),
            b.mean(),
            b.rms(),
            a.n
        );
    }
    let _ = writeln!(
        s,
        "\nNote: the distance d itself is the exact polyhedral distance of the coarse mesh, which \
         differs from the great-circle distance by O(h²); both methods share that error.\n"
    );
    let _ = writeln!(
        s,
        "Files: `surface.png` (metric crosses), `K.png`, `H.png`, `distance.png` \
        (isolines and gradient arrows), `hess_min.png`, `hess_max.png`, `laplacian.png`; for each, \
        `NAME.ply` (ours, on the reconstruction) and `NAME_linear.ply` (baseline).\n"
    );
    s
}
