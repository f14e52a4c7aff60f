//! Per-vertex diagnostics of the fit.

use crate::PatchKind;

/// Which stencil a vertex was finally fitted on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum StencilKind {
    /// The 1-ring.
    OneRing,
    /// The 2-ring.
    TwoRing,
    /// The 3-ring.
    ThreeRing,
}

impl StencilKind {
    pub(crate) fn from_rings(rings: usize) -> Self {
        match rings {
            1 => Self::OneRing,
            2 => Self::TwoRing,
            _ => Self::ThreeRing,
        }
    }
}

/// How the least-squares pseudo-inverse was computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum PseudoInverseMethod {
    /// Cholesky factorisation of the normal equations `ÂᵀW²Â` (well conditioned, full rank).
    NormalEquations,
    /// SVD of the weighted design matrix with a relative tolerance (fewer rows than unknowns,
    /// or `ÂᵀW²Â` singular or ill-conditioned).
    Svd,
}

/// Why a vertex was not fitted as the options asked, and what it got instead.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum Fallback {
    /// Log-map quadric, [`StencilPolicy::Auto`](crate::StencilPolicy::Auto): the 1-ring had
    /// fewer points than [`FitOptions::min_rows`](crate::FitOptions::min_rows); the 2-ring
    /// was used.
    TooFewPoints {
        /// Points in the stencil.
        found: usize,
        /// Points required.
        required: usize,
    },
    /// Log-map quadric, [`StencilPolicy::Auto`](crate::StencilPolicy::Auto): the 1-ring
    /// design matrix was ill-conditioned; the 2-ring was used.
    IllConditioned {
        /// Its condition number (`f64::INFINITY` when singular).
        condition: f64,
    },
    /// Tangent jet of degree ≥ 3: the stencil had fewer than
    /// [`FitOptions::min_points`](crate::FitOptions::min_points) points; the degree-2 jet on
    /// the 2-ring was used.
    SmallStencil {
        /// Points in the stencil.
        found: usize,
        /// Points required.
        required: usize,
    },
    /// Tangent jet of degree ≥ 3: the stencil spans too much of a curvature radius,
    /// `κ ρ > ` [`FitOptions::max_kappa_rho`](crate::FitOptions::max_kappa_rho); the degree-2
    /// jet on the 2-ring was used.
    CurvedStencil {
        /// `κ ρ`.
        kappa_rho: f64,
    },
}

/// Diagnostics of one vertex fit: a numerical result carries its conditioning.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct FitReport {
    /// The patch actually fitted (a fallback changes the degree).
    pub patch: PatchKind,
    /// The stencil used.
    pub stencil: StencilKind,
    /// Number of stencil points (rows of the design matrix; the vertex itself is not a row).
    pub rows: usize,
    /// Numerical rank of the weighted design matrix (the number of unknowns for a full fit).
    pub rank: usize,
    /// Condition number of the scaled weighted design matrix `W Â` (columns in the scaled
    /// monomials, so it measures the shape of the stencil, not its size): the exact 2-norm
    /// value from the SVD, or on the normal-equation path the estimate
    /// `sqrt(‖N‖_F ‖N⁻¹‖_F)` (`N = ÂᵀW²Â`), which lies between `κ₂` and `√k κ₂`.
    /// `f64::INFINITY` when rank-deficient.
    pub condition: f64,
    /// How the pseudo-inverse was computed.
    pub method: PseudoInverseMethod,
    /// The fallback taken, if any.
    pub fallback: Option<Fallback>,
    /// `κ ρ` of the curvature-extent check (tangent jets of degree ≥ 3 with fallbacks on).
    pub kappa_rho: Option<f64>,
    /// Whether the vertex lies on the mesh boundary: its stencil is one-sided and the fit
    /// extrapolates beyond the boundary (less accurate than inside).
    pub boundary: bool,
    /// Whether the stencil was cut at very high valence (`dg_mesh::RingStencils`, or the
    /// polar 2-ring cap).
    pub capped: bool,
    /// Log-map quadric: whether `dg_mesh::polar` flagged the star as degenerate (a
    /// coincident neighbour, a zero corner angle, or a scaled wedge of `π` or more). The fit is
    /// still computed, but treat its values with suspicion.
    pub degenerate_star: bool,
}

impl FitReport {
    /// Whether the fit is determined by the data: full rank, so every polynomial of the
    /// patch's degree sampled on the stencil is reproduced exactly.
    pub fn is_full_rank(&self) -> bool {
        self.rank == self.patch.n_coefficients()
    }
}
