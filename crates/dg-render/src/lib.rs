//! A small software renderer for scalar fields on triangle meshes.
//!
//! [`render`] draws a [`Scene`] — positions, triangles, optional per-vertex or per-corner scalar
//! values and optional glyphs — into an [`Image`]:
//!
//! 1. a [`Camera`] frames the bounding box from a [`View`] (azimuth, elevation, up axis);
//! 2. triangles are rasterised with a z-buffer and perspective-correct barycentric
//!    interpolation of the values ([`raster`]);
//! 3. values are colour-mapped ([`ColourMap`]: perceptual sequential, or blue–white–red
//!    diverging centred at 0 for signed data), then shaded with Lambert + Blinn terms on the
//!    face normal under a head light (two-sided, so open meshes look right from behind);
//! 4. isolines at `N` evenly spaced levels are traced per triangle (the exact level sets of
//!    the linear interpolant), and glyphs (metric crosses, arrows) are drawn as depth-tested
//!    anti-aliased lines;
//! 5. a colour bar with tick labels in a built-in bitmap font ([`font`]) is drawn at the right.
//!
//! The background is white. Everything is plain `f64` arithmetic on the CPU; the picture is
//! deterministic.

pub mod camera;
pub mod colorbar;
pub mod colormap;
mod error;
pub mod font;
pub mod image;
pub mod raster;

pub use camera::{Camera, Projection, UpAxis, View, Viewport};
pub use colormap::ColourMap;
pub use error::RenderError;
pub use image::{Image, Rgb, WHITE};

use camera::{add_scaled, cross, dot, normalize, sub};
use colorbar::{ColourBarLayout, draw_colour_bar};
use colormap::{decode_srgb, encode_srgb};
use raster::{DepthTest, Frame, LineLayer, NO_FACE, ScreenPoint};

/// Largest supported image side in pixels.
pub const MAX_IMAGE_SIDE: u32 = 8192;
/// Largest supported number of pixels (4096 × 4096): the buffers take about 27 bytes a pixel.
pub const MAX_PIXELS: u64 = 1 << 24;
/// Relative size below which a value of the other sign counts as round-off when the colour map
/// is chosen automatically: `1e-9` of the largest magnitude (far above `f64` rounding of
/// computed fields, far below any meaningful signed value).
pub const SIGN_NOISE: f64 = 1e-9;
/// Largest supported number of isolines.
pub const MAX_ISOLINES: usize = 1000;

/// Scalar values to colour the surface with.
#[derive(Clone, Copy, Debug, Default)]
pub enum Values<'a> {
    /// No scalar: the surface is drawn in a neutral grey.
    #[default]
    None,
    /// One value per vertex, interpolated linearly inside each triangle.
    PerVertex(&'a [f64]),
    /// Three values per triangle, one per corner in the triangle's vertex order (for fields that
    /// are discontinuous across edges, or evaluated at the vertices of a refined mesh).
    PerCorner(&'a [[f64; 3]]),
}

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

/// What to draw.
#[derive(Clone, Copy, Debug)]
pub struct Scene<'a> {
    /// Vertex positions.
    pub positions: &'a [[f64; 3]],
    /// Triangles as vertex indices (any orientation: shading is two-sided).
    pub triangles: &'a [[u32; 3]],
    /// Scalar values to colour-map.
    pub values: Values<'a>,
    /// Glyphs to draw on top.
    pub glyphs: &'a [Glyph],
}

/// How to choose the colour map.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ColourMapChoice {
    /// Diverging if the value range contains both signs (beyond a relative round-off of
    /// [`SIGN_NOISE`] of the largest magnitude), sequential otherwise.
    #[default]
    Auto,
    /// Always the sequential map.
    Sequential,
    /// Always the diverging map, centred at 0.
    Diverging,
}

/// Options of [`render`].
#[derive(Clone, Debug)]
pub struct RenderOptions {
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// Viewing direction.
    pub view: View,
    /// Projection.
    pub projection: Projection,
    /// Colour map.
    pub colour_map: ColourMapChoice,
    /// Value range mapped to the colour map; `None`: the range of the finite values. For the
    /// diverging map the range is made symmetric, `[−m, m]` with `m = max(|lo|, |hi|)`.
    pub range: Option<(f64, f64)>,
    /// Number of isolines (evenly spaced levels strictly inside the range); 0 for none.
    pub isolines: usize,
    /// Lambert + Blinn shading; `false` draws the flat colour-mapped value.
    pub shading: bool,
    /// Whether to draw the colour bar (only when there are values).
    pub colour_bar: bool,
    /// Name of the quantity, drawn above the colour bar.
    pub title: String,
}

