//! The owning pipeline: a mesh, its vertex fits and its corner table (computed on first use),
//! ready to answer.

use std::path::Path;
use std::sync::OnceLock;
use std::sync::atomic::{AtomicU64, Ordering};

use dg_core::{Real, Vector3};
use dg_mesh::repair::{PolygonSoup, RepairMaps, RepairReport};
use dg_mesh::{SurfacePoint, TriMesh};
use mesh_blend::{BlendError, FaceCorners, SurfaceEvaluator};
use mesh_fit::{FitError, MeshFit};

use crate::error::SurfaceError;
use crate::input_map::InputMap;
use crate::options::SurfaceOptions;
use crate::points::FacePoint;

/// A triangle mesh fitted once and ready to answer: curvature at vertices and at any point,
/// fields and their operators, geodesic distances, sparse operator matrices.
///
/// The vertex fits and the corner table of the blend are computed on the first call that needs
/// them ([`Surface::fit`], [`Surface::corners`], curvature, fields, matrices) and kept; a
/// surface asked only for its mesh, its repair or geodesic distances never fits. A fit that
/// fails (e.g. invalid [`SurfaceOptions::fit`]) is kept as well: every call that needs it
/// returns the same [`SurfaceError::Fit`] / [`SurfaceError::Blend`], and the calls that do
/// not need it keep working. Calls from several threads before the first fit has finished may
/// each compute it (the results are the same; one is kept).
///
/// It owns everything it needs, so a function can build one and return it. Arrays and files
/// are repaired first (welding, triangulating polygons inside themselves, dropping degenerate
/// and duplicate faces, orienting, splitting non-manifold vertices: `dg_mesh::repair`), and
/// every answer is in the input's indexing: one row per input vertex (welded duplicates get
/// the row of their common vertex, a split vertex the row of its primary copy, a vertex on no
/// face a NaN row), faces as the input listed them (polygons as their triangles, in order).
///
/// ```
/// use nearly_smooth::{FacePoint, Surface, SurfaceOptions};
/// let sphere = nearly_smooth::mesh::generators::icosphere::<f64>(3, 1.0)?;
/// let positions: Vec<[f64; 3]> = sphere.positions().iter().map(|p| [p.x, p.y, p.z]).collect();
/// let faces: Vec<[i64; 3]> = sphere.faces().iter().map(|f| f.map(i64::from)).collect();
/// let surface = Surface::from_arrays(&positions, &faces, &SurfaceOptions::default())?;
/// let c = surface.vertex_curvature()?;
/// assert!(c.failed.is_empty() && c.gaussian.iter().all(|k| (k - 1.0).abs() < 0.02));
/// let at = surface.curvature_at(&[FacePoint::new(7, [0.2, 0.3, 0.5])])?;
/// assert!((at.mean[0] - 1.0).abs() < 0.02);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone)]
pub struct Surface<T: Real> {
    mesh: TriMesh<T>,
    fitted: OnceLock<Result<Fitted<T>, FitFailure>>,
    input: InputMap,
    report: Option<RepairReport>,
    options: SurfaceOptions,
    id: u64,
}

/// The vertex fits and the corner table built on them.
#[derive(Debug, Clone)]
struct Fitted<T: Real> {
    fit: MeshFit<T>,
    corners: FaceCorners<T>,
}

/// Why the fit could not be computed (kept, and returned by every call that needs it).
#[derive(Debug, Clone)]
enum FitFailure {
    Fit(FitError),
    Blend(BlendError),
}

impl From<FitFailure> for SurfaceError {
    fn from(e: FitFailure) -> Self {
        match e {
            FitFailure::Fit(e) => SurfaceError::Fit(e),
            FitFailure::Blend(e) => SurfaceError::Blend(e),
        }
    }
}

impl<T: Real> Fitted<T> {
    fn compute(mesh: &TriMesh<T>, options: &SurfaceOptions) -> Result<Self, FitFailure> {
        let fit = mesh_fit::fit_mesh_with(mesh, &options.fit_options()).map_err(FitFailure::Fit)?;
        let corners = FaceCorners::from_patches(mesh, fit.patches(), fit.polar())
            .map_err(FitFailure::Blend)?;
        Ok(Self { fit, corners })
    }
}

/// Tells fields of one surface from those of another.
static NEXT_ID: AtomicU64 = AtomicU64::new(0);

impl<T: Real> Surface<T> {
    /// The surface of `mesh` as it is (fitted on first use).
    ///
    /// # Errors
    /// None at present (the fit, and its errors, come on first use); the `Result` leaves room
    /// for checks of the mesh.
    pub fn from_mesh(mesh: TriMesh<T>, options: &SurfaceOptions) -> Result<Self, SurfaceError> {
        let input = InputMap::identity(&mesh);
        Ok(Self::unfitted(mesh, input, None, options))
    }

