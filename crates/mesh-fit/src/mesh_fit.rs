//! The fit of a whole mesh: every vertex's stencil, patch and report.

use dg_core::{MAX_MONOMIALS, Parallelism, Patch, PolynomialField, Real, Vector2};
use dg_mesh::polar::{PolarCoordinates, PolarOptions};
use dg_mesh::{Csr, RingStencils, StencilOptions, TriMesh, VertexId};
use rayon::prelude::*;

use crate::vertex::{Context, Domain, Workspace, vertex_scales};
use crate::{
    Fallback, FitError, FitOptions, FitReport, PatchKind, PseudoInverseMethod, StencilPolicy,
};

/// One vertex's entry in [`MeshFit::reports`]: diagnostics, or why the vertex has no fit.
pub type VertexReport = Result<FitReport, FitError>;

/// The fit of every vertex of a mesh.
///
/// Built by [`fit_mesh`] / [`fit_mesh_with`]. For each vertex `i` it holds the stencil the
/// final fit used, the fitted [`Patch`] (a log-map quadric or a tangent-plane height jet) and
/// a [`VertexReport`]. A vertex whose fit failed has an empty stencil, the constant patch
/// `x(s, t) = v_i` and an `Err` report, so nothing downstream meets NaN.
///
/// **Memory.** Geometry (patches, curvatures, normals) is all that is stored: the
/// pseudo-inverses of the fits are recomputed, vertex by vertex, when a field is fitted or a
/// matrix is assembled ([`fit_field`](Self::fit_field),
/// [`fitting_matrix`](Self::fitting_matrix)), so that curvature on a million-face mesh does not
/// hold `14 ×` stencil-size coefficients per vertex.
///
/// ```
/// use dg_mesh::generators;
/// use mesh_fit::fit_mesh;
/// let mesh = generators::torus::<f64>(1.0, 0.4, 40, 16)?;
/// let fit = fit_mesh(&mesh)?;
/// assert_eq!(fit.summary().n_failed, 0);
/// let values: Vec<f64> = mesh.positions().iter().map(|p| p.z).collect();
/// let fields = fit.fit_field(&values)?;
/// assert_eq!(fields.len(), mesh.n_vertices());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone)]
pub struct MeshFit<T: Real> {
    /// The positions the fits were made on (the recomputations of the pseudo-inverses read them).
    positions: Vec<dg_core::Vector3<T>>,
    options: FitOptions,
    polar: Option<PolarCoordinates<T>>,
    scales: Vec<T>,
    stencils: Csr<VertexId>,
    patches: Vec<Patch<T>>,
    reports: Vec<VertexReport>,
}

/// Counts over a [`MeshFit`]'s reports.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[non_exhaustive]
pub struct FitSummary {
    /// Vertices.
    pub n_vertices: usize,
    /// Vertices whose fit failed (`Err` reports).
    pub n_failed: usize,
    /// Vertices with a fallback of any kind.
    pub n_fallback: usize,
    /// Jets: fallbacks for a stencil smaller than [`FitOptions::min_points`].
    pub n_fallback_small_stencil: usize,
    /// Jets: fallbacks for `κρ` above [`FitOptions::max_kappa_rho`].
    pub n_fallback_curved: usize,
    /// Quadric, automatic stencil: vertices grown to the 2-ring.
    pub n_fallback_grown: usize,
    /// Boundary vertices.
    pub n_boundary: usize,
    /// Vertices whose stencil was capped at high valence.
    pub n_capped: usize,
    /// Vertices whose pseudo-inverse needed the SVD.
    pub n_svd: usize,
    /// Vertices fitted with less than full rank.
    pub n_rank_deficient: usize,
    /// Largest finite condition number reported (0 if none).
    pub max_condition: f64,
    /// Mean stencil size over fitted vertices.
    pub mean_rows: f64,
}

