//! Where the robot is and which way it faces.

use serde::Serialize;

use crate::explore::OccGrid;

/// Where the robot is and which way it faces (metres, radians from +x to +y).
///
/// A plain pose on the map, what a scan is cast from and a widget draws; the
/// pose graph's [`Pose2`](crate::dopt::Pose2) is the same three numbers with
/// SE(2)'s composition, and the localization converts between them.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
pub struct Pose {
    pub x: f64,
    pub y: f64,
    pub heading: f64,
}

impl Pose {
    /// Standing at the centre of grid cell `(x, y)`, facing `heading`.
    pub fn at_cell(grid: &OccGrid, (x, y): (usize, usize), heading: f64) -> Self {
        let [x, y] = grid.cell_center(x, y);
        Self { x, y, heading }
    }
}
