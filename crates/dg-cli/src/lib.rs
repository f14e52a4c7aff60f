//! The library side of the `dg` command: the software renderer for scalar fields on meshes,
//! and the parsers and writers of the command's file formats.
//!
//! The command itself (`src/main.rs`) is thin: argument parsing, files, progress bars and
//! pictures; every number it prints comes from the workspace's numeric crates.
#![deny(missing_docs)]

pub mod render;
