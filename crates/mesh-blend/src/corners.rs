//! The polar coordinates of every face seen from each of its corners.
//!
//! Blending needs, for a point `p̄` with weights `(b_0, b_1, b_2)` in face `f`, its image in the
//! parameter domain of each corner `c`: `p̃_c = Σ_m b_m u_m^(c)`, where `u_m^(c)` is the polar
//! (discrete log-map) coordinate of face vertex `m` in the domain of corner `c` (and
//! `u_c^(c) = 0`). This is exactly the point map `p̃ = b_j u_j + b_k u_k` of the fit/blend
//! contract. [`FaceCorners`] stores these nine 2D vectors per face, so evaluation does not search
//! vertex fans.

use dg_core::{Patch, Real, Vector2};
use dg_mesh::polar::PolarCoordinates;
use dg_mesh::{FaceId, SurfacePoint, TriMesh, VertexId};

use crate::BlendError;

/// Per face, the domain coordinates of its three vertices in the domain of each corner:
/// `coords(f)[c][m] = u_m^(c)`, with `coords(f)[c][c] = 0`.
///
/// Build it from the polar coordinates of `dg_mesh::polar` (the domain the vertex quadrics were
/// fitted in) with [`FaceCorners::try_from_fn`]; both crates must use the same domain.
#[derive(Debug, Clone, PartialEq)]
pub struct FaceCorners<T: Real> {
    coords: Vec<[[Vector2<T>; 3]; 3]>,
}

/// The polar coordinate of face vertex `w` in the chart of `v` (the point map at `w`'s unit
/// weight).
fn polar_coordinate<T: Real>(
    mesh: &TriMesh<T>,
    polar: &PolarCoordinates<T>,
    v: VertexId,
    face: FaceId,
    w: VertexId,
) -> Result<Vector2<T>, BlendError> {
    let fv = mesh.face_vertices(face);
    let bary = fv.map(|x| if x == w { T::one() } else { T::zero() });
    Ok(polar.map_point(v, &SurfacePoint { face, bary })?)
}

impl<T: Real> FaceCorners<T> {
    /// Builds the table by asking `coordinate(vertex, face, other)` for the polar coordinate of
    /// `other` in the domain of `vertex`, for every face and ordered pair of distinct corners.
    ///
    /// # Errors
    /// Whatever `coordinate` returns (e.g. a face not in the star of the vertex), and
    /// [`BlendError::NonFinite`] for a non-finite coordinate.
    ///
    /// # Example
    /// ```
    /// use dg_core::Vector2;
    /// use dg_mesh::TriMesh;
    /// use mesh_blend::FaceCorners;
    /// use nalgebra::Vector3;
    /// // One flat triangle; its corners see the others at their planar offsets.
    /// let mesh = TriMesh::try_new(
    ///     vec![Vector3::zeros(), Vector3::x(), Vector3::y()], vec![[0, 1, 2]])?;
    /// let corners = FaceCorners::try_from_fn(&mesh, |v, _f, w| {
    ///     let d = mesh.position(w) - mesh.position(v);
    ///     Ok::<_, mesh_blend::BlendError>(Vector2::new(d.x, d.y))
    /// })?;
    /// assert_eq!(corners.coords(dg_mesh::FaceId(0))[1][2], Vector2::new(-1.0, 1.0));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn try_from_fn<E, F>(mesh: &TriMesh<T>, mut coordinate: F) -> Result<Self, E>
    where
        F: FnMut(VertexId, FaceId, VertexId) -> Result<Vector2<T>, E>,
        E: From<BlendError>,
    {
        let mut coords = Vec::with_capacity(mesh.n_faces());
        for f in 0..mesh.n_faces() {
            let face = FaceId(f as u32);
            let fv = mesh.face_vertices(face);
            let mut table = [[Vector2::zeros(); 3]; 3];
            for c in 0..3 {
                for m in 0..3 {
                    if m != c {
                        let u = coordinate(fv[c], face, fv[m])?;
                        if !(u.x.is_finite() && u.y.is_finite()) {
                            return Err(BlendError::NonFinite { face }.into());
                        }
                        table[c][m] = u;
                    }
                }
            }
            coords.push(table);
        }
        Ok(Self { coords })
    }

