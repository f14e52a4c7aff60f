//! Connectivity of a validated manifold triangle mesh in flat arrays.
//!
//! # Layout
//! Half-edge `h = 3f + k` runs from corner `k` to corner `k + 1 (mod 3)` of face `f`, so
//! `next`, `prev` and the face of a half-edge are arithmetic; only the `twin` (the opposite
//! half-edge in the neighbouring face, or none on the boundary) is stored. Per-vertex data (the
//! faces and the neighbours of the CCW fan) are compressed-sparse-row arrays: one offset array
//! and one flat value array, no per-vertex allocation.
//!
//! # Construction
//! Half-edges are bucketed by origin vertex with a counting sort (linear time, no hashing).
//! Each bucket entry of vertex `a` records an outgoing half-edge `a→b` together with the
//! origin `c` of the incoming half-edge `c→a` of the same face, so a vertex sees all its
//! outgoing and incoming half-edges locally: the twin of `a→b` is the incoming `b→a` of the same
//! bucket, and counting the entries to and from `b` reveals non-manifold edges and flipped
//! faces. Above valence 16 the counts come from sorting the bucket's entries by destination
//! and by incoming origin and merging the two lists, so a vertex of valence `d` costs
//! `O(d log d)` (a fan of valence 300k builds in a fraction of a second), below it from direct
//! scans. The same matching records each entry's successor in its fan (the next half-edge
//! counter-clockwise after `a→b` is `a→c`), and the fans are walked along those successors. Both passes run over blocks of vertices in parallel (rayon), each block
//! writing its own slice of the flat arrays, so the result is identical to a sequential build.
//! Edges are numbered in half-edge order after a prefix sum over chunk counts.

use crate::{EdgeId, FaceId, HalfEdgeId, MeshError, VertexId};
use rayon::prelude::*;

/// Marks "no half-edge" (boundary) in the twin array.
const NONE: u32 = u32::MAX;
/// Largest number of faces accepted (the half-edge ids `3f + k` must stay below the markers).
pub(crate) const MAX_FACES: usize = (u32::MAX as usize - 3) / 3;
/// Largest number of vertices accepted.
pub(crate) const MAX_VERTICES: usize = u32::MAX as usize - 1;
/// Vertices handled per parallel task when walking fans.
const VERTEX_BLOCK: usize = 2048;

#[inline(always)]
fn next_he(h: u32) -> u32 {
    if h % 3 == 2 { h - 2 } else { h + 1 }
}

#[inline(always)]
fn prev_he(h: u32) -> u32 {
    if h.is_multiple_of(3) { h + 2 } else { h - 1 }
}

/// Connectivity of a [`TriMesh`](crate::TriMesh): vertex fans, face neighbours, edges, boundary
/// loops, components, Euler characteristic and genus.
///
/// Obtained from [`TriMesh::topology`](crate::TriMesh::topology); it only exists for meshes
/// that passed validation (every edge has one or two faces, consistently oriented, and the faces
/// around every vertex form a single fan).
///
/// # Fans
/// For an interior vertex of valence `h` the fan lists its `h` neighbours counter-clockwise
/// (seen from outside, i.e. around the face normals), and face `m` of
/// [`vertex_faces`](Self::vertex_faces) is the face `(v, fan[m], fan[(m+1) % h])`. The fan starts
/// at the destination of the vertex's lowest-numbered outgoing half-edge, i.e. its corner successor in the
/// lowest-numbered face that contains it.
///
/// For a boundary vertex with `h` faces the fan has `h + 1` neighbours: it starts at the
/// boundary neighbour `fan[0]` such that `(v, fan[0])` is a boundary edge with the first face on
/// its left, and ends at the other boundary neighbour `fan[h]`; face `m` is
/// `(v, fan[m], fan[m+1])`. An isolated vertex has an empty fan and is not a boundary vertex.
///
/// ```
/// use dg_mesh::{TriMesh, VertexId};
/// use dg_core::Vector3;
/// // A square split into two triangles: (0,1,2) and (0,2,3).
/// let p = vec![
///     Vector3::new(0.0, 0.0, 0.0), Vector3::new(1.0, 0.0, 0.0),
///     Vector3::new(1.0, 1.0, 0.0), Vector3::new(0.0, 1.0, 0.0),
/// ];
/// let mesh = TriMesh::try_new(p, vec![[0, 1, 2], [0, 2, 3]])?;
/// let topo = mesh.topology();
/// assert!(topo.is_boundary_vertex(VertexId(0)));
/// assert_eq!(topo.vertex_fan(VertexId(0)), &[VertexId(1), VertexId(2), VertexId(3)]);
/// assert_eq!(topo.n_edges(), 5);
/// assert_eq!(topo.euler_characteristic(), 1);
/// assert_eq!(topo.genus(), Some(0));
/// # Ok::<(), dg_mesh::MeshError>(())
/// ```
#[derive(Clone, Debug)]
pub struct Topology {
    n_vertices: usize,
    n_faces: usize,
    /// Per half-edge: the opposite half-edge, or `NONE`.
    twin: Vec<u32>,
    /// Per half-edge: its undirected edge.
    he_edge: Vec<u32>,
    /// Per edge: its first half-edge (the one with the smaller id).
    edge_he: Vec<u32>,
    /// Per edge: its two vertices (origin and destination of its first half-edge).
    edge_vertices: Vec<[VertexId; 2]>,
    /// CSR offsets (n_vertices + 1) into `vertex_faces`.
    face_offsets: Vec<u32>,
    vertex_faces: Vec<FaceId>,
    /// Parallel to `vertex_faces`: the half-edge leaving the vertex in that face.
    vertex_out: Vec<HalfEdgeId>,
    /// CSR offsets (n_vertices + 1) into `fan`.
    fan_offsets: Vec<u32>,
    fan: Vec<VertexId>,
    boundary: Vec<bool>,
    boundary_loops: Vec<Vec<VertexId>>,
    n_boundary_edges: usize,
    component: Vec<u32>,
    n_components: usize,
}

