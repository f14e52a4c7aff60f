//! Poisson disk sampling (PS) by dart throwing, seeded and deterministic (feature `rand`).

use dg_core::{Real, lit, to_f64};
use dg_mesh::{FaceId, SurfacePoint, TriMesh};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::BlendError;

/// How many Poisson disk samples to draw.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PoissonTarget {
    /// About this many points: the radius starts at `sqrt(A / (2 n))` (A the mesh area) and
    /// shrinks by 10% whenever the dart throwing saturates, until `n` points are accepted.
    Count(usize),
    /// Every pair of points at least this far apart (3D distance); darts are thrown until
    /// `max_failures` consecutive rejections.
    Radius(f64),
}

/// Options of [`poisson_disk_samples`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoissonOptions {
    /// Count or radius.
    pub target: PoissonTarget,
    /// Seed of the deterministic random generator (ChaCha8).
    pub seed: u64,
    /// Consecutive rejected darts after which the sampling is considered saturated.
    pub max_failures: usize,
}

impl Default for PoissonOptions {
    fn default() -> Self {
        Self {
            target: PoissonTarget::Count(1000),
            seed: 0,
            max_failures: 1000,
        }
    }
}

/// Poisson disk samples and the radius they respect.
#[derive(Debug, Clone, PartialEq)]
pub struct PoissonSamples<T: Real> {
    /// The accepted points, sorted by face (acceptance order within a face), which is the
    /// cache-friendly order for evaluation.
    pub points: Vec<SurfacePoint<T>>,
    /// Every pair of points is at least this far apart (3D Euclidean distance on the mesh).
    pub radius: f64,
}

/// Poisson disk sampling (PS) by dart throwing: faces chosen with probability proportional to
/// area, uniform points inside them, rejection of any dart closer than the radius to an accepted
/// point (3D distance; spatial hash with cells of the radius grouped in bricks of 2 × 2 × 2
/// cells: an open-addressing table of bricks with per-cell point lists, at most 8 look-ups per
/// dart, O(1) expected, so the cost is linear in the number of darts; see `docs/PERFORMANCE.md`
/// for what memory traffic still costs beyond the cache).
/// Deterministic for a given seed.
///
/// # Errors
/// [`BlendError::InvalidParameter`] for a count of 0, a non-positive or non-finite radius,
/// `max_failures = 0`, or a mesh of zero area.
///
/// # Example
/// ```
/// use mesh_blend::{poisson_disk_samples, PoissonOptions, PoissonTarget};
/// let mesh = dg_mesh::generators::icosphere::<f64>(2, 1.0)?;
/// let opts = PoissonOptions { target: PoissonTarget::Count(200), seed: 7, ..Default::default() };
/// let s = poisson_disk_samples(&mesh, &opts)?;
/// assert_eq!(s.points.len(), 200);
/// assert_eq!(s, poisson_disk_samples(&mesh, &opts)?); // deterministic
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn poisson_disk_samples<T: Real>(
    mesh: &TriMesh<T>,
    options: &PoissonOptions,
) -> Result<PoissonSamples<T>, BlendError> {
    if options.max_failures == 0 {
        return Err(BlendError::InvalidParameter {
            name: "max_failures",
            value: 0.0,
            expected: "at least 1",
        });
    }
    // Cumulative face areas (f64 for the sampling decisions).
    let mut cumulative = Vec::with_capacity(mesh.n_faces());
    let mut total = 0.0;
    for f in 0..mesh.n_faces() {
        let a = to_f64(mesh.face_area(FaceId(f as u32)));
        total += if a.is_finite() { a } else { 0.0 };
        cumulative.push(total);
    }
    if !(total > 0.0 && total.is_finite()) {
        return Err(BlendError::InvalidParameter {
            name: "mesh area",
            value: total,
            expected: "a positive finite area",
        });
    }
    let (mut radius, count) = match options.target {
        PoissonTarget::Count(n) if n > 0 => ((total / (2.0 * n as f64)).sqrt(), Some(n)),
        PoissonTarget::Count(n) => {
            return Err(BlendError::InvalidParameter {
                name: "count",
                value: n as f64,
                expected: "at least 1",
            });
        }
        PoissonTarget::Radius(r) if r > 0.0 && r.is_finite() => (r, None),
        PoissonTarget::Radius(r) => {
            return Err(BlendError::InvalidParameter {
                name: "radius",
                value: r,
                expected: "a finite number > 0",
            });
        }
    };
    let mut rng = ChaCha8Rng::seed_from_u64(options.seed);
    let mut points: Vec<SurfacePoint<T>> = Vec::new();
    let origin = {
        let (lo, _) = mesh.bounding_box();
        [to_f64(lo.x), to_f64(lo.y), to_f64(lo.z)]
    };
    let mut grid = BrickGrid::new(count.unwrap_or(1024));
    'outer: loop {
        let cell = |p: &[f64; 3]| [0, 1, 2].map(|k| ((p[k] - origin[k]) / radius).floor() as i64);
        grid.rebuild(cell);
        let r2 = radius * radius;
        let mut failures = 0;
        while failures < options.max_failures {
            if count.is_some_and(|n| points.len() >= n) {
                break 'outer;
            }
            let u: f64 = rng.r#gen::<f64>() * total;
            let f = cumulative
                .partition_point(|&c| c <= u)
                .min(mesh.n_faces() - 1);
            let (mut a, mut b): (f64, f64) = (rng.r#gen(), rng.r#gen());
            if a + b > 1.0 {
                (a, b) = (1.0 - a, 1.0 - b);
            }
            let face = FaceId(f as u32);
            let bary = [lit::<T>(1.0 - a - b), lit::<T>(a), lit::<T>(b)];
            let x = SurfacePoint { face, bary }.position(mesh);
            let q = [to_f64(x.x), to_f64(x.y), to_f64(x.z)];
            let c = cell(&q);
            let ok = !grid.any_within(c, &q, r2);
            if ok {
                failures = 0;
                grid.insert(c, q);
                points.push(SurfacePoint { face, bary });
            } else {
                failures += 1;
            }
        }
        if count.is_none() {
            break;
        }
        radius *= 0.9;
    }
    points.sort_by_key(|p| p.face);
    Ok(PoissonSamples { points, radius })
}

