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
//!   are released and the wanted ones are filled and ramped up over `engagement_time`.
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
//!
//! Where things are: `upshift` runs the oncoming-controlled shifts and `downshift` the
//! off-going-controlled ones; `calibration` holds the tunable parameters, `capacity_map` an
//! element's current-to-capacity characteristic and `profiles` the ramps and the PI speed
//! controller. This file holds the state, the start of a transition and what both kinds share
//! (fill, end phase, engagement, the fill adaptation).

use super::lepelletier::{Element, Gear};
use super::speed_trajectory;
use serde::{Deserialize, Serialize};

mod calibration;
mod capacity_map;
mod downshift;
mod profiles;
mod upshift;

pub use calibration::ShiftCalibration;
pub use capacity_map::{last_before, CapacityMap};
use profiles::{
    eased_ramp, ramp, smooth_step, smooth_step_rate, speed_control, unclamped_demand,
    SMOOTH_STEP_PEAK_RATIO,
};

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
    /// The torque sources' report (where the plant gives it) at the start of an
    /// oncoming-controlled inertia phase, from which the reduction delivered and a coast
    /// downshift's change of the sources' shortfall count, or at the start of a coast upshift,
    /// from which its load's growth counts ([`ShiftControl::coast_load`]).
    source_at_inertia: Option<SourceReport>,
    /// Off-going-controlled shifts: the output's acceleration [rad/s²] (filtered) at the end of
    /// the fill pulse, in the old gear (see `pace_torque`).
    old_gear_output_acceleration: Option<f64>,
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
    /// Output speed at the last step [rad/s] and its rate, filtered alike [rad/s²]: the
    /// synchronous speeds move with it.
    last_output_speed: f64,
    output_acceleration: f64,
    /// Power-on downshifts: input torque the speed controller asked of the elements at the last
    /// step [N·m] (positive: the off-going element transmits it; negative: the oncoming helps),
    /// from which its rate limit starts.
    last_demand: f64,
    /// Off-going-controlled shifts: the off-going element's demand at the last step of the
    /// handover [N·m] (input torque), from which it fades out during the sync.
    offgoing_hold: f64,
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

impl Transition {
    /// The (off-going, oncoming) elements of a one-element swap. Only swaps start the
    /// upshift and downshift rules (`start` sets both elements for them), so a missing one is
    /// a broken invariant, not bad input.
    fn swapped(&self) -> (Element, Element) {
        (
            self.offgoing.expect("a swap has an off-going element"),
            self.oncoming.expect("a swap has an oncoming element"),
        )
    }
}

/// What the control needs to know about the gear train each step.
pub struct Feedback<'a> {
    pub locked: [bool; 5],
    pub slip: [f64; 5],
    /// Torque flowing into the gearbox at its input (positive when the engine drives).
    pub drive_torque: f64,
    /// The input's torque sources (engine and MG) as their controllers report them, where the
    /// plant knows them (`None`: it does not, e.g. a gearbox driven by a speed).
    pub source: Option<SourceReport>,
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

/// What the input's torque sources (engine and MG) report, as their controllers put it on the
/// vehicle bus.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SourceReport {
    /// Their torque [N·m]. Unlike [`Feedback::drive_torque`] it carries no inertia torque of
    /// the input side: the control reads from it how far a torque reduction it asked for has
    /// arrived.
    pub torque: f64,
    /// The torque asked of them less what they give [N·m] (positive: they give less, negative:
    /// more, e.g. an MG at its power limit that cannot regenerate as much as asked), as a motor
    /// inverter reports its torque limit. 0 where nothing limits them.
    pub shortfall: f64,
}

