//! Welding coincident vertices: exact (bit-equal coordinates) or within a relative tolerance.
//!
//! The exact weld gives every vertex the smallest index with the same coordinates (`-0.0` and
//! `+0.0` are equal). [`Parallelism::Sequential`] does it in one hash map, in input order;
//! [`Parallelism::Rayon`] splits the points by a hash of their coordinates into [`SHARDS`]
//! shards (every copy of a point falls into the same shard), welds the shards in parallel,
//! each in input order, and reads the representatives back in input order. Both give the
//! smallest index of each class, so the result is the same bit for bit, for any number of
//! threads. The welding within a tolerance is greedy in input order and stays sequential.

use std::collections::HashMap;

use dg_core::Parallelism;
use rayon::prelude::*;

use super::options::Weld;

/// For every input vertex, the input vertex it is welded to (its class representative, the
/// smallest index of the class; itself when not welded).
pub(crate) fn weld(points: &[[f64; 3]], weld: Weld, parallelism: Parallelism) -> Vec<u32> {
    let exact_weld = |points| match parallelism {
        Parallelism::Sequential => exact(points),
        Parallelism::Rayon => exact_sharded(points),
    };
    match weld {
        Weld::None => (0..points.len() as u32).collect(),
        Weld::Exact => exact_weld(points),
        Weld::Relative(rel) => {
            let (lo, hi) = bounds(points);
            // The diagonal, computed on halved extents so it cannot overflow.
            let half = [0, 1, 2].map(|k| 0.5 * hi[k] - 0.5 * lo[k]);
            let diag = 2.0 * (half[0].hypot(half[1])).hypot(half[2]);
            let tol = rel * diag;
            if tol > 0.0 && tol.is_finite() {
                within(points, lo, tol)
            } else {
                exact_weld(points)
            }
        }
    }
}

fn bounds(points: &[[f64; 3]]) -> ([f64; 3], [f64; 3]) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in points {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (lo, hi)
}

/// The bits of a point's coordinates, `-0.0` read as `+0.0`: equal keys, coincident points.
fn key(p: &[f64; 3]) -> [u64; 3] {
    p.map(|c| (c + 0.0).to_bits())
}

fn exact(points: &[[f64; 3]]) -> Vec<u32> {
    let mut seen: HashMap<[u64; 3], u32> = HashMap::with_capacity(points.len());
    points
        .iter()
        .enumerate()
        .map(|(i, p)| *seen.entry(key(p)).or_insert(i as u32))
        .collect()
}

/// Shards of the parallel exact weld (a power of two).
const SHARDS: usize = 64;
/// Points per task when the points are split into shards and read back.
const CHUNK: usize = 8192;

