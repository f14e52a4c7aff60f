//! Object File Format (OFF): `[ST][C][N]OFF`, counts, vertex lines, face lines.
//!
//! The keyword is optional and the counts `n_vertices n_faces [n_edges]` may follow it on the
//! same line. Each vertex is one line whose first three numbers are its position (colours,
//! normals or texture coordinates after them are ignored); each face is one line
//! `k i_1 … i_k [colour]` with 0-based indices, fan-triangulated when `k > 3`. `#` starts a
//! comment. Binary OFF and 4D / n-D OFF are not supported.

use dg_core::Real;

use super::common::Parsed;
use super::common::{
    MAX_VERTICES, capped_capacity, check_index, make_vertex, malformed, too_many_vertices,
    trailing, truncated,
};
use super::error::{IoError, Location};
use super::text::{
    Lines, check_text, is_blank, parse_count, parse_f64, parse_i64, strip_bom, strip_comment,
    tokens,
};
use super::{Encoding, Format, LoadReport};

/// Parses an OFF file held in memory.
#[cfg(test)]
pub(crate) fn parse<T: Real>(bytes: &[u8], file: &str) -> Result<crate::io::RawMesh<T>, IoError> {
    parse_soup(bytes, file)?.into_raw(file)
}

/// Parses into polygons.
pub(crate) fn parse_soup<T: Real>(bytes: &[u8], file: &str) -> Result<Parsed<T>, IoError> {
    check_text(bytes, file)?;
    let bytes = strip_bom(bytes);
    let mut lines = Lines::new(bytes, 1)
        .map(|(n, l)| (n, strip_comment(l)))
        .filter(|(_, l)| !is_blank(l));

    // Keyword, then counts (on the keyword line or the next one).
    let Some((first_line, first)) = lines.next() else {
        return Err(IoError::Empty {
            file: file.to_owned(),
        });
    };
    let mut toks: Vec<&[u8]> = tokens(first).collect();
    let mut counts_line = first_line;
    let keyword = toks[0];
    if keyword.ends_with(b"OFF") {
        let prefix = &keyword[..keyword.len() - 3];
        if prefix.contains(&b'4') || prefix.contains(&b'n') {
            return Err(IoError::Unsupported {
                file: file.to_owned(),
                at: Location::Line(first_line),
                what: format!(
                    "`{}` (only 3D OFF is read)",
                    String::from_utf8_lossy(keyword)
                ),
            });
        }
        if !prefix.iter().all(|b| b"STCN".contains(b)) {
            return Err(malformed(
                file,
                Location::Line(first_line),
                "an `OFF` keyword",
                keyword,
            ));
        }
        toks.remove(0);
        if toks.first() == Some(&&b"BINARY"[..]) {
            return Err(IoError::Unsupported {
                file: file.to_owned(),
                at: Location::Line(first_line),
                what: "binary OFF".to_owned(),
            });
        }
        if toks.is_empty() {
            let Some((n, l)) = lines.next() else {
                return Err(truncated(
                    file,
                    Location::Line(first_line + 1),
                    "the counts `n_vertices n_faces n_edges`",
                ));
            };
            counts_line = n;
            toks = tokens(l).collect();
        }
    } else if parse_i64(keyword).is_none() {
        return Err(malformed(
            file,
            Location::Line(first_line),
            "an `OFF` keyword or the counts line",
            keyword,
        ));
    }
    let at_counts = Location::Line(counts_line);
    if toks.len() < 2 || toks.len() > 3 {
        return Err(malformed(
            file,
            at_counts,
            "the counts `n_vertices n_faces [n_edges]`",
            &toks.concat(),
        ));
    }
    let count = |t: &[u8]| {
        parse_count(t)
            .ok_or_else(|| malformed(file, Location::Line(counts_line), "a non-negative count", t))
    };
    let n_vertices = count(toks[0])?;
    let n_faces = count(toks[1])?;
    if let Some(t) = toks.get(2) {
        count(t)?;
    }
    if n_vertices > MAX_VERTICES {
        return Err(too_many_vertices(file, at_counts, n_vertices));
    }

    let mut mesh = Parsed::new(LoadReport::new(Format::Off, Encoding::Ascii));
    // Never trust the counts: "x y z\n" needs at least 6 bytes of the file, "3 a b c\n" 8.
    mesh.positions
        .reserve(capped_capacity(n_vertices, bytes.len(), 6));
    mesh.reserve_faces(capped_capacity(n_faces, bytes.len(), 8));

    let mut last_line = counts_line;
    for vertex in 0..n_vertices as usize {
        let Some((number, line)) = lines.next() else {
            return Err(truncated(
                file,
                Location::Line(last_line + 1),
                format!("{n_vertices} vertices, read only {vertex}"),
            ));
        };
        last_line = number;
        let at = || Location::Line(number);
        let mut xyz = [0.0f64; 3];
        let mut toks = tokens(line);
        for c in &mut xyz {
            let t = toks
                .next()
                .ok_or_else(|| malformed(file, at(), "a vertex line `x y z`", line))?;
            *c = parse_f64(t).ok_or_else(|| malformed(file, at(), "a number", t))?;
        }
        if toks.next().is_some() {
            mesh.report.ignored_lines += 1;
        }
        mesh.positions.push(make_vertex(xyz, vertex, file, at)?);
    }

    let mut polygon: Vec<u32> = Vec::new();
    for face in 0..n_faces {
        let Some((number, line)) = lines.next() else {
            return Err(truncated(
                file,
                Location::Line(last_line + 1),
                format!("{n_faces} faces, read only {face}"),
            ));
        };
        last_line = number;
        let at = || Location::Line(number);
        let mut toks = tokens(line);
        let k = toks
            .next()
            .and_then(parse_count)
            .ok_or_else(|| malformed(file, at(), "a face line `k i_1 … i_k`", line))?;
        if k < 3 {
            return Err(malformed(
                file,
                at(),
                "a face with at least 3 vertices",
                line,
            ));
        }
        polygon.clear();
        for _ in 0..k {
            let t = toks
                .next()
                .ok_or_else(|| malformed(file, at(), format!("{k} vertex indices"), line))?;
            let i = parse_i64(t).ok_or_else(|| malformed(file, at(), "a vertex index", t))?;
            polygon.push(check_index(i, i, mesh.positions.len(), file, at)?);
        }
        if toks.next().is_some() {
            mesh.report.ignored_lines += 1;
        }
        mesh.push_polygon(&polygon);
    }

    if let Some((number, line)) = lines.next() {
        return Err(trailing(file, Location::Line(number), line));
    }
    Ok(mesh)
}

