//! Longitudinal tyre of the driven axle: a brush-type linear range with a friction limit,
//! written so that a rotational network integrates it implicitly.
//!
//! The tread deflection x at the contact follows the slip velocity v_s = ω·r − v with the
//! first-order relaxation of Pacejka ("Tire and Vehicle Dynamics", 3rd ed. 2012, section 7.2):
//! dx/dt = v_s − |v|·x/σ, F = C_κ/σ·x. In steady state x = σ·v_s/|v| and F = C_κ·κ (the
//! linear range of the brush model, slip stiffness C_κ = c_κ·F_z); at standstill the tyre
//! is a spring of stiffness C_κ/σ, so nothing divides by the speed and the 1 ms step stays
//! stable. The force is capped by the road friction: the contact holds up to μ·F_z (peak)
//! and slides at μ_s·F_z (sliding), the peak and the fall beyond it of a magic-formula curve
//! (Pacejka section 4.3) reduced to two levels.
//!
//! In the network: wheel ─(friction element: the grip limit)─ contact patch ─(spring C_κ r²/σ
//! with a small damper)─ vehicle body; the relaxation term is applied to the spring's twist
//! after each step (exactly, as a decay exp(−|v|·h/σ)).
//!
//! Normal load of the driven (rear) axle with the load transfer under acceleration and on a
//! grade: F_z = m·g·(s·cos θ + h·sin θ / L) + m·a·h/L.

use super::grade::Grade;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TyreParams {
    /// Peak friction coefficient μ.
    pub friction: f64,
    /// Sliding over peak friction coefficient.
    pub sliding_ratio: f64,
    /// Slip stiffness per normal load c_κ (at the static axle load).
    pub slip_stiffness: f64,
    /// Relaxation length σ [m].
    pub relaxation_length: f64,
    /// Damping of the deflection at the wheel [N·m·s/rad].
    pub damping: f64,
    /// Static share of the weight on the driven axle s.
    pub load_share: f64,
    /// Centre-of-gravity height h [m].
    pub cg_height: f64,
    /// Wheelbase L [m].
    pub wheelbase: f64,
}

impl TyreParams {
    /// Normal load of the driven axle [N] at acceleration a [m/s²] on grade θ [rad].
    pub fn normal_load(&self, mass: f64, g: f64, grade: f64, acceleration: f64) -> f64 {
        self.normal_load_at(mass, g, &Grade::new(grade), acceleration)
    }

    /// [`Self::normal_load`] with the grade's cosine and sine already computed.
    pub fn normal_load_at(&self, mass: f64, g: f64, grade: &Grade, acceleration: f64) -> f64 {
        let transfer = self.cg_height / self.wheelbase;
        (mass
            * (g * (self.load_share * grade.cos + transfer * grade.sin) + acceleration * transfer))
            .max(0.0)
    }

    /// Torsional stiffness of the deflection at the wheel [N·m/rad], r the wheel radius, for
    /// the static axle load.
    pub fn stiffness(&self, mass: f64, g: f64, radius: f64) -> f64 {
        self.slip_stiffness * self.normal_load(mass, g, 0.0, 0.0) / self.relaxation_length
            * radius
            * radius
    }

    /// Static and kinetic (sliding) torque capacity of the grip at normal load F_z [N·m].
    pub fn capacities(&self, normal_load: f64, radius: f64) -> (f64, f64) {
        let peak = self.friction * normal_load * radius;
        (peak, self.sliding_ratio * peak)
    }

    /// The deflection at the end of a step h at vehicle speed v, from the one at its start
    /// `before` and the one the network integrated without relaxation `integrated` (before +
    /// v_s·h): the exact solution of dx/dt = v_s − |v|·x/σ for v_s and v held over the step,
    /// x = d·x0 + v_s·h·(1 − d)/λ with λ = |v|·h/σ, d = exp(−λ).
    pub fn relax(&self, before: f64, integrated: f64, speed: f64, h: f64) -> f64 {
        let lambda = speed.abs() * h / self.relaxation_length;
        if lambda < 1e-9 {
            return integrated;
        }
        let d = libm::exp(-lambda);
        d * before + (integrated - before) * (1.0 - d) / lambda
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> TyreParams {
        TyreParams {
            friction: 0.9,
            sliding_ratio: 0.83,
            slip_stiffness: 16.0,
            relaxation_length: 0.2,
            damping: 20.0,
            load_share: 0.48,
            cg_height: 0.68,
            wheelbase: 2.9,
        }
    }

    #[test]
    fn rear_axle_load_with_load_transfer_by_hand() {
        // 2150 kg, level: static 0.48·2150·9.80665 = 10 120.5 N; at 3 m/s² the transfer
        // 2150·3·0.68/2.9 = 1512.4 N: 11 632.9 N.
        let p = params();
        let g = 9.80665;
        assert!((p.normal_load(2150.0, g, 0.0, 0.0) - 10_120.46).abs() < 0.01);
        assert!((p.normal_load(2150.0, g, 0.0, 3.0) - 11_632.9).abs() < 0.1);
        // Uphill the rear axle carries more: + m g sin θ h / L.
        let up = p.normal_load(2150.0, g, 0.1, 0.0);
        let by_hand = 2150.0 * g * (0.48 * 0.1f64.cos() + 0.68 / 2.9 * 0.1f64.sin());
        assert!((up - by_hand).abs() < 1e-9);
    }

    #[test]
    fn traction_limited_acceleration_closed_form() {
        // Sliding: m_v a = μ_s m (g s + a h/L) → a = μ_s g s / (m_v/m − μ_s h/L).
        // μ_s = 0.9·0.83 = 0.747; m_v = m: a = 0.747·9.80665·0.48 / (1 − 0.747·0.68/2.9)
        // = 3.51628 / 0.82484 = 4.2630 m/s² (0.43 g), the fixed point of the load transfer.
        let p = params();
        let g = 9.80665;
        let mut a = 0.0;
        for _ in 0..100 {
            let (_, kinetic) = p.capacities(p.normal_load(2150.0, g, 0.0, a), 0.36);
            a = kinetic / 0.36 / 2150.0;
        }
        let mu_s = 0.9 * 0.83;
        let closed = mu_s * g * 0.48 / (1.0 - mu_s * 0.68 / 2.9);
        assert!((closed - 4.2630).abs() < 1e-3, "{closed}");
        assert!((a - closed).abs() < 1e-9, "{a}");
    }

    #[test]
    fn steady_deflection_gives_the_slip_stiffness() {
        // dx/dt = v_s − |v| x/σ with v_s held: x → σ v_s/|v|, F = C_κ/σ·x = C_κ·κ.
        let p = params();
        let (v, vs, h) = (10.0, 0.5, 1e-3);
        let mut x = 0.0;
        for _ in 0..10_000 {
            x = p.relax(x, x + vs * h, v, h);
        }
        let f_per_load = p.slip_stiffness / p.relaxation_length * x;
        // κ = 0.05 → F/F_z = 16·0.05 = 0.8.
        assert!((f_per_load - 0.8).abs() < 1e-9, "{f_per_load}");
        // At standstill the deflection is the integrated slip (a spring).
        assert_eq!(p.relax(0.01, 0.02, 0.0, h), 0.02);
    }
}
