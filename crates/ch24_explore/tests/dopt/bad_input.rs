//! Bad input gives an error that names the line or the node, never a panic;
//! and a graph is refused for its size only when its factor would not fit.

use ch24_explore::dopt::read_g2o;
use ch24_explore::dopt::Pose2;
use ch24_explore::dopt::{criteria, graph_log_det, loop_closure_increment};
use ch24_explore::dopt::{
    information_from_sigmas, random_odometry_chain, FactorKind, GraphError, PoseGraph,
};
use ch24_explore::dopt::{optimize, GaussNewton, MAX_FACTOR_ENTRIES};
use ch24_explore::rng::SeededRng;
use nalgebra::Matrix3;

const GOOD: &str = "\
# a triangle
VERTEX_SE2 0 0 0 0
VERTEX_SE2 1 1 0 0
VERTEX_SE2 2 1 1 1.5707963
EDGE_SE2 0 1 1 0 0 400 0 0 400 0 1111
EDGE_SE2 1 2 0 1 1.5707963 400 0 0 400 0 1111
EDGE_SE2 2 0 -1 1 1.5707963 100 0 0 100 0 2500
";

fn line_of(text: &str) -> usize {
    read_g2o(text).unwrap_err().line
}

#[test]
fn well_formed_g2o_reads_with_the_first_vertex_as_gauge() {
    let g = read_g2o(GOOD).unwrap();
    assert_eq!((g.node_count(), g.factors().len(), g.gauge()), (3, 3, 0));
    assert_eq!(g.factors()[2].kind, FactorKind::LoopClosure);
    assert!(criteria(&g).unwrap().log_det > 0.0);
}

#[test]
fn malformed_g2o_line_is_named() {
    let short = GOOD.replace("VERTEX_SE2 1 1 0 0", "VERTEX_SE2 1 1 0");
    let e = read_g2o(&short).unwrap_err();
    assert_eq!(e.line, 3);
    assert!(e.to_string().contains("line 3"), "{e}");
    let word = GOOD.replace("EDGE_SE2 1 2 0 1", "EDGE_SE2 1 2 zero 1");
    assert_eq!(line_of(&word), 6);
    let nan = GOOD.replace("EDGE_SE2 1 2 0 1", "EDGE_SE2 1 2 NaN 1");
    assert_eq!(line_of(&nan), 6);
    let tag = format!("{GOOD}VERTEX_XY 7 1 2\n");
    assert_eq!(line_of(&tag), 8);
    let negative = GOOD.replace("VERTEX_SE2 2 1 1", "VERTEX_SE2 -2 1 1");
    assert_eq!(line_of(&negative), 4);
}

#[test]
fn unknown_and_duplicate_vertices_are_named_with_their_line() {
    let unknown = GOOD.replace("EDGE_SE2 2 0", "EDGE_SE2 9 0");
    let e = read_g2o(&unknown).unwrap_err();
    assert_eq!(e.line, 7);
    assert!(e.message.contains("unknown vertex 9"), "{e}");
    let dup = format!("{GOOD}VERTEX_SE2 1 5 5 0\n");
    assert_eq!(line_of(&dup), 8);
}

#[test]
fn non_positive_definite_information_in_g2o_is_named() {
    let bad = GOOD.replace(
        "400 0 0 400 0 1111\nEDGE_SE2 1 2",
        "400 500 0 400 0 1111\nEDGE_SE2 1 2",
    );
    let e = read_g2o(&bad).unwrap_err();
    assert_eq!(e.line, 5);
    assert!(e.message.contains("positive definite"), "{e}");
    let zero = GOOD.replace("100 0 0 100 0 2500", "0 0 0 0 0 0");
    assert_eq!(line_of(&zero), 7);
}

#[test]
fn empty_g2o_file_is_an_error() {
    for text in ["", "# nothing\n\n"] {
        let e = read_g2o(text).unwrap_err();
        assert_eq!(e.line, 0, "{e}");
        assert_eq!(e.message, "the file has no VERTEX_SE2 records");
    }
}

#[test]
fn disconnected_graph_is_an_error_naming_the_node() {
    let text = format!("{GOOD}VERTEX_SE2 5 3 3 0\n");
    let g = read_g2o(&text).unwrap();
    let e = graph_log_det(&g).unwrap_err();
    assert_eq!(e, GraphError::Disconnected { node: 5 });
    assert!(e.to_string().contains("node 5"));
    assert_eq!(
        optimize(&g, &GaussNewton::default()).unwrap_err(),
        GraphError::Disconnected { node: 5 }
    );
    assert_eq!(
        criteria(&g).unwrap_err(),
        GraphError::Disconnected { node: 5 }
    );
}

#[test]
fn non_positive_definite_factor_is_refused() {
    let mut g = PoseGraph::new(Pose2::identity());
    g.add_node(Pose2::new(1.0, 0.0, 0.0));
    let indefinite = Matrix3::new(1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0);
    let e = g
        .add_factor(
            0,
            1,
            Pose2::new(1.0, 0.0, 0.0),
            indefinite,
            FactorKind::Odometry,
        )
        .unwrap_err();
    assert_eq!(
        e,
        GraphError::InformationNotPositiveDefinite { from: 0, to: 1 }
    );
    let asymmetric = Matrix3::new(1.0, 0.1, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0);
    assert_eq!(
        g.add_factor(
            0,
            1,
            Pose2::new(1.0, 0.0, 0.0),
            asymmetric,
            FactorKind::Odometry
        ),
        Err(GraphError::InformationNotPositiveDefinite { from: 0, to: 1 })
    );
    assert!(matches!(
        g.add_factor(
            0,
            4,
            Pose2::identity(),
            Matrix3::identity(),
            FactorKind::Odometry
        ),
        Err(GraphError::UnknownNode { index: 4, nodes: 2 })
    ));
}

