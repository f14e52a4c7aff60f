//! The propagation engine: a vertex-oriented priority queue over per-half-edge lists of
//! pending windows (see the crate docs for the rules).

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use dg_core::{Real, lit, to_f64};

use crate::api::{GeodesicOptions, GeodesicStats};
use crate::geometry::{Frames, NONE, rel_tol};
use crate::window::{Face, Side, Window, child, dist2, min_width, trim_by_endpoints, trim_pair};

/// The best ray to the opposite corner of a half-edge so far.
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

/// A point source placed in one face: its position in the frame of the face's first
/// half-edge.
#[derive(Clone, Copy, Debug)]
pub(crate) struct FacePoint<T> {
    pub face: u32,
    pub p: [T; 2],
}

/// The outcome of one propagation.
pub(crate) struct Outcome<T> {
    pub dist: Vec<T>,
    pub stats: GeodesicStats,
    /// Propagated windows (only when kept), in order of propagation.
    pub kept: Vec<Window<T>>,
    pub points: Vec<FacePoint<T>>,
}

pub(crate) struct Run<'a, T> {
    conn: &'a Frames<T>,
    tol: T,
    max_distance: T,
    dist: Vec<T>,
    emitted: Vec<T>,
    /// Pending windows: an arena with a free list and one linked list per half-edge.
    arena: Vec<Window<T>>,
    link: Vec<u32>,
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
    /// One half-edge's windows while they are checked pairwise.
    scratch: Vec<Window<T>>,
    /// The surviving windows of one vertex pop, with their crossing and distance to the
    /// opposite corner.
    batch: Vec<(Window<T>, T, T)>,
    /// Indices of the sweep's open windows.
    active: Vec<usize>,
}

