//! File formats: round trips through every writer and reader, agreement between formats, the
//! malformed-input corpus, fuzzing by random bytes and mutations, and the shared test meshes.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use dg_core::{Real, Vector3, lit, to_f64};
use dg_mesh::generators::{icosphere, torus};
use dg_mesh::io::{
    Encoding, Format, IoError, Location, Precision, WriteOptions, parse_mesh_bytes, read_mesh,
    read_obj, read_off, read_ply, read_stl, write_mesh, write_obj, write_ply,
};
use dg_mesh::{MeshError, TriMesh};
use proptest::prelude::*;

/// A closed test mesh with irrational coordinates (every bit of the mantissa matters).
fn sphere<T: Real>() -> TriMesh<T> {
    icosphere::<T>(2, lit(1.3)).expect("icosphere")
}

/// A position as `f64` after rounding through `f32`, as a `Precision::F32` writer stores it.
fn through_f32<T: Real>(p: &Vector3<T>) -> [f64; 3] {
    [0, 1, 2].map(|k| f64::from(to_f64(p[k]) as f32))
}

fn as_f64<T: Real>(p: &Vector3<T>) -> [f64; 3] {
    [0, 1, 2].map(|k| to_f64(p[k]))
}

/// Every writer configuration: (format, encoding, precision).
fn writer_configs() -> Vec<(Format, Encoding, Precision)> {
    let mut configs = Vec::new();
    for precision in [Precision::F64, Precision::F32] {
        configs.push((Format::Obj, Encoding::Ascii, precision));
        for encoding in [
            Encoding::Ascii,
            Encoding::BinaryLittleEndian,
            Encoding::BinaryBigEndian,
        ] {
            configs.push((Format::Ply, encoding, precision));
        }
    }
    configs
}

fn write_to_vec<T: Real>(mesh: &TriMesh<T>, format: Format, options: &WriteOptions<'_>) -> Vec<u8> {
    let mut out = Vec::new();
    match format {
        Format::Obj => write_obj(&mut out, mesh, options).expect("write obj"),
        _ => write_ply(&mut out, mesh, options).expect("write ply"),
    }
    out
}

/// OFF text of a mesh (the library has no OFF writer; this is the test's own).
fn off_text<T: Real>(mesh: &TriMesh<T>) -> String {
    let mut s = format!("OFF\n# test\n{} {} 0\n", mesh.n_vertices(), mesh.n_faces());
    for p in mesh.positions() {
        let [x, y, z] = as_f64(p);
        s += &format!("{x} {y} {z}\n");
    }
    for [a, b, c] in mesh.faces() {
        s += &format!("3 {a} {b} {c}\n");
    }
    s
}

/// ASCII STL text of a mesh: every triangle with its own corners.
fn stl_ascii<T: Real>(mesh: &TriMesh<T>) -> String {
    let mut s = String::from("solid test\n");
    for f in mesh.faces() {
        s += "  facet normal 0 0 0\n    outer loop\n";
        for &i in f {
            let [x, y, z] = as_f64(&mesh.positions()[i as usize]);
            s += &format!("      vertex {x} {y} {z}\n");
        }
        s += "    endloop\n  endfacet\n";
    }
    s + "endsolid test\n"
}

/// Binary STL of a mesh (coordinates rounded to `f32`, as the format stores them).
fn stl_binary<T: Real>(mesh: &TriMesh<T>) -> Vec<u8> {
    let mut out = b"solid (a binary STL may start like this)".to_vec();
    out.resize(80, b' ');
    out.extend_from_slice(&(mesh.n_faces() as u32).to_le_bytes());
    for f in mesh.faces() {
        out.extend_from_slice(&[0u8; 12]);
        for &i in f {
            for c in through_f32(&mesh.positions()[i as usize]) {
                out.extend_from_slice(&(c as f32).to_le_bytes());
            }
        }
        out.extend_from_slice(&[0, 0]);
    }
    out
}