    /// Repairs a polygon soup (fitted on first use).
    ///
    /// # Errors
    /// [`SurfaceError::Repair`] if the soup cannot be repaired (or needs repair in strict
    /// mode).
    pub fn from_soup(soup: PolygonSoup<T>, options: &SurfaceOptions) -> Result<Self, SurfaceError> {
        let repair = options.repair.with_parallelism(options.parallelism);
        let repaired = dg_mesh::repair::repair(soup, &repair)?;
        Ok(Self::unfitted(
            repaired.mesh,
            InputMap::Repaired(Box::new(repaired.maps)),
            Some(repaired.report),
            options,
        ))
    }

    /// Builds a mesh from plain arrays (any integer index type) and repairs it (fitted on
    /// first use).
    ///
    /// # Errors
    /// [`SurfaceError::BadIndex`] for a negative or huge index; [`SurfaceError::Repair`] if
    /// the arrays cannot be repaired (indices out of range, non-finite coordinates, nothing
    /// but degenerate faces, …).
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
        Self::from_soup(PolygonSoup::from_triangles(positions, &faces), options)
    }

    /// Reads a mesh file (OBJ, PLY, OFF or STL, by extension) and repairs it (fitted on first
    /// use).
    ///
    /// # Errors
    /// [`SurfaceError::Io`] if the file cannot be read, parsed or repaired.
    pub fn open(path: impl AsRef<Path>, options: &SurfaceOptions) -> Result<Self, SurfaceError> {
        let file = dg_mesh::io::read_mesh_repaired::<T>(path, &options.repair)?;
        let repaired = file.repaired;
        Ok(Self::unfitted(
            repaired.mesh,
            InputMap::Repaired(Box::new(repaired.maps)),
            Some(repaired.report),
            options,
        ))
    }

    fn unfitted(
        mesh: TriMesh<T>,
        input: InputMap,
        report: Option<RepairReport>,
        options: &SurfaceOptions,
    ) -> Self {
        Self {
            mesh,
            fitted: OnceLock::new(),
            input,
            report,
            options: *options,
            id: NEXT_ID.fetch_add(1, Ordering::Relaxed),
        }
    }

    /// The fit and corner table, computed on the first call. The computation runs outside the
    /// cell's lock (so a rayon task that needs the fit while another one computes it computes
    /// it too instead of waiting on itself); the first result stored is kept.
    fn fitted(&self) -> Result<&Fitted<T>, SurfaceError> {
        let state = match self.fitted.get() {
            Some(state) => state,
            None => {
                let state = Fitted::compute(&self.mesh, &self.options);
                self.fitted.get_or_init(|| state)
            }
        };
        state.as_ref().map_err(|e| e.clone().into())
    }

    /// The mesh the surface computes on.
    pub fn mesh(&self) -> &TriMesh<T> {
        &self.mesh
    }

    /// Whether the fit has been computed (or has failed) already.
    pub fn is_fitted(&self) -> bool {
        self.fitted.get().is_some()
    }

    /// The vertex fits (patches, per-vertex reports, fallbacks), computed on the first call.
    ///
    /// # Errors
    /// [`SurfaceError::Fit`] for invalid fit options, [`SurfaceError::Blend`] if the corner
    /// table cannot be built on the fit (the same error on every call).
    pub fn fit(&self) -> Result<&MeshFit<T>, SurfaceError> {
        Ok(&self.fitted()?.fit)
    }

    /// The corner table of the blend: every face's corners in the domains of the fit (computed
    /// with the fit).
    ///
    /// # Errors
    /// As [`Surface::fit`].
    pub fn corners(&self) -> Result<&FaceCorners<T>, SurfaceError> {
        Ok(&self.fitted()?.corners)
    }

    /// What repair did to the input (`None` for [`Surface::from_mesh`]; empty when the input
    /// was a valid manifold mesh already).
    pub fn repair_report(&self) -> Option<&RepairReport> {
        self.report.as_ref()
    }

    /// The maps between the input and [`Surface::mesh`] (`None` for [`Surface::from_mesh`],
    /// where they are the identity).
    pub fn repair_maps(&self) -> Option<&RepairMaps> {
        match &self.input {
            InputMap::Identity { .. } => None,
            InputMap::Repaired(maps) => Some(maps),
        }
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
        let fitted = self.fitted()?;
        Ok(SurfaceEvaluator::try_new(
            &self.mesh,
            &fitted.corners,
            fitted.fit.patches(),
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
