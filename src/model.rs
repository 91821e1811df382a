//! The contract between the FMI layer and the models.
//!
//! A model is a plain Rust type: it reads its parameters and inputs from [`Values`], advances
//! its physics, and writes its outputs back. It knows nothing of C, value references or the FMI
//! state machine; the FMI layer knows nothing of physics.

use crate::number_text::Num;
use crate::variables::{ModelInfo, RealVar, Values};
use serde::{de::DeserializeOwned, Serialize};
use std::path::Path;

/// Log categories a model may write to (a subset of those declared in every model
/// description).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LogCategory {
    /// Discrete events: lock-up, break-away, shifts, engine starts.
    Events,
    /// Something the user should know, that does not stop the simulation.
    Warning,
}

/// Where a model's messages go (the FMI layer forwards them to the host's logger).
pub trait Log {
    /// Whether messages of this category are wanted, so that a model can skip formatting them.
    fn enabled(&self, category: LogCategory) -> bool;
    fn log(&mut self, category: LogCategory, message: &str);
    /// A discrete event happened in the current step (what [`log_event!`] reports, and an
    /// engine stall): a master may want to synchronise on it (FMI 3.0 early return). Called
    /// whether or not the event's message is wanted.
    fn discrete_event(&mut self) {}
}

/// A log that discards everything: for unit tests and benchmarks that call models directly.
pub struct NoLog;

impl Log for NoLog {
    fn enabled(&self, _: LogCategory) -> bool {
        false
    }
    fn log(&mut self, _: LogCategory, _: &str) {}
}

/// Logs an event only when the category is enabled (the message is not even formatted otherwise).
#[macro_export]
macro_rules! log_event {
    ($log:expr, $($arg:tt)*) => {{
        $log.discrete_event();
        if $log.enabled($crate::model::LogCategory::Events) {
            $log.log($crate::model::LogCategory::Events, &format!($($arg)*));
        }
    }};
}

/// Logs a warning only when warnings are enabled.
#[macro_export]
macro_rules! log_warning {
    ($log:expr, $($arg:tt)*) => {
        if $log.enabled($crate::model::LogCategory::Warning) {
            $log.log($crate::model::LogCategory::Warning, &format!($($arg)*));
        }
    };
}

/// A job that the layer above the models (an FMI layer) does with one model type, chosen at
/// run time: [`crate::models::find`] picks the model by GUID and calls [`ModelVisitor::visit`]
/// with its type, so the models list themselves without knowing what the job is, and the
/// list lives here, below the C layers, not inside one of them.
pub trait ModelVisitor {
    type Output;
    fn visit<M: Model>(self) -> Self::Output;
}

/// A simulation model that can be exported as an FMI 2.0 and an FMI 3.0 co-simulation FMU.
///
/// `Clone` and serde give the FMU state: a clone of the model plus the [`Values`] is everything
/// needed to continue a simulation bit-identically.
pub trait Model: Clone + Send + Serialize + DeserializeOwned + 'static {
    /// The variable table generated from the model description.
    fn info() -> &'static ModelInfo;

    /// Checks the parameters (the FMI layer has already checked each against its declared
    /// range; this checks what single ranges cannot, e.g. a table's breakpoints being strictly
    /// increasing), builds the model in its initial state at `start_time` and writes the
    /// initial outputs. An error names the offending parameter and what is allowed.
    fn initialize(values: &mut Values, start_time: f64, log: &mut dyn Log) -> Result<Self, String>;

    /// [`Model::initialize`] for a model that reads files from the FMU's `resources` folder:
    /// `resources` is that folder, or why the host gave none. Models without resource files
    /// keep this default.
    fn initialize_with_resources(
        values: &mut Values,
        start_time: f64,
        resources: Result<&Path, &str>,
        log: &mut dyn Log,
    ) -> Result<Self, String> {
        let _ = resources;
        Self::initialize(values, start_time, log)
    }

    /// Called in step mode after the FMI layer has written new values of tunable parameters
    /// into `values` (each already checked against its declared range). The model checks what
    /// single ranges cannot and takes the values over for its coming steps, at the moment its
    /// documentation gives (the next step, or the next shift). An error refuses the change:
    /// the FMI layer puts the previous values back, and the model must not have changed.
    /// A model that declares no tunable parameters has nothing to take over (the FMI layer
    /// refuses a change of a fixed parameter before it gets here).
    fn parameters_changed(&mut self, _values: &Values, _log: &mut dyn Log) -> Result<(), String> {
        Ok(())
    }

    /// Checks a model decoded from a serialized FMU state (untrusted bytes) against
    /// `reference`, a model that `initialize` built from the same parameter values: whatever
    /// the parameters fix (dimensions, topology, indices, parameters, the internal step size)
    /// must equal the reference, and what evolves must lie in its range. Before this, the FMI
    /// layer has checked that every float is finite and every length equals the reference's.
    fn check_restored(&self, reference: &Self) -> Result<(), String>;

    /// The model a restored one (`self`, decoded from a serialized state) is checked against
    /// with [`Model::check_restored`]: by default the one [`Model::initialize_with_resources`]
    /// builds from the state's parameters. A model whose state carries data its parameters do
    /// not fix (a table read from a file, which the restoring instance may not have) checks
    /// that data itself here and builds the reference around it.
    fn restore_reference(
        &self,
        values: &mut Values,
        start_time: f64,
        resources: Result<&Path, &str>,
        log: &mut dyn Log,
    ) -> Result<Self, String> {
        Self::initialize_with_resources(values, start_time, resources, log)
    }

    /// Advances from `time` to `time + step` with the inputs in `values` held over the step,
    /// and writes the outputs at the end of the step.
    fn do_step(
        &mut self,
        values: &mut Values,
        time: f64,
        step: f64,
        log: &mut dyn Log,
    ) -> Result<(), String>;
}

