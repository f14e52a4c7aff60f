//! Polar (discrete log-map) coordinates of vertex stars, and the 2-ring unfolding.
//!
//! # The rule (METHOD.md, Step 1)
//! For vertex `i` with CCW fan `fan[0..]` ([`Topology::vertex_fan`]) and star faces
//! `face[m] = (i, fan[m], fan[m+1])`, let `φ_m` be the corner angle of `face[m]` at `i`
//! (computed as `atan2(|a×b|, a·b)` with `a = x_{fan[m]} − x_i`, `b = x_{fan[m+1]} − x_i`)
//! and `Θ = Σ_m φ_m` the total angle. The neighbour `fan[m]` gets the domain coordinates
//!
//! ```text
//! u_m = r_m (cos θ_m, sin θ_m),   θ_m = σ Σ_{l<m} φ_l,   r_m = |x_{fan[m]} − x_i|,
//! ```
//!
//! so angles are measured **counter-clockwise from `fan[0]`**, which sits on the positive
//! first axis (`θ_0 = 0`), and the vertex itself is the origin. The angle scale is
//! - `σ = 2π/Θ` for an interior vertex (the wedges close up to a full turn);
//! - `σ = 1` for a boundary vertex (no rescaling; `fan[0]` is the boundary neighbour that
//!   starts the fan and `θ_h = Θ` for the last one). This rule is chosen over the half-disc
//!   `σ = π/Θ` because it keeps every boundary star an exact isometry on flat and
//!   developable meshes (a square's corner has `Θ = π/2`; the half-disc would stretch it to
//!   `π`), so exactness tests on planar meshes hold at the boundary too.
//!
//! A surface point with weights `(b_i, b_j, b_k)` in `face[m]` (`j = fan[m]`, `k = fan[m+1]`)
//! maps to `p̃ = b_j u_m + b_k u_{m+1}` ([`PolarCoordinates::map_point`]): affine on each
//! wedge, exact at the 1-ring and `0` at the vertex.
//!
//! # 2-ring placement
//! The 2-ring of `i` is the set of vertices, other than `i` and its 1-ring, of the faces that
//! touch the 1-ring. They are placed in passes: a face `(p, q, w)` (CCW) with exactly two
//! vertices `p, q` already placed (at `P, Q`) and `w` not yet placed proposes
//!
//! ```text
//! W = P + ξ (Q − P) + η (Q − P)^⊥,   ξ = (x_w − x_p)·e / |e|²,   η = |(x_w − x_p) × e| / |e|²,
//! ```
//!
//! with `e = x_q − x_p` and `(a, b)^⊥ = (−b, a)`: the real triangle, scaled to the mapped edge
//! `PQ` and glued to it on the side that keeps the orientation (a similarity, so the shape is
//! exact). Pass 1 starts from the 1-ring (so it places the vertices across the mapped 1-ring
//! edges); each later pass starts from everything placed so far. **A vertex proposed by
//! several faces in the same pass gets the mean of the proposals**; once placed it is not
//! moved. The passes stop when no face proposes anything. On a flat mesh every proposal is
//! the exact position, so the 2-ring is an exact isometry too.
//!
//! All vertices are processed in parallel (rayon) in fixed blocks; the arrays are the same as
//! with [`PolarOptions::parallel`] off.
//!
//! ```
//! use dg_mesh::{generators, polar::PolarCoordinates, SurfacePoint, VertexId};
//! let mesh = generators::planar_grid::<f64>(5, 5, 1.0, 1.0)?;
//! let polar = PolarCoordinates::compute(&mesh);
//! let v = VertexId(12); // the centre, valence 6
//! let ring = polar.one_ring(v);
//! assert_eq!(ring.len(), 6);
//! // Flat interior vertex: no rescaling, and the first neighbour is on the first axis.
//! assert!((polar.angle_scale(v) - 1.0).abs() < 1e-15);
//! assert!(ring[0].1.y.abs() < 1e-15);
//! // The vertex itself maps to the origin.
//! let at_v = SurfacePoint::at_vertex(&mesh, v)?;
//! assert!(polar.map_point(v, &at_v)?.norm() < 1e-15);
//! assert_eq!(polar.two_ring(v).len(), 12);
//! # Ok::<(), dg_mesh::MeshError>(())
//! ```

use crate::{FaceId, MeshError, SurfacePoint, Topology, TriMesh, VertexId};
use dg_core::{Real, Vector2, Vector3, epsilon, lit};
use rayon::prelude::*;
use std::cell::RefCell;

