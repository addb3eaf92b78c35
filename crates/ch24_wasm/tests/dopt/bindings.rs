//! The D-optimality scenario's native golden digests, recomputed through the
//! widget's bindings in wasm32 inside headless Chromium, and the bindings'
//! answers to bad input.
//!
//! Run with `wasm-pack test --headless --chrome --mode no-install crates/ch24_wasm`.

use ch24_wasm::{d_opt_limits, d_opt_worked_example, g2o_criteria, g2o_graph, DOptScenario};
use serde::Deserialize;
use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

/// The example's default noise (`ScenarioConfig::default()`).
const ODOMETRY: (f64, f64) = (0.029, 0.025);
const LOOP: (f64, f64) = (0.05, 0.02);

#[derive(Deserialize)]
struct Preview {
    branch: String,
    digest: String,
    d_opt_before: f64,
    d_opt_after: f64,
    error_before_m: f64,
    error_after_m: f64,
    graph: Graph,
}

#[derive(Deserialize)]
struct Graph {
    nodes: Vec<serde::de::IgnoredAny>,
    edges: Vec<Edge>,
    ellipses: Vec<serde::de::IgnoredAny>,
}

#[derive(Deserialize)]
struct Edge {
    kind: String,
}

fn from_js<T: for<'de> Deserialize<'de>>(v: JsValue) -> T {
    serde_wasm_bindgen::from_value(v).expect("a plain object of the expected shape")
}

fn scenario(seed: f64) -> DOptScenario {
    DOptScenario::new(seed, ODOMETRY.0, ODOMETRY.1, LOOP.0, LOOP.1)
        .unwrap_or_else(|_| panic!("scenario seed {seed}"))
}

fn error_text(e: wasm_bindgen::JsError) -> String {
    let v: JsValue = e.into();
    js_sys::Error::from(v).message().into()
}

fn field<'a>(name: &'a str, key: &str) -> &'a str {
    name.split('/')
        .find_map(|p| p.strip_prefix(key).and_then(|r| r.strip_prefix('=')))
        .unwrap_or_else(|| panic!("{name} has no {key}="))
}

#[wasm_bindgen_test]
fn every_golden_branch_digest_is_reproduced_through_the_bindings() {
    let entries =
        ch24_explore::digest::parse_golden(include_str!("../../../../tests/golden/dopt.txt"));
    assert_eq!(
        entries.len(),
        6,
        "dopt.txt lists two branches for three seeds"
    );
    for (name, expected) in entries {
        let seed: f64 = field(&name, "seed").parse().unwrap();
        let branch = field(&name, "branch");
        let mut s = scenario(seed);
        let preview: Preview = from_js(s.preview(branch).unwrap());
        assert_eq!(preview.branch, branch);
        assert_eq!(preview.digest, expected, "{name} (preview)");
        let taken: Preview = from_js(s.take(branch).unwrap());
        assert_eq!(taken.digest, expected, "{name} (take)");
        assert_eq!(s.taken().as_deref(), Some(branch));
    }
}

#[wasm_bindgen_test]
fn the_phenomenon_survives_the_bindings() {
    let s = scenario(24.0);
    let push: Preview = from_js(s.preview("push_on").unwrap());
    let close: Preview = from_js(s.preview("close_loop").unwrap());
    assert!((push.d_opt_after - push.d_opt_before).abs() < 1e-6);
    assert!(close.d_opt_after > close.d_opt_before + 50.0);
    assert!(close.error_after_m < close.error_before_m);
    assert!(close.graph.edges.iter().any(|e| e.kind == "loop_closure"));
    assert!(push.graph.edges.iter().all(|e| e.kind == "odometry"));
    assert_eq!(push.graph.nodes.len(), push.graph.ellipses.len());
}

#[wasm_bindgen_test]
fn decision_graph_and_summary_are_plain_objects() {
    let s = scenario(24.0);
    let g: Graph = from_js(s.decision().unwrap());
    assert_eq!(
        g.nodes.len(),
        g.edges.len() + 1,
        "a tree: one factor per free node"
    );
    assert_eq!(g.nodes.len(), g.ellipses.len());
    #[derive(Deserialize)]
    struct Summary {
        seed: u64,
        push_on: Digest,
        close_loop: Digest,
    }
    #[derive(Deserialize)]
    struct Digest {
        digest: String,
    }
    let summary: Summary = from_js(s.summary().unwrap());
    assert_eq!(summary.seed, 24);
    // The summary carries the golden digests of both branches (one owner: the golden file).
    let golden =
        ch24_explore::digest::parse_golden(include_str!("../../../../tests/golden/dopt.txt"));
    let want = |branch: &str| {
        let name = format!("dopt/scenario/branch={branch}/seed=24");
        golden
            .iter()
            .find(|(n, _)| *n == name)
            .expect("in dopt.txt")
            .1
            .clone()
    };
    assert_eq!(summary.push_on.digest, want("push_on"));
    assert_eq!(summary.close_loop.digest, want("close_loop"));
}

