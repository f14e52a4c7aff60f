//! The fit at one vertex: stencil, pseudo-inverse `C_i`, geometry quadric.

use dg_core::{QuadraticField, Quadric, Real, Vector2, Vector3};
use dg_mesh::polar::{PolarCoordinates, PolarStatus};
use dg_mesh::{TriMesh, VertexId};

use crate::pseudo_inverse::{design_condition, pseudo_inverse_into};
use crate::stencil::Stencil;
use crate::{Fallback, FitError, FitOptions, FitReport, RowWeighting, StencilKind, StencilPolicy};

/// Everything the fit computed at one vertex.
///
/// `coefficients[m]` is column `m` of the pseudo-inverse `C_i` (5 × stencil size): the
/// contributions of stencil point `m` to the coefficients of `(s, t, s², st, t²)`. The geometry
/// quadric is `x(s, t) = v_i + Σ_k c_k q_k(s, t)` with `c = C_i (x_m − v_i)_m`.
#[derive(Debug, Clone, PartialEq)]
pub struct VertexFit<T: Real> {
    /// The fitted vertex.
    pub vertex: VertexId,
    /// Stencil vertices: the 1-ring in fan order, then (for a 2-ring stencil) the 2-ring.
    pub stencil: Vec<VertexId>,
    /// Their points in the polar domain of the vertex, parallel to `stencil`.
    pub domain: Vec<Vector2<T>>,
    /// Columns of `C_i`, parallel to `stencil`.
    pub coefficients: Vec<[T; 5]>,
    /// The geometry quadric (constant coefficient `v_i`).
    pub quadric: Quadric<T>,
    /// Diagnostics.
    pub report: FitReport,
}

impl<T: Real> VertexFit<T> {
    /// The quadratic field fitted to vertex values: constant coefficient `f_i`, the others
    /// `C_i (f_m − f_i)_m`.
    ///
    /// # Panics
    /// If `values` has fewer entries than the mesh has vertices (a contract breach).
    pub fn fit_field(&self, values: &[T]) -> QuadraticField<T> {
        let fi = values[self.vertex.index()];
        let mut d = [T::zero(); 6];
        d[0] = fi;
        for (col, w) in self.coefficients.iter().zip(&self.stencil) {
            let df = values[w.index()] - fi;
            for k in 0..5 {
                d[k + 1] += col[k] * df;
            }
        }
        QuadraticField::new(d)
    }
}

/// Reusable scratch buffers of the per-vertex fit.
#[derive(Debug, Clone)]
pub(crate) struct Workspace<T: Real> {
    pub stencil: Stencil<T>,
    pub weights: Vec<T>,
    pub coefficients: Vec<[T; 5]>,
}

impl<T: Real> Workspace<T> {
    pub(crate) fn new() -> Self {
        Self {
            stencil: Stencil::new(),
            weights: Vec::new(),
            coefficients: Vec::new(),
        }
    }
}

fn fill_weights<T: Real>(stencil: &Stencil<T>, weighting: RowWeighting, out: &mut Vec<T>) {
    out.clear();
    if weighting == RowWeighting::Gaussian {
        let inv = T::one() / stencil.mean_radius;
        let inv2 = inv * inv;
        out.extend(
            stencil
                .points
                .iter()
                .map(|p| (-(p.norm_squared() * inv2)).exp()),
        );
    }
}

/// The fit at `v` into the workspace: on success the stencil is in `ws.stencil`, the columns
/// of `C_i` in `ws.coefficients`.
pub(crate) fn fit_into<T: Real>(
    mesh: &TriMesh<T>,
    polar: &PolarCoordinates<T>,
    v: VertexId,
    options: &FitOptions,
    ws: &mut Workspace<T>,
) -> Result<(FitReport, Quadric<T>), FitError> {
    ws.coefficients.clear();
    ws.stencil.load_one_ring(polar, v)?;
    let n1 = ws.stencil.n_one_ring;
    let mut fallback = None;
    let two_ring = match options.stencil {
        StencilPolicy::OneRing => false,
        StencilPolicy::TwoRing => true,
        StencilPolicy::Auto => {
            if n1 < options.min_rows.max(1) {
                fallback = Some(Fallback::TooFewPoints { found: n1 });
            } else {
                fill_weights(&ws.stencil, options.weighting, &mut ws.weights);
                let condition =
                    design_condition(&ws.stencil.points, &ws.weights, ws.stencil.mean_radius);
                if condition.is_nan() || condition > options.max_condition {
                    fallback = Some(Fallback::IllConditioned { condition });
                }
            }
            fallback.is_some()
        }
    };
    if two_ring {
        ws.stencil.extend_two_ring(polar, v);
    }
    fill_weights(&ws.stencil, options.weighting, &mut ws.weights);
    let info = pseudo_inverse_into(
        &ws.stencil.points,
        &ws.weights,
        ws.stencil.mean_radius,
        options.rank_tolerance,
        &mut ws.coefficients,
    );
    let pos = mesh.positions();
    let vi = pos[v.index()];
    let mut coeffs = [Vector3::zeros(); 6];
    coeffs[0] = vi;
    for (col, w) in ws.coefficients.iter().zip(&ws.stencil.vertices) {
        let dx = pos[w.index()] - vi;
        for k in 0..5 {
            coeffs[k + 1] += dx * col[k];
        }
    }
    if !coeffs.iter().all(|c| c.iter().all(|x| x.is_finite()))
        || !ws
            .coefficients
            .iter()
            .all(|c| c.iter().all(|x| x.is_finite()))
    {
        return Err(FitError::NonFinite { vertex: v });
    }
    let report = FitReport {
        stencil: if two_ring {
            StencilKind::TwoRing
        } else {
            StencilKind::OneRing
        },
        rows: ws.stencil.points.len(),
        rank: info.rank,
        condition: info.condition,
        method: info.method,
        fallback,
        boundary: mesh.topology().is_boundary_vertex(v),
        degenerate_star: polar.status(v) == PolarStatus::DegenerateStar,
    };
    Ok((report, Quadric::new(coeffs)))
}

