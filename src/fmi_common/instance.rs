//! One FMU instance: the life cycle and variable access around a [`Model`] that the FMI 2.0
//! and FMI 3.0 C layers share (FMI 3.0 folds fmi2SetupExperiment into
//! fmi3EnterInitializationMode and names StepComplete "Step Mode"; the rest is the same).
//!
//! Every method checks the state machine and its arguments first and changes nothing when it
//! refuses a call; an error then moves the instance to the Error state (only get, FMU-state,
//! reset and free calls are allowed there).

use super::arrays::ArrayTable;
use super::fmu_state::{self, Snapshot, StateBox, StateHeader, STATE_MAGIC};
use super::logger::{self, Logger};
use super::state_machine::{Call, FmiState};
use super::status::Status;
use crate::model::{Log, LogCategory, Model, NoLog};
use crate::number_text::Num;
use crate::state_audit::audit;
use crate::variables::{Causality, ModelInfo, Values, VarType, Variability, VariableInfo};
use std::ffi::c_void;
use std::path::PathBuf;

/// Result of the checked part of a call: `Err` is logged and moves the instance to Error.
pub type CallResult = Result<Status, String>;

/// The C API an instance was made through. Its FMU states carry it: a state of one API is
/// refused by an instance of the other (their model descriptions, GUID and instantiation
/// token, differ).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    Fmi2,
    Fmi3,
}

impl Interface {
    pub fn name(self) -> &'static str {
        match self {
            Interface::Fmi2 => "FMI 2.0",
            Interface::Fmi3 => "FMI 3.0",
        }
    }

    /// The prefix of its C functions' names, for messages.
    pub fn prefix(self) -> &'static str {
        match self {
            Interface::Fmi2 => "fmi2",
            Interface::Fmi3 => "fmi3",
        }
    }

    /// The identity of model `info` under this API: the GUID (FMI 2.0) or the instantiation
    /// token (FMI 3.0), both derived from the same source description.
    pub fn identity(self, info: &ModelInfo) -> &'static str {
        match self {
            Interface::Fmi2 => info.guid,
            Interface::Fmi3 => info.instantiation_token,
        }
    }
}

/// How one communication step is split for an FMI 3.0 master that wants the internal steps
/// (intermediate update) or an early return at events: `n` internal steps of `h`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepPlan {
    pub time: f64,
    pub step: f64,
    pub n: usize,
    pub h: f64,
}

impl StepPlan {
    /// The time at the end of internal step `k` (0-based): the grid `time + (k+1)·h`, and
    /// exactly `time + step` at the last one, as a whole step ends.
    pub fn end_of(&self, k: usize) -> f64 {
        if k + 1 == self.n {
            self.time + self.step
        } else {
            self.time + (k + 1) as f64 * self.h
        }
    }
}

/// What one internal step reports.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SubstepResult {
    pub status: Status,
    /// A discrete event happened in it (the model logged one, see [`crate::model::Log`]).
    pub event: bool,
}

/// The type-erased instance the C functions talk to.
pub trait Component: Send {
    fn logger(&self) -> &Logger;
    fn logger_mut(&mut self) -> &mut Logger;
    fn state(&self) -> FmiState;
    /// Records a failure: logs it and moves to Error (or Fatal).
    fn fail(&mut self, function: &str, message: &str, fatal: bool) -> Status;
    fn check(&self, call: Call) -> Result<(), String>;

    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> CallResult;
    fn enter_initialization_mode(&mut self) -> CallResult;
    fn exit_initialization_mode(&mut self) -> CallResult;
    fn terminate(&mut self) -> CallResult;
    fn reset(&mut self) -> CallResult;
    fn get_real(&self, vr: &[u32], out: &mut [f64]) -> CallResult;
    fn get_integer(&self, vr: &[u32], out: &mut [i32]) -> CallResult;
    fn get_boolean(&self, vr: &[u32], out: &mut [i32]) -> CallResult;
    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> CallResult;
    fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> CallResult;
    fn set_boolean(&mut self, vr: &[u32], values: &[i32]) -> CallResult;
    /// Variables of a type no model has (String; FMI 3.0's Float32, Int8, ..., Binary): any
    /// value reference is unknown, or a variable of another type.
    fn check_no_variables_of(&self, vr: &[u32], type_name: &str) -> CallResult;
    /// The FMI 3.0 arrays of the model (value references → the scalars they stand for).
    fn fmi3_arrays(&self) -> &ArrayTable;
    /// Whether the model has internal steps ([`Component::plan_step`] can split a step).
    fn splits_steps(&self) -> bool;
    fn do_step(&mut self, time: f64, step: f64, no_prior_state: bool) -> CallResult;
    /// Checks a communication step as `do_step` does and splits it into the model's internal
    /// steps (one step if the model has no `maxInternalStep`).
    fn plan_step(&self, time: f64, step: f64) -> Result<StepPlan, String>;
    /// Runs internal step `k` of `plan`: the same model call, on the same internal step, as
    /// inside a whole `do_step` (so the results are the same bits); afterwards the outputs
    /// and the time are those at [`StepPlan::end_of`]`(k)`.
    fn do_substep(&mut self, plan: &StepPlan, k: usize) -> Result<SubstepResult, String>;
    fn time(&self) -> f64;
    fn last_successful_time(&self) -> f64;