impl Default for RenderOptions {
    /// 1024×768, default view and projection, automatic colour map and range, no isolines,
    /// shading and colour bar on.
    fn default() -> Self {
        Self {
            width: 1024,
            height: 768,
            view: View::default(),
            projection: Projection::default(),
            colour_map: ColourMapChoice::Auto,
            range: None,
            isolines: 0,
            shading: true,
            colour_bar: true,
            title: String::new(),
        }
    }
}

/// What [`render`] did, for diagnostics.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct RenderReport {
    /// Value range shown by the colour bar (symmetric for the diverging map), if there are values.
    pub value_range: Option<(f64, f64)>,
    /// The colour map used, if there are values.
    pub colour_map: Option<ColourMap>,
    /// Triangles with a visible projected area.
    pub triangles_drawn: usize,
    /// Triangles whose projection has no area (seen edge-on, or degenerate).
    pub triangles_edge_on: usize,
    /// Values (per vertex or per corner) that are NaN or infinite; triangles touching them are
    /// drawn in grey.
    pub non_finite_values: usize,
    /// The isoline levels.
    pub isoline_levels: Vec<f64>,
}

/// The result of [`render`].
#[derive(Clone, Debug)]
pub struct Rendering {
    /// The picture.
    pub image: Image,
    /// The camera used (to locate world points in the picture).
    pub camera: Camera,
    /// Diagnostics.
    pub report: RenderReport,
}

/// Colour of the surface where there is no value.
const SURFACE_GREY: Rgb = [190, 190, 190];
/// Colour of the surface where the value is not finite.
const MISSING_GREY: Rgb = [128, 128, 128];
const ISOLINE_INK: Rgb = [25, 25, 25];
const GLYPH_INK: Rgb = [10, 10, 10];

/// Maps values to the colour-map parameter.
#[derive(Clone, Copy, Debug)]
struct Mapping {
    map: ColourMap,
    lo: f64,
    hi: f64,
}

impl Mapping {
    fn parameter(&self, v: f64) -> f64 {
        match self.map {
            ColourMap::Sequential => (v - self.lo) / (self.hi - self.lo),
            ColourMap::Diverging => v / self.hi,
        }
    }
}

fn choose_mapping(values: &[f64], options: &RenderOptions) -> Result<Mapping, RenderError> {
    let (lo, hi) = match options.range {
        Some((lo, hi)) => {
            if !(lo.is_finite() && hi.is_finite() && lo < hi) {
                return Err(RenderError::BadRange { lo, hi });
            }
            (lo, hi)
        }
        None => {
            let finite = values.iter().copied().filter(|v| v.is_finite());
            let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            });
            if lo > hi {
                (0.0, 1.0)
            } else if lo == hi {
                let d = if lo == 0.0 { 1.0 } else { 0.5 * lo.abs() };
                (lo - d, hi + d)
            } else {
                (lo, hi)
            }
        }
    };
    // Both signs beyond round-off: a field that is 0 at one end of its range and computed with
    // a rounding error of 1e-17 there is still one-signed.
    let noise = SIGN_NOISE * lo.abs().max(hi.abs());
    let map = match options.colour_map {
        ColourMapChoice::Sequential => ColourMap::Sequential,
        ColourMapChoice::Diverging => ColourMap::Diverging,
        ColourMapChoice::Auto if lo < -noise && hi > noise => ColourMap::Diverging,
        ColourMapChoice::Auto => ColourMap::Sequential,
    };
    Ok(match map {
        ColourMap::Sequential => Mapping { map, lo, hi },
        ColourMap::Diverging => {
            let m = lo.abs().max(hi.abs());
            Mapping { map, lo: -m, hi: m }
        }
    })
}