/// Positions and faces, relabelled so that vertices are numbered in order of first appearance
/// in the face list (the order an STL reader produces).
fn relabel_by_first_use(
    positions: &[[f64; 3]],
    faces: &[[u32; 3]],
) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let mut new_id: HashMap<u32, u32> = HashMap::new();
    let mut new_positions = Vec::new();
    let new_faces = faces
        .iter()
        .map(|f| {
            f.map(|i| {
                *new_id.entry(i).or_insert_with(|| {
                    new_positions.push(positions[i as usize]);
                    (new_positions.len() - 1) as u32
                })
            })
        })
        .collect();
    (new_positions, new_faces)
}

fn round_trip_is_exact_for_every_writer<T: Real>() {
    let mesh = sphere::<T>();
    for (format, encoding, precision) in writer_configs() {
        let options = WriteOptions::new().encoding(encoding).precision(precision);
        let bytes = write_to_vec(&mesh, format, &options);
        let back = match format {
            Format::Obj => read_obj::<T>(&bytes[..]),
            _ => read_ply::<T>(&bytes[..]),
        }
        .unwrap_or_else(|e| panic!("{format:?} {encoding:?} {precision:?}: {e}"));
        let what = format!("{format:?} {encoding:?} {precision:?}");
        assert_eq!(back.mesh.faces(), mesh.faces(), "{what}");
        assert_eq!(back.report.encoding, encoding, "{what}");
        match precision {
            // f64 holds every f32 and f64 exactly; decimals are shortest round-trip.
            Precision::F64 => assert_eq!(back.mesh.positions(), mesh.positions(), "{what}"),
            Precision::F32 => {
                for (p, q) in back.mesh.positions().iter().zip(mesh.positions()) {
                    let expected = through_f32(q).map(lit::<T>);
                    assert_eq!([p.x, p.y, p.z], expected, "{what}");
                }
            }
        }
    }
}

fn formats_agree_on_the_same_mesh<T: Real>() {
    let mesh = sphere::<T>();
    let options = WriteOptions::new().encoding(Encoding::Ascii);
    let obj = read_obj::<T>(&write_to_vec(&mesh, Format::Obj, &options)[..]).unwrap();
    let ply = read_ply::<T>(&write_to_vec(&mesh, Format::Ply, &WriteOptions::new())[..]).unwrap();
    let off = read_off::<T>(off_text(&mesh).as_bytes()).unwrap();
    for loaded in [&obj, &ply, &off] {
        assert_eq!(loaded.mesh.positions(), mesh.positions());
        assert_eq!(loaded.mesh.faces(), mesh.faces());
    }
    // STL keeps only triangles: the welded vertices are the original ones in order of first use.
    let positions: Vec<[f64; 3]> = mesh.positions().iter().map(as_f64).collect();
    let (expected_positions, expected_faces) = relabel_by_first_use(&positions, mesh.faces());
    let ascii = read_stl::<T>(stl_ascii(&mesh).as_bytes()).unwrap();
    assert_eq!(ascii.report.encoding, Encoding::Ascii);
    assert_eq!(ascii.mesh.faces(), &expected_faces[..]);
    let ascii_positions: Vec<[f64; 3]> = ascii.mesh.positions().iter().map(as_f64).collect();
    assert_eq!(ascii_positions, expected_positions);
    assert_eq!(
        ascii.report.vertices_welded,
        3 * mesh.n_faces() - mesh.n_vertices()
    );

    let binary = read_stl::<T>(&stl_binary(&mesh)[..]).unwrap();
    assert_eq!(binary.report.encoding, Encoding::BinaryLittleEndian);
    assert_eq!(binary.mesh.faces(), &expected_faces[..]);
    for (p, q) in binary.mesh.positions().iter().zip(&expected_positions) {
        assert_eq!(as_f64(p), q.map(|c| f64::from(c as f32)));
    }
    // Same topology everywhere.
    for loaded in [&obj, &ply, &off, &ascii, &binary] {
        assert_eq!(loaded.mesh.topology().euler_characteristic(), 2);
    }
}