/// Fits every vertex of `mesh` with the default options ([`FitOptions::jet4`]).
///
/// # Errors
/// As [`fit_mesh_with`].
pub fn fit_mesh<T: Real>(mesh: &TriMesh<T>) -> Result<MeshFit<T>, FitError> {
    fit_mesh_with(mesh, &FitOptions::default())
}

/// Fits every vertex of `mesh`: stencils (polar charts for the log-map quadric, k-rings for the
/// tangent jets), scales `r̃`, patches and reports, in parallel unless the options say
/// otherwise. The result is bit-identical for every [`Parallelism`] and thread count.
///
/// Never fails because of one vertex: a vertex that cannot be fitted gets an `Err` report (see
/// [`MeshFit`]).
///
/// # Errors
/// [`FitError::InvalidOptions`] for options that [`FitOptions::validate`] refuses.
pub fn fit_mesh_with<T: Real>(
    mesh: &TriMesh<T>,
    options: &FitOptions,
) -> Result<MeshFit<T>, FitError> {
    options.validate()?;
    let polar = match options.patch {
        PatchKind::LogMapQuadric => Some(PolarCoordinates::compute_with(
            mesh,
            &PolarOptions::default()
                .with_two_ring(options.stencil != StencilPolicy::OneRing)
                .with_max_two_ring(options.max_stencil_points)
                .with_parallelism(options.parallelism),
        )),
        PatchKind::TangentJet { .. } => None,
    };
    fit_mesh_on(mesh, polar, options)
}

/// [`fit_mesh_with`] for the log-map quadric on polar coordinates the caller already has
/// (kept in the result, see [`MeshFit::polar`]).
///
/// # Errors
/// As [`fit_mesh_with`]; [`FitError::InvalidOptions`] also when the options are not a log-map
/// quadric, `polar` lacks the 2-ring the stencil needs, or was computed for another mesh size.
pub fn fit_mesh_with_polar<T: Real>(
    mesh: &TriMesh<T>,
    polar: PolarCoordinates<T>,
    options: &FitOptions,
) -> Result<MeshFit<T>, FitError> {
    options.validate()?;
    if options.patch != PatchKind::LogMapQuadric {
        return Err(FitError::InvalidOptions {
            reason: "polar coordinates are the domain of the log-map quadric only",
        });
    }
    if polar.n_vertices() != mesh.n_vertices() {
        return Err(FitError::LengthMismatch {
            what: "polar coordinates",
            expected: mesh.n_vertices(),
            found: polar.n_vertices(),
        });
    }
    if options.stencil != StencilPolicy::OneRing && !polar.has_two_ring() {
        return Err(FitError::InvalidOptions {
            reason: "the stencil needs polar coordinates with the 2-ring",
        });
    }
    fit_mesh_on(mesh, Some(polar), options)
}

