//! Rigid-body rotational networks with ideal gear constraints, spring-damper couplings and
//! friction elements that stick and slip (after the Modelica `Rotational` library: bodies,
//! ideal gears, and clutches whose stuck torque is a constraint reaction of the whole system).

pub mod network;
pub mod operators;
pub mod slots;
pub mod solver;

pub use network::{Coupling, FrictionElement, Network, Node};
pub use solver::{FrictionMode, NetworkState, StepInputs, StepResult, Workspace};

#[cfg(test)]
mod tests;
