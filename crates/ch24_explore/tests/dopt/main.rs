//! The D-optimality widget's integration tests, one module per kind of check.

#[path = "../common/mod.rs"]
mod common;

/// g2o files and graphs that are refused, and how.
mod bad_input;
/// The chapter's worked numbers and the scenario's phenomenon.
mod claims;
/// The fidelity table's D-optimality rows.
mod fidelity;
/// docs/d-optimality.md's scenario rows and loop-closure check.
mod figures;
/// Structured fuzzing of the entry points that take user input.
mod fuzz;
/// The golden digests of the scenario's branches.
mod golden;
/// Property tests on random pose graphs.
mod properties;
