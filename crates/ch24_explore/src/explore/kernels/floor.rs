//! The floor of a coordinate as an integer cell, without a library call.

/// `f64::floor(x) as i64`, for every `x` (NaN gives 0; the ends saturate),
/// without the call: the baseline x86-64 has no rounding instruction, so
/// `floor` is a library routine there, and a scan finds a cell for each of its
/// beams. The cast truncates toward zero, which is the floor except for a
/// negative non-integer, one less.
pub(crate) fn floor_i64(x: f64) -> i64 {
    let t = x as i64;
    t.saturating_sub(i64::from(t as f64 > x))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floor_i64_is_the_floor_cast_for_every_value() {
        let mut rng = crate::rng::SeededRng::new(8);
        let specials = [
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.0,
            -1.0,
            -1.5,
            2.5,
            1e-300,
            -1e-300,
            4503599627370495.5,
            -4503599627370495.5,
            9.2e18,
            -9.2e18,
            9.3e18,
            -9.3e18,
            1e300,
            -1e300,
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            i64::MIN as f64,
            i64::MAX as f64,
        ];
        let draws = (0..200_000).map(|k| {
            let bits = rng.next_u64();
            // Every magnitude, then values near the cells the grids use.
            if k % 2 == 0 {
                f64::from_bits(bits)
            } else {
                rng.range(-1e4, 1e4)
            }
        });
        for x in specials.into_iter().chain(draws) {
            assert_eq!(floor_i64(x), f64::floor(x) as i64, "{x:e}");
        }
    }
}
