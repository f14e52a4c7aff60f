//! dg-mesh: triangle meshes (skeleton; see issue 3).
#![deny(missing_docs)]

pub mod io;
