//! The per-half-edge frames the propagation reads, taken from dg-mesh's intrinsic layer.
//!
//! Everything comes from [`dg_mesh::Topology`] (twins, outgoing half-edges of every vertex,
//! boundary flags) and [`dg_mesh::IntrinsicGeometry`] (lengths, corner angles, angle sums);
//! this module only packs the values one window crossing reads into one record per half-edge
//! for memory locality.
//!
//! Half-edge `h = 3 f + k` runs from corner `k` to corner `k + 1 (mod 3)` of face `f` with the
//! face on its left ([`dg_mesh::HalfEdgeId`]). The *frame* of `h` puts its start at `(0, 0)`,
//! its end at `(L, 0)` and the opposite corner at `(cx, cy)`, `cy >= 0`
//! ([`dg_mesh::IntrinsicGeometry::opposite_corner`]).

use dg_core::{Real, lit};
use dg_mesh::{HalfEdgeId, IntrinsicGeometry, Topology, VertexId};

/// Marker for "no twin" (boundary half-edge) and "no window".
pub(crate) const NONE: u32 = u32::MAX;

/// What crossing the face of one half-edge reads.
#[derive(Clone, Copy, Debug)]
pub(crate) struct HalfEdge<T> {
    /// Length.
    pub len: T,
    /// Opposite corner x in the frame.
    pub cx: T,
    /// Opposite corner y in the frame (`>= 0`).
    pub cy: T,
    /// Unit direction from the start to the opposite corner, `(cx, cy) / |(cx, cy)|` (zero
    /// for a zero-length edge).
    pub dir_prev: [T; 2],
    /// Unit direction from the end to the opposite corner in the mirrored frame
    /// (`x -> L - x`), `(L - cx, cy) / |(L - cx, cy)|` (zero for a zero-length edge).
    pub dir_next: [T; 2],
    /// Shorter than `√ε` times the longest side of its face: no window waits on it (its
    /// frame's angles are noise at that scale; its endpoints emit pseudo-sources instead).
    pub tiny: bool,
    /// Twin half-edge or [`NONE`].
    pub twin: u32,
    /// Start vertex.
    pub start: u32,
    /// End vertex.
    pub end: u32,
    /// Opposite vertex.
    pub opp: u32,
    /// Position in [`Frames::vout`] of the opposite vertex's outgoing half-edge in this face
    /// (`prev` of this one): the slot of this edge among those opposite that vertex.
    pub slot: u32,
}

/// Packed frames, vertex stars and pseudo-source flags of a mesh.
#[derive(Clone, Debug)]
pub(crate) struct Frames<T> {
    /// Number of vertices.
    pub n_vertices: usize,
    /// Corners of every face.
    pub faces: Vec<[u32; 3]>,
    /// Every half-edge.
    pub he: Vec<HalfEdge<T>>,
    /// CSR offsets of the outgoing half-edges of every vertex.
    pub vstart: Vec<u32>,
    /// Outgoing half-edges `3 f + k` (the vertex is corner `k` of face `f`).
    pub vout: Vec<u32>,
    /// True for vertices that emit pseudo-sources (see [`is_pseudo_source`]).
    pub pseudo: Vec<bool>,
    /// Angle at which each slot of [`Frames::vout`] leaves its vertex, counter-clockwise from
    /// the vertex's first outgoing half-edge (the sum of the corner angles before it).
    pub star_angle: Vec<T>,
    /// Angle sum of every vertex (the sum of its corner angles).
    pub theta: Vec<T>,
    /// How the faces around every pseudo-source follow each other, where its emission can
    /// be restricted to the directions its paths continue in (see [`Star`]).
    pub star: Vec<Star>,
    /// Smallest positive incident edge length of every vertex (scale of its tolerances; 1
    /// if it has none).
    pub vscale: Vec<T>,
    /// Mean edge length (over the half-edges; 1 for a mesh without faces).
    pub mean_length: T,
}

/// The faces around a vertex, in the order of [`Frames::vout`], when they can be measured as
/// one range of angles (face `m` spans `[star_angle[m], star_angle[m + 1]]`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Star {
    /// Not a pseudo-source, or its angles are not one range (a non-manifold or degenerate
    /// star): it emits into all its faces.
    Unordered,
    /// An interior vertex whose faces close up: angles are taken modulo the angle sum.
    Cycle,
    /// A boundary vertex whose faces run from one boundary edge to the other: angles from
    /// 0 to the angle sum.
    Chain,
}

/// Relative tolerance used everywhere: `0.01 √ε` (≈1.5e-10 for f64, ≈3.5e-6 for f32).
pub(crate) fn rel_tol<T: Real>() -> T {
    dg_core::epsilon::<T>().sqrt() * lit::<T>(0.01)
}

/// Whether shortest paths can bend at a vertex, so that it must emit pseudo-source windows:
/// an interior vertex whose angle sum exceeds `2π` (a saddle) or a boundary vertex whose
/// angle sum exceeds `π` (a reflex corner of the boundary). At a convex or flat vertex a
/// path through it is never shorter than the straight paths beside it, so its windows would
/// only tie with (or lose to) the direct ones. The comparison is relative, `Θ > full (1 + τ)`.
pub(crate) fn is_pseudo_source<T: Real>(angle_sum: T, boundary: bool) -> bool {
    let full = if boundary { T::pi() } else { T::two_pi() };
    angle_sum > full * (T::one() + rel_tol::<T>())
}

/// Whether half-edge `h` is shorter than `√ε` times the longest side of its face.
fn is_degenerate_edge<T: Real>(geometry: &IntrinsicGeometry<T>, h: HalfEdgeId) -> bool {
    let l = geometry.length(h);
    let longest = l
        .max(geometry.length(h.next()))
        .max(geometry.length(h.prev()));
    l <= longest * dg_core::epsilon::<T>().sqrt()
}

