//! The public API: sources, options, the solver and the solved field.

use std::sync::Arc;

use dg_core::{Parallelism, Real, Vector3, lit, to_f64};
use dg_mesh::{IntrinsicGeometry, SurfacePoint, TriMesh, VertexId};

use crate::engine::{FacePoint, Run};
use crate::error::GeodesicError;
use crate::geometry::{Frames, rel_tol};
use crate::window::{Window, dist2};

/// A source of a distance computation.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum GeodesicSource<T> {
    /// A mesh vertex.
    Vertex(VertexId),
    /// A point of a face (inside, on an edge or at a corner), as a [`SurfacePoint`]: the
    /// weights must be finite, `>= 0` up to `√ε` and sum to 1.
    Point(SurfacePoint<T>),
}

/// Options of a distance computation, built with the `with_*` methods.
///
/// ```
/// use dg_geodesic::GeodesicOptions;
/// let o = GeodesicOptions::<f64>::default().with_max_distance(0.5).with_keep_windows(true);
/// assert_eq!(o.max_distance(), Some(0.5));
/// assert!(o.keep_windows());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub struct GeodesicOptions<T> {
    max_distance: Option<T>,
    keep_windows: bool,
    parallelism: Parallelism,
}

impl<T> Default for GeodesicOptions<T> {
    fn default() -> Self {
        Self {
            max_distance: None,
            keep_windows: false,
            parallelism: Parallelism::default(),
        }
    }
}

impl<T: Copy> GeodesicOptions<T> {
    /// Stop the propagation at this distance: vertices farther away get `+∞`; vertices within
    /// the cap get their exact distance. Checked by [`GeodesicSolver::solve`] (negative or
    /// NaN: [`GeodesicError::InvalidMaxDistance`]).
    pub fn with_max_distance(mut self, cap: T) -> Self {
        self.max_distance = Some(cap);
        self
    }

    /// Keep the propagated windows, which [`GeodesicField::distance_at`] (the exact distance
    /// inside faces) and [`GeodesicField::trace_path`] (shortest paths) read. They cost
    /// memory proportional to the windows propagated ([`GeodesicStats::windows_stored`],
    /// 48 bytes each for `f64`).
    pub fn with_keep_windows(mut self, keep: bool) -> Self {
        self.keep_windows = keep;
        self
    }

    /// Spread one propagation over the rayon pool ([`Parallelism::Rayon`], the default) or
    /// keep it on the calling thread. The propagation works in rounds whose every phase
    /// merges its results in a fixed order, so both give the same distances, windows and
    /// statistics bit for bit, whatever the number of threads.
    pub fn with_parallelism(mut self, parallelism: Parallelism) -> Self {
        self.parallelism = parallelism;
        self
    }

    /// The distance cap, if any.
    pub fn max_distance(&self) -> Option<T> {
        self.max_distance
    }

    /// Whether the windows are kept for queries inside faces and shortest paths.
    pub fn keep_windows(&self) -> bool {
        self.keep_windows
    }

    /// How one propagation uses threads.
    pub fn parallelism(&self) -> Parallelism {
        self.parallelism
    }
}

/// Diagnostics of one propagation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[non_exhaustive]
pub struct GeodesicStats {
    /// Windows created (source and pseudo-source windows and children).
    pub windows_created: usize,
    /// Windows propagated across a face.
    pub windows_propagated: usize,
    /// Windows dropped by a pruning rule (endpoint walk, degenerate width, distance cap).
    pub windows_pruned: usize,
    /// Largest number of windows waiting in the queue, counted at the end of each round (the
    /// working memory is about 48 bytes per window for `f64`, plus `O(V + F)`).
    pub peak_windows: usize,
    /// Pseudo-source emissions (sources, saddle and boundary vertices; re-emissions count).
    pub pseudo_sources: usize,
    /// Vertices popped from the priority queue (batches processed).
    pub vertex_pops: usize,
    /// Rounds of the propagation (each works the queue entries within half a mean edge
    /// length of the smallest key at once; see [`GeodesicOptions::with_parallelism`]).
    pub rounds: usize,
    /// Windows kept for [`GeodesicField::distance_at`] and paths (0 without
    /// [`GeodesicOptions::with_keep_windows`]).
    pub windows_stored: usize,
}

