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
/// point (3D distance, spatial hash with cells of the radius: an open-addressing table with
/// per-cell point lists, O(1) per dart, so the cost is linear in the number of darts).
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
    let mut positions: Vec<[f64; 3]> = Vec::new();
    let origin = {
        let (lo, _) = mesh.bounding_box();
        [to_f64(lo.x), to_f64(lo.y), to_f64(lo.z)]
    };
    let mut grid = CellGrid::new(count.unwrap_or(1024));
    'outer: loop {
        let cell = |p: &[f64; 3]| [0, 1, 2].map(|k| ((p[k] - origin[k]) / radius).floor() as i64);
        grid.clear();
        for (i, p) in positions.iter().enumerate() {
            grid.insert(CellGrid::key(cell(p)), i as u32);
        }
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
            let mut ok = true;
            'search: for dx in -1..=1 {
                for dy in -1..=1 {
                    for dz in -1..=1 {
                        let key = CellGrid::key([c[0] + dx, c[1] + dy, c[2] + dz]);
                        let mut i = grid.head(key);
                        while i != NO_POINT {
                            let p = &positions[i as usize];
                            let d2 = (0..3).map(|k| (p[k] - q[k]).powi(2)).sum::<f64>();
                            if d2 < r2 {
                                ok = false;
                                break 'search;
                            }
                            i = grid.next[i as usize];
                        }
                    }
                }
            }
            if ok {
                failures = 0;
                grid.insert(CellGrid::key(c), positions.len() as u32);
                positions.push(q);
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

/// The spatial hash of the dart throwing: an open-addressing table from cell keys to the head
/// of a per-cell linked list of points (`next`), no allocation per cell. A key packs the cell
/// coordinates modulo 2²¹; cells that share a key only add candidates, every candidate's
/// distance is still checked, so the packing never changes a result. Inserting and looking up a
/// cell are O(1) expected, so sampling is linear in the number of darts.
struct CellGrid {
    keys: Vec<u64>,
    heads: Vec<u32>,
    next: Vec<u32>,
    used: usize,
}

impl CellGrid {
    const EMPTY: u64 = u64::MAX;

    fn new(expected: usize) -> Self {
        let slots = (2 * expected.max(16)).next_power_of_two();
        CellGrid {
            keys: vec![Self::EMPTY; slots],
            heads: vec![NO_POINT; slots],
            next: Vec::with_capacity(expected),
            used: 0,
        }
    }

    fn key(c: [i64; 3]) -> u64 {
        const MASK: i64 = (1 << 21) - 1;
        ((c[0] & MASK) as u64) | (((c[1] & MASK) as u64) << 21) | (((c[2] & MASK) as u64) << 42)
    }

    fn slot(&self, key: u64) -> usize {
        // splitmix64 finaliser: every key bit reaches every slot bit.
        let mut h = key;
        h = (h ^ (h >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        h = (h ^ (h >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        h ^= h >> 31;
        h as usize & (self.keys.len() - 1)
    }

    fn clear(&mut self) {
        self.keys.fill(Self::EMPTY);
        self.heads.fill(NO_POINT);
        self.next.clear();
        self.used = 0;
    }

    fn head(&self, key: u64) -> u32 {
        let mask = self.keys.len() - 1;
        let mut s = self.slot(key);
        loop {
            match self.keys[s] {
                k if k == key => return self.heads[s],
                Self::EMPTY => return NO_POINT,
                _ => s = (s + 1) & mask,
            }
        }
    }

    /// Adds point `i` (the next point: `i == next.len()`) to its cell.
    fn insert(&mut self, key: u64, i: u32) {
        if 2 * (self.used + 1) > self.keys.len() {
            self.grow();
        }
        let mask = self.keys.len() - 1;
        let mut s = self.slot(key);
        loop {
            if self.keys[s] == key {
                break;
            }
            if self.keys[s] == Self::EMPTY {
                self.keys[s] = key;
                self.used += 1;
                break;
            }
            s = (s + 1) & mask;
        }
        debug_assert_eq!(i as usize, self.next.len());
        self.next.push(self.heads[s]);
        self.heads[s] = i;
    }

    fn grow(&mut self) {
        let keys = std::mem::take(&mut self.keys);
        let heads = std::mem::take(&mut self.heads);
        self.keys = vec![Self::EMPTY; 2 * keys.len()];
        self.heads = vec![NO_POINT; 2 * heads.len()];
        let mask = self.keys.len() - 1;
        for (k, h) in keys.into_iter().zip(heads) {
            if k != Self::EMPTY {
                let mut s = self.slot(k);
                while self.keys[s] != Self::EMPTY {
                    s = (s + 1) & mask;
                }
                self.keys[s] = k;
                self.heads[s] = h;
            }
        }
    }
}
