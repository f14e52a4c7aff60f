//! Cross-crate tests of the whole pipeline: mesh → geodesics → fit → blend → operators.

mod distance_field;
mod file_round_trip;
mod lazy_fit;
mod reconstruction;
mod surface;
mod surface_repair;
