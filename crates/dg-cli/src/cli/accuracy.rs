//! The accuracy table of `dg demo`: every fit preset, blended (`smooth`) and as linear
//! interpolation of the same vertex estimates (`linear`), at random points of the built-in
//! analytic shapes, against the closed forms.
//!
//! The truth at a point comes from dg-core alone: the shape's parametrization at the point's
//! projection onto it gives a [`SurfaceJet`], whose [`JetGeometry`] has the exact curvature,
//! and the restriction of an ambient polynomial to it ([`AmbientField::restrict`]) has the
//! exact gradient and Laplace–Beltrami operator. The estimates come from mesh-fit and
//! mesh-blend through a [`nearly_smooth::Surface`] of the mesh and its [`Fitted`] view;
//! nothing here computes an operator itself.

use std::fmt::Write as _;

use anyhow::{Context, Result};
use dg_core::{
    AmbientField, Ellipsoid, JetGeometry, LocalParametrization, Polynomial3, SurfaceJet, Torus,
    Vector3,
};
use dg_mesh::TriMesh;
use dg_mesh::generators::{self, Jitter};
use mesh_blend::{PoissonOptions, PoissonTarget, poisson_disk_samples};
use mesh_fit::FitPreset;

use super::Globals;
use super::args::Method;
use super::pipeline::{self, Fitted};

/// A smooth surface with closed forms.
#[derive(Clone, Copy, Debug)]
pub enum Shape {
    /// An ellipsoid (a sphere when the semi-axes are equal), about the origin.
    Ellipsoid(Ellipsoid<f64>),
    /// A torus about the origin, axis z.
    Torus(Torus<f64>),
}

impl Shape {
    /// The surface's jet at the projection of `p`: radial in the ellipsoid's scaled
    /// coordinates (the nearest point on a sphere), the nearest point on the torus.
    pub fn jet_at(&self, p: &Vector3<f64>) -> SurfaceJet<f64> {
        match self {
            Shape::Ellipsoid(e) => {
                let q = (p - e.center).component_div(&e.axes).normalize();
                e.jet(q.z.clamp(-1.0, 1.0).acos(), q.y.atan2(q.x))
            }
            Shape::Torus(t) => {
                let st = t.parameters_of(p);
                t.jet(st.x, st.y)
            }
        }
    }
}

/// A mesh of a built-in shape.
pub struct Case {
    /// Name in the tables.
    pub name: String,
    /// What the mesh is.
    pub description: String,
    /// The mesh (vertices on the surface).
    pub mesh: TriMesh<f64>,
    /// The surface.
    pub shape: Shape,
}

/// The meshes of the table: a jittered icosphere, a jittered ellipsoid, an irregular sphere
/// (convex hull of random points) and a jittered torus; smaller with `quick`.
///
/// # Errors
/// If a generator rejects its parameters (it does not for these).
pub fn cases(quick: bool) -> Result<Vec<Case>> {
    let (level, irregular, (nu, nv)) = if quick {
        (2, 400, (40, 16))
    } else {
        (3, 2900, (80, 32))
    };
    let jitter = Jitter::new(0.3, 11);
    let axes = [1.0, 0.8, 0.6];
    let sphere = Shape::Ellipsoid(Ellipsoid::new(Vector3::zeros(), Vector3::repeat(1.0)));
    Ok(vec![
        Case {
            name: format!("sphere_jit_L{level}"),
            description: format!("unit sphere, level-{level} icosphere with jittered vertices"),
            mesh: generators::icosphere_with(level, 1.0, &jitter)?,
            shape: sphere,
        },
        Case {
            name: format!("ellipsoid_jit_L{level}"),
            description: format!(
                "ellipsoid with semi-axes {axes:?}, level-{level} icosphere scaled, jittered"
            ),
            mesh: generators::ellipsoid_with(axes, level, &jitter)?,
            shape: Shape::Ellipsoid(Ellipsoid::new(Vector3::zeros(), Vector3::from(axes))),
        },
        Case {
            name: format!("sphere_irregular_{irregular}"),
            description: format!(
                "unit sphere, convex hull of {irregular} random points (valence 3 to 10+, \
                 slivers)"
            ),
            mesh: generators::irregular_sphere(irregular, 1, 1.0)?,
            shape: sphere,
        },
        Case {
            name: format!("torus_jit_{nu}x{nv}"),
            description: format!("torus R = 1, r = 0.4, {nu}×{nv} grid with jittered vertices"),
            mesh: generators::torus_with(1.0, 0.4, nu, nv, &jitter)?,
            shape: Shape::Torus(Torus::new(Vector3::zeros(), 1.0, 0.4)),
        },
    ])
}

