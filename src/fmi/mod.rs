//! The FMI 2.0 co-simulation C layer: the `fmi2*` exports and the FMI 2.0 C types. The
//! instance, state machine, FMU state and logging it shares with the FMI 3.0 layer live in
//! [`crate::fmi_common`]; like that, it knows models only through [`crate::model::Model`].

pub mod exports;
pub mod resource_location;
pub mod types;
