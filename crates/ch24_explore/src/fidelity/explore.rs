//! The Frontier Chaser's figures: the ablation table, the w_C crossover, the
//! stopping curve and the completeness caveat.

use super::*;
use crate::explore::{
    aggregate, AblationRow, AblationRun, Explorer, Policy, StopReason, StoppingCurve,
};

/// A run of the ablation, and whether frontiers were left on the map.
struct Run {
    run: AblationRun,
    frontiers_left: bool,
}

fn run(model: &Model, policy: Policy, seed: u64, w_c: f64) -> Result<Run, String> {
    let mut e = Explorer::new(model.world.clone(), model.config(policy, w_c), seed)?;
    let summary = e.run_to_end();
    Ok(Run {
        run: AblationRun::of(&e, summary),
        frontiers_left: !e.current_frontiers().is_empty(),
    })
}

/// Share of the utility policy's decisions (with more than one candidate)
/// whose choice is the least-cost candidate, over `seeds`.
pub fn cheapest_share(
    model: &Model,
    w_c: f64,
    seeds: std::ops::RangeInclusive<u64>,
) -> Result<f64, String> {
    let (mut agree, mut total) = (0usize, 0usize);
    for seed in seeds {
        let mut e = Explorer::new(
            model.world.clone(),
            model.config(Policy::Utility, w_c),
            seed,
        )?;
        let mut seen = 0;
        while e.step() {
            if e.decisions() == seen {
                continue;
            }
            seen = e.decisions();
            let Some(d) = e.last_decision() else { continue };
            if d.candidates.len() < 2 || d.chosen.is_none() {
                continue;
            }
            total += 1;
            let cheapest = d
                .candidates
                .iter()
                .min_by(|a, b| a.cost_m.total_cmp(&b.cost_m))
                .expect("two candidates or more");
            if cheapest.target == d.candidates[0].target {
                agree += 1;
            }
        }
    }
    Ok(agree as f64 / total.max(1) as f64)
}

/// The first `w_C` of the grid `0, step, 2·step, …, 2` at which the share of
/// cheapest choices reaches ½ (`None`: not below 2).
pub fn crossover(
    model: &Model,
    seeds: std::ops::RangeInclusive<u64>,
    step: f64,
) -> Result<Option<f64>, String> {
    let n = f64::round(2.0 / step) as usize;
    for k in 0..=n {
        let w_c = k as f64 * step;
        if cheapest_share(model, w_c, seeds.clone())? >= 0.5 {
            return Ok(Some(w_c));
        }
    }
    Ok(None)
}

/// The chapter's ablation table, seeds 1–10 at w_C = 0.35:
/// (runs reaching 4000 b, median distance to 4000 b, total distance, final
/// H(m), cells resolved %, bits per metre).
const CHAPTER_TABLE: [(Policy, [f64; 6]); 3] = [
    (Policy::Lawnmower, [10.0, 46.0, 92.6, 586.0, 96.0, 45.5]),
    (Policy::Nearest, [2.0, 75.2, 42.5, 1722.0, 72.7, 83.2]),
    (Policy::Utility, [9.0, 33.6, 71.3, 370.0, 94.9, 76.8]),
];

/// Tolerances per policy: (runs ±, median ×, total ×, H ×, cells ± points, b/m ×).
const TOLERANCES: [[f64; 6]; 3] = [
    [0.0, 0.10, 0.10, 0.20, 2.0, 0.10],
    [1.0, 0.20, 0.15, 0.15, 5.0, 0.15],
    [1.0, 0.10, 0.10, 0.20, 2.0, 0.10],
];

