//! The Gearbox FMU: the six-speed Lepelletier automatic with five electro-hydraulic shift
//! elements and the built-in pressure control (spec sections 2 to 4). The shafts at its ports
//! are speed-driven: each couples to the port speed through a torsional spring-damper, and the
//! port torques are the torques those compliances apply to the connected shafts.

mod params;
mod variables;

use crate::components::lepelletier::{Element, Gear, GearTrain, GearTrainParams};
use crate::components::shift_control::{CapacityMap, Feedback, ShiftCalibration, ShiftControl};
use crate::components::shift_monitor::ShiftMonitor;
use crate::components::wet_clutch::{WetClutch, WetClutchParams};
use crate::mechanics::{
    operators, solver, FrictionMode, Network, NetworkState, Node, StepInputs, StepResult, Workspace,
};
use crate::model::{Log, Model};
use crate::variables::{ModelInfo, RealVar, Values};
use crate::{log_event, log_warning};
use serde::{Deserialize, Serialize};
use variables as vars;

/// The outputs of one element, in the order of [`Element::ALL`].
struct ElementVars {
    command: RealVar,
    current: RealVar,
    pressure: RealVar,
    capacity: RealVar,
    torque: RealVar,
    slip: RealVar,
    state: crate::variables::IntegerVar,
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
    port_coupling_work: f64,
    initial_spring: f64,
}

#[derive(Clone, Serialize, Deserialize)]
pub struct Gearbox {
    elements: [WetClutchParams; 5],
    clutches: [WetClutch; 5],
    maps: [CapacityMap; 5],
    train_params: GearTrainParams,
    train: GearTrain,
    net: Network,
    state: NetworkState,
    input_coupling: usize,
    output_coupling: usize,
    calibration: ShiftCalibration,
    control: ShiftControl,
    external_valves: bool,
    jerk_filter: f64,
    tie_up_ratio: f64,
    max_step: f64,
    currents: [f64; 5],
    loss_torque: [f64; 3],
    energies: Energies,
    monitor: ShiftMonitor,
    tie_up: bool,
    last_gear: i32,
    result: StepResult,
    #[serde(skip)]
    ws: Workspace,
}

/// The gear the inputs ask for: the lock before neutral before the demand.
fn demanded_gear(values: &Values) -> Gear {
    if values.boolean(vars::TRANSMISSION_LOCK) {
        Gear::Lock
    } else if values.boolean(vars::NEUTRAL) {
        Gear::Neutral
    } else {
        // The FMI layer has checked the range −1..6.
        Gear::from_demand(values.integer(vars::GEAR_DEMAND)).unwrap_or(Gear::Neutral)
    }
}

fn body(n: Node) -> usize {
    match n {
        Node::Body(i) => i,
        _ => unreachable!("gear train members are bodies"),
    }
}

impl Gearbox {
    fn element_mode(&self, e: Element) -> FrictionMode {
        self.state.mode[self.train.element[e.index()]]
    }

    fn check_inputs(values: &Values) -> Result<(), String> {
        for (name, v) in [
            ("inputSpeed", vars::INPUT_SPEED),
            ("outputSpeed", vars::OUTPUT_SPEED),
        ] {
            let x = values.real(v);
            if !x.is_finite() {
                return Err(format!("{name} = {x} is not finite"));
            }
        }
        Ok(())
    }

    fn commanded_currents(&self, values: &Values) -> [f64; 5] {
        let mut c = [0.0; 5];
        for (k, ev) in ELEMENT_VARS.iter().enumerate() {
            c[k] = values.real(ev.command);
        }
        c
    }

    /// Torque into the gearbox at its input (positive when the engine drives it).
    fn drive_torque(&self) -> f64 {
        -self.result.coupling_torque[self.input_coupling]
    }

    fn feedback(&self) -> ([bool; 5], [f64; 5]) {
        let mut locked = [false; 5];
        let mut slip = [0.0; 5];
        for e in Element::ALL {
            let k = self.train.element[e.index()];
            locked[e.index()] = self.state.mode[k] == FrictionMode::Locked;
            slip[e.index()] = self.state.slip(&self.net, k);
        }
        (locked, slip)
    }