/// Vertices per parallel task.
const BLOCK: usize = 1024;

/// What to compute in [`PolarCoordinates::compute_with`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PolarOptions {
    /// Also place the 2-ring (default `true`).
    pub two_ring: bool,
    /// Use rayon (default `true`); the result is identical either way.
    pub parallel: bool,
}

impl Default for PolarOptions {
    fn default() -> Self {
        Self {
            two_ring: true,
            parallel: true,
        }
    }
}

/// Condition of a vertex star.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum PolarStatus {
    /// All radii and corner angles are positive, `Θ > 0`, and every scaled wedge
    /// `σ φ_m` is below `π`.
    Regular,
    /// The vertex has no face: empty rings, `Θ = 0`, `σ = 1`.
    Isolated,
    /// A neighbour coincides with the vertex, a corner angle is zero, the total angle is
    /// zero, or a scaled wedge reaches `π` (the mapped star is not a proper fan of
    /// triangles). The coordinates are finite (`σ = 1` if `Θ = 0`), but fits built on them
    /// are ill-posed: treat the vertex as degenerate.
    DegenerateStar,
}

/// Polar coordinates of every vertex star (see the [module docs](self) for the exact rule).
#[derive(Clone, Debug)]
pub struct PolarCoordinates<T> {
    one_offsets: Vec<u32>,
    one_ring: Vec<(VertexId, Vector2<T>)>,
    two_offsets: Vec<u32>,
    two_ring: Vec<(VertexId, Vector2<T>)>,
    star_offsets: Vec<u32>,
    /// Per star face: the face and the corner of the centre vertex in it.
    star: Vec<(FaceId, u8)>,
    angle_sum: Vec<T>,
    angle_scale: Vec<T>,
    status: Vec<PolarStatus>,
    has_two_ring: bool,
}

/// Results of one block of vertices.
struct BlockOut<T> {
    one_len: Vec<u32>,
    one: Vec<(VertexId, Vector2<T>)>,
    two_len: Vec<u32>,
    two: Vec<(VertexId, Vector2<T>)>,
    star: Vec<(FaceId, u8)>,
    angle_sum: Vec<T>,
    angle_scale: Vec<T>,
    status: Vec<PolarStatus>,
}

/// Per-thread scratch: `slot[v]` is valid when `stamp[v] == generation`.
#[derive(Default)]
struct Scratch {
    stamp: Vec<u32>,
    slot: Vec<u32>,
    generation: u32,
}

impl Scratch {
    fn begin(&mut self, n: usize) {
        if self.stamp.len() < n {
            self.stamp = vec![0; n];
            self.slot = vec![0; n];
            self.generation = 0;
        }
        self.generation = self.generation.wrapping_add(1);
        if self.generation == 0 {
            self.stamp.iter_mut().for_each(|s| *s = 0);
            self.generation = 1;
        }
    }
    fn get(&self, v: u32) -> Option<u32> {
        (self.stamp[v as usize] == self.generation).then(|| self.slot[v as usize])
    }
    fn set(&mut self, v: u32, slot: u32) {
        self.stamp[v as usize] = self.generation;
        self.slot[v as usize] = slot;
    }
}

thread_local! {
    static SCRATCH: RefCell<Scratch> = RefCell::new(Scratch::default());
}

fn corner_angle<T: Real>(a: &Vector3<T>, b: &Vector3<T>) -> T {
    a.cross(b).norm().atan2(a.dot(b))
}

/// Unfolds the CCW face `(p, q, w)` onto the mapped edge `P → Q` (see the module docs).
fn unfold<T: Real>(
    xp: &Vector3<T>,
    xq: &Vector3<T>,
    xw: &Vector3<T>,
    pp: &Vector2<T>,
    qq: &Vector2<T>,
) -> Option<Vector2<T>> {
    let e = xq - xp;
    let e2 = e.norm_squared();
    if e2 <= T::zero() {
        return None;
    }
    let a = xw - xp;
    let xi = a.dot(&e) / e2;
    let eta = a.cross(&e).norm() / e2;
    let d = qq - pp;
    let perp = Vector2::new(-d.y, d.x);
    Some(pp + d * xi + perp * eta)
}

impl<T: Real> PolarCoordinates<T> {
    /// Polar coordinates of every vertex, with the 2-ring, in parallel.
    pub fn compute(mesh: &TriMesh<T>) -> Self {
        Self::compute_with(mesh, &PolarOptions::default())
    }

