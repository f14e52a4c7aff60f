//! What `dg render` and `dg demo` draw: a tessellation of the surface with per-vertex values,
//! normals and glyphs, built from the evaluators of mesh-blend for the renderer of dg-render.

use anyhow::{Context, Result, bail};
use dg_core::{FieldOperators, Vector3};
use dg_render::{Glyph, Normals, Scene, Values, scale_arrows};
use mesh_blend::{
    PointEvaluation, PoissonOptions, PoissonTarget, poisson_disk_samples, reconstruct_mesh,
};

use super::Globals;
use super::args::{GlyphKind, Method};
use super::pipeline::Fitted;
use super::progress::Progress;

/// A scalar to colour the surface with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scalar {
    /// Gaussian curvature.
    Gaussian,
    /// Mean curvature.
    Mean,
    /// The field's value.
    Value,
    /// The field's Laplacian.
    Laplacian,
    /// The smaller Hessian eigenvalue of the field.
    HessMin,
    /// The larger Hessian eigenvalue of the field.
    HessMax,
}

impl Scalar {
    /// Whether the scalar needs a field.
    pub fn needs_field(self) -> bool {
        !matches!(self, Scalar::Gaussian | Scalar::Mean)
    }

    fn of(self, e: &PointEvaluation<f64>) -> f64 {
        let f = |g: fn(&FieldOperators<f64>) -> f64| e.fields.first().map_or(f64::NAN, g);
        match self {
            Scalar::Gaussian => e.geometry.curvature.gaussian,
            Scalar::Mean => e.geometry.curvature.mean,
            Scalar::Value => f(|o| o.value),
            Scalar::Laplacian => f(|o| o.laplacian),
            Scalar::HessMin => f(|o| o.hessian_eigen.min),
            Scalar::HessMax => f(|o| o.hessian_eigen.max),
        }
    }
}

/// What to draw.
#[derive(Clone, Copy, Debug)]
pub struct DrawSpec<'a> {
    /// Evaluation method.
    pub method: Method,
    /// The colour-mapped scalar, if any.
    pub scalar: Option<Scalar>,
    /// Vertex values of the field.
    pub field: Option<&'a [f64]>,
    /// Subdivisions of each face.
    pub subdivisions: usize,
    /// Glyphs.
    pub glyphs: Option<GlyphKind>,
    /// Number of glyphs.
    pub glyph_count: usize,
}

/// A tessellated surface with values and glyphs, ready for the renderer.
#[derive(Clone, Debug, Default)]
pub struct Drawing {
    /// Vertex positions.
    pub positions: Vec<[f64; 3]>,
    /// Triangles.
    pub triangles: Vec<[u32; 3]>,
    /// One value per vertex (NaN where the evaluation failed).
    pub values: Option<Vec<f64>>,
    /// One normal per vertex for smooth shading (NaN where the evaluation failed); `None`
    /// shades every triangle flat.
    pub normals: Option<Vec<[f64; 3]>>,
    /// Glyphs.
    pub glyphs: Vec<Glyph>,
    /// Values that could not be evaluated.
    pub failed: usize,
}

impl Drawing {
    /// The renderer's view of this drawing (borrowed, nothing copied).
    pub fn scene(&self) -> Scene<'_> {
        let scene = Scene::new(&self.positions, &self.triangles).with_glyphs(&self.glyphs);
        let scene = match &self.values {
            Some(v) => scene.with_values(Values::PerVertex(v)),
            None => scene,
        };
        match &self.normals {
            Some(n) => scene.with_normals(Normals::PerVertex(n)),
            None => scene,
        }
    }
}

/// The default number of subdivisions: about 150 000 triangles in all, at most 12 a side
/// (the paper's reconstruction uses ~150 triangles per face).
pub fn auto_subdivisions(n_faces: usize) -> usize {
    ((150_000.0 / n_faces.max(1) as f64).sqrt().floor() as usize).clamp(1, 12)
}

fn arr(v: &Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}

