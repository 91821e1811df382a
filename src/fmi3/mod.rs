//! The FMI 3.0 co-simulation C layer: the `fmi3*` exports (FMI 3.0.x, sections 2 and 4) over
//! the instance, state machine, FMU state and logging it shares with the FMI 2.0 layer
//! ([`crate::fmi_common`]). Like that layer it knows models only through
//! [`crate::model::Model`] and nothing of physics.
//!
//! What FMI 3.0 adds here: intermediate update (the model's internal steps delivered through
//! the host's `intermediateUpdate` callback, inside `fmi3DoStep`) and early return at the
//! discrete events the models report ([`crate::model::Log::discrete_event`]). Event mode is
//! not offered (`hasEventMode="false"`), nor are clocks, structural parameters or
//! derivatives: those functions exist, as the standard requires, and refuse with a message.

pub mod exports;
pub mod stepping;
pub mod types;
