//! The error type of the mesh readers and writers.

use std::fmt;

/// Where in a file an error was found.
///
/// Text formats (OBJ, OFF, ASCII STL, ASCII PLY and every PLY header) report 1-based line
/// numbers; binary formats report the 0-based index of the element instance being read, or a
/// byte offset for data that belongs to no element.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum Location {
    /// A 1-based line number of a text file.
    Line(usize),
    /// The 0-based index of an element instance in a binary body, e.g. `face 17`.
    Element {
        /// The element name (`vertex`, `face`, `facet`, or a PLY element name).
        element: String,
        /// The 0-based index of the instance.
        index: usize,
    },
    /// A 0-based byte offset into the file.
    Byte(usize),
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Location::Line(line) => write!(f, "line {line}"),
            Location::Element { element, index } => write!(f, "{element} {index}"),
            Location::Byte(offset) => write!(f, "byte {offset}"),
        }
    }
}

/// Everything that can go wrong while reading or writing a mesh file.
///
/// Every variant names the file (`<memory>` for in-memory readers, `<writer>` for writers given a
/// bare `std::io::Write`) and, where it applies, the [`Location`] and what was expected there.
/// Reading never panics and never returns a silently truncated mesh: any of these errors is
/// returned instead.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum IoError {
    /// The operating system failed to open, read or write the file. Check the path and
    /// permissions.
    #[error("{file}: {source}")]
    Io {
        /// The file being read or written.
        file: String,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },
    /// The file extension is not one of `obj`, `ply`, `off`, `stl` (any case; writers accept only
    /// `obj` and `ply`). Rename the file or call the per-format function.
    #[error("{file}: unsupported file extension {extension:?} (expected {expected})")]
    UnknownFormat {
        /// The file.
        file: String,
        /// The extension found (empty when there is none).
        extension: String,
        /// The extensions accepted.
        expected: &'static str,
    },
    /// The file holds no mesh data at all (zero bytes, or only blanks and comments).
    #[error("{file}: the file is empty (no vertices and no faces)")]
    Empty {
        /// The file.
        file: String,
    },
    /// A token or header line is not what the format requires at that place.
    #[error("{file}, {at}: expected {expected}, found {found:?}")]
    Malformed {
        /// The file.
        file: String,
        /// Where.
        at: Location,
        /// What the format requires there.
        expected: String,
        /// What was found (at most a few dozen characters of it).
        found: String,
    },
    /// The file ends before all declared data was read (fewer vertices or faces than declared,
    /// a binary body cut short, a missing `end_header` or `endsolid`). Also returned straight
    /// away, without allocating, when a declared count cannot possibly fit in the bytes left.
    #[error("{file}, {at}: the file ends early: expected {expected}")]
    Truncated {
        /// The file.
        file: String,
        /// Where the missing data should have been.
        at: Location,
        /// What was still expected.
        expected: String,
    },
    /// There is data after the last declared element (more vertices or faces than the header
    /// declares, or garbage after the mesh). Trailing whitespace and comments are accepted.
    #[error("{file}, {at}: unexpected data after the declared mesh: {found:?}")]
    TrailingData {
        /// The file.
        file: String,
        /// Where the extra data starts.
        at: Location,
        /// The start of the extra data.
        found: String,
    },
    /// A binary STL file whose size is not `84 + 50·n` bytes for the triangle count `n` in its
    /// header, and which is not an ASCII STL either.
    #[error(
        "{file}: binary STL declares {declared} triangles, which needs {expected_bytes} bytes, \
         but the file has {actual_bytes} bytes (and it is not an ASCII STL)"
    )]
    SizeMismatch {
        /// The file.
        file: String,
        /// The triangle count in the header.
        declared: u64,
        /// `84 + 50·declared`.
        expected_bytes: u64,
        /// The actual file size.
        actual_bytes: u64,
    },
    /// A face refers to a vertex that does not exist: a negative index (other than an OBJ
    /// relative index that resolves to an existing vertex), OBJ index 0, or an index past the
    /// last vertex. `index` is the value as written in the file.
    #[error(
        "{file}, {at}: vertex index {index} is out of range (the file has {n_vertices} vertices)"
    )]
    IndexOutOfRange {
        /// The file.
        file: String,
        /// The face.
        at: Location,
        /// The index as written in the file.
        index: i64,
        /// The number of vertices available.
        n_vertices: usize,
    },
    /// A vertex coordinate is NaN or infinite, or overflows the scalar type (e.g. `1e300` read
    /// as `f32`).
    #[error("{file}, {at}: {}", non_finite_text(at, *vertex, *value))]
    NonFiniteCoordinate {
        /// The file.
        file: String,
        /// Where the vertex is.
        at: Location,
        /// The 0-based vertex index.
        vertex: usize,
        /// The coordinate as read (as `f64`).
        value: f64,
    },
    /// A valid file uses a feature this library does not read (binary OFF, 4D or n-D OFF,
    /// floating-point PLY list counts, a PLY version other than 1.0, more than `u32::MAX`
    /// vertices).
    #[error("{file}, {at}: unsupported: {what}")]
    Unsupported {
        /// The file.
        file: String,
        /// Where.
        at: Location,
        /// What is not supported.
        what: String,
    },
    /// The file was read completely but the triangles do not form a valid mesh (see
    /// [`crate::MeshError`]: repeated index, non-manifold edge or vertex, inconsistent
    /// orientation, …). Use [`crate::io::parse_mesh_bytes`] to get the raw arrays anyway.
    #[error("{file}: invalid mesh: {source}")]
    InvalidMesh {
        /// The file.
        file: String,
        /// The validation error.
        #[source]
        source: crate::MeshError,
    },
    /// The file was read but its polygons could not be repaired (or triangulated): see
    /// [`crate::RepairError`].
    #[error("{file}: {source}")]
    Repair {
        /// The file.
        file: String,
        /// The repair error.
        #[source]
        source: crate::RepairError,
    },
    /// A writer was given a per-vertex attribute it cannot store: wrong length, a name that is
    /// not a valid PLY identifier or clashes with another property, or scalars for OBJ (which
    /// has no place for them).
    #[error("{file}: cannot write vertex attribute {name:?}: {reason}")]
    InvalidAttribute {
        /// The file.
        file: String,
        /// The attribute name (`colours` for colours).
        name: String,
        /// Why it cannot be written.
        reason: String,
    },
}