    /// The driving gear whose elements are all locked, if exactly one is.
    fn locked_gear(&self) -> Option<Gear> {
        let (locked, _) = self.feedback();
        let mask = Element::ALL.iter().fold(0u8, |m, e| {
            if locked[e.index()] {
                m | 1 << e.index()
            } else {
                m
            }
        });
        let mut found = Gear::DRIVING
            .iter()
            .filter(|g| g.elements() & mask == g.elements());
        match (found.next(), found.next()) {
            (Some(g), None) => Some(*g),
            _ => None,
        }
    }

    fn engaged_mask(&self) -> usize {
        let mut mask = 0;
        for e in Element::ALL {
            let i = e.index();
            let engaged = match self.element_mode(e) {
                FrictionMode::Locked => true,
                FrictionMode::Slipping => {
                    self.clutches[i].capacity(&self.elements[i])
                        > self.tie_up_ratio * self.maps[i].full_capacity()
                }
            };
            if engaged {
                mask |= 1 << i;
            }
        }
        mask
    }

    fn ratio(&self, gear: Gear) -> f64 {
        self.train_params.closed_form_ratio(gear).unwrap_or(0.0)
    }

    fn capacities(&self) -> ([f64; 5], [f64; 5]) {
        let mut cap = [0.0; 5];
        let mut stat = [0.0; 5];
        for i in 0..5 {
            // Network friction elements are numbered as the shift elements (built first).
            cap[self.train.element[i]] = self.clutches[i].capacity(&self.elements[i]);
            stat[self.train.element[i]] = self.clutches[i].static_capacity(&self.elements[i]);
        }
        (cap, stat)
    }

    fn write_outputs(&self, values: &mut Values) {
        let r = &self.result;
        values.set_real(vars::INPUT_TORQUE, r.coupling_torque[self.input_coupling]);
        values.set_real(vars::OUTPUT_TORQUE, r.coupling_torque[self.output_coupling]);
        let gear = self
            .locked_gear()
            .map(Gear::number)
            .unwrap_or(match self.control.source() {
                Some(g) => g.number(),
                None => 0,
            });
        values.set_integer(vars::GEAR, gear);
        values.set_boolean(
            vars::SHIFT_ACTIVE,
            !self.external_valves && self.control.active(),
        );
        values.set_integer(vars::SHIFT_PHASE, self.control.phase() as i32);
        values.set_real(
            vars::TORQUE_REDUCTION_REQUEST,
            self.control.torque_reduction_request,
        );
        values.set_boolean(vars::TIE_UP, self.tie_up);
        for e in Element::ALL {
            let i = e.index();
            let k = self.train.element[i];
            let ev = &ELEMENT_VARS[i];
            values.set_real(ev.current, self.currents[i]);
            values.set_real(ev.pressure, self.clutches[i].chamber_pressure());
            values.set_real(ev.capacity, self.clutches[i].capacity(&self.elements[i]));
            values.set_real(ev.torque, r.friction_torque[k]);
            values.set_real(ev.slip, self.state.slip(&self.net, k));
            let state = match self.state.mode[k] {
                FrictionMode::Locked => 2,
                FrictionMode::Slipping if self.clutches[i].capacity(&self.elements[i]) > 0.0 => 1,
                FrictionMode::Slipping => 0,
            };
            values.set_integer(ev.state, state);
        }
        let q = &self.monitor.last;
        values.set_real(vars::LAST_SHIFT_DURATION, q.duration);
        values.set_real(vars::LAST_SHIFT_PEAK_JERK, q.peak_jerk);
        values.set_real(vars::LAST_SHIFT_ENERGY, q.energy);
        values.set_real(vars::LAST_SHIFT_FLARE, q.flare);
        values.set_integer(vars::SHIFT_COUNT, self.monitor.count);
        values.set_real(
            vars::INTERNAL_INPUT_SPEED,
            self.state.omega[body(self.train.input)],
        );
        values.set_real(
            vars::INTERNAL_OUTPUT_SPEED,
            self.state.omega[body(self.train.output)],
        );
        let en = &self.energies;
        let spring = self.state.spring_energy(&self.net);
        values.set_real(vars::energy::INPUT, en.input);
        values.set_real(vars::energy::OUTPUT, en.output);
        values.set_real(vars::energy::FRICTION, en.friction);
        values.set_real(vars::energy::MESH, en.mesh);
        values.set_real(vars::energy::DRAG, en.drag);
        values.set_real(
            vars::energy::COMPLIANCE,
            en.port_coupling_work - (spring - en.initial_spring),
        );
        values.set_real(
            vars::energy::STORED,
            self.state.kinetic_energy(&self.net) + spring,
        );
    }

