//! The limits' own checks: every default inside its range and accepted by the core, the JSON
//! shape the widgets read, and the generated file the JS tests use.

use super::*;

#[test]
fn every_default_is_inside_its_range_and_accepted_by_the_core() {
    let l = widget_limits();
    for r in [
        l.chaser.seed,
        l.chaser.w_c,
        l.chaser.epsilon,
        l.chaser.seeds,
        l.chaser.reference_steps,
        l.chaser.robustness.inflation,
        l.chaser.robustness.d_min,
        l.chaser.robustness.hysteresis,
        l.chaser.robustness.split_cells,
        l.chaser.robustness.w_g,
        l.chaser.robustness.range,
        l.chaser.robustness.fov,
        l.chaser.robustness.beams,
        l.detour.seed,
        l.detour.noise,
        l.detour.trials,
        l.dopt.seed,
        l.dopt.odometry_sigma_xy,
        l.dopt.odometry_sigma_theta,
        l.dopt.loop_sigma_xy,
        l.dopt.loop_sigma_theta,
    ] {
        assert!(r.min <= r.default && r.default <= r.max, "{r:?}");
    }
    let cfg = explore::Config::new(explore::Policy::Utility);
    assert_eq!(cfg.weights.w_c, l.chaser.w_c.default);
    assert!(cfg.clone().with_w_c(l.chaser.w_c.max).validate().is_ok());
    assert!(cfg.with_w_c(l.chaser.w_c.max + 0.01).validate().is_err());
    assert_eq!(l.chaser.seed.max, 9_007_199_254_740_991.0);
    assert!(ScenarioConfig::default().validate().is_ok());
    let r = &l.chaser.robustness;
    let top = explore::Robustness {
        windows: true,
        inflation: r.inflation.max as usize,
        blacklist: true,
        d_min_m: r.d_min.max,
        hysteresis_bits: r.hysteresis.max,
        split_cells: r.split_cells.max as usize,
        localization: explore::Localization::Slam,
        w_g: r.w_g.max,
        range_m: r.range.max,
        fov_deg: r.fov.max,
        beams: r.beams.max as usize,
    };
    assert!(top.config(explore::Policy::Utility, W_C_DEFAULT).is_ok());
    assert_eq!(r.localization.values, ["ideal", "slam"]);
    let heavier = explore::Robustness {
        w_g: r.w_g.max + r.w_g.step,
        ..top
    };
    assert!(heavier
        .config(explore::Policy::Utility, W_C_DEFAULT)
        .is_err());
    let over = explore::Robustness {
        inflation: r.inflation.max as usize + 1,
        ..top
    };
    assert!(over.config(explore::Policy::Utility, W_C_DEFAULT).is_err());
    let least = explore::Robustness {
        range_m: r.range.min,
        fov_deg: r.fov.min,
        beams: r.beams.min as usize,
        ..top
    };
    assert!(least.config(explore::Policy::Utility, W_C_DEFAULT).is_ok());
    for outside in [
        explore::Robustness {
            range_m: r.range.min - r.range.step,
            ..least
        },
        explore::Robustness {
            fov_deg: r.fov.max + r.fov.step,
            ..least
        },
        explore::Robustness {
            beams: r.beams.min as usize - 1,
            ..least
        },
    ] {
        assert!(
            outside
                .config(explore::Policy::Utility, W_C_DEFAULT)
                .is_err(),
            "{outside:?}"
        );
    }
}

#[test]
fn every_stop_reason_has_words() {
    use explore::StopReason;
    // A new variant fails to build here until it is given a place in ALL.
    let index = |r: StopReason| match r {
        StopReason::NoFrontiers => 0,
        StopReason::GainRate => 1,
        StopReason::Budget => 2,
        StopReason::StepCap => 3,
        StopReason::Stalled => 4,
        StopReason::SweepDone => 5,
        StopReason::Unreachable => 6,
        StopReason::AllBlacklisted => 7,
    };
    let reasons = chaser_limits().stop_reasons;
    assert_eq!(reasons.len(), 8);
    for (k, r) in StopReason::ALL.iter().enumerate() {
        assert_eq!(index(*r), k);
        assert_eq!(reasons[k].value, r.as_str());
    }
    let distinct: std::collections::BTreeSet<_> = reasons.iter().map(|r| r.words).collect();
    assert_eq!(distinct.len(), reasons.len());
    assert!(reasons.iter().all(|r| !r.words.is_empty()));
}

#[test]
fn the_json_shape_is_the_one_the_widgets_read() {
    let v = serde_json::to_value(widget_limits()).unwrap();
    assert_eq!(v["chaser"]["policy"]["values"][2], "utility");
    assert_eq!(v["chaser"]["w_c"]["type"], "number");
    assert_eq!(v["detour"]["trials"]["max"], 10000.0);
    assert_eq!(v["detour"]["policy"]["default"], "entropy_greedy");
    assert_eq!(v["detour"]["policy"]["values"][2], "pomcp");
    assert_eq!(v["detour"]["layout"]["values"][1], "two_away");
    assert_eq!(v["detour"]["layout"]["default"], "chapter");
    assert_eq!(v["dopt"]["branch"]["values"][1], "push_on");
    assert_eq!(v["dopt"]["chain_steps"][2], 12);
}

/// The widgets' JavaScript tests run without the wasm module; they read the
/// limits from this file, written here from [`widget_limits`] (scripts/test.sh
/// fails when `cargo test` leaves it different from the committed one, and the
/// page tests compare it with the built module's `widgetLimits()`).
#[test]
fn writes_the_limits_the_javascript_tests_read() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/unit/generated");
    let json = serde_json::to_string_pretty(&widget_limits()).unwrap() + "\n";
    std::fs::create_dir_all(dir).unwrap();
    let path = format!("{dir}/limits.json");
    std::fs::write(&path, &json).unwrap();
    assert_eq!(std::fs::read_to_string(&path).unwrap(), json);
}