    /// Stores a snapshot in `reuse` (a state of ours) or in a new allocation; returns it.
    ///
    /// # Safety
    /// `reuse` must be null or a pointer returned by `get_fmu_state`/`deserialize_fmu_state`.
    unsafe fn get_fmu_state(&self, reuse: *mut c_void) -> Result<*mut c_void, String>;
    /// # Safety
    /// `state` must be null or a pointer returned by `get_fmu_state`/`deserialize_fmu_state`
    /// of an instance of this library that has not been freed.
    unsafe fn set_fmu_state(&mut self, state: *mut c_void) -> CallResult;
    /// # Safety
    /// As for `set_fmu_state`.
    unsafe fn free_fmu_state(&self, state: *mut c_void) -> CallResult;
    /// # Safety
    /// As for `set_fmu_state`.
    unsafe fn serialize_fmu_state(&self, state: *mut c_void) -> Result<Vec<u8>, String>;
    fn deserialize_fmu_state(&self, bytes: &[u8]) -> Result<*mut c_void, String>;
}

pub struct Instance<M: Model> {
    logger: Logger,
    interface: Interface,
    /// Value index of the model's `maxInternalStep` parameter, if it has one: the internal
    /// step [`Component::plan_step`] splits a communication step into.
    max_internal_step: Option<usize>,
    state: FmiState,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    last_successful_time: f64,
    values: Values,
    model: Option<M>,
    /// The unzipped FMU's resources folder, or why it is unknown (given at instantiation).
    resources: Result<PathBuf, String>,
    /// Input policy: whether each Real / Integer input (by value index) is being clamped to
    /// its range, so that an excursion is logged once, at its start; and how many are.
    clamped_real: Vec<bool>,
    clamped_integer: Vec<bool>,
    n_clamped: usize,
    /// Value indices of the Real outputs, checked to be finite after every step.
    real_outputs: Vec<usize>,
    /// The model's FMI 3.0 arrays (empty for an FMI 2.0 instance, which has scalars only).
    arrays: ArrayTable,
}

impl<M: Model> Instance<M> {
    pub fn new(logger: Logger, resources: Result<PathBuf, String>, interface: Interface) -> Self {
        Instance {
            logger,
            interface,
            max_internal_step: M::info()
                .variables
                .iter()
                .find(|v| v.name == "maxInternalStep" && v.var_type == VarType::Real)
                .map(|v| v.index),
            resources,
            state: FmiState::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            last_successful_time: 0.0,
            values: Values::from_start(M::info()),
            model: None,
            clamped_real: vec![false; M::info().n_real],
            clamped_integer: vec![false; M::info().n_integer],
            n_clamped: 0,
            real_outputs: M::info()
                .variables
                .iter()
                .filter(|v| v.var_type == VarType::Real && v.causality == Causality::Output)
                .map(|v| v.index)
                .collect(),
            arrays: match interface {
                Interface::Fmi2 => ArrayTable::default(),
                Interface::Fmi3 => ArrayTable::of(M::info()),
            },
        }
    }

