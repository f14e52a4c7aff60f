//! STL, ASCII and binary, with exact welding of coincident corners.
//!
//! A file is binary exactly when its size is `84 + 50·n` for the triangle count `n` stored at
//! byte 80 (the `solid` prefix is not a reliable sign: many binary exporters write it into the
//! header). STL stores every triangle with its own three corners; corners with exactly equal
//! coordinates (IEEE equality, so `-0.0` and `+0.0` are one point) become one vertex, numbered in
//! order of first appearance. Facet normals and attribute bytes are ignored; the orientation of
//! each triangle is the order of its corners. An ASCII `outer loop` with more than three
//! vertices is fan-triangulated.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

use dg_core::{Real, Vector3};

use super::common::{Parsed, make_vertex, malformed, trailing, truncated};
use super::error::{IoError, Location};
use super::text::{TokenStream, check_text, parse_f64, strip_bom};
use super::{Encoding, Format, LoadReport};

/// Size of the binary header plus the triangle count.
const BINARY_HEADER: usize = 84;
/// Size of one binary triangle record.
const BINARY_RECORD: usize = 50;

/// Parses an STL file held in memory.
#[cfg(test)]
pub(crate) fn parse<T: Real>(bytes: &[u8], file: &str) -> Result<crate::io::RawMesh<T>, IoError> {
    parse_soup(bytes, file)?.into_raw(file)
}

/// Parses into polygons (corners welded exactly).
pub(crate) fn parse_soup<T: Real>(bytes: &[u8], file: &str) -> Result<Parsed<T>, IoError> {
    if bytes.iter().all(|b| b.is_ascii_whitespace()) {
        return Err(IoError::Empty {
            file: file.to_owned(),
        });
    }
    if bytes.len() >= BINARY_HEADER {
        let declared = u64::from(u32::from_le_bytes([
            bytes[80], bytes[81], bytes[82], bytes[83],
        ]));
        let expected_bytes = BINARY_HEADER as u64 + BINARY_RECORD as u64 * declared;
        if expected_bytes == bytes.len() as u64 {
            return parse_binary(bytes, declared as usize, file);
        }
        let start = strip_bom(bytes).trim_ascii_start();
        let solid = start.len() >= 5 && start[..5].eq_ignore_ascii_case(b"solid");
        let looks_binary = !solid || bytes[BINARY_HEADER..].iter().any(|&b| b == 0 || b >= 0x80);
        if looks_binary {
            return Err(IoError::SizeMismatch {
                file: file.to_owned(),
                declared,
                expected_bytes,
                actual_bytes: bytes.len() as u64,
            });
        }
    }
    parse_ascii(bytes, file)
}

/// Welds corners with equal coordinates into shared vertices.
struct Welder<T> {
    map: HashMap<[u64; 3], u32, BuildHasherDefault<WordHasher>>,
    positions: Vec<Vector3<T>>,
    corners: usize,
}

impl<T: Real> Welder<T> {
    fn with_capacity(triangles: usize) -> Self {
        // A closed mesh has about half as many vertices as triangles.
        let vertices = triangles / 2 + 3;
        Welder {
            map: HashMap::with_capacity_and_hasher(vertices, BuildHasherDefault::default()),
            positions: Vec::with_capacity(vertices),
            corners: 0,
        }
    }

    /// The vertex index of a corner, adding a vertex the first time its coordinates appear.
    fn vertex(
        &mut self,
        xyz: [f64; 3],
        file: &str,
        at: impl Fn() -> Location,
    ) -> Result<u32, IoError> {
        self.corners += 1;
        // `+ 0.0` maps -0.0 to +0.0, so that equal coordinates have equal bits.
        let key = xyz.map(|c| (c + 0.0).to_bits());
        if let Some(&index) = self.map.get(&key) {
            return Ok(index);
        }
        let index = self.positions.len();
        if index as u64 >= u64::from(u32::MAX) {
            return Err(IoError::Unsupported {
                file: file.to_owned(),
                at: at(),
                what: "more than u32::MAX distinct vertices".to_owned(),
            });
        }
        self.positions.push(make_vertex(xyz, index, file, at)?);
        self.map.insert(key, index as u32);
        Ok(index as u32)
    }

    fn finish(self, mut out: Parsed<T>, encoding: Encoding) -> Parsed<T> {
        out.report.encoding = encoding;
        out.report.vertices_welded = self.corners - self.positions.len();
        out.positions = self.positions;
        out
    }
}