/// A block of consecutive vertices and the parts of the flat fan arrays they own.
struct FanBlock<'a> {
    first: usize,
    end: usize,
    faces: &'a mut [FaceId],
    out: &'a mut [HalfEdgeId],
    fan: &'a mut [VertexId],
}

impl Topology {
    /// Builds the connectivity of `faces` over `n_vertices` vertices.
    ///
    /// The indices must already be checked (in range, no repeats); [`TriMesh::try_new`]
    /// does that before calling this.
    ///
    /// # Errors
    /// [`MeshError::NonManifoldEdge`], [`MeshError::InconsistentOrientation`],
    /// [`MeshError::NonManifoldVertex`], each for the element with the smallest id.
    ///
    /// [`TriMesh::try_new`]: crate::TriMesh::try_new
    pub(crate) fn build(n_vertices: usize, faces: &[[u32; 3]]) -> Result<Self, MeshError> {
        let n_faces = faces.len();
        let nh = 3 * n_faces;
        let origin = |h: u32| faces[(h / 3) as usize][(h % 3) as usize];
        let dest = |h: u32| origin(next_he(h));

        // 1. Bucket half-edges by origin (counting sort; buckets stay sorted by half-edge id).
        //    Slot `i` of vertex `a`'s bucket holds `[h, b, c]`: its outgoing half-edge `h = a→b`,
        //    its destination `b`, and `c`, the origin of `prev(a→b) = c→a`: every
        //    vertex sees its outgoing *and* incoming half-edges in its own bucket, so the twin
        //    search and the fan walk below touch no other vertex's data.
        let mut offsets = vec![0u32; n_vertices + 1];
        for f in faces {
            for &v in f {
                offsets[v as usize + 1] += 1;
            }
        }
        for v in 0..n_vertices {
            offsets[v + 1] += offsets[v];
        }
        let mut cursor: Vec<u32> = offsets[..n_vertices].to_vec();
        let mut bucket = vec![[0u32; 3]; nh];
        let mut he_slot = vec![0u32; nh];
        for (f, tri) in faces.iter().enumerate() {
            for k in 0..3 {
                let v = tri[k] as usize;
                let slot = cursor[v];
                cursor[v] += 1;
                let h = 3 * f + k;
                bucket[slot as usize] = [h as u32, tri[(k + 1) % 3], tri[(k + 2) % 3]];
                he_slot[h] = slot;
            }
        }
        drop(cursor);
        let range = |v: usize| offsets[v] as usize..offsets[v + 1] as usize;

        // 2. Twins (in slot order), boundary flags and each slot's successor in the fan, per
        //    vertex, in parallel blocks. For `a→b` in slot `i`: `n_ab` outgoing half-edges of
        //    `a` go to `b`, `n_ba` incoming ones come from `b`; more than two in all is a
        //    non-manifold edge, two in the same direction a flipped face. The counts come from
        //    sorting the vertex's slots by destination and by incoming origin
        //    (`O(d log d)` for valence `d`, see `match_vertex`).
        let mut slot_twin = vec![NONE; nh];
        let mut slot_next = vec![NONE; nh];
        let mut boundary = vec![false; n_vertices];
        let first_error = {
            let mut blocks = Vec::with_capacity(n_vertices / VERTEX_BLOCK + 1);
            let (mut twin_rest, mut flag_rest) = (&mut slot_twin[..], &mut boundary[..]);
            let mut next_rest = &mut slot_next[..];
            let mut first = 0;
            while first < n_vertices {
                let end = (first + VERTEX_BLOCK).min(n_vertices);
                let n_slots = (offsets[end] - offsets[first]) as usize;
                let (bt, rt) = std::mem::take(&mut twin_rest).split_at_mut(n_slots);
                let (bn, rn) = std::mem::take(&mut next_rest).split_at_mut(n_slots);
                let (bf, rf) = std::mem::take(&mut flag_rest).split_at_mut(end - first);
                twin_rest = rt;
                next_rest = rn;
                flag_rest = rf;
                blocks.push((first, end, bt, bn, bf));
                first = end;
            }
            blocks
                .into_par_iter()
                .map(|(first, end, twins, nexts, flags)| {
                    let base = offsets[first] as usize;
                    let mut scratch = MatchScratch::default();
                    let mut error: Option<u32> = None;
                    for a in first..end {
                        let r = range(a);
                        let local = r.start - base..r.end - base;
                        let m = match_vertex(
                            &bucket[r],
                            &mut twins[local.clone()],
                            &mut nexts[local],
                            &mut scratch,
                        );
                        flags[a - first] = m.boundary;
                        if let Some(h) = m.error {
                            error = Some(error.map_or(h, |e| e.min(h)));
                        }
                    }
                    error
                })
                .reduce(
                    || None,
                    |x, y| match (x, y) {
                        (Some(x), Some(y)) => Some(x.min(y)),
                        (x, None) => x,
                        (None, y) => y,
                    },
                )
        };
        if let Some(h) = first_error {
            let (a, b) = (origin(h), dest(h));
            let r = range(a as usize);
            let same: Vec<u32> = r
                .clone()
                .filter(|&i| bucket[i][1] == b)
                .map(|i| bucket[i][0])
                .collect();
            let n_ba = r.filter(|&i| bucket[i][2] == b).count();
            return Err(if same.len() + n_ba > 2 {
                MeshError::NonManifoldEdge {
                    edge: [VertexId(a.min(b)), VertexId(a.max(b))],
                    n_faces: same.len() + n_ba,
                }
            } else {
                let other = same.iter().copied().find(|&g| g != h).unwrap_or(h);
                MeshError::InconsistentOrientation {
                    face: FaceId(h.min(other) / 3),
                    other: FaceId(h.max(other) / 3),
                    edge: [VertexId(a), VertexId(b)],
                }
            });
        }
        let twin: Vec<u32> = he_slot.par_iter().map(|&s| slot_twin[s as usize]).collect();
        drop(he_slot);

        // 3. Fan offsets, then walk the fans (locally, in slot space), each block of vertices
        //    writing its own slices of the flat arrays.
        let mut fan_offsets = vec![0u32; n_vertices + 1];
        for v in 0..n_vertices {
            let deg = offsets[v + 1] - offsets[v];
            fan_offsets[v + 1] = fan_offsets[v] + deg + u32::from(boundary[v]);
        }
        let mut vertex_faces = vec![FaceId(0); nh];
        let mut vertex_out = vec![HalfEdgeId(0); nh];
        let mut fan = vec![VertexId(0); fan_offsets[n_vertices] as usize];
        let mut blocks = Vec::with_capacity(n_vertices / VERTEX_BLOCK + 1);
        {
            let (mut faces_rest, mut fan_rest) = (&mut vertex_faces[..], &mut fan[..]);
            let mut out_rest = &mut vertex_out[..];
            let mut first = 0;
            while first < n_vertices {
                let end = (first + VERTEX_BLOCK).min(n_vertices);
                let n_f = (offsets[end] - offsets[first]) as usize;
                let n_n = (fan_offsets[end] - fan_offsets[first]) as usize;
                let (bf, rf) = std::mem::take(&mut faces_rest).split_at_mut(n_f);
                let (bo, ro) = std::mem::take(&mut out_rest).split_at_mut(n_f);
                out_rest = ro;
                let (bn, rn) = std::mem::take(&mut fan_rest).split_at_mut(n_n);
                faces_rest = rf;
                fan_rest = rn;
                blocks.push(FanBlock {
                    first,
                    end,
                    faces: bf,
                    out: bo,
                    fan: bn,
                });
                first = end;
            }
        }
        let walk_error = blocks
            .into_par_iter()
            .map(|block| {
                let mut f_pos = 0usize;
                let mut n_pos = 0usize;
                for v in block.first..block.end {
                    let r = range(v);
                    let entries = &bucket[r.clone()];
                    let nexts = &slot_next[r.clone()];
                    let deg = r.len();
                    let is_boundary = boundary[v];
                    let n_fan = deg + usize::from(is_boundary);
                    let fs = &mut block.faces[f_pos..f_pos + deg];
                    let os = &mut block.out[f_pos..f_pos + deg];
                    let ns = &mut block.fan[n_pos..n_pos + n_fan];
                    f_pos += deg;
                    n_pos += n_fan;
                    if deg == 0 {
                        continue;
                    }
                    let start = if is_boundary {
                        slot_twin[r.clone()]
                            .iter()
                            .position(|&t| t == NONE)
                            .unwrap_or(0)
                    } else {
                        0
                    };
                    let mut i = start;
                    let mut count = 0;
                    let ok = loop {
                        fs[count] = FaceId(entries[i][0] / 3);
                        os[count] = HalfEdgeId(entries[i][0]);
                        ns[count] = VertexId(entries[i][1]);
                        count += 1;
                        // The next half-edge counter-clockwise is v→c, the twin of c→v.
                        let j = nexts[i];
                        match (j != NONE).then_some(j as usize) {
                            None => {
                                if is_boundary && count == deg {
                                    ns[count] = VertexId(entries[i][2]);
                                    break true;
                                }
                                break false;
                            }
                            Some(j) if j == start => break !is_boundary && count == deg,
                            Some(_) if count == deg => break false,
                            Some(j) => i = j,
                        }
                    };
                    if !ok {
                        return Some(MeshError::NonManifoldVertex {
                            vertex: VertexId(v as u32),
                            n_fans: count_fans(nexts, &slot_twin[r.clone()]).max(2),
                        });
                    }
                }
                None
            })
            .find_first(Option::is_some)
            .flatten();
        if let Some(err) = walk_error {
            return Err(err);
        }
        drop((bucket, slot_twin, slot_next));

        // 4. Edges: the first half-edge of each pair names the edge; ids in half-edge order,
        //    assigned per chunk after a prefix sum of the chunk counts.
        const CHUNK: usize = 1 << 16;
        let primary = |h: usize| {
            let t = twin[h];
            t == NONE || (h as u32) < t
        };
        let chunk_counts: Vec<usize> = (0..nh.div_ceil(CHUNK))
            .into_par_iter()
            .map(|c| {
                (c * CHUNK..((c + 1) * CHUNK).min(nh))
                    .filter(|&h| primary(h))
                    .count()
            })
            .collect();
        let n_edges: usize = chunk_counts.iter().sum();
        let mut edge_he = vec![0u32; n_edges];
        let mut first_id = vec![NONE; nh];
        {
            let mut parts = Vec::with_capacity(chunk_counts.len());
            let mut rest = &mut edge_he[..];
            let mut base = 0usize;
            for (c, (&count, ids)) in chunk_counts
                .iter()
                .zip(first_id.chunks_mut(CHUNK))
                .enumerate()
            {
                let (part, r) = std::mem::take(&mut rest).split_at_mut(count);
                rest = r;
                parts.push((c, base, part, ids));
                base += count;
            }
            parts.into_par_iter().for_each(|(c, base, part, ids)| {
                let mut k = 0;
                for (off, id) in ids.iter_mut().enumerate() {
                    let h = c * CHUNK + off;
                    if primary(h) {
                        *id = (base + k) as u32;
                        part[k] = h as u32;
                        k += 1;
                    }
                }
            });
        }
        let he_edge: Vec<u32> = (0..nh)
            .into_par_iter()
            .map(|h| {
                if primary(h) {
                    first_id[h]
                } else {
                    first_id[twin[h] as usize]
                }
            })
            .collect();
        drop(first_id);
        let edge_vertices: Vec<[VertexId; 2]> = edge_he
            .par_iter()
            .map(|&h| [VertexId(origin(h)), VertexId(dest(h))])
            .collect();
        let n_boundary_edges = twin.par_iter().filter(|&&t| t == NONE).count();
        let out_offsets = offsets;

        // 6. Boundary loops, each starting at its smallest vertex, interior on the left.
        let mut boundary_loops = Vec::new();
        if n_boundary_edges > 0 {
            let mut visited = vec![false; n_vertices];
            // The boundary edge leaving v is (v, fan[0]).
            let boundary_next = |v: u32| fan[fan_offsets[v as usize] as usize].0;
            for s in 0..n_vertices {
                if !boundary[s] || visited[s] {
                    continue;
                }
                let mut lp = Vec::new();
                let mut v = s as u32;
                while boundary[v as usize] && !visited[v as usize] {
                    visited[v as usize] = true;
                    lp.push(VertexId(v));
                    v = boundary_next(v);
                }
                boundary_loops.push(lp);
            }
        }

        // 7. Connected components (union-find over edges), labelled by smallest vertex.
        let mut parent: Vec<u32> = (0..n_vertices as u32).collect();
        fn find(parent: &mut [u32], mut x: u32) -> u32 {
            while parent[x as usize] != x {
                let gp = parent[parent[x as usize] as usize];
                parent[x as usize] = gp;
                x = gp;
            }
            x
        }
        for e in &edge_vertices {
            let (ra, rb) = (find(&mut parent, e[0].0), find(&mut parent, e[1].0));
            if ra != rb {
                let (lo, hi) = (ra.min(rb), ra.max(rb));
                parent[hi as usize] = lo;
            }
        }
        let mut component = vec![0u32; n_vertices];
        let mut label = vec![NONE; n_vertices];
        let mut n_components = 0usize;
        for v in 0..n_vertices {
            let r = find(&mut parent, v as u32) as usize;
            if label[r] == NONE {
                label[r] = n_components as u32;
                n_components += 1;
            }
            component[v] = label[r];
        }

        Ok(Self {
            n_vertices,
            n_faces,
            twin,
            he_edge,
            edge_he,
            edge_vertices,
            face_offsets: out_offsets,
            vertex_faces,
            vertex_out,
            fan_offsets,
            fan,
            boundary,
            boundary_loops,
            n_boundary_edges,
            component,
            n_components,
        })
    }