/// Reusable exact geodesic solver for one mesh.
///
/// Build it once (`O(F)`: the frames of the half-edges from dg-mesh's
/// [`IntrinsicGeometry`]), then run any number of queries.
///
/// # Example
/// ```
/// use dg_core::Vector3;
/// use dg_geodesic::{GeodesicSolver, GeodesicSource};
/// use dg_mesh::VertexId;
/// // Unit square split along the diagonal (0, 2).
/// let p = vec![
///     Vector3::new(0.0, 0.0, 0.0),
///     Vector3::new(1.0, 0.0, 0.0),
///     Vector3::new(1.0, 1.0, 0.0),
///     Vector3::new(0.0, 1.0, 0.0),
/// ];
/// let f = vec![[0, 1, 2], [0, 2, 3]];
/// let solver = GeodesicSolver::try_from_arrays(&p, &f)?;
/// let d = solver.distances(&[GeodesicSource::Vertex(VertexId(1))])?;
/// assert!((d[3] - 2f64.sqrt()).abs() < 1e-14);
/// # Ok::<(), dg_geodesic::GeodesicError>(())
/// ```
#[derive(Clone, Debug)]
pub struct GeodesicSolver<T> {
    pub(crate) frames: Arc<Frames<T>>,
}

/// The solved distance field of one query.
#[derive(Clone, Debug)]
pub struct GeodesicField<T> {
    pub(crate) distances: Vec<T>,
    pub(crate) stats: GeodesicStats,
    pub(crate) windows: Option<KeptWindows<T>>,
}

/// The propagated windows of a field, by half-edge.
#[derive(Clone, Debug)]
pub(crate) struct KeptWindows<T> {
    pub frames: Arc<Frames<T>>,
    /// CSR offsets by half-edge.
    pub start: Vec<u32>,
    pub windows: Vec<Window<T>>,
    pub points: Vec<FacePoint<T>>,
    pub max_distance: Option<T>,
}

impl<T: Real> GeodesicSolver<T> {
    /// Builds the solver for a validated mesh (the intrinsic geometry in parallel).
    pub fn new(mesh: &TriMesh<T>) -> Self {
        Self::new_with(mesh, Parallelism::default())
    }

    /// [`new`](Self::new) with a choice of [`Parallelism`] for the intrinsic geometry (the
    /// result is the same).
    pub fn new_with(mesh: &TriMesh<T>, parallelism: Parallelism) -> Self {
        Self::from_intrinsic(mesh, &IntrinsicGeometry::new_with(mesh, parallelism))
    }

    /// Builds the solver on given intrinsic geometry of `mesh`'s connectivity (only its
    /// faces and topology are read from `mesh`; lengths and angles come from `geometry`).
    pub fn from_intrinsic(mesh: &TriMesh<T>, geometry: &IntrinsicGeometry<T>) -> Self {
        Self {
            frames: Arc::new(Frames::new(mesh.faces(), mesh.topology(), geometry)),
        }
    }

    /// Builds the solver from raw arrays: positions and counter-clockwise triangles.
    ///
    /// # Errors
    /// [`GeodesicError::InvalidMesh`] with the [`dg_mesh::MeshError`] of
    /// [`TriMesh::try_new`] (indices out of range, repeated vertices, non-finite
    /// coordinates, non-manifold or inconsistently oriented edges).
    pub fn try_from_arrays(
        positions: &[Vector3<T>],
        faces: &[[u32; 3]],
    ) -> Result<Self, GeodesicError> {
        let mesh = TriMesh::try_new(positions.to_vec(), faces.to_vec())?;
        Ok(Self::new(&mesh))
    }

    /// Number of vertices of the mesh.
    pub fn n_vertices(&self) -> usize {
        self.frames.n_vertices
    }

    /// Number of faces of the mesh.
    pub fn n_faces(&self) -> usize {
        self.frames.faces.len()
    }

    /// Exact geodesic distance from the nearest source to every vertex (`+∞` where no source
    /// is reachable).
    ///
    /// # Errors
    /// See [`GeodesicSolver::solve`].
    pub fn distances(&self, sources: &[GeodesicSource<T>]) -> Result<Vec<T>, GeodesicError> {
        Ok(self
            .solve(sources, &GeodesicOptions::default())?
            .into_distances())
    }