pub(super) fn ablation_figures(model: &Model, f: &mut Vec<Figure>) -> Result<(), String> {
    let mut rows: Vec<AblationRow> = Vec::new();
    let mut nearest_failures = (0usize, 0usize);
    for (i, (policy, chapter)) in CHAPTER_TABLE.iter().enumerate() {
        let mut runs = Vec::new();
        for seed in model.seeds.clone() {
            let r = run(model, *policy, seed, W_C)?;
            if *policy == Policy::Nearest && !r.run.summary.reached_target {
                nearest_failures.0 += 1;
                nearest_failures.1 += usize::from(r.frontiers_left);
            }
            runs.push(r.run);
        }
        let row = aggregate(*policy, &runs);
        let t = TOLERANCES[i];
        let p = policy.as_str();
        // Out of ten, as the chapter counts them, whatever the number of seeds.
        let per_ten = 10.0 * row.reached as f64 / runs.len().max(1) as f64;
        f.push(
            Figure::abs(
                format!("{p}: runs reaching 4000 b"),
                chapter[0],
                per_ten,
                t[0],
            )
            .sentence(),
        );
        f.push(Figure::rel(
            format!("{p}: median distance to 4000 b (m)"),
            chapter[1],
            row.median_distance_to_target_m.unwrap_or(f64::NAN),
            t[1],
        ));
        f.push(Figure::rel(
            format!("{p}: total distance (m)"),
            chapter[2],
            row.mean_total_distance_m,
            t[2],
        ));
        f.push(Figure::rel(
            format!("{p}: final H(m) (b)"),
            chapter[3],
            row.mean_final_entropy_bits,
            t[3],
        ));
        f.push(Figure::abs(
            format!("{p}: cells resolved (%)"),
            chapter[4],
            100.0 * row.mean_cells_resolved,
            t[4],
        ));
        f.push(Figure::rel(
            format!("{p}: bits per metre"),
            chapter[5],
            row.mean_bits_per_metre,
            t[5],
        ));
        rows.push(row);
    }
    let (lawn, near, util) = (&rows[0], &rows[1], &rows[2]);
    let less = match (
        lawn.median_distance_to_target_m,
        util.median_distance_to_target_m,
    ) {
        (Some(l), Some(u)) if l > 0.0 => 100.0 * (1.0 - u / l),
        _ => f64::NAN,
    };
    f.push(
        Figure::new(
            "utility's median to 4000 b below the lawnmower's (%)",
            27.0,
            less,
            22.0,
            32.0,
        )
        .sentence(),
    );
    f.push(Figure::claim(
        "bits per metre: nearest > utility > lawnmower",
        near.mean_bits_per_metre > util.mean_bits_per_metre
            && util.mean_bits_per_metre > lawn.mean_bits_per_metre,
    ));
    f.push(Figure::claim(
        "utility ends with the lowest final H(m)",
        util.mean_final_entropy_bits < lawn.mean_final_entropy_bits
            && util.mean_final_entropy_bits < near.mean_final_entropy_bits,
    ));
    f.push(Figure::claim(
        "most of nearest's failing runs end with frontiers on the map",
        2 * nearest_failures.1 > nearest_failures.0,
    ));
    Ok(())
}

pub(super) fn crossover_figures(model: &Model, f: &mut Vec<Figure>) -> Result<(), String> {
    let low = cheapest_share(model, 0.7, model.seeds.clone())?;
    let high = cheapest_share(model, 1.1, model.seeds.clone())?;
    f.push(Figure::new(
        "share of cheapest choices at w_C = 0.7 (%)",
        50.0,
        100.0 * low,
        0.0,
        50.0,
    ));
    f.push(Figure::new(
        "share of cheapest choices at w_C = 1.1 (%)",
        75.0,
        100.0 * high,
        75.0,
        100.0,
    ));
    let w = crossover(model, model.seeds.clone(), CROSSOVER_STEP)?;
    f.push(
        Figure::new(
            "w_C at which the share crosses 1/2",
            0.9,
            w.unwrap_or(f64::INFINITY),
            CROSSOVER_BAND.0,
            CROSSOVER_BAND.1,
        )
        .sentence(),
    );
    Ok(())
}

pub(super) fn stopping_figures(model: &Model, f: &mut Vec<Figure>) -> Result<(), String> {
    let config = model.config(Policy::Utility, W_C).with_epsilon(0.0);
    let curve = StoppingCurve::from_config(&model.world, config, STOPPING_SEED)?;
    let (at15, at4) = (curve.stop_at(15.0)?, curve.stop_at(4.0)?);
    let rest = at4.remaining_m;
    // (figure, chapter, ours, low, high); "57 m ± 15 %" for the rest of the run.
    let rows = [
        ("ε = 15: stops after (m)", 15.0, at15.distance_m, 12.0, 18.0),
        ("ε = 15: holds (%)", 50.0, 100.0 * at15.share, 40.0, 60.0),
        ("ε = 4: stops after (m)", 42.0, at4.distance_m, 36.0, 48.0),
        ("ε = 4: holds (%)", 93.0, 100.0 * at4.share, 90.0, 96.0),
        (
            "ε = 4: the rest of the run (m)",
            57.0,
            rest,
            57.0 * 0.85,
            57.0 * 1.15,
        ),
        (
            "ε = 4: the rest buys (%)",
            7.0,
            100.0 * at4.remaining_share,
            4.0,
            10.0,
        ),
    ];
    f.extend(rows.map(|(n, c, o, l, h)| Figure::new(n, c, o, l, h).sentence()));
    Ok(())
}

/// Inflation that just closes a doorway: half its width, rounded up.
fn closing_inflation() -> usize {
    DOORWAY_CELLS.div_ceil(2)
}

pub(super) fn completeness_figures(model: &Model, f: &mut Vec<Figure>) -> Result<(), String> {
    let mut config = model.config(Policy::Utility, W_C);
    config.inflation = closing_inflation();
    let mut e = Explorer::new(model.world.clone(), config, STOPPING_SEED)?;
    let s = e.run_to_end();
    f.push(
        Figure::new(
            "doorways closed by inflation: completion reported at (% of cells)",
            60.0,
            100.0 * s.cells_resolved,
            50.0,
            70.0,
        )
        .sentence(),
    );
    f.push(Figure::claim(
        "doorways closed by inflation: the run reports completion",
        s.stop_reason == StopReason::NoFrontiers,
    ));
    Ok(())
}
