//! Closed-loop drive-cycle run: the HybridController FMU drives the HybridVehicle FMU along a
//! speed trace, both loaded through the third-party `fmi` crate (0.8) importer.
//!
//! ```text
//! cargo xtask dist
//! cargo run --release --example drive_cycle -- --cycle data/cycles/wltc-class3b.csv \
//!     --params data/vehicles/default-suv.json --out out/wltc
//! ```
//!
//! `cargo xtask run` does both and plots the result with `tools/plot_run.py`.
//!
//! Options (defaults in brackets; relative defaults are relative to the workspace):
//!
//! * `--cycle CSV` [data/cycles/wltc-class3b.csv]: `time_s,speed_kmh` with a header line,
//!   strictly increasing times (1 Hz for the shipped cycles), linearly interpolated.
//! * `--params JSON` [data/vehicles/default-suv.json]: `{"parameters": {name: value}}`, applied
//!   to the vehicle by variable name (Real, Integer or Boolean by the variable's type). An
//!   optional `"controllerParameters": {name: value}` object is applied to the controller the
//!   same way. Unknown names, non-parameters and values of the wrong type are errors.
//! * `--out DIR` [out/<cycle file stem>]: gets `run.csv` and `summary.json`.
//! * `--vehicle FMU`, `--controller FMU` [$POWERTRAIN_FMU_DIR or target/fmu, `HybridVehicle.fmu`
//!   and `HybridController.fmu`].
//! * `--step S` [the controller's DefaultExperiment stepSize, else 0.01]: communication step.
//!   Above [`MAX_TRACKING_STEP`] the run warns that the controller cannot track the cycle.
//! * `--duration S`: stop after S seconds of the cycle instead of at its end; the last step is
//!   shortened to end there.
//! * `--quiet`: no progress lines.
//!
//! # Co-simulation
//!
//! The FMUs are connected by name: every controller output whose name is a vehicle input
//! drives that input, every controller input whose name is a vehicle output reads it, and the
//! controller input `targetSpeed` comes from the cycle (km/h converted to m/s). The run refuses
//! to start if a controller input stays unconnected or a connection joins different types.
//! Both FMUs advance with the same communication step (the vehicle splits it into sub-steps of
//! at most its parameter `maxInternalStep`); each step runs the controller first, with the
//! vehicle outputs from the end of the previous step and the target speed at the start of the
//! step, then the vehicle with the controller outputs just computed (Gauss-Seidel). The
//! initial controller inputs are the vehicle outputs after its initialization.
//!
//! # Outputs
//!
//! `run.csv` has one row every 0.1 s (and at t = 0), in SI units as the FMUs define them:
//! `time` s, `targetSpeed` m/s (the cycle at that time), speeds m/s or rad/s, torques N·m,
//! `fuelMass` kg, `soc` 0..1, powers W, energies J, flags 0/1. `summary.json` holds the figures
//! printed at the end (see [`Summary`]); the methods are spelled out in it and in
//! [`summarize`].
//!
//! # Errors
//!
//! A failed run ends with one line `drive_cycle: error: ...` that names what failed and why:
//! the FMU call and, when an FMU logged an error, that message (the fmi crate's error value
//! says only `Error`; the reason is in the FMU's logger message, kept by [`StderrLog`]).
//!
//! The co-simulation loop is [`run_closed_loop`]; `examples/bench_inprocess.rs` includes this
//! file as a module to time it.

use std::collections::HashMap;
use std::error::Error;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use fmi::fmi2::binding::{fmi2Boolean, fmi2Integer, fmi2ValueReference};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::schema::{Causality, Fmi2ModelDescription, ScalarVariableElement, Variability};
use fmi::traits::FmiImport;
use serde_json::{json, Value as Json};

pub type BoxError = Box<dyn Error>;

/// The controller input fed from the drive cycle.
pub const TARGET_SPEED: &str = "targetSpeed";
/// The longest communication step at which the reference controller tracks the shipped
/// cycles inside the regulation band (±2 km/h, ±1 s), with a margin. Measured with the default
/// SUV, whole cycles: WLTC class 3b 0 s outside the band at 0.05, 0.1 and 0.12 s, 246 s at
/// 0.15 s, 244 s at 0.2 s, 364 s at 1 s; NEDC 0 s outside up to 0.2 s. The driver acts on the
/// target speed once a step and the vehicle answers a step later, so beyond this the loop
/// falls behind the trace (WLTC's steepest accelerations first). A longer step runs, with a
/// warning.
pub const MAX_TRACKING_STEP: f64 = 0.1;

/// Communication step when neither `--step` nor the controller's DefaultExperiment gives one.
pub const DEFAULT_STEP: f64 = 0.01;
/// Interval of the rows of run.csv.
pub const RECORD_INTERVAL: f64 = 0.1;

/// Regulation tolerance on following the trace: ±2 km/h ...
pub const BAND_SPEED_KMH: f64 = 2.0;
/// ... allowing ±1 s of time shift.
pub const BAND_TIME_S: f64 = 1.0;
/// Share of the engine's torque limit that counts as full load in a geared-neutral launch.
const GEARED_NEUTRAL_SHARE: f64 = 0.8;
/// Torque margin (N·m) within which an actuator counts as at its limit.
pub const LIMIT_MARGIN: f64 = 1.0;
/// `hcu.mode` value of an engine start.
pub const MODE_ENGINE_START: i32 = 1;

/// Petrol: kg of CO2 per litre burnt (2.31 kg/l, the usual tank-to-wheel factor for E0 petrol).
pub const CO2_KG_PER_L: f64 = 2.31;
/// Average efficiency of the chain fuel -> engine -> MG (generating) -> battery, used to turn
/// the battery energy difference of a run into fuel (SOC correction). Engine at a shifted load
/// point ~0.34, MG and power electronics ~0.9: 0.3.
pub const FUEL_TO_BATTERY_EFFICIENCY: f64 = 0.3;

// ---------------------------------------------------------------------------------------------
// Drive cycle
// ---------------------------------------------------------------------------------------------

/// A speed trace: strictly increasing times, speeds in km/h, linear in between.
pub struct Cycle {
    pub name: String,
    pub time: Vec<f64>,
    pub speed_kmh: Vec<f64>,
}

impl Cycle {
    /// Reads `time_s,speed_kmh` (a header line, then one sample a line; `#` comments allowed).
    pub fn load(path: &Path) -> Result<Self, BoxError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read the cycle {}: {e}", path.display()))?;
        let name = path
            .file_stem()
            .map_or_else(|| "cycle".to_owned(), |s| s.to_string_lossy().into_owned());
        Self::parse(&name, &text).map_err(|e| format!("{}: {e}", path.display()).into())
    }

    pub fn parse(name: &str, text: &str) -> Result<Self, String> {
        let mut time = Vec::new();
        let mut speed = Vec::new();
        let mut header_seen = false;
        for (i, line) in text.lines().enumerate() {
            let line = line.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let fields: Vec<&str> = line.split(',').map(str::trim).collect();
            if !header_seen {
                header_seen = true;
                if fields.first().is_some_and(|f| f.parse::<f64>().is_err()) {
                    continue; // the header
                }
            }
            if fields.len() < 2 {
                return Err(format!("line {}: expected time_s,speed_kmh", i + 1));
            }
            let parse = |s: &str| -> Result<f64, String> {
                s.parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite())
                    .ok_or_else(|| format!("line {}: {s:?} is not a number", i + 1))
            };
            let (t, v) = (parse(fields[0])?, parse(fields[1])?);
            if time.last().is_some_and(|&last| t <= last) {
                return Err(format!("line {}: time {t} does not increase", i + 1));
            }
            if v < 0.0 {
                return Err(format!("line {}: negative speed {v}", i + 1));
            }
            time.push(t);
            speed.push(v);
        }
        if time.len() < 2 {
            return Err("a cycle needs at least two samples".into());
        }
        Ok(Cycle {
            name: name.to_owned(),
            time,
            speed_kmh: speed,
        })
    }

    pub fn start(&self) -> f64 {
        self.time[0]
    }

    pub fn end(&self) -> f64 {
        self.time[self.time.len() - 1]
    }

    /// Target speed in km/h at time `t` (held constant outside the trace).
    pub fn speed_kmh_at(&self, t: f64) -> f64 {
        let n = self.time.len();
        if t <= self.time[0] {
            return self.speed_kmh[0];
        }
        if t >= self.time[n - 1] {
            return self.speed_kmh[n - 1];
        }
        let i = self.time.partition_point(|&x| x <= t); // 1..n-1: time[i-1] <= t < time[i]
        let (t0, t1) = (self.time[i - 1], self.time[i]);
        let (v0, v1) = (self.speed_kmh[i - 1], self.speed_kmh[i]);
        v0 + (v1 - v0) * (t - t0) / (t1 - t0)
    }

    /// Smallest and largest target speed (km/h) over `[a, b]` (clipped to the trace).
    pub fn range_kmh(&self, a: f64, b: f64) -> (f64, f64) {
        let a = a.max(self.start());
        let b = b.min(self.end()).max(a);
        let (va, vb) = (self.speed_kmh_at(a), self.speed_kmh_at(b));
        let (mut lo, mut hi) = (va.min(vb), va.max(vb));
        let i0 = self.time.partition_point(|&x| x <= a);
        let i1 = self.time.partition_point(|&x| x < b);
        for &v in &self.speed_kmh[i0..i1.max(i0)] {
            lo = lo.min(v);
            hi = hi.max(v);
        }
        (lo, hi)
    }

    /// Distance of the trace in km (trapezoidal rule).
    pub fn distance_km(&self) -> f64 {
        self.time
            .windows(2)
            .zip(self.speed_kmh.windows(2))
            .map(|(t, v)| 0.5 * (v[0] + v[1]) * (t[1] - t[0]))
            .sum::<f64>()
            / 3600.0
    }
}

// ---------------------------------------------------------------------------------------------
// Variables, values and parameter files
// ---------------------------------------------------------------------------------------------

/// The three FMI 2.0 types this runner exchanges.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
}

