//! A digest of a run's state, equal on every target for the same seed.
//!
//! FNV-1a, 64-bit, over little-endian bytes. Floating-point values enter as the
//! bytes of `f64::to_bits`, so two runs agree only if every bit of every value
//! agrees: that is the claim the widgets make ("the page is the native run").
//!
//! Two values need care. `-0.0` and `0.0` compare equal but have different bits,
//! and which one an expression yields can depend on harmless reorderings, so
//! `-0.0` is folded as `0.0`. NaN has many bit patterns and never belongs in a
//! result; folding one poisons the digest, and [`Digest::finish`] reports where.

use std::fmt;

const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
const FNV_PRIME: u64 = 0x0000_0100_0000_01b3;

/// Folds values into an FNV-1a 64 hash.
#[derive(Clone, Debug)]
pub struct Digest {
    hash: u64,
    count: u64,
    first_nan: Option<u64>,
}

/// A NaN reached the digest: the run produced a value that is not a number.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct NanInDigest {
    /// How many values had been folded before the NaN.
    pub position: u64,
}

impl fmt::Display for NanInDigest {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "NaN folded into a digest at value #{}", self.position)
    }
}

impl std::error::Error for NanInDigest {}

impl Default for Digest {
    fn default() -> Self {
        Self::new()
    }
}

impl Digest {
    pub fn new() -> Self {
        Self {
            hash: FNV_OFFSET,
            count: 0,
            first_nan: None,
        }
    }

    fn bytes(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.hash ^= u64::from(b);
            self.hash = self.hash.wrapping_mul(FNV_PRIME);
        }
        self.count += 1;
    }

    pub fn u64(&mut self, x: u64) -> &mut Self {
        self.bytes(&x.to_le_bytes());
        self
    }

    pub fn usize(&mut self, x: usize) -> &mut Self {
        // Widened so that 32- and 64-bit targets fold the same bytes.
        self.u64(x as u64)
    }

    pub fn bool(&mut self, x: bool) -> &mut Self {
        self.bytes(&[u8::from(x)]);
        self
    }

    pub fn str(&mut self, s: &str) -> &mut Self {
        self.usize(s.len());
        self.bytes(s.as_bytes());
        self
    }

    pub fn f64(&mut self, x: f64) -> &mut Self {
        if x.is_nan() {
            self.first_nan.get_or_insert(self.count);
        }
        let canonical = if x == 0.0 { 0.0f64 } else { x };
        self.bytes(&canonical.to_bits().to_le_bytes());
        self
    }

    pub fn f64s(&mut self, xs: &[f64]) -> &mut Self {
        self.usize(xs.len());
        for &x in xs {
            self.f64(x);
        }
        self
    }

    /// The hash, or the position of the first NaN if one was folded.
    pub fn finish(&self) -> Result<u64, NanInDigest> {
        match self.first_nan {
            Some(position) => Err(NanInDigest { position }),
            None => Ok(self.hash),
        }
    }

    /// The hash as 16 lower-case hex digits, the form the golden files,
    /// the examples' JSON and the widgets all print.
    pub fn hex(&self) -> Result<String, NanInDigest> {
        self.finish().map(to_hex)
    }
}

pub fn to_hex(hash: u64) -> String {
    format!("{hash:016x}")
}

/// The longest reference walk; longer requests are cut to this many steps.
pub const REFERENCE_WALK_MAX_STEPS: usize = 1_000_000;

/// The harness's own seeded run: a random walk that exercises each known trap
/// (the generator, `libm`'s transcendental functions, nalgebra's products and
/// Cholesky at a size where a runtime-dispatched kernel would kick in). Its
/// digest is in `tests/golden/foundation.txt` and is checked on every target.
pub fn reference_walk(seed: u64, steps: usize) -> Result<String, NanInDigest> {
    use nalgebra::DMatrix;
    // A walk longer than a page would ever ask for is cut, not left to run for minutes.
    let steps = steps.min(REFERENCE_WALK_MAX_STEPS);
    let mut rng = crate::rng::SeededRng::new(seed);
    let mut d = Digest::new();
    let (mut x, mut y, mut heading) = (0.0f64, 0.0f64, 0.0f64);
    for _ in 0..steps {
        heading += rng.normal(0.3);
        let step = rng.range(0.1, 0.5);
        x += step * libm::cos(heading);
        y += step * libm::sin(heading);
        d.f64(x)
            .f64(y)
            .f64(libm::atan2(y, x))
            .f64(libm::exp(-libm::hypot(x, y)));
    }
    let a = DMatrix::from_fn(12, 12, |_, _| rng.range(-1.0, 1.0));
    let spd = &a * a.transpose() + DMatrix::identity(12, 12);
    let l = spd
        .clone()
        .cholesky()
        .expect("A·Aᵀ + I is positive definite")
        .l();
    let log_det: f64 = l.diagonal().iter().map(|v| 2.0 * libm::log(*v)).sum();
    d.f64s(spd.as_slice()).f64(log_det);
    d.hex()
}

/// Reads a golden file of `name digest` lines (`#` starts a comment), as the
/// native and wasm tests both do. The files live in `tests/golden/` at the root.
#[doc(hidden)]
pub fn parse_golden(text: &str) -> Vec<(String, String)> {
    text.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .filter_map(|l| {
            let (name, hex) = l.rsplit_once(char::is_whitespace)?;
            Some((name.trim().to_string(), hex.to_string()))
        })
        .collect()
}

#[cfg(test)]
pub(crate) fn golden(file: &str) -> Vec<(String, String)> {
    let path = format!("{}/../../tests/golden/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let entries = parse_golden(&text);
    assert!(!entries.is_empty(), "{path} has no digests");
    entries
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reference_walk_matches_golden_file() {
        for (name, expected) in golden("foundation.txt") {
            let (seed, steps) = parse_reference_name(&name);
            assert_eq!(reference_walk(seed, steps).unwrap(), expected, "{name}");
        }
    }

    fn parse_reference_name(name: &str) -> (u64, usize) {
        // Names read "reference_walk/seed=S/steps=N".
        let field = |key: &str| -> u64 {
            let part = name
                .split('/')
                .find_map(|p| p.strip_prefix(key))
                .expect(key);
            part.parse().expect("a number")
        };
        (field("seed="), field("steps=") as usize)
    }

    #[test]
    fn empty_digest_is_the_fnv_offset_basis() {
        assert_eq!(Digest::new().finish(), Ok(FNV_OFFSET));
    }

    #[test]
    fn matches_published_fnv1a_vector() {
        // FNV-1a 64 of the single byte "a" is 0xaf63dc4c8601ec8c.
        let mut d = Digest::new();
        d.bytes(b"a");
        assert_eq!(d.finish(), Ok(0xaf63_dc4c_8601_ec8c));
    }

    #[test]
    fn negative_zero_folds_as_zero() {
        let (mut a, mut b) = (Digest::new(), Digest::new());
        a.f64(-0.0);
        b.f64(0.0);
        assert_eq!(a.finish(), b.finish());
    }

    #[test]
    fn nan_is_refused_with_its_position() {
        let mut d = Digest::new();
        d.f64(1.0).f64(f64::NAN).f64(2.0);
        assert_eq!(d.finish(), Err(NanInDigest { position: 1 }));
    }

    #[test]
    fn one_bit_of_difference_changes_the_digest() {
        let (mut a, mut b) = (Digest::new(), Digest::new());
        a.f64(0.1);
        b.f64(f64::from_bits(0.1f64.to_bits() + 1));
        assert_ne!(a.finish(), b.finish());
    }
}