    /// The input policy: a finite input outside its declared range is clamped to the range
    /// (a foreign master cannot avoid rounding, and one bad sample should not end a run);
    /// the call and every step while it stays clamped return fmi2Warning, and the logger says
    /// so once, when the excursion starts. NaN and infinities are refused (by `check_value`),
    /// as are parameters outside their range: a parameter is the user's deliberate choice.
    /// Returns the value to store.
    fn admit(&mut self, v: &VariableInfo, value: f64) -> f64 {
        let clamped = if v.causality == Causality::Input && value.is_finite() {
            value.clamp(v.min.unwrap_or(f64::MIN), v.max.unwrap_or(f64::MAX))
        } else {
            value
        };
        let flags = match v.var_type {
            VarType::Integer => &mut self.clamped_integer,
            _ => &mut self.clamped_real,
        };
        let out = clamped != value;
        if out != flags[v.index] {
            flags[v.index] = out;
            if out {
                self.n_clamped += 1;
                self.logger.warning(&format!(
                    "{} = {} is outside its range {}: clamped to {} while it stays outside (logged once per excursion)",
                    v.name,
                    Num(value),
                    v.range_text(),
                    Num(clamped)
                ));
            } else {
                self.n_clamped -= 1;
            }
        }
        clamped
    }

    fn clear_clamping(&mut self) {
        self.clamped_real.fill(false);
        self.clamped_integer.fill(false);
        self.n_clamped = 0;
    }

    /// The status of a successful call under the input policy.
    fn policy_status(&self) -> Status {
        if self.n_clamped > 0 {
            Status::Warning
        } else {
            Status::Ok
        }
    }

