//! The propagation engine: a vertex-oriented priority queue over the pending windows of every
//! vertex, worked in *rounds* (see the crate docs for the pruning rules).
//!
//! A round takes every queue entry whose key lies within [`BAND`] mean edge lengths of the
//! smallest one, then
//! 1. *crosses* (in parallel, one task per vertex): a popped vertex `c` sweeps the windows
//!    waiting on the edges opposite it, updates `d(c)` and creates the children; a popped
//!    pseudo-source emits its windows. Tasks own what they write (the windows and the best rays
//!    of their own vertex); vertex distances only decrease, by an atomic minimum, so they end a
//!    phase at the same values whatever the order of the writes;
//! 2. *inserts* (in parallel, one task per range of vertex ids): each new window is trimmed by
//!    the distances of its edge's endpoints, now fixed for the phase, and appended to the
//!    pending windows of the vertex opposite its edge; at the end of the phase the range's
//!    own queue receives one entry for each vertex whose smallest pending key dropped. The
//!    next round pops the ranges whose smallest key is due and merges them in the order of
//!    one global queue.
//!
//! Every decision reads state fixed at the start of its phase and writes state only its task
//! owns, and the outputs are merged in task order, so the result does not depend on the
//! number of threads: [`Parallelism::Sequential`] and [`Parallelism::Rayon`] agree bit for
//! bit. Exactness does not depend on the order of work either (windows beaten later are
//! re-trimmed, and pseudo-sources re-emit when their distance drops); working a band at once
//! only lets a few windows cross a face before a shorter one arrives.

use std::cmp::Ordering;
use std::collections::BinaryHeap;
use std::sync::atomic::{AtomicU64, Ordering as MemoryOrder};

use dg_core::{Parallelism, Real, lit, to_f64};
use rayon::prelude::*;

use crate::api::{GeodesicOptions, GeodesicStats};
use crate::geometry::{Frames, NONE, Star, rel_tol};
use crate::window::{
    Face, Side, Window, at_least, at_most, child, dist2, min_width, trim_by_endpoints, trim_pair,
};

/// Width of a round, in mean edge lengths: the keys popped together lie within this of the
/// smallest.
const BAND: f64 = 0.5;

/// Tasks per piece of work handed to a thread in the crossing phase (a fixed size, so that
/// the merge order does not depend on the number of threads).
const TASKS_PER_PIECE: usize = 16;

/// Emptied window lists (of up to [`POOLED_CAPACITY`] windows) are kept for reuse by any vertex
/// of the same insertion group, up to this many per group, so that the memory kept stays near
/// that of the live windows.
const POOLED_LISTS: usize = 512;

/// Capacity of a new window list (most lists never grow: a list that does costs a copy).
const LIST_CAPACITY: usize = 16;

/// Largest capacity of a pooled list.
const POOLED_CAPACITY: usize = 32;

/// Insertion groups per task of a parallel insertion (a divisor of [`INSERT_GROUPS`]): fewer,
/// larger tasks than groups, as the work of a group is small.
const GROUPS_PER_INSERTER: usize = 8;

/// New windows of a round below which they are inserted on the calling thread.
const MIN_PARALLEL_INSERTS: usize = 256;

/// Ranges of vertex ids inserted into in parallel (at most 64: a round marks the groups it
/// pops in one `u64`).
const INSERT_GROUPS: usize = 64;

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

/// Vertex distances that only decrease, shared by the tasks of a phase: the bits of the
/// non-negative `f64` values (ordered as integers), lowered by an atomic minimum, so that a
/// phase ends with the minimum of everything written whatever the order of the writes.
/// (`f32` distances are stored exactly as `f64`.)
struct SharedDistances(Vec<AtomicU64>);

impl SharedDistances {
    fn new(n: usize) -> Self {
        Self(
            (0..n)
                .map(|_| AtomicU64::new(f64::INFINITY.to_bits()))
                .collect(),
        )
    }

    #[inline(always)]
    fn get<T: Real>(&self, v: u32) -> T {
        lit(f64::from_bits(
            self.0[v as usize].load(MemoryOrder::Relaxed),
        ))
    }

    /// Lowers `d(v)` to `d`; true if `d` is now at most the stored value, that is if it
    /// lowered it or equals it (NaN is ignored, negative rounding noise is clamped to zero).
    /// Every offer of the value a phase ends with returns true, whatever the order.
    #[inline(always)]
    fn lower<T: Real>(&self, v: u32, d: T) -> bool {
        let d = to_f64(d);
        if d.is_nan() {
            return false;
        }
        let bits = d.max(0.0).to_bits();
        let slot = &self.0[v as usize];
        // Most offers do not lower the distance: a plain load settles them without the
        // locked read-modify-write.
        let mut current = slot.load(MemoryOrder::Relaxed);
        while bits < current {
            match slot.compare_exchange_weak(
                current,
                bits,
                MemoryOrder::Relaxed,
                MemoryOrder::Relaxed,
            ) {
                Ok(_) => return true,
                Err(now) => current = now,
            }
        }
        bits == current
    }

    fn into_vec<T: Real>(self) -> Vec<T> {
        self.0
            .into_iter()
            .map(|a| lit(f64::from_bits(a.into_inner())))
            .collect()
    }
}

/// A point source placed in one face: its position in the frame of the face's first
/// half-edge.
#[derive(Clone, Copy, Debug)]
pub(crate) struct FacePoint<T> {
    pub face: u32,
    pub p: [T; 2],
    /// Its weights in the face.
    pub bary: [T; 3],
}

/// The outcome of one propagation.
pub(crate) struct Outcome<T> {
    pub dist: Vec<T>,
    pub stats: GeodesicStats,
    /// Propagated windows (only when kept).
    pub kept: Vec<Window<T>>,
    pub points: Vec<FacePoint<T>>,
}

/// What the tasks of a phase read and may lower.
struct Context<'a, T> {
    conn: &'a Frames<T>,
    tol: T,
    max_distance: T,
    keep: bool,
    dist: &'a SharedDistances,
}

/// What one piece of the crossing phase produces (merged in piece order).
struct PieceOutput<T> {
    /// New windows with the vertex opposite their edge.
    children: Vec<(u32, Window<T>)>,
    /// Indices of `children` by insertion group (`order[group_start[g]..group_start[g + 1]]`).
    order: Vec<u32>,
    group_start: [u32; INSERT_GROUPS + 1],
    /// The emptied window lists of the crossed vertices, for reuse.
    emptied: Vec<(u32, Vec<Window<T>>)>,
    /// Pseudo-sources whose distance this piece lowered or met, with the value and its
    /// arrival.
    lowered: Vec<(u32, T, Arrival<T>)>,
    /// Windows propagated (only when kept).
    kept: Vec<Window<T>>,
    stats: GeodesicStats,
    scratch: Scratch<T>,
}

