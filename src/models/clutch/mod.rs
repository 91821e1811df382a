//! The Clutch FMU: a wet multi-plate clutch with its hydraulic actuator between two rigid
//! inertias (spec section 2). The input side carries `inputTorque`, the output side the load
//! `loadTorque` (positive opposes forward rotation).

mod variables;

use crate::components::wet_clutch::{WetClutch, WetClutchParams};
use crate::mechanics::{
    solver, FrictionMode, Network, NetworkState, Node, StepInputs, StepResult, Workspace,
};
use crate::model::{Log, Model};
use crate::variables::{ModelInfo, Values};
use crate::{log_event, read_wet_clutch_params};
use serde::{Deserialize, Serialize};
use variables as vars;

/// The friction element's index in the network.
const CLUTCH: usize = 0;

#[derive(Clone, Serialize, Deserialize)]
pub struct Clutch {
    params: WetClutchParams,
    clutch: WetClutch,
    net: Network,
    state: NetworkState,
    max_step: f64,
    dissipated: f64,
    result: StepResult,
    #[serde(skip)]
    ws: Workspace,
}

impl Clutch {
    fn inputs(values: &Values) -> [f64; 2] {
        [
            values.real(vars::INPUT_TORQUE),
            -values.real(vars::LOAD_TORQUE),
        ]
    }

    fn check_inputs(values: &Values) -> Result<(), String> {
        crate::model::check_finite(
            values,
            &[
                ("inputTorque", vars::INPUT_TORQUE),
                ("loadTorque", vars::LOAD_TORQUE),
            ],
        )
    }

    fn locked(&self) -> bool {
        self.state.mode[CLUTCH] == FrictionMode::Locked
    }

    fn write_outputs(&self, values: &mut Values) {
        let omega = &self.state.omega;
        values.set_real(vars::INPUT_SPEED, omega[0]);
        values.set_real(vars::OUTPUT_SPEED, omega[1]);
        values.set_real(vars::SLIP_SPEED, omega[0] - omega[1]);
        values.set_boolean(vars::LOCKED, self.locked());
        values.set_real(
            vars::TRANSMITTED_TORQUE,
            self.result.friction_torque[CLUTCH],
        );
        values.set_real(vars::TORQUE_CAPACITY, self.clutch.capacity(&self.params));
        values.set_real(vars::APPLIED_PRESSURE, self.clutch.applied_pressure());
        values.set_real(vars::CHAMBER_PRESSURE, self.clutch.chamber_pressure());
        values.set_real(
            vars::EFFECTIVE_PRESSURE,
            self.clutch.effective_pressure(&self.params),
        );
        values.set_real(vars::PISTON_STROKE, self.clutch.stroke(&self.params));
        values.set_real(vars::DISSIPATED_ENERGY, self.dissipated);
    }
}

impl Model for Clutch {
    fn info() -> &'static ModelInfo {
        &vars::INFO
    }

    fn check_restored(&self, reference: &Self) -> Result<(), String> {
        use crate::model::{same, within};
        same("params", &self.params, &reference.params)?;
        same("net", &self.net, &reference.net)?;
        same("max_step", &self.max_step, &reference.max_step)?;
        within("dissipated", self.dissipated, 0.0, f64::MAX)?;
        self.clutch.check_restored()
    }

    fn initialize(
        values: &mut Values,
        _start_time: f64,
        log: &mut dyn Log,
    ) -> Result<Self, String> {
        let params = read_wet_clutch_params!(values, vars, "")?;
        Self::check_inputs(values)?;
        let mut net = Network::new();
        let input = net.body(values.real(vars::INPUT_INERTIA));
        let output = net.body(values.real(vars::OUTPUT_INERTIA));
        net.friction(input, output, 0.0);
        debug_assert!(matches!((input, output), (Node::Body(0), Node::Body(1))));
        let state = NetworkState::new(
            &net,
            vec![
                values.real(vars::INPUT_SPEED_START),
                values.real(vars::OUTPUT_SPEED_START),
            ],
        );
        let clutch = WetClutch::steady(&params, values.real(vars::SOLENOID_CURRENT));
        let max_step = values.real(vars::MAX_INTERNAL_STEP);
        let mut model = Clutch {
            params,
            clutch,
            net,
            state,
            max_step,
            dissipated: 0.0,
            result: StepResult::default(),
            ws: Workspace::default(),
        };
        let torque = Self::inputs(values);
        let capacity = [model.clutch.capacity(&model.params)];
        let static_capacity = [model.clutch.static_capacity(&model.params)];
        let inputs = StepInputs {
            torque: &torque,
            driven_speed: &[],
            capacity: &capacity,
            static_capacity: &static_capacity,
            pair_torque: &[],
        };
        solver::evaluate(
            &model.net,
            &mut model.state,
            &inputs,
            max_step,
            &mut model.ws,
            &mut model.result,
        );
        if model.locked() {
            log_event!(
                log,
                "start: clutch locked, carrying {:.3} N·m",
                model.result.friction_torque[CLUTCH]
            );
        }
        model.write_outputs(values);
        Ok(model)
    }

    fn do_step(
        &mut self,
        values: &mut Values,
        time: f64,
        step: f64,
        log: &mut dyn Log,
    ) -> Result<(), String> {
        Self::check_inputs(values)?;
        let current = values.real(vars::SOLENOID_CURRENT);
        let torque = Self::inputs(values);
        let max_step = self.max_step;
        crate::model::for_each_substep(time, step, max_step, |t, h| {
            let was_locked = self.locked();
            self.clutch.step(&self.params, current, h);
            let capacity = [self.clutch.capacity(&self.params)];
            let static_capacity = [self.clutch.static_capacity(&self.params)];
            let inputs = StepInputs {
                torque: &torque,
                driven_speed: &[],
                capacity: &capacity,
                static_capacity: &static_capacity,
                pair_torque: &[],
            };
            solver::step(
                &self.net,
                &mut self.state,
                &inputs,
                h,
                &mut self.ws,
                &mut self.result,
            );
            self.dissipated += self.result.friction_work[CLUTCH];
            if self.locked() != was_locked {
                if self.locked() {
                    log_event!(
                        log,
                        "clutch locked (slip reached zero) in the sub-step ending at t = {t:.6} s"
                    );
                } else {
                    log_event!(
                        log,
                        "clutch breaks away in the sub-step ending at t = {t:.6} s: the torque it must carry exceeds its static capacity {:.3} N·m",
                        static_capacity[0]
                    );
                }
            }
        })?;
        self.write_outputs(values);
        Ok(())
    }
}
