//! The fit at one vertex: stencil, domain points, weights, pseudo-inverse, patch, report.

use dg_core::{
    HeightPatch, JetGeometry, LocalParametrization, MAX_MONOMIALS, MonomialBasis, Patch, Quadric,
    Real, Vector2, Vector3, from_usize, to_f64,
};
use dg_mesh::polar::{PolarCoordinates, PolarStatus};
use dg_mesh::{RingStencils, TangentFrame, TriMesh, VertexId};

use crate::lsq::{Lsq, LsqInfo};
use crate::{
    Fallback, FitError, FitOptions, FitReport, PatchKind, RowWeighting, StencilKind, StencilPolicy,
};

/// Where stencils and domain points come from.
pub(crate) enum Domain<'a, T: Real> {
    /// Log-map quadric: the polar charts.
    Polar(&'a PolarCoordinates<T>),
    /// Tangent jets: ring stencils projected on each vertex's tangent plane.
    Rings(&'a RingStencils),
    /// Tangent jets after the fit: stencils come from the stored fit (recomputation only).
    Tangent,
}

/// Everything a vertex fit reads (`mesh` only while fitting; a recomputation of a stored fit's
/// system needs the positions alone).
pub(crate) struct Context<'a, T: Real> {
    pub mesh: Option<&'a TriMesh<T>>,
    pub positions: &'a [Vector3<T>],
    pub options: &'a FitOptions,
    /// `r̃` per vertex.
    pub scales: &'a [T],
    pub domain: Domain<'a, T>,
}

/// Reusable scratch of the per-vertex fit (never changes results).
#[derive(Debug, Clone)]
pub(crate) struct Workspace<T: Real> {
    pub lsq: Lsq<T>,
    /// The degree-2 system on the 2-ring of a jet fit with fallbacks (a part of `lsq`).
    pub low: Lsq<T>,
    /// Stencil vertices of the system in `lsq`.
    pub ids: Vec<VertexId>,
    /// Their domain points.
    pub points: Vec<Vector2<T>>,
    /// Their heights over the tangent plane (jets).
    pub heights: Vec<T>,
}

impl<T: Real> Workspace<T> {
    pub(crate) fn new() -> Self {
        Self {
            lsq: Lsq::new(),
            low: Lsq::new(),
            ids: Vec::new(),
            points: Vec::new(),
            heights: Vec::new(),
        }
    }
}

/// `|v|` without overflow or underflow of the squares.
pub(crate) fn robust_norm<T: Real>(v: Vector3<T>) -> T {
    let m = v.x.abs().max(v.y.abs()).max(v.z.abs());
    if m > T::zero() {
        (v / m).norm() * m
    } else {
        T::zero()
    }
}

/// `r̃_i`: the mean 1-ring radius, averaged over the closed 1-ring of `i` (METHOD-JETS step 4
/// of `docs/METHOD.md`). Vertices without neighbours get 0.
pub(crate) fn vertex_scales<T: Real>(
    mesh: &TriMesh<T>,
    parallelism: dg_core::Parallelism,
) -> Vec<T> {
    let topo = mesh.topology();
    let n = mesh.n_vertices();
    let own = |i: usize| {
        let v = VertexId(i as u32);
        let fan = topo.vertex_fan(v);
        if fan.is_empty() {
            return T::zero();
        }
        let x = mesh.position(v);
        let sum = fan
            .iter()
            .fold(T::zero(), |s, &w| s + robust_norm(mesh.position(w) - x));
        sum / from_usize(fan.len())
    };
    let radii = map_indices(n, parallelism, own);
    map_indices(n, parallelism, |i| {
        let v = VertexId(i as u32);
        let fan = topo.vertex_fan(v);
        let mut sum = radii[i];
        let mut count = 1usize;
        for &w in fan {
            sum += radii[w.index()];
            count += 1;
        }
        sum / from_usize(count)
    })
}

