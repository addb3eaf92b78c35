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
//!
//! ## From the chapter's listings to the code
//!
//! The Frontier Chaser runs tuned kernels; [`reference`](mod@reference) holds the chapter's
//! algorithms in plain code beside them, and a test ties each pair (the tests
//! live in `src/reference/*.rs`, under `tests`; run them with
//! `PROPTEST_RNG_SEED=24 cargo test -p ch24_explore --lib reference`).
//! Every pair agrees bit for bit; the one exception is named in its row.
//!
//! | the chapter's listing | reference | fast path | the test that ties them |
//! |---|---|---|---|
//! | `frontier.rs`: `detect_frontiers`, the marking pass | [`reference::frontier::frontier_cells`] | [`explore::frontier_mask`] | `frontier::tests::frontiers_of_random_grids_are_the_chapters` |
//! | `frontier.rs`: `detect_frontiers`, union-find into regions | [`reference::frontier::detect_frontiers`] | [`explore::detect_frontiers`] | `frontier::tests::frontiers_of_partly_scanned_worlds_are_the_chapters` |
//! | `frontier.rs` (continued): `NavField::new` | [`reference::nav_field::dijkstra`] | [`explore::NavField::new`] | `nav_field::tests::the_heap_and_the_bucket_queue_give_the_same_field` |
//! | `NavField::nearest_reachable` | [`reference::nav_field::NavField::nearest_reachable`], [`reference::nav_field::NavField::cheapest_reachable`] | [`explore::NavField::nearest_reachable`], [`explore::NavField::cheapest_reachable`] | `nav_field::tests::the_fields_of_partly_scanned_worlds_agree` |
//! | `NavField::path_to` | [`reference::nav_field::NavField::path_to`] | [`explore::NavField::path_to`] | the same two tests: both paths legal and summing to the same cost, bit for bit; the paths themselves may differ where several tie |
//! | `info_gain.rs`: `cell_mutual_information` | [`reference::info_gain::cell_mutual_information`] | [`explore::cell_mutual_information`] | `info_gain::tests::the_plain_mutual_information_is_the_fast_ones` |
//! | `info_gain.rs`: `InfoGainEstimator::expected_gain` | [`reference::info_gain::expected_gain`] | [`explore::InfoGainEstimator::expected_gain`] | `info_gain::tests::expected_gains_on_partly_scanned_worlds_are_the_chapters` |
//! | `integrateScan`, the inverse sensor model | [`reference::inverse_model::integrate_scan`] | [`explore::integrate_scan`] | `inverse_model::tests::scans_of_random_worlds_paint_the_chapters_log_odds` |
//! | `utility.rs`: `score_candidates` | [`reference::utility::score_candidates`], [`reference::utility::region_target`] | [`explore::score_candidates`], [`explore::region_target`] | `utility::tests::candidates_on_partly_scanned_worlds_are_the_chapters` |
//!
//! Each reference file also checks its pair on the chapter's apartment
//! mid-run (the utility explorer, seed 24, after 40 steps).

// The determinism harness, shared by the three widgets.
pub mod digest;
pub mod rng;

// The three widgets' engines (each module's own doc says what it holds).
pub mod detour;
pub mod dopt;
pub mod explore;

// Every widget's ranges and vocabularies; the figures beside the chapter's;
// the chapter's algorithms in plain code.
pub mod fidelity;
pub mod limits;
pub mod reference;
// The tables behind the widgets, as CSV.
pub mod table;
