//! The paper's pipeline as the commands use it: vertex fits (mesh-fit), the corner table and
//! the evaluators of both methods (mesh-blend), and the tables of `dg curvature` / `dg field`.
//! Every number comes from those crates; this module only arranges them into columns.

use std::path::Path;

use anyhow::{Context, Result};
use dg_cli::input::Sample;
use dg_core::{FieldOperators, PolynomialField};
use dg_mesh::{FaceId, SurfacePoint, TriMesh, VertexId};
use mesh_blend::{
    BlendError, FaceCorners, Method as BlendMethod, PointEvaluation, SurfaceEvaluator,
};
use mesh_fit::{FitError, FitPreset, MeshFit, fit_mesh_with};

use super::Globals;
use super::args::Method;
use super::progress::Progress;

/// The columns of `dg curvature`.
pub const CURVATURE_COLUMNS: [&str; 19] = [
    "x", "y", "z", "nx", "ny", "nz", "K", "H", "k1", "k2", "d1x", "d1y", "d1z", "d2x", "d2y",
    "d2z", "g11", "g12", "g22",
];

/// The columns of `dg field`.
pub const FIELD_COLUMNS: [&str; 10] = [
    "x",
    "y",
    "z",
    "f",
    "gx",
    "gy",
    "gz",
    "hess_min",
    "hess_max",
    "laplacian",
];

impl From<Method> for BlendMethod {
    fn from(m: Method) -> Self {
        match m {
            Method::Smooth => BlendMethod::Smooth,
            Method::Linear => BlendMethod::Linear,
        }
    }
}

/// A mesh with its vertex fits and the corner table of the blending step.
pub struct Fitted<'m> {
    /// The mesh.
    pub mesh: &'m TriMesh<f64>,
    /// The vertex patches.
    pub fit: MeshFit<f64>,
    /// Polar coordinates of every face's corners, from the fit's domains.
    pub corners: FaceCorners<f64>,
}

impl<'m> Fitted<'m> {
    /// Fits every vertex of `mesh` with `preset` and builds the corner table.
    ///
    /// # Errors
    /// If the corner table cannot be built from the fit's domains.
    pub fn new(mesh: &'m TriMesh<f64>, preset: FitPreset, globals: Globals) -> Result<Self> {
        let fit = Progress::spin(globals, "fitting vertex patches", || {
            fit_mesh_with(mesh, &preset.options())
        })
        .with_context(|| format!("cannot fit the vertex patches ({preset})"))?;
        let corners = FaceCorners::from_patches(mesh, fit.patches(), fit.polar())
            .context("cannot build the corner coordinates of the blending step")?;
        let summary = fit.summary();
        if summary.n_failed > 0 && !globals.quiet {
            let first = fit.failed_vertices()[0];
            let why = match fit.report(first) {
                Err(e) => e.to_string(),
                Ok(_) => String::new(),
            };
            eprintln!(
                "dg: note: {} vertices could not be fitted (first: {why}); values that need them are NaN",
                summary.n_failed
            );
        }
        Ok(Self { mesh, fit, corners })
    }

    /// The evaluator of `method`.
    pub fn evaluator(&self, method: Method) -> Result<SurfaceEvaluator<'_, f64>> {
        Ok(SurfaceEvaluator::try_new(
            self.mesh,
            &self.corners,
            self.fit.patches(),
            method.into(),
        )?)
    }

    /// Fits a field given by vertex values.
    ///
    /// # Errors
    /// If `values` does not have one entry per vertex.
    pub fn field(&self, values: &[f64]) -> Result<Vec<PolynomialField<f64>>> {
        Ok(self.fit.fit_field(values)?)
    }

    /// Geometry and the operators of `fields` at `points`, one result per point.
    pub fn evaluate(
        &self,
        method: Method,
        points: &[SurfacePoint<f64>],
        fields: &[&[PolynomialField<f64>]],
        globals: Globals,
    ) -> Result<Vec<Result<PointEvaluation<f64>, BlendError>>> {
        let eval = self.evaluator(method)?;
        let out = Progress::spin(globals, "evaluating", || {
            eval.evaluate_batch(points, fields, dg_core::Parallelism::Rayon)
        })?;
        Ok(out)
    }
}

/// Checks sample points against the mesh (face exists, weights inside it).
///
/// # Errors
/// The first bad sample, with its row number (data rows counted from 1).
pub fn surface_points(mesh: &TriMesh<f64>, samples: &[Sample]) -> Result<Vec<SurfacePoint<f64>>> {
    samples
        .iter()
        .enumerate()
        .map(|(i, s)| {
            SurfacePoint::from_alpha_beta(mesh, FaceId(s.face), s.alpha, s.beta)
                .with_context(|| format!("sample {} ({},{},{})", i + 1, s.face, s.alpha, s.beta))
        })
        .collect()
}

/// The points of an `--at SAMPLES` file on `mesh`, or `None` when no file is given.
pub fn sample_points(
    mesh: &TriMesh<f64>,
    at: Option<&Path>,
) -> Result<Option<Vec<SurfacePoint<f64>>>> {
    let Some(path) = at else { return Ok(None) };
    let samples = super::mesh_io::read_samples(path)?;
    let name = path.display().to_string();
    surface_points(mesh, &samples)
        .with_context(|| name)
        .map(Some)
}

/// A table: one column per name, filled row by row; a row that cannot be evaluated is NaN
/// and counted.
pub struct Table {
    /// The columns.
    pub columns: Vec<Vec<f64>>,
    /// Rows that are NaN, and the reason of the first.
    pub failed: usize,
    first_failure: Option<String>,
}

