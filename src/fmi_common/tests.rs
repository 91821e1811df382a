//! The shared layer on a real model (the Clutch), without C: a communication step run as its
//! internal steps (what FMI 3.0 intermediate update and early return do) gives the same bits
//! as the whole step (what FMI 2.0 does); discrete events are reported in the internal step
//! they happen in; FMU states carry the API that made them.

use super::instance::{Component, Instance, Interface};
use super::logger::Logger;
use crate::models::clutch::Clutch;
use crate::variables::VarType;

fn clutch(interface: Interface) -> Instance<Clutch> {
    let mut i = Instance::<Clutch>::new(
        Logger::new(None, std::ptr::null_mut(), "clutch", false),
        Err("no resources".into()),
        interface,
    );
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    let vr = |name: &str| {
        <Clutch as crate::model::Model>::info()
            .variables
            .iter()
            .find(|v| v.name == name)
            .unwrap()
            .value_reference
    };
    i.set_real(&[vr("inputTorque"), vr("loadTorque")], &[150.0, 40.0])
        .unwrap();
    i.exit_initialization_mode().unwrap();
    i.set_real(&[vr("solenoidCurrent")], &[1.2]).unwrap();
    i
}

fn outputs(i: &Instance<Clutch>) -> Vec<u64> {
    let info = <Clutch as crate::model::Model>::info();
    let reals: Vec<u32> = info
        .variables
        .iter()
        .filter(|v| v.var_type == VarType::Real)
        .map(|v| v.value_reference)
        .collect();
    let mut out = vec![0.0; reals.len()];
    i.get_real(&reals, &mut out).unwrap();
    out.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn internal_steps_one_by_one_give_the_bits_of_the_whole_step() {
    let mut whole = clutch(Interface::Fmi2);
    let mut split = clutch(Interface::Fmi3);
    let mut events = 0;
    for k in 0..100 {
        whole.do_step(whole.time(), 0.01, false).unwrap();
        let plan = split.plan_step(split.time(), 0.01).unwrap();
        assert_eq!(plan.n, 10, "maxInternalStep is 1 ms");
        for j in 0..plan.n {
            events += usize::from(split.do_substep(&plan, j).unwrap().event);
        }
        assert_eq!(outputs(&whole), outputs(&split), "step {k}");
        assert_eq!(whole.time().to_bits(), split.time().to_bits());
    }
    assert!(events >= 1, "the engagement locks the clutch: an event");
}

#[test]
fn an_internal_step_out_of_order_is_refused() {
    let mut i = clutch(Interface::Fmi3);
    let plan = i.plan_step(0.0, 0.01).unwrap();
    assert!(i.do_substep(&plan, 3).is_err());
}

#[test]
fn a_state_of_the_other_api_is_refused_with_a_message() {
    let two = clutch(Interface::Fmi2);
    let three = clutch(Interface::Fmi3);
    // SAFETY: states made and freed by these instances only.
    unsafe {
        let state = two.get_fmu_state(std::ptr::null_mut()).unwrap();
        let bytes = two.serialize_fmu_state(state).unwrap();
        let e = three.deserialize_fmu_state(&bytes).unwrap_err();
        assert!(e.contains("FMI 2.0 state of Clutch"), "{e}");
        let mut three_mut = clutch(Interface::Fmi3);
        let e = three_mut.set_fmu_state(state).unwrap_err();
        assert!(e.contains("other FMI version"), "{e}");
        two.free_fmu_state(state).unwrap();
        // The FMI 3.0 instance restores its own state bit-exactly.
        let own = three.get_fmu_state(std::ptr::null_mut()).unwrap();
        let bytes = three.serialize_fmu_state(own).unwrap();
        let back = three.deserialize_fmu_state(&bytes).unwrap();
        assert_eq!(three.serialize_fmu_state(back).unwrap(), bytes);
        three.free_fmu_state(own).unwrap();
        three.free_fmu_state(back).unwrap();
    }
}

#[test]
fn fmi3_messages_name_step_mode() {
    let i = Instance::<Clutch>::new(
        Logger::new(None, std::ptr::null_mut(), "clutch", false),
        Err("no resources".into()),
        Interface::Fmi3,
    );
    let e = i.check(super::state_machine::Call::Terminate).unwrap_err();
    assert!(e.contains("StepMode"), "{e}");
}
