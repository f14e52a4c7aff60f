//! Triangulating a polygon inside itself: fan for convex polygons, ear clipping otherwise.
//!
//! The polygon is projected to the plane of its Newell normal (coordinates relative to its
//! first corner and divided by its extent, so the tests are scale-invariant). A polygon is
//! convex when every corner turns left (or goes straight) and the turning sums to one full
//! turn; it is then fanned from a strictly convex corner in `O(n)` (above
//! [`MAX_FAN_CORNERS`] corners: a zig-zag strip of bounded valence instead). Otherwise it is ear-clipped
//! in `O(n · r)` (`r` reflex corners), refused above a size limit. A polygon whose corners are
//! all collinear (zero Newell normal) is fanned.

/// How a polygon was triangulated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Method {
    /// Already a triangle.
    Triangle,
    /// Fan from one corner (convex or flat-degenerate polygon).
    Fan,
    /// Ear clipping (non-convex).
    EarClipped,
}

/// The polygon was too large for ear clipping.
#[derive(Debug)]
pub(crate) struct TooLarge;

/// Triangulates polygon `poly` (indices into `points`, all in range), appending triangles.
pub(crate) fn triangulate(
    points: &[[f64; 3]],
    poly: &[u32],
    max_ear: usize,
    out: &mut Vec<[u32; 3]>,
) -> Result<Method, TooLarge> {
    let n = poly.len();
    if n == 3 {
        out.push([poly[0], poly[1], poly[2]]);
        return Ok(Method::Triangle);
    }
    let p0 = points[poly[0] as usize];
    let mut extent = 0.0f64;
    for &i in poly {
        let p = points[i as usize];
        for k in 0..3 {
            extent = extent.max((p[k] - p0[k]).abs());
        }
    }
    if extent == 0.0 {
        fan(poly, 0, out);
        return Ok(Method::Fan);
    }
    let local: Vec<[f64; 3]> = poly
        .iter()
        .map(|&i| {
            let p = points[i as usize];
            [
                (p[0] - p0[0]) / extent,
                (p[1] - p0[1]) / extent,
                (p[2] - p0[2]) / extent,
            ]
        })
        .collect();
    // Newell normal.
    let mut nrm = [0.0f64; 3];
    for k in 0..n {
        let a = local[k];
        let b = local[(k + 1) % n];
        nrm[0] += (a[1] - b[1]) * (a[2] + b[2]);
        nrm[1] += (a[2] - b[2]) * (a[0] + b[0]);
        nrm[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
    let len = (nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]).sqrt();
    if len <= 1e-14 {
        fan(poly, 0, out);
        return Ok(Method::Fan);
    }
    let nz = [nrm[0] / len, nrm[1] / len, nrm[2] / len];
    // Orthonormal basis (u, v) of the plane with u × v = n.
    let helper = if nz[0].abs() < 0.9 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let u = normalise(cross(helper, nz));
    let v = cross(nz, u);
    let xy: Vec<[f64; 2]> = local.iter().map(|p| [dot(*p, u), dot(*p, v)]).collect();
    // Convexity: all turns ≥ 0 (relative to the local edge lengths) and total turning 2π.
    let mut convex = true;
    let mut turning = 0.0f64;
    let mut apex = None;
    for k in 0..n {
        let a = xy[(k + n - 1) % n];
        let b = xy[k];
        let c = xy[(k + 1) % n];
        let e1 = [b[0] - a[0], b[1] - a[1]];
        let e2 = [c[0] - b[0], c[1] - b[1]];
        let cr = e1[0] * e2[1] - e1[1] * e2[0];
        let dt = e1[0] * e2[0] + e1[1] * e2[1];
        let scale = (e1[0].hypot(e1[1])) * (e2[0].hypot(e2[1]));
        if cr < -1e-12 * scale {
            convex = false;
            break;
        }
        if apex.is_none() && cr > 1e-9 * scale {
            apex = Some(k);
        }
        turning += cr.atan2(dt);
    }
    if convex && (turning - std::f64::consts::TAU).abs() < 1e-6 {
        fan(poly, apex.unwrap_or(0), out);
        return Ok(Method::Fan);
    }
    if n > max_ear {
        return Err(TooLarge);
    }
    ear_clip(&xy, poly, out);
    Ok(Method::EarClipped)
}

/// Polygons with up to this many corners are fanned from one corner; larger convex polygons
/// are cut in a zig-zag strip (every vertex on at most four triangles), so that a huge polygon
/// does not create a vertex of huge valence.
pub(crate) const MAX_FAN_CORNERS: usize = 32;

fn fan(poly: &[u32], apex: usize, out: &mut Vec<[u32; 3]>) {
    let n = poly.len();
    let at = |k: usize| poly[(apex + k) % n];
    if n <= MAX_FAN_CORNERS {
        for k in 1..n - 1 {
            out.push([at(0), at(k), at(k + 1)]);
        }
        return;
    }
    // Zig-zag between the two chains from the apex: (l, l+1, r), (l, r−1, r), …
    let (mut l, mut r) = (0usize, n - 1);
    let mut left = true;
    while r - l >= 2 {
        if left {
            out.push([at(l), at(l + 1), at(r)]);
            l += 1;
        } else {
            out.push([at(l), at(r - 1), at(r)]);
            r -= 1;
        }
        left = !left;
    }
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn normalise(a: [f64; 3]) -> [f64; 3] {
    let l = dot(a, a).sqrt();
    [a[0] / l, a[1] / l, a[2] / l]
}

fn orient(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// Ear clipping of a counter-clockwise (positive area) polygon in the plane.
///
/// An ear is a convex corner whose triangle contains no reflex corner (other than corners at
/// the same position as the ear's own). When no ear is found in a full sweep (a
/// self-intersecting polygon), the first convex corner — or any corner — is clipped, so the
/// loop always ends after `n − 2` triangles.
fn ear_clip(xy: &[[f64; 2]], poly: &[u32], out: &mut Vec<[u32; 3]>) {
    let n = xy.len();
    let mut next: Vec<usize> = (0..n).map(|k| (k + 1) % n).collect();
    let mut prev: Vec<usize> = (0..n).map(|k| (k + n - 1) % n).collect();
    let mut alive = vec![true; n];
    let is_reflex =
        |k: usize, prev: &[usize], next: &[usize]| orient(xy[prev[k]], xy[k], xy[next[k]]) <= 0.0;
    let mut reflex: Vec<usize> = (0..n).filter(|&k| is_reflex(k, &prev, &next)).collect();
    let mut remaining = n;
    let mut cursor = 0;
    let mut misses = 0;
    while remaining > 3 {
        let (a, b, c) = (prev[cursor], cursor, next[cursor]);
        let convex = orient(xy[a], xy[b], xy[c]) > 0.0;
        let mut ear = convex;
        if ear {
            for &r in &reflex {
                if !alive[r] || r == a || r == b || r == c {
                    continue;
                }
                let p = xy[r];
                if p == xy[a] || p == xy[b] || p == xy[c] {
                    continue;
                }
                if orient(xy[a], xy[b], p) >= 0.0
                    && orient(xy[b], xy[c], p) >= 0.0
                    && orient(xy[c], xy[a], p) >= 0.0
                {
                    ear = false;
                    break;
                }
            }
        }
        if !ear && misses < remaining {
            misses += 1;
            cursor = next[cursor];
            continue;
        }
        if !ear {
            // A full sweep without an ear: clip the first convex corner, else this one.
            let mut k = cursor;
            for _ in 0..remaining {
                if orient(xy[prev[k]], xy[k], xy[next[k]]) > 0.0 {
                    break;
                }
                k = next[k];
            }
            cursor = k;
        }
        let (a, b, c) = (prev[cursor], cursor, next[cursor]);
        out.push([poly[a], poly[b], poly[c]]);
        alive[b] = false;
        next[a] = c;
        prev[c] = a;
        remaining -= 1;
        misses = 0;
        // Neighbours may have turned convex; drop dead or convex entries from the reflex list.
        if reflex.iter().any(|&r| r == a || r == c || r == b) {
            reflex.retain(|&r| alive[r] && is_reflex(r, &prev, &next));
        }
        cursor = a;
    }
    let a = cursor;
    out.push([poly[prev[a]], poly[a], poly[next[a]]]);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn area(points: &[[f64; 3]], tris: &[[u32; 3]]) -> f64 {
        tris.iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| points[i as usize]);
                let e1 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
                let e2 = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
                0.5 * cross(e1, e2)[2]
            })
            .sum()
    }

    #[test]
    fn a_non_convex_octagon_keeps_its_area_and_orientation() {
        // A "U": outer 3×3 square minus the 1×2 notch, area 9 − 2 = 7.
        let p: Vec<[f64; 3]> = [
            [0.0, 0.0],
            [3.0, 0.0],
            [3.0, 3.0],
            [2.0, 3.0],
            [2.0, 1.0],
            [1.0, 1.0],
            [1.0, 3.0],
            [0.0, 3.0],
        ]
        .iter()
        .map(|q| [q[0], q[1], 0.0])
        .collect();
        let poly: Vec<u32> = (0..8).collect();
        let mut out = Vec::new();
        assert_eq!(
            triangulate(&p, &poly, 100, &mut out).unwrap(),
            Method::EarClipped
        );
        assert_eq!(out.len(), 6);
        assert!((area(&p, &out) - 7.0).abs() < 1e-12);
        for t in &out {
            assert!(area(&p, &[*t]) > 0.0, "every triangle is counter-clockwise");
        }
        assert!(triangulate(&p, &poly, 7, &mut out).is_err());
    }

    #[test]
    fn convex_polygons_are_fanned_even_when_huge() {
        let n = 1000;
        let p: Vec<[f64; 3]> = (0..n)
            .map(|k| {
                let t = std::f64::consts::TAU * k as f64 / n as f64;
                [t.cos(), t.sin(), 0.0]
            })
            .collect();
        let poly: Vec<u32> = (0..n as u32).collect();
        let mut out = Vec::new();
        assert_eq!(triangulate(&p, &poly, 10, &mut out).unwrap(), Method::Fan);
        assert_eq!(out.len(), n - 2);
        // The strip covers the disk exactly, counter-clockwise, with valence at most 4.
        let total: f64 = area(&p, &out);
        let exact = 0.5 * n as f64 * (std::f64::consts::TAU / n as f64).sin();
        assert!((total - exact).abs() < 1e-12);
        assert!(out.iter().all(|t| area(&p, &[*t]) > 0.0));
        let mut valence = vec![0; n];
        for t in &out {
            for &i in t {
                valence[i as usize] += 1;
            }
        }
        assert!(
            valence.iter().all(|&v| (1..=4).contains(&v)),
            "{:?}",
            (valence.iter().min(), valence.iter().max())
        );
    }
}
