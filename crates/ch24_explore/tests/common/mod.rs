//! Shared by the integration tests: the property tests' case counts, and the
//! figure documents' tables as the figure tests read them. (Each test crate
//! uses part.)
#![allow(dead_code)]

use proptest::test_runner::Config;

/// `cases` cases unless `PROPTEST_CASES` says otherwise. The rest comes from
/// proptest's defaults, which read the environment: `PROPTEST_RNG_SEED`
/// fixes the draw (the test command sets it, so a commit passes or fails the
/// same way every time), and hunting raises `PROPTEST_CASES` (see
/// docs/testing.md).
pub fn cases(cases: u32) -> Config {
    let mut c = Config::default();
    if std::env::var_os("PROPTEST_CASES").is_none() {
        c.cases = cases;
    }
    c
}

/// The documents that set our figures beside the chapter's, one after the
/// other, as the figure tests check them (the fidelity table is read by
/// `tests/fidelity.rs` from docs/fidelity.md).
pub const DOCS: &str = concat!(
    include_str!("../../../../docs/frontier-chaser.md"),
    include_str!("../../../../docs/disambiguation-detour.md"),
    include_str!("../../../../docs/d-optimality.md"),
);

/// The cells of the first table row that starts with `| label` after the
/// text `after`, the label's cell left out, each cut at its first " (" (where
/// the documents put a figure's gloss).
pub fn docs_row(label: &str, after: &str) -> Vec<String> {
    let start = DOCS
        .find(after)
        .unwrap_or_else(|| panic!("the docs have no {after:?}"));
    let line = DOCS[start..]
        .lines()
        .find(|l| l.starts_with(&format!("| {label}")))
        .unwrap_or_else(|| panic!("the docs have no row {label:?} after {after:?}"));
    line.trim_matches('|')
        .split('|')
        .skip(1)
        .map(|cell| cell.split(" (").next().unwrap().trim().to_string())
        .collect()
}
