//! The Disambiguation Detour's integration tests, one module per kind of check.

#[path = "../common/mod.rs"]
mod common;

/// The chapter's sentences about the corridor, the detour and the flip noise.
mod claims;
/// The fidelity table's detour rows.
mod fidelity;
/// docs/disambiguation-detour.md's success rates, digests and exercise 7's table.
mod figures;
/// Structured fuzzing of the corridor and the settings.
mod fuzz;
/// The golden digests of the seeded trial batches.
mod golden;
/// What the lookahead (POMCP) adds over depth one.
mod lookahead_claims;
/// Property tests on the belief and its information.
mod properties;
