//! The FMI layer's rules for tunable parameters (FMI 2.0, section 2.2.7), on a probe model
//! made for them: tunable Real, Integer and Boolean parameters can be set in step mode and
//! reach the model for its next step; a value the model refuses is undone; out-of-range
//! values and fixed parameters are refused; the FMU state carries tuned values.

use super::instance::{Component, Instance, Interface};
use super::logger::{self, Logger};
use super::status::Status;
use crate::model::{Log, Model};
use crate::variables::{Causality, ModelInfo, Start, Values, VarType, Variability, VariableInfo};
use serde::{Deserialize, Serialize};

/// A variable of the probe: (type, index in its value array), (causality, variability).
const fn var(
    name: &'static str,
    vr: u32,
    (var_type, index): (VarType, usize),
    (causality, variability): (Causality, Variability),
    start: Start,
    max: Option<f64>,
) -> VariableInfo {
    VariableInfo {
        name,
        value_reference: vr,
        var_type,
        index,
        causality,
        variability,
        start,
        min: Some(0.0),
        max,
        unit: "1",
        description: "probe",
    }
}

const GAIN: u32 = 0;
const OFFSET: u32 = 1;
const COUNT: u32 = 2;
const ON: u32 = 3;
const OUT: u32 = 4;

static VARIABLES: [VariableInfo; 5] = [
    var(
        "gain",
        GAIN,
        (VarType::Real, 0),
        (Causality::Parameter, Variability::Tunable),
        Start::Real(1.0),
        Some(10.0),
    ),
    var(
        "offset",
        OFFSET,
        (VarType::Real, 1),
        (Causality::Parameter, Variability::Fixed),
        Start::Real(0.0),
        None,
    ),
    var(
        "count",
        COUNT,
        (VarType::Integer, 0),
        (Causality::Parameter, Variability::Tunable),
        Start::Integer(1),
        Some(5.0),
    ),
    var(
        "on",
        ON,
        (VarType::Boolean, 0),
        (Causality::Parameter, Variability::Tunable),
        Start::Boolean(false),
        None,
    ),
    var(
        "out",
        OUT,
        (VarType::Real, 2),
        (Causality::Output, Variability::Continuous),
        Start::None,
        None,
    ),
];
static BY_VALUE_REFERENCE: [u32; 5] = [0, 1, 2, 3, 4];
static INFO: ModelInfo = ModelInfo {
    model_name: "Probe",
    guid: "{tunable-probe}",
    instantiation_token: "{tunable-probe-3}",
    version: "1",
    variables: &VARIABLES,
    by_value_reference: &BY_VALUE_REFERENCE,
    log_categories: &logger::CATEGORIES,
    n_real: 3,
    n_integer: 1,
    n_boolean: 1,
};

/// out = gain · count (+ 100 when on) + offset, from the parameters it has taken over.
#[derive(Clone, PartialEq, Serialize, Deserialize)]
struct Probe {
    gain: f64,
    count: i32,
    on: bool,
    offset: f64,
}

impl Probe {
    fn take(values: &Values) -> Result<(f64, i32, bool), String> {
        let count = values.integers[0];
        if count == 3 {
            return Err("count = 3 is not allowed with this probe".into());
        }
        Ok((values.reals[0], count, values.booleans[0]))
    }
}

impl Model for Probe {
    fn info() -> &'static ModelInfo {
        &INFO
    }
    fn initialize(values: &mut Values, _: f64, _: &mut dyn Log) -> Result<Self, String> {
        let (gain, count, on) = Self::take(values)?;
        Ok(Probe {
            gain,
            count,
            on,
            offset: values.reals[1],
        })
    }
    fn parameters_changed(&mut self, values: &Values, _: &mut dyn Log) -> Result<(), String> {
        (self.gain, self.count, self.on) = Self::take(values)?;
        Ok(())
    }
    fn check_restored(&self, reference: &Self) -> Result<(), String> {
        crate::model::same("probe", self, reference)
    }
    fn do_step(
        &mut self,
        values: &mut Values,
        _: f64,
        _: f64,
        _: &mut dyn Log,
    ) -> Result<(), String> {
        let on = if self.on { 100.0 } else { 0.0 };
        values.reals[2] = self.gain * f64::from(self.count) + on + self.offset;
        Ok(())
    }
}

