//! # Chapter 24 — Exploration and Active SLAM
//!
//! The computational core behind the chapter's three widgets. Every module is one
//! concept of the chapter, named for it. The crate is plain Rust: it knows nothing
//! of the browser, and the same code compiled to wasm32 produces the same bits.
//!
//! Determinism rules that every module follows:
//! * transcendental math goes through [`libm`] (std's rounds differently per target);
//! * randomness comes from [`rng::SeededRng`], a ChaCha stream from a `u64` seed;
//! * nalgebra is built without `matrixmultiply` and with `libm-force`;
//! * no hash-map iteration order reaches a result;
//! * every seeded run folds its state into a [`digest::Digest`].

// The determinism harness.
pub mod digest;
pub mod rng;

// Frontier Chaser: mapping an unknown apartment.
pub mod ablation;
pub mod explorer;
pub mod frontier;
pub mod grid;
pub mod info_gain;
pub mod nav_field;
pub mod policy;
pub mod sensor;
pub mod stopping;
pub mod utility;
pub mod world;

// Disambiguation Detour: active Markov localization.
pub mod active_localization;
pub mod belief;
pub mod corridor;

// D-optimality: the pose graph's information matrix as a decision variable.
pub mod active_slam;
pub mod g2o;
pub mod graph_optimizer;
pub mod optimality;
pub mod pose_graph;
pub mod se2;

// Fidelity: the run-dependent figures beside the chapter's.
pub mod fidelity;
