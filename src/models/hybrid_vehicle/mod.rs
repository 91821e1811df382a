//! The HybridVehicle FMU: the whole hybrid drivetrain and the vehicle as one plant (spec
//! sections 1 to 5). Topology, engine side first:
//!
//! ```text
//! ICE + DMF primary ─(DMF spring)─ DMF secondary = ring ┐
//!                                  MG rotor     = sun  ├ input planetary set (K0 locks ring to sun)
//!                       gearbox input shaft = carrier ┘
//! carrier ─ Lepelletier gearbox ─ final drive ─ wheels + vehicle mass (brakes, rolling
//! resistance, aerodynamic drag, grade)
//! ```
//!
//! Everything mechanical is one rotational network: the engine's friction, K0, the five shift
//! elements, the friction brakes and the rolling resistance are friction elements that stick
//! and slip, so the vehicle stands still on its brakes and the engine on its friction without
//! chattering.

mod params;
mod variables;

use crate::components::battery::{Battery, BatteryParams};
use crate::components::clutch_drag::DragLaw;
use crate::components::engine_thermal::{EngineThermal, ThermalParams};
use crate::components::grade::Grade;
use crate::components::ice::{Ice, IceEvent, IceParams};
use crate::components::lepelletier::Gear;
use crate::components::mesh_loss::mesh_loss_torque;
use crate::components::motor_generator::MgParams;
use crate::components::shift_control::SourceReport;
use crate::components::transmission::Transmission;
use crate::components::tyre::TyreParams;
use crate::components::wet_clutch::{WetClutch, WetClutchParams};
use crate::mechanics::{
    operators, solver, FrictionMode, Network, NetworkState, Node, StepInputs, StepResult, Workspace,
};
use crate::model::{Log, Model};
use crate::variables::{ModelInfo, Values};
use crate::{
    log_event, log_warning, read_shift_settings, read_transmission_params, read_wet_clutch_params,
};
use params::{VehicleParams, GRAVITY};
use serde::{Deserialize, Serialize};
use variables as vars;

/// Indices of the bodies in the network.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct Bodies {
    engine: usize,
    ring: usize,
    mg: usize,
    carrier: usize,
    gearbox_output: usize,
    /// The driven wheels (with rigid tyres also the vehicle: then `vehicle` is this body).
    wheel: usize,
    /// The vehicle mass and the undriven wheels, at the wheel radius.
    vehicle: usize,
    /// The contact patch of the driven tyres (between grip and tread deflection).
    patch: Option<usize>,
}

/// Indices of the network elements the model drives or reads.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct Elements {
    ice_friction: usize,
    k0: usize,
    brake: usize,
    rolling: usize,
    dmf: usize,
    ice_viscous: usize,
    input_pgs_row: usize,
    final_drive_row: usize,
    input_pgs_loss: usize,
    final_drive_loss: usize,
    /// The one-way clutch between the ring (DMF secondary) and the housing, if fitted.
    one_way_clutch: Option<usize>,
    /// Tyre grip limit (wheel to patch) and tread deflection (patch to vehicle), unless rigid.
    grip: Option<usize>,
    tyre: Option<usize>,
}

/// The nonlinear part of an open wet clutch's drag: the network's linear drag coupling (c·Δω,
/// implicit) plus a torque pair carrying the rest of the drag law (explicit).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct DragPair {
    coupling: usize,
    pair: usize,
    coefficient: f64,
}

/// Energy accounts since the start [J].
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
struct Energies {
    fuel: f64,
    battery: f64,
    road: f64,
    brake: f64,
    ice_loss: f64,
    ice_friction: f64,
    mg_loss: f64,
    battery_loss: f64,
    auxiliary: f64,
    clutch_loss: f64,
    gear_loss: f64,
    dmf_loss: f64,
    inverter_loss: f64,
    clutch_drag: f64,
    tyre_loss: f64,
    initial_stored: f64,
}

#[derive(Clone, Serialize, Deserialize)]
pub struct HybridVehicle {
    vehicle: VehicleParams,
    ice_params: IceParams,
    mg_params: MgParams,
    battery_params: BatteryParams,
    k0_params: WetClutchParams,
    input_pgs_efficiency: f64,
    z_input: f64,
    thermal_params: ThermalParams,
    tyre_params: TyreParams,
    drag_law: DragLaw,
    /// Viscosity and clearance factor of the drag law (constant: fixed parameters).
    drag_film: f64,
    drag_pairs: Vec<DragPair>,
    one_way_capacity: f64,
    ice: Ice,
    thermal: EngineThermal,
    battery: Battery,
    k0: WetClutch,
    transmission: Transmission,
    net: Network,
    state: NetworkState,
    b: Bodies,
    e: Elements,
    max_step: f64,
    torque: Vec<f64>,
    capacity: Vec<f64>,
    static_capacity: Vec<f64>,
    pair_torque: Vec<f64>,
    mg_torque: f64,
    /// Auxiliary load the battery supplies in the current sub-step [W] (shed at socMin).
    aux_power: f64,
    /// Which end of the SOC window the battery is at: -1 socMin, +1 socMax, 0 inside.
    soc_limit: i8,
    mg_range: (f64, f64),
    mg_limited: bool,
    mg_electric_power: f64,
    brake_torque: f64,
    brake_limited: bool,
    /// How long `iceOn` has been set with the engine not running below its firing speed, and
    /// whether that has been reported (once per such stretch).
    ice_unfired_time: f64,
    ice_unfired_warned: bool,
    fuel_mass_flow: f64,
    fuel_mass: f64,
    distance: f64,
    /// The vehicle's mean acceleration over the last step, from its speed change [m/s²]: the
    /// `vehicleAcceleration` output and what the shift metrics see. (The solver's acceleration
    /// is that of the step's last sub-interval: where an event split the step, such as a gear
    /// mesh's relative speed passing zero, it showed a one-step spike of 0.1 m/s² that the speed
    /// never had, 90 m/s³ to a master differentiating the output.)
    vehicle_acceleration: f64,
    energies: Energies,
    result: StepResult,
    #[serde(skip)]
    ws: Workspace,
    /// Scratch copies of the speeds and friction modes at the start of a sub-step.
    #[serde(skip)]
    omega0: Vec<f64>,
    #[serde(skip)]
    modes_before: Vec<FrictionMode>,
    /// The road grade's cosine and sine, for the grade they were computed for.
    #[serde(skip)]
    grade: Option<Grade>,
}