    fn info(&self) -> &'static ModelInfo {
        M::info()
    }

    fn lookup(&self, vr: u32, wanted: VarType) -> Result<&'static VariableInfo, String> {
        let info = self.info();
        let v = info
            .variable(vr)
            .ok_or_else(|| format!("unknown value reference {vr} (model {})", info.model_name))?;
        if v.var_type != wanted {
            return Err(format!(
                "value reference {vr} is {} of type {:?}, not {wanted:?}",
                v.name, v.var_type
            ));
        }
        Ok(v)
    }

    /// Whether variable `v` may be set now, per FMI 2.0 section 2.2.7 (table of setters).
    fn check_settable(&self, v: &VariableInfo) -> Result<(), String> {
        let settable = match (v.causality, self.state) {
            (Causality::Input, _) => true,
            (Causality::Parameter, FmiState::Instantiated | FmiState::InitializationMode) => true,
            (Causality::Parameter, FmiState::StepComplete) => v.variability == Variability::Tunable,
            _ => false,
        };
        if settable {
            Ok(())
        } else if v.causality == Causality::Parameter {
            Err(format!(
                "{} is a fixed parameter: it can only be set before {}ExitInitializationMode \
                 (only tunable parameters can be changed between steps)",
                v.name,
                self.interface.prefix()
            ))
        } else {
            Err(format!(
                "{} has causality {:?} and cannot be set",
                v.name, v.causality
            ))
        }
    }

    /// A copy of the values before a set that changes tunable parameters in step mode (only
    /// parameters can be set then that are tunable; check_settable has refused the rest), so
    /// that [`Self::hand_over_tuned`] can undo the set if the model refuses it.
    fn values_before_tuning(&self, vr: &[u32]) -> Option<Values> {
        let info = self.info();
        let tunes = self.state == FmiState::StepComplete
            && vr.iter().any(|r| {
                info.variable(*r)
                    .is_some_and(|v| v.causality == Causality::Parameter)
            });
        tunes.then(|| self.values.clone())
    }

    /// Hands newly set tunable parameters to the model (FMI 2.0: tunable parameters may change
    /// between steps; the model applies them as each one's description says). A refusal
    /// restores the previous values, so the call has no effect.
    fn hand_over_tuned(&mut self, before: Option<Values>) -> CallResult {
        let Some(before) = before else {
            return Ok(Status::Ok);
        };
        let model = self.model.as_mut().ok_or("no model: not initialized")?;
        let mut log = ModelLog::new(&self.logger);
        match model.parameters_changed(&self.values, &mut log) {
            Ok(()) if log.warnings > 0 => Ok(Status::Warning),
            Ok(()) => Ok(Status::Ok),
            Err(e) => {
                self.values = before;
                Err(format!("{e}; the previous value is kept"))
            }
        }
    }

    /// Checks a value being set: finite always, and within its range for parameters (an
    /// input out of range is clamped instead, see `admit`).
    fn check_set_value(v: &VariableInfo, value: f64) -> Result<(), String> {
        if v.causality == Causality::Input && value.is_finite() {
            return Ok(());
        }
        Self::check_value(v, value)
    }

    fn check_value(v: &VariableInfo, value: f64) -> Result<(), String> {
        if !value.is_finite() {
            return Err(format!(
                "{} = {} is not a finite number",
                v.name,
                Num(value)
            ));
        }
        if !v.in_range(value) {
            return Err(format!(
                "{} = {} is outside its allowed range {}",
                v.name,
                Num(value),
                v.range_text()
            ));
        }
        Ok(())
    }

    /// The checks of a communication step (fmi2DoStep / fmi3DoStep arguments).
    fn check_step(&self, time: f64, step: f64) -> Result<(), String> {
        if !time.is_finite() {
            return Err(format!(
                "currentCommunicationPoint = {} is not finite",
                Num(time)
            ));
        }
        if !(step.is_finite() && step > 0.0) {
            return Err(format!(
                "communicationStepSize = {} must be a positive number",
                Num(step)
            ));
        }
        let tolerance = time_tolerance(self.time, step);
        if (time - self.time).abs() > tolerance {
            return Err(format!(
                "currentCommunicationPoint = {} is not the current time {} of the FMU (allowed mismatch {} s)",
                Num(time),
                Num(self.time),
                Num(tolerance)
            ));
        }
        if let Some(stop) = self.stop_time {
            if time + step > stop + time_tolerance(stop, step) {
                return Err(format!(
                    "the step to {} would pass stopTime = {}",
                    Num(time + step),
                    Num(stop)
                ));
            }
        }
        Ok(())
    }

    fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            state: self.state,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            last_successful_time: self.last_successful_time,
            values: self.values.clone(),
            model: self.model.clone(),
        }
    }

    fn restore(&mut self, s: &Snapshot<M>) {
        self.state = s.state;
        self.time = s.time;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.last_successful_time = s.last_successful_time;
        self.values.clone_from(&s.values);
        self.model.clone_from(&s.model);
    }

    fn header(&self) -> StateHeader {
        StateHeader {
            magic: STATE_MAGIC,
            model_tag: M::info() as *const ModelInfo as usize,
            interface: self.interface as u64 + 1,
        }
    }

    /// Checks that `state` is one of ours, for this model.
    ///
    /// # Safety
    /// `state` must be null or point to at least a readable `StateHeader`.
    unsafe fn as_state_box<'a>(&self, state: *mut c_void) -> Result<&'a mut StateBox<M>, String> {
        if state.is_null() {
            return Err("the FMU state pointer is NULL".into());
        }
        // SAFETY: the caller guarantees a readable header; StateBox is repr(C) with the header
        // first, so reading it is valid for a state of any of our models.
        let header = unsafe { *(state as *const StateHeader) };
        let ours = self.header();
        if header.magic == ours.magic
            && header.model_tag == ours.model_tag
            && header.interface != ours.interface
        {
            return Err(format!(
                "the FMU state was made by an instance of the other FMI version of {}: an {} instance takes only {} states",
                M::info().model_name,
                self.interface.name(),
                self.interface.name()
            ));
        }
        if header != ours {
            return Err(format!(
                "the FMU state was not made by this {} FMU (another model, another loaded copy, or freed)",
                M::info().model_name
            ));
        }
        // SAFETY: the header matches this model's tag, so the allocation is a StateBox<M>.
        Ok(unsafe { &mut *(state as *mut StateBox<M>) })
    }

    /// Checks a snapshot decoded from untrusted bytes before it can become an FMU state: the
    /// life-cycle fields are consistent, every value is finite and every parameter and input
    /// in its range, and the model matches one built by `initialize` from the snapshot's own
    /// parameters (same lengths, same structure, finite floats, dynamic state in range). What
    /// the parameters fix is therefore never taken from the bytes, only compared with them.
    fn validate_snapshot(&self, s: &Snapshot<M>) -> Result<(), String> {
        let info = M::info();
        let v = &s.values;
        if (v.reals.len(), v.integers.len(), v.booleans.len())
            != (info.n_real, info.n_integer, info.n_boolean)
        {
            return Err(format!(
                "it has {} Real, {} Integer and {} Boolean values; model {} has {}, {} and {}",
                v.reals.len(),
                v.integers.len(),
                v.booleans.len(),
                info.model_name,
                info.n_real,
                info.n_integer,
                info.n_boolean
            ));
        }
        let initialized = matches!(s.state, FmiState::StepComplete | FmiState::Terminated);
        let before_init = matches!(
            s.state,
            FmiState::Instantiated | FmiState::InitializationMode
        );
        match (s.state, s.model.is_some()) {
            (FmiState::Fatal, _) => return Err("it is in the Fatal state".into()),
            (_, true) if before_init => {
                return Err(format!("it holds a model in state {:?}", s.state))
            }
            (_, false) if initialized => {
                return Err(format!("it holds no model in state {:?}", s.state))
            }
            _ => {}
        }
        for (what, t) in [
            ("time", s.time),
            ("start time", s.start_time),
            ("last successful time", s.last_successful_time),
            ("stop time", s.stop_time.unwrap_or(s.start_time)),
        ] {
            if !t.is_finite() {
                return Err(format!("its {what} = {} is not finite", Num(t)));
            }
        }
        if s.time < s.start_time || s.stop_time.is_some_and(|stop| stop < s.start_time) {
            return Err("its times are not ordered (start <= time, start <= stop)".into());
        }
        if let Some(x) = v.reals.iter().find(|x| !x.is_finite()) {
            let name = info
                .variables
                .iter()
                .find(|var| {
                    var.var_type == VarType::Real && v.reals[var.index].to_bits() == x.to_bits()
                })
                .map_or("?", |var| var.name);
            return Err(format!("{name} = {} is not finite", Num(*x)));
        }
        Self::check_parameters(v)?;
        let Some(model) = &s.model else {
            return Ok(());
        };
        let mut values = v.clone();
        let resources = self.resources.as_deref().map_err(String::as_str);
        let reference = model
            .restore_reference(&mut values, s.start_time, resources, &mut NoLog)
            .map_err(|e| format!("its parameters do not build a model: {e}"))?;
        let found = audit(model);
        if let Some((path, x)) = found.non_finite {
            return Err(format!("model field {path} = {} is not finite", Num(x)));
        }
        if found.lengths != audit(&reference).lengths {
            return Err(
                "its model's array lengths differ from those of a model with its parameters".into(),
            );
        }
        model.check_restored(&reference)
    }

    /// Checks every parameter against its declared range (values set through fmi2Set were
    /// checked already; this also covers start values and anything restored from a state).
    fn check_parameters(values: &Values) -> Result<(), String> {
        for v in M::info().variables {
            if !matches!(v.causality, Causality::Parameter | Causality::Input) {
                continue;
            }
            let value = match v.var_type {
                VarType::Real => values.reals[v.index],
                VarType::Integer => f64::from(values.integers[v.index]),
                VarType::Boolean => continue,
            };
            Self::check_value(v, value)?;
        }
        Ok(())
    }
}

