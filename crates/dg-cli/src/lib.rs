//! The library side of the `dg` command: the software renderer for scalar fields on meshes,
//! and the parsers and writers of the command's file formats.
//!
//! The command itself (`src/main.rs`) is thin: argument parsing, files, progress bars and
//! pictures; every number it prints comes from the workspace's numeric crates.
//!
//! - [`render`]: z-buffered software rasterisation with colour maps, colour bar, isolines
//!   and glyphs, written as PNG.
//! - [`input`]: vertex-value files, sample files (`face,alpha,beta`) and option values.
//! - [`output`]: CSV tables.
#![deny(missing_docs)]

mod error;
pub mod input;
pub mod output;
pub mod render;

pub use error::InputError;
