//! The driver: follows the target speed with a feed-forward from the trace's acceleration and
//! the road load, plus proportional-integral feedback on the speed error.

use serde::{Deserialize, Serialize};

const GRAVITY: f64 = 9.80665;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DriverParams {
    pub kp: f64,
    pub ki: f64,
    pub mass: f64,
    pub drag_area: f64,
    pub rolling_resistance: f64,
    pub air_density: f64,
    pub wheel_radius: f64,
    pub standstill_speed: f64,
}

#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct Driver {
    integral: f64,
    previous_target: Option<f64>,
    pub target_acceleration: f64,
    pub speed_error: f64,
}

/// Largest force the integral part may contribute [N] (anti-windup).
const INTEGRAL_FORCE_LIMIT: f64 = 3000.0;

impl Driver {
    /// Wheel torque demand [N·m] for the target and actual speeds over a step of length h.
    pub fn wheel_torque(&mut self, p: &DriverParams, target: f64, speed: f64, h: f64) -> f64 {
        self.target_acceleration = match self.previous_target {
            Some(prev) => (target - prev) / h,
            None => 0.0,
        };
        self.previous_target = Some(target);
        self.speed_error = target - speed;
        if target < p.standstill_speed && speed < p.standstill_speed {
            self.integral = 0.0;
            return 0.0;
        }
        let road = if target > p.standstill_speed {
            p.mass * GRAVITY * p.rolling_resistance
                + 0.5 * p.air_density * p.drag_area * target * target
        } else {
            0.0
        };
        let feed_forward = p.mass * self.target_acceleration + road;
        if p.ki > 0.0 {
            let limit = INTEGRAL_FORCE_LIMIT / p.ki;
            self.integral = (self.integral + self.speed_error * h).clamp(-limit, limit);
        }
        let force = feed_forward + p.kp * self.speed_error + p.ki * self.integral;
        force * p.wheel_radius
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p() -> DriverParams {
        DriverParams {
            kp: 4000.0,
            ki: 800.0,
            mass: 2250.0,
            drag_area: 0.98,
            rolling_resistance: 0.01,
            air_density: 1.2,
            wheel_radius: 0.36,
            standstill_speed: 0.05,
        }
    }

    #[test]
    fn feed_forward_matches_road_load_at_steady_speed() {
        let mut d = Driver::default();
        let t1 = d.wheel_torque(&p(), 20.0, 20.0, 0.01);
        let t2 = d.wheel_torque(&p(), 20.0, 20.0, 0.01);
        let road = (2250.0 * GRAVITY * 0.01 + 0.5 * 1.2 * 0.98 * 400.0) * 0.36;
        assert!((t1 - road).abs() < 1e-9 && (t2 - road).abs() < 1e-9);
    }

    #[test]
    fn zero_at_standstill() {
        let mut d = Driver::default();
        assert_eq!(d.wheel_torque(&p(), 0.0, 0.0, 0.01), 0.0);
    }
}
