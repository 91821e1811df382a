//! Shift quality as a calibration engineer reads it: duration, peak jerk of the output torque,
//! friction energy of all elements, and flare (input speed above both synchronous speeds).

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct ShiftQuality {
    pub duration: f64,
    /// Largest |dT/dt| of the filtered output torque [N·m/s].
    pub peak_jerk: f64,
    /// Friction work of all elements during the shift [J].
    pub energy: f64,
    /// Largest excess of the input speed over both synchronous speeds [rad/s].
    pub flare: f64,
}

#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct ShiftMonitor {
    /// Output torque through a first-order filter (for the jerk).
    filtered_torque: f64,
    running: Option<ShiftQuality>,
    ratios: (f64, f64),
    pub last: ShiftQuality,
    pub count: i32,
    decay: super::valve::Decay,
}

impl ShiftMonitor {
    pub fn new(output_torque: f64) -> Self {
        ShiftMonitor {
            filtered_torque: output_torque,
            ..Default::default()
        }
    }

    /// A shift between gears of these speed ratios begins.
    pub fn start(&mut self, ratio_from: f64, ratio_to: f64) {
        self.running = Some(ShiftQuality::default());
        self.ratios = (ratio_from, ratio_to);
    }

    /// One sub-step of length h: output torque, input and output shaft speeds, friction work.
    pub fn sample(
        &mut self,
        h: f64,
        tau: f64,
        output_torque: f64,
        w_in: f64,
        w_out: f64,
        friction_work: f64,
    ) {
        let previous = self.filtered_torque;
        self.filtered_torque += (output_torque - previous) * (1.0 - self.decay.factor(h, tau));
        if let Some(q) = self.running.as_mut() {
            q.duration += h;
            q.energy += friction_work;
            q.peak_jerk = q
                .peak_jerk
                .max(((self.filtered_torque - previous) / h).abs());
            let sync = (self.ratios.0 * w_out)
                .abs()
                .max((self.ratios.1 * w_out).abs());
            q.flare = q.flare.max(w_in.abs() - sync);
        }
    }

    /// The running shift has ended.
    pub fn finish(&mut self) {
        if let Some(q) = self.running.take() {
            self.last = ShiftQuality {
                flare: q.flare.max(0.0),
                ..q
            };
            self.count += 1;
        }
    }
}