impl Kind {
    fn of(elem: &ScalarVariableElement) -> Option<Kind> {
        match elem {
            ScalarVariableElement::Real(_) => Some(Kind::Real),
            ScalarVariableElement::Integer(_) => Some(Kind::Integer),
            ScalarVariableElement::Boolean(_) => Some(Kind::Boolean),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Kind::Real => "Real",
            Kind::Integer => "Integer",
            Kind::Boolean => "Boolean",
        }
    }
}

/// A typed value for an FMU variable.
#[derive(Clone, Copy, PartialEq, Debug)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// Variables of one FMU that are read or written together: one fmi2Get/Set call per type.
#[derive(Default)]
pub struct Bank {
    pub names: [Vec<String>; 3],
    vrs: [Vec<fmi2ValueReference>; 3],
    pub reals: Vec<f64>,
    pub ints: Vec<fmi2Integer>,
    pub bools: Vec<fmi2Boolean>,
}

/// Position of a variable in a [`Bank`].
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub struct Slot {
    pub kind: Kind,
    pub index: usize,
}

fn kind_index(kind: Kind) -> usize {
    match kind {
        Kind::Real => 0,
        Kind::Integer => 1,
        Kind::Boolean => 2,
    }
}

impl Bank {
    /// Every Real/Integer/Boolean variable of `md` with the given causality, in XML order.
    pub fn of_causality(md: &Fmi2ModelDescription, causality: Causality) -> Self {
        let mut bank = Bank::default();
        for v in md.get_model_variables() {
            if v.causality == causality {
                if let Some(kind) = Kind::of(&v.elem) {
                    bank.push(&v.name, v.value_reference, kind);
                }
            }
        }
        bank
    }

    pub fn push(&mut self, name: &str, vr: fmi2ValueReference, kind: Kind) -> Slot {
        let k = kind_index(kind);
        self.names[k].push(name.to_owned());
        self.vrs[k].push(vr);
        match kind {
            Kind::Real => self.reals.push(0.0),
            Kind::Integer => self.ints.push(0),
            Kind::Boolean => self.bools.push(0),
        }
        Slot {
            kind,
            index: self.names[k].len() - 1,
        }
    }

    pub fn slot(&self, name: &str) -> Option<Slot> {
        [Kind::Real, Kind::Integer, Kind::Boolean]
            .into_iter()
            .find_map(|kind| {
                self.names[kind_index(kind)]
                    .iter()
                    .position(|n| n == name)
                    .map(|index| Slot { kind, index })
            })
    }

    pub fn len(&self) -> usize {
        self.names.iter().map(Vec::len).sum()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The value in `slot` as a number (booleans 0/1).
    #[inline]
    pub fn get(&self, slot: Slot) -> f64 {
        match slot.kind {
            Kind::Real => self.reals[slot.index],
            Kind::Integer => f64::from(self.ints[slot.index]),
            Kind::Boolean => f64::from(u8::from(self.bools[slot.index] != 0)),
        }
    }

    #[inline]
    pub fn copy_from(&mut self, to: Slot, other: &Bank, from: Slot) {
        debug_assert_eq!(to.kind, from.kind);
        match to.kind {
            Kind::Real => self.reals[to.index] = other.reals[from.index],
            Kind::Integer => self.ints[to.index] = other.ints[from.index],
            Kind::Boolean => self.bools[to.index] = other.bools[from.index],
        }
    }

    /// Reads all variables of the bank from the instance.
    #[inline]
    pub fn read(&mut self, inst: &mut InstanceCS) -> Result<(), BoxError> {
        if !self.reals.is_empty() {
            inst.get_real(&self.vrs[0], &mut self.reals)?;
        }
        if !self.ints.is_empty() {
            inst.get_integer(&self.vrs[1], &mut self.ints)?;
        }
        if !self.bools.is_empty() {
            inst.get_boolean(&self.vrs[2], &mut self.bools)?;
        }
        Ok(())
    }

    /// Writes all variables of the bank to the instance.
    #[inline]
    pub fn write(&self, inst: &mut InstanceCS) -> Result<(), BoxError> {
        if !self.reals.is_empty() {
            inst.set_real(&self.vrs[0], &self.reals)?;
        }
        if !self.ints.is_empty() {
            inst.set_integer(&self.vrs[1], &self.ints)?;
        }
        if !self.bools.is_empty() {
            inst.set_boolean(&self.vrs[2], &self.bools)?;
        }
        Ok(())
    }
}

/// Parameter values for both FMUs, by name, as read from a parameter file.
#[derive(Default, Clone)]
pub struct ParameterFile {
    pub path: Option<PathBuf>,
    pub vehicle: Vec<(String, Json)>,
    pub controller: Vec<(String, Json)>,
}

impl ParameterFile {
    pub fn load(path: &Path) -> Result<Self, BoxError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read the parameter file {}: {e}", path.display()))?;
        let json: Json = serde_json::from_str(&text)
            .map_err(|e| format!("{} is not valid JSON: {e}", path.display()))?;
        let section = |key: &str, required: bool| -> Result<Vec<(String, Json)>, String> {
            match json.get(key) {
                Some(Json::Object(map)) => {
                    Ok(map.iter().map(|(k, v)| (k.clone(), v.clone())).collect())
                }
                Some(_) => Err(format!("{}: \"{key}\" must be an object", path.display())),
                None if required => Err(format!(
                    "{}: no \"{key}\" object (expected {{\"{key}\": {{name: value}}}})",
                    path.display()
                )),
                None => Ok(Vec::new()),
            }
        };
        Ok(ParameterFile {
            path: Some(path.to_owned()),
            vehicle: section("parameters", true)?,
            controller: section("controllerParameters", false)?,
        })
    }
}

/// Turns `(name, JSON value)` pairs into typed values for the parameters of `md`. Every problem
/// (unknown name, not a parameter, wrong type) is collected into one error message.
pub fn resolve_parameters(
    md: &Fmi2ModelDescription,
    values: &[(String, Json)],
) -> Result<Vec<Setting>, String> {
    let mut resolved = Vec::new();
    let mut unknown = Vec::new();
    let mut problems = Vec::new();
    for (name, json) in values {
        let Ok(var) = md.model_variable_by_name(name) else {
            unknown.push(name.as_str());
            continue;
        };
        if var.causality != Causality::Parameter {
            problems.push(format!(
                "{name} is not a parameter (causality {})",
                var.causality
            ));
            continue;
        }
        let value = match (Kind::of(&var.elem), json) {
            (Some(Kind::Real), Json::Number(n)) => n.as_f64().map(Value::Real),
            (Some(Kind::Integer), Json::Number(n)) => n
                .as_i64()
                .or_else(|| n.as_f64().filter(|x| x.fract() == 0.0).map(|x| x as i64))
                .and_then(|x| i32::try_from(x).ok())
                .map(Value::Integer),
            (Some(Kind::Boolean), Json::Bool(b)) => Some(Value::Boolean(*b)),
            _ => None,
        };
        match value {
            Some(value) => resolved.push(Setting {
                name: name.clone(),
                vr: var.value_reference,
                value,
            }),
            None => problems.push(format!(
                "{name}: {json} is not a valid {} value",
                Kind::of(&var.elem).map_or("(unsupported type)", Kind::name)
            )),
        }
    }
    if !unknown.is_empty() {
        problems.insert(
            0,
            format!(
                "{} has no variable{} named {}",
                md.model_name,
                if unknown.len() == 1 { "" } else { "s" },
                unknown.join(", ")
            ),
        );
    }
    if problems.is_empty() {
        Ok(resolved)
    } else {
        Err(problems.join("; "))
    }
}

/// A parameter value resolved against a model description.
#[derive(Clone, Debug)]
pub struct Setting {
    pub name: String,
    pub vr: fmi2ValueReference,
    pub value: Value,
}