fn vertex_attributes_round_trip_through_ply<T: Real>() {
    let mesh = torus::<T>(lit(1.0), lit(0.4), 12, 7).unwrap();
    let n = mesh.n_vertices();
    let height: Vec<f64> = mesh.positions().iter().map(|p| to_f64(p.z) / 3.0).collect();
    let index: Vec<f32> = (0..n).map(|i| i as f32 * 0.1).collect();
    let colours: Vec<[u8; 3]> = (0..n)
        .map(|i| [(i % 256) as u8, (3 * i % 256) as u8, 255 - (i % 256) as u8])
        .collect();
    for encoding in [
        Encoding::Ascii,
        Encoding::BinaryLittleEndian,
        Encoding::BinaryBigEndian,
    ] {
        let options = WriteOptions::new()
            .encoding(encoding)
            .colours(&colours)
            .scalar_f64("height", &height)
            .scalar_f32("index", &index)
            .comment("attributes\nsecond line");
        let bytes = write_to_vec(&mesh, Format::Ply, &options);
        let back = read_ply::<T>(&bytes[..]).unwrap();
        assert_eq!(back.mesh.positions(), mesh.positions());
        assert_eq!(back.mesh.faces(), mesh.faces());
        assert_eq!(back.vertex_property("height"), Some(&height[..]));
        let index_back: Vec<f64> = index.iter().map(|&v| f64::from(v)).collect();
        assert_eq!(back.vertex_property("index"), Some(&index_back[..]));
        for (k, channel) in ["red", "green", "blue"].iter().enumerate() {
            let expected: Vec<f64> = colours.iter().map(|c| f64::from(c[k])).collect();
            assert_eq!(
                back.vertex_property(channel),
                Some(&expected[..]),
                "{channel}"
            );
        }
        assert!(back.report.ignored_properties.is_empty());
    }
}

crate::real_tests!(
    round_trip_is_exact_for_every_writer,
    formats_agree_on_the_same_mesh,
    vertex_attributes_round_trip_through_ply
);

#[test]
fn text_formats_read_the_same_with_crlf_line_ends() {
    let mesh = sphere::<f64>();
    let ascii = WriteOptions::new().encoding(Encoding::Ascii);
    let files = [
        (Format::Obj, write_to_vec(&mesh, Format::Obj, &ascii)),
        (Format::Ply, write_to_vec(&mesh, Format::Ply, &ascii)),
        (Format::Off, off_text(&mesh).into_bytes()),
        (Format::Stl, stl_ascii(&mesh).into_bytes()),
    ];
    for (format, bytes) in files {
        let crlf = String::from_utf8(bytes.clone())
            .unwrap()
            .replace('\n', "\r\n");
        let lf = parse_mesh_bytes::<f64>(&bytes, format, "lf").unwrap();
        let back = parse_mesh_bytes::<f64>(crlf.as_bytes(), format, "crlf").unwrap();
        assert_eq!(back.positions, lf.positions, "{format:?}");
        assert_eq!(back.faces, lf.faces, "{format:?}");
    }
}

#[test]
fn obj_colours_are_written_as_unit_rgb() {
    let mesh = icosphere::<f64>(0, 1.0).unwrap();
    let colours: Vec<[u8; 3]> = (0..mesh.n_vertices())
        .map(|i| [i as u8 * 20, 255, 0])
        .collect();
    let bytes = write_to_vec(&mesh, Format::Obj, &WriteOptions::new().colours(&colours));
    let text = String::from_utf8(bytes.clone()).unwrap();
    let v_lines: Vec<&str> = text.lines().filter(|l| l.starts_with("v ")).collect();
    assert_eq!(v_lines.len(), mesh.n_vertices());
    for (line, c) in v_lines.iter().zip(&colours) {
        let rgb: Vec<f64> = line
            .split_whitespace()
            .skip(4)
            .map(|t| t.parse().unwrap())
            .collect();
        let back: Vec<u8> = rgb.iter().map(|v| (v * 255.0).round() as u8).collect();
        assert_eq!(back, c.to_vec());
    }
    // The reader ignores the colours and keeps the positions exactly.
    assert_eq!(
        read_obj::<f64>(&bytes[..]).unwrap().mesh.positions(),
        mesh.positions()
    );
}

