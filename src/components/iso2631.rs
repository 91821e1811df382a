//! Frequency weighting Wd of ISO 2631-1:1997 (whole-body vibration, x and y axes of a seated
//! person) as a discrete filter, for the vibration dose value of the longitudinal acceleration.
//!
//! The standard builds each weighting from analog sections (its Annex A):
//!
//! * band limiting: a 2nd-order Butterworth high-pass at f1 and low-pass at f2 (Q = 1/√2);
//! * a-v transition: H_t(s) = (1 + s/ω3) / (1 + s/(Q4·ω4) + s²/ω4²);
//! * upward step: H_s(s) = (1 + s/(Q5·ω5) + s²/ω5²) / (1 + s/(Q6·ω6) + s²/ω6²) · (ω5/ω6)².
//!
//! For Wd, f1 = 0.4 Hz, f2 = 100 Hz, f3 = f4 = 2 Hz, Q4 = 0.63 and f5 = f6 = ∞: the upward step
//! is unity, so three sections remain. Each becomes a biquad by the bilinear (Tustin) transform
//! s = (2/h)·(1 − z⁻¹)/(1 + z⁻¹), stable for any step. It is not pre-warped: the warping
//! tan(ωh/2)/(ωh/2) − 1 is below 0.1 % up to 16 Hz at the default 1 ms step, and leaving out
//! tan keeps the filter to +, −, ×, ÷, which give the same bits on every platform (the FMU's
//! binaries must agree exactly).

use serde::{Deserialize, Serialize};
use std::f64::consts::{PI, SQRT_2};

/// Band-limiting high-pass corner of Wd [Hz].
pub const WD_F1: f64 = 0.4;
/// Band-limiting low-pass corner of Wd [Hz].
pub const WD_F2: f64 = 100.0;
/// a-v transition of Wd: numerator corner f3 and denominator corner f4 [Hz], quality Q4.
pub const WD_F3: f64 = 2.0;
pub const WD_F4: f64 = 2.0;
pub const WD_Q4: f64 = 0.63;

/// An analog second-order section: numerator and denominator coefficients of 1, s, s².
#[derive(Debug, Clone, Copy)]
struct Analog {
    num: [f64; 3],
    den: [f64; 3],
}

impl Analog {
    fn gain(&self, w: f64) -> f64 {
        let eval = |c: &[f64; 3]| {
            let re = c[0] - c[2] * w * w;
            let im = c[1] * w;
            libm::hypot(re, im)
        };
        eval(&self.num) / eval(&self.den)
    }
}

fn wd_sections() -> [Analog; 3] {
    let (w1, w2, w3, w4) = (
        2.0 * PI * WD_F1,
        2.0 * PI * WD_F2,
        2.0 * PI * WD_F3,
        2.0 * PI * WD_F4,
    );
    let q = 1.0 / SQRT_2;
    [
        Analog {
            num: [0.0, 0.0, 1.0],
            den: [w1 * w1, w1 / q, 1.0],
        },
        Analog {
            num: [w2 * w2, 0.0, 0.0],
            den: [w2 * w2, w2 / q, 1.0],
        },
        Analog {
            num: [1.0, 1.0 / w3, 0.0],
            den: [1.0, 1.0 / (WD_Q4 * w4), 1.0 / (w4 * w4)],
        },
    ]
}

/// A discrete biquad in transposed direct form II.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
struct Biquad {
    b: [f64; 3],
    a: [f64; 2],
    z: [f64; 2],
}

impl Biquad {
    fn design(s: &Analog, h: f64) -> Self {
        let k = 2.0 / h;
        let k2 = k * k;
        let (n, d) = (&s.num, &s.den);
        let a0 = d[0] + d[1] * k + d[2] * k2;
        Biquad {
            b: [
                (n[0] + n[1] * k + n[2] * k2) / a0,
                2.0 * (n[0] - n[2] * k2) / a0,
                (n[0] - n[1] * k + n[2] * k2) / a0,
            ],
            a: [
                2.0 * (d[0] - d[2] * k2) / a0,
                (d[0] - d[1] * k + d[2] * k2) / a0,
            ],
            z: [0.0; 2],
        }
    }

    fn dc_gain(&self) -> f64 {
        (self.b[0] + self.b[1] + self.b[2]) / (1.0 + self.a[0] + self.a[1])
    }

