//! Glyphs: crosses and arrows anchored on the surface, drawn as depth-tested anti-aliased
//! lines.

use crate::camera::Camera;
use crate::raster::{DepthTest, Frame, LineLayer};
use crate::vector::{add_scaled, dot};

/// The shape of a glyph.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum GlyphShape {
    /// A cross of up to two axes (zero vectors are not drawn): the segments `anchor ± axis`.
    /// Used for metric tensors (axes = principal directions scaled by the principal lengths).
    Cross([[f64; 3]; 2]),
    /// An arrow from the anchor to `anchor + vector`, with a head at the tip (e.g. a gradient).
    Arrow([f64; 3]),
}

/// A glyph anchored at a point of the surface (world coordinates).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Glyph {
    /// Anchor point.
    pub anchor: [f64; 3],
    /// What to draw there.
    pub shape: GlyphShape,
}

impl Glyph {
    /// An arrow from `anchor` to `anchor + vector`.
    pub fn arrow(anchor: [f64; 3], vector: [f64; 3]) -> Self {
        Self {
            anchor,
            shape: GlyphShape::Arrow(vector),
        }
    }

    /// A cross of the segments `anchor ± axes[k]`.
    pub fn cross(anchor: [f64; 3], axes: [[f64; 3]; 2]) -> Self {
        Self {
            anchor,
            shape: GlyphShape::Cross(axes),
        }
    }

    pub(crate) fn is_finite(&self) -> bool {
        let vectors: &[[f64; 3]] = match &self.shape {
            GlyphShape::Cross(axes) => axes,
            GlyphShape::Arrow(v) => std::slice::from_ref(v),
        };
        std::iter::once(&self.anchor)
            .chain(vectors)
            .flatten()
            .all(|x| x.is_finite())
    }
}

/// Scales every arrow by one factor so that the longest has length `longest` (crosses are
/// left alone), and returns the factor: a field of arrows keeps its relative lengths. Arrows
/// of non-finite length are ignored for the maximum; if every arrow is zero the factor is 0.
///
/// # Example
/// ```
/// use dg_render::{Glyph, GlyphShape, scale_arrows};
/// let o = [0.0; 3];
/// let mut glyphs = [Glyph::arrow(o, [3.0, 4.0, 0.0]), Glyph::arrow(o, [1.0, 0.0, 0.0])];
/// assert_eq!(scale_arrows(&mut glyphs, 0.5), 0.1);
/// assert_eq!(glyphs[1].shape, GlyphShape::Arrow([0.1, 0.0, 0.0]));
/// ```
pub fn scale_arrows(glyphs: &mut [Glyph], longest: f64) -> f64 {
    let length = |v: &[f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let max = glyphs
        .iter()
        .filter_map(|g| match &g.shape {
            GlyphShape::Arrow(v) => Some(length(v)),
            GlyphShape::Cross(_) => None,
        })
        .filter(|l| l.is_finite())
        .fold(0.0, f64::max);
    let factor = if max > 0.0 { longest / max } else { 0.0 };
    for g in glyphs {
        if let GlyphShape::Arrow(v) = &mut g.shape {
            *v = v.map(|x| x * factor);
        }
    }
    factor
}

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
