//! The PLY writer.

use std::io::Write;

use dg_core::{Real, Vector3, to_f64};

use super::super::Encoding;
use super::super::write::{Precision, ScalarValues, WriteOptions};

/// Writes a PLY file (the options were checked by the caller).
pub(crate) fn write<T: Real>(
    out: &mut impl Write,
    positions: &[Vector3<T>],
    faces: &[[u32; 3]],
    options: &WriteOptions<'_>,
) -> std::io::Result<()> {
    let format = match options.encoding {
        Encoding::Ascii => "ascii",
        Encoding::BinaryLittleEndian => "binary_little_endian",
        Encoding::BinaryBigEndian => "binary_big_endian",
    };
    let real = match options.precision {
        Precision::F32 => "float",
        Precision::F64 => "double",
    };
    let index = if positions.len() <= i32::MAX as usize {
        "int"
    } else {
        "uint"
    };
    writeln!(
        out,
        "ply\nformat {format} 1.0\ncomment {}",
        options.comment_text()
    )?;
    writeln!(out, "element vertex {}", positions.len())?;
    for axis in ["x", "y", "z"] {
        writeln!(out, "property {real} {axis}")?;
    }
    if options.colours.is_some() {
        writeln!(
            out,
            "property uchar red\nproperty uchar green\nproperty uchar blue"
        )?;
    }
    for s in &options.scalars {
        let ty = match s.values {
            ScalarValues::F32(_) => "float",
            ScalarValues::F64(_) => "double",
        };
        writeln!(out, "property {ty} {}", s.name)?;
    }
    writeln!(
        out,
        "element face {}\nproperty list uchar {index} vertex_indices\nend_header",
        faces.len()
    )?;

    match options.encoding {
        Encoding::Ascii => write_ascii(out, positions, faces, options),
        Encoding::BinaryLittleEndian => write_binary::<T, false>(out, positions, faces, options),
        Encoding::BinaryBigEndian => write_binary::<T, true>(out, positions, faces, options),
    }
}

fn write_ascii<T: Real>(
    out: &mut impl Write,
    positions: &[Vector3<T>],
    faces: &[[u32; 3]],
    options: &WriteOptions<'_>,
) -> std::io::Result<()> {
    for (i, p) in positions.iter().enumerate() {
        let [x, y, z] = [to_f64(p.x), to_f64(p.y), to_f64(p.z)];
        match options.precision {
            Precision::F64 => write!(out, "{x} {y} {z}")?,
            Precision::F32 => write!(out, "{} {} {}", x as f32, y as f32, z as f32)?,
        }
        if let Some(colours) = options.colours {
            let [r, g, b] = colours[i];
            write!(out, " {r} {g} {b}")?;
        }
        for s in &options.scalars {
            match s.values {
                ScalarValues::F32(v) => write!(out, " {}", v[i])?,
                ScalarValues::F64(v) => write!(out, " {}", v[i])?,
            }
        }
        writeln!(out)?;
    }
    for [a, b, c] in faces {
        writeln!(out, "3 {a} {b} {c}")?;
    }
    Ok(())
}

fn write_binary<T: Real, const BIG: bool>(
    out: &mut impl Write,
    positions: &[Vector3<T>],
    faces: &[[u32; 3]],
    options: &WriteOptions<'_>,
) -> std::io::Result<()> {
    fn put<const BIG: bool, const N: usize>(buf: &mut Vec<u8>, mut le: [u8; N]) {
        if BIG {
            le.reverse();
        }
        buf.extend_from_slice(&le);
    }
    let mut buf: Vec<u8> = Vec::with_capacity(1 << 16);
    for (i, p) in positions.iter().enumerate() {
        for k in 0..3 {
            let c = to_f64(p[k]);
            match options.precision {
                Precision::F64 => put::<BIG, 8>(&mut buf, c.to_le_bytes()),
                Precision::F32 => put::<BIG, 4>(&mut buf, (c as f32).to_le_bytes()),
            }
        }
        if let Some(colours) = options.colours {
            buf.extend_from_slice(&colours[i]);
        }
        for s in &options.scalars {
            match s.values {
                ScalarValues::F32(v) => put::<BIG, 4>(&mut buf, v[i].to_le_bytes()),
                ScalarValues::F64(v) => put::<BIG, 8>(&mut buf, v[i].to_le_bytes()),
            }
        }
        if buf.len() >= 1 << 16 {
            out.write_all(&buf)?;
            buf.clear();
        }
    }
    for f in faces {
        buf.push(3);
        for &i in f {
            put::<BIG, 4>(&mut buf, i.to_le_bytes());
        }
        if buf.len() >= 1 << 16 {
            out.write_all(&buf)?;
            buf.clear();
        }
    }
    out.write_all(&buf)
}
