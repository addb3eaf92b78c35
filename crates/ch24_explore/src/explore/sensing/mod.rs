//! Sensing: where the robot stands, the simulated range finder that scans the
//! true world, and the inverse sensor model that paints a scan into the map.
//!
//! The planner does not use this model. It sees the sensor only through
//! [`SensingParams`](crate::explore::SensingParams): beam count, field of
//! view, range and one reliability number `q`.

mod inverse_model;
mod pose;
mod range_sensor;
mod scratch;

pub use self::inverse_model::{integrate_scan, integrate_scan_into, InverseModel};
pub use self::pose::Pose;
pub(crate) use self::range_sensor::beam_end_memo;
pub use self::range_sensor::{beam_bearing, beam_end, simulate_scan, Beam, RangeSensor, Scan};
pub use self::range_sensor::{
    SENSOR_BEAMS_DEFAULT, SENSOR_BEAMS_MAX, SENSOR_BEAMS_MIN, SENSOR_FOV_DEG_DEFAULT,
    SENSOR_FOV_DEG_MAX, SENSOR_FOV_DEG_MIN, SENSOR_RANGE_DEFAULT, SENSOR_RANGE_MAX,
    SENSOR_RANGE_MIN,
};
pub use self::scratch::ScanScratch;
