//! The automatic transmission as a unit: gear train, five wet shift elements with their
//! hydraulics, the built-in pressure control, shift-quality monitor and tie-up detection. It
//! lives inside a rotational network owned by a model (the Gearbox FMU puts port compliances
//! around it, the HybridVehicle its whole drivetrain) and is advanced in two halves around the
//! network step: [`Transmission::before_network_step`] runs the control and the hydraulics,
//! [`Transmission::after_network_step`] reads the network's answer.

use super::lepelletier::{Element, Gear, GearTrain, GearTrainParams};
use super::shift_control::{
    last_before, CapacityMap, Feedback, ShiftCalibration, ShiftControl, SourceReport,
};
use super::shift_monitor::{Sample, ShiftMonitor};
use super::wet_clutch::{WetClutch, WetClutchParams};
use crate::mechanics::{FrictionMode, Network, NetworkState, Node, StepResult};
use crate::model::{Log, LogCategory};
use crate::{log_event, log_warning};
use serde::{Deserialize, Serialize};

/// Everything needed to build a transmission.
pub struct TransmissionParams {
    pub gear_train: GearTrainParams,
    pub elements: [WetClutchParams; 5],
    pub shift: ShiftSettings,
    pub external_valves: bool,
}

/// The settings a calibration engineer may change on a running transmission: the pressure
/// control's calibration and the shift monitor's jerk filter and tie-up threshold.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShiftSettings {
    pub calibration: ShiftCalibration,
    pub jerk_filter: f64,
    pub tie_up_ratio: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Transmission {
    pub elements: [WetClutchParams; 5],
    pub clutches: [WetClutch; 5],
    maps: [CapacityMap; 5],
    pub gear_train_params: GearTrainParams,
    pub train: GearTrain,
    calibration: ShiftCalibration,
    pub control: ShiftControl,
    pub external_valves: bool,
    jerk_filter: f64,
    tie_up_ratio: f64,
    /// Settings tuned while a shift ran: they take effect when no shift runs any more, so a
    /// shift is carried out with one calibration from start to end.
    pending: Option<ShiftSettings>,
    /// Currents applied to the five valves in the last step.
    pub currents: [f64; 5],
    /// Mesh-loss torques of the three planetary paths for the next network step.
    pub loss_torque: [f64; 3],
    pub monitor: ShiftMonitor,
    pub tie_up: bool,
    last_gear: i32,
}

/// Where in the seal friction's band below the action point an element waits: at the action
/// pressure less this share of F_f/A. A piston coming from the plates stays on them there (the
/// seals hold it against the return spring), pressing them with at most (1 − share)·F_f
/// (0.04 N·m of capacity on the default elements), so the capacity follows the current within
/// a valve time constant. (1 % of the band, 84 Pa on the default elements, keeps it inside.)
///
/// Below the band the piston backs off. The kiss point used to be the capacity map's sample
/// below the action point, 1.12 of the band on the default elements: the piston crept off the
/// plates (towards 0.12 mm, with a time constant of 2.8 s), and at the start of a kickdown's
/// handover its re-landing took some 20 ms of flow-limited stroke, after which the capacity
/// came all at once (power-on 4 -> 3 at 3/4 load: 12.4 m/s³, now 5.5). Nearer the action
/// point the waiting element presses the plates harder: light kickdowns lock twice, and the
/// little capacity left can catch the input as it creeps up to synchronous, so that the
/// element locks before any handover (Gearbox rig, kickdown 4 -> 3 at 150 N·m: still at a
/// share of 0.95). Shift map (default vehicle; share → shifts meeting every target):
/// 0.46 → 382, 0.69 → 391, 0.81 → 399, 0.9 → 399, 0.95 → 400, 0.99 → 400; the sample below
/// the action point 384.
const KISS_FRICTION_SHARE: f64 = 0.99;

/// Each element's steady current → capacity characteristic up to the hold current (the
/// pressure control never asks for more), with its kiss point.
fn capacity_maps(elements: &[WetClutchParams; 5], hold_current: f64) -> [CapacityMap; 5] {
    std::array::from_fn(|i| {
        let e = &elements[i];
        let a = &e.actuator;
        let kiss_pressure = a.action_pressure() - KISS_FRICTION_SHARE * a.friction_pressure();
        let kiss = last_before(0.0, hold_current, |current| {
            WetClutch::steady(e, current).applied_pressure() >= kiss_pressure
        });
        CapacityMap::new(
            hold_current,
            |current| WetClutch::steady(e, current).capacity(e),
            kiss,
        )
    })
}