#[wasm_bindgen_test]
fn worked_example_and_limits_cross_as_objects() {
    #[derive(Deserialize)]
    struct Worked {
        per_edge_log_det: f64,
        chains: Vec<serde::de::IgnoredAny>,
    }
    let w: Worked = from_js(d_opt_worked_example().unwrap());
    assert!((w.per_edge_log_det - 18.996).abs() < 1e-3);
    assert_eq!(w.chains.len(), 3);
    #[derive(Deserialize)]
    struct Limits {
        odometry_sigma_xy_max: f64,
        loop_sigma_theta_max: f64,
    }
    let l: Limits = from_js(d_opt_limits().unwrap());
    assert_eq!(l.odometry_sigma_xy_max, 0.5);
    assert_eq!(l.loop_sigma_theta_max, 0.5);
}

#[wasm_bindgen_test]
fn a_bad_sigma_is_an_error_naming_it() {
    let cases = [
        (f64::NAN, 0.02, 0.05, 0.02, "odometry.sigma_x"),
        (-3.0, 0.02, 0.05, 0.02, "odometry.sigma_x"),
        (0.03, 0.0, 0.05, 0.02, "odometry.sigma_theta"),
        (0.03, 0.02, 2.0, 0.02, "loop_closure.sigma_x"),
        (0.03, 0.02, 0.05, f64::INFINITY, "loop_closure.sigma_theta"),
    ];
    for (ox, ot, lx, lt, name) in cases {
        match DOptScenario::new(24.0, ox, ot, lx, lt) {
            Ok(_) => panic!("{name} accepted"),
            Err(e) => {
                let text = error_text(e);
                assert!(text.contains(name), "{text:?} should name {name}");
            }
        }
    }
    assert!(
        DOptScenario::new(1.5, 0.03, 0.02, 0.05, 0.02).is_err(),
        "fractional seed"
    );
}

#[wasm_bindgen_test]
fn an_unknown_branch_is_an_error() {
    let mut s = scenario(24.0);
    assert!(s.preview("sideways").is_err());
    assert!(s.take("").is_err());
    assert_eq!(s.taken(), None);
}

#[wasm_bindgen_test]
fn a_malformed_g2o_file_is_an_error_naming_the_line() {
    let text = "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nEDGE_SE2 0 1 1 0 zero 100 0 0 100 0 400\n";
    let e = g2o_criteria(text).expect_err("malformed edge");
    let message = error_text(e);
    assert!(message.contains("line 3"), "{message}");
}

#[wasm_bindgen_test]
fn a_disconnected_g2o_graph_is_an_error_naming_the_node() {
    let text = "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nVERTEX_SE2 7 2 0 0\nEDGE_SE2 0 1 1 0 0 400 0 0 400 0 400\n";
    let message = error_text(g2o_criteria(text).expect_err("node 7 is unreachable"));
    assert!(message.contains("node 7"), "{message}");
}

#[wasm_bindgen_test]
fn a_good_g2o_file_gives_its_criteria() {
    let text = "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nEDGE_SE2 0 1 1 0 0 400 0 0 400 0 1111.111111111111\n";
    #[derive(Deserialize)]
    struct Out {
        nodes: usize,
        edges: usize,
        log_det: f64,
    }
    let out: Out = from_js(g2o_criteria(text).unwrap());
    assert_eq!((out.nodes, out.edges), (2, 1));
    assert!((out.log_det - 18.996).abs() < 1e-3);
}

#[wasm_bindgen_test]
fn a_g2o_graph_is_drawn_from_its_estimates_with_edges_by_kind() {
    let text = "VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nVERTEX_SE2 2 1 1 1.5\n\
                EDGE_SE2 0 1 1 0 0 400 0 0 400 0 400\nEDGE_SE2 1 2 0 1 1.5 400 0 0 400 0 400\n\
                EDGE_SE2 0 2 1 1 1.5 400 0 0 400 0 400\n";
    #[derive(Deserialize)]
    struct Node {
        x: f64,
        y: f64,
        theta: f64,
    }
    #[derive(Deserialize)]
    struct Shape {
        nodes: Vec<Node>,
        edges: Vec<Edge>,
    }
    let shape: Shape = from_js(g2o_graph(text).unwrap());
    let last = &shape.nodes[2];
    assert_eq!(
        (shape.nodes.len(), last.x, last.y, last.theta),
        (3, 1.0, 1.0, 1.5)
    );
    let kinds: Vec<&str> = shape.edges.iter().map(|e| e.kind.as_str()).collect();
    assert_eq!(kinds, ["odometry", "odometry", "loop_closure"]);
    let bad =
        error_text(g2o_graph("VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0\n").expect_err("short vertex"));
    assert!(bad.contains("line 2"), "{bad}");
}

/// The native criteria of `manhattan_world(400, 600, 2)`, which the entry point factors
/// sparsely (crates/ch24_explore/tests/dopt/properties.rs pins the same values natively).
const STREET_GRID: [f64; 4] = [
    8633.800103655254,
    1356.7746533597094,
    103.45939695547987,
    0.12396506430167178,
];

#[wasm_bindgen_test]
fn a_street_grid_factored_sparsely_gives_the_native_bits() {
    let g = ch24_explore::dopt::manhattan_world(400, 600, 2).unwrap();
    assert!(!ch24_explore::dopt::prefers_envelope(&g));
    #[derive(Deserialize)]
    struct Out {
        log_det: f64,
        d_opt: f64,
        a_opt: f64,
        e_opt: f64,
    }
    let out: Out = from_js(g2o_criteria(&ch24_explore::dopt::write_g2o(&g)).unwrap());
    assert_eq!([out.log_det, out.d_opt, out.a_opt, out.e_opt], STREET_GRID);
}