impl<T> PieceOutput<T> {
    fn new() -> Self {
        Self {
            children: Vec::new(),
            order: Vec::new(),
            group_start: [0; INSERT_GROUPS + 1],
            emptied: Vec::new(),
            lowered: Vec::new(),
            kept: Vec::new(),
            stats: GeodesicStats::default(),
            scratch: Scratch::default(),
        }
    }

    /// Empties the outputs, keeping the buffers.
    fn clear(&mut self) {
        self.children.clear();
        self.order.clear();
        self.emptied.clear();
        self.lowered.clear();
        self.kept.clear();
        self.stats = GeodesicStats::default();
    }
}

/// One vertex popped in a round: a pseudo-source to emit from, or a vertex whose pending
/// windows cross the faces opposite it (with the best rays of those edges).
struct Task<'b, T> {
    vertex: u32,
    /// Emit with this `σ` and arrival.
    emit: Option<(T, Arrival<T>)>,
    windows: Vec<Window<T>>,
    barriers: &'b mut [Barrier<T>],
}

pub(crate) struct Run<'a, T> {
    conn: &'a Frames<T>,
    tol: T,
    max_distance: T,
    keep: bool,
    parallelism: Parallelism,
    /// Key width of a round.
    band: f64,
    /// Size of the vertex-id ranges of the insertion groups.
    group_size: usize,
    dist: SharedDistances,
    /// Distance at the last emission of every vertex.
    emitted: Vec<T>,
    /// How the path of every pseudo-source's distance arrives (see [`Arrival`]).
    arrival: Vec<Arrival<T>>,
    /// The round in which `arrival` was last set.
    arrival_round: Vec<usize>,
    /// Key of the last emission entry queued for every vertex.
    queued: Vec<u64>,
    /// Pending windows of every vertex: those on the edges opposite it.
    pending: Vec<Vec<Window<T>>>,
    /// Smallest key of the pending windows of every vertex (`u64::MAX`: none queued).
    pkey: Vec<u64>,
    /// Ids given to the windows of every vertex so far (ids tell windows apart within the
    /// vertex's pending list).
    next_id: Vec<u32>,
    /// The best ray to `c` through each edge opposite `c`, at `c`'s slots of `Frames::vout`.
    barrier: Vec<Barrier<T>>,
    /// Emptied window lists for reuse, per insertion group.
    pools: Vec<Vec<Vec<Window<T>>>>,
    /// The queue, one heap per insertion group (each pushed to by its own inserter; a round
    /// pops the groups whose smallest key is due, in parallel on a large front).
    queues: Vec<GroupQueue>,
    /// The groups whose queue may hold entries (bit `g`; a superset, cleared when a scan
    /// finds the queue empty), so that a small front scans a few groups, not 64.
    live: u64,
    /// What each group popped for the next round (buffers kept from round to round).
    popped: Vec<Popped<T>>,
    /// The entries popped for the next round: emissions `(v, σ)` and crossings.
    emits: Vec<(u32, T)>,
    batches: Vec<u32>,
    /// The outputs of a round's pieces, kept from round to round with their buffers (a round
    /// uses the first few).
    pieces: Vec<PieceOutput<T>>,
    /// The allocation of a round's task list, kept from round to round.
    tasks: Vec<Task<'a, T>>,
    /// The buffer of the vertices whose key dropped in an insertion on this thread.
    lowered: Vec<u32>,
    stats: GeodesicStats,
    alive: usize,
    kept: Vec<Window<T>>,
    points: Vec<FacePoint<T>>,
}

impl<'a, T: Real> Run<'a, T> {
    pub fn new(conn: &'a Frames<T>, options: &GeodesicOptions<T>) -> Self {
        let inf = lit::<T>(f64::INFINITY);
        let nv = conn.n_vertices;
        Self {
            conn,
            tol: rel_tol::<T>(),
            max_distance: options.max_distance().unwrap_or(inf),
            keep: options.keep_windows(),
            parallelism: options.parallelism(),
            band: BAND * to_f64(conn.mean_length),
            // A power of two: the group of a vertex is a shift of its id.
            group_size: nv.div_ceil(INSERT_GROUPS).max(1).next_power_of_two(),
            dist: SharedDistances::new(nv),
            emitted: vec![inf; nv],
            arrival: vec![Arrival::unknown(); nv],
            arrival_round: vec![usize::MAX; nv],
            queued: vec![u64::MAX; nv],
            pending: (0..nv).map(|_| Vec::new()).collect(),
            pkey: vec![u64::MAX; nv],
            next_id: vec![0; nv],
            barrier: vec![
                Barrier {
                    z: T::zero(),
                    dist: inf,
                    owner: u32::MAX,
                };
                conn.vout.len()
            ],
            pools: (0..INSERT_GROUPS).map(|_| Vec::new()).collect(),
            queues: (0..INSERT_GROUPS).map(|_| GroupQueue::default()).collect(),
            live: 0,
            popped: (0..INSERT_GROUPS).map(|_| Popped::default()).collect(),
            emits: Vec::new(),
            batches: Vec::new(),
            pieces: Vec::new(),
            tasks: Vec::new(),
            lowered: Vec::new(),
            stats: GeodesicStats::default(),
            alive: 0,
            kept: Vec::new(),
            points: Vec::new(),
        }
    }

    /// Runs the propagation from vertex sources and point sources `(face, weights)`.
    pub fn execute(
        mut self,
        vertex_sources: &[u32],
        point_sources: &[(u32, [T; 3])],
    ) -> Outcome<T> {
        // The sources: point sources place their windows directly; vertex sources (and
        // points at a corner) emit in the first round.
        let mut emit: Vec<u32> = vertex_sources.to_vec();
        let mut setup = PieceOutput::new();
        {
            let ctx = Context {
                conn: self.conn,
                tol: self.tol,
                max_distance: self.max_distance,
                keep: self.keep,
                dist: &self.dist,
            };
            for &(face, bary) in point_sources {
                match corner_of(bary, self.tol) {
                    Some(k) => emit.push(self.conn.faces[face as usize][k]),
                    None => emit_point(&ctx, face, bary, true, &mut self.points, &mut setup),
                }
            }
        }
        emit.sort_unstable();
        emit.dedup();
        for &v in &emit {
            self.dist.lower(v, T::zero());
            self.emitted[v as usize] = T::zero();
        }
        self.emits.extend(emit.iter().map(|&v| (v, T::zero())));
        self.round(Some(setup));
        let cap = key_of(self.max_distance);
        loop {
            let mut top = u64::MAX;
            let mut rest = self.live;
            while rest != 0 {
                let g = rest.trailing_zeros() as usize;
                rest &= rest - 1;
                let t = self.queues[g].top;
                if t == u64::MAX {
                    self.live &= !(1 << g);
                }
                top = top.min(t);
            }
            if top == u64::MAX || top > cap {
                break;
            }
            let limit = (f64::from_bits(top) + self.band).to_bits().min(cap);
            self.pop_round(limit);
            self.round(None);
        }
        let inf = lit::<T>(f64::INFINITY);
        let mut dist: Vec<T> = self.dist.into_vec();
        for d in dist.iter_mut() {
            if *d > self.max_distance {
                *d = inf;
            }
        }
        self.stats.windows_stored = self.kept.len();
        Outcome {
            dist,
            stats: self.stats,
            kept: self.kept,
            points: self.points,
        }
    }

