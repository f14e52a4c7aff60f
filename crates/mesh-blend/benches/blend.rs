//! Criterion benchmarks of mesh-blend (placeholder until the benches land).
fn main() {}
