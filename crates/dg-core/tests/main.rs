//! Integration tests of dg-core: every operator against closed forms, invariance, identities.

mod support;

mod closed_forms;
mod degenerate;
mod identities;
mod invariance;
mod polynomial;
mod quadric;
