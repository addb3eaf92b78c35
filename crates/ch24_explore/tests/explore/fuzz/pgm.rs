//! PGM maps, P2 and P5, 8- and 16-bit: a valid one is read as a belief whose
//! log odds say, pixel by pixel, occupied, free or unknown; each mutation kind
//! is refused with the message that names the header field or the pixel.

use crate::common::{check, Tally};
use ch24_explore::explore::{belief_from_pgm, trinary, Trinary};
use ch24_explore::rng::SeededRng;
use proptest::prelude::*;

/// A PGM as its parts, so that a mutation can break one.
#[derive(Clone, Debug)]
struct Pgm {
    plain: bool,
    width: usize,
    height: usize,
    maxval: usize,
    pixels: Vec<usize>,
}

impl Pgm {
    fn valid(seed: u64) -> Self {
        let mut rng = SeededRng::new(seed);
        let maxval = [1, 2, 100, 254, 255, 256, 1000, 65535][rng.below(8) as usize];
        let (width, height) = (1 + rng.below(16) as usize, 1 + rng.below(16) as usize);
        let pixels = (0..width * height)
            .map(|_| rng.below(maxval as u64 + 1) as usize)
            .collect();
        Self {
            plain: rng.below(2) == 0,
            width,
            height,
            maxval,
            pixels,
        }
    }

    fn bytes(&self, header: [&str; 4]) -> Vec<u8> {
        let mut out = format!(
            "{}\n# a comment\n{} {}\n{}\n",
            header[0], header[1], header[2], header[3]
        )
        .into_bytes();
        for &v in &self.pixels {
            if self.plain {
                out.extend(format!("{v} ").bytes());
            } else if self.maxval > 255 {
                out.extend([(v >> 8) as u8, v as u8]);
            } else {
                out.push(v as u8);
            }
        }
        out
    }

    fn encode(&self) -> Vec<u8> {
        let (w, h, m) = (
            self.width.to_string(),
            self.height.to_string(),
            self.maxval.to_string(),
        );
        self.bytes([if self.plain { "P2" } else { "P5" }, &w, &h, &m])
    }
}

/// The PGM mutation kinds.
const PGM_MUTATIONS: [&str; 6] = [
    "a magic that is not P2 or P5",
    "a side out of range",
    "a maxval out of range",
    "a header field not a whole number",
    "a pixel above maxval",
    "a raster cut short",
];

fn mutate_pgm(pgm: &Pgm, kind: &str, rng: &mut SeededRng) -> (Vec<u8>, String) {
    let mut p = pgm.clone();
    let (w, h, m) = (
        p.width.to_string(),
        p.height.to_string(),
        p.maxval.to_string(),
    );
    let magic = if p.plain { "P2" } else { "P5" };
    let n = p.width * p.height;
    match kind {
        "a magic that is not P2 or P5" => {
            let bad = ["P6", "P3", "p2", "PX"][rng.below(4) as usize];
            let message = format!("not a PGM: magic {bad:?}, expected \"P2\" or \"P5\"");
            (p.bytes([bad, &w, &h, &m]), message)
        }
        "a side out of range" => {
            let bad = ["0", "4097"][rng.below(2) as usize];
            let (header, (bw, bh)) = if rng.below(2) == 0 {
                ([magic, bad, &h, &m], (bad, h.as_str()))
            } else {
                ([magic, &w, bad, &m], (w.as_str(), bad))
            };
            (
                p.bytes(header),
                format!("PGM size {bw} × {bh} is outside 1..=4096"),
            )
        }
        "a maxval out of range" => {
            let bad = ["0", "65536"][rng.below(2) as usize];
            (
                p.bytes([magic, &w, &h, bad]),
                format!("PGM maxval {bad} is outside 1..=65535"),
            )
        }
        "a header field not a whole number" => {
            let bad = ["-3", "1.5", "w", "0x10"][rng.below(4) as usize];
            let (header, name) = match rng.below(3) {
                0 => ([magic, bad, &h, &m], "width"),
                1 => ([magic, &w, bad, &m], "height"),
                _ => ([magic, &w, &h, bad], "maxval"),
            };
            (
                p.bytes(header),
                format!("PGM {name} {bad:?} is not a whole number"),
            )
        }
        "a pixel above maxval" => {
            // A binary raster cannot exceed 255 (or 65535): lower maxval instead.
            let limit = if p.plain {
                p.maxval
            } else {
                p.maxval.min(if p.maxval > 255 { 65534 } else { 254 })
            };
            let k = rng.below(n as u64) as usize;
            p.pixels[k] = limit + 1;
            p.maxval = limit;
            let first = p.pixels.iter().position(|&v| v > limit).unwrap();
            let message = if p.plain {
                format!(
                    "P2 pixel #{first} \"{}\" is not a number in 0..={limit}",
                    p.pixels[first]
                )
            } else {
                format!(
                    "P5 pixel #{first} value {} exceeds maxval {limit}",
                    p.pixels[first]
                )
            };
            (p.encode(), message)
        }
        "a raster cut short" => {
            let keep = rng.below(n as u64) as usize;
            p.pixels.truncate(keep);
            let message = if p.plain {
                format!("P2 data ends after {keep} of {n} pixels")
            } else {
                let bpp = if p.maxval > 255 { 2 } else { 1 };
                let (w, h) = (p.width, p.height);
                format!(
                    "P5 raster has {} bytes, {} needed for {w} × {h}",
                    keep * bpp,
                    n * bpp
                )
            };
            (p.encode(), message)
        }
        other => unreachable!("no mutation {other}"),
    }
}

#[test]
fn pgm_maps_are_read_when_valid_and_refused_with_what_is_wrong() {
    let tally = Tally::default();
    check(
        128,
        (any::<u64>(), any::<u64>()),
        |(seed, mutation_seed)| {
            let pgm = Pgm::valid(seed);
            let grid = belief_from_pgm(&pgm.encode(), 0.05);
            prop_assert!(
                tally.count("valid", grid.is_ok()),
                "{:?}\n{pgm:?}",
                grid.err()
            );
            let grid = grid.unwrap();
            prop_assert_eq!((grid.width(), grid.height()), (pgm.width, pgm.height));
            // Each pixel, scaled to 0..=255, is occupied, free or unknown, and its
            // log odds say which.
            let clamp = grid.clamp();
            for (i, &v) in pgm.pixels.iter().enumerate() {
                let scaled = ((v * 255 + pgm.maxval / 2) / pgm.maxval) as u8;
                let want = match trinary(scaled) {
                    Trinary::Occupied => clamp,
                    Trinary::Free => -clamp,
                    Trinary::Unknown => 0.0,
                };
                prop_assert_eq!(grid.log_odds()[i], want, "pixel {} = {}", i, v);
            }
            let mut rng = SeededRng::new(mutation_seed);
            for kind in PGM_MUTATIONS {
                let (bytes, message) = mutate_pgm(&pgm, kind, &mut rng);
                let e = tally.refused(kind, belief_from_pgm(&bytes, 0.05), &pgm)?;
                prop_assert_eq!(e.message, message, "{}", kind);
            }
            Ok(())
        },
    );
    tally.assert_paths(&PGM_MUTATIONS);
}
