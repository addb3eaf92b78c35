//! The cosine and sine of a beam's direction, kept by the bits of its angle.

use crate::explore::kernels::slot_of;

/// `(cos θ, sin θ)` by the bits of θ, direct-mapped. A robot that drives the
/// grid's moves faces few headings, so its beams point in few directions
/// (85 % of the lookups in the 3 × 10 ablation are hits); a hit returns
/// exactly what `libm` would, so results do not depend on the memo.
#[derive(Clone, Debug)]
pub(crate) struct Turns {
    slots: Vec<(u64, f64, f64)>,
}

impl Turns {
    const SLOT_BITS: u32 = 10;

    pub(crate) fn cos_sin(&mut self, theta: f64) -> (f64, f64) {
        let bits = theta.to_bits();
        let slot = &mut self.slots[slot_of(bits, Self::SLOT_BITS)];
        if slot.0 != bits {
            *slot = (bits, libm::cos(theta), libm::sin(theta));
        }
        (slot.1, slot.2)
    }
}

impl Default for Turns {
    /// Every slot holds θ = +0, whose cosine and sine are exactly 1 and 0.
    fn default() -> Self {
        Self {
            slots: vec![(0.0f64.to_bits(), 1.0, 0.0); 1 << Self::SLOT_BITS],
        }
    }
}
