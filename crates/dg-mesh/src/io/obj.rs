//! Wavefront OBJ: `v` and `f` statements.
//!
//! Read: `v x y z [w | r g b]` (extra numbers ignored), `f` with corners `i`, `i/j`, `i/j/k` or
//! `i//k` (only the vertex index is used), 1-based or negative (relative to the vertices read
//! so far) indices, polygons fan-triangulated, `\` line continuations, `#` comments. Every other
//! statement (`vt`, `vn`, `g`, `o`, `s`, `usemtl`, `mtllib`, `l`, `p`, …) is ignored and counted
//! in [`LoadReport::ignored_lines`].

use std::io::Write;

use dg_core::{Real, to_f64};

use super::common::Parsed;
use super::common::{check_index, make_vertex, malformed};
use super::error::{IoError, Location};
use super::text::{Lines, check_text, parse_f64, parse_i64, strip_bom, strip_comment, tokens};
use super::write::WriteOptions;
use super::{Encoding, Format, LoadReport};

/// Parses an OBJ file held in memory.
#[cfg(test)]
pub(crate) fn parse<T: Real>(bytes: &[u8], file: &str) -> Result<crate::io::RawMesh<T>, IoError> {
    parse_soup(bytes, file)?.into_raw(file)
}

/// Parses into polygons.
pub(crate) fn parse_soup<T: Real>(bytes: &[u8], file: &str) -> Result<Parsed<T>, IoError> {
    check_text(bytes, file)?;
    let bytes = strip_bom(bytes);
    let mut mesh = Parsed::new(LoadReport::new(Format::Obj, Encoding::Ascii));
    let mut polygon: Vec<u32> = Vec::new();
    // The largest positive index used so far and the line of the first face that used it:
    // OBJ allows faces to refer to vertices defined further down.
    let mut max_forward: Option<(i64, usize)> = None;
    let mut continued: Vec<u8> = Vec::new();
    let mut continued_line = 0;

    for (number, raw_line) in Lines::new(bytes, 1) {
        let line = strip_comment(raw_line);
        let trimmed = line.trim_ascii_end();
        if let Some(head) = trimmed.strip_suffix(b"\\") {
            if continued.is_empty() {
                continued_line = number;
            }
            continued.extend_from_slice(head);
            continued.push(b' ');
            continue;
        }
        let (statement, at_line): (&[u8], usize) = if continued.is_empty() {
            (line, number)
        } else {
            continued.extend_from_slice(line);
            (&continued, continued_line)
        };
        statement_into(
            &mut mesh,
            statement,
            at_line,
            file,
            &mut polygon,
            &mut max_forward,
        )?;
        continued.clear();
    }
    if !continued.is_empty() {
        let statement = std::mem::take(&mut continued);
        statement_into(
            &mut mesh,
            &statement,
            continued_line,
            file,
            &mut polygon,
            &mut max_forward,
        )?;
    }

    if let Some((index, line)) = max_forward
        && (index - 1) as u64 >= mesh.positions.len() as u64
    {
        return Err(IoError::IndexOutOfRange {
            file: file.to_owned(),
            at: Location::Line(line),
            index,
            n_vertices: mesh.positions.len(),
        });
    }
    if mesh.positions.is_empty() && mesh.has_no_faces() {
        return Err(IoError::Empty {
            file: file.to_owned(),
        });
    }
    Ok(mesh)
}

/// Reads one statement (one logical line) into the mesh.
fn statement_into<T: Real>(
    mesh: &mut Parsed<T>,
    statement: &[u8],
    line: usize,
    file: &str,
    polygon: &mut Vec<u32>,
    max_forward: &mut Option<(i64, usize)>,
) -> Result<(), IoError> {
    let at = || Location::Line(line);
    let mut toks = tokens(statement);
    let Some(keyword) = toks.next() else {
        return Ok(());
    };
    match keyword {
        b"v" => {
            let mut xyz = [0.0f64; 3];
            for (k, c) in xyz.iter_mut().enumerate() {
                let token = toks.next().ok_or_else(|| {
                    malformed(
                        file,
                        at(),
                        format!("3 coordinates after `v` (got {k})"),
                        statement,
                    )
                })?;
                *c = parse_f64(token).ok_or_else(|| malformed(file, at(), "a number", token))?;
            }
            let vertex = mesh.positions.len();
            mesh.positions.push(make_vertex(xyz, vertex, file, at)?);
        }
        b"f" => {
            polygon.clear();
            let n_before = mesh.positions.len();
            for corner in toks {
                let vertex_part = corner.split(|&b| b == b'/').next().unwrap_or(corner);
                let written = parse_i64(vertex_part).ok_or_else(|| {
                    malformed(
                        file,
                        at(),
                        "a vertex index (`i`, `i/j`, `i/j/k` or `i//k`)",
                        corner,
                    )
                })?;
                let index = if written < 0 {
                    check_index(n_before as i64 + written, written, n_before, file, at)?
                } else if written == 0 {
                    return Err(IoError::IndexOutOfRange {
                        file: file.to_owned(),
                        at: at(),
                        index: 0,
                        n_vertices: n_before,
                    });
                } else {
                    if written > u32::MAX as i64 {
                        return Err(IoError::IndexOutOfRange {
                            file: file.to_owned(),
                            at: at(),
                            index: written,
                            n_vertices: n_before,
                        });
                    }
                    if written as usize > n_before
                        && max_forward.is_none_or(|(max, _)| written > max)
                    {
                        *max_forward = Some((written, line));
                    }
                    (written - 1) as u32
                };
                polygon.push(index);
            }
            if polygon.len() < 3 {
                return Err(malformed(
                    file,
                    at(),
                    "a face with at least 3 vertices",
                    statement,
                ));
            }
            mesh.push_polygon(polygon);
        }
        _ => mesh.report.ignored_lines += 1,
    }
    Ok(())
}

