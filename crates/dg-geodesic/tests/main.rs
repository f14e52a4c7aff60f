//! Integration tests of dg-geodesic (one test binary).

mod bends;
mod common;
mod degenerate;
mod errors;
mod parallel;
mod paths;
mod properties;
mod reference;