    /// Pops the entries up to `limit` of every queue into `self.emits` and `self.batches`,
    /// in the order of one global queue: emissions by `(key, vertex)`, crossings by vertex.
    fn pop_round(&mut self, limit: u64) {
        let group_size = self.group_size;
        let ctx = (&self.dist, &self.conn.vscale[..], self.tol);
        // The groups with entries due (`INSERT_GROUPS` <= 64 bits).
        let mut due = 0u64;
        let mut rest = self.live;
        while rest != 0 {
            let g = rest.trailing_zeros() as usize;
            rest &= rest - 1;
            due |= u64::from(self.queues[g].top <= limit) << g;
        }
        let parallel = self.parallelism.is_parallel()
            && due.count_ones() > 1
            && self.queues.iter().map(|q| q.heap.len()).sum::<usize>() > MIN_PARALLEL_POPS;
        if parallel {
            self.queues
                .par_iter_mut()
                .zip(self.emitted.par_chunks_mut(group_size))
                .zip(self.pkey.par_chunks_mut(group_size))
                .zip(self.popped.par_iter_mut())
                .enumerate()
                .for_each(|(g, (((q, emitted), pkey), out))| {
                    pop_group(q, emitted, pkey, g * group_size, limit, ctx, out)
                });
        } else {
            let nv = self.emitted.len();
            let mut rest = due;
            while rest != 0 {
                let g = rest.trailing_zeros() as usize;
                rest &= rest - 1;
                let r = (g * group_size).min(nv)..((g + 1) * group_size).min(nv);
                pop_group(
                    &mut self.queues[g],
                    &mut self.emitted[r.clone()],
                    &mut self.pkey[r],
                    g * group_size,
                    limit,
                    ctx,
                    &mut self.popped[g],
                );
            }
        }
        let mut rest = due;
        while rest != 0 {
            let g = rest.trailing_zeros() as usize;
            rest &= rest - 1;
            let out = &mut self.popped[g];
            self.emits.append(&mut out.emits);
            self.batches.append(&mut out.batches);
        }
        self.emits.sort_unstable_by_key(|&(v, d)| (key_of(d), v));
    }

