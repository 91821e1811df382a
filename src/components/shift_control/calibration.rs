//! The shift control's calibration: every tunable `shift.*` parameter, in SI units, and the
//! checks that relate them.

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShiftCalibration {
    pub hold_current: f64,
    pub fill_pulse_current: f64,
    pub fill_pulse_time: f64,
    pub fill_hold_current: f64,
    /// Longest time the fill-hold current is held when no fill is detected [s].
    pub fill_hold_time: f64,
    /// Oncoming-controlled shifts (upshifts and coast downshifts): the longest torque phase [s]
    /// (see `torque_phase_rate`).
    pub torque_phase_time: f64,
    /// Engagements (a gear from neutral, the transmission lock or reverse, e.g. a launch): time
    /// over which the engaging elements' current ramps from the fill-hold to the holding
    /// current, and the elements the new gear does not use are released [s].
    pub engagement_time: f64,
    pub torque_margin: f64,
    /// Off-going-controlled shifts: the off-going element's capacity at the end of the fill
    /// pulse, as a fraction above its load, from where it falls at `downshift_torque_rate`
    /// until it breaks away.
    pub breakaway_margin: f64,
    /// Power-on downshifts: the largest factor by which the handover's ramp lengthens where
    /// the shift still ends by `shift_time_target` (1: always at `downshift_torque_rate`).
    pub downshift_handover_stretch: f64,
    /// Power-on downshifts: the largest factor by which the handover's rate rises above
    /// `downshift_torque_rate` where the shift would otherwise end after `shift_time_limit`
    /// (1: never above it).
    pub downshift_handover_boost: f64,
    /// Power-on downshifts: torque asked of the torque source in the inertia phase (a negative
    /// `torque_reduction_request`) per N·m of help the oncoming element gives (0: none).
    pub downshift_assist_ratio: f64,
    /// Feedforward of the oncoming element in the inertia phase of oncoming-controlled shifts,
    /// at the steepest point of the trajectory, as a fraction of the reference torque.
    pub inertia_phase_margin: f64,
    pub inertia_phase_timeout: f64,
    pub end_time: f64,
    pub torque_reduction_fraction: f64,
    pub min_reference_torque: f64,
    /// Feedforward of the off-going element in the inertia phase of power-on downshifts, at the
    /// steepest point of the trajectory, as a fraction of its share of the reference torque.
    pub downshift_slip_fraction: f64,
    pub power_on_threshold: f64,
    pub sync_speed_tolerance: f64,
    /// Duration of the target trajectory of the input speed in the inertia phase [s]: the
    /// shortest one in oncoming-controlled shifts (see `inertia_phase_acceleration`).
    pub inertia_phase_time: f64,
    /// Oncoming-controlled shifts: largest input acceleration of the trajectory, at its
    /// steepest point [rad/s²]: a larger speed step takes longer than `inertia_phase_time`,
    /// up to `inertia_phase_time_max`.
    pub inertia_phase_acceleration: f64,
    /// Oncoming-controlled shifts: longest trajectory [s] (below `inertia_phase_time`, every
    /// trajectory lasts `inertia_phase_time`: a search may set the two independently).
    pub inertia_phase_time_max: f64,
    /// Upshifts and coast downshifts: rate of the gearbox output torque in the torque phase
    /// [N·m/s]; the phase lasts the step from the old gear's output torque to the new gear's
    /// over this rate, at least `MIN_TORQUE_PHASE_TIME` and at most `torque_phase_time`.
    pub torque_phase_rate: f64,
    /// Proportional gain of the speed controller [N·m of input torque per rad/s].
    pub slip_control_gain: f64,
    /// Integral gain of the speed controller [N·m of input torque per rad].
    pub slip_control_integral_gain: f64,
    /// How far ahead the speed controller looks [s]: it acts on the measured speed plus this
    /// time the measured acceleration, which makes up for the lag of valve and piston.
    pub slip_control_look_ahead: f64,
    /// Power-on downshifts: how far above the new synchronous speed the off-going element holds
    /// the input while the oncoming element takes over [rad/s].
    pub sync_slip_offset: f64,
    /// Chamber pressure of the oncoming element that marks the end of its fill [Pa].
    pub fill_detection_pressure: f64,
    /// Off-going-controlled shifts: rise of the waiting oncoming element's chamber pressure
    /// above its lowest since the fill pulse that marks the piston's landing [Pa].
    pub fill_landing_rise: f64,
    /// Largest input torque the speed controller lets an oncoming element pull with in the
    /// inertia phase (oncoming-controlled shifts; the help in power-on downshifts) [N·m].
    pub pull_torque: f64,
    /// Power-on downshifts: time over which the oncoming capacity ramps to its share of the
    /// load once the input is synchronous [s].
    pub downshift_torque_phase_time: f64,
    /// Power-on downshifts: largest rate of the gearbox output torque while the oncoming
    /// element takes over [N·m/s] (the handover ramp lasts at least the torque step over this).
    pub downshift_torque_rate: f64,
    /// Power-on downshifts: duration of the smooth step that brings the input from
    /// `sync_slip_offset` above the new synchronous speed down to it after the handover [s].
    pub downshift_sync_time: f64,
    /// Upshifts and coast downshifts: inertia of the inertia phase's feedforward [kg·m²]
    /// (0: none), an effective value that the speed controller completes.
    pub inertia_feedforward: f64,
    /// Power-on downshifts and coast upshifts: the same for the off-going element [kg·m²].
    pub inertia_feedforward_downshift: f64,
    /// Upshifts and coast downshifts: time over which the target trajectory's acceleration
    /// eases in and out [s] (0: the plain trapezoid; see `speed_trajectory::eased`).
    pub inertia_phase_ease_time: f64,
    /// Upshifts and coast downshifts: largest rate of change of the inertia torque the
    /// trajectory passes to the gearbox output, `inertia_feedforward` times the rate of change
    /// of its acceleration times the new gear's ratio [N·m/s] (0: no limit); see
    /// `trajectory_time`.
    pub inertia_torque_rate: f64,
    /// Upshifts and coast downshifts: time from the demand by which a trajectory lengthened
    /// for `inertia_torque_rate` ends, with its ease and the end phase [s].
    pub shift_time_target: f64,
    /// Power-on downshifts: time from the demand by which the shift should be over at the
    /// latest, with its sync and end phase [s]: a handover that would end it later runs faster,
    /// up to `downshift_handover_boost` times `downshift_torque_rate`.
    pub shift_time_limit: f64,
    /// The input-side inertia the control assumes [kg·m²]: with it the off-going element's
    /// speed control foresees the input's run-on while its torque comes back (power-on
    /// downshifts and coast upshifts, see `run_on`; 0: no run-on guard), a coast upshift's
    /// release is sized (`release_time`), and a coast downshift's oncoming element keeps the
    /// share of its inertia feedforward that `inertia_coast_downshift_assist` does not take.
    pub inertia_run_on_downshift: f64,
    /// Coast downshifts: the input-side inertia whose torque along the trajectory the control
    /// asks of the torque source, as a negative `torque_reduction_request` [kg·m²] (0: none);
    /// the oncoming element's inertia feedforward keeps 1 − this / `inertia_run_on_downshift`.
    pub inertia_coast_downshift_assist: f64,
    /// Fill adaptation: change of an element's learned pulse correction per second of error
    /// in its landing delay (0: no adaptation) [s/s].
    pub fill_adaptation_gain: f64,
    /// Fill adaptation: delay from the end of the fill pulse to the piston's landing on the
    /// plates that the learned correction aims at [s].
    pub fill_landing_delay: f64,
    /// Fill adaptation: largest learned pulse correction either way [s].
    pub fill_adaptation_range: f64,
}

impl ShiftCalibration {
    pub fn validate(&self, prefix: &str) -> Result<(), String> {
        if self.fill_hold_current > self.hold_current {
            return Err(format!(
                "{prefix}shift.fillHoldCurrent = {} A must not exceed {prefix}shift.holdCurrent = {} A",
                self.fill_hold_current, self.hold_current
            ));
        }
        if self.inertia_phase_time_max >= self.inertia_phase_timeout {
            return Err(format!(
                "{prefix}shift.inertiaPhaseTimeMax = {} s must be shorter than {prefix}shift.inertiaPhaseTimeout = {} s",
                self.inertia_phase_time_max, self.inertia_phase_timeout
            ));
        }
        if self.inertia_phase_time >= self.inertia_phase_timeout {
            return Err(format!(
                "{prefix}shift.inertiaPhaseTime = {} s must be shorter than {prefix}shift.inertiaPhaseTimeout = {} s",
                self.inertia_phase_time, self.inertia_phase_timeout
            ));
        }
        Ok(())
    }
}