#[test]
fn writers_reject_attributes_they_cannot_store() {
    let mesh = icosphere::<f64>(0, 1.0).unwrap();
    let n = mesh.n_vertices();
    let good = vec![0.0; n];
    let short = vec![0.0; n - 1];
    let colours = vec![[0u8; 3]; n];
    let cases: Vec<(Format, WriteOptions<'_>)> = vec![
        (Format::Obj, WriteOptions::new().scalar_f64("s", &good)),
        (Format::Ply, WriteOptions::new().scalar_f64("s", &short)),
        (Format::Ply, WriteOptions::new().colours(&colours[1..])),
        (
            Format::Ply,
            WriteOptions::new().scalar_f64("two words", &good),
        ),
        (Format::Ply, WriteOptions::new().scalar_f64("", &good)),
        (Format::Ply, WriteOptions::new().scalar_f64("x", &good)),
        (
            Format::Ply,
            WriteOptions::new()
                .colours(&colours)
                .scalar_f64("red", &good),
        ),
        (
            Format::Ply,
            WriteOptions::new()
                .scalar_f64("s", &good)
                .scalar_f64("s", &good),
        ),
    ];
    for (format, options) in cases {
        let mut out = Vec::new();
        let result = match format {
            Format::Obj => write_obj(&mut out, &mesh, &options),
            _ => write_ply(&mut out, &mesh, &options),
        };
        assert!(
            matches!(result, Err(IoError::InvalidAttribute { .. })),
            "{options:?}"
        );
        assert!(
            out.is_empty(),
            "nothing is written when the options are refused"
        );
    }
}

#[test]
fn read_mesh_dispatches_on_the_extension_in_any_case() {
    let dir = tempfile::tempdir().unwrap();
    let mesh = sphere::<f64>();
    let off = dir.path().join("m.OFF");
    std::fs::write(&off, off_text(&mesh)).unwrap();
    let stl = dir.path().join("m.Stl");
    std::fs::write(&stl, stl_binary(&mesh)).unwrap();
    for name in ["m.obj", "m.PLY"] {
        let path = dir.path().join(name);
        write_mesh(&path, &mesh, &WriteOptions::new()).unwrap();
        let loaded = read_mesh::<f64>(&path).unwrap();
        assert_eq!(loaded.mesh.positions(), mesh.positions());
        assert_eq!(loaded.mesh.faces(), mesh.faces());
    }
    assert_eq!(read_mesh::<f64>(&off).unwrap().report.format, Format::Off);
    assert_eq!(read_mesh::<f64>(&stl).unwrap().report.format, Format::Stl);

    let unknown = dir.path().join("m.txt");
    std::fs::write(&unknown, "v 0 0 0\n").unwrap();
    assert!(matches!(
        read_mesh::<f64>(&unknown),
        Err(IoError::UnknownFormat { .. })
    ));
    assert!(matches!(
        read_mesh::<f64>(dir.path().join("none.obj")),
        Err(IoError::Io { .. })
    ));
    assert!(matches!(
        write_mesh(dir.path().join("m.stl"), &mesh, &WriteOptions::new()),
        Err(IoError::UnknownFormat { .. })
    ));
}

/// The corpus directory.
fn corpus(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/corpus")
        .join(name)
}