/// Sets the values one by one, so that a value the FMU rejects (out of its range, ...) is named.
fn apply_parameters(inst: &mut InstanceCS, values: &[Setting]) -> Result<(), BoxError> {
    for Setting { name, vr, value } in values {
        let vr = [*vr];
        let status = match *value {
            Value::Real(x) => inst.set_real(&vr, &[x]),
            Value::Integer(x) => inst.set_integer(&vr, &[x]),
            Value::Boolean(x) => inst.set_boolean(&vr, &[fmi2Boolean::from(x)]),
        };
        status.map_err(|e| {
            let shown = match value {
                Value::Real(x) => x.to_string(),
                Value::Integer(x) => x.to_string(),
                Value::Boolean(x) => x.to_string(),
            };
            fmu_error(format!("the FMU rejected {name} = {shown}"), e)
        })?;
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Wiring by name
// ---------------------------------------------------------------------------------------------

/// One connection: an output of one FMU drives the input of the same name of the other.
#[derive(Clone, Debug)]
pub struct Link {
    pub name: String,
    pub kind: Kind,
    /// Slot in the source FMU's output bank.
    pub from: Slot,
    /// Slot in the destination FMU's input bank.
    pub to: Slot,
}

/// The connections of the controller and the vehicle, found by name.
pub struct Wiring {
    /// Controller outputs -> vehicle inputs.
    pub to_vehicle: Vec<Link>,
    /// Vehicle outputs -> controller inputs.
    pub to_controller: Vec<Link>,
    /// Slot of `targetSpeed` in the controller's input bank.
    pub target: Slot,
    /// Vehicle inputs nobody drives (they keep their start values).
    pub vehicle_inputs_free: Vec<String>,
    /// Controller outputs that go nowhere (recorded only).
    pub controller_outputs_free: Vec<String>,
    /// Banks: all vehicle outputs, the connected vehicle inputs, all controller inputs and
    /// outputs. Cloned into each run.
    vehicle_out: Bank,
    vehicle_in: Bank,
    controller_in: Bank,
    controller_out: Bank,
}

impl Wiring {
    pub fn new(
        vehicle: &Fmi2ModelDescription,
        controller: &Fmi2ModelDescription,
    ) -> Result<Self, String> {
        let vehicle_out = Bank::of_causality(vehicle, Causality::Output);
        let controller_in = Bank::of_causality(controller, Causality::Input);
        let controller_out = Bank::of_causality(controller, Causality::Output);
        let vehicle_inputs = Bank::of_causality(vehicle, Causality::Input);
        let mut vehicle_in = Bank::default();
        let mut problems = Vec::new();

        let mut to_vehicle = Vec::new();
        let mut controller_outputs_free = Vec::new();
        for kind in [Kind::Real, Kind::Integer, Kind::Boolean] {
            for (index, name) in controller_out.names[kind_index(kind)].iter().enumerate() {
                let from = Slot { kind, index };
                match vehicle_inputs.slot(name) {
                    Some(s) if s.kind == kind => {
                        let vr = vehicle_inputs.vrs[kind_index(kind)][s.index];
                        let to = vehicle_in.push(name, vr, kind);
                        to_vehicle.push(Link {
                            name: name.clone(),
                            kind,
                            from,
                            to,
                        });
                    }
                    Some(s) => problems.push(format!(
                        "{}.{name} is {} but {}.{name} is {}",
                        controller.model_name,
                        kind.name(),
                        vehicle.model_name,
                        s.kind.name()
                    )),
                    None => controller_outputs_free.push(name.clone()),
                }
            }
        }
        let vehicle_inputs_free = [Kind::Real, Kind::Integer, Kind::Boolean]
            .into_iter()
            .flat_map(|k| vehicle_inputs.names[kind_index(k)].iter())
            .filter(|n| vehicle_in.slot(n).is_none())
            .cloned()
            .collect();

        let mut to_controller = Vec::new();
        let mut target = None;
        let mut unconnected = Vec::new();
        for kind in [Kind::Real, Kind::Integer, Kind::Boolean] {
            for (index, name) in controller_in.names[kind_index(kind)].iter().enumerate() {
                let to = Slot { kind, index };
                if name == TARGET_SPEED {
                    if kind == Kind::Real {
                        target = Some(to);
                    } else {
                        problems.push(format!(
                            "{}.{TARGET_SPEED} is {}, expected Real",
                            controller.model_name,
                            kind.name()
                        ));
                    }
                    continue;
                }
                match vehicle_out.slot(name) {
                    Some(from) if from.kind == kind => to_controller.push(Link {
                        name: name.clone(),
                        kind,
                        from,
                        to,
                    }),
                    Some(from) => problems.push(format!(
                        "{}.{name} is {} but {}.{name} is {}",
                        vehicle.model_name,
                        from.kind.name(),
                        controller.model_name,
                        kind.name()
                    )),
                    None => unconnected.push(name.clone()),
                }
            }
        }
        if !unconnected.is_empty() {
            problems.push(format!(
                "controller input{} {} {} no vehicle output of the same name",
                if unconnected.len() == 1 { "" } else { "s" },
                unconnected.join(", "),
                if unconnected.len() == 1 {
                    "has"
                } else {
                    "have"
                },
            ));
        }
        if target.is_none() && !problems.iter().any(|p| p.contains(TARGET_SPEED)) {
            problems.push(format!(
                "{} has no Real input {TARGET_SPEED} for the cycle",
                controller.model_name
            ));
        }
        if !problems.is_empty() {
            return Err(format!(
                "cannot connect {} and {}: {}",
                controller.model_name,
                vehicle.model_name,
                problems.join("; ")
            ));
        }
        Ok(Wiring {
            to_vehicle,
            to_controller,
            target: target.expect("checked above"),
            vehicle_inputs_free,
            controller_outputs_free,
            vehicle_out,
            vehicle_in,
            controller_in,
            controller_out,
        })
    }

    /// The connection list, one line each.
    pub fn describe(&self, vehicle: &str, controller: &str) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "connections ({} + {} + 1):",
            self.to_vehicle.len(),
            self.to_controller.len()
        );
        let _ = writeln!(
            s,
            "  cycle (km/h / 3.6) -> {controller}.{TARGET_SPEED} [Real]"
        );
        for l in &self.to_vehicle {
            let _ = writeln!(
                s,
                "  {controller}.{0} -> {vehicle}.{0} [{1}]",
                l.name,
                l.kind.name()
            );
        }
        for l in &self.to_controller {
            let _ = writeln!(
                s,
                "  {vehicle}.{0} -> {controller}.{0} [{1}]",
                l.name,
                l.kind.name()
            );
        }
        if !self.vehicle_inputs_free.is_empty() {
            let _ = writeln!(
                s,
                "  not driven (start values): {vehicle}.{{{}}}",
                self.vehicle_inputs_free.join(", ")
            );
        }
        if !self.controller_outputs_free.is_empty() {
            let _ = writeln!(
                s,
                "  recorded only: {controller}.{{{}}}",
                self.controller_outputs_free.join(", ")
            );
        }
        s
    }
}

// ---------------------------------------------------------------------------------------------
// The closed loop
// ---------------------------------------------------------------------------------------------

pub struct RunOptions {
    /// Communication step of both FMUs, s.
    pub step: f64,
    /// Simulated time, s (from the cycle start).
    pub duration: f64,
    /// Record a row every this many seconds (rounded to whole steps); `None`: no rows.
    pub record_interval: Option<f64>,
    /// Progress lines to stdout every ~10 % of the run.
    pub progress: bool,
}

/// What the evaluation suite (examples/suite) adds to a plain run; [`run_closed_loop`] runs
/// without any of it.
#[derive(Clone, Debug, Default)]
pub struct RunExtras {
    /// Vehicle inputs that nothing drives (`roadGrade`, ...), held at these values for the
    /// whole run (set before initialization). A name that is not a free Real input is an error.
    pub fixed_inputs: Vec<(String, f64)>,
    /// Key-off soaks `[from, to)` (s): the engine is switched off and neither engine nor MG
    /// gets a torque request, whatever the controller asks (FTP-75's 10-minute soak).
    pub key_off: Vec<(f64, f64)>,
}

/// Columns of run.csv, in order: (column, which FMU's output). Missing ones are left out.
const RECORD: &[(&str, Fmu)] = &[
    ("vehicleSpeed", Fmu::Vehicle),
    ("distance", Fmu::Vehicle),
    ("gear", Fmu::Vehicle),
    ("gearDemand", Fmu::Controller),
    ("shiftActive", Fmu::Vehicle),
    ("iceSpeed", Fmu::Vehicle),
    ("mgSpeed", Fmu::Vehicle),
    ("gearboxInputSpeed", Fmu::Vehicle),
    ("soc", Fmu::Vehicle),
    ("batteryPower", Fmu::Vehicle),
    ("fuelMass", Fmu::Vehicle),
    ("fuelMassFlow", Fmu::Vehicle),
    ("iceTorque", Fmu::Vehicle),
    ("iceTorqueRequest", Fmu::Controller),
    ("iceTorqueMax", Fmu::Vehicle),
    ("mgTorque", Fmu::Vehicle),
    ("mgTorqueRequest", Fmu::Controller),
    ("mgTorqueMax", Fmu::Vehicle),
    ("mgTorqueMin", Fmu::Vehicle),
    ("brakeTorque", Fmu::Vehicle),
    ("brakeTorqueRequest", Fmu::Controller),
    ("k0SolenoidCurrent", Fmu::Controller),
    ("driver.wheelTorqueDemand", Fmu::Controller),
    ("hcu.mode", Fmu::Controller),
    ("iceOn", Fmu::Controller),
    ("iceRunning", Fmu::Vehicle),
    ("iceStarts", Fmu::Vehicle),
    ("k0Locked", Fmu::Vehicle),
    ("transmissionLock", Fmu::Controller),
    ("neutral", Fmu::Controller),
    // The metrics of the last completed shift (each completed shift's figures stay until the
    // next one ends, so 10 Hz rows catch every shift of a drive cycle).
    ("shiftCount", Fmu::Vehicle),
    ("lastShiftDuration", Fmu::Vehicle),
    ("lastShiftInertiaPhaseTime", Fmu::Vehicle),
    ("lastShiftPeakJerk", Fmu::Vehicle),
    ("lastShiftFlare", Fmu::Vehicle),
    ("lastShiftTieUp", Fmu::Vehicle),
    ("lastShiftOncomingLocks", Fmu::Vehicle),
    // The learned fill-pulse corrections (the shift control's fill adaptation).
    ("gearbox.C1.fillAdaptation", Fmu::Vehicle),
    ("gearbox.C2.fillAdaptation", Fmu::Vehicle),
    ("gearbox.C3.fillAdaptation", Fmu::Vehicle),
    ("gearbox.B1.fillAdaptation", Fmu::Vehicle),
    ("gearbox.B2.fillAdaptation", Fmu::Vehicle),
    ("energy.fuel", Fmu::Vehicle),
    ("energy.battery", Fmu::Vehicle),
    ("energy.road", Fmu::Vehicle),
    ("energy.brake", Fmu::Vehicle),
    ("energy.iceLoss", Fmu::Vehicle),
    ("energy.iceFriction", Fmu::Vehicle),
    ("energy.mgLoss", Fmu::Vehicle),
    ("energy.batteryLoss", Fmu::Vehicle),
    ("energy.auxiliary", Fmu::Vehicle),
    ("energy.clutchLoss", Fmu::Vehicle),
    ("energy.gearLoss", Fmu::Vehicle),
    ("energy.dmfLoss", Fmu::Vehicle),
    ("energy.stored", Fmu::Vehicle),
    ("energy.balanceError", Fmu::Vehicle),
    ("engine.coolantTemperature", Fmu::Vehicle),
];

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Fmu {
    Vehicle,
    Controller,
}

/// The rows of run.csv.
pub struct Recording {
    /// `time`, `targetSpeed`, then the recorded outputs.
    pub columns: Vec<String>,
    /// Whether the column holds an Integer or Boolean (printed without decimals).
    pub integral: Vec<bool>,
    pub rows: Vec<Vec<f64>>,
}

/// Vehicle parameters the summary needs, as the vehicle reports them after initialization.
#[derive(Clone, Debug, Default)]
pub struct VehicleFacts {
    pub fuel_density: f64,
    pub fuel_heating_value: f64,
    /// Battery charge capacity, A·s.
    pub battery_capacity: f64,
    /// Open-circuit voltage table (soc, V).
    pub ocv: Vec<(f64, f64)>,
    /// Mass of the vehicle with the wheels' inertia seen at the wheel, m + n·J_w/r², kg:
    /// the kinetic energy of the vehicle body is ½·that·v².
    pub wheel_body_mass: f64,
}