/// `(0..n).map(f)` in parallel or not (same values).
pub(crate) fn map_indices<X: Send>(
    n: usize,
    parallelism: dg_core::Parallelism,
    f: impl Fn(usize) -> X + Sync,
) -> Vec<X> {
    use rayon::prelude::*;
    match parallelism {
        dg_core::Parallelism::Sequential => (0..n).map(f).collect(),
        dg_core::Parallelism::Rayon => (0..n).into_par_iter().with_min_len(512).map(&f).collect(),
    }
}

impl<T: Real> Context<'_, T> {
    fn weight(&self, rho: T, scale: T) -> Option<T> {
        match self.options.weighting {
            RowWeighting::Uniform => None,
            RowWeighting::Gaussian { sigma } => {
                let x = rho / (scale * dg_core::lit::<T>(sigma));
                Some((-(x * x)).exp())
            }
        }
    }

    /// Fills `ws.lsq` with the design of `ws.points` in `basis` (weights from the options).
    fn design(&self, scale: T, basis: &MonomialBasis<T>, ws: &mut Workspace<T>) {
        let k = basis.len();
        let inv = T::one() / scale;
        ws.lsq.rows.clear();
        ws.lsq.weights.clear();
        ws.lsq.rows.resize(k * ws.points.len(), T::zero());
        for (p, row) in ws.points.iter().zip(ws.lsq.rows.chunks_exact_mut(k)) {
            basis.values(p.x * inv, p.y * inv, row);
            if let Some(w) = self.weight(p.norm(), scale) {
                ws.lsq.weights.push(w);
            }
        }
    }

    /// Loads the stencil `ids` of a tangent-plane fit and its projections.
    fn load_projected(&self, frame: &TangentFrame<T>, ids: &[VertexId], ws: &mut Workspace<T>) {
        ws.ids.clear();
        ws.points.clear();
        ws.heights.clear();
        for &w in ids {
            let l = frame.local(&self.positions[w.index()]);
            ws.ids.push(w);
            ws.points.push(Vector2::new(l.x, l.y));
            ws.heights.push(l.z);
        }
    }

    /// Loads the first `len` polar stencil points of `v` (1-ring, then 2-ring).
    fn load_polar(
        &self,
        polar: &PolarCoordinates<T>,
        v: VertexId,
        len: usize,
        ws: &mut Workspace<T>,
    ) {
        ws.ids.clear();
        ws.points.clear();
        for &(w, u) in polar.one_ring(v).iter().chain(polar.two_ring(v)).take(len) {
            ws.ids.push(w);
            ws.points.push(u);
        }
    }

    /// Solves the loaded system; the pseudo-inverse is in `ws.lsq.pinv`.
    fn solve(&self, v: VertexId, k: usize, ws: &mut Workspace<T>) -> Result<LsqInfo, FitError> {
        if !ws.lsq.is_finite() {
            return Err(FitError::NonFinite { vertex: v });
        }
        let info = ws.lsq.solve(k, self.options.rank_tolerance);
        if ws.lsq.pinv.iter().all(|x| x.is_finite()) {
            Ok(info)
        } else {
            Err(FitError::NonFinite { vertex: v })
        }
    }

    fn scale(&self, v: VertexId) -> Result<T, FitError> {
        let scale = self.scales[v.index()];
        if scale > T::zero() && scale.is_finite() {
            Ok(scale)
        } else {
            Err(FitError::DegenerateStencil { vertex: v })
        }
    }

    fn report(
        &self,
        v: VertexId,
        patch: PatchKind,
        rings: usize,
        info: LsqInfo,
        rows: usize,
    ) -> FitReport {
        let boundary = self
            .mesh
            .is_some_and(|m| m.topology().is_boundary_vertex(v));
        let (capped, degenerate_star) = match self.domain {
            Domain::Polar(polar) => (
                rings > 1 && polar.is_two_ring_capped(v),
                polar.status(v) == PolarStatus::DegenerateStar,
            ),
            Domain::Rings(stencils) => (stencils.is_capped(v), false),
            Domain::Tangent => (false, false),
        };
        FitReport {
            patch,
            stencil: StencilKind::from_rings(rings),
            rows,
            rank: info.rank,
            condition: info.condition,
            method: info.method,
            fallback: None,
            kappa_rho: None,
            boundary,
            capped,
            degenerate_star,
        }
    }

    /// The geometry fit at `v`. On success `ws` holds the final system: `ids`, `points` and
    /// the pseudo-inverse of the patch's field basis.
    pub(crate) fn fit(
        &self,
        v: VertexId,
        ws: &mut Workspace<T>,
    ) -> Result<(Patch<T>, FitReport), FitError> {
        let Some(mesh) = self.mesh else {
            return Err(FitError::Unfitted { vertex: v });
        };
        if mesh.topology().vertex_fan(v).is_empty() {
            return Err(FitError::IsolatedVertex { vertex: v });
        }
        let scale = self.scale(v)?;
        match self.domain {
            Domain::Polar(polar) => self.fit_quadric(polar, v, scale, ws),
            Domain::Rings(stencils) => self.fit_jet(mesh, stencils, v, scale, ws),
            Domain::Tangent => Err(FitError::Unfitted { vertex: v }),
        }
    }

    fn fit_quadric(
        &self,
        polar: &PolarCoordinates<T>,
        v: VertexId,
        scale: T,
        ws: &mut Workspace<T>,
    ) -> Result<(Patch<T>, FitReport), FitError> {
        let basis = MonomialBasis::new(2, scale);
        let n1 = polar.one_ring(v).len();
        let mut fallback = None;
        let rings = match self.options.stencil {
            StencilPolicy::OneRing => 1,
            StencilPolicy::Auto => {
                if n1 < self.options.min_rows.max(1) {
                    fallback = Some(Fallback::TooFewPoints {
                        found: n1,
                        required: self.options.min_rows,
                    });
                } else {
                    self.load_polar(polar, v, n1, ws);
                    self.design(scale, &basis, ws);
                    let condition = ws.lsq.condition(5);
                    if condition.is_nan() || condition > self.options.max_condition {
                        fallback = Some(Fallback::IllConditioned { condition });
                    }
                }
                if fallback.is_some() { 2 } else { 1 }
            }
            _ => 2,
        };
        let len = if rings == 1 {
            n1
        } else {
            n1 + polar.two_ring(v).len()
        };
        self.load_polar(polar, v, len, ws);
        self.design(scale, &basis, ws);
        if !ws.lsq.is_finite() {
            return Err(FitError::NonFinite { vertex: v });
        }
        // Right-hand sides: the offsets x_j − x_i, three per row.
        let x = self.positions[v.index()];
        ws.heights.clear();
        for w in &ws.ids {
            let d = self.positions[w.index()] - x;
            ws.heights.extend_from_slice(&[d.x, d.y, d.z]);
        }
        let mut c = [T::zero(); 3 * MAX_MONOMIALS];
        let info = ws
            .lsq
            .solve_rhs(5, &ws.heights, 3, self.options.rank_tolerance, &mut c);
        // Coefficients of the unscaled monomials: divide by r̃^(a+b).
        let inv = T::one() / scale;
        let unscale = [inv, inv, inv * inv, inv * inv, inv * inv];
        let mut coeffs = [Vector3::zeros(); 6];
        coeffs[0] = x;
        for q in 0..5 {
            coeffs[q + 1] = Vector3::new(c[3 * q], c[3 * q + 1], c[3 * q + 2]) * unscale[q];
        }
        if !coeffs.iter().all(|c| c.iter().all(|x| x.is_finite())) {
            return Err(FitError::NonFinite { vertex: v });
        }
        let mut report = self.report(v, PatchKind::LogMapQuadric, rings, info, ws.ids.len());
        report.fallback = fallback;
        Ok((Patch::Quadric(Quadric::new(coeffs)), report))
    }

    /// The jet of `degree` on the stencil `ids` (loaded and solved into `ws`).
    fn solve_jet(
        &self,
        v: VertexId,
        frame: &TangentFrame<T>,
        ids: &[VertexId],
        degree: usize,
        scale: T,
        ws: &mut Workspace<T>,
    ) -> Result<(HeightPatch<T>, LsqInfo), FitError> {
        let basis = MonomialBasis::new(degree, scale);
        let k = basis.len();
        self.load_projected(frame, ids, ws);
        self.design(scale, &basis, ws);
        let tol = self.options.rank_tolerance;
        solve_height(v, &mut ws.lsq, &ws.heights, k, frame, basis, tol)
    }

    fn fit_jet(
        &self,
        mesh: &TriMesh<T>,
        stencils: &RingStencils,
        v: VertexId,
        scale: T,
        ws: &mut Workspace<T>,
    ) -> Result<(Patch<T>, FitReport), FitError> {
        let degree = match self.options.patch {
            PatchKind::TangentJet { degree } => degree,
            PatchKind::LogMapQuadric => 2,
        };
        let frame =
            TangentFrame::at_vertex(mesh, v).ok_or(FitError::DegenerateStencil { vertex: v })?;
        let rings = self.options.stencil.rings();
        let ids = stencils.within(v, rings);
        if degree <= 2 || !self.options.fallbacks {
            let (patch, info) = self.solve_jet(v, &frame, ids, degree, scale, ws)?;
            let report = self.report(v, PatchKind::TangentJet { degree }, rings, info, ids.len());
            return Ok((Patch::Height(patch), report));
        }
        let low = stencils.within(v, 2.min(rings));
        let fallback_to_low = |this: &Self, ws: &mut Workspace<T>, fallback, kappa_rho| {
            let (patch, info) = this.solve_jet(v, &frame, low, 2, scale, ws)?;
            let mut report = this.report(
                v,
                PatchKind::TangentJet { degree: 2 },
                2.min(rings),
                info,
                low.len(),
            );
            report.fallback = Some(fallback);
            report.kappa_rho = kappa_rho;
            Ok((Patch::Height(patch), report))
        };
        if ids.len() < self.options.min_points {
            let fb = Fallback::SmallStencil {
                found: ids.len(),
                required: self.options.min_points,
            };
            return fallback_to_low(self, ws, fb, None);
        }
        // The system of the whole stencil, of which the degree-2 system on the 2-ring is a
        // part: the 2-ring is a prefix of the stencil and the quadratic monomials come first in
        // every basis (same values, same weights, so the same bits as loading it apart).
        let basis = MonomialBasis::new(degree, scale);
        let k = basis.len();
        self.load_projected(&frame, ids, ws);
        self.design(scale, &basis, ws);
        let n_low = low.len();
        let k_low = MonomialBasis::<T>::new(2, scale).len();
        ws.low.rows.clear();
        for row in ws.lsq.rows.chunks_exact(k).take(n_low) {
            ws.low.rows.extend_from_slice(&row[..k_low]);
        }
        ws.low.weights.clear();
        ws.low
            .weights
            .extend(ws.lsq.weights.iter().take(n_low).copied());
        let tol = self.options.rank_tolerance;
        let low_basis = MonomialBasis::new(2, scale);
        let heights = &ws.heights[..n_low];
        let (low_patch, low_info) =
            solve_height(v, &mut ws.low, heights, k_low, &frame, low_basis, tol)?;
        // Curvature extent: κ of the degree-2 jet on the 2-ring, ρ the stencil's largest
        // projected radius.
        let kappa = JetGeometry::try_new(&low_patch.jet(T::zero(), T::zero()))
            .map(|g| {
                let p = g.principal_curvatures();
                p.k1.abs().max(p.k2.abs())
            })
            .map_err(|source| FitError::Operator { vertex: v, source })?;
        let rho = ws.points.iter().fold(T::zero(), |r, p| r.max(p.norm()));
        let kappa_rho = to_f64(kappa * rho);
        if kappa_rho > self.options.max_kappa_rho {
            ws.ids.truncate(n_low);
            ws.points.truncate(n_low);
            ws.heights.truncate(n_low);
            let mut report = self.report(
                v,
                PatchKind::TangentJet { degree: 2 },
                2.min(rings),
                low_info,
                low.len(),
            );
            report.fallback = Some(Fallback::CurvedStencil { kappa_rho });
            report.kappa_rho = Some(kappa_rho);
            return Ok((Patch::Height(low_patch), report));
        }
        let (patch, info) = solve_height(v, &mut ws.lsq, &ws.heights, k, &frame, basis, tol)?;
        let mut report = self.report(v, PatchKind::TangentJet { degree }, rings, info, ids.len());
        report.kappa_rho = Some(kappa_rho);
        Ok((Patch::Height(patch), report))
    }

    /// Rebuilds the final system of a fitted vertex (stencil `ids`, patch `patch`, the patch
    /// kind of its report) into `ws`: the same arithmetic as [`fit`](Self::fit), so the same
    /// pseudo-inverse bit for bit.
    pub(crate) fn system(
        &self,
        v: VertexId,
        ids: &[VertexId],
        patch: &Patch<T>,
        ws: &mut Workspace<T>,
    ) -> Result<usize, FitError> {
        let scale = self.scale(v)?;
        match (patch, &self.domain) {
            (Patch::Quadric(_), Domain::Polar(polar)) => {
                self.load_polar(polar, v, ids.len(), ws);
                self.design(scale, &MonomialBasis::new(2, scale), ws);
                self.solve(v, 5, ws)?;
                quadric_pinv_unscale(&mut ws.lsq.pinv, scale);
                Ok(5)
            }
            (Patch::Height(h), _) => {
                let frame = TangentFrame {
                    origin: h.origin,
                    e1: h.frame[0],
                    e2: h.frame[1],
                    normal: h.frame[2],
                };
                let k = h.basis.len();
                self.load_projected(&frame, ids, ws);
                self.design(scale, &h.basis, ws);
                self.solve(v, k, ws)?;
                Ok(k)
            }
            _ => Err(FitError::Unfitted { vertex: v }),
        }
    }
}

