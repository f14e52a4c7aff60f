//! Polar (discrete log-map) coordinates of vertex stars, and the 2-ring unfolding.
//!
//! # The rule (docs/METHOD.md, step 1)
//! For vertex `i` with CCW fan `fan[0..]` ([`Topology::vertex_fan`]) and star faces
//! `face[m] = (i, fan[m], fan[m+1])`, let `φ_m` be the corner angle of `face[m]` at `i`
//! ([`IntrinsicGeometry::corner_angle`]) and `Θ = Σ_m φ_m` the total angle. The neighbour
//! `fan[m]` gets the domain coordinates
//!
//! ```text
//! u_m = r_m (cos θ_m, sin θ_m),   θ_m = σ Σ_{l<m} φ_l,   r_m = |x_{fan[m]} − x_i|   (the edge length),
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
//! W = P + ξ (Q − P) + η (Q − P)^⊥,   ξ = l_pw cos α / l_pq,   η = l_pw sin α / l_pq,
//! ```
//!
//! with `α` the corner angle at `p` and `l` the edge lengths of the face (read from
//! [`IntrinsicGeometry`]) and `(a, b)^⊥ = (−b, a)`: the real triangle, scaled to the mapped
//! edge `PQ` and glued to it on the side that keeps the orientation (a similarity, so the shape
//! is exact). Pass 1 starts from the 1-ring (so it places the vertices across the mapped
//! 1-ring edges); each later pass only looks at the faces of the vertices placed by the pass
//! before, so the placement costs time linear in the number of faces around the 1-ring. **A
//! vertex proposed by several faces in the same pass gets the mean of the proposals**; once
//! placed it is not moved. The passes stop when no face proposes anything. On a flat mesh every
//! proposal is the exact position, so the 2-ring is an exact isometry too.
//!
//! At very high valence the placement stops after the pass at which
//! [`PolarOptions::max_two_ring`] vertices are placed, and the 2-ring is cut to that many of the
//! placed entries, those of smallest domain radius (placement order kept): the kept vertices are
//! among those of least unfolding depth, not necessarily the nearest of the whole 2-ring. Time,
//! storage and the fits on it stay bounded; [`PolarCoordinates::is_two_ring_capped`] reports
//! it.
//!
//! # Numerics and layout
//! Lengths and angles come from [`IntrinsicGeometry`] (overflow-free), so the chart is the same
//! at any scale (`1e±100` in `f64`) up to rounding, and never NaN: a zero-length edge gives a
//! [`PolarStatus::DegenerateStar`] and no proposals. Rows are flat ([`Csr`]), built in parallel
//! in fixed chunks: the arrays do not depend on [`PolarOptions::parallelism`].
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

use crate::scratch::StampMap;
use crate::{
    Csr, FaceId, HalfEdgeId, IntrinsicGeometry, MeshError, SurfacePoint, Topology, TriMesh,
    VertexId,
};
use dg_core::{Parallelism, Real, Vector2, from_usize};

/// The default cap on the 2-ring size (see the [module docs](self)).
pub const DEFAULT_MAX_TWO_RING: usize = 128;

/// Options of [`PolarCoordinates::compute_with`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub struct PolarOptions {
    /// Also place the 2-ring (default `true`).
    pub two_ring: bool,
    /// The cap on the 2-ring size (default [`DEFAULT_MAX_TWO_RING`]).
    pub max_two_ring: usize,
    /// Rayon or the calling thread (default rayon); the result is identical either way.
    pub parallelism: Parallelism,
}

impl Default for PolarOptions {
    fn default() -> Self {
        Self {
            two_ring: true,
            max_two_ring: DEFAULT_MAX_TWO_RING,
            parallelism: Parallelism::default(),
        }
    }
}

impl PolarOptions {
    /// These options with or without the 2-ring.
    #[must_use]
    pub fn with_two_ring(mut self, two_ring: bool) -> Self {
        self.two_ring = two_ring;
        self
    }

    /// These options with another 2-ring cap.
    #[must_use]
    pub fn with_max_two_ring(mut self, max_two_ring: usize) -> Self {
        self.max_two_ring = max_two_ring;
        self
    }

