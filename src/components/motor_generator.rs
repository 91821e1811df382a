//! Motor-generator with its inverter: torque limits over speed (constant torque up to the base
//! speed, then constant power, none above the top speed) and losses, so that motoring draws
//! more and generating returns less electrical power at the DC link than the shaft power:
//!
//! P_el = T·ω + k_cu·T² + k_fe·ω² + k_fr·|ω| + k_sw·|T| + k_c·T².
//!
//! Machine: copper loss in the winding resistance (phase current ∝ torque below the base
//! speed), eddy-current iron loss ∝ ω², hysteresis and bearing losses ∝ |ω|. Inverter: the
//! switching losses and the conduction losses across the devices' threshold voltage grow with
//! the phase current (∝ |T|), the conduction losses in the devices' on-resistance with its
//! square (∝ T²): the loss model of IGBT inverters in Graovac and Pürschel, "IGBT power
//! losses calculation using the data-sheet parameters" (Infineon application note, 2009):
//! P_cond = V_CE0·I + r_CE·I², P_sw ∝ I·V_dc·f_sw; machine and converter losses as in
//! Guzzella and Sciarretta, "Vehicle Propulsion Systems" (3rd ed., 2013), ch. 4.

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MgParams {
    pub max_torque: f64,
    pub max_power: f64,
    pub max_speed: f64,
    pub copper_loss: f64,
    pub iron_loss: f64,
    pub friction_loss: f64,
    /// Inverter losses per torque (switching, device threshold voltage): P = k_sw·|T|.
    pub inverter_linear_loss: f64,
    /// Inverter losses per squared torque (device on-resistance): P = k_c·T².
    pub inverter_quadratic_loss: f64,
}

impl MgParams {
    /// Machine torque limit at ω (symmetric for motoring and generating): constant torque,
    /// then constant power, fading linearly to zero over the last 5 % below the top speed (a
    /// limit that jumped to zero there would make a speed-controlled request chatter).
    pub fn torque_limit(&self, omega: f64) -> f64 {
        let w = omega.abs();
        if w >= self.max_speed {
            return 0.0;
        }
        let limit = if w * self.max_torque <= self.max_power {
            self.max_torque
        } else {
            self.max_power / w
        };
        let fade_start = 0.95 * self.max_speed;
        if w > fade_start {
            limit * (self.max_speed - w) / (self.max_speed - fade_start)
        } else {
            limit
        }
    }

    /// Machine and inverter losses at torque T and speed ω [W].
    pub fn loss(&self, torque: f64, omega: f64) -> f64 {
        (self.copper_loss + self.inverter_quadratic_loss) * torque * torque
            + self.inverter_linear_loss * torque.abs()
            + self.iron_loss * omega * omega
            + self.friction_loss * omega.abs()
    }

    /// The inverter's share of [`Self::loss`] [W].
    pub fn inverter_loss(&self, torque: f64) -> f64 {
        self.inverter_quadratic_loss * torque * torque + self.inverter_linear_loss * torque.abs()
    }

    /// Coefficients (k, b0) of P(T) = k·T² + b0·T + a·|T| + l0(ω) for the speed ω + r·T:
    /// shaft power T·(ω + r·T), copper and inverter losses, and the iron and friction losses
    /// at ω + r·T (k_fe·(ω + r·T)², k_fr·|ω|·(1 + r·T/ω) while ω + r·T keeps the sign of ω).
    fn quadratic(&self, omega: f64, r: f64) -> (f64, f64) {
        let k = self.copper_loss + self.inverter_quadratic_loss + r + self.iron_loss * r * r;
        let b0 = omega * (1.0 + 2.0 * self.iron_loss * r) + self.friction_loss * r * omega.signum();
        (k, b0)
    }

    /// The torques whose electrical power is at most `p`: an interval, P(T) being convex
    /// (k·T² + b0·T + a·|T| + l0, [`Self::quadratic`]), or None. Each half (T ≥ 0, T ≤ 0) is
    /// a quadratic.
    fn at_most(&self, omega: f64, response: f64, p: f64) -> Option<(f64, f64)> {
        let (k, omega_eff) = self.quadratic(omega, response);
        let a = self.inverter_linear_loss;
        let c = self.iron_loss * omega * omega + self.friction_loss * omega.abs() - p;
        let mut out: Option<(f64, f64)> = None;
        for (b, lo_bound, hi_bound) in [
            (omega_eff + a, 0.0, f64::INFINITY),
            (omega_eff - a, f64::NEG_INFINITY, 0.0),
        ] {
            if let Some((x1, x2)) = quadratic_at_most(k, b, c) {
                let (x1, x2) = (x1.max(lo_bound), x2.min(hi_bound));
                if x1 <= x2 {
                    out = Some(match out {
                        None => (x1, x2),
                        Some((l, h)) => (l.min(x1), h.max(x2)),
                    });
                }
            }
        }
        out
    }

