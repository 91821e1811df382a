//! Gear mesh losses as a torque opposing the rolling motion of a mesh.

/// Below about this relative speed [rad/s] the loss torque fades in, so that it never chatters.
const SPEED_SCALE: f64 = 1.0;

/// A smooth sign: x/√(1 + x²), odd, saturating, and cheaper than tanh (this runs for every
/// mesh at every step).
fn smooth_sign(x: f64) -> f64 {
    x / (1.0 + x * x).sqrt()
}

/// Loss torque of a mesh with efficiency `eta` carrying `torque`, opposing the relative speed
/// `relative_speed` of its members: magnitude (1 − η)·|T|, so that the loss power is
/// (1 − η)·|T·ω_rel|.
pub fn mesh_loss_torque(eta: f64, torque: f64, relative_speed: f64) -> f64 {
    -(1.0 - eta) * torque.abs() * smooth_sign(relative_speed / SPEED_SCALE)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn opposes_motion_and_vanishes_when_lossless() {
        assert!(mesh_loss_torque(0.98, 100.0, 50.0) < 0.0);
        assert!(mesh_loss_torque(0.98, -100.0, -50.0) > 0.0);
        assert_eq!(mesh_loss_torque(1.0, 100.0, 50.0), 0.0);
        assert!((mesh_loss_torque(0.98, 100.0, 50.0) + 2.0).abs() < 1e-3);
    }
}
