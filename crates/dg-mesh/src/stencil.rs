//! k-ring stencils of every vertex (k = 1, 2, 3), from the topology.
//!
//! The k-ring of `i` is the set of vertices at most `k` edge hops from `i`, `i` excluded. A
//! [`RingStencils`] lists it ring by ring (1-ring in fan order, then each further ring in the
//! order the breadth-first search meets it), so the `j`-ring stencil for `j ≤ k` is a prefix
//! ([`RingStencils::within`]). Boundary vertices get the one-sided rings the topology gives
//! (nothing is mirrored); [`RingStencils::touches_boundary`] says whether a stencil reaches the
//! boundary.
//!
//! # The cap
//! At very high valence a k-ring holds thousands of vertices (a rim vertex of a valence-4000
//! fan has the whole rim in its 2-ring), and a least-squares fit on it costs as much. The
//! search therefore stops after the first ring at which the stencil holds more than
//! [`StencilOptions::max_points`] vertices (default [`DEFAULT_MAX_POINTS`] = 128, about three
//! times the typical 3-ring) and keeps `max_points` of them: the whole 1-ring (it surrounds the
//! vertex, so the kept points never collapse onto one side or one line) and the nearest of the
//! further rings (Euclidean distance to `i`, ties by id), still ordered ring by ring; a 1-ring
//! larger than the cap is itself cut to its nearest points. The cost per vertex is then bounded by the
//! valences met before that ring, and the fit by `max_points` rows; a capped vertex is
//! reported by [`RingStencils::is_capped`]. Meshes of ordinary valence are never capped.
//!
//! ```
//! use dg_mesh::{generators, RingStencils, StencilOptions, VertexId};
//! let mesh = generators::planar_grid::<f64>(9, 9, 1.0, 1.0)?;
//! let stencils = RingStencils::compute(&mesh, &StencilOptions::default().with_rings(3));
//! let centre = VertexId(40);
//! // A regular valence-6 vertex: 6 + 12 + 18 vertices within three hops.
//! assert_eq!(stencils.stencil(centre).len(), 36);
//! assert_eq!(stencils.within(centre, 1).len(), 6);
//! assert_eq!(stencils.within(centre, 2).len(), 18);
//! assert!(!stencils.is_capped(centre));
//! # Ok::<(), dg_mesh::MeshError>(())
//! ```

use dg_core::{Parallelism, Real};

use crate::scratch::StampMap;
use crate::{Csr, TriMesh, VertexId};

/// The default cap on the size of a stencil (see the [module docs](self)).
pub const DEFAULT_MAX_POINTS: usize = 128;

/// Options of [`RingStencils::compute`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub struct StencilOptions {
    /// Number of rings `k` (clamped to `1..=3`; default 3).
    pub rings: usize,
    /// The cap on the stencil size (default [`DEFAULT_MAX_POINTS`]; at least 1).
    pub max_points: usize,
    /// Rayon or the calling thread (default rayon; the result is the same).
    pub parallelism: Parallelism,
}

impl Default for StencilOptions {
    fn default() -> Self {
        Self {
            rings: 3,
            max_points: DEFAULT_MAX_POINTS,
            parallelism: Parallelism::default(),
        }
    }
}

impl StencilOptions {
    /// These options with `rings` rings.
    #[must_use]
    pub fn with_rings(mut self, rings: usize) -> Self {
        self.rings = rings;
        self
    }

    /// These options with another cap.
    #[must_use]
    pub fn with_max_points(mut self, max_points: usize) -> Self {
        self.max_points = max_points;
        self
    }

    /// These options with another parallelism.
    #[must_use]
    pub fn with_parallelism(mut self, parallelism: Parallelism) -> Self {
        self.parallelism = parallelism;
        self
    }
}

/// Per-vertex facts of a stencil, beside its vertex row.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
struct RingInfo {
    /// Number of stencil vertices within 1, 2, 3 rings (non-decreasing).
    ends: [u32; 3],
    capped: bool,
    touches_boundary: bool,
}

/// The k-ring stencils of every vertex (see the [module docs](self)).
#[derive(Debug, Clone, PartialEq)]
pub struct RingStencils {
    rows: Csr<VertexId>,
    info: Vec<RingInfo>,
    rings: usize,
}

/// Scratch of one task: visited marks and the ring of each candidate.
#[derive(Default)]
struct Search {
    seen: StampMap,
    /// `(vertex, ring)` in breadth-first order.
    found: Vec<(u32, u8)>,
    /// `(squared scaled distance, vertex, ring)` for the cap.
    ranked: Vec<(f64, u32, u8)>,
}

/// `|d|²` after dividing `d` by `scale` (so that `1e±100` coordinates neither over- nor
/// underflow), as `f64` for ranking.
fn scaled_distance2<T: Real>(d: dg_core::Vector3<T>, inv_scale: T) -> f64 {
    dg_core::to_f64((d * inv_scale).norm_squared())
}

impl RingStencils {
    /// The stencils of every vertex of `mesh` (in parallel by default; bit-identical either
    /// way).
    pub fn compute<T: Real>(mesh: &TriMesh<T>, options: &StencilOptions) -> Self {
        let rings = options.rings.clamp(1, 3);
        let cap = options.max_points.max(1);
        let n = mesh.n_vertices();
        let (rows, info) = Csr::build(n, options.parallelism, Search::default, |search, i, out| {
            ring_stencil(mesh, VertexId(i as u32), rings, cap, search, out)
        });
        Self { rows, info, rings }
    }