    /// One round: the crossing phase over the popped vertices (`self.emits`: emit with `σ`;
    /// `self.batches`: cross the pending windows; `extra`: windows placed before the round),
    /// then the insertion of the new windows.
    fn round(&mut self, extra: Option<PieceOutput<T>>) {
        let conn = self.conn;
        self.stats.rounds += 1;
        // Emissions first (in pop order), then the crossings by vertex id, each with its
        // own slice of the best rays.
        self.batches.sort_unstable();
        let mut tasks = recycle(std::mem::take(&mut self.tasks));
        tasks.reserve(self.emits.len() + self.batches.len());
        for &(v, sigma) in &self.emits {
            tasks.push(Task {
                vertex: v,
                emit: Some((sigma, self.arrival[v as usize])),
                windows: Vec::new(),
                barriers: &mut [],
            });
        }
        self.emits.clear();
        let mut rest: &mut [Barrier<T>] = &mut self.barrier;
        let mut offset = 0usize;
        for &c in &self.batches {
            let r = conn.vstart[c as usize] as usize..conn.vstart[c as usize + 1] as usize;
            let (_, tail) = std::mem::take(&mut rest).split_at_mut(r.start - offset);
            let (mine, tail) = tail.split_at_mut(r.len());
            rest = tail;
            offset = r.end;
            let windows = std::mem::take(&mut self.pending[c as usize]);
            self.alive -= windows.len();
            tasks.push(Task {
                vertex: c,
                emit: None,
                windows,
                barriers: mine,
            });
        }
        let ctx = Context {
            conn,
            tol: self.tol,
            max_distance: self.max_distance,
            keep: self.keep,
            dist: &self.dist,
        };
        let group_size = self.group_size;
        let cross = |(piece, out): (&mut [Task<'_, T>], &mut PieceOutput<T>)| {
            for task in piece.iter_mut() {
                match task.emit {
                    Some((sigma, arrival)) => emit_vertex(&ctx, task.vertex, sigma, arrival, out),
                    None => {
                        cross_vertex(&ctx, task, out);
                        let mut list = std::mem::take(&mut task.windows);
                        list.clear();
                        out.emptied.push((task.vertex, list));
                    }
                }
            }
        };
        // (Where the work runs does not change the result: a round of one piece stays on this
        // thread.)
        let parallel = self.parallelism.is_parallel();
        let n_pieces = tasks.len().div_ceil(TASKS_PER_PIECE);
        let used = n_pieces + usize::from(extra.is_some());
        while self.pieces.len() < used {
            self.pieces.push(PieceOutput::new());
        }
        let pieces = &mut self.pieces[..used];
        if parallel && n_pieces > 1 {
            tasks
                .par_chunks_mut(TASKS_PER_PIECE)
                .zip(pieces.par_iter_mut())
                .for_each(cross);
        } else {
            tasks
                .chunks_mut(TASKS_PER_PIECE)
                .zip(pieces.iter_mut())
                .for_each(cross);
        }
        self.tasks = recycle(tasks);
        self.batches.clear();
        if let Some(extra) = extra {
            pieces[n_pieces] = extra;
        }
        // Pseudo-sources whose distance dropped queue a (re-)emission; the emptied lists go
        // to the pool of their vertex's group (a list's capacity does not change results).
        for piece in pieces.iter_mut() {
            for (c, list) in piece.emptied.drain(..) {
                let pool = &mut self.pools[c as usize / group_size];
                if pool.len() < POOLED_LISTS && list.capacity() <= POOLED_CAPACITY {
                    pool.push(list);
                }
            }
            for &(v, offered, arrival) in &piece.lowered {
                let vi = v as usize;
                let d = self.dist.get::<T>(v);
                let key = key_of(d);
                // The arrival of the distance the phase ended with: the first offer of that
                // value in task order (every such offer is listed, see `lower`).
                if key_of(offered) == key && self.arrival_round[vi] != self.stats.rounds {
                    self.arrival_round[vi] = self.stats.rounds;
                    self.arrival[vi] = arrival;
                }
                if d < self.emitted[vi] - self.tol * conn.vscale[vi]
                    && d <= self.max_distance
                    && self.queued[vi] != key
                {
                    self.queued[vi] = key;
                    self.queues[vi / group_size].push(Entry::new(key, v, KIND_EMIT));
                    self.live |= 1 << (vi / group_size);
                }
            }
            add_stats(&mut self.stats, &piece.stats);
        }
        if self.keep {
            for piece in pieces.iter_mut() {
                self.kept.append(&mut piece.kept);
            }
        }
        // Insertion: on this thread for a small round, else one task per range of vertex
        // ids. Either way each vertex receives its windows in the same order (pieces in
        // order, each piece's windows in order), so the windows get the same ids.
        let n_children: usize = pieces.iter().map(|p| p.children.len()).sum();
        if parallel && n_children > MIN_PARALLEL_INSERTS {
            pieces
                .par_iter_mut()
                .for_each(|p| group_children(p, group_size));
            let pieces = &*pieces;
            let span = group_size * GROUPS_PER_INSERTER;
            let outcomes: Vec<_> = self
                .pending
                .par_chunks_mut(span)
                .zip(self.pkey.par_chunks_mut(span))
                .zip(self.next_id.par_chunks_mut(span))
                .zip(self.pools.par_chunks_mut(GROUPS_PER_INSERTER))
                .zip(self.queues.par_chunks_mut(GROUPS_PER_INSERTER))
                .enumerate()
                .map(|(t, ((((pending, pkey), next_id), pools), queues))| {
                    let mut inserter = Inserter::new(
                        pending,
                        pkey,
                        next_id,
                        pools,
                        queues,
                        t * span,
                        group_size,
                        Vec::new(),
                    );
                    // (The children of consecutive groups are consecutive in `order`.)
                    let g = t * GROUPS_PER_INSERTER;
                    let end = (g + GROUPS_PER_INSERTER).min(INSERT_GROUPS);
                    for piece in pieces {
                        let r = piece.group_start[g] as usize..piece.group_start[end] as usize;
                        for &k in &piece.order[r] {
                            let (c, w) = piece.children[k as usize];
                            inserter.insert(&ctx, c, w);
                        }
                    }
                    inserter.queue_lowered();
                    inserter.finish()
                })
                .collect();
            // (Inserter `k` starts at group `k GROUPS_PER_INSERTER`.)
            for (k, (touched, inserted, pruned, _)) in outcomes.into_iter().enumerate() {
                self.live |= touched << (k * GROUPS_PER_INSERTER);
                self.alive += inserted;
                self.stats.windows_pruned += pruned;
            }
        } else {
            let mut inserter = Inserter::new(
                &mut self.pending,
                &mut self.pkey,
                &mut self.next_id,
                &mut self.pools,
                &mut self.queues,
                0,
                group_size,
                std::mem::take(&mut self.lowered),
            );
            for piece in pieces.iter() {
                for &(c, w) in &piece.children {
                    inserter.insert(&ctx, c, w);
                }
            }
            inserter.queue_lowered();
            let (touched, inserted, pruned, lowered) = inserter.finish();
            self.live |= touched;
            self.alive += inserted;
            self.stats.windows_pruned += pruned;
            self.lowered = lowered;
        }
        for piece in self.pieces[..used].iter_mut() {
            piece.clear();
        }
        self.stats.peak_windows = self.stats.peak_windows.max(self.alive);
    }
}

/// The queue of one insertion group and its smallest key (`u64::MAX`: empty), which a
/// round reads without touching the heap.
struct GroupQueue {
    heap: BinaryHeap<Entry>,
    top: u64,
}

impl Default for GroupQueue {
    fn default() -> Self {
        Self {
            heap: BinaryHeap::new(),
            top: u64::MAX,
        }
    }
}

impl GroupQueue {
    #[inline(always)]
    fn push(&mut self, e: Entry) {
        self.top = self.top.min(e.key);
        self.heap.push(e);
    }
}

/// What one insertion group pops for a round.
struct Popped<T> {
    emits: Vec<(u32, T)>,
    batches: Vec<u32>,
}

impl<T> Default for Popped<T> {
    fn default() -> Self {
        Self {
            emits: Vec::new(),
            batches: Vec::new(),
        }
    }
}

/// Queue entries below which a round's queues are popped on the calling thread.
const MIN_PARALLEL_POPS: usize = 4096;

/// Pops the entries up to `limit` of one group's queue (vertices from `base`): the
/// emissions still due and the crossings still pending (stale entries are dropped).
fn pop_group<T: Real>(
    queue: &mut GroupQueue,
    emitted: &mut [T],
    pkey: &mut [u64],
    base: usize,
    limit: u64,
    ctx: (&SharedDistances, &[T], T),
    out: &mut Popped<T>,
) {
    if queue.top > limit {
        return;
    }
    let (dist, vscale, tol) = ctx;
    let heap = &mut queue.heap;
    while let Some(&e) = heap.peek() {
        if e.key > limit {
            break;
        }
        heap.pop();
        let v = e.vertex() as usize;
        let i = v - base;
        if e.kind() == KIND_EMIT {
            let d = dist.get::<T>(e.vertex());
            if key_of(d) == e.key && d < emitted[i] - tol * vscale[v] {
                emitted[i] = d;
                out.emits.push((e.vertex(), d));
            }
        } else if pkey[i] == e.key {
            pkey[i] = u64::MAX;
            out.batches.push(e.vertex());
        }
    }
    queue.top = heap.peek().map_or(u64::MAX, |e| e.key);
}

/// Inserts new windows into the pending lists of a range of vertices (from `base`).
struct Inserter<'s, T> {
    pending: &'s mut [Vec<Window<T>>],
    pkey: &'s mut [u64],
    next_id: &'s mut [u32],
    /// The pools of the insertion groups of the range.
    pools: &'s mut [Vec<Vec<Window<T>>>],
    /// The queues of the insertion groups of the range, which receive the entries of the
    /// vertices whose smallest pending key dropped.
    queues: &'s mut [GroupQueue],
    /// The groups of `queues` pushed to (bit per group of the range).
    touched: u64,
    /// The vertices (from `base`) whose smallest pending key dropped, queued once at the
    /// end of the phase (with repeats).
    lowered: Vec<u32>,
    base: usize,
    group_size: usize,
    inserted: usize,
    pruned: usize,
}

impl<'s, T: Real> Inserter<'s, T> {
    fn new(
        pending: &'s mut [Vec<Window<T>>],
        pkey: &'s mut [u64],
        next_id: &'s mut [u32],
        pools: &'s mut [Vec<Vec<Window<T>>>],
        queues: &'s mut [GroupQueue],
        base: usize,
        group_size: usize,
        mut lowered: Vec<u32>,
    ) -> Self {
        lowered.clear();
        Self {
            pending,
            pkey,
            next_id,
            pools,
            queues,
            touched: 0,
            lowered,
            base,
            group_size,
            inserted: 0,
            pruned: 0,
        }
    }