impl VehicleFacts {
    pub fn ocv_at(&self, soc: f64) -> f64 {
        let t = &self.ocv;
        if t.is_empty() {
            return f64::NAN;
        }
        if soc <= t[0].0 {
            return t[0].1;
        }
        for w in t.windows(2) {
            if soc <= w[1].0 {
                let f = (soc - w[0].0) / (w[1].0 - w[0].0);
                return w[0].1 + f * (w[1].1 - w[0].1);
            }
        }
        t[t.len() - 1].1
    }
}

/// One stretch of time outside the tolerance band.
#[derive(Clone, Debug)]
pub struct Excursion {
    pub start: f64,
    pub end: f64,
    /// `true`: slower than the band allows.
    pub below: bool,
    /// Largest distance outside the band, km/h.
    pub max_excess_kmh: f64,
    /// Power limit (ICE and MG at their torque limits) within [start − 1 s, end].
    pub power_limit: bool,
    /// Engine start (`hcu.mode` 1) within [start − 1 s, end].
    pub engine_start: bool,
}

impl Excursion {
    pub fn reason(&self) -> &'static str {
        if self.below && self.power_limit {
            "power limit"
        } else if self.engine_start {
            "engine start"
        } else {
            "tracking"
        }
    }
}

/// Figures gathered step by step (at the communication rate).
#[derive(Clone, Debug, Default)]
pub struct LoopStats {
    pub max_error_kmh: f64,
    pub max_error_time: f64,
    pub time_outside_band: f64,
    pub excursions: Vec<Excursion>,
    pub shifts: u32,
    /// ∫ −P_mg dt over steps with braking demand and the MG generating (P_mg < 0), J.
    pub regen_mg_mechanical: f64,
    /// ∫ −P_battery dt over steps with braking demand and the battery charging, J.
    pub regen_battery: f64,
    /// Braking energy at the wheels, J: over steps with braking demand, the kinetic energy
    /// of the vehicle body given up beyond what the road took (rolling, air, grade),
    /// Σ max(0, −Δ(½·m_eff·v²) − Δ`energy.road`); what friction brakes and drivetrain absorbed.
    pub wheel_braking: f64,
    /// Time with braking demand, s.
    pub braking_time: f64,
}

/// The result of one closed-loop run.
pub struct RunOutput {
    pub steps: u64,
    pub step: f64,
    pub sim_time: f64,
    /// Instantiation, parameters and initialization of both FMUs.
    pub setup_wall: Duration,
    /// The stepping loop (exchange, both doSteps, analysis, recording).
    pub loop_wall: Duration,
    pub recording: Recording,
    pub stats: LoopStats,
    pub facts: VehicleFacts,
    /// Vehicle outputs after initialization and at the end.
    pub vehicle_start: HashMap<String, f64>,
    pub vehicle_end: HashMap<String, f64>,
    /// Controller outputs at the end.
    pub controller_end: HashMap<String, f64>,
}

fn bank_values(bank: &Bank) -> HashMap<String, f64> {
    let mut map = HashMap::new();
    for kind in [Kind::Real, Kind::Integer, Kind::Boolean] {
        for (index, name) in bank.names[kind_index(kind)].iter().enumerate() {
            map.insert(name.clone(), bank.get(Slot { kind, index }));
        }
    }
    map
}

fn clone_bank(b: &Bank) -> Bank {
    Bank {
        names: b.names.clone(),
        vrs: b.vrs.clone(),
        reals: b.reals.clone(),
        ints: b.ints.clone(),
        bools: b.bools.clone(),
    }
}

fn read_reals(
    inst: &mut InstanceCS,
    md: &Fmi2ModelDescription,
    names: &[&str],
) -> Result<Vec<f64>, BoxError> {
    let mut vrs = Vec::new();
    for name in names {
        vrs.push(
            md.model_variable_by_name(name)
                .map_err(|_| format!("{} has no variable {name}", md.model_name))?
                .value_reference,
        );
    }
    let mut out = vec![0.0; vrs.len()];
    inst.get_real(&vrs, &mut out)?;
    Ok(out)
}

fn vehicle_facts(
    inst: &mut InstanceCS,
    md: &Fmi2ModelDescription,
) -> Result<VehicleFacts, BoxError> {
    let v = read_reals(
        inst,
        md,
        &[
            "ice.fuelDensity",
            "ice.fuelHeatingValue",
            "battery.capacity",
            "vehicle.mass",
            "vehicle.wheelInertia",
            "vehicle.wheelRadius",
        ],
    )?;
    let count_vr = md
        .model_variable_by_name("vehicle.wheelCount")
        .map_err(|_| format!("{} has no variable vehicle.wheelCount", md.model_name))?
        .value_reference;
    let mut count = [0i32];
    inst.get_integer(&[count_vr], &mut count)?;
    let mut ocv = Vec::new();
    for i in 1.. {
        let soc = format!("battery.ocv.soc[{i}]");
        let volt = format!("battery.ocv.voltage[{i}]");
        if md.model_variable_by_name(&soc).is_err() {
            break;
        }
        let p = read_reals(inst, md, &[&soc, &volt])?;
        ocv.push((p[0], p[1]));
    }
    Ok(VehicleFacts {
        fuel_density: v[0],
        fuel_heating_value: v[1],
        battery_capacity: v[2],
        ocv,
        wheel_body_mass: v[3] + f64::from(count[0]) * v[4] / (v[5] * v[5]),
    })
}

/// Slots the step-by-step analysis reads.
struct Probes {
    speed: Slot,
    gear: Slot,
    ice_torque: Slot,
    ice_torque_max: Slot,
    mg_torque: Slot,
    mg_torque_max: Slot,
    k0_locked: Slot,
    mg_speed: Slot,
    battery_power: Slot,
    road_energy: Slot,
    acceleration: Option<Slot>,
    mode: Option<Slot>,
    wheel_demand: Option<Slot>,
    brake_request: Option<Slot>,
}

impl Probes {
    fn new(vehicle_out: &Bank, controller_out: &Bank) -> Result<Self, String> {
        let need = |name: &str| {
            vehicle_out
                .slot(name)
                .ok_or_else(|| format!("the vehicle has no output {name}, which the summary needs"))
        };
        Ok(Probes {
            speed: need("vehicleSpeed")?,
            gear: need("gear")?,
            ice_torque: need("iceTorque")?,
            ice_torque_max: need("iceTorqueMax")?,
            mg_torque: need("mgTorque")?,
            mg_torque_max: need("mgTorqueMax")?,
            k0_locked: need("k0Locked")?,
            mg_speed: need("mgSpeed")?,
            battery_power: need("batteryPower")?,
            road_energy: need("energy.road")?,
            acceleration: vehicle_out.slot("vehicleAcceleration"),
            mode: controller_out.slot("hcu.mode"),
            wheel_demand: controller_out.slot("driver.wheelTorqueDemand"),
            brake_request: controller_out.slot("brakeTorqueRequest"),
        })
    }
}

/// The step-by-step analysis: band check, tracking error, shifts, regeneration.
struct Analyzer<'a> {
    cycle: &'a Cycle,
    h: f64,
    stats: LoopStats,
    open: Option<Excursion>,
    last_power_limit: f64,
    last_engine_start: f64,
    last_driving_gear: Option<i32>,
    /// m_eff of the vehicle body (VehicleFacts::wheel_body_mass), kg.
    wheel_body_mass: f64,
    /// Kinetic energy of the vehicle body and `energy.road` at the previous sample, J.
    last_kinetic_and_road: Option<(f64, f64)>,
}

impl<'a> Analyzer<'a> {
    fn new(cycle: &'a Cycle, h: f64, wheel_body_mass: f64) -> Self {
        Analyzer {
            cycle,
            h,
            wheel_body_mass,
            last_kinetic_and_road: None,
            stats: LoopStats::default(),
            open: None,
            last_power_limit: f64::NEG_INFINITY,
            last_engine_start: f64::NEG_INFINITY,
            last_driving_gear: None,
        }
    }

    /// Called with the values at the communication point `t` (after the step that ends there).
    fn sample(&mut self, t: f64, p: &Probes, veh: &Bank, ctl: &Bank, counts_time: bool) {
        let speed = veh.get(p.speed);
        let kinetic_and_road = (
            0.5 * self.wheel_body_mass * speed * speed,
            veh.get(p.road_energy),
        );
        let last_kinetic_and_road = self.last_kinetic_and_road.replace(kinetic_and_road);
        let v = speed * 3.6;
        let target = self.cycle.speed_kmh_at(t);
        let err = (v - target).abs();
        if err > self.stats.max_error_kmh {
            self.stats.max_error_kmh = err;
            self.stats.max_error_time = t;
        }

        // At the limit: with K0 closed, engine and MG both at full torque; with K0 open
        // (geared-neutral launch) the engine reacts the MG torque on the ring, so the drive is
        // bound once the engine is near full load (the controller keeps some headroom to hold
        // the engine speed: GEARED_NEUTRAL_SHARE of its limit counts as full).
        let ice = veh.get(p.ice_torque);
        let ice_max = veh.get(p.ice_torque_max);
        let mg_at_max = veh.get(p.mg_torque) >= veh.get(p.mg_torque_max) - LIMIT_MARGIN;
        let power_limit = if veh.get(p.k0_locked) > 0.5 {
            ice >= ice_max - LIMIT_MARGIN && mg_at_max
        } else {
            ice_max > 0.0 && ice >= GEARED_NEUTRAL_SHARE * ice_max - LIMIT_MARGIN
        };
        if power_limit {
            self.last_power_limit = t;
        }
        let engine_start = p
            .mode
            .is_some_and(|s| ctl.get(s) as i32 == MODE_ENGINE_START);
        if engine_start {
            self.last_engine_start = t;
        }

        let (lo, hi) = self.cycle.range_kmh(t - BAND_TIME_S, t + BAND_TIME_S);
        let (lo, hi) = (lo - BAND_SPEED_KMH, hi + BAND_SPEED_KMH);
        let outside = if v < lo {
            Some((true, lo - v))
        } else if v > hi {
            Some((false, v - hi))
        } else {
            None
        };
        match (outside, self.open.as_mut()) {
            (Some((below, excess)), Some(open)) if open.below == below => {
                open.end = t;
                open.max_excess_kmh = open.max_excess_kmh.max(excess);
                open.power_limit |= power_limit;
                open.engine_start |= engine_start;
            }
            (Some((below, excess)), _) => {
                self.close();
                self.open = Some(Excursion {
                    start: t,
                    end: t,
                    below,
                    max_excess_kmh: excess,
                    power_limit: self.last_power_limit >= t - BAND_TIME_S,
                    engine_start: self.last_engine_start >= t - BAND_TIME_S,
                });
            }
            (None, _) => self.close(),
        }
        if outside.is_some() && counts_time {
            self.stats.time_outside_band += self.h;
        }

        if !counts_time {
            return; // the initial sample: no step behind it
        }
        let gear = veh.get(p.gear) as i32;
        if gear != 0 {
            if self.last_driving_gear.is_some_and(|g| g != gear) {
                self.stats.shifts += 1;
            }
            self.last_driving_gear = Some(gear);
        }

        let braking = match (p.wheel_demand, p.brake_request, p.acceleration) {
            (Some(d), _, _) => ctl.get(d) < 0.0,
            (None, Some(b), _) => ctl.get(b) > 0.0,
            (None, None, Some(a)) => veh.get(a) < 0.0,
            _ => false,
        };
        if braking {
            self.stats.braking_time += self.h;
            if let Some((ke0, road0)) = last_kinetic_and_road {
                let given_up = (ke0 - kinetic_and_road.0) - (kinetic_and_road.1 - road0);
                self.stats.wheel_braking += given_up.max(0.0);
            }
            let p_mg = veh.get(p.mg_torque) * veh.get(p.mg_speed);
            if p_mg < 0.0 {
                self.stats.regen_mg_mechanical -= p_mg * self.h;
            }
            let p_batt = veh.get(p.battery_power);
            if p_batt < 0.0 {
                self.stats.regen_battery -= p_batt * self.h;
            }
        }
    }