    /// Like [`GeodesicSolver::distances`] with options.
    ///
    /// # Errors
    /// See [`GeodesicSolver::solve`].
    pub fn distances_with(
        &self,
        sources: &[GeodesicSource<T>],
        options: &GeodesicOptions<T>,
    ) -> Result<Vec<T>, GeodesicError> {
        Ok(self.solve(sources, options)?.into_distances())
    }

    /// Runs the window propagation and returns the field (distances, statistics and, with
    /// [`GeodesicOptions::with_keep_windows`], the windows for distances inside faces and
    /// shortest paths).
    ///
    /// # Errors
    /// - [`GeodesicError::NoSources`] for an empty source list;
    /// - [`GeodesicError::SourceVertexOutOfRange`], [`GeodesicError::FaceOutOfRange`],
    ///   [`GeodesicError::InvalidBarycentrics`] for a bad source;
    /// - [`GeodesicError::InvalidMaxDistance`] for a negative or NaN cap.
    pub fn solve(
        &self,
        sources: &[GeodesicSource<T>],
        options: &GeodesicOptions<T>,
    ) -> Result<GeodesicField<T>, GeodesicError> {
        if sources.is_empty() {
            return Err(GeodesicError::NoSources);
        }
        if let Some(m) = options.max_distance
            && (m.partial_cmp(&T::zero()).is_none() || m < T::zero())
        {
            return Err(GeodesicError::InvalidMaxDistance { value: to_f64(m) });
        }
        let mut vertex_sources = Vec::new();
        let mut point_sources = Vec::new();
        for s in sources {
            match *s {
                GeodesicSource::Vertex(v) => {
                    let v = v.index();
                    if v >= self.frames.n_vertices {
                        return Err(GeodesicError::SourceVertexOutOfRange {
                            vertex: v,
                            n_vertices: self.frames.n_vertices,
                        });
                    }
                    vertex_sources.push(v as u32);
                }
                GeodesicSource::Point(p) => {
                    let face = p.face.index();
                    let b = validate_bary(&self.frames, face, p.bary)?;
                    point_sources.push((face as u32, b));
                }
            }
        }
        let run = Run::new(&self.frames, options);
        let out = match options.parallelism {
            // On a thread of the pool, where handing the rounds' pieces to the other threads
            // is cheap.
            Parallelism::Rayon => rayon::scope(|_| run.execute(&vertex_sources, &point_sources)),
            Parallelism::Sequential => run.execute(&vertex_sources, &point_sources),
        };
        let kept = out.kept;
        let points = out.points;
        let windows = options.keep_windows.then(|| {
            // By half-edge, in order of propagation within each (a stable sort).
            let mut windows = kept;
            windows.sort_by_key(|w| w.he);
            let nh = self.frames.he.len();
            let mut start = vec![0u32; nh + 1];
            for w in &windows {
                start[w.he as usize + 1] += 1;
            }
            for i in 0..nh {
                start[i + 1] += start[i];
            }
            KeptWindows {
                frames: Arc::clone(&self.frames),
                start,
                windows,
                points,
                max_distance: options.max_distance,
            }
        });
        Ok(GeodesicField {
            distances: out.dist,
            stats: out.stats,
            windows,
        })
    }

    /// Runs independent queries in parallel (rayon), one field per query; the results are
    /// identical to calling [`GeodesicSolver::solve`] on each query in turn.
    ///
    /// # Errors
    /// Per query, as [`GeodesicSolver::solve`].
    ///
    /// # Example
    /// ```
    /// use dg_geodesic::{GeodesicOptions, GeodesicSolver, GeodesicSource};
    /// use dg_mesh::VertexId;
    /// let mesh = dg_mesh::generators::icosphere::<f64>(2, 1.0)?;
    /// let solver = GeodesicSolver::new(&mesh);
    /// let queries: Vec<Vec<GeodesicSource<f64>>> =
    ///     (0..4).map(|v| vec![GeodesicSource::Vertex(VertexId(v))]).collect();
    /// let fields = solver.solve_many(&queries, &GeodesicOptions::default());
    /// let one = solver.solve(&queries[2], &GeodesicOptions::default())?;
    /// assert_eq!(fields[2].as_ref().unwrap().distances(), one.distances());
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn solve_many(
        &self,
        queries: &[Vec<GeodesicSource<T>>],
        options: &GeodesicOptions<T>,
    ) -> Vec<Result<GeodesicField<T>, GeodesicError>> {
        self.solve_many_with(queries, options, Parallelism::default())
    }