#[test]
fn corpus_files_give_their_documented_errors() {
    let line = |n| Location::Line(n);
    let element = |e: &str, index| Location::Element {
        element: e.to_owned(),
        index,
    };
    type Check = Box<dyn Fn(&IoError) -> bool>;
    let cases: Vec<(&str, Check)> = vec![
        (
            "truncated.ply",
            Box::new(
                move |e| matches!(e, IoError::Truncated { at, .. } if *at == element("face", 2)),
            ),
        ),
        (
            "truncated.off",
            Box::new(move |e| matches!(e, IoError::Truncated { at, .. } if *at == line(10))),
        ),
        (
            "wrong_counts.off",
            Box::new(move |e| matches!(e, IoError::TrailingData { at, .. } if *at == line(10))),
        ),
        (
            "wrong_counts.stl",
            Box::new(|e| {
                matches!(
                    e,
                    IoError::SizeMismatch {
                        declared: 5,
                        expected_bytes: 334,
                        actual_bytes: 284,
                        ..
                    }
                )
            }),
        ),
        (
            "negative_index.off",
            Box::new(
                move |e| matches!(e, IoError::IndexOutOfRange { index: -3, at, .. } if *at == line(9)),
            ),
        ),
        (
            "negative_index.ply",
            Box::new(
                move |e| matches!(e, IoError::IndexOutOfRange { index: -2, at, .. } if *at == line(16)),
            ),
        ),
        (
            "out_of_range.obj",
            Box::new(
                move |e| matches!(e, IoError::IndexOutOfRange { index: 5, n_vertices: 4, at, .. } if *at == line(8)),
            ),
        ),
        (
            "nan.obj",
            Box::new(
                move |e| matches!(e, IoError::NonFiniteCoordinate { vertex: 2, at, .. } if *at == line(3)),
            ),
        ),
        (
            "inf.ply",
            Box::new(
                move |e| matches!(e, IoError::NonFiniteCoordinate { vertex: 3, value, at, .. } if *at == element("vertex", 3) && *value == f64::INFINITY),
            ),
        ),
        (
            "non_manifold_edge.obj",
            Box::new(|e| {
                matches!(
                    e,
                    IoError::InvalidMesh {
                        source: MeshError::NonManifoldEdge { n_faces: 3, .. },
                        ..
                    }
                )
            }),
        ),
        (
            "bowtie.obj",
            Box::new(|e| {
                matches!(
                    e,
                    IoError::InvalidMesh {
                        source: MeshError::NonManifoldVertex { .. },
                        ..
                    }
                )
            }),
        ),
        (
            "flipped.off",
            Box::new(|e| {
                matches!(
                    e,
                    IoError::InvalidMesh {
                        source: MeshError::InconsistentOrientation { .. },
                        ..
                    }
                )
            }),
        ),
        (
            "repeated_index.obj",
            Box::new(|e| {
                matches!(
                    e,
                    IoError::InvalidMesh {
                        source: MeshError::RepeatedIndex { .. },
                        ..
                    }
                )
            }),
        ),
        (
            "empty.obj",
            Box::new(|e| matches!(e, IoError::Empty { .. })),
        ),
        (
            "empty.ply",
            Box::new(|e| matches!(e, IoError::Empty { .. })),
        ),
        (
            "empty.off",
            Box::new(|e| matches!(e, IoError::Empty { .. })),
        ),
        (
            "empty.stl",
            Box::new(|e| matches!(e, IoError::Empty { .. })),
        ),
        (
            "random.ply",
            Box::new(move |e| matches!(e, IoError::Malformed { at, .. } if *at == line(1))),
        ),
        (
            "random.off",
            Box::new(|e| matches!(e, IoError::Malformed { .. })),
        ),
        (
            "random.stl",
            Box::new(|e| {
                matches!(
                    e,
                    IoError::SizeMismatch {
                        actual_bytes: 333,
                        ..
                    }
                )
            }),
        ),
        (
            "huge_count.ply",
            Box::new(
                move |e| matches!(e, IoError::Truncated { at, .. } if *at == element("vertex", 8)),
            ),
        ),
        (
            "huge_count_ascii.ply",
            Box::new(|e| matches!(e, IoError::Truncated { .. })),
        ),
        (
            "huge_count.off",
            Box::new(|e| matches!(e, IoError::Truncated { .. })),
        ),
        (
            "bad_header.ply",
            Box::new(move |e| matches!(e, IoError::Malformed { at, .. } if *at == line(4))),
        ),
        (
            "not_solid.stl",
            Box::new(move |e| matches!(e, IoError::Malformed { at, .. } if *at == line(1))),
        ),
    ];
    let listed: Vec<String> = cases.iter().map(|(n, _)| (*n).to_owned()).collect();
    for entry in std::fs::read_dir(corpus("")).unwrap() {
        let name = entry.unwrap().file_name().to_string_lossy().into_owned();
        assert!(
            name == "README.md" || listed.contains(&name),
            "corpus file {name} has no expected error"
        );
    }
    for (name, check) in &cases {
        for result in [
            read_mesh::<f64>(corpus(name)).map(|_| ()),
            read_mesh::<f32>(corpus(name)).map(|_| ()),
        ] {
            let err = result.expect_err(name);
            assert!(check(&err), "{name}: unexpected error {err:?}");
            let message = err.to_string();
            assert!(
                message.contains(name),
                "{name}: the message names the file: {message}"
            );
            assert_eq!(Path::new(err.file()), corpus(name));
            if let Some(at) = err.location() {
                assert!(
                    message.contains(&at.to_string()),
                    "{name}: the message names {at}: {message}"
                );
            }
        }
    }
}