#[cfg(test)]
mod tests {
    use super::*;
    #[allow(unused_imports)]
    use crate::io::RawMesh;

    fn parse64(text: &str) -> Result<RawMesh<f64>, IoError> {
        parse(text.as_bytes(), "t.off")
    }

    #[test]
    fn reads_counts_on_the_keyword_line_comments_and_colours() {
        let m = parse64(
            "COFF 4 2 0 # counts\n0 0 0 255 0 0\n1 0 0 0 255 0\n# c\n1 1 0 0 0 255\n0 1 0 1 1 1\n\
             4 0 1 2 3 255 0 0\n3 0 2 3\n",
        )
        .unwrap();
        assert_eq!(m.positions.len(), 4);
        assert_eq!(m.faces, vec![[0, 1, 2], [0, 2, 3], [0, 2, 3]]);
        assert_eq!(m.report.polygons_triangulated, 1);
    }

    #[test]
    fn reads_keyword_free_files() {
        let m = parse64("3 1 3\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").unwrap();
        assert_eq!(m.faces, vec![[0, 1, 2]]);
    }

    #[test]
    fn counts_must_match() {
        let short = parse64("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").unwrap_err();
        assert!(
            matches!(
                short,
                IoError::Truncated {
                    at: Location::Line(7),
                    ..
                }
            ),
            "{short}"
        );
        let long = parse64("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n").unwrap_err();
        assert!(
            matches!(
                long,
                IoError::TrailingData {
                    at: Location::Line(7),
                    ..
                }
            ),
            "{long}"
        );
        let huge = parse64("OFF\n4000000000 1 0\n0 0 0\n").unwrap_err();
        assert!(matches!(huge, IoError::Truncated { .. }), "{huge}");
    }

    #[test]
    fn rejects_bad_indices_and_unsupported_variants() {
        let neg = parse64("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n").unwrap_err();
        assert!(matches!(neg, IoError::IndexOutOfRange { index: -1, .. }));
        let past = parse64("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n").unwrap_err();
        assert!(matches!(
            past,
            IoError::IndexOutOfRange {
                index: 3,
                n_vertices: 3,
                ..
            }
        ));
        assert!(matches!(
            parse64("4OFF\n").unwrap_err(),
            IoError::Unsupported { .. }
        ));
        assert!(matches!(
            parse64("OFF BINARY\n").unwrap_err(),
            IoError::Unsupported { .. }
        ));
        assert!(matches!(parse64("").unwrap_err(), IoError::Empty { .. }));
        assert!(matches!(
            parse64("PLY\n").unwrap_err(),
            IoError::Malformed { .. }
        ));
    }
}
