//! Shared by the integration tests: the property tests' case counts, and the
//! README's tables as the figure tests read them. (Each test crate uses part.)
#![allow(dead_code)]

use proptest::test_runner::Config;

/// `cases` cases unless `PROPTEST_CASES` says otherwise. The rest comes from
/// proptest's defaults, which read the environment: `PROPTEST_RNG_SEED`
/// fixes the draw (the test command sets it, so a commit passes or fails the
/// same way every time), and hunting raises `PROPTEST_CASES` (see the README).
pub fn cases(cases: u32) -> Config {
    let mut c = Config::default();
    if std::env::var_os("PROPTEST_CASES").is_none() {
        c.cases = cases;
    }
    c
}

/// The README, as the figure tests check it.
pub const README: &str = include_str!("../../../../README.md");

/// The cells of the first table row that starts with `| label` after the
/// text `after`, the label's cell left out, each cut at its first " (" (where
/// the README puts a figure's gloss).
pub fn readme_row(label: &str, after: &str) -> Vec<String> {
    let start = README
        .find(after)
        .unwrap_or_else(|| panic!("README has no {after:?}"));
    let line = README[start..]
        .lines()
        .find(|l| l.starts_with(&format!("| {label}")))
        .unwrap_or_else(|| panic!("README has no row {label:?} after {after:?}"));
    line.trim_matches('|')
        .split('|')
        .skip(1)
        .map(|cell| cell.split(" (").next().unwrap().trim().to_string())
        .collect()
}
