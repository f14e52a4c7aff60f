//! Mesh file formats: read OBJ, PLY, OFF and STL; write OBJ and PLY.
//!
//! # Reading
//! [`read_mesh`] picks the format from the file extension (`obj`, `ply`, `off`, `stl`, any
//! case), reads the whole file, parses it and validates the triangles with
//! [`TriMesh::try_new`]. The per-format readers [`read_obj`], [`read_ply`], [`read_off`] and
//! [`read_stl`] take any [`Read`] (a `&[u8]` or a `File`; it is read to the end), and [`parse_mesh_bytes`] returns the raw
//! arrays without validation, for repairing a mesh that [`TriMesh::try_new`] refuses.
//!
//! | format | encodings | what is read | what is ignored (and reported) |
//! |---|---|---|---|
//! | OBJ | text | `v`, `f` (`i`, `i/j`, `i/j/k`, `i//k`, negative = relative) | every other statement |
//! | PLY | ASCII, binary LE/BE | `vertex` `x y z` (any numeric type), other vertex scalars as columns, `face` `vertex_indices` (any integer types) | other properties and elements |
//! | OFF | text | `[ST][C][N]OFF`, counts, positions, faces | colours, normals, texture coordinates |
//! | STL | ASCII, binary | triangles; equal corners welded into one vertex | normals, attributes |
//!
//! Polygons with more than three corners are triangulated inside themselves (a fan when convex,
//! ear clipping otherwise; see [`mod@crate::repair`]) and counted in
//! [`LoadReport::polygons_triangulated`]. [`read_polygon_soup`] and
//! [`parse_polygon_soup_bytes`] return the polygons as read ([`LoadedSoup`]), and
//! [`read_mesh_repaired`] repairs them into a manifold mesh ([`crate::repair()`]).
//!
//! Text formats accept `\n`, `\r\n` and lone `\r` line ends and a UTF-8 byte-order mark; a
//! file that is not text (UTF-16, binary data) is refused with a message that says so. So does
//! a PLY header, ASCII or binary: its `ply` line fixes the line end of the header, and a binary
//! body starts right after the terminator of `end_header` (`\r\n` counts as one). Coordinates are parsed as `f64` (correctly rounded for
//! text, exact for binary) and converted to `T`, so binary `float`/`double` data and shortest
//! round-trip decimals come back bit-exact.
//!
//! Reading never panics and never returns a silently truncated mesh. A malformed file gives an
//! [`IoError`] that names the file, the line (text) or element index (binary), and what was
//! expected there. Declared counts are never trusted for allocation: a header that declares more
//! elements than the remaining bytes can hold fails with [`IoError::Truncated`] before allocating.
//!
//! # Writing
//! [`write_mesh`] picks OBJ or PLY from the extension and writes through
//! [`write_atomically`] (temporary file beside the target, then rename: a failed write leaves
//! the old file intact); [`write_obj`] and [`write_ply`] write to any [`Write`].
//! [`is_same_file`] tells whether an output path is one of the inputs. [`WriteOptions`] selects the PLY encoding (ASCII, binary little or big endian),
//! `double` or `float` positions, per-vertex RGB colours (`uchar red green blue`) and named
//! per-vertex scalar properties (`float` or `double`, PLY only), in the standard header layout
//! that MeshLab and trimesh read.
//!
//! # Example
//! ```
//! use dg_mesh::io::{Encoding, WriteOptions, read_obj, read_ply, write_ply};
//!
//! // A unit square as one OBJ polygon: fan-triangulated on reading.
//! let obj = b"v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1 4//1\n";
//! let loaded = read_obj::<f64>(&obj[..])?;
//! assert_eq!(loaded.mesh.n_faces(), 2);
//! assert_eq!(loaded.report.polygons_triangulated, 1);
//! assert_eq!(loaded.report.ignored_lines, 1); // the `vn` line
//!
//! // Write it as ASCII PLY with a per-vertex scalar, read it back.
//! let height = [0.0, 0.25, 0.5, 0.75];
//! let options = WriteOptions::new().encoding(Encoding::Ascii).scalar_f64("height", &height);
//! let mut file = Vec::new();
//! write_ply(&mut file, &loaded.mesh, &options)?;
//! let back = read_ply::<f64>(&file[..])?;
//! assert_eq!(back.mesh.positions(), loaded.mesh.positions());
//! assert_eq!(back.mesh.faces(), loaded.mesh.faces());
//! assert_eq!(back.vertex_property("height"), Some(&height[..]));
//! # Ok::<(), dg_mesh::io::IoError>(())
//! ```

