//! The PLY body reader, generic over the ASCII token stream and the two binary byte orders.

use dg_core::Real;

use super::super::common::Parsed;
use super::super::common::{
    MAX_VERTICES, capped_capacity, check_index, make_vertex, malformed, too_many_vertices,
    trailing, truncated,
};
use super::super::error::{IoError, Location};
use super::super::text::{TokenStream, parse_f32, parse_f64, parse_i64};
use super::super::{Encoding, Format, LoadReport, VertexProperty};
use super::header::{Element, Header, Property, Scalar, parse_header};

/// Why a value could not be read from the body.
enum BodyError {
    /// The data ended.
    End,
    /// The data is not a value of the expected type.
    Bad {
        expected: &'static str,
        found: Vec<u8>,
    },
}

/// A source of property values: ASCII tokens or binary bytes.
trait Body {
    /// Reads a value of type `ty` as `f64` (exact for every PLY type).
    fn real(&mut self, ty: Scalar) -> Result<f64, BodyError>;
    /// Reads a value of the integer type `ty`.
    fn integer(&mut self, ty: Scalar) -> Result<i64, BodyError>;
    /// Skips `n` values of type `ty`.
    fn skip(&mut self, ty: Scalar, n: u64) -> Result<(), BodyError>;
    /// Where instance `index` of `element` is, for error messages.
    fn location(&self, element: &str, index: usize) -> Location;
    /// Bytes not consumed yet.
    fn remaining(&self) -> usize;
    /// Checks that nothing but whitespace follows the last element.
    fn finish(self, file: &str) -> Result<(), IoError>;
    /// Whether this is a binary body (fixed-size values).
    const BINARY: bool;
}

/// The ASCII body: whitespace-separated tokens.
struct Ascii<'a>(TokenStream<'a>);

impl Ascii<'_> {
    fn token(&mut self) -> Result<&[u8], BodyError> {
        self.0
            .next_token(false)
            .map(|(_, t)| t)
            .ok_or(BodyError::End)
    }
}

impl Body for Ascii<'_> {
    const BINARY: bool = false;

    fn real(&mut self, ty: Scalar) -> Result<f64, BodyError> {
        if ty.is_integer() {
            return self.integer(ty).map(|v| v as f64);
        }
        let t = self.token()?;
        let bad = || BodyError::Bad {
            expected: "a number",
            found: t.to_vec(),
        };
        if ty == Scalar::F32 {
            // A `float` property holds an f32: round the decimal once, to f32.
            parse_f32(t).map(f64::from).ok_or_else(bad)
        } else {
            parse_f64(t).ok_or_else(bad)
        }
    }

    fn integer(&mut self, ty: Scalar) -> Result<i64, BodyError> {
        let t = self.token()?;
        let (lo, hi) = ty.integer_range();
        match parse_i64(t) {
            Some(v) if ty.is_integer() && (lo..=hi).contains(&v) => Ok(v),
            _ => Err(BodyError::Bad {
                expected: "an integer in the range of its PLY type",
                found: t.to_vec(),
            }),
        }
    }

    fn skip(&mut self, ty: Scalar, n: u64) -> Result<(), BodyError> {
        for _ in 0..n {
            self.real(ty)?;
        }
        Ok(())
    }

    fn location(&self, _element: &str, _index: usize) -> Location {
        Location::Line(self.0.line())
    }

    fn remaining(&self) -> usize {
        self.0.remaining()
    }

    fn finish(mut self, file: &str) -> Result<(), IoError> {
        match self.0.next_token(false) {
            Some((line, t)) => Err(trailing(file, Location::Line(line), t)),
            None => Ok(()),
        }
    }
}

/// A binary body; `BIG` selects big-endian byte order.
struct Binary<'a, const BIG: bool> {
    bytes: &'a [u8],
    pos: usize,
    /// Offset of the body in the file, for error locations.
    start: usize,
}

