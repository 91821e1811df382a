//! Internal combustion engine: full-load curve, first-order torque response, idle speed
//! control, firing and stalling, and fuel from a Willans line.
//!
//! The engine's own friction and pumping torque (T0 + c1·ω) is not here: it is a friction
//! element and a damper in the rotational network, so that it acts also when the engine is off
//! and holds the crankshaft at rest without chattering. When the engine runs, the combustion
//! (indicated) torque covers that friction plus the requested net torque; the fuel power is the
//! indicated power over the indicated efficiency (Willans line: fuel rises with speed and load,
//! and the friction share makes part load less efficient).

use super::table::Table1D;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IceParams {
    /// Full-load net torque over speed.
    pub full_load: Table1D,
    pub time_constant: f64,
    pub idle_speed: f64,
    pub idle_gain: f64,
    pub idle_integral_gain: f64,
    pub firing_speed: f64,
    pub stall_speed: f64,
    pub max_speed: f64,
    /// Constant friction torque T0 [N·m] (in the network; used here for the indicated torque).
    pub friction_torque: f64,
    /// Viscous friction c1 [N·m·s/rad].
    pub viscous_friction: f64,
    pub indicated_efficiency: f64,
    pub heating_value: f64,
}

impl IceParams {
    pub fn validate(&self, prefix: &str) -> Result<(), String> {
        if self.stall_speed >= self.firing_speed {
            return Err(format!(
                "{prefix}stallSpeed = {} rad/s must be below {prefix}firingSpeed = {} rad/s",
                self.stall_speed, self.firing_speed
            ));
        }
        if self.firing_speed >= self.idle_speed {
            return Err(format!(
                "{prefix}firingSpeed = {} rad/s must be below {prefix}idleSpeed = {} rad/s",
                self.firing_speed, self.idle_speed
            ));
        }
        Ok(())
    }

    /// Largest net torque at speed ω.
    pub fn max_torque(&self, omega: f64) -> f64 {
        if omega > self.max_speed {
            0.0
        } else {
            self.full_load.eval(omega).max(0.0)
        }
    }

    /// Engine friction torque at ω > 0 (as the network applies it while turning forward).
    pub fn friction(&self, omega: f64) -> f64 {
        self.friction_torque + self.viscous_friction * omega.max(0.0)
    }
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Ice {
    pub running: bool,
    /// Net torque the combustion delivers beyond friction (first-order state) [N·m].
    pub net_torque: f64,
    idle_integral: f64,
    pub starts: i32,
    decay: super::valve::Decay,
}

/// What happened in a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IceEvent {
    None,
    Fired,
    Stalled,
    SwitchedOff,
}

impl Ice {
    /// Advances by h at crank speed ω; returns what happened.
    pub fn step(&mut self, p: &IceParams, on: bool, request: f64, omega: f64, h: f64) -> IceEvent {
        let mut event = IceEvent::None;
        if self.running && !on {
            self.running = false;
            event = IceEvent::SwitchedOff;
        } else if self.running && omega < p.stall_speed {
            self.running = false;
            event = IceEvent::Stalled;
        } else if !self.running && on && omega > p.firing_speed {
            self.running = true;
            self.starts += 1;
            self.net_torque = 0.0;
            self.idle_integral = 0.0;
            event = IceEvent::Fired;
        }
        if !self.running {
            self.net_torque = 0.0;
            return event;
        }
        let t_max = p.max_torque(omega);
        let friction = p.friction(omega);
        // Idle speed control: a PI controller on the speed error that may ask for anything
        // from fuel cut (−friction) to full load. It is in charge when the engine is unloaded
        // (no positive request), and it keeps a loaded engine from falling below idle.
        let error = p.idle_speed - omega;
        let pi = p.idle_gain * error + p.idle_integral_gain * self.idle_integral;
        let (target, idle_in_charge) = if omega > p.max_speed {
            (-friction, false) // speed limiter: fuel cut
        } else if request > 0.0 {
            let wanted = request.min(t_max);
            let idle = pi.clamp(0.0, t_max);
            if idle > wanted {
                (idle, true)
            } else {
                (wanted, false)
            }
        } else if request < 0.0 && omega > p.idle_speed {
            (-friction, false) // overrun fuel cut
        } else {
            (pi.clamp(-friction, t_max), true)
        };
        if idle_in_charge && p.idle_integral_gain > 0.0 {
            // Integrate without winding up beyond what the output range can use.
            let limit_hi = t_max / p.idle_integral_gain;
            let limit_lo = -friction / p.idle_integral_gain;
            self.idle_integral = (self.idle_integral + error * h).clamp(limit_lo, limit_hi);
        } else {
            self.idle_integral = 0.0;
        }
        let decay = self.decay.factor(h, p.time_constant);
        self.net_torque = target + (self.net_torque - target) * decay;
        event
    }