mod atomic;
mod common;
mod error;
mod obj;
mod off;
mod ply;
mod stl;
mod text;
mod write;

use std::fs;
use std::io::{BufWriter, Read, Write};
use std::path::Path;

use dg_core::{Real, Vector3};

use crate::TriMesh;
use crate::repair::{self, PolygonSoup, RepairOptions, Repaired};

pub use atomic::{is_same_file, write_atomically};
pub use error::{IoError, Location};
pub use write::{Precision, ScalarValues, VertexScalar, WriteOptions};

/// The name used in errors of the in-memory readers.
const MEMORY: &str = "<memory>";
/// The name used in errors of writers given a bare `Write`.
const WRITER: &str = "<writer>";

/// A mesh file format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Format {
    /// Wavefront OBJ.
    Obj,
    /// Stanford PLY.
    Ply,
    /// Object File Format.
    Off,
    /// Stereolithography.
    Stl,
}

impl Format {
    /// The format named by a file extension (`obj`, `ply`, `off`, `stl`, any case).
    ///
    /// ```
    /// use dg_mesh::io::Format;
    /// assert_eq!(Format::from_extension("PLY"), Some(Format::Ply));
    /// assert_eq!(Format::from_extension("txt"), None);
    /// ```
    pub fn from_extension(extension: &str) -> Option<Format> {
        match extension.to_ascii_lowercase().as_str() {
            "obj" => Some(Format::Obj),
            "ply" => Some(Format::Ply),
            "off" => Some(Format::Off),
            "stl" => Some(Format::Stl),
            _ => None,
        }
    }

    /// The format of a path, from its extension.
    ///
    /// # Errors
    /// [`IoError::UnknownFormat`] when the extension is missing or not one of the four.
    pub fn from_path(path: &Path) -> Result<Format, IoError> {
        let extension = path
            .extension()
            .map(|e| e.to_string_lossy().into_owned())
            .unwrap_or_default();
        Format::from_extension(&extension).ok_or_else(|| IoError::UnknownFormat {
            file: path.display().to_string(),
            extension,
            expected: "obj, ply, off or stl",
        })
    }
}

/// How the data of a file is encoded.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Encoding {
    /// Text.
    Ascii,
    /// Binary, little-endian (binary STL is always little-endian).
    BinaryLittleEndian,
    /// Binary, big-endian (PLY only).
    BinaryBigEndian,
}

/// What a reader did besides reading vertices and triangles.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub struct LoadReport {
    /// The format read.
    pub format: Format,
    /// The encoding found.
    pub encoding: Encoding,
    /// Polygons with more than three corners (triangulated inside themselves).
    pub polygons_triangulated: usize,
    /// STL: corners merged into an earlier vertex with equal coordinates (`3·n_triangles −
    /// n_vertices`).
    pub vertices_welded: usize,
    /// PLY: properties skipped, as `element.property` (vertex scalars other than `x y z` are
    /// not skipped: they are returned as [`VertexProperty`] columns).
    pub ignored_properties: Vec<String>,
    /// PLY: elements other than `vertex` and `face`, skipped.
    pub ignored_elements: Vec<String>,
    /// OBJ: statements other than `v` and `f`; OFF: vertex or face lines with extra values
    /// (colours, normals).
    pub ignored_lines: usize,
}

