//! The fit of a whole mesh: every vertex's stencil, `C_i`, geometry quadric and report.

use dg_core::{QuadraticField, Quadric, Real, Vector3};
use dg_mesh::polar::{PolarCoordinates, PolarOptions};
use dg_mesh::{TriMesh, VertexId};
use rayon::prelude::*;

use crate::vertex::{Workspace, check_polar, fit_into};
use crate::{FitError, FitOptions, FitReport, PseudoInverseMethod, StencilKind, StencilPolicy};

/// Vertices per parallel task.
const BLOCK: usize = 512;

/// One vertex's entry in [`MeshFit::reports`]: diagnostics, or why the vertex has no fit.
pub type VertexReport = Result<FitReport, FitError>;

/// The fit of every vertex of a mesh, stored flat (compressed rows: no allocation per vertex).
///
/// Built by [`fit_mesh`] / [`fit_mesh_with`]. For each vertex `i` it holds the stencil
/// `N(i)`, the columns of `C_i`, the geometry quadric and a [`VertexReport`]. A vertex whose
/// fit failed has an empty stencil, the constant quadric `x(s, t) = v_i` and an `Err` report,
/// so nothing downstream meets NaN.
///
/// ```
/// use dg_mesh::generators;
/// use mesh_fit::fit_mesh;
/// let mesh = generators::torus::<f64>(1.0, 0.4, 40, 16)?;
/// let fit = fit_mesh(&mesh);
/// assert_eq!(fit.summary().n_failed, 0);
/// // A linear field is fitted exactly up to its value: check the gradient at one vertex.
/// let values: Vec<f64> = mesh.positions().iter().map(|p| p.z).collect();
/// let fields = fit.fit_field(&values);
/// assert_eq!(fields.len(), mesh.n_vertices());
/// # Ok::<(), dg_mesh::MeshError>(())
/// ```
#[derive(Debug, Clone)]
pub struct MeshFit<T: Real> {
    options: FitOptions,
    polar: PolarCoordinates<T>,
    /// Stencils and `C_i` columns, stored per block of `BLOCK` vertices as computed (no copy).
    blocks: Vec<StencilBlock<T>>,
    quadrics: Vec<Quadric<T>>,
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
    /// Vertices fitted on a 2-ring stencil.
    pub n_two_ring: usize,
    /// Vertices grown to the 2-ring by the automatic policy.
    pub n_fallback: usize,
    /// Vertices whose pseudo-inverse needed the SVD.
    pub n_svd: usize,
    /// Vertices fitted with rank < 5.
    pub n_rank_deficient: usize,
    /// Largest finite condition number reported (0 if none).
    pub max_condition: f64,
    /// Mean stencil size over fitted vertices.
    pub mean_rows: f64,
}

/// Stencils of a block of consecutive vertices: `offsets` (block length + 1) into the arrays.
#[derive(Debug, Clone, PartialEq)]
struct StencilBlock<T: Real> {
    offsets: Vec<u32>,
    stencil: Vec<VertexId>,
    coefficients: Vec<[T; 5]>,
}

struct Block<T: Real> {
    counts: Vec<usize>,
    stencil: Vec<VertexId>,
    coefficients: Vec<[T; 5]>,
    quadrics: Vec<Quadric<T>>,
    reports: Vec<VertexReport>,
}

fn fit_block<T: Real>(
    mesh: &TriMesh<T>,
    polar: &PolarCoordinates<T>,
    range: std::ops::Range<usize>,
    options: &FitOptions,
    ws: &mut Workspace<T>,
) -> Block<T> {
    let len = range.len();
    let mut block = Block {
        counts: Vec::with_capacity(len),
        stencil: Vec::with_capacity(len * 20),
        coefficients: Vec::with_capacity(len * 20),
        quadrics: Vec::with_capacity(len),
        reports: Vec::with_capacity(len),
    };
    for i in range {
        let v = VertexId(i as u32);
        match fit_into(mesh, polar, v, options, ws) {
            Ok((report, quadric)) => {
                block.counts.push(ws.stencil.vertices.len());
                block.stencil.extend_from_slice(&ws.stencil.vertices);
                block.coefficients.extend_from_slice(&ws.coefficients);
                block.quadrics.push(quadric);
                block.reports.push(Ok(report));
            }
            Err(e) => {
                block.counts.push(0);
                let mut c = [Vector3::zeros(); 6];
                c[0] = mesh.positions()[i];
                block.quadrics.push(Quadric::new(c));
                block.reports.push(Err(e));
            }
        }
    }
    block
}

