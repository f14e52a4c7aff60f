//! Integration tests of mesh-blend (one binary; modules by topic).

mod support;

mod api;
mod continuity;
mod flat;
mod invariance;
mod sampling;
mod sparse;
mod sphere;
mod torus;
