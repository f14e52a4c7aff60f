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
    /// The 2-ring entries per block of [`BLOCK`] vertices, as computed (no concatenation
    /// copy); `two_offsets` index the whole sequence of blocks.
    two_ring: Vec<Vec<(VertexId, Vector2<T>)>>,
    star_offsets: Vec<u32>,
    /// Per star face: the face and the corner of the centre vertex in it.
    star: Vec<(FaceId, u8)>,
    angle_sum: Vec<T>,
    angle_scale: Vec<T>,
    status: Vec<PolarStatus>,
    has_two_ring: bool,
}

/// One block of consecutive vertices and the parts of the flat arrays it owns.
struct Block<'a, T> {
    first: usize,
    end: usize,
    one: &'a mut [(VertexId, Vector2<T>)],
    star: &'a mut [(FaceId, u8)],
    angle_sum: &'a mut [T],
    angle_scale: &'a mut [T],
    status: &'a mut [PolarStatus],
}

/// The 2-ring of one block (its size is only known once placed).
struct TwoRingOut<T> {
    lens: Vec<u32>,
    entries: Vec<(VertexId, Vector2<T>)>,
}

/// Offsets `0, l_0, l_0 + l_1, …` of a CSR array.
fn prefix_offsets(lens: impl Iterator<Item = u32>, n: usize) -> Vec<u32> {
    let mut off = Vec::with_capacity(n + 1);
    off.push(0u32);
    let mut acc = 0u32;
    for l in lens {
        acc += l;
        off.push(acc);
    }
    off
}

/// Per-thread scratch: `slots[v].1` is valid when `slots[v].0 == generation` (stamp and slot
/// side by side, one cache line per lookup).
#[derive(Default)]
struct Scratch {
    slots: Vec<(u32, u32)>,
    generation: u32,
}

