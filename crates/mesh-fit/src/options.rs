//! Options of the vertex fit and the named presets.

use core::fmt;
use core::str::FromStr;

use dg_core::Parallelism;
use dg_mesh::DEFAULT_MAX_POINTS;

use crate::FitError;

/// Which patch is fitted at each vertex, over which domain.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum PatchKind {
    /// The paper's quadric `x(s, t) = v + c1 s + c2 t + c3 s² + c4 st + c5 t²` (vector
    /// coefficients) over the vertex's polar (discrete log-map) coordinates (`dg_mesh::polar`).
    /// Stencils: 1 or 2 rings.
    LogMapQuadric,
    /// A height jet `x(s, t) = v + s e1 + t e2 + z(s, t) n` of degree 2, 3 or 4 over the plane
    /// of the area-weighted vertex normal, domain = the projections of the stencil
    /// (`dg_mesh::TangentFrame`). Stencils: 1, 2 or 3 rings.
    TangentJet {
        /// Degree of `z` (2, 3 or 4).
        degree: usize,
    },
}

impl PatchKind {
    /// The number of non-constant monomials of the patch's fields: 5 for the quadric,
    /// `D(D+3)/2` for a jet of degree `D` (5, 9, 14). This is the number of rows per vertex of
    /// the fitting matrix.
    pub fn n_coefficients(&self) -> usize {
        match *self {
            Self::LogMapQuadric => 5,
            Self::TangentJet { degree } => dg_core::n_monomials(degree.clamp(1, 4)),
        }
    }
}

/// Which vertices form the fitting stencil of a vertex.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum StencilPolicy {
    /// Log-map quadric only: the 1-ring, grown to the 2-ring when the 1-ring has fewer than
    /// [`FitOptions::min_rows`] points or its design matrix has a condition number above
    /// [`FitOptions::max_condition`].
    Auto,
    /// The 1-ring (the paper's stencil).
    OneRing,
    /// The 2-ring (for the quadric: the 1-ring plus the vertices unfolded across it).
    TwoRing,
    /// The 3-ring (tangent jets only).
    ThreeRing,
}

impl StencilPolicy {
    /// The largest number of rings the policy uses.
    pub fn rings(&self) -> usize {
        match self {
            Self::OneRing => 1,
            Self::Auto | Self::TwoRing => 2,
            Self::ThreeRing => 3,
        }
    }
}

/// How the rows of the least-squares system are weighted.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum RowWeighting {
    /// Every stencil point counts the same (the paper).
    Uniform,
    /// Row `j` (design matrix and right-hand side) is multiplied by
    /// `w_j = exp(−(ρ_j / (σ r̃))²)`, `ρ_j` the domain radius of the point and `r̃` the
    /// vertex's scale ([`MeshFit::scale`](crate::MeshFit::scale)), so its squared residual
    /// carries `w_j²`.
    Gaussian {
        /// The width `σ` in units of `r̃` (positive).
        sigma: f64,
    },
}

/// Options of [`fit_mesh_with`](crate::fit_mesh_with).
///
/// Start from a preset ([`FitOptions::jet4`] is the default) and change fields with the
/// `with_*` setters:
///
/// ```
/// use mesh_fit::{FitOptions, FitPreset, PatchKind, RowWeighting, StencilPolicy};
/// let options = FitOptions::default();
/// assert_eq!(options, FitOptions::jet4());
/// assert_eq!(options.patch, PatchKind::TangentJet { degree: 4 });
/// assert_eq!(options.stencil, StencilPolicy::ThreeRing);
/// let quadric: FitOptions = "quadric".parse::<FitPreset>()?.options();
/// assert_eq!(quadric.weighting, RowWeighting::Gaussian { sigma: 1.0 });
/// let custom = FitOptions::jet3().with_weighting(RowWeighting::Uniform).with_fallbacks(false);
/// assert!(!custom.fallbacks);
/// # Ok::<(), mesh_fit::FitError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct FitOptions {
    /// The patch and its domain (default: degree-4 tangent jet).
    pub patch: PatchKind,
    /// The stencil (default: 3-ring).
    pub stencil: StencilPolicy,
    /// Row weights (default: Gaussian, `σ = 1.5`).
    pub weighting: RowWeighting,
    /// Tangent jets of degree ≥ 3: fall back to the degree-2 jet on the 2-ring where the
    /// stencil has fewer than [`min_points`](Self::min_points) points or spans too much of a
    /// curvature radius ([`max_kappa_rho`](Self::max_kappa_rho)); reported in
    /// [`FitReport::fallback`](crate::FitReport::fallback). Default `true`.
    pub fallbacks: bool,
    /// Fewest stencil points for a jet of degree ≥ 3 (default 20 for degree 4, 12 for
    /// degree 3: about 1.4× the unknowns, below which the fits lose their accuracy).
    pub min_points: usize,
    /// The curvature-extent threshold: fall back when `κ ρ` exceeds it, with
    /// `κ = max(|k1|, |k2|)` of the degree-2 jet on the 2-ring and `ρ` the largest projected
    /// radius of the stencil (default 2.5, tuned on the test tori; see the crate docs).
    pub max_kappa_rho: f64,
    /// [`StencilPolicy::Auto`]: grow the stencil when the 1-ring has fewer points than this
    /// (default 5).
    pub min_rows: usize,
    /// [`StencilPolicy::Auto`]: grow the stencil when the condition number of the scaled
    /// weighted design matrix exceeds this (default `1e3`).
    pub max_condition: f64,
    /// Relative tolerance of the SVD: singular values below `rank_tolerance · σ_max` are
    /// treated as zero (default `1e-6`, raised to `32 ε` of the scalar type if smaller).
    pub rank_tolerance: f64,
    /// The cap on the stencil size at very high valence (default
    /// [`dg_mesh::DEFAULT_MAX_POINTS`]; see `dg_mesh::RingStencils`).
    pub max_stencil_points: usize,
    /// Rayon or the calling thread (default rayon; the result is bit-identical).
    pub parallelism: Parallelism,
}

