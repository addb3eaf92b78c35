//! A stored scan recast from another pose: when the graph moves a node, each
//! beam keeps its bearing and range and is drawn again from the node's new
//! estimate.

use crate::explore::{Beam, OccGrid, Pose, Scan};

/// A beam's bearing, and its cosine and sine.
#[derive(Clone, Copy, Debug)]
pub(super) struct Direction {
    bearing: f64,
    cos: f64,
    sin: f64,
}

pub(super) fn directions(beams: &[Beam]) -> Vec<Direction> {
    beams
        .iter()
        .map(|b| Direction {
            bearing: b.bearing,
            cos: libm::cos(b.bearing),
            sin: libm::sin(b.bearing),
        })
        .collect()
}

pub(super) fn same_bearings(dirs: &[Direction], beams: &[Beam]) -> bool {
    dirs.len() == beams.len()
        && dirs
            .iter()
            .zip(beams)
            .all(|(d, b)| d.bearing.to_bits() == b.bearing.to_bits())
}

/// The scan of `beams` measured at `at`: each beam's line is recast from
/// `at`, its direction the heading's rotation of the bearing's, taken from
/// `table` if it holds the beams' bearings (else computed here).
pub(super) fn recast(
    grid: &OccGrid,
    at: &Pose,
    max_range: f64,
    beams: &[Beam],
    table: &[Direction],
) -> Scan {
    let own;
    let dirs = if same_bearings(table, beams) {
        table
    } else {
        own = directions(beams);
        &own
    };
    let (c, s) = (libm::cos(at.heading), libm::sin(at.heading));
    let beams = beams
        .iter()
        .zip(dirs)
        .map(|(b, d)| Beam {
            far: grid.world_to_cell([
                at.x + max_range * (c * d.cos - s * d.sin),
                at.y + max_range * (s * d.cos + c * d.sin),
            ]),
            ..*b
        })
        .collect();
    Scan {
        pose: *at,
        max_range,
        beams,
    }
}