    fn close(&mut self) {
        if let Some(mut e) = self.open.take() {
            e.end += self.h; // each sample stands for the step that ends there
            self.stats.excursions.push(e);
        }
    }

    fn finish(mut self) -> LoopStats {
        self.close();
        self.stats
    }
}

/// The communication steps of a run of `duration` s at step `h`: their number and the length
/// of the last one; all others are exactly `h` (a step of h ± rounding could change the
/// vehicle's number of sub-steps). The last step is shortened so that the run ends at
/// `duration`; a remainder within 1e-9 h of a whole step is rounding, not a step of its own.
pub fn step_schedule(duration: f64, h: f64) -> (u64, f64) {
    let steps = ((duration / h) - 1e-9).ceil().max(0.0) as u64;
    let rest = duration - steps.saturating_sub(1) as f64 * h;
    let last = if (rest - h).abs() <= 1e-9 * h {
        h
    } else {
        rest
    };
    (steps, last)
}

/// Runs the closed loop over `opts.duration` seconds of `cycle`. Both imports must stay alive
/// for the run; `wiring` comes from [`Wiring::new`] on their model descriptions.
pub fn run_closed_loop(
    vehicle: &Fmi2Import,
    controller: &Fmi2Import,
    wiring: &Wiring,
    params: &ParameterFile,
    cycle: &Cycle,
    opts: &RunOptions,
) -> Result<RunOutput, BoxError> {
    run_closed_loop_with(
        vehicle,
        controller,
        wiring,
        params,
        cycle,
        opts,
        &RunExtras::default(),
    )
}

/// The vehicle-input slots a key-off soak overrides: `iceOn` (Boolean) and the torque
/// requests (Real), where the wiring drives them; and the auxiliary load, switched off through
/// the tunable `battery.auxiliaryPower` where the vehicle declares it so.
struct KeyOffSlots {
    ice_on: Option<Slot>,
    torques: Vec<Slot>,
    auxiliary_power: Option<fmi2ValueReference>,
}

/// Value reference of `battery.auxiliaryPower` if the vehicle declares it tunable.
fn tunable_auxiliary_power(md: &Fmi2ModelDescription) -> Option<fmi2ValueReference> {
    md.model_variable_by_name("battery.auxiliaryPower")
        .ok()
        .filter(|v| v.variability == Some(Variability::Tunable))
        .map(|v| v.value_reference)
}

/// [`run_closed_loop`] with the suite's additions (fixed free inputs, key-off soaks).
pub fn run_closed_loop_with(
    vehicle: &Fmi2Import,
    controller: &Fmi2Import,
    wiring: &Wiring,
    params: &ParameterFile,
    cycle: &Cycle,
    opts: &RunOptions,
    extras: &RunExtras,
) -> Result<RunOutput, BoxError> {
    let h = opts.step;
    if !(h.is_finite() && h > 0.0) {
        return Err(format!("the step must be a positive number, not {h}").into());
    }
    let stop = opts.duration.max(0.0);
    let (steps, last_step) = step_schedule(stop, h);
    let t0 = cycle.start();
    let vmd = vehicle.model_description();
    let cmd = controller.model_description();
    let vehicle_params = resolve_parameters(vmd, &params.vehicle).map_err(|e| {
        format!(
            "{}{e}",
            params
                .path
                .as_ref()
                .map_or(String::new(), |p| format!("{}: ", p.display()))
        )
    })?;
    let controller_params = resolve_parameters(cmd, &params.controller)?;

    let mut veh_out = clone_bank(&wiring.vehicle_out);
    let mut veh_in = clone_bank(&wiring.vehicle_in);
    let mut ctl_in = clone_bank(&wiring.controller_in);
    let mut ctl_out = clone_bank(&wiring.controller_out);
    let probes = Probes::new(&veh_out, &ctl_out)?;

    // --- Setup ---------------------------------------------------------------------------------
    let t_setup = Instant::now();
    let vname = &vmd.model_name;
    let cname = &cmd.model_name;
    let ctx = |who: &str, what: &str| {
        let who = who.to_owned();
        let what = what.to_owned();
        move |e: fmi::fmi2::Fmi2Error| -> BoxError { fmu_error(format!("{who}: {what}"), e) }
    };
    let mut veh = vehicle
        .instantiate_cs("vehicle", false, false)
        .map_err(|e| format!("{vname}: fmi2Instantiate failed: {e}"))?;
    veh.setup_experiment(None, t0, Some(t0 + stop))
        .map_err(ctx(vname, "fmi2SetupExperiment"))?;
    apply_parameters(&mut veh, &vehicle_params)
        .map_err(|e| format!("{vname}: setting the parameters: {e}"))?;
    for (name, value) in &extras.fixed_inputs {
        if !wiring.vehicle_inputs_free.contains(name) {
            return Err(format!("{vname}.{name} is not an input that nothing drives").into());
        }
        let var = vmd
            .model_variable_by_name(name)
            .map_err(|_| format!("{vname} has no variable {name}"))?;
        if Kind::of(&var.elem) != Some(Kind::Real) {
            return Err(format!("{vname}.{name} is not a Real input").into());
        }
        veh.set_real(&[var.value_reference], &[*value])
            .map_err(|e| fmu_error(format!("{vname}: the FMU rejected {name} = {value}"), e))?;
    }
    veh.enter_initialization_mode()
        .map_err(ctx(vname, "fmi2EnterInitializationMode"))?;
    veh.exit_initialization_mode().map_err(ctx(
        vname,
        "fmi2ExitInitializationMode (check the parameters)",
    ))?;
    veh_out.read(&mut veh)?;
    let facts = vehicle_facts(&mut veh, vmd)?;
    let vehicle_start = bank_values(&veh_out);

    let mut ctl = controller
        .instantiate_cs("controller", false, false)
        .map_err(|e| format!("{cname}: fmi2Instantiate failed: {e}"))?;
    ctl.setup_experiment(None, t0, Some(t0 + stop))
        .map_err(ctx(cname, "fmi2SetupExperiment"))?;
    apply_parameters(&mut ctl, &controller_params)
        .map_err(|e| format!("{cname}: setting the parameters: {e}"))?;
    ctl.enter_initialization_mode()
        .map_err(ctx(cname, "fmi2EnterInitializationMode"))?;
    for l in &wiring.to_controller {
        ctl_in.copy_from(l.to, &veh_out, l.from);
    }
    ctl_in.reals[wiring.target.index] = cycle.speed_kmh_at(t0) / 3.6;
    ctl_in
        .write(&mut ctl)
        .map_err(|e| format!("{cname}: setting the initial inputs: {e}"))?;
    ctl.exit_initialization_mode()
        .map_err(ctx(cname, "fmi2ExitInitializationMode"))?;
    ctl_out.read(&mut ctl)?;
    let setup_wall = t_setup.elapsed();

    // --- Recording layout ----------------------------------------------------------------------
    let mut columns = vec!["time".to_owned(), TARGET_SPEED.to_owned()];
    let mut integral = vec![false, false];
    let mut sources = Vec::new();
    for &(name, fmu) in RECORD {
        let bank = match fmu {
            Fmu::Vehicle => &veh_out,
            Fmu::Controller => &ctl_out,
        };
        if let Some(slot) = bank.slot(name) {
            columns.push(name.to_owned());
            integral.push(slot.kind != Kind::Real);
            sources.push((fmu, slot));
        }
    }
    let record_every = opts
        .record_interval
        .map(|r| ((r / h).round() as u64).max(1));
    let mut rows = Vec::with_capacity(record_every.map_or(0, |n| (steps / n + 2) as usize));
    let record = |t: f64, veh_out: &Bank, ctl_out: &Bank, rows: &mut Vec<Vec<f64>>| {
        let mut row = Vec::with_capacity(sources.len() + 2);
        row.push(t);
        row.push(cycle.speed_kmh_at(t) / 3.6);
        for &(fmu, slot) in &sources {
            row.push(match fmu {
                Fmu::Vehicle => veh_out.get(slot),
                Fmu::Controller => ctl_out.get(slot),
            });
        }
        rows.push(row);
    };

    let key_off_slots = KeyOffSlots {
        ice_on: veh_in.slot("iceOn").filter(|s| s.kind == Kind::Boolean),
        torques: ["iceTorqueRequest", "mgTorqueRequest"]
            .iter()
            .filter_map(|n| veh_in.slot(n).filter(|s| s.kind == Kind::Real))
            .collect(),
        auxiliary_power: tunable_auxiliary_power(vmd),
    };
    // The auxiliary load before a soak, to restore when the key comes back.
    let mut auxiliary_before_soak: Option<f64> = None;

    // --- Loop ----------------------------------------------------------------------------------
    let mut analyzer = Analyzer::new(cycle, h, facts.wheel_body_mass);
    analyzer.sample(t0, &probes, &veh_out, &ctl_out, false);
    if record_every.is_some() {
        record(t0, &veh_out, &ctl_out, &mut rows);
    }
    let progress_every = (steps / 10).max(1);
    let t_loop = Instant::now();
    for k in 0..steps {
        let t = t0 + k as f64 * h;
        let last = k + 1 == steps;
        let (hk, t_end) = if last {
            (last_step, t0 + stop)
        } else {
            (h, t0 + (k + 1) as f64 * h)
        };
        for l in &wiring.to_controller {
            ctl_in.copy_from(l.to, &veh_out, l.from);
        }
        ctl_in.reals[wiring.target.index] = cycle.speed_kmh_at(t) / 3.6;
        ctl_in
            .write(&mut ctl)
            .map_err(|e| fmu_error(format!("{cname}: setting the inputs at t = {t:.3} s"), e))?;
        ctl.do_step(t, hk, true)
            .map_err(|e| fmu_error(format!("{cname}: fmi2DoStep at t = {t:.3} s"), e))?;
        ctl_out.read(&mut ctl)?;
        for l in &wiring.to_vehicle {
            veh_in.copy_from(l.to, &ctl_out, l.from);
        }
        let key_off = extras.key_off.iter().any(|&(a, b)| t >= a && t < b);
        if let Some(vr) = key_off_slots.auxiliary_power {
            // Off when the key goes off, the former value back when it comes on.
            let change = match (key_off, auxiliary_before_soak) {
                (true, None) => {
                    let mut before = [0.0];
                    veh.get_real(&[vr], &mut before)?;
                    auxiliary_before_soak = Some(before[0]);
                    Some(0.0)
                }
                (false, Some(before)) => {
                    auxiliary_before_soak = None;
                    Some(before)
                }
                _ => None,
            };
            if let Some(value) = change {
                veh.set_real(&[vr], &[value]).map_err(|e| {
                    fmu_error(
                        format!(
                            "{vname}: setting battery.auxiliaryPower = {value} at t = {t:.3} s"
                        ),
                        e,
                    )
                })?;
            }
        }
        if key_off {
            if let Some(s) = key_off_slots.ice_on {
                veh_in.bools[s.index] = 0;
            }
            for s in &key_off_slots.torques {
                veh_in.reals[s.index] = 0.0;
            }
        }
        veh_in
            .write(&mut veh)
            .map_err(|e| fmu_error(format!("{vname}: setting the inputs at t = {t:.3} s"), e))?;
        veh.do_step(t, hk, true)
            .map_err(|e| fmu_error(format!("{vname}: fmi2DoStep at t = {t:.3} s"), e))?;
        veh_out.read(&mut veh)?;

        analyzer.h = hk;
        analyzer.sample(t_end, &probes, &veh_out, &ctl_out, true);
        if record_every.is_some_and(|n| (k + 1) % n == 0 || last) {
            record(t_end, &veh_out, &ctl_out, &mut rows);
        }
        if opts.progress && (k + 1) % progress_every == 0 {
            let v = |name: &str| veh_out.slot(name).map_or(f64::NAN, |s| veh_out.get(s));
            println!(
                "  [{:>3.0} %] t = {:>7.1} s  target {:>6.1} km/h  vehicle {:>6.1} km/h  gear {:>2}  \
                 SOC {:>5.1} %  fuel {:>7.1} g  ({:.1} s wall)",
                100.0 * (k + 1) as f64 / steps as f64,
                t_end,
                cycle.speed_kmh_at(t_end),
                no_negative_zero(v("vehicleSpeed") * 3.6),
                v("gear"),
                v("soc") * 100.0,
                v("fuelMass") * 1000.0,
                t_loop.elapsed().as_secs_f64()
            );
        }
    }
    let loop_wall = t_loop.elapsed();
    let stats = analyzer.finish();
    let _ = ctl.terminate();
    let _ = veh.terminate();

    Ok(RunOutput {
        steps,
        step: h,
        sim_time: stop,
        setup_wall,
        loop_wall,
        recording: Recording {
            columns,
            integral,
            rows,
        },
        stats,
        facts,
        vehicle_start,
        vehicle_end: bank_values(&veh_out),
        controller_end: bank_values(&ctl_out),
    })
}

