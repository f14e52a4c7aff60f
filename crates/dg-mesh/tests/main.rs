//! Integration tests of dg-mesh (one test binary; one module per topic).

mod common;
mod data;
mod generators;
mod intrinsic;
mod io;
mod polar;
mod properties;
mod repair;
mod stencil;
mod surface_point;
mod topology;
mod validation;