    /// The torque of least electrical power at ω, within ±t_m.
    fn least_power_torque(&self, omega: f64, response: f64, t_m: f64) -> f64 {
        let (k, omega) = self.quadratic(omega, response);
        let a = self.inverter_linear_loss;
        if k <= 0.0 {
            return 0.0;
        }
        let t = if omega < -a {
            -(omega + a) / (2.0 * k)
        } else if omega > a {
            -(omega - a) / (2.0 * k)
        } else {
            0.0
        };
        t.clamp(-t_m, t_m)
    }

    pub fn electric_power(&self, torque: f64, omega: f64) -> f64 {
        torque * omega + self.loss(torque, omega)
    }

    /// The torque range [min, max] at ω whose electrical power lies within
    /// [−charge_limit, discharge_limit] and within the machine limit. It always contains the
    /// torque of least electrical power closest to zero, so it is never empty.
    pub fn torque_range(&self, omega: f64, discharge_limit: f64, charge_limit: f64) -> (f64, f64) {
        self.torque_range_responding(omega, 0.0, discharge_limit, charge_limit)
    }

    /// [`Self::torque_range`] for a machine whose speed responds to its own torque: the speed
    /// the power is drawn at is ω + r·T (r ≥ 0 [rad/s per N·m], e.g. half a step's length over
    /// the inertia the MG sees): shaft power T·(ω + r·T) and the losses at ω + r·T.
    pub fn torque_range_responding(
        &self,
        omega: f64,
        response: f64,
        discharge_limit: f64,
        charge_limit: f64,
    ) -> (f64, f64) {
        let r = if response.is_finite() {
            response.max(0.0)
        } else {
            0.0
        };
        let t_m = self.torque_limit(omega);
        let (mut lo, mut hi) = (-t_m, t_m);
        match self.at_most(omega, r, discharge_limit) {
            Some((a1, a2)) => {
                lo = lo.max(a1);
                hi = hi.min(a2);
            }
            None => {
                // Not even the losses fit: only the least-power torque remains.
                let t = self.least_power_torque(omega, r, t_m);
                return (t, t);
            }
        }
        if let Some((b1, b2)) = self.at_most(omega, r, -charge_limit) {
            // Excluded: (b1, b2), where generating would exceed the charge limit.
            if b2 <= 0.0 {
                lo = lo.max(b2);
            } else if b1 >= 0.0 {
                hi = hi.min(b1);
            } else {
                // Zero torque itself would charge too hard (cannot happen with losses ≥ 0).
                lo = lo.max(0.0);
                hi = hi.min(0.0);
            }
        }
        if lo > hi {
            let t = 0.0f64.clamp(lo.min(hi), hi.max(lo));
            return (t, t);
        }
        (lo, hi)
    }
}