/// The test field: `F = x² − y z + x/2` restricted to the surface.
pub fn field() -> Polynomial3<f64> {
    Polynomial3::new(vec![(1.0, [2, 0, 0]), (-1.0, [0, 1, 1]), (0.5, [1, 0, 0])])
}

/// The quantities of the table.
pub const QUANTITIES: [&str; 4] = ["K", "H", "∇f", "Δf"];

/// Relative rms errors of one estimator on one mesh.
#[derive(Clone, Copy, Debug)]
pub struct Row {
    /// The fit.
    pub preset: FitPreset,
    /// Blended or interpolated.
    pub method: Method,
    /// `sqrt(Σ|estimate − truth|² / Σ|truth|²)` for K, H, ∇f (vectors), Δf.
    pub errors: [f64; 4],
    /// Points where the estimator failed (left out).
    pub failed: usize,
    /// Vertices that fell back to the degree-2 jet.
    pub fallbacks: usize,
}

/// Every preset, both methods, at `n_points` Poisson disk samples (seeded) of the case's mesh.
///
/// # Errors
/// If sampling, fitting or evaluating fails as a whole (single points that fail are counted).
pub fn compare(case: &Case, n_points: usize) -> Result<Vec<Row>> {
    let quiet = Globals {
        show_progress: false,
        quiet: true,
    };
    let mesh = &case.mesh;
    let points = poisson_disk_samples(
        mesh,
        &PoissonOptions {
            target: PoissonTarget::Count(n_points),
            seed: 5,
            ..PoissonOptions::default()
        },
    )?
    .points;
    let f = field();
    let values: Vec<f64> = mesh.positions().iter().map(|p| f.value(p)).collect();
    let mut rows = Vec::new();
    for preset in FitPreset::ALL {
        let surface = pipeline::built_in_surface(mesh, preset)?;
        let fitted = Fitted::from_surface(&surface).with_context(|| case.name.clone())?;
        let fallbacks = fitted.fit.summary().n_fallback;
        let fields = fitted.field(&values)?;
        for method in [Method::Smooth, Method::Linear] {
            let evaluations = fitted.evaluate(method, &points, &[&fields], quiet)?;
            let mut err = [0.0; 4];
            let mut size = [0.0; 4];
            let mut failed = 0;
            for e in &evaluations {
                let Ok(e) = e else {
                    failed += 1;
                    continue;
                };
                let g = &e.geometry;
                let Ok(truth) = JetGeometry::try_new(&case.shape.jet_at(&g.position)) else {
                    failed += 1;
                    continue;
                };
                let exact = truth.field_operators(&f.restrict(truth.jet()));
                // H changes sign with the normal: compare both against the estimate's normal.
                let orientation = truth.normal().dot(&g.normal).signum();
                let ops = &e.fields[0];
                let pairs = [
                    (
                        g.curvature.gaussian - truth.gaussian_curvature(),
                        truth.gaussian_curvature(),
                    ),
                    (
                        g.curvature.mean - orientation * truth.mean_curvature(),
                        truth.mean_curvature(),
                    ),
                    (
                        (ops.gradient - exact.gradient).norm(),
                        exact.gradient.norm(),
                    ),
                    (ops.laplacian - exact.laplacian, exact.laplacian),
                ];
                for (q, (e, t)) in pairs.into_iter().enumerate() {
                    err[q] += e * e;
                    size[q] += t * t;
                }
            }
            rows.push(Row {
                preset,
                method,
                errors: std::array::from_fn(|q| (err[q] / size[q]).sqrt()),
                failed,
                fallbacks,
            });
        }
    }
    Ok(rows)
}

