//! Integration tests of mesh-fit (one binary).