/// Writes `v` and `f` lines; colours become `v x y z r g b` with components in `[0, 1]`.
pub(crate) fn write<T: Real>(
    out: &mut impl Write,
    positions: &[dg_core::Vector3<T>],
    faces: &[[u32; 3]],
    options: &WriteOptions<'_>,
) -> std::io::Result<()> {
    writeln!(out, "# {}", options.comment_text())?;
    writeln!(out, "# {} vertices, {} faces", positions.len(), faces.len())?;
    for (i, p) in positions.iter().enumerate() {
        match options.precision {
            super::Precision::F64 => {
                write!(out, "v {} {} {}", to_f64(p.x), to_f64(p.y), to_f64(p.z))?
            }
            // The f32 value in f64 shortest round-trip form, so that it reads back as exactly
            // that f32 value whatever the scalar type of the reader (OBJ has no type tags).
            super::Precision::F32 => {
                let r = |c: T| f64::from(to_f64(c) as f32);
                write!(out, "v {} {} {}", r(p.x), r(p.y), r(p.z))?
            }
        }
        if let Some(colours) = options.colours {
            let [r, g, b] = colours[i];
            write!(
                out,
                " {} {} {}",
                f64::from(r) / 255.0,
                f64::from(g) / 255.0,
                f64::from(b) / 255.0
            )?;
        }
        writeln!(out)?;
    }
    for f in faces {
        writeln!(
            out,
            "f {} {} {}",
            u64::from(f[0]) + 1,
            u64::from(f[1]) + 1,
            u64::from(f[2]) + 1
        )?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    #[allow(unused_imports)]
    use crate::io::RawMesh;

    fn parse64(text: &str) -> Result<RawMesh<f64>, IoError> {
        parse(text.as_bytes(), "t.obj")
    }

    #[test]
    fn reads_all_corner_forms_and_relative_indices() {
        let m = parse64(
            "# c\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0 1.0\nvt 0 0\nvn 0 0 1\n\
             f 1 2 3\nf 2/1 4/1 3/1\nf -3/1/1 -2//1 -1/1/1\ng x\n",
        )
        .unwrap();
        assert_eq!(m.positions.len(), 4);
        assert_eq!(m.faces, vec![[0, 1, 2], [1, 3, 2], [1, 2, 3]]);
        assert_eq!(m.report.ignored_lines, 3);
        assert_eq!(m.report.polygons_triangulated, 0);
    }

    #[test]
    fn a_byte_order_mark_is_not_part_of_the_first_statement() {
        let m = parse64("\u{feff}v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
        assert_eq!(m.positions.len(), 3);
        assert_eq!(m.report.ignored_lines, 0);
    }

    #[test]
    fn fans_convex_polygons_and_counts_them() {
        let m = parse64("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0.5 1.5 0\nv 0 1 0\nf 1 2 3 4 5\n").unwrap();
        assert_eq!(m.faces, vec![[0, 1, 2], [0, 2, 3], [0, 3, 4]]);
        assert_eq!(m.report.polygons_triangulated, 1);
        // Not convex at corner 4 (an arrow head): no triangle may use the outside diagonal 0–2.
        let m = parse64("v 0 0 0\nv 2 0 0\nv 2 2 0\nv 1 0.5 0\nf 1 2 3 4\n").unwrap();
        assert_eq!(m.faces.len(), 2);
        assert!(m.faces.iter().all(|t| t.contains(&3) && t.contains(&1)));
    }

    #[test]
    fn joins_continued_lines_and_accepts_forward_references() {
        let m = parse64("f 1 2 \\\n 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n").unwrap();
        assert_eq!(m.faces, vec![[0, 1, 2]]);
    }

    #[test]
    fn rejects_bad_indices_with_their_line() {
        let zero = parse64("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n").unwrap_err();
        assert!(matches!(
            zero,
            IoError::IndexOutOfRange {
                index: 0,
                at: Location::Line(4),
                ..
            }
        ));
        let rel = parse64("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -4 1 2\n").unwrap_err();
        assert!(matches!(
            rel,
            IoError::IndexOutOfRange {
                index: -4,
                n_vertices: 3,
                ..
            }
        ));
        let past = parse64("v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\nf 1 2 9\n").unwrap_err();
        assert!(matches!(
            past,
            IoError::IndexOutOfRange {
                index: 9,
                at: Location::Line(5),
                ..
            }
        ));
    }

    #[test]
    fn rejects_non_finite_and_short_statements() {
        let nan = parse64("v 0 0 0\nv 1 nan 0\n").unwrap_err();
        assert!(matches!(
            nan,
            IoError::NonFiniteCoordinate {
                vertex: 1,
                at: Location::Line(2),
                ..
            }
        ));
        let overflow = parse::<f32>(b"v 1e300 0 0\n", "t.obj").unwrap_err();
        assert!(matches!(
            overflow,
            IoError::NonFiniteCoordinate { vertex: 0, .. }
        ));
        assert!(matches!(
            parse64("v 1 2\n").unwrap_err(),
            IoError::Malformed { .. }
        ));
        assert!(matches!(
            parse64("v 0 0 0\nf 1 1\n").unwrap_err(),
            IoError::Malformed { .. }
        ));
        assert!(matches!(
            parse64("v 0 0 0\nf 1 x 1\n").unwrap_err(),
            IoError::Malformed { .. }
        ));
        assert!(matches!(
            parse64("# only a comment\n\n").unwrap_err(),
            IoError::Empty { .. }
        ));
    }
}