fn assemble<T: Real>(
    options: FitOptions,
    polar: PolarCoordinates<T>,
    n: usize,
    blocks: Vec<Block<T>>,
) -> MeshFit<T> {
    let mut fit = MeshFit {
        options,
        polar,
        blocks: Vec::with_capacity(blocks.len()),
        quadrics: Vec::with_capacity(n),
        reports: Vec::with_capacity(n),
    };
    for b in blocks {
        let mut offsets = Vec::with_capacity(b.counts.len() + 1);
        offsets.push(0u32);
        let mut at = 0u32;
        for &c in &b.counts {
            at += c as u32;
            offsets.push(at);
        }
        fit.quadrics.extend_from_slice(&b.quadrics);
        fit.reports.extend(b.reports);
        fit.blocks.push(StencilBlock {
            offsets,
            stencil: b.stencil,
            coefficients: b.coefficients,
        });
    }
    fit
}

/// The polar options a stencil policy needs.
fn polar_options(options: &FitOptions, parallel: bool) -> PolarOptions {
    PolarOptions::default()
        .with_two_ring(options.stencil != StencilPolicy::OneRing)
        .with_parallelism(if parallel {
            dg_core::Parallelism::Rayon
        } else {
            dg_core::Parallelism::Sequential
        })
}

/// Fits every vertex of `mesh` with the default [`FitOptions`] (in parallel).
///
/// See [`fit_mesh_with`].
pub fn fit_mesh<T: Real>(mesh: &TriMesh<T>) -> MeshFit<T> {
    fit_mesh_with(mesh, &FitOptions::default())
}

/// Fits every vertex of `mesh` (polar coordinates, stencil, `C_i`, geometry quadric, report)
/// in parallel with rayon. The result is bit-identical to [`fit_mesh_sequential_with`]: each
/// vertex is computed by the same sequential code, blocks are concatenated in vertex order.
///
/// Never fails as a whole: a vertex that cannot be fitted gets an `Err` report (see
/// [`MeshFit`]).
pub fn fit_mesh_with<T: Real>(mesh: &TriMesh<T>, options: &FitOptions) -> MeshFit<T> {
    let polar = PolarCoordinates::compute_with(mesh, &polar_options(options, true));
    fit_mesh_with_polar(mesh, polar, options)
}

/// [`fit_mesh_with`] on polar coordinates the caller already has (they are kept in the
/// result, see [`MeshFit::polar`]).
///
/// # Panics
/// If `polar` was computed for a mesh of another size, or lacks the 2-ring while the stencil
/// policy may need it (contract breaches).
pub fn fit_mesh_with_polar<T: Real>(
    mesh: &TriMesh<T>,
    polar: PolarCoordinates<T>,
    options: &FitOptions,
) -> MeshFit<T> {
    check_polar(mesh, &polar, options);
    let n = mesh.n_vertices();
    let ranges: Vec<_> = (0..n.div_ceil(BLOCK))
        .map(|b| b * BLOCK..((b + 1) * BLOCK).min(n))
        .collect();
    let blocks: Vec<Block<T>> = ranges
        .into_par_iter()
        .map_init(Workspace::new, |ws, r| {
            fit_block(mesh, &polar, r, options, ws)
        })
        .collect();
    assemble(*options, polar, n, blocks)
}

/// [`fit_mesh_with`] on the calling thread only (the reference for determinism tests, and
/// for callers that parallelise at a coarser level).
pub fn fit_mesh_sequential_with<T: Real>(mesh: &TriMesh<T>, options: &FitOptions) -> MeshFit<T> {
    let polar = PolarCoordinates::compute_with(mesh, &polar_options(options, false));
    let n = mesh.n_vertices();
    let mut ws = Workspace::new();
    let blocks = (0..n.div_ceil(BLOCK))
        .map(|b| {
            fit_block(
                mesh,
                &polar,
                b * BLOCK..((b + 1) * BLOCK).min(n),
                options,
                &mut ws,
            )
        })
        .collect();
    assemble(*options, polar, n, blocks)
}

impl<T: Real> MeshFit<T> {
    /// The options the fit was made with.
    pub fn options(&self) -> &FitOptions {
        &self.options
    }

    /// The polar coordinates (parameter domains) the quadrics live in; mesh-blend maps
    /// surface points into them with `PolarCoordinates::map_point`.
    pub fn polar(&self) -> &PolarCoordinates<T> {
        &self.polar
    }

    /// Number of vertices.
    pub fn n_vertices(&self) -> usize {
        self.quadrics.len()
    }

    /// The geometry quadrics, one per vertex (index = vertex id). This is the slice
    /// mesh-blend takes.
    pub fn quadrics(&self) -> &[Quadric<T>] {
        &self.quadrics
    }

