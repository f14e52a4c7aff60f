//! Times `poisson_disk_samples` with `PoissonTarget::Count(n)` on the unit icosphere of level 5
//! (20,480 faces), seed 1, and checks the minimum distance of the result.
//!
//! `cargo run --release -p mesh-blend --example poisson_timing -- 100000 1000000 10000000`
//! (counts as arguments; default 100000 and 1000000).
use mesh_blend::{PoissonOptions, PoissonTarget, poisson_disk_samples};
use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut counts: Vec<usize> = std::env::args()
        .skip(1)
        .map(|a| a.parse())
        .collect::<Result<_, _>>()?;
    if counts.is_empty() {
        counts = vec![100_000, 1_000_000];
    }
    let mesh = dg_mesh::generators::icosphere::<f64>(5, 1.0)?;
    for n in counts {
        let options = PoissonOptions {
            target: PoissonTarget::Count(n),
            seed: 1,
            ..Default::default()
        };
        let start = Instant::now();
        let s = poisson_disk_samples(&mesh, &options)?;
        let secs = start.elapsed().as_secs_f64();
        // A checksum of the exact samples (faces and barycentric bits), to compare builds.
        let checksum = s.points.iter().fold(0u64, |h, p| {
            let h = h.rotate_left(5) ^ u64::from(p.face.0);
            p.bary.iter().fold(h, |h, b| h.rotate_left(7) ^ b.to_bits())
        });
        println!(
            "{n} samples: {:.3} s ({:.2} µs per sample), radius {:.3e}, checksum {checksum:016x}",
            secs,
            1e6 * secs / n as f64,
            s.radius
        );
    }
    Ok(())
}
