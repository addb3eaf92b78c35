//! The D-optimality figures docs/d-optimality.md sets beside the chapter's
//! are the ones the core computes: the scenario's rows and the loop-closure
//! check, each as the document rounds it, so a change that moves a figure
//! fails here until the document says so.

use crate::common::{docs_row, DOCS};
use ch24_explore::dopt::{worked_example, Scenario, ScenarioConfig, CHAIN_SEED};

#[test]
fn the_d_optimality_figures_are_the_ones_the_core_computes() {
    let s = Scenario::run(&ScenarioConfig::default()).unwrap();
    for (branch, after) in [
        (&s.push_on, "| push on |"),
        (&s.close_loop, "| close the loop |"),
    ] {
        let b = branch.summary();
        let want = [
            format!("+{:.2}", b.delta_log_det),
            format!("{:.2} → {:.2}", b.d_opt_before, b.d_opt_after),
            format!("{:.2} → {:.2} m", b.error_before_m, b.error_after_m),
        ];
        assert_eq!(docs_row("| ours", after)[1..], want, "{after}");
    }
    let at_decision = format!("(the odometry-only graph, {:.2} m;", s.error_m);
    assert!(
        DOCS.contains(&at_decision),
        "the docs should say: {at_decision}"
    );
    let closure = worked_example(CHAIN_SEED).unwrap().loop_closure;
    let text = format!(
        "{:.2} / {:.2} (**+{:.3}** nats; determinant lemma {:.3})",
        closure.log_det_after, closure.d_opt_after, closure.increment, closure.closed_form
    );
    assert!(DOCS.contains(&text), "the docs should say: {text}");
}