    /// The state of a constant input `x` held for ever; returns the output.
    fn settle(&mut self, x: f64) -> f64 {
        let y = self.dc_gain() * x;
        self.z[1] = self.b[2] * x - self.a[1] * y;
        self.z[0] = self.b[1] * x - self.a[0] * y + self.z[1];
        y
    }

    fn filter(&mut self, x: f64) -> f64 {
        let y = self.b[0] * x + self.z[0];
        self.z[0] = self.b[1] * x - self.a[0] * y + self.z[1];
        self.z[1] = self.b[2] * x - self.a[1] * y;
        y
    }
}

/// The Wd weighting filter running on a sampled acceleration.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct WeightingWd {
    sections: [Biquad; 3],
    /// Step the coefficients were designed for (0 before the first sample).
    h: f64,
}

impl WeightingWd {
    /// |Wd(j·2πf)| of the analog weighting (the standard's definition).
    pub fn analog_gain(f: f64) -> f64 {
        wd_sections().iter().map(|s| s.gain(2.0 * PI * f)).product()
    }

    fn design(&mut self, h: f64) {
        let analog = wd_sections();
        for (d, s) in self.sections.iter_mut().zip(analog.iter()) {
            let z = d.z;
            *d = Biquad::design(s, h);
            d.z = z;
        }
        self.h = h;
    }

    /// Starts the filter as if `x` had been applied for ever (no start transient).
    pub fn settle(&mut self, h: f64, x: f64) -> f64 {
        self.design(h);
        self.sections.iter_mut().fold(x, |x, s| s.settle(x))
    }

    /// One sample `x` after a step `h`; returns the weighted value.
    pub fn filter(&mut self, h: f64, x: f64) -> f64 {
        if h != self.h {
            self.design(h);
        }
        let y = self.sections[0].filter(x);
        let y = self.sections[1].filter(y);
        self.sections[2].filter(y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ISO 2631-1:1997 Table 3, Wd (factors × 1000 in the standard), at the one-third-octave
    /// centre frequencies: the analog formulas must give them to the table's rounding.
    #[test]
    fn analog_gain_matches_the_standards_table() {
        for (f, table) in [
            (0.5, 0.853),
            (1.0, 1.011),
            (1.25, 1.008),
            (2.0, 0.890),
            (4.0, 0.512),
            (8.0, 0.253),
            (16.0, 0.125),
        ] {
            let g = WeightingWd::analog_gain(f);
            assert!(
                (g - table).abs() < 0.0015,
                "Wd({f} Hz) = {g}, table {table}"
            );
        }
    }

    /// Steady amplitude of the discrete filter on a sine of `f` Hz sampled at `h`.
    fn discrete_amplitude(f: f64, h: f64) -> f64 {
        let mut w = WeightingWd::default();
        w.settle(h, 0.0);
        let n_settle = (30.0 / h) as usize;
        let n_measure = (10.0 / f / h).round() as usize;
        let mut peak: f64 = 0.0;
        for k in 0..n_settle + n_measure {
            let y = w.filter(h, (2.0 * PI * f * k as f64 * h).sin());
            if k >= n_settle {
                peak = peak.max(y.abs());
            }
        }
        peak
    }

    #[test]
    fn discrete_gain_follows_the_analog_one() {
        for f in [0.5, 1.0, 2.0, 4.0, 8.0, 16.0] {
            let g = discrete_amplitude(f, 1e-3);
            let a = WeightingWd::analog_gain(f);
            assert!(
                (g / a - 1.0).abs() < 2e-3,
                "{f} Hz: discrete {g}, analog {a}"
            );
        }
    }

    #[test]
    fn stable_and_close_with_a_coarse_step() {
        // 10 ms steps put 100 Hz above the Nyquist frequency.
        let g = discrete_amplitude(2.0, 1e-2);
        let a = WeightingWd::analog_gain(2.0);
        assert!((g / a - 1.0).abs() < 0.02, "discrete {g}, analog {a}");
    }

    #[test]
    fn settled_constant_gives_no_output() {
        let mut w = WeightingWd::default();
        assert_eq!(w.settle(1e-3, 2.5), 0.0);
        for _ in 0..100 {
            assert!(w.filter(1e-3, 2.5).abs() < 1e-12);
        }
    }
}