fn validate(scene: &Scene, options: &RenderOptions) -> Result<(), RenderError> {
    let (w, h) = (options.width, options.height);
    if w == 0
        || h == 0
        || w > MAX_IMAGE_SIDE
        || h > MAX_IMAGE_SIDE
        || u64::from(w) * u64::from(h) > MAX_PIXELS
    {
        return Err(RenderError::BadImageSize {
            width: w,
            height: h,
            max: MAX_IMAGE_SIDE,
            max_pixels: MAX_PIXELS,
        });
    }
    if options.isolines > MAX_ISOLINES {
        return Err(RenderError::TooManyIsolines {
            requested: options.isolines,
            max: MAX_ISOLINES,
        });
    }
    if scene.triangles.is_empty() {
        return Err(RenderError::EmptyMesh);
    }
    let n = scene.positions.len();
    for (t, tri) in scene.triangles.iter().enumerate() {
        for &v in tri {
            if v as usize >= n {
                return Err(RenderError::VertexOutOfRange {
                    triangle: t,
                    vertex: v,
                    n_vertices: n,
                });
            }
        }
    }
    for (vertex, p) in scene.positions.iter().enumerate() {
        if !p.iter().all(|x| x.is_finite()) {
            return Err(RenderError::NonFinitePosition { vertex });
        }
    }
    match scene.values {
        Values::PerVertex(v) if v.len() != n => Err(RenderError::ValueCountMismatch {
            what: "per-vertex",
            found: v.len(),
            expected: n,
        }),
        Values::PerCorner(v) if v.len() != scene.triangles.len() => {
            Err(RenderError::ValueCountMismatch {
                what: "per-corner",
                found: v.len(),
                expected: scene.triangles.len(),
            })
        }
        _ => Ok(()),
    }?;
    for (glyph, g) in scene.glyphs.iter().enumerate() {
        let finite = match g.shape {
            GlyphShape::Cross([a, b]) => a.iter().chain(b.iter()).all(|x| x.is_finite()),
            GlyphShape::Arrow(v) => v.iter().all(|x| x.is_finite()),
        };
        if !finite || !g.anchor.iter().all(|x| x.is_finite()) {
            return Err(RenderError::NonFiniteGlyph { glyph });
        }
    }
    Ok(())
}

/// Corner values of triangle `t`, if the scene has values.
fn corner_values(scene: &Scene, t: usize) -> Option<[f64; 3]> {
    match scene.values {
        Values::None => None,
        Values::PerVertex(v) => {
            let tri = scene.triangles[t];
            Some(tri.map(|i| v[i as usize]))
        }
        Values::PerCorner(v) => Some(v[t]),
    }
}

