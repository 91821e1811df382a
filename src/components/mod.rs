//! Physical components: plain Rust types in SI units, each testable on its own.

pub mod battery;
pub mod clutch_actuator;
pub mod clutch_drag;
pub mod engine_thermal;
pub mod grade;
pub mod ice;
pub mod iso2631;
pub mod lepelletier;
pub mod mesh_loss;
pub mod motor_generator;
pub mod shift_control;
pub mod shift_monitor;
pub mod speed_trajectory;
pub mod table;
pub mod transmission;
pub mod tyre;
pub mod valve;
pub mod wet_clutch;
