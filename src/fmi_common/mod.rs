//! What the FMI 2.0 ([`crate::fmi`]) and FMI 3.0 ([`crate::fmi3`]) C layers share, written
//! once: the instance (life cycle, variable access by the generated variable table, input
//! policy, stepping), the common part of the state machine, the FMU state and its
//! serialization, logging with categories, and the guards every exported function runs in
//! (`catch_unwind`, pointer checks). It knows models only through [`crate::model::Model`] and
//! nothing of physics; each C layer adds only its API's signatures and rules.

pub mod arrays;
pub mod fmu_state;
pub mod guard;
pub mod instance;
pub mod logger;
pub mod registry;
pub mod state_machine;
pub mod status;

#[cfg(test)]
mod tests;
#[cfg(test)]
mod tunable_tests;
