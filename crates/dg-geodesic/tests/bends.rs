//! Shortest paths that bend at pseudo-sources, against closed forms, for f32 and f64: around
//! the apex of a cone whose angle sum exceeds 2π (an interior saddle), and around the reflex
//! corner of an L-shaped plane domain (a boundary vertex). Beyond such a vertex the distance
//! is the distance to it plus the straight segment from it, in exactly the directions that
//! turn by at least π on both sides; everywhere else it is the straight unfolded segment.

use std::collections::HashMap;

use dg_core::Vector3;

/// Positions and counter-clockwise triangles.
type Arrays = (Vec<Vector3<f64>>, Vec<[u32; 3]>);

/// Splits every triangle into `k²` (a flat subdivision: the new vertices inside faces and
/// on edges are flat, the old ones keep their angles); returns positions and faces.
fn subdivide(corners: &[Vector3<f64>], faces: &[[u32; 3]], k: usize) -> Arrays {
    let mut positions: Vec<Vector3<f64>> = Vec::new();
    // A point of the subdivision is named by its weights on the original vertices (in
    // units of 1/k), so the points on a shared edge are found again from either face.
    let mut ids: HashMap<Vec<(u32, usize)>, u32> = HashMap::new();
    let mut id = |weights: [(u32, usize); 3]| -> u32 {
        let mut key: Vec<(u32, usize)> = weights.into_iter().filter(|w| w.1 > 0).collect();
        key.sort_unstable();
        *ids.entry(key).or_insert_with(|| {
            let p = weights.iter().fold(Vector3::zeros(), |p, &(v, w)| {
                p + corners[v as usize] * (w as f64 / k as f64)
            });
            positions.push(p);
            (positions.len() - 1) as u32
        })
    };
    let mut out = Vec::new();
    for &[a, b, c] in faces {
        // Point (i, j): weight i on b, j on c, the rest on a.
        let mut p = |i: usize, j: usize| id([(a, k - i - j), (b, i), (c, j)]);
        for i in 0..k {
            for j in 0..k - i {
                out.push([p(i, j), p(i + 1, j), p(i, j + 1)]);
                if i + j + 1 < k {
                    out.push([p(i + 1, j), p(i + 1, j + 1), p(i, j + 1)]);
                }
            }
        }
    }
    (positions, out)
}

/// A cone made of eight flat faces around an apex at the origin, the rim zig-zagging up
/// and down so that the angle sum at the apex exceeds 2π; subdivided flat. Also returns
/// the rim (the ends of the spokes).
fn saddle_cone() -> (Arrays, Vec<Vector3<f64>>) {
    let n = 8;
    let mut corners = vec![Vector3::zeros()];
    for j in 0..n {
        let phi = std::f64::consts::TAU * j as f64 / n as f64;
        let z = if j % 2 == 0 { 0.6 } else { -0.6 };
        corners.push(Vector3::new(phi.cos(), phi.sin(), z));
    }
    let faces: Vec<[u32; 3]> = (0..n as u32)
        .map(|j| [0, 1 + j, 1 + (j + 1) % n as u32])
        .collect();
    let rim = corners[1..].to_vec();
    (subdivide(&corners, &faces, 12), rim)
}

/// Angle between two vectors.
fn angle(a: Vector3<f64>, b: Vector3<f64>) -> f64 {
    a.cross(&b).norm().atan2(a.dot(&b))
}

/// Polar coordinates `(r, φ)` of `x` on the developed cone (`φ` from the first spoke,
/// counter-clockwise), for a cone with apex at the origin and spokes `rim`.
fn cone_polar(rim: &[Vector3<f64>], x: Vector3<f64>) -> (f64, f64) {
    let r = x.norm();
    if r == 0.0 {
        return (0.0, 0.0);
    }
    let mut start = 0.0;
    let mut best = (f64::INFINITY, 0.0);
    for j in 0..rim.len() {
        let (a, b) = (rim[j], rim[(j + 1) % rim.len()]);
        let opening = angle(a, b);
        // `x` lies in this face if its angles to both spokes add up to the opening.
        let (ta, tb) = (angle(a, x), angle(b, x));
        let off = (ta + tb - opening).abs();
        if off < best.0 {
            best = (off, start + ta);
        }
        start += opening;
    }
    (r, best.1)
}

