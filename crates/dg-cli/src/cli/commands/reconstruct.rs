//! `dg reconstruct MESH --subdivisions K -o OUT.ply|OUT.obj`: the smooth surface as a refined
//! mesh (every face split K×K by the RS pattern, vertices at the blended positions; paper
//! Fig. 2).

use anyhow::{Context, Result};
use dg_mesh::io::{WriteOptions, write_mesh};
use mesh_blend::reconstruct_mesh;

use crate::cli::Globals;
use crate::cli::args::{Method, ReconstructArgs};
use crate::cli::failure::usage;
use crate::cli::mesh_io;
use crate::cli::pipeline::Fitted;
use crate::cli::progress::Progress;

/// Largest number of triangles of a reconstruction.
pub const MAX_TRIANGLES: u64 = 50_000_000;

/// Runs `dg reconstruct`.
pub fn run(args: &ReconstructArgs, globals: Globals) -> Result<()> {
    mesh_io::refuse_same(&args.out, &[args.mesh.as_path()])?;
    let file = args.mesh.display().to_string();
    let (surface, _input) =
        mesh_io::open_fitted(&args.mesh, args.fit.preset, Method::Smooth, globals)?;
    let mesh = surface.mesh();
    let k = u64::from(args.subdivisions);
    if k.saturating_mul(k).saturating_mul(mesh.n_faces() as u64) > MAX_TRIANGLES || k > 1024 {
        return Err(usage(format!(
            "--subdivisions {k} gives more than {MAX_TRIANGLES} triangles on this mesh"
        )));
    }
    let fitted = Fitted::from_surface(&surface)?;
    let eval = fitted.evaluator(Method::Smooth)?;
    let rec = Progress::spin(globals, "reconstructing", || {
        reconstruct_mesh(&eval, k as usize)
    })
    .with_context(|| file.clone())?;
    // Written atomically (a temporary file beside the target, renamed over it).
    write_mesh(&args.out, &rec.mesh, &WriteOptions::new())?;
    Ok(())
}
