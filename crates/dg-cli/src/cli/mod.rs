//! The command-line interface: argument definitions, error reporting, progress, commands.

mod accuracy;
mod args;
mod commands;
mod failure;
mod mesh_io;
mod picture;
mod pipeline;
mod progress;

use std::io::IsTerminal;
use std::process::ExitCode;

use clap::Parser;

pub use args::Cli;
use failure::exit_code;

/// Settings that every command sees.
#[derive(Clone, Copy, Debug)]
pub struct Globals {
    /// Progress bars (and notes) are wanted: stderr is a terminal and `--quiet` was not given.
    pub show_progress: bool,
    /// `--quiet` was given.
    pub quiet: bool,
}

/// Parses the arguments, runs the command and maps errors to exit codes: 0 success, 1 bad
/// input (or a failed computation), 2 bad usage. Every error is one line on stderr.
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        // A bad option value (an unknown --fit name, a malformed --view …) is one line naming
        // the option and what it accepts, exit 2.
        Err(e) if e.kind() == clap::error::ErrorKind::ValueValidation => {
            eprintln!("dg: {}", value_error_line(&e));
            return ExitCode::from(2);
        }
        // Other usage errors: clap prints them with the usage to stderr and exits 2; help and
        // version go to stdout, exit 0.
        Err(e) => e.exit(),
    };
    let globals = Globals {
        show_progress: !cli.quiet && std::io::stderr().is_terminal(),
        quiet: cli.quiet,
    };
    if let Some(n) = cli.threads {
        // Fails only if a pool was already built, which cannot happen here.
        let _ = rayon::ThreadPoolBuilder::new()
            .num_threads(usize::from(n))
            .build_global();
    }
    mesh_io::configure(cli.repair);
    match commands::run(cli.command, globals) {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            if failure::is_broken_pipe(&error) {
                // The reader of our standard output went away (`dg ... | head`): not an error.
                return ExitCode::SUCCESS;
            }
            eprintln!("dg: error: {}", failure::one_line(&error));
            exit_code(&error)
        }
    }
}

/// The first line of clap's message for a rejected option value (`error: invalid value 'x'
/// for '--fit <NAME>': …`), without the hint lines that follow it.
fn value_error_line(e: &clap::Error) -> String {
    let text = e.render().to_string();
    text.lines()
        .find(|l| !l.trim().is_empty())
        .unwrap_or("error: invalid value")
        .trim()
        .to_string()
}

/// Installs a panic hook that prints one line and exits with code 1, instead of the default
/// message and backtrace. The commands are written so that it never runs.
pub fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        let payload = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| (*s).to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown cause".to_string());
        let place = info
            .location()
            .map(|l| format!(" at {}:{}", l.file(), l.line()))
            .unwrap_or_default();
        eprintln!(
            "dg: internal error{place}: {} (this is a bug in dg; please report it)",
            payload.replace('\n', " ")
        );
        std::process::exit(1);
    }));
}