/// Forwards a model's messages to the host's logger, counting warnings.
struct ModelLog<'a> {
    logger: &'a Logger,
    warnings: usize,
    events: usize,
}

impl<'a> ModelLog<'a> {
    fn new(logger: &'a Logger) -> Self {
        ModelLog {
            logger,
            warnings: 0,
            events: 0,
        }
    }
}

impl Log for ModelLog<'_> {
    fn enabled(&self, category: LogCategory) -> bool {
        match category {
            LogCategory::Events => self.logger.is_enabled(logger::EVENTS),
            LogCategory::Warning => true,
        }
    }
    fn discrete_event(&mut self) {
        self.events += 1;
    }
    fn log(&mut self, category: LogCategory, message: &str) {
        match category {
            LogCategory::Events => self.logger.log(Status::Ok, logger::EVENTS, message),
            LogCategory::Warning => {
                self.warnings += 1;
                self.logger.warning(message);
            }
        }
    }
}

/// Guarantees that no step returns fmi2OK or fmi2Warning with a non-finite output: one pass
/// over the outputs' values (tens of loads and compares per step), the names only on failure.
fn check_finite_outputs(
    info: &ModelInfo,
    values: &Values,
    outputs: &[usize],
) -> Result<(), String> {
    if outputs.iter().all(|&i| values.reals[i].is_finite()) {
        return Ok(());
    }
    let bad = info.variables.iter().find(|v| {
        v.var_type == VarType::Real
            && v.causality == Causality::Output
            && !values.reals[v.index].is_finite()
    });
    Err(match bad {
        Some(v) => format!(
            "the step left the physical range: {} = {} (no finite value; the inputs or the \
             state drove the model outside what it describes)",
            v.name,
            Num(values.reals[v.index])
        ),
        None => "the step left the physical range: a value is not finite".into(),
    })
}