    /// One internal sub-step.
    fn substep(&mut self, values: &Values, t_end: f64, h: f64, log: &mut dyn Log) {
        let demand = demanded_gear(values);
        if self.external_valves {
            self.currents = self.commanded_currents(values);
        } else {
            let (locked, slip) = self.feedback();
            let fb = Feedback {
                locked,
                slip,
                drive_torque: self.drive_torque(),
                torque_factors: &self.train.torque_factors,
                maps: &self.maps,
            };
            self.control.step(demand, &fb, &self.calibration, h);
            self.currents = self.control.currents;
            if let Some((from, to)) = self.control.started {
                log_event!(
                    log,
                    "t = {t_end:.4} s: shift {} → {} begins",
                    from.number(),
                    to.number()
                );
                self.monitor.start(self.ratio(from), self.ratio(to));
            }
        }
        for i in 0..5 {
            self.clutches[i].step(&self.elements[i], self.currents[i], h);
        }
        let (cap, stat) = self.capacities();
        let driven = [
            values.real(vars::INPUT_SPEED),
            values.real(vars::OUTPUT_SPEED),
        ];
        let modes_before = self.state.mode.clone();
        let inputs = step_inputs(&self.net, &self.loss_torque, &cap, &stat, &driven);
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
        // Energy accounts.
        let r = &self.result;
        let friction: f64 = self.train.element.iter().map(|&k| r.friction_work[k]).sum();
        self.energies.input += r.driven_work[0];
        self.energies.output -= r.driven_work[1];
        self.energies.friction += friction;
        self.energies.mesh -= r.pair_work.iter().sum::<f64>();
        self.energies.drag += self
            .net
            .frictions
            .iter()
            .filter_map(|f| f.drag_coupling)
            .map(|c| r.coupling_work[c])
            .sum::<f64>();
        self.energies.port_coupling_work +=
            r.coupling_work[self.input_coupling] + r.coupling_work[self.output_coupling];
        // Mesh losses for the next step from this step's reactions.
        let mut loss = [0.0; 3];
        self.train
            .mesh_loss_torques(&r.constraint_reaction, &self.state.omega, &mut loss);
        self.loss_torque = loss;
        // Shift quality.
        let w_in = self.state.omega[body(self.train.input)];
        let w_out = self.state.omega[body(self.train.output)];
        let t_out = r.coupling_torque[self.output_coupling];
        self.monitor
            .sample(h, self.jerk_filter, t_out, w_in, w_out, friction);
        if let Some((from, to, duration)) = self.control.finished {
            self.monitor.finish();
            let q = self.monitor.last;
            log_event!(
                log,
                "t = {t_end:.4} s: shift {} → {} done in {duration:.3} s, peak jerk {:.0} N·m/s, energy {:.1} J, flare {:.1} rad/s",
                from.number(),
                to.number(),
                q.peak_jerk,
                q.energy,
                q.flare
            );
        }
        // Element state changes and tie-up.
        if log.enabled(crate::model::LogCategory::Events) {
            for e in Element::ALL {
                let k = self.train.element[e.index()];
                if self.state.mode[k] != modes_before[k] {
                    let what = if self.state.mode[k] == FrictionMode::Locked {
                        "locks"
                    } else {
                        "slips"
                    };
                    log_event!(log, "t = {t_end:.4} s: {} {what}", e.name());
                }
            }
        }
        let lock_wanted = demand == Gear::Lock
            || self.control.target() == Some(Gear::Lock)
            || self.control.engaged == Gear::Lock;
        let tie_up = self.train.immobile[self.engaged_mask()] && !lock_wanted;
        if tie_up != self.tie_up {
            if tie_up {
                let names: Vec<&str> = Element::ALL
                    .iter()
                    .filter(|e| self.engaged_mask() & (1 << e.index()) != 0)
                    .map(|e| e.name())
                    .collect();
                log_warning!(log, "t = {t_end:.4} s: tie-up: {} are engaged and cannot turn together; the gear train brakes", names.join(" + "));
            } else {
                log_event!(log, "t = {t_end:.4} s: tie-up ended");
            }
        }
        self.tie_up = tie_up;
        let gear = self.locked_gear().map_or(0, Gear::number);
        if gear != self.last_gear {
            log_event!(log, "t = {t_end:.4} s: gear {gear} engaged");
            self.last_gear = gear;
        }
    }
}