    /// The table of the polar coordinates of `dg_mesh::polar` — the domain of the fit/blend
    /// contract: `u_m^(c)` is the 1-ring coordinate of face vertex `m` around corner `c`
    /// ([`PolarCoordinates::map_point`] at the unit weight of `m`).
    ///
    /// # Errors
    /// [`BlendError::Mesh`] if `polar` was computed for another mesh (a face not in the star of
    /// its corner, a vertex out of range); [`BlendError::NonFinite`] for a non-finite
    /// coordinate.
    ///
    /// # Example
    /// ```
    /// use dg_mesh::{generators, polar::PolarCoordinates, FaceId};
    /// use mesh_blend::FaceCorners;
    /// let mesh = generators::icosphere::<f64>(1, 1.0)?;
    /// let polar = PolarCoordinates::compute(&mesh);
    /// let corners = FaceCorners::from_polar(&mesh, &polar)?;
    /// // A corner sees the other two at their edge lengths.
    /// let [a, b, _] = mesh.face_positions(FaceId(3));
    /// assert!((corners.coords(FaceId(3))[0][1].norm() - (b - a).norm()).abs() < 1e-15);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn from_polar(mesh: &TriMesh<T>, polar: &PolarCoordinates<T>) -> Result<Self, BlendError> {
        Self::try_from_fn(mesh, |v, face, w| polar_coordinate(mesh, polar, v, face, w))
    }

    /// The table of the domains the vertex patches were fitted in: for a
    /// [`Patch::Height`] corner the tangent-plane coordinates `((v_m − v_c)·e1, (v_m − v_c)·e2)`
    /// in the patch's frame, for a [`Patch::Quadric`] corner the polar coordinates of
    /// `polar` (the fit/blend contract of every preset).
    ///
    /// # Errors
    /// [`BlendError::LengthMismatch`] unless there is one patch per vertex;
    /// [`BlendError::MissingPolar`] for a quadric corner without `polar`; as
    /// [`from_polar`](Self::from_polar) otherwise.
    ///
    /// # Example
    /// ```
    /// use dg_mesh::{generators, FaceId};
    /// use mesh_blend::FaceCorners;
    /// let mesh = generators::icosphere::<f64>(2, 1.0)?;
    /// let fit = mesh_fit::fit_mesh(&mesh)?; // jet4: tangent-plane domains
    /// let corners = FaceCorners::from_patches(&mesh, fit.patches(), fit.polar())?;
    /// let [a, b, _] = mesh.face_positions(FaceId(0));
    /// // A projection is shorter than the edge, by O(h²).
    /// let u = corners.coords(FaceId(0))[0][1].norm();
    /// assert!(u <= (b - a).norm() && u > 0.99 * (b - a).norm());
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn from_patches(
        mesh: &TriMesh<T>,
        patches: &[Patch<T>],
        polar: Option<&PolarCoordinates<T>>,
    ) -> Result<Self, BlendError> {
        if patches.len() != mesh.n_vertices() {
            return Err(BlendError::LengthMismatch {
                what: "patches",
                found: patches.len(),
                expected: mesh.n_vertices(),
            });
        }
        Self::try_from_fn(mesh, |v, face, w| match &patches[v.index()] {
            Patch::Height(h) => {
                let d = mesh.position(w) - h.origin;
                Ok(Vector2::new(d.dot(&h.frame[0]), d.dot(&h.frame[1])))
            }
            Patch::Quadric(_) => {
                let polar = polar.ok_or(BlendError::MissingPolar { vertex: v })?;
                polar_coordinate(mesh, polar, v, face, w)
            }
        })
    }

    /// Wraps a precomputed table (one entry per face, `[c][m] = u_m^(c)`).
    pub fn from_table(coords: Vec<[[Vector2<T>; 3]; 3]>) -> Self {
        Self { coords }
    }

    /// Number of faces in the table.
    pub fn n_faces(&self) -> usize {
        self.coords.len()
    }

    /// The nine coordinates of face `f`: `[c][m] = u_m^(c)`.
    ///
    /// # Panics
    /// If `f` is out of range (a contract breach; the evaluator checks before calling).
    pub fn coords(&self, f: FaceId) -> &[[Vector2<T>; 3]; 3] {
        &self.coords[f.index()]
    }

    /// The image `p̃_c = Σ_{m ≠ c} b_m u_m^(c)` of the point with weights `bary` of face `f` in
    /// the domain of corner `c`.
    ///
    /// # Panics
    /// If `f` is out of range or `c > 2`.
    pub fn map_point(&self, f: FaceId, c: usize, bary: &[T; 3]) -> Vector2<T> {
        let u = &self.coords[f.index()][c];
        let (j, k) = ((c + 1) % 3, (c + 2) % 3);
        u[j] * bary[j] + u[k] * bary[k]
    }
}
