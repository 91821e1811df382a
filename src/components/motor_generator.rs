//! Motor-generator: torque limits over speed (constant torque up to the base speed, then
//! constant power, none above the top speed) and losses, so that motoring draws more and
//! generating returns less electrical power than the shaft power:
//! P_el = T·ω + k_cu·T² + k_fe·ω² + k_fr·|ω|.

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MgParams {
    pub max_torque: f64,
    pub max_power: f64,
    pub max_speed: f64,
    pub copper_loss: f64,
    pub iron_loss: f64,
    pub friction_loss: f64,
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

    pub fn loss(&self, torque: f64, omega: f64) -> f64 {
        self.copper_loss * torque * torque
            + self.iron_loss * omega * omega
            + self.friction_loss * omega.abs()
    }

    pub fn electric_power(&self, torque: f64, omega: f64) -> f64 {
        torque * omega + self.loss(torque, omega)
    }

    /// The torque range [min, max] at ω whose electrical power lies within
    /// [−charge_limit, discharge_limit] and within the machine limit. It always contains the
    /// torque of least electrical power closest to zero, so it is never empty.
    pub fn torque_range(&self, omega: f64, discharge_limit: f64, charge_limit: f64) -> (f64, f64) {
        let t_m = self.torque_limit(omega);
        let (mut lo, mut hi) = (-t_m, t_m);
        let k = self.copper_loss;
        let l0 = self.iron_loss * omega * omega + self.friction_loss * omega.abs();
        if k > 0.0 {
            // P(T) = k·T² + ω·T + l0 is a convex parabola in T.
            let roots = |p: f64| {
                let disc = omega * omega - 4.0 * k * (l0 - p);
                (disc >= 0.0).then(|| {
                    let s = disc.sqrt();
                    ((-omega - s) / (2.0 * k), (-omega + s) / (2.0 * k))
                })
            };
            match roots(discharge_limit) {
                Some((a1, a2)) => {
                    lo = lo.max(a1);
                    hi = hi.min(a2);
                }
                None => {
                    // Not even the losses fit: only the least-power torque remains.
                    let t = (-omega / (2.0 * k)).clamp(-t_m, t_m);
                    return (t, t);
                }
            }
            if let Some((b1, b2)) = roots(-charge_limit) {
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
        } else if omega != 0.0 {
            let a = (discharge_limit - l0) / omega;
            let b = (-charge_limit - l0) / omega;
            let (tmin, tmax) = if omega > 0.0 { (b, a) } else { (a, b) };
            lo = lo.max(tmin);
            hi = hi.min(tmax);
        }
        if lo > hi {
            let t = 0.0f64.clamp(lo.min(hi), hi.max(lo));
            return (t, t);
        }
        (lo, hi)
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
}