/// Valid files of a small mesh in every format and encoding, to be mutated.
fn valid_files() -> Vec<(Format, Vec<u8>)> {
    let mesh = icosphere::<f64>(0, 1.0).unwrap();
    let n = mesh.n_vertices();
    let values: Vec<f64> = (0..n).map(|i| i as f64).collect();
    let colours = vec![[1u8, 2, 3]; n];
    let mut files = vec![
        (Format::Off, off_text(&mesh).into_bytes()),
        (Format::Stl, stl_ascii(&mesh).into_bytes()),
        (Format::Stl, stl_binary(&mesh)),
    ];
    for (format, encoding, precision) in writer_configs() {
        let mut options = WriteOptions::new()
            .encoding(encoding)
            .precision(precision)
            .colours(&colours);
        if format == Format::Ply {
            options = options.scalar_f64("q", &values);
        }
        files.push((format, write_to_vec(&mesh, format, &options)));
    }
    files
}

/// The peak virtual memory of the process in bytes (Linux), to catch an allocation sized by a
/// declared count rather than by the input: untouched reservations count too.
fn peak_virtual_memory() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmPeak:"))?;
    let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib * 1024)
}

/// Feeds `bytes` to every reader, with validation, for both scalar types. Must not panic.
fn read_everything(bytes: &[u8]) {
    for format in [Format::Obj, Format::Ply, Format::Off, Format::Stl] {
        if let Ok(raw) = parse_mesh_bytes::<f64>(bytes, format, "fuzz") {
            assert!(
                raw.faces
                    .iter()
                    .flatten()
                    .all(|&i| (i as usize) < raw.positions.len())
            );
            let _ = raw.try_into_loaded("fuzz");
        }
        if let Ok(raw) = parse_mesh_bytes::<f32>(bytes, format, "fuzz") {
            assert!(
                raw.positions
                    .iter()
                    .all(|p| p.iter().all(|c| c.is_finite()))
            );
            let _ = raw.try_into_loaded("fuzz");
        }
    }
}

#[derive(Debug, Clone)]
enum Mutation {
    Flip {
        at: usize,
        bit: u8,
    },
    Truncate {
        at: usize,
    },
    Insert {
        at: usize,
        bytes: Vec<u8>,
    },
    /// Digits that can turn a count into a huge one.
    InsertDigits {
        at: usize,
    },
    /// Replaces the `run`-th run of ASCII digits (a count, an index, a coordinate) by `value`.
    ReplaceNumber {
        run: usize,
        value: &'static str,
    },
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), 0u8..8).prop_map(|(at, bit)| Mutation::Flip { at, bit }),
        any::<usize>().prop_map(|at| Mutation::Truncate { at }),
        (any::<usize>(), prop::collection::vec(any::<u8>(), 1..8))
            .prop_map(|(at, bytes)| Mutation::Insert { at, bytes }),
        any::<usize>().prop_map(|at| Mutation::InsertDigits { at }),
        (
            // Header counts are among the first numbers of a file: favour them.
            prop_oneof![0usize..12, any::<usize>()],
            prop::sample::select(vec![
                "0",
                "2",
                "-1",
                "4294967295",
                "1999999999",
                "99999999999999999999"
            ])
        )
            .prop_map(|(run, value)| Mutation::ReplaceNumber { run, value }),
    ]
}