impl<'a, T: Real> Run<'a, T> {
    pub fn new(conn: &'a Frames<T>, options: &GeodesicOptions<T>) -> Self {
        let inf = lit::<T>(f64::INFINITY);
        let nv = conn.n_vertices;
        let nh = conn.he.len();
        Self {
            conn,
            tol: rel_tol::<T>(),
            max_distance: options.max_distance().unwrap_or(inf),
            dist: vec![inf; nv],
            emitted: vec![inf; nv],
            arena: Vec::new(),
            link: Vec::new(),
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
            keep: options.keep_windows(),
            points: Vec::new(),
            scratch: Vec::new(),
            batch: Vec::new(),
            active: Vec::new(),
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

    /// Runs the propagation from vertex sources and point sources `(face, weights)`.
    pub fn execute(
        mut self,
        vertex_sources: &[u32],
        point_sources: &[(u32, [T; 3])],
    ) -> Outcome<T> {
        for &v in vertex_sources {
            self.dist[v as usize] = T::zero();
        }
        for &v in vertex_sources {
            if self.emitted[v as usize] > T::zero() {
                self.emit_vertex(v);
            }
        }
        for &(face, bary) in point_sources {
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
        let inf = lit::<T>(f64::INFINITY);
        for d in self.dist.iter_mut() {
            if *d > self.max_distance {
                *d = inf;
            }
        }
        self.stats.windows_stored = self.kept.len();
        Outcome {
            dist: self.dist,
            stats: self.stats,
            kept: self.kept,
            points: self.points,
        }
    }

    /// Emits windows from vertex `v` with `σ = d(v)` into the faces beyond its 1-ring.
    fn emit_vertex(&mut self, v: u32) {
        let conn = self.conn;
        let sigma = self.dist[v as usize];
        self.emitted[v as usize] = sigma;
        self.stats.pseudo_sources += 1;
        for &h_in in conn.out(v as usize) {
            // h_in: v -> a, h_opp: a -> b, h_back: b -> v.
            let h_opp = Frames::<T>::next(h_in);
            let h_back = Frames::<T>::prev(h_in);
            let e_in = conn.he[h_in as usize];
            let e_back = conn.he[h_back as usize];
            self.update_vertex(e_in.end, sigma + e_in.len);
            self.update_vertex(e_back.start, sigma + e_back.len);
            let e = conn.he[h_opp as usize];
            if e.twin == NONE {
                continue;
            }
            let w = Window::new(
                e.twin,
                T::zero(),
                conn.he[e.twin as usize].len,
                e.len - e.cx,
                -e.cy,
                sigma,
            );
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
        let corners = conn.face_corners(face as usize);
        let p = [
            bary[1] * corners[1][0] + bary[2] * corners[2][0],
            bary[2] * corners[2][1],
        ];
        self.points.push(FacePoint { face, p });
        for (i, c) in corners.iter().enumerate() {
            let v = conn.faces[face as usize][i];
            self.update_vertex(v, dist2(p, *c));
        }
        for i in 0..3u32 {
            let h = h0 + i;
            let e = conn.he[h as usize];
            let we = bary[((i + 1) % 3) as usize];
            let wo = bary[((i + 2) % 3) as usize];
            let px = we * e.len + wo * e.cx;
            let py = wo * e.cy;
            let t = e.twin;
            if t == NONE {
                continue;
            }
            if py > self.tol * e.len {
                let w = Window::new(
                    t,
                    T::zero(),
                    conn.he[t as usize].len,
                    e.len - px,
                    -py,
                    T::zero(),
                );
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

    /// Trims, filters and enqueues a new window.
    fn add_window(&mut self, mut w: Window<T>) {
        let conn = self.conn;
        let h = w.he;
        let e = conn.he[h as usize];
        let l = e.len;
        let tol = self.tol * l;
        self.stats.windows_created += 1;
        let reach = w.reach_tol(self.tol, l);
        if w.b0 <= reach {
            let d = w.dist_at(T::zero());
            self.update_vertex(e.start, d);
        }
        if w.b1 >= l - reach {
            let d = w.dist_at(l);
            self.update_vertex(e.end, d);
        }
        if !trim_by_endpoints(
            &mut w,
            l,
            self.dist[e.start as usize],
            self.dist[e.end as usize],
            tol,
        ) {
            self.stats.windows_pruned += 1;
            return;
        }
        let dmin = w.min_dist();
        if dmin > self.max_distance {
            self.stats.windows_pruned += 1;
            return;
        }
        // The pairwise checks against the other windows of this half-edge wait until it is
        // propagated (`sweep`).
        let hu = h as usize;
        w.id = self.next_id;
        self.next_id = self.next_id.wrapping_add(1);
        let slot = if let Some(slot) = self.free.pop() {
            self.arena[slot as usize] = w;
            slot
        } else {
            self.arena.push(w);
            self.link.push(NONE);
            (self.arena.len() - 1) as u32
        };
        self.link[slot as usize] = self.head[hu];
        self.head[hu] = slot;
        let c = e.opp;
        let key = key_of(dmin);
        self.alive += 1;
        self.stats.peak_windows = self.stats.peak_windows.max(self.alive);
        if key < self.pkey[c as usize] {
            self.pkey[c as usize] = key;
            self.heap.push(Entry::new(key, c, KIND_BATCH));
        }
    }

    /// Pairwise checks of the windows of one half-edge, `ws` (taken from its pending list):
    /// sorted by start, each is checked against the earlier survivors it overlaps (the same
    /// pairs as checking every insertion against the whole list, in `O(k log k)` plus the
    /// overlaps). Beaten windows get `he = NONE`.
    fn sweep(&mut self, ws: &mut [Window<T>], tol: T, active: &mut Vec<usize>) {
        if ws.len() < 2 {
            return;
        }
        ws.sort_unstable_by(|a, b| {
            a.b0.partial_cmp(&b.b0)
                .unwrap_or(Ordering::Equal)
                .then(a.id.cmp(&b.id))
        });
        let min_w = min_width(tol);
        active.clear();
        for i in 0..ws.len() {
            let (done, rest) = ws.split_at_mut(i);
            let w = &mut rest[0];
            active.retain(|&j| done[j].he != NONE && done[j].b1 > w.b0 + tol);
            for &j in active.iter() {
                let o = &mut done[j];
                if o.he == NONE || !(o.b1 > w.b0 + tol && o.b0 < w.b1 - tol) {
                    continue;
                }
                let (new_alive, old_alive) = trim_pair(w, o, true, tol);
                if !old_alive || o.b1 - o.b0 <= min_w {
                    o.he = NONE;
                    self.stats.windows_pruned += 1;
                }
                if !new_alive || w.b1 - w.b0 <= min_w {
                    w.he = NONE;
                    self.stats.windows_pruned += 1;
                    break;
                }
            }
            if w.he != NONE {
                active.push(i);
            }
        }
    }

    fn process_batch(&mut self, c: u32) {
        let conn = self.conn;
        self.pkey[c as usize] = u64::MAX;
        self.stats.vertex_pops += 1;
        let mut scratch = std::mem::take(&mut self.scratch);
        let mut batch = std::mem::take(&mut self.batch);
        let mut active = std::mem::take(&mut self.active);
        batch.clear();
        // Pass 1: take the lists, check the pairs, distance to c, best ray per half-edge.
        for &out in conn.out(c as usize) {
            let h = Frames::<T>::next(out) as usize;
            let mut k = self.head[h];
            if k == NONE {
                continue;
            }
            self.head[h] = NONE;
            let e = conn.he[h];
            scratch.clear();
            while k != NONE {
                scratch.push(self.arena[k as usize]);
                self.free.push(k);
                self.alive -= 1;
                k = self.link[k as usize];
            }
            self.sweep(&mut scratch, self.tol * e.len, &mut active);
            for w in scratch.iter().filter(|w| w.he != NONE) {
                let xc = w.crossing(e.cx, e.cy);
                let dc = w.dist_to(e.cx, e.cy);
                batch.push((*w, xc, dc));
                let reach = w.reach_tol(self.tol, e.len);
                if xc >= w.b0 - reach && xc <= w.b1 + reach {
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
        for &(w, xc, dc) in batch.iter() {
            let b = self.barrier[w.he as usize];
            let clip = (b.owner != w.id && dc >= b.dist).then_some(b.z);
            self.propagate(&w, xc, clip);
            if self.keep {
                self.kept.push(w);
            }
        }
        self.scratch = scratch;
        self.batch = batch;
        self.active = active;
    }

    /// Crosses the face of `w.he` and creates the children on the two other edges.
    fn propagate(&mut self, w: &Window<T>, xc: T, clip: Option<T>) {
        let conn = self.conn;
        self.stats.windows_propagated += 1;
        let h = w.he;
        let e = conn.he[h as usize];
        let face = Face {
            l: e.len,
            cx: e.cx,
            cy: e.cy,
        };
        // Rays entering at u <= xc leave through (c, a), the others through (b, c); the
        // clip (the best ray to c through this edge) bounds both sides.
        let (mut hi, mut lo) = (w.b1.min(xc), w.b0.max(xc));
        if let Some(z) = clip {
            hi = hi.min(z);
            lo = lo.max(z);
        }
        let sides = [
            (
                Side::Start,
                Frames::<T>::prev(h),
                e.dir_prev,
                w.b0,
                hi,
                e.start,
                e.opp,
            ),
            (
                Side::End,
                Frames::<T>::next(h),
                e.dir_next,
                lo,
                w.b1,
                e.opp,
                e.end,
            ),
        ];
        for (side, exit, dir, lo, hi, p, q) in sides {
            let out = conn.he[exit as usize];
            if let Some([b0, b1, sx, sy]) = child(w, face, side, out.len, dir, xc, lo, hi) {
                let c = Window::new(out.twin, b0, b1, sx, sy, w.sigma);
                self.finish_child(c, p, q, out.len);
            }
        }
    }

    /// Finishes a child window whose edge runs from `p` to `q` (in the child's orientation).
    #[inline]
    fn finish_child(&mut self, w: Window<T>, p: u32, q: u32, l: T) {
        let tol = self.tol * l;
        if w.he == NONE || w.b1 - w.b0 <= min_width(tol) {
            // Boundary edge or degenerate width: only the covered endpoints learn a distance.
            let reach = w.reach_tol(self.tol, l);
            if w.b0 <= reach {
                let d = w.dist_at(T::zero());
                self.update_vertex(p, d);
            }
            if w.b1 >= l - reach {
                let d = w.dist_at(l);
                self.update_vertex(q, d);
            }
            if w.he != NONE {
                self.stats.windows_pruned += 1;
            }
            return;
        }
        self.add_window(w);
    }
}