    /// Number of vertices (including isolated ones).
    pub fn n_vertices(&self) -> usize {
        self.n_vertices
    }

    /// Number of faces.
    pub fn n_faces(&self) -> usize {
        self.n_faces
    }

    /// Number of undirected edges.
    pub fn n_edges(&self) -> usize {
        self.edge_he.len()
    }

    /// Number of boundary edges (edges with a single face).
    pub fn n_boundary_edges(&self) -> usize {
        self.n_boundary_edges
    }

    /// The 1-ring neighbours of `v` in counter-clockwise order (see the type docs for where the
    /// fan starts). For a boundary vertex the fan starts and ends at its two boundary
    /// neighbours and has one more entry than [`vertex_faces`](Self::vertex_faces).
    ///
    /// # Panics
    /// If `v` is not a vertex of the mesh.
    pub fn vertex_fan(&self, v: VertexId) -> &[VertexId] {
        let i = v.index();
        &self.fan[self.fan_offsets[i] as usize..self.fan_offsets[i + 1] as usize]
    }

    /// The faces around `v`, counter-clockwise: face `m` lies between `fan[m]` and `fan[m+1]`
    /// (cyclically for an interior vertex).
    ///
    /// # Panics
    /// If `v` is not a vertex of the mesh.
    pub fn vertex_faces(&self, v: VertexId) -> &[FaceId] {
        let i = v.index();
        &self.vertex_faces[self.face_offsets[i] as usize..self.face_offsets[i + 1] as usize]
    }

