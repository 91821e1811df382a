//! The target trajectory of an oncoming-controlled inertia phase (upshifts and coast
//! downshifts): the input speed moves from the old to the new synchronous speed with a
//! trapezoidal acceleration, averaged over a short ease.
//!
//! Why a trapezoid: while an element slips, the inertia torque J·dω/dt of the input passes
//! through it to the output, so the vehicle's jerk in the inertia phase is proportional to the
//! rate of change of the trajectory's acceleration. For a speed step Δω over a time T, a
//! smooth step (3x² − 2x³) has its acceleration peak at 1.5 Δω/T and its acceleration rise at
//! 6 Δω/T². A trapezoid whose ramps take a share q of T each peaks at Δω/((1 − q) T) and rises
//! at Δω/(q (1 − q) T²): with q = 0.4, 1.67 Δω/T and 4.17 Δω/T², 31 % less jerk for a
//! peak 11 % higher. (The triangle, q = 1/2, has the least jerk, 4 Δω/T², but its peak,
//! 2 Δω/T, deepens the torque hole.) Averaging the acceleration over an ease of about one
//! period of the driveline's first mode (some 25 Hz) rounds the corners, where the jerk changes
//! sign, so that they do not ring it.

/// Share of the trajectory's duration that each of the acceleration's ramps takes (the ramps'
/// jerk against the peak's torque hole). Measured on the default vehicle's shift map, shifts
/// within every target of 480: 0.33 (the smooth step's peak) 404, 0.4 406, 0.45 406, 0.5 (the
/// triangle) 406; 0.4 has the lowest peak of the best.
pub const RAMP_SHARE: f64 = 0.4;

/// The trajectory's peak acceleration over its mean, Δω/T: 1 / (1 − `RAMP_SHARE`).
pub const PEAK_RATIO: f64 = 1.0 / (1.0 - RAMP_SHARE);

/// Position along the plain trapezoid (0 to 1) at the fraction x of its duration.
pub fn position(x: f64) -> f64 {
    let (q, a) = (RAMP_SHARE, PEAK_RATIO);
    let x = x.clamp(0.0, 1.0);
    if x <= q {
        a * x * x / (2.0 * q)
    } else if x <= 1.0 - q {
        a * (x - 0.5 * q)
    } else {
        1.0 - a * (1.0 - x) * (1.0 - x) / (2.0 * q)
    }
}

/// Acceleration of the plain trapezoid relative to its peak (0 at both ends, 1 on the flat).
pub fn rate(x: f64) -> f64 {
    let q = RAMP_SHARE;
    let x = x.clamp(0.0, 1.0);
    (x.min(1.0 - x) / q).min(1.0)
}

/// ∫₀ᵘ position: the position is point-symmetric about (1/2, 1/2), so beyond the middle the
/// integral is u − 1/2 plus that of the first half's mirror, and beyond the end u − 1/2.
fn integral(u: f64) -> f64 {
    let (q, a) = (RAMP_SHARE, PEAK_RATIO);
    let first_half = |u: f64| {
        if u <= q {
            a * u * u * u / (6.0 * q)
        } else {
            a * (q * q / 6.0 + 0.5 * q * (u - q) + 0.5 * (u - q) * (u - q))
        }
    };
    if u <= 0.0 {
        0.0
    } else if u >= 1.0 {
        u - 0.5
    } else if u <= 0.5 {
        first_half(u)
    } else {
        u - 0.5 + first_half(1.0 - u)
    }
}

