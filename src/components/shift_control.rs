//! Built-in pressure control of the shift elements (the report's figure 2.2), closed-loop in
//! the inertia phase as production transmission controllers do it.
//!
//! On a new demanded gear the control runs one transition at a time:
//!
//! * **Oncoming-controlled shifts** — power-on upshifts, coast downshifts, and power-off
//!   upshifts whose input torque is within `power_on_threshold` of zero:
//!   *fill* — a current pulse fills the oncoming element, then a lower current holds it until
//!   the fill is detected (the chamber pressure reaches `fill_detection_pressure`: once the
//!   piston rests on the plates the flow stops and the chamber pressure rises to the valve
//!   pressure; `fill_hold_time` bounds the wait), while the off-going pressure drops to just
//!   above what it must hold; *torque phase* — the oncoming capacity rises to the torque it must
//!   carry in the new gear (plus a margin) while the off-going capacity falls by the same share
//!   of the load, the output torque moving at `torque_phase_rate`; *inertia phase* — the
//!   oncoming capacity is set by a PI controller so that the measured input speed tracks a
//!   target trajectory (`speed_trajectory`: a trapezoidal acceleration, eased at its corners,
//!   starting from where the input is) from the old to the new synchronous speed over
//!   `inertia_phase_time`, longer for a large step (up to
//!   `inertia_phase_time_max`, within `inertia_phase_acceleration`); in power-on upshifts a
//!   torque reduction is asked of the engine; it ends when the oncoming element locks; *end* —
//!   the oncoming pressure ramps to the hold level.
//! * **Off-going-controlled shifts** — power-on downshifts (kickdown) and coast upshifts
//!   (input torque below −`power_on_threshold`), where the load itself drives the input towards
//!   the new synchronous speed (up in a kickdown, down in a coast upshift), so that only the
//!   off-going element can hold it back; a coast upshift runs as the mirror image of the
//!   kickdown below. (Run oncoming-first, a coast upshift at high coast torque let the input
//!   fall to synchronous during the torque phase, before the oncoming element could carry the
//!   load: it locked, slipped and locked again, 19 shifts of the map.)
//!   Kickdown: fill while the off-going element is brought to just
//!   above its share of the load; *breakaway* (once) — its capacity falls until it slips, the
//!   oncoming element waiting at its kiss point once its piston has landed (`landed`);
//!   *inertia phase* — the off-going capacity is set by the PI
//!   controller so that the engine speed rises along the target trajectory to the new
//!   synchronous speed plus `sync_slip_offset`; *torque phase* — the oncoming capacity ramps
//!   up at `downshift_torque_rate` of output torque (the rate eased in and out at the ramp's
//!   ends, `HANDOVER_EASE_TIME`) while the off-going element, still
//!   speed-controlled, lets go of exactly what the oncoming one takes over (no tie-up; the
//!   engine held above the new synchronous speed cannot flare); the oncoming element then
//!   brings the engine down to synchronous along a smooth step over `downshift_sync_time` and
//!   locks, once, without a step in output torque; *end*.
//! * **Engagement** (from or to neutral, the transmission lock, reverse): elements not wanted
//!   are released and the wanted ones are filled and ramped up.
//!
//! A shift that differs by more than one element goes through the intermediate gears; the
//! skip shifts 6↔4, 5↔3 and 4↔2 swap one element and run directly. Capacity targets are
//! computed from the gear train's statics and the input torque at the start of the shift,
//! turned into currents through each element's steady characteristic. The controller works on
//! the input shaft torque [N·m] an element transmits: its gains do not depend on the load.
//! In both inertia phases its feedforward includes the trajectory's inertia torque,
//! `inertia_feedforward` (oncoming-controlled) or `inertia_feedforward_downshift`
//! (off-going-controlled) × the trajectory's acceleration (`inertia_torque`), so that the
//! controlling element carries it from the phase's start rather than the PI building it up.

