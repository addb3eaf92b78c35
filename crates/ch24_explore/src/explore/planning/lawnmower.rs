//! The lawnmower: a boustrophedon sweep of the apartment's bounding box,
//! written before the robot sees anything, and the rule that executes it.
//!
//! The script never reads the map; only its *execution* does, because a robot
//! cannot drive through a wall. Execution rule: head for the next waypoint in a
//! straight line while the next cell on that line is mapped free; if that cell
//! is still unknown, hold and rescan facing the lane (at most `max_stall`
//! scans); if it is a wall (or the hold ran out), plan through the known-free
//! map to the reachable cell nearest the waypoint and drive there; if no
//! reachable cell is strictly nearer than where the robot stands, give the
//! waypoint up and take the next one. Distance to the waypoint strictly falls
//! on every leg, so each waypoint is finished or skipped in finitely many steps.

use crate::explore::{bresenham, CellClass, ClassThresholds, Config, NavField, OccGrid, World};

/// The lawnmower's waypoints: horizontal lanes `spacing` rows apart across
/// the bounding box `[x0, x1] × [y0, y1]` (cells), alternating direction,
/// starting at the top-left corner.
pub fn boustrophedon(
    x0: usize,
    y0: usize,
    x1: usize,
    y1: usize,
    spacing: usize,
) -> Vec<(usize, usize)> {
    let spacing = spacing.max(1);
    let mut out = Vec::new();
    let mut y = y0;
    let mut left_to_right = true;
    while y <= y1 {
        if left_to_right {
            out.push((x0, y));
            out.push((x1, y));
        } else {
            out.push((x1, y));
            out.push((x0, y));
        }
        left_to_right = !left_to_right;
        y += spacing;
    }
    out
}

/// The sweep in progress: its waypoints `(x, y)` and the next one.
#[derive(Clone, Debug)]
pub(crate) struct Lawnmower {
    waypoints: Vec<(usize, usize)>,
    next_waypoint: usize,
}

/// The next leg: the waypoint it heads for, and the path from the robot's
/// cell to where the leg ends (both included; one cell for a hold).
pub(crate) struct Leg {
    pub target: [usize; 2],
    pub path: Vec<usize>,
    pub arrival_heading: Option<f64>,
}

impl Lawnmower {
    /// Lanes inside `lane_margin` of the map border, or across the whole map
    /// when it is too small for the margin.
    pub(crate) fn new(world: &World, config: &Config) -> Self {
        let m = config.lane_margin;
        let (w, h) = (world.width(), world.height());
        let waypoints = if w > 2 * m && h > 2 * m {
            boustrophedon(m, m, w - 1 - m, h - 1 - m, config.lane_spacing)
        } else {
            boustrophedon(0, 0, w - 1, h - 1, config.lane_spacing)
        };
        Self {
            waypoints,
            next_waypoint: 0,
        }
    }

    /// The next leg from `cell`, or `None` when the sweep is done.
    pub(crate) fn leg(
        &mut self,
        grid: &OccGrid,
        cell: usize,
        th: &ClassThresholds,
        consecutive_stall: usize,
        max_stall: usize,
    ) -> Option<Leg> {
        while self.next_waypoint < self.waypoints.len() {
            let (wx, wy) = self.waypoints[self.next_waypoint];
            let (x, y) = grid.xy(cell);
            if (x, y) == (wx, wy) {
                self.next_waypoint += 1;
                continue;
            }
            let target = [wx, wy];
            // Straight on, if the next cell of the lane is mapped free.
            let next = bresenham((x as i64, y as i64), (wx as i64, wy as i64))
                .nth(1)
                .expect("distinct ends give at least two cells");
            if free_step(grid, (x as i64, y as i64), next, th) {
                let j = grid.index(next.0 as usize, next.1 as usize);
                return Some(Leg {
                    target,
                    path: vec![cell, j],
                    arrival_heading: None,
                });
            }
            // Not yet known to be free (rather than known to be a wall): hold
            // and rescan facing the lane, for at most `max_stall` scans.
            let ahead_unknown = grid
                .index_checked(next.0, next.1)
                .is_some_and(|j| grid.classify(j, th) == CellClass::Unknown);
            if ahead_unknown && consecutive_stall < max_stall {
                let heading = libm::atan2(wy as f64 - y as f64, wx as f64 - x as f64);
                return Some(Leg {
                    target,
                    path: vec![cell],
                    arrival_heading: Some(heading),
                });
            }
            // Blocked: plan round through the known map.
            let nav = NavField::new(grid, cell, th, 0);
            let d2 = |i: usize| {
                let (cx, cy) = grid.xy(i);
                let (dx, dy) = (cx as i64 - wx as i64, cy as i64 - wy as i64);
                dx * dx + dy * dy
            };
            let here = d2(cell);
            let mut best: Option<(i64, f64, usize)> = None;
            for (i, c) in nav.costs().enumerate() {
                if c.is_finite() {
                    let key = (d2(i), c, i);
                    if best.is_none_or(|b| key < b) {
                        best = Some(key);
                    }
                }
            }
            match best {
                Some((dist2, _, i)) if dist2 < here => {
                    return Some(Leg {
                        target,
                        path: nav.path_to(i),
                        arrival_heading: None,
                    });
                }
                _ => {
                    // Nothing reachable is nearer the waypoint: give it up.
                    self.next_waypoint += 1;
                }
            }
        }
        None
    }
}

/// A step to a mapped-free cell; a diagonal one also needs both cells it
/// squeezes between to be free.
fn free_step(grid: &OccGrid, from: (i64, i64), to: (i64, i64), th: &ClassThresholds) -> bool {
    let free = |x: i64, y: i64| {
        grid.index_checked(x, y)
            .is_some_and(|i| grid.classify(i, th) == CellClass::Free)
    };
    if !free(to.0, to.1) {
        return false;
    }
    if from.0 != to.0 && from.1 != to.1 {
        return free(to.0, from.1) && free(from.0, to.1);
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn boustrophedon_alternates_lanes() {
        let w = boustrophedon(3, 3, 76, 56, 8);
        assert_eq!(&w[..4], &[(3, 3), (76, 3), (76, 11), (3, 11)]);
        assert_eq!(w.len(), 14);
    }
}