/// Reads `n` 50-byte records after the 84-byte header (the caller checked the size).
fn parse_binary<T: Real>(bytes: &[u8], n: usize, file: &str) -> Result<Parsed<T>, IoError> {
    if n == 0 {
        return Err(IoError::Empty {
            file: file.to_owned(),
        });
    }
    let mut welder = Welder::with_capacity(n);
    let mut faces = Parsed::new(LoadReport::new(Format::Stl, Encoding::BinaryLittleEndian));
    faces.reserve_faces(n);
    for (facet, record) in bytes[BINARY_HEADER..]
        .chunks_exact(BINARY_RECORD)
        .enumerate()
    {
        let at = || Location::Element {
            element: "facet".to_owned(),
            index: facet,
        };
        let mut corner = |k: usize| {
            let c = |j: usize| {
                let o = 12 + 12 * k + 4 * j;
                f64::from(f32::from_le_bytes([
                    record[o],
                    record[o + 1],
                    record[o + 2],
                    record[o + 3],
                ]))
            };
            welder.vertex([c(0), c(1), c(2)], file, at)
        };
        let t = [corner(0)?, corner(1)?, corner(2)?];
        faces.push_polygon(&t);
    }
    Ok(welder.finish(faces, Encoding::BinaryLittleEndian))
}

/// Reads the `solid … endsolid` blocks of an ASCII STL.
fn parse_ascii<T: Real>(bytes: &[u8], file: &str) -> Result<Parsed<T>, IoError> {
    check_text(bytes, file)?;
    let bytes = strip_bom(bytes);
    let mut ts = TokenStream::new(bytes, 1);
    // `facet normal n n n outer loop vertex x y z …` takes well over 50 bytes per triangle.
    let mut welder = Welder::with_capacity(bytes.len() / 64);
    let mut faces = Parsed::new(LoadReport::new(Format::Stl, Encoding::Ascii));
    faces.reserve_faces(bytes.len() / 64);
    let mut polygon: Vec<u32> = Vec::new();

    let expect = |ts: &mut TokenStream<'_>, word: &str| -> Result<(), IoError> {
        match ts.next_token(false) {
            Some((_, t)) if t.eq_ignore_ascii_case(word.as_bytes()) => Ok(()),
            Some((line, t)) => Err(malformed(
                file,
                Location::Line(line),
                format!("`{word}`"),
                t,
            )),
            None => Err(truncated(
                file,
                Location::Line(ts.line()),
                format!("`{word}`"),
            )),
        }
    };
    let number = |ts: &mut TokenStream<'_>| -> Result<(usize, f64), IoError> {
        match ts.next_token(false) {
            Some((line, t)) => parse_f64(t)
                .map(|x| (line, x))
                .ok_or_else(|| malformed(file, Location::Line(line), "a number", t)),
            None => Err(truncated(file, Location::Line(ts.line()), "a number")),
        }
    };

    let mut solids = 0;
    while let Some((line, token)) = ts.next_token(false) {
        if !token.eq_ignore_ascii_case(b"solid") {
            return Err(if solids == 0 {
                malformed(
                    file,
                    Location::Line(line),
                    "`solid` (or a binary STL of 84 + 50·n bytes)",
                    token,
                )
            } else {
                trailing(file, Location::Line(line), token)
            });
        }
        solids += 1;
        ts.skip_line();
        loop {
            let Some((line, token)) = ts.next_token(false) else {
                return Err(truncated(file, Location::Line(ts.line()), "`endsolid`"));
            };
            if token.eq_ignore_ascii_case(b"endsolid") {
                ts.skip_line();
                break;
            }
            if !token.eq_ignore_ascii_case(b"facet") {
                return Err(malformed(
                    file,
                    Location::Line(line),
                    "`facet` or `endsolid`",
                    token,
                ));
            }
            expect(&mut ts, "normal")?;
            for _ in 0..3 {
                number(&mut ts)?;
            }
            expect(&mut ts, "outer")?;
            expect(&mut ts, "loop")?;
            polygon.clear();
            loop {
                match ts.next_token(false) {
                    Some((_, t)) if t.eq_ignore_ascii_case(b"vertex") => {
                        let (l, x) = number(&mut ts)?;
                        let (_, y) = number(&mut ts)?;
                        let (_, z) = number(&mut ts)?;
                        polygon.push(welder.vertex([x, y, z], file, || Location::Line(l))?);
                    }
                    Some((l, t)) if t.eq_ignore_ascii_case(b"endloop") => {
                        if polygon.len() < 3 {
                            return Err(malformed(
                                file,
                                Location::Line(l),
                                "at least 3 vertices in a facet",
                                t,
                            ));
                        }
                        break;
                    }
                    Some((l, t)) => {
                        return Err(malformed(
                            file,
                            Location::Line(l),
                            "`vertex` or `endloop`",
                            t,
                        ));
                    }
                    None => return Err(truncated(file, Location::Line(ts.line()), "`endloop`")),
                }
            }
            expect(&mut ts, "endfacet")?;
            faces.push_polygon(&polygon);
        }
    }
    if faces.has_no_faces() {
        return Err(IoError::Empty {
            file: file.to_owned(),
        });
    }
    Ok(welder.finish(faces, Encoding::Ascii))
}

