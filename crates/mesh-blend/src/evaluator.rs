//! The evaluator: one mesh, its corner coordinates and vertex quadrics, either method, one point
//! or many.

use dg_core::{FieldOperators, LocalField, OperatorError, Parallelism, Patch, Real, Vector3};
use dg_mesh::{SurfacePoint, TriMesh};
use rayon::prelude::*;

use crate::BlendError;
use crate::blend::{BlendedPoint, VertexPatch};
use crate::corners::FaceCorners;
use crate::frame::{PointGeometry, TriangleFrame};
use crate::linear::{LinearPoint, VertexEstimate};

/// Which estimator to evaluate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Method {
    /// The paper's blended quadrics (§4.2): smooth inside faces, continuous across edges.
    #[default]
    Smooth,
    /// The baseline: vertex estimates interpolated with barycentric weights (see
    /// [`LinearPoint`]).
    Linear,
}

/// The per-point work of either method, done once and reused for the geometry and any number of
/// fields.
#[derive(Debug, Clone, PartialEq)]
pub enum PointFrame<T: Real> {
    /// The blended patch.
    Smooth(BlendedPoint<T>),
    /// The linear baseline (boxed: it carries three vertex estimates, and keeping the enum
    /// small makes the blended path cheaper to move around).
    Linear(Box<LinearPoint<T>>),
}

impl<T: Real> PointFrame<T> {
    /// Position, normal, metric tensor and curvatures.
    ///
    /// # Errors
    /// Linear baseline only: [`BlendError::DegeneratePatch`] if the interpolated normal vanishes.
    pub fn geometry(&self) -> Result<PointGeometry<T>, BlendError> {
        match self {
            Self::Smooth(p) => Ok(p.geometry()),
            Self::Linear(p) => p.geometry(),
        }
    }

    /// Value, gradient, Hessian and Laplacian of a field given by one field patch per vertex
    /// (fitted in the vertex patches' domains).
    ///
    /// # Errors
    /// [`BlendError::LengthMismatch`] if `fields` does not cover the face's vertices;
    /// [`BlendError::NonFinite`] for a non-finite result.
    pub fn field<F: LocalField<T>>(&self, fields: &[F]) -> Result<FieldOperators<T>, BlendError> {
        match self {
            Self::Smooth(p) => p.field(fields),
            Self::Linear(p) => p.field(fields),
        }
    }

    /// Linear functionals of (value, ∇f_x, ∇f_y, ∇f_z, Δf) in the corner field coefficients:
    /// `w[c][o][0]` multiplies the corner's value, `w[c][o][1 + k]` its coefficient `k`
    /// ([`BlendedPoint::field_functionals`]).
    pub fn field_functionals(&self) -> [[[T; dg_core::MAX_MONOMIALS + 1]; 5]; 3] {
        match self {
            Self::Smooth(p) => p.field_functionals(),
            Self::Linear(p) => p.field_functionals(),
        }
    }

    /// The lengths of the three corners' field bases.
    pub(crate) fn field_basis_lens(&self) -> [usize; 3] {
        match self {
            Self::Smooth(p) => p.bases().map(|b| b.len()),
            Self::Linear(p) => p.bases.map(|b| b.len()),
        }
    }

    /// The face and weights of the point.
    pub fn location(&self) -> (dg_mesh::FaceId, [T; 3]) {
        match self {
            Self::Smooth(p) => (p.face, p.bary),
            Self::Linear(p) => (p.face, p.bary),
        }
    }

    /// The vertices of the point's face.
    pub fn vertices(&self) -> [dg_mesh::VertexId; 3] {
        match self {
            Self::Smooth(p) => p.vertices,
            Self::Linear(p) => p.vertices,
        }
    }
}

/// Geometry and field operators at one point.
#[derive(Debug, Clone, PartialEq)]
pub struct PointEvaluation<T: Real> {
    /// Shape quantities.
    pub geometry: PointGeometry<T>,
    /// One entry per field passed in, in order.
    pub fields: Vec<FieldOperators<T>>,
}

/// Evaluates the blended (or linear baseline) operators at surface points of one mesh.
///
/// Holds borrowed inputs (the mesh, the corner coordinate table, one vertex patch per vertex:
/// any [`VertexPatch`], by default the [`Patch`] of a mesh-fit preset) and cheap per-face /
/// per-vertex precomputations (triangle frames, vertex estimates for the baseline). Building
/// one for each [`Method`] over the same inputs is cheap.
#[derive(Debug, Clone)]
pub struct SurfaceEvaluator<'a, T: Real, P: VertexPatch<T> = Patch<T>> {
    mesh: &'a TriMesh<T>,
    corners: &'a FaceCorners<T>,
    quadrics: &'a [P],
    method: Method,
    frames: Vec<Option<TriangleFrame<T>>>,
    estimates: Vec<Result<VertexEstimate<T>, OperatorError>>,
}

