//! The Frontier Chaser's figures docs/frontier-chaser.md sets beside the
//! chapter's are the ones the core computes: the ablation table (seeds 1–10,
//! w_C = 0.35), the stopping table (utility, seed 1), the w_C example and
//! exercise 6's table. Each is checked as the document rounds it, so a change
//! that moves a figure fails here until the document says so.

use ch24_explore::explore::Policy;
use ch24_explore::explore::StoppingCurve;
use ch24_explore::explore::World;
use ch24_explore::explore::{ablation, ablation_configured, AblationRow};
use ch24_explore::explore::{Config, Explorer};

use crate::common::{docs_row, DOCS};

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

#[test]
fn the_narrow_and_short_sensor_sentences_are_the_core_s() {
    use ch24_explore::explore::Robustness;
    let docs = DOCS.replace("\n  ", " ");
    let row = |r: Robustness, p: Policy| {
        let t = ch24_explore::explore::ablation_under(&r, &[p], 0.35, 10).unwrap();
        t.rows[0].clone()
    };
    let chapter = Robustness::default();
    let narrow = Robustness {
        fov_deg: 90.0,
        ..chapter
    };
    let short = Robustness {
        range_m: 2.0,
        ..chapter
    };
    let median = |r: &AblationRow| format!("{:.1} m", r.median_distance_to_target_m.unwrap());
    let (u90, u240) = (row(narrow, Policy::Utility), row(chapter, Policy::Utility));
    let sentence = format!(
        "reaches 4000 bits in {} of {} runs, but after a median {} instead of {}",
        u90.reached,
        u90.runs,
        median(&u90),
        median(&u240)
    );
    assert!(docs.contains(&sentence), "the docs should say: {sentence}");
    let lawn = row(narrow, Policy::Lawnmower);
    assert!(docs.contains(&format!(
        "for the chapter's sensor, in {} of 10",
        lawn.reached
    )));
    let (u2, lawn2) = (row(short, Policy::Utility), row(short, Policy::Lawnmower));
    let short_words = format!(
        "utility after {}, the lawnmower in {} of 10 again",
        median(&u2),
        lawn2.reached
    );
    assert!(
        docs.contains(&short_words),
        "the docs should say: {short_words}"
    );
}