/// {x : k·x² + b·x + c ≤ 0} for k ≥ 0, as an interval (infinite ends for k = 0), or None.
fn quadratic_at_most(k: f64, b: f64, c: f64) -> Option<(f64, f64)> {
    if k > 0.0 {
        let disc = b * b - 4.0 * k * c;
        (disc >= 0.0).then(|| {
            let s = disc.sqrt();
            ((-b - s) / (2.0 * k), (-b + s) / (2.0 * k))
        })
    } else if b > 0.0 {
        Some((f64::NEG_INFINITY, -c / b))
    } else if b < 0.0 {
        Some((-c / b, f64::INFINITY))
    } else {
        (c <= 0.0).then_some((f64::NEG_INFINITY, f64::INFINITY))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p() -> MgParams {
        MgParams {
            max_torque: 240.0,
            max_power: 42000.0,
            max_speed: 733.0,
            copper_loss: 0.04,
            iron_loss: 0.0015,
            friction_loss: 0.1,
            inverter_linear_loss: 0.0,
            inverter_quadratic_loss: 0.0,
        }
    }

    #[test]
    fn constant_torque_then_constant_power() {
        let m = p();
        assert_eq!(m.torque_limit(100.0), 240.0);
        assert!((m.torque_limit(400.0) - 105.0).abs() < 1e-9);
        assert_eq!(m.torque_limit(800.0), 0.0);
        assert!((m.torque_limit(0.975 * 733.0) - 0.5 * 42000.0 / (0.975 * 733.0)).abs() < 1e-9);
    }

    #[test]
    fn motoring_draws_more_generating_returns_less() {
        let m = p();
        assert!(m.electric_power(100.0, 300.0) > 100.0 * 300.0);
        assert!(m.electric_power(-100.0, 300.0) > -100.0 * 300.0);
        assert!(m.electric_power(-100.0, 300.0) < 0.0);
    }

    #[test]
    fn battery_limits_bound_the_torque() {
        let m = p();
        let (lo, hi) = m.torque_range(300.0, 10000.0, 5000.0);
        assert!((m.electric_power(hi, 300.0) - 10000.0).abs() < 1e-6);
        assert!((m.electric_power(lo, 300.0) + 5000.0).abs() < 1e-6);
        let (lo, hi) = m.torque_range(300.0, 1e9, 1e9);
        assert_eq!((lo, hi), (-140.0, 140.0));
    }

    /// The HybridVehicle defaults with the inverter (modelDescription/HybridVehicle.xml).
    fn with_inverter() -> MgParams {
        MgParams {
            inverter_linear_loss: 6.0,
            inverter_quadratic_loss: 0.01,
            ..p()
        }
    }

    #[test]
    fn map_point_by_hand() {
        // 100 N·m at 300 rad/s (2865 rpm), shaft power 30 kW:
        // copper 0.04·100² = 400 W, iron 0.0015·300² = 135 W, friction 0.1·300 = 30 W,
        // inverter 6·100 + 0.01·100² = 600 + 100 = 700 W; total 1265 W.
        // Motoring: η = 30 000 / 31 265 = 0.959539; generating: (30 000 − 1265)/30 000 = 0.957833.
        let m = with_inverter();
        assert!((m.loss(100.0, 300.0) - 1265.0).abs() < 1e-9);
        assert!((m.inverter_loss(-100.0) - 700.0).abs() < 1e-9);
        let motoring = 100.0 * 300.0 / m.electric_power(100.0, 300.0);
        assert!((motoring - 0.959539).abs() < 1e-6, "{motoring}");
        let generating = -m.electric_power(-100.0, 300.0) / (100.0 * 300.0);
        assert!((generating - 0.957833).abs() < 1e-6, "{generating}");
    }

    #[test]
    fn battery_limits_bound_the_torque_with_the_inverter() {
        let m = with_inverter();
        for w in [-300.0, -2.0, 0.0, 2.0, 150.0, 300.0] {
            let (lo, hi) = m.torque_range(w, 10000.0, 5000.0);
            let t_m = m.torque_limit(w);
            for t in [lo, hi] {
                let p = m.electric_power(t, w);
                let at_limit = (p - 10000.0).abs() < 1e-6 || (p + 5000.0).abs() < 1e-6;
                assert!(
                    at_limit || (t.abs() - t_m).abs() < 1e-9,
                    "ω {w}: T {t} P {p}"
                );
                assert!(
                    (-5000.0 - 1e-6..=10000.0 + 1e-6).contains(&p),
                    "ω {w}: T {t} P {p}"
                );
            }
            assert!(lo < hi);
        }
        // A battery that gives nothing: only the torque of least power, which at standstill
        // is zero (every torque costs inverter and copper losses).
        assert_eq!(m.torque_range(0.0, 0.0, 0.0), (0.0, 0.0));
    }

    #[test]
    fn a_responding_speed_is_within_the_limit_at_the_speed_it_reaches() {
        // The speed rises by r·T with the torque: at the limits, T·(ω + r·T) + loss(T, ω + r·T)
        // is exactly the discharge (charge) limit.
        let m = with_inverter();
        let (w, r) = (300.0, 0.02);
        let (lo, hi) = m.torque_range_responding(w, r, 10000.0, 5000.0);
        let p = |t: f64| t * (w + r * t) + m.loss(t, w + r * t);
        assert!((p(hi) - 10000.0).abs() < 1e-6, "{}", p(hi));
        assert!((p(lo) + 5000.0).abs() < 1e-6, "{}", p(lo));
        let (lo0, hi0) = m.torque_range(w, 10000.0, 5000.0);
        // Motoring raises the speed and so the power: less torque fits the discharge limit.
        assert!(hi < hi0 && lo != lo0);
        assert_eq!(m.torque_range_responding(w, 0.0, 1e4, 5e3), (lo0, hi0));
    }
}