impl<const BIG: bool> Binary<'_, BIG> {
    #[inline(always)]
    fn take<const N: usize>(&mut self) -> Result<[u8; N], BodyError> {
        let end = self.pos.checked_add(N).ok_or(BodyError::End)?;
        let chunk = self.bytes.get(self.pos..end).ok_or(BodyError::End)?;
        self.pos = end;
        let mut out = [0u8; N];
        out.copy_from_slice(chunk);
        if BIG {
            out.reverse();
        }
        Ok(out)
    }
}

impl<const BIG: bool> Body for Binary<'_, BIG> {
    const BINARY: bool = true;

    #[inline(always)]
    fn real(&mut self, ty: Scalar) -> Result<f64, BodyError> {
        Ok(match ty {
            Scalar::F32 => f64::from(f32::from_le_bytes(self.take()?)),
            Scalar::F64 => f64::from_le_bytes(self.take()?),
            _ => self.integer(ty)? as f64,
        })
    }

    #[inline(always)]
    fn integer(&mut self, ty: Scalar) -> Result<i64, BodyError> {
        Ok(match ty {
            Scalar::I8 => i8::from_le_bytes(self.take()?).into(),
            Scalar::U8 => u8::from_le_bytes(self.take()?).into(),
            Scalar::I16 => i16::from_le_bytes(self.take()?).into(),
            Scalar::U16 => u16::from_le_bytes(self.take()?).into(),
            Scalar::I32 => i32::from_le_bytes(self.take()?).into(),
            Scalar::U32 => u32::from_le_bytes(self.take()?).into(),
            Scalar::F32 | Scalar::F64 => {
                return Err(BodyError::Bad {
                    expected: "an integer type",
                    found: ty.name().as_bytes().to_vec(),
                });
            }
        })
    }

    fn skip(&mut self, ty: Scalar, n: u64) -> Result<(), BodyError> {
        let len = usize::try_from(n)
            .ok()
            .and_then(|n| n.checked_mul(ty.size()))
            .ok_or(BodyError::End)?;
        if len > self.remaining() {
            return Err(BodyError::End);
        }
        self.pos += len;
        Ok(())
    }

    fn location(&self, element: &str, index: usize) -> Location {
        Location::Element {
            element: element.to_owned(),
            index,
        }
    }

    fn remaining(&self) -> usize {
        self.bytes.len() - self.pos
    }

    fn finish(self, file: &str) -> Result<(), IoError> {
        let rest = &self.bytes[self.pos..];
        if rest.iter().all(|b| b.is_ascii_whitespace()) {
            Ok(())
        } else {
            Err(trailing(file, Location::Byte(self.start + self.pos), rest))
        }
    }
}

/// What to do with one property.
#[derive(Clone, Copy)]
enum Role {
    /// Coordinate 0, 1 or 2 of the position.
    Coordinate(usize),
    /// A kept vertex scalar column.
    Column(usize),
    /// The face's vertex index list.
    Indices,
    /// Read and discard.
    Skip,
}

/// Parses a PLY file held in memory.
#[cfg(test)]
pub(crate) fn parse<T: Real>(bytes: &[u8], file: &str) -> Result<crate::io::RawMesh<T>, IoError> {
    parse_soup(bytes, file)?.into_raw(file)
}

/// Parses into polygons.
pub(crate) fn parse_soup<T: Real>(bytes: &[u8], file: &str) -> Result<Parsed<T>, IoError> {
    if bytes.iter().all(|b| b.is_ascii_whitespace()) {
        return Err(IoError::Empty {
            file: file.to_owned(),
        });
    }
    if !super::super::text::strip_bom(bytes).starts_with(b"ply") {
        super::super::text::check_text(bytes, file)?;
    }
    let header = parse_header(bytes, file)?;
    let body = &bytes[header.body_start..];
    match header.encoding {
        Encoding::Ascii => read_body(
            &header,
            Ascii(TokenStream::new(body, header.n_lines + 1)),
            file,
        ),
        Encoding::BinaryLittleEndian => read_body(
            &header,
            Binary::<false> {
                bytes: body,
                pos: 0,
                start: header.body_start,
            },
            file,
        ),
        Encoding::BinaryBigEndian => read_body(
            &header,
            Binary::<true> {
                bytes: body,
                pos: 0,
                start: header.body_start,
            },
            file,
        ),
    }
}

