//! The shapes the control moves along (ramps, the smooth step, the eased handover ramp) and its
//! PI speed controller.

use super::ShiftCalibration;

pub(super) fn ramp(from: f64, to: f64, t: f64, duration: f64) -> f64 {
    if duration <= 0.0 || t >= duration {
        to
    } else {
        from + (to - from) * t / duration
    }
}

/// The target trajectory's shape: a smooth step from 0 to 1 over x in [0, 1], with zero slope
/// at both ends so that the speed change starts and ends without a step in acceleration.
pub(super) fn smooth_step(x: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

/// The smooth step's peak slope over its mean (its steepest is 1.5 Δω / T).
pub(super) const SMOOTH_STEP_PEAK_RATIO: f64 = 1.5;

/// The smooth step's slope relative to its steepest (at x = 1/2): 0 at both ends, 1 halfway.
pub(super) fn smooth_step_rate(x: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    4.0 * x * (1.0 - x)
}

/// The handover ramp's share, 0 to 1 over `ramp + ease` seconds at time `t`: it rises at the
/// constant rate 1/`ramp` in the middle and its rate eases in and out along the smooth step over
/// `ease` at both ends (the integral of the smooth step over [0, u] is u³ − u⁴/2, half the rate
/// times `ease` over a whole ease, so the share reaches 1 at `ramp + ease`). An `ease` longer than
/// `ramp` is cut to it.
pub(super) fn eased_ramp(t: f64, ramp: f64, ease: f64) -> f64 {
    let e = ease.min(ramp);
    let total = ramp + e;
    let t = t.clamp(0.0, total);
    let eased = |t: f64| {
        if e <= 0.0 {
            return 0.0;
        }
        let u = t / e;
        e / ramp * (u * u * u - 0.5 * u * u * u * u)
    };
    if t <= e {
        eased(t)
    } else if t >= ramp {
        1.0 - eased(total - t)
    } else {
        (t - 0.5 * e) / ramp
    }
}

/// PI speed controller with a clamped output: `base` (the feedforward) plus the gains on the
/// speed error `e` [rad/s] (positive: the controlling element must transmit more). The integral
/// stops while the output sits at a limit and the error would push it further (anti-windup).
/// Returns the input torque [N·m] the element is to transmit.
pub(super) fn speed_control(
    integral: &mut f64,
    e: f64,
    h: f64,
    base: f64,
    lo: f64,
    hi: f64,
    cal: &ShiftCalibration,
) -> f64 {
    let candidate = *integral + e * h;
    let u = unclamped_demand(*integral, e, h, base, cal);
    if u > hi {
        if e < 0.0 {
            *integral = candidate;
        }
        hi
    } else if u < lo {
        if e > 0.0 {
            *integral = candidate;
        }
        lo
    } else {
        *integral = candidate;
        u
    }
}

/// What [`speed_control`] would ask before its clamp, for the same state: where a limit cuts it
/// off, the difference is the torque the controller wants and the element cannot give.
pub(super) fn unclamped_demand(
    integral: f64,
    e: f64,
    h: f64,
    base: f64,
    cal: &ShiftCalibration,
) -> f64 {
    base + cal.slip_control_gain * e + cal.slip_control_integral_gain * (integral + e * h)
}
