//! Errors of the renderer.

use std::path::PathBuf;

/// Why a picture could not be drawn or written.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RenderError {
    /// The image size is zero or too large (more than [`MAX_IMAGE_SIDE`](super::MAX_IMAGE_SIDE)
    /// pixels on a side or [`MAX_PIXELS`](super::MAX_PIXELS) in all). Choose a size such as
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
    /// More isolines were requested than [`MAX_ISOLINES`](super::MAX_ISOLINES).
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
    /// The number of values does not match the number of vertices (per-vertex values) or of
    /// triangles (per-corner values).
    #[error("{found} {what} values were given, but the mesh has {expected}")]
    ValueCountMismatch {
        /// `"per-vertex"` or `"per-corner"`.
        what: &'static str,
        /// Number of values given.
        found: usize,
        /// Number of vertices or triangles.
        expected: usize,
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
    /// Writing the PNG file failed.
    #[error("cannot write {}: {source}", path.display())]
    Io {
        /// The file being written.
        path: PathBuf,
        /// The operating-system error.
        source: std::io::Error,
    },
    /// The PNG encoder failed.
    #[error("PNG encoding failed: {0}")]
    Png(#[from] png::EncodingError),
}
