//! One module per command.

mod curvature;
mod demo;
mod field;
mod geodesic;
mod info;
mod reconstruct;
mod render;
mod repair;
mod sample;

use anyhow::Result;

use super::Globals;
use super::args::Command;

/// Runs a parsed command.
pub fn run(command: Command, globals: Globals) -> Result<()> {
    match command {
        Command::Info(a) => info::run(&a, globals),
        Command::Geodesic(a) => geodesic::run(&a, globals),
        Command::Render(a) => render::run(&a, globals),
        Command::Curvature(a) => curvature::run(&a, globals),
        Command::Field(a) => field::run(&a, globals),
        Command::Sample(a) => sample::run(&a, globals),
        Command::Reconstruct(a) => reconstruct::run(&a, globals),
        Command::Demo(a) => demo::run(&a, globals),
        Command::Repair(a) => repair::run(&a, globals),
    }
}
