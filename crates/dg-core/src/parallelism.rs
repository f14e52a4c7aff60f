//! The one parallelism choice of the workspace.

/// Whether whole-mesh work runs on the rayon thread pool or on the calling thread.
///
/// Every options struct of the workspace that drives whole-mesh work has a `parallelism`
/// field (default [`Parallelism::Rayon`]) and a `with_parallelism` setter. The result is
/// **bit-identical** either way: work is split into independent pieces computed by the same
/// sequential code and combined in a fixed order. The number of rayon threads is the pool's
/// (`RAYON_NUM_THREADS`, or a pool the caller installs); it never changes a result.
///
/// ```
/// use dg_core::Parallelism;
/// assert_eq!(Parallelism::default(), Parallelism::Rayon);
/// assert!(Parallelism::Rayon.is_parallel());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Parallelism {
    /// Everything on the calling thread (the reference for determinism tests, and for callers
    /// that parallelise at a coarser level).
    Sequential,
    /// Pieces of the work spread over the rayon thread pool.
    #[default]
    Rayon,
}

impl Parallelism {
    /// Whether this is [`Parallelism::Rayon`].
    pub fn is_parallel(self) -> bool {
        self == Self::Rayon
    }
}
