//! Drawing glyphs (crosses and arrows) as depth-tested anti-aliased lines.

use crate::camera::Camera;
use crate::raster::{DepthTest, Frame, LineLayer};
use crate::scene::{Glyph, GlyphShape};
use crate::vector::{add_scaled, dot};

/// Half-opening of an arrow head.
const HEAD_ANGLE_DEG: f64 = 25.0;

/// Adds every glyph to `layer` with lines of half-width `radius`; arrow heads are 35% of the
/// arrow's projected length, at most `max_head` pixels.
pub(crate) fn draw(
    glyphs: &[Glyph],
    camera: &Camera,
    frame: &Frame,
    radius: f64,
    max_head: f64,
    test: DepthTest,
    layer: &mut LineLayer,
) {
    for g in glyphs {
        match g.shape {
            GlyphShape::Cross(axes) => {
                for axis in axes {
                    if dot(axis, axis) == 0.0 {
                        continue;
                    }
                    let p = add_scaled(g.anchor, -1.0, axis);
                    let q = add_scaled(g.anchor, 1.0, axis);
                    if let (Some(a), Some(b)) = (camera.project(p), camera.project(q)) {
                        layer.draw_segment(frame, a, b, radius, test);
                    }
                }
            }
            GlyphShape::Arrow(v) => {
                let tip = add_scaled(g.anchor, 1.0, v);
                let (Some(a), Some(b)) = (camera.project(g.anchor), camera.project(tip)) else {
                    continue;
                };
                layer.draw_segment(frame, a, b, radius, test);
                let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
                let len = (dx * dx + dy * dy).sqrt();
                if len > 1e-9 {
                    let head = (0.35 * len).min(max_head);
                    let (ux, uy) = (dx / len, dy / len);
                    let (s, c) = HEAD_ANGLE_DEG.to_radians().sin_cos();
                    for sign in [-1.0, 1.0] {
                        let rx = c * ux - sign * s * uy;
                        let ry = sign * s * ux + c * uy;
                        let barb = [b[0] - head * rx, b[1] - head * ry, b[2]];
                        layer.draw_segment(frame, barb, b, radius, test);
                    }
                }
            }
        }
    }
}