// ---------------------------------------------------------------------------------------------
// Summary
// ---------------------------------------------------------------------------------------------

/// The headline figures of a run (also written to summary.json).
pub struct Summary {
    pub json: Json,
    pub text: String,
}

fn finite(x: f64) -> Json {
    if x.is_finite() {
        json!(x)
    } else {
        Json::Null
    }
}

fn round_to(x: f64, decimals: i32) -> f64 {
    let f = 10f64.powi(decimals);
    (x * f).round() / f
}

/// Computes the summary of a run.
///
/// * Fuel: `fuelMass` at the end minus at the start; volume with the vehicle's `ice.fuelDensity`;
///   per 100 km of the distance the vehicle drove (output `distance`). CO2 with
///   [`CO2_KG_PER_L`] = 2.31 kg/l (petrol).
/// * SOC correction: ΔE = (soc_end − soc_start)·`battery.capacity`·U_nom, U_nom the
///   open-circuit voltage (vehicle table) at the mean of the two SOCs; the fuel equivalent
///   −ΔE / (η·`ice.fuelHeatingValue`) with η = [`FUEL_TO_BATTERY_EFFICIENCY`] = 0.3 (the same
///   factor both ways) is added to the fuel. The vehicle's own `energy.battery` (∫ OCV·I dt)
///   is reported next to ΔE as a check.
/// * Band: at time t the vehicle speed must lie within [min target over [t − 1 s, t + 1 s]
///   − 2 km/h, max target over [t − 1 s, t + 1 s] + 2 km/h], checked at every communication
///   point. Each stretch outside gets a reason: "power limit" (below the band, with
///   iceTorque ≥ iceTorqueMax − 1 N·m and mgTorque ≥ mgTorqueMax − 1 N·m (or K0 open: geared neutral, where the engine bounds the MG) at some point from 1 s
///   before the stretch to its end), else "engine start" (`hcu.mode` = 1 in that window), else
///   "tracking".
/// * Shifts: changes of the vehicle output `gear` from one driving gear (≠ 0) to another
///   (neutral in between does not count); engine starts: the vehicle output `iceStarts`.
/// * Regenerative braking: with braking demand (controller output `driver.wheelTorqueDemand`
///   < 0), ∫ −mgTorque·mgSpeed dt while that is positive (the MG turns kinetic energy into
///   electricity; mechanical side), and ∫ −batteryPower dt while the battery charges
///   (terminal side, net of MG losses and the auxiliary load). Braking energy at the wheels:
///   over the same steps, Σ max(0, −Δ(½·m_eff·v²) − Δ`energy.road`) with m_eff = m + n·J_w/r²
///   (the vehicle body's kinetic energy that neither the road nor the air took: what the
///   friction brakes and the drivetrain absorbed). Two figures come from these: MG ÷ (MG +
///   friction brakes), the MG's share of what was braked by the MG and the brakes (it leaves
///   out engine drag and drivetrain losses); and the shares of the braking energy at the wheels
///   that reached the MG shaft and the battery.
/// * Energy balance: `energy.balanceError` / (`energy.fuel` + |`energy.battery`|).
pub fn summarize(run: &RunOutput, cycle: &Cycle, inputs: &Json, wall_total: Duration) -> Summary {
    let end = |name: &str| run.vehicle_end.get(name).copied().unwrap_or(f64::NAN);
    let start = |name: &str| run.vehicle_start.get(name).copied().unwrap_or(f64::NAN);
    let f = &run.facts;
    let s = &run.stats;

    let distance_km = end("distance") / 1000.0;
    let fuel_kg = end("fuelMass") - start("fuelMass");
    let fuel_l = fuel_kg / f.fuel_density * 1000.0;
    let per_100km = |litres: f64| {
        if distance_km > 0.001 {
            litres / distance_km * 100.0
        } else {
            f64::NAN
        }
    };
    let l_100km = per_100km(fuel_l);
    let co2 = |l100: f64| l100 * CO2_KG_PER_L * 1000.0 / 100.0;

    let (soc0, soc1) = (start("soc"), end("soc"));
    let u_nom = f.ocv_at(0.5 * (soc0 + soc1));
    let delta_e = (soc1 - soc0) * f.battery_capacity * u_nom;
    let fuel_corr_kg = -delta_e / (FUEL_TO_BATTERY_EFFICIENCY * f.fuel_heating_value);
    let fuel_corr_l = (fuel_kg + fuel_corr_kg) / f.fuel_density * 1000.0;
    let l_100km_corr = per_100km(fuel_corr_l);

    let e_fuel = end("energy.fuel");
    let e_batt = end("energy.battery");
    let e_err = end("energy.balanceError");
    let e_rel = e_err / (e_fuel + e_batt.abs());
    let e_brake = end("energy.brake");
    let regen_share = s.regen_mg_mechanical / (s.regen_mg_mechanical + e_brake);
    let wheel_share = |e: f64| e / s.wheel_braking;

    let loop_s = run.loop_wall.as_secs_f64();
    let rtf = run.sim_time / loop_s;
    let shifts = s.shifts;
    let starts = end("iceStarts");

    let intervals: Vec<Json> = s
        .excursions
        .iter()
        .map(|e| {
            json!({
                "start_s": round_to(e.start, 3),
                "end_s": round_to(e.end, 3),
                "duration_s": round_to(e.end - e.start, 3),
                "side": if e.below { "below" } else { "above" },
                "max_excess_kmh": round_to(e.max_excess_kmh, 3),
                "reason": e.reason(),
            })
        })
        .collect();

    let energy_terms: serde_json::Map<String, Json> = run
        .vehicle_end
        .iter()
        .filter(|(k, _)| k.starts_with("energy."))
        .map(|(k, v)| (k.clone(), finite(*v)))
        .collect::<std::collections::BTreeMap<_, _>>()
        .into_iter()
        .collect();

    let json = json!({
        "inputs": inputs,
        "cycle": {
            "name": cycle.name,
            "duration_s": cycle.end() - cycle.start(),
            "distance_km": cycle.distance_km(),
            "simulated_s": run.sim_time,
        },
        "step_s": run.step,
        "steps": run.steps,
        "distance_km": finite(distance_km),
        "fuel": {
            "mass_g": finite(fuel_kg * 1000.0),
            "volume_l": finite(fuel_l),
            "l_per_100km": finite(l_100km),
            "density_kg_per_m3": finite(f.fuel_density),
            "co2_g_per_km": finite(co2(l_100km)),
            "co2_kg_per_l": CO2_KG_PER_L,
        },
        "soc": {
            "start": finite(soc0),
            "end": finite(soc1),
            "delta": finite(soc1 - soc0),
        },
        "soc_corrected": {
            "method": "ΔE = (soc_end − soc_start)·battery.capacity·U_ocv(mean SOC); fuel += −ΔE / (η·ice.fuelHeatingValue), η = fuel-to-battery efficiency (engine + MG + electronics), same factor for charge and discharge",
            "battery_energy_delta_J": finite(delta_e),
            "battery_energy_delta_from_fmu_J": finite(-e_batt),
            "nominal_ocv_V": finite(u_nom),
            "capacity_As": finite(f.battery_capacity),
            "fuel_to_battery_efficiency": FUEL_TO_BATTERY_EFFICIENCY,
            "fuel_heating_value_J_per_kg": finite(f.fuel_heating_value),
            "fuel_correction_g": finite(fuel_corr_kg * 1000.0),
            "l_per_100km": finite(l_100km_corr),
            "co2_g_per_km": finite(co2(l_100km_corr)),
        },
        "tracking": {
            "max_error_kmh": finite(s.max_error_kmh),
            "max_error_time_s": round_to(s.max_error_time, 3),
            "band_kmh": BAND_SPEED_KMH,
            "band_time_shift_s": BAND_TIME_S,
            "time_outside_band_s": round_to(s.time_outside_band, 6),
            "intervals_outside_band": intervals,
        },
        "shifts": shifts,
        "engine_starts": finite(starts),
        "regen": {
            "definition": "while the driver demands braking (driver.wheelTorqueDemand < 0): mg_mechanical_J = ∫ −mgTorque·mgSpeed dt where that is positive; battery_J = ∫ −batteryPower dt where the battery charges",
            "mg_mechanical_J": finite(s.regen_mg_mechanical),
            "battery_J": finite(s.regen_battery),
            "friction_brake_J": finite(e_brake),
            "wheel_braking_J": finite(s.wheel_braking),
            "wheel_braking_definition": "over the same steps: sum of max(0, -delta(1/2 m_eff v^2) - delta energy.road), m_eff = vehicle.mass + wheelCount wheelInertia / wheelRadius^2: the vehicle's kinetic energy that neither the road nor the air took, absorbed by friction brakes and drivetrain",
            "mg_share_of_mg_and_friction_brakes": finite(regen_share),
            "mg_share_of_mg_and_friction_brakes_definition": "mg_mechanical_J / (mg_mechanical_J + friction_brake_J): leaves out engine drag, gear and clutch losses",
            "mg_shaft_share_of_wheel_braking": finite(wheel_share(s.regen_mg_mechanical)),
            "battery_share_of_wheel_braking": finite(wheel_share(s.regen_battery)),
            "wheel_braking_shares_definition": "mg_mechanical_J / wheel_braking_J and battery_J / wheel_braking_J",
            "braking_time_s": round_to(s.braking_time, 6),
        },
        "energy": {
            "terms_J": energy_terms,
            "balance_error_J": finite(e_err),
            "balance_error_relative": finite(e_rel),
            "relative_to": "energy.fuel + |energy.battery|",
        },
        "performance": {
            "wall_time_s": wall_total.as_secs_f64(),
            "setup_wall_time_s": run.setup_wall.as_secs_f64(),
            "loop_wall_time_s": loop_s,
            "real_time_factor": finite(rtf),
        },
        "csv_units": {
            "time": "s", "targetSpeed": "m/s", "vehicleSpeed": "m/s", "distance": "m",
            "speeds": "rad/s (iceSpeed, mgSpeed, gearboxInputSpeed)", "torques": "N.m",
            "soc": "1", "fuelMass": "kg", "fuelMassFlow": "kg/s", "batteryPower": "W",
            "energy.*": "J", "k0SolenoidCurrent": "A", "flags": "0/1",
        },
    });

    let mut t = String::new();
    let _ = writeln!(
        t,
        "summary ({}, {:.0} s, step {} s):",
        cycle.name, run.sim_time, run.step
    );
    let _ = writeln!(
        t,
        "  distance        {:.3} km (trace {:.3} km)",
        distance_km,
        cycle.distance_km()
    );
    let _ = writeln!(
        t,
        "  fuel            {:.1} g = {:.3} l ({:.0} kg/m3): {:.2} l/100 km, {:.0} g CO2/km (2.31 kg CO2/l)",
        fuel_kg * 1000.0,
        fuel_l,
        f.fuel_density,
        l_100km,
        co2(l_100km)
    );
    let _ = writeln!(
        t,
        "  SOC             {:.2} % -> {:.2} % (ΔE {:.1} kJ at {:.0} V; vehicle's energy.battery says {:.1} kJ)",
        soc0 * 100.0,
        soc1 * 100.0,
        delta_e / 1000.0,
        u_nom,
        -e_batt / 1000.0
    );
    let _ = writeln!(
        t,
        "  SOC-corrected   {:.2} l/100 km, {:.0} g CO2/km (fuel {:+.1} g, fuel-to-battery η = {})",
        l_100km_corr,
        co2(l_100km_corr),
        fuel_corr_kg * 1000.0,
        FUEL_TO_BATTERY_EFFICIENCY
    );
    let _ = writeln!(
        t,
        "  tracking        largest error {:.2} km/h at t = {:.2} s; {:.2} s outside ±{} km/h / ±{} s in {} interval(s)",
        s.max_error_kmh,
        s.max_error_time,
        s.time_outside_band,
        BAND_SPEED_KMH,
        BAND_TIME_S,
        s.excursions.len()
    );
    let mut longest: Vec<&Excursion> = s.excursions.iter().collect();
    longest.sort_by(|a, b| (b.end - b.start).total_cmp(&(a.end - a.start)));
    const SHOWN: usize = 15;
    let mut shown: Vec<&Excursion> = longest.iter().take(SHOWN).copied().collect();
    shown.sort_by(|a, b| a.start.total_cmp(&b.start));
    for e in shown {
        let _ = writeln!(
            t,
            "                  {:>8.2} – {:>8.2} s ({:.2} s) {} by up to {:.2} km/h: {}",
            e.start,
            e.end,
            e.end - e.start,
            if e.below { "below" } else { "above" },
            e.max_excess_kmh,
            e.reason()
        );
    }
    if s.excursions.len() > SHOWN {
        let _ = writeln!(
            t,
            "                  ({} shorter ones in summary.json)",
            s.excursions.len() - SHOWN
        );
    }
    let _ = writeln!(t, "  shifts          {shifts}, engine starts {starts:.0}");
    let _ = writeln!(
        t,
        "  regeneration    braking energy at the wheels {:.1} kJ: {:.0} % reached the MG shaft ({:.1} kJ), {:.0} % the battery ({:.1} kJ)",
        s.wheel_braking / 1000.0,
        wheel_share(s.regen_mg_mechanical) * 100.0,
        s.regen_mg_mechanical / 1000.0,
        wheel_share(s.regen_battery) * 100.0,
        s.regen_battery / 1000.0,
    );
    let _ = writeln!(
        t,
        "                  friction brakes {:.1} kJ; MG / (MG + friction brakes) {:.0} %",
        e_brake / 1000.0,
        regen_share * 100.0
    );
    let _ = writeln!(
        t,
        "  energy balance  error {:.1} J = {:.2e} of fuel + |battery| energy",
        e_err, e_rel
    );
    let _ = writeln!(
        t,
        "  wall time       {:.3} s total, {:.3} s loop: {:.0}× real time ({:.2} µs per communication step)",
        wall_total.as_secs_f64(),
        loop_s,
        rtf,
        loop_s * 1e6 / run.steps.max(1) as f64
    );
    Summary { json, text: t }
}

