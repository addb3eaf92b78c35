//! Where exploration fails, and the remedies: the blacklist of targets that
//! stopped paying, the minimum target distance, and the failure modes a run
//! is given (a sensor window, a map of glass, over-inflation, split regions).

mod blacklist;
mod robustness;

pub(crate) use self::blacklist::near;
pub use self::blacklist::{apply_min_distance, Blacklist, BlacklistRule, Listed};
pub use self::robustness::{Robustness, INFLATION_MAX, SPLIT_CELLS_MAX};
