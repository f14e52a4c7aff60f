//! Exact window propagation with a vertex-oriented priority queue (see the crate docs for
//! the rules).
//!
//! A window lives on half-edge `h` and waits to cross the face of `h`. In the frame of `h`
//! (start `(0,0)`, end `(L,0)`, opposite corner `c = (cx, cy)`, `cy >= 0`) it holds an
//! interval `[b0, b1]` of the edge, the unfolded image `s = (sx, sy)`, `sy <= 0`, of its
//! (pseudo-)source and the distance `σ` of that source: `D(x) = σ + |x - s|`.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use dg_core::{Real, Vector3, lit, to_f64};
use dg_mesh::{SurfacePoint, TriMesh, VertexId};

use crate::connectivity::{Connectivity, NONE, rel_tol};
use crate::error::GeodesicError;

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

/// Options of a distance computation.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub struct GeodesicOptions<T> {
    /// Stop the propagation at this distance: vertices farther away get `+∞`; vertices within
    /// the cap get their exact distance.
    pub max_distance: Option<T>,
    /// Keep the propagated windows so that [`GeodesicField::distance_at`] can evaluate the
    /// exact distance inside faces (costs memory proportional to the window count).
    pub keep_windows: bool,
}

impl<T> Default for GeodesicOptions<T> {
    fn default() -> Self {
        Self {
            max_distance: None,
            keep_windows: false,
        }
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
    /// Largest number of windows waiting in the queue at one time (the working memory is
    /// about 56 bytes per window for `f64`, plus `O(V + F)`).
    pub peak_windows: usize,
    /// Pseudo-source emissions (sources, saddle and boundary vertices; re-emissions count).
    pub pseudo_sources: usize,
    /// Vertices popped from the priority queue (batches processed).
    pub vertex_pops: usize,
    /// Windows kept for [`GeodesicField::distance_at`] (0 without `keep_windows`; about 56
    /// bytes each for `f64`).
    pub windows_stored: usize,
}

#[derive(Clone, Copy, Debug)]
pub(crate) struct Window<T> {
    pub b0: T,
    pub b1: T,
    pub sx: T,
    pub sy: T,
    pub sigma: T,
    pub he: u32,
    pub id: u32,
    /// Next window of the same half-edge list in the arena (or [`NONE`]).
    pub next: u32,
}

impl<T: Real> Window<T> {
    #[inline(always)]
    fn dist_at(&self, x: T) -> T {
        let dx = x - self.sx;
        self.sigma + (dx * dx + self.sy * self.sy).sqrt()
    }
    #[inline(always)]
    fn min_dist(&self) -> T {
        let x = self.sx.max(self.b0).min(self.b1);
        self.dist_at(x)
    }
}

#[derive(Clone, Copy, Debug)]
struct Barrier<T> {
    z: T,
    dist: T,
    owner: u32,
}

const KIND_EMIT: u8 = 0;
const KIND_BATCH: u8 = 1;

/// Heap entry: the bits of a non-negative `f64` key (monotone as integers) and
/// `vertex << 1 | kind`; ordered as a min-heap on `(key, vertex, kind)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Entry {
    key: u64,
    tag: u32,
}
impl Entry {
    #[inline(always)]
    fn new(key: u64, vertex: u32, kind: u8) -> Self {
        Self {
            key,
            tag: (vertex << 1) | kind as u32,
        }
    }
    #[inline(always)]
    fn vertex(&self) -> u32 {
        self.tag >> 1
    }
    #[inline(always)]
    fn kind(&self) -> u8 {
        (self.tag & 1) as u8
    }
}
impl Ord for Entry {
    #[inline(always)]
    fn cmp(&self, other: &Self) -> Ordering {
        (other.key, other.tag).cmp(&(self.key, self.tag))
    }
}
impl PartialOrd for Entry {
    #[inline(always)]
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// Heap key of a distance: bits of the (non-negative) `f64`.
#[inline(always)]
fn key_of<T: Real>(d: T) -> u64 {
    to_f64(d).max(0.0).to_bits()
}

/// A point source placed in one face: its corner weights and its position in the frame of
/// the face's first half-edge.
#[derive(Clone, Copy, Debug)]
pub(crate) struct FacePoint<T> {
    pub face: u32,
    pub p: [T; 2],
}

/// Reusable exact geodesic solver for one mesh.
///
/// Build it once (`O(F)` connectivity and intrinsic frames), then run any number of queries.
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
    conn: Connectivity<T>,
}