/// How long `iceOn` may be set with the engine not firing before a warning [s]: a start by
/// cranking through the transmission lock takes about 0.15 s (test_hybrid_unfired_engine.py).
const UNFIRED_WARNING_TIME: f64 = 1.0;

fn demanded_gear(values: &Values) -> Gear {
    Gear::requested(
        values.boolean(vars::TRANSMISSION_LOCK),
        values.boolean(vars::NEUTRAL),
        values.integer(vars::GEAR_DEMAND),
    )
}

fn commanded_currents(values: &Values) -> [f64; 5] {
    use vars::gearbox as g;
    [
        values.real(g::c1::SOLENOID_CURRENT_COMMAND),
        values.real(g::c2::SOLENOID_CURRENT_COMMAND),
        values.real(g::c3::SOLENOID_CURRENT_COMMAND),
        values.real(g::b1::SOLENOID_CURRENT_COMMAND),
        values.real(g::b2::SOLENOID_CURRENT_COMMAND),
    ]
}

fn node_speed(omega: &[f64], n: Node) -> f64 {
    match n {
        Node::Body(i) => omega[i],
        _ => 0.0,
    }
}

fn body(n: Node) -> usize {
    match n {
        Node::Body(i) => i,
        _ => unreachable!("a body"),
    }
}

impl HybridVehicle {
    fn check_inputs(values: &Values) -> Result<(), String> {
        crate::model::check_finite(
            values,
            &[
                ("iceTorqueRequest", vars::ICE_TORQUE_REQUEST),
                ("mgTorqueRequest", vars::MG_TORQUE_REQUEST),
                ("brakeTorqueRequest", vars::BRAKE_TORQUE_REQUEST),
            ],
        )
    }

    fn vehicle_speed(&self) -> f64 {
        self.state.omega[self.b.vehicle] * self.vehicle.wheel_radius
    }

    /// Normal load of the driven axle now (the load transfer from the last step's
    /// acceleration).
    fn driven_axle_load(&self, grade: &Grade) -> f64 {
        let a = self
            .result
            .acceleration
            .get(self.b.vehicle)
            .map_or(0.0, |x| x * self.vehicle.wheel_radius);
        self.tyre_params
            .normal_load_at(self.vehicle.mass, GRAVITY, grade, a)
    }

    /// Sets the capacities, external torques and pair torques of the coming network step.
    fn prepare_network_inputs(&mut self, values: &Values) {
        let grade = Grade::cached(&mut self.grade, values.real(vars::ROAD_GRADE));
        let v = &self.vehicle;
        let w = &self.state.omega;
        // Friction elements.
        self.transmission
            .capacities(&mut self.capacity, &mut self.static_capacity);
        let k0_cap = self.k0.capacity(&self.k0_params);
        self.capacity[self.e.k0] = k0_cap;
        self.static_capacity[self.e.k0] = self.k0.static_capacity(&self.k0_params);
        // Engine friction, raised while cold: f·T0 here and (f − 1)·c1·|ω| on top of the
        // network's warm viscous damper c1, so that the engine feels f·(T0 + c1·ω).
        let f = self.ice.friction_factor;
        let ice_friction = f * self.ice_params.friction_torque
            + (f - 1.0) * self.ice_params.viscous_friction * w[self.b.engine].abs();
        self.capacity[self.e.ice_friction] = ice_friction;
        self.static_capacity[self.e.ice_friction] = ice_friction;
        // One-way clutch: holds the ring against turning backwards (and stops it if it does),
        // overruns freely forwards. While locked it keeps holding as long as it pushed the
        // ring forwards in the last step; a forward drive frees it (one step later).
        if let Some(o) = self.e.one_way_clutch {
            // (Locked, the ring's speed is round-off: only the torque tells the direction.)
            let engaged = if self.state.mode[o] == FrictionMode::Locked {
                self.result.friction_torque.get(o).is_some_and(|t| *t < 0.0)
            } else {
                w[self.b.ring] < 0.0
            };
            let c = if engaged { self.one_way_capacity } else { 0.0 };
            self.capacity[o] = c;
            self.static_capacity[o] = c;
        }
        self.capacity[self.e.brake] = self.brake_torque;
        self.static_capacity[self.e.brake] = self.brake_torque;
        let rolling = v.mass * GRAVITY * v.rolling_resistance * grade.cos * v.wheel_radius;
        self.capacity[self.e.rolling] = rolling;
        self.static_capacity[self.e.rolling] = rolling;
        if let Some(g) = self.e.grip {
            let load = self.driven_axle_load(&grade);
            let (peak, sliding) = self.tyre_params.capacities(load, self.vehicle.wheel_radius);
            self.capacity[g] = sliding;
            self.static_capacity[g] = peak;
        }
        // External torques (speed-dependent ones taken at the start of the step).
        self.torque.iter_mut().for_each(|t| *t = 0.0);
        self.torque[self.b.engine] = self
            .ice
            .indicated_torque(&self.ice_params, w[self.b.engine]);
        self.torque[self.b.mg] = self.mg_torque;
        let speed = w[self.b.vehicle] * v.wheel_radius;
        let aero = 0.5 * v.air_density * v.drag_area * speed * speed.abs();
        let climbing = v.mass * GRAVITY * grade.sin;
        self.torque[self.b.vehicle] = -(aero + climbing) * v.wheel_radius;
        // Mesh losses: transmission, input planetary set, final drive (from the last reactions).
        self.pair_torque[..3].copy_from_slice(&self.transmission.loss_torque);
        let pgs_reaction = self.reaction(self.e.input_pgs_row);
        let final_drive_reaction = self.reaction(self.e.final_drive_row);
        let w = &self.state.omega;
        self.pair_torque[self.e.input_pgs_loss] = mesh_loss_torque(
            self.input_pgs_efficiency,
            pgs_reaction,
            w[self.b.mg] - w[self.b.carrier],
        );
        let v = &self.vehicle;
        let t_output = final_drive_reaction / v.final_drive_ratio;
        self.pair_torque[self.e.final_drive_loss] =
            mesh_loss_torque(v.final_drive_efficiency, t_output, w[self.b.gearbox_output]);
        // Open wet clutches: the drag law beyond the linear drag the network applies.
        for d in &self.drag_pairs {
            let cp = &self.net.couplings[d.coupling];
            let slip = node_speed(w, cp.a) - node_speed(w, cp.b);
            self.pair_torque[d.pair] =
                self.drag_law.torque(d.coefficient, self.drag_film, slip) - d.coefficient * slip;
        }
    }

