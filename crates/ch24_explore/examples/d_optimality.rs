//! The D-optimality figures: the chain table, the loop-closure check and the
//! push-on / close-the-loop scenario.
//!
//! ```text
//! cargo run --release -p ch24_explore --example d_optimality            # tables
//! cargo run --release -p ch24_explore --example d_optimality -- --json  # one JSON object
//! cargo run --release -p ch24_explore --example d_optimality -- --csv    # the widget's saved rows (--rows-json: as JSON)
//! cargo run --release -p ch24_explore --example d_optimality -- --g2o FILE --json
//! cargo run --release -p ch24_explore --example d_optimality -- --golden > tests/golden/dopt.txt
//! cargo run --release -p ch24_explore --example d_optimality -- --manhattan 3500 5453 > m3500.g2o
//! ```

use std::process::ExitCode;

use ch24_explore::dopt::{criteria, scenario_csv};
use ch24_explore::dopt::{manhattan_world, read_g2o, write_g2o};
use ch24_explore::dopt::{
    worked_example, BranchKind, Scenario, ScenarioConfig, WorkedExample, CHAIN_SEED,
};
use serde_json::json;

/// Seeds in the golden file.
const GOLDEN_SEEDS: [u64; 3] = [1, 24, 2026];

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let json = args.iter().any(|a| a == "--json");
    let result = if args.iter().any(|a| a == "--golden") {
        golden()
    } else if args.iter().any(|a| a == "--csv" || a == "--rows-json") {
        scenario_rows(args.iter().any(|a| a == "--csv"))
    } else if let Some(i) = args.iter().position(|a| a == "--manhattan") {
        manhattan(args.get(i + 1), args.get(i + 2))
    } else if let Some(i) = args.iter().position(|a| a == "--g2o") {
        match args.get(i + 1) {
            Some(path) => g2o_file(path, json),
            None => Err("--g2o needs a file name".to_string()),
        }
    } else {
        chapter(json)
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("d_optimality: {e}");
            ExitCode::FAILURE
        }
    }
}

/// The decision and both branches, a row each, as `<d-optimality>` saves them.
fn scenario_rows(csv: bool) -> Result<(), String> {
    let scenario = Scenario::run(&ScenarioConfig::default()).map_err(|e| e.to_string())?;
    let rows = scenario.rows();
    if csv {
        print!("{}", scenario_csv(&rows));
    } else {
        println!(
            "{}",
            serde_json::to_string(&rows).map_err(|e| e.to_string())?
        );
    }
    Ok(())
}

fn chapter(json: bool) -> Result<(), String> {
    let worked = worked_example(CHAIN_SEED).map_err(|e| e.to_string())?;
    let scenario = Scenario::run(&ScenarioConfig::default()).map_err(|e| e.to_string())?;
    if json {
        print_json(&worked, &scenario);
    } else {
        print_tables(&worked, &scenario);
    }
    Ok(())
}

fn print_json(worked: &WorkedExample, scenario: &Scenario) {
    let chains: Vec<_> = worked
        .chains
        .iter()
        .map(|c| {
            json!({ "steps": c.steps, "free_nodes": c.free_nodes, "factors": c.factors,
                         "log_det": c.log_det, "d_opt": c.d_opt })
        })
        .collect();
    let lc = &worked.loop_closure;
    let out = json!({
        "per_edge_log_det": worked.per_edge_log_det,
        "chains": chains,
        "loop_closure": {
            "increment": lc.increment,
            "closed_form": lc.closed_form,
            "chain_seed": lc.chain_seed,
            "chain_draw": 4,
            "steps": lc.steps,
            "from": lc.from,
            "to": lc.to,
            "log_det_after": lc.log_det_after,
            "d_opt_after": lc.d_opt_after,
        },
        "scenario": {
            "seed": scenario.config.seed,
            "odometry_sigma": scenario.config.odometry,
            "loop_closure_sigma": scenario.config.loop_closure,
            "push_on": scenario.push_on.summary(),
            "close_loop": scenario.close_loop.summary(),
        },
    });
    println!("{out}");
}