impl Default for FitOptions {
    fn default() -> Self {
        Self::jet4()
    }
}

impl FitOptions {
    fn base(patch: PatchKind, stencil: StencilPolicy, weighting: RowWeighting) -> Self {
        Self {
            patch,
            stencil,
            weighting,
            fallbacks: false,
            min_points: 20,
            max_kappa_rho: 2.5,
            min_rows: 5,
            max_condition: 1e3,
            rank_tolerance: 1e-6,
            max_stencil_points: DEFAULT_MAX_POINTS,
            parallelism: Parallelism::default(),
        }
    }

    /// `jet4`, the default: degree-4 tangent jet on the 3-ring, Gaussian weights `σ = 1.5`,
    /// fallbacks on (fewer than 20 points, `κρ > 2.5`).
    pub fn jet4() -> Self {
        Self {
            fallbacks: true,
            ..Self::base(
                PatchKind::TangentJet { degree: 4 },
                StencilPolicy::ThreeRing,
                RowWeighting::Gaussian { sigma: 1.5 },
            )
        }
    }

    /// `jet3`: degree-3 tangent jet on the 2-ring, Gaussian weights `σ = 1.5`, fallbacks on
    /// (fewer than 12 points, `κρ > 2.5`).
    pub fn jet3() -> Self {
        Self {
            fallbacks: true,
            min_points: 12,
            ..Self::base(
                PatchKind::TangentJet { degree: 3 },
                StencilPolicy::TwoRing,
                RowWeighting::Gaussian { sigma: 1.5 },
            )
        }
    }

    /// `quadric`: the log-map quadric on the 2-ring with Gaussian weights `σ = 1` (the
    /// previous default, now with the averaged scale `r̃`).
    pub fn quadric() -> Self {
        Self::base(
            PatchKind::LogMapQuadric,
            StencilPolicy::TwoRing,
            RowWeighting::Gaussian { sigma: 1.0 },
        )
    }

    /// `paper`: the paper's fit, the log-map quadric on the 1-ring, unweighted.
    pub fn paper() -> Self {
        Self::base(
            PatchKind::LogMapQuadric,
            StencilPolicy::OneRing,
            RowWeighting::Uniform,
        )
    }

    /// These options with another patch.
    #[must_use]
    pub fn with_patch(mut self, patch: PatchKind) -> Self {
        self.patch = patch;
        self
    }

    /// These options with another stencil policy.
    #[must_use]
    pub fn with_stencil(mut self, stencil: StencilPolicy) -> Self {
        self.stencil = stencil;
        self
    }

    /// These options with another row weighting.
    #[must_use]
    pub fn with_weighting(mut self, weighting: RowWeighting) -> Self {
        self.weighting = weighting;
        self
    }

    /// These options with the fallbacks of the jets on or off.
    #[must_use]
    pub fn with_fallbacks(mut self, fallbacks: bool) -> Self {
        self.fallbacks = fallbacks;
        self
    }

    /// These options with another minimum stencil size for jets of degree ≥ 3.
    #[must_use]
    pub fn with_min_points(mut self, min_points: usize) -> Self {
        self.min_points = min_points;
        self
    }

    /// These options with another curvature-extent threshold.
    #[must_use]
    pub fn with_max_kappa_rho(mut self, max_kappa_rho: f64) -> Self {
        self.max_kappa_rho = max_kappa_rho;
        self
    }

    /// These options with another [`StencilPolicy::Auto`] row minimum.
    #[must_use]
    pub fn with_min_rows(mut self, min_rows: usize) -> Self {
        self.min_rows = min_rows;
        self
    }