/// End of a cell's list of points.
const NO_POINT: u32 = u32::MAX;

/// An accepted point and the next point of its cell's list (one cache line holds both).
#[derive(Clone, Copy)]
#[repr(align(32))]
struct GridPoint {
    position: [f64; 3],
    next: u32,
}

/// The heads of the point lists of the 2 × 2 × 2 cells of one brick, cell `(x, y, z) & 1` at
/// index `x + 2y + 4z` (32 bytes, aligned: one cache line).
#[derive(Clone, Copy)]
#[repr(align(32))]
struct Brick([u32; 8]);

/// The spatial hash of the dart throwing. Cells have the side of the radius, so the points
/// closer than the radius to a dart lie in the 3 × 3 × 3 cells around the dart's cell; cells are
/// grouped in bricks of 2 × 2 × 2, and an open-addressing table maps a brick key to the heads
/// of its cells' point lists. The 27 cells around a dart lie in exactly 8 bricks (two per
/// axis), and the dart's own brick holds 8 of them, its own cell included: a dart costs at
/// most 8 table look-ups, and a rejected one usually only the first (its own cell is searched
/// first). A key packs the brick coordinates modulo 2²¹; bricks that share a key only add
/// candidates, every candidate's distance is still checked, so the packing never changes a
/// result. Look-ups and insertions are O(1) expected, so sampling is linear in the number of
/// darts; the result does not depend on the order of the search.
struct BrickGrid {
    keys: Vec<u64>,
    bricks: Vec<Brick>,
    points: Vec<GridPoint>,
    used: usize,
}

impl BrickGrid {
    const EMPTY: u64 = u64::MAX;

    fn new(expected: usize) -> Self {
        let slots = expected.max(16).next_power_of_two();
        BrickGrid {
            keys: vec![Self::EMPTY; slots],
            bricks: vec![Brick([NO_POINT; 8]); slots],
            points: Vec::with_capacity(expected),
            used: 0,
        }
    }

    /// The key of the brick of cell `c` and the index of the cell in it.
    fn brick_of(c: [i64; 3]) -> (u64, usize) {
        let b = c.map(|x| x >> 1);
        let index = (c[0] & 1) | ((c[1] & 1) << 1) | ((c[2] & 1) << 2);
        (Self::key(b), index as usize)
    }

    fn key(b: [i64; 3]) -> u64 {
        const MASK: i64 = (1 << 21) - 1;
        ((b[0] & MASK) as u64) | (((b[1] & MASK) as u64) << 21) | (((b[2] & MASK) as u64) << 42)
    }