    /// The half-edges leaving `v`, counter-clockwise, parallel to
    /// [`vertex_faces`](Self::vertex_faces): entry `m` runs from `v` to `fan[m]` in face `m`
    /// (so its [`corner`](HalfEdgeId::corner) is the corner of `v` in that face).
    ///
    /// # Panics
    /// If `v` is not a vertex of the mesh.
    pub fn vertex_half_edges(&self, v: VertexId) -> &[HalfEdgeId] {
        let i = v.index();
        &self.vertex_out[self.face_offsets[i] as usize..self.face_offsets[i + 1] as usize]
    }

    /// The opposite half-edge of `h` (same edge, other face, other direction), or `None` on
    /// the boundary.
    ///
    /// # Panics
    /// If `h` is not a half-edge of the mesh (`h.index() >= 3 · n_faces`).
    #[inline]
    pub fn twin(&self, h: HalfEdgeId) -> Option<HalfEdgeId> {
        let t = self.twin[h.index()];
        (t != NONE).then_some(HalfEdgeId(t))
    }

    /// The undirected edge of half-edge `h`.
    ///
    /// # Panics
    /// If `h` is not a half-edge of the mesh.
    #[inline]
    pub fn half_edge_edge(&self, h: HalfEdgeId) -> EdgeId {
        EdgeId(self.he_edge[h.index()])
    }