impl LoadReport {
    fn new(format: Format, encoding: Encoding) -> Self {
        LoadReport {
            format,
            encoding,
            polygons_triangulated: 0,
            vertices_welded: 0,
            ignored_properties: Vec::new(),
            ignored_elements: Vec::new(),
            ignored_lines: 0,
        }
    }
}

/// A per-vertex scalar property read from a PLY file (e.g. `quality`, `red`, `nx`), as `f64`.
#[derive(Debug, Clone, PartialEq)]
pub struct VertexProperty {
    /// The property name as in the header.
    pub name: String,
    /// One value per vertex, converted exactly to `f64`.
    pub values: Vec<f64>,
}

/// The unvalidated contents of a mesh file: positions, triangles, extra vertex properties.
#[derive(Debug, Clone, PartialEq)]
pub struct RawMesh<T> {
    /// Vertex positions (all finite).
    pub positions: Vec<Vector3<T>>,
    /// Triangles; every index is `< positions.len()`, but the triangles are not validated
    /// otherwise (repeated indices, non-manifold configurations are possible).
    pub faces: Vec<[u32; 3]>,
    /// Extra per-vertex scalar properties (PLY only).
    pub vertex_properties: Vec<VertexProperty>,
    /// What the reader did.
    pub report: LoadReport,
}

impl<T: Real> RawMesh<T> {
    /// Validates the triangles with [`TriMesh::try_new`].
    ///
    /// # Errors
    /// [`IoError::InvalidMesh`] (with `file` set to `file`) when validation fails.
    pub fn try_into_loaded(self, file: &str) -> Result<LoadedMesh<T>, IoError> {
        let RawMesh {
            positions,
            faces,
            vertex_properties,
            report,
        } = self;
        let mesh = TriMesh::try_new(positions, faces).map_err(|source| IoError::InvalidMesh {
            file: file.to_owned(),
            source,
        })?;
        Ok(LoadedMesh {
            mesh,
            vertex_properties,
            report,
        })
    }
}

/// A validated mesh read from a file, with its extra vertex properties and the load report.
#[derive(Debug, Clone)]
pub struct LoadedMesh<T> {
    /// The mesh.
    pub mesh: TriMesh<T>,
    /// Extra per-vertex scalar properties (PLY only), one value per vertex.
    pub vertex_properties: Vec<VertexProperty>,
    /// What the reader did.
    pub report: LoadReport,
}

impl<T> LoadedMesh<T> {
    /// The values of the vertex property `name`, if the file had one.
    pub fn vertex_property(&self, name: &str) -> Option<&[f64]> {
        self.vertex_properties
            .iter()
            .find(|p| p.name == name)
            .map(|p| p.values.as_slice())
    }
}

/// The polygons of a mesh file as read (no triangulation, no validation of the faces), with
/// the extra vertex properties and the load report.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadedSoup<T> {
    /// Positions (all finite) and polygons (indices all in range, at least 3 corners each).
    pub soup: PolygonSoup<T>,
    /// Extra per-vertex scalar properties (PLY only), one value per soup vertex.
    pub vertex_properties: Vec<VertexProperty>,
    /// What the reader did (`polygons_triangulated` counts the polygons of more than three
    /// corners, which are triangulated later).
    pub report: LoadReport,
}

impl<T: Real> LoadedSoup<T> {
    /// Triangulates the polygons inside themselves (fan when convex, else ear clipping; see
    /// [`mod@crate::repair`]) into the unvalidated triangles of a [`RawMesh`].
    ///
    /// # Errors
    /// [`IoError::Repair`] with [`crate::RepairError::PolygonTooLarge`] for a non-convex polygon
    /// of more than [`crate::repair::DEFAULT_MAX_EAR_CLIPPING_CORNERS`] corners.
    pub fn into_raw(self, file: &str) -> Result<RawMesh<T>, IoError> {
        let faces = if self.soup.n_polygons() == 0 {
            Vec::new()
        } else {
            repair::triangulate_polygons(&self.soup, repair::DEFAULT_MAX_EAR_CLIPPING_CORNERS)
                .map_err(|source| IoError::Repair {
                    file: file.to_owned(),
                    source,
                })?
                .triangles
        };
        let (positions, _, _) = self.soup.into_parts();
        Ok(RawMesh {
            positions,
            faces,
            vertex_properties: self.vertex_properties,
            report: self.report,
        })
    }

