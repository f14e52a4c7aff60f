//! Criterion benches of the vertex fit.
fn main() {}
