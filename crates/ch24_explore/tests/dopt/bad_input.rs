//! Bad input gives an error that names the line or the node, never a panic.

use ch24_explore::dopt::read_g2o;
use ch24_explore::dopt::Pose2;
use ch24_explore::dopt::{criteria, graph_log_det, loop_closure_increment};
use ch24_explore::dopt::{
    information_from_sigmas, random_odometry_chain, FactorKind, GraphError, PoseGraph,
};
use ch24_explore::dopt::{optimize, GaussNewton};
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
    assert!(read_g2o("# nothing\n\n").is_err());
}

#[test]
fn disconnected_graph_is_an_error_naming_the_node() {
    let text = format!("{GOOD}VERTEX_SE2 5 3 3 0\n");
    let g = read_g2o(&text).unwrap();
    let e = graph_log_det(&g).unwrap_err();
    assert_eq!(e, GraphError::Disconnected { node: 5 });
    assert!(e.to_string().contains("node 5"));
    assert!(optimize(&g, &GaussNewton::default()).is_err());
    assert!(criteria(&g).is_err());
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
    assert!(g
        .add_factor(
            0,
            1,
            Pose2::new(1.0, 0.0, 0.0),
            asymmetric,
            FactorKind::Odometry
        )
        .is_err());
    assert!(matches!(
        g.add_factor(
            0,
            4,
            Pose2::identity(),
            Matrix3::identity(),
            FactorKind::Odometry
        ),
        Err(GraphError::UnknownNode { index: 4, .. })
    ));
}

#[test]
fn a_non_finite_estimate_makes_omega_fail_at_its_node_in_either_factor() {
    let omega = information_from_sigmas(0.05, 0.05, 0.03).unwrap();
    let mut g = random_odometry_chain(4, &omega, &mut SeededRng::new(1)).unwrap();
    let mut x = g.estimates();
    x[3].theta = f64::NAN;
    g.set_estimates(&x).unwrap();
    for e in [
        graph_log_det(&g).unwrap_err(),
        ch24_explore::dopt::sparse_information_factor(&g).unwrap_err(),
    ] {
        assert!(matches!(e, GraphError::NotPositiveDefinite { .. }), "{e}");
        assert!(e.to_string().contains("node"), "{e}");
    }
}

#[test]
fn candidate_closure_to_an_unknown_node_is_an_error() {
    let omega = information_from_sigmas(0.05, 0.05, 0.03).unwrap();
    let g = random_odometry_chain(4, &omega, &mut SeededRng::new(1)).unwrap();
    assert!(loop_closure_increment(&g, 0, 99, &omega).is_err());
}

#[test]
fn a_graph_with_only_the_gauge_has_no_log_det() {
    let g = PoseGraph::new(Pose2::identity());
    assert_eq!(graph_log_det(&g).unwrap_err(), GraphError::NoFreeNodes);
}
