//! `dg sample MESH (--regular K | --poisson N) [--seed S] -o SAMPLES`: the paper's RS and PS
//! point sets (mesh-blend), written as `face,alpha,beta`.

use anyhow::{Context, Result};
use dg_cli::input::SAMPLES_HEADER;
use dg_cli::output::{OutputKind, write_csv};
use dg_mesh::SurfacePoint;
use mesh_blend::{PoissonOptions, PoissonTarget, poisson_disk_samples, regular_samples};

use crate::cli::Globals;
use crate::cli::args::SampleArgs;
use crate::cli::failure::usage;
use crate::cli::mesh_io;
use crate::cli::progress::Progress;

/// Largest number of samples written (the table takes about 40 bytes a row).
pub const MAX_SAMPLES: u64 = 50_000_000;

/// Writes points as a samples table to a file or standard output.
pub fn write_samples(out: &str, points: &[SurfacePoint<f64>]) -> Result<()> {
    let face: Vec<f64> = points.iter().map(|p| f64::from(p.face.0)).collect();
    let alpha: Vec<f64> = points.iter().map(|p| p.bary[1]).collect();
    let beta: Vec<f64> = points.iter().map(|p| p.bary[2]).collect();
    let names: Vec<&str> = SAMPLES_HEADER.split(',').collect();
    let columns: [&[f64]; 3] = [&face, &alpha, &beta];
    if OutputKind::of(out) == OutputKind::Stdout {
        let stdout = std::io::stdout();
        let mut lock = stdout.lock();
        write_csv(&mut lock, &names, &columns).context("standard output")?;
    } else {
        let mut file =
            std::fs::File::create(out).with_context(|| format!("{out}: cannot create"))?;
        write_csv(&mut file, &names, &columns).with_context(|| format!("{out}: cannot write"))?;
    }
    Ok(())
}

/// Runs `dg sample`.
pub fn run(args: &SampleArgs, globals: Globals) -> Result<()> {
    if !matches!(
        OutputKind::of(&args.out),
        OutputKind::Csv | OutputKind::Stdout
    ) {
        return Err(usage(format!(
            "{}: samples are written as CSV (.csv or - for standard output)",
            args.out
        )));
    }
    let loaded = mesh_io::read(&args.mesh, globals)?;
    let mesh = &loaded.mesh;
    let file = args.mesh.display().to_string();
    let points = match (args.regular, args.poisson) {
        (Some(k), _) => {
            let per_face = (u64::from(k) + 1) * (u64::from(k) + 2) / 2;
            if per_face.saturating_mul(mesh.n_faces() as u64) > MAX_SAMPLES {
                return Err(usage(format!(
                    "--regular {k} gives more than {MAX_SAMPLES} samples on this mesh"
                )));
            }
            regular_samples(mesh, k as usize).with_context(|| file.clone())?
        }
        (None, Some(n)) => {
            if n > MAX_SAMPLES {
                return Err(usage(format!(
                    "--poisson {n}: at most {MAX_SAMPLES} samples"
                )));
            }
            let options = PoissonOptions {
                target: PoissonTarget::Count(n as usize),
                seed: args.seed,
                ..PoissonOptions::default()
            };
            Progress::spin(globals, "Poisson disk sampling", || {
                poisson_disk_samples(mesh, &options)
            })
            .with_context(|| file.clone())?
            .points
        }
        // clap requires one of the two.
        (None, None) => return Err(usage("--regular K or --poisson N is required")),
    };
    write_samples(&args.out, &points)
}