impl IoError {
    /// The file the error is about (`<memory>` for the in-memory readers, `<writer>` for writers
    /// given a bare `Write`).
    pub fn file(&self) -> &str {
        match self {
            IoError::Io { file, .. }
            | IoError::UnknownFormat { file, .. }
            | IoError::Empty { file }
            | IoError::Malformed { file, .. }
            | IoError::Truncated { file, .. }
            | IoError::TrailingData { file, .. }
            | IoError::SizeMismatch { file, .. }
            | IoError::IndexOutOfRange { file, .. }
            | IoError::NonFiniteCoordinate { file, .. }
            | IoError::Unsupported { file, .. }
            | IoError::InvalidMesh { file, .. }
            | IoError::Repair { file, .. }
            | IoError::InvalidAttribute { file, .. } => file,
        }
    }

    /// Where in the file the error is, when it is at one place.
    ///
    /// ```
    /// use dg_mesh::io::{Format, IoError, Location, parse_mesh_bytes};
    /// let err = parse_mesh_bytes::<f64>(b"v 0 0 0\nv 1 0 x\n", Format::Obj, "a.obj").unwrap_err();
    /// assert_eq!(err.file(), "a.obj");
    /// assert_eq!(err.location(), Some(&Location::Line(2)));
    /// ```
    pub fn location(&self) -> Option<&Location> {
        match self {
            IoError::Malformed { at, .. }
            | IoError::Truncated { at, .. }
            | IoError::TrailingData { at, .. }
            | IoError::IndexOutOfRange { at, .. }
            | IoError::NonFiniteCoordinate { at, .. }
            | IoError::Unsupported { at, .. } => Some(at),
            _ => None,
        }
    }
}

/// "non-finite coordinate inf", naming the vertex unless the location already does.
fn non_finite_text(at: &Location, vertex: usize, value: f64) -> String {
    match at {
        Location::Element { element, index } if element == "vertex" && *index == vertex => {
            format!("non-finite coordinate ({value})")
        }
        _ => format!("vertex {vertex} has a non-finite coordinate ({value})"),
    }
}

/// Shortens a token for an error message: at most 40 bytes, lossily decoded.
pub(crate) fn snippet(bytes: &[u8]) -> String {
    const MAX: usize = 40;
    if bytes.len() <= MAX {
        String::from_utf8_lossy(bytes).into_owned()
    } else {
        let mut s = String::from_utf8_lossy(&bytes[..MAX]).into_owned();
        s.push('…');
        s
    }
}
