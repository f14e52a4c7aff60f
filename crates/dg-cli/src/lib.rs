//! The library side of the `dg` command: the parsers and writers of the command's file
//! formats.
//!
//! The command itself (`src/main.rs`) is thin: argument parsing, files, progress bars and
//! pictures (drawn by the `dg-render` crate); every number it prints comes from the
//! workspace's numeric crates.
//!
//! - [`input`]: vertex-value files, sample files (`face,alpha,beta`) and option values.
//! - [`output`]: CSV tables.
#![deny(missing_docs)]

mod error;
pub mod input;
pub mod output;

pub use error::InputError;
