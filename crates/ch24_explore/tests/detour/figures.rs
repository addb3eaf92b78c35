//! The Disambiguation Detour's figures docs/disambiguation-detour.md sets
//! beside the chapter's are the ones the core computes: the success rates and
//! digests, the alcove gain and flip noise, and exercise 7's table (both
//! layouts, entropy-greedy and POMCP). Each is checked as the document rounds
//! it, so a change that moves a figure fails here until the document says so.

use crate::common::{docs_row, DOCS};
use ch24_explore::detour::{flip_noise, run_trials, start_candidates};
use ch24_explore::detour::{DetourConfig, LayoutName, Policy, DEFAULT_BASE_SEED};

#[test]
fn the_detour_figures_are_the_ones_the_core_computes() {
    let config = DetourConfig::with_noise(0.1);
    for (policy, label) in [
        (Policy::EntropyGreedy, "entropy-greedy"),
        (Policy::GoalGreedy, "goal-greedy"),
    ] {
        let s = run_trials(&config, 200, policy, DEFAULT_BASE_SEED).unwrap();
        let want = vec![
            format!("{:.1} %", 100.0 * s.success_rate),
            format!("`{}`", s.digest),
        ];
        assert_eq!(
            docs_row(label, "| policy | success | digest |"),
            want,
            "{label}"
        );
    }
    let alcove = start_candidates(&config)
        .unwrap()
        .into_iter()
        .find(|c| c.name == "alcove_detour")
        .unwrap();
    let flip = flip_noise(&config).unwrap().unwrap();
    let text = format!(
        "The alcove detour is worth {:.3} bits at the start; above noise ≈ {flip:.4}",
        alcove.info_bits
    );
    assert!(DOCS.contains(&text), "the docs should say: {text}");
}

#[test]
fn the_exercise_7_table_is_the_one_the_core_computes() {
    let header = "| layout | policy | success | decisions per trial | digest |";
    for (layout, layout_label) in [
        (LayoutName::Chapter, "chapter"),
        (LayoutName::TwoAway, "two-away"),
    ] {
        for (policy, label) in [
            (Policy::EntropyGreedy, "entropy-greedy"),
            (Policy::Pomcp, "POMCP"),
        ] {
            let config = DetourConfig::with_layout(layout, 0.1);
            let s = run_trials(&config, 50, policy, DEFAULT_BASE_SEED).unwrap();
            let want = [
                label.to_string(),
                format!("{:.1} %", 100.0 * s.success_rate),
                format!("{:.2}", s.mean_steps),
                format!("`{}`", s.digest),
            ];
            // The last cell, milliseconds, is this machine's and not checked.
            let row = format!("{layout_label} | {label} |");
            assert_eq!(docs_row(&row, header)[..4], want[..], "{row}");
        }
    }
}
