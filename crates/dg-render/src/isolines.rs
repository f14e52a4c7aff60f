//! Isolines: the exact level sets of the linear interpolant of the corner values, traced per
//! triangle and drawn as depth-tested anti-aliased lines.

use crate::Scene;
use crate::camera::Camera;
use crate::mapping::Mapping;
use crate::raster::{DepthTest, Frame, LineLayer};
use crate::vector::{add_scaled, sub};

/// `n` levels evenly spaced strictly inside the mapping's range.
pub(crate) fn levels(mapping: &Mapping, n: usize) -> Vec<f64> {
    let (lo, hi) = (mapping.lo, mapping.hi);
    (1..=n)
        .map(|k| lo + (hi - lo) * k as f64 / (n + 1) as f64)
        .collect()
}

/// Adds the segments of every level inside every triangle to `layer`.
pub(crate) fn trace(
    scene: &Scene,
    camera: &Camera,
    frame: &Frame,
    levels: &[f64],
    (lo, hi): (f64, f64),
    width: f64,
    test: DepthTest,
    layer: &mut LineLayer,
) {
    let n = levels.len();
    if n == 0 {
        return;
    }
    let step = (hi - lo) / (n + 1) as f64;
    for t in 0..scene.triangles.len() {
        let Some(vals) = scene.corner_values(t) else {
            continue;
        };
        if !vals.iter().all(|v| v.is_finite()) {
            continue;
        }
        let pts = scene.corners(t);
        let vmin = vals.iter().copied().fold(f64::INFINITY, f64::min);
        let vmax = vals.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        if vmin == vmax {
            continue;
        }
        // Only the levels near [vmin, vmax]: k with lo + k·step in range, 1 <= k <= n,
        // widened by one on each side against rounding; the exact test is below.
        let k_lo = (((vmin - lo) / step).ceil() - 1.0).max(1.0);
        let k_hi = (((vmax - lo) / step).floor() + 1.0).min(n as f64);
        if k_lo > k_hi {
            continue;
        }
        for &level in &levels[(k_lo as usize - 1)..(k_hi as usize)] {
            if level < vmin || level > vmax {
                continue;
            }
            let mut ends = Vec::with_capacity(2);
            for (i, j) in [(0, 1), (1, 2), (2, 0)] {
                let (a, b) = (vals[i], vals[j]);
                if (a >= level) != (b >= level) {
                    let s = (level - a) / (b - a);
                    ends.push(add_scaled(pts[i], s, sub(pts[j], pts[i])));
                }
            }
            if let [p, q] = ends[..]
                && let (Some(a), Some(b)) = (camera.project(p), camera.project(q))
            {
                layer.draw_segment(frame, a, b, width, test);
            }
        }
    }
}