    /// These options with another [`StencilPolicy::Auto`] condition limit.
    #[must_use]
    pub fn with_max_condition(mut self, max_condition: f64) -> Self {
        self.max_condition = max_condition;
        self
    }

    /// These options with another SVD rank tolerance.
    #[must_use]
    pub fn with_rank_tolerance(mut self, rank_tolerance: f64) -> Self {
        self.rank_tolerance = rank_tolerance;
        self
    }

    /// These options with another stencil cap.
    #[must_use]
    pub fn with_max_stencil_points(mut self, max_stencil_points: usize) -> Self {
        self.max_stencil_points = max_stencil_points;
        self
    }

    /// These options with another parallelism.
    #[must_use]
    pub fn with_parallelism(mut self, parallelism: Parallelism) -> Self {
        self.parallelism = parallelism;
        self
    }

    /// The preset these options are, if they are one exactly.
    pub fn preset(&self) -> Option<FitPreset> {
        FitPreset::ALL
            .into_iter()
            .find(|p| p.options().with_parallelism(self.parallelism) == *self)
    }

    /// Checks the combination of options.
    ///
    /// # Errors
    /// [`FitError::InvalidOptions`] for a jet degree outside 2–4, a 3-ring log-map quadric
    /// (its chart places two rings), [`StencilPolicy::Auto`] with a jet, a Gaussian width that
    /// is not finite and positive, or a stencil cap below the number of unknowns.
    pub fn validate(&self) -> Result<(), FitError> {
        let invalid = |reason| Err(FitError::InvalidOptions { reason });
        match self.patch {
            PatchKind::TangentJet { degree } if !(2..=4).contains(&degree) => {
                return invalid("the degree of a tangent jet must be 2, 3 or 4");
            }
            PatchKind::TangentJet { .. } if self.stencil == StencilPolicy::Auto => {
                return invalid("StencilPolicy::Auto applies to the log-map quadric only");
            }
            PatchKind::LogMapQuadric if self.stencil == StencilPolicy::ThreeRing => {
                return invalid("the log-map quadric supports 1- and 2-ring stencils");
            }
            _ => {}
        }
        if let RowWeighting::Gaussian { sigma } = self.weighting
            && !(sigma.is_finite() && sigma > 0.0)
        {
            return invalid("the Gaussian width sigma must be finite and positive");
        }
        if self.max_stencil_points < self.patch.n_coefficients() {
            return invalid("the stencil cap must be at least the number of unknowns");
        }
        if self.max_kappa_rho.is_nan()
            || self.max_kappa_rho <= 0.0
            || !self.rank_tolerance.is_finite()
        {
            return invalid("max_kappa_rho must be positive and rank_tolerance finite");
        }
        Ok(())
    }
}

/// The named presets, spelled as the `dg` command names them (`--fit NAME`).
///
/// | name | patch | stencil | weights | fallbacks |
/// |---|---|---|---|---|
/// | `jet4` (default) | degree-4 tangent jet | 3-ring | Gaussian σ = 1.5 | yes |
/// | `jet3` | degree-3 tangent jet | 2-ring | Gaussian σ = 1.5 | yes |
/// | `quadric` | log-map quadric | 2-ring | Gaussian σ = 1 | — |
/// | `paper` | log-map quadric | 1-ring | uniform | — |
///
/// ```
/// use mesh_fit::FitPreset;
/// for p in FitPreset::ALL {
///     assert_eq!(p.name().parse::<FitPreset>()?, p);
///     assert_eq!(p.options().preset(), Some(p));
/// }
/// assert!("jet5".parse::<FitPreset>().is_err());
/// # Ok::<(), mesh_fit::FitError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum FitPreset {
    /// [`FitOptions::jet4`].
    #[default]
    Jet4,
    /// [`FitOptions::jet3`].
    Jet3,
    /// [`FitOptions::quadric`].
    Quadric,
    /// [`FitOptions::paper`].
    Paper,
}

impl FitPreset {
    /// Every preset, the default first.
    pub const ALL: [Self; 4] = [Self::Jet4, Self::Jet3, Self::Quadric, Self::Paper];

    /// The name (`jet4`, `jet3`, `quadric`, `paper`).
    pub fn name(&self) -> &'static str {
        match self {
            Self::Jet4 => "jet4",
            Self::Jet3 => "jet3",
            Self::Quadric => "quadric",
            Self::Paper => "paper",
        }
    }

    /// The options of the preset.
    pub fn options(&self) -> FitOptions {
        match self {
            Self::Jet4 => FitOptions::jet4(),
            Self::Jet3 => FitOptions::jet3(),
            Self::Quadric => FitOptions::quadric(),
            Self::Paper => FitOptions::paper(),
        }
    }
}

impl fmt::Display for FitPreset {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for FitPreset {
    type Err = FitError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::ALL
            .into_iter()
            .find(|p| p.name() == s)
            .ok_or_else(|| FitError::UnknownPreset { name: s.to_owned() })
    }
}
