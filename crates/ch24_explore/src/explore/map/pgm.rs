//! ROS map_server's PGM maps (P2 and P5), read as map_server reads them: the
//! trinary classification of a pixel, and a belief grid built from it.

use crate::explore::map::check_resolution;
use crate::explore::{MapError, OccGrid, MAX_SIDE};

/// A decoded greyscale image, values scaled to 0..=255.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Pgm {
    pub width: usize,
    pub height: usize,
    pub pixels: Vec<u8>,
}

/// ROS map_server's trinary reading of a pixel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Trinary {
    Occupied,
    Free,
    Unknown,
}

/// map_server's defaults (negate = 0): occupancy = (255 − v) / 255, occupied
/// above 0.65, free below 0.196, unknown between. So 0 is occupied, 254 free
/// and 205 unknown, the three values `map_saver` writes.
pub fn trinary(v: u8) -> Trinary {
    let occ = f64::from(255 - v) / 255.0;
    if occ > 0.65 {
        Trinary::Occupied
    } else if occ < 0.196 {
        Trinary::Free
    } else {
        Trinary::Unknown
    }
}

/// Parses a PGM image, P2 (plain) or P5 (binary, 8- or 16-bit).
pub fn parse_pgm(bytes: &[u8]) -> Result<Pgm, MapError> {
    if bytes.is_empty() {
        return Err(MapError::new("the PGM file is empty"));
    }
    let mut pos = 0usize;
    let magic = next_token(bytes, &mut pos).ok_or_else(|| MapError::new("missing PGM magic"))?;
    let plain = match magic {
        b"P2" => true,
        b"P5" => false,
        other => {
            return Err(MapError::new(format!(
                "not a PGM: magic {:?}, expected \"P2\" or \"P5\"",
                String::from_utf8_lossy(other)
            )))
        }
    };
    let mut header = |name: &str| -> Result<usize, MapError> {
        let tok = next_token(bytes, &mut pos)
            .ok_or_else(|| MapError::new(format!("PGM header ends before the {name}")))?;
        std::str::from_utf8(tok)
            .ok()
            .and_then(|s| s.parse::<usize>().ok())
            .ok_or_else(|| {
                MapError::new(format!(
                    "PGM {name} {:?} is not a whole number",
                    String::from_utf8_lossy(tok)
                ))
            })
    };
    let width = header("width")?;
    let height = header("height")?;
    let maxval = header("maxval")?;
    if width == 0 || height == 0 || width > MAX_SIDE || height > MAX_SIDE {
        return Err(MapError::new(format!(
            "PGM size {width} × {height} is outside 1..={MAX_SIDE}"
        )));
    }
    if maxval == 0 || maxval > 65535 {
        return Err(MapError::new(format!(
            "PGM maxval {maxval} is outside 1..=65535"
        )));
    }
    let n = width * height;
    let scale = |v: usize| -> u8 { ((v * 255 + maxval / 2) / maxval) as u8 };
    let mut pixels = Vec::with_capacity(n);
    if plain {
        for k in 0..n {
            let tok = next_token(bytes, &mut pos)
                .ok_or_else(|| MapError::new(format!("P2 data ends after {k} of {n} pixels")))?;
            let v = std::str::from_utf8(tok)
                .ok()
                .and_then(|s| s.parse::<usize>().ok())
                .filter(|&v| v <= maxval)
                .ok_or_else(|| {
                    MapError::new(format!(
                        "P2 pixel #{k} {:?} is not a number in 0..={maxval}",
                        String::from_utf8_lossy(tok)
                    ))
                })?;
            pixels.push(scale(v));
        }
    } else {
        // Exactly one whitespace byte separates the header from the raster.
        pos += 1;
        let bpp = if maxval > 255 { 2 } else { 1 };
        let data = bytes.get(pos..).unwrap_or(&[]);
        if data.len() < n * bpp {
            return Err(MapError::new(format!(
                "P5 raster has {} bytes, {} needed for {width} × {height}",
                data.len(),
                n * bpp
            )));
        }
        for k in 0..n {
            let v = if bpp == 1 {
                usize::from(data[k])
            } else {
                usize::from(data[2 * k]) << 8 | usize::from(data[2 * k + 1])
            };
            if v > maxval {
                return Err(MapError::new(format!(
                    "P5 pixel #{k} value {v} exceeds maxval {maxval}"
                )));
            }
            pixels.push(scale(v));
        }
    }
    Ok(Pgm {
        width,
        height,
        pixels,
    })
}

/// Reads a trinary PGM as a *belief*: occupied pixels at the log-odds clamp,
/// free ones at minus the clamp, unknown ones at 0.
pub fn belief_from_pgm(bytes: &[u8], resolution: f64) -> Result<OccGrid, MapError> {
    check_resolution(resolution)?;
    let img = parse_pgm(bytes)?;
    let mut grid = OccGrid::new(img.width, img.height, resolution);
    let clamp = grid.clamp();
    for (i, &v) in img.pixels.iter().enumerate() {
        let l = match trinary(v) {
            Trinary::Occupied => clamp,
            Trinary::Free => -clamp,
            Trinary::Unknown => 0.0,
        };
        grid.set_log_odds(i, l);
    }
    Ok(grid)
}

/// The next whitespace-separated token, skipping `#` comments to end of line.
fn next_token<'a>(bytes: &'a [u8], pos: &mut usize) -> Option<&'a [u8]> {
    loop {
        while *pos < bytes.len() && bytes[*pos].is_ascii_whitespace() {
            *pos += 1;
        }
        if *pos < bytes.len() && bytes[*pos] == b'#' {
            while *pos < bytes.len() && bytes[*pos] != b'\n' {
                *pos += 1;
            }
            continue;
        }
        break;
    }
    if *pos >= bytes.len() {
        return None;
    }
    let start = *pos;
    while *pos < bytes.len() && !bytes[*pos].is_ascii_whitespace() {
        *pos += 1;
    }
    Some(&bytes[start..*pos])
}