impl Scratch {
    fn begin(&mut self, n: usize) {
        if self.slots.len() < n {
            self.slots = vec![(0, 0); n];
            self.generation = 0;
        }
        self.generation = self.generation.wrapping_add(1);
        if self.generation == 0 {
            self.slots.iter_mut().for_each(|s| s.0 = 0);
            self.generation = 1;
        }
    }
    #[inline]
    fn get(&self, v: u32) -> Option<u32> {
        let (stamp, slot) = self.slots[v as usize];
        (stamp == self.generation).then_some(slot)
    }
    #[inline]
    fn set(&mut self, v: u32, slot: u32) {
        self.slots[v as usize] = (self.generation, slot);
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
        let topo = mesh.topology();
        let one_offsets = prefix_offsets(
            (0..n as u32).map(|v| topo.vertex_fan(VertexId(v)).len() as u32),
            n,
        );
        let star_offsets = prefix_offsets(
            (0..n as u32).map(|v| topo.vertex_degree(VertexId(v)) as u32),
            n,
        );
        let mut one_ring = vec![(VertexId(0), Vector2::zeros()); one_offsets[n] as usize];
        let mut star = vec![(FaceId(0), 0u8); star_offsets[n] as usize];
        let mut angle_sum = vec![T::zero(); n];
        let mut angle_scale = vec![T::one(); n];
        let mut status = vec![PolarStatus::Isolated; n];
        let mut blocks = Vec::with_capacity(n.div_ceil(BLOCK));
        {
            let mut one_rest = &mut one_ring[..];
            let mut star_rest = &mut star[..];
            let mut sum_rest = &mut angle_sum[..];
            let mut scale_rest = &mut angle_scale[..];
            let mut status_rest = &mut status[..];
            let mut first = 0;
            while first < n {
                let end = (first + BLOCK).min(n);
                let n_one = (one_offsets[end] - one_offsets[first]) as usize;
                let n_star = (star_offsets[end] - star_offsets[first]) as usize;
                let (one, r) = std::mem::take(&mut one_rest).split_at_mut(n_one);
                one_rest = r;
                let (st, r) = std::mem::take(&mut star_rest).split_at_mut(n_star);
                star_rest = r;
                let (sm, r) = std::mem::take(&mut sum_rest).split_at_mut(end - first);
                sum_rest = r;
                let (sc, r) = std::mem::take(&mut scale_rest).split_at_mut(end - first);
                scale_rest = r;
                let (stt, r) = std::mem::take(&mut status_rest).split_at_mut(end - first);
                status_rest = r;
                blocks.push(Block {
                    first,
                    end,
                    one,
                    star: st,
                    angle_sum: sm,
                    angle_scale: sc,
                    status: stt,
                });
                first = end;
            }
        }
        let work = |block: Block<'_, T>| compute_block(mesh, block, options.two_ring);
        let outs: Vec<TwoRingOut<T>> = if options.parallel {
            blocks.into_par_iter().map(work).collect()
        } else {
            blocks.into_iter().map(work).collect()
        };
        let two_offsets = prefix_offsets(outs.iter().flat_map(|o| o.lens.iter().copied()), n);
        let two_ring = outs.into_iter().map(|o| o.entries).collect();
        Self {
            one_offsets,
            one_ring,
            two_offsets,
            two_ring,
            star_offsets,
            star,
            angle_sum,
            angle_scale,
            status,
            has_two_ring: options.two_ring,
        }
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
        let (block, start) = (i / BLOCK, self.two_offsets[i - i % BLOCK]);
        &self.two_ring[block]
            [(self.two_offsets[i] - start) as usize..(self.two_offsets[i + 1] - start) as usize]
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
    block: Block<'_, T>,
    with_two_ring: bool,
) -> TwoRingOut<T> {
    let topo = mesh.topology();
    let mut out = TwoRingOut {
        lens: Vec::with_capacity(block.end - block.first),
        // A regular triangle mesh has twice as many 2-ring as 1-ring vertices: reserve that
        // (plus slack) so the block's buffer rarely grows and is copied.
        entries: if with_two_ring {
            Vec::with_capacity(2 * block.one.len() + block.one.len() / 8)
        } else {
            Vec::new()
        },
    };
    SCRATCH.with(|cell| {
        let mut scratch = cell.borrow_mut();
        let mut edges: Vec<Vector3<T>> = Vec::new();
        let mut phi: Vec<T> = Vec::new();
        let mut placed: Vec<(u32, Vector2<T>)> = Vec::new();
        let mut candidates: Vec<[u32; 3]> = Vec::new();
        let mut proposals: Vec<(u32, Vector2<T>, u32)> = Vec::new();
        let (mut one_pos, mut star_pos) = (0usize, 0usize);
        for vi in block.first..block.end {
            let v = VertexId(vi as u32);
            let n_one = topo.vertex_fan(v).len();
            let n_star = topo.vertex_degree(v);
            let ring = &mut block.one[one_pos..one_pos + n_one];
            let star = &mut block.star[star_pos..star_pos + n_star];
            one_pos += n_one;
            star_pos += n_star;
            let (status, theta, sigma) = one_ring(mesh, v, &mut edges, &mut phi, ring, star);
            let k = vi - block.first;
            block.status[k] = status;
            block.angle_sum[k] = theta;
            block.angle_scale[k] = sigma;
            let two_start = out.entries.len();
            if with_two_ring && status != PolarStatus::Isolated {
                two_ring(
                    mesh,
                    topo,
                    v,
                    ring,
                    &mut scratch,
                    &mut placed,
                    &mut candidates,
                    &mut proposals,
                    &mut out.entries,
                );
            }
            out.lens.push((out.entries.len() - two_start) as u32);
        }
    });
    out
}

/// Writes the 1-ring coordinates and star faces of `v` into `ring` and `star`; returns the
/// status, `Θ` and `σ`. (Positions are finite after validation, so every comparison below is
/// ordered.)
fn one_ring<T: Real>(
    mesh: &TriMesh<T>,
    v: VertexId,
    edges: &mut Vec<Vector3<T>>,
    phi: &mut Vec<T>,
    ring: &mut [(VertexId, Vector2<T>)],
    star: &mut [(FaceId, u8)],
) -> (PolarStatus, T, T) {
    let topo = mesh.topology();
    let fan = topo.vertex_fan(v);
    let faces = topo.vertex_faces(v);
    let x = mesh.position(v);
    for (slot, &f) in star.iter_mut().zip(faces) {
        let c = mesh.faces()[f.index()]
            .iter()
            .position(|&w| w == v.0)
            .unwrap_or(0);
        *slot = (f, c as u8);
    }
    if faces.is_empty() {
        return (PolarStatus::Isolated, T::zero(), T::one());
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
    for (m, (&w, slot)) in fan.iter().zip(ring.iter_mut()).enumerate() {
        let r = edges[m].norm();
        degenerate |= r <= T::zero();
        // θ_0 = 0 exactly: no trigonometry for the first neighbour.
        let (sin, cos) = if m == 0 {
            (T::zero(), T::one())
        } else {
            theta.sin_cos()
        };
        *slot = (w, Vector2::new(r * cos, r * sin));
        if m < h {
            theta += sigma * phi[m];
        }
    }
    let status = if degenerate {
        PolarStatus::DegenerateStar
    } else {
        PolarStatus::Regular
    };
    (status, theta_total, sigma)
}

/// Appends the 2-ring placement of `v` (module docs) to `two`.
///
/// Candidate faces are kept with their vertex ids (no re-reading of the face array per pass)
/// and compacted in place after each pass, in their original order, so proposals and
/// placements come in the same order as a naive scan that removes used faces one by one.
#[allow(clippy::too_many_arguments)]
fn two_ring<T: Real>(
    mesh: &TriMesh<T>,
    topo: &Topology,
    v: VertexId,
    ring: &[(VertexId, Vector2<T>)],
    scratch: &mut Scratch,
    placed: &mut Vec<(u32, Vector2<T>)>,
    candidates: &mut Vec<[u32; 3]>,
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
    // Face `m` of `a` is `(a, fan_a[m], fan_a[m+1])` (CCW), read from the fan of `a`
    // instead of the face array.
    for slot in 1..n_ring {
        let a = placed[slot as usize].0;
        let fan_a = topo.vertex_fan(VertexId(a));
        for m in 0..topo.vertex_degree(VertexId(a)) {
            let gv = [a, fan_a[m].0, fan_a[(m + 1) % fan_a.len()].0];
            let mut first = u32::MAX;
            let mut touches_v = false;
            for &w in &gv {
                match scratch.get(w) {
                    Some(0) => touches_v = true,
                    Some(s) if s < n_ring => first = first.min(s),
                    _ => {}
                }
            }
            if !touches_v && first == slot {
                candidates.push(gv);
            }
        }
    }
    let pos = mesh.positions();
    loop {
        proposals.clear();
        let mut keep = 0;
        for k in 0..candidates.len() {
            let gv = candidates[k];
            let slots = gv.map(|w| scratch.get(w));
            let n_placed = slots.iter().filter(|s| s.is_some()).count();
            if n_placed < 2 {
                candidates[keep] = gv;
                keep += 1;
                continue;
            }
            if n_placed == 3 {
                continue;
            }
            // Rotate so that the unplaced vertex is corner 2: face (p, q, w) CCW.
            let c = slots.iter().position(Option::is_none).unwrap_or(2);
            let (p, q, w) = (gv[(c + 1) % 3], gv[(c + 2) % 3], gv[c]);
            let (sp, sq) = (
                slots[(c + 1) % 3].unwrap_or(0),
                slots[(c + 2) % 3].unwrap_or(0),
            );
            if let Some(wpos) = unfold(
                &pos[p as usize],
                &pos[q as usize],
                &pos[w as usize],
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
        }
        candidates.truncate(keep);
        if proposals.is_empty() {
            break;
        }
        for &(w, sum, count) in proposals.iter() {
            let u = if count == 1 {
                sum
            } else {
                sum / lit::<T>(f64::from(count))
            };
            scratch.set(w, placed.len() as u32);
            placed.push((w, u));
            two.push((VertexId(w), u));
        }
    }
}