impl Transmission {
    /// Checks a transmission restored from an FMU state against `reference`, built from the
    /// same parameters (see `Model::check_restored`). Shift settings tuned during a shift may
    /// still wait for it to end: then the waiting ones are the parameters' and those in force
    /// are the previous ones, which must still be consistent in themselves.
    pub fn check_restored(&self, reference: &Self) -> Result<(), String> {
        use crate::model::{same, within};
        same("transmission.elements", &self.elements, &reference.elements)?;
        same(
            "transmission.gear_train_params",
            &self.gear_train_params,
            &reference.gear_train_params,
        )?;
        same("transmission.train", &self.train, &reference.train)?;
        same(
            "transmission.external_valves",
            &self.external_valves,
            &reference.external_valves,
        )?;
        let wanted = reference.shift_settings();
        match &self.pending {
            None => {
                same(
                    "transmission.shift settings",
                    &self.shift_settings(),
                    &wanted,
                )?;
                same("transmission.maps", &self.maps, &reference.maps)?;
            }
            Some(pending) => {
                same("transmission.pending shift settings", pending, &wanted)?;
                self.calibration
                    .validate("")
                    .map_err(|e| format!("the shift calibration in force: {e}"))?;
                same(
                    "transmission.maps",
                    &self.maps,
                    &capacity_maps(&self.elements, self.calibration.hold_current),
                )?;
            }
        }
        self.control.check_restored()?;
        within(
            "transmission.last_gear",
            f64::from(self.last_gear),
            -1.0,
            6.0,
        )?;
        for c in &self.clutches {
            c.check_restored()?;
        }
        Ok(())
    }
}

fn body(n: Node) -> usize {
    match n {
        Node::Body(i) => i,
        _ => unreachable!("gear train members are bodies"),
    }
}

impl Transmission {
    /// Adds the gear train between `input` and `output` of `net`, in `gear` with the
    /// hydraulics in steady state (for the commanded currents with external valve control).
    pub fn new(
        net: &mut Network,
        input: Node,
        output: Node,
        p: TransmissionParams,
        gear: Gear,
        commanded: [f64; 5],
    ) -> Self {
        let train = GearTrain::build(net, input, output, &p.gear_train);
        let control = ShiftControl::new(gear, &p.shift.calibration);
        let maps = capacity_maps(&p.elements, p.shift.calibration.hold_current);
        let currents = if p.external_valves {
            commanded
        } else {
            control.currents
        };
        let clutches = std::array::from_fn(|i| WetClutch::steady(&p.elements[i], currents[i]));
        Transmission {
            elements: p.elements,
            clutches,
            maps,
            gear_train_params: p.gear_train,
            train,
            calibration: p.shift.calibration,
            control,
            external_valves: p.external_valves,
            jerk_filter: p.shift.jerk_filter,
            tie_up_ratio: p.shift.tie_up_ratio,
            pending: None,
            currents,
            loss_torque: [0.0; 3],
            monitor: ShiftMonitor::new(0.0),
            tie_up: false,
            last_gear: 0,
        }
    }

    /// Takes over tuned shift settings (already checked). They take effect at the start of the
    /// next internal step in which no shift runs: at once between shifts, else when the running
    /// shift has ended, so that the next shift is the first to use them.
    pub fn tune(&mut self, settings: ShiftSettings) {
        self.pending = Some(settings);
    }

    /// The settings in force (not those waiting for the running shift to end).
    pub fn shift_settings(&self) -> ShiftSettings {
        ShiftSettings {
            calibration: self.calibration.clone(),
            jerk_filter: self.jerk_filter,
            tie_up_ratio: self.tie_up_ratio,
        }
    }

    fn apply_pending(&mut self, t_end: f64, log: &mut dyn Log) {
        if self.control.active() {
            return;
        }
        let Some(p) = self.pending.take() else {
            return;
        };
        if p.calibration.hold_current != self.calibration.hold_current {
            self.maps = capacity_maps(&self.elements, p.calibration.hold_current);
        }
        self.calibration = p.calibration;
        self.jerk_filter = p.jerk_filter;
        self.tie_up_ratio = p.tie_up_ratio;
        log_event!(
            log,
            "t = {t_end:.4} s: tuned shift calibration takes effect"
        );
    }

    /// Which network friction elements are the shift elements' (for sizing capacity arrays).
    pub fn friction_index(&self, e: Element) -> usize {
        self.train.element[e.index()]
    }