fn fit_mesh_on<T: Real>(
    mesh: &TriMesh<T>,
    polar: Option<PolarCoordinates<T>>,
    options: &FitOptions,
) -> Result<MeshFit<T>, FitError> {
    let n = mesh.n_vertices();
    let scales = vertex_scales(mesh, options.parallelism);
    let rings = match options.patch {
        PatchKind::TangentJet { .. } => Some(RingStencils::compute(
            mesh,
            &StencilOptions::default()
                .with_rings(options.stencil.rings())
                .with_max_points(options.max_stencil_points)
                .with_parallelism(options.parallelism),
        )),
        PatchKind::LogMapQuadric => None,
    };
    let domain = match (&polar, &rings) {
        (Some(p), _) => Domain::Polar(p),
        (None, Some(r)) => Domain::Rings(r),
        (None, None) => unreachable!("one domain per patch kind"),
    };
    let context = Context {
        mesh: Some(mesh),
        positions: mesh.positions(),
        options,
        scales: &scales,
        domain,
    };
    // Patches and reports are written straight into their final arrays (a vertex's result is
    // a few hundred bytes: staging them per task and then appending cost page faults and
    // copies of the whole fit). The stencil a fit used is a prefix, of `report.rows` points, of
    // the vertex's ring stencil or polar 1-ring + 2-ring (empty for a failed fit), so the
    // stencil rows are cut from those afterwards.
    let fit_one = |ws: &mut Workspace<T>, i: usize| {
        let v = VertexId(i as u32);
        match context.fit(v, ws) {
            Ok((patch, report)) => (patch, Ok(report)),
            Err(e) => (Patch::constant(mesh.position(v)), Err(e)),
        }
    };
    let mut patches = Vec::with_capacity(n);
    let mut reports = Vec::with_capacity(n);
    match options.parallelism {
        Parallelism::Sequential => {
            let mut ws = Workspace::new();
            for i in 0..n {
                let (patch, report) = fit_one(&mut ws, i);
                patches.push(patch);
                reports.push(report);
            }
        }
        Parallelism::Rayon => (0..n)
            .into_par_iter()
            .with_min_len(256)
            .map_init(Workspace::new, fit_one)
            .unzip_into_vecs(&mut patches, &mut reports),
    }
    let lengths: Vec<usize> = reports
        .iter()
        .map(|r: &VertexReport| r.as_ref().map_or(0, |r| r.rows))
        .collect();
    let stencils = match (&polar, rings) {
        (Some(p), _) => Csr::from_lengths(&lengths, options.parallelism, |i, row| {
            let v = VertexId(i as u32);
            let all = p.one_ring(v).iter().chain(p.two_ring(v));
            for (x, &(w, _)) in row.iter_mut().zip(all) {
                *x = w;
            }
        }),
        (None, Some(r)) => {
            if (0..n).all(|i| lengths[i] == r.stencil(VertexId(i as u32)).len()) {
                r.into_rows()
            } else {
                Csr::from_lengths(&lengths, options.parallelism, |i, row| {
                    row.copy_from_slice(&r.stencil(VertexId(i as u32))[..row.len()]);
                })
            }
        }
        (None, None) => unreachable!("one domain per patch kind"),
    };
    Ok(MeshFit {
        positions: mesh.positions().to_vec(),
        options: *options,
        polar,
        scales,
        stencils,
        patches,
        reports,
    })
}

impl<T: Real> MeshFit<T> {
    /// The options the fit was made with.
    pub fn options(&self) -> &FitOptions {
        &self.options
    }

    /// The polar coordinates the log-map quadrics live in (`None` for tangent jets); mesh-blend
    /// maps surface points into them.
    pub fn polar(&self) -> Option<&PolarCoordinates<T>> {
        self.polar.as_ref()
    }

    /// Number of vertices.
    pub fn n_vertices(&self) -> usize {
        self.patches.len()
    }

    /// The number of field coefficients per vertex, `k` (5 for the quadric, 5/9/14 for jets of
    /// degree 2/3/4): the rows per vertex of [`fitting_matrix`](Self::fitting_matrix). A
    /// vertex that fell back to a lower degree uses the first of its rows only.
    pub fn n_coefficients(&self) -> usize {
        self.options.patch.n_coefficients()
    }

    /// The fitted patches, one per vertex (index = vertex id): the input of the blend.
    pub fn patches(&self) -> &[Patch<T>] {
        &self.patches
    }

    /// The patch of `v`.
    ///
    /// # Panics
    /// If `v` is out of range.
    pub fn patch(&self, v: VertexId) -> &Patch<T> {
        &self.patches[v.index()]
    }

    /// The scale `r̃` of `v`: its mean 1-ring radius averaged over its closed 1-ring.
    ///
    /// # Panics
    /// If `v` is out of range.
    pub fn scale(&self, v: VertexId) -> T {
        self.scales[v.index()]
    }

    /// One report per vertex (index = vertex id).
    pub fn reports(&self) -> &[VertexReport] {
        &self.reports
    }