    /// Combustion torque on the crankshaft: the net torque plus the friction it overcomes
    /// (zero in fuel cut, when the net torque is −friction or less).
    pub fn indicated_torque(&self, p: &IceParams, omega: f64) -> f64 {
        if self.running {
            (self.net_torque + p.friction(omega)).max(0.0)
        } else {
            0.0
        }
    }

    /// Fuel mass flow [kg/s] for the indicated torque at ω.
    pub fn fuel_mass_flow(&self, p: &IceParams, omega: f64) -> f64 {
        let power = self.indicated_torque(p, omega) * omega.max(0.0);
        power / (p.indicated_efficiency * p.heating_value)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> IceParams {
        IceParams {
            full_load: Table1D::new(
                vec![0.0, 100.0, 400.0, 700.0],
                vec![100.0, 250.0, 330.0, 0.0],
                "t",
            )
            .unwrap(),
            time_constant: 0.1,
            idle_speed: 84.0,
            idle_gain: 4.0,
            idle_integral_gain: 20.0,
            firing_speed: 42.0,
            stall_speed: 31.0,
            max_speed: 680.0,
            friction_torque: 15.0,
            viscous_friction: 0.03,
            indicated_efficiency: 0.4,
            heating_value: 43e6,
        }
    }

    #[test]
    fn fires_above_firing_speed_only_when_on() {
        let p = params();
        let mut e = Ice::default();
        assert_eq!(e.step(&p, true, 0.0, 30.0, 1e-3), IceEvent::None);
        assert_eq!(e.step(&p, false, 0.0, 60.0, 1e-3), IceEvent::None);
        assert_eq!(e.step(&p, true, 0.0, 60.0, 1e-3), IceEvent::Fired);
        assert_eq!(e.starts, 1);
        assert_eq!(e.step(&p, true, 0.0, 20.0, 1e-3), IceEvent::Stalled);
    }

    #[test]
    fn willans_line_bsfc_is_plausible() {
        let p = params();
        let mut e = Ice {
            running: true,
            net_torque: 200.0,
            ..Default::default()
        };
        e.net_torque = 200.0;
        let omega = 209.4;
        let fuel = e.fuel_mass_flow(&p, omega);
        let bsfc = fuel / (200.0 * omega) * 3.6e9; // g/kWh
        assert!((220.0..260.0).contains(&bsfc), "{bsfc} g/kWh");
        // Part load is less efficient.
        e.net_torque = 20.0;
        let bsfc_low = e.fuel_mass_flow(&p, omega) / (20.0 * omega) * 3.6e9;
        assert!(bsfc_low > 1.5 * bsfc, "{bsfc_low}");
    }

    #[test]
    fn unloaded_engine_above_idle_cuts_fuel_back_to_idle() {
        let p = params();
        let mut e = Ice {
            running: true,
            ..Default::default()
        };
        for _ in 0..500 {
            e.step(&p, true, 0.0, 120.0, 1e-3);
        }
        assert!(
            e.indicated_torque(&p, 120.0) < p.friction(120.0),
            "it must not hold 120 rad/s"
        );
        for _ in 0..500 {
            e.step(&p, true, 0.0, 60.0, 1e-3);
        }
        assert!(
            e.indicated_torque(&p, 60.0) > p.friction(60.0),
            "below idle it must push"
        );
    }

    #[test]
    fn torque_follows_request_first_order_within_limit() {
        let p = params();
        let mut e = Ice {
            running: true,
            ..Default::default()
        };
        for _ in 0..100 {
            e.step(&p, true, 1000.0, 200.0, 1e-3);
        }
        let limit = p.max_torque(200.0);
        let expected = limit * (1.0 - (-1.0f64).exp());
        assert!(
            (e.net_torque - expected).abs() < 1e-6 * limit,
            "{}",
            e.net_torque
        );
    }
}