/// The shard of a key: the top bits of a mix of its three words (any function of the key
/// alone would do; this one spreads the keys of real meshes evenly).
fn shard(k: &[u64; 3]) -> usize {
    let mut h = k[0] ^ k[1].rotate_left(21) ^ k[2].rotate_left(42);
    h = (h ^ (h >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    h = (h ^ (h >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    (h >> (64 - SHARDS.trailing_zeros())) as usize
}

/// A point's key and index.
type Keyed = ([u64; 3], u32);

/// The exact weld on the rayon pool, equal to [`exact`].
fn exact_sharded(points: &[[f64; 3]]) -> Vec<u32> {
    // 1. Each chunk of points lists its points (key and index) by shard, in input order. The
    // keys are copied so that step 2 reads its lists in order instead of gathering positions.
    let lists: Vec<Vec<Vec<Keyed>>> = points
        .par_chunks(CHUNK)
        .enumerate()
        .map(|(c, chunk)| {
            let mut by_shard = vec![Vec::new(); SHARDS];
            for (j, p) in chunk.iter().enumerate() {
                let k = key(p);
                by_shard[shard(&k)].push((k, (c * CHUNK + j) as u32));
            }
            by_shard
        })
        .collect();
    // 2. Each shard is welded alone, its points in input order (chunk by chunk): the first
    // index seen with a key is the smallest of its class. `reps[s]` holds the representatives
    // in the order the points of shard `s` were listed.
    let reps: Vec<Vec<u32>> = (0..SHARDS)
        .into_par_iter()
        .map(|s| {
            let n: usize = lists.iter().map(|l| l[s].len()).sum();
            let mut seen: HashMap<[u64; 3], u32> = HashMap::with_capacity(n);
            let mut reps = Vec::with_capacity(n);
            for list in &lists {
                for &(k, i) in &list[s] {
                    reps.push(*seen.entry(k).or_insert(i));
                }
            }
            reps
        })
        .collect();
    // 3. Read back in input order: chunk `c` starts in shard `s` after the points of `s` in
    // the earlier chunks.
    let mut starts = Vec::with_capacity(lists.len());
    let mut next = [0usize; SHARDS];
    for list in &lists {
        starts.push(next);
        for (s, l) in list.iter().enumerate() {
            next[s] += l.len();
        }
    }
    drop(lists);
    let mut class = vec![0u32; points.len()];
    class
        .par_chunks_mut(CHUNK)
        .zip(points.par_chunks(CHUNK))
        .zip(starts)
        .for_each(|((out, chunk), mut cursor)| {
            for (o, p) in out.iter_mut().zip(chunk) {
                let s = shard(&key(p));
                *o = reps[s][cursor[s]];
                cursor[s] += 1;
            }
        });
    class
}

fn within(points: &[[f64; 3]], lo: [f64; 3], tol: f64) -> Vec<u32> {
    let cell = |p: &[f64; 3]| [0, 1, 2].map(|k| ((p[k] - lo[k]) / tol).floor() as i64);
    let mut grid: HashMap<[i64; 3], Vec<u32>> = HashMap::new();
    let mut rep = Vec::with_capacity(points.len());
    for (i, p) in points.iter().enumerate() {
        let c = cell(p);
        let mut found: Option<u32> = None;
        for dx in -1..=1i64 {
            for dy in -1..=1i64 {
                for dz in -1..=1i64 {
                    let key = [
                        c[0].saturating_add(dx),
                        c[1].saturating_add(dy),
                        c[2].saturating_add(dz),
                    ];
                    if let Some(list) = grid.get(&key) {
                        for &j in list {
                            let q = &points[j as usize];
                            // Distance on scaled differences (no overflow or underflow).
                            let d = [0, 1, 2].map(|k| (p[k] - q[k]) / tol);
                            if d[0] * d[0] + d[1] * d[1] + d[2] * d[2] <= 1.0
                                && found.is_none_or(|f| j < f)
                            {
                                found = Some(j);
                            }
                        }
                    }
                }
            }
        }
        match found {
            Some(j) => rep.push(j),
            None => {
                grid.entry(c).or_default().push(i as u32);
                rep.push(i as u32);
            }
        }
    }
    rep
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_welding_merges_signed_zeros_only() {
        let p = [[0.0, 0.0, 0.0], [-0.0, 0.0, 0.0], [1e-300, 0.0, 0.0]];
        assert_eq!(
            weld(&p, Weld::Exact, Parallelism::Sequential),
            vec![0, 0, 2]
        );
        assert_eq!(weld(&p, Weld::None, Parallelism::Sequential), vec![0, 1, 2]);
    }

    #[test]
    fn relative_welding_is_scale_invariant_and_does_not_chain() {
        for s in [1e-100, 1.0, 1e100] {
            let p: Vec<[f64; 3]> = [
                [0.0, 0.0, 0.0],
                [0.6e-3, 0.0, 0.0],
                [1.2e-3, 0.0, 0.0],
                [1.0, 1.0, 1.0],
            ]
            .iter()
            .map(|q| q.map(|c| c * s))
            .collect();
            // Tolerance 1e-3 of the diagonal √3: 1.73e-3 — vertex 2 is within reach of 0.
            assert_eq!(
                weld(&p, Weld::Relative(1e-3), Parallelism::Rayon),
                vec![0, 0, 0, 3]
            );
            // 4e-4 · √3 = 6.9e-4: 1 joins 0, 2 is 1.2e-3 from 0 and starts its own class.
            assert_eq!(
                weld(&p, Weld::Relative(4e-4), Parallelism::Rayon),
                vec![0, 0, 2, 3]
            );
        }
    }

    #[test]
    fn sharded_exact_welding_is_the_sequential_one() {
        // Several chunks; a point repeated in every chunk (with signed zeros), classes of
        // about a dozen copies spread over the whole input, and single points.
        let n = 5 * CHUNK + 123;
        let p: Vec<[f64; 3]> = (0..n)
            .map(|i| match i % 7 {
                0 => [0.0, -0.0, 1.0],
                1 | 2 => [((i * 37) % 1009) as f64, 0.5, -0.0],
                _ => [i as f64 * 0.25, -(i as f64), 0.0],
            })
            .collect();
        let sequential = weld(&p, Weld::Exact, Parallelism::Sequential);
        assert_eq!(weld(&p, Weld::Exact, Parallelism::Rayon), sequential);
        // The representative is the smallest index with the same coordinates, also across
        // chunks.
        assert!((CHUNK..n).any(|i| (sequential[i] as usize) < CHUNK));
        assert_eq!(sequential[7 * ((n - 1) / 7)], 0);
        for (i, &c) in sequential.iter().enumerate() {
            assert!(c as usize <= i);
            assert_eq!(key(&p[c as usize]), key(&p[i]), "vertex {i}");
            assert_eq!(sequential[c as usize], c);
        }
        // The empty input and a single point.
        assert!(weld(&[], Weld::Exact, Parallelism::Rayon).is_empty());
        assert_eq!(weld(&[[1.0; 3]], Weld::Exact, Parallelism::Rayon), vec![0]);
    }
}
