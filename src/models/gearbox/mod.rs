//! The Gearbox FMU: the six-speed Lepelletier automatic with five electro-hydraulic shift
//! elements and the built-in pressure control (spec sections 2 to 4). The shafts at its ports
//! are speed-driven: each couples to the port speed through a torsional spring-damper, and the
//! port torques are the torques those compliances apply to the connected shafts.

mod variables;

use crate::components::lepelletier::{Element, Gear};
use crate::components::transmission::Transmission;
use crate::mechanics::{
    operators, solver, Network, NetworkState, Node, StepInputs, StepResult, Workspace,
};
use crate::model::{Log, Model};
use crate::variables::{IntegerVar, ModelInfo, RealVar, Values};
use crate::{log_event, log_warning, read_shift_settings, read_transmission_params};
use serde::{Deserialize, Serialize};
use variables as vars;

/// The variables of one element, in the order of [`Element::ALL`].
struct ElementVars {
    command: RealVar,
    current: RealVar,
    pressure: RealVar,
    capacity: RealVar,
    torque: RealVar,
    slip: RealVar,
    state: IntegerVar,
}

macro_rules! element_vars {
    ($m:ident) => {
        ElementVars {
            command: vars::$m::SOLENOID_CURRENT_COMMAND,
            current: vars::$m::SOLENOID_CURRENT,
            pressure: vars::$m::PRESSURE,
            capacity: vars::$m::CAPACITY,
            torque: vars::$m::TORQUE,
            slip: vars::$m::SLIP_SPEED,
            state: vars::$m::STATE,
        }
    };
}

const ELEMENT_VARS: [ElementVars; 5] = [
    element_vars!(c1),
    element_vars!(c2),
    element_vars!(c3),
    element_vars!(b1),
    element_vars!(b2),
];

/// Energy accounts since the start [J].
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
struct Energies {
    input: f64,
    output: f64,
    friction: f64,
    mesh: f64,
    drag: f64,
    compliance: f64,
}

#[derive(Clone, Serialize, Deserialize)]
pub struct Gearbox {
    transmission: Transmission,
    net: Network,
    state: NetworkState,
    input_shaft: usize,
    output_shaft: usize,
    input_coupling: usize,
    output_coupling: usize,
    max_step: f64,
    energies: Energies,
    result: StepResult,
    #[serde(skip)]
    ws: Workspace,
}

fn demanded_gear(values: &Values) -> Gear {
    Gear::requested(
        values.boolean(vars::TRANSMISSION_LOCK),
        values.boolean(vars::NEUTRAL),
        values.integer(vars::GEAR_DEMAND),
    )
}

fn commanded_currents(values: &Values) -> [f64; 5] {
    std::array::from_fn(|i| values.real(ELEMENT_VARS[i].command))
}

/// The gearbox has no external torques on its bodies (all enter through the compliances).
const ZERO_TORQUE: [f64; 16] = [0.0; 16];

/// Capacities of the network's friction elements (the five shift elements only).
type Capacities = ([f64; 5], [f64; 5]);

impl Gearbox {
    fn check_inputs(values: &Values) -> Result<(), String> {
        crate::model::check_finite(
            values,
            &[
                ("inputSpeed", vars::INPUT_SPEED),
                ("outputSpeed", vars::OUTPUT_SPEED),
            ],
        )
    }

    fn capacities(&self) -> Capacities {
        let (mut cap, mut stat) = ([0.0; 5], [0.0; 5]);
        self.transmission.capacities(&mut cap, &mut stat);
        (cap, stat)
    }

