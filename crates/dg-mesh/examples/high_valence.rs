//! Times `TriMesh::try_new` (validation and topology) on meshes with one or two vertices of
//! very high valence: a closed bipyramid (two apexes of valence `n`) and an open cone fan (one
//! apex of valence `n`, the rim on the boundary); then, for comparison, on jittered icospheres
//! of 327k and 1.3M faces (valence 5 and 6), best of 5.
//!
//! `cargo run --release -p dg-mesh --example high_valence -- 10000 100000 300000`
//! (valences as arguments; default 300000).
use dg_core::Vector3;
use dg_mesh::TriMesh;
use std::time::Instant;

/// Rim `0..n` on the unit circle, apexes `n` (and `n + 1` for the closed bipyramid).
fn fan(n: usize, closed: bool) -> (Vec<Vector3<f64>>, Vec<[u32; 3]>) {
    let mut p: Vec<Vector3<f64>> = (0..n)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            Vector3::new(a.cos(), a.sin(), 0.0)
        })
        .collect();
    p.push(Vector3::new(0.0, 0.0, 0.5));
    let (top, bottom) = (n as u32, n as u32 + 1);
    let mut f = Vec::with_capacity(2 * n);
    for k in 0..n as u32 {
        let next = (k + 1) % n as u32;
        f.push([k, next, top]);
    }
    if closed {
        p.push(Vector3::new(0.0, 0.0, -0.5));
        for k in 0..n as u32 {
            f.push([(k + 1) % n as u32, k, bottom]);
        }
    }
    (p, f)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut valences: Vec<usize> = std::env::args()
        .skip(1)
        .map(|a| a.parse())
        .collect::<Result<_, _>>()?;
    if valences.is_empty() {
        valences.push(300_000);
    }
    for n in valences {
        for (name, closed) in [("bipyramid", true), ("cone", false)] {
            let (p, f) = fan(n, closed);
            let start = Instant::now();
            let mesh = TriMesh::try_new(p, f)?;
            let secs = start.elapsed().as_secs_f64();
            let t = mesh.topology();
            println!(
                "{name} valence {n}: {} faces, {} edges, {} boundary edges: {secs:.3} s",
                mesh.n_faces(),
                t.n_edges(),
                t.n_boundary_edges()
            );
        }
    }
    for level in [7u32, 8] {
        let m = dg_mesh::generators::icosphere_with::<f64>(
            level,
            1.0,
            &dg_mesh::generators::Jitter::new(0.3, 1),
        )?;
        let mut best = f64::INFINITY;
        for _ in 0..5 {
            let (p, f) = (m.positions().to_vec(), m.faces().to_vec());
            let start = Instant::now();
            let mesh = TriMesh::try_new(p, f)?;
            best = best.min(start.elapsed().as_secs_f64());
            std::hint::black_box(mesh);
        }
        println!("icosphere {} faces: {best:.3} s", m.n_faces());
    }
    Ok(())
}
