//! Options shared by the writers.

use super::Encoding;
use super::error::IoError;

/// The floating-point type used for vertex positions in written files.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Precision {
    /// Positions rounded to `f32`: `float` in PLY (shortest round-trip `f32` decimals in ASCII
    /// PLY); in OBJ, which has no type tags, the `f64` decimals of the rounded value, so that it
    /// reads back as exactly that value for either scalar type.
    F32,
    /// `double` in PLY, shortest round-trip `f64` decimals in ASCII (the default: lossless for
    /// both `f32` and `f64` meshes).
    #[default]
    F64,
}

/// The values of one per-vertex scalar property, one per vertex.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ScalarValues<'a> {
    /// Written as PLY `float`.
    F32(&'a [f32]),
    /// Written as PLY `double`.
    F64(&'a [f64]),
}

impl ScalarValues<'_> {
    /// The number of values.
    pub fn len(&self) -> usize {
        match self {
            ScalarValues::F32(v) => v.len(),
            ScalarValues::F64(v) => v.len(),
        }
    }

    /// Whether there are no values.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// A named per-vertex scalar property to write (PLY only).
#[derive(Debug, Clone, PartialEq)]
pub struct VertexScalar<'a> {
    /// The property name: a non-empty run of printable ASCII without spaces, different from
    /// `x`, `y`, `z` (and `red`, `green`, `blue` when colours are written).
    pub name: String,
    /// One value per vertex.
    pub values: ScalarValues<'a>,
}

/// How to write a mesh: PLY encoding, position precision, per-vertex scalars and colours.
///
/// Build it with the chained setters; [`Default`] writes binary little-endian PLY with `double`
/// positions and no attributes (OBJ ignores the encoding).
///
/// ```
/// use dg_mesh::io::{Encoding, Precision, WriteOptions};
/// let curvature = vec![0.5f64; 3];
/// let options = WriteOptions::new()
///     .encoding(Encoding::Ascii)
///     .precision(Precision::F32)
///     .scalar_f64("mean_curvature", &curvature)
///     .colours(&[[255, 0, 0], [0, 255, 0], [0, 0, 255]]);
/// assert_eq!(options.scalars.len(), 1);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct WriteOptions<'a> {
    /// The PLY encoding (ignored by OBJ).
    pub encoding: Encoding,
    /// The type of the written positions.
    pub precision: Precision,
    /// Per-vertex scalar properties, written after the colours in this order. trimesh keeps
    /// them all (in `metadata["_ply_raw"]`); MeshLab shows a property named `quality` as its
    /// vertex quality and does not import other names.
    pub scalars: Vec<VertexScalar<'a>>,
    /// Per-vertex colours, written as PLY `uchar red green blue` or OBJ `v x y z r g b` with
    /// components `c / 255`.
    pub colours: Option<&'a [[u8; 3]]>,
    /// A comment line for the file header (line breaks are replaced by spaces).
    pub comment: Option<String>,
}

impl Default for WriteOptions<'_> {
    fn default() -> Self {
        WriteOptions {
            encoding: Encoding::BinaryLittleEndian,
            precision: Precision::F64,
            scalars: Vec::new(),
            colours: None,
            comment: None,
        }
    }
}

impl<'a> WriteOptions<'a> {
    /// The default options: binary little-endian PLY, `double` positions, no attributes.
    pub fn new() -> Self {
        Self::default()
    }

    /// Sets the PLY encoding.
    pub fn encoding(mut self, encoding: Encoding) -> Self {
        self.encoding = encoding;
        self
    }

    /// Sets the position precision.
    pub fn precision(mut self, precision: Precision) -> Self {
        self.precision = precision;
        self
    }

    /// Adds a per-vertex `float` property.
    pub fn scalar_f32(mut self, name: impl Into<String>, values: &'a [f32]) -> Self {
        self.scalars.push(VertexScalar {
            name: name.into(),
            values: ScalarValues::F32(values),
        });
        self
    }

    /// Adds a per-vertex `double` property.
    pub fn scalar_f64(mut self, name: impl Into<String>, values: &'a [f64]) -> Self {
        self.scalars.push(VertexScalar {
            name: name.into(),
            values: ScalarValues::F64(values),
        });
        self
    }

    /// Sets per-vertex RGB colours.
    pub fn colours(mut self, colours: &'a [[u8; 3]]) -> Self {
        self.colours = Some(colours);
        self
    }

    /// Sets the header comment.
    pub fn comment(mut self, comment: impl Into<String>) -> Self {
        self.comment = Some(comment.into());
        self
    }

    /// The comment to write, on one line.
    pub(crate) fn comment_text(&self) -> String {
        let text = self
            .comment
            .as_deref()
            .unwrap_or("written by nearly-smooth (dg-mesh)");
        text.replace(['\n', '\r'], " ")
    }

    /// Checks the attributes against the vertex count and the format before anything is written.
    pub(crate) fn check(&self, n_vertices: usize, obj: bool, file: &str) -> Result<(), IoError> {
        let invalid = |name: &str, reason: String| IoError::InvalidAttribute {
            file: file.to_owned(),
            name: name.to_owned(),
            reason,
        };
        if let Some(colours) = self.colours
            && colours.len() != n_vertices
        {
            return Err(invalid(
                "colours",
                format!("{} colours for {n_vertices} vertices", colours.len()),
            ));
        }
        if obj && let Some(s) = self.scalars.first() {
            return Err(invalid(
                &s.name,
                "OBJ has no per-vertex scalar properties; write PLY".to_owned(),
            ));
        }
        let mut taken = vec!["x", "y", "z"];
        if self.colours.is_some() {
            taken.extend(["red", "green", "blue"]);
        }
        for s in &self.scalars {
            if s.values.len() != n_vertices {
                return Err(invalid(
                    &s.name,
                    format!("{} values for {n_vertices} vertices", s.values.len()),
                ));
            }
            if s.name.is_empty() || !s.name.bytes().all(|b| b.is_ascii_graphic()) {
                return Err(invalid(
                    &s.name,
                    "a PLY name is non-empty printable ASCII without spaces".to_owned(),
                ));
            }
            if taken.contains(&s.name.as_str()) {
                return Err(invalid(
                    &s.name,
                    "the name is used by another vertex property".to_owned(),
                ));
            }
            taken.push(&s.name);
        }
        Ok(())
    }
}