/// Assigns a role to every property of every element, and checks that the mesh is there.
fn plan(
    header: &Header,
    report: &mut LoadReport,
    file: &str,
) -> Result<(Vec<Vec<Role>>, Vec<String>), IoError> {
    let mut plans = Vec::with_capacity(header.elements.len());
    let mut columns = Vec::new();
    let mut have_vertex = false;
    let mut have_face = false;
    for element in &header.elements {
        let at = || Location::Line(element.line);
        let mut roles = Vec::with_capacity(element.properties.len());
        match element.name.as_str() {
            "vertex" => {
                have_vertex = true;
                for p in &element.properties {
                    let role = match (p, p.name()) {
                        (Property::Scalar { .. }, "x") => Role::Coordinate(0),
                        (Property::Scalar { .. }, "y") => Role::Coordinate(1),
                        (Property::Scalar { .. }, "z") => Role::Coordinate(2),
                        (Property::List { .. }, "x" | "y" | "z") => {
                            return Err(malformed(
                                file,
                                at(),
                                "scalar `x`, `y`, `z` vertex properties",
                                p.name().as_bytes(),
                            ));
                        }
                        (Property::Scalar { name, .. }, _) => {
                            columns.push(name.clone());
                            Role::Column(columns.len() - 1)
                        }
                        (Property::List { name, .. }, _) => {
                            report.ignored_properties.push(format!("vertex.{name}"));
                            Role::Skip
                        }
                    };
                    roles.push(role);
                }
                for (k, axis) in ["x", "y", "z"].iter().enumerate() {
                    if !roles
                        .iter()
                        .any(|r| matches!(r, Role::Coordinate(c) if *c == k))
                    {
                        return Err(malformed(
                            file,
                            at(),
                            format!("a `{axis}` property in `element vertex`"),
                            b"",
                        ));
                    }
                }
            }
            "face" => {
                let mut found = false;
                for p in &element.properties {
                    let role = match p {
                        Property::List { name, item, .. }
                            if !found && (name == "vertex_indices" || name == "vertex_index") =>
                        {
                            if !item.is_integer() {
                                return Err(IoError::Unsupported {
                                    file: file.to_owned(),
                                    at: at(),
                                    what: format!("vertex indices of type `{}`", item.name()),
                                });
                            }
                            found = true;
                            Role::Indices
                        }
                        _ => {
                            report.ignored_properties.push(format!("face.{}", p.name()));
                            Role::Skip
                        }
                    };
                    roles.push(role);
                }
                if !found {
                    return Err(malformed(
                        file,
                        at(),
                        "a `vertex_indices` list property in `element face`",
                        b"",
                    ));
                }
                have_face = true;
            }
            _ => {
                report.ignored_elements.push(element.name.clone());
                roles.resize(element.properties.len(), Role::Skip);
            }
        }
        plans.push(roles);
    }
    let end = Location::Line(header.n_lines);
    if !have_vertex {
        return Err(malformed(
            file,
            end,
            "an `element vertex` with x, y, z properties",
            b"end_header",
        ));
    }
    if !have_face {
        return Err(malformed(
            file,
            end,
            "an `element face` with a vertex_indices list",
            b"end_header",
        ));
    }
    Ok((plans, columns))
}