/// `x`, or 0 where `{:.1}` would print "-0.0".
fn no_negative_zero(x: f64) -> f64 {
    if x.abs() < 0.05 {
        0.0
    } else {
        x
    }
}

/// Number formatting for run.csv: at most 9 significant digits, no trailing zeros.
fn fmt_number(x: f64, integral: bool) -> String {
    if integral {
        return format!("{}", x as i64);
    }
    if x == 0.0 || !x.is_finite() {
        return if x.is_nan() {
            "nan".to_owned()
        } else if x == 0.0 {
            "0".to_owned()
        } else {
            format!("{x}")
        };
    }
    let magnitude = x.abs().log10().floor() as i32;
    let decimals = (8 - magnitude).clamp(0, 12) as usize;
    let s = format!("{x:.decimals$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_owned()
    } else {
        s
    };
    if s == "-0" {
        "0".to_owned()
    } else {
        s
    }
}

pub fn write_csv(path: &Path, rec: &Recording) -> Result<(), BoxError> {
    let mut out = String::with_capacity(rec.rows.len() * rec.columns.len() * 10);
    out.push_str(&rec.columns.join(","));
    out.push('\n');
    for row in &rec.rows {
        for (i, (&x, &int)) in row.iter().zip(&rec.integral).enumerate() {
            if i > 0 {
                out.push(',');
            }
            out.push_str(&fmt_number(x, int));
        }
        out.push('\n');
    }
    std::fs::write(path, out).map_err(|e| format!("cannot write {}: {e}", path.display()).into())
}

// ---------------------------------------------------------------------------------------------
// Command line
// ---------------------------------------------------------------------------------------------

fn workspace() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

pub fn fmu_dir() -> PathBuf {
    match std::env::var_os("POWERTRAIN_FMU_DIR") {
        Some(dir) if !dir.is_empty() => PathBuf::from(dir),
        _ => workspace().join("target").join("fmu"),
    }
}