    /// The MG torque range of a coming step of length h within the machine limit and the
    /// electrical powers `discharge` and `charge` it may draw and return. The battery delivers
    /// the torque times the step's *mean* speed plus the losses (`account`), and that speed
    /// depends on the torque chosen: ω̄ = ω0 + h/2·(a_last + p·(T − T_last)), a_last the MG's
    /// last acceleration under the torque T_last and p its mobility (1 over the inertia it
    /// sees in the present friction modes). The range bounds T·ω̄ + losses, a quadratic in T.
    /// A range taken at ω0 let the power exceed the limit by T·ω̇·h/2: 0.12 % in the step a
    /// large request arrives with the tyres' compliance, where the MG first accelerates only
    /// the driveline. mgTorqueMax/mgTorqueMin are the same computation (h the maximum internal
    /// step), so they are the limits the next step applies.
    fn mg_torque_range(&mut self, h: f64, discharge: f64, charge: f64) -> (f64, f64) {
        let mg = self.b.mg;
        let a = self.result.acceleration.get(mg).copied().unwrap_or(0.0);
        let p = self.ws.mobility(&self.net, &self.state.mode, h, mg);
        let omega = self.state.omega[mg] + 0.5 * h * (a - p * self.mg_torque);
        self.mg_params
            .torque_range_responding(omega, 0.5 * h * p, discharge.max(0.0), charge)
    }

    /// Reaction of a permanent constraint in the last step (zero before the first).
    fn reaction(&self, row: usize) -> f64 {
        self.result
            .constraint_reaction
            .get(row)
            .copied()
            .unwrap_or(0.0)
    }

    /// Torque into the gearbox at its input (the carrier), from the last step.
    fn drive_torque(&self) -> f64 {
        -(1.0 + self.z_input) * self.reaction(self.e.input_pgs_row)
    }

    /// Torque the gearbox output shaft passes into the final drive, from the last step.
    fn output_torque(&self) -> f64 {
        -self.reaction(self.e.final_drive_row) / self.vehicle.final_drive_ratio
    }

    fn stored_energy(&self) -> f64 {
        self.state.kinetic_energy(&self.net) + self.state.spring_energy(&self.net)
    }

    /// `iceOn` alone does not start the engine: it fires only once something turns it above
    /// its firing speed. A controller that sets `iceOn` with the engine at rest and never
    /// cranks it would otherwise get an engine that silently stays off; this says so, once
    /// per stretch, after longer than any start by cranking takes.
    fn watch_unfired_engine(
        &mut self,
        ice_on: bool,
        w_eng: f64,
        t_end: f64,
        h: f64,
        log: &mut dyn Log,
    ) {
        let firing = self.ice_params.firing_speed;
        if !(ice_on && !self.ice.running && w_eng < firing) {
            self.ice_unfired_time = 0.0;
            self.ice_unfired_warned = false;
            return;
        }
        self.ice_unfired_time += h;
        if self.ice_unfired_time >= UNFIRED_WARNING_TIME && !self.ice_unfired_warned {
            self.ice_unfired_warned = true;
            log_warning!(
                log,
                "t = {t_end:.4} s: iceOn has been set for {:.1} s but the engine does not run: it turns at {:.0} rpm and fires only when cranked above ice.firingSpeed = {:.0} rpm. Crank it with the motor-generator: close K0 (k0SolenoidCurrent) and drive the MG (mgTorqueRequest) with the gearbox input held (transmissionLock) or with the vehicle moving in gear",
                self.ice_unfired_time,
                w_eng * 9.549,
                firing * 9.549
            );
        }
    }

    /// Logs a warning when the battery reaches an end of its SOC window (once per arrival).
    fn check_soc_window(&mut self, p_dis: f64, p_chg: f64, t_end: f64, log: &mut dyn Log) {
        let p = &self.battery_params;
        let at = if p_dis == 0.0 {
            -1
        } else if p_chg == 0.0 {
            1
        } else {
            0
        };
        if at != self.soc_limit {
            self.soc_limit = at;
            let soc = self.battery.soc;
            if at < 0 {
                log_warning!(
                    log,
                    "t = {t_end:.4} s: battery at its lower limit (soc = {soc:.4}, battery.socMin = {}): no discharge power, auxiliary load shed, the MG may only generate (mgTorqueMax, mgTorqueMin)",
                    p.soc_min
                );
            } else if at > 0 {
                log_warning!(
                    log,
                    "t = {t_end:.4} s: battery at its upper limit (soc = {soc:.4}, battery.socMax = {}): no charge power, the MG generates at most the auxiliary load (mgTorqueMax, mgTorqueMin)",
                    p.soc_max
                );
            }
        }
    }

