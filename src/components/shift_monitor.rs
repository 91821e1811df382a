//! Shift quality as a calibration engineer reads it, from every internal step of the shift (so
//! a master's communication step does not change it): the duration of the shift and of each of
//! its phases, peak jerk of the output torque, torque hole and overshoot, friction energy of
//! each element, flare (input speed above both synchronous speeds), whether a tie-up occurred,
//! and, where the vehicle's longitudinal acceleration is known, its peak jerk and vibration dose
//! value with the ISO 2631-1 weighting Wd.

use super::iso2631::WeightingWd;
use super::shift_control::Phase;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct ShiftQuality {
    /// From the demand to the end of the end phase [s].
    pub duration: f64,
    /// Time spent in the fill, torque, inertia and end phases [s].
    pub phase_time: [f64; 4],
    /// Largest |dT/dt| of the filtered output torque [N·m/s].
    pub peak_jerk: f64,
    /// Friction work of all elements during the shift [J].
    pub energy: f64,
    /// Friction work of each element (C1, C2, C3, B1, B2) during the shift [J].
    pub element_energy: [f64; 5],
    /// Largest excess of the input speed over both synchronous speeds [rad/s].
    pub flare: f64,
    /// Largest drop of the filtered output torque below the smaller of its values at the start
    /// and at the end of the shift [N·m].
    pub torque_hole: f64,
    /// Largest excess of the filtered output torque over the larger of its values at the start
    /// and at the end of the shift [N·m].
    pub torque_overshoot: f64,
    /// Whether engaged elements could not turn together at some step of the shift.
    pub tie_up: bool,
    /// Largest |da/dt| of the filtered longitudinal acceleration [m/s³] (0 without a vehicle).
    pub vehicle_jerk: f64,
    /// Vibration dose value (∫ a_w⁴ dt)^(1/4) of the Wd-weighted longitudinal acceleration
    /// over the shift [m/s^1.75] (0 without a vehicle).
    pub vdv: f64,
    /// Times the new gear engaged: its elements went from not all locked to all locked (in a
    /// shift that swaps one element, the oncoming one locking while the other holds). 1: it
    /// locked once; a lock that slips again and relocks counts twice, however briefly.
    pub oncoming_locks: i32,
}

/// What one internal step of length `h` shows the monitor.
pub struct Sample {
    pub h: f64,
    /// Time constant of the jerk filters [s].
    pub tau: f64,
    pub output_torque: f64,
    pub w_in: f64,
    pub w_out: f64,
    /// Friction work of each element in the step [J].
    pub element_work: [f64; 5],
    /// The phase whose rules set the step's pressures.
    pub phase: Phase,
    pub tie_up: bool,
    /// Which elements (C1, C2, C3, B1, B2) are locked at the end of the step.
    pub locked: [bool; 5],
    /// Longitudinal acceleration of the vehicle at the end of the step [m/s²], if any.
    pub vehicle_acceleration: Option<f64>,
}

/// What a running shift accumulates besides the final figures.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
struct Running {
    q: ShiftQuality,
    torque_start: f64,
    torque_min: f64,
    torque_max: f64,
    /// ∫ a_w⁴ dt so far [m⁴/s⁷].
    dose: f64,
    /// The new gear's elements (bit i: element i of C1, C2, C3, B1, B2; 0 for neutral).
    new_elements: u8,
    /// Whether they were all locked at the end of the last step.
    engaged: bool,
}

/// The vehicle side: filtered acceleration (for the jerk) and the weighting filter, which run
/// between shifts too so that they are settled when a shift begins.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
struct Ride {
    filtered: f64,
    weighting: WeightingWd,
    weighted: f64,
    decay: super::valve::Decay,
}

#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct ShiftMonitor {
    /// Output torque through a first-order filter (for the jerk, hole and overshoot).
    filtered_torque: f64,
    running: Option<Running>,
    ratios: (f64, f64),
    pub last: ShiftQuality,
    pub count: i32,
    decay: super::valve::Decay,
    ride: Option<Ride>,
}

impl ShiftMonitor {
    pub fn new(output_torque: f64) -> Self {
        ShiftMonitor {
            filtered_torque: output_torque,
            ..Default::default()
        }
    }

    /// A shift between gears of these speed ratios begins, towards the gear of the elements
    /// `new_elements` (bit i: element i of C1, C2, C3, B1, B2); `locked`: which are locked now.
    pub fn start(&mut self, ratio_from: f64, ratio_to: f64, new_elements: u8, locked: [bool; 5]) {
        let t = self.filtered_torque;
        self.running = Some(Running {
            torque_start: t,
            torque_min: t,
            torque_max: t,
            new_elements,
            engaged: Self::all_locked(new_elements, &locked),
            ..Default::default()
        });
        self.ratios = (ratio_from, ratio_to);
    }

