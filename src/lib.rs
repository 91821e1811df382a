//! powertrain-fmu: physical models of a hybrid-vehicle drivetrain, exported as FMI 2.0 and
//! FMI 3.0 co-simulation FMUs (one library exports both APIs).
//!
//! Layers: [`fmi`] (FMI 2.0) and [`fmi3`] (FMI 3.0) are the C ABIs over [`fmi_common`], the
//! FMI life cycle they share; none of them knows anything of physics; [`models`]
//! holds one folder per FMU and knows nothing of C; [`components`] and [`mechanics`] are plain
//! Rust types in SI units.

#![deny(unsafe_op_in_unsafe_fn)]

pub mod components;
pub mod fmi;
pub mod fmi3;
pub mod fmi_common;
pub mod mechanics;
pub mod model;
pub mod models;
pub mod number_text;
pub mod state_audit;
pub mod variables;
