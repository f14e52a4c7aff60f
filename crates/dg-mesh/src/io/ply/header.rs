//! The PLY header: format line, elements and their properties.

use super::super::Encoding;
use super::super::common::{malformed, truncated};
use super::super::error::{IoError, Location};
use super::super::text::{parse_count, tokens};

/// A PLY scalar type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Scalar {
    /// The type for a header name (both the classic and the sized spellings).
    pub(crate) fn from_name(name: &[u8]) -> Option<Scalar> {
        Some(match name {
            b"char" | b"int8" => Scalar::I8,
            b"uchar" | b"uint8" => Scalar::U8,
            b"short" | b"int16" => Scalar::I16,
            b"ushort" | b"uint16" => Scalar::U16,
            b"int" | b"int32" => Scalar::I32,
            b"uint" | b"uint32" => Scalar::U32,
            b"float" | b"float32" => Scalar::F32,
            b"double" | b"float64" => Scalar::F64,
            _ => return None,
        })
    }

    /// The classic name.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Scalar::I8 => "char",
            Scalar::U8 => "uchar",
            Scalar::I16 => "short",
            Scalar::U16 => "ushort",
            Scalar::I32 => "int",
            Scalar::U32 => "uint",
            Scalar::F32 => "float",
            Scalar::F64 => "double",
        }
    }

    /// Size in bytes in a binary body.
    pub(crate) fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::F64 => 8,
        }
    }

    /// Whether the type is an integer type.
    pub(crate) fn is_integer(self) -> bool {
        !matches!(self, Scalar::F32 | Scalar::F64)
    }

    /// The value range of an integer type.
    pub(crate) fn integer_range(self) -> (i64, i64) {
        match self {
            Scalar::I8 => (i8::MIN.into(), i8::MAX.into()),
            Scalar::U8 => (0, u8::MAX.into()),
            Scalar::I16 => (i16::MIN.into(), i16::MAX.into()),
            Scalar::U16 => (0, u16::MAX.into()),
            Scalar::I32 => (i32::MIN.into(), i32::MAX.into()),
            Scalar::U32 => (0, u32::MAX.into()),
            Scalar::F32 | Scalar::F64 => (i64::MIN, i64::MAX),
        }
    }
}

/// A property of an element.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum Property {
    /// `property <type> <name>`.
    Scalar { name: String, ty: Scalar },
    /// `property list <count type> <item type> <name>`.
    List {
        name: String,
        count: Scalar,
        item: Scalar,
    },
}

impl Property {
    /// The property name.
    pub(crate) fn name(&self) -> &str {
        match self {
            Property::Scalar { name, .. } | Property::List { name, .. } => name,
        }
    }
}

/// An element declaration and its properties.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Element {
    pub(crate) name: String,
    pub(crate) count: u64,
    pub(crate) properties: Vec<Property>,
    /// The header line of the `element` declaration.
    pub(crate) line: usize,
}

/// A parsed header.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Header {
    pub(crate) encoding: Encoding,
    pub(crate) elements: Vec<Element>,
    /// Byte offset of the body (just after the `end_header` line terminator), from the start
    /// of the file (a byte-order mark included).
    pub(crate) body_start: usize,
    /// The number of header lines (the body of an ASCII file starts on the next line).
    pub(crate) n_lines: usize,
}

/// How the header's lines end, as its magic line `ply` shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum LineEnd {
    /// `\n` (a `\r` before it is dropped, so `\r\n` lines may be mixed in).
    Lf,
    /// `\r\n` (read like [`LineEnd::Lf`]).
    CrLf,
    /// A lone `\r`, the old Mac line end.
    Cr,
}

/// The UTF-8 byte-order mark some editors write at the start of a text file.
const BOM: &[u8] = b"\xEF\xBB\xBF";