/// Draws `scene` as described in the [module docs](self).
///
/// # Errors
/// [`RenderError::BadImageSize`], [`RenderError::EmptyMesh`], [`RenderError::VertexOutOfRange`],
/// [`RenderError::NonFinitePosition`], [`RenderError::ValueCountMismatch`],
/// [`RenderError::NonFiniteGlyph`], [`RenderError::BadRange`] or [`RenderError::BadView`] for
/// invalid input. Non-finite *values* are not an error: they are drawn grey and counted in
/// [`RenderReport::non_finite_values`].
///
/// # Example
/// ```
/// use dg_render::{render, RenderOptions, Scene, Values};
/// let positions = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
/// let values = [0.0, 1.0, 2.0];
/// let scene = Scene { positions: &positions, triangles: &[[0, 1, 2]],
///                     values: Values::PerVertex(&values), glyphs: &[] };
/// let options = RenderOptions { width: 160, height: 120, ..RenderOptions::default() };
/// let out = render(&scene, &options).unwrap();
/// assert_eq!((out.image.width(), out.image.height()), (160, 120));
/// assert_eq!(out.image.pixel(0, 0), [255, 255, 255]); // white background
/// assert_eq!(out.report.value_range, Some((0.0, 2.0)));
/// ```
pub fn render(scene: &Scene, options: &RenderOptions) -> Result<Rendering, RenderError> {
    validate(scene, options)?;
    let (w, h) = (options.width, options.height);
    let has_values = !matches!(scene.values, Values::None);

    // Value mapping.
    let (mapping, non_finite_values) = match scene.values {
        Values::None => (None, 0),
        Values::PerVertex(v) => (
            Some(choose_mapping(v, options)?),
            v.iter().filter(|x| !x.is_finite()).count(),
        ),
        Values::PerCorner(v) => {
            let flat: Vec<f64> = v.iter().flatten().copied().collect();
            let bad = flat.iter().filter(|x| !x.is_finite()).count();
            (Some(choose_mapping(&flat, options)?), bad)
        }
    };

    // Layout: the colour bar takes a panel on the right.
    let with_bar = options.colour_bar && has_values;
    let panel = if with_bar {
        colorbar::panel_width(w)
    } else {
        0
    };
    let viewport = Viewport {
        x0: 0.0,
        y0: 0.0,
        width: f64::from(w - panel),
        height: f64::from(h),
    };
    // Frame only the vertices that triangles use.
    let mut used = vec![false; scene.positions.len()];
    for tri in scene.triangles {
        for &v in tri {
            used[v as usize] = true;
        }
    }
    let framed: Vec<[f64; 3]> = scene
        .positions
        .iter()
        .zip(&used)
        .filter(|(_, u)| **u)
        .map(|(p, _)| *p)
        .collect();
    let camera = Camera::frame(&framed, options.view, options.projection, viewport, 0.05)?;
    let perspective = camera.is_perspective();
    let projected: Vec<Option<ScreenPoint>> =
        scene.positions.iter().map(|&p| camera.project(p)).collect();

    // Rasterise.
    let mut frame = Frame::new(w, h);
    let mut triangles_drawn = 0;
    let mut triangles_edge_on = 0;
    for (t, tri) in scene.triangles.iter().enumerate() {
        let s = tri.map(|v| projected[v as usize]);
        let (Some(a), Some(b), Some(c)) = (s[0], s[1], s[2]) else {
            continue;
        };
        if frame.rasterise_triangle(t as u32, [a, b, c], corner_values(scene, t), perspective) {
            triangles_drawn += 1;
        } else {
            triangles_edge_on += 1;
        }
    }

    // Shade.
    let [right, up, forward] = camera.axes();
    let light = normalize(add_scaled(
        add_scaled([-forward[0], -forward[1], -forward[2]], -0.35, right),
        0.45,
        up,
    ))
    .unwrap_or(forward);
    let face_light: Vec<(f64, f64)> = scene
        .triangles
        .iter()
        .map(|tri| {
            let [p0, p1, p2] = tri.map(|v| scene.positions[v as usize]);
            let centroid = [
                (p0[0] + p1[0] + p2[0]) / 3.0,
                (p0[1] + p1[1] + p2[1]) / 3.0,
                (p0[2] + p1[2] + p2[2]) / 3.0,
            ];
            let to_eye = camera.towards_eye(centroid);
            let Some(mut n) = normalize(cross(sub(p1, p0), sub(p2, p0))) else {
                return (1.0, 0.0);
            };
            if dot(n, to_eye) < 0.0 {
                n = n.map(|x| -x);
            }
            let diffuse = dot(n, light).max(0.0);
            let half = normalize(add_scaled(light, 1.0, to_eye)).unwrap_or(to_eye);
            let specular = dot(n, half).max(0.0).powi(40);
            (diffuse, specular)
        })
        .collect();
    let mut image = Image::new(w, h, WHITE);
    for y in 0..h {
        for x in 0..w {
            let i = (y * w + x) as usize;
            let face = frame.face[i];
            if face == NO_FACE {
                continue;
            }
            let base: [f64; 3] = match mapping {
                None => SURFACE_GREY.map(decode_srgb),
                Some(m) => {
                    let v = frame.value[i];
                    if v.is_finite() {
                        m.map.linear(m.parameter(v))
                    } else {
                        MISSING_GREY.map(decode_srgb)
                    }
                }
            };
            let colour = if options.shading {
                let (diffuse, specular) = face_light[face as usize];
                base.map(|c| encode_srgb(c * (0.25 + 0.75 * diffuse) + 0.08 * specular))
            } else {
                base.map(encode_srgb)
            };
            image.set_pixel(i64::from(x), i64::from(y), colour);
        }
    }

    // Line widths scale with the picture.
    let unit = f64::from(h.min(w)) / 768.0;
    let depth_tolerance = 0.004 * camera.scene_radius();

    // Isolines.
    let mut isoline_levels = Vec::new();
    if let (Some(m), true) = (mapping, options.isolines > 0) {
        let n = options.isolines;
        isoline_levels = (1..=n)
            .map(|k| m.lo + (m.hi - m.lo) * k as f64 / (n + 1) as f64)
            .collect();
        let mut layer = LineLayer::new(w as usize, h as usize);
        let test = DepthTest {
            tolerance: depth_tolerance,
            over_background: false,
            perspective,
        };
        for (t, tri) in scene.triangles.iter().enumerate() {
            let Some(vals) = corner_values(scene, t) else {
                continue;
            };
            if !vals.iter().all(|v| v.is_finite()) {
                continue;
            }
            let pts = tri.map(|v| scene.positions[v as usize]);
            let vmin = vals.iter().copied().fold(f64::INFINITY, f64::min);
            let vmax = vals.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            if vmin == vmax {
                continue;
            }
            // Only the levels near [vmin, vmax]: k with lo + k·step in range, 1 <= k <= n,
            // widened by one on each side against rounding; the exact test is below.
            let step = (m.hi - m.lo) / (n + 1) as f64;
            let k_lo = (((vmin - m.lo) / step).ceil() - 1.0).max(1.0);
            let k_hi = (((vmax - m.lo) / step).floor() + 1.0).min(n as f64);
            if k_lo > k_hi {
                continue;
            }
            for k in (k_lo as usize)..=(k_hi as usize) {
                let level = isoline_levels[k - 1];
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
                    layer.draw_segment(&frame, a, b, 0.8 * unit.max(1.0), test);
                }
            }
        }
        composite(&mut image, &layer, ISOLINE_INK, 0.85);
    }

    // Glyphs.
    if !scene.glyphs.is_empty() {
        let mut layer = LineLayer::new(w as usize, h as usize);
        let test = DepthTest {
            tolerance: depth_tolerance,
            over_background: true,
            perspective,
        };
        let radius = 0.9 * unit.max(1.0);
        for g in scene.glyphs {
            match g.shape {
                GlyphShape::Cross(axes) => {
                    for axis in axes {
                        if dot(axis, axis) == 0.0 {
                            continue;
                        }
                        let (p, q) = (
                            add_scaled(g.anchor, -1.0, axis),
                            add_scaled(g.anchor, 1.0, axis),
                        );
                        if let (Some(a), Some(b)) = (camera.project(p), camera.project(q)) {
                            layer.draw_segment(&frame, a, b, radius, test);
                        }
                    }
                }
                GlyphShape::Arrow(v) => {
                    let tip = add_scaled(g.anchor, 1.0, v);
                    let (Some(a), Some(b)) = (camera.project(g.anchor), camera.project(tip)) else {
                        continue;
                    };
                    layer.draw_segment(&frame, a, b, radius, test);
                    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
                    let len = (dx * dx + dy * dy).sqrt();
                    if len > 1e-9 {
                        let head = (0.35 * len).min(12.0 * unit.max(1.0));
                        let (ux, uy) = (dx / len, dy / len);
                        let (s, c) = 25f64.to_radians().sin_cos();
                        for sign in [-1.0, 1.0] {
                            let rx = c * ux - sign * s * uy;
                            let ry = sign * s * ux + c * uy;
                            let barb = [b[0] - head * rx, b[1] - head * ry, b[2]];
                            layer.draw_segment(&frame, barb, b, radius, test);
                        }
                    }
                }
            }
        }
        composite(&mut image, &layer, GLYPH_INK, 1.0);
    }

    // Colour bar.
    if let (Some(m), true) = (mapping, with_bar) {
        let layout = ColourBarLayout::for_image(w, h, panel);
        draw_colour_bar(
            &mut image,
            &layout,
            m.map,
            m.lo,
            m.hi,
            &|v| m.parameter(v),
            &options.title,
        );
    }

    Ok(Rendering {
        image,
        camera,
        report: RenderReport {
            value_range: mapping.map(|m| (m.lo, m.hi)),
            colour_map: mapping.map(|m| m.map),
            triangles_drawn,
            triangles_edge_on,
            non_finite_values,
            isoline_levels,
        },
    })
}

fn composite(image: &mut Image, layer: &LineLayer, ink: Rgb, opacity: f64) {
    let w = image.width() as usize;
    for (i, &c) in layer.coverage.iter().enumerate() {
        if c > 0.0 {
            image.blend_pixel((i % w) as i64, (i / w) as i64, ink, opacity * f64::from(c));
        }
    }
}

#[cfg(test)]
mod tests;
