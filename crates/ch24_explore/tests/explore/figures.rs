//! The figures the docs set beside the chapter's are the ones the core
//! computes: the Frontier Chaser's ablation table (seeds 1–10, w_C = 0.35),
//! stopping table (utility, seed 1) and w_C example; the Disambiguation
//! Detour's success rates, digests, alcove gain and flip noise, and exercise
//! 7's table (both layouts, entropy-greedy and POMCP); the
//! D-optimality scenario rows and loop-closure check. Each is checked as
//! docs/frontier-chaser.md, docs/disambiguation-detour.md and
//! docs/d-optimality.md round it, so a change that moves a figure fails here
//! until the document says so.

use ch24_explore::explore::Policy;
use ch24_explore::explore::StoppingCurve;
use ch24_explore::explore::World;
use ch24_explore::explore::{ablation, ablation_configured, AblationRow};
use ch24_explore::explore::{Config, Explorer};

mod common;
use common::{docs_row, DOCS};

fn row_cells(row: &AblationRow) -> Vec<String> {
    let median = row
        .median_distance_to_target_m
        .map_or("—".to_string(), |m| format!("{m:.1} m"));
    vec![
        format!("{}/{}", row.reached, row.runs),
        median,
        format!("{:.1} m", row.mean_total_distance_m),
        format!("{:.0} b", row.mean_final_entropy_bits),
        format!("{:.1} %", 100.0 * row.mean_cells_resolved),
        format!("{:.1}", row.mean_bits_per_metre),
    ]
}

#[test]
fn the_ablation_table_is_the_one_the_core_computes() {
    let table = ablation(&World::apartment(), 0.35, 10).unwrap();
    let header = "| policy | runs reaching 4000 of 4800 bits";
    for (row, label) in table
        .rows
        .iter()
        .zip(["lawnmower", "nearest frontier", "utility"])
    {
        assert_eq!(docs_row(label, header), row_cells(row), "{label}");
    }
    // Nearest frontier's stall, as the paragraph under the table counts it.
    let nearest = &table.rows[1];
    let stall = format!("({} of its {} steps)", nearest.stall_steps, nearest.steps);
    assert!(
        DOCS.replace('\n', " ").contains(&stall),
        "the docs should say: {stall}"
    );
}

#[test]
fn the_stopping_table_is_the_one_the_core_computes() {
    let curve = StoppingCurve::new(&World::apartment(), Policy::Utility, 1, 0.35).unwrap();
    let header = "| ε (b/m) | stops after";
    for eps in ["15", "6", "4", "2", "0.5"] {
        let s = curve.stop_at(eps.parse().unwrap()).unwrap();
        let want = vec![
            format!("{:.1} m", s.distance_m),
            format!("{:.1} %", 100.0 * s.share),
            format!("{:.1} m", s.remaining_m),
            format!("{:.1} %", 100.0 * s.remaining_share),
        ];
        assert_eq!(docs_row(&format!("{eps} |"), header), want, "ε = {eps}");
    }
    let full = format!(
        "the full run with the floor off drives\n{:.1} m, clears {:.0} bits",
        curve.total_distance_m, curve.full_cleared_bits
    );
    assert!(DOCS.contains(&full), "the docs should say: {full}");
}

#[test]
fn the_w_c_example_flips_where_the_docs_say() {
    // Seed 1, step 35: the runs at w_C = 0.9 and 1.0 are identical up to this
    // decision, which each scores over the same candidates and settles differently.
    let decision_at = |w_c: f64| {
        let config = Config::new(Policy::Utility).with_w_c(w_c);
        let mut e = Explorer::new(World::apartment(), config, 1).unwrap();
        // The widget shows the first decision before the first step; that
        // decision is the first step's, so the count is the native run's.
        e.decide();
        for _ in 0..35 {
            e.step();
        }
        assert_eq!(e.decisions(), 9);
        e.last_decision().unwrap().clone()
    };
    let (low, high) = (decision_at(0.9), decision_at(1.0));
    assert_eq!(low.target, Some([9, 30]));
    assert_eq!(high.target, Some([43, 9]));
    let by_target = |t: [usize; 2]| low.candidates.iter().find(|c| c.target == t).unwrap();
    let (far, cheap) = (by_target([9, 30]), by_target([43, 9]));
    let tie = (far.info_bits - cheap.info_bits) / (far.cost_m - cheap.cost_m);
    let text = format!(
        "the far frontier at (9, 30), {:.1} bits for {:.1} m, wins up to `w_C = 0.9`; the cheap one \
         at (43, 9), {:.1} bits for {:.1} m, from 1.0; they tie at {tie:.2}",
        far.info_bits, far.cost_m, cheap.info_bits, cheap.cost_m
    );
    assert!(
        DOCS.replace('\n', " ").contains(&text),
        "the docs should say: {text}"
    );
}

#[test]
fn the_detour_figures_are_the_ones_the_core_computes() {
    use ch24_explore::detour::{
        flip_noise, run_trials, start_candidates, DetourConfig, Policy, DEFAULT_BASE_SEED,
    };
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
    use ch24_explore::detour::{run_trials, DetourConfig, LayoutName, Policy, DEFAULT_BASE_SEED};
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

#[test]
fn the_d_optimality_figures_are_the_ones_the_core_computes() {
    use ch24_explore::dopt::{worked_example, Scenario, ScenarioConfig, CHAIN_SEED};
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
    let closure = worked_example(CHAIN_SEED).unwrap().loop_closure;
    let text = format!(
        "{:.2} / {:.2} (**+{:.3}** nats; determinant lemma {:.3})",
        closure.log_det_after, closure.d_opt_after, closure.increment, closure.closed_form
    );
    assert!(DOCS.contains(&text), "the docs should say: {text}");
}

#[test]
fn the_exercise_6_table_is_the_one_the_core_computes() {
    let header = "| policy, remedy | runs reaching 4000 of 4800 bits";
    for (d_min, split) in [(0.0, 0), (0.5, 0), (1.5, 0), (0.0, 12)] {
        let table = ablation_configured(&World::apartment(), &Policy::ALL, 10, |p| {
            let mut c = Config::new(p);
            c.d_min_m = d_min;
            c.split_cells = split;
            c
        })
        .unwrap();
        for row in &table.rows {
            let remedy = if split == 0 {
                format!("d_min {d_min} m")
            } else {
                format!("split over {split} cells")
            };
            let label = format!("{}, {remedy} |", row.policy.as_str());
            assert_eq!(docs_row(&label, header), row_cells(row), "{label}");
        }
    }
}
