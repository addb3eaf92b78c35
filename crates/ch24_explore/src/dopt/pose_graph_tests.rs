//! Unit tests of `pose_graph`.

use super::*;
use crate::dopt::{random_odometry_chain, simulate_odometry};
use crate::rng::SeededRng;

#[test]
fn information_from_sigmas_rejects_nonpositive_and_nan() {
    assert!(matches!(
        information_from_sigmas(0.0, 0.1, 0.1),
        Err(GraphError::InvalidSigma {
            name: "sigma_x",
            ..
        })
    ));
    assert!(matches!(
        information_from_sigmas(0.1, f64::NAN, 0.1),
        Err(GraphError::InvalidSigma {
            name: "sigma_y",
            ..
        })
    ));
    assert!(matches!(
        information_from_sigmas(0.1, 0.1, -1.0),
        Err(GraphError::InvalidSigma {
            name: "sigma_theta",
            ..
        })
    ));
}

#[test]
fn simulated_odometry_is_the_true_motion_plus_small_noise() {
    let truth = [
        Pose2::new(0.0, 0.0, 0.0),
        Pose2::new(1.0, 0.0, 0.5),
        Pose2::new(1.5, 0.8, 1.2),
    ];
    let sigmas = Sigmas::new(1e-6, 1e-6, 1e-6);
    let z = simulate_odometry(&truth, &sigmas, &mut SeededRng::new(9));
    assert_eq!(z.len(), 2);
    for (w, m) in truth.windows(2).zip(&z) {
        assert!(w[0].between(&w[1]).distance(m) < 1e-4);
    }
}

#[test]
fn gauge_rows_and_columns_are_deleted() {
    let omega = information_from_sigmas(0.1, 0.1, 0.1).unwrap();
    let g = random_odometry_chain(4, &omega, &mut SeededRng::new(1)).unwrap();
    assert_eq!(g.information_dense().unwrap().nrows(), 12);
}

#[test]
fn disconnected_graph_names_the_stray_node() {
    let omega = information_from_sigmas(0.1, 0.1, 0.1).unwrap();
    let mut g = random_odometry_chain(2, &omega, &mut SeededRng::new(1)).unwrap();
    g.add_node(Pose2::new(5.0, 5.0, 0.0));
    let err = g.check_connected().unwrap_err();
    assert_eq!(err, GraphError::Disconnected { node: 3 });
    assert!(err.to_string().contains("node 3"));
}

#[test]
fn non_spd_information_is_refused_naming_the_factor() {
    let mut g = PoseGraph::new(Pose2::identity());
    g.add_node(Pose2::new(1.0, 0.0, 0.0));
    let bad = Matrix3::new(1.0, 2.0, 0.0, 2.0, 1.0, 0.0, 0.0, 0.0, 1.0);
    let err = g
        .add_factor(0, 1, Pose2::new(1.0, 0.0, 0.0), bad, FactorKind::Odometry)
        .unwrap_err();
    assert!(err.to_string().contains("0 -> 1"), "{err}");
}