    fn substep(&mut self, values: &Values, t_end: f64, h: f64, log: &mut dyn Log) {
        let mut omega0 = std::mem::take(&mut self.omega0);
        omega0.clear();
        omega0.extend_from_slice(&self.state.omega);
        // Engine, with the friction of its present temperature.
        let w_eng = omega0[self.b.engine];
        self.ice.friction_factor = self
            .thermal_params
            .friction_factor(self.thermal.temperature);
        let event = self.ice.step(
            &self.ice_params,
            values.boolean(vars::ICE_ON),
            values.real(vars::ICE_TORQUE_REQUEST),
            w_eng,
            h,
        );
        match event {
            IceEvent::Fired => log_event!(
                log,
                "t = {t_end:.4} s: engine fires at {:.0} rpm",
                w_eng * 9.549
            ),
            IceEvent::Stalled => {
                log.discrete_event();
                log_warning!(
                    log,
                    "t = {t_end:.4} s: engine stalls at {:.0} rpm",
                    w_eng * 9.549
                )
            }
            IceEvent::SwitchedOff => log_event!(log, "t = {t_end:.4} s: engine switched off"),
            IceEvent::None => {}
        }
        self.watch_unfired_engine(values.boolean(vars::ICE_ON), w_eng, t_end, h, log);
        // Motor-generator within its own and the battery's limits.
        let (p_dis, p_chg) = self.battery_params.power_limits(self.battery.soc, h);
        // The auxiliary load follows the battery: shed as far as the battery cannot supply it.
        self.aux_power = self.battery_params.auxiliary_power.min(p_dis);
        self.check_soc_window(p_dis, p_chg, t_end, log);
        self.mg_range = self.mg_torque_range(h, p_dis - self.aux_power, p_chg + self.aux_power);
        // The gearbox control's torque increase in a coast downshift's or a kickdown's inertia
        // phase (a negative torque reduction, asked at the last internal step) goes to the MG
        // within the plant, as a transmission controller's request reaches the motor inverter:
        // through the master it would arrive one to two communication steps late, and its end
        // would then meet the oncoming element's lock (WLTC coast 3 -> 2 downshifts:
        // 11 -> 38 m/s³).
        let assist = (-self.transmission.control.torque_reduction_request).max(0.0);
        let request = values.real(vars::MG_TORQUE_REQUEST) + assist;
        self.mg_torque = request.clamp(self.mg_range.0, self.mg_range.1);
        let limited = (self.mg_torque - request).abs() > 1e-9 * (1.0 + request.abs());
        if limited && !self.mg_limited {
            log_warning!(
                log,
                "t = {t_end:.4} s: MG torque request {request:.1} N·m (with {assist:.1} N·m the gearbox asks for in a shift's inertia phase) limited to {:.1} N·m (range [{:.1}, {:.1}] from machine and battery limits)",
                self.mg_torque,
                self.mg_range.0,
                self.mg_range.1
            );
        }
        self.mg_limited = limited;
        // Friction brakes.
        let brake_request = values.real(vars::BRAKE_TORQUE_REQUEST);
        self.brake_torque = brake_request.min(self.vehicle.max_brake_torque);
        let brake_limited = brake_request > self.vehicle.max_brake_torque;
        if brake_limited && !self.brake_limited {
            log_warning!(log, "t = {t_end:.4} s: brake torque request {brake_request:.0} N·m limited to brake.maxTorque");
        }
        self.brake_limited = brake_limited;
        // K0 and gearbox hydraulics, gearbox control.
        self.k0
            .step(&self.k0_params, values.real(vars::K0_SOLENOID_CURRENT), h);
        let drive = self.drive_torque();
        // With K0 closed the set turns as one block, and the engine's and the MG's torques
        // reach the gearbox input as their sum (less the block's inertia torque). Only a shift
        // under way reads it (outside one the engine map's look-up cost every step some 5 %).
        // The MG's shortfall is what its limits took off the torque asked of it (the HCU's
        // request with the gearbox's assist), as its inverter reports a torque limit; the
        // engine's reduction goes through the master and is not known here.
        let source = (self.transmission.control.active()
            && self.state.mode[self.e.k0] == FrictionMode::Locked)
            .then(|| SourceReport {
                torque: self.ice.indicated_torque(&self.ice_params, w_eng) + self.mg_torque,
                shortfall: request - self.mg_torque,
            });
        self.transmission.before_network_step(
            &self.net,
            &self.state,
            demanded_gear(values),
            commanded_currents(values),
            drive,
            source,
            t_end,
            h,
            log,
        );
        self.prepare_network_inputs(values);
        let mut modes_before = std::mem::take(&mut self.modes_before);
        modes_before.clear();
        modes_before.extend_from_slice(&self.state.mode);
        let inputs = StepInputs {
            torque: &self.torque,
            driven_speed: &[],
            capacity: &self.capacity,
            static_capacity: &self.static_capacity,
            pair_torque: &self.pair_torque,
        };
        let tread_before = self.e.tyre.map_or(0.0, |c| self.state.twist[c]);
        solver::step(
            &self.net,
            &mut self.state,
            &inputs,
            h,
            &mut self.ws,
            &mut self.result,
        );
        // Tyre relaxation: the tread deflection relaxes as the tyre rolls (its spring energy
        // given up is slip loss).
        let mut tread_relaxed = 0.0;
        if let Some(c) = self.e.tyre {
            let integrated = self.state.twist[c];
            let v_mean = 0.5
                * (omega0[self.b.vehicle] + self.state.omega[self.b.vehicle])
                * self.vehicle.wheel_radius;
            let r = self.vehicle.wheel_radius;
            let x = self
                .tyre_params
                .relax(tread_before * r, integrated * r, v_mean, h)
                / r;
            let k = self.net.couplings[c].stiffness;
            tread_relaxed = 0.5 * k * (integrated * integrated - x * x);
            self.state.twist[c] = x;
        }
        if self.result.unresolved {
            log_warning!(
                log,
                "t = {t_end:.4} s: the friction state of the drivetrain did not settle in one step"
            );
        }
        if self.state.mode[self.e.k0] != modes_before[self.e.k0] {
            let what = if self.state.mode[self.e.k0] == FrictionMode::Locked {
                "locks"
            } else {
                "slips"
            };
            log_event!(log, "t = {t_end:.4} s: K0 {what}");
        }
        let output_torque = self.output_torque();
        // The mean acceleration of the step, from the speed change: it is what the integrated
        // speed shows (the same bits on every platform, as the speeds are).
        let w = self.b.vehicle;
        let acceleration = (self.state.omega[w] - omega0[w]) / h * self.vehicle.wheel_radius;
        self.vehicle_acceleration = acceleration;
        let gearbox_friction = self.transmission.after_network_step(
            &self.state,
            &modes_before,
            &self.result,
            demanded_gear(values),
            output_torque,
            Some(acceleration),
            t_end,
            h,
            log,
        );
        self.account(h, gearbox_friction, &omega0);
        self.energies.tyre_loss += tread_relaxed;
        self.omega0 = omega0;
        self.modes_before = modes_before;
    }