macro_rules! bend_tests {
    ($t:ty, $m:ident) => {
        mod $m {
            use super::*;
            use crate::common::*;
            use dg_geodesic::{GeodesicSolver, GeodesicSource};
            use dg_mesh::VertexId;

            type T = $t;

            fn solve(p: &[Vector3<f64>], f: &[[u32; 3]], source: usize) -> Vec<f64> {
                let mesh = mesh_as::<T>(p, f);
                let s = [GeodesicSource::Vertex(VertexId(source as u32))];
                as_f64(&GeodesicSolver::new(&mesh).distances(&s).expect("solve"))
            }

            #[test]
            fn around_a_saddle_apex_paths_bend_by_at_least_pi() {
                let ((p, f), rim) = saddle_cone();
                let theta: f64 = (0..rim.len())
                    .map(|j| angle(rim[j], rim[(j + 1) % rim.len()]))
                    .sum();
                assert!(theta > 2.2 * std::f64::consts::PI, "angle sum {theta}");
                // Inside the largest disk around the apex that the faces cover, the
                // straight developed segment never leaves the surface.
                let reach = (0..rim.len())
                    .map(|j| {
                        let (a, b) = (rim[j], rim[(j + 1) % rim.len()]);
                        let t = (-a.dot(&(b - a)) / (b - a).norm_squared()).clamp(0.0, 1.0);
                        (a + (b - a) * t).norm()
                    })
                    .fold(f64::INFINITY, f64::min);
                let exact = |x: (f64, f64), y: (f64, f64)| {
                    let d = (x.1 - y.1).abs() % theta;
                    let d = d.min(theta - d);
                    if d >= std::f64::consts::PI {
                        x.0 + y.0
                    } else {
                        (x.0 * x.0 + y.0 * y.0 - 2.0 * x.0 * y.0 * d.cos())
                            .max(0.0)
                            .sqrt()
                    }
                };
                let polar: Vec<(f64, f64)> = p.iter().map(|x| cone_polar(&rim, *x)).collect();
                // Sources at several angles around the apex, half way to the rim.
                let mut bent = 0;
                for target in [0.2, 1.9, 3.3] {
                    let s = (0..p.len())
                        .filter(|&v| (polar[v].0 - 0.4 * reach).abs() < 0.1 * reach)
                        .min_by(|&a, &b| {
                            (polar[a].1 - target)
                                .abs()
                                .total_cmp(&(polar[b].1 - target).abs())
                        })
                        .unwrap();
                    let d = solve(&p, &f, s);
                    for v in (0..p.len()).filter(|&v| polar[v].0 < 0.95 * reach) {
                        let want = exact(polar[s], polar[v]);
                        let err = (d[v] - want).abs();
                        assert!(
                            err <= tol::exact::<T>(2.0),
                            "source {s}, vertex {v}: {} vs {want}",
                            d[v]
                        );
                        bent += usize::from(want == polar[s].0 + polar[v].0 && polar[v].0 > 0.0);
                    }
                }
                // (The shadow of the apex is not empty: some paths do bend there.)
                assert!(bent > 50, "{bent} vertices in the shadow of the apex");
            }

            #[test]
            fn around_a_reflex_corner_of_the_boundary_paths_bend_there() {
                // The L = [0, 2]² without (1, 2] × (1, 2], in 4 × 4 squares per unit, each
                // split by a diagonal, then subdivided flat; the reflex corner is (1, 1).
                let n = 4;
                let mut corners = Vec::new();
                let mut index = HashMap::new();
                for j in 0..=2 * n {
                    for i in 0..=2 * n {
                        if i > n && j > n {
                            continue;
                        }
                        index.insert((i, j), corners.len() as u32);
                        corners.push(Vector3::new(i as f64 / n as f64, j as f64 / n as f64, 0.0));
                    }
                }
                let mut faces = Vec::new();
                for j in 0..2 * n {
                    for i in 0..2 * n {
                        if i >= n && j >= n {
                            continue;
                        }
                        let q = |a: usize, b: usize| index[&(a, b)];
                        faces.push([q(i, j), q(i + 1, j), q(i + 1, j + 1)]);
                        faces.push([q(i, j), q(i + 1, j + 1), q(i, j + 1)]);
                    }
                }
                let (p, f) = subdivide(&corners, &faces, 3);
                let c = Vector3::new(1.0, 1.0, 0.0);
                // The segment from `a` to `b` is blocked if some part of it has x > 1 and
                // y > 1 (both are intervals of the segment's parameter).
                let blocked = |a: Vector3<f64>, b: Vector3<f64>| {
                    let above = |p: f64, q: f64| -> (f64, f64) {
                        // {t in [0, 1] : p + t (q - p) > 1}
                        if (q - p).abs() < 1e-15 {
                            if p > 1.0 + 1e-12 {
                                (0.0, 1.0)
                            } else {
                                (1.0, 0.0)
                            }
                        } else {
                            let t = (1.0 - p) / (q - p);
                            if q > p {
                                (t.max(0.0), 1.0)
                            } else {
                                (0.0, t.min(1.0))
                            }
                        }
                    };
                    let (x0, x1) = above(a.x, b.x);
                    let (y0, y1) = above(a.y, b.y);
                    x0.max(y0) < x1.min(y1) - 1e-12
                };
                let mut bent = 0;
                for q in [Vector3::new(1.8, 0.3, 0.0), Vector3::new(0.6, 0.9, 0.0)] {
                    let s = (0..p.len())
                        .min_by(|&a, &b| (p[a] - q).norm().total_cmp(&(p[b] - q).norm()))
                        .unwrap();
                    let d = solve(&p, &f, s);
                    for v in 0..p.len() {
                        let want = if blocked(p[s], p[v]) {
                            bent += 1;
                            (p[s] - c).norm() + (c - p[v]).norm()
                        } else {
                            (p[s] - p[v]).norm()
                        };
                        let err = (d[v] - want).abs();
                        assert!(
                            err <= tol::exact::<T>(3.0),
                            "source {s}, vertex {v}: {} vs {want}",
                            d[v]
                        );
                    }
                }
                assert!(bent > 50, "{bent} vertices behind the corner");
            }
        }
    };
}

bend_tests!(f64, f64_tests);
bend_tests!(f32, f32_tests);
