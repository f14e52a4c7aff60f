//! Helpers shared by every reader: vertex checks, index resolution, fan triangulation, capacity
//! caps.

use dg_core::{Real, Vector3, lit, to_f64};

use super::error::{IoError, Location};
use super::{LoadReport, LoadedSoup, VertexProperty};
use crate::PolygonSoup;

/// Converts a vertex read as `f64` to `T`, rejecting NaN, infinities and values that overflow `T`.
#[inline]
pub(crate) fn make_vertex<T: Real>(
    xyz: [f64; 3],
    vertex: usize,
    file: &str,
    at: impl Fn() -> Location,
) -> Result<Vector3<T>, IoError> {
    let p = Vector3::new(lit::<T>(xyz[0]), lit::<T>(xyz[1]), lit::<T>(xyz[2]));
    for k in 0..3 {
        if !xyz[k].is_finite() || !to_f64(p[k]).is_finite() {
            return Err(IoError::NonFiniteCoordinate {
                file: file.to_owned(),
                at: at(),
                vertex,
                value: xyz[k],
            });
        }
    }
    Ok(p)
}

/// Checks a 0-based vertex index against the vertex count and narrows it to `u32`.
///
/// `written` is the index as it appears in the file (for OBJ, the 1-based or relative value).
#[inline]
pub(crate) fn check_index(
    index: i64,
    written: i64,
    n_vertices: usize,
    file: &str,
    at: impl Fn() -> Location,
) -> Result<u32, IoError> {
    match usize::try_from(index) {
        Ok(i) if i < n_vertices => Ok(i as u32),
        _ => Err(IoError::IndexOutOfRange {
            file: file.to_owned(),
            at: at(),
            index: written,
            n_vertices,
        }),
    }
}

/// What a parser produces: positions, polygons (flat), vertex properties, the load report.
pub(crate) struct Parsed<T> {
    pub(crate) positions: Vec<Vector3<T>>,
    pub(crate) offsets: Vec<usize>,
    pub(crate) indices: Vec<u32>,
    pub(crate) vertex_properties: Vec<VertexProperty>,
    pub(crate) report: LoadReport,
}

impl<T: Real> Parsed<T> {
    pub(crate) fn new(report: LoadReport) -> Self {
        Parsed {
            positions: Vec::new(),
            offsets: vec![0],
            indices: Vec::new(),
            vertex_properties: Vec::new(),
            report,
        }
    }

    /// Reserves room for `n` polygons (of three corners).
    pub(crate) fn reserve_faces(&mut self, n: usize) {
        self.offsets.reserve(n);
        self.indices.reserve(3 * n);
    }

    /// Appends a polygon with at least three corners, counting it in
    /// [`LoadReport::polygons_triangulated`] when it has more than three.
    #[inline]
    pub(crate) fn push_polygon(&mut self, polygon: &[u32]) {
        debug_assert!(polygon.len() >= 3);
        self.indices.extend_from_slice(polygon);
        self.offsets.push(self.indices.len());
        if polygon.len() > 3 {
            self.report.polygons_triangulated += 1;
        }
    }

    /// Whether no polygon was read.
    pub(crate) fn has_no_faces(&self) -> bool {
        self.offsets.len() == 1
    }

    /// The soup and its extras.
    pub(crate) fn into_soup(self) -> LoadedSoup<T> {
        LoadedSoup {
            soup: PolygonSoup::from_parts(self.positions, self.offsets, self.indices),
            vertex_properties: self.vertex_properties,
            report: self.report,
        }
    }

    /// The triangles, polygons triangulated inside themselves (fan when convex).
    #[cfg(test)]
    pub(crate) fn into_raw(self, file: &str) -> Result<crate::io::RawMesh<T>, IoError> {
        self.into_soup().into_raw(file)
    }
}

/// The capacity to reserve for `declared` items when each needs at least `min_bytes` of the
/// `remaining` bytes: never more than the input could possibly hold.
#[inline]
pub(crate) fn capped_capacity(declared: u64, remaining: usize, min_bytes: usize) -> usize {
    let possible = remaining / min_bytes.max(1);
    usize::try_from(declared).map_or(possible, |d| d.min(possible))
}

/// The largest vertex count a mesh with `u32` indices can hold.
pub(crate) const MAX_VERTICES: u64 = u32::MAX as u64;

/// The error for a declared vertex count larger than [`MAX_VERTICES`].
pub(crate) fn too_many_vertices(file: &str, at: Location, declared: u64) -> IoError {
    IoError::Unsupported {
        file: file.to_owned(),
        at,
        what: format!("{declared} vertices (at most {MAX_VERTICES} fit in u32 indices)"),
    }
}

/// A `Malformed` error.
pub(crate) fn malformed(
    file: &str,
    at: Location,
    expected: impl Into<String>,
    found: &[u8],
) -> IoError {
    IoError::Malformed {
        file: file.to_owned(),
        at,
        expected: expected.into(),
        found: super::error::snippet(found),
    }
}

/// A `Truncated` error.
pub(crate) fn truncated(file: &str, at: Location, expected: impl Into<String>) -> IoError {
    IoError::Truncated {
        file: file.to_owned(),
        at,
        expected: expected.into(),
    }
}

/// A `TrailingData` error.
pub(crate) fn trailing(file: &str, at: Location, found: &[u8]) -> IoError {
    IoError::TrailingData {
        file: file.to_owned(),
        at,
        found: super::error::snippet(found),
    }
}