    /// Energy accounts and the battery, after a network step from speeds `omega0`.
    fn account(&mut self, h: f64, gearbox_friction: f64, omega0: &[f64]) {
        let r = &self.result;
        let e = &self.e;
        let en = &mut self.energies;
        // Engine: the network got the net torque plus the motoring drag; the fuel pays for the
        // gross indicated work (net torque plus part-load friction and pumping) at the torque
        // held over the step and the step's mean speed. The difference to the work the network
        // got is the engine's loss (heat, and the firing losses beyond the motoring drag).
        let indicated = r.external_work[self.b.engine];
        let w_engine = 0.5 * (omega0[self.b.engine] + self.state.omega[self.b.engine]);
        let gross = self
            .ice
            .gross_indicated_torque(&self.ice_params, omega0[self.b.engine]);
        let fuel = gross * w_engine.max(0.0) * h / self.ice_params.indicated_efficiency;
        en.fuel += fuel;
        en.ice_loss += fuel - indicated;
        self.fuel_mass_flow = fuel / self.ice_params.heating_value / h;
        self.fuel_mass += fuel / self.ice_params.heating_value;
        let friction = r.friction_work[e.ice_friction] + r.coupling_work[e.ice_viscous];
        en.ice_friction += friction;
        // Warm-up: a share of the fuel heat while firing, the friction work while dragged.
        let heat = if self.ice.running {
            self.thermal_params.heat_fraction * fuel
        } else {
            friction
        };
        self.thermal.step(&self.thermal_params, heat / h, h);
        // Motor-generator and battery, at the mean speed of the step (exact with the work).
        let w_mean = 0.5 * (omega0[self.b.mg] + self.state.omega[self.b.mg]);
        let mechanical = r.external_work[self.b.mg];
        let loss = self.mg_params.loss(self.mg_torque, w_mean) * h;
        self.mg_electric_power = (mechanical + loss) / h;
        en.mg_loss += loss;
        en.inverter_loss += self.mg_params.inverter_loss(self.mg_torque) * h;
        let aux = self.aux_power;
        let (chemical, resistive) =
            self.battery
                .step(&self.battery_params, self.mg_electric_power + aux, h);
        en.battery += chemical;
        en.battery_loss += resistive;
        en.auxiliary += aux * h;
        // Road, brakes, clutches, gears, DMF.
        en.road += r.friction_work[e.rolling] - r.external_work[self.b.vehicle];
        if let (Some(g), Some(c)) = (e.grip, e.tyre) {
            en.tyre_loss += r.friction_work[g] + r.coupling_damping[c];
        }
        en.brake += r.friction_work[e.brake];
        en.clutch_loss += r.friction_work[e.k0] + gearbox_friction;
        if let Some(o) = e.one_way_clutch {
            en.clutch_loss += r.friction_work[o];
        }
        let drag: f64 = self
            .net
            .frictions
            .iter()
            .filter_map(|f| f.drag_coupling)
            .map(|c| r.coupling_work[c])
            .sum();
        en.gear_loss += drag - r.pair_work.iter().sum::<f64>();
        en.clutch_drag += drag
            - self
                .drag_pairs
                .iter()
                .map(|d| r.pair_work[d.pair])
                .sum::<f64>();
        en.dmf_loss += r.coupling_damping[e.dmf];
        let v0 = omega0[self.b.vehicle] * self.vehicle.wheel_radius;
        self.distance += 0.5 * (v0 + self.vehicle_speed()) * h;
    }

