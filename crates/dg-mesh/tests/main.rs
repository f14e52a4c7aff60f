//! Integration tests of dg-mesh (one test binary; one module per topic).

mod common;
mod generators;
mod io;
mod polar;
mod topology;
mod validation;