fn method_name(m: Method) -> &'static str {
    match m {
        Method::Smooth => "smooth",
        Method::Linear => "linear",
    }
}

/// A ratio with two significant digits below 10 (`1.03×`, `3.2×`), whole above (`117×`).
fn times(r: f64) -> String {
    if r >= 10.0 {
        format!("{r:.0}×")
    } else if r >= 2.0 {
        format!("{r:.1}×")
    } else {
        format!("{r:.2}×")
    }
}

/// A relative error as a percentage with two significant digits (`12%`, `3.4%`, `0.0056%`).
fn percent(x: f64) -> String {
    let p = 100.0 * x;
    if !p.is_finite() || p == 0.0 {
        return format!("{p}%");
    }
    let decimals = (1 - p.abs().log10().floor() as i32).max(0) as usize;
    format!("{p:.decimals$}%")
}

/// The table of one case in Markdown: one line per preset, smooth and linear side by side.
pub fn markdown_table(rows: &[Row]) -> String {
    let mut s = String::from(
        "| fit | K smooth | K linear | H smooth | H linear | ∇f smooth | ∇f linear | Δf smooth \
         | Δf linear | fallbacks | failed |\n|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for preset in FitPreset::ALL {
        let of = |m| rows.iter().find(|r| r.preset == preset && r.method == m);
        let (Some(a), Some(b)) = (of(Method::Smooth), of(Method::Linear)) else {
            continue;
        };
        let _ = write!(s, "| {preset} |");
        for q in 0..QUANTITIES.len() {
            let (x, y) = (a.errors[q], b.errors[q]);
            // The better of the two in bold.
            let (x, y) = if x <= y {
                (format!("**{}**", percent(x)), percent(y))
            } else {
                (percent(x), format!("**{}**", percent(y)))
            };
            let _ = write!(s, " {x} | {y} |");
        }
        let _ = writeln!(s, " {} | {} |", a.fallbacks, a.failed + b.failed);
    }
    s
}

/// Sentences that read the table of one case: where jet4's blend beats interpolation, and
/// which estimator is best for each quantity when it is not jet4's blend.
pub fn findings(rows: &[Row]) -> Vec<String> {
    let get = |p: FitPreset, m: Method| rows.iter().find(|r| r.preset == p && r.method == m);
    let (Some(smooth), Some(linear)) = (
        get(FitPreset::Jet4, Method::Smooth),
        get(FitPreset::Jet4, Method::Linear),
    ) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    let mut wins = Vec::new();
    let mut losses = Vec::new();
    for (q, name) in QUANTITIES.iter().enumerate() {
        let ratio = linear.errors[q] / smooth.errors[q];
        if ratio >= 1.0 {
            wins.push(format!("{name} {}", times(ratio)));
        } else {
            losses.push(format!("{name} ({} worse)", times(1.0 / ratio)));
        }
    }
    if !wins.is_empty() {
        out.push(format!(
            "jet4 blended beats linear interpolation of its own vertex estimates on {}.",
            wins.join(", ")
        ));
    }
    if !losses.is_empty() {
        out.push(format!(
            "jet4 blended loses to linear interpolation on {}.",
            losses.join(", ")
        ));
    }
    for preset in FitPreset::ALL.into_iter().skip(1) {
        let (Some(a), Some(b)) = (get(preset, Method::Smooth), get(preset, Method::Linear)) else {
            continue;
        };
        let losses: Vec<String> = QUANTITIES
            .iter()
            .enumerate()
            .filter(|&(q, _)| a.errors[q] > b.errors[q])
            .map(|(q, name)| format!("{name} ({} worse)", times(a.errors[q] / b.errors[q])))
            .collect();
        if !losses.is_empty() {
            out.push(format!(
                "{preset} blended loses to the interpolation of its own vertex estimates on {}.",
                losses.join(", ")
            ));
        }
    }
    for (q, name) in QUANTITIES.iter().enumerate() {
        let best = rows
            .iter()
            .filter(|r| r.errors[q].is_finite())
            .min_by(|a, b| a.errors[q].total_cmp(&b.errors[q]));
        if let Some(best) = best
            && !(best.preset == FitPreset::Jet4 && best.method == Method::Smooth)
        {
            out.push(format!(
                "Best {name}: {} {} ({}), against {} for jet4 blended.",
                best.preset,
                method_name(best.method),
                percent(best.errors[q]),
                percent(smooth.errors[q])
            ));
        }
    }
    out
}

