//! Transmission control: a gear schedule over gearbox input speed and load with hysteresis and
//! a minimum time in gear, so that the gears never hunt.

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TcuParams {
    pub ratio: [f64; 6],
    pub upshift_low: f64,
    pub upshift_high: f64,
    pub downshift_low: f64,
    pub downshift_high: f64,
    pub minimum_gear_time: f64,
    pub load_filter_time: f64,
    pub load_hysteresis: f64,
    pub load_peak_decay_time: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Tcu {
    pub gear: i32,
    time_in_gear: f64,
    filtered_load: f64,
    peak_load: f64,
}

impl Tcu {
    pub fn new() -> Self {
        Tcu {
            gear: 1,
            time_in_gear: 0.0,
            filtered_load: 0.0,
            peak_load: 0.0,
        }
    }

    /// Forces a gear (e.g. first gear for launch) and restarts the gear timer on a change.
    pub fn force(&mut self, gear: i32) {
        if gear != self.gear {
            self.gear = gear;
            self.time_in_gear = 0.0;
        }
    }

    /// Gearbox input speed in gear `g` for wheel speed `wheel` [rad/s].
    pub fn input_speed(p: &TcuParams, g: i32, wheel: f64, final_drive: f64) -> f64 {
        wheel * final_drive * p.ratio[(g - 1) as usize]
    }

    /// Advances the schedule; `load` in [0, 1] is the share of the available drive torque
    /// asked for; `shifting` holds the gear while a shift runs.
    pub fn step(
        &mut self,
        p: &TcuParams,
        wheel: f64,
        final_drive: f64,
        load: f64,
        shifting: bool,
        h: f64,
    ) -> i32 {
        self.time_in_gear += h;
        let load = load.clamp(0.0, 1.0);
        self.filtered_load += if p.load_filter_time > 0.0 {
            (load - self.filtered_load) * (1.0 - (-h / p.load_filter_time).exp())
        } else {
            load - self.filtered_load
        };
        self.peak_load = (self.peak_load - h / p.load_peak_decay_time).max(self.filtered_load);
        if shifting || self.time_in_gear < p.minimum_gear_time {
            return self.gear;
        }
        let line = |low: f64, high: f64, l: f64| low + (high - low) * l.min(1.0);
        let load = self.filtered_load;
        let up = line(p.upshift_low, p.upshift_high, load);
        let down = line(p.downshift_low, p.downshift_high, load);
        let n = Self::input_speed(p, self.gear, wheel, final_drive);
        if self.gear < 6 && n > up {
            // Only if the next gear keeps the input clear of the downshift line, even at a
            // somewhat higher load than the recent peak (hysteresis in speed and in load).
            let next = Self::input_speed(p, self.gear + 1, wheel, final_drive);
            let guard = line(
                p.downshift_low,
                p.downshift_high,
                self.peak_load + p.load_hysteresis,
            );
            if next > guard * 1.1 {
                self.force(self.gear + 1);
            }
        } else if self.gear > 1 && n < down {
            self.force(self.gear - 1);
        }
        self.gear
    }
}

impl Default for Tcu {
    fn default() -> Self {
        Self::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p() -> TcuParams {
        TcuParams {
            ratio: [3.53, 2.14, 1.475, 1.156, 0.867, 0.677],
            upshift_low: 188.5,
            upshift_high: 366.5,
            downshift_low: 104.7,
            downshift_high: 209.4,
            minimum_gear_time: 1.5,
            load_filter_time: 1.0,
            load_hysteresis: 0.2,
            load_peak_decay_time: 5.0,
        }
    }

    #[test]
    fn no_hunting_at_a_constant_speed() {
        let mut t = Tcu::new();
        let mut changes = 0;
        let mut last = t.gear;
        // Sweep to 20 m/s wheel speed and hold it with a fluctuating load.
        for k in 0..20000 {
            let wheel = (k as f64 * 0.001).min(20.0) / 0.36;
            let load = 0.3 + 0.2 * ((k as f64) * 0.01).sin();
            let g = t.step(&p(), wheel, 3.5, load, false, 0.01);
            if g != last {
                changes += 1;
                last = g;
            }
        }
        assert!(changes <= 6, "{changes} gear changes");
        assert!(t.gear >= 4);
    }
}
