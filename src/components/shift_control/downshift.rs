//! Off-going-controlled shifts: power-on downshifts (kickdown) and, as their mirror image,
//! coast upshifts (fill, breakaway, inertia phase, handover and sync, end).

use super::*;

impl ShiftControl {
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
    pub(super) fn downshift(
        &mut self,
        tr: &mut Transition,
        fb: &Feedback,
        cal: &ShiftCalibration,
        h: f64,
    ) -> bool {
        let (off, on) = tr.swapped();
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
                if d < 0.0 && tr.source_at_inertia.is_none() {
                    tr.source_at_inertia = fb.source;
                }
                // The off-going pressure falls to just above what it must hold within the pulse,
                // the shortest the fill can be: the engine may run up as soon as it is filled.
                // Just above is `breakaway_margin` (0.05), not the torque phase's margin (0.2):
                // from there the breakaway ramp spent another 30–60 ms of a kickdown at the
                // torque rate with nothing moving yet.
                self.currents[n] = Self::fill_current(tr, cal, h);
                let ready = Self::current_for(fb, tr.from, off, t_ref, 1.0 + cal.breakaway_margin);
                self.currents[o] = ramp(tr.start_current[o], ready, tr.phase_time, tr.pulse_time);
                // The oncoming element is not needed before the input is synchronous: the
                // inertia phase starts with the end of the pulse, the fill completing during it.
                let pulse_over = tr.phase_time + 0.5 * h >= tr.pulse_time;
                if pulse_over || Self::fill_done(tr, fb, n, cal, h) {
                    tr.old_gear_output_acceleration = Some(tr.output_acceleration);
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
                let u = t_ref * (1.0 + cal.breakaway_margin)
                    - cal.downshift_torque_rate / r_from * since;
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
                // above the new synchronous speed (a coast upshift: lets the input fall to just
                // below it); the oncoming one waits at its kiss point.
                let duration = Self::release_time(fb, tr, cal, d);
                let x = tr.phase_time / duration;
                let target = w_from + (w_end - w_from) * smooth_step(x);
                let predicted = Self::predicted_speed(fb, tr, cal);
                // The error is also the input's run-on past the end: the demand can only come
                // back at `downshift_torque_rate`, so the element must start to take torque
                // back while the input still accelerates (decelerates, in a coast upshift).
                let ahead = Self::target_look_ahead(fb, tr, cal, smooth_step(x));
                let e = d * (predicted - target - ahead);
                let e = e.max(d * (fb.input_speed - w_end) + Self::run_on(fb, tr, cal, d));
                // The off-going element holds back what the input's inertia torque along the
                // trajectory (J times its acceleration, 1.5 Δω / T at the steepest point) does
                // not need.
                let inertia_torque = Self::inertia_torque(
                    cal.inertia_feedforward_downshift,
                    SMOOTH_STEP_PEAK_RATIO,
                    w_end - w_from,
                    duration,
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
                let limit = if d < 0.0 {
                    Self::coast_help_limit(fb, tr, cal, to_go, fade_rate)
                } else {
                    fade_rate * time_to_sync
                };
                let help = cal.pull_torque.min(limit).max(floor);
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
                // A kickdown asks the torque source (in a hybrid the MG) for
                // `downshift_assist_ratio` times the help the oncoming element gives beyond its
                // floor (its last demand below zero), as a negative torque reduction: the source
                // then raises the input with less of the vehicle's energy and the input gets
                // there sooner. While the off-going element slips the source's torque reaches
                // only the input, not the output. The request follows the help, which fades
                // before synchronous, so it is gone when the handover starts (what is left fades
                // there at the help's rate). (Kickdowns from 3000 rpm at 1/4 load: 2 -> 1
                // 1.082 -> 0.953 s, 4 -> 2 1.073 -> 0.953 s; ratio 1, 1.5, 2, 3: the map 469,
                // 469, 470, 469 of 480.) Three guards: a multiple of the help given, not of its
                // limit (what the element may give), since where the engine raises the input
                // alone no help is given, and an assist sized by the limit ran the input ahead
                // of its trajectory (6 -> 5 at 3/4 load from 1200 rpm: 0.78 -> 1.08 s); the floor
                // left out, which stays to synchronous and whose multiple the element then had to
                // take at the lock; and the request moving at most at the ratio times the help's
                // fade rate, and falling while the flare guard holds the input: on the Gearbox
                // rig, whose engine gets the request a step late, the assist and the speed
                // controller's demand swung against each other (40 N·m within 4 ms), and a 6 -> 5
                // at 30 N·m from 2000 rpm crept into synchronous with help left and locked
                // twice.
                //
                // It also asks for what the off-going element cannot let go of in time: the
                // speed controller's demand below its band (the torque hole opening at the rate
                // limit, or the help at its limit) while the input lags its trajectory. A
                // large speed step at a high load (2 -> 1 from 3000 rpm at 3/4 load: 277 rad/s,
                // the engine's 247 N·m alone) held the demand at the band's edge and the input
                // behind for half the phase; the MG's torque then reaches the input, and the
                // request goes as the input catches up (2 -> 1 at 1/2 and 3/4 load from
                // 3000 rpm: 1.049 -> 0.98 s, 1.105 -> 1.02 s).
                if d > 0.0 && cal.downshift_assist_ratio > 0.0 {
                    let cut_off = (lo - unclamped_demand(tr.integral, e, h, base, cal)).max(0.0);
                    let wanted = if flare > 0.0 {
                        0.0
                    } else {
                        (cal.downshift_assist_ratio * (-tr.last_demand - floor).max(0.0))
                            .max(cut_off)
                    };
                    let now = (-self.torque_reduction_request).max(0.0);
                    let step = cal.downshift_assist_ratio * fade_rate * h;
                    let assist = now + (wanted - now).max(-step).min(step);
                    self.torque_reduction_request = -assist;
                }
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
                    return self.end_phase(tr, fb, cal, h);
                }
                if above || tr.phase_time >= cal.inertia_phase_timeout {
                    // The integral carries on: clearing it here would step the off-going
                    // capacity (and the output torque) at the start of the handover.
                    Self::next_phase(tr, Phase::Torque, &self.currents);
                }
            }
            Phase::Torque => {
                if d > 0.0 {
                    self.fade_assist(tr, fb, cal, h);
                }
                // Handover, then synchronization. A kickdown hands over the input torque less the
                // inertia torque the input will need to keep pace with the new gear
                // ([`Self::pace_torque`]), and gives it back along the sync.
                let pace = if d > 0.0 {
                    Self::pace_torque(fb, tr, cal)
                } else {
                    0.0
                };
                let t_full = t_ref;
                let t_ref = t_ref - pace;
                // The ease only in power-on downshifts: in coast upshifts (d < 0) it measured
                // worse on the map (coast 1 -> 2 at 3/4 load 35.4 -> 39.0 m/s3, coast 4 -> 6 at
                // 1/4 load over 1.0 s).
                let ease = if d > 0.0 { HANDOVER_EASE_TIME } else { 0.0 };
                let (ramp_time, handover_time) = if d > 0.0 {
                    Self::stretched_handover(fb, tr, cal, ease)
                } else {
                    Self::downshift_handover(fb, tr, cal, ease)
                };
                let s = tr.phase_time - handover_time;
                if s <= 0.0 {
                    // The oncoming share rises at a constant rate, so that the output torque
                    // goes from the old gear's to the new gear's at `downshift_torque_rate`,
                    // the rate easing in and out at the ends (`HANDOVER_EASE_TIME`); the
                    // off-going element, speed-controlled, holds the input at the offset and
                    // carries what the oncoming one does not yet take.
                    let y = eased_ramp(tr.phase_time, ramp_time, ease);
                    self.currents[n] = Self::controlled_current(fb, tr.to, on, t_ref * y);
                    let ahead = Self::target_look_ahead(fb, tr, cal, 1.0);
                    let e = d * (Self::predicted_speed(fb, tr, cal) - w_end - ahead);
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
                    tr.offgoing_hold = u;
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
                    // The off-going element, which held the input at the offset to the end of
                    // the handover, lets go at `downshift_torque_rate` of output torque through
                    // the old gear instead of at once: what it still carried there (its speed
                    // controller's share beyond the feedforward) left the output in one step
                    // (coast 1 -> 2 at 3/4 load from 1200 rpm: a swing of 0.35 m/s² in 10 ms
                    // that rang the driveline at 25 Hz, 27 m/s³). The oncoming element's
                    // feedforward is the load it does not yet carry.
                    let fade = cal.downshift_torque_rate / Self::ratio_of(fb, tr.from) * h;
                    tr.offgoing_hold = (tr.offgoing_hold - fade).max(0.0);
                    let hold = tr.offgoing_hold;
                    let ahead = Self::target_look_ahead(fb, tr, cal, 1.0);
                    let e = d * (Self::predicted_speed(fb, tr, cal) - target - ahead);
                    // In a kickdown the element's load is the reference torque, or the input
                    // torque now where it has grown since (a hybrid controller moving torque
                    // from the MG to the engine in the middle of the shift: WLTC at 685 s, a
                    // 2 -> 1 begun at some 30 N·m of input torque reaches its lock at 114).
                    let t_full = if d > 0.0 {
                        t_full.max(fb.drive_torque)
                    } else {
                        t_full
                    };
                    let back = t_full - pace * (1.0 - smooth_step(s / cal.downshift_sync_time));
                    let ff = (back - hold).max(0.0);
                    // The speed controller adds to the feedforward (it decelerates the slip) but
                    // in a kickdown does not take the element below it: the slip, riding on the
                    // input's torsional swing, had the controller's demand swing with it down to
                    // the kiss point, and the slip closed late (kickdowns 20 to 50 ms longer:
                    // 2 -> 1 at 3/4 load from 2000 rpm 1.013 s, 0.990 with the floor) or the
                    // element locked in a trough of its capacity and slipped again.
                    let floor = if d > 0.0 { ff.min(2.0 * hi) } else { 0.0 };
                    let u = speed_control(&mut tr.integral, e, h, ff, floor, 2.0 * hi, cal);
                    self.currents[n] = Self::controlled_current(fb, tr.to, on, u);
                    self.currents[o] = if hold > 0.0 {
                        Self::controlled_current(fb, tr.from, off, hold)
                    } else {
                        0.0
                    };
                }
                // Locked: the end phase gives the oncoming element at once the capacity to carry
                // its share, so that it does not slip again.
                if fb.locked[n] || tr.phase_time >= cal.inertia_phase_timeout {
                    Self::next_phase(tr, Phase::End, &self.currents);
                }
            }
            Phase::End | Phase::None => return self.end_phase(tr, fb, cal, h),
        }
        false
    }

    /// The inertia torque [N·m] that a kickdown's handover leaves out of the oncoming
    /// element's share: `inertia_feedforward_downshift` times the rise of the input's
    /// acceleration from the old gear's (at the end of the fill pulse) to the new synchronous
    /// speed's now (`r_to` times the output's), within [0, t_ref/2]. The reference torque is
    /// the input torque measured in the old gear, net of the inertia torque of an input keeping
    /// pace with the vehicle there; in the new gear, with its larger ratio and the vehicle
    /// accelerating harder, the input needs more of it, and the locked element carries that
    /// much less. Handed the whole reference torque, the element took the difference from the
    /// input at the end of the handover: the slip closed within some 40 ms and the output
    /// torque rose on top of the ramp (kickdown 2 -> 1 at 3/4 load from 2000 rpm, the vehicle
    /// at 3 m/s2 in first: a bump of 0.45 m/s2, 11.9 m/s3; with it 8.5 m/s3 in 1.013 s instead of 0.977 s). The sync gives it back along its
    /// smooth step, so that the element locks with the whole reference torque's capacity: held
    /// at the reduced share to the lock, four of the map's kickdowns locked twice. (Map: 462 of
    /// 480 at 0.25 to 1.75 times the default 0.1 kg·m², one double lock at 4 times, the whole
    /// input side.)
    pub(super) fn pace_torque(fb: &Feedback, tr: &Transition, cal: &ShiftCalibration) -> f64 {
        let (r_from, r_to) = (Self::ratio_of(fb, tr.from), Self::ratio_of(fb, tr.to));
        let before = r_from * tr.old_gear_output_acceleration.unwrap_or(0.0);
        let rise = r_to * tr.output_acceleration - before;
        (cal.inertia_feedforward_downshift * rise)
            .min(0.5 * tr.reference_torque)
            .max(0.0)
    }

    /// A coast upshift's help limit [N·m]: the most help that, fading at `fade_rate` [N·m/s]
    /// from now, is gone when the input has covered `to_go` [rad/s] to synchronous, the input's
    /// deceleration falling with the help from its present value to what the load alone gives
    /// (T_in / J, J being `inertia_run_on_downshift`): then to_go = t (a_now + a_free) / 2 with
    /// t = help / fade_rate, taken at `COAST_HELP_SHARE` of it. Kickdowns keep the estimate at
    /// the present acceleration (help = fade_rate · to_go / a_now), which assumes the input
    /// arrives as fast as it goes now: the help it leaves, holding the acceleration up, fades at
    /// about half the rate, and its tail made the coast upshift from a high speed long (coast
    /// 1 -> 2 at zero load from 4800 rpm, 195 rad/s: the help fading at 3.5 m/s³ of the vehicle
    /// over 0.4 s, 1.141 s). At `COAST_HELP_SHARE` 0.8, 0.875, 0.95 and 1: the map 465, 466,
    /// 465, 463 of 480 (at 1 a coast 2 -> 4 at 1/4 load locks twice); in kickdowns too (0.75, 0.875)
    /// 464-465, the 2 -> 1 at 1/4 load from 1200 rpm 8.8 -> 10.9 m/s³.
    ///
    /// The help is to be gone short of synchronous by the input's stop distance: once it is,
    /// the load alone still decelerates the input at a_l = T_load / J ([`Self::coast_load`]),
    /// and the off-going element's demand, rising from zero to the load at
    /// `downshift_torque_rate` of output torque through the old gear (ȧ = rate / (r_from J)),
    /// lets it cover a_l² / (2 ȧ) more; the handover's own ramp over
    /// `downshift_torque_phase_time` (T) takes a_l T / 2 of that. Counted to synchronous, a
    /// high load arrived there decelerating and ran past it, and the off-going element's speed
    /// controller caught it in the handover (coast 1 -> 2 at 3/4 load from 4600 rpm: some
    /// 120 N·m of engine drag and regeneration, a stop distance of 36 rad/s, 21 after the
    /// handover's share, the input 7 rad/s past the offset: 12.5 -> 9.6 m/s³; from 3000 rpm
    /// 10.5 -> 9.4). Without the handover's share the light loads, whose help does most of the
    /// speed change, were late (coast 1 -> 2 at 1/4 and 1/2 load from 4700 rpm: 0.99 -> 1.04 s
    /// and 0.95 -> 1.03 s; with it 0.996 and 0.990 s).
    pub(super) fn coast_help_limit(
        fb: &Feedback,
        tr: &Transition,
        cal: &ShiftCalibration,
        to_go: f64,
        fade_rate: f64,
    ) -> f64 {
        let j = cal.inertia_run_on_downshift.max(1e-3);
        let a_now = (-Self::slip_acceleration(fb, tr)).max(1.0);
        let a_free = ((-fb.drive_torque).max(0.0) / j).min(a_now);
        let a_load = (Self::coast_load(fb, tr) / j).min(a_now);
        let rise = Self::offgoing_jerk(fb, tr, cal);
        let stop = (a_load * a_load / (2.0 * rise)
            - 0.5 * a_load * cal.downshift_torque_phase_time)
            .max(0.0);
        let to_go = (to_go - stop).max(0.0);
        COAST_HELP_SHARE * 2.0 * fade_rate * to_go / (a_now + a_free)
    }

    /// A coast upshift's load on the input [N·m]: the input torque measured when the shift
    /// began, plus what the sources' drag has grown by since, where the plant reports them (an
    /// MG at its power limit regenerates more as the input slows: coast 1 -> 2 at 3/4 load from
    /// 4600 rpm, 76 -> 98 N·m within the inertia phase).
    pub(super) fn coast_load(fb: &Feedback, tr: &Transition) -> f64 {
        let growth = match (fb.source, tr.source_at_inertia) {
            (Some(now), Some(start)) => {
                (start.torque - now.torque).clamp(-tr.measured_torque, tr.reference_torque)
            }
            _ => 0.0,
        };
        (tr.measured_torque + growth).max(0.0)
    }

    /// Duration of the off-going-controlled inertia phase's smooth step [s]:
    /// `inertia_phase_time`, or longer where the element's torque could not follow it. Along the
    /// smooth step the input's acceleration rises at most at 6 Δω / T², so the element's torque
    /// must change at J·6 Δω / T² (J the input-side inertia, `inertia_run_on_downshift`), and its
    /// demand moves at most at `downshift_torque_rate` of output torque through the old gear:
    /// T ≥ √(6 J Δω |r_from| / rate). Shorter, the controller sat at its rate band's edge and
    /// the input, lagging, overran the end (coast 1 -> 2 at 3/4 load from 1200 rpm on the
    /// default vehicle: 78 rad/s, 0.25 s against the 0.63 s the rate allows, the input 60 rpm
    /// past the new synchronous speed: 23.4 m/s³; with the off-going element's fade after the
    /// handover, 9.8 m/s³ in 0.96 s). Lengthened only as far as the shift still ends by
    /// `shift_time_target` from the demand, with the handover, the sync and the end to follow,
    /// and only where the load alone can decelerate the input along it (a light load needs the
    /// oncoming element's help at any length, and a longer trajectory only delayed its
    /// arrival: coast 2 -> 3 at 1/4 load from 3000 rpm, 7.0 -> 11.8 m/s³). Coast upshifts only
    /// (`d` < 0): kickdowns lengthened so measured 423 -> 422 of the map's 480, the 2 -> 1 at
    /// full load from 1200 and 2000 rpm taking 1.7 s.
    pub(super) fn release_time(
        fb: &Feedback,
        tr: &Transition,
        cal: &ShiftCalibration,
        d: f64,
    ) -> f64 {
        let plain = cal.inertia_phase_time;
        let j = cal.inertia_run_on_downshift;
        if d > 0.0 || j <= 0.0 {
            return plain;
        }
        let (w_from, w_to) = Self::synchronous(fb, tr);
        // The smooth step's acceleration rises at 6 Δω / T².
        let need = 6.0 * j * (w_to - w_from).abs() * Self::ratio_of(fb, tr.from);
        let rate_time = (need / cal.downshift_torque_rate).sqrt();
        let started = tr.time - tr.phase_time;
        let budget = cal.shift_time_target
            - started
            - cal.downshift_torque_phase_time
            - cal.downshift_sync_time
            - cal.end_time;
        let time = rate_time.min(budget);
        // The shortest smooth step the load alone can follow (its peak, 1.5 Δω / T, at T_in / J).
        let free =
            SMOOTH_STEP_PEAK_RATIO * j * (w_to - w_from).abs() / tr.measured_torque.max(1e-9);
        if free > time {
            return plain;
        }
        time.max(plain)
    }

    /// The speed [rad/s] the input still gains (in a coast upshift, `d` < 0: loses) on the new
    /// synchronous speed while its acceleration relative to it ([`Self::slip_acceleration`]:
    /// an input keeping pace with an accelerating vehicle does not run on) is brought back to
    /// zero, the off-going element's demand rising at
    /// `downshift_torque_rate` of output torque through the old gear: a²/(2·ȧ) with
    /// ȧ = rate / (r_from·J), J being `inertia_run_on_downshift` (0: none). A trajectory the
    /// input cannot follow (a large speed step at a high load, 2 -> 1 at high speed:
    /// 224 rad/s) leaves the controller at its band's lower edge, the input accelerating at
    /// full release: once the predicted speed reached the end, the rate-limited demand could
    /// no longer stop it, and the oncoming element caught it at some 500 rad/s² (57.5 m/s³ on
    /// the default vehicle). Taking the run-on as the speed error, the element takes torque
    /// back in time, near the time-optimal rise under the rate limit.
    ///
    /// In a coast upshift `a` counts at most the deceleration the load gives, T_in / J: beyond
    /// it the oncoming element helps, and its help fades on its own before synchronous. The
    /// whole deceleration taken as run-on held light loads back (coast 1 -> 2 at 1/4 load from
    /// 2000 rpm: 9.8 -> 14.9 m/s³); capped, the 3/4 and full load from 2000 rpm went from
    /// 21.1 and 28.8 m/s³ to 10.1 and 9.7. The load is the help limit's ([`Self::coast_load`]:
    /// with what the sources' drag has grown by since the shift began; with the load measured
    /// at the start alone, coast 1 -> 2 at full load from 4600 rpm peaked at 16.3 m/s³, with
    /// its growth 10.9).
    pub(super) fn run_on(fb: &Feedback, tr: &Transition, cal: &ShiftCalibration, d: f64) -> f64 {
        let free = Self::coast_load(fb, tr) / cal.inertia_run_on_downshift.max(1e-9);
        let a = (d * Self::slip_acceleration(fb, tr)).max(0.0);
        let a = if d < 0.0 { a.min(free) } else { a };
        if cal.inertia_run_on_downshift <= 0.0 || a == 0.0 {
            return 0.0;
        }
        a * a / (2.0 * Self::offgoing_jerk(fb, tr, cal))
    }

    /// How fast [rad/s³] the off-going element can take the input's acceleration away: its
    /// demand rises at `downshift_torque_rate` of output torque through the old gear, on the
    /// input-side inertia `inertia_run_on_downshift` (at least 1e-3 kg·m²).
    pub(super) fn offgoing_jerk(fb: &Feedback, tr: &Transition, cal: &ShiftCalibration) -> f64 {
        cal.downshift_torque_rate
            / (Self::ratio_of(fb, tr.from) * cal.inertia_run_on_downshift.max(1e-3))
    }

    /// The input's acceleration relative to the new synchronous speed [rad/s²] (both filtered
    /// over `ACCELERATION_FILTER`): what the run-on must bring to zero. (The input's own
    /// acceleration counted also the vehicle's: a kickdown at full load on a light vehicle, the
    /// Gearbox rig's 2 -> 1 at 300 N·m from 1200 rpm, held the input below its handover point
    /// by the run-on of an input that only kept pace with the synchronous speed, and the
    /// inertia phase ran to `shift.inertiaPhaseTimeout`: 1.67 s.)
    pub(super) fn slip_acceleration(fb: &Feedback, tr: &Transition) -> f64 {
        let r_to = tr.to.driving_index().map_or(0.0, |i| fb.ratios[i]);
        tr.input_acceleration - r_to * tr.output_acceleration
    }

    /// The band [lo, hi] of the speed controller's demand in this step of a power-on downshift:
    /// the given limits, narrowed to what `downshift_torque_rate` of output torque allows from
    /// the last demand (through the old gear for a positive demand, the new one for a negative).
    pub(super) fn rate_band(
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
    pub(super) fn downshift_handover(
        fb: &Feedback,
        tr: &Transition,
        cal: &ShiftCalibration,
        ease: f64,
    ) -> (f64, f64) {
        let ramp = Self::downshift_ramp_time(fb, tr, cal).max(cal.downshift_torque_phase_time);
        (ramp, ramp + ease.min(ramp))
    }

    /// A power-on downshift's handover ramp, (ramp, total) [s] as [`Self::downshift_handover`],
    /// lengthened up to `downshift_handover_stretch` times where the shift still ends by
    /// `shift_time_target` from the demand, the ease, the sync and the end included: a kickdown
    /// with time to spare hands over at a lower rate. At the full rate the ramp's jerk (some
    /// 8 m/s³ of the default vehicle) with the driveline's first mode on top peaked just past
    /// 10 m/s³ where the input had reached its new speed early (3 -> 2 at 1/2 and 3/4 load from
    /// 3000 rpm, 6 -> 4 at 3/4 load: 10.2 to 10.6 m/s³ in 0.80 to 0.85 s; at the default 1.1,
    /// 9.8 to 10.3 m/s³ in 0.81 to 0.86 s; at 1.3, 8.9 to 9.6 m/s³ in 0.85 to 0.89 s).
    ///
    /// The other way, a kickdown that would end after `shift_time_limit` shortens its ramp so
    /// that it ends by the limit, down to the ramp over `downshift_handover_boost` (and never
    /// below `downshift_torque_phase_time`): a trade of jerk for time only where the time is
    /// short. (The default vehicle's 2 -> 1 from 3000 rpm at 3/4 and full load: 1.02 -> 0.98 s
    /// and 1.04 -> 1.00 s; with the boost from the shift time target instead of the limit,
    /// kickdowns that end between 0.85 and 1.0 s anyway went rougher, 2 -> 1 at 3/4 load from
    /// 2000 rpm 9.2 -> 10.8 m/s³.) The handover's start is the phase's (it is constant through
    /// it).
    pub(super) fn stretched_handover(
        fb: &Feedback,
        tr: &Transition,
        cal: &ShiftCalibration,
        ease: f64,
    ) -> (f64, f64) {
        let (ramp, total) = Self::downshift_handover(fb, tr, cal, ease);
        let started = tr.time - tr.phase_time;
        let after = (total - ramp) + cal.downshift_sync_time + cal.end_time;
        let budget = cal.shift_time_target - started - after;
        let limit = cal.shift_time_limit - started - after;
        let fitted = if limit < ramp {
            let boosted = ramp / cal.downshift_handover_boost.max(1.0);
            limit
                .max(boosted)
                .max(cal.downshift_torque_phase_time.min(ramp))
        } else {
            budget.clamp(ramp, ramp * cal.downshift_handover_stretch.max(1.0))
        };
        (fitted, total + fitted - ramp)
    }

    /// The time the handover's torque step takes at `downshift_torque_rate` of output torque
    /// (the output torque going from the off-going element's share at the end of the inertia
    /// phase to the new gear's, t_ref·|r_to|).
    pub(super) fn downshift_ramp_time(
        fb: &Feedback,
        tr: &Transition,
        cal: &ShiftCalibration,
    ) -> f64 {
        let r = |g: Gear| Self::ratio_of(fb, g);
        let start = if tr.last_demand >= 0.0 {
            tr.last_demand * r(tr.from)
        } else {
            tr.last_demand * r(tr.to)
        };
        let step = (tr.reference_torque * r(tr.to) - start).abs();
        step / cal.downshift_torque_rate
    }
}
