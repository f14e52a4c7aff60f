//! Fitting stencils in the polar domain of a vertex, read from `dg_mesh::polar`.

use dg_core::{Real, Vector2, lit};
use dg_mesh::VertexId;
use dg_mesh::polar::PolarCoordinates;

use crate::FitError;

/// The stencil of one vertex: neighbour ids and their points in the vertex's parameter domain.
///
/// Scratch storage reused across vertices (no allocation per vertex in the hot loop).
#[derive(Debug, Clone, Default)]
pub(crate) struct Stencil<T: Real> {
    /// Stencil vertices: the 1-ring first (in fan order), then the 2-ring.
    pub vertices: Vec<VertexId>,
    /// Domain points, parallel to `vertices`.
    pub points: Vec<Vector2<T>>,
    /// Number of 1-ring entries at the front.
    pub n_one_ring: usize,
    /// Mean 1-ring domain radius `r̄`.
    pub mean_radius: T,
}

impl<T: Real> Stencil<T> {
    pub(crate) fn new() -> Self {
        Self {
            vertices: Vec::new(),
            points: Vec::new(),
            n_one_ring: 0,
            mean_radius: T::zero(),
        }
    }

    /// Fills the 1-ring of `v` from `polar` (replacing any previous content).
    ///
    /// # Errors
    /// [`FitError::IsolatedVertex`], [`FitError::DegenerateStencil`].
    pub(crate) fn load_one_ring(
        &mut self,
        polar: &PolarCoordinates<T>,
        v: VertexId,
    ) -> Result<(), FitError> {
        self.vertices.clear();
        self.points.clear();
        let ring = polar.one_ring(v);
        if ring.is_empty() {
            return Err(FitError::IsolatedVertex { vertex: v });
        }
        let mut sum = T::zero();
        for (w, u) in ring {
            self.vertices.push(*w);
            self.points.push(*u);
            sum += u.norm();
        }
        self.n_one_ring = ring.len();
        self.mean_radius = sum / lit(ring.len() as f64);
        if self.mean_radius.partial_cmp(&T::zero()) != Some(core::cmp::Ordering::Greater)
            || !self.mean_radius.is_finite()
        {
            return Err(FitError::DegenerateStencil { vertex: v });
        }
        Ok(())
    }

    /// Appends the unfolded 2-ring of `v` (`dg_mesh::polar`'s placement) to the 1-ring.
    pub(crate) fn extend_two_ring(&mut self, polar: &PolarCoordinates<T>, v: VertexId) {
        self.vertices.truncate(self.n_one_ring);
        self.points.truncate(self.n_one_ring);
        for (w, u) in polar.two_ring(v) {
            self.vertices.push(*w);
            self.points.push(*u);
        }
    }
}