    /// Polar coordinates with options (2-ring or not, parallel or sequential).
    pub fn compute_with(mesh: &TriMesh<T>, options: &PolarOptions) -> Self {
        let n = mesh.n_vertices();
        let blocks: Vec<(usize, usize)> = (0..n.div_ceil(BLOCK))
            .map(|b| (b * BLOCK, ((b + 1) * BLOCK).min(n)))
            .collect();
        let work =
            |&(first, end): &(usize, usize)| compute_block(mesh, first, end, options.two_ring);
        let outs: Vec<BlockOut<T>> = if options.parallel {
            blocks.par_iter().map(work).collect()
        } else {
            blocks.iter().map(work).collect()
        };
        let concat_offsets = |lens: &mut dyn Iterator<Item = u32>| {
            let mut off = Vec::with_capacity(n + 1);
            off.push(0u32);
            let mut acc = 0u32;
            for l in lens {
                acc += l;
                off.push(acc);
            }
            off
        };
        let one_offsets = concat_offsets(&mut outs.iter().flat_map(|o| o.one_len.iter().copied()));
        let two_offsets = concat_offsets(&mut outs.iter().flat_map(|o| o.two_len.iter().copied()));
        let topo = mesh.topology();
        let star_offsets =
            concat_offsets(&mut (0..n as u32).map(|v| topo.vertex_degree(VertexId(v)) as u32));
        let mut result = Self {
            one_offsets,
            one_ring: Vec::with_capacity(outs.iter().map(|o| o.one.len()).sum()),
            two_offsets,
            two_ring: Vec::with_capacity(outs.iter().map(|o| o.two.len()).sum()),
            star_offsets,
            star: Vec::with_capacity(3 * mesh.n_faces()),
            angle_sum: Vec::with_capacity(n),
            angle_scale: Vec::with_capacity(n),
            status: Vec::with_capacity(n),
            has_two_ring: options.two_ring,
        };
        for o in outs {
            result.one_ring.extend(o.one);
            result.two_ring.extend(o.two);
            result.star.extend(o.star);
            result.angle_sum.extend(o.angle_sum);
            result.angle_scale.extend(o.angle_scale);
            result.status.extend(o.status);
        }
        result
    }

    /// Number of vertices covered.
    pub fn n_vertices(&self) -> usize {
        self.status.len()
    }

    /// Whether the 2-ring was computed ([`PolarOptions::two_ring`]).
    pub fn has_two_ring(&self) -> bool {
        self.has_two_ring
    }

    /// The 1-ring of `v` in the domain: `(fan[m], u_m)` in fan order
    /// ([`Topology::vertex_fan`]); `u_0` lies on the positive first axis.
    ///
    /// # Panics
    /// If `v` is out of range.
    pub fn one_ring(&self, v: VertexId) -> &[(VertexId, Vector2<T>)] {
        let i = v.index();
        &self.one_ring[self.one_offsets[i] as usize..self.one_offsets[i + 1] as usize]
    }

    /// The 2-ring of `v` placed by unfolding (module docs), in placement order; empty when
    /// the 2-ring was not computed.
    ///
    /// # Panics
    /// If `v` is out of range.
    pub fn two_ring(&self, v: VertexId) -> &[(VertexId, Vector2<T>)] {
        let i = v.index();
        &self.two_ring[self.two_offsets[i] as usize..self.two_offsets[i + 1] as usize]
    }

    /// Total angle `Θ = Σ φ_m` at `v` (radians).
    ///
    /// # Panics
    /// If `v` is out of range.
    pub fn angle_sum(&self, v: VertexId) -> T {
        self.angle_sum[v.index()]
    }

    /// Angle scale `σ` at `v`: `2π/Θ` inside, `1` on the boundary (and for isolated or
    /// zero-angle stars).
    ///
    /// # Panics
    /// If `v` is out of range.
    pub fn angle_scale(&self, v: VertexId) -> T {
        self.angle_scale[v.index()]
    }

    /// Condition of the star of `v`.
    ///
    /// # Panics
    /// If `v` is out of range.
    pub fn status(&self, v: VertexId) -> PolarStatus {
        self.status[v.index()]
    }