    /// Trims `w` by its edge's endpoints and appends it to the pending windows of `c`.
    #[inline(always)]
    fn insert(&mut self, ctx: &Context<'_, T>, c: u32, mut w: Window<T>) {
        let Some(min) = admit(ctx, &mut w) else {
            self.pruned += 1;
            return;
        };
        let i = c as usize - self.base;
        w.id = self.next_id[i];
        self.next_id[i] = self.next_id[i].wrapping_add(1);
        let key = key_of(min);
        let list = &mut self.pending[i];
        let group = i >> self.group_size.trailing_zeros();
        if list.capacity() == 0 {
            let pool = &mut self.pools[group];
            *list = pool
                .pop()
                .unwrap_or_else(|| Vec::with_capacity(LIST_CAPACITY));
        }
        list.push(w);
        self.inserted += 1;
        if key < self.pkey[i] {
            self.pkey[i] = key;
            // (A vertex's windows tend to arrive together: repeats in a row are skipped.)
            if self.lowered.last() != Some(&(i as u32)) {
                self.lowered.push(i as u32);
            }
        }
    }

    /// What the phase did: the groups pushed to, windows inserted and pruned, and the buffer
    /// of [`Inserter::lowered`] for reuse.
    fn finish(self) -> (u64, usize, usize, Vec<u32>) {
        (self.touched, self.inserted, self.pruned, self.lowered)
    }

    /// Queues the vertices whose smallest pending key dropped in this phase, with their key
    /// at the end of the phase. A vertex listed twice gets two equal entries; the pop that
    /// takes the first clears its key, so the second is dropped as stale (cheaper than
    /// sorting the list to remove the repeats).
    fn queue_lowered(&mut self) {
        let shift = self.group_size.trailing_zeros();
        for &i in &self.lowered {
            let group = (i as usize) >> shift;
            self.queues[group].push(Entry::new(
                self.pkey[i as usize],
                (self.base + i as usize) as u32,
                KIND_BATCH,
            ));
            self.touched |= 1 << group;
        }
    }
}

/// An empty task list with the allocation of `tasks` (the standard library collects an
/// iterator over a vector into elements of the same layout in place), so that a round does
/// not allocate its list.
fn recycle<'a, 'b, T>(mut tasks: Vec<Task<'a, T>>) -> Vec<Task<'b, T>> {
    tasks.clear();
    tasks.into_iter().map(|_| unreachable!()).collect()
}

fn add_stats(total: &mut GeodesicStats, part: &GeodesicStats) {
    total.windows_created += part.windows_created;
    total.windows_propagated += part.windows_propagated;
    total.windows_pruned += part.windows_pruned;
    total.pseudo_sources += part.pseudo_sources;
    total.vertex_pops += part.vertex_pops;
}

/// Lists a piece's new windows by insertion group (a counting sort of their indices; the
/// order within a group is kept).
fn group_children<T: Copy>(out: &mut PieceOutput<T>, group_size: usize) {
    let mut start = [0u32; INSERT_GROUPS + 1];
    let shift = group_size.trailing_zeros();
    for &(c, _) in &out.children {
        start[(c as usize >> shift) + 1] += 1;
    }
    for g in 0..INSERT_GROUPS {
        start[g + 1] += start[g];
    }
    out.group_start = start;
    let mut cursor = start;
    out.order.clear();
    out.order.resize(out.children.len(), 0);
    for (k, &(c, _)) in out.children.iter().enumerate() {
        let g = c as usize >> shift;
        out.order[cursor[g] as usize] = k as u32;
        cursor[g] += 1;
    }
}

/// Which corner a point with weights `bary` sits at (two weights at most `small`), if any.
fn corner_of<T: Real>(bary: [T; 3], small: T) -> Option<usize> {
    if bary.iter().filter(|b| **b <= small).count() < 2 {
        return None;
    }
    let mut k = 0;
    for i in 1..3 {
        if bary[i] > bary[k] {
            k = i;
        }
    }
    Some(k)
}

/// Lowers `d(v)`, noting the pseudo-sources whose distance dropped (or was met again) with
/// the direction in which the path of `d` arrives (`arrival`, evaluated only then).
#[inline(always)]
fn lower<T: Real>(
    ctx: &Context<'_, T>,
    v: u32,
    d: T,
    arrival: impl FnOnce() -> Arrival<T>,
    out: &mut PieceOutput<T>,
) {
    if ctx.dist.lower(v, d) && ctx.conn.pseudo[v as usize] {
        out.lowered.push((v, d, arrival()));
    }
}

/// Where the path of a vertex distance comes from: the direction from the vertex back along
/// its last segment, `dir` in the frame of the vertex's outgoing half-edge at `slot` of
/// [`Frames::vout`] (`x` along it, `y` to its left, into its face); `slot = NONE`: unknown.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Arrival<T> {
    slot: u32,
    dir: [T; 2],
}

impl<T: Real> Arrival<T> {
    fn unknown() -> Self {
        Self {
            slot: NONE,
            dir: [T::zero(); 2],
        }
    }

    /// Arrival at the ends of a window's half-edge `h` (`start`: at its start, else at its
    /// end), from the window's source image.
    #[inline(always)]
    fn at_end(conn: &Frames<T>, w: &Window<T>, start: bool) -> Self {
        if w.he == NONE {
            return Self::unknown();
        }
        let e = conn.he[w.he as usize];
        if start {
            Self {
                slot: conn.he[Frames::<T>::next(w.he) as usize].slot,
                dir: [w.sx, w.sy],
            }
        } else if e.twin != NONE {
            Self {
                slot: conn.he[Frames::<T>::next(e.twin) as usize].slot,
                dir: [e.len - w.sx, -w.sy],
            }
        } else {
            Self::unknown()
        }
    }
}

