//! Per-vertex diagnostics of the fit.

/// Which stencil a vertex was finally fitted on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum StencilKind {
    /// The 1-ring.
    OneRing,
    /// The 1-ring plus the unfolded 2-ring.
    TwoRing,
}

/// How the pseudo-inverse `C_i` was computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum PseudoInverseMethod {
    /// Cholesky factorisation of the 5×5 normal equations `ÂᵀW²Â` (well conditioned, full rank).
    NormalEquations,
    /// SVD of the weighted design matrix with a relative tolerance (fewer than 5 rows, or
    /// `ÂᵀW²Â` singular or ill-conditioned).
    Svd,
}

/// Why the stencil was grown beyond the 1-ring under [`StencilPolicy::Auto`](crate::StencilPolicy::Auto).
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum Fallback {
    /// The 1-ring had fewer points than [`FitOptions::min_rows`](crate::FitOptions::min_rows).
    TooFewPoints {
        /// Points in the 1-ring.
        found: usize,
    },
    /// The 1-ring design matrix was ill-conditioned.
    IllConditioned {
        /// Its condition number (`f64::INFINITY` when singular).
        condition: f64,
    },
}

/// Diagnostics of one vertex fit: a numerical result carries its conditioning.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct FitReport {
    /// The stencil used.
    pub stencil: StencilKind,
    /// Number of stencil points (rows of the design matrix; the vertex itself is not a row).
    pub rows: usize,
    /// Numerical rank of the weighted design matrix (5 for a full fit).
    pub rank: usize,
    /// Condition number of the scaled weighted design matrix `W Â`: exact 2-norm value from
    /// the SVD, or on the normal-equation path the estimate `sqrt(‖N‖_F ‖N⁻¹‖_F)`
    /// (`N = ÂᵀW²Â`), which lies between `κ₂` and `√5 κ₂`
    /// (columns scaled by the mean 1-ring radius `r̄`: `s/r̄, t/r̄, s²/r̄², …`), so it measures the
    /// shape of the stencil, not its size. `f64::INFINITY` when rank-deficient.
    pub condition: f64,
    /// How `C_i` was computed.
    pub method: PseudoInverseMethod,
    /// Why the stencil was grown, if it was.
    pub fallback: Option<Fallback>,
    /// Whether the vertex lies on the mesh boundary (its domain is the one-sided polar map,
    /// `σ = 1`, and the fit extrapolates beyond the boundary).
    pub boundary: bool,
    /// Whether `dg_mesh::polar` flagged the star as degenerate (a coincident neighbour, a zero
    /// corner angle, or a scaled wedge of `π` or more). The fit is still computed, but treat
    /// its values with suspicion.
    pub degenerate_star: bool,
}

impl FitReport {
    /// Whether the fit is determined by the data: full rank 5, so every quadratic sampled on
    /// the stencil is reproduced exactly.
    pub fn is_full_rank(&self) -> bool {
        self.rank == 5
    }
}