/// Parses the header at the start of `bytes`.
///
/// A UTF-8 byte-order mark before `ply` is skipped. The magic line fixes the line end of the
/// whole header: `ply\n` or `ply\r\n` (lines end at `\n`, a `\r` before it is dropped), or
/// `ply\r` followed by anything but `\n` (lines end at a lone `\r`). The body starts right
/// after the terminator of the `end_header` line, so a binary body whose first byte is `\n` or
/// `\r` is read as it is. [`Header::body_start`] counts from the start of `bytes` (the mark
/// included).
pub(crate) fn parse_header(bytes: &[u8], file: &str) -> Result<Header, IoError> {
    let start = if bytes.starts_with(BOM) { BOM.len() } else { 0 };
    let text = &bytes[start..];
    let (line_end, magic_len) = if text.starts_with(b"ply\r\n") {
        (LineEnd::CrLf, 5)
    } else if text.starts_with(b"ply\n") {
        (LineEnd::Lf, 4)
    } else if text.starts_with(b"ply\r") {
        (LineEnd::Cr, 4)
    } else {
        let first = text
            .split(|&b| b == b'\n' || b == b'\r')
            .next()
            .unwrap_or(text);
        return Err(malformed(
            file,
            Location::Line(1),
            "the `ply` magic line",
            first,
        ));
    };
    let terminator = if line_end == LineEnd::Cr {
        b'\r'
    } else {
        b'\n'
    };
    let mut pos = start + magic_len;
    let mut line_no = 1;
    let mut encoding = None;
    let mut elements: Vec<Element> = Vec::new();
    loop {
        line_no += 1;
        let Some(len) = bytes[pos..].iter().position(|&b| b == terminator) else {
            return Err(truncated(file, Location::Line(line_no), "`end_header`"));
        };
        let raw = &bytes[pos..pos + len];
        pos += len + 1;
        let line = match line_end {
            LineEnd::Lf | LineEnd::CrLf => raw.strip_suffix(b"\r").unwrap_or(raw),
            LineEnd::Cr => raw,
        };
        let at = || Location::Line(line_no);
        let toks: Vec<&[u8]> = tokens(line).collect();
        match toks.first().copied() {
            Some(b"end_header") => {
                if toks.len() != 1 {
                    return Err(malformed(
                        file,
                        at(),
                        "`end_header` alone on its line",
                        line,
                    ));
                }
                break;
            }
            Some(b"comment") | Some(b"obj_info") | None => {}
            Some(b"format") => {
                if encoding.is_some() || !elements.is_empty() {
                    return Err(malformed(
                        file,
                        at(),
                        "one `format` line before the elements",
                        line,
                    ));
                }
                let (Some(kind), Some(version), None) = (toks.get(1), toks.get(2), toks.get(3))
                else {
                    return Err(malformed(file, at(), "`format <encoding> 1.0`", line));
                };
                encoding = Some(match *kind {
                    b"ascii" => Encoding::Ascii,
                    b"binary_little_endian" => Encoding::BinaryLittleEndian,
                    b"binary_big_endian" => Encoding::BinaryBigEndian,
                    _ => {
                        return Err(malformed(
                            file,
                            at(),
                            "`ascii`, `binary_little_endian` or `binary_big_endian`",
                            kind,
                        ));
                    }
                });
                if !matches!(*version, b"1.0" | b"1") {
                    return Err(IoError::Unsupported {
                        file: file.to_owned(),
                        at: at(),
                        what: format!("PLY version {}", String::from_utf8_lossy(version)),
                    });
                }
            }
            Some(b"element") => {
                let (Some(name), Some(count), None) = (toks.get(1), toks.get(2), toks.get(3))
                else {
                    return Err(malformed(file, at(), "`element <name> <count>`", line));
                };
                let count = parse_count(count)
                    .ok_or_else(|| malformed(file, at(), "a non-negative element count", count))?;
                let name = String::from_utf8_lossy(name).into_owned();
                if elements.iter().any(|e| e.name == name) {
                    return Err(malformed(
                        file,
                        at(),
                        "element names that appear once",
                        line,
                    ));
                }
                elements.push(Element {
                    name,
                    count,
                    properties: Vec::new(),
                    line: line_no,
                });
            }
            Some(b"property") => {
                let Some(element) = elements.last_mut() else {
                    return Err(malformed(
                        file,
                        at(),
                        "an `element` line before its properties",
                        line,
                    ));
                };
                let type_error = |t: &[u8]| {
                    malformed(
                        file,
                        at(),
                        "a PLY type (char, uchar, short, ushort, int, uint, float, double)",
                        t,
                    )
                };
                let property = if toks.get(1) == Some(&&b"list"[..]) {
                    let (Some(count), Some(item), Some(name), None) =
                        (toks.get(2), toks.get(3), toks.get(4), toks.get(5))
                    else {
                        return Err(malformed(
                            file,
                            at(),
                            "`property list <count type> <item type> <name>`",
                            line,
                        ));
                    };
                    let count_ty = Scalar::from_name(count).ok_or_else(|| type_error(count))?;
                    if !count_ty.is_integer() {
                        return Err(IoError::Unsupported {
                            file: file.to_owned(),
                            at: at(),
                            what: format!("list count type `{}`", count_ty.name()),
                        });
                    }
                    let item = Scalar::from_name(item).ok_or_else(|| type_error(item))?;
                    Property::List {
                        name: String::from_utf8_lossy(name).into_owned(),
                        count: count_ty,
                        item,
                    }
                } else {
                    let (Some(ty), Some(name), None) = (toks.get(1), toks.get(2), toks.get(3))
                    else {
                        return Err(malformed(file, at(), "`property <type> <name>`", line));
                    };
                    let ty = Scalar::from_name(ty).ok_or_else(|| type_error(ty))?;
                    Property::Scalar {
                        name: String::from_utf8_lossy(name).into_owned(),
                        ty,
                    }
                };
                if element
                    .properties
                    .iter()
                    .any(|p| p.name() == property.name())
                {
                    return Err(malformed(
                        file,
                        at(),
                        "property names that appear once per element",
                        line,
                    ));
                }
                element.properties.push(property);
            }
            Some(other) => {
                return Err(malformed(
                    file,
                    at(),
                    "a header line (`format`, `comment`, `obj_info`, `element`, `property`, `end_header`)",
                    other,
                ));
            }
        }
    }
    let Some(encoding) = encoding else {
        return Err(malformed(file, Location::Line(2), "a `format` line", b""));
    };
    Ok(Header {
        encoding,
        elements,
        body_start: pos,
        n_lines: line_no,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_elements_properties_and_body_offset() {
        let text = b"ply\nformat binary_big_endian 1.0\ncomment hi\nelement vertex 2\nproperty float32 x\n\
            property uchar red\nelement face 1\nproperty list uint8 int32 vertex_index\nend_header\n\x01";
        let h = parse_header(text, "t.ply").unwrap();
        assert_eq!(h.encoding, Encoding::BinaryBigEndian);
        assert_eq!(h.body_start, text.len() - 1);
        assert_eq!(h.n_lines, 9);
        assert_eq!(h.elements.len(), 2);
        assert_eq!(
            h.elements[0].properties[1],
            Property::Scalar {
                name: "red".into(),
                ty: Scalar::U8
            }
        );
        assert_eq!(
            h.elements[1].properties[0],
            Property::List {
                name: "vertex_index".into(),
                count: Scalar::U8,
                item: Scalar::I32
            }
        );
    }

    #[test]
    fn any_line_end_and_a_byte_order_mark() {
        let lf = b"ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\n\
            end_header\n";
        let expected = parse_header(lf, "lf.ply").unwrap();
        for eol in [&b"\r"[..], b"\r\n"] {
            for bom in [&b""[..], BOM] {
                let mut text = bom.to_vec();
                for &b in lf {
                    if b == b'\n' {
                        text.extend_from_slice(eol);
                    } else {
                        text.push(b);
                    }
                }
                // A binary body starting with the other line-end bytes is not eaten.
                text.extend_from_slice(b"\n\r\n");
                let h = parse_header(&text, "t.ply").unwrap();
                assert_eq!(h.elements, expected.elements);
                assert_eq!(h.n_lines, expected.n_lines);
                assert_eq!(h.body_start, text.len() - 3, "{eol:?} {bom:?}");
            }
        }
        let mut bom_lf = BOM.to_vec();
        bom_lf.extend_from_slice(lf);
        bom_lf.push(b'\r');
        assert_eq!(
            parse_header(&bom_lf, "t.ply").unwrap().body_start,
            lf.len() + 3
        );
    }

    #[test]
    fn rejects_bad_headers() {
        let err = |t: &[u8]| parse_header(t, "t.ply").unwrap_err();
        assert!(matches!(
            err(b"plx\n"),
            IoError::Malformed {
                at: Location::Line(1),
                ..
            }
        ));
        assert!(matches!(
            err(b"ply\nformat ascii 1.0\nelement vertex 3\n"),
            IoError::Truncated { .. }
        ));
        assert!(matches!(
            err(b"ply\nformat ascii 2.0\nend_header\n"),
            IoError::Unsupported { .. }
        ));
        assert!(matches!(
            err(b"ply\nend_header\n"),
            IoError::Malformed { .. }
        ));
        assert!(matches!(
            err(b"ply\nformat ascii 1.0\nproperty float x\nend_header\n"),
            IoError::Malformed {
                at: Location::Line(3),
                ..
            }
        ));
        assert!(matches!(
            err(b"ply\nformat ascii 1.0\nelement f 1\nproperty list float int v\nend_header\n"),
            IoError::Unsupported { .. }
        ));
        assert!(matches!(
            err(b"ply\nformat ascii 1.0\nelement v 1\nproperty quad x\nend_header\n"),
            IoError::Malformed { .. }
        ));
    }
}
