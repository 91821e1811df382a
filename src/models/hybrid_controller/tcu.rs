//! Transmission control: a gear schedule over gearbox input speed and load with hysteresis and
//! a minimum time in gear, so that the gears never hunt; and kickdown: a driver who asks for
//! (nearly) full torque gets the lowest gear the engine speed allows at once, as production
//! transmission controllers do when the pedal passes the kickdown detent.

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
    /// Unfiltered load at or above which the schedule kicks down (above 1: never).
    pub kickdown_load: f64,
    /// Highest input speed the kickdown gear may start at, as a share of `upshift_high`
    /// (below 1: the kickdown gear never shifts straight back up).
    pub kickdown_speed_fraction: f64,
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
            (load - self.filtered_load) * (1.0 - libm::exp(-h / p.load_filter_time))
        } else {
            load - self.filtered_load
        };
        self.peak_load = (self.peak_load - h / p.load_peak_decay_time).max(self.filtered_load);
        if shifting {
            return self.gear;
        }
        // The driver's explicit request overrides the minimum time in gear: the load is the
        // raw demand, not the filtered one the shift lines use.
        if load >= p.kickdown_load {
            if let Some(g) = Self::kickdown_gear(p, self.gear, wheel, final_drive) {
                self.force(g);
                return self.gear;
            }
        }
        if self.time_in_gear < p.minimum_gear_time {
            return self.gear;
        }
        let line = |low: f64, high: f64, l: f64| low + (high - low) * l.min(1.0);
        // At the kickdown detent the shift lines follow the driver at once (full-load
        // upshifts); otherwise the filtered load keeps a pulsing pedal from moving them.
        let load = if load >= p.kickdown_load {
            self.filtered_load.max(load)
        } else {
            self.filtered_load
        };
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

impl Tcu {
    /// The kickdown target from `gear`: the lowest of the gears one and (from 4th up, where
    /// it swaps one element: 6-4, 5-3, 4-2) two below whose input speed stays at or below
    /// `kickdown_speed_fraction × upshift_high`; `None` if no lower gear allows it.
    fn kickdown_gear(p: &TcuParams, gear: i32, wheel: f64, final_drive: f64) -> Option<i32> {
        if !(2..=6).contains(&gear) {
            return None;
        }
        let lowest = if gear >= 4 { gear - 2 } else { gear - 1 };
        let limit = p.kickdown_speed_fraction * p.upshift_high;
        (lowest..gear).find(|&g| Self::input_speed(p, g, wheel, final_drive) <= limit)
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
            kickdown_load: 0.95,
            kickdown_speed_fraction: 0.943,
        }
    }

    /// Wheel speed [rad/s] for a vehicle speed in km/h (wheel radius 0.36 m).
    fn wheel(kmh: f64) -> f64 {
        kmh / 3.6 / 0.36
    }

    #[test]
    fn kickdown_takes_the_lowest_gear_the_speed_allows() {
        // 80 km/h in 5th: input 3.5·0.867·61.7 = 187 rad/s. 4th gives 250, 3rd 319 (both
        // at most 0.943 · 366.5 = 345.6): 5 → 3, a one-element swap, at once (no minimum time in gear).
        let mut t = Tcu::new();
        t.force(5);
        let g = t.step(&p(), wheel(80.0), 3.5, 1.0, false, 0.01);
        assert_eq!(g, 3);
        // 120 km/h in 6th: input 3.5·0.677·92.6 = 219; 5th 281, 4th 375 (above the limit).
        let mut t = Tcu::new();
        t.force(6);
        assert_eq!(t.step(&p(), wheel(120.0), 3.5, 1.0, false, 0.01), 5);
        // 3rd at 60 km/h: 2nd gives 3.5·2.14·46.3 = 347 rad/s, just above 345.6: no kickdown.
        let mut t = Tcu::new();
        t.force(3);
        assert_eq!(t.step(&p(), wheel(60.0), 3.5, 1.0, false, 0.01), 3);
    }

    #[test]
    fn no_kickdown_below_the_threshold_or_during_a_shift() {
        let mut t = Tcu::new();
        t.force(5);
        assert_eq!(t.step(&p(), wheel(80.0), 3.5, 0.9, false, 0.01), 5);
        assert_eq!(t.step(&p(), wheel(80.0), 3.5, 1.0, true, 0.01), 5);
        let off = TcuParams {
            kickdown_load: 1.5,
            ..p()
        };
        assert_eq!(t.step(&off, wheel(80.0), 3.5, 1.0, false, 0.01), 5);
    }

    #[test]
    fn the_kickdown_gear_does_not_shift_straight_back() {
        // After 5 → 3 at 80 km/h the full-load upshift waits for 366.5 rad/s (3500 rpm), i.e.
        // 92 km/h in 3rd; a second kickdown from 3rd would need 2nd at most 345.6 rad/s.
        let mut t = Tcu::new();
        t.force(5);
        t.step(&p(), wheel(80.0), 3.5, 1.0, false, 0.01);
        for k in 0..300 {
            let g = t.step(&p(), wheel(80.0 + 0.03 * k as f64), 3.5, 1.0, false, 0.01);
            assert_eq!(g, 3, "step {k}");
        }
        let mut upshifted = false;
        for k in 0..2000 {
            let kmh = 89.0 + 0.005 * k as f64;
            if t.step(&p(), wheel(kmh), 3.5, 1.0, false, 0.01) == 4 {
                assert!(kmh > 92.0, "upshift at {kmh} km/h");
                upshifted = true;
                break;
            }
        }
        assert!(upshifted);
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
