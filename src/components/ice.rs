//! Internal combustion engine: full-load curve, first-order torque response, idle speed
//! control, firing and stalling, and fuel from a part-load loss model.
//!
//! The engine's motoring drag (T0 + c1·ω) is not here: it is a friction element and a damper
//! in the rotational network, so that it acts also when the engine is off or in fuel cut and
//! holds the crankshaft at rest without chattering. When the engine fires, the network gets
//! that drag plus the net (brake) torque, so the crankshaft receives exactly the net torque.
//!
//! Fuel comes from the gross indicated torque the combustion must produce for that net torque
//! while firing (Willans line in mean effective pressures, Heywood 1988, ch. 13 and 15):
//! T_ig = T_b + V_d/(4π)·(fmep + pmep), fuel power = T_ig·ω / η_i, with
//! - friction mep in the form of Chen and Flynn (SAE 650733, 1965):
//!   fmep = C + A·bmep + B·c_m + Q·c_m², c_m = S·ω/π the mean piston speed (the load term
//!   A·bmep stands for their peak-pressure term, peak pressure rising with load);
//! - pumping mep falling with load, as the throttle opens and the intake pressure approaches
//!   ambient: pmep = P0·(1 − T_b/T_max(ω)), P0 at no load, zero at full load.
//!
//! Between fuel cut (net = −drag) and zero net torque, which the idle control and the torque
//! lag pass through, T_ig goes linearly from 0 to its no-load value, so fuel never jumps.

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
    /// Gross indicated efficiency η_i of the Willans line.
    pub indicated_efficiency: f64,
    pub heating_value: f64,
    /// Displaced volume V_d [m³] (turns mean effective pressures into torques).
    pub displacement: f64,
    /// Stroke S [m] (for the mean piston speed).
    pub stroke: f64,
    /// Friction mep: constant C [Pa].
    pub fmep_constant: f64,
    /// Friction mep: load coefficient A (per Pa of bmep) [1].
    pub fmep_load: f64,
    /// Friction mep: piston-speed coefficient B [Pa·s/m].
    pub fmep_piston_speed: f64,
    /// Friction mep: piston-speed-squared coefficient Q [Pa·s²/m²].
    pub fmep_piston_speed_squared: f64,
    /// Pumping mep at no load P0 [Pa].
    pub pmep_no_load: f64,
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

    /// Engine friction torque at ω > 0 (as the network applies it while turning forward),
    /// warm friction times the factor `f` (≥ 1 while cold, see `engine_thermal`).
    pub fn friction(&self, omega: f64, f: f64) -> f64 {
        f * (self.friction_torque + self.viscous_friction * omega.max(0.0))
    }

    /// Torque of one pascal of mean effective pressure [N·m/Pa] (four-stroke: V_d/(4π)).
    pub fn mep_to_torque(&self) -> f64 {
        self.displacement / (4.0 * std::f64::consts::PI)
    }

    /// Friction plus pumping torque the combustion covers while firing at ω with net (brake)
    /// torque `brake` ≥ 0 [N·m], the friction mep times the factor `f` (pumping unchanged).
    pub fn part_load_loss(&self, omega: f64, brake: f64, f: f64) -> f64 {
        let k = self.mep_to_torque();
        let brake = brake.max(0.0);
        let c_m = self.stroke * omega.max(0.0) / std::f64::consts::PI;
        let fmep = self.fmep_constant
            + self.fmep_piston_speed * c_m
            + self.fmep_piston_speed_squared * c_m * c_m;
        let t_max = self.max_torque(omega);
        let throttle_closed = if t_max > 0.0 {
            (1.0 - brake / t_max).clamp(0.0, 1.0)
        } else {
            1.0
        };
        k * (f * fmep + self.pmep_no_load * throttle_closed) + f * self.fmep_load * brake
    }

    /// Gross indicated torque that produces the net torque `net` at ω while firing [N·m]:
    /// net + part-load losses for net ≥ 0; linear from zero at fuel cut (net = −drag) to the
    /// no-load value at net = 0.
    pub fn gross_indicated_torque(&self, net: f64, omega: f64, f: f64) -> f64 {
        if net >= 0.0 {
            return net + self.part_load_loss(omega, net, f);
        }
        let drag = self.friction(omega, f);
        if drag <= 0.0 || net <= -drag {
            return 0.0;
        }
        self.part_load_loss(omega, 0.0, f) * (net + drag) / drag
    }

    /// Fuel mass flow [kg/s] firing at ω with net torque `net` and friction factor `f`.
    pub fn fuel_mass_flow(&self, net: f64, omega: f64, f: f64) -> f64 {
        self.gross_indicated_torque(net, omega, f) * omega.max(0.0)
            / (self.indicated_efficiency * self.heating_value)
    }

    /// Brake specific fuel consumption [kg/J] at ω and net torque `net` > 0, warm.
    pub fn bsfc(&self, net: f64, omega: f64) -> f64 {
        self.fuel_mass_flow(net, omega, 1.0) / (net * omega)
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Ice {
    pub running: bool,
    /// Net torque the combustion delivers beyond friction (first-order state) [N·m].
    pub net_torque: f64,
    idle_integral: f64,
    pub starts: i32,
    decay: super::valve::Decay,
    /// Friction over the warm friction of the fuel map (1 warm; set from the engine
    /// temperature each step).
    pub friction_factor: f64,
}

impl Default for Ice {
    fn default() -> Self {
        Ice {
            running: false,
            net_torque: 0.0,
            idle_integral: 0.0,
            starts: 0,
            decay: Default::default(),
            friction_factor: 1.0,
        }
    }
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
    /// An engine at rest with friction `f` times the warm friction.
    pub fn with_friction_factor(f: f64) -> Self {
        Ice {
            friction_factor: f,
            ..Default::default()
        }
    }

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
        let friction = p.friction(omega, self.friction_factor);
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
            (self.net_torque + p.friction(omega, self.friction_factor)).max(0.0)
        } else {
            0.0
        }
    }

    /// Gross indicated torque of the combustion at ω, which the fuel pays for: none unless
    /// firing.
    pub fn gross_indicated_torque(&self, p: &IceParams, omega: f64) -> f64 {
        if self.running {
            p.gross_indicated_torque(self.net_torque, omega, self.friction_factor)
        } else {
            0.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The default SUV engine (modelDescription/HybridVehicle.xml start values).
    fn params() -> IceParams {
        IceParams {
            full_load: Table1D::new(
                vec![0.0, 83.8, 104.7, 209.4, 314.2, 471.2, 628.3, 680.7],
                vec![0.0, 180.0, 230.0, 330.0, 330.0, 330.0, 260.0, 0.0],
                "t",
            )
            .unwrap(),
            time_constant: 0.1,
            idle_speed: 83.8,
            idle_gain: 4.0,
            idle_integral_gain: 20.0,
            firing_speed: 41.9,
            stall_speed: 31.4,
            max_speed: 680.7,
            friction_torque: 15.0,
            viscous_friction: 0.03,
            indicated_efficiency: 0.37,
            heating_value: 43e6,
            displacement: 2.5e-3,
            stroke: 0.09,
            fmep_constant: 0.40e5,
            fmep_load: 0.02,
            fmep_piston_speed: 0.08e5,
            fmep_piston_speed_squared: 0.005e5,
            pmep_no_load: 0.843e5,
        }
    }

    const G_PER_KWH: f64 = 3.6e9; // kg/J → g/kWh
    const RPM: f64 = std::f64::consts::PI / 30.0;

    #[test]
    fn map_point_2000_rpm_100_nm_by_hand() {
        // c_m = S·n/30 = 0.09 m · 2000/30 = 6.0 m/s
        // fmep = 40 000 + 8 000·6 + 500·36 = 106 000 Pa
        // pmep = 84 300 · (1 − 100/330) = 58 754.55 Pa  (T_max(2000 rpm) = 330 N·m)
        // V_d/(4π) = 2.5e-3/(4π) = 1.989437e-4 m³
        // losses = 1.989437e-4 · 164 754.55 + 0.02·100 = 32.777 + 2.000 = 34.777 N·m
        // BSFC = 134.777 / (100 · 0.37 · 43e6) · 3.6e9 = 304.96 g/kWh
        let p = params();
        let w = 2000.0 * RPM;
        assert!((p.part_load_loss(w, 100.0, 1.0) - 34.777).abs() < 1e-3);
        let bsfc = p.bsfc(100.0, w) * G_PER_KWH;
        assert!((bsfc - 304.96).abs() < 0.01, "{bsfc} g/kWh");
    }

    #[test]
    fn warm_idle_fuel_by_hand() {
        // c_m = 0.09·83.8/π = 2.40069 m/s; fmep = 40 000 + 19 205.5 + 2 881.7 = 62 087.2 Pa
        // losses at no load = 1.989437e-4 · (62 087.2 + 84 300) = 29.1228 N·m
        // fuel = 29.1228 · 83.8 / (0.37 · 43e6) = 1.53394e-4 kg/s = 0.7412 l/h at 745 kg/m³
        let p = params();
        let fuel = p.fuel_mass_flow(0.0, 83.8, 1.0);
        assert!((fuel - 1.53394e-4).abs() < 1e-9, "{fuel} kg/s");
        let litres_per_hour = fuel * 3600.0 / 745.0 * 1000.0;
        // Published warm idle of 2.5–3 l gasoline engines: about 0.8 l/h (0.77 l/h at 2.5 l
        // between the US DOE's 2.0 l and 4.6 l figures).
        assert!(
            (0.70..0.85).contains(&litres_per_hour),
            "{litres_per_hour} l/h"
        );
    }

    #[test]
    fn map_meets_published_bsfc_of_a_2005_suv_engine() {
        let p = params();
        let mut best = f64::INFINITY;
        for rpm in (1000..=6000).step_by(100) {
            let w = f64::from(rpm) * RPM;
            let mut t = 20.0;
            while t <= p.max_torque(w) {
                best = best.min(p.bsfc(t, w) * G_PER_KWH);
                t += 5.0;
            }
        }
        assert!((240.0..260.0).contains(&best), "best {best} g/kWh");
        // 1500–2500 rpm, 50–150 N·m: on average in 280–350 g/kWh; the light-load corner
        // (50 N·m, about 2.3 bar bmep) is thirstier, as throttled engines are.
        let (mut sum, mut n, mut lo, mut hi) = (0.0, 0.0, f64::INFINITY, 0.0f64);
        for rpm in (1500..=2500).step_by(100) {
            for t in (50..=150).step_by(10) {
                let b = p.bsfc(f64::from(t), f64::from(rpm) * RPM) * G_PER_KWH;
                sum += b;
                n += 1.0;
                lo = lo.min(b);
                hi = hi.max(b);
            }
        }
        let mean = sum / n;
        assert!((280.0..350.0).contains(&mean), "mean {mean} g/kWh");
        assert!(lo > 260.0 && hi < 430.0, "{lo}..{hi} g/kWh");
        // 100–150 N·m: inside the band or a little better (1500 rpm, 150 N·m: 268 g/kWh).
        for rpm in [1500.0, 2000.0, 2500.0] {
            for t in [100.0, 150.0] {
                let b = p.bsfc(t, rpm * RPM) * G_PER_KWH;
                assert!((265.0..350.0).contains(&b), "{rpm} rpm {t} N·m: {b} g/kWh");
            }
        }
    }

    #[test]
    fn fuel_is_continuous_down_to_fuel_cut() {
        let p = params();
        let w = 150.0;
        let drag = p.friction(w, 1.0);
        assert_eq!(p.gross_indicated_torque(-drag, w, 1.0), 0.0);
        assert_eq!(p.gross_indicated_torque(-2.0 * drag, w, 1.0), 0.0);
        let at_zero = p.gross_indicated_torque(0.0, w, 1.0);
        assert!((p.gross_indicated_torque(-1e-9, w, 1.0) - at_zero).abs() < 1e-6);
        let half = p.gross_indicated_torque(-0.5 * drag, w, 1.0);
        assert!((half - 0.5 * at_zero).abs() < 1e-12);
        // More torque always costs more fuel.
        assert!(p.gross_indicated_torque(10.0, w, 1.0) > at_zero);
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
            e.indicated_torque(&p, 120.0) < p.friction(120.0, 1.0),
            "it must not hold 120 rad/s"
        );
        for _ in 0..500 {
            e.step(&p, true, 0.0, 60.0, 1e-3);
        }
        assert!(
            e.indicated_torque(&p, 60.0) > p.friction(60.0, 1.0),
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
