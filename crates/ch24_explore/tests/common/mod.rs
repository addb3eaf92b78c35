//! Shared by the property tests.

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
