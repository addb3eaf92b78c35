//! Passes over class bytes eight cells to a 64-bit word: the frontier rule's
//! marks and the navigation field's states and squeezes. Each is a byte-wise
//! function of shifted spans, so it gives the bytes a cell-by-cell loop gives.

/// The lowest bit of every byte of a word: the passes that read class bytes
/// eight to a word (the frontier rule, the navigation field's states) mask
/// with it.
pub(crate) const LOW_BITS: u64 = 0x0101_0101_0101_0101;

/// `out[k] = f([spans[0][k], …])` for a byte-wise `f` (no bit of one byte
/// reaches another byte), eight entries to a 64-bit word and then one by one:
/// a word at a time is eight times fewer operations, and the compiler puts
/// two words in a SIMD register where it can. Every span is `out`'s length.
pub(crate) fn words_of<const N: usize>(
    out: &mut [u8],
    spans: [&[u8]; N],
    f: impl Fn([u64; N]) -> u64,
) {
    let n = out.len();
    let spans = spans.map(|s| &s[..n]);
    let word = |c: &[u8]| u64::from_le_bytes(c.try_into().expect("eight bytes"));
    let mut words = out.chunks_exact_mut(8);
    let mut ins = spans.map(|s| s.chunks_exact(8));
    for o in &mut words {
        let w = ins
            .each_mut()
            .map(|c| word(c.next().expect("as many words as the output")));
        o.copy_from_slice(&f(w).to_le_bytes());
    }
    let done = n - n % 8;
    for (k, o) in words.into_remainder().iter_mut().enumerate() {
        *o = f(spans.map(|s| u64::from(s[done + k]))) as u8;
    }
}

/// `out[k] = f(out[k], other[k])` for a byte-wise `f` (no bit of one byte
/// reaches another's low bit), eight entries to a 64-bit word, then one by
/// one, as [`words_of`] does for an output that is not also an input.
pub(crate) fn bytewise(out: &mut [u8], other: &[u8], f: impl Fn(u64, u64) -> u64) {
    let word = |c: &[u8]| u64::from_le_bytes(c.try_into().expect("eight bytes"));
    let (mut wo, mut wt) = (out.chunks_exact_mut(8), other.chunks_exact(8));
    for (o, t) in (&mut wo).zip(&mut wt) {
        o.copy_from_slice(&f(word(o), word(t)).to_le_bytes());
    }
    for (o, &t) in wo.into_remainder().iter_mut().zip(wt.remainder()) {
        *o = f(u64::from(*o), u64::from(t)) as u8;
    }
}