/// A fast hasher for keys made of a few `u64` words (bit patterns of coordinates).
///
/// Multiply-rotate mixing per word; adequate for welding, not meant to resist adversarial keys.
#[derive(Default)]
struct WordHasher(u64);

impl Hasher for WordHasher {
    fn finish(&self) -> u64 {
        let h = self.0;
        (h ^ (h >> 29)).wrapping_mul(0xbf58_476d_1ce4_e5b9) ^ (h >> 32)
    }

    fn write(&mut self, bytes: &[u8]) {
        for chunk in bytes.chunks(8) {
            let mut word = [0u8; 8];
            word[..chunk.len()].copy_from_slice(chunk);
            self.write_u64(u64::from_le_bytes(word));
        }
    }

    fn write_u64(&mut self, word: u64) {
        self.0 = (self.0.rotate_left(5) ^ word).wrapping_mul(0x9e37_79b9_7f4a_7c15);
    }

    fn write_usize(&mut self, word: usize) {
        self.write_u64(word as u64);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[allow(unused_imports)]
    use crate::io::RawMesh;

    const ASCII: &str = "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   \
        vertex 0 1 0\n  endloop\n endfacet\n facet normal 0 0 1\n  outer loop\n   vertex 1 0 0\n   \
        vertex 1 1 0\n   vertex -0 1 0\n  endloop\n endfacet\nendsolid t\n";

    fn binary(triangles: &[[[f32; 3]; 3]]) -> Vec<u8> {
        let mut out = vec![b' '; 80];
        out[..5].copy_from_slice(b"solid");
        out.extend_from_slice(&(triangles.len() as u32).to_le_bytes());
        for t in triangles {
            out.extend_from_slice(&[0u8; 12]);
            for c in t.iter().flatten() {
                out.extend_from_slice(&c.to_le_bytes());
            }
            out.extend_from_slice(&[0u8; 2]);
        }
        out
    }

    #[test]
    fn ascii_welds_equal_corners_including_signed_zero() {
        let m = parse::<f64>(ASCII.as_bytes(), "t.stl").unwrap();
        assert_eq!(m.positions.len(), 4);
        assert_eq!(m.faces, vec![[0, 1, 2], [1, 3, 2]]);
        assert_eq!(m.report.vertices_welded, 2);
        assert_eq!(m.report.encoding, Encoding::Ascii);
    }

    #[test]
    fn binary_is_detected_by_size_even_with_a_solid_header() {
        let tris = [
            [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
            [[1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]],
        ];
        let m = parse::<f32>(&binary(&tris), "t.stl").unwrap();
        assert_eq!(m.report.encoding, Encoding::BinaryLittleEndian);
        assert_eq!(m.faces, vec![[0, 1, 2], [1, 3, 2]]);
        assert_eq!(m.positions[3], Vector3::new(1.0, 1.0, 0.0));
    }

    #[test]
    fn binary_with_a_wrong_count_is_a_size_mismatch() {
        let mut bytes = binary(&[[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]]);
        bytes[80] = 7;
        let err = parse::<f64>(&bytes, "t.stl").unwrap_err();
        assert!(
            matches!(
                err,
                IoError::SizeMismatch {
                    declared: 7,
                    actual_bytes: 134,
                    ..
                }
            ),
            "{err}"
        );
    }

    #[test]
    fn ascii_errors_name_the_line() {
        let cut = &ASCII[..ASCII.len() - 12];
        assert!(matches!(
            parse::<f64>(cut.as_bytes(), "t.stl").unwrap_err(),
            IoError::Truncated { .. }
        ));
        let bad = ASCII.replace("vertex 1 1 0", "vertex 1 x 0");
        let err = parse::<f64>(bad.as_bytes(), "t.stl").unwrap_err();
        assert!(
            matches!(
                err,
                IoError::Malformed {
                    at: Location::Line(12),
                    ..
                }
            ),
            "{err}"
        );
        let inf = ASCII.replace("vertex 1 1 0", "vertex 1 inf 0");
        assert!(matches!(
            parse::<f64>(inf.as_bytes(), "t.stl").unwrap_err(),
            IoError::NonFiniteCoordinate { .. }
        ));
        let extra = format!("{ASCII}garbage\n");
        assert!(matches!(
            parse::<f64>(extra.as_bytes(), "t.stl").unwrap_err(),
            IoError::TrailingData { .. }
        ));
        assert!(matches!(
            parse::<f64>(b"  \n", "t.stl").unwrap_err(),
            IoError::Empty { .. }
        ));
    }
}
