//! One module per command.

mod geodesic;
mod info;
mod render;

use anyhow::{Result, bail};

use super::Globals;
use super::args::Command;

/// Runs a parsed command.
pub fn run(command: Command, globals: Globals) -> Result<()> {
    match command {
        Command::Info(a) => info::run(&a, globals),
        Command::Geodesic(a) => geodesic::run(&a, globals),
        Command::Render(a) => render::run(&a, globals),
        Command::Curvature(_) => not_yet("curvature"),
        Command::Field(_) => not_yet("field"),
        Command::Sample(_) => not_yet("sample"),
        Command::Reconstruct(_) => not_yet("reconstruct"),
        Command::Demo(_) => not_yet("demo"),
    }
}

/// The error of a command whose numerics are not in this build yet.
pub fn not_yet(what: &str) -> Result<()> {
    bail!(
        "{what} is not yet available in this build of dg (it needs the vertex fits and \
         blending of mesh-fit and mesh-blend)"
    )
}
