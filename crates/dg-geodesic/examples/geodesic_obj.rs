//! Exact geodesic distances from one vertex of an OBJ mesh, with timing and statistics.
//!
//! ```text
//! cargo run --release -p dg-geodesic --example geodesic_obj -- mesh.obj 0 [reference.csv]
//! ```
//! `MESH` may also be `icosphere:LEVEL` (generated; `WRITE_OBJ=path` saves it). With a reference CSV (`vertex,single,...`), prints the maximum absolute difference.

use std::time::Instant;

use dg_core::Vector3;
use dg_geodesic::{GeodesicOptions, GeodesicSolver, GeodesicSource};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    if args.len() < 3 {
        eprintln!("usage: geodesic_obj MESH.obj SOURCE_VERTEX [REFERENCE.csv] [REPEATS]");
        std::process::exit(2);
    }
    let mut positions = Vec::new();
    let mut faces = Vec::new();
    let text = if let Some(level) = args[1].strip_prefix("icosphere:") {
        let mesh = dg_mesh::generators::icosphere::<f64>(level.parse()?, 1.0)?;
        positions = mesh.positions().to_vec();
        faces = mesh.faces().to_vec();
        if let Ok(out) = std::env::var("WRITE_OBJ") {
            use std::fmt::Write as _;
            let mut s = String::new();
            for p in &positions {
                writeln!(s, "v {} {} {}", p.x, p.y, p.z)?;
            }
            for f in &faces {
                writeln!(s, "f {} {} {}", f[0] + 1, f[1] + 1, f[2] + 1)?;
            }
            std::fs::write(out, s)?;
        }
        String::new()
    } else {
        std::fs::read_to_string(&args[1])?
    };
    for line in text.lines() {
        let mut it = line.split_whitespace();
        match it.next() {
            Some("v") => {
                let c: Vec<f64> = it.take(3).map(str::parse).collect::<Result<_, _>>()?;
                positions.push(Vector3::new(c[0], c[1], c[2]));
            }
            Some("f") => {
                let c: Vec<u32> = it
                    .take(3)
                    .map(|s| s.split('/').next().unwrap_or("").parse::<u32>())
                    .collect::<Result<_, _>>()?;
                faces.push([c[0] - 1, c[1] - 1, c[2] - 1]);
            }
            _ => {}
        }
    }
    let source: usize = args[2].parse()?;
    let repeats: usize = args.get(4).map(|s| s.parse()).transpose()?.unwrap_or(1);
    let solver = GeodesicSolver::try_from_arrays(&positions, &faces)?;
    let mut best = f64::INFINITY;
    let mut field = None;
    for _ in 0..repeats.max(1) {
        let t = Instant::now();
        let f = solver.solve(
            &[GeodesicSource::Vertex(dg_mesh::VertexId(source as u32))],
            &GeodesicOptions::default(),
        )?;
        best = best.min(t.elapsed().as_secs_f64());
        field = Some(f);
    }
    let field = field.expect("at least one run");
    println!(
        "V={} F={} time={:.4}s stats={:?}",
        positions.len(),
        faces.len(),
        best,
        field.stats()
    );
    if let Some(reference) = args.get(3).filter(|s| !s.is_empty() && *s != "-") {
        let text = std::fs::read_to_string(reference)?;
        let d = field.distances();
        let mut max_err = 0f64;
        let mut worst = 0usize;
        for line in text.lines().skip(1) {
            let cols: Vec<&str> = line.split(',').collect();
            let v: usize = cols[0].parse()?;
            let r: f64 = cols[1].parse()?;
            let e = (d[v] - r).abs();
            if e.is_nan() || e > max_err {
                max_err = e;
                worst = v;
            }
        }
        println!(
            "max abs error vs reference: {max_err:.3e} at vertex {worst} (ours {}, ref row)",
            d[worst]
        );
    }
    Ok(())
}