    /// The first half-edge of edge `e` (the one of its first face, see
    /// [`edge_faces`](Self::edge_faces)).
    ///
    /// # Panics
    /// If `e` is not an edge of the mesh.
    #[inline]
    pub fn edge_half_edge(&self, e: EdgeId) -> HalfEdgeId {
        HalfEdgeId(self.edge_he[e.index()])
    }

    /// Number of half-edges (`3 · n_faces`).
    pub fn n_half_edges(&self) -> usize {
        3 * self.n_faces
    }

    /// Number of faces around `v` (equal to the number of neighbours for an interior vertex,
    /// one less for a boundary vertex).
    ///
    /// # Panics
    /// If `v` is not a vertex of the mesh.
    pub fn vertex_degree(&self, v: VertexId) -> usize {
        let i = v.index();
        (self.face_offsets[i + 1] - self.face_offsets[i]) as usize
    }

    /// Whether `v` lies on the boundary (has a boundary edge).
    ///
    /// # Panics
    /// If `v` is not a vertex of the mesh.
    pub fn is_boundary_vertex(&self, v: VertexId) -> bool {
        self.boundary[v.index()]
    }

    /// Whether no face uses `v`.
    ///
    /// # Panics
    /// If `v` is not a vertex of the mesh.
    pub fn is_isolated_vertex(&self, v: VertexId) -> bool {
        self.vertex_degree(v) == 0
    }

