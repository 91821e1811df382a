//! Hydraulic actuator of a wet clutch: the oil flow from the valve fills the clearance volume,
//! then moves the piston against the return spring, and beyond the action point compresses the
//! plate pack (spec section 2, steps 2 to 4).
//!
//! The piston is massless: its force balance gives the chamber pressure
//!
//! ```text
//! p·A = F0 + d0·s + d1·max(0, s − s_ap) + k·ṡ + F_f·sign(ṡ)      (0 < s < s_max)
//! ```
//!
//! and the flow is laminar, `V̇ = G·(p_applied − p)`. Below the clearance volume the lines fill
//! against a small compliance that rises to `F0/A`, the pressure at which the piston starts to
//! move. The step is backward Euler in the oil volume V: the chamber pressure is a monotone,
//! piecewise-linear function of the new volume (with a jump where seal friction sets in), so
//! the implicit equation is solved exactly segment by segment — stable for any step, even with
//! a stiff plate pack. Seal friction holds the piston where the pressure lies within ±F_f/A of
//! the static balance (hysteresis).

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ActuatorParams {
    /// Laminar conductance of valve and feed line G [m³/(s·Pa)].
    pub flow_conductance: f64,
    /// Oil volume to fill before the piston moves [m³].
    pub clearance_volume: f64,
    /// Piston area A [m²].
    pub piston_area: f64,
    /// Stroke at which the plates touch s_ap [m].
    pub action_point_stroke: f64,
    /// Stroke at the end stop s_max [m] (> s_ap).
    pub max_stroke: f64,
    /// Return spring preload F0 [N].
    pub spring_preload: f64,
    /// Return spring rate d0 [N/m].
    pub spring_rate: f64,
    /// Plate pack stiffness d1 [N/m].
    pub plate_stiffness: f64,
    /// Piston damping k [N·s/m].
    pub damping: f64,
    /// Seal (Coulomb) friction F_f [N].
    pub seal_friction: f64,
}

impl ActuatorParams {
    /// Checks relations between parameters that single ranges cannot; `prefix` starts the
    /// parameter names in messages (e.g. "C1.").
    pub fn validate(&self, prefix: &str) -> Result<(), String> {
        if self.max_stroke <= self.action_point_stroke {
            return Err(format!(
                "{prefix}maxStroke = {} m must be greater than {prefix}actionPointStroke = {} m",
                self.max_stroke, self.action_point_stroke
            ));
        }
        for (name, v) in [
            ("flowConductance", self.flow_conductance),
            ("pistonArea", self.piston_area),
            ("plateStiffness", self.plate_stiffness),
        ] {
            if v <= 0.0 {
                return Err(format!("{prefix}{name} = {v} must be positive"));
            }
        }
        Ok(())
    }

    fn v_piston_start(&self) -> f64 {
        self.clearance_volume
    }
    fn v_action(&self) -> f64 {
        self.clearance_volume + self.piston_area * self.action_point_stroke
    }
    fn v_max(&self) -> f64 {
        self.clearance_volume + self.piston_area * self.max_stroke
    }

    /// Piston stroke for oil volume `v`.
    pub fn stroke(&self, v: f64) -> f64 {
        ((v - self.clearance_volume) / self.piston_area).clamp(0.0, self.max_stroke)
    }

    /// Force on the plates for oil volume `v` [N].
    pub fn plate_force(&self, v: f64) -> f64 {
        let s = self.stroke(v);
        self.plate_stiffness * (s - self.action_point_stroke).max(0.0)
    }

    /// Chamber pressure in static balance (no motion) at volume `v`.
    pub fn static_pressure(&self, v: f64) -> f64 {
        let a = self.piston_area;
        if v < self.clearance_volume {
            return self.spring_preload / a * (v / self.clearance_volume).max(0.0);
        }
        let s = self.stroke(v);
        (self.spring_preload + self.spring_rate * s + self.plate_force(v)) / a
    }

    /// Static pressure at the action point [Pa]: the piston rests on the plates without force.
    pub fn action_pressure(&self) -> f64 {
        self.static_pressure(self.v_action())
    }

    /// Half-width of seal friction's hysteresis band in pressure, F_f/A [Pa]: a piston at rest
    /// stays where it is while the pressure lies within this of its static balance.
    pub fn friction_pressure(&self) -> f64 {
        self.seal_friction / self.piston_area
    }

    /// Volume whose static pressure is `p` (the inverse of `static_pressure`), for a piston at
    /// rest in balance.
    pub fn steady_volume(&self, p: f64) -> f64 {
        let a = self.piston_area;
        let p_move = self.spring_preload / a;
        if p <= p_move {
            return self.clearance_volume * (p / p_move.max(f64::MIN_POSITIVE)).clamp(0.0, 1.0);
        }
        let p_action = self.static_pressure(self.v_action());
        if p <= p_action {
            let s = (p * a - self.spring_preload) / self.spring_rate.max(f64::MIN_POSITIVE);
            return self.clearance_volume + a * s.min(self.action_point_stroke);
        }
        let s = (p * a - self.spring_preload + self.plate_stiffness * self.action_point_stroke)
            / (self.spring_rate + self.plate_stiffness);
        self.clearance_volume + a * s.min(self.max_stroke)
    }
}