/// Most internal sub-steps one `fmi2DoStep` may run. Each sub-step does a bounded amount of
/// work (every iteration inside it has a fixed limit), so this cap bounds the cost of any
/// single call: about 0.2 s for the HybridVehicle on the 2-core CI machine (about 1 µs per
/// sub-step in release). A longer communication step is refused with the largest allowed one.
pub const MAX_SUBSTEPS_PER_CALL: usize = 100_000;

/// Splits a communication step into equal internal sub-steps no longer than `max_step`:
/// returns their number and length, or an error when more than [`MAX_SUBSTEPS_PER_CALL`]
/// would be needed (the message gives the largest allowed step).
pub fn substeps(step: f64, max_step: f64) -> Result<(usize, f64), String> {
    let n = (step / max_step).ceil().max(1.0);
    // NaN (from a zero or non-finite max_step) is refused too.
    if n.is_nan() || n > MAX_SUBSTEPS_PER_CALL as f64 {
        return Err(format!(
            "communicationStepSize = {} s would need {} internal sub-steps of at most maxInternalStep = {} s; \
             at most {MAX_SUBSTEPS_PER_CALL} are allowed per call, so the largest allowed step is {} s",
            Num(step),
            Num(n),
            Num(max_step),
            Num(MAX_SUBSTEPS_PER_CALL as f64 * max_step)
        ));
    }
    let n = n as usize;
    Ok((n, step / n as f64))
}

/// Runs `substep(t_end, h)` for each internal sub-step of a communication step from `time`.
pub fn for_each_substep(
    time: f64,
    step: f64,
    max_step: f64,
    mut substep: impl FnMut(f64, f64),
) -> Result<(), String> {
    let (n, h) = substeps(step, max_step)?;
    for k in 0..n {
        substep(time + (k + 1) as f64 * h, h);
    }
    Ok(())
}

/// For [`Model::check_restored`]: a part of a restored model that must equal the reference.
pub fn same<T: PartialEq>(what: &str, restored: &T, reference: &T) -> Result<(), String> {
    if restored == reference {
        Ok(())
    } else {
        Err(format!(
            "{what} in the state does not match the model built from the state's parameters"
        ))
    }
}

/// For [`Model::check_restored`]: a restored quantity that must lie in `[lo, hi]`.
pub fn within(what: &str, x: f64, lo: f64, hi: f64) -> Result<(), String> {
    if (lo..=hi).contains(&x) {
        Ok(())
    } else {
        Err(format!(
            "{what} = {} in the state is outside [{}, {}]",
            Num(x),
            Num(lo),
            Num(hi)
        ))
    }
}

/// Checks that the named Real inputs are finite. The FMI layer refuses non-finite values
/// already; this keeps a model safe when it is driven directly (tests, benchmarks).
pub fn check_finite(values: &Values, inputs: &[(&str, RealVar)]) -> Result<(), String> {
    for (name, var) in inputs {
        let x = values.real(*var);
        if !x.is_finite() {
            return Err(format!("{name} = {} is not finite", Num(x)));
        }
    }
    Ok(())
}
