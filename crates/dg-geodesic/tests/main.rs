//! Integration tests of dg-geodesic (one test binary).

mod common;
mod degenerate;
mod errors;
mod parallel;
mod paths;
mod properties;
mod reference;