pub fn import_fmu(path: &Path) -> Result<Fmi2Import, BoxError> {
    if !path.is_file() {
        return Err(format!(
            "{} does not exist (build the FMUs with `cargo xtask dist`)",
            path.display()
        )
        .into());
    }
    fmi::import::from_path(path)
        .map_err(|e| format!("fmi crate cannot import {}: {e}", path.display()).into())
}

struct Args {
    cycle: PathBuf,
    params: PathBuf,
    out: Option<PathBuf>,
    vehicle: PathBuf,
    controller: PathBuf,
    step: Option<f64>,
    duration: Option<f64>,
    quiet: bool,
}

const USAGE: &str = "usage: drive_cycle [--cycle CSV] [--params JSON] [--out DIR] [--vehicle FMU] \
[--controller FMU] [--step SECONDS] [--duration SECONDS] [--quiet]";

impl Args {
    fn parse() -> Result<Self, BoxError> {
        let mut args = Args {
            cycle: workspace().join("data/cycles/wltc-class3b.csv"),
            params: workspace().join("data/vehicles/default-suv.json"),
            out: None,
            vehicle: fmu_dir().join("HybridVehicle.fmu"),
            controller: fmu_dir().join("HybridController.fmu"),
            step: None,
            duration: None,
            quiet: false,
        };
        let mut it = std::env::args().skip(1);
        while let Some(arg) = it.next() {
            let mut value = |name: &str| {
                it.next()
                    .ok_or_else(|| format!("{name} needs a value\n{USAGE}"))
            };
            let number = |name: &str, s: String| -> Result<f64, String> {
                s.parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite() && *x > 0.0)
                    .ok_or_else(|| format!("{name}: {s:?} is not a positive number"))
            };
            match arg.as_str() {
                "--cycle" => args.cycle = value("--cycle")?.into(),
                "--params" => args.params = value("--params")?.into(),
                "--out" => args.out = Some(value("--out")?.into()),
                "--vehicle" => args.vehicle = value("--vehicle")?.into(),
                "--controller" => args.controller = value("--controller")?.into(),
                "--step" => args.step = Some(number("--step", value("--step")?)?),
                "--duration" => args.duration = Some(number("--duration", value("--duration")?)?),
                "--quiet" | "-q" => args.quiet = true,
                "-h" | "--help" => {
                    println!("{USAGE}");
                    std::process::exit(0);
                }
                other => return Err(format!("unknown argument {other:?}\n{USAGE}").into()),
            }
        }
        Ok(args)
    }
}

fn run_main() -> Result<(), BoxError> {
    let t_total = Instant::now();
    let args = Args::parse()?;
    let cycle = Cycle::load(&args.cycle)?;
    let params = ParameterFile::load(&args.params)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| workspace().join("out").join(&cycle.name));

    let vehicle = import_fmu(&args.vehicle)?;
    let controller = import_fmu(&args.controller)?;
    let vmd = vehicle.model_description();
    let cmd = controller.model_description();
    let wiring = Wiring::new(vmd, cmd)?;
    let step = args
        .step
        .or_else(|| cmd.default_experiment.as_ref().and_then(|d| d.step_size))
        .unwrap_or(DEFAULT_STEP);
    let duration = args.duration.map_or(cycle.end() - cycle.start(), |d| {
        d.min(cycle.end() - cycle.start())
    });
    if let Some(warning) = step_warning(step) {
        eprintln!("drive_cycle: warning: {warning}");
    }

    if !args.quiet {
        println!(
            "drive_cycle: {} ({} samples, {:.0} s, {:.3} km) with {} + {}",
            args.cycle.display(),
            cycle.time.len(),
            cycle.end() - cycle.start(),
            cycle.distance_km(),
            args.controller.display(),
            args.vehicle.display()
        );
        println!(
            "  parameters: {} ({} vehicle, {} controller); communication step {step} s; {:.0} s simulated",
            args.params.display(),
            params.vehicle.len(),
            params.controller.len(),
            duration
        );
        print!("{}", wiring.describe(&vmd.model_name, &cmd.model_name));
    }

    let run = run_closed_loop(
        &vehicle,
        &controller,
        &wiring,
        &params,
        &cycle,
        &RunOptions {
            step,
            duration,
            record_interval: Some(RECORD_INTERVAL),
            progress: !args.quiet,
        },
    )?;

    std::fs::create_dir_all(&out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let csv = out.join("run.csv");
    let summary_path = out.join("summary.json");
    write_csv(&csv, &run.recording)?;
    let inputs = json!({
        "cycle": args.cycle.display().to_string(),
        "params": args.params.display().to_string(),
        "vehicle_fmu": args.vehicle.display().to_string(),
        "controller_fmu": args.controller.display().to_string(),
        "connections": {
            "to_vehicle": wiring.to_vehicle.iter().map(|l| l.name.clone()).collect::<Vec<_>>(),
            "to_controller": wiring.to_controller.iter().map(|l| l.name.clone()).collect::<Vec<_>>(),
            "from_cycle": [TARGET_SPEED],
        },
    });
    let summary = summarize(&run, &cycle, &inputs, t_total.elapsed());
    let text = serde_json::to_string_pretty(&summary.json)? + "\n";
    std::fs::write(&summary_path, text)
        .map_err(|e| format!("cannot write {}: {e}", summary_path.display()))?;
    print!("{}", summary.text);
    println!(
        "wrote {} ({} rows) and {}",
        csv.display(),
        run.recording.rows.len(),
        summary_path.display()
    );
    Ok(())
}

/// The last error an FMU logged, taken by [`fmu_error`]: the fmi crate's error value only
/// says `Error`, the reason is in the logger message.
static LAST_FMU_ERROR: std::sync::Mutex<Option<String>> = std::sync::Mutex::new(None);

/// `context: error`, with the reason the FMU logged (if it logged one since the last call).
pub fn fmu_error(context: String, e: impl std::fmt::Display) -> BoxError {
    let logged = LAST_FMU_ERROR.lock().ok().and_then(|mut m| m.take());
    match logged {
        Some(reason) => format!("{context}: {reason}").into(),
        None => format!("{context}: {e}").into(),
    }
}

/// The warning for a communication step too long to track the cycle, if it is.
pub fn step_warning(step: f64) -> Option<String> {
    (step > MAX_TRACKING_STEP).then(|| {
        format!(
            "the communication step {step} s is longer than {MAX_TRACKING_STEP} s: the controller \
             sees the target speed once a step and will not track the cycle within ±2 km/h / ±1 s \
             (on WLTC class 3b, 244 s fall outside at 0.2 s and 364 s at 1 s); use --step {MAX_TRACKING_STEP} or less"
        )
    })
}

/// Prints the FMUs' warnings and errors (the fmi crate forwards the FMI logger to `log`) and
/// keeps the last error for the final line.
struct StderrLog;

impl log::Log for StderrLog {
    fn enabled(&self, metadata: &log::Metadata) -> bool {
        metadata.level() <= log::Level::Warn
    }
    fn log(&self, record: &log::Record) {
        if self.enabled(record.metadata()) {
            eprintln!(
                "[{}] {}: {}",
                record.level(),
                record.target(),
                record.args()
            );
            if record.level() == log::Level::Error {
                if let Ok(mut last) = LAST_FMU_ERROR.lock() {
                    *last = Some(record.args().to_string());
                }
            }
        }
    }
    fn flush(&self) {}
}

static STDERR_LOG: StderrLog = StderrLog;

#[allow(dead_code)] // main of the example; the benchmark includes this file as a module
fn main() -> std::process::ExitCode {
    if log::set_logger(&STDERR_LOG).is_ok() {
        log::set_max_level(log::LevelFilter::Warn);
    }
    match run_main() {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            // An FMU error no call site has claimed yet (e.g. during set-up) still names the
            // reason on the last line.
            let unclaimed = LAST_FMU_ERROR.lock().ok().and_then(|mut m| m.take());
            match unclaimed {
                Some(reason) if !e.to_string().contains(&reason) => {
                    eprintln!("drive_cycle: error: {e} ({reason})")
                }
                _ => eprintln!("drive_cycle: error: {e}"),
            }
            std::process::ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cycle_interpolates_and_bands() {
        let c = Cycle::parse("c", "time_s,speed_kmh\n0,0\n1,10\n2,10\n3,0\n").unwrap();
        assert_eq!(c.speed_kmh_at(0.5), 5.0);
        assert_eq!(c.speed_kmh_at(2.5), 5.0);
        assert_eq!(c.speed_kmh_at(-1.0), 0.0);
        assert_eq!(c.speed_kmh_at(9.0), 0.0);
        assert_eq!(c.range_kmh(0.0, 0.5), (0.0, 5.0));
        assert_eq!(c.range_kmh(0.5, 2.5), (5.0, 10.0));
        assert!((c.distance_km() - 20.0 / 3600.0).abs() < 1e-12);
    }

    #[test]
    fn steps_are_whole_but_the_last() {
        assert_eq!(step_schedule(1800.0, 0.01), (180_000, 0.01));
        assert_eq!(step_schedule(300.0, 0.01), (30_000, 0.01));
        assert_eq!(step_schedule(3.0, 1000.0), (1, 3.0));
        let (n, last) = step_schedule(2.55, 0.1);
        assert_eq!(n, 26);
        assert!((last - 0.05).abs() < 1e-12, "{last}");
        assert_eq!(step_schedule(0.0, 0.01), (0, 0.0));
    }

    #[test]
    fn warns_only_above_the_tracking_step() {
        assert!(step_warning(0.01).is_none());
        assert!(step_warning(MAX_TRACKING_STEP).is_none());
        let w = step_warning(1.0).expect("1 s warns");
        assert!(w.contains("1 s") && w.contains("0.1 s"), "{w}");
    }

    #[test]
    fn numbers_are_compact() {
        assert_eq!(fmt_number(0.0, false), "0");
        assert_eq!(fmt_number(1.5, false), "1.5");
        assert_eq!(fmt_number(16.666666666666, false), "16.6666667");
        assert_eq!(fmt_number(-2.0, true), "-2");
        assert_eq!(fmt_number(12345678.9, false), "12345678.9");
        assert_eq!(fmt_number(-1e-15, false), "0");
    }
}
