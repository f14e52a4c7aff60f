//! The owning pipeline: a mesh, its vertex fits and its corner table, ready to answer.

use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};

use dg_core::{Real, Vector3};
use dg_mesh::{SurfacePoint, TriMesh};
use mesh_blend::{FaceCorners, SurfaceEvaluator};
use mesh_fit::MeshFit;

use crate::error::SurfaceError;
use crate::input_map::InputMap;
use crate::options::SurfaceOptions;
use crate::points::FacePoint;

/// A triangle mesh fitted once and ready to answer: curvature at vertices and at any point,
/// fields and their operators, geodesic distances, sparse operator matrices.
///
/// It owns everything it needs, so a function can build one and return it. Every answer is
/// in the input's indexing: one row per input vertex, faces as the input listed them.
///
/// ```
/// use nearly_smooth::{FacePoint, Surface, SurfaceOptions};
/// let sphere = nearly_smooth::mesh::generators::icosphere::<f64>(3, 1.0)?;
/// let positions: Vec<[f64; 3]> = sphere.positions().iter().map(|p| [p.x, p.y, p.z]).collect();
/// let faces: Vec<[i64; 3]> = sphere.faces().iter().map(|f| f.map(i64::from)).collect();
/// let surface = Surface::from_arrays(&positions, &faces, &SurfaceOptions::default())?;
/// let c = surface.vertex_curvature();
/// assert!(c.failed.is_empty() && c.gaussian.iter().all(|k| (k - 1.0).abs() < 0.02));
/// let at = surface.curvature_at(&[FacePoint::new(7, [0.2, 0.3, 0.5])])?;
/// assert!((at.mean[0] - 1.0).abs() < 0.02);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone)]
pub struct Surface<T: Real> {
    mesh: TriMesh<T>,
    fit: MeshFit<T>,
    corners: FaceCorners<T>,
    input: InputMap,
    options: SurfaceOptions,
    id: u64,
}

/// Tells fields of one surface from those of another.
static NEXT_ID: AtomicU64 = AtomicU64::new(0);

impl<T: Real> Surface<T> {
    /// Fits `mesh` as it is.
    ///
    /// # Errors
    /// [`SurfaceError::Fit`] for invalid fit options, [`SurfaceError::Blend`] if the corner
    /// table cannot be built.
    pub fn from_mesh(mesh: TriMesh<T>, options: &SurfaceOptions) -> Result<Self, SurfaceError> {
        let input = InputMap::identity(&mesh);
        Self::fitted(mesh, input, options)
    }

    /// Builds the mesh from plain arrays (any integer index type) and fits it.
    ///
    /// # Errors
    /// [`SurfaceError::Mesh`] if the arrays are not a valid manifold triangle mesh (indices
    /// out of range or negative, non-finite coordinates, …); as [`Surface::from_mesh`].
    pub fn from_arrays<I>(
        positions: &[[T; 3]],
        faces: &[[I; 3]],
        options: &SurfaceOptions,
    ) -> Result<Self, SurfaceError>
    where
        I: Copy + TryInto<u32>,
    {
        let faces = faces
            .iter()
            .enumerate()
            .map(|(f, face)| {
                let mut out = [0u32; 3];
                for (o, &i) in out.iter_mut().zip(face) {
                    *o = i
                        .try_into()
                        .map_err(|_| SurfaceError::BadIndex { face: f })?;
                }
                Ok(out)
            })
            .collect::<Result<Vec<_>, SurfaceError>>()?;
        let positions = positions
            .iter()
            .map(|p| Vector3::new(p[0], p[1], p[2]))
            .collect();
        Self::from_mesh(TriMesh::try_new(positions, faces)?, options)
    }

    /// Reads a mesh file (OBJ, PLY, OFF or STL, by extension) and fits it.
    ///
    /// # Errors
    /// [`SurfaceError::Io`] if the file cannot be read or parsed; as [`Surface::from_mesh`].
    pub fn open(path: impl AsRef<Path>, options: &SurfaceOptions) -> Result<Self, SurfaceError> {
        let loaded = dg_mesh::io::read_mesh::<T>(path)?;
        Self::from_mesh(loaded.mesh, options)
    }

    fn fitted(
        mesh: TriMesh<T>,
        input: InputMap,
        options: &SurfaceOptions,
    ) -> Result<Self, SurfaceError> {
        let fit = mesh_fit::fit_mesh_with(&mesh, &options.fit_options())?;
        let corners = FaceCorners::from_patches(&mesh, fit.patches(), fit.polar())?;
        Ok(Self {
            mesh,
            fit,
            corners,
            input,
            options: *options,
            id: NEXT_ID.fetch_add(1, Ordering::Relaxed),
        })
    }

    /// The mesh the surface computes on.
    pub fn mesh(&self) -> &TriMesh<T> {
        &self.mesh
    }

    /// The vertex fits (patches, per-vertex reports, fallbacks).
    pub fn fit(&self) -> &MeshFit<T> {
        &self.fit
    }

    /// The options the surface was built with.
    pub fn options(&self) -> &SurfaceOptions {
        &self.options
    }

    /// Vertices of the input (the length of every per-vertex answer).
    pub fn n_vertices(&self) -> usize {
        self.input.n_vertices()
    }

    /// Faces of the input (the range of [`FacePoint::face`]).
    pub fn n_faces(&self) -> usize {
        self.input.n_faces()
    }

    pub(crate) fn input(&self) -> &InputMap {
        &self.input
    }

    pub(crate) fn id(&self) -> u64 {
        self.id
    }

    /// The blended (or linear) evaluator over the fitted patches.
    pub(crate) fn evaluator(&self) -> Result<SurfaceEvaluator<'_, T>, SurfaceError> {
        Ok(SurfaceEvaluator::try_new(
            &self.mesh,
            &self.corners,
            self.fit.patches(),
            self.options.method,
        )?)
    }

    /// Input points as mesh points, checked.
    pub(crate) fn mesh_points(
        &self,
        points: &[FacePoint<T>],
    ) -> Result<Vec<SurfacePoint<T>>, SurfaceError> {
        points
            .iter()
            .map(|p| self.input.mesh_point(&self.mesh, p))
            .collect()
    }
}

/// A 3-vector as a plain array.
pub(crate) fn array3<T: Real>(v: &Vector3<T>) -> [T; 3] {
    [v.x, v.y, v.z]
}