    /// Repairs the soup ([`crate::repair()`]).
    ///
    /// # Errors
    /// [`IoError::Repair`] (with `file` set to `file`).
    pub fn repair(self, file: &str, options: &RepairOptions) -> Result<RepairedFile<T>, IoError> {
        let repaired = repair::repair(self.soup, options).map_err(|source| IoError::Repair {
            file: file.to_owned(),
            source,
        })?;
        Ok(RepairedFile {
            repaired,
            vertex_properties: self.vertex_properties,
            report: self.report,
        })
    }
}

/// A mesh file read and repaired: the [`Repaired`] mesh with its report and maps, the file's
/// extra vertex properties (one value per **input** vertex; carry them to the mesh with
/// [`crate::RepairMaps::values_to_mesh`]) and the load report.
#[derive(Debug, Clone)]
pub struct RepairedFile<T> {
    /// The repaired mesh, what was done, the maps.
    pub repaired: Repaired<T>,
    /// Extra per-vertex scalar properties (PLY only), one value per input vertex.
    pub vertex_properties: Vec<VertexProperty>,
    /// What the reader did.
    pub report: LoadReport,
}

/// Parses a mesh file held in memory into its polygons (see [`LoadedSoup`]).
///
/// # Errors
/// The parse errors of [`parse_mesh_bytes`].
pub fn parse_polygon_soup_bytes<T: Real>(
    bytes: &[u8],
    format: Format,
    file: &str,
) -> Result<LoadedSoup<T>, IoError> {
    let parsed = match format {
        Format::Obj => obj::parse_soup(bytes, file),
        Format::Ply => ply::parse_soup(bytes, file),
        Format::Off => off::parse_soup(bytes, file),
        Format::Stl => stl::parse_soup(bytes, file),
    }?;
    Ok(parsed.into_soup())
}

fn read_file(path: &Path) -> Result<(Format, String, Vec<u8>), IoError> {
    let format = Format::from_path(path)?;
    let file = path.display().to_string();
    let bytes = fs::read(path).map_err(|source| IoError::Io {
        file: file.clone(),
        source,
    })?;
    Ok((format, file, bytes))
}

/// Reads a mesh file (format by extension) into its polygons, without triangulating or
/// validating them.
///
/// # Errors
/// [`IoError::UnknownFormat`], [`IoError::Io`] and the parse errors of the format.
pub fn read_polygon_soup<T: Real>(path: impl AsRef<Path>) -> Result<LoadedSoup<T>, IoError> {
    let (format, file, bytes) = read_file(path.as_ref())?;
    parse_polygon_soup_bytes(&bytes, format, &file)
}

/// Reads a polygon soup from a reader (errors name the file `<memory>`).
///
/// # Errors
/// [`IoError::Io`] and the parse errors of the format.
pub fn read_polygon_soup_from<T: Real>(
    mut reader: impl Read,
    format: Format,
) -> Result<LoadedSoup<T>, IoError> {
    let mut bytes = Vec::new();
    reader
        .read_to_end(&mut bytes)
        .map_err(|source| IoError::Io {
            file: MEMORY.to_owned(),
            source,
        })?;
    parse_polygon_soup_bytes(&bytes, format, MEMORY)
}