    /// The geometry quadric of `v`.
    ///
    /// # Panics
    /// If `v` is out of range.
    pub fn quadric(&self, v: VertexId) -> &Quadric<T> {
        &self.quadrics[v.index()]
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

    /// The stencil of `v` (empty for a failed vertex).
    ///
    /// # Panics
    /// If `v` is out of range.
    pub fn stencil(&self, v: VertexId) -> &[VertexId] {
        let (b, j) = (v.index() / BLOCK, v.index() % BLOCK);
        let block = &self.blocks[b];
        &block.stencil[block.offsets[j] as usize..block.offsets[j + 1] as usize]
    }

    /// The columns of `C_i` of `v`, parallel to [`stencil`](Self::stencil).
    ///
    /// # Panics
    /// If `v` is out of range.
    pub fn coefficients(&self, v: VertexId) -> &[[T; 5]] {
        let (b, j) = (v.index() / BLOCK, v.index() % BLOCK);
        let block = &self.blocks[b];
        &block.coefficients[block.offsets[j] as usize..block.offsets[j + 1] as usize]
    }

    /// Total number of stencil entries over all vertices.
    pub fn n_stencil_entries(&self) -> usize {
        self.blocks.iter().map(|b| b.stencil.len()).sum()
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

    /// Counts of fallbacks, SVDs, rank deficiencies and failures.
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
                    s.n_two_ring += usize::from(r.stencil == StencilKind::TwoRing);
                    s.n_fallback += usize::from(r.fallback.is_some());
                    s.n_svd += usize::from(r.method == PseudoInverseMethod::Svd);
                    s.n_rank_deficient += usize::from(r.rank < 5);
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

    fn check_len(&self, len: usize, what: &str) {
        assert_eq!(
            len,
            self.n_vertices(),
            "{what}: {len} values given for {} vertices",
            self.n_vertices()
        );
    }

    /// Fits one scalar field given by its vertex values: at vertex `i` the
    /// [`QuadraticField`] with constant coefficient `f_i` and the others `C_i (f_m − f_i)_m`,
    /// in the same domain as the geometry quadric (in parallel). A failed vertex gets the
    /// constant field `f_i`. Non-finite values propagate to the fields of the vertices whose
    /// stencil contains them ([`MeshFit::vertex_field_operators`] reports those vertices).
    ///
    /// # Panics
    /// If `values.len()` differs from the number of vertices (a contract breach).
    pub fn fit_field(&self, values: &[T]) -> Vec<QuadraticField<T>> {
        self.check_len(values.len(), "fit_field");
        (0..self.n_vertices())
            .into_par_iter()
            .with_min_len(BLOCK)
            .map(|i| {
                let fi = values[i];
                let mut d = [T::zero(); 6];
                d[0] = fi;
                let v = VertexId(i as u32);
                for (col, w) in self.coefficients(v).iter().zip(self.stencil(v)) {
                    let df = values[w.index()] - fi;
                    for k in 0..5 {
                        d[k + 1] += col[k] * df;
                    }
                }
                QuadraticField::new(d)
            })
            .collect()
    }

    /// Fits several scalar fields (columns) through the same `C_i`: one `Vec` of per-vertex
    /// fields per column.
    ///
    /// # Panics
    /// If a column's length differs from the number of vertices.
    pub fn fit_fields(&self, columns: &[&[T]]) -> Vec<Vec<QuadraticField<T>>> {
        columns.iter().map(|c| self.fit_field(c)).collect()
    }

    /// Fits a vector-valued field (positions, a vector field in R³): at vertex `i` the
    /// vector quadratic with constant coefficient `x_i` and the others `C_i (x_m − x_i)_m`.
    /// Fitting the vertex positions gives the geometry quadrics back bit for bit.
    ///
    /// # Panics
    /// If `values.len()` differs from the number of vertices.
    pub fn fit_vector_field(&self, values: &[Vector3<T>]) -> Vec<Quadric<T>> {
        self.check_len(values.len(), "fit_vector_field");
        (0..self.n_vertices())
            .into_par_iter()
            .with_min_len(BLOCK)
            .map(|i| {
                let xi = values[i];
                let mut c = [Vector3::zeros(); 6];
                c[0] = xi;
                let v = VertexId(i as u32);
                for (col, w) in self.coefficients(v).iter().zip(self.stencil(v)) {
                    let dx = values[w.index()] - xi;
                    for k in 0..5 {
                        c[k + 1] += dx * col[k];
                    }
                }
                Quadric::new(c)
            })
            .collect()
    }

    /// Number of stencil entries of vertex `i`.
    pub(crate) fn stencil_len(&self, i: usize) -> usize {
        let block = &self.blocks[i / BLOCK];
        (block.offsets[i % BLOCK + 1] - block.offsets[i % BLOCK]) as usize
    }
}