    fn write_outputs(&mut self, values: &mut Values) {
        // MG limits for the coming step, at the current speeds and state of charge.
        let (p_dis, p_chg) = self
            .battery_params
            .power_limits(self.battery.soc, self.max_step);
        let aux = self.battery_params.auxiliary_power.min(p_dis);
        let (lo, hi) = self.mg_torque_range(self.max_step, p_dis - aux, p_chg + aux);
        let w = &self.state.omega;
        let b = &self.b;
        let v = &self.vehicle;
        values.set_real(vars::VEHICLE_SPEED, self.vehicle_speed());
        values.set_real(vars::VEHICLE_ACCELERATION, self.vehicle_acceleration);
        values.set_real(vars::DISTANCE, self.distance);
        values.set_real(vars::WHEEL_SPEED, w[b.wheel]);
        values.set_real(vars::ICE_SPEED, w[b.engine]);
        values.set_real(vars::MG_SPEED, w[b.mg]);
        values.set_real(vars::GEARBOX_INPUT_SPEED, w[b.carrier]);
        values.set_real(vars::GEARBOX_OUTPUT_SPEED, w[b.gearbox_output]);
        let tr = &self.transmission;
        values.set_integer(vars::GEAR, tr.gear_number(&self.state));
        values.set_boolean(
            vars::SHIFT_ACTIVE,
            !tr.external_valves && tr.control.active(),
        );
        values.set_integer(vars::SHIFT_PHASE, tr.control.phase() as i32);
        // Only the engine's part: a torque increase goes to the MG within the plant.
        values.set_real(
            vars::TORQUE_REDUCTION_REQUEST,
            tr.control.torque_reduction_request.max(0.0),
        );
        values.set_boolean(vars::TIE_UP, tr.tie_up);
        crate::write_shift_quality!(values, vars, &tr.monitor);
        crate::write_fill_adaptation!(values, vars::gearbox, &tr.control);
        values.set_real(vars::LAST_SHIFT_PEAK_JERK, tr.monitor.last.vehicle_jerk);
        values.set_real(vars::LAST_SHIFT_VDV, tr.monitor.last.vdv);
        values.set_boolean(
            vars::K0_LOCKED,
            self.state.mode[self.e.k0] == FrictionMode::Locked,
        );
        values.set_real(vars::K0_CAPACITY, self.k0.capacity(&self.k0_params));
        values.set_boolean(vars::ICE_RUNNING, self.ice.running);
        let w_eng = w[b.engine];
        let ice_net = self.torque[b.engine]
            - self.result.friction_torque[self.e.ice_friction]
            - self.ice_params.viscous_friction * w_eng;
        values.set_real(vars::ICE_TORQUE, ice_net);
        values.set_real(
            vars::ICE_TORQUE_MAX,
            if self.ice.running {
                self.ice_params.max_torque(w_eng)
            } else {
                0.0
            },
        );
        values.set_real(vars::MG_TORQUE, self.mg_torque);
        values.set_real(vars::MG_TORQUE_MAX, hi);
        values.set_real(vars::MG_TORQUE_MIN, lo);
        values.set_boolean(vars::MG_TORQUE_LIMITED, self.mg_limited);
        values.set_real(vars::MG_ELECTRIC_POWER, self.mg_electric_power);
        values.set_real(vars::SOC, self.battery.soc);
        values.set_real(vars::BATTERY_VOLTAGE, self.battery.voltage);
        values.set_real(vars::BATTERY_CURRENT, self.battery.current);
        values.set_real(
            vars::BATTERY_POWER,
            self.battery.voltage * self.battery.current,
        );
        values.set_real(vars::FUEL_MASS_FLOW, self.fuel_mass_flow);
        values.set_real(vars::FUEL_MASS, self.fuel_mass);
        values.set_integer(vars::ICE_STARTS, self.ice.starts);
        values.set_real(vars::BRAKE_TORQUE, self.brake_torque);
        let en = &self.energies;
        let dmf_loss = en.dmf_loss;
        let stored = self.stored_energy();
        use vars::energy as ev;
        values.set_real(ev::FUEL, en.fuel);
        values.set_real(ev::BATTERY, en.battery);
        values.set_real(ev::ROAD, en.road);
        values.set_real(ev::BRAKE, en.brake);
        values.set_real(ev::ICE_LOSS, en.ice_loss);
        values.set_real(ev::ICE_FRICTION, en.ice_friction);
        values.set_real(ev::MG_LOSS, en.mg_loss);
        values.set_real(ev::BATTERY_LOSS, en.battery_loss);
        values.set_real(ev::AUXILIARY, en.auxiliary);
        values.set_real(ev::CLUTCH_LOSS, en.clutch_loss);
        values.set_real(ev::GEAR_LOSS, en.gear_loss);
        values.set_real(ev::DMF_LOSS, dmf_loss);
        values.set_real(ev::INVERTER_LOSS, en.inverter_loss);
        values.set_real(ev::CLUTCH_DRAG, en.clutch_drag);
        values.set_real(ev::TYRE_LOSS, en.tyre_loss);
        let v_vehicle = w[b.vehicle] * v.wheel_radius;
        values.set_real(
            vars::TYRE_SLIP,
            (w[b.wheel] * v.wheel_radius - v_vehicle) / v_vehicle.abs().max(0.5),
        );
        values.set_real(
            vars::TYRE_FORCE,
            self.e
                .tyre
                .map_or(0.0, |c| self.result.coupling_torque[c] / v.wheel_radius),
        );
        values.set_real(vars::engine::COOLANT_TEMPERATURE, self.thermal.temperature);
        values.set_real(vars::engine::FRICTION_FACTOR, self.ice.friction_factor);
        values.set_real(ev::STORED, stored);
        let sinks = en.road
            + en.brake
            + en.ice_loss
            + en.ice_friction
            + en.mg_loss
            + en.battery_loss
            + en.auxiliary
            + en.clutch_loss
            + en.gear_loss
            + dmf_loss
            + en.tyre_loss;
        values.set_real(
            ev::BALANCE_ERROR,
            en.fuel + en.battery - sinks - (stored - en.initial_stored),
        );
    }
}

