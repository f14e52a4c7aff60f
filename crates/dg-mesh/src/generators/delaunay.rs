//! Irregular planar meshes: Delaunay triangulation of seeded random points.
//!
//! Incremental insertion with Lawson flips: each point is located by a walk from the last
//! triangle, its triangle (or, for a point on an edge, the two triangles of that edge) is
//! split, and edges opposite the new point are flipped while the opposite vertex lies
//! strictly inside the circumcircle. A large super-triangle encloses the domain and is
//! removed at the end.

use super::{build, count_in, positive};
use crate::{MeshError, TriMesh};
use dg_core::Real;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const NONE: u32 = u32::MAX;

fn orient(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// Positive when `d` lies strictly inside the circumcircle of the CCW triangle `a, b, c`.
fn incircle(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> f64 {
    let (adx, ady) = (a[0] - d[0], a[1] - d[1]);
    let (bdx, bdy) = (b[0] - d[0], b[1] - d[1]);
    let (cdx, cdy) = (c[0] - d[0], c[1] - d[1]);
    let (ad, bd, cd) = (
        adx * adx + ady * ady,
        bdx * bdx + bdy * bdy,
        cdx * cdx + cdy * cdy,
    );
    adx * (bdy * cd - bd * cdy) - ady * (bdx * cd - bd * cdx) + ad * (bdx * cdy - bdy * cdx)
}

struct Triangulation {
    pts: Vec<[f64; 2]>,
    tris: Vec<[u32; 3]>,
    /// `nbr[t][k]`: triangle across the edge `(tris[t][k], tris[t][k+1])`.
    nbr: Vec<[u32; 3]>,
}

impl Triangulation {
    fn edge(&self, t: u32, a: u32, b: u32) -> Option<usize> {
        let tr = self.tris[t as usize];
        (0..3).find(|&k| tr[k] == a && tr[(k + 1) % 3] == b)
    }

    /// Points the neighbour across `(b, a)` (seen from `n`) at `to`.
    fn relink(&mut self, n: u32, b: u32, a: u32, to: u32) {
        if n != NONE
            && let Some(k) = self.edge(n, b, a)
        {
            self.nbr[n as usize][k] = to;
        }
    }

    fn across(&self, t: u32, a: u32, b: u32) -> u32 {
        self.edge(t, a, b).map_or(NONE, |k| self.nbr[t as usize][k])
    }

    fn locate(&self, p: [f64; 2], start: u32) -> u32 {
        let mut t = start;
        for _ in 0..(4 * self.tris.len() + 16) {
            let tr = self.tris[t as usize];
            let mut moved = false;
            for k in 0..3 {
                let (a, b) = (self.pts[tr[k] as usize], self.pts[tr[(k + 1) % 3] as usize]);
                if orient(a, b, p) < 0.0 {
                    let n = self.nbr[t as usize][k];
                    if n != NONE {
                        t = n;
                        moved = true;
                        break;
                    }
                }
            }
            if !moved {
                return t;
            }
        }
        // The walk cycled (only possible with round-off trouble): fall back to a scan.
        (0..self.tris.len() as u32)
            .find(|&t| {
                let tr = self.tris[t as usize];
                (0..3).all(|k| {
                    orient(
                        self.pts[tr[k] as usize],
                        self.pts[tr[(k + 1) % 3] as usize],
                        p,
                    ) >= 0.0
                })
            })
            .unwrap_or(start)
    }

    fn insert(&mut self, p_id: u32, start: u32) -> u32 {
        let p = self.pts[p_id as usize];
        let t = self.locate(p, start);
        let tr = self.tris[t as usize];
        let o: [f64; 3] = std::array::from_fn(|k| {
            orient(
                self.pts[tr[k] as usize],
                self.pts[tr[(k + 1) % 3] as usize],
                p,
            )
        });
        let zeros = o.iter().filter(|&&x| x == 0.0).count();
        if zeros >= 2 {
            return t; // coincides with a vertex: skip
        }
        let mut stack: Vec<(u32, u32, u32)> = Vec::new();
        if let Some(k) = (zeros == 1)
            .then(|| o.iter().position(|&x| x == 0.0))
            .flatten()
            && self.nbr[t as usize][k] != NONE
        {
            // p on edge (a, b) of t = (a, b, c); u = (b, a, d).
            let (a, b, c) = (tr[k], tr[(k + 1) % 3], tr[(k + 2) % 3]);
            let u = self.nbr[t as usize][k];
            let ur = self.tris[u as usize];
            let ku = self.edge(u, b, a).unwrap_or(0);
            let d = ur[(ku + 2) % 3];
            let (n_bc, n_ca) = (self.across(t, b, c), self.across(t, c, a));
            let (n_ad, n_db) = (self.across(u, a, d), self.across(u, d, b));
            let t2 = self.tris.len() as u32;
            let u2 = t2 + 1;
            // t = (a, p, c), t2 = (p, b, c), u = (b, p, d), u2 = (p, a, d)
            self.tris[t as usize] = [a, p_id, c];
            self.nbr[t as usize] = [u2, t2, n_ca];
            self.tris.push([p_id, b, c]);
            self.nbr.push([u, n_bc, t]);
            self.tris[u as usize] = [b, p_id, d];
            self.nbr[u as usize] = [t2, u2, n_db];
            self.tris.push([p_id, a, d]);
            self.nbr.push([t, n_ad, u]);
            self.relink(n_bc, c, b, t2);
            self.relink(n_ad, d, a, u2);
            stack.extend_from_slice(&[(t, c, a), (t2, b, c), (u, d, b), (u2, a, d)]);
        } else {
            let [a, b, c] = tr;
            let (n_ab, n_bc, n_ca) = (
                self.nbr[t as usize][0],
                self.nbr[t as usize][1],
                self.nbr[t as usize][2],
            );
            let t1 = self.tris.len() as u32;
            let t2 = t1 + 1;
            self.tris[t as usize] = [a, b, p_id];
            self.nbr[t as usize] = [n_ab, t1, t2];
            self.tris.push([b, c, p_id]);
            self.nbr.push([n_bc, t2, t]);
            self.tris.push([c, a, p_id]);
            self.nbr.push([n_ca, t, t1]);
            self.relink(n_bc, c, b, t1);
            self.relink(n_ca, a, c, t2);
            stack.extend_from_slice(&[(t, a, b), (t1, b, c), (t2, c, a)]);
        }
        let mut guard = 0usize;
        while let Some((t, a, b)) = stack.pop() {
            guard += 1;
            if guard > 1 << 20 {
                break;
            }
            // Edge (a, b) of t, apex p; u = (b, a, d).
            let Some(k) = self.edge(t, a, b) else {
                continue;
            };
            if self.tris[t as usize][(k + 2) % 3] != p_id {
                continue;
            }
            let u = self.nbr[t as usize][k];
            if u == NONE {
                continue;
            }
            let Some(ku) = self.edge(u, b, a) else {
                continue;
            };
            let d = self.tris[u as usize][(ku + 2) % 3];
            let [pa, pb, pc, pd] = [a, b, p_id, d].map(|i| self.pts[i as usize]);
            if incircle(pa, pb, pc, pd) <= 0.0 {
                continue;
            }
            let c = p_id;
            let (n_bc, n_ca) = (self.across(t, b, c), self.across(t, c, a));
            let (n_ad, n_db) = (self.across(u, a, d), self.across(u, d, b));
            self.tris[t as usize] = [c, a, d];
            self.nbr[t as usize] = [n_ca, n_ad, u];
            self.tris[u as usize] = [c, d, b];
            self.nbr[u as usize] = [t, n_db, n_bc];
            self.relink(n_ad, d, a, t);
            self.relink(n_bc, c, b, u);
            stack.push((t, a, d));
            stack.push((u, d, b));
        }
        t
    }
}

/// Delaunay triangulation of the rectangle `[0, width] × [0, height]` (plane `z = 0`,
/// normals `+z`) through seeded random points: boundary points evenly spaced on the four
/// sides (corners included) at about the interior spacing `s = sqrt(width·height/n_interior)`,
/// and up to `n_interior` random interior points at least `s/2` from the boundary and from
/// each other (dart throwing with a bounded number of attempts, so slightly fewer points may
/// be placed when the domain is nearly saturated).
///
/// The vertices are the boundary points first (counter-clockwise from the origin), then the
/// interior points. The result is irregular (valences vary) and deterministic for a seed.
///
/// # Errors
/// [`MeshError::InvalidParameter`] unless `1 <= n_interior <= 10⁷` and the sizes are finite and
/// positive.
///
/// # Example
/// ```
/// let m = dg_mesh::generators::planar_delaunay::<f64>(200, 42, 1.0, 1.0)?;
/// assert_eq!(m.topology().euler_characteristic(), 1);
/// assert_eq!(m.topology().boundary_loops().len(), 1);
/// # Ok::<(), dg_mesh::MeshError>(())
/// ```
pub fn planar_delaunay<T: Real>(
    n_interior: usize,
    seed: u64,
    width: T,
    height: T,
) -> Result<TriMesh<T>, MeshError> {
    let w = positive("width", width)?;
    let h = positive("height", height)?;
    count_in(
        "n_interior",
        n_interior,
        1,
        10_000_000,
        "between 1 and 10^7",
    )?;
    let s = (w * h / n_interior as f64).sqrt();
    let (nx, ny) = (
        ((w / s).ceil() as usize).max(1),
        ((h / s).ceil() as usize).max(1),
    );
    let mut pts: Vec<[f64; 2]> = Vec::with_capacity(2 * (nx + ny) + n_interior + 3);
    for i in 0..nx {
        pts.push([w * i as f64 / nx as f64, 0.0]);
    }
    for j in 0..ny {
        pts.push([w, h * j as f64 / ny as f64]);
    }
    for i in (1..=nx).rev() {
        pts.push([w * i as f64 / nx as f64, h]);
    }
    for j in (1..=ny).rev() {
        pts.push([0.0, h * j as f64 / ny as f64]);
    }
    let n_boundary = pts.len();
    // Dart throwing on a background grid of cell d_min.
    let d_min = 0.5 * s;
    let (gx, gy) = (
        ((w / d_min).ceil() as usize).max(1),
        ((h / d_min).ceil() as usize).max(1),
    );
    let mut grid: Vec<Vec<u32>> = vec![Vec::new(); gx * gy];
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut attempts = 0usize;
    let (lo_x, hi_x, lo_y, hi_y) = (d_min, w - d_min, d_min, h - d_min);
    while pts.len() - n_boundary < n_interior
        && attempts < 60 * n_interior
        && lo_x < hi_x
        && lo_y < hi_y
    {
        attempts += 1;
        let p = [rng.gen_range(lo_x..hi_x), rng.gen_range(lo_y..hi_y)];
        let (cx, cy) = (
            ((p[0] / d_min) as usize).min(gx - 1),
            ((p[1] / d_min) as usize).min(gy - 1),
        );
        let mut ok = true;
        'scan: for ix in cx.saturating_sub(1)..=(cx + 1).min(gx - 1) {
            for iy in cy.saturating_sub(1)..=(cy + 1).min(gy - 1) {
                for &q in &grid[ix * gy + iy] {
                    let q = pts[q as usize];
                    if (q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2) < d_min * d_min {
                        ok = false;
                        break 'scan;
                    }
                }
            }
        }
        if ok {
            grid[cx * gy + cy].push(pts.len() as u32);
            pts.push(p);
        }
    }
    let n = pts.len();
    let m = w.max(h);
    let (cx, cy) = (w / 2.0, h / 2.0);
    pts.extend_from_slice(&[
        [cx - 30.0 * m, cy - 10.0 * m],
        [cx + 30.0 * m, cy - 10.0 * m],
        [cx, cy + 30.0 * m],
    ]);
    let mut tri = Triangulation {
        pts,
        tris: vec![[n as u32, n as u32 + 1, n as u32 + 2]],
        nbr: vec![[NONE; 3]],
    };
    let mut last = 0;
    for i in 0..n as u32 {
        last = tri.insert(i, last);
    }
    let faces: Vec<[u32; 3]> = tri
        .tris
        .iter()
        .copied()
        .filter(|t| t.iter().all(|&v| (v as usize) < n))
        .collect();
    let points: Vec<[f64; 3]> = tri.pts[..n].iter().map(|p| [p[0], p[1], 0.0]).collect();
    build(&points, faces)
}

/// The Delaunay triangles (CCW, indices into `pts`) of arbitrary points, with a super-triangle
/// `1000×` the size of their bounding box (so that the boundary of the result is, up to
/// round-off, the convex hull of the points).
pub(crate) fn triangulate(pts: &[[f64; 2]]) -> Vec<[u32; 3]> {
    let n = pts.len();
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in pts {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let m = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(f64::MIN_POSITIVE);
    let (cx, cy) = ((lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0);
    let mut all = pts.to_vec();
    all.extend_from_slice(&[
        [cx - 1000.0 * m, cy - 500.0 * m],
        [cx + 1000.0 * m, cy - 500.0 * m],
        [cx, cy + 1000.0 * m],
    ]);
    let mut tri = Triangulation {
        pts: all,
        tris: vec![[n as u32, n as u32 + 1, n as u32 + 2]],
        nbr: vec![[NONE; 3]],
    };
    let mut last = 0;
    for i in 0..n as u32 {
        last = tri.insert(i, last);
    }
    tri.tris
        .into_iter()
        .filter(|t| t.iter().all(|&v| (v as usize) < n))
        .collect()
}