/// Reads a mesh file and repairs it ([`crate::repair()`]): what every command of the CLI does
/// by default.
///
/// # Errors
/// As [`read_polygon_soup`], and [`IoError::Repair`] when the repair refuses.
///
/// # Example
/// ```no_run
/// use dg_mesh::RepairOptions;
/// let read = dg_mesh::io::read_mesh_repaired::<f64>("cow.obj", &RepairOptions::default())?;
/// for line in read.repaired.report.lines() {
///     eprintln!("dg: note: {line}");
/// }
/// # Ok::<(), dg_mesh::io::IoError>(())
/// ```
pub fn read_mesh_repaired<T: Real>(
    path: impl AsRef<Path>,
    options: &RepairOptions,
) -> Result<RepairedFile<T>, IoError> {
    let (format, file, bytes) = read_file(path.as_ref())?;
    parse_polygon_soup_bytes(&bytes, format, &file)?.repair(&file, options)
}

/// Parses a mesh file held in memory, without validating the triangles.
///
/// `file` names the source in errors. The result's indices are all in range and its positions
/// finite; everything else about the triangles is left to [`TriMesh::try_new`].
///
/// # Errors
/// Any [`IoError`] except [`IoError::Io`], [`IoError::InvalidMesh`] and
/// [`IoError::InvalidAttribute`].
///
/// # Example
/// ```
/// use dg_mesh::io::{Format, parse_mesh_bytes};
/// // Two triangles sharing an edge with the same orientation: parsed, but not a valid mesh.
/// let off = b"OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 2 3\n";
/// let raw = parse_mesh_bytes::<f64>(off, Format::Off, "flipped.off")?;
/// assert_eq!(raw.faces, vec![[0, 1, 2], [1, 2, 3]]);
/// assert!(raw.try_into_loaded("flipped.off").is_err());
/// # Ok::<(), dg_mesh::io::IoError>(())
/// ```
pub fn parse_mesh_bytes<T: Real>(
    bytes: &[u8],
    format: Format,
    file: &str,
) -> Result<RawMesh<T>, IoError> {
    parse_polygon_soup_bytes(bytes, format, file)?.into_raw(file)
}

/// Reads and validates a mesh file, choosing the format by extension.
///
/// # Errors
/// [`IoError::UnknownFormat`] for another extension, [`IoError::Io`] when the file cannot be
/// read, [`IoError::InvalidMesh`] when the triangles are not a valid mesh, and the parse errors
/// of the format (see [`IoError`]).
///
/// # Example
/// ```no_run
/// let loaded = dg_mesh::io::read_mesh::<f64>("bunny.ply")?;
/// println!("{} vertices, {} faces", loaded.mesh.n_vertices(), loaded.mesh.n_faces());
/// # Ok::<(), dg_mesh::io::IoError>(())
/// ```
pub fn read_mesh<T: Real>(path: impl AsRef<Path>) -> Result<LoadedMesh<T>, IoError> {
    let (format, file, bytes) = read_file(path.as_ref())?;
    parse_mesh_bytes(&bytes, format, &file)?.try_into_loaded(&file)
}

/// Reads all of `reader` and parses it as `format`.
fn read_from<T: Real>(mut reader: impl Read, format: Format) -> Result<LoadedMesh<T>, IoError> {
    let mut bytes = Vec::new();
    reader
        .read_to_end(&mut bytes)
        .map_err(|source| IoError::Io {
            file: MEMORY.to_owned(),
            source,
        })?;
    parse_mesh_bytes(&bytes, format, MEMORY)?.try_into_loaded(MEMORY)
}

/// Reads and validates an OBJ mesh from a reader (errors name the file `<memory>`).
///
/// # Errors
/// As [`read_mesh`].
pub fn read_obj<T: Real>(reader: impl Read) -> Result<LoadedMesh<T>, IoError> {
    read_from(reader, Format::Obj)
}

/// Reads and validates a PLY mesh (ASCII or binary) from a reader.
///
/// # Errors
/// As [`read_mesh`].
pub fn read_ply<T: Real>(reader: impl Read) -> Result<LoadedMesh<T>, IoError> {
    read_from(reader, Format::Ply)
}

