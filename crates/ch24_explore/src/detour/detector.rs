//! The door detector: the sensor of the Disambiguation Detour.

use crate::detour::config::MAX_NOISE;
use crate::detour::errors::DetourError;
use crate::detour::Feature;
use crate::rng::SeededRng;
use serde::Serialize;

/// The door detector: one of three answers, right with probability `1 − noise`,
/// each wrong answer with probability `noise / 2`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct DoorDetector {
    noise: f64,
}

impl DoorDetector {
    pub fn new(noise: f64) -> Result<Self, DetourError> {
        // `contains` is false for NaN, so NaN is refused here too.
        if !(0.0..=MAX_NOISE).contains(&noise) {
            return Err(DetourError::NoiseOutOfRange(noise));
        }
        Ok(Self { noise })
    }

    pub fn noise(&self) -> f64 {
        self.noise
    }

    /// `p(z | feature)`.
    pub fn likelihood(&self, reading: Feature, truth: Feature) -> f64 {
        if reading == truth {
            1.0 - self.noise
        } else {
            self.noise / 2.0
        }
    }

    /// A seeded reading of the feature beside the robot: one uniform draw per call.
    pub fn sample(&self, truth: Feature, rng: &mut SeededRng) -> Feature {
        let u = rng.uniform();
        let mut acc = 0.0;
        for z in Feature::ALL {
            acc += self.likelihood(z, truth);
            if u < acc {
                return z;
            }
        }
        truth
    }
}
