//! Options of the vertex fit.

/// Which vertices form the fitting stencil of a vertex.
///
/// The parameter domain of every stencil point is the polar (discrete log-map) domain of the
/// vertex computed by `dg_mesh::polar`: the 1-ring sits at `u_m = r_m (cos θ_m, sin θ_m)`; a
/// 2-ring vertex is placed by unfolding its triangle across an already placed edge (a
/// similarity placement: the planar triangle is similar to the 3D one, on the far side of the
/// edge), averaging the placements of shortest unfolding depth when a vertex is reached from
/// several sides. Unfolding is exact on developable stencils, so a planar mesh keeps its fits
/// exact.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum StencilPolicy {
    /// The 1-ring, grown to the 2-ring when the 1-ring has fewer than
    /// [`FitOptions::min_rows`] points or its (scaled, weighted) design matrix has a condition
    /// number above [`FitOptions::max_condition`].
    Auto,
    /// Always the 1-ring: the paper's stencil (§4.1). Valence 3 and 4 vertices then get the
    /// minimum-norm pseudo-inverse solution (rank < 5), which is not exact on quadratics.
    OneRing,
    /// Always the 2-ring (1-ring plus the vertices unfolded across it). The default: on
    /// irregular meshes it is markedly more accurate than the 1-ring (see the crate docs for the
    /// measurements).
    #[default]
    TwoRing,
}

/// How the rows of the least-squares system are weighted.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[non_exhaustive]
pub enum RowWeighting {
    /// Every stencil point counts the same (the paper).
    Uniform,
    /// Row `m` is multiplied by `w_m = exp(−(r_m / r̄)²)`, `r_m = |u_m|` its domain radius and
    /// `r̄` the mean 1-ring radius of the vertex, so the least-squares residual of point `m`
    /// is weighted by `w_m²`. Far 2-ring points count less. The default.
    #[default]
    Gaussian,
}

/// Options of [`fit_vertex_quadric_with`](crate::fit_vertex_quadric_with) and
/// [`fit_mesh_with`](crate::fit_mesh_with).
///
/// ```
/// use mesh_fit::{FitOptions, RowWeighting, StencilPolicy};
/// // The paper's fit: 1-ring, unweighted.
/// let paper = FitOptions::paper();
/// assert_eq!(paper.stencil, StencilPolicy::OneRing);
/// assert_eq!(paper.weighting, RowWeighting::Uniform);
/// // The default: 2-ring with Gaussian row weights.
/// let default = FitOptions::default();
/// assert_eq!(default.stencil, StencilPolicy::TwoRing);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct FitOptions {
    /// Stencil policy (default [`StencilPolicy::TwoRing`]).
    pub stencil: StencilPolicy,
    /// Row weights (default [`RowWeighting::Gaussian`]).
    pub weighting: RowWeighting,
    /// Under [`StencilPolicy::Auto`], grow the stencil when the 1-ring has fewer points than
    /// this (default 5, the number of unknowns).
    pub min_rows: usize,
    /// Under [`StencilPolicy::Auto`], grow the stencil when the condition number of the scaled
    /// weighted design matrix exceeds this (default `1e3`).
    pub max_condition: f64,
    /// Relative tolerance of the SVD fallback: singular values below
    /// `rank_tolerance · σ_max` are treated as zero (default `1e-6`, raised to `32 ε` of the
    /// scalar type if smaller).
    pub rank_tolerance: f64,
}

impl Default for FitOptions {
    fn default() -> Self {
        Self {
            stencil: StencilPolicy::default(),
            weighting: RowWeighting::default(),
            min_rows: 5,
            max_condition: 1e3,
            rank_tolerance: 1e-6,
        }
    }
}

impl FitOptions {
    /// The paper's fit: 1-ring stencil, uniform weights (other fields default).
    pub fn paper() -> Self {
        Self {
            stencil: StencilPolicy::OneRing,
            weighting: RowWeighting::Uniform,
            ..Self::default()
        }
    }

    /// These options with another stencil policy.
    pub fn with_stencil(mut self, stencil: StencilPolicy) -> Self {
        self.stencil = stencil;
        self
    }

    /// These options with another row weighting.
    pub fn with_weighting(mut self, weighting: RowWeighting) -> Self {
        self.weighting = weighting;
        self
    }
}