    /// Writes the kinetic and static capacities of the five elements into the network arrays.
    pub fn capacities(&self, capacity: &mut [f64], static_capacity: &mut [f64]) {
        for i in 0..5 {
            let k = self.train.element[i];
            capacity[k] = self.clutches[i].capacity(&self.elements[i]);
            static_capacity[k] = self.clutches[i].static_capacity(&self.elements[i]);
        }
    }

    /// Elements that hold at the start (for consistent initial speeds).
    pub fn initially_locked(&self, locked: &mut [bool]) {
        for i in 0..5 {
            locked[self.train.element[i]] = self.clutches[i].capacity(&self.elements[i]) > 0.0;
        }
    }

    fn feedback(&self, net: &Network, state: &NetworkState) -> ([bool; 5], [f64; 5]) {
        let mut locked = [false; 5];
        let mut slip = [0.0; 5];
        for i in 0..5 {
            let k = self.train.element[i];
            locked[i] = state.mode[k] == FrictionMode::Locked;
            slip[i] = state.slip(net, k);
        }
        (locked, slip)
    }

    /// The driving gear whose elements are all locked, if exactly one is.
    pub fn locked_gear(&self, state: &NetworkState) -> Option<Gear> {
        // (Only the modes: the slips `feedback` also computes are not needed here.)
        let mask = (0..5).fold(0u8, |m, i| {
            if state.mode[self.train.element[i]] == FrictionMode::Locked {
                m | 1 << i
            } else {
                m
            }
        });
        Gear::driving_gear_locked_by(mask)
    }

    /// The gear for the `gear` output: the locked one, during a shift the one being left.
    pub fn gear_number(&self, state: &NetworkState) -> i32 {
        self.locked_gear(state)
            .map(Gear::number)
            .unwrap_or(match self.control.source() {
                Some(g) => g.number(),
                None => 0,
            })
    }

    /// 0 open, 1 slipping, 2 locked.
    pub fn element_state(&self, state: &NetworkState, i: usize) -> i32 {
        match state.mode[self.train.element[i]] {
            FrictionMode::Locked => 2,
            FrictionMode::Slipping if self.clutches[i].capacity(&self.elements[i]) > 0.0 => 1,
            FrictionMode::Slipping => 0,
        }
    }