    fn write_outputs(&self, values: &mut Values) {
        let (r, tr) = (&self.result, &self.transmission);
        values.set_real(vars::INPUT_TORQUE, r.coupling_torque[self.input_coupling]);
        values.set_real(vars::OUTPUT_TORQUE, r.coupling_torque[self.output_coupling]);
        values.set_integer(vars::GEAR, tr.gear_number(&self.state));
        values.set_boolean(
            vars::SHIFT_ACTIVE,
            !tr.external_valves && tr.control.active(),
        );
        values.set_integer(vars::SHIFT_PHASE, tr.control.phase() as i32);
        values.set_real(
            vars::TORQUE_REDUCTION_REQUEST,
            tr.control.torque_reduction_request,
        );
        values.set_boolean(vars::TIE_UP, tr.tie_up);
        for e in Element::ALL {
            let i = e.index();
            let k = tr.friction_index(e);
            let ev = &ELEMENT_VARS[i];
            values.set_real(ev.current, tr.currents[i]);
            values.set_real(ev.pressure, tr.clutches[i].chamber_pressure());
            values.set_real(ev.capacity, tr.clutches[i].capacity(&tr.elements[i]));
            values.set_real(ev.torque, r.friction_torque[k]);
            values.set_real(ev.slip, self.state.slip(&self.net, k));
            values.set_integer(ev.state, tr.element_state(&self.state, i));
        }
        crate::write_shift_quality!(values, vars, &tr.monitor);
        crate::write_fill_adaptation!(values, vars, &tr.control);
        values.set_real(vars::LAST_SHIFT_PEAK_JERK, tr.monitor.last.peak_jerk);
        values.set_real(
            vars::INTERNAL_INPUT_SPEED,
            self.state.omega[self.input_shaft],
        );
        values.set_real(
            vars::INTERNAL_OUTPUT_SPEED,
            self.state.omega[self.output_shaft],
        );
        let en = &self.energies;
        let spring = self.state.spring_energy(&self.net);
        values.set_real(vars::energy::INPUT, en.input);
        values.set_real(vars::energy::OUTPUT, en.output);
        values.set_real(vars::energy::FRICTION, en.friction);
        values.set_real(vars::energy::MESH, en.mesh);
        values.set_real(vars::energy::DRAG, en.drag);
        values.set_real(vars::energy::COMPLIANCE, en.compliance);
        values.set_real(
            vars::energy::STORED,
            self.state.kinetic_energy(&self.net) + spring,
        );
    }

    /// One internal sub-step.
    fn substep(&mut self, values: &Values, t_end: f64, h: f64, log: &mut dyn Log) {
        let demand = demanded_gear(values);
        // Torque into the gearbox at its input (positive when the engine drives it).
        let drive_torque = -self.result.coupling_torque[self.input_coupling];
        self.transmission.before_network_step(
            &self.net,
            &self.state,
            demand,
            commanded_currents(values),
            drive_torque,
            // Driven by a speed, the gearbox does not know its source's torque.
            None,
            t_end,
            h,
            log,
        );
        let (cap, stat) = self.capacities();
        let driven = [
            values.real(vars::INPUT_SPEED),
            values.real(vars::OUTPUT_SPEED),
        ];
        let modes_before = self.state.mode.clone();
        let inputs = StepInputs {
            torque: &ZERO_TORQUE[..self.net.body_count()],
            driven_speed: &driven,
            capacity: &cap,
            static_capacity: &stat,
            pair_torque: &self.transmission.loss_torque,
        };
        solver::step(
            &self.net,
            &mut self.state,
            &inputs,
            h,
            &mut self.ws,
            &mut self.result,
        );
        if self.result.unresolved {
            log_warning!(
                log,
                "t = {t_end:.4} s: the friction state of the gear train did not settle in one step"
            );
        }
        let r = &self.result;
        let friction = self.transmission.after_network_step(
            &self.state,
            &modes_before,
            r,
            demand,
            r.coupling_torque[self.output_coupling],
            None,
            t_end,
            h,
            log,
        );
        let en = &mut self.energies;
        en.input += r.driven_work[0];
        en.output -= r.driven_work[1];
        en.friction += friction;
        en.mesh -= r.pair_work.iter().sum::<f64>();
        en.drag += self
            .net
            .frictions
            .iter()
            .filter_map(|f| f.drag_coupling)
            .map(|c| r.coupling_work[c])
            .sum::<f64>();
        en.compliance +=
            r.coupling_damping[self.input_coupling] + r.coupling_damping[self.output_coupling];
    }
}