    /// The number of rings the stencils were built with.
    pub fn rings(&self) -> usize {
        self.rings
    }

    /// Number of vertices.
    pub fn n_vertices(&self) -> usize {
        self.rows.n_rows()
    }

    /// The stencil of `v`: its k-ring, ring by ring (empty for an isolated vertex).
    ///
    /// # Panics
    /// If `v` is out of range.
    pub fn stencil(&self, v: VertexId) -> &[VertexId] {
        self.rows.row(v.index())
    }

    /// The part of the stencil of `v` within `j` rings (`j` clamped to `1..=rings()`), a
    /// prefix of [`stencil`](Self::stencil).
    ///
    /// # Panics
    /// If `v` is out of range.
    pub fn within(&self, v: VertexId, j: usize) -> &[VertexId] {
        let j = j.clamp(1, self.rings);
        let end = self.info[v.index()].ends[j - 1] as usize;
        &self.stencil(v)[..end]
    }

    /// Whether the stencil of `v` was cut to the nearest points (module docs).
    ///
    /// # Panics
    /// If `v` is out of range.
    pub fn is_capped(&self, v: VertexId) -> bool {
        self.info[v.index()].capped
    }

    /// Whether `v` or a vertex of its stencil lies on the mesh boundary.
    ///
    /// # Panics
    /// If `v` is out of range.
    pub fn touches_boundary(&self, v: VertexId) -> bool {
        self.info[v.index()].touches_boundary
    }

    /// The flat rows.
    pub fn rows(&self) -> &Csr<VertexId> {
        &self.rows
    }

    /// The flat rows, taken out of the stencils (no copy).
    pub fn into_rows(self) -> Csr<VertexId> {
        self.rows
    }
}

fn ring_stencil<T: Real>(
    mesh: &TriMesh<T>,
    v: VertexId,
    rings: usize,
    cap: usize,
    search: &mut Search,
    out: &mut Vec<VertexId>,
) -> RingInfo {
    let topo = mesh.topology();
    let mut info = RingInfo {
        touches_boundary: topo.is_boundary_vertex(v),
        ..RingInfo::default()
    };
    search.seen.begin(mesh.n_vertices());
    search.found.clear();
    search.seen.set(v.0, 0);
    // Ring 1 in fan order (a boundary fan lists each neighbour once; an interior fan too).
    for &w in topo.vertex_fan(v) {
        if search.seen.get(w.0).is_none() {
            search.seen.set(w.0, 1);
            search.found.push((w.0, 1));
        }
    }
    info.ends = [search.found.len() as u32; 3];
    let mut ring_start = 0;
    for ring in 2..=rings {
        if search.found.len() > cap {
            break;
        }
        let ring_end = search.found.len();
        for k in ring_start..ring_end {
            let a = VertexId(search.found[k].0);
            for &w in topo.vertex_fan(a) {
                if search.seen.get(w.0).is_none() {
                    search.seen.set(w.0, ring as u32);
                    search.found.push((w.0, ring as u8));
                }
            }
        }
        ring_start = ring_end;
        for e in info.ends.iter_mut().skip(ring - 1) {
            *e = search.found.len() as u32;
        }
    }
    if search.found.len() > cap {
        info.capped = true;
        let x = mesh.position(v);
        // Scale by the largest coordinate difference so the squares stay finite.
        let mut scale = T::zero();
        for &(w, _) in &search.found {
            let d = mesh.position(VertexId(w)) - x;
            scale = scale.max(d.x.abs()).max(d.y.abs()).max(d.z.abs());
        }
        let inv = if scale > T::zero() {
            T::one() / scale
        } else {
            T::one()
        };
        // The 1-ring is kept whole when it fits (it spans every direction around the vertex);
        // the rest of the cap goes to the nearest of the further rings.
        let n1 = info.ends[0] as usize;
        let keep_one_ring = n1 <= cap;
        let skip = if keep_one_ring { n1 } else { 0 };
        search.ranked.clear();
        search.ranked.extend(
            search.found[skip..]
                .iter()
                .map(|&(w, r)| (scaled_distance2(mesh.position(VertexId(w)) - x, inv), w, r)),
        );
        let by_distance =
            |a: &(f64, u32, u8), b: &(f64, u32, u8)| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1));
        let room = cap - skip;
        if room > 0 {
            search.ranked.select_nth_unstable_by(room - 1, by_distance);
        }
        search.ranked.truncate(room);
        // Back to ring order (stable within a ring by breadth-first position).
        for &(_, w, _) in &search.ranked {
            search.seen.set(w, u32::MAX);
        }
        for k in 0..skip {
            let w = search.found[k].0;
            search.seen.set(w, u32::MAX);
        }
        search
            .found
            .retain(|&(w, _)| search.seen.get(w) == Some(u32::MAX));
        let mut ends = [0u32; 3];
        for &(_, r) in &search.found {
            for e in ends.iter_mut().skip(usize::from(r) - 1) {
                *e += 1;
            }
        }
        info.ends = ends;
    }
    out.extend(search.found.iter().map(|&(w, _)| VertexId(w)));
    if !info.touches_boundary {
        info.touches_boundary = out.iter().any(|&w| topo.is_boundary_vertex(w));
    }
    info
}