    /// The faces across the edges `(v0,v1)`, `(v1,v2)`, `(v2,v0)` of `f` (`None` on the
    /// boundary).
    ///
    /// # Panics
    /// If `f` is not a face of the mesh.
    pub fn face_neighbours(&self, f: FaceId) -> [Option<FaceId>; 3] {
        let b = 3 * f.index();
        std::array::from_fn(|k| {
            let t = self.twin[b + k];
            (t != NONE).then_some(FaceId(t / 3))
        })
    }

    /// The face across local edge `k` of `f` (edge `k` runs from corner `k` to corner
    /// `k + 1 mod 3`) and the local index of the same edge in that face, or `None` on the
    /// boundary. In the neighbour the edge is traversed in the opposite direction.
    ///
    /// # Panics
    /// If `f` is not a face or `k > 2`.
    pub fn across_edge(&self, f: FaceId, k: usize) -> Option<(FaceId, usize)> {
        assert!(k < 3, "local edge index {k} out of range 0..3");
        let t = self.twin[3 * f.index() + k];
        (t != NONE).then_some((FaceId(t / 3), (t % 3) as usize))
    }

    /// The edges `(v0,v1)`, `(v1,v2)`, `(v2,v0)` of `f`.
    ///
    /// # Panics
    /// If `f` is not a face of the mesh.
    pub fn face_edges(&self, f: FaceId) -> [EdgeId; 3] {
        let b = 3 * f.index();
        std::array::from_fn(|k| EdgeId(self.he_edge[b + k]))
    }

    /// The two vertices of edge `e`, in the direction of its first face (the one with the
    /// smaller id).
    ///
    /// # Panics
    /// If `e` is not an edge of the mesh.
    pub fn edge_vertices(&self, e: EdgeId) -> [VertexId; 2] {
        self.edge_vertices[e.index()]
    }

    /// All edges as vertex pairs (index = [`EdgeId`]).
    pub fn edges(&self) -> &[[VertexId; 2]] {
        &self.edge_vertices
    }

    /// The faces of edge `e`: the first one (smaller id, traversing the edge as
    /// [`edge_vertices`](Self::edge_vertices) lists it) and the other one, if any.
    ///
    /// # Panics
    /// If `e` is not an edge of the mesh.
    pub fn edge_faces(&self, e: EdgeId) -> (FaceId, Option<FaceId>) {
        let h = self.edge_he[e.index()];
        let t = self.twin[h as usize];
        (FaceId(h / 3), (t != NONE).then_some(FaceId(t / 3)))
    }

    /// Whether edge `e` has a single face.
    ///
    /// # Panics
    /// If `e` is not an edge of the mesh.
    pub fn is_boundary_edge(&self, e: EdgeId) -> bool {
        self.twin[self.edge_he[e.index()] as usize] == NONE
    }

    /// The boundary loops. Each loop starts at its smallest vertex and follows the boundary
    /// with the surface on its left (the direction of the faces' own boundary edges), so a
    /// hole in a CCW mesh is traversed clockwise seen from outside. Loops are sorted by their
    /// first vertex.
    pub fn boundary_loops(&self) -> &[Vec<VertexId>] {
        &self.boundary_loops
    }

    /// Number of connected components of the vertex–edge graph (an isolated vertex is a
    /// component of its own).
    pub fn n_components(&self) -> usize {
        self.n_components
    }

    /// The component of `v`, numbered `0..n_components` in the order of each component's
    /// smallest vertex.
    ///
    /// # Panics
    /// If `v` is not a vertex of the mesh.
    pub fn vertex_component(&self, v: VertexId) -> usize {
        self.component[v.index()] as usize
    }

    /// Euler characteristic `χ = V − E + F` (isolated vertices included in `V`).
    pub fn euler_characteristic(&self) -> i64 {
        self.n_vertices as i64 - self.n_edges() as i64 + self.n_faces as i64
    }