    /// The vertices whose status is [`PolarStatus::DegenerateStar`].
    pub fn degenerate_vertices(&self) -> Vec<VertexId> {
        (0..self.status.len() as u32)
            .map(VertexId)
            .filter(|&v| self.status(v) == PolarStatus::DegenerateStar)
            .collect()
    }

    /// Maps a surface point of a face of the star of `v` into `v`'s domain:
    /// `p̃ = b_j u_m + b_k u_{m+1}` for `point.face = face[m] = (v, fan[m], fan[m+1])`, where
    /// `b_j, b_k` are the point's weights of `fan[m]` and `fan[m+1]`.
    ///
    /// # Errors
    /// [`MeshError::VertexOutOfRange`]; [`MeshError::FaceNotInStar`] if `point.face` does not
    /// contain `v`.
    pub fn map_point(&self, v: VertexId, point: &SurfacePoint<T>) -> Result<Vector2<T>, MeshError> {
        let i = v.index();
        if i >= self.n_vertices() {
            return Err(MeshError::VertexOutOfRange {
                vertex: v,
                n_vertices: self.n_vertices(),
            });
        }
        let star = &self.star[self.star_offsets[i] as usize..self.star_offsets[i + 1] as usize];
        let m = star
            .iter()
            .position(|s| s.0 == point.face)
            .ok_or(MeshError::FaceNotInStar {
                vertex: v,
                face: point.face,
            })?;
        let c = star[m].1 as usize;
        let ring = self.one_ring(v);
        let (uj, uk) = (ring[m].1, ring[(m + 1) % ring.len()].1);
        Ok(uj * point.bary[(c + 1) % 3] + uk * point.bary[(c + 2) % 3])
    }
}

fn compute_block<T: Real>(
    mesh: &TriMesh<T>,
    first: usize,
    end: usize,
    with_two_ring: bool,
) -> BlockOut<T> {
    let topo = mesh.topology();
    let count = end - first;
    let mut out = BlockOut {
        one_len: Vec::with_capacity(count),
        one: Vec::new(),
        two_len: Vec::with_capacity(count),
        two: Vec::new(),
        star: Vec::new(),
        angle_sum: Vec::with_capacity(count),
        angle_scale: Vec::with_capacity(count),
        status: Vec::with_capacity(count),
    };
    SCRATCH.with(|cell| {
        let mut scratch = cell.borrow_mut();
        let mut edges: Vec<Vector3<T>> = Vec::new();
        let mut phi: Vec<T> = Vec::new();
        let mut placed: Vec<(u32, Vector2<T>)> = Vec::new();
        let mut candidates: Vec<FaceId> = Vec::new();
        let mut proposals: Vec<(u32, Vector2<T>, u32)> = Vec::new();
        for vi in first..end {
            let v = VertexId(vi as u32);
            let one_start = out.one.len();
            let status = one_ring(mesh, v, &mut edges, &mut phi, &mut out);
            out.one_len.push((out.one.len() - one_start) as u32);
            out.status.push(status);
            let two_start = out.two.len();
            if with_two_ring && status != PolarStatus::Isolated {
                two_ring(
                    mesh,
                    topo,
                    v,
                    &out.one[one_start..],
                    &mut scratch,
                    &mut placed,
                    &mut candidates,
                    &mut proposals,
                    &mut out.two,
                );
            }
            out.two_len.push((out.two.len() - two_start) as u32);
        }
    });
    out
}

/// Appends the 1-ring coordinates, star faces, Θ and σ of `v`; returns the status.
/// (Positions are finite after validation, so every comparison below is ordered.)
fn one_ring<T: Real>(
    mesh: &TriMesh<T>,
    v: VertexId,
    edges: &mut Vec<Vector3<T>>,
    phi: &mut Vec<T>,
    out: &mut BlockOut<T>,
) -> PolarStatus {
    let topo = mesh.topology();
    let fan = topo.vertex_fan(v);
    let faces = topo.vertex_faces(v);
    let x = mesh.position(v);
    for &f in faces {
        let c = mesh
            .face_vertices(f)
            .iter()
            .position(|&w| w == v)
            .unwrap_or(0);
        out.star.push((f, c as u8));
    }
    if faces.is_empty() {
        out.angle_sum.push(T::zero());
        out.angle_scale.push(T::one());
        return PolarStatus::Isolated;
    }
    let boundary = topo.is_boundary_vertex(v);
    let h = faces.len();
    let mut degenerate = false;
    edges.clear();
    edges.extend(fan.iter().map(|&w| mesh.position(w) - x));
    phi.clear();
    for m in 0..h {
        let p = corner_angle(&edges[m], &edges[(m + 1) % fan.len()]);
        degenerate |= p <= T::zero();
        phi.push(p);
    }
    let theta_total = phi.iter().fold(T::zero(), |s, &p| s + p);
    let sigma = if boundary || theta_total <= epsilon::<T>() {
        T::one()
    } else {
        T::two_pi() / theta_total
    };
    degenerate |= theta_total <= epsilon::<T>();
    degenerate |= phi.iter().any(|&p| sigma * p >= T::pi());
    let mut theta = T::zero();
    for (m, &w) in fan.iter().enumerate() {
        let r = edges[m].norm();
        degenerate |= r <= T::zero();
        let (sin, cos) = theta.sin_cos();
        out.one.push((w, Vector2::new(r * cos, r * sin)));
        if m < h {
            theta += sigma * phi[m];
        }
    }
    out.angle_sum.push(theta_total);
    out.angle_scale.push(sigma);
    if degenerate {
        PolarStatus::DegenerateStar
    } else {
        PolarStatus::Regular
    }
}

