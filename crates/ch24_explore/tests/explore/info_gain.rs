//! The expected information of a scan, at its edges: the per-cell mutual
//! information outside the range its documentation answers, and the
//! estimator's memo when the sensor model changes between calls.

use ch24_explore::explore::{binary_entropy, cell_mutual_information, expected_gain};
use ch24_explore::explore::{Config, Explorer, InfoGainEstimator, Policy, World};

#[test]
fn a_cell_outside_the_open_unit_interval_or_a_sensor_outside_the_closed_one_is_worth_nothing() {
    // p must lie in (0, 1) and q in [0, 1]; anything else answers 0, whatever
    // the other argument is.
    for p in [
        0.0,
        1.0,
        -0.1,
        1.1,
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
    ] {
        for q in [0.0, 0.5, 0.9, 1.0] {
            assert_eq!(cell_mutual_information(p, q), 0.0, "p {p}, q {q}");
        }
    }
    for q in [
        -0.1,
        1.1,
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        -1e-12,
    ] {
        for p in [0.5, 0.3, 0.9] {
            assert_eq!(cell_mutual_information(p, q), 0.0, "p {p}, q {q}");
        }
    }
}

#[test]
fn inside_its_range_a_cell_is_worth_the_channel_capacity_at_one_half() {
    // The ends of q's range are informative: a sensor always right, or always
    // wrong, tells the state of an even cell exactly.
    for q in [0.0, 1.0] {
        assert_eq!(cell_mutual_information(0.5, q), 1.0, "q {q}");
    }
    for q in [0.6, 0.9, 0.99] {
        let capacity = 1.0 - binary_entropy(q);
        let i = cell_mutual_information(0.5, q);
        assert!((i - capacity).abs() < 1e-12, "q {q}: {i} vs {capacity}");
        assert!(cell_mutual_information(0.2, q) > 0.0 && cell_mutual_information(0.2, q) < i);
    }
    assert_eq!(cell_mutual_information(0.5, 0.5), 0.0, "a coin-flip sensor");
}

#[test]
fn one_estimator_asked_under_two_sensor_models_answers_as_fresh_ones_do() {
    let mut e = Explorer::new(World::apartment(), Config::new(Policy::Utility), 1).unwrap();
    for _ in 0..20 {
        e.step();
    }
    let (grid, pose) = (e.grid(), e.pose());
    let sensor = |q: f64| {
        let mut s = e.config().planner;
        s.q = q;
        s
    };
    let (sharp, blunt) = (sensor(0.9), sensor(0.7));
    let fresh_sharp = expected_gain(grid, &pose, &sharp);
    let fresh_blunt = expected_gain(grid, &pose, &blunt);
    assert!(fresh_sharp > fresh_blunt && fresh_blunt > 0.0);
    // Reused, the estimator must forget what it memoised under the other q.
    let mut reused = InfoGainEstimator::new();
    for (sensor, fresh) in [
        (&sharp, fresh_sharp),
        (&blunt, fresh_blunt),
        (&sharp, fresh_sharp),
        (&sharp, fresh_sharp),
    ] {
        let gain = reused.expected_gain(grid, &pose, sensor);
        assert_eq!(gain.to_bits(), fresh.to_bits(), "q {}", sensor.q);
    }
}