    /// One internal step.
    pub fn sample(&mut self, s: &Sample) {
        let previous = self.filtered_torque;
        self.filtered_torque +=
            (s.output_torque - previous) * (1.0 - self.decay.factor(s.h, s.tau));
        let ride_jerk = s
            .vehicle_acceleration
            .map(|a| self.ride_step(s.h, s.tau, a));
        let Some(r) = self.running.as_mut() else {
            return;
        };
        let q = &mut r.q;
        q.duration += s.h;
        if let Some(k) = (s.phase as usize).checked_sub(1) {
            q.phase_time[k] += s.h;
        }
        for (e, w) in q.element_energy.iter_mut().zip(s.element_work) {
            *e += w;
        }
        q.peak_jerk = q
            .peak_jerk
            .max(((self.filtered_torque - previous) / s.h).abs());
        r.torque_min = r.torque_min.min(self.filtered_torque);
        r.torque_max = r.torque_max.max(self.filtered_torque);
        let sync = (self.ratios.0 * s.w_out)
            .abs()
            .max((self.ratios.1 * s.w_out).abs());
        q.flare = q.flare.max(s.w_in.abs() - sync);
        q.tie_up |= s.tie_up;
        let engaged = Self::all_locked(r.new_elements, &s.locked);
        if engaged && !r.engaged {
            q.oncoming_locks += 1;
        }
        r.engaged = engaged;
        if let (Some(jerk), Some(ride)) = (ride_jerk, self.ride.as_ref()) {
            q.vehicle_jerk = q.vehicle_jerk.max(jerk.abs());
            // Squares, not powi: powi's library routine differs between platforms' runtimes.
            let w2 = ride.weighted * ride.weighted;
            r.dose += w2 * w2 * s.h;
        }
    }

    /// Whether the elements of `mask` are all locked (never for an empty mask: neutral).
    fn all_locked(mask: u8, locked: &[bool; 5]) -> bool {
        mask != 0 && (0..5).all(|i| mask & (1 << i) == 0 || locked[i])
    }

    /// Advances the vehicle-side filters; returns the jerk of the step.
    fn ride_step(&mut self, h: f64, tau: f64, a: f64) -> f64 {
        let ride = self.ride.get_or_insert_with(|| {
            let mut r = Ride {
                filtered: a,
                ..Default::default()
            };
            r.weighted = r.weighting.settle(h, a);
            r
        });
        let previous = ride.filtered;
        ride.filtered += (a - previous) * (1.0 - ride.decay.factor(h, tau));
        ride.weighted = ride.weighting.filter(h, a);
        (ride.filtered - previous) / h
    }

