//! Shared by the integration tests: the property tests' case counts, the
//! figure documents' tables as the figure tests read them, the golden files,
//! and the fidelity check. (Each widget's test binary uses part.)
#![allow(dead_code)]

use ch24_explore::fidelity::{figures_of, Figure, Groups, Model};
use proptest::strategy::Strategy;
use proptest::test_runner::{Config, FileFailurePersistence, TestCaseError, TestRunner};
use std::cell::RefCell;
use std::collections::BTreeMap;

/// `cases` cases unless `PROPTEST_CASES` says otherwise. The rest comes from
/// proptest's defaults, which read the environment: `PROPTEST_RNG_SEED`
/// fixes the draw (the test command sets it, so a commit passes or fails the
/// same way every time), and hunting raises `PROPTEST_CASES` (see
/// docs/testing.md).
///
/// Failures are kept beside the test's source file, in
/// `NAME.proptest-regressions` (proptest's default would look for a `main.rs`
/// above the file and find the widget's own, so every widget's `properties.rs`
/// would share `tests/proptest-regressions/properties.txt`).
pub fn cases(cases: u32) -> Config {
    let mut c = Config::default();
    if std::env::var_os("PROPTEST_CASES").is_none() {
        c.cases = cases;
    }
    c.failure_persistence = Some(Box::new(FileFailurePersistence::WithSource(
        "proptest-regressions",
    )));
    c
}

/// The documents that set our figures beside the chapter's, one after the
/// other, as the figure tests check them (the fidelity table is read by each
/// widget's `fidelity.rs` from docs/fidelity.md).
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

/// The `(name, digest)` entries of `tests/golden/{file}.txt` (the wasm build
/// checks the same files).
pub fn golden(file: &str) -> Vec<(String, String)> {
    let path = format!(
        "{}/../../tests/golden/{file}.txt",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let entries = ch24_explore::digest::parse_golden(&text);
    assert!(!entries.is_empty(), "no digests in {path}");
    entries
}

/// The value of `key` (written with its `=`) in a golden entry's name such as
/// `detour/policy=entropy_greedy/trials=200/noise=0.1`; `None` when absent.
pub fn maybe_field<'a>(name: &'a str, key: &str) -> Option<&'a str> {
    name.split('/').find_map(|part| part.strip_prefix(key))
}

/// [`maybe_field`] for a field the entry must have.
pub fn field<'a>(name: &'a str, key: &str) -> &'a str {
    maybe_field(name, key).unwrap_or_else(|| panic!("{name} has no {key}"))
}

/// No group of the fidelity table: switch on a widget's with `..NO_GROUPS`.
pub const NO_GROUPS: Groups = Groups {
    ablation: false,
    crossover: false,
    stopping: false,
    completeness: false,
    detour: false,
    d_opt: false,
};

/// The fidelity table's figures of `groups` as an exact regression test: the
/// runs are seeded, so every figure that holds must keep holding, the ones
/// that do not are exactly those `not_holding` names (each name must be a
/// figure), and `document` carries every row as the table prints it.
pub fn check_fidelity(groups: Groups, not_holding: &[&str], document: &str) -> Vec<Figure> {
    let figs = figures_of(&Model::default(), groups).unwrap();
    assert!(!figs.is_empty(), "no figures in {groups:?}");
    let mut wrong = Vec::new();
    for f in &figs {
        let listed = not_holding.contains(&f.figure.as_str());
        if f.holds == listed {
            wrong.push(format!(
                "{}: chapter {}, ours {}, band [{}, {}], holds {} but listed as {}",
                f.figure,
                f.chapter,
                f.ours,
                f.low,
                f.high,
                f.holds,
                if listed { "not holding" } else { "holding" }
            ));
        }
    }
    for name in not_holding {
        assert!(
            figs.iter().any(|f| f.figure == *name),
            "no figure named {name:?}"
        );
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
    for f in &figs {
        let row = f.markdown_row();
        assert!(
            document.contains(&row),
            "the document should have the row {row}"
        );
    }
    figs
}

/// Runs `test` on `cases` values drawn from `strategy` (drawn as [`cases`]
/// says) and fails with proptest's shrunk report if one fails. For the tests
/// that count, across their cases, which path each input took.
pub fn check<S: Strategy>(
    cases_: u32,
    strategy: S,
    test: impl Fn(S::Value) -> Result<(), TestCaseError>,
) {
    let mut config = cases(cases_);
    config.failure_persistence = None;
    if let Err(e) = TestRunner::new(config).run(&strategy, test) {
        panic!("{e}");
    }
}

/// How many inputs of each kind were accepted and how many refused.
#[derive(Default)]
pub struct Tally(RefCell<BTreeMap<&'static str, [usize; 2]>>);

impl Tally {
    /// Counts one input of `kind`, accepted or not, and passes `accepted` on.
    pub fn count(&self, kind: &'static str, accepted: bool) -> bool {
        self.0.borrow_mut().entry(kind).or_default()[usize::from(!accepted)] += 1;
        accepted
    }

    /// `[accepted, refused]` for `kind`.
    pub fn of(&self, kind: &str) -> [usize; 2] {
        self.0.borrow().get(kind).copied().unwrap_or_default()
    }

    /// Asserts that more than `share` of the `kind` inputs were accepted.
    pub fn assert_mostly_accepted(&self, kind: &str, share: f64) {
        let [ok, refused] = self.of(kind);
        assert!(
            ok as f64 > share * (ok + refused) as f64,
            "{kind}: {ok} accepted, {refused} refused"
        );
    }

    /// Asserts that every `kind` input was refused (and that there were some).
    pub fn assert_all_refused(&self, kind: &str) {
        let [ok, refused] = self.of(kind);
        assert!(
            ok == 0 && refused > 0,
            "{kind}: {ok} accepted, {refused} refused"
        );
    }

    /// Counts a `kind` input that must be refused: its error, or a failed case
    /// naming `input` when it was accepted.
    pub fn refused<T, E>(
        &self,
        kind: &'static str,
        result: Result<T, E>,
        input: &dyn std::fmt::Debug,
    ) -> Result<E, TestCaseError> {
        self.count(kind, result.is_ok());
        result
            .err()
            .ok_or_else(|| TestCaseError::fail(format!("{kind}: accepted {input:?}")))
    }

    /// Prints the counts and asserts both paths: more than 99 % of the valid
    /// inputs accepted, and every input of every mutation kind refused.
    pub fn assert_paths(&self, mutations: &[&str]) {
        println!("{}", self.report());
        self.assert_mostly_accepted("valid", 0.99);
        for kind in mutations {
            self.assert_all_refused(kind);
        }
    }

    /// One line per kind: accepted and refused, and the refused share.
    pub fn report(&self) -> String {
        self.0
            .borrow()
            .iter()
            .map(|(kind, [ok, refused])| {
                let share = 100.0 * *refused as f64 / (ok + refused) as f64;
                format!("{kind}: {ok} accepted, {refused} refused ({share:.0} % refused)\n")
            })
            .collect()
    }
}