/// The trapezoid over `duration` with its acceleration averaged over the last `ease` seconds,
/// at time `t`: (position from 0 to 1, acceleration relative to the plain trapezoid's peak,
/// `PEAK_RATIO` / `duration`). The whole lasts `duration + ease`; with ease 0 it is the plain
/// trapezoid.
pub fn eased(t: f64, duration: f64, ease: f64) -> (f64, f64) {
    let now = t / duration;
    if ease <= 0.0 {
        return (position(now), rate(now));
    }
    let before = (t - ease) / duration;
    let pos = (integral(now) - integral(before)) * duration / ease;
    // d pos / dt = (position(now) − position(before)) / ease.
    let r = (position(now) - position(before)) / ease * duration / PEAK_RATIO;
    (pos.clamp(0.0, 1.0), r)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Central difference of f at x.
    fn slope(f: impl Fn(f64) -> f64, x: f64) -> f64 {
        let d = 1e-6;
        (f(x + d) - f(x - d)) / (2.0 * d)
    }

    #[test]
    fn the_plain_trapezoid_goes_from_0_to_1_with_the_acceleration_of_its_rate() {
        assert_eq!(position(0.0), 0.0);
        assert!((position(1.0) - 1.0).abs() < 1e-15);
        assert!((position(0.5) - 0.5).abs() < 1e-15);
        // Its slope is PEAK_RATIO times the rate, everywhere, and continuous at the corners.
        for k in 1..100 {
            let x = k as f64 / 100.0;
            let s = slope(position, x);
            assert!((s - PEAK_RATIO * rate(x)).abs() < 1e-5, "x = {x}: {s}");
        }
        assert_eq!(rate(0.0), 0.0);
        assert_eq!(rate(1.0), 0.0);
        assert_eq!(rate(0.5), 1.0);
        // The ramps: the rate rises by 1 over RAMP_SHARE.
        assert!((rate(0.5 * RAMP_SHARE) - 0.5).abs() < 1e-15);
    }

    #[test]
    fn the_integral_is_the_antiderivative_of_the_position() {
        for k in 0..=120 {
            let u = k as f64 / 100.0;
            let s = slope(integral, u);
            assert!((s - position(u)).abs() < 1e-6, "u = {u}: {s}");
        }
        // The area under the step over [0, 1] is 1/2 (point symmetry).
        assert!((integral(1.0) - 0.5).abs() < 1e-15);
    }

    #[test]
    fn eased_it_averages_the_plain_trapezoid_over_the_ease() {
        let (duration, ease) = (0.3, 0.04);
        // Position: the mean of the plain position over [t − ease, t], by the trapezoidal rule.
        for k in 0..=34 {
            let t = k as f64 * 0.01;
            let n = 4000;
            let mean = (0..=n)
                .map(|i| {
                    let s = t - ease + ease * i as f64 / n as f64;
                    let w = if i == 0 || i == n { 0.5 } else { 1.0 };
                    w * position(s / duration)
                })
                .sum::<f64>()
                / n as f64;
            let (pos, _) = eased(t, duration, ease);
            assert!((pos - mean).abs() < 1e-6, "t = {t}: {pos} vs {mean}");
        }
        // It starts flat, ends at 1 after duration + ease, and its rate is its slope.
        assert_eq!(eased(0.0, duration, ease), (0.0, 0.0));
        let (end, r) = eased(duration + ease, duration, ease);
        assert!((end - 1.0).abs() < 1e-12 && r.abs() < 1e-12, "{end} {r}");
        for k in 1..34 {
            let t = k as f64 * 0.01;
            let s = slope(|t| eased(t, duration, ease).0, t) * duration / PEAK_RATIO;
            assert!((s - eased(t, duration, ease).1).abs() < 1e-6, "t = {t}");
        }
    }

    #[test]
    fn its_ramps_rise_31_percent_slower_than_a_smooth_steps_for_an_11_percent_higher_peak() {
        // Acceleration rise over Δω/T²: 1 / (q (1 − q)) against 6; peak over Δω/T: 1 / (1 − q)
        // against 1.5.
        let rise = PEAK_RATIO / RAMP_SHARE;
        assert!((rise / 6.0 - 0.694).abs() < 1e-3, "{rise}");
        assert!((PEAK_RATIO / 1.5 - 1.111).abs() < 1e-3);
    }
}
