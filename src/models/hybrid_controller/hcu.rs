//! Hybrid control unit: chooses the operating mode and splits the driver's torque demand
//! between engine, motor-generator and friction brakes.
//!
//! Modes (the architecture of spec section 1 has no torque converter and the MG sits on the
//! sun of the input planetary set, so an open K0 cannot drive electrically: the ring would
//! spin backwards):
//!
//! * **Stopped**: start-stop — engine off, the transmission lock pre-engaged (ready to crank),
//!   friction brakes hold the vehicle.
//! * **Starting**: the MG cranks the engine through the transmission lock (gearbox input held,
//!   ω_ring = −ω_sun/z) until it fires.
//! * **Launch** (geared neutral): K0 open, first gear; the engine holds its launch speed and
//!   the MG torque on the sun sets the carrier torque, T_carrier = (1 + z)·T_MG with the
//!   engine supplying z·T_MG; as the vehicle gathers speed the MG speed rises from −z·ω_ICE
//!   until sun and ring meet, and K0 closes.
//! * **Hybrid**: K0 closed, engine and MG on the gearbox input; the MG shifts the engine's load
//!   point to keep the state of charge (charge sustaining), boosts beyond the engine's limit,
//!   and recovers energy when braking, the friction brakes taking the rest.
//! * **Electric**: K0 closed, engine unfuelled (dragged), MG alone, at light load with enough
//!   charge.
//! * **Stopping**: below the speed where the engine would fall under idle in first gear, K0
//!   opens, the engine idles and the friction brakes stop the vehicle.

use serde::{Deserialize, Serialize};