/// Reads every element of the body.
fn read_body<T: Real, B: Body>(
    header: &Header,
    mut body: B,
    file: &str,
) -> Result<Parsed<T>, IoError> {
    let mut report = LoadReport::new(Format::Ply, header.encoding);
    let (plans, column_names) = plan(header, &mut report, file)?;
    let n_vertices = header
        .elements
        .iter()
        .find(|e| e.name == "vertex")
        .map_or(0, |e| e.count);
    if n_vertices > MAX_VERTICES {
        let line = header
            .elements
            .iter()
            .find(|e| e.name == "vertex")
            .map_or(1, |e| e.line);
        return Err(too_many_vertices(file, Location::Line(line), n_vertices));
    }
    let n_vertices = n_vertices as usize;

    let mut mesh = Parsed::new(report);
    let mut columns: Vec<Vec<f64>> = vec![Vec::new(); column_names.len()];
    let mut polygon: Vec<u32> = Vec::new();

    for (element, roles) in header.elements.iter().zip(&plans) {
        if element.properties.is_empty() {
            // Instances without properties occupy no data: nothing to read, however many.
            continue;
        }
        let error = |body: &B, index: usize, e: BodyError| match e {
            BodyError::End => truncated(
                file,
                body.location(&element.name, index),
                format!(
                    "{} `{}` elements, read {index}",
                    element.count, element.name
                ),
            ),
            BodyError::Bad { expected, found } => {
                malformed(file, body.location(&element.name, index), expected, &found)
            }
        };
        let min_size = min_instance_size::<B>(element);
        // Never trust a declared count: in a binary body every instance needs at least
        // `min_size` bytes, so a count that cannot fit fails now, before anything is allocated.
        if B::BINARY && (element.count as u128) * (min_size as u128) > body.remaining() as u128 {
            let index = body.remaining() / min_size.max(1);
            return Err(truncated(
                file,
                body.location(&element.name, index),
                format!(
                    "{} `{}` elements of at least {min_size} bytes each, but only {} bytes remain",
                    element.count,
                    element.name,
                    body.remaining()
                ),
            ));
        }
        let capacity = capped_capacity(element.count, body.remaining(), min_size);
        match element.name.as_str() {
            "vertex" => {
                mesh.positions.reserve(capacity);
                for c in &mut columns {
                    c.reserve(capacity);
                }
            }
            "face" => mesh.reserve_faces(capacity),
            _ => {}
        }

        for index in 0..element.count as usize {
            let mut xyz = [0.0f64; 3];
            for (p, role) in element.properties.iter().zip(roles) {
                match (p, *role) {
                    (Property::Scalar { ty, .. }, Role::Coordinate(k)) => {
                        xyz[k] = body.real(*ty).map_err(|e| error(&body, index, e))?;
                    }
                    (Property::Scalar { ty, .. }, Role::Column(c)) => {
                        let v = body.real(*ty).map_err(|e| error(&body, index, e))?;
                        columns[c].push(v);
                    }
                    (Property::Scalar { ty, .. }, _) => {
                        body.skip(*ty, 1).map_err(|e| error(&body, index, e))?
                    }
                    (Property::List { count, item, .. }, Role::Indices) => {
                        let k = body.integer(*count).map_err(|e| error(&body, index, e))?;
                        if k < 3 {
                            let at = body.location(&element.name, index);
                            return Err(malformed(
                                file,
                                at,
                                "a face with at least 3 vertices",
                                k.to_string().as_bytes(),
                            ));
                        }
                        if B::BINARY
                            && (k as u128) * (item.size() as u128) > body.remaining() as u128
                        {
                            return Err(error(&body, index, BodyError::End));
                        }
                        polygon.clear();
                        for _ in 0..k {
                            let i = body.integer(*item).map_err(|e| error(&body, index, e))?;
                            let at = || body.location(&element.name, index);
                            polygon.push(check_index(i, i, n_vertices, file, at)?);
                        }
                        mesh.push_polygon(&polygon);
                    }
                    (Property::List { count, item, .. }, _) => {
                        let k = body.integer(*count).map_err(|e| error(&body, index, e))?;
                        let k = u64::try_from(k).map_err(|_| {
                            error(
                                &body,
                                index,
                                BodyError::Bad {
                                    expected: "a non-negative list length",
                                    found: k.to_string().into_bytes(),
                                },
                            )
                        })?;
                        body.skip(*item, k).map_err(|e| error(&body, index, e))?;
                    }
                }
            }
            if element.name == "vertex" {
                let vertex = mesh.positions.len();
                let at = || body.location(&element.name, index);
                mesh.positions.push(make_vertex(xyz, vertex, file, at)?);
            }
        }
    }
    body.finish(file)?;
    mesh.vertex_properties = column_names
        .into_iter()
        .zip(columns)
        .map(|(name, values)| VertexProperty { name, values })
        .collect();
    Ok(mesh)
}

