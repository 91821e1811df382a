//! Pressure-control solenoid valve: solenoid current → applied pressure through a static
//! characteristic (table) and a first-order response.

use super::table::Table1D;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ValveParams {
    /// Static characteristic: current [A] → pressure [Pa]. Above the last breakpoint the valve
    /// delivers its last pressure (the supply limit).
    pub characteristic: Table1D,
    /// Time constant of the pressure response [s]; 0 means instantaneous.
    pub time_constant: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Valve {
    /// Applied (valve output) pressure [Pa].
    pub pressure: f64,
    decay: Decay,
    #[serde(skip)]
    target: Target,
}

/// The characteristic's pressure for the last current, remembered: a current is mostly held
/// for many steps (an engaged or a released element), and the table lookup would be repeated
/// at every one. The characteristic is a fixed parameter, so the current alone is the key.
/// Only a cache: not saved with the state, and never part of a comparison.
#[derive(Debug, Clone, Copy, Default)]
struct Target(Option<(u64, f64)>);

impl PartialEq for Target {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl Target {
    fn pressure(&mut self, params: &ValveParams, current: f64) -> f64 {
        match self.0 {
            Some((bits, p)) if bits == current.to_bits() => p,
            _ => {
                let p = params.characteristic.eval(current);
                self.0 = Some((current.to_bits(), p));
                p
            }
        }
    }
}

/// exp(−h/τ) remembered for the last (h, τ): the steps of a run mostly have one length, and
/// the exponential would otherwise dominate a clutch's step.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Decay {
    h: f64,
    tau: f64,
    value: f64,
}

impl Decay {
    pub fn factor(&mut self, h: f64, tau: f64) -> f64 {
        if h != self.h || tau != self.tau {
            *self = Decay {
                h,
                tau,
                // libm, not std: the platforms' exp differ in the last bit.
                value: libm::exp(-h / tau),
            };
        }
        self.value
    }
}

impl Valve {
    /// The valve in steady state for `current`.
    pub fn steady(params: &ValveParams, current: f64) -> Self {
        Valve {
            pressure: params.characteristic.eval(current),
            decay: Decay::default(),
            target: Target::default(),
        }
    }

    /// Advances by `h` with the current held: the exact solution of the first-order lag.
    pub fn step(&mut self, params: &ValveParams, current: f64, h: f64) {
        let target = self.target.pressure(params, current);
        if params.time_constant <= 0.0 {
            self.pressure = target;
        } else {
            let decay = self.decay.factor(h, params.time_constant);
            self.pressure = target + (self.pressure - target) * decay;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_order_response_is_exact() {
        let p = ValveParams {
            characteristic: Table1D::new(vec![0.0, 1.0], vec![0.0, 1e6], "t").unwrap(),
            time_constant: 0.01,
        };
        let mut v = Valve {
            pressure: 0.0,
            decay: Decay::default(),
            target: Target::default(),
        };
        for _ in 0..10 {
            v.step(&p, 1.0, 0.001);
        }
        let exact = 1e6 * (1.0 - (-1.0f64).exp());
        assert!((v.pressure - exact).abs() < 1e-6 * 1e6);
    }

    #[test]
    fn remembered_target_follows_every_change_of_current() {
        let p = ValveParams {
            characteristic: Table1D::new(vec![0.0, 1.0, 2.0], vec![0.0, 1e6, 1.5e6], "t").unwrap(),
            time_constant: 0.0,
        };
        let mut v = Valve::steady(&p, 0.0);
        for current in [0.5, 0.5, 1.5, 1.5, 0.5, 2.0, -0.0, 0.0] {
            v.step(&p, current, 0.001);
            assert_eq!(v.pressure, p.characteristic.eval(current), "{current} A");
        }
        // The remembered value is not part of a comparison.
        assert_eq!(v, Valve::steady(&p, 0.0));
    }
}
