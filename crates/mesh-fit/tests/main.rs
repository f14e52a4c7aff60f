//! Integration tests of mesh-fit (one binary).

mod accuracy;
mod exactness;
mod global;
mod laplacian;
mod scale;
mod support;