/// The gearbox has no external torques on its bodies (all enter through the compliances).
const ZERO_TORQUE: [f64; 16] = [0.0; 16];

fn step_inputs<'a>(
    net: &Network,
    loss_torque: &'a [f64; 3],
    capacity: &'a [f64],
    static_capacity: &'a [f64],
    driven: &'a [f64; 2],
) -> StepInputs<'a> {
    StepInputs {
        torque: &ZERO_TORQUE[..net.body_count()],
        driven_speed: driven,
        capacity,
        static_capacity,
        pair_torque: loss_torque,
    }
}

impl Model for Gearbox {
    fn info() -> &'static ModelInfo {
        &vars::INFO
    }

    fn initialize(
        values: &mut Values,
        _start_time: f64,
        log: &mut dyn Log,
    ) -> Result<Self, String> {
        Self::check_inputs(values)?;
        let train_params = params::gear_train(values)?;
        let elements = params::elements(values)?;
        let calibration = params::calibration(values)?;
        let external_valves = values.boolean(vars::EXTERNAL_VALVE_CONTROL);
        let mut net = Network::new();
        let input = net.body(values.real(vars::INPUT_SHAFT_INERTIA));
        let output = net.body(values.real(vars::OUTPUT_SHAFT_INERTIA));
        let train = GearTrain::build(&mut net, input, output, &train_params);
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
        let gear = demanded_gear(values);
        let control = ShiftControl::new(gear, &calibration);
        let maps: [CapacityMap; 5] = std::array::from_fn(|i| {
            let p = &elements[i];
            CapacityMap::new(calibration.hold_current, |current| {
                WetClutch::steady(p, current).capacity(p)
            })
        });
        let mut model = Gearbox {
            clutches: std::array::from_fn(|i| WetClutch::steady(&elements[i], 0.0)),
            elements,
            maps,
            train_params,
            train,
            state: NetworkState::new(&net, vec![0.0; net.body_count()]),
            net,
            input_coupling,
            output_coupling,
            calibration,
            control,
            external_valves,
            jerk_filter: values.real(vars::shift::JERK_FILTER_TIME_CONSTANT),
            tie_up_ratio: values.real(vars::shift::TIE_UP_CAPACITY_RATIO),
            max_step: values.real(vars::MAX_INTERNAL_STEP),
            currents: [0.0; 5],
            loss_torque: [0.0; 3],
            energies: Energies::default(),
            monitor: ShiftMonitor::new(0.0),
            tie_up: false,
            last_gear: 0,
            result: StepResult::default(),
            ws: Workspace::default(),
        };
        // Hydraulics in steady state for the start currents.
        model.currents = if external_valves {
            model.commanded_currents(values)
        } else {
            model.control.currents
        };
        for i in 0..5 {
            model.clutches[i] = WetClutch::steady(&model.elements[i], model.currents[i]);
        }
        // Shaft speeds consistent with the engaged elements, closest to the port speeds.
        let (cap, stat) = model.capacities();
        let locked: Vec<bool> = cap.iter().map(|c| *c > 0.0).collect();
        let n = model.net.body_count();
        let mut guess = vec![0.0; n];
        let mut weights = vec![1e-6; n];
        guess[body(input)] = values.real(vars::INPUT_SPEED);
        guess[body(output)] = values.real(vars::OUTPUT_SPEED);
        weights[body(input)] = 1.0;
        weights[body(output)] = 1.0;
        model.state.omega = operators::consistent_speeds(&model.net, &locked, &guess, &weights);
        let driven = [
            values.real(vars::INPUT_SPEED),
            values.real(vars::OUTPUT_SPEED),
        ];
        let inputs = step_inputs(&model.net, &model.loss_torque, &cap, &stat, &driven);
        solver::evaluate(
            &model.net,
            &mut model.state,
            &inputs,
            model.max_step,
            &mut model.ws,
            &mut model.result,
        );
        model.energies.initial_spring = model.state.spring_energy(&model.net);
        model.last_gear = model.locked_gear().map_or(0, Gear::number);
        model.monitor = ShiftMonitor::new(model.result.coupling_torque[output_coupling]);
        log_event!(log, "start: gear {} engaged", model.last_gear);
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
        let substeps = (step / self.max_step).ceil().max(1.0) as usize;
        let h = step / substeps as f64;
        for k in 0..substeps {
            self.substep(values, time + (k + 1) as f64 * h, h, log);
        }
        self.write_outputs(values);
        Ok(())
    }
}
