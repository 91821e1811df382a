//! Engine warm-up: one lumped thermal mass (coolant, oil and the metal around them) heated by a
//! share of the fuel power and by the motoring friction, cooled to ambient through the engine
//! bay and, once the thermostat opens, through the radiator:
//!
//! C·dT/dt = Q_in − (k_a + s(T)·k_r)·(T − T_amb),  s(T) = clamp((T − T_th)/ΔT_th, 0, 1).
//!
//! The friction it sets: friction scales with the oil viscosity, f = (ν(T)/ν(T_ref))^n, with
//! the Vogel equation ν ∝ exp(B/(T − C_v)) for the oil (Vogel 1921). The hydrodynamic
//! friction terms of the Patton–Nitschke–Heywood model scale with √μ (Sandoval and Heywood,
//! SAE 2003-01-0725); Shayler, Leong and Murphy (SAE 2005-01-1654) show a cold engine's
//! friction following the oil viscosity through the warm-up; boundary and mixed friction do
//! not, so the exponent for the whole engine lies below 0.5.

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ThermalParams {
    /// Lumped heat capacity C [J/K].
    pub capacity: f64,
    /// Share of the fuel power that heats the lumped mass [1].
    pub heat_fraction: f64,
    /// Conductance to ambient with the thermostat closed k_a [W/K].
    pub ambient_conductance: f64,
    /// Radiator conductance with the thermostat fully open k_r [W/K].
    pub radiator_conductance: f64,
    /// Thermostat opening temperature T_th [K].
    pub thermostat_temperature: f64,
    /// Temperature rise over which the thermostat opens fully ΔT_th [K].
    pub thermostat_band: f64,
    /// Ambient temperature T_amb [K].
    pub ambient_temperature: f64,
    /// Temperature at which the friction is the warm friction of the fuel map T_ref [K].
    pub reference_temperature: f64,
    /// Exponent n of the viscosity ratio in the friction factor (0: friction independent of
    /// temperature).
    pub friction_exponent: f64,
    /// Vogel constants of the oil, ln ν = ln A + B/(T − C_v): B [K] and C_v [K].
    pub vogel_b: f64,
    pub vogel_c: f64,
}

/// Vogel viscosity ratio ν(T)/ν(T_ref) = exp(B·(1/(T − C) − 1/(T_ref − C))).
pub fn viscosity_ratio(b: f64, c: f64, temperature: f64, reference: f64) -> f64 {
    // Kept a little above the Vogel pole, where the equation stops meaning anything.
    let t = temperature.max(c + 20.0);
    libm::exp(b * (1.0 / (t - c) - 1.0 / (reference - c)))
}

impl ThermalParams {
    pub fn validate(&self, prefix: &str) -> Result<(), String> {
        let lowest = self.vogel_c + 20.0;
        for (name, t) in [
            ("ambient.temperature", self.ambient_temperature),
            ("engine.thermostatTemperature", self.thermostat_temperature),
            (
                "engine.frictionReferenceTemperature",
                self.reference_temperature,
            ),
        ] {
            if t < lowest {
                return Err(format!(
                    "{prefix}{name} = {t} K is below {lowest} K, where the oil's Vogel equation (engine.oil.vogelC = {} K) does not hold",
                    self.vogel_c
                ));
            }
        }
        Ok(())
    }

    /// Friction factor at temperature T: (ν(T)/ν(T_ref))^n.
    pub fn friction_factor(&self, temperature: f64) -> f64 {
        if self.friction_exponent == 0.0 {
            return 1.0;
        }
        // (ν/ν_ref)^n = exp(n·B·(1/(T − C) − 1/(T_ref − C))): one exp, no powf.
        let t = temperature.max(self.vogel_c + 20.0);
        libm::exp(
            self.friction_exponent
                * self.vogel_b
                * (1.0 / (t - self.vogel_c) - 1.0 / (self.reference_temperature - self.vogel_c)),
        )
    }

