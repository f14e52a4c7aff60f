//! Timing of one single-source propagation on the benchmark meshes, for
//! `scripts/geodesic_side_by_side.py` (which runs pygeodesic on the same files in the same
//! run).
//!
//! ```text
//! cargo run --release -p dg-geodesic --example geodesic_timing -- MESH SOURCE REPEATS [OUT.obj]
//! ```
//! `MESH` is an OBJ path, `PATH@loopK` (that OBJ Loop-subdivided `K` times with
//! `dg_mesh::generators::loop_subdivide`) or `strip:N` (the flat `1 × N` strip of `2N`
//! right triangles). With `OUT.obj` the mesh is written there first (for the peer run).
//! Prints one line `key=value ...`: faces, best wall time of the propagation on the calling
//! thread (`solve_s`) and spread over the rayon pool (`parallel_s`; `RAYON_NUM_THREADS` sets
//! its size), the solver's construction timed apart, windows propagated per face and ns per
//! propagated window (of the one-thread run), and a fingerprint of the vertex distances (the
//! same for both runs, checked; compare it across builds).

use std::time::Instant;

use dg_core::Parallelism;
use dg_geodesic::{GeodesicError, GeodesicOptions, GeodesicSolver, GeodesicSource, GeodesicStats};
use dg_mesh::{TriMesh, VertexId};

fn load(spec: &str) -> Result<TriMesh<f64>, Box<dyn std::error::Error>> {
    if let Some(n) = spec.strip_prefix("strip:") {
        let n: usize = n.parse()?;
        return Ok(dg_mesh::generators::planar_grid(n + 1, 2, n as f64, 1.0)?);
    }
    let (path, levels) = match spec.split_once("@loop") {
        Some((p, k)) => (p, k.parse::<usize>()?),
        None => (spec, 0),
    };
    let mut mesh = dg_mesh::io::read_mesh::<f64>(path)?.mesh;
    for _ in 0..levels {
        mesh = dg_mesh::generators::loop_subdivide(&mesh)?;
    }
    Ok(mesh)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    if args.len() < 4 {
        eprintln!("usage: geodesic_timing MESH SOURCE REPEATS [OUT.obj]");
        std::process::exit(2);
    }
    let mesh = load(&args[1])?;
    if let Some(out) = args.get(4) {
        let file = std::io::BufWriter::new(std::fs::File::create(out)?);
        dg_mesh::io::write_obj(file, &mesh, &dg_mesh::io::WriteOptions::new())?;
    }
    let source: u32 = args[2].parse()?;
    let repeats: usize = args[3].parse()?;
    let t = Instant::now();
    let solver = GeodesicSolver::new(&mesh);
    let build = t.elapsed().as_secs_f64();
    let sources = [GeodesicSource::Vertex(VertexId(source))];
    let time = |parallelism: Parallelism| -> Result<(f64, GeodesicStats, u64), GeodesicError> {
        let options = GeodesicOptions::default().with_parallelism(parallelism);
        let mut best = f64::INFINITY;
        let mut stats = GeodesicStats::default();
        let mut hash = 0;
        for _ in 0..repeats.max(1) {
            let t = Instant::now();
            let field = solver.solve(&sources, &options)?;
            best = best.min(t.elapsed().as_secs_f64());
            stats = field.stats();
            hash = fingerprint(field.distances());
        }
        Ok((best, stats, hash))
    };
    let (best, s, hash) = time(Parallelism::Sequential)?;
    let (parallel, _, parallel_hash) = time(Parallelism::Rayon)?;
    if parallel_hash != hash {
        return Err("the parallel propagation differs from the sequential one".into());
    }
    let nf = mesh.n_faces() as f64;
    println!(
        "faces={} build_s={build:.4} solve_s={best:.4} parallel_s={parallel:.4} windows_created={} windows_propagated={} \
         propagated_per_face={:.2} ns_per_window={:.1} peak_windows={} rounds={} distances={hash:016x}",
        mesh.n_faces(),
        s.windows_created,
        s.windows_propagated,
        s.windows_propagated as f64 / nf,
        best * 1e9 / s.windows_propagated.max(1) as f64,
        s.peak_windows,
        s.rounds
    );
    Ok(())
}

/// FNV-1a hash of the bits of the vertex distances: equal outputs of two builds (or of the
/// two parallelisms) have equal fingerprints.
fn fingerprint(distances: &[f64]) -> u64 {
    distances.iter().fold(0xcbf2_9ce4_8422_2325, |h, d| {
        (h ^ d.to_bits()).wrapping_mul(0x0100_0000_01b3)
    })
}
