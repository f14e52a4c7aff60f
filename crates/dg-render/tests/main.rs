//! Integration tests of dg-render.

mod colour_maps;
mod common;
mod scenes;
mod shading;
mod stability;
