//! A cell's probability, entropy and class: the logistic of its log odds, H_b,
//! and the two thresholds whose band in between is what "unknown" means.

use serde::Serialize;

/// How a cell reads under the two thresholds. As a byte, a class is 0 for
/// occupied, 1 for free and 2 for unknown (the frontier pass's codes).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
#[repr(u8)]
pub enum CellClass {
    Free = 1,
    Occupied = 0,
    Unknown = 2,
}

/// Two thresholds rather than one: probabilities strictly between them are
/// "unknown", which is the band a frontier borders.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ClassThresholds {
    /// A cell is free when p < `free_below` (default 0.3).
    pub free_below: f64,
    /// A cell is occupied when p > `occupied_above` (default 0.7).
    pub occupied_above: f64,
}

/// The chapter's band: below 0.3 free, above 0.7 occupied.
impl Default for ClassThresholds {
    fn default() -> Self {
        Self {
            free_below: 0.3,
            occupied_above: 0.7,
        }
    }
}

impl ClassThresholds {
    /// Both inside (0, 1) and ordered.
    pub fn validate(&self) -> Result<(), String> {
        let ok = self.free_below > 0.0
            && self.free_below <= self.occupied_above
            && self.occupied_above < 1.0;
        if ok {
            Ok(())
        } else {
            Err(format!(
                "thresholds must satisfy 0 < free_below ≤ occupied_above < 1 (got {} and {})",
                self.free_below, self.occupied_above
            ))
        }
    }

    /// Free, else occupied, else unknown: two tests and no branch, for the
    /// loops that classify every cell.
    pub fn classify(&self, p: f64) -> CellClass {
        let (free, occupied) = (self.free(p), self.occupied(p));
        match u8::from(free) | (u8::from(!free & !occupied) << 1) {
            1 => CellClass::Free,
            0 => CellClass::Occupied,
            _ => CellClass::Unknown,
        }
    }

    /// Whether p is classified free. Free is tested first, so a cell that
    /// passes both tests (only under thresholds that fail `validate`) is free,
    /// and NaN passes neither: the two tests give the class without a branch
    /// where a loop classifies every cell.
    pub fn free(&self, p: f64) -> bool {
        p < self.free_below
    }

    /// Whether p is classified occupied (see [`ClassThresholds::free`]).
    pub fn occupied(&self, p: f64) -> bool {
        p > self.occupied_above
    }
}

/// The logistic: probability of occupancy from log odds.
pub fn probability(log_odds: f64) -> f64 {
    1.0 - 1.0 / (1.0 + libm::exp(log_odds))
}

/// Log odds from a probability (p strictly inside (0, 1)).
pub fn log_odds_of(p: f64) -> f64 {
    libm::log(p / (1.0 - p))
}

/// H_b(p) in bits; 0 at p ∈ {0, 1} (and outside, where it has no meaning).
pub fn binary_entropy(p: f64) -> f64 {
    if p > 0.0 && p < 1.0 {
        -p * libm::log2(p) - (1.0 - p) * libm::log2(1.0 - p)
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_thresholds_leave_an_unknown_band() {
        let th = ClassThresholds::default();
        assert_eq!(th.classify(0.29), CellClass::Free);
        assert_eq!(th.classify(0.3), CellClass::Unknown);
        assert_eq!(th.classify(0.5), CellClass::Unknown);
        assert_eq!(th.classify(0.7), CellClass::Unknown);
        assert_eq!(th.classify(0.71), CellClass::Occupied);
    }

    #[test]
    fn logistic_and_logit_invert() {
        for p in [0.01, 0.3, 0.5, 0.7, 0.99] {
            assert!((probability(log_odds_of(p)) - p).abs() < 1e-12);
        }
    }
}