/// Fits the geometry quadric at vertex `v` with the default [`FitOptions`].
///
/// See [`fit_vertex_quadric_with`].
///
/// # Errors
/// As [`fit_vertex_quadric_with`].
///
/// # Panics
/// As [`fit_vertex_quadric_with`].
pub fn fit_vertex_quadric<T: Real>(
    mesh: &TriMesh<T>,
    polar: &PolarCoordinates<T>,
    v: VertexId,
) -> Result<VertexFit<T>, FitError> {
    fit_vertex_quadric_with(mesh, polar, v, &FitOptions::default())
}

/// Fits the geometry quadric at vertex `v`: stencil in the polar domain of `v` (`polar`, the
/// `dg_mesh::polar` coordinates of `mesh`), the weighted least-squares pseudo-inverse `C_i` of
/// the design matrix on `(s, t, s², st, t²)`, and
/// `x(s, t) = v_i + Σ_k (C_i (x_m − v_i)_m)_k q_k(s, t)` (Mancinelli & Puppo, §4.1).
///
/// # Errors
/// [`FitError::IsolatedVertex`] for a vertex of no face, [`FitError::DegenerateStencil`] when
/// every neighbour coincides with the vertex, [`FitError::NonFinite`] when the fit overflows.
///
/// # Panics
/// If `v` is not a vertex of `mesh`, if `polar` was computed for a mesh of another size, or if
/// the stencil policy may need the 2-ring and `polar` has none (contract breaches).
///
/// # Example
/// ```
/// use dg_core::{JetGeometry, LocalParametrization};
/// use dg_mesh::{generators, polar::PolarCoordinates, VertexId};
/// use mesh_fit::{fit_vertex_quadric_with, FitOptions};
/// let sphere = generators::icosphere::<f64>(3, 2.0)?;
/// let polar = PolarCoordinates::compute(&sphere);
/// let fit = fit_vertex_quadric_with(&sphere, &polar, VertexId(17), &FitOptions::default())?;
/// assert!(fit.report.is_full_rank());
/// let geometry = JetGeometry::try_new(&fit.quadric.jet(0.0, 0.0))?;
/// assert!((geometry.mean_curvature() - 0.5).abs() < 1e-2);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn fit_vertex_quadric_with<T: Real>(
    mesh: &TriMesh<T>,
    polar: &PolarCoordinates<T>,
    v: VertexId,
    options: &FitOptions,
) -> Result<VertexFit<T>, FitError> {
    assert!(
        v.index() < mesh.n_vertices(),
        "fit_vertex_quadric: {v} out of range for a mesh of {} vertices",
        mesh.n_vertices()
    );
    check_polar(mesh, polar, options);
    let mut ws = Workspace::new();
    let (report, quadric) = fit_into(mesh, polar, v, options, &mut ws)?;
    Ok(VertexFit {
        vertex: v,
        stencil: ws.stencil.vertices,
        domain: ws.stencil.points,
        coefficients: ws.coefficients,
        quadric,
        report,
    })
}

/// Panics unless `polar` fits `mesh` and has the 2-ring when the policy may need it.
pub(crate) fn check_polar<T: Real>(
    mesh: &TriMesh<T>,
    polar: &PolarCoordinates<T>,
    options: &FitOptions,
) {
    assert_eq!(
        polar.n_vertices(),
        mesh.n_vertices(),
        "polar coordinates of {} vertices given for a mesh of {} vertices",
        polar.n_vertices(),
        mesh.n_vertices()
    );
    assert!(
        options.stencil == StencilPolicy::OneRing || polar.has_two_ring(),
        "the stencil policy {:?} needs polar coordinates with the 2-ring",
        options.stencil
    );
}