    /// These options with another parallelism.
    #[must_use]
    pub fn with_parallelism(mut self, parallelism: Parallelism) -> Self {
        self.parallelism = parallelism;
        self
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

/// Per-vertex scalars of a chart.
#[derive(Clone, Copy, Debug, PartialEq)]
struct StarInfo<T> {
    angle_sum: T,
    angle_scale: T,
    status: PolarStatus,
    two_ring_capped: bool,
}

/// Polar coordinates of every vertex star (see the [module docs](self) for the exact rule).
#[derive(Clone, Debug)]
pub struct PolarCoordinates<T> {
    one_ring: Csr<(VertexId, Vector2<T>)>,
    two_ring: Csr<(VertexId, Vector2<T>)>,
    /// Per star face: the face and the corner of the centre vertex in it.
    star: Csr<(FaceId, u8)>,
    info: Vec<StarInfo<T>>,
    has_two_ring: bool,
}

/// Per-task scratch of the 2-ring placement (reused across vertices; never changes results).
struct Placement<T: Real> {
    /// Vertex → local index in `nodes`.
    slots: StampMap,
    /// Local vertices: id, position once placed, proposal sum and count.
    nodes: Vec<Node<T>>,
    /// Candidate faces: `(face, its vertices' local indices in face order)`.
    faces: Vec<(FaceId, [u32; 3])>,
    /// Local vertex → candidate faces containing it (flat rows).
    adjacency_offsets: Vec<u32>,
    adjacency: Vec<u32>,
    /// Per candidate face: the last pass that looked at it (`u32::MAX` once all three placed).
    face_pass: Vec<u32>,
    frontier: Vec<u32>,
    proposed: Vec<u32>,
    two: Vec<(VertexId, Vector2<T>)>,
    ranked: Vec<(T, u32)>,
}

impl<T: Real> Placement<T> {
    fn new() -> Self {
        Self {
            slots: StampMap::default(),
            nodes: Vec::new(),
            faces: Vec::new(),
            adjacency_offsets: Vec::new(),
            adjacency: Vec::new(),
            face_pass: Vec::new(),
            frontier: Vec::new(),
            proposed: Vec::new(),
            two: Vec::new(),
            ranked: Vec::new(),
        }
    }
}

#[derive(Clone, Copy)]
struct Node<T: Real> {
    id: u32,
    placed: bool,
    position: Vector2<T>,
    sum: Vector2<T>,
    count: u32,
}

impl<T: Real> PolarCoordinates<T> {
    /// Polar coordinates of every vertex, with the 2-ring, in parallel.
    pub fn compute(mesh: &TriMesh<T>) -> Self {
        Self::compute_with(mesh, &PolarOptions::default())
    }

    /// Polar coordinates with options (2-ring or not, its cap, parallelism).
    pub fn compute_with(mesh: &TriMesh<T>, options: &PolarOptions) -> Self {
        let geometry = IntrinsicGeometry::new_with(mesh, options.parallelism);
        Self::compute_on(mesh, &geometry, options)
    }

    /// Polar coordinates from intrinsic geometry the caller already has (of `mesh`).
    ///
    /// # Panics
    /// If `geometry` was computed for a mesh with another number of faces (a contract breach).
    pub fn compute_on(
        mesh: &TriMesh<T>,
        geometry: &IntrinsicGeometry<T>,
        options: &PolarOptions,
    ) -> Self {
        assert_eq!(
            geometry.lengths().len(),
            3 * mesh.n_faces(),
            "PolarCoordinates: intrinsic geometry of another mesh"
        );
        let topo = mesh.topology();
        let n = mesh.n_vertices();
        let star = Csr::from_fn(n, options.parallelism, |i, out| {
            let v = VertexId(i as u32);
            out.extend(
                topo.vertex_half_edges(v)
                    .iter()
                    .map(|h| (h.face(), h.corner() as u8)),
            );
        });
        let (one_ring, info) = Csr::build(
            n,
            options.parallelism,
            || (),
            |_, i, out| one_ring(topo, geometry, VertexId(i as u32), out),
        );
        let mut info = info;
        let two_ring = if options.two_ring {
            let cap = options.max_two_ring.max(1);
            let (rows, capped) =
                Csr::build(n, options.parallelism, Placement::new, |scratch, i, out| {
                    let v = VertexId(i as u32);
                    if info[i].status == PolarStatus::Isolated {
                        return false;
                    }
                    two_ring(mesh, topo, geometry, v, one_ring.row(i), cap, scratch, out)
                });
            for (inf, c) in info.iter_mut().zip(capped) {
                inf.two_ring_capped = c;
            }
            rows
        } else {
            Csr::from_fn(n, Parallelism::Sequential, |_, _| {})
        };
        Self {
            one_ring,
            two_ring,
            star,
            info,
            has_two_ring: options.two_ring,
        }
    }

    /// Number of vertices covered.
    pub fn n_vertices(&self) -> usize {
        self.info.len()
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
        self.one_ring.row(v.index())
    }

    /// The 2-ring of `v` placed by unfolding (module docs), in placement order; empty when
    /// the 2-ring was not computed.
    ///
    /// # Panics
    /// If `v` is out of range.
    pub fn two_ring(&self, v: VertexId) -> &[(VertexId, Vector2<T>)] {
        self.two_ring.row(v.index())
    }

    /// Whether the 2-ring of `v` was cut to [`PolarOptions::max_two_ring`] entries.
    ///
    /// # Panics
    /// If `v` is out of range.
    pub fn is_two_ring_capped(&self, v: VertexId) -> bool {
        self.info[v.index()].two_ring_capped
    }

    /// Total angle `Θ = Σ φ_m` at `v` (radians).
    ///
    /// # Panics
    /// If `v` is out of range.
    pub fn angle_sum(&self, v: VertexId) -> T {
        self.info[v.index()].angle_sum
    }

    /// Angle scale `σ` at `v`: `2π/Θ` inside, `1` on the boundary (and for isolated or
    /// zero-angle stars).
    ///
    /// # Panics
    /// If `v` is out of range.
    pub fn angle_scale(&self, v: VertexId) -> T {
        self.info[v.index()].angle_scale
    }

    /// Condition of the star of `v`.
    ///
    /// # Panics
    /// If `v` is out of range.
    pub fn status(&self, v: VertexId) -> PolarStatus {
        self.info[v.index()].status
    }

    /// The vertices whose status is [`PolarStatus::DegenerateStar`].
    pub fn degenerate_vertices(&self) -> Vec<VertexId> {
        (0..self.info.len() as u32)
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
        let star = self.star.row(i);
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

/// Writes the 1-ring coordinates of `v` to `out`; returns its scalars.
fn one_ring<T: Real>(
    topo: &Topology,
    geometry: &IntrinsicGeometry<T>,
    v: VertexId,
    out: &mut Vec<(VertexId, Vector2<T>)>,
) -> StarInfo<T> {
    let fan = topo.vertex_fan(v);
    let half_edges = topo.vertex_half_edges(v);
    let mut info = StarInfo {
        angle_sum: T::zero(),
        angle_scale: T::one(),
        status: PolarStatus::Isolated,
        two_ring_capped: false,
    };
    if half_edges.is_empty() {
        return info;
    }
    let boundary = fan.len() > half_edges.len();
    let mut degenerate = false;
    let mut theta_total = T::zero();
    for &h in half_edges {
        let p = geometry.corner_angle(h);
        degenerate |= p <= T::zero();
        theta_total += p;
    }
    let sigma = if boundary || theta_total <= T::zero() {
        T::one()
    } else {
        T::two_pi() / theta_total
    };
    degenerate |= theta_total <= T::zero();
    degenerate |= half_edges
        .iter()
        .any(|&h| sigma * geometry.corner_angle(h) >= T::pi());
    let mut theta = T::zero();
    for (m, &w) in fan.iter().enumerate() {
        // Half-edge m runs v → fan[m]; the last fan entry of a boundary vertex is the origin
        // of the previous half-edge of the last face.
        let r = if m < half_edges.len() {
            geometry.length(half_edges[m])
        } else {
            geometry.length(half_edges[m - 1].prev())
        };
        degenerate |= r <= T::zero();
        // θ_0 = 0 exactly: no trigonometry for the first neighbour.
        let (sin, cos) = if m == 0 {
            (T::zero(), T::one())
        } else {
            theta.sin_cos()
        };
        out.push((w, Vector2::new(r * cos, r * sin)));
        if m < half_edges.len() {
            theta += sigma * geometry.corner_angle(half_edges[m]);
        }
    }
    info.angle_sum = theta_total;
    info.angle_scale = sigma;
    info.status = if degenerate {
        PolarStatus::DegenerateStar
    } else {
        PolarStatus::Regular
    };
    info
}

/// The proposal of the CCW face whose corner `c` is unplaced: `W` from the placed `P` (corner
/// `c + 1`) and `Q` (corner `c + 2`), or `None` for a zero-length edge `PQ`.
fn unfold<T: Real>(
    geometry: &IntrinsicGeometry<T>,
    face: FaceId,
    c: usize,
    pp: &Vector2<T>,
    qq: &Vector2<T>,
) -> Option<Vector2<T>> {
    // Half-edge p → q is the one leaving corner c + 1; its previous one runs w → p.
    let h = HalfEdgeId::of_face(face, (c + 1) % 3);
    let l_pq = geometry.length(h);
    if l_pq <= T::zero() || !l_pq.is_finite() {
        return None;
    }
    let ratio = geometry.length(h.prev()) / l_pq;
    let (sin, cos) = geometry.corner_angle(h).sin_cos();
    let (xi, eta) = (ratio * cos, ratio * sin);
    let d = qq - pp;
    let perp = Vector2::new(-d.y, d.x);
    Some(pp + d * xi + perp * eta)
}

/// Places the 2-ring of `v` (module docs) into `out`; returns whether it was capped.
#[allow(clippy::too_many_arguments)]
fn two_ring<T: Real>(
    mesh: &TriMesh<T>,
    topo: &Topology,
    geometry: &IntrinsicGeometry<T>,
    v: VertexId,
    ring: &[(VertexId, Vector2<T>)],
    cap: usize,
    s: &mut Placement<T>,
    out: &mut Vec<(VertexId, Vector2<T>)>,
) -> bool {
    s.slots.begin(mesh.n_vertices());
    s.nodes.clear();
    s.faces.clear();
    s.two.clear();
    let node = |id: u32, placed: bool, position: Vector2<T>| Node {
        id,
        placed,
        position,
        sum: Vector2::zeros(),
        count: 0,
    };
    s.slots.set(v.0, 0);
    s.nodes.push(node(v.0, true, Vector2::zeros()));
    for &(w, u) in ring {
        if s.slots.get(w.0).is_none() {
            s.slots.set(w.0, s.nodes.len() as u32);
            s.nodes.push(node(w.0, true, u));
        }
    }
    let n_ring = s.nodes.len() as u32;
    // Faces touching the 1-ring but not v, each listed once (by its first 1-ring vertex).
    let faces = mesh.faces();
    for slot in 1..n_ring {
        let a = VertexId(s.nodes[slot as usize].id);
        for &f in topo.vertex_faces(a) {
            let gv = faces[f.index()];
            let mut first = u32::MAX;
            let mut touches_v = false;
            for &w in &gv {
                match s.slots.get(w) {
                    Some(0) => touches_v = true,
                    Some(k) if k < n_ring => first = first.min(k),
                    _ => {}
                }
            }
            if touches_v || first != slot {
                continue;
            }
            let mut local = [0u32; 3];
            for (k, &w) in gv.iter().enumerate() {
                local[k] = match s.slots.get(w) {
                    Some(k) => k,
                    None => {
                        let k = s.nodes.len() as u32;
                        s.slots.set(w, k);
                        s.nodes.push(node(w, false, Vector2::zeros()));
                        k
                    }
                };
            }
            s.faces.push((f, local));
        }
    }
    // Local vertex → candidate faces, by counting.
    let n_nodes = s.nodes.len();
    s.adjacency_offsets.clear();
    s.adjacency_offsets.resize(n_nodes + 1, 0);
    for (_, local) in &s.faces {
        for &k in local {
            s.adjacency_offsets[k as usize + 1] += 1;
        }
    }
    for k in 0..n_nodes {
        s.adjacency_offsets[k + 1] += s.adjacency_offsets[k];
    }
    s.adjacency.clear();
    s.adjacency.resize(s.adjacency_offsets[n_nodes] as usize, 0);
    {
        let mut fill: Vec<u32> = s.adjacency_offsets[..n_nodes].to_vec();
        for (fi, (_, local)) in s.faces.iter().enumerate() {
            for &k in local {
                s.adjacency[fill[k as usize] as usize] = fi as u32;
                fill[k as usize] += 1;
            }
        }
    }
    s.face_pass.clear();
    s.face_pass.resize(s.faces.len(), 0);
    s.frontier.clear();
    s.frontier.extend(1..n_ring);
    let mut pass = 0u32;
    let mut stopped = false;
    while !s.frontier.is_empty() {
        if s.two.len() >= cap {
            // Enough placed: later passes only reach vertices of greater unfolding depth.
            stopped = true;
            break;
        }
        pass += 1;
        s.proposed.clear();
        for fk in 0..s.frontier.len() {
            let x = s.frontier[fk] as usize;
            let (lo, hi) = (
                s.adjacency_offsets[x] as usize,
                s.adjacency_offsets[x + 1] as usize,
            );
            for a in lo..hi {
                let fi = s.adjacency[a] as usize;
                if s.face_pass[fi] >= pass {
                    continue; // done, or already looked at in this pass
                }
                let (face, local) = s.faces[fi];
                let placed = local.map(|k| s.nodes[k as usize].placed);
                let n_placed = placed.iter().filter(|&&p| p).count();
                if n_placed == 3 {
                    s.face_pass[fi] = u32::MAX;
                    continue;
                }
                if n_placed < 2 {
                    continue; // looked at again when a second vertex is placed
                }
                s.face_pass[fi] = pass;
                let c = placed.iter().position(|&p| !p).unwrap_or(2);
                let (pk, qk, wk) = (
                    local[(c + 1) % 3] as usize,
                    local[(c + 2) % 3] as usize,
                    local[c] as usize,
                );
                let (pp, qq) = (s.nodes[pk].position, s.nodes[qk].position);
                if let Some(w) = unfold(geometry, face, c, &pp, &qq) {
                    let node = &mut s.nodes[wk];
                    if node.count == 0 {
                        s.proposed.push(wk as u32);
                    }
                    node.sum += w;
                    node.count += 1;
                }
            }
        }
        s.frontier.clear();
        for k in 0..s.proposed.len() {
            let wk = s.proposed[k] as usize;
            let node = &mut s.nodes[wk];
            let u = if node.count == 1 {
                node.sum
            } else {
                node.sum / from_usize::<T>(node.count as usize)
            };
            node.placed = true;
            node.position = u;
            s.two.push((VertexId(node.id), u));
            s.frontier.push(wk as u32);
        }
    }
    let capped = stopped || s.two.len() > cap;
    if s.two.len() > cap {
        // Keep the `cap` entries of smallest radius, in placement order.
        s.ranked.clear();
        s.ranked.extend(
            s.two
                .iter()
                .enumerate()
                .map(|(k, (_, u))| (u.norm(), k as u32)),
        );
        s.ranked.select_nth_unstable_by(cap - 1, |a, b| {
            a.0.partial_cmp(&b.0)
                .unwrap_or(core::cmp::Ordering::Equal)
                .then(a.1.cmp(&b.1))
        });
        s.ranked.truncate(cap);
        s.ranked.sort_unstable_by_key(|r| r.1);
        out.extend(s.ranked.iter().map(|r| s.two[r.1 as usize]));
    } else {
        out.extend_from_slice(&s.two);
    }
    capped
}
