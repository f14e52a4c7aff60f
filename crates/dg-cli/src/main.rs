//! `dg`: nearly smooth differential operators on mesh files.
//!
//! Run `dg --help` for the commands. This file only installs the last-resort panic hook,
//! parses the arguments and maps errors to exit codes; the work is in `cli/`.

mod cli;

use std::process::ExitCode;

fn main() -> ExitCode {
    cli::install_panic_hook();
    cli::main()
}