/// Builds the drawing: the RS tessellation of every face with `spec.subdivisions` placed by
/// the evaluator of `spec.method` (blended surface, or the flat faces for the baseline), the
/// scalar at its vertices, and glyphs at Poisson disk samples of the mesh. The blended
/// surface is shaded with its own normals, so it looks as smooth as it is; the baseline keeps
/// the flat faces of the input mesh.
///
/// # Errors
/// A field operator or gradient glyphs without a field; evaluation failures of the
/// tessellation.
pub fn draw(fitted: &Fitted, spec: &DrawSpec, globals: Globals) -> Result<Drawing> {
    let needs_field =
        spec.scalar.is_some_and(Scalar::needs_field) || spec.glyphs == Some(GlyphKind::Gradient);
    if needs_field && spec.field.is_none() {
        bail!("this picture needs a field: give --values FILE or a geodesic source");
    }
    if let (Method::Linear, Some(Scalar::Value), None, Some(values)) =
        (spec.method, spec.scalar, spec.glyphs, spec.field)
    {
        // The baseline's value is the linear interpolant of the vertex values: the input mesh
        // drawn as it is shows exactly that (and needs no triangle frames, so it also works on
        // meshes with degenerate faces).
        return Ok(Drawing {
            positions: fitted.mesh.positions().iter().map(arr).collect(),
            triangles: fitted.mesh.faces().to_vec(),
            failed: values.iter().filter(|v| !v.is_finite()).count(),
            values: Some(values.to_vec()),
            normals: None,
            glyphs: Vec::new(),
        });
    }
    let eval = fitted.evaluator(spec.method)?;
    let field = spec.field.map(|v| fitted.field(v)).transpose()?;
    let fields: Vec<&[dg_core::PolynomialField<f64>]> = field.iter().map(Vec::as_slice).collect();
    let rec = Progress::spin(globals, "tessellating", || {
        reconstruct_mesh(&eval, spec.subdivisions)
    })
    .context("cannot tessellate the surface")?;
    let mut drawing = Drawing {
        positions: rec.mesh.positions().iter().map(arr).collect(),
        triangles: rec.mesh.faces().to_vec(),
        ..Drawing::default()
    };
    let smooth = spec.method == Method::Smooth;
    if spec.scalar.is_some() || smooth {
        let wanted: &[&[dg_core::PolynomialField<f64>]] = match spec.scalar {
            Some(_) => &fields,
            None => &[],
        };
        let evaluations = Progress::spin(globals, "evaluating", || {
            eval.evaluate_batch(&rec.samples, wanted, dg_core::Parallelism::Rayon)
        })?;
        if let Some(scalar) = spec.scalar {
            let values: Vec<f64> = evaluations
                .iter()
                .map(|e| e.as_ref().map_or(f64::NAN, |e| scalar.of(e)))
                .collect();
            drawing.failed = values.iter().filter(|v| !v.is_finite()).count();
            drawing.values = Some(values);
        }
        if smooth {
            let normals = evaluations
                .iter()
                .map(|e| {
                    e.as_ref()
                        .map_or([f64::NAN; 3], |e| arr(&e.geometry.normal))
                })
                .collect();
            drawing.normals = Some(normals);
        }
    }
    if let Some(kind) = spec.glyphs {
        let options = PoissonOptions {
            target: PoissonTarget::Count(spec.glyph_count),
            seed: 1,
            ..PoissonOptions::default()
        };
        let samples =
            poisson_disk_samples(fitted.mesh, &options).context("cannot place the glyphs")?;
        let gf: Vec<&[dg_core::PolynomialField<f64>]> = match kind {
            GlyphKind::Metric => Vec::new(),
            GlyphKind::Gradient => fields.clone(),
        };
        let evaluations = eval.evaluate_batch(&samples.points, &gf, dg_core::Parallelism::Rayon)?;
        let ok: Vec<&PointEvaluation<f64>> = evaluations.iter().flatten().collect();
        let length = 0.45 * samples.radius;
        drawing.glyphs = match kind {
            GlyphKind::Metric => ok
                .iter()
                .map(|e| {
                    let [a, b] = e.geometry.metric.axes;
                    let axes = [arr(&(a * length)), arr(&(b * length))];
                    Glyph::cross(arr(&e.geometry.position), axes)
                })
                .collect(),
            GlyphKind::Gradient => {
                let mut arrows: Vec<Glyph> = ok
                    .iter()
                    .map(|e| Glyph::arrow(arr(&e.geometry.position), arr(&e.fields[0].gradient)))
                    .collect();
                // The longest arrow is 1.35 sample radii.
                scale_arrows(&mut arrows, 3.0 * length);
                arrows
            }
        };
    }
    Ok(drawing)
}