    /// [`solve_many`](Self::solve_many) with a choice of [`Parallelism`] (one query per
    /// task; the results are the same).
    ///
    /// # Errors
    /// Per query, as [`GeodesicSolver::solve`].
    pub fn solve_many_with(
        &self,
        queries: &[Vec<GeodesicSource<T>>],
        options: &GeodesicOptions<T>,
        parallelism: Parallelism,
    ) -> Vec<Result<GeodesicField<T>, GeodesicError>> {
        use rayon::prelude::*;
        match parallelism {
            Parallelism::Sequential => queries.iter().map(|q| self.solve(q, options)).collect(),
            Parallelism::Rayon => queries.par_iter().map(|q| self.solve(q, options)).collect(),
        }
    }
}

pub(crate) fn validate_bary<T: Real>(
    frames: &Frames<T>,
    face: usize,
    bary: [T; 3],
) -> Result<[T; 3], GeodesicError> {
    if face >= frames.faces.len() {
        return Err(GeodesicError::FaceOutOfRange {
            face,
            n_faces: frames.faces.len(),
        });
    }
    let bad = || GeodesicError::InvalidBarycentrics {
        face,
        bary: bary.map(to_f64),
    };
    let tol = dg_core::epsilon::<T>().sqrt();
    if bary.iter().any(|b| !b.is_finite() || *b < -tol) {
        return Err(bad());
    }
    let sum = bary[0] + bary[1] + bary[2];
    if (sum - T::one()).abs() > tol {
        return Err(bad());
    }
    let c = bary.map(|b| b.max(T::zero()));
    let s = c[0] + c[1] + c[2];
    Ok(c.map(|b| b / s))
}

/// One-off exact geodesic distance from the sources to every vertex (`+∞` where no source is
/// reachable); the minimum over the sources for several.
///
/// Builds a [`GeodesicSolver`] and runs one query; use the solver directly for many queries.
///
/// # Errors
/// See [`GeodesicSolver::solve`].
///
/// # Example
/// ```
/// use dg_core::Vector3;
/// use dg_geodesic::{exact_geodesic_distance, GeodesicSource};
/// use dg_mesh::{TriMesh, VertexId};
/// let p = vec![
///     Vector3::new(0.0, 0.0, 0.0),
///     Vector3::new(3.0, 0.0, 0.0),
///     Vector3::new(0.0, 4.0, 0.0),
/// ];
/// let mesh = TriMesh::try_new(p, vec![[0, 1, 2]])?;
/// let d = exact_geodesic_distance(&mesh, &[GeodesicSource::Vertex(VertexId(1))])?;
/// assert_eq!(d, vec![3.0, 0.0, 5.0]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn exact_geodesic_distance<T: Real>(
    mesh: &TriMesh<T>,
    sources: &[GeodesicSource<T>],
) -> Result<Vec<T>, GeodesicError> {
    GeodesicSolver::new(mesh).distances(sources)
}

/// [`exact_geodesic_distance`] with options (e.g. a distance cap).
///
/// # Errors
/// See [`GeodesicSolver::solve`].
pub fn exact_geodesic_distance_with<T: Real>(
    mesh: &TriMesh<T>,
    sources: &[GeodesicSource<T>],
    options: &GeodesicOptions<T>,
) -> Result<Vec<T>, GeodesicError> {
    GeodesicSolver::new(mesh).distances_with(sources, options)
}

/// The best way a point of a face is reached: a window through one of the face's
/// half-edges, a corner, or a point source in the face.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Arrival<T> {
    /// Through half-edge `he` at `x` (in its frame) along a window with this source image.
    Window { he: u32, x: T },
    /// From corner `k` of the face (a vertex) along a straight segment.
    Corner(usize),
    /// From a point source in the face.
    Point,
    /// Nothing reaches the point.
    None,
}

