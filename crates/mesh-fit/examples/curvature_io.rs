//! The whole curvature process of one preset, as a user runs it: read a mesh file, fit, vertex
//! curvatures, write a binary PLY with `K, H, k1, k2` per vertex. Prints the time of each stage
//! (the side-by-side speed comparison with libigl in `docs/PERFORMANCE.md` runs this, and
//! `dg curvature` for the default preset).
//!
//! Run: `cargo run --release -p mesh-fit --example curvature_io -- PRESET IN.obj OUT.ply`.
//! `--loop N` subdivides the mesh N times after reading (Loop). With `--field` it also fits one field and assembles the fitting matrix (the work a field
//! query adds), to measure their time and memory.

use std::time::Instant;

use dg_mesh::io::{Encoding, WriteOptions, read_mesh, write_mesh};
use mesh_fit::{FitPreset, fit_mesh_with};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [preset, input, output, rest @ ..] = args.as_slice() else {
        return Err("usage: curvature_io PRESET IN OUT.ply [--loop N] [--field]".into());
    };
    let preset: FitPreset = preset.parse()?;
    let t0 = Instant::now();
    let mut mesh = read_mesh::<f64>(input)?.mesh;
    // `--loop N`: N steps of Loop subdivision after reading (the 280k / 1.1M-face bunnies).
    if let Some(k) = rest.iter().position(|a| a == "--loop") {
        let steps: usize = rest.get(k + 1).ok_or("--loop needs a count")?.parse()?;
        for _ in 0..steps {
            mesh = dg_mesh::generators::loop_subdivide(&mesh)?;
        }
    }
    let t_read = t0.elapsed();
    let t = Instant::now();
    let fit = fit_mesh_with(&mesh, &preset.options())?;
    let t_fit = t.elapsed();
    let t = Instant::now();
    let c = fit.vertex_curvatures();
    let t_curv = t.elapsed();
    if rest.iter().any(|a| a == "--field") {
        let t = Instant::now();
        let z: Vec<f64> = mesh.positions().iter().map(|p| p.z).collect();
        let f = fit.fit_field(&z)?;
        let m = fit.fitting_matrix();
        eprintln!(
            "field + matrix: {:.0} ms ({} fields, {} nnz)",
            t.elapsed().as_secs_f64() * 1e3,
            f.len(),
            m.nnz()
        );
    }
    let t = Instant::now();
    let options = WriteOptions::new()
        .encoding(Encoding::BinaryLittleEndian)
        .scalar_f64("K", &c.gaussian)
        .scalar_f64("H", &c.mean)
        .scalar_f64("k1", &c.k1)
        .scalar_f64("k2", &c.k2);
    write_mesh(output, &mesh, &options)?;
    let t_write = t.elapsed();
    let s = fit.summary();
    eprintln!(
        "{preset}: {} vertices, read {:.0} ms, fit {:.0} ms, curvature {:.0} ms, write {:.0} ms, total {:.0} ms; failed {}, fallbacks {}",
        mesh.n_vertices(),
        t_read.as_secs_f64() * 1e3,
        t_fit.as_secs_f64() * 1e3,
        t_curv.as_secs_f64() * 1e3,
        t_write.as_secs_f64() * 1e3,
        t0.elapsed().as_secs_f64() * 1e3,
        s.n_failed,
        s.n_fallback
    );
    Ok(())
}
