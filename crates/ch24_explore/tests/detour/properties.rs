//! Property tests of the active-localization scorer: mutual information is
//! never negative, whatever the belief and the detector noise.

use ch24_explore::detour::Belief;
use ch24_explore::detour::{score_candidates, DetourConfig, Model};
use proptest::prelude::*;

proptest! {
    #![proptest_config(crate::common::cases(64))]

    #[test]
    fn information_is_never_negative_at_any_noise(noise in 0.0f64..=0.5) {
        let model = Model::new(&DetourConfig::with_noise(noise)).unwrap();
        for c in score_candidates(&model.start_belief(), &model) {
            prop_assert!(c.info_bits >= 0.0, "{} at {}: {}", c.name, noise, c.info_bits);
        }
    }

    #[test]
    fn information_is_never_negative_for_any_belief(
        noise in 0.0f64..=0.5,
        weights in proptest::collection::vec(0.0f64..1.0, 100),
    ) {
        let model = Model::new(&DetourConfig::with_noise(noise)).unwrap();
        // An all-zero draw is not a belief; such a case is simply skipped. (The
        // end walls can pile mass up, so H(bel_bar) >= H(bel) is not asserted
        // here; information is measured against bel_bar, which is what matters.)
        if let Some(belief) = Belief::from_weights(weights) {
            for c in score_candidates(&belief, &model) {
                prop_assert!(c.info_bits >= 0.0, "{}: {}", c.name, c.info_bits);
            }
        }
    }
}

proptest! {
    #![proptest_config(crate::common::cases(64))]

    #[test]
    fn prediction_away_from_the_walls_never_sharpens_the_belief(
        slip in 0.0f64..=0.5,
        shift in -5i64..=5,
        weights in proptest::collection::vec(0.0f64..1.0, 20),
    ) {
        use ch24_explore::detour::MotionKernel;
        // Pad with empty cells so no mass reaches an end wall.
        let mut padded = vec![0.0; 10];
        padded.extend(weights);
        padded.extend(vec![0.0; 10]);
        if let Some(belief) = Belief::from_weights(padded) {
            let predicted = belief.predict(shift, &MotionKernel::slip(slip));
            prop_assert!(predicted.entropy_bits() + 1e-12 >= belief.entropy_bits());
        }
    }
}