fn running() -> Instance<Probe> {
    let mut i = Instance::<Probe>::new(
        Logger::new(None, std::ptr::null_mut(), "probe", false),
        Err("no resources".into()),
        Interface::Fmi2,
    );
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i
}

/// One step from the instance's time; returns `out` after it.
fn step(i: &mut Instance<Probe>, t: f64) -> f64 {
    i.do_step(t, 0.1, true).unwrap();
    let mut out = [0.0];
    i.get_real(&[OUT], &mut out).unwrap();
    out[0]
}

#[test]
fn tunable_parameters_of_each_type_reach_the_model_for_the_next_step() {
    let mut i = running();
    assert_eq!(step(&mut i, 0.0), 1.0);
    assert_eq!(i.set_real(&[GAIN], &[2.5]), Ok(Status::Ok));
    assert_eq!(step(&mut i, 0.1), 2.5);
    assert_eq!(i.set_integer(&[COUNT], &[4]), Ok(Status::Ok));
    assert_eq!(step(&mut i, 0.2), 10.0);
    assert_eq!(i.set_boolean(&[ON], &[1]), Ok(Status::Ok));
    assert_eq!(step(&mut i, 0.3), 110.0);
}

#[test]
fn a_value_the_model_refuses_is_undone() {
    let mut i = running();
    i.set_integer(&[COUNT], &[2]).unwrap();
    let e = i.set_integer(&[COUNT], &[3]).unwrap_err();
    assert!(
        e.contains("count = 3") && e.contains("previous value is kept"),
        "{e}"
    );
    let mut count = [0];
    i.get_integer(&[COUNT], &mut count).unwrap();
    assert_eq!(count, [2]);
    assert_eq!(step(&mut i, 0.0), 2.0);
}

#[test]
fn out_of_range_and_fixed_parameters_are_refused_in_step_mode() {
    let mut i = running();
    let e = i.set_real(&[GAIN], &[11.0]).unwrap_err();
    assert!(e.contains("gain") && e.contains("range"), "{e}");
    let e = i.set_integer(&[COUNT], &[-1]).unwrap_err();
    assert!(e.contains("count") && e.contains("range"), "{e}");
    let e = i.set_real(&[OFFSET], &[1.0]).unwrap_err();
    assert!(e.contains("offset is a fixed parameter"), "{e}");
    // A refused call with a tunable and a fixed one changes neither.
    assert!(i.set_real(&[GAIN, OFFSET], &[3.0, 1.0]).is_err());
    let mut v = [0.0; 2];
    i.get_real(&[GAIN, OFFSET], &mut v).unwrap();
    assert_eq!(v, [1.0, 0.0]);
    assert_eq!(step(&mut i, 0.0), 1.0);
}

#[test]
fn the_fmu_state_carries_tuned_values() {
    let mut i = running();
    i.set_real(&[GAIN], &[4.0]).unwrap();
    // SAFETY: a null *FMUstate asks for a new state; the pointers used below are the ones
    // these calls returned, and each is freed once.
    unsafe {
        let state = i.get_fmu_state(std::ptr::null_mut()).unwrap();
        let bytes = i.serialize_fmu_state(state).unwrap();
        i.set_real(&[GAIN], &[7.0]).unwrap();
        assert_eq!(step(&mut i, 0.0), 7.0);
        i.set_fmu_state(state).unwrap();
        assert_eq!(step(&mut i, 0.0), 4.0);
        i.free_fmu_state(state).unwrap();
        let mut other = running();
        let restored = other.deserialize_fmu_state(&bytes).unwrap();
        other.set_fmu_state(restored).unwrap();
        other.free_fmu_state(restored).unwrap();
        assert_eq!(step(&mut other, 0.0), 4.0);
    }
}
