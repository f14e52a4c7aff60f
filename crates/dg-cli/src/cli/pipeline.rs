//! The paper's pipeline as the commands use it: [`nearly_smooth::Surface`] (repair, vertex
//! fits, answers per input vertex and on input faces) and the tables of `dg curvature` /
//! `dg field`. Every number comes from the library crates; this module only arranges them into
//! columns. [`Fitted`] (the evaluators of both methods over a surface's fits) serves the
//! pictures, `dg demo` and its accuracy table; [`Fitted::from_surface`] borrows a surface's own
//! fit.

use std::path::Path;

use anyhow::{Context, Result};
use dg_cli::input::Sample;
use dg_core::PolynomialField;
use dg_mesh::repair::RepairMaps;
use dg_mesh::{SurfacePoint, TriMesh};
use mesh_blend::{
    BlendError, FaceCorners, Method as BlendMethod, PointEvaluation, SurfaceEvaluator,
};
use mesh_fit::{FitPreset, MeshFit};
use nearly_smooth::{FacePoint, Field, Surface, SurfaceOptions};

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

/// A mesh with its vertex fits and the corner table of the blending step, borrowed from a
/// [`Surface`].
pub struct Fitted<'m> {
    /// The mesh.
    pub mesh: &'m TriMesh<f64>,
    /// The vertex patches.
    pub fit: &'m MeshFit<f64>,
    /// Every face's corners in the fit's domains.
    pub corners: &'m FaceCorners<f64>,
}

/// The surface of a generated mesh (no repair: it is valid), to be fitted with `preset`.
///
/// # Errors
/// None for the built-in shapes (as [`Surface::from_mesh`]).
pub fn built_in_surface(mesh: &TriMesh<f64>, preset: FitPreset) -> Result<Surface<f64>> {
    Ok(Surface::from_mesh(
        mesh.clone(),
        &SurfaceOptions::default().with_preset(preset),
    )?)
}

impl<'m> Fitted<'m> {
    /// The evaluators over a surface's own fit and corner table (borrowed: nothing is copied
    /// or built again; fitted here if the surface is not yet, see
    /// [`mesh_io::open_fitted`](super::mesh_io::open_fitted)).
    ///
    /// # Errors
    /// The surface cannot be fitted.
    pub fn from_surface(surface: &'m Surface<f64>) -> Result<Self> {
        Ok(Self {
            mesh: surface.mesh(),
            fit: surface.fit()?,
            corners: surface.corners()?,
        })
    }

