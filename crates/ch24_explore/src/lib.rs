//! # Chapter 24 — Exploration and Active SLAM
//!
//! The computational core behind the chapter's three widgets: one folder per widget
//! (`explore`, `detour`, `dopt`), one file per concept of the chapter, named for it. The crate is plain Rust: it knows nothing
//! of the browser, and the same code compiled to wasm32 produces the same bits.
//!
//! Determinism rules that every module follows:
//! * transcendental math goes through [`libm`] (std's rounds differently per target);
//!   square roots, `floor` and `round` are std's, exact on every target (IEEE 754
//!   rounds a square root correctly; the others are exact), and a square root or
//!   `floor` is one wasm instruction where `libm`'s are software;
//! * randomness comes from [`rng::SeededRng`], a ChaCha stream from a `u64` seed;
//! * nalgebra is built without `matrixmultiply` and with `libm-force`;
//! * no hash-map iteration order reaches a result;
//! * every seeded run folds its state into a [`digest::Digest`].

// The determinism harness, shared by the three widgets.
pub mod digest;
pub mod rng;

/// Frontier Chaser (with its ablation table and stopping curve): mapping an unknown apartment.
pub mod explore;

/// Disambiguation Detour: active Markov localization in a symmetric corridor.
pub mod detour;

/// D-optimality: the pose graph's information matrix as a decision variable.
pub mod dopt;

/// Every widget's ranges, defaults and vocabularies, from the constants the checks use.
pub mod limits;

/// Fidelity: the run-dependent figures beside the chapter's.
pub mod fidelity;
