//! Times the criteria of a Manhattan-world pose graph by the sparse factor and,
//! with `--envelope`, by the envelope factor, in one run: the factorisation
//! (assembly, ordering and Cholesky, which is log det), then the selected inverse
//! (A-optimality and the marginals) and λ_min (E-optimality) on that factor.
//!
//! ```text
//! cargo run --release -p ch24_explore --example pose_graph_timing -- --nodes 3500 --edges 5453 --envelope
//! cargo run --release -p ch24_explore --example pose_graph_timing -- --nodes 10000 --edges 20000
//! ```

use std::process::ExitCode;
use std::time::Instant;

use ch24_explore::dopt::{
    a_opt_from, approximate_minimum_degree, criteria, e_opt_from, envelope_entries, factor_blocks,
    factor_envelope, information_factor_with, manhattan_world, Envelope, FactorMethod,
    InformationFactor, PoseGraph,
};

fn arg(args: &[String], name: &str, default: usize) -> Result<usize, String> {
    match args.iter().position(|a| a == name) {
        Some(i) => args
            .get(i + 1)
            .and_then(|v| v.parse().ok())
            .ok_or_else(|| format!("{name} needs a whole number")),
        None => Ok(default),
    }
}

fn ms(start: Instant) -> f64 {
    start.elapsed().as_secs_f64() * 1e3
}

/// The envelope factor without the entry point's size limit (natively, memory is not
/// a tab's), for the before-and-after comparison.
fn envelope_factor(graph: &PoseGraph) -> Result<InformationFactor, String> {
    let mut env = Envelope::for_blocks(&graph.envelope_first_blocks());
    for (r, c, b) in graph.information_blocks() {
        env.add_block(r, c, &b);
    }
    factor_envelope(graph, env)
        .map(InformationFactor::Envelope)
        .map_err(|e| e.to_string())
}

fn time(graph: &PoseGraph, method: FactorMethod, label: &str) -> Result<(), String> {
    let start = Instant::now();
    let factor = match method {
        FactorMethod::Envelope => envelope_factor(graph)?,
        _ => information_factor_with(graph, method).map_err(|e| e.to_string())?,
    };
    let log_det = factor.log_det();
    let t_factor = ms(start);
    // One line per criterion as it finishes: the envelope's λ_min can take minutes.
    println!(
        "{label:<9} factor entries {:>10}  log det+D {t_factor:>9.1} ms  (log det {log_det:.6})",
        factor.entries()
    );
    let start = Instant::now();
    let a = a_opt_from(&factor);
    println!("{label:<9} A +{:>9.1} ms  (Aopt {a:.6})", ms(start));
    let start = Instant::now();
    let e = e_opt_from(graph, &factor);
    println!("{label:<9} E +{:>9.1} ms  (Eopt {e:.6})", ms(start));
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let run = || -> Result<(), String> {
        let nodes = arg(&args, "--nodes", 3500)?;
        let edges = arg(&args, "--edges", 5453)?;
        let seed = arg(&args, "--seed", 1)? as u64;
        let graph = manhattan_world(nodes, edges, seed).map_err(|e| e.to_string())?;
        println!(
            "Manhattan world, seed {seed}: {} nodes, {} edges, envelope {} entries",
            graph.node_count(),
            graph.factors().len(),
            envelope_entries(&graph.envelope_first_blocks())
        );
        let adjacency = graph.free_adjacency();
        let start = Instant::now();
        let order = approximate_minimum_degree(&adjacency);
        let t_order = ms(start);
        let start = Instant::now();
        let blocks = factor_blocks(&adjacency, usize::MAX).map_err(|_| "unbounded count")?;
        let t_count = ms(start);
        println!(
            "ordering alone {t_order:.1} ms ({} poses); ordering and symbolic count {t_count:.1} ms: {blocks} off-diagonal blocks",
            order.len()
        );
        let start = Instant::now();
        let c = criteria(&graph).map_err(|e| e.to_string())?;
        println!("criteria() {:.1} ms: {c:?}", ms(start));
        time(&graph, FactorMethod::Sparse, "sparse")?;
        if args.iter().any(|a| a == "--envelope") {
            time(&graph, FactorMethod::Envelope, "envelope")?;
        }
        Ok(())
    };
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("pose_graph_timing: {e}");
            ExitCode::FAILURE
        }
    }
}
