//! `dg`: nearly smooth differential operators on mesh files (command-line interface; in progress).

fn main() {}