    /// Total conductance to ambient at T [W/K].
    pub fn conductance(&self, temperature: f64) -> f64 {
        let open = if self.thermostat_band > 0.0 {
            ((temperature - self.thermostat_temperature) / self.thermostat_band).clamp(0.0, 1.0)
        } else if temperature >= self.thermostat_temperature {
            1.0
        } else {
            0.0
        };
        self.ambient_conductance + open * self.radiator_conductance
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EngineThermal {
    /// Lumped coolant and oil temperature [K].
    pub temperature: f64,
}

impl EngineThermal {
    /// Advances by h with the heat flow `heat` [W] into the mass: the exact solution for the
    /// conductance held at its value at the start of the step (exact while the thermostat does
    /// not change its opening).
    pub fn step(&mut self, p: &ThermalParams, heat: f64, h: f64) {
        let k = p.conductance(self.temperature);
        if k <= 0.0 {
            self.temperature += heat * h / p.capacity;
            return;
        }
        let equilibrium = p.ambient_temperature + heat / k;
        let decay = libm::exp(-k * h / p.capacity);
        self.temperature = equilibrium + (self.temperature - equilibrium) * decay;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The HybridVehicle defaults (modelDescription/HybridVehicle.xml).
    fn params() -> ThermalParams {
        ThermalParams {
            capacity: 40e3,
            heat_fraction: 0.3,
            ambient_conductance: 15.0,
            radiator_conductance: 800.0,
            thermostat_temperature: 361.15,
            thermostat_band: 12.0,
            ambient_temperature: 296.15,
            reference_temperature: 363.15,
            friction_exponent: 0.3,
            vogel_b: 1195.0,
            vogel_c: 140.0,
        }
    }

    #[test]
    fn warm_up_follows_the_closed_form_below_the_thermostat() {
        // Thermostat closed: T(t) = T_amb + Q/k_a + (T0 − T_amb − Q/k_a)·exp(−t k_a/C).
        // Q = 3 kW, k_a = 15 W/K: T_eq = 296.15 + 200 = 496.15 K (never reached: the
        // thermostat opens at 361.15 K); τ = C/k_a = 2666.7 s. After 600 s:
        // T = 496.15 − 200·exp(−0.225) = 496.15 − 159.70 = 336.45 K.
        let p = params();
        let mut th = EngineThermal {
            temperature: 296.15,
        };
        for _ in 0..600_000 {
            th.step(&p, 3000.0, 1e-3);
        }
        let expected = 496.15 - 200.0 * (-600.0 * 15.0 / 40e3f64).exp();
        assert!((expected - 336.45).abs() < 0.01, "{expected}");
        assert!(
            (th.temperature - expected).abs() < 1e-6,
            "{}",
            th.temperature
        );
    }

    #[test]
    fn thermostat_holds_the_steady_state_of_the_closed_form() {
        // Steady state above the opening: Q = (k_a + s·k_r)(T − T_amb), s = (T − T_th)/ΔT.
        // Q = 10 kW: 10 000 = (15 + 66.667 (T − 361.15))(T − 296.15); with x = T − 361.15:
        // 66.667 x² + (15 + 66.667·65) x + 975 − 10 000 = 0 → x = 2.0134 K, T = 363.163 K.
        let p = params();
        let mut th = EngineThermal { temperature: 300.0 };
        for _ in 0..3_000_000 {
            th.step(&p, 10_000.0, 1e-3);
        }
        let a: f64 = 800.0 / 12.0;
        let b = 15.0 + a * 65.0;
        let c = 15.0 * 65.0 - 10_000.0;
        let x = (-b + (b * b - 4.0 * a * c).sqrt()) / (2.0 * a);
        assert!((x - 2.0134).abs() < 1e-3, "{x}");
        assert!(
            (th.temperature - (361.15 + x)).abs() < 1e-3,
            "{}",
            th.temperature
        );
    }

    #[test]
    fn cold_friction_factor_from_the_oil_viscosity() {
        // 5W-30 Vogel constants B = 1195 K, C = 140 K (from 62 cSt at 40 °C, 10.5 cSt at
        // 100 °C). ν(23 °C)/ν(90 °C) = exp(1195 (1/156.15 − 1/223.15)) = exp(2.2977) = 9.952;
        // f = 9.952^0.3 = 1.992.
        let p = params();
        assert_eq!(p.friction_factor(363.15), 1.0);
        let f = p.friction_factor(296.15);
        assert!((f - 1.992).abs() < 1e-3, "{f}");
        let ratio_40_100 = viscosity_ratio(1195.0, 140.0, 313.15, 373.15);
        assert!((ratio_40_100 - 62.0 / 10.5).abs() < 0.01, "{ratio_40_100}");
        let off = ThermalParams {
            friction_exponent: 0.0,
            ..params()
        };
        assert_eq!(off.friction_factor(250.0), 1.0);
    }
}