    /// The evaluator of `method`.
    pub fn evaluator(&self, method: Method) -> Result<SurfaceEvaluator<'_, f64>> {
        Ok(SurfaceEvaluator::try_new(
            self.mesh,
            self.corners,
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

/// Sample points (`face,alpha,beta` on the input's faces) as input face points.
pub fn face_points(samples: &[Sample]) -> Vec<FacePoint<f64>> {
    samples
        .iter()
        .map(|s| FacePoint::new(s.face as usize, [1.0 - s.alpha - s.beta, s.alpha, s.beta]))
        .collect()
}

/// Checks sample points on the input's faces and carries them to the surface's mesh (the
/// same 3D points; weights permuted where repair flipped a face).
///
/// # Errors
/// The first bad sample, with its row number (data rows counted from 1).
pub fn surface_points(
    mesh: &TriMesh<f64>,
    maps: &RepairMaps,
    samples: &[Sample],
) -> Result<Vec<SurfacePoint<f64>>> {
    samples
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let what = || format!("sample {} ({},{},{})", i + 1, s.face, s.alpha, s.beta);
            let p = maps
                .point_to_mesh(s.face as usize, [1.0 - s.alpha - s.beta, s.alpha, s.beta])
                .with_context(what)?;
            SurfacePoint::try_new(mesh, p.face, p.bary)
                .map_err(anyhow::Error::from)
                .and_then(|p| {
                    // Weights inside the face, as the input gave them.
                    SurfacePoint::from_alpha_beta(mesh, p.face, p.bary[1], p.bary[2])
                        .map(|_| p)
                        .map_err(anyhow::Error::from)
                })
                .with_context(what)
        })
        .collect()
}

/// The samples of an `--at SAMPLES` file, or `None` when no file is given.
pub fn read_at(at: Option<&Path>) -> Result<Option<Vec<Sample>>> {
    at.map(super::mesh_io::read_samples).transpose()
}

/// The points of `samples` on the surface's mesh (errors name the samples file).
pub fn sample_points(
    surface: &Surface<f64>,
    samples: &[Sample],
    at: &Path,
) -> Result<Vec<SurfacePoint<f64>>> {
    let maps = super::mesh_io::maps(surface)?;
    surface_points(surface.mesh(), maps, samples).with_context(|| at.display().to_string())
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

/// The position of every input vertex on the surface (its mesh vertex; NaN for a vertex on no
/// face).
pub fn input_positions(surface: &Surface<f64>, maps: &RepairMaps) -> Vec<[f64; 3]> {
    (0..maps.n_input_vertices())
        .map(|i| {
            maps.mesh_vertex(i)
                .map_or([f64::NAN; 3], |v| arr(&surface.mesh().position(v)))
        })
        .collect()
}

/// Curvature at every input vertex from its vertex's patch (both methods agree there):
/// position of the vertex, the patch's normal, curvatures ([`Surface::vertex_curvature`]) and
/// the patch's metric in the fit's domain. Welded duplicates share their vertex's row, a split
/// vertex has the row of its primary copy, a vertex on no face a NaN row.
///
/// # Errors
/// The surface cannot be fitted.
pub fn vertex_curvature(surface: &Surface<f64>, maps: &RepairMaps) -> Result<Table> {
    let c = surface.vertex_curvature()?;
    let fit = surface.fit()?;
    let n = c.len();
    let mut table = Table::new(CURVATURE_COLUMNS.len(), n);
    let failed: std::collections::HashSet<usize> = c.failed.iter().copied().collect();
    for i in 0..n {
        let row = if failed.contains(&i) {
            Err(match maps.mesh_vertex(i) {
                None => "the vertex is on no face".to_string(),
                Some(v) => match fit.vertex_geometry(v) {
                    Err(e) => e.to_string(),
                    Ok(_) => "no curvature".to_string(),
                },
            })
        } else {
            let metric = maps
                .mesh_vertex(i)
                .and_then(|v| fit.vertex_geometry(v).ok())
                .map_or([f64::NAN; 3], |g| {
                    let m = g.metric();
                    [m[(0, 0)], m[(0, 1)], m[(1, 1)]]
                });
            let (p, nn, d1, d2) = (c.position[i], c.normal[i], c.d1[i], c.d2[i]);
            Ok(vec![
                p[0],
                p[1],
                p[2],
                nn[0],
                nn[1],
                nn[2],
                c.gaussian[i],
                c.mean[i],
                c.k1[i],
                c.k2[i],
                d1[0],
                d1[1],
                d1[2],
                d2[0],
                d2[1],
                d2[2],
                metric[0],
                metric[1],
                metric[2],
            ])
        };
        table.push(row, || format!("vertex {i}"));
    }
    Ok(table)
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

/// The field's rows at `positions` from an evaluation of [`Surface`].
fn field_table(
    positions: &[[f64; 3]],
    e: &nearly_smooth::FieldEvaluation<f64>,
    what: &str,
) -> Table {
    let n = e.len();
    let mut table = Table::new(FIELD_COLUMNS.len(), n);
    let failed: std::collections::HashSet<usize> = e.failed.iter().copied().collect();
    for i in 0..n {
        let p = positions[i];
        let g = e.gradient[i];
        let row = [
            p[0],
            p[1],
            p[2],
            e.value[i],
            g[0],
            g[1],
            g[2],
            e.hess_min[i],
            e.hess_max[i],
            e.laplacian[i],
        ];
        let row = if failed.contains(&i) || !row.iter().all(|x| x.is_finite()) {
            Err("the patch is degenerate or a value in its stencil is not finite".to_string())
        } else {
            Ok(row.to_vec())
        };
        table.push(row, || format!("{what} {}", i + 1));
    }
    table
}

/// Field operators at every input vertex from its vertex's field fit
/// ([`Surface::field_at_vertices`]).
///
/// # Errors
/// If the field is not one of `surface`'s (a programming error).
pub fn vertex_field(
    surface: &Surface<f64>,
    maps: &RepairMaps,
    field: &Field<f64>,
) -> Result<Table> {
    let e = surface.field_at_vertices(field)?;
    Ok(field_table(&input_positions(surface, maps), &e, "vertex"))
}

/// Field operators at points of the input's faces ([`Surface::evaluate_field`]), with the
/// points on the surface ([`Surface::curvature_at`]) as positions.
///
/// # Errors
/// A point outside the input's faces.
pub fn point_field(
    surface: &Surface<f64>,
    field: &Field<f64>,
    points: &[FacePoint<f64>],
    globals: Globals,
) -> Result<Table> {
    let (positions, e) = Progress::spin(globals, "evaluating", || -> Result<_> {
        Ok((
            surface.curvature_at(points)?.position,
            surface.evaluate_field(field, points)?,
        ))
    })?;
    Ok(field_table(&positions, &e, "sample"))
}

/// A note when welded duplicates carried different values (the field takes their mean).
pub fn disagreeing_note(field: &Field<f64>, globals: Globals) {
    let d = field.disagreeing_vertices();
    if !d.is_empty() && !globals.quiet {
        eprintln!(
            "dg: note: {} welded vertices carry different values (first: vertex {}); the field takes their mean there",
            d.len(),
            d[0]
        );
    }
}