impl<T: Real> KeptWindows<T> {
    /// The distance at a point `q` of `face` (in the frame of half-edge `3 face`) and how it is
    /// reached; half-edge `skip` (if any) is not considered (the edge a path enters by).
    ///
    /// The distance is the minimum; the arrival prefers a window when a corner or a point
    /// source is not shorter by more than the tolerance, so that paths grazing a vertex do
    /// not bend there.
    /// Corners in `visited` are not arrivals (a path does not come back to a vertex).
    pub fn best(
        &self,
        dist: &[T],
        face: usize,
        b: [T; 3],
        skip: Option<u32>,
        visited: &[u32],
    ) -> (T, Arrival<T>) {
        let frames = &self.frames;
        let inf = lit::<T>(f64::INFINITY);
        let (mut best_c, mut how_c) = (inf, Arrival::None);
        // Corners and point sources in the frame of half-edge 3 face (consistent even when
        // that edge has no length); windows in the frames of their own half-edges, with the
        // point placed from its weights (never converted back: a degenerate frame would
        // lose them).
        let corners = frames.face_corners(face);
        let q = [
            b[1] * corners[1][0] + b[2] * corners[2][0],
            b[2] * corners[2][1],
        ];
        for (i, c) in corners.iter().enumerate() {
            let d = dist[frames.faces[face][i] as usize];
            if d.is_finite() && !visited.contains(&frames.faces[face][i]) {
                let dd = d + dist2(q, *c);
                if dd < best_c {
                    best_c = dd;
                    how_c = Arrival::Corner(i);
                }
            }
        }
        for p in &self.points {
            if p.face as usize == face {
                let dd = dist2(q, p.p);
                if dd < best_c {
                    best_c = dd;
                    how_c = Arrival::Point;
                }
            }
        }
        let (mut best_w, mut how_w) = (inf, Arrival::None);
        let rel = rel_tol::<T>();
        let mut scale = T::zero();
        for i in 0..3u32 {
            let h = 3 * face as u32 + i;
            let e = frames.he[h as usize];
            scale = scale.max(e.len);
            if Some(h) == skip {
                continue;
            }
            let we = b[((i + 1) % 3) as usize];
            let wo = b[((i + 2) % 3) as usize];
            let qx = we * e.len + wo * e.cx;
            let qy = wo * e.cy;
            let lo = self.start[h as usize] as usize;
            let hi = self.start[h as usize + 1] as usize;
            for w in &self.windows[lo..hi] {
                let x = w.crossing(qx, qy);
                let reach = w.reach_tol(rel, e.len);
                if x >= w.b0 - reach && x <= w.b1 + reach {
                    let dd = w.dist_to(qx, qy);
                    if dd < best_w {
                        best_w = dd;
                        how_w = Arrival::Window {
                            he: h,
                            x: x.max(w.b0).min(w.b1),
                        };
                    }
                }
            }
        }
        let best = best_c.min(best_w);
        if how_w == Arrival::None || best_c < best_w - rel * (scale + best_w) {
            (best, how_c)
        } else {
            (best, how_w)
        }
    }
}

impl<T: Real> GeodesicField<T> {
    /// Distance of every vertex (`+∞`: unreachable or beyond `max_distance`).
    pub fn distances(&self) -> &[T] {
        &self.distances
    }

    /// Consumes the field and returns the vertex distances.
    pub fn into_distances(self) -> Vec<T> {
        self.distances
    }

    /// Statistics of the propagation.
    pub fn stats(&self) -> GeodesicStats {
        self.stats
    }

    /// Exact distance at a point inside a face, from the windows crossing the face, the
    /// distances of its corners plus the straight segment, and point sources in the face:
    /// `d(q) = min( min_w σ_w + |q - s_w| over windows w that see q, min_i d(v_i) + |q - v_i| )`.
    ///
    /// # Errors
    /// [`GeodesicError::WindowsNotKept`] if the field was solved without
    /// [`GeodesicOptions::with_keep_windows`]; [`GeodesicError::FaceOutOfRange`] /
    /// [`GeodesicError::InvalidBarycentrics`] for a bad point.
    pub fn distance_at(&self, point: &SurfacePoint<T>) -> Result<T, GeodesicError> {
        let kept = self.windows.as_ref().ok_or(GeodesicError::WindowsNotKept)?;
        let face = point.face.index();
        let b = validate_bary(&kept.frames, face, point.bary)?;
        let (mut best, _) = kept.best(&self.distances, face, b, None, &[]);
        if let Some(m) = kept.max_distance
            && best > m
        {
            best = lit(f64::INFINITY);
        }
        Ok(best)
    }
}
