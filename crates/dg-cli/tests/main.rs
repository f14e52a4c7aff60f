//! End-to-end tests of the `dg` binary: every implemented command on generated meshes, the
//! output formats and column contracts, and the exit codes and one-line messages of errors.

mod common;
mod errors;
mod geodesic;
mod info;
mod render;