/// Appends the 2-ring placement of `v` (module docs) to `two`.
#[allow(clippy::too_many_arguments)]
fn two_ring<T: Real>(
    mesh: &TriMesh<T>,
    topo: &Topology,
    v: VertexId,
    ring: &[(VertexId, Vector2<T>)],
    scratch: &mut Scratch,
    placed: &mut Vec<(u32, Vector2<T>)>,
    candidates: &mut Vec<FaceId>,
    proposals: &mut Vec<(u32, Vector2<T>, u32)>,
    two: &mut Vec<(VertexId, Vector2<T>)>,
) {
    scratch.begin(mesh.n_vertices());
    placed.clear();
    candidates.clear();
    placed.push((v.0, Vector2::zeros()));
    scratch.set(v.0, 0);
    for &(w, u) in ring {
        if scratch.get(w.0).is_none() {
            scratch.set(w.0, placed.len() as u32);
            placed.push((w.0, u));
        }
    }
    let n_ring = placed.len() as u32;
    // Faces touching the 1-ring but not v, each listed once (by its first 1-ring vertex).
    for (slot, &(a, _)) in placed.iter().enumerate().skip(1) {
        for &g in topo.vertex_faces(VertexId(a)) {
            let gv = mesh.faces()[g.index()];
            if gv.contains(&v.0) {
                continue;
            }
            let first = gv
                .iter()
                .filter_map(|&w| scratch.get(w))
                .filter(|&s| s > 0 && s < n_ring)
                .min();
            if first == Some(slot as u32) {
                candidates.push(g);
            }
        }
    }
    loop {
        proposals.clear();
        let mut k = 0;
        while k < candidates.len() {
            let g = candidates[k];
            let gv = mesh.faces()[g.index()];
            let slots = gv.map(|w| scratch.get(w));
            let n_placed = slots.iter().filter(|s| s.is_some()).count();
            if n_placed == 3 {
                candidates.remove(k);
                continue;
            }
            if n_placed < 2 {
                k += 1;
                continue;
            }
            // Rotate so that the unplaced vertex is corner 2: face (p, q, w) CCW.
            let c = slots.iter().position(Option::is_none).unwrap_or(2);
            let (p, q, w) = (gv[(c + 1) % 3], gv[(c + 2) % 3], gv[c]);
            let (sp, sq) = (
                slots[(c + 1) % 3].unwrap_or(0),
                slots[(c + 2) % 3].unwrap_or(0),
            );
            let pos = |i: u32| mesh.positions()[i as usize];
            if let Some(wpos) = unfold(
                &pos(p),
                &pos(q),
                &pos(w),
                &placed[sp as usize].1,
                &placed[sq as usize].1,
            ) {
                match proposals.iter_mut().find(|pr| pr.0 == w) {
                    Some(pr) => {
                        pr.1 += wpos;
                        pr.2 += 1;
                    }
                    None => proposals.push((w, wpos, 1)),
                }
            }
            // Keep candidate order stable for determinism: remove by shifting.
            candidates.remove(k);
        }
        if proposals.is_empty() {
            break;
        }
        for &(w, sum, count) in proposals.iter() {
            let u = sum / lit::<T>(f64::from(count));
            scratch.set(w, placed.len() as u32);
            placed.push((w, u));
            two.push((VertexId(w), u));
        }
    }
}