    /// The report of `v`.
    ///
    /// # Panics
    /// If `v` is out of range.
    pub fn report(&self, v: VertexId) -> &VertexReport {
        &self.reports[v.index()]
    }

    /// The stencil the final fit of `v` used (empty for a failed vertex).
    ///
    /// # Panics
    /// If `v` is out of range.
    pub fn stencil(&self, v: VertexId) -> &[VertexId] {
        self.stencils.row(v.index())
    }

    /// Total number of stencil entries over all vertices.
    pub fn n_stencil_entries(&self) -> usize {
        self.stencils.n_values()
    }

    /// Vertices whose fit failed, in increasing order.
    pub fn failed_vertices(&self) -> Vec<VertexId> {
        self.reports
            .iter()
            .enumerate()
            .filter(|(_, r)| r.is_err())
            .map(|(i, _)| VertexId(i as u32))
            .collect()
    }

    /// Counts of fallbacks (by reason), boundary and capped vertices, SVDs, rank deficiencies
    /// and failures.
    pub fn summary(&self) -> FitSummary {
        let mut s = FitSummary {
            n_vertices: self.n_vertices(),
            ..FitSummary::default()
        };
        let mut rows = 0usize;
        for r in &self.reports {
            match r {
                Err(_) => s.n_failed += 1,
                Ok(r) => {
                    rows += r.rows;
                    s.n_fallback += usize::from(r.fallback.is_some());
                    match r.fallback {
                        Some(Fallback::SmallStencil { .. }) => s.n_fallback_small_stencil += 1,
                        Some(Fallback::CurvedStencil { .. }) => s.n_fallback_curved += 1,
                        Some(Fallback::TooFewPoints { .. } | Fallback::IllConditioned { .. }) => {
                            s.n_fallback_grown += 1
                        }
                        None => {}
                    }
                    s.n_boundary += usize::from(r.boundary);
                    s.n_capped += usize::from(r.capped);
                    s.n_svd += usize::from(r.method == PseudoInverseMethod::Svd);
                    s.n_rank_deficient += usize::from(!r.is_full_rank());
                    if r.condition.is_finite() {
                        s.max_condition = s.max_condition.max(r.condition);
                    }
                }
            }
        }
        let fitted = s.n_vertices - s.n_failed;
        s.mean_rows = if fitted > 0 {
            rows as f64 / fitted as f64
        } else {
            0.0
        };
        s
    }

    pub(crate) fn check_len(&self, len: usize, what: &'static str) -> Result<(), FitError> {
        if len == self.n_vertices() {
            Ok(())
        } else {
            Err(FitError::LengthMismatch {
                what,
                expected: self.n_vertices(),
                found: len,
            })
        }
    }

    /// The context of the vertex fits (for recomputing their systems).
    pub(crate) fn with_context<X>(&self, f: impl FnOnce(&Context<'_, T>) -> X) -> X {
        let domain = match &self.polar {
            Some(p) => Domain::Polar(p),
            None => Domain::Tangent,
        };
        f(&Context {
            mesh: None,
            positions: &self.positions,
            options: &self.options,
            scales: &self.scales,
            domain,
        })
    }

    /// The pseudo-inverse of the final fit of `v`, recomputed: `(stencil, columns, k)` with
    /// `k` values per stencil point (the coefficients of the vertex's field basis contributed
    /// by that point's value). `None` for a failed vertex.
    pub(crate) fn pseudo_inverse_into<'w>(
        &self,
        context: &Context<'_, T>,
        v: VertexId,
        ws: &'w mut Workspace<T>,
    ) -> Option<(&'w [VertexId], &'w [T], usize)> {
        self.report(v).as_ref().ok()?;
        let k = context.system(v, self.stencil(v), self.patch(v), ws).ok()?;
        Some((&ws.ids, &ws.lsq.pinv, k))
    }

