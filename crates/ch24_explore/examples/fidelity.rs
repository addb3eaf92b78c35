//! Every run-dependent figure the chapter prints beside a widget: the
//! chapter's value, ours (the engine's defaults, the widgets' code paths),
//! the tolerance band, and whether ours falls in it.
//!
//! ```text
//! cargo run --release -p ch24_explore --example fidelity
//! cargo run --release -p ch24_explore --example fidelity -- --json
//! cargo run --release -p ch24_explore --example fidelity -- --markdown  # the table in docs/fidelity.md
//! ```

use ch24_explore::fidelity::{figures, number, Figure, Model, MARKDOWN_HEADER};

fn main() {
    let (mut json, mut markdown) = (false, false);
    for flag in std::env::args().skip(1) {
        match flag.as_str() {
            "--json" => json = true,
            "--markdown" => markdown = true,
            other => {
                eprintln!("fidelity: unknown flag {other:?} (use --json or --markdown)");
                std::process::exit(2);
            }
        }
    }
    let figs: Vec<Figure> = match figures(&Model::default()) {
        Ok(f) => f,
        Err(e) => {
            eprintln!("fidelity: {e}");
            std::process::exit(1);
        }
    };
    if json {
        let out = serde_json::json!({ "figures": figs });
        println!(
            "{}",
            serde_json::to_string(&out).expect("figures serialise")
        );
        return;
    }
    if markdown {
        println!("{MARKDOWN_HEADER}");
        for f in &figs {
            println!("{}", f.markdown_row());
        }
        return;
    }
    let w = figs
        .iter()
        .map(|f| f.figure.chars().count())
        .max()
        .unwrap_or(6);
    println!(
        "{:<w$}  {:>9}  {:>9}  {:>9}  {:>9}  holds",
        "figure", "chapter", "ours", "low", "high"
    );
    for f in &figs {
        println!(
            "{:<w$}  {:>9}  {:>9}  {:>9}  {:>9}  {}",
            f.figure,
            number(f.chapter),
            number(f.ours),
            number(f.low),
            number(f.high),
            if f.holds { "yes" } else { "NO" }
        );
    }
    let held = figs.iter().filter(|f| f.holds).count();
    println!("{held} of {} figures hold", figs.len());
}