    /// Genus `g` of a connected orientable surface with `b` boundary loops, from
    /// `χ = 2 − 2g − b`. `None` when the mesh has more than one component (isolated vertices
    /// count) or when `2 − χ − b` is not a non-negative even number.
    pub fn genus(&self) -> Option<i64> {
        if self.n_components != 1 {
            return None;
        }
        let twice = 2 - self.euler_characteristic() - self.boundary_loops.len() as i64;
        (twice >= 0 && twice % 2 == 0).then_some(twice / 2)
    }
}

/// Counts the separate fans of faces around a vertex from its slots' fan successors `next`
/// and twins (as in the construction; slow path, only used to describe a non-manifold vertex).
fn count_fans(next: &[u32], twins: &[u32]) -> usize {
    let n = next.len();
    let mut visited = vec![false; n];
    let walk = |start: usize, visited: &mut Vec<bool>| {
        let mut i = start;
        loop {
            visited[i] = true;
            match next[i] {
                j if j != NONE && !visited[j as usize] => i = j as usize,
                _ => break,
            }
        }
    };
    let mut n_fans = 0;
    // Fans that start at a boundary half-edge (no incoming twin), then closed fans.
    for i in 0..n {
        if !visited[i] && twins[i] == NONE {
            n_fans += 1;
            walk(i, &mut visited);
        }
    }
    for i in 0..n {
        if !visited[i] {
            n_fans += 1;
            walk(i, &mut visited);
        }
    }
    n_fans
}

/// Below this valence a vertex's slots are matched by direct scans (`O(d²)`, fastest for the
/// usual valences), above it by sorting (`O(d log d)`); both give the same results.
const SORT_VALENCE: usize = 16;

/// Reusable buffers of [`match_vertex`] (one per parallel block).
#[derive(Default)]
struct MatchScratch {
    by_dest: Vec<u64>,
    by_in: Vec<u64>,
}

/// What [`match_vertex`] found at one vertex.
#[derive(Debug, PartialEq, Eq)]
struct VertexMatch {
    /// Some outgoing half-edge has no twin (and no error was found).
    boundary: bool,
    /// The smallest outgoing half-edge on a non-manifold edge or next to a flipped face.
    error: Option<u32>,
}

/// Matches the outgoing and incoming half-edges of one vertex `a` from its bucket `entries`
/// (slot `i` holds `[h, b, c]`: `h = a→b` and the origin `c` of `prev(h) = c→a`; slots sorted
/// by `h`). Writes per slot:
/// - `twins[i]`: the twin `b→a` of `a→b`, i.e. `prev(h_j)` for the last slot `j` with
///   `c_j = b`, or `NONE`;
/// - `next[i]`: the first slot `j` with `b_j = c_i` (the next outgoing half-edge
///   counter-clockwise, `a→c`), or `NONE`.
///
/// Direct scans for small valences, sorting by destination and by incoming origin then a merge
/// of the two sorted lists for large ones.
fn match_vertex(
    entries: &[[u32; 3]],
    twins: &mut [u32],
    next: &mut [u32],
    scratch: &mut MatchScratch,
) -> VertexMatch {
    if entries.len() <= SORT_VALENCE {
        match_vertex_scan(entries, twins, next)
    } else {
        match_vertex_sorted(entries, twins, next, scratch)
    }
}

/// [`match_vertex`] by direct scans of the bucket, `O(d²)`.
fn match_vertex_scan(entries: &[[u32; 3]], twins: &mut [u32], next: &mut [u32]) -> VertexMatch {
    let mut result = VertexMatch {
        boundary: false,
        error: None,
    };
    for (i, e) in entries.iter().enumerate() {
        let b = e[1];
        let n_ab = entries.iter().filter(|f| f[1] == b).count();
        let mut n_ba = 0;
        let mut twin = NONE;
        for f in entries {
            if f[2] == b {
                n_ba += 1;
                twin = prev_he(f[0]);
            }
        }
        if n_ab + n_ba > 2 || n_ab > 1 {
            result.error = Some(result.error.map_or(e[0], |x| x.min(e[0])));
        } else if twin == NONE {
            result.boundary = true;
        }
        twins[i] = twin;
        next[i] = entries
            .iter()
            .position(|f| f[1] == e[2])
            .map_or(NONE, |j| j as u32);
    }
    result
}