/// Share of the engine's torque limit the geared-neutral launch may load it with (the rest
/// is headroom for holding its speed).
const LAUNCH_REACTION_SHARE: f64 = 0.85;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mode {
    Stopped = 0,
    Starting = 1,
    Launch = 2,
    Hybrid = 3,
    Electric = 4,
    Stopping = 5,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HcuParams {
    pub z: f64,
    pub soc_target: f64,
    pub soc_gain: f64,
    pub regen_reserve: f64,
    pub battery_energy: f64,
    /// Vehicle mass for the kinetic energy of the regeneration reserve.
    pub mass: f64,
    pub electric_soc_threshold: f64,
    pub electric_power_limit: f64,
    pub electric_speed_limit: f64,
    pub crank_torque: f64,
    pub launch_ice_speed: f64,
    pub ice_speed_gain: f64,
    pub k0_close_slip: f64,
    pub k0_open_speed: f64,
    pub k0_current: f64,
    pub brake_hold_torque: f64,
    pub regen_speed_min: f64,
    pub stop_speed: f64,
    /// Whether the MG may add torque beyond the engine's full load in hybrid mode
    /// (`hcu.boost`); off, the engine alone drives at full load (performance tests without boost).
    pub boost: bool,
    pub standstill_speed: f64,
    pub wheel_radius: f64,
    /// Engine drag the MG overcomes in electric driving: T0 + c1·ω (estimate).
    pub engine_drag: (f64, f64),
}

/// What the HCU reads each step.
pub struct Inputs {
    pub target_speed: f64,
    pub vehicle_speed: f64,
    pub ice_speed: f64,
    pub mg_speed: f64,
    pub gear: i32,
    pub k0_locked: bool,
    pub ice_running: bool,
    pub ice_torque_max: f64,
    pub mg_torque_max: f64,
    pub mg_torque_min: f64,
    pub soc: f64,
    pub torque_reduction: f64,
    /// Wheel torque demand from the driver.
    pub wheel_torque: f64,
    /// Gearbox input torque per wheel torque in the engaged gear: 1/(ratio·final drive).
    pub input_per_wheel: f64,
}

/// What the HCU asks of the plant.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Commands {
    pub ice_on: bool,
    pub ice_torque: f64,
    pub mg_torque: f64,
    pub brake_torque: f64,
    pub k0_current: f64,
    pub transmission_lock: bool,
    /// Force first gear (launch, stop) instead of the schedule.
    pub first_gear: bool,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Hcu {
    pub mode: Mode,
}

impl Default for Hcu {
    fn default() -> Self {
        Hcu {
            mode: Mode::Stopped,
        }
    }
}

impl Hcu {
    fn wants_to_move(p: &HcuParams, i: &Inputs) -> bool {
        i.target_speed > p.standstill_speed && i.wheel_torque > 0.0
    }

    /// Chooses the mode for this step.
    fn transition(&mut self, p: &HcuParams, i: &Inputs) {
        let stopped = i.vehicle_speed < p.stop_speed && i.target_speed < p.standstill_speed;
        self.mode = match self.mode {
            Mode::Stopped if Self::wants_to_move(p, i) => {
                if i.ice_running {
                    Mode::Launch
                } else {
                    Mode::Starting
                }
            }
            Mode::Starting if i.ice_running && i.ice_speed > 0.8 * p.launch_ice_speed => {
                Mode::Launch
            }
            Mode::Launch if stopped => Mode::Stopped,
            Mode::Launch if i.k0_locked => Mode::Hybrid,
            // The engine stalled: crank it again at standstill; when moving, close K0 and let
            // the vehicle turn it up to its firing speed.
            Mode::Launch if !i.ice_running && i.vehicle_speed < p.stop_speed => Mode::Starting,
            Mode::Launch if !i.ice_running => Mode::Hybrid,
            Mode::Hybrid | Mode::Electric
                if i.gear <= 1 && i.ice_speed < p.k0_open_speed && i.wheel_torque <= 0.0 =>
            {
                Mode::Stopping
            }
            Mode::Hybrid if self.electric_allowed(p, i, 1.0) => Mode::Electric,
            Mode::Electric if !self.electric_allowed(p, i, 1.2) => Mode::Hybrid,
            Mode::Stopping if stopped => Mode::Stopped,
            Mode::Stopping if i.wheel_torque > 0.0 && i.ice_running => Mode::Launch,
            Mode::Stopping if i.wheel_torque > 0.0 => Mode::Starting,
            m => m,
        };
    }

    /// Electric driving allowed (with `slack` ≥ 1 widening the limits for hysteresis).
    fn electric_allowed(&self, p: &HcuParams, i: &Inputs, slack: f64) -> bool {
        let soc_margin = if slack > 1.0 { 0.02 } else { 0.0 };
        let wheel_power = i.wheel_torque.max(0.0) * i.vehicle_speed / p.wheel_radius;
        let drag = p.engine_drag.0 + p.engine_drag.1 * i.ice_speed;
        i.soc > p.electric_soc_threshold - soc_margin
            && wheel_power < p.electric_power_limit * slack
            && i.vehicle_speed < p.electric_speed_limit * slack
            && i.wheel_torque * i.input_per_wheel + drag < i.mg_torque_max
    }

    pub fn step(&mut self, p: &HcuParams, i: &Inputs) -> Commands {
        self.transition(p, i);
        let t_in = i.wheel_torque * i.input_per_wheel;
        let mut c = Commands {
            first_gear: true,
            ..Default::default()
        };
        match self.mode {
            Mode::Stopped => {
                c.brake_torque = p.brake_hold_torque;
                c.transmission_lock = true;
            }
            Mode::Starting => {
                c.brake_torque = p.brake_hold_torque;
                c.transmission_lock = true;
                c.ice_on = true;
                // Turn the sun backwards so that the ring (engine) turns forwards.
                c.mg_torque = (-p.crank_torque).max(i.mg_torque_min);
            }
            Mode::Launch => {
                c.ice_on = true;
                let t_carrier = t_in.max(0.0);
                // The engine must carry the reaction z·T_MG on the ring and still hold its
                // speed: the MG torque is limited to what the engine can react, with margin
                // for the speed control, and falls away if the engine speed sags.
                let sag = (p.launch_ice_speed - i.ice_speed).max(0.0);
                let reactable = (LAUNCH_REACTION_SHARE * i.ice_torque_max - p.ice_speed_gain * sag)
                    .max(0.0)
                    / p.z;
                c.mg_torque = (t_carrier / (1.0 + p.z))
                    .min(reactable)
                    .clamp(i.mg_torque_min, i.mg_torque_max);
                let reaction = p.z * c.mg_torque;
                c.ice_torque = (reaction + p.ice_speed_gain * (p.launch_ice_speed - i.ice_speed))
                    .min(i.ice_torque_max);
                c.brake_torque = if i.wheel_torque < 0.0 {
                    -i.wheel_torque
                } else {
                    0.0
                };
                // Sun and ring meet: close K0 (nearly synchronous, so gently).
                if (i.mg_speed - i.ice_speed).abs() < p.k0_close_slip {
                    c.k0_current = p.k0_current;
                }
            }
            Mode::Hybrid | Mode::Electric => {
                c.first_gear = false;
                c.k0_current = p.k0_current;
                let electric = self.mode == Mode::Electric;
                c.ice_on = !electric;
                if t_in >= 0.0 {
                    if electric {
                        let drag = p.engine_drag.0 + p.engine_drag.1 * i.ice_speed;
                        c.mg_torque = (t_in + drag).clamp(i.mg_torque_min, i.mg_torque_max);
                    } else {
                        // Load-point shift towards the target state of charge, lowered at
                        // speed to keep room for the energy braking will bring back.
                        let kinetic = 0.5 * p.mass * i.vehicle_speed * i.vehicle_speed;
                        let target = p.soc_target - p.regen_reserve * kinetic / p.battery_energy;
                        let charge = (p.soc_gain * (target - i.soc)).clamp(-80.0, 80.0);
                        let mut mg = -charge;
                        let mut ice = t_in - mg;
                        if ice > i.ice_torque_max {
                            // Boost: the MG adds what the engine cannot give. Without boost
                            // the MG keeps only its charging torque (never a drive torque).
                            mg = if p.boost {
                                t_in - i.ice_torque_max
                            } else {
                                mg.min(0.0)
                            };
                            ice = i.ice_torque_max;
                        }
                        if ice < 0.0 {
                            mg += ice;
                            ice = 0.0;
                        }
                        c.mg_torque = mg.clamp(i.mg_torque_min, i.mg_torque_max);
                        c.ice_torque = (ice + (mg - c.mg_torque) - i.torque_reduction)
                            .clamp(0.0, i.ice_torque_max);
                    }
                } else {
                    // Braking: recover with the MG, the friction brakes take the rest.
                    c.ice_torque = -1.0;
                    let regen = if i.vehicle_speed > p.regen_speed_min {
                        t_in.max(i.mg_torque_min)
                    } else {
                        0.0
                    };
                    c.mg_torque = regen.min(0.0);
                    let regen_wheel = if i.input_per_wheel > 0.0 {
                        c.mg_torque / i.input_per_wheel
                    } else {
                        0.0
                    };
                    c.brake_torque = (regen_wheel - i.wheel_torque).max(0.0);
                }
            }
            Mode::Stopping => {
                c.ice_on = true;
                c.brake_torque = (-i.wheel_torque).max(0.0);
            }
        }
        c
    }
}