impl<'a, T: Real, P: VertexPatch<T>> SurfaceEvaluator<'a, T, P> {
    /// An evaluator of `method` over `mesh` with corner coordinates `corners` (built from the
    /// domains the patches were fitted in, e.g. [`FaceCorners::from_patches`]) and one vertex
    /// patch per vertex.
    ///
    /// # Errors
    /// [`BlendError::LengthMismatch`] if `quadrics.len() != n_vertices`;
    /// [`BlendError::CornerTableMismatch`] if the table has another number of faces.
    pub fn try_new(
        mesh: &'a TriMesh<T>,
        corners: &'a FaceCorners<T>,
        quadrics: &'a [P],
        method: Method,
    ) -> Result<Self, BlendError> {
        if quadrics.len() != mesh.n_vertices() {
            return Err(BlendError::LengthMismatch {
                what: "quadrics",
                found: quadrics.len(),
                expected: mesh.n_vertices(),
            });
        }
        if corners.n_faces() != mesh.n_faces() {
            return Err(BlendError::CornerTableMismatch {
                found: corners.n_faces(),
                expected: mesh.n_faces(),
            });
        }
        let frames = (0..mesh.n_faces())
            .map(|f| TriangleFrame::of_face(mesh, dg_mesh::FaceId(f as u32)))
            .collect();
        let estimates = match method {
            Method::Smooth => Vec::new(),
            Method::Linear => quadrics.iter().map(VertexEstimate::try_new).collect(),
        };
        Ok(Self {
            mesh,
            corners,
            quadrics,
            method,
            frames,
            estimates,
        })
    }

    /// The method evaluated.
    pub fn method(&self) -> Method {
        self.method
    }

