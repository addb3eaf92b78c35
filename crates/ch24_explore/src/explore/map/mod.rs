//! The map: the log-odds occupancy grid the robot believes in, the true world
//! it drives in (floorplans and ROS map images), and the lines a beam follows.

mod cells;
mod clearance;
mod grid;
mod lines;
mod map_error;
mod pgm;
#[cfg(test)]
pub(crate) mod sketch;
mod world;

pub use self::cells::{binary_entropy, log_odds_of, probability, CellClass, ClassThresholds};
use self::clearance::clearance;
pub use self::grid::{OccGrid, LOG_ODDS_CLAMP, NEIGHBOURS8, RESOLUTION};
pub use self::lines::{bresenham, Bresenham};
use self::map_error::check_resolution;
pub use self::map_error::MapError;
pub use self::pgm::{belief_from_pgm, parse_pgm, trinary, Pgm, Trinary};
pub use self::world::{World, APARTMENT, APARTMENT_WINDOWS, MAX_SIDE};
