//! End-to-end tests of the `dg` binary: every command on generated meshes, the
//! output formats and column contracts, and the exit codes and one-line messages of errors.

mod common;
mod curvature;
mod demo;
mod errors;
mod field;
mod fit;
mod geodesic;
mod info;
mod render;
mod repair;
mod sample;