/// Emits windows from vertex `v` with `σ` into the faces beyond its 1-ring: all of them,
/// or, when the direction in which the path of `σ` arrives is known, only the parts that a
/// shortest path through `v` can continue into (see [`continuations`]).
fn emit_vertex<T: Real>(
    ctx: &Context<'_, T>,
    v: u32,
    sigma: T,
    arrival: Arrival<T>,
    out: &mut PieceOutput<T>,
) {
    let conn = ctx.conn;
    out.stats.pseudo_sources += 1;
    let vi = v as usize;
    let first = conn.vstart[vi] as usize;
    let end = conn.vstart[vi + 1] as usize;
    let turns = (arrival.slot != NONE && sigma > T::zero())
        .then(|| continuations(conn, vi, arrival))
        .flatten();
    for (m, &h_in) in conn.out(vi).iter().enumerate() {
        // h_in: v -> a, h_opp: a -> b, h_back: b -> v.
        let h_opp = Frames::<T>::next(h_in);
        let h_back = Frames::<T>::prev(h_in);
        let e_in = conn.he[h_in as usize];
        let e_back = conn.he[h_back as usize];
        let e = conn.he[h_opp as usize];
        // (Arrivals: at `a`, from `v` at the corner of the frame of `a -> b`; at `b`, along
        // `b -> v`.)
        lower(
            ctx,
            e_in.end,
            sigma + e_in.len,
            || Arrival {
                slot: e_back.slot,
                dir: [e.cx, e.cy],
            },
            out,
        );
        lower(
            ctx,
            e_back.start,
            sigma + e_back.len,
            || Arrival {
                slot: e_in.slot,
                dir: [T::one(), T::zero()],
            },
            out,
        );
        if e.twin == NONE {
            continue;
        }
        let lt = conn.he[e.twin as usize].len;
        let (sx, sy) = (e.len - e.cx, -e.cy);
        let Some(turns) = turns else {
            offer(ctx, Window::new(e.twin, T::zero(), lt, sx, sy, sigma), out);
            continue;
        };
        // The face spans the angles `[a0, a0 + α]` around `v`.
        let a0 = conn.star_angle[first + m];
        let alpha = if first + m + 1 < end {
            conn.star_angle[first + m + 1]
        } else {
            conn.theta[vi]
        } - a0;
        for [lo, hi] in turns {
            let (t0, t1) = ((lo - a0).max(T::zero()), (hi - a0).min(alpha));
            // (Skips empty and NaN ranges.)
            if t0.partial_cmp(&t1).is_none_or(|o| o == Ordering::Greater) {
                continue;
            }
            // The rays at `t` from `v -> a` meet `a -> b` at `x(t)` from `a`, which is
            // `lt - x(t)` on the twin (from `b`).
            let b0 = if t1 >= alpha {
                T::zero()
            } else {
                lt - ray_hit(e.cx, e.cy, e.len, t1)
            };
            let b1 = if t0 <= T::zero() {
                lt
            } else {
                lt - ray_hit(e.cx, e.cy, e.len, t0)
            };
            let (b0, b1) = (b0.max(T::zero()), b1.min(lt));
            if b0 < b1 {
                offer(ctx, Window::new(e.twin, b0, b1, sx, sy, sigma), out);
            }
        }
    }
}

/// The directions in which a shortest path that arrives at pseudo-source `v` as `arrival`
/// can go on, as ranges of angles around `v` (from its first outgoing half-edge, within
/// `[0, Θ]`; empty ranges have `lo > hi`), or `None` if `v`'s star is not one range of
/// angles. A shortest path through `v` turns by at least `π` on each side: where it turns
/// by less on one side, cutting that corner (inside the flat star) shortens it. So for the
/// arrival at angle `ψ` it goes on within `[ψ + π, ψ + Θ − π]` (modulo `Θ`) at an interior
/// vertex, and outside `(ψ − π, ψ + π)` at a boundary vertex. The other directions are those
/// of the rays passing beside `v`, which the windows through `v`'s faces carry up to these
/// bounds exactly; the slack absorbs the rounding of the angles.
fn continuations<T: Real>(conn: &Frames<T>, v: usize, arrival: Arrival<T>) -> Option<[[T; 2]; 3]> {
    if conn.star[v] == Star::Unordered {
        return None;
    }
    let [x, y] = arrival.dir;
    let psi = conn.star_angle[arrival.slot as usize] + y.atan2(x);
    let full = conn.theta[v];
    let pi = T::pi();
    // The rounding of the angles (a sum of corner angles and an `atan2`), not a tolerance
    // on distances: the windows beside `v` end on the same rays up to that rounding, and
    // a wider slack leaves overlaps with them that are checked at every later edge. (A
    // vertex in a gap of this width is still reached, within the reach tolerance.)
    let slack = dg_core::epsilon::<T>() * lit::<T>(64.0) * (full + pi);
    let inf = lit::<T>(f64::INFINITY);
    let empty = [inf, -inf];
    Some(if conn.star[v] == Star::Chain {
        [[-inf, psi - pi + slack], [psi + pi - slack, inf], empty]
    } else {
        // `[lo, hi]` is shorter than `Θ`, so it and its copies shifted by `±Θ` meet `[0, Θ]`
        // in at most two ranges.
        let (lo, hi) = (psi + pi - slack, psi + full - pi + slack);
        [-full, T::zero(), full].map(|shift| [lo + shift, hi + shift])
    })
}

/// Where the ray from the corner `(cx, cy)` of the frame of an edge of length `l`, at angle
/// `t` counter-clockwise from the direction to the edge's start, meets the edge (clamped to
/// it).
#[inline]
fn ray_hit<T: Real>(cx: T, cy: T, l: T, t: T) -> T {
    let (sin, cos) = t.sin_cos();
    // The ray's direction is `(-cx, -cy)` turned by `t`; it meets `y = 0` at
    // `cx + cy (cy sin − cx cos) / (cx sin + cy cos)`.
    let den = cx * sin + cy * cos;
    if den > T::zero() {
        let x = cx + cy * (cy * sin - cx * cos) / den;
        x.max(T::zero()).min(l)
    } else {
        l
    }
}

/// Emits windows from a point source with face weights `bary` (not at a corner).
fn emit_point<T: Real>(
    ctx: &Context<'_, T>,
    face: u32,
    bary: [T; 3],
    recurse: bool,
    points: &mut Vec<FacePoint<T>>,
    out: &mut PieceOutput<T>,
) {
    let conn = ctx.conn;
    let h0 = 3 * face;
    let corners = conn.face_corners(face as usize);
    let p = [
        bary[1] * corners[1][0] + bary[2] * corners[2][0],
        bary[2] * corners[2][1],
    ];
    points.push(FacePoint { face, p, bary });
    for (i, c) in corners.iter().enumerate() {
        let v = conn.faces[face as usize][i];
        lower(ctx, v, dist2(p, *c), Arrival::unknown, out);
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
        if py > ctx.tol * e.len {
            let w = Window::new(
                t,
                T::zero(),
                conn.he[t as usize].len,
                e.len - px,
                -py,
                T::zero(),
            );
            offer(ctx, w, out);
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
            emit_point(ctx, g, b, false, points, out);
        }
    }
}

/// A new window: its rays that reach an end of its edge lower that end's distance; then it
/// waits for the insertion phase (unless its edge is degenerate).
#[inline(always)]
fn offer<T: Real>(ctx: &Context<'_, T>, w: Window<T>, out: &mut PieceOutput<T>) {
    let e = ctx.conn.he[w.he as usize];
    let l = e.len;
    out.stats.windows_created += 1;
    let reach = w.reach_tol(ctx.tol, l);
    if w.b0 <= reach {
        let arrival = || Arrival::at_end(ctx.conn, &w, true);
        lower(ctx, e.start, w.dist_at(T::zero()), arrival, out);
    }
    if w.b1 >= l - reach {
        let arrival = || Arrival::at_end(ctx.conn, &w, false);
        lower(ctx, e.end, w.dist_at(l), arrival, out);
    }
    if e.tiny {
        // A degenerate edge: the rays through it (at most `√ε L` wide) are replaced by the
        // pseudo-sources of its endpoints.
        out.stats.windows_pruned += 1;
        return;
    }
    out.children.push((e.opp, w));
}