fn apply(bytes: &mut Vec<u8>, m: &Mutation) {
    if bytes.is_empty() {
        return;
    }
    match m {
        Mutation::Flip { at, bit } => {
            let i = at % bytes.len();
            bytes[i] ^= 1 << bit;
        }
        Mutation::Truncate { at } => bytes.truncate(at % bytes.len()),
        Mutation::Insert { at, bytes: new } => {
            let i = at % (bytes.len() + 1);
            bytes.splice(i..i, new.iter().copied());
        }
        Mutation::InsertDigits { at } => {
            let i = at % (bytes.len() + 1);
            bytes.splice(i..i, b"999999999".iter().copied());
        }
        Mutation::ReplaceNumber { run, value } => {
            let mut runs = Vec::new();
            let mut i = 0;
            while i < bytes.len() {
                if bytes[i].is_ascii_digit() {
                    let start = i;
                    while i < bytes.len() && bytes[i].is_ascii_digit() {
                        i += 1;
                    }
                    runs.push(start..i);
                } else {
                    i += 1;
                }
            }
            if !runs.is_empty() {
                let range = runs[run % runs.len()].clone();
                bytes.splice(range, value.bytes());
            }
        }
    }
}

/// Growth of the peak virtual memory accepted over one fuzzing test: inputs are a few KiB, so
/// anything near this means an allocation was sized from a declared count.
const PEAK_GROWTH_LIMIT: u64 = 1 << 30;

/// 256 cases by default (debug runs stay fast); `PROPTEST_CASES` raises it.
fn fuzz_config() -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(256);
    ProptestConfig {
        cases,
        ..ProptestConfig::default()
    }
}

proptest! {
    #![proptest_config(fuzz_config())]

    #[test]
    fn random_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..2048), prefix in 0usize..5) {
        let before = peak_virtual_memory();
        // Random bodies behind each magic prefix, so the parsers get past the first check.
        let mut input = [&b""[..], b"ply\nformat binary_little_endian 1.0\n", b"OFF\n", b"solid x\n", b"v 1 2 3\nf "][prefix].to_vec();
        input.extend_from_slice(&bytes);
        read_everything(&input);
        if let (Some(a), Some(b)) = (before, peak_virtual_memory()) {
            prop_assert!(b - a < PEAK_GROWTH_LIMIT, "peak virtual memory grew by {} bytes", b - a);
        }
    }

    #[test]
    fn mutated_valid_files_never_panic(
        file in 0usize..11,
        mutations in prop::collection::vec(mutation(), 1..4),
    ) {
        let files = valid_files();
        let (_, mut bytes) = files[file % files.len()].clone();
        let before = peak_virtual_memory();
        for m in &mutations {
            apply(&mut bytes, m);
        }
        read_everything(&bytes);
        if let (Some(a), Some(b)) = (before, peak_virtual_memory()) {
            prop_assert!(b - a < PEAK_GROWTH_LIMIT, "peak virtual memory grew by {} bytes", b - a);
        }
    }
}

#[test]
fn every_valid_fuzz_seed_file_reads() {
    // The unmutated seeds of the mutation test are valid, so mutations start from real files.
    for (format, bytes) in valid_files() {
        let loaded = parse_mesh_bytes::<f64>(&bytes, format, "seed")
            .unwrap()
            .try_into_loaded("seed")
            .unwrap();
        assert_eq!(loaded.mesh.n_faces(), 20, "{format:?}");
    }
}

#[test]
fn test_meshes_load_with_their_listed_counts() {
    let csv = dg_testdata::read_to_string("meshes/meshes.csv");
    let mut header = csv.lines().next().unwrap().split(',');
    let column = |name: &str, header: &mut std::str::Split<'_, char>| {
        header.position(|h| h == name).unwrap()
    };
    let (v_col, f_col, e_col) = (
        column("vertices", &mut header.clone()),
        column("faces", &mut header.clone()),
        column("euler", &mut header),
    );
    let mut n_meshes = 0;
    for row in csv.lines().skip(1) {
        let fields: Vec<&str> = row.split(',').collect();
        let path = dg_testdata::path(&format!("meshes/{}.obj", fields[0]));
        let loaded = read_mesh::<f64>(&path).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(
            loaded.mesh.n_vertices(),
            fields[v_col].parse::<usize>().unwrap(),
            "{}",
            fields[0]
        );
        assert_eq!(
            loaded.mesh.n_faces(),
            fields[f_col].parse::<usize>().unwrap(),
            "{}",
            fields[0]
        );
        assert_eq!(
            loaded.mesh.topology().euler_characteristic(),
            fields[e_col].parse::<i64>().unwrap(),
            "{}",
            fields[0]
        );
        assert_eq!(
            loaded.report.ignored_lines, 0,
            "the test OBJ files hold only comments, v and f"
        );
        n_meshes += 1;
    }
    assert!(n_meshes > 0, "meshes.csv lists meshes");
}

