//! A small software renderer for scalar fields on triangle meshes: colour maps, smooth or
//! flat shading, isolines, glyphs and a colour bar, written as PNG.
//!
//! It draws what it is given — positions, triangles, optional per-vertex or per-corner
//! values, optional normals, optional glyphs — and knows nothing about how they were
//! computed: a numeric crate (for example mesh-blend's evaluators of the nearly smooth
//! surface) computes the numbers, this crate makes the picture. Everything runs on the CPU in
//! plain `f64` with no system dependency, and the same input gives the same bytes.
//!
//! # How a picture is made
//!
//! [`render`] draws a [`Scene`] with [`RenderOptions`] into a [`Rendering`] (the [`Image`],
//! the [`Camera`] used and a [`RenderReport`]):
//!
//! 1. a [`Camera`] frames the bounding box of the mesh from a [`View`] (azimuth, elevation,
//!    up axis; see [`camera`] for the conventions), in perspective or orthographic
//!    [`Projection`];
//! 2. triangles are rasterised with a z-buffer and perspective-correct barycentric
//!    interpolation of the values;
//! 3. values are colour-mapped ([`ColourMap`]): viridis for one-signed data, RdBu reversed
//!    (blue–white–red) centred at 0 when the range has both signs
//!    ([`ColourMapChoice::Auto`]);
//! 4. each pixel is shaded with Lambert and Blinn terms under a head light. With
//!    [`Normals::Faces`] the normal is the triangle's own (flat shading: the facets show); with
//!    [`Normals::PerVertex`] or [`Normals::PerCorner`] it is the corner normals interpolated
//!    at the pixel and normalised (Phong shading), so a fine tessellation of a smooth surface
//!    drawn with the surface's normals looks smooth. Shading is two-sided;
//! 5. isolines at `N` evenly spaced levels are traced per triangle (the exact level sets of
//!    the linear interpolant), and glyphs (crosses, arrows) are drawn as depth-tested
//!    anti-aliased lines;
//! 6. a colour bar with tick labels in a built-in bitmap font ([`font`]) is drawn at the right.
//!
//! The background is [`WHITE`]. [`side_by_side`] puts several pictures in one figure with a
//! title above each.
//!
//! # Example
//!
//! An octahedron, coloured by height and shaded with the normals of its circumscribed
//! sphere:
//!
//! ```
//! use dg_render::{Normals, RenderOptions, Scene, Values, View, UpAxis, WHITE, render};
//!
//! let positions = [
//!     [1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0],
//!     [0.0, -1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, -1.0],
//! ];
//! let triangles = [
//!     [0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4],
//!     [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5],
//! ];
//! let height: Vec<f64> = positions.iter().map(|p| p[2]).collect();
//! let scene = Scene::new(&positions, &triangles)
//!     .with_values(Values::PerVertex(&height))
//!     .with_normals(Normals::PerVertex(&positions)); // unit sphere: normal = position
//! let options = RenderOptions::default()
//!     .with_size(200, 150)
//!     .with_view(View::new(30.0, 20.0, UpAxis::Z))
//!     .with_title("z");
//! let picture = render(&scene, &options)?;
//!
//! let image = &picture.image;
//! assert_eq!((image.width(), image.height()), (200, 150));
//! assert_eq!(image.pixel(0, 0), WHITE); // the background
//! // The mesh is framed in the part left of the colour bar; its centre shows the surface.
//! let (cx, cy) = (picture.camera.project([0.0; 3]).unwrap()[0] as u32, 75);
//! assert_ne!(image.pixel(cx, cy), WHITE);
//! assert!(picture.triangle_at(cx, cy).is_some());
//! // Heights from −1 to 1 have both signs: the diverging map, symmetric about 0.
//! assert_eq!(picture.report.value_range, Some((-1.0, 1.0)));
//! assert_eq!(picture.report.colour_map, Some(dg_render::ColourMap::Diverging));
//!
//! let mut png = Vec::new();
//! image.encode_png(&mut png)?;
//! assert_eq!(&png[1..4], b"PNG");
//! # Ok::<(), dg_render::RenderError>(())
//! ```
//!
//! # Errors and limits
//!
//! Input that cannot be drawn is a [`RenderError`]: no triangles, an index out of range, a
//! non-finite position or glyph, a slice of the wrong length, a zero or oversized image
//! ([`MAX_IMAGE_SIDE`], [`MAX_PIXELS`]), a bad colour range or view. Non-finite values are
//! drawn in [`MISSING_GREY`] and zero or non-finite normals fall back to flat shading; both
//! are counted in the report. Nothing a caller passes makes the renderer panic, except
//! [`Image::pixel`] outside the image (a documented contract).
//!
//! Rendering is single-threaded: a 1024×768 picture of 150 000 triangles takes a fraction of
//! a second, small beside computing what it shows.
#![deny(missing_docs)]

pub mod camera;
pub mod colorbar;
pub mod colormap;
mod error;
mod figure;
pub mod font;
mod glyphs;
pub mod image;
mod isolines;
mod mapping;
mod options;
mod raster;
mod render;
mod scene;
mod shading;
mod vector;

pub use camera::{Camera, Projection, UpAxis, View, Viewport};
pub use colormap::ColourMap;
pub use error::RenderError;
pub use figure::side_by_side;
pub use glyphs::{Glyph, GlyphShape, scale_arrows};
pub use image::{Image, Rgb, WHITE};
pub use options::{ColourMapChoice, RenderOptions};
pub use render::{RenderReport, Rendering, render};
pub use scene::{Normals, Scene, Values};

/// Largest supported image side in pixels.
pub const MAX_IMAGE_SIDE: u32 = 8192;
/// Largest supported number of pixels (4096 × 4096): the buffers take about 40 bytes a pixel.
pub const MAX_PIXELS: u64 = 1 << 24;
/// Relative size below which a value of the other sign counts as round-off when the colour map
/// is chosen automatically: `1e-9` of the largest magnitude (far above `f64` rounding of
/// computed fields, far below any meaningful signed value).
pub const SIGN_NOISE: f64 = 1e-9;
/// Largest supported number of isolines.
pub const MAX_ISOLINES: usize = 1000;
/// Colour of the surface where there are no values.
pub const SURFACE_GREY: Rgb = [190, 190, 190];
/// Colour of the surface where the value is not finite.
pub const MISSING_GREY: Rgb = [128, 128, 128];

/// The example of the crate's README, compiled and run as a doctest.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctest;