#[test]
fn a_non_finite_estimate_makes_omega_fail_at_the_first_node_its_factors_touch_in_either_factor() {
    // A chain 0 → 1 → … → 4, node 0 the gauge. A non-finite estimate at node k
    // poisons the blocks of every node its two factors touch (k − 1, k, k + 1);
    // the envelope factor eliminates in node order, so its first bad pivot is
    // at the lowest of them that is free, and the sparse factor names the same.
    let omega = information_from_sigmas(0.05, 0.05, 0.03).unwrap();
    let chain = random_odometry_chain(4, &omega, &mut SeededRng::new(1)).unwrap();
    for k in 1..=4usize {
        for component in 0..3 {
            let mut g = chain.clone();
            let mut x = g.estimates();
            let bad = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY][component];
            match component {
                0 => x[k].x = bad,
                1 => x[k].y = bad,
                _ => x[k].theta = bad,
            }
            g.set_estimates(&x).unwrap();
            let first = k.saturating_sub(1).max(1) as u64;
            let envelope = graph_log_det(&g).unwrap_err();
            let GraphError::NotPositiveDefinite { node, .. } = envelope else {
                panic!("node {k}, component {component}: {envelope}");
            };
            assert_eq!(node, first, "node {k}, component {component}");
            assert!(
                envelope.to_string().contains(&format!("at node {first} (")),
                "{envelope}"
            );
            let sparse = ch24_explore::dopt::sparse_information_factor(&g).unwrap_err();
            assert_eq!(sparse, envelope, "node {k}, component {component}");
        }
    }
}

#[test]
fn candidate_closure_to_an_unknown_node_is_an_error() {
    let omega = information_from_sigmas(0.05, 0.05, 0.03).unwrap();
    let g = random_odometry_chain(4, &omega, &mut SeededRng::new(1)).unwrap();
    assert_eq!(
        loop_closure_increment(&g, 0, 99, &omega).unwrap_err(),
        GraphError::UnknownNode {
            index: 99,
            nodes: g.node_count()
        }
    );
}

#[test]
fn a_graph_with_only_the_gauge_has_no_log_det() {
    let g = PoseGraph::new(Pose2::identity());
    assert_eq!(graph_log_det(&g).unwrap_err(), GraphError::NoFreeNodes);
}

#[test]
fn a_g2o_graph_too_large_to_factor_is_refused_with_a_message() {
    // 4000 poses in a chain, each also tied to four poses drawn at random: an expander,
    // whose factor has a dense core in any ordering (in approximate-minimum-degree order,
    // 7.6 M entries at 2500 poses; at 4000, past the limit of 16.8 M).
    let n = 4000u64;
    let mut text = String::new();
    for i in 0..n {
        text.push_str(&format!("VERTEX_SE2 {i} {} 0 0\n", i as f64 * 0.1));
    }
    let mut state = 24u64;
    for i in 1..n {
        text.push_str(&format!(
            "EDGE_SE2 {} {i} 0.1 0 0 400 0 0 400 0 1111\n",
            i - 1
        ));
        for _ in 0..4 {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let j = (state >> 33) % i;
            text.push_str(&format!(
                "EDGE_SE2 {j} {i} {} 0 0 400 0 0 400 0 1111\n",
                (i - j) as f64 * 0.1
            ));
        }
    }
    let err = read_g2o(&text).unwrap_err();
    // No line is to blame: the reader names the graph and the limit.
    assert_eq!(err.line, 0, "{err}");
    let limit = format!("(at most {MAX_FACTOR_ENTRIES})");
    assert!(
        err.message.starts_with(
            "the graph is too large to factor here: its Cholesky factor has at least "
        ) && err.message.ends_with(&limit),
        "{err}"
    );
}

#[test]
fn a_star_g2o_graph_with_a_dense_envelope_loads_and_factors_sparsely() {
    // 2000 poses, every one tied back to the second (the first is the gauge): its
    // envelope has ~18 M entries, but eliminating the leaves first leaves no fill.
    let mut text = String::new();
    for i in 0..2000 {
        text.push_str(&format!("VERTEX_SE2 {i} {} 0 0\n", i as f64 * 0.1));
    }
    text.push_str("EDGE_SE2 0 1 0.1 0 0 400 0 0 400 0 1111\n");
    for i in 2..2000 {
        text.push_str(&format!(
            "EDGE_SE2 1 {i} {} 0 0 400 0 0 400 0 1111\n",
            (i - 1) as f64 * 0.1
        ));
    }
    let graph = read_g2o(&text).unwrap();
    assert_eq!((graph.node_count(), graph.factors().len()), (2000, 1999));
    let c = criteria(&graph).unwrap();
    assert_eq!(c.dim, 3 * 1999);
    assert!(c.log_det.is_finite() && c.e_opt > 0.0 && c.e_opt <= c.a_opt);
}
