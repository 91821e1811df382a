//! Drag torque of an open wet clutch: the oil film between the separated plates is sheared.
//!
//! Full film (Newtonian shear, Iqbal, Al-Bender, Pluymers and Desmet, "Mathematical model and
//! experimental evaluation of drag torque in disengaged wet clutches", ISRN Tribology 2013):
//! T = n·π·μ·Δω·(r_o⁴ − r_i⁴)/(2h), linear in the slip speed Δω, proportional to the oil's
//! viscosity μ and inverse to the clearance h per friction surface. Above a critical slip
//! speed the film no longer fills the gap (centrifugal flow outruns the feed, air enters) and
//! the drag falls (Kitabayashi, Li and Hiraki, SAE 2003-01-1973; Iqbal et al. 2013):
//!
//! T(Δω) = c·(ν(T_oil)/ν(T_ref))·(h_ref/h)·Δω            for |Δω| ≤ ω_c,
//! T(Δω) = c·(ν(T_oil)/ν(T_ref))·(h_ref/h)·ω_c·sign(Δω)·(ω_c/|Δω|)^m   above,
//!
//! with c the element's drag coefficient at the reference oil temperature and clearance
//! (`…dragCoefficient`), ν from the Vogel equation of the transmission fluid.

use super::engine_thermal::viscosity_ratio;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DragLaw {
    /// Transmission oil temperature T_oil [K].
    pub oil_temperature: f64,
    /// Oil temperature at which the drag coefficients are given T_ref [K].
    pub reference_temperature: f64,
    /// Vogel constants of the transmission fluid: B [K], C [K].
    pub vogel_b: f64,
    pub vogel_c: f64,
    /// Clearance per friction surface of the open element h [m] and the one at which the
    /// drag coefficients are given h_ref [m].
    pub clearance: f64,
    pub reference_clearance: f64,
    /// Slip speed at which the film starts to break up ω_c [rad/s].
    pub critical_slip_speed: f64,
    /// Exponent m of the fall of the torque above ω_c.
    pub decay_exponent: f64,
}

impl DragLaw {
    pub fn validate(&self) -> Result<(), String> {
        let lowest = self.vogel_c + 20.0;
        if self.oil_temperature < lowest || self.reference_temperature < lowest {
            return Err(format!(
                "drag.oilTemperature = {} K and drag.referenceTemperature = {} K must be above {lowest} K, where the fluid's Vogel equation (drag.oil.vogelC) holds",
                self.oil_temperature, self.reference_temperature
            ));
        }
        Ok(())
    }

    /// Factor on the linear viscous drag for the oil temperature and clearance.
    pub fn film_factor(&self) -> f64 {
        viscosity_ratio(
            self.vogel_b,
            self.vogel_c,
            self.oil_temperature,
            self.reference_temperature,
        ) * self.reference_clearance
            / self.clearance
    }

    /// Drag torque at slip Δω for drag coefficient c, with `film` = [`Self::film_factor`].
    pub fn torque(&self, c: f64, film: f64, slip: f64) -> f64 {
        let w = slip.abs();
        let wc = self.critical_slip_speed;
        if w <= wc {
            c * film * slip
        } else {
            let fall = wc / w;
            let fall = if self.decay_exponent == 1.0 {
                fall
            } else {
                libm::pow(fall, self.decay_exponent)
            };
            c * film * wc * slip.signum() * fall
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The HybridVehicle defaults (modelDescription/HybridVehicle.xml).
    fn law() -> DragLaw {
        DragLaw {
            oil_temperature: 353.15,
            reference_temperature: 353.15,
            vogel_b: 1072.0,
            vogel_c: 140.0,
            clearance: 1e-4,
            reference_clearance: 1e-4,
            critical_slip_speed: 150.0,
            decay_exponent: 1.0,
        }
    }

    #[test]
    fn newtonian_film_against_the_shear_formula() {
        // One surface, r_o = 0.08 m, r_i = 0.06 m, h = 0.1 mm, μ = 0.01 Pa·s (ATF near 80 °C):
        // c = π·μ·(r_o⁴ − r_i⁴)/(2h) = π·0.01·(4.096e-5 − 1.296e-5)/(2e-4) = 4.398e-3 N·m·s/rad.
        let c = std::f64::consts::PI * 0.01 * (0.08f64.powi(4) - 0.06f64.powi(4)) / 2e-4;
        assert!((c - 4.398e-3).abs() < 1e-6, "{c}");
        let l = law();
        assert_eq!(l.film_factor(), 1.0);
        assert!((l.torque(c, 1.0, 100.0) - 0.4398).abs() < 1e-4);
        // Half the clearance doubles the drag.
        let tight = DragLaw {
            clearance: 0.5e-4,
            ..law()
        };
        assert!((tight.film_factor() - 2.0).abs() < 1e-12);
    }

    #[test]
    fn rises_peaks_at_the_critical_slip_and_falls() {
        let l = law();
        let c = 0.01;
        assert!((l.torque(c, 1.0, 150.0) - 1.5).abs() < 1e-12);
        // m = 1: constant drag power above ω_c, T = c ω_c² / Δω.
        assert!((l.torque(c, 1.0, 600.0) - 0.375).abs() < 1e-12);
        assert!((l.torque(c, 1.0, -600.0) + 0.375).abs() < 1e-12);
        assert!(l.torque(c, 1.0, 140.0) < 1.5 && l.torque(c, 1.0, 160.0) < 1.5);
    }

    #[test]
    fn cold_fluid_drags_more() {
        // ATF Vogel B = 1072 K, C = 140 K (29.5 cSt at 40 °C, 6.0 cSt at 100 °C):
        // ν(23 °C)/ν(80 °C) = exp(1072 (1/156.15 − 1/213.15)) = exp(1.8359) = 6.27.
        let cold = DragLaw {
            oil_temperature: 296.15,
            ..law()
        };
        assert!(
            (cold.film_factor() - 6.27).abs() < 0.01,
            "{}",
            cold.film_factor()
        );
        let r = viscosity_ratio(1072.0, 140.0, 313.15, 373.15);
        assert!((r - 29.5 / 6.0).abs() < 0.01, "{r}");
    }
}
