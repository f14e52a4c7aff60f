//! The pipeline of [`render`]: frame, rasterise, colour and shade, isolines, glyphs, colour
//! bar.

use crate::camera::{Camera, Viewport};
use crate::colorbar::{self, ColourBarLayout, draw_colour_bar};
use crate::colormap::{ColourMap, decode_srgb, encode_srgb};
use crate::image::{Image, Rgb, WHITE};
use crate::mapping::Mapping;
use crate::options::RenderOptions;
use crate::raster::{DepthTest, Frame, LineLayer, NO_FACE, ScreenPoint};
use crate::scene::{Scene, Values};
use crate::shading::Shader;
use crate::{
    MAX_IMAGE_SIDE, MAX_ISOLINES, MAX_PIXELS, MISSING_GREY, RenderError, SURFACE_GREY, glyphs,
    isolines,
};

const ISOLINE_INK: Rgb = [25, 25, 25];
const GLYPH_INK: Rgb = [10, 10, 10];
/// Relative margin around the framed mesh.
const MARGIN: f64 = 0.05;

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
    /// drawn in [`MISSING_GREY`].
    pub non_finite_values: usize,
    /// Triangles whose given normals include a zero or non-finite one: they are shaded with
    /// their face normal instead.
    pub flat_shaded_triangles: usize,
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
    /// The nearest triangle at every pixel, row-major; [`NO_FACE`] for none.
    triangles: Vec<u32>,
}

impl Rendering {
    /// The index of the triangle seen at pixel `(x, y)`, or `None` for the background (and
    /// for pixels outside the image).
    pub fn triangle_at(&self, x: u32, y: u32) -> Option<usize> {
        let (w, h) = (self.image.width(), self.image.height());
        if x >= w || y >= h {
            return None;
        }
        let t = self.triangles[y as usize * w as usize + x as usize];
        (t != NO_FACE).then_some(t as usize)
    }
}

fn validate_options(options: &RenderOptions) -> Result<(), RenderError> {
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
    Ok(())
}

/// Draws `scene` into a picture, as described in the [crate docs](crate).
///
/// # Errors
/// For invalid input: [`RenderError::BadImageSize`], [`RenderError::TooManyIsolines`],
/// [`RenderError::EmptyMesh`], [`RenderError::VertexOutOfRange`],
/// [`RenderError::NonFinitePosition`], [`RenderError::LengthMismatch`],
/// [`RenderError::NonFiniteGlyph`], [`RenderError::BadRange`], [`RenderError::BadView`] or
/// [`RenderError::BadFieldOfView`]. Non-finite *values* are not an error: they are drawn grey
/// and counted in [`RenderReport::non_finite_values`]; unusable normals are counted in
/// [`RenderReport::flat_shaded_triangles`].
///
/// # Example
/// ```
/// use dg_render::{RenderOptions, Scene, Values, render};
/// let positions = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
/// let values = [0.0, 1.0, 2.0];
/// let scene = Scene::new(&positions, &[[0, 1, 2]]).with_values(Values::PerVertex(&values));
/// let out = render(&scene, &RenderOptions::default().with_size(160, 120))?;
/// assert_eq!((out.image.width(), out.image.height()), (160, 120));
/// assert_eq!(out.image.pixel(0, 0), [255, 255, 255]); // white background
/// assert_eq!(out.report.value_range, Some((0.0, 2.0)));
/// # Ok::<(), dg_render::RenderError>(())
/// ```
pub fn render(scene: &Scene, options: &RenderOptions) -> Result<Rendering, RenderError> {
    validate_options(options)?;
    scene.validate()?;
    let (w, h) = (options.width, options.height);

    let (mapping, non_finite_values) = match scene.values {
        Values::None => (None, 0),
        Values::PerVertex(v) => (
            Some(Mapping::choose(v, options)?),
            v.iter().filter(|x| !x.is_finite()).count(),
        ),
        Values::PerCorner(v) => {
            let flat: Vec<f64> = v.iter().flatten().copied().collect();
            let bad = flat.iter().filter(|x| !x.is_finite()).count();
            (Some(Mapping::choose(&flat, options)?), bad)
        }
    };

    // The colour bar takes a panel on the right.
    let with_bar = options.colour_bar && mapping.is_some();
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
        .filter_map(|(p, u)| u.then_some(*p))
        .collect();
    let camera = Camera::frame(&framed, options.view, options.projection, viewport, MARGIN)?;
    let perspective = camera.is_perspective();
    let projected: Vec<Option<ScreenPoint>> =
        scene.positions.iter().map(|&p| camera.project(p)).collect();

    let mut frame = Frame::new(w, h);
    let mut triangles_drawn = 0;
    let mut triangles_edge_on = 0;
    for (t, tri) in scene.triangles.iter().enumerate() {
        let [Some(a), Some(b), Some(c)] = tri.map(|v| projected[v as usize]) else {
            continue;
        };
        let values = scene.corner_values(t);
        if frame.rasterise_triangle(t as u32, [a, b, c], values, perspective) {
            triangles_drawn += 1;
        } else {
            triangles_edge_on += 1;
        }
    }

    let shader = Shader::new(scene, &camera);
    let mut image = Image::new(w, h, WHITE);
    for (i, &face) in frame.face.iter().enumerate() {
        if face == NO_FACE {
            continue;
        }
        let base: [f64; 3] = match mapping {
            None => SURFACE_GREY.map(decode_srgb),
            Some(m) if frame.value[i].is_finite() => m.map.linear(m.parameter(frame.value[i])),
            Some(_) => MISSING_GREY.map(decode_srgb),
        };
        let colour = if options.shading {
            let [m1, m2] = frame.bary[i].map(f64::from);
            let (lit, highlight) = shader.light(face as usize, [1.0 - m1 - m2, m1, m2]);
            base.map(|c| encode_srgb(c * lit + highlight))
        } else {
            base.map(encode_srgb)
        };
        image.set_pixel((i % w as usize) as i64, (i / w as usize) as i64, colour);
    }

    // Line widths scale with the picture.
    let unit = (f64::from(h.min(w)) / 768.0).max(1.0);
    // Lines on the surface pass the depth test within a small fraction of the scene's size.
    let depth_test = |over_background| DepthTest {
        tolerance: 0.004 * camera.scene_radius(),
        over_background,
        perspective,
    };

    let mut isoline_levels = Vec::new();
    if let (Some(m), true) = (mapping, options.isolines > 0) {
        isoline_levels = isolines::levels(&m, options.isolines);
        let mut layer = LineLayer::new(w as usize, h as usize);
        isolines::trace(
            scene,
            &camera,
            &frame,
            &isoline_levels,
            (m.lo, m.hi),
            0.8 * unit,
            depth_test(false),
            &mut layer,
        );
        composite(&mut image, &layer, ISOLINE_INK, 0.85);
    }

    if !scene.glyphs.is_empty() {
        let mut layer = LineLayer::new(w as usize, h as usize);
        glyphs::draw(
            scene.glyphs,
            &camera,
            &frame,
            0.9 * unit,
            12.0 * unit,
            depth_test(true),
            &mut layer,
        );
        composite(&mut image, &layer, GLYPH_INK, 1.0);
    }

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

    let flat_shaded_triangles = shader.flat_fallbacks;
    Ok(Rendering {
        image,
        camera,
        report: RenderReport {
            value_range: mapping.map(|m| (m.lo, m.hi)),
            colour_map: mapping.map(|m| m.map),
            triangles_drawn,
            triangles_edge_on,
            non_finite_values,
            flat_shaded_triangles,
            isoline_levels,
        },
        triangles: frame.face,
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