/// The insertion-phase filters of a new window: trimmed by the walks from its edge's
/// endpoints (whose distances are fixed during the phase) and dropped beyond the cap; its
/// smallest distance if it is kept.
#[inline]
fn admit<T: Real>(ctx: &Context<'_, T>, w: &mut Window<T>) -> Option<T> {
    let e = ctx.conn.he[w.he as usize];
    let tol = ctx.tol * e.len;
    trim_by_endpoints(w, e.len, ctx.dist.get(e.start), ctx.dist.get(e.end), tol)
        .filter(|min| *min <= ctx.max_distance)
}

/// Working memory of the crossings of one piece.
struct Scratch<T> {
    /// Indices of the sweep's open windows.
    active: Vec<usize>,
    /// Where each window of one edge has its ray to the opposite corner cross the edge, and
    /// the distance it carries there.
    crossings: Vec<(T, T)>,
    /// Sort keys of the pending windows (see [`order_key`]).
    keys: Vec<u128>,
    /// The pending windows in sweep order.
    sorted: Vec<Window<T>>,
}

impl<T> Default for Scratch<T> {
    fn default() -> Self {
        Self {
            active: Vec::new(),
            crossings: Vec::new(),
            keys: Vec::new(),
            sorted: Vec::new(),
        }
    }
}

/// The sweep order of the `i`-th pending window of a vertex as one integer: by half-edge, then
/// by start point, then by arrival (`i`, which is also the order of the ids). Sorting these
/// keys moves 16 bytes per window instead of a window, with integer comparisons.
#[inline(always)]
fn order_key<T: Real>(w: &Window<T>, i: usize) -> u128 {
    // The bits of an f64 in an order-preserving form (`+ 0.0` folds -0 into +0, which
    // compare equal).
    let bits = (to_f64(w.b0) + 0.0).to_bits();
    let ordered = if bits >> 63 == 1 {
        !bits
    } else {
        bits | (1 << 63)
    };
    ((w.he as u128) << 96) | ((ordered as u128) << 32) | i as u128
}

/// Pairwise checks of the windows of one half-edge, sorted by start: each is checked
/// against the earlier survivors it overlaps (`O(k log k)` plus the overlaps). Beaten
/// windows get `he = NONE`; returns how many.
fn sweep<T: Real>(ws: &mut [Window<T>], tol: T, active: &mut Vec<usize>) -> usize {
    let mut pruned = 0;
    let min_w = min_width(tol);
    active.clear();
    for i in 0..ws.len() {
        let (done, rest) = ws.split_at_mut(i);
        let w = &mut rest[0];
        // (The survivors that still reach past the new start; a plain loop, cheaper than
        // `retain` for these short lists.)
        let mut kept = 0;
        for n in 0..active.len() {
            let j = active[n];
            if done[j].he != NONE && done[j].b1 > w.b0 + tol {
                active[kept] = j;
                kept += 1;
            }
        }
        active.truncate(kept);
        for &j in active.iter() {
            let o = &mut done[j];
            if o.he == NONE || !(o.b1 > w.b0 + tol && o.b0 < w.b1 - tol) {
                continue;
            }
            let (new_alive, old_alive) = trim_pair(w, o, true, tol);
            if !old_alive || o.b1 - o.b0 <= min_w {
                o.he = NONE;
                pruned += 1;
            }
            if !new_alive || w.b1 - w.b0 <= min_w {
                w.he = NONE;
                pruned += 1;
                break;
            }
        }
        if w.he != NONE {
            active.push(i);
        }
    }
    pruned
}

/// Crosses the pending windows of a popped vertex `c`: per edge opposite `c`, the pairwise
/// sweep, then `d(c)` and the best ray to `c` through that edge, then every survivor of the
/// edge crosses its face.
fn cross_vertex<T: Real>(ctx: &Context<'_, T>, task: &mut Task<'_, T>, out: &mut PieceOutput<T>) {
    let conn = ctx.conn;
    let c = task.vertex;
    let slot0 = conn.vstart[c as usize];
    out.stats.vertex_pops += 1;
    let mut scratch = std::mem::take(&mut out.scratch);
    scratch.keys.clear();
    scratch.keys.extend(
        task.windows
            .iter()
            .enumerate()
            .map(|(i, w)| order_key(w, i)),
    );
    scratch.keys.sort_unstable();
    scratch.sorted.clear();
    scratch.sorted.extend(
        scratch
            .keys
            .iter()
            .map(|&k| task.windows[k as u32 as usize]),
    );
    let ws = &mut scratch.sorted;
    let crossings = &mut scratch.crossings;
    let mut i = 0;
    while i < ws.len() {
        let h = ws[i].he;
        let mut j = i + 1;
        while j < ws.len() && ws[j].he == h {
            j += 1;
        }
        let e = conn.he[h as usize];
        out.stats.windows_pruned += sweep(&mut ws[i..j], ctx.tol * e.len, &mut scratch.active);
        // The best ray to `c` through this edge, then every survivor crosses the face (the
        // best ray of an edge depends only on the windows of that edge).
        let b = &mut task.barriers[(e.slot - slot0) as usize];
        crossings.clear();
        for w in ws[i..j].iter() {
            if w.he == NONE {
                crossings.push((T::zero(), T::zero()));
                continue;
            }
            let xc = w.crossing(e.cx, e.cy);
            let dc = w.dist_to(e.cx, e.cy);
            crossings.push((xc, dc));
            let reach = w.reach_tol(ctx.tol, e.len);
            if xc >= w.b0 - reach && xc <= w.b1 + reach {
                // (Back from `c` to where the ray enters, in the frame of `c -> start`:
                // the dot and cross products of `start - c` and `(xc, 0) - c`.)
                let arrival = || Arrival {
                    slot: e.slot,
                    dir: [e.cx * (e.cx - xc) + e.cy * e.cy, e.cy * xc],
                };
                lower(ctx, c, dc, arrival, out);
                if dc < b.dist {
                    *b = Barrier {
                        z: at_most(at_least(xc, w.b0), w.b1),
                        dist: dc,
                        owner: w.id,
                    };
                }
            }
        }
        let b = *b;
        for (w, &(xc, dc)) in ws[i..j].iter().zip(crossings.iter()) {
            if w.he == NONE {
                continue;
            }
            let clip = (b.owner != w.id && dc >= b.dist).then_some(b.z);
            propagate(ctx, w, xc, clip, out);
            if ctx.keep {
                out.kept.push(*w);
            }
        }
        i = j;
    }
    out.scratch = scratch;
}

