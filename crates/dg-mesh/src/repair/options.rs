//! [`RepairOptions`]: what [`repair`](super::repair) may do.

use dg_core::Parallelism;

/// How coincident vertices are welded.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[non_exhaustive]
pub enum Weld {
    /// Vertices with exactly equal coordinates (`-0.0 == +0.0`) become one (the default).
    #[default]
    Exact,
    /// Vertices closer than `rel · d` (3D distance, `d` the bounding-box diagonal of the soup)
    /// to an earlier kept vertex become that vertex. Greedy in input order: a vertex joins the
    /// first earlier representative within the tolerance, so a welded class has diameter at
    /// most `2 rel d` and no chain of small steps merges far-apart points.
    Relative(f64),
    /// No welding.
    None,
}

/// What to do with a component that cannot be oriented consistently (a Möbius strip).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum NonOrientable {
    /// Cut the edges where the orientation propagated from the component's first face
    /// conflicts (breadth-first order), leaving an orientable surface with more boundary
    /// (the default).
    #[default]
    Cut,
    /// Refuse with [`RepairError::NonOrientable`](super::RepairError::NonOrientable).
    Refuse,
}

/// Polygons with more corners than this that are not convex are refused (ear clipping is
/// quadratic in the worst case); convex polygons of any size are fan-triangulated in linear
/// time.
pub const DEFAULT_MAX_EAR_CLIPPING_CORNERS: usize = 20_000;

/// Options of [`repair`](super::repair), built in the workspace's builder style:
/// `RepairOptions::default().with_weld_tolerance(1e-6)`.
///
/// ```
/// use dg_mesh::{RepairOptions, Weld};
/// let o = RepairOptions::default().with_weld_tolerance(1e-6);
/// assert_eq!(o.weld, Weld::Relative(1e-6));
/// assert!(RepairOptions::strict().strict);
/// assert_eq!(RepairOptions::default().without_weld().weld, Weld::None);
/// let one_thread = RepairOptions::default().with_parallelism(dg_core::Parallelism::Sequential);
/// assert!(!one_thread.parallelism.is_parallel());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct RepairOptions {
    /// Welding of coincident vertices (default [`Weld::Exact`]).
    pub weld: Weld,
    /// Refuse any repair instead of doing it: the first defect found is returned as
    /// [`RepairError::Refused`](super::RepairError::Refused) (or `NonOrientable`).
    /// Triangulating polygons and dropping unreferenced vertices are not defects and are
    /// still done. Default `false`.
    pub strict: bool,
    /// Non-orientable components: cut (default) or refuse.
    pub non_orientable: NonOrientable,
    /// Largest non-convex polygon triangulated by ear clipping (default
    /// [`DEFAULT_MAX_EAR_CLIPPING_CORNERS`]).
    pub max_ear_clipping_corners: usize,
    /// Rayon or the calling thread for the exact weld (default rayon); the result is
    /// identical either way. The other steps run on the calling thread.
    pub parallelism: Parallelism,
}

impl Default for RepairOptions {
    fn default() -> Self {
        RepairOptions {
            weld: Weld::Exact,
            strict: false,
            non_orientable: NonOrientable::Cut,
            max_ear_clipping_corners: DEFAULT_MAX_EAR_CLIPPING_CORNERS,
            parallelism: Parallelism::default(),
        }
    }
}

impl RepairOptions {
    /// The strict preset: refuse every repair, name the defect.
    pub fn strict() -> Self {
        Self::default().with_strict(true)
    }

    /// Sets [`weld`](Self::weld).
    #[must_use]
    pub fn with_weld(mut self, weld: Weld) -> Self {
        self.weld = weld;
        self
    }

    /// Welds vertices within `rel` times the bounding-box diagonal ([`Weld::Relative`]).
    #[must_use]
    pub fn with_weld_tolerance(self, rel: f64) -> Self {
        self.with_weld(Weld::Relative(rel))
    }

    /// No welding ([`Weld::None`]).
    #[must_use]
    pub fn without_weld(self) -> Self {
        self.with_weld(Weld::None)
    }

    /// Sets [`strict`](Self::strict).
    #[must_use]
    pub fn with_strict(mut self, strict: bool) -> Self {
        self.strict = strict;
        self
    }

    /// Sets [`non_orientable`](Self::non_orientable).
    #[must_use]
    pub fn with_non_orientable(mut self, policy: NonOrientable) -> Self {
        self.non_orientable = policy;
        self
    }

    /// Sets [`max_ear_clipping_corners`](Self::max_ear_clipping_corners).
    #[must_use]
    pub fn with_max_ear_clipping_corners(mut self, corners: usize) -> Self {
        self.max_ear_clipping_corners = corners;
        self
    }

    /// Sets [`parallelism`](Self::parallelism).
    #[must_use]
    pub fn with_parallelism(mut self, parallelism: Parallelism) -> Self {
        self.parallelism = parallelism;
        self
    }
}