impl SourceReport {
    fn is_finite(&self) -> bool {
        self.torque.is_finite() && self.shortfall.is_finite()
    }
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
/// steps rang the driveline's first mode (some 25 Hz on the default vehicle in second gear: the
/// acceleration rose as a staircase of 40 ms steps, the jerk swinging between 0 and twice the
/// ramp's). Eased over `e`, the jerk is a parabolic pulse whose spectrum has its first zero at
/// about 1.43 / `e` (36 Hz at 40 ms, 71 Hz at the 20 ms of before) and falls beyond it, so the
/// longer ease excites the mode less. The peak rate stays the same, so the handover lasts this
/// much longer; the quieter ramp is what lets the default `shift.downshiftTorqueRate` rise from
/// 1600 to 1800 N·m/s and take that back. On the shift map at 1800 N·m/s: 20 ms 443 of 480
/// shifts within every target, 30 ms 449, 40 ms 451, 50 ms 452, 65 ms 451. Beyond 40 ms the
/// later release left a kickdown's off-going element with oil still in it at the next shift,
/// where the residual-oil estimate shortened the pulse too much (Gearbox rig, 2 -> 3 one
/// second after a 3 -> 2 at 100 N·m: 2969 N·m/s at 40 ms, 5136 at 50 ms, 8078 at 65 ms, against
/// 3886 from drained). At 40 ms: 1700 N·m/s 447, 1900 449 (a coast 2 -> 3 at zero load then
/// locks twice).
const HANDOVER_EASE_TIME: f64 = 0.04;

/// Upshifts and coast downshifts: time in which the target moves on `sync_speed_tolerance` past
/// synchronous once the trajectory is over and the element has not locked [s]. Moved within
/// another trajectory time (0.45 s for a large step), it was too slow for a synchronous speed
/// that moves itself: WLTC, power-on 2 -> 3 at 1389 s with the engine torque rising from 45 to
/// 80 N·m while the vehicle accelerated, the input hovered 0.1–1.5 rad/s above synchronous and
/// locked only after 1.003 s (with `shift.inertiaPhaseEaseTime` 0.04 s; 0.67 s without). Over
/// 0.15 s: 0.69 s; the shift map 386 -> 383 of 480 (0.1 s: 383, 0.2 s: 385), the WLTC's longest
/// transition 0.85 s and every one locking once.
const PAST_END_TIME: f64 = 0.15;

/// Share of the kinematic help limit a coast upshift uses (see `coast_help_limit`): below 1,
/// the margin for the element's capacity lagging its current and the filtered acceleration.
/// (With the limit's stop distance, the shift map at 0.75, 0.8, 0.825, 0.85 and 0.9: 479, 480,
/// 480, 480 and 479 of 480; at 0.75 the coast 1 -> 2 at 1/4 load from 4700 rpm takes 1.006 s,
/// at 0.9 the coast 1 -> 2 at 3/4 load from 4600 rpm peaks at 10.3 m/s³.)
const COAST_HELP_SHARE: f64 = 0.825;

/// Shortest torque phase of an upshift [s]: the valve and piston lag the command by some
/// 20–30 ms, and a handover quicker than about twice that no longer follows its ramp.
const MIN_TORQUE_PHASE_TIME: f64 = 0.05;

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
                t.last_output_speed,
                t.output_acceleration,
                t.last_demand,
                t.offgoing_hold,
                t.measured_torque,
                t.trajectory_offset.unwrap_or(0.0),
                t.old_gear_output_acceleration.unwrap_or(0.0),
            ];
            let source_ok = t.source_at_inertia.is_none_or(|s| s.is_finite());
            if !numbers.iter().all(|x| x.is_finite()) || !source_ok {
                return Err(
                    "shift control: a timer or the controller integral in the state is not finite"
                        .into(),
                );
            }
            // The torques a shift is sized by are magnitudes: the control's bounds (a margin
            // band of ± the reference torque, a cap at half of it) take them as such.
            let torques = [t.reference_torque, t.measured_torque];
            if !torques.iter().all(|x| x.is_finite() && *x >= 0.0) {
                return Err(format!(
                    "shift control: the state's reference torque {} N·m or measured torque {} N·m is not a finite magnitude (>= 0)",
                    t.reference_torque, t.measured_torque
                ));
            }
            // A swap's rules need both elements (see `Transition::swapped`).
            if t.kind != Kind::Engagement && (t.offgoing.is_none() || t.oncoming.is_none()) {
                return Err(
                    "shift control: a one-element swap in the state lacks its off-going or oncoming element"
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
        let a_out = (fb.output_speed - tr.last_output_speed) / h;
        tr.output_acceleration +=
            (a_out - tr.output_acceleration) * (h / (h + ACCELERATION_FILTER));
        tr.last_output_speed = fb.output_speed;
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
            source_at_inertia: None,
            old_gear_output_acceleration: None,
            power_on,
            filled: false,
            broke_away: false,
            min_pressure: f64::INFINITY,
            integral: 0.0,
            last_input_speed: fb.input_speed,
            input_acceleration: 0.0,
            last_output_speed: fb.output_speed,
            output_acceleration: 0.0,
            last_demand: fb.drive_torque.abs().max(cal.min_reference_torque)
                * (1.0 + cal.torque_margin),
            offgoing_hold: 0.0,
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

    /// How far [rad/s] a target that rides on the synchronous speeds (`share` of the way from
    /// the old gear's to the new gear's ratio) moves within `slip_control_look_ahead` with the
    /// output's acceleration: the speed controllers compare the input's predicted speed with the
    /// target's. Compared with where the target is now, an input that only kept pace with an
    /// accelerating (decelerating) vehicle looked ahead of it by the look-ahead times its
    /// acceleration:
    /// - the Gearbox rig's kickdown 2 -> 1 at 300 N·m from 1200 rpm: 0.05 s × 77 rad/s² =
    ///   3.9 rad/s, more than the offset above synchronous; held that far below, the input never
    ///   reached the handover and the inertia phase ran to `shift.inertiaPhaseTimeout`, 1.67 s;
    /// - a coast downshift at a high regenerative load, the vehicle braking at some 2.5 m/s²: the
    ///   input ran that far ahead of its trajectory and locked before the trajectory's soft end,
    ///   still accelerating on the synchronous speed (2 -> 1 at 3/4 load from 2000 rpm:
    ///   11.2 -> 7.2 m/s³).
    fn target_look_ahead(
        fb: &Feedback,
        tr: &Transition,
        cal: &ShiftCalibration,
        share: f64,
    ) -> f64 {
        let r = |g: Gear| g.driving_index().map_or(0.0, |i| fb.ratios[i]);
        let ratio = r(tr.from) + (r(tr.to) - r(tr.from)) * share;
        cal.slip_control_look_ahead * ratio * tr.output_acceleration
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
    /// The end phase: the oncoming element goes to its holding current, and a coast
    /// downshift's assist (a negative `torque_reduction_request`) fades at
    /// `downshift_torque_rate` of output torque through the new gear. Cut at the lock, the
    /// torque source's step fell on an element whose capacity, lagging its current, had only
    /// just carried the load: locked early (before the trajectory's end, where the assist is
    /// still up) it slipped again (coast 3 -> 2 at 1/4 load from 1200 rpm with
    /// `shift.slipControlGain` 1 and `shift.fillPulseTime` 0.038 s: locked twice).
    fn end_phase(
        &mut self,
        tr: &Transition,
        fb: &Feedback,
        cal: &ShiftCalibration,
        h: f64,
    ) -> bool {
        self.fade_assist(tr, fb, cal, h);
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

    /// Fades a torque increase asked of the source (a negative `torque_reduction_request`: a
    /// coast downshift's or a kickdown's assist) at `downshift_torque_rate` of output torque
    /// through the new gear.
    fn fade_assist(&mut self, tr: &Transition, fb: &Feedback, cal: &ShiftCalibration, h: f64) {
        if self.torque_reduction_request < 0.0 {
            let rate = cal.downshift_torque_rate / Self::ratio_of(fb, tr.to);
            self.torque_reduction_request = (self.torque_reduction_request + rate * h).min(0.0);
        }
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
                self.currents[i] = ramp(tr.initial_current[i], 0.0, tr.time, cal.engagement_time);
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
                        cal.engagement_time,
                    ),
                    _ => cal.hold_current,
                };
            }
        }
        match tr.phase {
            Phase::Fill if tr.phase_time + 0.5 * h >= fill_time || wanted & !had == 0 => {
                Self::next_phase(tr, Phase::Torque, &self.currents);
            }
            Phase::Torque if tr.phase_time >= cal.engagement_time => {
                Self::next_phase(tr, Phase::End, &self.currents);
            }
            Phase::End => return true,
            _ => {}
        }
        false
    }
}

#[cfg(test)]
mod tests;