impl Table {
    fn new(n_columns: usize, n_rows: usize) -> Self {
        Self {
            columns: (0..n_columns).map(|_| Vec::with_capacity(n_rows)).collect(),
            failed: 0,
            first_failure: None,
        }
    }

    fn push(&mut self, row: Result<Vec<f64>, String>, what: impl FnOnce() -> String) {
        match row {
            Ok(r) => {
                for (c, v) in self.columns.iter_mut().zip(r) {
                    c.push(v);
                }
            }
            Err(reason) => {
                self.failed += 1;
                if self.first_failure.is_none() {
                    self.first_failure = Some(format!("{}: {reason}", what()));
                }
                for c in &mut self.columns {
                    c.push(f64::NAN);
                }
            }
        }
    }

    /// Prints a note about NaN rows (unless quiet).
    pub fn note(&self, globals: Globals) {
        if self.failed > 0 && !globals.quiet {
            eprintln!(
                "dg: note: {} rows could not be evaluated and are NaN (first: {})",
                self.failed,
                self.first_failure.as_deref().unwrap_or("")
            );
        }
    }

    /// The columns as slices.
    pub fn slices(&self) -> Vec<&[f64]> {
        self.columns.iter().map(Vec::as_slice).collect()
    }
}

fn curvature_row(
    position: [f64; 3],
    normal: [f64; 3],
    c: &dg_core::Curvature<f64>,
    g: &dg_core::Matrix2<f64>,
) -> Vec<f64> {
    let p = &c.principal;
    vec![
        position[0],
        position[1],
        position[2],
        normal[0],
        normal[1],
        normal[2],
        c.gaussian,
        c.mean,
        p.k1,
        p.k2,
        p.d1.x,
        p.d1.y,
        p.d1.z,
        p.d2.x,
        p.d2.y,
        p.d2.z,
        g[(0, 0)],
        g[(0, 1)],
        g[(1, 1)],
    ]
}

fn arr(v: &dg_core::Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}

/// Curvature at every vertex from its own patch (both methods agree there): position of the
/// vertex, the patch's normal, curvatures and metric in the fit's domain.
pub fn vertex_curvature(fitted: &Fitted) -> Table {
    let n = fitted.mesh.n_vertices();
    let mut table = Table::new(CURVATURE_COLUMNS.len(), n);
    for i in 0..n {
        let v = VertexId(i as u32);
        let row = fitted
            .fit
            .vertex_geometry(v)
            .map(|g| {
                curvature_row(
                    arr(&fitted.mesh.position(v)),
                    arr(&g.normal()),
                    &g.curvature(),
                    &g.metric(),
                )
            })
            .map_err(|e: FitError| e.to_string());
        table.push(row, || format!("vertex {i}"));
    }
    table
}

/// Curvature at sample points: the point on the smooth surface (or on the mesh, linear),
/// normal, curvatures and the metric in the triangle frame.
pub fn point_curvature(evaluations: &[Result<PointEvaluation<f64>, BlendError>]) -> Table {
    let mut table = Table::new(CURVATURE_COLUMNS.len(), evaluations.len());
    for (i, e) in evaluations.iter().enumerate() {
        let row = e
            .as_ref()
            .map(|e| {
                let g = &e.geometry;
                curvature_row(
                    arr(&g.position),
                    arr(&g.normal),
                    &g.curvature,
                    &g.metric.matrix,
                )
            })
            .map_err(ToString::to_string);
        table.push(row, || format!("sample {}", i + 1));
    }
    table
}

fn field_row(position: [f64; 3], f: &FieldOperators<f64>) -> Vec<f64> {
    vec![
        position[0],
        position[1],
        position[2],
        f.value,
        f.gradient.x,
        f.gradient.y,
        f.gradient.z,
        f.hessian_eigen.min,
        f.hessian_eigen.max,
        f.laplacian,
    ]
}

/// Field operators at every vertex from the vertex's field fit.
pub fn vertex_field(fitted: &Fitted, values: &[f64]) -> Table {
    let n = fitted.mesh.n_vertices();
    let mut table = Table::new(FIELD_COLUMNS.len(), n);
    match fitted.fit.vertex_field_operators(values) {
        Ok(ops) => {
            for (i, op) in ops.iter().enumerate() {
                let v = VertexId(i as u32);
                let row = op
                    .as_ref()
                    .map(|f| field_row(arr(&fitted.mesh.position(v)), f))
                    .map_err(ToString::to_string);
                table.push(row, || format!("vertex {i}"));
            }
        }
        Err(e) => {
            for i in 0..n {
                table.push(Err(e.to_string()), || format!("vertex {i}"));
            }
        }
    }
    table
}

/// Field operators at sample points (the first field of each evaluation).
pub fn point_field(evaluations: &[Result<PointEvaluation<f64>, BlendError>]) -> Table {
    let mut table = Table::new(FIELD_COLUMNS.len(), evaluations.len());
    for (i, e) in evaluations.iter().enumerate() {
        let row = e.as_ref().map_err(ToString::to_string).and_then(|e| {
            let row = field_row(arr(&e.geometry.position), &e.fields[0]);
            if row.iter().all(|x| x.is_finite()) {
                Ok(row)
            } else {
                Err("a vertex value of the field is not finite".to_string())
            }
        });
        table.push(row, || format!("sample {}", i + 1));
    }
    table
}
