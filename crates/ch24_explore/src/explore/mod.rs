//! Frontier Chaser: a robot maps an unknown apartment by choosing where to look next
//! (frontiers, expected information gain, the utility `U = w_I·I − w_C·C`), with the
//! ablation table over the three policies and the stopping curve.
//!
//! The parts, in the order the chapter meets them:
//!
//! | part | what it holds |
//! | --- | --- |
//! | [`map`] | the occupancy grid in log odds, cell classes, the true world (floorplans, ROS map images), Bresenham's lines |
//! | [`sensing`] | the robot's pose, the simulated range finder, the inverse sensor model |
//! | [`planning`] | frontiers, the navigation field, expected information gain with the planner's [`SensingParams`], the utility, the policies, the lawnmower |
//! | [`remedies`] | the blacklist, the minimum target distance, the failure modes a run is given |
//! | [`slam`] | localization by a pose graph, and the graph term of the utility |
//! | [`run`] | a run's configuration, the exploration loop ([`Explorer`]), its trace and summary |
//! | [`experiments`] | the ablation table, the stopping curve, SLAM against ideal localization |
//!
//! The plain form of each of the chapter's algorithms is in [`crate::reference`];
//! the tuned inner loops these parts run are in a private `kernels` module, each
//! tied to its reference by a test. Every public name of the parts is also
//! re-exported here, so `ch24_explore::explore::OccGrid` and
//! `ch24_explore::explore::map::OccGrid` are the same type.

pub mod experiments;
mod kernels;
pub mod map;
pub mod planning;
pub mod remedies;
pub mod run;
pub mod sensing;
pub mod slam;

pub use self::experiments::*;
pub use self::map::*;
pub use self::planning::*;
pub use self::remedies::*;
pub use self::run::*;
pub use self::sensing::*;
pub use self::slam::*;