/// Solves the loaded height system (`lsq`, `heights`) for the jet of `basis` (`k` monomials)
/// over `frame`, refusing non-finite systems and coefficients.
fn solve_height<T: Real>(
    v: VertexId,
    lsq: &mut Lsq<T>,
    heights: &[T],
    k: usize,
    frame: &TangentFrame<T>,
    basis: MonomialBasis<T>,
    rank_tolerance: f64,
) -> Result<(HeightPatch<T>, LsqInfo), FitError> {
    if !lsq.is_finite() || !heights.iter().all(|z| z.is_finite()) {
        return Err(FitError::NonFinite { vertex: v });
    }
    let mut c = [T::zero(); MAX_MONOMIALS];
    let info = lsq.solve_rhs(k, heights, 1, rank_tolerance, &mut c);
    if !c.iter().all(|x| x.is_finite()) {
        return Err(FitError::NonFinite { vertex: v });
    }
    Ok((HeightPatch::new(frame.origin, frame.axes(), basis, c), info))
}

/// Quadric: coefficients of the unscaled monomials `(s, t, s², st, t²)` from those of
/// `(s/r̃, t/r̃, …)`: divide by `r̃^(a+b)`.
fn quadric_pinv_unscale<T: Real>(pinv: &mut [T], scale: T) {
    let inv = T::one() / scale;
    let inv2 = inv * inv;
    for p in pinv.chunks_exact_mut(5) {
        p[0] *= inv;
        p[1] *= inv;
        p[2] *= inv2;
        p[3] *= inv2;
        p[4] *= inv2;
    }
}