use super::lepelletier::{Element, Gear};
use super::speed_trajectory;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShiftCalibration {
    pub hold_current: f64,
    pub fill_pulse_current: f64,
    pub fill_pulse_time: f64,
    pub fill_hold_current: f64,
    /// Longest time the fill-hold current is held when no fill is detected [s].
    pub fill_hold_time: f64,
    pub torque_phase_time: f64,
    pub torque_margin: f64,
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
    /// Power-on downshifts: the input-side inertia with which the off-going element's speed
    /// control foresees the input's run-on while its torque comes back (see `run_on`)
    /// [kg·m²] (0: no run-on guard).
    pub inertia_run_on_downshift: f64,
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

/// Phase numbers of the interface.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    None = 0,
    Fill = 1,
    Torque = 2,
    Inertia = 3,
    End = 4,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
enum Kind {
    /// The oncoming element controls the speed change: power-on (and light coast) upshifts and
    /// coast downshifts.
    Upshift,
    /// The off-going element controls it: power-on downshifts and coast upshifts.
    OffgoingControlled,
    Engagement,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CapacityMap {
    current: Vec<f64>,
    capacity: Vec<f64>,
    /// The action point: the largest current without capacity, to `CURRENT_RESOLUTION`.
    action: f64,
    /// The kiss point (see `kiss_current`).
    kiss: f64,
}

/// Resolution of the action point's and the kiss point's currents [A]. The map's samples are
/// 1/200 of the largest current apart, which on the default valves is 0.1 bar, as wide as the
/// seal friction's band.
const CURRENT_RESOLUTION: f64 = 1e-10;

/// The last x in [lo, hi] (to `CURRENT_RESOLUTION`) where the non-decreasing `reached(x)` does
/// not hold yet (`hi` if it never does), with `reached(lo)` false.
pub fn last_before(mut lo: f64, mut hi: f64, reached: impl Fn(f64) -> bool) -> f64 {
    if !reached(hi) {
        return hi;
    }
    while hi - lo > CURRENT_RESOLUTION {
        let mid = 0.5 * (lo + hi);
        if reached(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    lo
}

impl CapacityMap {
    /// `capacity_at(current)` must be non-decreasing on [0, max_current]. `kiss` is the
    /// current the element waits at, ready to carry torque (at most the action point's).
    pub fn new(max_current: f64, capacity_at: impl Fn(f64) -> f64, kiss: f64) -> Self {
        let n = 200;
        let current: Vec<f64> = (0..=n).map(|k| max_current * k as f64 / n as f64).collect();
        let capacity: Vec<f64> = current.iter().map(|&i| capacity_at(i)).collect();
        let k = capacity.partition_point(|&c| c <= 0.0);
        let lo = current[k.saturating_sub(1)];
        let hi = current.get(k).copied().unwrap_or(lo);
        let action = last_before(lo, hi, |i| capacity_at(i) > 0.0);
        CapacityMap {
            current,
            capacity,
            action,
            kiss: kiss.clamp(0.0, action),
        }
    }

    /// Smallest current giving at least `capacity` (the largest current if none does).
    pub fn current_for(&self, capacity: f64) -> f64 {
        let k = self.capacity.partition_point(|&c| c < capacity);
        if k == 0 {
            return self.current[0];
        }
        if k >= self.capacity.len() {
            return *self.current.last().unwrap();
        }
        let (c0, c1) = (self.capacity[k - 1], self.capacity[k]);
        // The capacity rises from the action point, not from the sample below it.
        let i0 = if c0 <= 0.0 {
            self.action
        } else {
            self.current[k - 1]
        };
        let i1 = self.current[k];
        if c1 > c0 {
            i0 + (i1 - i0) * (capacity - c0) / (c1 - c0)
        } else {
            i1
        }
    }

    /// The current an element waits at, ready to carry torque: its piston rests on the plates
    /// without force, so the capacity follows the current within a valve time constant.
    pub fn kiss_current(&self) -> f64 {
        self.kiss
    }

    /// The largest current without capacity.
    pub fn action_current(&self) -> f64 {
        self.action
    }

    pub fn full_capacity(&self) -> f64 {
        *self.capacity.last().unwrap()
    }
}

#[derive(Debug, Clone, Serialize, Deserialize)]
struct Transition {
    kind: Kind,
    from: Gear,
    to: Gear,
    offgoing: Option<Element>,
    oncoming: Option<Element>,
    phase: Phase,
    /// Time since the phase began.
    phase_time: f64,
    /// Time since the transition began.
    time: f64,
    reference_torque: f64,
    /// |Input torque| when the shift began [N·m]: the reference torque without its floor
    /// (`min_reference_torque`). What a coast downshift's oncoming element takes over.
    measured_torque: f64,
    /// Oncoming-controlled inertia phases: the input's (predicted) speed less the old
    /// synchronous speed at the start of the phase [rad/s], from which the target starts.
    trajectory_offset: Option<f64>,
    /// The engine drove the gearbox when the shift began.
    power_on: bool,
    /// The oncoming element's fill has been detected (power-on downshifts, whose fill may
    /// complete during the inertia phase).
    filled: bool,
    /// Off-going-controlled shifts: the off-going element has broken away (slipped) once.
    /// The breakaway ramp runs only before that: run again on a re-lock, it restarted the
    /// trajectory at its flat start, whose feedforward (the whole load) locked the element
    /// again, a limit cycle of 2 ms slipping and 23 ms locked that held a kickdown in the old
    /// gear indefinitely (HybridVehicle, power-on 2 -> 1 at full load from 1340 rpm with
    /// `shift.fillPulseTime` 0.0355 s or `shift.slipControlLookAhead` 0.046 s).
    broke_away: bool,
    /// Off-going-controlled shifts: the oncoming element's lowest chamber pressure since its
    /// fill pulse ended [Pa] (the piston strokes at a flow-limited pressure; its landing on the
    /// plates shows as a rise from there).
    min_pressure: f64,
    /// Integral of the speed error of the speed controller [rad].
    integral: f64,
    /// Input speed at the last step [rad/s] and its rate, filtered [rad/s²]: the controller
    /// acts on the speed expected `slip_control_look_ahead` ahead.
    last_input_speed: f64,
    input_acceleration: f64,
    /// Power-on downshifts: input torque the speed controller asked of the elements at the last
    /// step [N·m] (positive: the off-going element transmits it; negative: the oncoming helps),
    /// from which its rate limit starts.
    last_demand: f64,
    /// Length of this shift's fill pulse [s]: `fill_pulse_time` plus the oncoming element's
    /// learned correction, less what the oil still in it makes unnecessary (`residual_time`).
    pulse_time: f64,
    /// Fill adaptation: whether this shift measures the oncoming element's fill (it started
    /// drained, and the shift is a one-element swap), and the landing delay measured [s]
    /// (after the pulse's end; `fill_hold_time` when the piston had not landed by then).
    learns: bool,
    landing_delay: Option<f64>,
    /// Whether this shift records its oncoming element's fill curve (it started drained), and
    /// the curve so far: (time since the start of the pulse [s], chamber pressure [Pa]).
    recording: bool,
    curve: Vec<[f64; 2]>,
    /// Currents at the start of the current phase (ramps start from there).
    start_current: [f64; 5],
    /// Currents when the transition began (releases ramp down from there).
    initial_current: [f64; 5],
}

/// What the control needs to know about the gear train each step.
pub struct Feedback<'a> {
    pub locked: [bool; 5],
    pub slip: [f64; 5],
    /// Torque flowing into the gearbox at its input (positive when the engine drives).
    pub drive_torque: f64,
    /// Measured input and output shaft speeds [rad/s].
    pub input_speed: f64,
    pub output_speed: f64,
    /// Chamber pressure of each element's actuator over the last step [Pa] (a pressure
    /// sensor's reading).
    pub chamber_pressure: [f64; 5],
    /// Input over output speed of each driving gear, ordered as [`Gear::DRIVING`].
    pub ratios: &'a [f64; 7],
    /// Element torques per unit input torque in each driving gear.
    pub torque_factors: &'a [[f64; 5]; 7],
    pub maps: &'a [CapacityMap; 5],
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ShiftControl {
    pub engaged: Gear,
    transition: Option<Transition>,
    pub currents: [f64; 5],
    pub torque_reduction_request: f64,
    /// Set for one step when a transition has ended: (from, to, duration).
    pub finished: Option<(Gear, Gear, f64)>,
    /// Set for one step when a transition has started.
    pub started: Option<(Gear, Gear)>,
    /// The phase whose rules set the currents of the last step (`None` outside shifts): the
    /// phase a step belongs to, even when the phase changes at its end.
    pub step_phase: Phase,
    /// Fill adaptation: the learned correction of each element's fill pulse [s], in the
    /// order of `Element::ALL`. Kept with the state, like a controller's adaptation memory.
    pub fill_adaptation: [f64; 5],
    /// Set for one step when a shift has updated an element's fill adaptation.
    pub adapted: Option<FillAdaptation>,
    /// Each element's chamber pressure along its last fill pulse from drained, (time since the
    /// pulse began [s], pressure [Pa]): how long the pulse takes to put in the oil that a given
    /// pressure shows (see `residual_time`).
    fill_curves: [Vec<[f64; 2]>; 5],
}

/// Most points a recorded fill curve keeps (1 ms steps: a pulse of up to 0.5 s).
const FILL_CURVE_POINTS: usize = 500;

/// One update of the fill adaptation, for the log.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FillAdaptation {
    pub element: Element,
    /// Measured delay from the end of the pulse to the landing [s].
    pub landing_delay: f64,
    /// The new learned correction [s].
    pub correction: f64,
    /// The correction is at `fill_adaptation_range`: the error may be larger than it corrects.
    pub at_limit: bool,
}

/// Chamber pressure below which an element counts as drained [Pa]: its lines hold less oil
/// than the clearance volume, so a fill from there measures the whole fill volume.
const DRAINED_PRESSURE: f64 = 1.0e4;

/// Time constant of the filter on the measured input acceleration [s].
const ACCELERATION_FILTER: f64 = 0.01;

/// Growth of the power-on downshift's torque caps with the flare beyond twice the sync offset
/// [N·m per rad/s]: 10 rad/s (95 rpm) of flare adds 200 N·m, more than an engine's full-load
/// torque arriving in the middle of the shift, so the flare stays within about that.
const FLARE_GUARD_GAIN: f64 = 20.0;

/// Power-on downshifts (not their mirror image, the coast upshift: see `downshift`): the
/// handover ramp's rate eases in and out over this time [s], a smooth step of the rate from
/// zero to its constant value and back, instead of stepping at the ramp's start and end. The
/// steps rang the tyre tread: on the default vehicle the 3 → 2 kickdown at part load (MG
/// 120 N·m from 10 m/s) peaked at 11.95 m/s³ at the ramp's ends; eased over 20 ms, 9.83 m/s³
/// (over 30 ms, 9.50 m/s³, but the Gearbox rig's power-on 2 → 1 at 100 N·m from 2000 rpm then
/// takes 1.007 s, over the 1.0 s target). The peak rate stays the same, so the handover lasts
/// this much longer; the default `shift.downshiftSyncTime`, 0.07 s (was 0.1 s), takes some of
/// it back (3 ms on that 2 → 1).
const HANDOVER_EASE_TIME: f64 = 0.02;

/// Upshifts and coast downshifts: time in which the target moves on `sync_speed_tolerance` past
/// synchronous once the trajectory is over and the element has not locked [s]. Moved within
/// another trajectory time (0.45 s for a large step), it was too slow for a synchronous speed
/// that moves itself: WLTC, power-on 2 -> 3 at 1389 s with the engine torque rising from 45 to
/// 80 N·m while the vehicle accelerated, the input hovered 0.1–1.5 rad/s above synchronous and
/// locked only after 1.003 s (with `shift.inertiaPhaseEaseTime` 0.04 s; 0.67 s without). Over
/// 0.15 s: 0.69 s; the shift map 386 -> 383 of 480 (0.1 s: 383, 0.2 s: 385), the WLTC's longest
/// transition 0.85 s and every one locking once.
const PAST_END_TIME: f64 = 0.15;

/// Shortest torque phase of an upshift [s]: the valve and piston lag the command by some
/// 20–30 ms, and a handover quicker than about twice that no longer follows its ramp.
const MIN_TORQUE_PHASE_TIME: f64 = 0.05;

fn ramp(from: f64, to: f64, t: f64, duration: f64) -> f64 {
    if duration <= 0.0 || t >= duration {
        to
    } else {
        from + (to - from) * t / duration
    }
}

/// Time [s] a fill pulse from drained took to bring the chamber to `pressure`, along its
/// recorded `curve` (0 without one; the whole curve if it never got there: the piston is then
/// stroked already). Below the pressure that moves the piston, the chamber pressure stands for
/// the oil in the lines whether they fill or drain, so this is the part of the pulse the oil
/// already there has made unnecessary.
fn residual_time(curve: &[[f64; 2]], pressure: f64) -> f64 {
    let reached = match curve.iter().position(|&[_, p]| p >= pressure) {
        None => return curve.last().map_or(0.0, |&[t, _]| t),
        Some(0) => return 0.0,
        Some(k) => {
            let ([t0, p0], [t1, p1]) = (curve[k - 1], curve[k]);
            t0 + (t1 - t0) * (pressure - p0) / (p1 - p0)
        }
    };
    // The pulse's flow builds up over the valve's lag at the start of every pulse, the drained
    // one and the next: the oil the pulse put in by `reached` took that long less at full flow.
    // The lag is where the steepest part of the curve below `pressure` extrapolates to zero.
    let lag = curve
        .windows(2)
        .filter(|w| w[1][1] <= pressure && w[1][0] > w[0][0])
        .map(|w| {
            let slope = (w[1][1] - w[0][1]) / (w[1][0] - w[0][0]);
            (slope, w[1][0] - w[1][1] / slope)
        })
        .filter(|&(slope, _)| slope > 0.0)
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .map_or(0.0, |(_, lag)| lag.max(0.0));
    (reached - lag).max(0.0)
}

/// The target trajectory's shape: a smooth step from 0 to 1 over x in [0, 1], with zero slope
/// at both ends so that the speed change starts and ends without a step in acceleration.
fn smooth_step(x: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

/// The smooth step's peak slope over its mean (its steepest is 1.5 Δω / T).
const SMOOTH_STEP_PEAK_RATIO: f64 = 1.5;

/// The smooth step's slope relative to its steepest (at x = 1/2): 0 at both ends, 1 halfway.
fn smooth_step_rate(x: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    4.0 * x * (1.0 - x)
}

/// The handover ramp's share, 0 to 1 over `ramp + ease` seconds at time `t`: it rises at the
/// constant rate 1/`ramp` in the middle and its rate eases in and out along the smooth step over
/// `ease` at both ends (the integral of the smooth step over [0, u] is u³ − u⁴/2, half the rate
/// times `ease` over a whole ease, so the share reaches 1 at `ramp + ease`). An `ease` longer than
/// `ramp` is cut to it.
fn eased_ramp(t: f64, ramp: f64, ease: f64) -> f64 {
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
fn speed_control(
    integral: &mut f64,
    e: f64,
    h: f64,
    base: f64,
    lo: f64,
    hi: f64,
    cal: &ShiftCalibration,
) -> f64 {
    let candidate = *integral + e * h;
    let u = base + cal.slip_control_gain * e + cal.slip_control_integral_gain * candidate;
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

impl ShiftControl {
    /// Checks a state restored from serialized bytes: every gear it names exists.
    pub fn check_restored(&self) -> Result<(), String> {
        let mut gears = vec![self.engaged];
        if let Some(t) = &self.transition {
            gears.extend([t.from, t.to]);
            let numbers = [
                t.integral,
                t.phase_time,
                t.time,
                t.last_input_speed,
                t.input_acceleration,
                t.last_demand,
                t.measured_torque,
                t.trajectory_offset.unwrap_or(0.0),
            ];
            if !numbers.iter().all(|x| x.is_finite()) {
                return Err(
                    "shift control: a timer or the controller integral in the state is not finite"
                        .into(),
                );
            }
        }
        if !self.fill_adaptation.iter().all(|x| x.is_finite()) {
            return Err("shift control: a fill adaptation in the state is not finite".into());
        }
        for curve in &self.fill_curves {
            if curve.len() > FILL_CURVE_POINTS || !curve.iter().flatten().all(|x| x.is_finite()) {
                return Err(format!(
                    "shift control: a fill curve in the state has more than {FILL_CURVE_POINTS} points or a value that is not finite"
                ));
            }
        }
        if let Some((a, b, _)) = self.finished {
            gears.extend([a, b]);
        }
        if let Some((a, b)) = self.started {
            gears.extend([a, b]);
        }
        match gears.iter().find(|g| !g.is_valid()) {
            Some(g) => Err(format!(
                "shift control: gear {g:?} in the state does not exist"
            )),
            None => Ok(()),
        }
    }

    /// Steady in `gear` (its elements at the hold current).
    pub fn new(gear: Gear, cal: &ShiftCalibration) -> Self {
        let mut s = ShiftControl {
            engaged: gear,
            transition: None,
            currents: [0.0; 5],
            torque_reduction_request: 0.0,
            finished: None,
            started: None,
            step_phase: Phase::None,
            fill_adaptation: [0.0; 5],
            adapted: None,
            fill_curves: Default::default(),
        };
        s.currents = s.steady_currents(gear, cal);
        s
    }

    pub fn steady_currents(&self, gear: Gear, cal: &ShiftCalibration) -> [f64; 5] {
        let mut c = [0.0; 5];
        for e in Element::ALL {
            if gear.elements() & (1 << e.index()) != 0 {
                c[e.index()] = cal.hold_current;
            }
        }
        c
    }

    pub fn phase(&self) -> Phase {
        self.transition.as_ref().map_or(Phase::None, |t| t.phase)
    }

    pub fn active(&self) -> bool {
        self.transition.is_some()
    }

    /// The gear being shifted to, if a transition runs.
    pub fn target(&self) -> Option<Gear> {
        self.transition.as_ref().map(|t| t.to)
    }

    pub fn source(&self) -> Option<Gear> {
        self.transition.as_ref().map(|t| t.from)
    }

    /// Advances the control by `h` towards `demand`.
    pub fn step(&mut self, demand: Gear, fb: &Feedback, cal: &ShiftCalibration, h: f64) {
        self.finished = None;
        self.started = None;
        self.adapted = None;
        if self.transition.is_none() && demand != self.engaged {
            self.start(demand, fb, cal);
        }
        let Some(mut tr) = self.transition.take() else {
            self.step_phase = Phase::None;
            self.currents = self.steady_currents(self.engaged, cal);
            self.torque_reduction_request = 0.0;
            return;
        };
        tr.time += h;
        tr.phase_time += h;
        // The input acceleration, filtered over 10 ms (the speeds carry the shaft vibrations).
        let a = (fb.input_speed - tr.last_input_speed) / h;
        tr.input_acceleration += (a - tr.input_acceleration) * (h / (h + ACCELERATION_FILTER));
        tr.last_input_speed = fb.input_speed;
        self.step_phase = tr.phase;
        if let Some(on) = tr.oncoming.filter(|_| tr.recording) {
            // The pressure at the start of this step, while the step lies in the pulse.
            let t = tr.time - h;
            if tr.phase == Phase::Fill && t < tr.pulse_time && tr.curve.len() < FILL_CURVE_POINTS {
                tr.curve.push([t, fb.chamber_pressure[on.index()]]);
            }
        }
        let done = match tr.kind {
            Kind::Upshift => self.upshift(&mut tr, fb, cal, h),
            Kind::OffgoingControlled => self.downshift(&mut tr, fb, cal, h),
            Kind::Engagement => self.engagement(&mut tr, fb, cal, h),
        };
        if tr.learns && tr.landing_delay.is_none() {
            // Off-going-controlled shifts detect the landing themselves (`filled`); a piston
            // not landed `fill_hold_time` after the pulse counts as landing then (the most an
            // underfill can teach in one shift).
            let since = tr.time - tr.pulse_time;
            if tr.kind == Kind::OffgoingControlled && tr.filled {
                tr.landing_delay = Some(since.max(0.0));
            } else if since >= cal.fill_hold_time {
                tr.landing_delay = Some(cal.fill_hold_time);
            }
        }
        if done {
            self.learn_fill(&tr, cal);
            if let Some(on) = tr.oncoming.filter(|_| tr.recording && tr.curve.len() >= 2) {
                self.fill_curves[on.index()] = std::mem::take(&mut tr.curve);
            }
            self.engaged = tr.to;
            self.currents = self.steady_currents(tr.to, cal);
            self.torque_reduction_request = 0.0;
            self.finished = Some((tr.from, tr.to, tr.time));
        } else {
            self.transition = Some(tr);
        }
    }

    fn start(&mut self, demand: Gear, fb: &Feedback, cal: &ShiftCalibration) {
        let from = self.engaged;
        let mut to = demand;
        let driving = |g: Gear| matches!(g, Gear::Forward(_));
        let swap = from.elements() ^ to.elements();
        if driving(from) && driving(to) && swap.count_ones() > 2 {
            // More than one element changes: go through the neighbouring gear first.
            if let (Gear::Forward(a), Gear::Forward(b)) = (from, to) {
                to = Gear::Forward(if b > a { a + 1 } else { a - 1 });
            }
        }
        let swap = from.elements() ^ to.elements();
        let offgoing = Element::ALL
            .into_iter()
            .find(|e| from.elements() & swap & (1 << e.index()) != 0);
        let oncoming = Element::ALL
            .into_iter()
            .find(|e| to.elements() & swap & (1 << e.index()) != 0);
        let ratio_down = |g: Gear| if let Gear::Forward(n) = g { n } else { 0 };
        let power_on = fb.drive_torque > cal.power_on_threshold;
        let kind = if driving(from) && driving(to) && swap.count_ones() == 2 {
            let upshift = ratio_down(to) > ratio_down(from);
            // The element that lets go controls the speed change where the load drives the
            // input towards the new gear's speed: power-on downshifts, and coast upshifts whose
            // coast torque pulls the input down (the oncoming element could only speed that up).
            let coast = fb.drive_torque < -cal.power_on_threshold;
            if (upshift && coast) || (!upshift && power_on) {
                Kind::OffgoingControlled
            } else {
                Kind::Upshift
            }
        } else {
            Kind::Engagement
        };
        // A one-element swap fills its oncoming element with the pulse corrected by what the
        // element's earlier fills taught (an engagement fills several: it keeps the pulse).
        let adapted = oncoming.filter(|_| kind != Kind::Engagement);
        let correction = adapted.map_or(0.0, |e| {
            let r = cal.fill_adaptation_range;
            self.fill_adaptation[e.index()].clamp(-r, r)
        });
        let drained = adapted.is_some_and(|e| fb.chamber_pressure[e.index()] < DRAINED_PRESSURE);
        let learns = cal.fill_adaptation_gain > 0.0 && drained;
        // Oil left in the element (released not long ago, its lines still part full) needs no
        // pulse: the pulse is shorter by the time a fill from drained took to reach the
        // pressure it shows. Filled with the whole pulse, an element released 1 s before
        // overfilled and gripped on the pulse's pressure (Gearbox rig, 2 -> 3 one second after
        // a 3 -> 2 at 100 N·m: 81759 N·m/s against 2557 N·m/s from drained).
        let residual = adapted.filter(|_| !drained).map_or(0.0, |e| {
            residual_time(&self.fill_curves[e.index()], fb.chamber_pressure[e.index()])
        });
        self.transition = Some(Transition {
            kind,
            from,
            to,
            offgoing,
            oncoming,
            phase: Phase::Fill,
            phase_time: 0.0,
            time: 0.0,
            reference_torque: fb.drive_torque.abs().max(cal.min_reference_torque),
            measured_torque: fb.drive_torque.abs(),
            trajectory_offset: None,
            power_on,
            filled: false,
            broke_away: false,
            min_pressure: f64::INFINITY,
            integral: 0.0,
            last_input_speed: fb.input_speed,
            input_acceleration: 0.0,
            last_demand: fb.drive_torque.abs().max(cal.min_reference_torque)
                * (1.0 + cal.torque_margin),
            pulse_time: (cal.fill_pulse_time + correction - residual).max(0.0),
            learns,
            landing_delay: None,
            recording: drained,
            curve: Vec::new(),
            start_current: self.currents,
            initial_current: self.currents,
        });
        self.started = Some((from, to));
    }

    /// |Torque of element `e| per unit input torque in `gear`.
    fn factor(fb: &Feedback, gear: Gear, e: Element) -> f64 {
        let g = gear.driving_index().expect("driving gear");
        fb.torque_factors[g][e.index()].abs()
    }

    /// Current that gives element `e` the capacity to carry its share of `torque` in `gear`,
    /// times `factor`.
    fn current_for(fb: &Feedback, gear: Gear, e: Element, torque: f64, factor: f64) -> f64 {
        let needed = Self::factor(fb, gear, e) * torque * factor;
        fb.maps[e.index()].current_for(needed)
    }

    /// Current for element `e` to transmit `input_torque` of input torque in `gear`, never below
    /// its kiss point (a controlled element stays filled, ready to take torque again).
    fn controlled_current(fb: &Feedback, gear: Gear, e: Element, input_torque: f64) -> f64 {
        let map = &fb.maps[e.index()];
        let needed = Self::factor(fb, gear, e) * input_torque.max(0.0);
        map.current_for(needed).max(map.kiss_current())
    }

    /// Duration of the inertia phase's trajectory in an oncoming-controlled shift [s]: long
    /// enough that the input's acceleration stays within `inertia_phase_acceleration` on the
    /// trapezoid's flat (`PEAK_RATIO` Δω / T), within [`inertia_phase_time`,
    /// `inertia_phase_time_max`], or longer where `inertia_torque_rate` asks. The inertia torque the oncoming element passes to the output
    /// is J·dω/dt: with one duration for every speed step, a large step (1 → 2 at high speed,
    /// 134 rad/s) peaked at 4 times the acceleration of a small one, and its rise and fall set
    /// the shift's jerk (power-on 1 → 2 at full load from 4000 rpm: 87 m/s³).
    fn trajectory_time(fb: &Feedback, tr: &Transition, cal: &ShiftCalibration) -> f64 {
        let (w_from, w_to) = Self::synchronous(fb, tr);
        let needed =
            speed_trajectory::PEAK_RATIO * (w_to - w_from).abs() / cal.inertia_phase_acceleration;
        // The vehicle's jerk in the inertia phase follows the rate of change of the inertia
        // torque at the output, J·|r_new|·dα/dt, and the trapezoid's acceleration rises at
        // PEAK_RATIO / RAMP_SHARE · Δω / T²: a shift into a low gear (a large ratio) rang the
        // driveline with the trajectory the acceleration limit gives (coast 2 -> 1 at zero load,
        // low speed: 12.6 m/s³ over 0.27 s). Where the rate limit asks for a longer trajectory it
        // gets it, but only as far as it still ends by `shift_time_target` (counted from the
        // demand, with the ease and the end phase to follow).
        let rate_time = if cal.inertia_torque_rate > 0.0 {
            let q = speed_trajectory::RAMP_SHARE;
            let rise = cal.inertia_feedforward
                * speed_trajectory::PEAK_RATIO
                * (w_to - w_from).abs()
                * Self::ratio_of(fb, tr.to)
                / (q * cal.inertia_torque_rate);
            let started = tr.time - tr.phase_time;
            let budget =
                cal.shift_time_target - started - cal.inertia_phase_ease_time - cal.end_time;
            rise.sqrt().min(budget)
        } else {
            0.0
        };
        // (min, then max: a longest time below the shortest leaves the shortest.)
        needed
            .min(cal.inertia_phase_time_max)
            .max(rate_time)
            .max(cal.inertia_phase_time)
    }

    /// Inertia torque [N·m] of a target trajectory of `speed_step` over `duration` whose
    /// acceleration peaks at `peak` Δω / T (1.5 for the smooth step, `PEAK_RATIO` for the
    /// upshifts' trapezoid) and is now `rate` of its peak: the feedforward's `inertia` times the
    /// trajectory's acceleration.
    fn inertia_torque(inertia: f64, peak: f64, speed_step: f64, duration: f64, rate: f64) -> f64 {
        inertia * peak * speed_step.abs() / duration * rate
    }

    /// Duration of an upshift's (or coast downshift's) torque phase [s]: the output torque
    /// goes from the old gear's to the new gear's at `torque_phase_rate`, never quicker than
    /// `MIN_TORQUE_PHASE_TIME` nor slower than `torque_phase_time`. A light load has a small
    /// step and hands over quickly, which leaves its time to the inertia phase.
    fn torque_phase_time(fb: &Feedback, tr: &Transition, cal: &ShiftCalibration) -> f64 {
        let ratio_step = (Self::ratio_of(fb, tr.from) - Self::ratio_of(fb, tr.to)).abs();
        let step = tr.reference_torque * (1.0 + cal.torque_margin) * ratio_step;
        (step / cal.torque_phase_rate)
            .max(MIN_TORQUE_PHASE_TIME)
            .min(cal.torque_phase_time)
    }

    /// The load [N·m] an upshift-kind shift's oncoming element takes over in the torque phase:
    /// the reference torque, or in a coast downshift the input torque measured at the start.
    /// There the floor of the reference torque (`min_reference_torque`, all of it excess at zero
    /// load) left the oncoming element 36 N·m against a drag of some 3 N·m at the end of the
    /// handover: it pulled the input up at once, and the speed controller cut the capacity back
    /// within 12 ms (the default vehicle's zero-load 3 -> 2 and 4 -> 2 downshifts: 10.4 to
    /// 12.5 m/s³; with the measured load and the trajectory's offset, 7.5 to 9.7).
    fn oncoming_load(tr: &Transition) -> f64 {
        if tr.from.number() > tr.to.number() {
            tr.measured_torque
        } else {
            tr.reference_torque
        }
    }

    /// Off-going-controlled shifts: whether the waiting oncoming element's piston has landed on
    /// the plates, from its chamber pressure: at `fill_detection_pressure`, or
    /// `fill_landing_rise` above its lowest value since the pulse ended. The oncoming element
    /// then goes to its kiss point. The landing is what matters here: the element slips at the
    /// whole speed step, so the capacity the fill-hold pressure gives it on the plates passes
    /// straight to the output. Detected only at the absolute threshold, some 10 ms after the
    /// landing, it had reached 20–48 N·m (C3, B2 on the Gearbox rig) and dipped the output
    /// torque (coast 2 → 3 on the default vehicle: 14–19 m/s³ at every load).
    fn landed(tr: &mut Transition, fb: &Feedback, n: usize, cal: &ShiftCalibration) -> bool {
        let p = fb.chamber_pressure[n];
        tr.min_pressure = tr.min_pressure.min(p);
        p >= cal.fill_detection_pressure || p >= tr.min_pressure + cal.fill_landing_rise
    }

    /// Fill adaptation after a shift that measured its oncoming element's landing: the
    /// element's pulse correction moves by `fill_adaptation_gain` times the landing delay's
    /// error, within `fill_adaptation_range`. A late landing (too little oil in the pulse: the
    /// piston finishes its stroke on the small fill-hold flow) lengthens the next pulse; an
    /// early one (the pulse overfills: the piston lands while the valve still delivers pulse
    /// pressure, a capacity spike) shortens it. Production controllers adapt the fill from
    /// shift to shift in the same way, since fill volumes vary from unit to unit and with wear.
    fn learn_fill(&mut self, tr: &Transition, cal: &ShiftCalibration) {
        let (Some(delay), Some(on)) = (tr.landing_delay, tr.oncoming) else {
            return;
        };
        if !tr.learns {
            return;
        }
        let r = cal.fill_adaptation_range;
        let i = on.index();
        let old = self.fill_adaptation[i].clamp(-r, r);
        let correction =
            (old + cal.fill_adaptation_gain * (delay - cal.fill_landing_delay)).clamp(-r, r);
        self.fill_adaptation[i] = correction;
        self.adapted = Some(FillAdaptation {
            element: on,
            landing_delay: delay,
            correction,
            at_limit: correction.abs() >= r && r > 0.0,
        });
    }

    /// The input speed the speed controller acts on: measured plus look-ahead.
    fn predicted_speed(fb: &Feedback, tr: &Transition, cal: &ShiftCalibration) -> f64 {
        fb.input_speed + cal.slip_control_look_ahead * tr.input_acceleration
    }

    /// |Speed ratio| of a driving gear (input over output), at least 1e-6 (0 for the others).
    fn ratio_of(fb: &Feedback, g: Gear) -> f64 {
        g.driving_index()
            .map_or(0.0, |i| fb.ratios[i].abs())
            .max(1e-6)
    }

    /// Synchronous input speeds of the old and the new gear at the measured output speed.
    fn synchronous(fb: &Feedback, tr: &Transition) -> (f64, f64) {
        let r = |g: Gear| g.driving_index().map_or(0.0, |i| fb.ratios[i]);
        (r(tr.from) * fb.output_speed, r(tr.to) * fb.output_speed)
    }

    fn next_phase(tr: &mut Transition, phase: Phase, currents: &[f64; 5]) {
        tr.phase = phase;
        tr.phase_time = 0.0;
        tr.start_current = *currents;
    }

    /// The current of the filling element in this step: the pulse while the step (which ends at
    /// `phase_time`) starts inside it. Comparing the step's midpoint keeps the count of pulse
    /// steps exact: a 35 ms pulse is 35 steps of 1 ms.
    fn fill_current(tr: &Transition, cal: &ShiftCalibration, h: f64) -> f64 {
        if tr.phase_time - 0.5 * h < tr.pulse_time {
            cal.fill_pulse_current
        } else {
            cal.fill_hold_current
        }
    }

    /// Whether the fill of element `n` is over after this step: the pulse has ended and either
    /// the chamber pressure shows the piston resting on the plates or the fill-hold time is up.
    fn fill_done(tr: &Transition, fb: &Feedback, n: usize, cal: &ShiftCalibration, h: f64) -> bool {
        let after_pulse = tr.phase_time - 0.5 * h - h >= tr.pulse_time;
        let detected = after_pulse && fb.chamber_pressure[n] >= cal.fill_detection_pressure;
        let timed_out = tr.phase_time + 0.5 * h >= tr.pulse_time + cal.fill_hold_time;
        detected || timed_out
    }

    /// End phase: the off-going element open, the oncoming one ramps to the hold current from
    /// at least what carries its share of the load. Returns whether the shift is over.
    fn end_phase(&mut self, tr: &Transition, fb: &Feedback, cal: &ShiftCalibration) -> bool {
        let (off, on) = (
            tr.offgoing.expect("off-going"),
            tr.oncoming.expect("oncoming"),
        );
        let (o, n) = (off.index(), on.index());
        let carry = Self::current_for(fb, tr.to, on, tr.reference_torque, 1.0 + cal.torque_margin);
        self.currents[o] = 0.0;
        self.currents[n] = ramp(
            tr.start_current[n].max(carry).min(cal.hold_current),
            cal.hold_current,
            tr.phase_time,
            cal.end_time,
        );
        tr.phase_time >= cal.end_time
    }

    fn upshift(
        &mut self,
        tr: &mut Transition,
        fb: &Feedback,
        cal: &ShiftCalibration,
        h: f64,
    ) -> bool {
        let (off, on) = (
            tr.offgoing.expect("off-going"),
            tr.oncoming.expect("oncoming"),
        );
        let (o, n) = (off.index(), on.index());
        let t_ref = tr.reference_torque;
        match tr.phase {
            Phase::Fill => {
                // The off-going pressure falls to just above what it must hold over the whole
                // fill time: it still holds through the capacity a fill pulse may overshoot
                // with (a detected fill ends the phase earlier; the torque phase releases it).
                let fill_time = tr.pulse_time + cal.fill_hold_time;
                self.currents[n] = Self::fill_current(tr, cal, h);
                let off_target =
                    Self::current_for(fb, tr.from, off, t_ref, 1.0 + cal.torque_margin);
                self.currents[o] = ramp(tr.start_current[o], off_target, tr.phase_time, fill_time);
                // The fill adaptation times the landing (the chamber pressure rising from its
                // stroke level); the torque phase waits for the pressure that shows capacity.
                let after_pulse = tr.phase_time - 0.5 * h - h >= tr.pulse_time;
                if tr.learns
                    && tr.landing_delay.is_none()
                    && after_pulse
                    && Self::landed(tr, fb, n, cal)
                {
                    tr.landing_delay = Some(tr.time - tr.pulse_time);
                }
                if Self::fill_done(tr, fb, n, cal, h) {
                    Self::next_phase(tr, Phase::Torque, &self.currents);
                }
            }
            Phase::Torque => {
                // The handover runs in torque, not in current: the oncoming capacity rises and
                // the off-going one falls by the same share y of the load, each turned into a
                // current through its own characteristic. (Ramped linearly in current instead,
                // the oncoming element spent the first part of the ramp below its kiss point,
                // carrying nothing, while the off-going capacity already fell: the input flared
                // and the flare guard below rang against the valve lag, e.g. power-on 3 -> 4
                // at 3/4 load from 1600 rpm: 22.4 m/s3.)
                let tp = Self::torque_phase_time(fb, tr, cal);
                let y = (tr.phase_time / tp).min(1.0);
                let carried = Self::oncoming_load(tr) * (1.0 + cal.torque_margin);
                // A power-off upshift (the input torque within `power_on_threshold` of zero)
                // has no load to hand over: the oncoming element waits at its kiss point while
                // the off-going one lets go, and the inertia phase's feedforward brings in the
                // inertia torque from zero. Raised to the reference torque (at least
                // `min_reference_torque`, all of it excess at zero load) or held at its fill
                // current, it started the speed change as a step within the torque phase
                // (power-on 1 -> 2 at zero net engine torque, low speed: 20.7 m/s3).
                let light = !tr.power_on && tr.from.number() < tr.to.number();
                self.currents[n] = if light {
                    Self::controlled_current(fb, tr.to, on, 0.0)
                } else {
                    Self::controlled_current(fb, tr.to, on, carried * y).max(tr.start_current[n])
                };
                let release = Self::controlled_current(fb, tr.from, off, carried * (1.0 - y));
                self.currents[o] = if y >= 1.0 { 0.0 } else { release };
                // Flare guard: should the input run up past the old synchronous speed (the
                // off-going element let go before the oncoming one carries the load), the
                // off-going element keeps what the oncoming one has not yet taken plus the
                // speed controller's correction.
                let (w_from, _) = Self::synchronous(fb, tr);
                let flare = Self::predicted_speed(fb, tr, cal) - w_from - cal.sync_speed_tolerance;
                if tr.power_on && tr.from.number() < tr.to.number() && flare > 0.0 {
                    let hold = t_ref * (1.0 - y) + cal.slip_control_gain * flare;
                    let guard = Self::controlled_current(fb, tr.from, off, hold);
                    self.currents[o] = self.currents[o].max(guard);
                }
                if tr.phase_time >= tp {
                    Self::next_phase(tr, Phase::Inertia, &self.currents);
                }
            }
            Phase::Inertia => {
                self.currents[o] = 0.0;
                // The input speed follows the eased trapezoid (`speed_trajectory`) from the old to
                // the new synchronous speed; `dir` turns the error into "the oncoming element
                // must transmit more".
                let (w_from, w_to) = Self::synchronous(fb, tr);
                let duration = Self::trajectory_time(fb, tr, cal);
                let ease = cal.inertia_phase_ease_time;
                let (pos, rate) = speed_trajectory::eased(tr.phase_time, duration, ease);
                // Where the trajectory stands relative to its end (1 at the end).
                let x = (tr.phase_time - ease) / duration;
                let dir = if tr.from.number() < tr.to.number() {
                    1.0
                } else {
                    -1.0
                };
                // The trajectory ends at synchronous with zero slope (a soft lock). Should the
                // input still be off when it is over (a rising engine torque is a ramp the PI
                // follows with a lag), the target moves on `sync_speed_tolerance` past
                // synchronous within `PAST_END_TIME`, so that the slip goes through zero and
                // the element locks.
                let past_end = ((x - 1.0) * duration / PAST_END_TIME).clamp(0.0, 1.0);
                // The target starts where the input is and fades that offset out along the
                // trajectory. From the old synchronous speed, it met an input that the torque
                // phase had left a little off it (a coast downshift's open elements drag it
                // along): the controller first pulled the capacity back to the offset, then the
                // trajectory's rise brought it back, a torque swing of some 30 N·m within 20 ms
                // that rang the driveline (coast 3 -> 2 at 3/4 load, high speed, measured on the
                // smooth step: 11.9 -> 9.9 m/s³).
                let offset = *tr
                    .trajectory_offset
                    .get_or_insert(Self::predicted_speed(fb, tr, cal) - w_from);
                let target = w_from + (w_to - w_from) * pos + offset * (1.0 - pos)
                    - dir * cal.sync_speed_tolerance * smooth_step(past_end);
                let e = dir * (Self::predicted_speed(fb, tr, cal) - target);
                // A power-on upshift asks the engine for a torque reduction (the spec's fraction
                // of the reference torque, held through the phase); a coast shift has no engine
                // torque to reduce.
                let reduction = if tr.power_on && dir > 0.0 {
                    cal.torque_reduction_fraction * t_ref
                } else {
                    0.0
                };
                // What the oncoming element carries besides the inertia torque: the engine
                // torque in a power-on upshift (less the reduction), the engine's drag in a
                // coast downshift (the element pulls the input up against it; without it in the
                // feedforward the integral had to build it up, and the capacity fell at the
                // start of the phase and rang the driveline), nothing in a power-off upshift,
                // where the drag helps. It starts from the torque phase's margin, which fades
                // along the trajectory rather than stepping off.
                let load = if dir < 0.0 {
                    Self::oncoming_load(tr)
                } else if tr.power_on {
                    t_ref
                } else {
                    0.0
                };
                // In an upshift the margin grows back once the trajectory is over without a lock
                // (along `past_end`): an input lagging its trajectory crawled to synchronous with
                // the oncoming capacity hardly above the load and locked without a margin, so the
                // DMF's torque swing at the lock or a moving load (an HCU regenerating) slipped it
                // again within 1–3 ms (WLTC: 2 of 135 transitions locked twice). In coast
                // downshifts the same cost four shifts of the map (5 → 3 at high speed, by up to
                // 1.1 m/s³).
                let regrow = if dir > 0.0 {
                    smooth_step(past_end)
                } else {
                    0.0
                };
                let carried = load * (1.0 + cal.torque_margin * (1.0 - pos + regrow)) - reduction;
                // The inertia torque J·dω/dt of the target trajectory (its acceleration is
                // `PEAK_RATIO` Δω / T on the flat): the oncoming element decelerates the input
                // in an upshift and pulls it up in a coast downshift, whatever the load.
                let inertia_torque = Self::inertia_torque(
                    cal.inertia_feedforward,
                    speed_trajectory::PEAK_RATIO,
                    w_to - w_from,
                    duration,
                    rate,
                );
                // The load-scaled margin is the older estimate of the same torque: the
                // feedforward takes the larger of the two (their sum over-drove the loaded
                // power-on upshifts, which the margin alone was tuned for; the inertia term
                // alone left the light loads, where the margin is small, to the controller).
                let margin = cal.inertia_phase_margin * t_ref * rate;
                let base = carried + reduction * rate + inertia_torque.max(margin);
                let hi = (2.0 * t_ref * (1.0 + cal.inertia_phase_margin)).max(cal.pull_torque);
                // Once the trajectory is over, an integral that an undershoot drove negative
                // would hold the input off synchronous: the controller starts again from the
                // feedforward.
                if x >= 1.0 {
                    tr.integral = tr.integral.max(0.0);
                }
                let mut u = speed_control(&mut tr.integral, e, h, base, 0.0, hi, cal);
                // Past the new synchronous speed (the input ran through it on its own, e.g. an
                // engine dragging itself down in a power-off upshift) the oncoming element must
                // carry the load to lock, whatever the trajectory says.
                let past = -dir * (fb.input_speed - w_to);
                if past >= 0.0 {
                    u = u.max(t_ref * (1.0 + cal.torque_margin));
                }
                self.currents[n] = Self::controlled_current(fb, tr.to, on, u);
                // Driven on through synchronous by far more than the tolerance (a hybrid
                // controller that cuts the engine and regenerates in the middle of the shift):
                // lock it firmly.
                if past > cal.sync_speed_tolerance {
                    self.currents[n] = cal.hold_current;
                }
                self.torque_reduction_request = reduction;
                if fb.locked[n] || tr.phase_time >= cal.inertia_phase_timeout {
                    self.torque_reduction_request = 0.0;
                    Self::next_phase(tr, Phase::End, &self.currents);
                }
            }
            Phase::End | Phase::None => return self.end_phase(tr, fb, cal),
        }
        false
    }

    /// Off-going-controlled shift: power-on downshift (kickdown), and its mirror image, the
    /// coast upshift (`d` = −1 below: the input falls, the coast torque pulls it down).
    ///
    /// Why the jerk peaked at the lock (measured on the default vehicle, part load, e.g. 3 → 2
    /// at an MG torque of 120 N·m from 10 m/s): at part load the drive torque alone cannot raise
    /// the input by Δω within the trajectory, so the oncoming element helps and pulls the input
    /// up with the vehicle's energy; the vehicle decelerates (−0.5 m/s² on 3 → 2, −1.45 m/s² on
    /// 2 → 1). The handover then began on the approach to the new synchronous speed, and the
    /// oncoming element, given its full share at synchronous, locked within 20–50 ms. Locked, it
    /// passes whatever the input torque gives, so the output torque jumped from the hole to the
    /// new gear's in about the valve lag: Δa ≈ 1.1 m/s² (3 → 2) to 2.4 m/s² (2 → 1) through the
    /// 10 ms jerk filter, 41 and 80 m/s³. The sign change of the help as the input crossed
    /// synchronous with the oncoming element still pulling made it a step.
    ///
    /// So the output torque must come back while the oncoming element still slips forward (input
    /// above its synchronous speed), where its torque is its capacity, which the control sets:
    /// the help fades to zero before synchronous; the off-going element holds the input at
    /// `sync_slip_offset` above it; the oncoming share ramps at `downshift_torque_rate` of output
    /// torque; then the oncoming element brings the slip to zero along a smooth step over
    /// `downshift_sync_time`, so that it locks with (almost) no deceleration of the input left:
    /// no step in output torque at the lock.
    fn downshift(
        &mut self,
        tr: &mut Transition,
        fb: &Feedback,
        cal: &ShiftCalibration,
        h: f64,
    ) -> bool {
        let (off, on) = (
            tr.offgoing.expect("off-going"),
            tr.oncoming.expect("oncoming"),
        );
        let (o, n) = (off.index(), on.index());
        let (w_from, w_to) = Self::synchronous(fb, tr);
        // The direction the input speed moves: up in a power-on downshift, down in a coast
        // upshift (its mirror image: the coast torque pulls the input down, the off-going
        // element holds it back). Speeds and errors below are taken along it.
        let d = if w_to >= w_from { 1.0 } else { -1.0 };
        let w_end = w_to + d * cal.sync_slip_offset;
        // Flare guard: the caps are sized by the input torque at the start of the shift, but a
        // torque that arrives during it (the engine started in the middle of a kickdown) can
        // exceed them, and the input then runs away. Beyond twice the offset past the new
        // synchronous speed the caps grow with the flare, FLARE_GUARD_GAIN per rad/s, and the
        // demand's rate limit is lifted, so that the elements take what holds the input; the
        // reference torque follows what they then transmit, so that the handover and the sync
        // are sized for the torque that is there.
        let flare = (d * (fb.input_speed - w_end) - cal.sync_slip_offset).max(0.0);
        if flare > 0.0 {
            tr.reference_torque = tr.reference_torque.max(fb.drive_torque.abs());
        }
        let t_ref = tr.reference_torque;
        let hi = t_ref * (1.0 + cal.torque_margin) + FLARE_GUARD_GAIN * flare;
        match tr.phase {
            Phase::Fill => {
                // The off-going pressure falls to just above what it must hold within the pulse,
                // the shortest the fill can be: the engine may run up as soon as it is filled.
                self.currents[n] = Self::fill_current(tr, cal, h);
                let ready = Self::current_for(fb, tr.from, off, t_ref, 1.0 + cal.torque_margin);
                self.currents[o] = ramp(tr.start_current[o], ready, tr.phase_time, tr.pulse_time);
                // The oncoming element is not needed before the input is synchronous: the
                // inertia phase starts with the end of the pulse, the fill completing during it.
                let pulse_over = tr.phase_time + 0.5 * h >= tr.pulse_time;
                if pulse_over || Self::fill_done(tr, fb, n, cal, h) {
                    tr.filled = Self::fill_done(tr, fb, n, cal, h);
                    Self::next_phase(tr, Phase::Inertia, &self.currents);
                }
            }
            Phase::Inertia
                if fb.locked[o]
                    && !fb.locked[n]
                    && !tr.broke_away
                    && tr.time - tr.pulse_time < cal.inertia_phase_timeout =>
            {
                // Breakaway: the off-going element, filled with a margin above its load, still
                // holds. Its capacity falls at `downshift_torque_rate` of output torque until
                // it slips; only then does the trajectory start (the phase time is held at
                // zero). A speed controller running against a locked element would wind up and
                // drop the capacity, and with it the output torque, at once at the breakaway.
                // (Bounded: the breakaway holds the phase time at zero, so it ends by the
                // timeout counted from the end of the pulse.)
                let r_from = Self::ratio_of(fb, tr.from);
                let since = (tr.time - tr.pulse_time).max(0.0);
                let u =
                    t_ref * (1.0 + cal.torque_margin) - cal.downshift_torque_rate / r_from * since;
                self.currents[o] = Self::controlled_current(fb, tr.from, off, u);
                // The capacity lags the command by the valve and piston (some 20–30 ms), so at
                // the breakaway the command is already that lag times the ramp rate below the
                // load, and the speed controller, whose demand starts from the last one and
                // moves at the torque rate, kept it there: the capacity went on falling to the
                // command within the lag, a torque drop of up to half the load in some 20 ms
                // (kickdown 4 -> 3 at 1/4 load: 16 m/s³, ringing the tyre tread). Held, the
                // element carries the input torque: the demand restarts from that.
                tr.last_demand = u.max(fb.drive_torque.abs().min(hi));
                if !tr.filled && Self::landed(tr, fb, n, cal) {
                    tr.filled = true;
                }
                self.currents[n] = if tr.filled {
                    fb.maps[n].kiss_current()
                } else {
                    cal.fill_hold_current
                };
                tr.phase_time = 0.0;
                tr.integral = 0.0;
            }
            Phase::Inertia => {
                tr.broke_away = true;
                // The off-going element lets the engine run up along the smooth step to just
                // above the new synchronous speed; the oncoming one waits at its kiss point.
                let x = tr.phase_time / cal.inertia_phase_time;
                let target = w_from + (w_end - w_from) * smooth_step(x);
                let predicted = Self::predicted_speed(fb, tr, cal);
                // In a power-on downshift the error is also the input's run-on past the end:
                // the demand can only come back at `downshift_torque_rate`, so the element
                // must start to take torque back while the input still accelerates.
                let e = d * (predicted - target);
                let e = if d > 0.0 {
                    e.max(fb.input_speed - w_end + Self::run_on(fb, tr, cal))
                } else {
                    e
                };
                // The off-going element holds back what the input's inertia torque along the
                // trajectory (J times its acceleration, 1.5 Δω / T at the steepest point) does
                // not need.
                let inertia_torque = Self::inertia_torque(
                    cal.inertia_feedforward_downshift,
                    SMOOTH_STEP_PEAK_RATIO,
                    w_end - w_from,
                    cal.inertia_phase_time,
                    smooth_step_rate(x),
                );
                let base = t_ref
                    * (1.0 - (1.0 - cal.downshift_slip_fraction) * smooth_step_rate(x))
                    - inertia_torque;
                // Split range: where releasing the off-going element is not enough (a light
                // load cannot raise the engine speed in time) the oncoming element helps pull
                // the input up, up to `pull_torque`, at the cost of a deeper torque hole. The
                // help must be gone when the input crosses the oncoming element's synchronous
                // speed (its torque changes sign there), and it can only fade at
                // `downshift_torque_rate` of output torque: it is limited to what that rate
                // takes away in the time the input needs to get there at its present
                // acceleration. (A slow input leaves it all; it then speeds up and the limit
                // falls, so the input arrives with hardly any help left.)
                let to_go = (d * (w_to - predicted)).max(0.0);
                let time_to_sync = to_go / (d * tr.input_acceleration).max(1.0);
                let fade_rate = cal.downshift_torque_rate / Self::ratio_of(fb, tr.to);
                // A tenth of it stays down to synchronous, so that a light load gets there
                // against the drag of the open elements (that much changes sign at the crossing).
                let floor = 0.1 * cal.pull_torque;
                let help = cal.pull_torque.min(fade_rate * time_to_sync).max(floor);
                // The demand moves at most at `downshift_torque_rate` of output torque per
                // second (through the old gear while the off-going element transmits it,
                // through the new one while the oncoming element helps): the torque hole opens
                // and closes as a ramp of bounded jerk. The limits narrow to that band, so that
                // the controller's integral does not wind up against it.
                let (lo, up) = if flare > 0.0 {
                    (-help, hi)
                } else {
                    Self::rate_band(fb, tr, cal, h, -help, hi)
                };
                let u = speed_control(&mut tr.integral, e, h, base, lo, up, cal);
                tr.last_demand = u;
                self.currents[o] = Self::controlled_current(fb, tr.from, off, u.max(0.0));
                // Until its fill is detected the oncoming element stays at the fill-hold
                // current (its piston still moving to the plates), then at its kiss point.
                if !tr.filled && Self::landed(tr, fb, n, cal) {
                    tr.filled = true;
                }
                let waiting = if tr.filled {
                    fb.maps[n].kiss_current()
                } else {
                    cal.fill_hold_current
                };
                self.currents[n] =
                    Self::controlled_current(fb, tr.to, on, (-u).max(0.0)).max(waiting);
                // The handover starts once the input is past the new synchronous speed by half
                // the offset: the oncoming element then slips forward and transmits its
                // capacity. (Locked already: the input crossed synchronous in a single step.)
                let above = d * (fb.input_speed - w_to) >= 0.5 * cal.sync_slip_offset;
                // Locked in this phase (a light load whose input crept up to synchronous with
                // the help still on: the element caught it at zero slip with a few N·m), it must
                // take the load before the need outgrows its lagging capacity: the end phase's
                // current goes out in this very step. Passed through the handover first, one
                // step each, the current rose 2 ms late and the element slipped again for 2 ms
                // (Gearbox rig, kickdown 3 -> 2 at 30 N·m from 3000 rpm with a 180 N·m help:
                // locked twice).
                if fb.locked[n] {
                    Self::next_phase(tr, Phase::End, &self.currents);
                    return self.end_phase(tr, fb, cal);
                }
                if above || tr.phase_time >= cal.inertia_phase_timeout {
                    // The integral carries on: clearing it here would step the off-going
                    // capacity (and the output torque) at the start of the handover.
                    Self::next_phase(tr, Phase::Torque, &self.currents);
                }
            }
            Phase::Torque => {
                // Handover, then synchronization.
                // The ease only in power-on downshifts: in coast upshifts (d < 0) it measured
                // worse on the map (coast 1 -> 2 at 3/4 load 35.4 -> 39.0 m/s3, coast 4 -> 6 at
                // 1/4 load over 1.0 s).
                let ease = if d > 0.0 { HANDOVER_EASE_TIME } else { 0.0 };
                let (ramp_time, handover_time) = Self::downshift_handover(fb, tr, cal, ease);
                let s = tr.phase_time - handover_time;
                if s <= 0.0 {
                    // The oncoming share rises at a constant rate, so that the output torque
                    // goes from the old gear's to the new gear's at `downshift_torque_rate`,
                    // the rate easing in and out at the ends (`HANDOVER_EASE_TIME`); the
                    // off-going element, speed-controlled, holds the input at the offset and
                    // carries what the oncoming one does not yet take.
                    let y = eased_ramp(tr.phase_time, ramp_time, ease);
                    self.currents[n] = Self::controlled_current(fb, tr.to, on, t_ref * y);
                    let e = d * (Self::predicted_speed(fb, tr, cal) - w_end);
                    // A coast upshift's input reaches synchronous still decelerating, the
                    // off-going element carrying the load less the input's inertia torque (coast
                    // 1 -> 2 at 3/4 load: 39 of 105 N·m): its share starts from what it carried
                    // (the last demand) and moves to the load as the oncoming share rises, so
                    // that it does not step to the whole load when the handover starts (at 3/4
                    // load, medium speed: 35.7 -> 21.2 m/s³; at full load 54.8 -> 31.7). In
                    // kickdowns the same moved four shifts each way on the map: they keep the
                    // plain share.
                    let carried = if d < 0.0 {
                        let last = tr.last_demand.clamp(0.0, t_ref);
                        last + (t_ref - last) * y
                    } else {
                        t_ref
                    };
                    let ff = carried * (1.0 - y);
                    let u = speed_control(&mut tr.integral, e, h, ff, 0.0, hi, cal);
                    self.currents[o] = Self::controlled_current(fb, tr.from, off, u);
                } else {
                    // The oncoming element carries the load and brings the input down to
                    // synchronous along a smooth step (zero slope at the lock): it locks with
                    // no input deceleration left, so the output torque does not step.
                    if s - h <= 0.0 {
                        tr.integral = 0.0;
                    }
                    let target = w_end
                        - d * cal.sync_slip_offset * smooth_step(s / cal.downshift_sync_time)
                        - d * cal.sync_speed_tolerance
                            * smooth_step(s / cal.downshift_sync_time - 1.0);
                    let e = d * (Self::predicted_speed(fb, tr, cal) - target);
                    let u = speed_control(&mut tr.integral, e, h, t_ref, 0.0, 2.0 * hi, cal);
                    self.currents[n] = Self::controlled_current(fb, tr.to, on, u);
                    self.currents[o] = 0.0;
                }
                // Locked: the end phase gives the oncoming element at once the capacity to carry
                // its share, so that it does not slip again.
                if fb.locked[n] || tr.phase_time >= cal.inertia_phase_timeout {
                    Self::next_phase(tr, Phase::End, &self.currents);
                }
            }
            Phase::End | Phase::None => return self.end_phase(tr, fb, cal),
        }
        false
    }

    /// Power-on downshifts: the speed [rad/s] the input still gains while its acceleration is
    /// brought back to zero, the off-going element's demand rising at `downshift_torque_rate`
    /// of output torque through the old gear: a²/(2·ȧ) with ȧ = rate / (r_from·J), J being
    /// `inertia_run_on_downshift` (0: none). A trajectory the input cannot follow (a large
    /// speed step at a high load, 2 -> 1 at high speed: 224 rad/s) leaves the controller at its
    /// band's lower edge, the input accelerating at full release: once the predicted speed
    /// reached the end, the rate-limited demand could no longer stop it, and the oncoming
    /// element caught it at some 500 rad/s² (57.5 m/s³ on the default vehicle). Taking the
    /// run-on as the speed error, the element takes torque back in time, near the time-optimal
    /// rise under the rate limit.
    fn run_on(fb: &Feedback, tr: &Transition, cal: &ShiftCalibration) -> f64 {
        let a = tr.input_acceleration.max(0.0);
        if cal.inertia_run_on_downshift <= 0.0 || a == 0.0 {
            return 0.0;
        }
        let jerk = cal.downshift_torque_rate
            / (Self::ratio_of(fb, tr.from) * cal.inertia_run_on_downshift);
        a * a / (2.0 * jerk)
    }

    /// The band [lo, hi] of the speed controller's demand in this step of a power-on downshift:
    /// the given limits, narrowed to what `downshift_torque_rate` of output torque allows from
    /// the last demand (through the old gear for a positive demand, the new one for a negative).
    fn rate_band(
        fb: &Feedback,
        tr: &Transition,
        cal: &ShiftCalibration,
        h: f64,
        lo: f64,
        hi: f64,
    ) -> (f64, f64) {
        let (r_from, r_to) = (Self::ratio_of(fb, tr.from), Self::ratio_of(fb, tr.to));
        // Output torque of a demand, and back (the ratio changes where the demand crosses 0).
        let out = |x: f64| if x >= 0.0 { x * r_from } else { x * r_to };
        let back = |y: f64| if y >= 0.0 { y / r_from } else { y / r_to };
        let d = cal.downshift_torque_rate * h;
        let last = out(tr.last_demand);
        let lo = lo.max(back(last - d)).min(hi);
        (lo, hi.min(back(last + d)).max(lo))
    }

    /// The handover ramp of a power-on downshift, (ramp, total) [s]: the output torque changes
    /// from what the off-going element transmitted at the end of the inertia phase (the demand,
    /// through the old gear: the torque hole may not be closed yet) to the new gear's,
    /// t_ref·|r_to|, at `downshift_torque_rate`, and never quicker than
    /// `downshift_torque_phase_time`: that is `ramp`, the constant-rate part's equivalent
    /// duration (see [`eased_ramp`]); `total` adds the ease of its ends, which keeps the peak
    /// rate. (Fitting the ease into the shortest handover instead raises the rate between the
    /// ends: the default vehicle's 3 → 2 kickdown at part load then peaks at 12.0 m/s³.)
    fn downshift_handover(
        fb: &Feedback,
        tr: &Transition,
        cal: &ShiftCalibration,
        ease: f64,
    ) -> (f64, f64) {
        let ramp = Self::downshift_ramp_time(fb, tr, cal).max(cal.downshift_torque_phase_time);
        (ramp, ramp + ease.min(ramp))
    }

    /// The time the handover's torque step takes at `downshift_torque_rate` of output torque
    /// (the output torque going from the off-going element's share at the end of the inertia
    /// phase to the new gear's, t_ref·|r_to|).
    fn downshift_ramp_time(fb: &Feedback, tr: &Transition, cal: &ShiftCalibration) -> f64 {
        let r = |g: Gear| Self::ratio_of(fb, g);
        let start = if tr.last_demand >= 0.0 {
            tr.last_demand * r(tr.from)
        } else {
            tr.last_demand * r(tr.to)
        };
        let step = (tr.reference_torque * r(tr.to) - start).abs();
        step / cal.downshift_torque_rate
    }

    fn engagement(
        &mut self,
        tr: &mut Transition,
        fb: &Feedback,
        cal: &ShiftCalibration,
        h: f64,
    ) -> bool {
        let wanted = tr.to.elements();
        let had = tr.from.elements();
        let fill_time = tr.pulse_time + cal.fill_hold_time;
        for e in Element::ALL {
            let i = e.index();
            let bit = 1 << i;
            if wanted & bit == 0 {
                // Release what the new gear does not use.
                self.currents[i] = ramp(tr.initial_current[i], 0.0, tr.time, cal.torque_phase_time);
            } else if had & bit != 0 {
                self.currents[i] = cal.hold_current;
            } else if fb.locked[i] {
                // Locked already (a launch from the transmission lock: at standstill the
                // element sticks as soon as its plates touch), it goes to its holding current at
                // once. Left on the fill and the ramp, the creep torque outgrew its capacity, it
                // slipped and locked again (WLTC: 6 launches and both stops).
                self.currents[i] = cal.hold_current;
            } else {
                self.currents[i] = match tr.phase {
                    Phase::Fill => Self::fill_current(tr, cal, h),
                    Phase::Torque => ramp(
                        cal.fill_hold_current,
                        cal.hold_current,
                        tr.phase_time,
                        cal.torque_phase_time,
                    ),
                    _ => cal.hold_current,
                };
            }
        }
        match tr.phase {
            Phase::Fill if tr.phase_time + 0.5 * h >= fill_time || wanted & !had == 0 => {
                Self::next_phase(tr, Phase::Torque, &self.currents);
            }
            Phase::Torque if tr.phase_time >= cal.torque_phase_time => {
                Self::next_phase(tr, Phase::End, &self.currents);
            }
            Phase::End => return true,
            _ => {}
        }
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn calibration() -> ShiftCalibration {
        ShiftCalibration {
            hold_current: 1.0,
            fill_pulse_current: 1.0,
            fill_pulse_time: 0.035,
            fill_hold_current: 0.17,
            fill_hold_time: 0.08,
            torque_phase_time: 0.2,
            torque_margin: 0.2,
            inertia_phase_margin: 0.6,
            inertia_phase_timeout: 1.5,
            end_time: 0.15,
            torque_reduction_fraction: 0.4,
            min_reference_torque: 30.0,
            downshift_slip_fraction: 0.7,
            power_on_threshold: 10.0,
            sync_speed_tolerance: 3.0,
            inertia_phase_time: 0.25,
            inertia_phase_acceleration: 350.0,
            inertia_phase_time_max: 0.45,
            torque_phase_rate: 1600.0,
            slip_control_gain: 5.0,
            slip_control_integral_gain: 50.0,
            slip_control_look_ahead: 0.05,
            sync_slip_offset: 3.0,
            fill_detection_pressure: 1.3e5,
            fill_landing_rise: 3000.0,
            downshift_torque_phase_time: 0.1,
            downshift_torque_rate: 1600.0,
            downshift_sync_time: 0.07,
            pull_torque: 120.0,
            inertia_feedforward: 0.0,
            inertia_feedforward_downshift: 0.0,
            inertia_phase_ease_time: 0.0,
            inertia_torque_rate: 0.0,
            shift_time_target: 0.85,
            inertia_run_on_downshift: 0.0,
            fill_adaptation_gain: 0.0,
            fill_landing_delay: 0.03,
            fill_adaptation_range: 0.01,
        }
    }

    /// Capacity 0 up to 0.15 A (the kiss point), then 1000 N·m/A.
    fn maps() -> [CapacityMap; 5] {
        std::array::from_fn(|_| CapacityMap::new(1.0, |i| 1000.0 * (i - 0.15).max(0.0), 0.15))
    }

    const RATIOS: [f64; 7] = [3.53, 2.14, 1.48, 1.16, 0.87, 0.68, -3.09];

    fn feedback<'a>(
        maps: &'a [CapacityMap; 5],
        factors: &'a [[f64; 5]; 7],
        pressure: f64,
        w_in: f64,
    ) -> Feedback<'a> {
        Feedback {
            locked: [false; 5],
            slip: [0.0; 5],
            drive_torque: 100.0,
            input_speed: w_in,
            output_speed: 100.0,
            chamber_pressure: [pressure; 5],
            ratios: &RATIOS,
            torque_factors: factors,
            maps,
        }
    }

    /// A power-on 2 → 1 downshift in progress, the controller's last demand `last` [N·m].
    fn kickdown(last: f64) -> Transition {
        Transition {
            kind: Kind::OffgoingControlled,
            from: Gear::Forward(2),
            to: Gear::Forward(1),
            offgoing: Some(Element::B1),
            oncoming: Some(Element::B2),
            phase: Phase::Inertia,
            phase_time: 0.0,
            time: 0.0,
            reference_torque: 100.0,
            measured_torque: 100.0,
            trajectory_offset: None,
            power_on: true,
            filled: true,
            broke_away: true,
            min_pressure: f64::INFINITY,
            integral: 0.0,
            last_input_speed: 0.0,
            input_acceleration: 0.0,
            last_demand: last,
            pulse_time: 0.035,
            learns: false,
            landing_delay: None,
            recording: false,
            curve: Vec::new(),
            start_current: [0.0; 5],
            initial_current: [0.0; 5],
        }
    }

    #[test]
    fn fill_adaptation_moves_by_the_gain_times_the_landing_error_within_its_range() {
        let cal = ShiftCalibration {
            fill_adaptation_gain: 0.05,
            fill_landing_delay: 0.04,
            fill_adaptation_range: 0.002,
            ..calibration()
        };
        let mut control = ShiftControl::new(Gear::Forward(2), &cal);
        let mut tr = kickdown(0.0);
        tr.learns = true;
        // Landed 60 ms after the pulse, 20 ms late: the pulse lengthens by 0.05 x 20 ms = 1 ms.
        tr.landing_delay = Some(0.06);
        control.learn_fill(&tr, &cal);
        let b2 = Element::B2.index();
        assert!((control.fill_adaptation[b2] - 0.001).abs() < 1e-12);
        assert!(!control.adapted.unwrap().at_limit);
        // Again: 2 ms, the range; once more, still 2 ms, and the update says so.
        control.learn_fill(&tr, &cal);
        assert!((control.fill_adaptation[b2] - 0.002).abs() < 1e-12);
        control.learn_fill(&tr, &cal);
        assert!((control.fill_adaptation[b2] - 0.002).abs() < 1e-12);
        assert!(control.adapted.unwrap().at_limit);
        // An early landing (1 ms after the pulse) shortens it: 0.05 x 39 ms = 1.95 ms.
        tr.landing_delay = Some(0.001);
        control.learn_fill(&tr, &cal);
        assert!((control.fill_adaptation[b2] - 0.00005).abs() < 1e-12);
        // A shift that did not start drained teaches nothing, nor one with the gain at 0.
        tr.learns = false;
        control.learn_fill(&tr, &cal);
        assert!((control.fill_adaptation[b2] - 0.00005).abs() < 1e-12);
        // The other elements are untouched.
        let others: f64 = (0..5)
            .filter(|&i| i != b2)
            .map(|i| control.fill_adaptation[i])
            .sum();
        assert_eq!(others, 0.0);
    }

    #[test]
    fn the_next_shift_fills_with_the_learned_pulse_only_from_drained() {
        let cal = ShiftCalibration {
            fill_adaptation_gain: 0.05,
            ..calibration()
        };
        let (maps, factors) = (maps(), [[1.0; 5]; 7]);
        // A 2 -> 3 (power-on: oncoming-controlled, C3 oncoming) with C3's learned correction
        // and chamber pressure as given, no fill curve recorded yet.
        let start = |correction: f64, pressure: f64| {
            let mut control = ShiftControl::new(Gear::Forward(2), &cal);
            control.fill_adaptation[Element::C3.index()] = correction;
            control.start(
                Gear::Forward(3),
                &feedback(&maps, &factors, pressure, 214.0),
                &cal,
            );
            control.transition.unwrap()
        };
        // Drained: 35 + 4 ms, and the shift measures the fill.
        let tr = start(0.004, 0.0);
        assert_eq!(tr.oncoming, Some(Element::C3));
        assert!((tr.pulse_time - 0.039).abs() < 1e-12);
        assert!(tr.learns);
        // With oil left in its lines (0.5 bar) the fill still uses the correction but does not
        // measure the fill volume.
        assert!(!start(0.004, 0.5e5).learns);
        // A corrupt correction beyond the range is used only up to the range (10 ms).
        assert!((start(1.0, 0.0).pulse_time - 0.045).abs() < 1e-12);
    }

    #[test]
    fn residual_oil_shortens_the_pulse_by_the_time_a_drained_fill_took_to_put_it_in() {
        // A drained fill whose valve lags 2 ms, then 1 bar per 10 ms (0.1 bar/ms), sampled at
        // 1 ms: p = 0 up to 2 ms, then 1e4 Pa/ms.
        let curve: Vec<[f64; 2]> = (0..=30)
            .map(|k| {
                let t = k as f64 * 1e-3;
                [t, 1e7 * (t - 0.002).max(0.0)]
            })
            .collect();
        // 0.5 bar was reached at 7 ms; at full flow it is 5 ms of pulse, which is what the next
        // pulse may leave out (its valve lags the same 2 ms).
        assert!((residual_time(&curve, 0.5e5) - 0.005).abs() < 1e-12);
        // Between samples: linear.
        assert!((residual_time(&curve, 0.55e5) - 0.0055).abs() < 1e-12);
        // Beyond the curve (the piston is stroked already): the whole recorded pulse.
        assert!((residual_time(&curve, 9e5) - 0.030).abs() < 1e-12);
        // No curve yet, or no oil: nothing.
        assert_eq!(residual_time(&[], 0.5e5), 0.0);
        assert_eq!(residual_time(&curve, 0.0), 0.0);
    }

    #[test]
    fn a_restored_state_with_a_corrupt_fill_memory_is_refused() {
        let cal = calibration();
        let good = ShiftControl::new(Gear::Forward(2), &cal);
        assert!(good.check_restored().is_ok());
        let mut bad = good.clone();
        bad.fill_adaptation[2] = f64::NAN;
        assert!(bad
            .check_restored()
            .unwrap_err()
            .contains("fill adaptation"));
        let mut bad = good.clone();
        bad.fill_curves[1] = vec![[0.0, f64::INFINITY]];
        assert!(bad.check_restored().unwrap_err().contains("fill curve"));
        let mut bad = good;
        bad.fill_curves[0] = vec![[0.0, 0.0]; FILL_CURVE_POINTS + 1];
        assert!(bad.check_restored().unwrap_err().contains("fill curve"));
    }

    #[test]
    fn demand_moves_at_the_output_torque_rate_through_the_gear_it_acts_in() {
        let (cal, maps, factors) = (calibration(), maps(), [[1.0; 5]; 7]);
        let fb = feedback(&maps, &factors, 1e5, 214.0);
        // 1600 N·m/s for 1 ms is 1.6 N·m of output torque: through 2nd (2.14) while the
        // off-going element transmits the demand.
        let (lo, hi) = ShiftControl::rate_band(&fb, &kickdown(50.0), &cal, 1e-3, -120.0, 120.0);
        assert!((lo - (50.0 - 1.6 / 2.14)).abs() < 1e-12, "{lo}");
        assert!((hi - (50.0 + 1.6 / 2.14)).abs() < 1e-12, "{hi}");
        // Crossing zero, the rest of the step acts through 1st (3.53), the helping element's.
        let last = 0.5 / 2.14;
        let (lo, _) = ShiftControl::rate_band(&fb, &kickdown(last), &cal, 1e-3, -120.0, 120.0);
        assert!((lo - (0.5 - 1.6) / 3.53).abs() < 1e-12, "{lo}");
        // The given limits still bound it.
        let (lo, hi) = ShiftControl::rate_band(&fb, &kickdown(50.0), &cal, 1e-3, -120.0, 49.9);
        assert_eq!(hi, 49.9);
        assert!(lo <= hi);
    }

    #[test]
    fn handover_ramp_lasts_the_output_torque_step_over_the_rate() {
        let (cal, maps, factors) = (calibration(), maps(), [[1.0; 5]; 7]);
        let fb = feedback(&maps, &factors, 1e5, 214.0);
        // The off-going element carried all 100 N·m in 2nd: the step to 1st is 100 (3.53 − 2.14)
        // = 139 N·m, 0.087 s at 1600 N·m/s, so the shortest handover, 0.1 s, applies, and the
        // ease of its ends adds HANDOVER_EASE_TIME.
        let tr = kickdown(100.0);
        let step =
            100.0 * (ShiftControl::ratio_of(&fb, tr.to) - ShiftControl::ratio_of(&fb, tr.from));
        let t = ShiftControl::downshift_ramp_time(&fb, &tr, &cal);
        assert!(
            (t - step / 1600.0).abs() < 1e-12 && (t - 0.087).abs() < 1e-3,
            "{t}"
        );
        let (ramp, total) = ShiftControl::downshift_handover(&fb, &tr, &cal, HANDOVER_EASE_TIME);
        assert!((ramp - 0.1).abs() < 1e-12, "{ramp}");
        assert!(
            (total - (0.1 + HANDOVER_EASE_TIME)).abs() < 1e-12,
            "{total}"
        );
        // Nothing carried (the torque hole still open): 353 N·m at 1600 N·m/s.
        let tr = kickdown(0.0);
        let t = ShiftControl::downshift_ramp_time(&fb, &tr, &cal);
        assert!((t - 353.0 / 1600.0).abs() < 1e-12, "{t}");
        let (ramp, total) = ShiftControl::downshift_handover(&fb, &tr, &cal, HANDOVER_EASE_TIME);
        assert!(
            ramp == t && (total - (t + HANDOVER_EASE_TIME)).abs() < 1e-15,
            "{total}"
        );
        // An ease longer than the ramp is cut to it.
        let mut short = cal.clone();
        short.downshift_torque_phase_time = 0.01;
        short.downshift_torque_rate = 1e9;
        let (ramp, total) =
            ShiftControl::downshift_handover(&fb, &kickdown(100.0), &short, HANDOVER_EASE_TIME);
        assert!(
            (ramp - 0.01).abs() < 1e-12 && (total - 0.02).abs() < 1e-12,
            "{ramp} {total}"
        );
    }

    /// A power-on 2 → 3 upshift (oncoming-controlled) in `phase`, 100 N·m of reference torque.
    fn upshift_2_3(phase: Phase) -> Transition {
        Transition {
            kind: Kind::Upshift,
            from: Gear::Forward(2),
            to: Gear::Forward(3),
            offgoing: Some(Element::B1),
            oncoming: Some(Element::C3),
            phase,
            power_on: true,
            ..kickdown(0.0)
        }
    }

    #[test]
    fn a_power_off_upshift_hands_over_no_load() {
        // 2 -> 3 in its torque phase, the oncoming C3 filled at 0.3 A: at zero input torque
        // (power off) it waits at its kiss point; under power it rises from its fill current.
        let (cal, maps, factors) = (calibration(), maps(), [[1.0; 5]; 7]);
        let fb = feedback(&maps, &factors, 1e5, 214.0);
        let current = |power_on: bool| {
            let mut tr = upshift_2_3(Phase::Torque);
            tr.power_on = power_on;
            tr.reference_torque = cal.min_reference_torque;
            tr.phase_time = 0.01;
            tr.start_current[Element::C3.index()] = 0.3;
            let mut c = ShiftControl::new(Gear::Forward(2), &cal);
            c.upshift(&mut tr, &fb, &cal, 1e-3);
            c.currents[Element::C3.index()]
        };
        let kiss = maps[Element::C3.index()].kiss_current();
        assert!((current(false) - kiss).abs() < 1e-12, "{}", current(false));
        assert!(current(true) >= 0.3, "{}", current(true));
    }

    #[test]
    fn a_lock_in_a_kickdowns_inertia_phase_carries_the_load_in_the_same_step() {
        // 2 -> 1: the oncoming B2 caught the input at synchronous with the help still on. In
        // that very step the control is in its end phase and B2 has the current to carry its
        // share of the reference torque with margin; the off-going B1 is open.
        let (cal, maps, factors) = (calibration(), maps(), [[1.0; 5]; 7]);
        let mut fb = feedback(&maps, &factors, 1e5, 353.0);
        fb.locked[Element::B2.index()] = true;
        let mut tr = kickdown(-5.0);
        tr.phase_time = 0.3;
        let mut c = ShiftControl::new(Gear::Forward(2), &cal);
        c.downshift(&mut tr, &fb, &cal, 1e-3);
        assert_eq!(tr.phase, Phase::End);
        let carry = maps[Element::B2.index()].current_for(100.0 * (1.0 + cal.torque_margin));
        assert!(
            c.currents[Element::B2.index()] >= carry - 1e-12,
            "{:?}",
            c.currents
        );
        assert_eq!(c.currents[Element::B1.index()], 0.0);
    }

    #[test]
    fn a_kickdowns_input_running_on_past_synchronous_makes_the_off_going_element_take_torque_back()
    {
        // 2 -> 1 past its trajectory's end, the input 56 rad/s short of the end and still
        // accelerating at 500 rad/s² (a trajectory it could not follow). The look-ahead alone
        // sees it short of the end and keeps releasing; the run-on a²/(2·ȧ), ȧ = rate/(r_2·J),
        // carries it past, and the demand rises.
        let (maps, factors) = (maps(), [[1.0; 5]; 7]);
        let fb = feedback(&maps, &factors, 1e5, 300.0);
        let demand_with = |inertia: f64| {
            let mut cal = calibration();
            cal.inertia_run_on_downshift = inertia;
            let mut tr = kickdown(20.0);
            tr.phase_time = 2.0 * cal.inertia_phase_time;
            tr.last_input_speed = 300.0;
            tr.input_acceleration = 500.0;
            let run_on = ShiftControl::run_on(&fb, &tr, &cal);
            let mut c = ShiftControl::new(Gear::Forward(2), &cal);
            c.downshift(&mut tr, &fb, &cal, 1e-3);
            (run_on, tr.last_demand, cal)
        };
        let (none, released, _) = demand_with(0.0);
        let (run_on, taken_back, cal) = demand_with(0.4);
        assert_eq!(none, 0.0);
        let expected = 500.0_f64.powi(2) * RATIOS[1] * 0.4 / (2.0 * cal.downshift_torque_rate);
        assert!((run_on - expected).abs() < 1e-9, "{run_on} vs {expected}");
        let w_end = RATIOS[0] * 100.0 + cal.sync_slip_offset;
        assert!(
            300.0 + run_on > w_end,
            "the run-on must carry it past the end"
        );
        assert!(
            released < 20.0,
            "without the guard the demand keeps falling: {released}"
        );
        assert!(taken_back > 20.0, "with the guard it rises: {taken_back}");
    }

    #[test]
    fn a_coast_upshifts_handover_starts_the_off_going_share_from_its_last_demand() {
        // Coast 1 -> 2 (off-going B2, oncoming B1), the input held at the offset below the new
        // synchronous speed (no speed error): in the handover's first step B2 carries about
        // the 40 N·m it carried at the end of the inertia phase, not the 100 N·m load.
        let (cal, maps, factors) = (calibration(), maps(), [[1.0; 5]; 7]);
        let mut fb = feedback(&maps, &factors, 1e5, 214.0 - cal.sync_slip_offset);
        fb.drive_torque = -100.0;
        let mut tr = kickdown(40.0);
        (tr.from, tr.to) = (Gear::Forward(1), Gear::Forward(2));
        (tr.offgoing, tr.oncoming) = (Some(Element::B2), Some(Element::B1));
        (tr.phase, tr.phase_time, tr.power_on) = (Phase::Torque, 1e-3, false);
        let mut c = ShiftControl::new(Gear::Forward(1), &cal);
        c.downshift(&mut tr, &fb, &cal, 1e-3);
        let b2 = c.currents[Element::B2.index()];
        let map = &maps[Element::B2.index()];
        assert!(
            b2 > map.current_for(39.0) && b2 < map.current_for(42.0),
            "{b2} A"
        );
    }

    #[test]
    fn an_engaging_element_that_locks_goes_to_its_holding_current() {
        // Lock -> 1st at standstill: B2 engages (C2 stays, C1 and C3 let go). In the fill, B2
        // is at the fill pulse's current until it locks, then at its holding current (the fill
        // would have held it at the fill-hold current by then).
        let (cal, maps, factors) = (calibration(), maps(), [[1.0; 5]; 7]);
        let mut fb = feedback(&maps, &factors, 1e5, 0.0);
        let mut c = ShiftControl::new(Gear::Lock, &cal);
        c.step(Gear::Forward(1), &fb, &cal, 1e-3);
        let b2 = Element::B2.index();
        assert_eq!(c.phase(), Phase::Fill);
        assert_eq!(c.currents[b2], cal.fill_pulse_current);
        fb.locked[b2] = true;
        for _ in 0..40 {
            c.step(Gear::Forward(1), &fb, &cal, 1e-3);
        }
        assert_eq!(c.phase(), Phase::Fill);
        assert_eq!(c.currents[b2], cal.hold_current);
        assert_eq!(c.currents[Element::C2.index()], cal.hold_current);
    }

    #[test]
    fn inertia_feedforward_is_the_inertia_times_the_trajectory_acceleration() {
        const PEAK: f64 = speed_trajectory::PEAK_RATIO;
        // The trajectory w(t) = Δω · position(t), plain and eased over 40 ms, differentiated
        // numerically: the feedforward must be J·dw/dt all along it (and 0 at both ends).
        let (j, dw, duration) = (0.2, -75.0, 0.32);
        for ease in [0.0, 0.04] {
            let eased = |t: f64| speed_trajectory::eased(t, duration, ease);
            let w = |t: f64| dw * eased(t).0;
            let end = duration + ease;
            for k in 0..=20 {
                let t = end * f64::from(k) / 20.0;
                let d = 1e-6;
                let rate = (w((t + d).min(end)) - w((t - d).max(0.0))) / (2.0 * d);
                let expected = j * rate.abs();
                let got = ShiftControl::inertia_torque(j, PEAK, dw, duration, eased(t).1);
                assert!(
                    (got - expected).abs() < 1e-3 * (1.0 + expected),
                    "ease {ease}, {k}: {got} vs {expected}"
                );
            }
            assert_eq!(eased(0.0), (0.0, 0.0));
            let (pos, rate) = eased(end);
            assert!(
                (pos - 1.0).abs() < 1e-12 && rate.abs() < 1e-12,
                "{pos} {rate}"
            );
        }
        // Its peak, PEAK_RATIO Δω / T · J: 78.1 N·m.
        let peak = ShiftControl::inertia_torque(j, PEAK, dw, duration, 1.0);
        assert!((peak - j / 0.6 * 75.0 / 0.32).abs() < 1e-9, "{peak}");
        assert_eq!(
            ShiftControl::inertia_torque(0.0, PEAK, dw, duration, 1.0),
            0.0
        );
        // Eased, the acceleration ramps in: its rate of rise at the start is finite (the plain
        // trapezoid's is PEAK_RATIO / RAMP_SHARE · Δω / T² at once), and it reaches the plain
        // one's only after the ease.
        let (_, early) = speed_trajectory::eased(0.001, duration, 0.04);
        let (_, plain) = speed_trajectory::eased(0.001, duration, 0.0);
        assert!(early < 0.05 * plain, "{early} vs {plain}");
    }

    #[test]
    fn inertia_feedforward_raises_a_light_upshift_oncoming_current() {
        // Power-on 2 -> 3 at hardly any load, halfway along its trajectory and on it (no
        // speed error): with the feedforward the oncoming element carries J times the
        // trajectory's acceleration, far above the load-scaled margin.
        let maps = maps();
        let factors = [[1.0; 5]; 7];
        let current = |j: f64| {
            let mut cal = calibration();
            cal.inertia_feedforward = j;
            let mut fb = feedback(&maps, &factors, 1e5, 214.0);
            let (w_from, w_to) = ShiftControl::synchronous(&fb, &upshift_2_3(Phase::Inertia));
            let mut tr = upshift_2_3(Phase::Inertia);
            tr.reference_torque = 1.0;
            tr.phase_time = 0.5 * ShiftControl::trajectory_time(&fb, &tr, &cal);
            // On the trajectory, which started at the old synchronous speed.
            tr.trajectory_offset = Some(0.0);
            fb.input_speed = 0.5 * (w_from + w_to);
            let mut c = ShiftControl::new(Gear::Forward(2), &cal);
            c.upshift(&mut tr, &fb, &cal, 1e-3);
            c.currents[Element::C3.index()]
        };
        let (without, with) = (current(0.0), current(0.2));
        // 0.2 kg.m2 x 1.67 x 66 rad/s / 0.314 s = 70 N.m: 0.07 A more on the 1000 N.m/A map.
        assert!((with - without - 0.07).abs() < 0.005, "{without} -> {with}");
    }

    #[test]
    fn trajectory_lasts_the_speed_step_over_the_acceleration_limit() {
        let (cal, maps, factors) = (calibration(), maps(), [[1.0; 5]; 7]);
        // Output at 100 rad/s: 2 → 3 is a step of 100 (2.14 − 1.48) = 66 rad/s, whose trapezoid
        // peaks at 350 rad/s² over 1.67 × 66 / 350 = 0.314 s.
        let fb = feedback(&maps, &factors, 1e5, 214.0);
        let t = ShiftControl::trajectory_time(&fb, &upshift_2_3(Phase::Inertia), &cal);
        let peak = speed_trajectory::PEAK_RATIO;
        assert!((t - peak * 66.0 / 350.0).abs() < 1e-9, "{t}");
        // 1 → 2 (139 rad/s: 0.662 s) is cut to the longest, 0.45 s; 5 → 6 (19 rad/s: 0.090 s)
        // lasts the shortest, 0.25 s.
        let mut tr = upshift_2_3(Phase::Inertia);
        (tr.from, tr.to) = (Gear::Forward(1), Gear::Forward(2));
        assert_eq!(ShiftControl::trajectory_time(&fb, &tr, &cal), 0.45);
        (tr.from, tr.to) = (Gear::Forward(5), Gear::Forward(6));
        assert_eq!(ShiftControl::trajectory_time(&fb, &tr, &cal), 0.25);
        // A longest time below the shortest leaves the shortest.
        let mut short = cal.clone();
        short.inertia_phase_time_max = 0.1;
        (tr.from, tr.to) = (Gear::Forward(1), Gear::Forward(2));
        assert_eq!(ShiftControl::trajectory_time(&fb, &tr, &short), 0.25);
    }

    #[test]
    fn trajectory_lengthens_for_the_inertia_torque_rate_within_the_shift_time_target() {
        // 2 → 3 at an output speed of 100 rad/s: Δω = 66 rad/s, new ratio 1.48. With J = 0.2 and
        // 300 N·m/s, the trapezoid's inertia torque at the output rises at
        // J · PEAK_RATIO / RAMP_SHARE · Δω / T² · 1.48 = 300 N·m/s over
        // T = sqrt(0.2 · 1.667 · 66 · 1.48 / (0.4 · 300)) = 0.520 s, longer than the acceleration
        // limit's 0.314 s.
        let (maps, factors) = (maps(), [[1.0; 5]; 7]);
        let fb = feedback(&maps, &factors, 1e5, 214.0);
        let mut cal = calibration();
        cal.inertia_feedforward = 0.2;
        cal.inertia_torque_rate = 300.0;
        cal.shift_time_target = 2.0;
        let mut tr = upshift_2_3(Phase::Inertia);
        let (w_from, w_to) = ShiftControl::synchronous(&fb, &tr);
        let dw = (w_to - w_from).abs();
        let ratio = ShiftControl::ratio_of(&fb, tr.to);
        let (q, peak) = (speed_trajectory::RAMP_SHARE, speed_trajectory::PEAK_RATIO);
        let expected = (0.2 * peak * dw * ratio / (q * 300.0)).sqrt();
        assert!((expected - 0.520).abs() < 0.002, "{expected}");
        let t = ShiftControl::trajectory_time(&fb, &tr, &cal);
        assert!((t - expected).abs() < 1e-12, "{t} vs {expected}");
        // The rise it gives is the rate asked for.
        let rise = 0.2 * peak / q * dw / (t * t) * ratio;
        assert!((rise - 300.0).abs() < 1e-9, "{rise}");
        // It must end by the target: the inertia phase started 0.3 s after the demand, so with
        // the end phase (0.15 s) a target of 0.85 s leaves 0.4 s.
        tr.time = 0.35;
        tr.phase_time = 0.05;
        cal.shift_time_target = 0.85;
        let t = ShiftControl::trajectory_time(&fb, &tr, &cal);
        assert!((t - 0.4).abs() < 1e-12, "{t}");
        // A budget below the acceleration limit's time leaves that time; rate 0, no limit.
        cal.shift_time_target = 0.5;
        let t = ShiftControl::trajectory_time(&fb, &tr, &cal);
        assert!((t - peak * 66.0 / 350.0).abs() < 1e-9, "{t}");
        cal.shift_time_target = 2.0;
        cal.inertia_torque_rate = 0.0;
        let t = ShiftControl::trajectory_time(&fb, &tr, &cal);
        assert!((t - peak * 66.0 / 350.0).abs() < 1e-9, "{t}");
    }

    #[test]
    fn upshift_torque_phase_lasts_the_output_torque_step_over_its_rate() {
        let (cal, maps, factors) = (calibration(), maps(), [[1.0; 5]; 7]);
        let fb = feedback(&maps, &factors, 1e5, 214.0);
        let mut tr = upshift_2_3(Phase::Torque);
        // 300 N·m with the 20 % margin: 360 (2.14 − 1.48) = 237.6 N·m at 1600 N·m/s, 0.1485 s.
        tr.reference_torque = 300.0;
        let t = ShiftControl::torque_phase_time(&fb, &tr, &cal);
        assert!((t - 360.0 * 0.66 / 1600.0).abs() < 1e-9, "{t}");
        // 100 N·m: 0.0495 s, below the shortest phase; 1000 N·m: 0.495 s, above the longest.
        tr.reference_torque = 100.0;
        assert_eq!(
            ShiftControl::torque_phase_time(&fb, &tr, &cal),
            MIN_TORQUE_PHASE_TIME
        );
        tr.reference_torque = 1000.0;
        assert_eq!(ShiftControl::torque_phase_time(&fb, &tr, &cal), 0.2);
    }

    #[test]
    fn upshift_torque_phase_hands_the_load_over_in_torque() {
        // The oncoming and the off-going capacities commanded add up to the load with its margin
        // at every step of the phase (the test map: capacity 1000 N·m/A above the 0.15 A kiss
        // point; factors of 1: element torque = input torque), the share moving linearly.
        let (cal, maps, factors) = (calibration(), maps(), [[1.0; 5]; 7]);
        let fb = feedback(&maps, &factors, 1e5, 214.0);
        let mut control = ShiftControl::new(Gear::Forward(2), &cal);
        let mut tr = upshift_2_3(Phase::Torque);
        tr.reference_torque = 300.0;
        let (o, n) = (Element::B1.index(), Element::C3.index());
        let capacity = |i: f64| 1000.0 * (i - 0.15).max(0.0);
        let carried = 300.0 * 1.2;
        let duration = ShiftControl::torque_phase_time(&fb, &tr, &cal);
        let h = 1e-3;
        let mut steps = 0;
        while tr.phase == Phase::Torque {
            tr.phase_time += h;
            control.upshift(&mut tr, &fb, &cal, h);
            if tr.phase != Phase::Torque {
                break;
            }
            let y = (tr.phase_time / duration).min(1.0);
            let (on, off) = (capacity(control.currents[n]), capacity(control.currents[o]));
            assert!((on - carried * y).abs() < 1e-6, "oncoming {on} at y = {y}");
            assert!(
                (off - carried * (1.0 - y)).abs() < 1e-6,
                "off-going {off} at y = {y}"
            );
            steps += 1;
        }
        assert_eq!(tr.phase, Phase::Inertia);
        assert_eq!(steps, (duration / h).round() as usize - 1);
    }

    #[test]
    fn waiting_element_lands_when_its_pressure_rises_from_its_lowest() {
        // After the pulse the chamber pressure falls to the stroking level (1.06 bar), then
        // rises once the piston is on the plates: landed at 3000 Pa above the lowest, not on
        // the fall; the absolute threshold still ends the wait on its own.
        let (cal, maps, factors) = (calibration(), maps(), [[1.0; 5]; 7]);
        let n = Element::B2.index();
        let mut tr = kickdown(0.0);
        let pressures = [
            1.25e5, 1.15e5, 1.07e5, 1.06e5, 1.06e5, 1.075e5, 1.09e5, 1.2e5,
        ];
        let landed: Vec<bool> = pressures
            .iter()
            .map(|&p| ShiftControl::landed(&mut tr, &feedback(&maps, &factors, p, 214.0), n, &cal))
            .collect();
        assert_eq!(
            landed,
            [false, false, false, false, false, false, true, true]
        );
        let mut fresh = kickdown(0.0);
        fresh.min_pressure = f64::INFINITY;
        assert!(ShiftControl::landed(
            &mut fresh,
            &feedback(&maps, &factors, 1.3e5, 214.0),
            n,
            &cal
        ));
    }

    #[test]
    fn the_trajectory_must_end_before_the_timeout() {
        let mut cal = calibration();
        assert!(cal.validate("").is_ok());
        cal.inertia_phase_time = cal.inertia_phase_timeout;
        let e = cal.validate("gearbox.").unwrap_err();
        assert!(e.contains("gearbox.shift.inertiaPhaseTime"), "{e}");
    }

    #[test]
    fn eased_ramp_keeps_the_rate_and_eases_its_ends() {
        let (ramp, ease) = (0.1, 0.03);
        assert_eq!(eased_ramp(0.0, ramp, ease), 0.0);
        assert!((eased_ramp(ramp + ease, ramp, ease) - 1.0).abs() < 1e-15);
        assert!((eased_ramp(0.5 * (ramp + ease), ramp, ease) - 0.5).abs() < 1e-15);
        // Continuous where the ease meets the linear part, and the rate there is 1/ramp.
        let d = 1e-7;
        for t in [ease, ramp] {
            let (a, b) = (eased_ramp(t - d, ramp, ease), eased_ramp(t + d, ramp, ease));
            assert!((b - a) / (2.0 * d) * ramp - 1.0 < 1e-6, "rate at {t}");
            assert!(
                (eased_ramp(t, ramp, ease) - 0.5 * (a + b)).abs() < 1e-9,
                "jump at {t}"
            );
        }
        // The rate starts and ends at zero and never exceeds 1/ramp.
        let rate =
            |t: f64| (eased_ramp(t + d, ramp, ease) - eased_ramp(t - d, ramp, ease)) / (2.0 * d);
        assert!(rate(d) * ramp < 1e-4 && rate(ramp + ease - d) * ramp < 1e-4);
        let mut y_last = 0.0;
        for k in 1..=1300 {
            let t = k as f64 * 1e-4;
            let y = eased_ramp(t, ramp, ease);
            assert!(
                y >= y_last && y - y_last <= 1e-4 / ramp * (1.0 + 1e-9),
                "at {t}"
            );
            y_last = y;
        }
        // No ease: the linear ramp.
        assert!((eased_ramp(0.04, ramp, 0.0) - 0.4).abs() < 1e-15);
    }

    #[test]
    fn smooth_step_starts_and_ends_flat() {
        assert_eq!(smooth_step(0.0), 0.0);
        assert_eq!(smooth_step(1.0), 1.0);
        assert!((smooth_step(0.5) - 0.5).abs() < 1e-15);
        assert_eq!(smooth_step_rate(0.0), 0.0);
        assert_eq!(smooth_step_rate(1.0), 0.0);
        assert!((smooth_step_rate(0.5) - 1.0).abs() < 1e-15);
        // The rate is the derivative of the step over its steepest slope, 3/2.
        let d = (smooth_step(0.3 + 1e-6) - smooth_step(0.3 - 1e-6)) / 2e-6;
        assert!((d / 1.5 - smooth_step_rate(0.3)).abs() < 1e-6);
    }

    #[test]
    fn speed_control_stops_integrating_at_a_limit() {
        let cal = calibration();
        let mut integral = 0.0;
        // A large positive error saturates at the upper limit: the integral must not grow.
        for _ in 0..100 {
            let u = speed_control(&mut integral, 100.0, 1e-3, 50.0, 0.0, 120.0, &cal);
            assert_eq!(u, 120.0);
        }
        assert_eq!(integral, 0.0);
        // Inside the limits: feedforward + Kp·e + Ki·∫e exactly.
        let u = speed_control(&mut integral, 2.0, 1e-3, 50.0, 0.0, 120.0, &cal);
        assert!((u - (50.0 + 5.0 * 2.0 + 50.0 * 2e-3)).abs() < 1e-12);
    }

    #[test]
    fn the_action_point_is_found_between_the_samples_and_bounds_the_kiss_point() {
        // Capacity from 0.1523 A: between the samples at 0.150 and 0.155.
        let m = CapacityMap::new(1.0, |i| 1000.0 * (i - 0.1523).max(0.0), 0.2);
        assert!((m.action_current() - 0.1523).abs() <= 2e-6);
        assert_eq!(m.kiss_current(), m.action_current());
        assert_eq!(m.current_for(0.0), 0.0);
        // The capacity rises from the action point: 1 N·m needs 1 mA more.
        assert!((m.current_for(1.0) - 0.1533).abs() < 1e-4);
        let m = CapacityMap::new(1.0, |i| 1000.0 * (i - 0.1523).max(0.0), 0.15);
        assert_eq!(m.kiss_current(), 0.15);
    }

    /// Runs the fill of a 1 → 2 upshift (oncoming B1) with the chamber pressure `pressure(k)`
    /// at step k; returns (pulse steps, fill steps).
    fn run_fill(pressure: impl Fn(usize) -> f64) -> (usize, usize) {
        let (cal, maps, factors) = (calibration(), maps(), [[1.0; 5]; 7]);
        let mut c = ShiftControl::new(Gear::Forward(1), &cal);
        let b1 = Element::B1.index();
        let (mut pulse, mut fill) = (0, 0);
        for k in 0..1000 {
            let fb = feedback(&maps, &factors, pressure(k), 353.0);
            c.step(Gear::Forward(2), &fb, &cal, 1e-3);
            if c.step_phase != Phase::Fill {
                break;
            }
            fill += 1;
            if c.currents[b1] == cal.fill_pulse_current {
                pulse += 1;
            }
        }
        (pulse, fill)
    }

    #[test]
    fn fill_pulse_lasts_its_time_in_whole_steps() {
        // No fill detected: 35 ms pulse, then the 80 ms hold, 115 steps of 1 ms.
        assert_eq!(run_fill(|_| 0.0), (35, 115));
    }

    #[test]
    fn fill_ends_when_the_chamber_pressure_shows_the_piston_on_the_plates() {
        // The pressure reaches the detection level at step 60 (in the hold): the fill phase
        // ends with the step that reads it (the reading is of the step before).
        let (pulse, fill) = run_fill(|k| if k >= 60 { 1.3e5 } else { 1.0e5 });
        assert_eq!((pulse, fill), (35, 61));
        // A pressure that is high during the pulse (the flow still pushing) does not end it.
        let (pulse, fill) = run_fill(|k| if k < 35 { 5e5 } else { 1.0e5 });
        assert_eq!((pulse, fill), (35, 115));
    }
}