    fn engaged_mask(&self, state: &NetworkState) -> usize {
        let mut mask = 0;
        for i in 0..5 {
            let engaged = match state.mode[self.train.element[i]] {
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
        self.gear_train_params
            .closed_form_ratio(gear)
            .unwrap_or(0.0)
    }

    /// Call once after the initial network evaluation.
    pub fn start(&mut self, state: &NetworkState, output_torque: f64) {
        self.last_gear = self.locked_gear(state).map_or(0, Gear::number);
        self.monitor = ShiftMonitor::new(output_torque);
    }

    /// Runs the pressure control (or takes the commanded currents) and the hydraulics.
    /// `drive_torque` is the torque flowing into the gear train at its input (positive when
    /// driven); `source` what the input's torque sources report, where the plant knows it
    /// (see [`Feedback::source`]).
    #[allow(clippy::too_many_arguments)]
    pub fn before_network_step(
        &mut self,
        net: &Network,
        state: &NetworkState,
        demand: Gear,
        commanded: [f64; 5],
        drive_torque: f64,
        source: Option<SourceReport>,
        t_end: f64,
        h: f64,
        log: &mut dyn Log,
    ) {
        self.apply_pending(t_end, log);
        if self.external_valves {
            self.currents = commanded;
        } else {
            let (locked, slip) = self.feedback(net, state);
            let fb = Feedback {
                locked,
                slip,
                drive_torque,
                source,
                input_speed: state.omega[body(self.train.input)],
                output_speed: state.omega[body(self.train.output)],
                chamber_pressure: std::array::from_fn(|i| self.clutches[i].chamber_pressure()),
                ratios: &self.train.ratios,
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
                self.monitor
                    .start(self.ratio(from), self.ratio(to), to.elements(), locked);
            }
        }
        for i in 0..5 {
            self.clutches[i].step(&self.elements[i], self.currents[i], h);
        }
    }

    /// Reads the network's answer: mesh losses for the next step, shift quality, element and
    /// tie-up events. `vehicle_acceleration` (where a vehicle is modelled) feeds the ride
    /// metrics of the shift monitor. Returns the friction work of the five elements in the step.
    #[allow(clippy::too_many_arguments)]
    pub fn after_network_step(
        &mut self,
        state: &NetworkState,
        modes_before: &[FrictionMode],
        result: &StepResult,
        demand: Gear,
        output_torque: f64,
        vehicle_acceleration: Option<f64>,
        t_end: f64,
        h: f64,
        log: &mut dyn Log,
    ) -> f64 {
        let element_work: [f64; 5] =
            std::array::from_fn(|i| result.friction_work[self.train.element[i]]);
        let friction: f64 = element_work.iter().sum();
        let mut loss = [0.0; 3];
        self.train
            .mesh_loss_torques(&result.constraint_reaction, &state.omega, &mut loss);
        self.loss_torque = loss;
        if log.enabled(LogCategory::Events) {
            for e in Element::ALL {
                let k = self.train.element[e.index()];
                if state.mode[k] != modes_before[k] {
                    let what = if state.mode[k] == FrictionMode::Locked {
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
        let mask = self.engaged_mask(state);
        let tie_up = self.train.immobile[mask] && !lock_wanted;
        if tie_up != self.tie_up {
            if tie_up {
                let names: Vec<&str> = Element::ALL
                    .iter()
                    .filter(|e| mask & (1 << e.index()) != 0)
                    .map(|e| e.name())
                    .collect();
                log_warning!(
                    log,
                    "t = {t_end:.4} s: tie-up: {} are engaged and cannot turn together; the gear train brakes",
                    names.join(" + ")
                );
            } else {
                log_event!(log, "t = {t_end:.4} s: tie-up ended");
            }
        }
        self.tie_up = tie_up;
        self.monitor.sample(&Sample {
            h,
            tau: self.jerk_filter,
            output_torque,
            w_in: state.omega[body(self.train.input)],
            w_out: state.omega[body(self.train.output)],
            element_work,
            phase: self.control.step_phase,
            tie_up,
            locked: std::array::from_fn(|i| {
                state.mode[self.train.element[i]] == FrictionMode::Locked
            }),
            vehicle_acceleration,
        });
        if let Some(a) = self.control.adapted {
            let name = a.element.name();
            let ms = |s: f64| s * 1e3;
            if a.at_limit {
                log_warning!(
                    log,
                    "t = {t_end:.4} s: {name} landed {:.1} ms after its fill pulse (aim {:.1} ms); its fill adaptation is at its limit, {:+.2} ms (the fill adaptation range): its fill volume differs from the calibration by more than the adaptation corrects; recalibrate the fill pulse time",
                    ms(a.landing_delay),
                    ms(self.calibration.fill_landing_delay),
                    ms(a.correction)
                );
            } else {
                log_event!(
                    log,
                    "t = {t_end:.4} s: {name} landed {:.1} ms after its fill pulse (aim {:.1} ms); fill adaptation {:+.2} ms",
                    ms(a.landing_delay),
                    ms(self.calibration.fill_landing_delay),
                    ms(a.correction)
                );
            }
        }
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
        let gear = self.locked_gear(state).map_or(0, Gear::number);
        if gear != self.last_gear {
            log_event!(log, "t = {t_end:.4} s: gear {gear} engaged");
            self.last_gear = gear;
        }
        friction
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::components::clutch_actuator::{self as actuator, ActuatorParams};
    use crate::components::table::Table1D;
    use crate::components::valve::ValveParams;
    use crate::components::wet_clutch::PlatePack;

    fn element(seal_friction: f64) -> WetClutchParams {
        WetClutchParams {
            valve: ValveParams {
                characteristic: Table1D::new(vec![0.0, 0.1, 1.0], vec![0.0, 0.0, 17.5e5], "valve")
                    .unwrap(),
                time_constant: 0.005,
            },
            actuator: ActuatorParams {
                seal_friction,
                ..actuator::tests::params()
            },
            plates: PlatePack {
                surfaces: 8.0,
                radius: 0.08,
                friction_coefficient: 0.12,
                static_ratio: 1.2,
            },
        }
    }

    #[test]
    fn elements_wait_inside_the_friction_band_below_the_action_point() {
        for friction in [50.0, 20.0, 0.0] {
            let e = element(friction);
            let maps = capacity_maps(&std::array::from_fn(|_| e.clone()), 1.0);
            let pressure = |i: f64| WetClutch::steady(&e, i).applied_pressure();
            let (a, band) = (&e.actuator, e.actuator.friction_pressure());
            let kiss = pressure(maps[0].kiss_current());
            let wanted = a.action_pressure() - KISS_FRICTION_SHARE * band;
            assert!(
                (kiss - wanted).abs() < 5.0,
                "{friction} N: {kiss} Pa, not {wanted}"
            );
            let action = maps[0].action_current();
            assert!((pressure(action) - a.action_pressure()).abs() < 5.0);
            assert!(WetClutch::steady(&e, action + 2e-6).capacity(&e) > 0.0);
        }
    }
}