/// `bytes` with every `\n` of its header (up to and including the one after `end_header`)
/// replaced by `eol`, after `prefix`; the body is kept as it is.
fn with_header_line_ends(bytes: &[u8], eol: &[u8], prefix: &[u8]) -> Vec<u8> {
    let marker = b"end_header\n";
    let end = bytes
        .windows(marker.len())
        .position(|w| w == marker)
        .expect("a PLY header")
        + marker.len();
    let mut out = prefix.to_vec();
    for &b in &bytes[..end] {
        if b == b'\n' {
            out.extend_from_slice(eol);
        } else {
            out.push(b);
        }
    }
    out.extend_from_slice(&bytes[end..]);
    out
}

#[test]
fn ply_headers_with_any_line_end_and_a_byte_order_mark_read_the_same() {
    let mesh = sphere::<f64>();
    for encoding in [
        Encoding::Ascii,
        Encoding::BinaryLittleEndian,
        Encoding::BinaryBigEndian,
    ] {
        let bytes = write_to_vec(&mesh, Format::Ply, &WriteOptions::new().encoding(encoding));
        let lf = parse_mesh_bytes::<f64>(&bytes, Format::Ply, "lf").unwrap();
        for eol in [&b"\n"[..], b"\r", b"\r\n"] {
            for bom in [&b""[..], b"\xEF\xBB\xBF"] {
                let file = if encoding == Encoding::Ascii {
                    // A text file has the same line end in its body.
                    let mut file = bom.to_vec();
                    for &b in &bytes {
                        if b == b'\n' {
                            file.extend_from_slice(eol);
                        } else {
                            file.push(b);
                        }
                    }
                    file
                } else {
                    with_header_line_ends(&bytes, eol, bom)
                };
                let back = parse_mesh_bytes::<f64>(&file, Format::Ply, "t").unwrap();
                assert_eq!(back.positions, lf.positions, "{encoding:?} {eol:?} {bom:?}");
                assert_eq!(back.faces, lf.faces, "{encoding:?} {eol:?} {bom:?}");
                let loaded = read_ply::<f64>(&file[..]).unwrap();
                assert_eq!(loaded.mesh.n_faces(), mesh.n_faces());
            }
        }
    }
}

#[test]
fn binary_ply_body_starting_with_a_line_end_byte_is_read_whole() {
    // One triangle whose first coordinate's first byte (little endian) is `\n` or `\r`: the
    // body starts right after the `end_header` terminator, whatever it is.
    for first_byte in [0x0a_u32, 0x0d] {
        let x = f32::from_bits(0x3f80_0000 | first_byte);
        let corners = [[x, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]];
        let mut lf = b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n\
            property float y\nproperty float z\nelement face 1\n\
            property list uchar int vertex_indices\nend_header\n"
            .to_vec();
        for c in corners {
            for v in c {
                lf.extend_from_slice(&v.to_le_bytes());
            }
        }
        lf.push(3);
        for i in 0..3_i32 {
            lf.extend_from_slice(&i.to_le_bytes());
        }
        for eol in [&b"\n"[..], b"\r", b"\r\n"] {
            for bom in [&b""[..], b"\xEF\xBB\xBF"] {
                let file = with_header_line_ends(&lf, eol, bom);
                let raw = parse_mesh_bytes::<f64>(&file, Format::Ply, "t").unwrap();
                let expected: Vec<[f64; 3]> = corners.iter().map(|c| c.map(f64::from)).collect();
                let got: Vec<[f64; 3]> = raw.positions.iter().map(as_f64).collect();
                assert_eq!(got, expected, "{first_byte:#x} {eol:?} {bom:?}");
                assert_eq!(raw.faces, vec![[0, 1, 2]]);
            }
        }
    }
}
