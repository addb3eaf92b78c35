//! A direct-mapped memo's slot for a 64-bit key: the grid's (log odds → p, H_b)
//! cache and the gain estimator's per-q caches use it. A memo hit returns
//! exactly what the computation would, so no result depends on a memo.

const MEMO_BITS: u32 = 9;
pub(crate) const MEMO_SIZE: usize = 1 << MEMO_BITS;

/// The memo slot of a log-odds value: the top bits of a mixed copy of its
/// bits (MurmurHash3's finaliser step), so that every bit counts. Evidence in
/// steps of ½ differs only in the exponent and the mantissa's first bits; a
/// slot taken from the low bits would put most of a map's values in one slot.
pub(crate) fn memo_slot(bits: u64) -> usize {
    slot_of(bits, MEMO_BITS)
}

/// The top `slot_bits` (1..=63) of a mixed copy of `bits`: a direct-mapped
/// memo's slot for a key of 64 bits.
pub(crate) fn slot_of(bits: u64, slot_bits: u32) -> usize {
    let z = (bits ^ (bits >> 33)).wrapping_mul(0xff51_afd7_ed55_8ccd);
    ((z ^ (z >> 33)) >> (64 - slot_bits)) as usize
}

/// A bit pattern no stored log odds has (a NaN; the grid stores NaN as 0),
/// marking an empty memo slot.
pub(crate) const MEMO_EMPTY: u64 = 0x7ff8_0000_dead_0001;