/// How far a communication point may lie from the FMU's time: a millionth of the step (a
/// master that computes its time as n·h instead of summing steps differs by far less), at
/// least 1 ps, plus four units in the last place of the time itself (below that, two times
/// cannot be told apart in a double). Unlike a tolerance relative to the time, it stays
/// meaningful late in a run: at t = 1e12 s it is about 0.5 ms.
fn time_tolerance(time: f64, step: f64) -> f64 {
    let ulp = f64::from_bits(time.abs().to_bits() + 1) - time.abs();
    (1e-6 * step).max(1e-12) + 4.0 * ulp
}

fn check_lengths(vr: &[u32], n: usize) -> Result<(), String> {
    if vr.len() != n {
        return Err(format!("{} value references but {n} values", vr.len()));
    }
    Ok(())
}

impl<M: Model> Component for Instance<M> {
    fn logger(&self) -> &Logger {
        &self.logger
    }
    fn logger_mut(&mut self) -> &mut Logger {
        &mut self.logger
    }
    fn state(&self) -> FmiState {
        self.state
    }

    fn fail(&mut self, function: &str, message: &str, fatal: bool) -> Status {
        if fatal {
            self.logger.log(
                Status::Fatal,
                logger::FATAL,
                &format!("{function}: {message}"),
            );
            self.state = FmiState::Fatal;
            Status::Fatal
        } else {
            self.logger.error(&format!("{function}: {message}"));
            if self.state != FmiState::Fatal {
                self.state = FmiState::Error;
            }
            Status::Error
        }
    }

