//! The Frontier Chaser's integration tests, one module per kind of check.

#[path = "../common/mod.rs"]
mod common;

/// Drift, the pose graph under the map and the graph term `w_G·Δ`.
mod active_slam;
/// Floorplans, PGM maps and settings that are refused, and how.
mod bad_input;
/// The chapter's sentences about the ablation, as they hold on our apartment.
mod claims;
/// How completeness fails on a real robot, and the remedies.
mod failure_modes;
/// The fidelity table's Frontier Chaser rows.
mod fidelity;
/// docs/frontier-chaser.md's tables, as the core computes them.
mod figures;
/// Structured fuzzing of floorplans, PGM maps and settings.
mod fuzz;
/// The golden digests of the seeded runs.
mod golden;
/// The information of a scan at its edges, and its estimator's memo.
mod info_gain;
/// Property tests on random floorplans.
mod properties;
/// The sparkline's recent rate, and the native series the wasm build checks.
mod sparkline;
