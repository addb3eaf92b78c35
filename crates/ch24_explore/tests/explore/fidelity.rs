//! The fidelity table's Frontier Chaser rows (`examples/fidelity.rs`) as an
//! exact regression test: the runs are seeded, so every figure that holds must
//! keep holding, and the figures that do not hold are named here, each with
//! the reason in one sentence. A change that makes one of them hold fails too,
//! until it is taken off the list.

use crate::common::check_fidelity;
use ch24_explore::explore::Config;
use ch24_explore::explore::Policy;
use ch24_explore::fidelity::{Groups, Model, W_C};

/// The Frontier Chaser's groups of the table.
const EXPLORE: Groups = Groups {
    detour: false,
    d_opt: false,
    ..Groups::ALL
};

/// The figures our model does not reproduce, and why.
const NOT_HOLDING: [(&str, &str); 18] = [
    (
        "lawnmower: median distance to 4000 b (m)",
        "the inverse model needs two passes to call a cell free, and a blind sweep pays for that on every lane",
    ),
    (
        "lawnmower: final H(m) (b)",
        "the sweep's lanes resolve more of the apartment than the chapter's lawnmower ends with",
    ),
    (
        "lawnmower: cells resolved (%)",
        "the sweep leaves the rooms' far corners just outside its 4.5 m range",
    ),
    (
        "nearest: median distance to 4000 b (m)",
        "the nearest-frontier runs that reach 4000 bits do so early, before they stall",
    ),
    (
        "nearest: total distance (m)",
        "nearest-frontier stalls sooner: within four cells of a frontier it rescans in place",
    ),
    (
        "nearest: bits per metre",
        "short stalled runs divide their bits by few metres",
    ),
    (
        "utility: median distance to 4000 b (m)",
        "twelve modelled beams give a candidate about 8 bits, so utility drives further per decision than the chapter's",
    ),
    (
        "utility: final H(m) (b)",
        "the gain-per-cost floor of 0.5 b/m lets utility keep clearing the apartment longer",
    ),
    (
        "utility: cells resolved (%)",
        "utility runs on to the floor and resolves more than the chapter's",
    ),
    (
        "utility: bits per metre",
        "utility's long tail at a low floor lowers its mean bits per metre",
    ),
    (
        "utility's median to 4000 b below the lawnmower's (%)",
        "the lawnmower's median is too long (see its row), so the ratio is too large",
    ),
    (
        "share of cheapest choices at w_C = 1.1 (%)",
        "the planner's gains differ by more than w_C = 1.1 prices the metres between candidates",
    ),
    (
        "ε = 15: stops after (m)",
        "twelve modelled beams keep every I/C below 15 b/m, so ε = 15 stops at the first decision",
    ),
    (
        "ε = 15: holds (%)",
        "the same: it stops at the first decision, holding the first scan's bits",
    ),
    (
        "ε = 4: stops after (m)",
        "our I/C is about a third of the chapter's, so ε = 4 bites where the chapter's ε = 15 does",
    ),
    (
        "ε = 4: holds (%)",
        "the same early stop holds about half of the bits",
    ),
    (
        "ε = 4: the rest of the run (m)",
        "the same early stop leaves most of the run after it",
    ),
    (
        "ε = 4: the rest buys (%)",
        "the same early stop leaves about half of the bits to the rest",
    ),
];

/// The completion claim, whose reason does not fit the table's shape: with the
/// doorways closed, the target rule still finds a reachable cell four cells back
/// from each one, worth a fraction of a bit per metre, so the run ends on the
/// gain-rate floor (ε = 0.5 b/m) at the coverage the chapter gives, not for lack
/// of frontiers.
const ALSO_NOT_HOLDING: [&str; 1] = ["doorways closed by inflation: the run reports completion"];

#[test]
fn the_fidelity_runs_are_the_widgets_runs() {
    let model = Model::default();
    for policy in Policy::ALL {
        for w_c in [0.0, W_C, 1.1] {
            assert_eq!(model.config(policy, w_c), Config::new(policy).with_w_c(w_c));
        }
    }
}

#[test]
fn every_figure_that_holds_keeps_holding_and_the_others_are_named() {
    let not_holding: Vec<&str> = NOT_HOLDING
        .iter()
        .map(|(name, _)| *name)
        .chain(ALSO_NOT_HOLDING)
        .collect();
    // docs/fidelity.md's table is this one.
    let figs = check_fidelity(
        EXPLORE,
        &not_holding,
        include_str!("../../../../docs/fidelity.md"),
    );
    let sentences: Vec<&str> = figs
        .iter()
        .filter(|f| f.sentence)
        .map(|f| f.figure.as_str())
        .collect();
    assert_eq!(
        sentences, SENTENCES,
        "the rows the calibration weighs first"
    );
}

/// The rows that are sentences of the chapter (a count it says in words, an
/// order, a claim, the stopping curve's sentence): the calibration weighs
/// them first.
const SENTENCES: [&str; 16] = [
    "lawnmower: runs reaching 4000 b",
    "nearest: runs reaching 4000 b",
    "utility: runs reaching 4000 b",
    "utility's median to 4000 b below the lawnmower's (%)",
    "bits per metre: nearest > utility > lawnmower",
    "utility ends with the lowest final H(m)",
    "most of nearest's failing runs end with frontiers on the map",
    "w_C at which the share crosses 1/2",
    "ε = 15: stops after (m)",
    "ε = 15: holds (%)",
    "ε = 4: stops after (m)",
    "ε = 4: holds (%)",
    "ε = 4: the rest of the run (m)",
    "ε = 4: the rest buys (%)",
    "doorways closed by inflation: completion reported at (% of cells)",
    "doorways closed by inflation: the run reports completion",
];