impl<T: Real> Frames<T> {
    /// Packs the frames of a mesh with the given connectivity and intrinsic geometry.
    pub fn new(faces: &[[u32; 3]], topology: &Topology, geometry: &IntrinsicGeometry<T>) -> Self {
        let n_vertices = topology.n_vertices();
        let nh = topology.n_half_edges();
        let mut he = (0..nh)
            .map(|h| {
                let id = HalfEdgeId(h as u32);
                let f = faces[h / 3];
                let k = h % 3;
                let c = geometry.opposite_corner(id);
                let (len, cy) = (geometry.length(id), c.y.max(T::zero()));
                // Unit vectors normalised by their own length, so that the unfoldings
                // are rotations even when rounded lengths violate the triangle inequality
                // (needles in f32): normalising by the neighbour's stored length would
                // scale the source images.
                let unit = |x: T| {
                    let n = (x * x + cy * cy).sqrt();
                    if n > T::zero() {
                        [x / n, cy / n]
                    } else {
                        [T::zero(); 2]
                    }
                };
                HalfEdge {
                    len,
                    cx: c.x,
                    cy,
                    dir_prev: unit(c.x),
                    dir_next: unit(len - c.x),
                    tiny: is_degenerate_edge(geometry, id),
                    twin: topology.twin(id).map_or(NONE, |t| t.0),
                    start: f[k],
                    end: f[(k + 1) % 3],
                    opp: f[(k + 2) % 3],
                    slot: NONE,
                }
            })
            .collect::<Vec<_>>();
        let mut vstart = Vec::with_capacity(n_vertices + 1);
        let mut vout = Vec::with_capacity(nh);
        vstart.push(0u32);
        let mut pseudo = Vec::with_capacity(n_vertices);
        let mut star_angle = Vec::with_capacity(nh);
        let mut theta = Vec::with_capacity(n_vertices);
        let mut star = Vec::with_capacity(n_vertices);
        let mut vscale = Vec::with_capacity(n_vertices);
        for v in 0..n_vertices {
            let vid = VertexId(v as u32);
            let out = topology.vertex_half_edges(vid);
            for h in out {
                he[h.next().index()].slot = vout.len() as u32;
                vout.push(h.0);
            }
            vstart.push(vout.len() as u32);
            // A vertex at the end of a degenerate edge emits too: its corner angles (and so
            // its angle sum) are unreliable, and a saddle split into coincident vertices has
            // no member whose own angle sum exceeds 2π. Emitting is always safe (it only
            // adds windows that are never shorter than the true distance).
            let degenerate = out.iter().any(|h| {
                is_degenerate_edge(geometry, *h) || is_degenerate_edge(geometry, h.prev())
            });
            let boundary = topology.is_boundary_vertex(vid);
            let is_pseudo = degenerate || is_pseudo_source(geometry.angle_sum(vid), boundary);
            pseudo.push(is_pseudo);
            let mut sum = T::zero();
            for h in out {
                star_angle.push(sum);
                sum += geometry.corner_angle(*h);
            }
            theta.push(sum);
            // The face after that of `v -> a` (counter-clockwise) is the twin of the face's
            // edge `b -> v`: all around (a cycle) or from a boundary edge to the other (a
            // chain).
            let n = out.len();
            let follows = |m: usize| topology.twin(out[m].prev()) == Some(out[(m + 1) % n]);
            let kind = if !is_pseudo || degenerate || n == 0 {
                Star::Unordered
            } else if !boundary && (0..n).all(follows) {
                Star::Cycle
            } else if boundary
                && topology.twin(out[0]).is_none()
                && topology.twin(out[n - 1].prev()).is_none()
                && (0..n - 1).all(follows)
            {
                Star::Chain
            } else {
                Star::Unordered
            };
            star.push(kind);
            let mut s = T::max_value().unwrap_or(T::one());
            for h in out {
                for l in [geometry.length(*h), geometry.length(h.prev())] {
                    if l > T::zero() {
                        s = s.min(l);
                    }
                }
            }
            vscale.push(if s == T::max_value().unwrap_or(T::one()) {
                T::one()
            } else {
                s
            });
        }
        let total = he.iter().fold(T::zero(), |s, e| s + e.len);
        let mean_length = if nh > 0 && total > T::zero() {
            total / lit::<T>(nh as f64)
        } else {
            T::one()
        };
        Self {
            mean_length,
            n_vertices,
            faces: faces.to_vec(),
            he,
            vstart,
            vout,
            pseudo,
            star_angle,
            theta,
            star,
            vscale,
        }
    }

    /// Next half-edge in the face (end -> opposite).
    #[inline(always)]
    pub fn next(h: u32) -> u32 {
        HalfEdgeId(h).next().0
    }

    /// Previous half-edge in the face (opposite -> start).
    #[inline(always)]
    pub fn prev(h: u32) -> u32 {
        HalfEdgeId(h).prev().0
    }

    /// Outgoing half-edges of vertex `v` (counter-clockwise).
    #[inline(always)]
    pub fn out(&self, v: usize) -> &[u32] {
        &self.vout[self.vstart[v] as usize..self.vstart[v + 1] as usize]
    }

    /// Corner positions of face `f` in the frame of its first half-edge `3 f`.
    #[inline]
    pub fn face_corners(&self, f: usize) -> [[T; 2]; 3] {
        let e = &self.he[3 * f];
        [[T::zero(), T::zero()], [e.len, T::zero()], [e.cx, e.cy]]
    }
}