    /// The mesh.
    pub fn mesh(&self) -> &'a TriMesh<T> {
        self.mesh
    }

    /// The vertex patches.
    pub fn patches(&self) -> &'a [P] {
        self.quadrics
    }

    /// The per-point work at `p`: for [`Method::Smooth`] the three corner maps, the blended
    /// quadric and its metric data; for [`Method::Linear`] the corner estimates and rotations.
    ///
    /// # Errors
    /// [`BlendError::FaceOutOfRange`], [`BlendError::NonFinite`] weights,
    /// [`BlendError::DegenerateFace`], [`BlendError::DegenerateCorner`],
    /// [`BlendError::DegeneratePatch`] (blended patch or, for the baseline, a vertex quadric),
    /// [`BlendError::OppositeNormals`] (baseline).
    pub fn frame(&self, p: &SurfacePoint<T>) -> Result<PointFrame<T>, BlendError> {
        let face = p.face;
        if face.index() >= self.mesh.n_faces() {
            return Err(BlendError::FaceOutOfRange {
                face,
                n_faces: self.mesh.n_faces(),
            });
        }
        if p.bary.iter().any(|b| !b.is_finite()) {
            return Err(BlendError::NonFinite { face });
        }
        let frame = self.frames[face.index()].ok_or(BlendError::DegenerateFace { face })?;
        let vertices = self.mesh.face_vertices(face);
        let positions = self.mesh.face_positions(face);
        match self.method {
            Method::Smooth => BlendedPoint::build(
                face,
                vertices,
                p.bary,
                frame,
                self.corners.coords(face),
                positions,
                vertices.map(|v| &self.quadrics[v.index()]),
            )
            .map(PointFrame::Smooth),
            Method::Linear => {
                let mut estimates = [None; 3];
                for c in 0..3 {
                    estimates[c] = Some(
                        self.estimates[vertices[c].index()]
                            .map_err(|source| BlendError::DegeneratePatch { face, source })?,
                    );
                }
                LinearPoint::build(
                    face,
                    vertices,
                    p.bary,
                    frame,
                    positions,
                    estimates.map(|e| e.expect("filled above")),
                    vertices.map(|v| self.quadrics[v.index()].field_basis()),
                )
                .map(|p| PointFrame::Linear(Box::new(p)))
            }
        }
    }

    /// Position, normal, metric tensor and curvatures at `p`.
    ///
    /// # Errors
    /// As [`frame`](Self::frame) and [`PointFrame::geometry`].
    pub fn geometry(&self, p: &SurfacePoint<T>) -> Result<PointGeometry<T>, BlendError> {
        self.frame(p)?.geometry()
    }

    /// Geometry and the operators of every field in `fields` (each one quadratic per vertex)
    /// at `p`, from one [`PointFrame`].
    ///
    /// # Errors
    /// As [`frame`](Self::frame), [`PointFrame::geometry`] and [`PointFrame::field`];
    /// [`BlendError::LengthMismatch`] if a field is not one quadratic per vertex.
    pub fn evaluate<F: LocalField<T> + Sync>(
        &self,
        p: &SurfacePoint<T>,
        fields: &[&[F]],
    ) -> Result<PointEvaluation<T>, BlendError> {
        self.check_fields(fields)?;
        self.evaluate_unchecked(p, fields)
    }

    fn check_fields<F>(&self, fields: &[&[F]]) -> Result<(), BlendError> {
        for f in fields {
            if f.len() != self.mesh.n_vertices() {
                return Err(BlendError::LengthMismatch {
                    what: "field",
                    found: f.len(),
                    expected: self.mesh.n_vertices(),
                });
            }
        }
        Ok(())
    }

    fn evaluate_unchecked<F: LocalField<T> + Sync>(
        &self,
        p: &SurfacePoint<T>,
        fields: &[&[F]],
    ) -> Result<PointEvaluation<T>, BlendError> {
        let frame = self.frame(p)?;
        let geometry = frame.geometry()?;
        let mut out = Vec::with_capacity(fields.len());
        for f in fields {
            out.push(frame.field(f)?);
        }
        Ok(PointEvaluation {
            geometry,
            fields: out,
        })
    }

    /// [`frame`](Self::frame) at every point, one result per point.
    pub fn frames(
        &self,
        points: &[SurfacePoint<T>],
        parallelism: Parallelism,
    ) -> Vec<Result<PointFrame<T>, BlendError>> {
        map_points(points, parallelism, |p| self.frame(p))
    }

    /// [`geometry`](Self::geometry) at every point, one result per point.
    pub fn geometry_batch(
        &self,
        points: &[SurfacePoint<T>],
        parallelism: Parallelism,
    ) -> Vec<Result<PointGeometry<T>, BlendError>> {
        map_points(points, parallelism, |p| self.geometry(p))
    }

    /// [`evaluate`](Self::evaluate) at every point, one result per point (a degenerate point
    /// does not stop the others).
    ///
    /// Points sorted by face (as [`regular_samples`](crate::regular_samples) and
    /// [`poisson_disk_samples`](crate::poisson_disk_samples) return them) evaluate about twice
    /// as fast as randomly ordered ones on large meshes: the corner data of a face stay in cache.
    ///
    /// # Errors
    /// [`BlendError::LengthMismatch`] (for the whole batch) if a field is not one quadratic per
    /// vertex.
    pub fn evaluate_batch<F: LocalField<T> + Sync>(
        &self,
        points: &[SurfacePoint<T>],
        fields: &[&[F]],
        parallelism: Parallelism,
    ) -> Result<Vec<Result<PointEvaluation<T>, BlendError>>, BlendError> {
        self.check_fields(fields)?;
        Ok(map_points(points, parallelism, |p| {
            self.evaluate_unchecked(p, fields)
        }))
    }

    /// [`evaluate_batch`](Self::evaluate_batch) writing into `out` (cleared first), so that a
    /// caller evaluating many batches reuses one buffer instead of allocating per batch.
    ///
    /// # Errors
    /// As [`evaluate_batch`](Self::evaluate_batch).
    pub fn evaluate_batch_into<F: LocalField<T> + Sync>(
        &self,
        points: &[SurfacePoint<T>],
        fields: &[&[F]],
        parallelism: Parallelism,
        out: &mut Vec<Result<PointEvaluation<T>, BlendError>>,
    ) -> Result<(), BlendError> {
        self.check_fields(fields)?;
        out.clear();
        let f = |p: &SurfacePoint<T>| self.evaluate_unchecked(p, fields);
        match parallelism {
            Parallelism::Sequential => out.extend(points.iter().map(f)),
            Parallelism::Rayon => points
                .par_iter()
                .with_min_len(256)
                .map(f)
                .collect_into_vec(out),
        }
        Ok(())
    }

    /// The blended (or, for the baseline, interpolated) position at `p`: shorthand for
    /// `geometry(p)?.position`.
    ///
    /// # Errors
    /// As [`geometry`](Self::geometry).
    pub fn position(&self, p: &SurfacePoint<T>) -> Result<Vector3<T>, BlendError> {
        Ok(self.geometry(p)?.position)
    }
}

fn map_points<T, R, F>(points: &[SurfacePoint<T>], parallelism: Parallelism, f: F) -> Vec<R>
where
    T: Real,
    R: Send,
    F: Fn(&SurfacePoint<T>) -> R + Sync + Send,
{
    match parallelism {
        Parallelism::Sequential => points.iter().map(f).collect(),
        Parallelism::Rayon => points.par_iter().with_min_len(256).map(f).collect(),
    }
}