/// Reads and validates an OFF mesh from a reader.
///
/// # Errors
/// As [`read_mesh`].
pub fn read_off<T: Real>(reader: impl Read) -> Result<LoadedMesh<T>, IoError> {
    read_from(reader, Format::Off)
}

/// Reads and validates an STL mesh (ASCII or binary, corners welded) from a reader.
///
/// # Errors
/// As [`read_mesh`].
pub fn read_stl<T: Real>(reader: impl Read) -> Result<LoadedMesh<T>, IoError> {
    read_from(reader, Format::Stl)
}

/// Writes a mesh as OBJ (`v` and `f` lines; colours as `v x y z r g b`).
///
/// # Errors
/// [`IoError::InvalidAttribute`] when the options carry scalar properties (OBJ has none) or
/// colours of the wrong length; [`IoError::Io`] when writing fails.
pub fn write_obj<T: Real>(
    writer: impl Write,
    mesh: &TriMesh<T>,
    options: &WriteOptions<'_>,
) -> Result<(), IoError> {
    write_as(writer, mesh, options, Format::Obj, WRITER)
}

/// Writes a mesh as PLY in the encoding of the options.
///
/// # Errors
/// [`IoError::InvalidAttribute`] when a property has the wrong length or an invalid or
/// clashing name; [`IoError::Io`] when writing fails.
pub fn write_ply<T: Real>(
    writer: impl Write,
    mesh: &TriMesh<T>,
    options: &WriteOptions<'_>,
) -> Result<(), IoError> {
    write_as(writer, mesh, options, Format::Ply, WRITER)
}

/// Writes a mesh to a file, OBJ or PLY by extension (any case).
///
/// # Errors
/// [`IoError::UnknownFormat`] for another extension, and the errors of [`write_obj`] /
/// [`write_ply`].
///
/// # Example
/// ```no_run
/// # fn demo(mesh: &dg_mesh::TriMesh<f64>, curvature: &[f64]) -> Result<(), dg_mesh::io::IoError> {
/// use dg_mesh::io::{WriteOptions, write_mesh};
/// write_mesh("out.ply", mesh, &WriteOptions::new().scalar_f64("mean_curvature", curvature))?;
/// # Ok(()) }
/// ```
pub fn write_mesh<T: Real>(
    path: impl AsRef<Path>,
    mesh: &TriMesh<T>,
    options: &WriteOptions<'_>,
) -> Result<(), IoError> {
    let path = path.as_ref();
    let file = path.display().to_string();
    let format = match Format::from_path(path) {
        Ok(f @ (Format::Obj | Format::Ply)) => f,
        Ok(_) | Err(_) => {
            return Err(IoError::UnknownFormat {
                file,
                extension: path
                    .extension()
                    .map(|e| e.to_string_lossy().into_owned())
                    .unwrap_or_default(),
                expected: "obj or ply",
            });
        }
    };
    options.check(mesh.n_vertices(), format == Format::Obj, &file)?;
    write_atomically(path, |out| match format {
        Format::Obj => obj::write(out, mesh.positions(), mesh.faces(), options),
        _ => ply::write(out, mesh.positions(), mesh.faces(), options),
    })
}

fn write_as<T: Real>(
    writer: impl Write,
    mesh: &TriMesh<T>,
    options: &WriteOptions<'_>,
    format: Format,
    file: &str,
) -> Result<(), IoError> {
    options.check(mesh.n_vertices(), format == Format::Obj, file)?;
    let mut out = BufWriter::new(writer);
    let result = match format {
        Format::Obj => obj::write(&mut out, mesh.positions(), mesh.faces(), options),
        _ => ply::write(&mut out, mesh.positions(), mesh.faces(), options),
    };
    result
        .and_then(|()| out.flush())
        .map_err(|source| IoError::Io {
            file: file.to_owned(),
            source,
        })
}