/// The solved distance field of one query.
#[derive(Clone, Debug)]
pub struct GeodesicField<T> {
    distances: Vec<T>,
    stats: GeodesicStats,
    windows: Option<KeptWindows<T>>,
}

#[derive(Clone, Debug)]
struct KeptWindows<T> {
    conn: Connectivity<T>,
    /// CSR offsets by half-edge.
    start: Vec<u32>,
    windows: Vec<Window<T>>,
    points: Vec<FacePoint<T>>,
    max_distance: Option<T>,
}

impl<T: Real> GeodesicSolver<T> {
    /// Builds the solver for a validated mesh (`O(F)`: half-edges, intrinsic frames, angle
    /// sums).
    pub fn new(mesh: &TriMesh<T>) -> Self {
        Self {
            conn: Connectivity::build(mesh.positions(), mesh.faces(), false)
                .unwrap_or_else(|_| Connectivity::empty()),
        }
    }

    /// Builds the solver from raw arrays: positions and counter-clockwise triangles.
    ///
    /// Only edge lengths and connectivity are used afterwards.
    ///
    /// # Errors
    /// [`GeodesicError::FaceIndexOutOfRange`], [`GeodesicError::RepeatedVertexInFace`],
    /// [`GeodesicError::NonFiniteCoordinate`], [`GeodesicError::NonManifoldEdge`].
    pub fn try_from_arrays(
        positions: &[Vector3<T>],
        faces: &[[u32; 3]],
    ) -> Result<Self, GeodesicError> {
        Ok(Self {
            conn: Connectivity::build(positions, faces, true)?,
        })
    }

    /// Number of vertices of the mesh.
    pub fn n_vertices(&self) -> usize {
        self.conn.n_vertices
    }

    /// Number of faces of the mesh.
    pub fn n_faces(&self) -> usize {
        self.conn.faces.len()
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
    /// `keep_windows`, the windows for [`GeodesicField::distance_at`]).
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
        let mut run = Run::new(&self.conn, options);
        for s in sources {
            match *s {
                GeodesicSource::Vertex(v) => {
                    let v = v.index();
                    if v >= self.conn.n_vertices {
                        return Err(GeodesicError::SourceVertexOutOfRange {
                            vertex: v,
                            n_vertices: self.conn.n_vertices,
                        });
                    }
                    run.vertex_sources.push(v as u32);
                }
                GeodesicSource::Point(p) => {
                    let face = p.face.index();
                    let b = validate_bary(&self.conn, face, p.bary)?;
                    run.point_sources.push((face as u32, b));
                }
            }
        }
        run.execute();
        Ok(run.finish(options))
    }
}

impl<T: Real> GeodesicSolver<T> {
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
        use rayon::prelude::*;
        queries.par_iter().map(|q| self.solve(q, options)).collect()
    }
}

