//! PLY (Stanford polygon format): ASCII, binary little endian and binary big endian.
//!
//! Read: the `vertex` element's `x`, `y`, `z` of any numeric type (its other scalar properties
//! are returned as [`VertexProperty`](super::VertexProperty) columns), the `face` element's
//! `vertex_indices` (or `vertex_index`) list of any integer types, fan-triangulated. Every other
//! property and element is skipped and listed in the [`LoadReport`](super::LoadReport).
//! Write: `x y z` as `double` or `float`, optional `uchar red green blue`, optional scalar
//! properties (`float` or `double`), then `element face` with `property list uchar int
//! vertex_indices` — the layout MeshLab and trimesh read.

mod header;
mod read;
mod write;

pub(crate) use read::parse_soup;
pub(crate) use write::write;
