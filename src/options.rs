//! How a [`Surface`](crate::Surface) is fitted and evaluated.

use dg_core::Parallelism;
use dg_mesh::repair::RepairOptions;
use mesh_blend::Method;
use mesh_fit::{FitOptions, FitPreset};

/// Options of a [`Surface`](crate::Surface), built in the workspace's builder style:
///
/// ```
/// use nearly_smooth::{FitPreset, SurfaceOptions};
/// let options = SurfaceOptions::default().with_preset(FitPreset::Quadric);
/// assert_eq!(options.fit.preset(), Some(FitPreset::Quadric));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct SurfaceOptions {
    /// How arrays and files are repaired into a manifold mesh (default: exact welding, every
    /// repair allowed; [`RepairOptions::strict`] refuses instead; their parallelism is
    /// replaced by [`parallelism`](Self::parallelism)). Not used by
    /// [`Surface::from_mesh`](crate::Surface::from_mesh), whose mesh is valid already.
    pub repair: RepairOptions,
    /// The vertex fits (default: the `jet4` preset). Their own parallelism is replaced by
    /// [`parallelism`](Self::parallelism).
    pub fit: FitOptions,
    /// The evaluation at points (default: [`Method::Smooth`], the blended patches).
    pub method: Method,
    /// Whole-mesh work with rayon (the default) or sequentially; the results are the same.
    pub parallelism: Parallelism,
}

impl Default for SurfaceOptions {
    /// Repair with exact welding, the `jet4` fit, the blended (smooth) operators, in parallel.
    fn default() -> Self {
        Self {
            repair: RepairOptions::default(),
            fit: FitOptions::default(),
            method: Method::Smooth,
            parallelism: Parallelism::Rayon,
        }
    }
}

impl SurfaceOptions {
    /// Repairs arrays and files with these options.
    #[must_use]
    pub fn with_repair(mut self, repair: RepairOptions) -> Self {
        self.repair = repair;
        self
    }

    /// Fits with a named preset (`jet4` by default; [`FitPreset::ALL`] lists them, and
    /// `"quadric".parse::<FitPreset>()` reads a name).
    #[must_use]
    pub fn with_preset(self, preset: FitPreset) -> Self {
        self.with_fit(preset.options())
    }

    /// Fits with these options (their parallelism is replaced by the surface's).
    #[must_use]
    pub fn with_fit(mut self, fit: FitOptions) -> Self {
        self.fit = fit;
        self
    }

    /// Evaluates points with the blended patches ([`Method::Smooth`], the default) or by
    /// linear interpolation of the vertex estimates ([`Method::Linear`], the baseline).
    #[must_use]
    pub fn with_method(mut self, method: Method) -> Self {
        self.method = method;
        self
    }

    /// Runs whole-mesh work with rayon (the default) or sequentially; the results are the same.
    #[must_use]
    pub fn with_parallelism(mut self, parallelism: Parallelism) -> Self {
        self.parallelism = parallelism;
        self
    }

    /// The fit options with the surface's parallelism.
    pub(crate) fn fit_options(&self) -> FitOptions {
        self.fit.with_parallelism(self.parallelism)
    }
}