fn validate_bary<T: Real>(
    conn: &Connectivity<T>,
    face: usize,
    bary: [T; 3],
) -> Result<[T; 3], GeodesicError> {
    if face >= conn.faces.len() {
        return Err(GeodesicError::FaceOutOfRange {
            face,
            n_faces: conn.faces.len(),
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
    /// [`GeodesicOptions::keep_windows`]; [`GeodesicError::FaceOutOfRange`] /
    /// [`GeodesicError::InvalidBarycentrics`] for a bad point.
    pub fn distance_at(&self, point: &SurfacePoint<T>) -> Result<T, GeodesicError> {
        let kept = self.windows.as_ref().ok_or(GeodesicError::WindowsNotKept)?;
        let conn = &kept.conn;
        let face = point.face.index();
        let b = validate_bary(conn, face, point.bary)?;
        let mut best = lit::<T>(f64::INFINITY);
        // Corners and point sources in the frame of half-edge 3 f.
        let h0 = 3 * face as u32;
        let l0 = conn.he[h0 as usize].len;
        let (cx, cy) = (conn.he[h0 as usize].cx, conn.he[h0 as usize].cy);
        let q = [b[1] * l0 + b[2] * cx, b[2] * cy];
        let corners = [[T::zero(), T::zero()], [l0, T::zero()], [cx, cy]];
        for i in 0..3 {
            let d = self.distances[conn.faces[face][i] as usize];
            if d.is_finite() {
                best = best.min(d + dist2(q, corners[i]));
            }
        }
        for p in &kept.points {
            if p.face as usize == face {
                best = best.min(dist2(q, p.p));
            }
        }
        for i in 0..3u32 {
            let h = h0 + i;
            let l = conn.he[h as usize].len;
            let (cx, cy) = (conn.he[h as usize].cx, conn.he[h as usize].cy);
            let (ws, we, wo) = (
                b[i as usize],
                b[((i + 1) % 3) as usize],
                b[((i + 2) % 3) as usize],
            );
            let _ = ws;
            let qx = we * l + wo * cx;
            let qy = wo * cy;
            let tol = rel_tol::<T>() * l;
            let lo = kept.start[h as usize] as usize;
            let hi = kept.start[h as usize + 1] as usize;
            for w in &kept.windows[lo..hi] {
                let den = qy - w.sy;
                let x = if den > T::zero() {
                    w.sx + (qx - w.sx) * (-w.sy) / den
                } else {
                    qx
                };
                if x >= w.b0 - tol && x <= w.b1 + tol {
                    best = best.min(w.sigma + dist2([qx, qy], [w.sx, w.sy]));
                }
            }
        }
        if let Some(m) = kept.max_distance
            && best > m
        {
            best = lit(f64::INFINITY);
        }
        Ok(best)
    }
}

/// Lower bound of `D_w` on `[lo, hi]` (distance to the closest point).
#[inline(always)]
fn lower_on<T: Real>(w: &Window<T>, lo: T, hi: T) -> T {
    w.dist_at(w.sx.max(lo).min(hi))
}

/// Pairwise check of two windows on the same half-edge: removes from the ends of each the
/// parts of their overlap where the other is strictly shorter (`new` also loses exact
/// near-ties, so duplicates die). Interior pieces are kept (conservative). `old` is only
/// trimmed if `old_pending`. Returns `(new alive, old alive)`.
fn trim_pair<T: Real>(
    new: &mut Window<T>,
    old: &mut Window<T>,
    old_pending: bool,
    tol: T,
) -> (bool, bool) {
    let lo = new.b0.max(old.b0);
    let hi = new.b1.min(old.b1);
    if lo > hi {
        return (true, true);
    }
    let tie = tol * lit::<T>(1e-2);
    // Cheap rejection: the cone maximum on an interval is at an end.
    let (n_lo, n_hi) = (new.dist_at(lo), new.dist_at(hi));
    let (o_lo, o_hi) = (old.dist_at(lo), old.dist_at(hi));
    let old_can_beat = lower_on(old, lo, hi) < n_lo.max(n_hi) + tie;
    let new_can_beat = old_pending && lower_on(new, lo, hi) < o_lo.max(o_hi) - tol;
    if !old_can_beat && !new_can_beat {
        return (true, true);
    }
    // Both distances are 1-Lipschitz, so diff = D_old - D_new is 2-Lipschitz: if the end
    // values are far enough from 0 compared with the overlap length, diff keeps its sign.
    let (d_lo, d_hi) = (o_lo - n_lo, o_hi - n_hi);
    let reach = (hi - lo + tol) * two_of::<T>();
    if d_lo + d_hi > reach && d_lo > tol && d_hi > tol {
        // The new window is shorter on the whole overlap.
        let alive = !old_pending || cut_ends(old, lo, hi, &[lo, hi], &[true]);
        return (true, alive);
    }
    if d_lo + d_hi < -reach && d_lo < -tol && d_hi < -tol {
        // The old window is shorter on the whole overlap.
        return (cut_ends(new, lo, hi, &[lo, hi], &[true]), true);
    }
    // Break points: roots of D_new = D_old in (lo, hi).
    let (a, b) = (&*new, &*old);
    let mut pts = [lo, hi, hi, hi];
    let mut n = 1;
    let k = b.sigma - a.sigma;
    let two = lit::<T>(2.0);
    let alpha = (b.sx - a.sx) * two;
    let beta = a.sx * a.sx + a.sy * a.sy - b.sx * b.sx - b.sy * b.sy - k * k;
    let k4 = k * k * lit::<T>(4.0);
    let qa = alpha * alpha - k4;
    let qb = alpha * beta * two + k4 * b.sx * two;
    let qc = beta * beta - k4 * (b.sx * b.sx + b.sy * b.sy);
    let scale = qa.abs().max(qb.abs()).max(qc.abs());
    if scale > T::zero() {
        if qa.abs() > scale * dg_core::epsilon::<T>() * lit::<T>(16.0) {
            let disc = qb * qb - qa * qc * lit::<T>(4.0);
            if disc >= T::zero() {
                let sq = disc.sqrt();
                let q = if qb >= T::zero() {
                    -(qb + sq) * lit::<T>(0.5)
                } else {
                    (sq - qb) * lit::<T>(0.5)
                };
                let r1 = q / qa;
                let r2 = if q != T::zero() { qc / q } else { r1 };
                for r in [r1, r2] {
                    if r.is_finite() && r > lo && r < hi {
                        pts[n] = r;
                        n += 1;
                    }
                }
            }
        } else if qb.abs() > T::zero() {
            let r = -qc / qb;
            if r.is_finite() && r > lo && r < hi {
                pts[n] = r;
                n += 1;
            }
        }
    }
    pts[n] = hi;
    n += 1;
    let p = &mut pts[..n];
    if n == 4 && p[1] > p[2] {
        p.swap(1, 2);
    }
    let half = lit::<T>(0.5);
    let m = n - 1;
    // diff = D_old - D_new (< 0: old shorter) at the break points: the ends are known, the
    // roots are ties.
    let mut at = [T::zero(); 4];
    at[0] = o_lo - n_lo;
    at[m] = o_hi - n_hi;
    // Sub-interval i = [p[i], p[i+1]]: who is shorter (at its midpoint, and not clearly
    // longer at its ends).
    let mut new_bad = [false; 3];
    let mut old_bad = [false; 3];
    for i in 0..m {
        let xm = (p[i] + p[i + 1]) * half;
        let dm = b.dist_at(xm) - a.dist_at(xm);
        let (d0, d1) = (at[i], at[i + 1]);
        new_bad[i] = old_can_beat && dm < tie && d0 <= tol && d1 <= tol;
        old_bad[i] = new_can_beat && dm > tol && d0 >= -tol && d1 >= -tol;
    }
    let new_alive = cut_ends(new, lo, hi, p, &new_bad[..m]);
    let old_alive = if old_pending {
        cut_ends(old, lo, hi, p, &old_bad[..m])
    } else {
        true
    };
    (new_alive, old_alive)
}

#[inline(always)]
fn two_of<T: Real>() -> T {
    T::one() + T::one()
}

/// Removes the beaten sub-intervals `bad` of the overlap `[lo, hi]` (break points `p`) that
/// touch an end of `w`; false if all of `w` is beaten.
#[inline]
fn cut_ends<T: Real>(w: &mut Window<T>, lo: T, hi: T, p: &[T], bad: &[bool]) -> bool {
    let m = bad.len();
    let left_open = lo <= w.b0;
    let right_open = hi >= w.b1;
    if left_open && right_open && bad.iter().all(|x| *x) {
        return false;
    }
    if left_open {
        let mut i = 0;
        while i < m && bad[i] {
            i += 1;
        }
        if i > 0 {
            w.b0 = p[i];
        }
    }
    if right_open {
        let mut i = m;
        while i > 0 && bad[i - 1] {
            i -= 1;
        }
        if i < m {
            w.b1 = p[i];
        }
    }
    w.b1 >= w.b0
}

#[inline(always)]
fn dist2<T: Real>(a: [T; 2], b: [T; 2]) -> T {
    let dx = a[0] - b[0];
    let dy = a[1] - b[1];
    (dx * dx + dy * dy).sqrt()
}

struct Run<'a, T> {
    conn: &'a Connectivity<T>,
    tol: T,
    inf: T,
    max_distance: T,
    dist: Vec<T>,
    emitted: Vec<T>,
    /// Pending windows: an arena with a free list and one linked list per half-edge.
    arena: Vec<Window<T>>,
    free: Vec<u32>,
    head: Vec<u32>,
    /// Propagated windows (only with `keep_windows`).
    kept: Vec<Window<T>>,
    pkey: Vec<u64>,
    barrier: Vec<Barrier<T>>,
    heap: BinaryHeap<Entry>,
    stats: GeodesicStats,
    alive: usize,
    next_id: u32,
    keep: bool,
    points: Vec<FacePoint<T>>,
    vertex_sources: Vec<u32>,
    point_sources: Vec<(u32, [T; 3])>,
    scratch: Vec<(Window<T>, T, T)>,
}

impl<'a, T: Real> Run<'a, T> {
    fn new(conn: &'a Connectivity<T>, options: &GeodesicOptions<T>) -> Self {
        let inf = lit::<T>(f64::INFINITY);
        let nv = conn.n_vertices;
        let nh = conn.he.len();
        Self {
            conn,
            tol: rel_tol::<T>(),
            inf,
            max_distance: options.max_distance.unwrap_or(inf),
            dist: vec![inf; nv],
            emitted: vec![inf; nv],
            arena: Vec::new(),
            free: Vec::new(),
            head: vec![NONE; nh],
            kept: Vec::new(),
            pkey: vec![u64::MAX; nv],
            barrier: vec![
                Barrier {
                    z: T::zero(),
                    dist: inf,
                    owner: u32::MAX,
                };
                nh
            ],
            heap: BinaryHeap::new(),
            stats: GeodesicStats::default(),
            alive: 0,
            next_id: 0,
            keep: options.keep_windows,
            points: Vec::new(),
            vertex_sources: Vec::new(),
            point_sources: Vec::new(),
            scratch: Vec::new(),
        }
    }

    #[inline]
    fn update_vertex(&mut self, v: u32, d: T) {
        let vi = v as usize;
        if d < self.dist[vi] {
            self.dist[vi] = d;
            if self.conn.pseudo[vi]
                && d < self.emitted[vi] - self.tol * self.conn.vscale[vi]
                && d <= self.max_distance
            {
                self.heap.push(Entry::new(key_of(d), v, KIND_EMIT));
            }
        }
    }

    fn execute(&mut self) {
        let vs = std::mem::take(&mut self.vertex_sources);
        for &v in &vs {
            self.dist[v as usize] = T::zero();
        }
        for &v in &vs {
            if self.emitted[v as usize] > T::zero() {
                self.emit_vertex(v);
            }
        }
        let ps = std::mem::take(&mut self.point_sources);
        for &(face, bary) in &ps {
            self.emit_point(face, bary);
        }
        while let Some(e) = self.heap.pop() {
            if e.key > key_of(self.max_distance) {
                break;
            }
            let v = e.vertex() as usize;
            if e.kind() == KIND_EMIT {
                if key_of(self.dist[v]) != e.key
                    || self.dist[v] >= self.emitted[v] - self.tol * self.conn.vscale[v]
                {
                    continue;
                }
                self.emit_vertex(e.vertex());
            } else {
                if self.pkey[v] != e.key {
                    continue;
                }
                self.process_batch(e.vertex());
            }
        }
    }

    /// Emits windows from vertex `v` with `σ = d(v)` into the faces beyond its 1-ring.
    fn emit_vertex(&mut self, v: u32) {
        let conn = self.conn;
        let sigma = self.dist[v as usize];
        self.emitted[v as usize] = sigma;
        self.stats.pseudo_sources += 1;
        for &corner in conn.corners(v as usize) {
            let f = corner / 3;
            let i = corner % 3;
            let face = conn.faces[f as usize];
            let h_in = 3 * f + i; // v -> v_{i+1}
            let h_opp = 3 * f + (i + 1) % 3; // v_{i+1} -> v_{i+2}
            let h_back = 3 * f + (i + 2) % 3; // v_{i+2} -> v
            self.update_vertex(
                face[((i + 1) % 3) as usize],
                sigma + conn.he[h_in as usize].len,
            );
            self.update_vertex(
                face[((i + 2) % 3) as usize],
                sigma + conn.he[h_back as usize].len,
            );
            let t = conn.he[h_opp as usize].twin;
            if t == NONE {
                continue;
            }
            let l = conn.he[h_opp as usize].len;
            let (cx, cy) = (conn.he[h_opp as usize].cx, conn.he[h_opp as usize].cy);
            let w = Window {
                b0: T::zero(),
                b1: conn.he[t as usize].len,
                sx: l - cx,
                sy: -cy,
                sigma,
                he: t,
                id: 0,
                next: NONE,
            };
            self.add_window(w);
        }
    }

    /// Emits windows from a point source with face weights `bary`.
    fn emit_point(&mut self, face: u32, bary: [T; 3]) {
        let conn = self.conn;
        let small = self.tol;
        let n_small = bary.iter().filter(|b| **b <= small).count();
        if n_small >= 2 {
            // At a corner: a vertex source.
            let mut k = 0;
            for i in 1..3 {
                if bary[i] > bary[k] {
                    k = i;
                }
            }
            let v = conn.faces[face as usize][k];
            self.dist[v as usize] = T::zero();
            if self.emitted[v as usize] > T::zero() {
                self.emit_vertex(v);
            }
            return;
        }
        self.emit_point_in_face(face, bary, true);
    }

    fn emit_point_in_face(&mut self, face: u32, bary: [T; 3], recurse: bool) {
        let conn = self.conn;
        let h0 = 3 * face;
        {
            let l0 = conn.he[h0 as usize].len;
            let (cx, cy) = (conn.he[h0 as usize].cx, conn.he[h0 as usize].cy);
            let p = [bary[1] * l0 + bary[2] * cx, bary[2] * cy];
            self.points.push(FacePoint { face, p });
            let corners = [[T::zero(), T::zero()], [l0, T::zero()], [cx, cy]];
            for i in 0..3 {
                let v = conn.faces[face as usize][i];
                self.update_vertex(v, dist2(p, corners[i]));
            }
        }
        for i in 0..3u32 {
            let h = h0 + i;
            let l = conn.he[h as usize].len;
            let (cx, cy) = (conn.he[h as usize].cx, conn.he[h as usize].cy);
            let we = bary[((i + 1) % 3) as usize];
            let wo = bary[((i + 2) % 3) as usize];
            let px = we * l + wo * cx;
            let py = wo * cy;
            let t = conn.he[h as usize].twin;
            if t == NONE {
                continue;
            }
            if py > self.tol * l {
                let w = Window {
                    b0: T::zero(),
                    b1: conn.he[t as usize].len,
                    sx: l - px,
                    sy: -py,
                    sigma: T::zero(),
                    he: t,
                    id: 0,
                    next: NONE,
                };
                self.add_window(w);
            } else if recurse {
                // On the edge: also a source in the neighbouring face.
                let g = t / 3;
                let j = t % 3;
                let lt = conn.he[t as usize].len;
                let x = (lt - px).max(T::zero()).min(lt);
                let mut b = [T::zero(); 3];
                if lt > T::zero() {
                    b[j as usize] = (lt - x) / lt;
                    b[((j + 1) % 3) as usize] = x / lt;
                } else {
                    b[j as usize] = T::one();
                }
                self.emit_point_in_face(g, b, false);
            }
        }
    }

    /// Trims `w` against the walks from the endpoints of its edge; false if nothing is left.
    #[inline]
    fn trim(&self, w: &mut Window<T>) -> bool {
        let conn = self.conn;
        let e = &conn.he[w.he as usize];
        let l = e.len;
        let tol = self.tol * l;
        let dp = self.dist[e.start as usize];
        let dq = self.dist[e.end as usize];
        // P beats x iff dp + x < D(x), and D(x) - x is non-increasing: P's advantage is
        // smallest at b1. Q beats x iff dq + (L - x) < D(x), D(x) + x is non-decreasing:
        // Q's advantage is smallest at b0. (Comparisons with an infinite d are false.)
        let d1 = w.dist_at(w.b1);
        if dp + w.b1 < d1 - tol {
            return false;
        }
        let d0 = w.dist_at(w.b0);
        if dq + (l - w.b0) < d0 - tol {
            return false;
        }
        let two = lit::<T>(2.0);
        if dp + w.b0 < d0 - tol {
            let c = dp - w.sigma;
            let den = (c + w.sx) * two;
            if den.abs() > T::zero() {
                let x = (w.sx * w.sx + w.sy * w.sy - c * c) / den;
                if x.is_finite() {
                    w.b0 = x.max(w.b0).min(w.b1);
                    // D(b0) = dp + b0 at the new end.
                    if dq + (l - w.b0) < dp + w.b0 - tol {
                        return false;
                    }
                }
            }
        }
        if dq + (l - w.b1) < d1 - tol {
            let c = dq - w.sigma;
            let sxm = l - w.sx;
            let den = (c + sxm) * two;
            if den.abs() > T::zero() {
                let y = (sxm * sxm + w.sy * w.sy - c * c) / den;
                if y.is_finite() {
                    w.b1 = (l - y).max(w.b0).min(w.b1);
                    if dp + w.b1 < dq + (l - w.b1) - tol {
                        return false;
                    }
                }
            }
        }
        w.b1 - w.b0 > tol * lit::<T>(1e-3)
    }

    /// Trims, filters and enqueues a new window.
    fn add_window(&mut self, mut w: Window<T>) {
        let conn = self.conn;
        let h = w.he;
        let l = conn.he[h as usize].len;
        let tol = self.tol * l;
        self.stats.windows_created += 1;
        if w.b0 <= tol {
            let d = w.dist_at(T::zero());
            self.update_vertex(conn.start(h), d);
        }
        if w.b1 >= l - tol {
            let d = w.dist_at(l);
            self.update_vertex(conn.end(h), d);
        }
        if !self.trim(&mut w) {
            self.stats.windows_pruned += 1;
            return;
        }
        let dmin = w.min_dist();
        if dmin > self.max_distance {
            self.stats.windows_pruned += 1;
            return;
        }
        // Pairwise checks against the windows waiting on this half-edge.
        let hu = h as usize;
        let min_width = tol * lit::<T>(1e-3);
        let mut prev = NONE;
        let mut k = self.head[hu];
        while k != NONE {
            let o = &mut self.arena[k as usize];
            let next = o.next;
            // Windows that merely touch (e.g. siblings split at a vertex) are left alone.
            if o.b1 > w.b0 + tol && o.b0 < w.b1 - tol {
                let (new_alive, old_alive) = trim_pair(&mut w, o, true, tol);
                if !old_alive || o.b1 - o.b0 <= min_width {
                    // Unlink and free the old window.
                    if prev == NONE {
                        self.head[hu] = next;
                    } else {
                        self.arena[prev as usize].next = next;
                    }
                    self.free.push(k);
                    self.alive -= 1;
                    self.stats.windows_pruned += 1;
                    k = next;
                    if !new_alive || w.b1 - w.b0 <= min_width {
                        self.stats.windows_pruned += 1;
                        return;
                    }
                    continue;
                }
                if !new_alive || w.b1 - w.b0 <= min_width {
                    self.stats.windows_pruned += 1;
                    return;
                }
            }
            prev = k;
            k = next;
        }
        w.id = self.next_id;
        self.next_id = self.next_id.wrapping_add(1);
        w.next = self.head[hu];
        let slot = if let Some(slot) = self.free.pop() {
            self.arena[slot as usize] = w;
            slot
        } else {
            self.arena.push(w);
            (self.arena.len() - 1) as u32
        };
        self.head[hu] = slot;
        let c = conn.opposite(h);
        let key = key_of(dmin);
        self.alive += 1;
        self.stats.peak_windows = self.stats.peak_windows.max(self.alive);
        if key < self.pkey[c as usize] {
            self.pkey[c as usize] = key;
            self.heap.push(Entry::new(key, c, KIND_BATCH));
        }
    }

    fn process_batch(&mut self, c: u32) {
        let conn = self.conn;
        self.pkey[c as usize] = u64::MAX;
        self.stats.vertex_pops += 1;
        let mut scratch = std::mem::take(&mut self.scratch);
        scratch.clear();
        // Pass 1: take the lists, distance to c, best ray per half-edge.
        for &corner in conn.corners(c as usize) {
            let h = (3 * (corner / 3) + (corner + 1) % 3) as usize;
            let mut k = self.head[h];
            if k == NONE {
                continue;
            }
            self.head[h] = NONE;
            let e = conn.he[h];
            let tol = self.tol * e.len;
            while k != NONE {
                let w = self.arena[k as usize];
                self.free.push(k);
                k = w.next;
                // (Re-trimming against the endpoint distances here prunes almost nothing:
                // they were checked when the window was created.)
                let den = e.cy - w.sy;
                let xc = if den > T::zero() {
                    w.sx + (e.cx - w.sx) * (-w.sy) / den
                } else {
                    e.cx
                };
                let dc = w.sigma + dist2([e.cx, e.cy], [w.sx, w.sy]);
                scratch.push((w, xc, dc));
                if xc >= w.b0 - tol && xc <= w.b1 + tol {
                    self.update_vertex(c, dc);
                    let b = &mut self.barrier[h];
                    if dc < b.dist {
                        *b = Barrier {
                            z: xc.max(w.b0).min(w.b1),
                            dist: dc,
                            owner: w.id,
                        };
                    }
                }
            }
        }
        // Pass 2: propagate.
        for &(w, xc, dc) in scratch.iter() {
            self.alive -= 1;
            let b = self.barrier[w.he as usize];
            let clip = if b.owner != w.id && dc >= b.dist {
                Some(b.z)
            } else {
                None
            };
            self.propagate(&w, c, xc, clip);
            if self.keep {
                self.kept.push(w);
            }
        }
        self.scratch = scratch;
    }

    /// Crosses the face of `w.he` and creates the children on the two other edges.
    fn propagate(&mut self, w: &Window<T>, c: u32, xc: T, clip: Option<T>) {
        let conn = self.conn;
        self.stats.windows_propagated += 1;
        let h = w.he;
        let l = conn.he[h as usize].len;
        let (cx, cy) = (conn.he[h as usize].cx, conn.he[h as usize].cy);
        let (sx, sy) = (w.sx, w.sy);
        let a = conn.start(h);
        let b = conn.end(h);
        // Left child: rays entering at u in [b0, min(b1, xc)] leave through edge (c, a).
        let mut lo = w.b0;
        let mut hi = w.b1.min(xc);
        if let Some(z) = clip {
            hi = hi.min(z);
        }
        if lo <= hi {
            let prev = Connectivity::<T>::prev(h);
            let lac = conn.he[prev as usize].len;
            let norm = conn.he[h as usize].n_prev;
            if norm > T::zero() {
                let exit = |u: T| -> T {
                    if u >= xc {
                        return T::one();
                    }
                    let den = (u - sx) * cy + sy * cx;
                    if den.abs() > T::zero() {
                        let t = sy * u / den;
                        if t.is_finite() {
                            return t.max(T::zero()).min(T::one());
                        }
                    }
                    T::one()
                };
                let t0 = exit(lo);
                let t1 = exit(hi);
                let (dx, dy) = (cx / norm, cy / norm);
                let child = Window {
                    b0: t0 * lac,
                    b1: t1 * lac,
                    sx: sx * dx + sy * dy,
                    sy: (dx * sy - dy * sx).min(T::zero()),
                    sigma: w.sigma,
                    he: conn.he[prev as usize].twin,
                    id: 0,
                    next: NONE,
                };
                self.child(child, a, c, lac);
            }
        }
        // Right child: rays entering at u in [max(b0, xc), b1] leave through edge (b, c).
        lo = w.b0.max(xc);
        hi = w.b1;
        if let Some(z) = clip {
            lo = lo.max(z);
        }
        if lo <= hi {
            let next = Connectivity::<T>::next(h);
            let lbc = conn.he[next as usize].len;
            let ex = l - cx;
            let norm = conn.he[h as usize].n_next;
            if norm > T::zero() {
                let exit = |u: T| -> T {
                    if u <= xc {
                        return T::one();
                    }
                    let den = (u - sx) * cy + sy * (cx - l);
                    if den.abs() > T::zero() {
                        let t = sy * (u - l) / den;
                        if t.is_finite() {
                            return t.max(T::zero()).min(T::one());
                        }
                    }
                    T::one()
                };
                let t0 = exit(lo);
                let t1 = exit(hi);
                let (dx, dy) = (ex / norm, -cy / norm);
                let (px, py) = (sx - cx, sy - cy);
                let child = Window {
                    b0: (T::one() - t0) * lbc,
                    b1: (T::one() - t1) * lbc,
                    sx: px * dx + py * dy,
                    sy: (dx * py - dy * px).min(T::zero()),
                    sigma: w.sigma,
                    he: conn.he[next as usize].twin,
                    id: 0,
                    next: NONE,
                };
                self.child(child, c, b, lbc);
            }
        }
    }

    /// Finishes a child window whose edge runs from `p` to `q` (in the child's orientation).
    #[inline]
    fn child(&mut self, w: Window<T>, p: u32, q: u32, l: T) {
        let tol = self.tol * l;
        if w.he == NONE {
            // Boundary edge: only the covered endpoints learn a distance.
            if w.b0 <= tol {
                let d = w.dist_at(T::zero());
                self.update_vertex(p, d);
            }
            if w.b1 >= l - tol {
                let d = w.dist_at(l);
                self.update_vertex(q, d);
            }
            return;
        }
        if w.b1 - w.b0 <= tol * lit::<T>(1e-3) {
            if w.b0 <= tol {
                let d = w.dist_at(T::zero());
                self.update_vertex(p, d);
            }
            if w.b1 >= l - tol {
                let d = w.dist_at(l);
                self.update_vertex(q, d);
            }
            self.stats.windows_pruned += 1;
            return;
        }
        self.add_window(w);
    }

    fn finish(mut self, options: &GeodesicOptions<T>) -> GeodesicField<T> {
        let inf = self.inf;
        for d in self.dist.iter_mut() {
            if *d > self.max_distance {
                *d = inf;
            }
        }
        self.stats.windows_stored = self.kept.len();
        let windows = if self.keep {
            let nh = self.conn.he.len();
            let mut start = vec![0u32; nh + 1];
            for w in &self.kept {
                start[w.he as usize + 1] += 1;
            }
            for i in 0..nh {
                start[i + 1] += start[i];
            }
            let mut fill = start.clone();
            let mut sorted = self.kept.clone();
            for w in &self.kept {
                let k = &mut fill[w.he as usize];
                sorted[*k as usize] = *w;
                *k += 1;
            }
            Some(KeptWindows {
                conn: self.conn.clone(),
                start,
                windows: sorted,
                points: std::mem::take(&mut self.points),
                max_distance: options.max_distance,
            })
        } else {
            None
        };
        GeodesicField {
            distances: self.dist,
            stats: self.stats,
            windows,
        }
    }
}