/// The evolving state: the oil volume in the chamber (lines included).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Actuator {
    pub volume: f64,
    /// Chamber pressure over the last step [Pa].
    pub chamber_pressure: f64,
}

impl Actuator {
    /// At rest in balance with the applied pressure `p`.
    pub fn steady(params: &ActuatorParams, p: f64) -> Self {
        Actuator {
            volume: params.steady_volume(p),
            chamber_pressure: p,
        }
    }

    pub fn stroke(&self, params: &ActuatorParams) -> f64 {
        params.stroke(self.volume)
    }

    pub fn plate_force(&self, params: &ActuatorParams) -> f64 {
        params.plate_force(self.volume)
    }

    /// Backward-Euler step of length `h` with the applied pressure `p_applied` at its end.
    pub fn step(&mut self, params: &ActuatorParams, p_applied: f64, h: f64) {
        let v0 = self.volume;
        let hg = h * params.flow_conductance;
        let a = params.piston_area;
        let s0 = params.stroke(v0);
        let friction = params.seal_friction / a;
        // At rest in balance (within the seal friction band where the piston can move; exactly
        // where it cannot): nothing flows. This is the common case of an engaged or an empty
        // element, and the same answer the segment search below gives.
        let band = if v0 > params.v_piston_start() && v0 < params.v_max() {
            friction
        } else {
            0.0
        };
        let p_static = params.static_pressure(v0);
        let imbalance = p_static - p_applied;
        // Round-off of the pressures (1e-9 of them, a few mPa at line pressure) counts as
        // balance: a piston that has come to rest at the edge of its friction band otherwise
        // stays a round-off beyond it and creeps by round-off every step through the segment
        // search below.
        let round_off = 1e-9 * (p_static.abs() + p_applied.abs());
        if imbalance.abs() <= band + round_off {
            self.chamber_pressure = p_applied;
            return;
        }
        // Only the lines fill or drain (the piston stays at rest below the pressure that
        // moves it): the residual is linear there, solved directly. This is the common case of
        // a released element draining.
        let c = params.clearance_volume;
        if c > 0.0 && v0 <= c && p_applied <= params.spring_preload / a {
            let k = params.spring_preload / a / c;
            let v = (v0 / hg + p_applied) / (1.0 / hg + k);
            if v <= c {
                self.volume = v;
                self.chamber_pressure = p_applied - (v - v0) / hg;
                return;
            }
        }
        // Flow balance without seal friction: F(v) = (v − v0)/(h·G) + p(v) + k·ṡ/A − p_applied.
        let continuous = |v: f64| {
            (v - v0) / hg
                + params.static_pressure(v)
                + params.damping * (params.stroke(v) - s0) / (h * a)
                - p_applied
        };
        // F is non-decreasing and linear between these volumes; seal friction adds ±F_f/A
        // wherever the stroke differs from s0, jumping at the start volume (clamped to the
        // piston range).
        let v_max = params.v_max();
        let jump = v0.clamp(params.v_piston_start(), v_max);
        let mut points = [0.0, params.v_piston_start(), params.v_action(), v_max, jump];
        points.sort_by(|x, y| x.total_cmp(y));
        // Seal friction on the open segment (lo, hi): the sign of the stroke change there.
        let sigma = |lo: f64, hi: f64| {
            let ds = params.stroke(0.5 * (lo + hi)) - s0;
            if ds == 0.0 {
                0.0
            } else {
                ds.signum()
            }
        };
        let at = points.iter().rposition(|&p| p == jump).unwrap_or(0);
        let left = points[..at].iter().rev().copied().find(|&p| p < jump);
        let right = points[at + 1..].iter().copied().find(|&p| p > jump);
        let f_jump = continuous(jump);
        let f_left = left.map_or(f64::NEG_INFINITY, |lo| f_jump + friction * sigma(lo, jump));
        let f_right = right.map_or(f64::INFINITY, |hi| f_jump + friction * sigma(jump, hi));
        // F is non-decreasing: the root lies at the jump, to its right, or to its left, and
        // usually in the adjacent segment.
        let v_new = if f_left <= 0.0 && f_right >= 0.0 {
            jump
        } else if f_right < 0.0 {
            let mut v_new = v_max; // No root below the end stop: the stop takes the excess.
            let (mut lo, mut f_lo) = (jump, f_right);
            for &hi in points[at + 1..].iter().filter(|&&p| p > jump) {
                if hi <= lo {
                    continue;
                }
                let sg = sigma(lo, hi);
                let f_hi = continuous(hi) + friction * sg;
                if f_hi >= 0.0 {
                    v_new = lo + (hi - lo) * (-f_lo) / (f_hi - f_lo);
                    break;
                }
                lo = hi;
                f_lo = f_hi;
            }
            v_new
        } else {
            let mut v_new = 0.0; // Empty: nothing left to drain.
            let (mut hi, mut f_hi) = (jump, f_left);
            for &lo in points[..at].iter().rev().filter(|&&p| p < jump) {
                if lo >= hi {
                    continue;
                }
                let sg = sigma(lo, hi);
                let f_lo = continuous(lo) + friction * sg;
                if f_lo <= 0.0 {
                    v_new = lo + (hi - lo) * (-f_lo) / (f_hi - f_lo);
                    break;
                }
                hi = lo;
                f_hi = f_lo;
            }
            v_new
        };
        self.volume = v_new;
        self.chamber_pressure = p_applied - (v_new - v0) / hg;
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// The default gearbox element's actuator (also the gearbox tests' element).
    pub fn params() -> ActuatorParams {
        ActuatorParams {
            flow_conductance: 2.5e-10,
            clearance_volume: 5e-6,
            piston_area: 5.93e-3,
            action_point_stroke: 1.5e-3,
            max_stroke: 3e-3,
            spring_preload: 500.0,
            spring_rate: 5e4,
            plate_stiffness: 2e7,
            damping: 2e3,
            seal_friction: 50.0,
        }
    }

    #[test]
    fn steady_volume_inverts_static_pressure() {
        let p = params();
        for bar in [0.2, 0.8, 1.0, 3.0, 10.0, 17.5] {
            let v = p.steady_volume(bar * 1e5);
            assert!(
                (p.static_pressure(v) - bar * 1e5).abs() < 1e-6 * 1e5,
                "{bar} bar"
            );
        }
    }

    /// The premise of the gearbox's kiss point: a piston that has landed on the plates stays
    /// on them at a pressure inside seal friction's band below the action point, the seals
    /// holding all but about (1 − share)·F_f of the force on the plates, and backs off below the
    /// band by the spring's travel for the pressure beyond it.
    #[test]
    fn a_landed_piston_stays_on_the_plates_within_the_friction_band() {
        let p = params();
        let band = p.friction_pressure();
        for share in [0.5, 0.9, 1.12] {
            let mut a = Actuator::steady(&p, 1.36e5);
            assert!(a.stroke(&p) > p.action_point_stroke);
            // (Backing off, the oil flows out against a falling pressure difference: a time
            // constant of A²/(G·d0) = 2.8 s.)
            for _ in 0..40_000 {
                a.step(&p, p.action_pressure() - share * band, 1e-3);
            }
            let gap = p.action_point_stroke - a.stroke(&p);
            let force = a.plate_force(&p);
            if share < 1.0 {
                // (The spring takes its share of the plates' compression.)
                let stiffness = p.plate_stiffness / (p.plate_stiffness + p.spring_rate);
                let wanted = (1.0 - share) * p.seal_friction * stiffness;
                assert!((force - wanted).abs() < 1e-4, "share {share}: {force} N");
                assert!(gap <= 0.0, "share {share}: {gap} m off the plates");
            } else {
                let wanted = (share - 1.0) * band * p.piston_area / p.spring_rate;
                assert!(
                    (gap - wanted).abs() < 1e-9,
                    "share {share}: {gap} m, not {wanted}"
                );
                assert_eq!(force, 0.0);
            }
        }
    }

    #[test]
    fn settles_at_the_friction_band_of_the_static_balance() {
        let p = params();
        let mut a = Actuator::steady(&p, 0.0);
        for _ in 0..5000 {
            a.step(&p, 17.5e5, 1e-3);
        }
        // Rising pressure: the seals resist motion, so the piston stops F_f/A short.
        let expected = 17.5e5 - p.seal_friction / p.piston_area;
        let got = p.static_pressure(a.volume);
        assert!(
            (got - expected).abs() < 1e-3 * 17.5e5,
            "static {got} vs {expected}"
        );
        assert!((a.chamber_pressure - 17.5e5).abs() < 1.0);
    }

    #[test]
    fn fills_clearance_before_the_piston_moves() {
        let p = params();
        let mut a = Actuator::steady(&p, 0.0);
        let mut t = 0.0;
        while a.stroke(&p) == 0.0 && t < 1.0 {
            a.step(&p, 5e5, 1e-4);
            t += 1e-4;
        }
        // Clearance filling at up to 5 bar through G: at least Vc/(G·p) seconds.
        assert!(t >= 5e-6 / (2.5e-10 * 5e5) * 0.99, "t = {t}");
        assert!(t < 0.2, "t = {t}");
    }

    #[test]
    fn converges_as_the_step_shrinks() {
        let p = params();
        let run = |h: f64| {
            let mut a = Actuator::steady(&p, 0.0);
            let n = (0.1 / h).round() as usize;
            for _ in 0..n {
                a.step(&p, 10e5, h);
            }
            a.volume
        };
        let e1 = (run(1e-3) - run(1e-5)).abs();
        let e2 = (run(1e-4) - run(1e-5)).abs();
        assert!(e2 < 0.2 * e1 + 1e-12, "{e1} {e2}");
    }

    #[test]
    fn releases_back_to_empty() {
        let p = params();
        let mut a = Actuator::steady(&p, 17.5e5);
        for _ in 0..5000 {
            a.step(&p, 0.0, 1e-3);
        }
        assert!(a.plate_force(&p) == 0.0);
        assert!(a.volume < 1e-3 * p.clearance_volume);
    }
}