    /// The running shift has ended.
    pub fn finish(&mut self) {
        if let Some(r) = self.running.take() {
            let end = self.filtered_torque;
            self.last = ShiftQuality {
                flare: r.q.flare.max(0.0),
                energy: r.q.element_energy.iter().sum(),
                torque_hole: (r.torque_start.min(end) - r.torque_min).max(0.0),
                torque_overshoot: (r.torque_max - r.torque_start.max(end)).max(0.0),
                // sqrt is correctly rounded everywhere (powf is not): the same bits on every platform.
                vdv: r.dose.sqrt().sqrt(),
                ..r.q
            };
            self.count += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn sample(h: f64, torque: f64, accel: Option<f64>, phase: Phase) -> Sample {
        Sample {
            h,
            tau: 0.01,
            output_torque: torque,
            w_in: 100.0,
            w_out: 50.0,
            element_work: [0.0; 5],
            phase,
            tie_up: false,
            locked: [false; 5],
            vehicle_acceleration: accel,
        }
    }

    /// A torque ramp of slope k through the first-order filter: the filtered slope tends to k
    /// (it is k·(1 − e^(−t/τ))), so over a ramp of 50 τ the peak jerk is k to 1e-9.
    #[test]
    fn torque_ramp_of_known_jerk() {
        let (h, k) = (1e-3, 2000.0);
        let mut m = ShiftMonitor::new(100.0);
        m.start(2.0, 1.5, 0, [false; 5]);
        for i in 1..=500 {
            m.sample(&sample(h, 100.0 + k * i as f64 * h, None, Phase::Torque));
        }
        m.finish();
        assert!(
            (m.last.peak_jerk / k - 1.0).abs() < 1e-9,
            "{}",
            m.last.peak_jerk
        );
        assert!((m.last.phase_time[1] - 0.5).abs() < 1e-12);
        assert_eq!(m.last.vehicle_jerk, 0.0);
    }

    #[test]
    fn acceleration_ramp_of_known_jerk() {
        let (h, j) = (1e-3, 4.0);
        let mut m = ShiftMonitor::new(0.0);
        m.sample(&sample(h, 0.0, Some(0.5), Phase::None));
        m.start(2.0, 1.5, 0, [false; 5]);
        for i in 1..=500 {
            m.sample(&sample(
                h,
                0.0,
                Some(0.5 + j * i as f64 * h),
                Phase::Inertia,
            ));
        }
        m.finish();
        assert!(
            (m.last.vehicle_jerk / j - 1.0).abs() < 1e-9,
            "{}",
            m.last.vehicle_jerk
        );
    }

    /// A sine a(t) = A·sin(2πft) weighted by Wd has amplitude A·|Wd(f)|; over whole periods
    /// ∫ a_w⁴ dt = (A·|Wd|)⁴·3T/8, so VDV = A·|Wd(f)|·(3T/8)^(1/4).
    #[test]
    fn sine_of_known_vdv() {
        let (h, amplitude) = (1e-3, 1.5);
        for f in [1.0, 4.0] {
            let mut m = ShiftMonitor::new(0.0);
            let a = |k: usize| amplitude * (2.0 * PI * f * k as f64 * h).sin();
            // 30 s for the 0.4 Hz band limit to settle, then 8 s of shift.
            let settle = 30_000;
            for k in 0..settle {
                m.sample(&sample(h, 0.0, Some(a(k)), Phase::None));
            }
            m.start(2.0, 1.5, 0, [false; 5]);
            for k in settle..settle + 8000 {
                m.sample(&sample(h, 0.0, Some(a(k)), Phase::Inertia));
            }
            m.finish();
            let expected =
                amplitude * WeightingWd::analog_gain(f) * (3.0 * 8.0 / 8.0f64).powf(0.25);
            assert!(
                (m.last.vdv / expected - 1.0).abs() < 2e-3,
                "{f} Hz: VDV {} against {expected}",
                m.last.vdv
            );
        }
    }

    #[test]
    fn hole_overshoot_energy_and_tie_up() {
        let h = 1e-3;
        let mut m = ShiftMonitor::new(200.0);
        for _ in 0..100 {
            m.sample(&sample(h, 200.0, None, Phase::None));
        }
        m.start(2.0, 1.5, 0, [false; 5]);
        // 200 → 80 (hole of 120 below the end value 150) → 400 (overshoot 200 over the start)
        // → 150, each held 0.2 s (20 τ: the filter settles to 2e-9).
        for (torque, phase) in [
            (80.0, Phase::Fill),
            (400.0, Phase::Torque),
            (150.0, Phase::End),
        ] {
            for _ in 0..200 {
                let mut s = sample(h, torque, None, phase);
                s.element_work = [0.0, 1.0, 0.0, 0.5, 0.0];
                s.tie_up = torque > 300.0;
                m.sample(&s);
            }
        }
        m.finish();
        let q = m.last;
        assert!((q.torque_hole - 70.0).abs() < 1e-6, "{}", q.torque_hole);
        assert!(
            (q.torque_overshoot - 200.0).abs() < 1e-6,
            "{}",
            q.torque_overshoot
        );
        assert!((q.element_energy[1] - 600.0).abs() < 1e-9);
        assert!((q.energy - 900.0).abs() < 1e-9);
        assert!(q.tie_up);
        assert_eq!(m.count, 1);
        for (k, want) in [0.2, 0.2, 0.0, 0.2].into_iter().enumerate() {
            assert!((q.phase_time[k] - want).abs() < 1e-12);
        }
    }

    /// The new gear's engagements, counted at every step: 2nd (C2 + B1) from 1st, C2 held
    /// throughout: B1 slipping, locked, slipping again for 2 ms and locked counts twice; C2
    /// alone locking (the engagement from neutral) does not count until B1 holds too.
    #[test]
    fn oncoming_locks_count_every_relock() {
        let h = 1e-3;
        let second = (1 << 1) | (1 << 3);
        let run = |pattern: &[([bool; 5], usize)]| {
            let mut m = ShiftMonitor::new(0.0);
            m.start(2.0, 1.5, second, pattern[0].0);
            for &(locked, steps) in pattern {
                for _ in 0..steps {
                    let mut s = sample(h, 0.0, None, Phase::Inertia);
                    s.locked = locked;
                    m.sample(&s);
                }
            }
            m.finish();
            m.last.oncoming_locks
        };
        let slipping = [false, true, false, false, true];
        let locked = [false, true, false, true, false];
        let open = [false; 5];
        let c2_only = [false, true, false, false, false];
        assert_eq!(run(&[(slipping, 300), (locked, 100)]), 1);
        assert_eq!(
            run(&[(slipping, 300), (locked, 3), (slipping, 2), (locked, 100)]),
            2
        );
        assert_eq!(run(&[(locked, 100)]), 0);
        assert_eq!(run(&[(slipping, 300)]), 0);
        assert_eq!(run(&[(open, 50), (c2_only, 100), (locked, 100)]), 1);
        // Neutral has no elements: nothing engages.
        let mut m = ShiftMonitor::new(0.0);
        m.start(2.0, 0.0, 0, open);
        m.sample(&sample(h, 0.0, None, Phase::Fill));
        m.finish();
        assert_eq!(m.last.oncoming_locks, 0);
    }
}