/// The whole accuracy section of the report, for `cases` and their rows.
pub fn report_section(cases: &[Case], rows: &[Vec<Row>], n_points: usize) -> String {
    let mut s = String::new();
    let f = "x² − y z + x/2";
    let _ = writeln!(
        s,
        "## Accuracy of every fit, blended and interpolated\n\n\
         Relative rms errors `sqrt(Σ|estimate − exact|² / Σ|exact|²)` at about {n_points} \
         Poisson disk samples of each mesh (the same points for every estimator), against the \
         closed forms of the smooth surface at the point's projection onto it: K and H of the \
         surface (H measured along the estimate's normal), and the Riemannian gradient ∇f and \
         the Laplace–Beltrami Δf of the field f = {f} restricted to the surface, fitted from \
         its vertex values. **smooth**: the blended vertex patches (the paper's method); \
         **linear**: the same fit's vertex estimates interpolated linearly over each triangle \
         (the paper's baseline). The better of each pair is in bold. fallbacks: vertices \
         fitted with the degree-2 jet instead (small or too curved stencils); failed: points \
         left out.\n"
    );
    for (case, rows) in cases.iter().zip(rows) {
        let _ = writeln!(
            s,
            "### {} ({} vertices, {} faces)\n\n{}.\n",
            case.name,
            case.mesh.n_vertices(),
            case.mesh.n_faces(),
            case.description
        );
        s.push_str(&markdown_table(rows));
        s.push('\n');
        for line in findings(rows) {
            let _ = writeln!(s, "- {line}");
        }
        s.push('\n');
    }
    s
}

/// A plain-text summary for standard output: per case, jet4 smooth / linear and the best
/// quadric, for each quantity.
pub fn summary(cases: &[Case], rows: &[Vec<Row>]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{:<24} {:<4} {:>9} {:>9} {:>9} {:>9}   (relative rms at random points)",
        "mesh", "", "jet4", "jet4 lin", "quadric", "paper"
    );
    for (case, rows) in cases.iter().zip(rows) {
        let get = |p: FitPreset, m: Method| {
            rows.iter()
                .find(|r| r.preset == p && r.method == m)
                .map(|r| r.errors)
        };
        let columns = [
            get(FitPreset::Jet4, Method::Smooth),
            get(FitPreset::Jet4, Method::Linear),
            get(FitPreset::Quadric, Method::Smooth),
            get(FitPreset::Paper, Method::Smooth),
        ];
        for (q, name) in QUANTITIES.iter().enumerate() {
            let label = if q == 0 { case.name.as_str() } else { "" };
            let _ = write!(s, "{label:<24} {name:<4}");
            for c in &columns {
                let _ = write!(s, " {:>9}", c.map_or("-".into(), |e| percent(e[q])));
            }
            s.push('\n');
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentages_keep_two_significant_digits() {
        assert_eq!(percent(0.123), "12%");
        assert_eq!(percent(0.0345), "3.5%");
        assert_eq!(percent(0.0045), "0.45%");
        assert_eq!(percent(0.000_031_4), "0.0031%");
        assert_eq!(percent(0.0), "0%");
        assert_eq!(percent(f64::NAN), "NaN%");
    }
}