    /// Fits one scalar field given by its vertex values: at vertex `i` the
    /// [`PolynomialField`] with value `f_i` and coefficients `Σ_j p_j (f_j − f_i)` over the
    /// stencil, in the vertex's domain and field basis ([`Patch::field_basis`]): the same
    /// weights and pseudo-inverse as the geometry fit. A failed vertex gets the constant field
    /// `f_i`. Non-finite values propagate to the fields of the vertices whose stencil contains
    /// them. In parallel unless the options say otherwise (same result).
    ///
    /// # Errors
    /// [`FitError::LengthMismatch`] unless `values` has one entry per vertex.
    pub fn fit_field(&self, values: &[T]) -> Result<Vec<PolynomialField<T>>, FitError> {
        self.check_len(values.len(), "field values")?;
        Ok(self.with_context(|context| {
            let fit_one = |ws: &mut Workspace<T>, i: usize| {
                let v = VertexId(i as u32);
                let fi = values[i];
                let basis = self.patch(v).field_basis();
                let Some((ids, pinv, k)) = self.pseudo_inverse_into(context, v, ws) else {
                    return PolynomialField::constant(fi, basis);
                };
                let mut c = [T::zero(); MAX_MONOMIALS];
                for (p, w) in pinv.chunks_exact(k).zip(ids) {
                    let df = values[w.index()] - fi;
                    for q in 0..k {
                        c[q] += p[q] * df;
                    }
                }
                PolynomialField::new(fi, basis, c)
            };
            match self.options.parallelism {
                Parallelism::Sequential => {
                    let mut ws = Workspace::new();
                    (0..self.n_vertices())
                        .map(|i| fit_one(&mut ws, i))
                        .collect()
                }
                Parallelism::Rayon => (0..self.n_vertices())
                    .into_par_iter()
                    .with_min_len(256)
                    .map_init(Workspace::new, fit_one)
                    .collect(),
            }
        }))
    }

    /// Fits several scalar fields (columns) through the same fits: one `Vec` of per-vertex
    /// fields per column.
    ///
    /// # Errors
    /// [`FitError::LengthMismatch`] if a column's length differs from the number of vertices.
    pub fn fit_fields(&self, columns: &[&[T]]) -> Result<Vec<Vec<PolynomialField<T>>>, FitError> {
        columns.iter().map(|c| self.fit_field(c)).collect()
    }

    /// The fit at one vertex with its whole system, recomputed: stencil, domain points,
    /// pseudo-inverse columns, patch and report (for inspection and tests).
    ///
    /// # Errors
    /// The vertex's report error if its fit failed.
    ///
    /// # Panics
    /// If `v` is out of range.
    pub fn vertex_fit(&self, v: VertexId) -> Result<VertexFit<T>, FitError> {
        let report = self.report(v).clone()?;
        self.with_context(|context| {
            let mut ws = Workspace::new();
            let k = context.system(v, self.stencil(v), self.patch(v), &mut ws)?;
            Ok(VertexFit {
                vertex: v,
                stencil: ws.ids.clone(),
                domain: ws.points.clone(),
                coefficients: ws.lsq.pinv.chunks_exact(k).map(<[T]>::to_vec).collect(),
                patch: *self.patch(v),
                report,
            })
        })
    }
}

/// Everything the fit computed at one vertex ([`MeshFit::vertex_fit`]).
#[derive(Debug, Clone, PartialEq)]
pub struct VertexFit<T: Real> {
    /// The fitted vertex.
    pub vertex: VertexId,
    /// Stencil vertices.
    pub stencil: Vec<VertexId>,
    /// Their points in the domain of the vertex (polar or tangent-plane coordinates).
    pub domain: Vec<Vector2<T>>,
    /// Per stencil point, its column of the pseudo-inverse: the contributions of its value to
    /// the coefficients of the vertex's field basis.
    pub coefficients: Vec<Vec<T>>,
    /// The patch.
    pub patch: Patch<T>,
    /// Diagnostics.
    pub report: FitReport,
}
