//! File-format throughput: reading a 1M-face binary PLY and OBJ (parse only, and parse plus
//! validation with `TriMesh::try_new`), parsing and welding a binary STL, writing binary PLY.
//!
//! The mesh is the generated torus `torus(1, 0.4, 1000, 500)` (500 000 vertices, 1 000 000
//! faces), written once to a temporary directory in the setup; only the reading is timed.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use dg_mesh::generators::torus;
use dg_mesh::io::{
    Encoding, Format, WriteOptions, parse_mesh_bytes, read_mesh, write_mesh, write_ply,
};

fn io(c: &mut Criterion) {
    let mesh = torus::<f64>(1.0, 0.4, 1000, 500).expect("torus");
    let n = mesh.n_faces();
    let dir = tempfile::tempdir().expect("tempdir");
    let ply = dir.path().join("torus.ply");
    let obj = dir.path().join("torus.obj");
    write_mesh(
        &ply,
        &mesh,
        &WriteOptions::new().encoding(Encoding::BinaryLittleEndian),
    )
    .expect("write ply");
    write_mesh(&obj, &mesh, &WriteOptions::new()).expect("write obj");
    let ply_bytes = std::fs::read(&ply).expect("read ply");
    let stl_bytes = binary_stl(&mesh);
    let obj_bytes = std::fs::read(&obj).expect("read obj");

    let mut group = c.benchmark_group("io");
    group.sample_size(10);
    group.bench_function(format!("parse_ply_binary/torus/{n}"), |b| {
        b.iter(|| {
            parse_mesh_bytes::<f64>(black_box(&ply_bytes), Format::Ply, "bench").expect("parse")
        })
    });
    group.bench_function(format!("read_ply_binary/torus/{n}"), |b| {
        b.iter(|| read_mesh::<f64>(black_box(&ply)).expect("read"))
    });
    group.bench_function(format!("parse_obj/torus/{n}"), |b| {
        b.iter(|| {
            parse_mesh_bytes::<f64>(black_box(&obj_bytes), Format::Obj, "bench").expect("parse")
        })
    });
    group.bench_function(format!("read_obj/torus/{n}"), |b| {
        b.iter(|| read_mesh::<f64>(black_box(&obj)).expect("read"))
    });
    group.bench_function(format!("parse_stl_binary_welded/torus/{n}"), |b| {
        b.iter(|| {
            parse_mesh_bytes::<f64>(black_box(&stl_bytes), Format::Stl, "bench").expect("parse")
        })
    });
    group.bench_function(format!("write_ply_binary/torus/{n}"), |b| {
        b.iter(|| {
            let mut out = Vec::with_capacity(ply_bytes.len());
            write_ply(&mut out, black_box(&mesh), &WriteOptions::new()).expect("write");
            out
        })
    });
    group.finish();
}

/// A binary STL of the mesh (every triangle with its own corners, as `f32`).
fn binary_stl(mesh: &dg_mesh::TriMesh<f64>) -> Vec<u8> {
    let mut out = vec![b' '; 80];
    out.extend_from_slice(&(mesh.n_faces() as u32).to_le_bytes());
    for f in mesh.faces() {
        out.extend_from_slice(&[0u8; 12]);
        for &i in f {
            let p = mesh.positions()[i as usize];
            for k in 0..3 {
                out.extend_from_slice(&(p[k] as f32).to_le_bytes());
            }
        }
        out.extend_from_slice(&[0, 0]);
    }
    out
}

criterion_group!(benches, io);
criterion_main!(benches);