fn print_tables(worked: &WorkedExample, scenario: &Scenario) {
    println!(
        "Per-factor log det Ω_e, σ = (0.05 m, 0.05 m, 0.03 rad): {:.3} nats",
        worked.per_edge_log_det
    );
    println!("Random chain shapes drawn from seed {CHAIN_SEED}:");
    println!(
        "{:<34} {:>10} {:>8} {:>12} {:>10}",
        "graph", "free nodes", "factors", "log det Ω", "Dopt(Ω)"
    );
    for c in &worked.chains {
        println!(
            "{:<34} {:>10} {:>8} {:>12.2} {:>10.2}",
            format!("{}-step chain", c.steps),
            c.free_nodes,
            c.factors,
            c.log_det,
            c.d_opt
        );
    }
    let lc = &worked.loop_closure;
    println!(
        "{:<34} {:>10} {:>8} {:>12.2} {:>10.2}",
        "12-step chain + 1 loop closure", 12, 13, lc.log_det_after, lc.d_opt_after
    );
    println!(
        "Loop closure 0 -> 12 (σθ = 0.02) on chain draw 4 of seed {}: +{:.3} nats \
         (determinant lemma: {:.3}; the chapter's 8.675 came from its own chain)",
        lc.chain_seed, lc.increment, lc.closed_form
    );
    println!();
    let c = &scenario.config;
    println!(
        "Scenario, seed {}: odometry σ = ({}, {}, {}), loop-closure σ = ({}, {}, {})",
        c.seed,
        c.odometry.x,
        c.odometry.y,
        c.odometry.theta,
        c.loop_closure.x,
        c.loop_closure.y,
        c.loop_closure.theta
    );
    println!(
        "At the decision: {} nodes, log det {:.2}, Dopt {:.2}, error {:.3} m",
        scenario.decision.node_count(),
        scenario.criteria.log_det,
        scenario.criteria.d_opt,
        scenario.error_m
    );
    println!(
        "{:<11} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9}  digest",
        "branch", "Δlog det", "Dopt bef", "Dopt aft", "Aopt aft", "Eopt aft", "err DR", "err opt"
    );
    for kind in [BranchKind::PushOn, BranchKind::CloseLoop] {
        let s = scenario.branch(kind).summary();
        println!(
            "{:<11} {:>9.2} {:>9.2} {:>9.2} {:>9.2} {:>9.3} {:>8.3}m {:>8.3}m  {}",
            kind.name(),
            s.delta_log_det,
            s.d_opt_before,
            s.d_opt_after,
            s.a_opt_after,
            s.e_opt_after,
            s.error_before_m,
            s.error_after_m,
            s.digest
        );
    }
}

fn g2o_file(path: &str, json: bool) -> Result<(), String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
    let graph = read_g2o(&text).map_err(|e| format!("{path}: {e}"))?;
    let c = criteria(&graph).map_err(|e| format!("{path}: {e}"))?;
    if json {
        let out = json!({
            "nodes": graph.node_count(),
            "edges": graph.factors().len(),
            "log_det": c.log_det,
            "d_opt": c.d_opt,
            "a_opt": c.a_opt,
            "e_opt": c.e_opt,
        });
        println!("{out}");
    } else {
        println!(
            "{path}: {} nodes, {} edges, log det {:.4}, Dopt {:.4}, Aopt {:.4}, Eopt {:.4}",
            graph.node_count(),
            graph.factors().len(),
            c.log_det,
            c.d_opt,
            c.a_opt,
            c.e_opt
        );
    }
    Ok(())
}

/// Writes the seed-1 Manhattan-world graph of that many nodes and edges as g2o.
fn manhattan(nodes: Option<&String>, edges: Option<&String>) -> Result<(), String> {
    let parse = |v: Option<&String>| -> Result<usize, String> {
        v.and_then(|v| v.parse().ok())
            .ok_or_else(|| "--manhattan needs NODES EDGES".to_string())
    };
    let graph = manhattan_world(parse(nodes)?, parse(edges)?, 1).map_err(|e| e.to_string())?;
    print!("{}", write_g2o(&graph));
    Ok(())
}

fn golden() -> Result<(), String> {
    println!("# Digests of the D-optimality scenario's branches (dopt::Scenario,");
    println!("# default noise, over the branch's optimised estimates and criteria).");
    println!("# Regenerate: cargo run --release -p ch24_explore --example d_optimality -- --golden > tests/golden/dopt.txt");
    for seed in GOLDEN_SEEDS {
        let config = ScenarioConfig {
            seed,
            ..ScenarioConfig::default()
        };
        let scenario = Scenario::run(&config).map_err(|e| format!("seed {seed}: {e}"))?;
        for kind in [BranchKind::PushOn, BranchKind::CloseLoop] {
            let digest = &scenario.branch(kind).digest;
            println!("dopt/scenario/branch={}/seed={seed} {digest}", kind.name());
        }
    }
    Ok(())
}