/// [`match_vertex`] by sorting, `O(d log d)`: the slots are sorted by `(b, i)` and by
/// `(c, i)` and the two lists merged, so each destination `b` meets its group of incoming
/// origins `c = b` once.
fn match_vertex_sorted(
    entries: &[[u32; 3]],
    twins: &mut [u32],
    next: &mut [u32],
    scratch: &mut MatchScratch,
) -> VertexMatch {
    let key = |v: u32, i: usize| (u64::from(v) << 32) | i as u64;
    let vertex = |k: u64| (k >> 32) as u32;
    let slot = |k: u64| (k & u64::from(u32::MAX)) as usize;
    let (by_dest, by_in) = (&mut scratch.by_dest, &mut scratch.by_in);
    by_dest.clear();
    by_in.clear();
    by_dest.extend(entries.iter().enumerate().map(|(i, e)| key(e[1], i)));
    by_in.extend(entries.iter().enumerate().map(|(i, e)| key(e[2], i)));
    by_dest.sort_unstable();
    by_in.sort_unstable();
    let mut result = VertexMatch {
        boundary: false,
        error: None,
    };
    let (n, mut p, mut q) = (entries.len(), 0, 0);
    while p < n {
        let b = vertex(by_dest[p]);
        let p_end = p + by_dest[p..].iter().take_while(|&&k| vertex(k) == b).count();
        // Incoming origins below `b` have no outgoing half-edge to them.
        while q < n && vertex(by_in[q]) < b {
            next[slot(by_in[q])] = NONE;
            q += 1;
        }
        let q_start = q;
        while q < n && vertex(by_in[q]) == b {
            // The first slot (smallest index) going to `b`.
            next[slot(by_in[q])] = slot(by_dest[p]) as u32;
            q += 1;
        }
        let (n_ab, n_ba) = (p_end - p, q - q_start);
        // The last incoming slot from `b` in slot order, as the scan finds it.
        let twin = if n_ba == 0 {
            NONE
        } else {
            prev_he(entries[slot(by_in[q - 1])][0])
        };
        if n_ab + n_ba > 2 || n_ab > 1 {
            // Slots are sorted by half-edge id: the group's first slot has the smallest.
            let h = entries[slot(by_dest[p])][0];
            result.error = Some(result.error.map_or(h, |x| x.min(h)));
        } else if twin == NONE {
            result.boundary = true;
        }
        for &k in &by_dest[p..p_end] {
            twins[slot(k)] = twin;
        }
        p = p_end;
    }
    for &k in &by_in[q..] {
        next[slot(k)] = NONE;
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Random buckets (half-edges ascending, destinations and incoming origins drawn from few
    /// vertices so that repeats, missing twins and defects all occur): the scan and the sorted
    /// matching must agree on every output.
    #[test]
    fn sorted_matching_equals_scan() {
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let mut rand = |m: u32| {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            ((state >> 33) % u64::from(m)) as u32
        };
        let mut scratch = MatchScratch::default();
        let mut n_errors = 0;
        let mut n_boundary = 0;
        for case in 0..3000 {
            let d = (case % 70) as usize;
            let n_other = 2 + rand(2 * d as u32 + 2);
            let mut h = 0;
            let entries: Vec<[u32; 3]> = if case % 2 == 0 {
                (0..d)
                    .map(|_| {
                        h += 1 + rand(5);
                        let b = rand(n_other);
                        let c = (b + 1 + rand(n_other - 1)) % n_other;
                        [h, b, c]
                    })
                    .collect()
            } else {
                // A manifold fan: faces (a, v_i, v_{i+1}) around a ring of d + 1 neighbours
                // (closed when `case % 4 == 1`, open otherwise), in a shuffled slot order.
                let ring: Vec<u32> = (0..=d as u32).map(|i| (i + 3) % (d as u32 + 1)).collect();
                let closed = case % 4 == 1 && d >= 3;
                let mut faces: Vec<[u32; 2]> = (0..d)
                    .map(|i| {
                        let j = if closed { (i + 1) % d } else { i + 1 };
                        [ring[i], ring[j]]
                    })
                    .collect();
                for i in (1..faces.len()).rev() {
                    faces.swap(i, rand(i as u32 + 1) as usize);
                }
                faces
                    .iter()
                    .map(|&[b, c]| {
                        h += 1 + rand(5);
                        [h, b, c]
                    })
                    .collect()
            };
            let (mut t1, mut n1) = (vec![0; d], vec![0; d]);
            let (mut t2, mut n2) = (vec![1; d], vec![1; d]);
            let m1 = match_vertex_scan(&entries, &mut t1, &mut n1);
            let m2 = match_vertex_sorted(&entries, &mut t2, &mut n2, &mut scratch);
            assert_eq!(m1, m2, "case {case}: {entries:?}");
            assert_eq!(t1, t2, "case {case}: twins of {entries:?}");
            assert_eq!(n1, n2, "case {case}: successors of {entries:?}");
            n_errors += usize::from(m1.error.is_some());
            n_boundary += usize::from(m1.boundary);
        }
        // Both outcomes were exercised.
        assert!(n_errors > 0 && n_boundary > 0);
    }
}
