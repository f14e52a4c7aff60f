//! Curvature at the vertices and at any point, as plain arrays.

use dg_core::{Real, lit};
use mesh_blend::PointGeometry;

use crate::error::SurfaceError;
use crate::points::FacePoint;
use crate::surface::{Surface, array3};

/// Curvature quantities at a list of places (the input vertices, or points), one row per
/// place; the rows listed in `failed` are NaN (a vertex whose fit failed, a point whose
/// blended patch is degenerate, an input vertex on no face).
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Curvatures<T> {
    /// The point on the surface (the vertex itself at vertices; on the blended patch at
    /// points).
    pub position: Vec<[T; 3]>,
    /// Unit normal, oriented like the faces.
    pub normal: Vec<[T; 3]>,
    /// Gaussian curvature `K`.
    pub gaussian: Vec<T>,
    /// Mean curvature `H` (positive on a sphere with outward normals).
    pub mean: Vec<T>,
    /// Larger principal curvature.
    pub k1: Vec<T>,
    /// Smaller principal curvature.
    pub k2: Vec<T>,
    /// Unit principal direction of `k1`.
    pub d1: Vec<[T; 3]>,
    /// Unit principal direction of `k2` (`normal × d1`).
    pub d2: Vec<[T; 3]>,
    /// Rows without a value, increasing.
    pub failed: Vec<usize>,
}

/// One row of [`Curvatures`].
#[derive(Clone, Copy)]
struct Row<T> {
    position: [T; 3],
    normal: [T; 3],
    gaussian: T,
    mean: T,
    k1: T,
    k2: T,
    d1: [T; 3],
    d2: [T; 3],
}

impl<T: Real> Row<T> {
    fn nan() -> Self {
        let n = lit::<T>(f64::NAN);
        Self {
            position: [n; 3],
            normal: [n; 3],
            gaussian: n,
            mean: n,
            k1: n,
            k2: n,
            d1: [n; 3],
            d2: [n; 3],
        }
    }

    fn of(g: &PointGeometry<T>) -> Self {
        let c = &g.curvature;
        Self {
            position: array3(&g.position),
            normal: array3(&g.normal),
            gaussian: c.gaussian,
            mean: c.mean,
            k1: c.principal.k1,
            k2: c.principal.k2,
            d1: array3(&c.principal.d1),
            d2: array3(&c.principal.d2),
        }
    }
}

impl<T: Real> Curvatures<T> {
    fn from_rows(rows: impl ExactSizeIterator<Item = Option<Row<T>>>) -> Self {
        let n = rows.len();
        let mut out = Self {
            position: Vec::with_capacity(n),
            normal: Vec::with_capacity(n),
            gaussian: Vec::with_capacity(n),
            mean: Vec::with_capacity(n),
            k1: Vec::with_capacity(n),
            k2: Vec::with_capacity(n),
            d1: Vec::with_capacity(n),
            d2: Vec::with_capacity(n),
            failed: Vec::new(),
        };
        for (i, row) in rows.enumerate() {
            let r = row.unwrap_or_else(|| {
                out.failed.push(i);
                Row::nan()
            });
            out.position.push(r.position);
            out.normal.push(r.normal);
            out.gaussian.push(r.gaussian);
            out.mean.push(r.mean);
            out.k1.push(r.k1);
            out.k2.push(r.k2);
            out.d1.push(r.d1);
            out.d2.push(r.d2);
        }
        out
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.gaussian.len()
    }

    /// Whether there are no rows.
    pub fn is_empty(&self) -> bool {
        self.gaussian.is_empty()
    }
}

impl<T: Real> Surface<T> {
    /// Curvature of the fitted patch at every input vertex.
    ///
    /// # Errors
    /// As [`Surface::fit`] (the fit is computed on first use).
    pub fn vertex_curvature(&self) -> Result<Curvatures<T>, SurfaceError> {
        let c = self.fit()?.vertex_curvatures();
        let positions = self.mesh().positions();
        let rows: Vec<Option<Row<T>>> = (0..c.gaussian.len())
            .map(|i| {
                c.gaussian[i].is_finite().then(|| Row {
                    position: array3(&positions[i]),
                    normal: array3(&c.normal[i]),
                    gaussian: c.gaussian[i],
                    mean: c.mean[i],
                    k1: c.k1[i],
                    k2: c.k2[i],
                    d1: array3(&c.d1[i]),
                    d2: array3(&c.d2[i]),
                })
            })
            .collect();
        Ok(Curvatures::from_rows(
            self.input().rows_to_input(rows, None).into_iter(),
        ))
    }

    /// Curvature of the blended surface at each point.
    ///
    /// # Errors
    /// [`SurfaceError::FaceOutOfRange`] for a point outside the input's faces;
    /// [`SurfaceError::Mesh`] for weights that are not barycentric; as [`Surface::fit`].
    pub fn curvature_at(&self, points: &[FacePoint<T>]) -> Result<Curvatures<T>, SurfaceError> {
        let points = self.mesh_points(points)?;
        let geometry = self
            .evaluator()?
            .geometry_batch(&points, self.options().parallelism);
        Ok(Curvatures::from_rows(
            geometry.iter().map(|g| g.as_ref().ok().map(Row::of)),
        ))
    }
}