/// The fewest bytes one instance of the element can occupy in the body.
fn min_instance_size<B: Body>(element: &Element) -> usize {
    if B::BINARY {
        element
            .properties
            .iter()
            .map(|p| match p {
                Property::Scalar { ty, .. } => ty.size(),
                // A face list needs its count and at least three items; another list may be empty.
                Property::List { name, count, item }
                    if element.name == "face"
                        && (name == "vertex_indices" || name == "vertex_index") =>
                {
                    count.size() + 3 * item.size()
                }
                Property::List { count, .. } => count.size(),
            })
            .sum()
    } else {
        // Every ASCII value is at least one character and one separator.
        2 * element.properties.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[allow(unused_imports)]
    use crate::io::RawMesh;

    const ASCII: &str = "ply\nformat ascii 1.0\ncomment c\nelement vertex 4\nproperty float x\nproperty float y\n\
        property float z\nproperty uchar red\nproperty double quality\nproperty list uchar float nope\n\
        element face 2\nproperty uchar flags\nproperty list uchar int vertex_indices\nelement edge 1\n\
        property int a\nproperty int b\nend_header\n0 0 0 255 0.5 0\n1 0 0 0 1.5 2 7 7\n1 1 0 0 2.5 0\n\
        0 1 0 0 3.5 1 1\n9 4 0 1 2 3\n0 3 0 2 3\n0 1\n";

    #[test]
    fn ascii_reads_vertices_faces_columns_and_skips_the_rest() {
        let m = parse::<f64>(ASCII.as_bytes(), "t.ply").unwrap();
        assert_eq!(m.positions.len(), 4);
        assert_eq!(m.faces, vec![[0, 1, 2], [0, 2, 3], [0, 2, 3]]);
        assert_eq!(m.report.polygons_triangulated, 1);
        assert_eq!(m.report.ignored_elements, vec!["edge".to_owned()]);
        assert_eq!(
            m.report.ignored_properties,
            vec!["vertex.nope".to_owned(), "face.flags".to_owned()]
        );
        assert_eq!(m.vertex_properties.len(), 2);
        assert_eq!(m.vertex_properties[1].name, "quality");
        assert_eq!(m.vertex_properties[1].values, vec![0.5, 1.5, 2.5, 3.5]);
    }

    fn binary(big: bool, n_vertices_declared: u32, faces_declared: u32) -> Vec<u8> {
        let order = if big {
            "binary_big_endian"
        } else {
            "binary_little_endian"
        };
        let mut out = format!(
            "ply\nformat {order} 1.0\nelement vertex {n_vertices_declared}\nproperty double x\n\
             property float y\nproperty short z\nelement face {faces_declared}\n\
             property list uchar uint vertex_indices\nend_header\n"
        )
        .into_bytes();
        let put = |out: &mut Vec<u8>, le: &[u8]| {
            let mut b = le.to_vec();
            if big {
                b.reverse();
            }
            out.extend_from_slice(&b);
        };
        for (x, y, z) in [(0.1f64, 0.0f32, 0i16), (1.0, 0.0, 0), (0.0, 1.0, -2)] {
            put(&mut out, &x.to_le_bytes());
            put(&mut out, &y.to_le_bytes());
            put(&mut out, &z.to_le_bytes());
        }
        out.push(3);
        for i in [0u32, 1, 2] {
            put(&mut out, &i.to_le_bytes());
        }
        out
    }

    #[test]
    fn binary_reads_both_byte_orders_exactly() {
        for big in [false, true] {
            let m = parse::<f64>(&binary(big, 3, 1), "t.ply").unwrap();
            assert_eq!(m.positions[0].x, 0.1);
            assert_eq!(m.positions[2].z, -2.0);
            assert_eq!(m.faces, vec![[0, 1, 2]]);
        }
    }

    #[test]
    fn binary_counts_are_checked_against_the_bytes() {
        let short = parse::<f64>(&binary(false, 3, 2), "t.ply").unwrap_err();
        assert!(
            matches!(
                &short,
                IoError::Truncated {
                    at: Location::Element { index: 1, .. },
                    ..
                }
            ),
            "{short}"
        );
        let huge = parse::<f64>(&binary(false, 4_000_000_000, 1), "t.ply").unwrap_err();
        assert!(matches!(&huge, IoError::Truncated { .. }), "{huge}");
        let mut extra = binary(false, 3, 1);
        extra.extend_from_slice(&[1, 2, 3]);
        assert!(matches!(
            parse::<f64>(&extra, "t.ply").unwrap_err(),
            IoError::TrailingData { .. }
        ));
        let mut newline = binary(false, 3, 1);
        newline.push(b'\n');
        assert!(parse::<f64>(&newline, "t.ply").is_ok());
    }

    #[test]
    fn ascii_errors_name_the_line() {
        let bad = ASCII.replace("1 1 0 0 2.5 0", "1 1 0 0 2.5x 0");
        let err = parse::<f64>(bad.as_bytes(), "t.ply").unwrap_err();
        assert!(
            matches!(
                &err,
                IoError::Malformed {
                    at: Location::Line(20),
                    ..
                }
            ),
            "{err}"
        );
        let range = ASCII.replace("0 0 0 255", "0 0 0 256");
        assert!(matches!(
            parse::<f64>(range.as_bytes(), "t.ply").unwrap_err(),
            IoError::Malformed { .. }
        ));
        let index = ASCII.replace("0 3 0 2 3", "0 3 0 2 4");
        assert!(matches!(
            parse::<f64>(index.as_bytes(), "t.ply").unwrap_err(),
            IoError::IndexOutOfRange { index: 4, .. }
        ));
        let cut = &ASCII[..ASCII.len() - 4];
        assert!(matches!(
            parse::<f64>(cut.as_bytes(), "t.ply").unwrap_err(),
            IoError::Truncated { .. }
        ));
    }

    /// The binary equivalent of an ASCII file: values typed by `(type, text)` pairs.
    fn encode(big: bool, header: &str, values: &[(&str, &str)]) -> Vec<u8> {
        let mut out = header.as_bytes().to_vec();
        for &(ty, v) in values {
            let mut b = match ty {
                "char" => v.parse::<i8>().unwrap().to_le_bytes().to_vec(),
                "uchar" => v.parse::<u8>().unwrap().to_le_bytes().to_vec(),
                "short" => v.parse::<i16>().unwrap().to_le_bytes().to_vec(),
                "ushort" => v.parse::<u16>().unwrap().to_le_bytes().to_vec(),
                "int" => v.parse::<i32>().unwrap().to_le_bytes().to_vec(),
                "uint" => v.parse::<u32>().unwrap().to_le_bytes().to_vec(),
                "float" => v.parse::<f32>().unwrap().to_le_bytes().to_vec(),
                "double" => v.parse::<f64>().unwrap().to_le_bytes().to_vec(),
                _ => unreachable!("test type"),
            };
            if big {
                b.reverse();
            }
            out.extend_from_slice(&b);
        }
        out
    }

    #[test]
    fn binary_skips_extra_properties_lists_and_elements_of_every_type() {
        let header = |format: &str| {
            format!(
                "ply\nformat {format} 1.0\nelement material 2\nproperty list ushort double coeffs\n\
                 property char id\nelement vertex 3\nproperty short flags\nproperty double z\n\
                 property list uint float texcoord\nproperty float y\nproperty ushort x\n\
                 element face 1\nproperty list char short corner_ids\nproperty list uchar uint vertex_index\n\
                 property uint group\nelement edge 1\nproperty int a\nproperty int b\nend_header\n"
            )
        };
        let values = [
            // material 0: 2 coefficients, id; material 1: no coefficients, id.
            ("ushort", "2"),
            ("double", "0.5"),
            ("double", "-1.5"),
            ("char", "-7"),
            ("ushort", "0"),
            ("char", "3"),
            // vertices: flags z texcoord(list) y x
            ("short", "-1"),
            ("double", "0.1"),
            ("uint", "2"),
            ("float", "0.25"),
            ("float", "0.75"),
            ("float", "0.3"),
            ("ushort", "0"),
            ("short", "2"),
            ("double", "0.2"),
            ("uint", "0"),
            ("float", "1.5"),
            ("ushort", "1"),
            ("short", "3"),
            ("double", "0.3"),
            ("uint", "1"),
            ("float", "9"),
            ("float", "2.5"),
            ("ushort", "65535"),
            // face: corner_ids (3 shorts), vertex_index (4 uints: a quad), group
            ("char", "3"),
            ("short", "1"),
            ("short", "2"),
            ("short", "3"),
            ("uchar", "4"),
            ("uint", "0"),
            ("uint", "1"),
            ("uint", "2"),
            ("uint", "1"),
            ("uint", "42"),
            // edge
            ("int", "0"),
            ("int", "1"),
        ];
        for (big, format) in [(false, "binary_little_endian"), (true, "binary_big_endian")] {
            let bytes = encode(big, &header(format), &values);
            let m = parse::<f64>(&bytes, "t.ply").unwrap();
            assert_eq!(m.positions.len(), 3);
            assert_eq!(m.positions[0].x, 0.0);
            assert_eq!(m.positions[0].y, f64::from(0.3f32));
            assert_eq!(m.positions[2].x, 65535.0);
            assert_eq!(m.positions[1].z, 0.2);
            assert_eq!(m.faces, vec![[0, 1, 2], [0, 2, 1]]);
            assert_eq!(m.report.polygons_triangulated, 1);
            assert_eq!(
                m.report.ignored_elements,
                vec!["material".to_owned(), "edge".to_owned()]
            );
            assert_eq!(
                m.report.ignored_properties,
                vec![
                    "vertex.texcoord".to_owned(),
                    "face.corner_ids".to_owned(),
                    "face.group".to_owned()
                ]
            );
            assert_eq!(m.vertex_properties.len(), 1);
            assert_eq!(m.vertex_properties[0].values, vec![-1.0, 2.0, 3.0]);
            // The same file cut one byte short fails inside the last element.
            let cut = parse::<f64>(&bytes[..bytes.len() - 1], "t.ply").unwrap_err();
            assert!(
                matches!(
                    &cut,
                    IoError::Truncated {
                        at: Location::Element { index: 0, .. },
                        ..
                    }
                ),
                "{cut}"
            );
        }
    }

    #[test]
    fn ascii_float_properties_are_rounded_once_to_f32() {
        // 0.1 as f32 written with f32's shortest digits: an f64 parse would give a different value.
        let text = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty double y\nproperty float z\n\
                    element face 1\nproperty list uchar int vertex_indices\nend_header\n\
                    0.1 0.1 0\n1 0 0\n0 1 0\n3 0 1 2\n";
        let m = parse::<f64>(text.as_bytes(), "t.ply").unwrap();
        assert_eq!(m.positions[0].x, f64::from(0.1f32));
        assert_eq!(m.positions[0].y, 0.1);
    }

    #[test]
    fn faces_may_come_before_vertices() {
        let text = "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\n\
                    element vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n\
                    3 0 1 2\n0 0 0\n1 0 0\n0 1 0\n";
        let m = parse::<f64>(text.as_bytes(), "t.ply").unwrap();
        assert_eq!(m.faces, vec![[0, 1, 2]]);
        assert_eq!(m.positions.len(), 3);
        let bad = text.replace("3 0 1 2", "3 0 1 3");
        let err = parse::<f64>(bad.as_bytes(), "t.ply").unwrap_err();
        assert!(
            matches!(
                err,
                IoError::IndexOutOfRange {
                    index: 3,
                    n_vertices: 3,
                    at: Location::Line(10),
                    ..
                }
            ),
            "{err}"
        );
    }
}