/// Crosses the face of `w.he` and creates the children on the two other edges.
fn propagate<T: Real>(
    ctx: &Context<'_, T>,
    w: &Window<T>,
    xc: T,
    clip: Option<T>,
    out: &mut PieceOutput<T>,
) {
    let conn = ctx.conn;
    out.stats.windows_propagated += 1;
    let h = w.he;
    let e = conn.he[h as usize];
    let face = Face {
        l: e.len,
        cx: e.cx,
        cy: e.cy,
    };
    // Rays entering at u <= xc leave through (c, a), the others through (b, c); the
    // clip (the best ray to c through this edge) bounds both sides.
    let (mut hi, mut lo) = (at_most(xc, w.b1), at_least(xc, w.b0));
    if let Some(z) = clip {
        hi = at_most(z, hi);
        lo = at_least(z, lo);
    }
    // (A side whose interval is empty is skipped before its edge is read.)
    if w.b0 <= hi {
        let exit = Frames::<T>::prev(h);
        cross_side(
            ctx,
            w,
            face,
            Side::Start,
            exit,
            e.dir_prev,
            xc,
            [w.b0, hi],
            [e.start, e.opp],
            out,
        );
    }
    if lo <= w.b1 {
        let exit = Frames::<T>::next(h);
        cross_side(
            ctx,
            w,
            face,
            Side::End,
            exit,
            e.dir_next,
            xc,
            [lo, w.b1],
            [e.opp, e.end],
            out,
        );
    }
}

/// The child of `w` through the edge `exit` of its face on `side`, for the rays entering at
/// `range`; `ends` are the endpoints of the child's edge (in the child's orientation).
#[inline(always)]
fn cross_side<T: Real>(
    ctx: &Context<'_, T>,
    w: &Window<T>,
    face: Face<T>,
    side: Side,
    exit: u32,
    dir: [T; 2],
    xc: T,
    range: [T; 2],
    ends: [u32; 2],
    out: &mut PieceOutput<T>,
) {
    let exit_edge = ctx.conn.he[exit as usize];
    if exit_edge.tiny {
        // Through a degenerate edge: its endpoints' pseudo-sources stand in.
        return;
    }
    let [lo, hi] = range;
    if let Some([b0, b1, sx, sy]) = child(w, face, side, exit_edge.len, dir, xc, lo, hi) {
        let c = Window::new(exit_edge.twin, b0, b1, sx, sy, w.sigma);
        finish_child(ctx, c, ends[0], ends[1], exit_edge.len, out);
    }
}

/// Finishes a child window whose edge runs from `p` to `q` (in the child's orientation).
#[inline(always)]
fn finish_child<T: Real>(
    ctx: &Context<'_, T>,
    w: Window<T>,
    p: u32,
    q: u32,
    l: T,
    out: &mut PieceOutput<T>,
) {
    let tol = ctx.tol * l;
    if w.he == NONE || w.b1 - w.b0 <= min_width(tol) {
        // Boundary edge or degenerate width: only the covered endpoints learn a distance.
        let reach = w.reach_tol(ctx.tol, l);
        if w.b0 <= reach {
            let arrival = || Arrival::at_end(ctx.conn, &w, true);
            lower(ctx, p, w.dist_at(T::zero()), arrival, out);
        }
        if w.b1 >= l - reach {
            let arrival = || Arrival::at_end(ctx.conn, &w, false);
            lower(ctx, q, w.dist_at(l), arrival, out);
        }
        if w.he != NONE {
            out.stats.windows_pruned += 1;
        }
        return;
    }
    offer(ctx, w, out);
}

#[cfg(test)]
mod tests {
    use dg_core::{Real, Vector3, epsilon, lit, to_f64};
    use dg_mesh::generators::{Jitter, planar_grid, torus_with};
    use dg_mesh::{IntrinsicGeometry, TriMesh};

    use super::*;

    /// Distances and windows created from `sources`, with the frames as given.
    fn run<T: Real>(frames: &Frames<T>, sources: &[u32]) -> (Vec<T>, usize) {
        let options = GeodesicOptions::default();
        let out = Run::new(frames, &options).execute(sources, &[]);
        (out.dist, out.stats.windows_created)
    }

    /// A height field over a square: saddles inside, and boundary vertices whose angle sum
    /// exceeds π.
    fn bumpy_square<T: Real>() -> TriMesh<T> {
        let flat = planar_grid::<T>(14, 14, T::one(), T::one()).expect("grid");
        let p = flat
            .positions()
            .iter()
            .map(|q| {
                let (x, y) = (to_f64(q.x), to_f64(q.y));
                let z =
                    0.08 * (9.0 * x).sin() * (7.0 * y + 1.0).cos() + 0.03 * (23.0 * x * y).sin();
                Vector3::new(q.x, q.y, lit::<T>(z))
            })
            .collect();
        TriMesh::try_new(p, flat.faces().to_vec()).expect("height field")
    }

    /// Emitting pseudo-sources only into their wedge gives the distances of emitting into
    /// every face (both are exact), with fewer windows.
    fn wedges_are_exact<T: Real>() {
        let torus = torus_with::<T>(lit(1.0), lit(0.45), 30, 14, &Jitter::new(0.3, 7)).unwrap();
        for mesh in [torus, bumpy_square::<T>()] {
            let geometry = IntrinsicGeometry::new(&mesh);
            let wedged = Frames::new(mesh.faces(), mesh.topology(), &geometry);
            let kinds = |k: Star| wedged.star.iter().filter(|s| **s == k).count();
            assert!(kinds(Star::Cycle) > 20, "{} saddles", kinds(Star::Cycle));
            let mut full = wedged.clone();
            full.star.iter_mut().for_each(|s| *s = Star::Unordered);
            let (lo, hi) = mesh.bounding_box();
            let scale = to_f64((hi - lo).norm());
            for source in [0, mesh.n_vertices() as u32 / 2 + 3] {
                let (a, na) = run(&wedged, &[source]);
                let (b, nb) = run(&full, &[source]);
                for (v, (x, y)) in a.iter().zip(&b).enumerate() {
                    let err = to_f64(*x - *y).abs();
                    assert!(
                        err <= to_f64(epsilon::<T>()) * 1024.0 * scale,
                        "vertex {v}: {} against {}",
                        to_f64(*x),
                        to_f64(*y)
                    );
                }
                assert!(na < nb, "windows: {na} with wedges, {nb} without");
            }
        }
        // (The height field has reflex boundary vertices, so the boundary case is taken.)
        let square = bumpy_square::<T>();
        let geometry = IntrinsicGeometry::new(&square);
        let frames = Frames::new(square.faces(), square.topology(), &geometry);
        assert!(frames.star.contains(&Star::Chain));
    }

    #[test]
    fn wedges_are_exact_f64() {
        wedges_are_exact::<f64>();
    }

    #[test]
    fn wedges_are_exact_f32() {
        wedges_are_exact::<f32>();
    }
}