impl Model for Gearbox {
    fn info() -> &'static ModelInfo {
        &vars::INFO
    }

    fn check_restored(&self, reference: &Self) -> Result<(), String> {
        use crate::model::same;
        self.transmission.check_restored(&reference.transmission)?;
        same("net", &self.net, &reference.net)?;
        let ports = |m: &Self| {
            (
                m.input_shaft,
                m.output_shaft,
                m.input_coupling,
                m.output_coupling,
            )
        };
        same("port indices", &ports(self), &ports(reference))?;
        same("max_step", &self.max_step, &reference.max_step)
    }

    fn initialize(
        values: &mut Values,
        _start_time: f64,
        log: &mut dyn Log,
    ) -> Result<Self, String> {
        Self::check_inputs(values)?;
        let params = read_transmission_params!(values, vars, "")?;
        let mut net = Network::new();
        let input = net.body(values.real(vars::INPUT_SHAFT_INERTIA));
        let output = net.body(values.real(vars::OUTPUT_SHAFT_INERTIA));
        let transmission = Transmission::new(
            &mut net,
            input,
            output,
            params,
            demanded_gear(values),
            commanded_currents(values),
        );
        let port_in = net.driven();
        let port_out = net.driven();
        let input_coupling = net.coupling(
            input,
            port_in,
            values.real(vars::input_shaft::STIFFNESS),
            values.real(vars::input_shaft::DAMPING),
        );
        let output_coupling = net.coupling(
            output,
            port_out,
            values.real(vars::output_shaft::STIFFNESS),
            values.real(vars::output_shaft::DAMPING),
        );
        debug_assert!(net.body_count() <= ZERO_TORQUE.len());
        let (Node::Body(input_shaft), Node::Body(output_shaft)) = (input, output) else {
            unreachable!("bodies")
        };
        let mut model = Gearbox {
            transmission,
            state: NetworkState::new(&net, vec![0.0; net.body_count()]),
            net,
            input_shaft,
            output_shaft,
            input_coupling,
            output_coupling,
            max_step: values.real(vars::MAX_INTERNAL_STEP),
            energies: Energies::default(),
            result: StepResult::default(),
            ws: Workspace::default(),
        };
        // Shaft speeds consistent with the engaged elements, closest to the port speeds.
        let mut locked = vec![false; model.net.frictions.len()];
        model.transmission.initially_locked(&mut locked);
        let n = model.net.body_count();
        let mut guess = vec![0.0; n];
        let mut weights = vec![1e-6; n];
        guess[input_shaft] = values.real(vars::INPUT_SPEED);
        guess[output_shaft] = values.real(vars::OUTPUT_SPEED);
        weights[input_shaft] = 1.0;
        weights[output_shaft] = 1.0;
        model.state.omega =
            operators::consistent_speeds(&model.net, &locked, &guess, &weights, &[]);
        let (cap, stat) = model.capacities();
        let driven = [
            values.real(vars::INPUT_SPEED),
            values.real(vars::OUTPUT_SPEED),
        ];
        let inputs = StepInputs {
            torque: &ZERO_TORQUE[..n],
            driven_speed: &driven,
            capacity: &cap,
            static_capacity: &stat,
            pair_torque: &model.transmission.loss_torque,
        };
        solver::evaluate(
            &model.net,
            &mut model.state,
            &inputs,
            model.max_step,
            &mut model.ws,
            &mut model.result,
        );
        model
            .transmission
            .start(&model.state, model.result.coupling_torque[output_coupling]);
        log_event!(
            log,
            "start: gear {} engaged",
            model.transmission.gear_number(&model.state)
        );
        model.write_outputs(values);
        Ok(model)
    }

    /// The tunable parameters are the `shift.*` settings: they take effect at the next shift
    /// (at once between shifts; a running shift ends with the settings it started with).
    fn parameters_changed(&mut self, values: &Values, _log: &mut dyn Log) -> Result<(), String> {
        let settings = read_shift_settings!(values, vars, "")?;
        self.transmission.tune(settings);
        Ok(())
    }

    fn do_step(
        &mut self,
        values: &mut Values,
        time: f64,
        step: f64,
        log: &mut dyn Log,
    ) -> Result<(), String> {
        Self::check_inputs(values)?;
        let max_step = self.max_step;
        crate::model::for_each_substep(time, step, max_step, |t_end, h| {
            self.substep(values, t_end, h, log)
        })?;
        self.write_outputs(values);
        Ok(())
    }
}