    fn check(&self, call: Call) -> Result<(), String> {
        call.check(self.state).map_err(|e| match self.interface {
            Interface::Fmi2 => e,
            // FMI 3.0 calls FMI 2.0's StepComplete state "Step Mode".
            Interface::Fmi3 => e.replace("StepComplete", "StepMode"),
        })
    }

    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> CallResult {
        if !start.is_finite() {
            return Err(format!("startTime = {start} is not finite"));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(format!(
                    "stopTime = {stop} must be finite and >= startTime = {start}"
                ));
            }
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return Err(format!("tolerance = {tol} must be a positive number"));
            }
        }
        self.start_time = start;
        self.time = start;
        self.last_successful_time = start;
        self.stop_time = stop;
        Ok(Status::Ok)
    }

    fn enter_initialization_mode(&mut self) -> CallResult {
        self.state = FmiState::InitializationMode;
        Ok(Status::Ok)
    }

    fn exit_initialization_mode(&mut self) -> CallResult {
        Self::check_parameters(&self.values)?;
        let mut log = ModelLog::new(&self.logger);
        let resources = self.resources.as_deref().map_err(String::as_str);
        let model =
            M::initialize_with_resources(&mut self.values, self.start_time, resources, &mut log)?;
        let warned = log.warnings > 0;
        self.model = Some(model);
        self.time = self.start_time;
        self.last_successful_time = self.start_time;
        self.state = FmiState::StepComplete;
        Ok(if warned { Status::Warning } else { Status::Ok })
    }

    fn terminate(&mut self) -> CallResult {
        self.state = FmiState::Terminated;
        Ok(Status::Ok)
    }

    fn reset(&mut self) -> CallResult {
        self.state = FmiState::Instantiated;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.last_successful_time = 0.0;
        self.values = Values::from_start(self.info());
        self.model = None;
        self.clear_clamping();
        Ok(Status::Ok)
    }

    fn get_real(&self, vr: &[u32], out: &mut [f64]) -> CallResult {
        check_lengths(vr, out.len())?;
        for (r, o) in vr.iter().zip(out.iter_mut()) {
            *o = self.values.reals[self.lookup(*r, VarType::Real)?.index];
        }
        Ok(Status::Ok)
    }

    fn get_integer(&self, vr: &[u32], out: &mut [i32]) -> CallResult {
        check_lengths(vr, out.len())?;
        for (r, o) in vr.iter().zip(out.iter_mut()) {
            *o = self.values.integers[self.lookup(*r, VarType::Integer)?.index];
        }
        Ok(Status::Ok)
    }

    fn get_boolean(&self, vr: &[u32], out: &mut [i32]) -> CallResult {
        check_lengths(vr, out.len())?;
        for (r, o) in vr.iter().zip(out.iter_mut()) {
            *o = i32::from(self.values.booleans[self.lookup(*r, VarType::Boolean)?.index]);
        }
        Ok(Status::Ok)
    }

    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> CallResult {
        check_lengths(vr, values.len())?;
        // Check everything before changing anything: a refused call has no effect.
        for (r, x) in vr.iter().zip(values) {
            let v = self.lookup(*r, VarType::Real)?;
            self.check_settable(v)?;
            Self::check_set_value(v, *x)?;
        }
        let before = self.values_before_tuning(vr);
        let mut clamped = false;
        for (r, x) in vr.iter().zip(values) {
            let v = self.lookup(*r, VarType::Real)?;
            let stored = self.admit(v, *x);
            clamped |= stored != *x;
            self.values.reals[v.index] = stored;
        }
        let status = self.hand_over_tuned(before)?;
        Ok(if clamped { Status::Warning } else { status })
    }

    fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> CallResult {
        check_lengths(vr, values.len())?;
        for (r, x) in vr.iter().zip(values) {
            let v = self.lookup(*r, VarType::Integer)?;
            self.check_settable(v)?;
            Self::check_set_value(v, f64::from(*x))?;
        }
        let before = self.values_before_tuning(vr);
        let mut clamped = false;
        for (r, x) in vr.iter().zip(values) {
            let v = self.lookup(*r, VarType::Integer)?;
            // Integer ranges are integers, so the clamped value is exact.
            let stored = self.admit(v, f64::from(*x)) as i32;
            clamped |= stored != *x;
            self.values.integers[v.index] = stored;
        }
        let status = self.hand_over_tuned(before)?;
        Ok(if clamped { Status::Warning } else { status })
    }

    fn set_boolean(&mut self, vr: &[u32], values: &[i32]) -> CallResult {
        check_lengths(vr, values.len())?;
        for r in vr {
            let v = self.lookup(*r, VarType::Boolean)?;
            self.check_settable(v)?;
        }
        let before = self.values_before_tuning(vr);
        for (r, x) in vr.iter().zip(values) {
            let index = self.lookup(*r, VarType::Boolean)?.index;
            self.values.booleans[index] = *x != 0;
        }
        self.hand_over_tuned(before)
    }

    fn fmi3_arrays(&self) -> &ArrayTable {
        &self.arrays
    }

    fn check_no_variables_of(&self, vr: &[u32], type_name: &str) -> CallResult {
        let Some(r) = vr.first() else {
            return Ok(Status::Ok);
        };
        let info = self.info();
        Err(match info.variable(*r) {
            Some(v) => format!(
                "value reference {r} is {} of type {:?}, not {type_name}: model {} has no {type_name} variables",
                v.name, v.var_type, info.model_name
            ),
            None => format!(
                "unknown value reference {r}: model {} has no {type_name} variables",
                info.model_name
            ),
        })
    }

    fn splits_steps(&self) -> bool {
        self.max_internal_step.is_some()
    }

    fn do_step(&mut self, time: f64, step: f64, _no_prior_state: bool) -> CallResult {
        // noSetFMUStatePriorToCurrentPoint needs no action: this FMU keeps no history to drop.
        self.check_step(time, step)?;
        let model = self.model.as_mut().ok_or("no model: not initialized")?;
        let mut log = ModelLog::new(&self.logger);
        model.do_step(&mut self.values, time, step, &mut log)?;
        let warned = log.warnings > 0;
        check_finite_outputs(self.info(), &self.values, &self.real_outputs)?;
        self.time = time + step;
        self.last_successful_time = self.time;
        Ok(if warned {
            Status::Warning
        } else {
            self.policy_status()
        })
    }

    fn plan_step(&self, time: f64, step: f64) -> Result<StepPlan, String> {
        self.check_step(time, step)?;
        let whole = StepPlan {
            time,
            step,
            n: 1,
            h: step,
        };
        let Some(index) = self.max_internal_step else {
            return Ok(whole);
        };
        let max_step = self.values.reals[index];
        let (n, h) = crate::model::substeps(step, max_step)?;
        // Each internal step is handed to the model as a step of its own, which it must run
        // as one internal step, as inside the whole step; if rounding made it two, the step
        // is not split (the master then sees it whole, still correct).
        match crate::model::substeps(h, max_step) {
            Ok((1, _)) => Ok(StepPlan { time, step, n, h }),
            _ => Ok(whole),
        }
    }

    fn do_substep(&mut self, plan: &StepPlan, k: usize) -> Result<SubstepResult, String> {
        let start = if k == 0 {
            plan.time
        } else {
            plan.end_of(k - 1)
        };
        if (start - self.time).abs() > time_tolerance(self.time, plan.h) {
            return Err(format!(
                "internal step {k} starts at {} but the FMU is at {}",
                Num(start),
                Num(self.time)
            ));
        }
        let model = self.model.as_mut().ok_or("no model: not initialized")?;
        let mut log = ModelLog::new(&self.logger);
        model.do_step(&mut self.values, start, plan.h, &mut log)?;
        let (warned, events) = (log.warnings > 0, log.events > 0);
        check_finite_outputs(self.info(), &self.values, &self.real_outputs)?;
        self.time = plan.end_of(k);
        self.last_successful_time = self.time;
        let status = if warned {
            Status::Warning
        } else {
            self.policy_status()
        };
        Ok(SubstepResult {
            status,
            event: events,
        })
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn last_successful_time(&self) -> f64 {
        self.last_successful_time
    }

    unsafe fn get_fmu_state(&self, reuse: *mut c_void) -> Result<*mut c_void, String> {
        if !reuse.is_null() {
            // SAFETY: a non-null *FMUstate on input must be a state returned earlier (FMI 2.0,
            // fmi2GetFMUstate); as_state_box checks that it is ours before using it.
            if let Ok(b) = unsafe { self.as_state_box(reuse) } {
                b.snapshot = self.snapshot();
                return Ok(reuse);
            }
            return Err("*FMUstate is not NULL and not a state of this FMU".into());
        }
        let b = Box::new(StateBox {
            header: self.header(),
            snapshot: self.snapshot(),
        });
        Ok(Box::into_raw(b) as *mut c_void)
    }

    unsafe fn set_fmu_state(&mut self, state: *mut c_void) -> CallResult {
        // SAFETY: forwarded from the caller's contract.
        let b = unsafe { self.as_state_box(state)? };
        let snapshot = b.snapshot.clone();
        self.restore(&snapshot);
        // The restored inputs are the in-range values stored then: no excursion is running.
        self.clear_clamping();
        Ok(Status::Ok)
    }

    unsafe fn free_fmu_state(&self, state: *mut c_void) -> CallResult {
        if state.is_null() {
            return Ok(Status::Ok);
        }
        // SAFETY: forwarded from the caller's contract; checked to be a StateBox<M>.
        let b = unsafe { self.as_state_box(state)? };
        b.header.magic = 0;
        // SAFETY: the pointer came from Box::into_raw of a StateBox<M> (checked above).
        drop(unsafe { Box::from_raw(b as *mut StateBox<M>) });
        Ok(Status::Ok)
    }

    unsafe fn serialize_fmu_state(&self, state: *mut c_void) -> Result<Vec<u8>, String> {
        // SAFETY: forwarded from the caller's contract.
        let b = unsafe { self.as_state_box(state)? };
        fmu_state::serialize(
            &b.snapshot,
            self.interface.identity(M::info()),
            M::info().version,
        )
    }

    fn deserialize_fmu_state(&self, bytes: &[u8]) -> Result<*mut c_void, String> {
        let info = M::info();
        let snapshot: Snapshot<M> =
            fmu_state::deserialize(bytes, self.interface.identity(info), info.version).map_err(
                |e| {
                    let other = match self.interface {
                        Interface::Fmi2 => Interface::Fmi3,
                        Interface::Fmi3 => Interface::Fmi2,
                    };
                    let key = other.identity(info).as_bytes();
                    let head = &bytes[..bytes.len().min(512)];
                    if head.windows(key.len()).any(|w| w == key) {
                        format!(
                            "serialized state refused: it is an {} state of {}; an {} instance restores only {} states (serialize it with the FMU of the same FMI version)",
                            other.name(),
                            info.model_name,
                            self.interface.name(),
                            self.interface.name()
                        )
                    } else {
                        e
                    }
                },
            )?;
        self.validate_snapshot(&snapshot)
            .map_err(|e| format!("serialized state refused: {e}"))?;
        let b = Box::new(StateBox {
            header: self.header(),
            snapshot,
        });
        Ok(Box::into_raw(b) as *mut c_void)
    }
}
