//! End-to-end tests of the `dg` binary.
