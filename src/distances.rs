//! Exact geodesic distances on the surface's mesh, per input vertex or as a field.

use dg_core::Real;
use dg_geodesic::{GeodesicOptions, GeodesicSolver, GeodesicSource};

use crate::error::SurfaceError;
use crate::field::Field;
use crate::points::Source;
use crate::surface::Surface;

impl<T: Real> Surface<T> {
    /// Exact polyhedral geodesic distance from the nearest source to every input vertex
    /// (`+∞` where no source is reachable, e.g. on another connected component; NaN for an
    /// input vertex that is on no face). Computed on the mesh alone: it never fits the surface,
    /// and works on a surface whose fit fails. One propagation runs with the surface's
    /// [`parallelism`](crate::SurfaceOptions::parallelism) (the same distances bit for bit
    /// either way).
    ///
    /// # Errors
    /// [`SurfaceError::VertexOutOfRange`] / [`SurfaceError::FaceOutOfRange`] /
    /// [`SurfaceError::Mesh`] for a source that is not on the surface;
    /// [`SurfaceError::Geodesic`] if the propagation fails (e.g. no source).
    pub fn geodesic_distances(&self, sources: &[Source<T>]) -> Result<Vec<T>, SurfaceError> {
        let sources = sources
            .iter()
            .map(|s| match s {
                Source::Vertex(v) => Ok(GeodesicSource::Vertex(self.input().mesh_vertex(*v)?)),
                Source::Point(p) => Ok(GeodesicSource::Point(
                    self.input().mesh_point(self.mesh(), p)?,
                )),
            })
            .collect::<Result<Vec<_>, SurfaceError>>()?;
        let parallelism = self.options().parallelism;
        let options = GeodesicOptions::default().with_parallelism(parallelism);
        let distances = GeodesicSolver::new_with(self.mesh(), parallelism)
            .distances_with(&sources, &options)?;
        Ok(self
            .input()
            .rows_to_input(distances, dg_core::lit(f64::NAN)))
    }

    /// The geodesic distance as a [`Field`], ready to evaluate (its gradient has unit length
    /// away from the sources and the cut locus). Vertices that no source reaches have the
    /// value `+∞`, so points whose stencils see them evaluate to NaN rows.
    ///
    /// # Errors
    /// As [`Surface::geodesic_distances`], then as [`Surface::field`] (the field needs the
    /// fit, the distances do not).
    pub fn geodesic_field(&self, sources: &[Source<T>]) -> Result<Field<T>, SurfaceError> {
        let distances = self.geodesic_distances(sources)?;
        self.field(&distances)
    }
}
