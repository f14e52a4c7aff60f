//! `dg sample MESH (--regular K | --poisson N) [--seed S] -o SAMPLES`: the paper's RS and PS
//! point sets (mesh-blend) on the repaired mesh, written as `face,alpha,beta` on the input's
//! faces (the same points; faces numbered as the input's triangles, weights in its corner
//! order), ready for `--at`.

use anyhow::{Context, Result};
use dg_cli::input::SAMPLES_HEADER;
use dg_cli::output::{OutputKind, write_csv};
use dg_mesh::SurfacePoint;
use dg_mesh::repair::RepairMaps;
use mesh_blend::{PoissonOptions, PoissonTarget, poisson_disk_samples, regular_samples};

use crate::cli::Globals;
use crate::cli::args::SampleArgs;
use crate::cli::failure::usage;
use crate::cli::mesh_io;
use crate::cli::progress::Progress;

/// Largest number of samples written (the table takes about 40 bytes a row).
pub const MAX_SAMPLES: u64 = 50_000_000;

/// A mesh point as a point of the input triangle its face comes from (weights in the input's
/// corner order).
pub fn to_input(maps: &RepairMaps, p: &SurfacePoint<f64>) -> (usize, [f64; 3]) {
    let t = maps.face_to_triangle(p.face);
    let mut b = p.bary;
    if let Some(map) = maps.triangle_to_face(t) {
        for (m, &c) in map.perm.iter().enumerate() {
            b[c as usize] = p.bary[m];
        }
    }
    (t, b)
}

/// Writes points as a samples table (on the input's faces) to a file or standard output.
pub fn write_samples(out: &str, maps: &RepairMaps, points: &[SurfacePoint<f64>]) -> Result<()> {
    let on_input: Vec<(usize, [f64; 3])> = points.iter().map(|p| to_input(maps, p)).collect();
    let face: Vec<f64> = on_input.iter().map(|p| p.0 as f64).collect();
    let alpha: Vec<f64> = on_input.iter().map(|p| p.1[1]).collect();
    let beta: Vec<f64> = on_input.iter().map(|p| p.1[2]).collect();
    let names: Vec<&str> = SAMPLES_HEADER.split(',').collect();
    let columns: [&[f64]; 3] = [&face, &alpha, &beta];
    if OutputKind::of(out) == OutputKind::Stdout {
        let stdout = std::io::stdout();
        let mut lock = stdout.lock();
        write_csv(&mut lock, &names, &columns).context("standard output")?;
    } else {
        mesh_io::write_file(std::path::Path::new(out), |w| {
            write_csv(w, &names, &columns)
        })?;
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
    if OutputKind::of(&args.out) != OutputKind::Stdout {
        mesh_io::refuse_same(std::path::Path::new(&args.out), &[args.mesh.as_path()])?;
    }
    let file = args.mesh.display().to_string();
    let repaired = mesh_io::read_repaired(&args.mesh, globals)?;
    let mesh = &repaired.repaired.mesh;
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
    write_samples(&args.out, &repaired.repaired.maps, &points)
}
