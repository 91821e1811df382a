//! Physical components: plain Rust types in SI units, each testable on its own.

pub mod clutch_actuator;
pub mod lepelletier;
pub mod shift_control;
pub mod shift_monitor;
pub mod table;
pub mod transmission;
pub mod valve;
pub mod wet_clutch;