impl Model for HybridVehicle {
    fn info() -> &'static ModelInfo {
        &vars::INFO
    }

    fn check_restored(&self, reference: &Self) -> Result<(), String> {
        use crate::model::{same, within};
        let r = reference;
        same("vehicle", &self.vehicle, &r.vehicle)?;
        same("ice_params", &self.ice_params, &r.ice_params)?;
        same("mg_params", &self.mg_params, &r.mg_params)?;
        same("battery_params", &self.battery_params, &r.battery_params)?;
        same("k0_params", &self.k0_params, &r.k0_params)?;
        same("thermal_params", &self.thermal_params, &r.thermal_params)?;
        same("tyre_params", &self.tyre_params, &r.tyre_params)?;
        same("drag_law", &self.drag_law, &r.drag_law)?;
        same("drag_pairs", &self.drag_pairs, &r.drag_pairs)?;
        same(
            "one_way_capacity",
            &self.one_way_capacity,
            &r.one_way_capacity,
        )?;
        same(
            "input_pgs_efficiency",
            &self.input_pgs_efficiency,
            &r.input_pgs_efficiency,
        )?;
        same("z_input", &self.z_input, &r.z_input)?;
        same("net", &self.net, &r.net)?;
        same("body indices", &self.b, &r.b)?;
        same("element indices", &self.e, &r.e)?;
        same("max_step", &self.max_step, &r.max_step)?;
        self.transmission.check_restored(&r.transmission)?;
        self.k0.check_restored()?;
        within("battery.soc", self.battery.soc, 0.0, 1.0)?;
        within("vehicle acceleration", self.vehicle_acceleration, -1e3, 1e3)?;
        within("soc_limit", f64::from(self.soc_limit), -1.0, 1.0)?;
        within(
            "engine temperature",
            self.thermal.temperature,
            150.0,
            1000.0,
        )?;
        within("engine friction factor", self.ice.friction_factor, 0.0, 1e3)?;
        within("fuel_mass", self.fuel_mass, 0.0, f64::MAX)
    }

    fn initialize(
        values: &mut Values,
        _start_time: f64,
        log: &mut dyn Log,
    ) -> Result<Self, String> {
        Self::check_inputs(values)?;
        let vehicle = params::vehicle(values)?;
        let ice_params = params::ice(values)?;
        let mg_params = params::mg(values);
        let thermal_params = params::thermal(values)?;
        let tyre_params = params::tyre(values);
        let rigid_tyres = values.boolean(vars::tyre::RIGID);
        let drag_law = params::drag_law(values)?;
        let one_way_capacity = values.real(vars::ice::one_way_clutch::TORQUE_CAPACITY);
        let battery_params = params::battery(values)?;
        let k0_params = read_wet_clutch_params!(values, vars::k0, "k0.")?;
        let transmission_params = read_transmission_params!(values, vars::gearbox, "gearbox.")?;
        let sun_teeth = f64::from(values.integer(vars::input_pgs::SUN_TEETH));
        let ring_teeth = f64::from(values.integer(vars::input_pgs::RING_TEETH));
        if ring_teeth <= sun_teeth {
            return Err(format!(
                "inputPgs.ringTeeth ({ring_teeth}) must exceed inputPgs.sunTeeth ({sun_teeth})"
            ));
        }
        let z_input = ring_teeth / sun_teeth;

        let mut net = Network::new();
        let engine =
            net.body(values.real(vars::ice::INERTIA) + values.real(vars::dmf::PRIMARY_INERTIA));
        let ring = net.body(values.real(vars::dmf::SECONDARY_INERTIA));
        let mg = net.body(values.real(vars::mg::INERTIA));
        let carrier = net.body(values.real(vars::input_pgs::CARRIER_INERTIA));
        let gearbox_output = net.body(values.real(vars::final_drive::INERTIA));
        // Rigid tyres: the wheels and the vehicle are one body. Otherwise the driven wheels are
        // a body of their own, on the vehicle through grip and tread deflection.
        let (wheel, vehicle_body, patch) = if rigid_tyres {
            let w = net.body(vehicle.wheel_body_inertia());
            (w, w, None)
        } else {
            let r = vehicle.wheel_radius;
            let w = net.body(vehicle.driven_wheel_inertia);
            let body = net.body(
                vehicle.mass * r * r + vehicle.wheel_inertia_total - vehicle.driven_wheel_inertia,
            );
            // The contact patch: a small inertia (1 % of the driven wheels') between the two.
            let patch = net.body(0.01 * vehicle.driven_wheel_inertia);
            (w, body, Some(patch))
        };
        // The transmission first, so that its loss pairs are pairs 0..3.
        let transmission = Transmission::new(
            &mut net,
            carrier,
            gearbox_output,
            transmission_params,
            demanded_gear(values),
            commanded_currents(values),
        );
        let input_pgs_row = net.constraints.len();
        net.planetary(mg, ring, carrier, z_input);
        let final_drive_row = net.constraints.len();
        net.gear(gearbox_output, wheel, 1.0 / vehicle.final_drive_ratio);
        let ice_friction = net.friction(engine, Node::Ground, 0.0);
        let k0 = net.friction(ring, mg, values.real(vars::k0::DRAG_COEFFICIENT));
        // Friction brakes and rolling resistance act on the vehicle body (the brakes of all four
        // wheels; their slip is not modelled).
        let brake = net.friction(vehicle_body, Node::Ground, 0.0);
        let rolling = net.friction(vehicle_body, Node::Ground, 0.0);
        let dmf = net.coupling(
            engine,
            ring,
            values.real(vars::dmf::STIFFNESS),
            values.real(vars::dmf::DAMPING),
        );
        let ice_viscous = net.coupling(engine, Node::Ground, 0.0, ice_params.viscous_friction);
        let input_pgs_loss = net.torque_pair(carrier, mg);
        let final_drive_loss = net.torque_pair(Node::Ground, gearbox_output);
        debug_assert_eq!(input_pgs_loss, 3);
        let one_way_clutch =
            (one_way_capacity > 0.0).then(|| net.friction(ring, Node::Ground, 0.0));
        let (grip, tyre) = match patch {
            Some(patch) => {
                let k = tyre_params.stiffness(vehicle.mass, GRAVITY, vehicle.wheel_radius);
                (
                    Some(net.friction(wheel, patch, 0.0)),
                    Some(net.coupling(patch, vehicle_body, k, tyre_params.damping)),
                )
            }
            None => (None, None),
        };
        let drag_couplings: Vec<usize> = net
            .frictions
            .iter()
            .filter_map(|f| f.drag_coupling)
            .collect();
        let drag_pairs: Vec<DragPair> = drag_couplings
            .into_iter()
            .map(|c| {
                let (a, b) = (net.couplings[c].a, net.couplings[c].b);
                DragPair {
                    coupling: c,
                    pair: net.torque_pair(a, b),
                    coefficient: net.couplings[c].damping,
                }
            })
            .collect();
        let b = Bodies {
            engine: body(engine),
            ring: body(ring),
            mg: body(mg),
            carrier: body(carrier),
            gearbox_output: body(gearbox_output),
            wheel: body(wheel),
            vehicle: body(vehicle_body),
            patch: patch.map(body),
        };
        let e = Elements {
            ice_friction,
            k0,
            brake,
            rolling,
            dmf,
            ice_viscous,
            input_pgs_row,
            final_drive_row,
            input_pgs_loss,
            final_drive_loss,
            one_way_clutch,
            grip,
            tyre,
        };
        let k0_clutch = WetClutch::steady(&k0_params, values.real(vars::K0_SOLENOID_CURRENT));
        let battery = Battery::new(&battery_params, values.real(vars::battery::SOC_START));
        let n = net.body_count();
        let nf = net.frictions.len();
        let np = net.torque_pairs.len();
        let mut model = HybridVehicle {
            vehicle,
            ice_params,
            mg_params,
            battery_params,
            k0_params,
            input_pgs_efficiency: values.real(vars::input_pgs::MESH_EFFICIENCY),
            z_input,
            thermal: EngineThermal {
                temperature: values.real(vars::engine::INITIAL_COOLANT_TEMPERATURE),
            },
            ice: Ice::with_friction_factor(
                thermal_params
                    .friction_factor(values.real(vars::engine::INITIAL_COOLANT_TEMPERATURE)),
            ),
            drag_film: drag_law.film_factor(),
            thermal_params,
            tyre_params,
            drag_law,
            drag_pairs,
            one_way_capacity,
            battery,
            k0: k0_clutch,
            transmission,
            state: NetworkState::new(&net, vec![0.0; n]),
            net,
            b,
            e,
            max_step: values.real(vars::MAX_INTERNAL_STEP),
            torque: vec![0.0; n],
            capacity: vec![0.0; nf],
            static_capacity: vec![0.0; nf],
            pair_torque: vec![0.0; np],
            mg_torque: 0.0,
            aux_power: 0.0,
            soc_limit: 0,
            mg_range: (0.0, 0.0),
            mg_limited: false,
            mg_electric_power: 0.0,
            brake_torque: values
                .real(vars::BRAKE_TORQUE_REQUEST)
                .min(model_max_brake(values)),
            brake_limited: false,
            ice_unfired_time: 0.0,
            ice_unfired_warned: false,
            fuel_mass_flow: 0.0,
            fuel_mass: 0.0,
            distance: 0.0,
            vehicle_acceleration: 0.0,
            energies: Energies::default(),
            result: StepResult::default(),
            ws: Workspace::default(),
            omega0: Vec::new(),
            modes_before: Vec::new(),
            grade: None,
        };
        // Speeds consistent with the engaged gear and K0, the vehicle at its start speed and
        // the engine at rest.
        let mut locked = vec![false; nf];
        model.transmission.initially_locked(&mut locked);
        locked[e.k0] = model.k0.capacity(&model.k0_params) > 0.0;
        if let Some(g) = e.grip {
            locked[g] = true;
        }
        let mut guess = vec![0.0; n];
        let mut weights = vec![1e-6; n];
        let w_start = values.real(vars::vehicle::SPEED_START) / model.vehicle.wheel_radius;
        guess[b.wheel] = w_start;
        guess[b.vehicle] = w_start;
        weights[b.ring] = 1e-3;
        // With K0 open the engine side can stand still whatever the vehicle does.
        let pinned: &[usize] = match (locked[e.k0], b.vehicle == b.wheel) {
            (true, true) => &[b.wheel],
            (false, true) => &[b.wheel, b.ring],
            (true, false) => &[b.wheel, b.vehicle],
            (false, false) => &[b.wheel, b.vehicle, b.ring],
        };
        model.state.omega =
            operators::consistent_speeds(&model.net, &locked, &guess, &weights, pinned);
        // The engine turns with the DMF secondary (no spring wind-up at the start).
        model.state.omega[b.engine] = model.state.omega[b.ring];
        model.prepare_network_inputs(values);
        let inputs = StepInputs {
            torque: &model.torque,
            driven_speed: &[],
            capacity: &model.capacity,
            static_capacity: &model.static_capacity,
            pair_torque: &model.pair_torque,
        };
        solver::evaluate(
            &model.net,
            &mut model.state,
            &inputs,
            model.max_step,
            &mut model.ws,
            &mut model.result,
        );
        model.energies.initial_stored = model.stored_energy();
        // Before the first step: the instantaneous acceleration at the start.
        model.vehicle_acceleration =
            model.result.acceleration[model.b.vehicle] * model.vehicle.wheel_radius;
        let output_torque = model.output_torque();
        model.transmission.start(&model.state, output_torque);
        log_event!(
            log,
            "start: gear {}, K0 {}, vehicle at {:.2} m/s",
            model.transmission.gear_number(&model.state),
            if model.state.mode[e.k0] == FrictionMode::Locked {
                "locked"
            } else {
                "open"
            },
            model.vehicle_speed()
        );
        model.write_outputs(values);
        Ok(model)
    }

    /// The tunable parameters are the gearbox's `gearbox.shift.*` settings: they take effect
    /// at the next shift (at once between shifts; a running shift ends with the settings it
    /// started with).
    fn parameters_changed(&mut self, values: &Values, _log: &mut dyn Log) -> Result<(), String> {
        let settings = read_shift_settings!(values, vars::gearbox, "gearbox.")?;
        self.transmission.tune(settings);
        // The auxiliary load (its range is checked by the FMI layer) applies from the next
        // step; the battery parameters are what a restored state is checked against, so the
        // tuned value lives there.
        self.battery_params.auxiliary_power = values.real(vars::battery::AUXILIARY_POWER);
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

fn model_max_brake(values: &Values) -> f64 {
    values.real(vars::brake::MAX_TORQUE)
}