    fn slot(&self, key: u64) -> usize {
        // splitmix64 finaliser: every key bit reaches every slot bit.
        let mut h = key;
        h = (h ^ (h >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        h = (h ^ (h >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        h ^= h >> 31;
        h as usize & (self.keys.len() - 1)
    }

    /// The brick with this key, if it holds points.
    fn find(&self, key: u64) -> Option<&Brick> {
        let mask = self.keys.len() - 1;
        let mut s = self.slot(key);
        loop {
            match self.keys[s] {
                k if k == key => return Some(&self.bricks[s]),
                Self::EMPTY => return None,
                _ => s = (s + 1) & mask,
            }
        }
    }

    /// Whether a point of cell list `head` lies closer than `sqrt(r2)` to `q`.
    fn list_within(&self, mut i: u32, q: &[f64; 3], r2: f64) -> bool {
        while i != NO_POINT {
            let p = &self.points[i as usize];
            let d2 = (0..3).map(|k| (p.position[k] - q[k]).powi(2)).sum::<f64>();
            if d2 < r2 {
                return true;
            }
            i = p.next;
        }
        false
    }

    /// Whether a point closer than `sqrt(r2)` to `q` (in cell `c`) lies in the 3 × 3 × 3 cells
    /// around `c`: the dart's own cell first, then the rest of its brick, then the other bricks.
    fn any_within(&self, c: [i64; 3], q: &[f64; 3], r2: f64) -> bool {
        let own = c.map(|x| x >> 1);
        // Per axis, the cells c - 1 ..= c + 1 lie in bricks `own - 1, own` (c even) or `own,
        // own + 1` (c odd); `lo` is the first of the two.
        let lo: [i64; 3] = std::array::from_fn(|k| own[k] - 1 + (c[k] & 1));
        let (own_key, own_index) = Self::brick_of(c);
        if let Some(brick) = self.find(own_key) {
            if self.list_within(brick.0[own_index], q, r2) {
                return true;
            }
            if self.brick_within(brick, own, c, Some(own_index), q, r2) {
                return true;
            }
        }
        for dz in 0..2 {
            for dy in 0..2 {
                for dx in 0..2 {
                    let b = [lo[0] + dx, lo[1] + dy, lo[2] + dz];
                    if b == own {
                        continue;
                    }
                    if let Some(brick) = self.find(Self::key(b))
                        && self.brick_within(brick, b, c, None, q, r2)
                    {
                        return true;
                    }
                }
            }
        }
        false
    }

    /// Whether a point closer than `sqrt(r2)` to `q` lies in the cells of brick `b` that are
    /// within one cell of `c` (except cell `skip` of the brick, already searched).
    fn brick_within(
        &self,
        brick: &Brick,
        b: [i64; 3],
        c: [i64; 3],
        skip: Option<usize>,
        q: &[f64; 3],
        r2: f64,
    ) -> bool {
        for index in 0..8 {
            if Some(index) == skip || brick.0[index] == NO_POINT {
                continue;
            }
            let near = (0..3).all(|k| {
                let cell = 2 * b[k] + ((index as i64 >> k) & 1);
                (cell - c[k]).abs() <= 1
            });
            if near && self.list_within(brick.0[index], q, r2) {
                return true;
            }
        }
        false
    }

    /// Adds a point at `q` to cell `c`.
    fn insert(&mut self, c: [i64; 3], q: [f64; 3]) {
        let i = self.points.len() as u32;
        let (key, index) = Self::brick_of(c);
        let s = self.slot_for_insert(key);
        let head = &mut self.bricks[s].0[index];
        self.points.push(GridPoint {
            position: q,
            next: *head,
        });
        *head = i;
    }

    /// The slot of brick `key`, claimed if it is new (the table grows first when needed).
    fn slot_for_insert(&mut self, key: u64) -> usize {
        if 2 * (self.used + 1) > self.keys.len() {
            self.grow();
        }
        let mask = self.keys.len() - 1;
        let mut s = self.slot(key);
        loop {
            if self.keys[s] == key {
                return s;
            }
            if self.keys[s] == Self::EMPTY {
                self.keys[s] = key;
                self.used += 1;
                return s;
            }
            s = (s + 1) & mask;
        }
    }

    /// Re-inserts every point with new cells (after the radius changed).
    fn rebuild(&mut self, cell: impl Fn(&[f64; 3]) -> [i64; 3]) {
        let old = std::mem::take(&mut self.points);
        self.keys.fill(Self::EMPTY);
        self.bricks.fill(Brick([NO_POINT; 8]));
        self.used = 0;
        self.points = Vec::with_capacity(old.capacity());
        for p in old {
            self.insert(cell(&p.position), p.position);
        }
    }

    fn grow(&mut self) {
        let keys = std::mem::take(&mut self.keys);
        let bricks = std::mem::take(&mut self.bricks);
        self.keys = vec![Self::EMPTY; 2 * keys.len()];
        self.bricks = vec![Brick([NO_POINT; 8]); 2 * bricks.len()];
        let mask = self.keys.len() - 1;
        for (k, b) in keys.into_iter().zip(bricks) {
            if k != Self::EMPTY {
                let mut s = self.slot(k);
                while self.keys[s] != Self::EMPTY {
                    s = (s + 1) & mask;
                }
                self.keys[s] = k;
                self.bricks[s] = b;
            }
        }
    }
}
