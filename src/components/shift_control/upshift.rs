//! Oncoming-controlled shifts: power-on and power-off upshifts and coast downshifts (fill,
//! torque phase, inertia phase along the trapezoidal trajectory, end).

use super::*;

impl ShiftControl {
    pub(super) fn upshift(
        &mut self,
        tr: &mut Transition,
        fb: &Feedback,
        cal: &ShiftCalibration,
        h: f64,
    ) -> bool {
        let (off, on) = tr.swapped();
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
                let load = Self::oncoming_load(tr);
                let carried = load * (1.0 + cal.torque_margin);
                // A coast downshift hands over exactly the load: the margin rises and falls
                // again along the handover (at most a quarter of it, half-way), so that the
                // oncoming element carries the load and no more when the off-going one is gone.
                // With the whole margin at the end, the excess began pulling the input up at
                // once, while the inertia phase's trajectory starts with no acceleration: the
                // speed controller took the excess back within some 20 ms, a swing of the
                // braking torque at the wheels (coast 2 -> 1 at 3/4 load from 2000 rpm:
                // 13.1 -> 11.2 m/s³). In a coast downshift an element short of the load only
                // lets the input lag its trajectory, which the controller makes up; in an
                // upshift the input would flare, so there the margin stays to the end.
                let oncoming = if tr.from.number() > tr.to.number() {
                    load * y * (1.0 + cal.torque_margin * (1.0 - y))
                } else {
                    carried * y
                };
                // A power-off upshift (the input torque within `power_on_threshold` of zero)
                // has no load to hand over: the oncoming element waits at its kiss point while
                // the off-going one lets go, and the inertia phase's feedforward brings in the
                // inertia torque from zero. Raised to the reference torque (at least
                // `min_reference_torque`, all of it excess at zero load) or held at its fill
                // current, it started the speed change as a step within the torque phase
                // (power-on 1 -> 2 at zero net engine torque, low speed: 20.7 m/s3).
                let light = !tr.power_on && tr.from.number() < tr.to.number();
                // A coast downshift's oncoming element goes to the current of its share from the
                // start of the handover, never below its kiss point but not held at the
                // fill-hold current either: landed on the plates, the fill-hold pressure gave
                // some elements tens of N·m against a load of a few, which pulled the input up
                // as the off-going capacity went (4 -> 3 at zero load from 1200 rpm: 40 N·m at
                // the input within 20 ms of the handover's end, 12.1 -> 4.1 m/s³). Upshifts keep
                // the fill current as a floor: their share there rises from the whole load.
                let coast_down = tr.from.number() > tr.to.number();
                self.currents[n] = if light {
                    Self::controlled_current(fb, tr.to, on, 0.0)
                } else if coast_down {
                    Self::controlled_current(fb, tr.to, on, oncoming)
                } else {
                    Self::controlled_current(fb, tr.to, on, oncoming).max(tr.start_current[n])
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
                if tr.source_at_inertia.is_none() {
                    tr.source_at_inertia = fb.source;
                }
                let offset = *tr
                    .trajectory_offset
                    .get_or_insert(Self::predicted_speed(fb, tr, cal) - w_from);
                let target = w_from + (w_to - w_from) * pos + offset * (1.0 - pos)
                    - dir * cal.sync_speed_tolerance * smooth_step(past_end);
                let ahead = Self::target_look_ahead(fb, tr, cal, pos.clamp(0.0, 1.0));
                let e = dir * (Self::predicted_speed(fb, tr, cal) - target - ahead);
                // A power-on upshift asks the engine for a torque reduction (the spec's fraction
                // of the reference torque, held through the phase); a coast shift has no engine
                // torque to reduce (a coast downshift asks for a torque increase instead, below).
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
                // where the drag helps. In an upshift it starts from the torque phase's margin,
                // which fades along the trajectory rather than stepping off; a coast downshift's
                // handover ended at the load itself (above).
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
                let fade = if dir > 0.0 { 1.0 - pos } else { 0.0 };
                // The reduction counts as far as the torque source has delivered it: asked for
                // at the start of the phase, it arrives with the engine's torque response (and,
                // through a master, a communication step later). Taken off the oncoming
                // capacity at once, it let the input run up for the first 20–30 ms and rang the
                // driveline at 25 Hz (power-on 1 -> 2 at 3/4 load from 2300 rpm: 15.8 m/s³;
                // counted as delivered, 11.1). Where the plant reports the source's torque (the
                // HybridVehicle with K0 closed) the control reads it, as a transmission
                // controller reads the engine's actual torque on the vehicle bus; elsewhere it
                // takes the whole reduction at once, as before.
                let achieved = match (fb.source, tr.source_at_inertia) {
                    (Some(now), Some(start)) => (start.torque - now.torque).clamp(0.0, reduction),
                    _ => reduction,
                };
                let carried = load * (1.0 + cal.torque_margin * (fade + regrow)) - achieved;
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
                // A coast downshift asks the torque source (in a hybrid the MG) for the inertia
                // torque of `inertia_coast_downshift_assist` along the trajectory, as a negative
                // torque reduction: then the source, not the vehicle through the oncoming
                // element, pulls the input up, and the braking torque at the wheels hardly rises
                // in the inertia phase. Pulled by the element alone, a coast downshift into a low
                // gear at a high regenerative load drove the rear tyres past their grip (2 -> 1
                // at 3/4 load from 2000 rpm: 7.1 kN against the 6.4 kN they slide at, 45.8 m/s³
                // as they broke away; assisted with 0.25 kg·m², 13.1 m/s³).
                let assist = if dir < 0.0 {
                    Self::inertia_torque(
                        cal.inertia_coast_downshift_assist,
                        speed_trajectory::PEAK_RATIO,
                        w_to - w_from,
                        duration,
                        rate,
                    )
                } else {
                    0.0
                };
                // The element's inertia feedforward keeps the share of the input-side inertia
                // (`inertia_run_on_downshift`) the source does not take. Kept whole, it
                // over-drove the element, the controller's integral took it back, and as the
                // assist faded at the trajectory's end the integral lagged: the input sagged
                // below its target and the element caught it at the lock (HybridVehicle on the
                // WLTC with the reference controller: 7 of 135 transitions locked twice). Taken
                // off whole (the assist, not the share), the map fell from 423 to 415 of 480.
                let share = if dir < 0.0 && cal.inertia_run_on_downshift > 0.0 {
                    (1.0 - cal.inertia_coast_downshift_assist / cal.inertia_run_on_downshift)
                        .clamp(0.0, 1.0)
                } else {
                    1.0
                };
                // A coast downshift's element pulls the input up against the sources' torque as
                // it is, not as it was asked: where they give more than asked since the phase
                // began (an MG at its power limit, which at the new gear's higher speed cannot
                // regenerate as much as before, once the assist fades) the element pulls less,
                // where they give less (an assist the MG cannot deliver) more. Left to the speed
                // controller, the integral lagged the missing torque and the element caught an
                // input still accelerating at the lock (coast 4 -> 2 at 3/4 load from 3000 rpm:
                // the MG, regenerating 103 N·m before the shift, gives 69 after it: 12.9 ->
                // 9.3 m/s³). Only the change of the shortfall counts: the HCU's own changes
                // of its request (its regeneration following the driver's pedal) stay the
                // speed controller's, as before; the load measured at the start already has
                // what the sources gave then.
                let shortfall = match (dir < 0.0, fb.source, tr.source_at_inertia) {
                    (true, Some(now), Some(start)) => {
                        (now.shortfall - start.shortfall).max(-t_ref).min(t_ref)
                    }
                    _ => 0.0,
                };
                let base =
                    carried + reduction * rate + share * inertia_torque.max(margin) + shortfall;
                // The cap never holds the element below its own feedforward (with the phase's
                // margin on it for the controller): a large speed step at a light load (power-on
                // 2 -> 4 at zero load from 5500 rpm: 264 rad/s, some 190 N·m of inertia torque
                // on the trajectory's flat) sat at `pull_torque` (180 N·m), the input lagged its
                // trajectory and locked past its end, 1.003 s; with the cap above it, 0.904 s.
                let hi = (2.0 * t_ref * (1.0 + cal.inertia_phase_margin))
                    .max(cal.pull_torque)
                    .max((1.0 + cal.inertia_phase_margin) * base);
                // Once the trajectory is over, an integral that an undershoot drove negative
                // would hold the input off synchronous: the controller starts again from the
                // feedforward.
                if x >= 1.0 {
                    tr.integral = tr.integral.max(0.0);
                }
                // From half-way along the trajectory a power-on upshift's element carries at
                // least the input torque the sources give now (the reference torque less the
                // reduction delivered): below it the input runs up again. An input that reached
                // the new synchronous speed's region ahead of its trajectory had the controller
                // take the capacity below the load to let it wait, the engine ran it up again,
                // and the capacity came back with the input's run-up (power-on 3 -> 4 at 3/4 load
                // from 1200 rpm: 1.6 rad/s above synchronous, up by 3.3 rad/s, 10.8 -> 6.3 m/s³;
                // at full load 18.9 -> 8.1; 3 -> 4 at full load from 2000 rpm 17.8 -> 6.1). The
                // element then holds the input's speed while the trajectory catches up. Where the
                // plant reports the sources' torque and it is less (a hybrid controller lowering
                // its request in the middle of the shift), the floor is that: held at the
                // reference torque less the reduction, the element pulled such an input down
                // hard (WLTC 1 -> 2 at 21.5 s and 401.1 s: 10.2 -> 14.9 and 13.4 -> 17.9 m/s³).
                // From the start of the phase the floor also held the controller's first dip
                // against the driveline's swing as the reduction begins (1 -> 2 at 3/4 load from
                // 1200 rpm: 11.1 -> 15.3 m/s³; at 0.9 of the torque 12.9).
                let floor = if tr.power_on && dir > 0.0 && pos >= 0.5 {
                    let now = fb.source.map_or(f64::INFINITY, |s| s.torque);
                    (load - achieved).min(now).max(0.0).min(hi)
                } else {
                    0.0
                };
                let mut u = speed_control(&mut tr.integral, e, h, base, floor, hi, cal);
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
                self.torque_reduction_request = reduction - assist;
                if fb.locked[n] || tr.phase_time >= cal.inertia_phase_timeout {
                    // A reduction ends at the lock (the engine's torque response makes a ramp of
                    // it); an assist fades in the end phase (below).
                    self.torque_reduction_request = self.torque_reduction_request.min(0.0);
                    Self::next_phase(tr, Phase::End, &self.currents);
                }
            }
            Phase::End | Phase::None => return self.end_phase(tr, fb, cal, h),
        }
        false
    }
}
