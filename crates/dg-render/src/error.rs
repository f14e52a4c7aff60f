//! Errors of the renderer.

use std::path::PathBuf;

/// Why a picture could not be drawn or written.
///
/// Non-finite *values* and *normals* are not errors: they are drawn grey or flat-shaded and
/// counted in the [`RenderReport`](crate::RenderReport).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RenderError {
    /// The image size is zero or too large (more than [`MAX_IMAGE_SIDE`](crate::MAX_IMAGE_SIDE)
    /// pixels on a side or [`MAX_PIXELS`](crate::MAX_PIXELS) in all). Choose a size such as
    /// 1024×768.
    #[error(
        "image size {width}x{height} is not supported (each side 1..={max}, at most {max_pixels} pixels)"
    )]
    BadImageSize {
        /// Requested width in pixels.
        width: u32,
        /// Requested height in pixels.
        height: u32,
        /// Largest supported side.
        max: u32,
        /// Largest supported pixel count.
        max_pixels: u64,
    },
    /// More isolines were requested than [`MAX_ISOLINES`](crate::MAX_ISOLINES).
    #[error("{requested} isolines requested, at most {max} are supported")]
    TooManyIsolines {
        /// Requested count.
        requested: usize,
        /// Largest supported count.
        max: usize,
    },
    /// The scene has no triangle to draw.
    #[error("the mesh has no triangles to draw")]
    EmptyMesh,
    /// A triangle refers to a vertex that does not exist.
    #[error(
        "triangle {triangle} refers to vertex {vertex}, but there are only {n_vertices} vertices"
    )]
    VertexOutOfRange {
        /// Index of the triangle.
        triangle: usize,
        /// The offending vertex index.
        vertex: u32,
        /// Number of vertices in the scene.
        n_vertices: usize,
    },
    /// A vertex position has a NaN or infinite coordinate.
    #[error("vertex {vertex} has a non-finite coordinate")]
    NonFinitePosition {
        /// Index of the vertex.
        vertex: usize,
    },
    /// A slice of the scene has the wrong length: per-vertex values or normals need one entry
    /// per vertex, per-corner ones one entry per triangle.
    #[error("{found} {what} were given, but the mesh needs {expected}")]
    LengthMismatch {
        /// What was given, e.g. `"per-vertex values"` or `"per-corner normals"`.
        what: &'static str,
        /// The required length (vertices or triangles).
        expected: usize,
        /// The length given.
        found: usize,
    },
    /// A glyph has a NaN or infinite anchor or axis.
    #[error("glyph {glyph} has a non-finite coordinate")]
    NonFiniteGlyph {
        /// Index of the glyph.
        glyph: usize,
    },
    /// The requested colour range is empty, reversed or not finite.
    #[error("colour range [{lo}, {hi}] is not a finite increasing interval")]
    BadRange {
        /// Lower end.
        lo: f64,
        /// Upper end.
        hi: f64,
    },
    /// The view angles are not finite.
    #[error("view angles ({azimuth}, {elevation}) are not finite")]
    BadView {
        /// Azimuth in degrees.
        azimuth: f64,
        /// Elevation in degrees.
        elevation: f64,
    },
    /// The perspective field of view is not in `(0, 120]` degrees.
    #[error("field of view {fov_deg} degrees is not in (0, 120]")]
    BadFieldOfView {
        /// The requested angle in degrees.
        fov_deg: f64,
    },
    /// A camera was asked to frame a viewport that is not finite, has no area, or a margin
    /// outside `[0, ½)`.
    #[error("the viewport or margin cannot hold a picture")]
    BadViewport,
    /// Writing the PNG file failed.
    #[error("cannot write {}", path.display())]
    Io {
        /// The file being written.
        path: PathBuf,
        /// The operating-system error.
        source: std::io::Error,
    },
    /// The PNG encoder failed.
    #[error("PNG encoding failed")]
    Png(#[from] png::EncodingError),
}
