//! Unit tests of the shift control.

use super::*;

fn calibration() -> ShiftCalibration {
    ShiftCalibration {
        hold_current: 1.0,
        fill_pulse_current: 1.0,
        fill_pulse_time: 0.035,
        fill_hold_current: 0.17,
        fill_hold_time: 0.08,
        torque_phase_time: 0.2,
        engagement_time: 0.2,
        torque_margin: 0.2,
        breakaway_margin: 0.05,
        downshift_handover_stretch: 1.0,
        downshift_handover_boost: 1.0,
        downshift_assist_ratio: 0.0,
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
        shift_time_limit: 0.95,
        inertia_run_on_downshift: 0.0,
        inertia_coast_downshift_assist: 0.0,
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

/// The torque sources' report of `torque` [N·m], nothing short of what was asked.
fn report(torque: f64) -> SourceReport {
    SourceReport {
        torque,
        shortfall: 0.0,
    }
}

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
        source: None,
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
        source_at_inertia: None,
        old_gear_output_acceleration: None,
        power_on: true,
        filled: true,
        broke_away: true,
        min_pressure: f64::INFINITY,
        integral: 0.0,
        last_input_speed: 0.0,
        input_acceleration: 0.0,
        last_output_speed: 100.0,
        output_acceleration: 0.0,
        last_demand: last,
        offgoing_hold: 0.0,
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
fn a_restored_swap_without_one_of_its_elements_is_refused() {
    let cal = calibration();
    let mut c = ShiftControl::new(Gear::Forward(2), &cal);
    c.transition = Some(kickdown(0.0));
    assert!(c.check_restored().is_ok());
    let mut bad = c.clone();
    bad.transition.as_mut().unwrap().oncoming = None;
    assert!(bad.check_restored().unwrap_err().contains("swap"));
    let mut bad = c;
    bad.transition.as_mut().unwrap().offgoing = None;
    assert!(bad.check_restored().unwrap_err().contains("swap"));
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
    let step = 100.0 * (ShiftControl::ratio_of(&fb, tr.to) - ShiftControl::ratio_of(&fb, tr.from));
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

#[test]
fn a_kickdown_with_time_to_spare_stretches_its_handover_within_the_shift_time_target() {
    // Nothing carried: the plain ramp is 353 N·m at 1600 N·m/s, 0.221 s, plus the ease.
    let (maps, factors) = (maps(), [[1.0; 5]; 7]);
    let fb = feedback(&maps, &factors, 1e5, 214.0);
    let mut cal = calibration();
    let mut tr = kickdown(0.0);
    let (ramp, total) = ShiftControl::downshift_handover(&fb, &tr, &cal, HANDOVER_EASE_TIME);
    // Stretch 1: the plain ramp, wherever the handover starts.
    cal.downshift_handover_stretch = 1.0;
    assert_eq!(
        ShiftControl::stretched_handover(&fb, &tr, &cal, HANDOVER_EASE_TIME),
        (ramp, total)
    );
    cal.downshift_handover_stretch = 1.3;
    let after = HANDOVER_EASE_TIME + cal.downshift_sync_time + cal.end_time;
    let ends = |tr: &Transition, r: f64| (tr.time - tr.phase_time) + r + after;
    // Started at the demand: the whole stretch (the shift still ends before the target).
    let (long, long_total) = ShiftControl::stretched_handover(&fb, &tr, &cal, HANDOVER_EASE_TIME);
    assert!((long - 1.3 * ramp).abs() < 1e-12, "{long} vs {ramp}");
    assert!((long_total - total - 0.3 * ramp).abs() < 1e-12);
    assert!(ends(&tr, long) < cal.shift_time_target);
    // Started later: as long as still ends at the target.
    tr.time = cal.shift_time_target - after - 1.1 * ramp;
    let (mid, _) = ShiftControl::stretched_handover(&fb, &tr, &cal, HANDOVER_EASE_TIME);
    assert!((mid - 1.1 * ramp).abs() < 1e-9, "{mid} vs {ramp}");
    assert!((ends(&tr, mid) - cal.shift_time_target).abs() < 1e-9);
    // Too late for the plain ramp: never shorter than it (the rate stays the limit).
    tr.time = cal.shift_time_target;
    let (late, _) = ShiftControl::stretched_handover(&fb, &tr, &cal, HANDOVER_EASE_TIME);
    assert_eq!(late, ramp);
}

#[test]
fn a_kickdown_short_of_time_raises_its_handover_rate_to_end_by_the_limit() {
    // The plain ramp 0.221 s (353 N·m at 1600 N·m/s) with its ease, the sync and the end after
    // it. Ending by the limit with time to spare: the plain ramp (no stretch). A little late:
    // the ramp that ends the shift at the limit. Far too late: the ramp over the boost, and
    // never below downshiftTorquePhaseTime; boost 1: always the plain ramp.
    let (maps, factors) = (maps(), [[1.0; 5]; 7]);
    let fb = feedback(&maps, &factors, 1e5, 214.0);
    let mut cal = ShiftCalibration {
        downshift_handover_boost: 1.25,
        ..calibration()
    };
    let mut tr = kickdown(0.0);
    let (ramp, total) = ShiftControl::downshift_handover(&fb, &tr, &cal, HANDOVER_EASE_TIME);
    let after = HANDOVER_EASE_TIME + cal.downshift_sync_time + cal.end_time;
    let handover = |tr: &Transition, cal: &ShiftCalibration| {
        ShiftControl::stretched_handover(&fb, tr, cal, HANDOVER_EASE_TIME)
    };
    tr.time = cal.shift_time_limit - after - 1.01 * ramp;
    assert_eq!(handover(&tr, &cal), (ramp, total));
    tr.time = cal.shift_time_limit - after - 0.9 * ramp;
    let (short, short_total) = handover(&tr, &cal);
    assert!((short - 0.9 * ramp).abs() < 1e-9, "{short} vs {ramp}");
    assert!((short_total - (total - 0.1 * ramp)).abs() < 1e-9);
    assert!((tr.time + short + after - cal.shift_time_limit).abs() < 1e-9);
    tr.time = cal.shift_time_limit;
    let (boosted, _) = handover(&tr, &cal);
    assert!((boosted - ramp / 1.25).abs() < 1e-12, "{boosted} vs {ramp}");
    cal.downshift_handover_boost = 5.0;
    assert_eq!(handover(&tr, &cal).0, cal.downshift_torque_phase_time);
    cal.downshift_handover_boost = 1.0;
    assert_eq!(handover(&tr, &cal), (ramp, total));
}

#[test]
fn a_kickdown_asks_the_source_for_the_release_its_rate_band_cuts_off() {
    // Inertia phase, 0.1 s into a 0.25 s trajectory from 214 to 356 rad/s, the off-going
    // element's last demand its whole load (100 N.m, no help given): with the input still at
    // 214 rad/s the speed controller wants far less than the band its rate limit leaves (one
    // rate step below the last demand), and the source is asked for the difference: the
    // request rises by one step of the assist ratio times the help's rate. An input ahead of
    // its trajectory (below the flare guard) asks for nothing, nor does an assist ratio of 0.
    let (maps, factors) = (maps(), [[1.0; 5]; 7]);
    let cal = ShiftCalibration {
        downshift_assist_ratio: 1.5,
        ..calibration()
    };
    let step = 1.5 * cal.downshift_torque_rate / RATIOS[0] * 1e-3;
    let request = |w_in: f64, cal: &ShiftCalibration| {
        let fb = feedback(&maps, &factors, 1e5, w_in);
        let mut tr = kickdown(100.0);
        tr.phase_time = 0.1;
        let mut c = ShiftControl::new(Gear::Forward(2), cal);
        c.downshift(&mut tr, &fb, cal, 1e-3);
        c.torque_reduction_request
    };
    let r = request(214.0, &cal);
    assert!((r + step).abs() < 1e-9, "lagging: one step asked, {r}");
    assert_eq!(request(340.0, &cal), 0.0, "ahead: nothing asked");
    let off = ShiftCalibration {
        downshift_assist_ratio: 0.0,
        ..cal.clone()
    };
    assert_eq!(request(214.0, &off), 0.0, "ratio 0: nothing asked");
}

#[test]
fn a_kickdowns_handover_leaves_out_the_inertia_torque_of_the_input_keeping_pace() {
    // Pace torque: inertiaFeedforwardDownshift times the rise of the input's acceleration from
    // the old gear's to the new synchronous speed's, within [0, t_ref/2].
    let (maps, factors) = (maps(), [[1.0; 5]; 7]);
    let fb = feedback(&maps, &factors, 1e5, 150.0);
    let cal = ShiftCalibration {
        inertia_feedforward_downshift: 0.1,
        ..calibration()
    };
    let j = cal.inertia_feedforward_downshift;
    let pace = |before: Option<f64>, now: f64| {
        let mut tr = kickdown(0.0);
        tr.old_gear_output_acceleration = before;
        tr.output_acceleration = now;
        ShiftControl::pace_torque(&fb, &tr, &cal)
    };
    let (r_from, r_to) = (RATIOS[1], RATIOS[0]);
    let expected = j * (r_to * 40.0 - r_from * 30.0);
    assert!((pace(Some(30.0), 40.0) - expected).abs() < 1e-9);
    assert!((pace(None, 40.0) - j * r_to * 40.0).abs() < 1e-9);
    assert_eq!(
        pace(Some(30.0), 10.0),
        0.0,
        "a slower new gear leaves nothing out"
    );
    assert_eq!(pace(Some(0.0), 1e6), 0.5 * kickdown(0.0).reference_torque);
}

#[test]
fn a_kickdowns_off_going_element_ends_the_fill_pulse_at_the_breakaway_margin() {
    // Power-on 2 -> 1 (off-going B1) at the end of its fill pulse: the off-going current is the
    // one that carries the load `shift.breakawayMargin` above it (torque factors 1), whatever
    // the torque phase's margin.
    let (maps, factors) = (maps(), [[1.0; 5]; 7]);
    let fb = feedback(&maps, &factors, 1e5, 150.0);
    let offgoing_current = |margin: f64| {
        let mut cal = calibration();
        cal.breakaway_margin = margin;
        cal.torque_margin = 0.2;
        let mut tr = kickdown(0.0);
        tr.phase = Phase::Fill;
        tr.start_current = [cal.hold_current; 5];
        tr.phase_time = tr.pulse_time;
        let mut c = ShiftControl::new(Gear::Forward(2), &cal);
        c.downshift(&mut tr, &fb, &cal, 1e-3);
        c.currents[Element::B1.index()]
    };
    let b1 = &maps[Element::B1.index()];
    for margin in [0.0, 0.05, 0.2] {
        let expected = b1.current_for(100.0 * (1.0 + margin));
        let got = offgoing_current(margin);
        assert!(
            (got - expected).abs() < 1e-12,
            "margin {margin}: {got} vs {expected}"
        );
    }
    assert!(offgoing_current(0.05) < offgoing_current(0.2));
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
fn a_coast_downshift_asks_for_the_assist_inertias_torque_along_its_trajectory() {
    // Coast 3 -> 2 (off-going C3, oncoming B1) halfway through its inertia phase: the gearbox
    // asks for J_assist x the trajectory's acceleration as a torque increase (a negative
    // reduction); a power-on upshift asks for its reduction only, whatever J_assist.
    let (maps, factors) = (maps(), [[1.0; 5]; 7]);
    let fb = feedback(&maps, &factors, 1e5, 150.0);
    let mut cal = calibration();
    cal.inertia_coast_downshift_assist = 0.25;
    let mut tr = upshift_2_3(Phase::Inertia);
    (tr.from, tr.to) = (Gear::Forward(3), Gear::Forward(2));
    (tr.offgoing, tr.oncoming, tr.power_on) = (Some(Element::C3), Some(Element::B1), false);
    let duration = ShiftControl::trajectory_time(&fb, &tr, &cal);
    tr.phase_time = 0.5 * duration;
    let (_, rate) = speed_trajectory::eased(tr.phase_time, duration, cal.inertia_phase_ease_time);
    let dw = (RATIOS[1] - RATIOS[2]) * 100.0;
    let expected = 0.25 * speed_trajectory::PEAK_RATIO * dw / duration * rate;
    let mut c = ShiftControl::new(Gear::Forward(3), &cal);
    c.upshift(&mut tr.clone(), &fb, &cal, 1e-3);
    assert!(rate > 0.99, "{rate}");
    assert!(
        (c.torque_reduction_request + expected).abs() < 1e-9,
        "{} vs -{expected}",
        c.torque_reduction_request
    );
    cal.inertia_coast_downshift_assist = 0.0;
    c.upshift(&mut tr.clone(), &fb, &cal, 1e-3);
    assert_eq!(c.torque_reduction_request, 0.0);
    cal.inertia_coast_downshift_assist = 0.25;
    let mut up = upshift_2_3(Phase::Inertia);
    up.phase_time = 0.1;
    c.upshift(&mut up, &fb, &cal, 1e-3);
    let reduction = cal.torque_reduction_fraction * up.reference_torque;
    assert!((c.torque_reduction_request - reduction).abs() < 1e-9);
}

#[test]
fn an_upshifts_oncoming_feedforward_takes_off_the_reduction_as_far_as_the_source_delivered_it() {
    // Power-on 2 -> 3 in the first step of its inertia phase (the trajectory still flat, the
    // integral empty). Where the plant reports its source's torque, the oncoming element carries
    // what the source still gives: nothing of the reduction is off before the source's torque
    // falls, all of it once the source has fallen by it. Without the report it takes the whole
    // reduction at once.
    let (maps, factors) = (maps(), [[1.0; 5]; 7]);
    let cal = calibration();
    let reduction = cal.torque_reduction_fraction * 100.0;
    assert!(reduction > 1.0, "{reduction}");
    let oncoming_current = |source: Option<f64>, at_start: Option<f64>| {
        let mut fb = feedback(&maps, &factors, 1e5, 150.0);
        fb.source = source.map(report);
        let mut tr = upshift_2_3(Phase::Inertia);
        tr.phase_time = 1e-3;
        tr.source_at_inertia = at_start.map(report);
        let mut c = ShiftControl::new(Gear::Forward(2), &cal);
        c.upshift(&mut tr, &fb, &cal, 1e-3);
        (
            c.currents[Element::C3.index()],
            tr.source_at_inertia.map(|s| s.torque),
        )
    };
    let (unknown, kept) = oncoming_current(None, None);
    assert_eq!(kept, None);
    let (not_yet, kept) = oncoming_current(Some(100.0), None);
    assert_eq!(
        kept,
        Some(100.0),
        "the source's torque at the phase start is kept"
    );
    let (delivered, _) = oncoming_current(Some(100.0 - reduction), Some(100.0));
    let (more, _) = oncoming_current(Some(100.0 - 2.0 * reduction), Some(100.0));
    assert!(not_yet > unknown + 1e-6, "{not_yet} vs {unknown}");
    assert!(
        (delivered - unknown).abs() < 1e-12,
        "{delivered} vs {unknown}"
    );
    assert!(
        (more - unknown).abs() < 1e-12,
        "counted at most the reduction: {more}"
    );
}

/// A coast 3 -> 2 downshift (off-going C3, oncoming B1) in `phase`.
fn coast_3_2(phase: Phase) -> Transition {
    let mut tr = upshift_2_3(phase);
    (tr.from, tr.to) = (Gear::Forward(3), Gear::Forward(2));
    (tr.offgoing, tr.oncoming, tr.power_on) = (Some(Element::C3), Some(Element::B1), false);
    tr
}

#[test]
fn a_coast_downshifts_oncoming_feedforward_follows_the_change_of_the_sources_shortfall() {
    // First step of a coast 3 -> 2's inertia phase: the sources giving 20 N·m more than asked
    // since the phase began (an MG at its power limit) take 20 N·m off the oncoming element's
    // feedforward, 20 N·m less add it; a shortfall there already at the start changes nothing,
    // nor does one in an upshift. (Test maps: 1000 N·m per A above 0.15 A, torque factor 1.)
    let (maps, factors) = (maps(), [[1.0; 5]; 7]);
    let cal = calibration();
    let current = |mut tr: Transition, at_start: f64, now: f64| {
        let mut fb = feedback(&maps, &factors, 1e5, 150.0);
        let report = |shortfall| SourceReport {
            torque: -50.0,
            shortfall,
        };
        fb.source = Some(report(now));
        tr.phase_time = 1e-3;
        tr.source_at_inertia = Some(report(at_start));
        let on = tr.oncoming.unwrap();
        let mut c = ShiftControl::new(tr.from, &cal);
        c.upshift(&mut tr, &fb, &cal, 1e-3);
        c.currents[on.index()]
    };
    let coast = || coast_3_2(Phase::Inertia);
    let none = current(coast(), 0.0, 0.0);
    let more = current(coast(), 0.0, -20.0);
    let less = current(coast(), 0.0, 20.0);
    let standing = current(coast(), 30.0, 30.0);
    assert!((none - more - 0.020).abs() < 1e-9, "{none} vs {more}");
    assert!((less - none - 0.020).abs() < 1e-9, "{less} vs {none}");
    assert!((standing - none).abs() < 1e-12, "{standing} vs {none}");
    let up = || upshift_2_3(Phase::Inertia);
    assert_eq!(current(up(), 0.0, -20.0), current(up(), 0.0, 0.0));
}

#[test]
fn a_coast_downshifts_handover_ends_at_the_load_itself() {
    // The oncoming element's share of the load rises with the margin at most a quarter of it
    // (half-way) and carries exactly the load at the end; an upshift ends with the whole
    // margin.
    let (cal, maps, factors) = (calibration(), maps(), [[1.0; 5]; 7]);
    let fb = feedback(&maps, &factors, 1e5, 150.0);
    let oncoming_at = |mut tr: Transition, y: f64| {
        let tp = ShiftControl::torque_phase_time(&fb, &tr, &cal);
        tr.phase_time = y * tp;
        let on = tr.oncoming.unwrap();
        let mut c = ShiftControl::new(tr.from, &cal);
        c.upshift(&mut tr, &fb, &cal, 1e-3);
        (c.currents[on.index()], tr.to, on)
    };
    let load = kickdown(0.0).measured_torque;
    let m = cal.torque_margin;
    for (y, share) in [(0.5, 0.5 * (1.0 + 0.5 * m)), (1.0, 1.0)] {
        let (current, to, on) = oncoming_at(coast_3_2(Phase::Torque), y);
        let expected = ShiftControl::controlled_current(&fb, to, on, load * share);
        assert!(
            (current - expected).abs() < 1e-12,
            "y {y}: {current} vs {expected}"
        );
    }
    let up = upshift_2_3(Phase::Torque);
    let t_ref = up.reference_torque;
    let (current, to, on) = oncoming_at(up, 1.0);
    let expected = ShiftControl::controlled_current(&fb, to, on, t_ref * (1.0 + m));
    assert!(
        (current - expected).abs() < 1e-12,
        "upshift: {current} vs {expected}"
    );
}

#[test]
fn a_light_coast_downshifts_oncoming_element_leaves_the_fill_hold_current_for_its_share() {
    // At a load of a few N·m the oncoming element goes from the handover's start to the current
    // of its share (at least its kiss point), below the fill-hold current it started from; an
    // upshift keeps its start current as the floor.
    let (cal, maps, factors) = (calibration(), maps(), [[1.0; 5]; 7]);
    let fb = feedback(&maps, &factors, 1e5, 150.0);
    let fill_hold = cal.fill_hold_current;
    let current_at = |mut tr: Transition, y: f64| {
        let tp = ShiftControl::torque_phase_time(&fb, &tr, &cal);
        tr.phase_time = y * tp;
        let on = tr.oncoming.unwrap();
        tr.start_current[on.index()] = fill_hold;
        let mut c = ShiftControl::new(tr.from, &cal);
        c.upshift(&mut tr, &fb, &cal, 1e-3);
        (c.currents[on.index()], tr.to, on)
    };
    let mut coast = coast_3_2(Phase::Torque);
    coast.measured_torque = 2.0;
    let kiss = maps[coast.oncoming.unwrap().index()].kiss_current();
    assert!(
        fill_hold > kiss,
        "the test needs a fill-hold current above the kiss point"
    );
    for y in [0.1, 0.5, 1.0] {
        let (current, to, on) = current_at(coast.clone(), y);
        let share = 2.0 * y * (1.0 + cal.torque_margin * (1.0 - y));
        let expected = ShiftControl::controlled_current(&fb, to, on, share);
        assert!(
            (current - expected).abs() < 1e-12 && current < fill_hold,
            "y {y}: {current} vs {expected} (fill hold {fill_hold})"
        );
    }
    let mut up = upshift_2_3(Phase::Torque);
    up.reference_torque = 2.0;
    let (current, _, _) = current_at(up, 0.1);
    assert_eq!(current, fill_hold);
}

#[test]
fn a_reduction_ends_at_the_lock_and_an_assist_fades_at_the_torque_rate() {
    let (maps, factors) = (maps(), [[1.0; 5]; 7]);
    let mut cal = calibration();
    cal.inertia_coast_downshift_assist = 0.25;
    // Locked half-way through the inertia phase: the power-on upshift's reduction ends at once,
    // the coast downshift's assist is still asked for in the end phase's first step.
    let lock = |mut tr: Transition| {
        let mut fb = feedback(&maps, &factors, 1e5, 150.0);
        fb.locked[tr.oncoming.unwrap().index()] = true;
        tr.phase_time = 0.5 * ShiftControl::trajectory_time(&fb, &tr, &cal);
        let mut c = ShiftControl::new(tr.from, &cal);
        c.upshift(&mut tr, &fb, &cal, 1e-3);
        assert_eq!(tr.phase, Phase::End);
        c.torque_reduction_request
    };
    assert_eq!(lock(upshift_2_3(Phase::Inertia)), 0.0);
    assert!(lock(coast_3_2(Phase::Inertia)) < -1.0);
    // In the end phase it moves to zero at downshift_torque_rate / |r_2| and stays there.
    let fb = feedback(&maps, &factors, 1e5, 150.0);
    let mut c = ShiftControl::new(Gear::Forward(3), &cal);
    c.torque_reduction_request = -20.0;
    let h = 1e-3;
    let step = cal.downshift_torque_rate / RATIOS[1] * h;
    let mut tr = coast_3_2(Phase::End);
    c.upshift(&mut tr, &fb, &cal, h);
    assert!((c.torque_reduction_request - (-20.0 + step)).abs() < 1e-12);
    for _ in 0..100 {
        c.upshift(&mut tr, &fb, &cal, h);
    }
    assert_eq!(c.torque_reduction_request, 0.0);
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
fn a_kickdowns_input_running_on_past_synchronous_makes_the_off_going_element_take_torque_back() {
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
        let run_on = ShiftControl::run_on(&fb, &tr, &cal, 1.0);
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

/// A coast 1 -> 2 upshift (off-going B2, oncoming B1) in its inertia phase, the input torque
/// `load` [N·m] backwards.
fn coast_upshift_1_2(load: f64) -> Transition {
    let mut tr = kickdown(load);
    (tr.from, tr.to) = (Gear::Forward(1), Gear::Forward(2));
    (tr.offgoing, tr.oncoming) = (Some(Element::B2), Some(Element::B1));
    (tr.power_on, tr.reference_torque, tr.measured_torque) = (false, load, load);
    tr
}

#[test]
fn a_coast_upshifts_release_lasts_as_long_as_the_torque_rate_asks_within_the_target() {
    // 1 -> 2 at 100 rad/s out: dw = (3.53 - 2.14) x 100 = 139 rad/s. With J = 0.4 kg.m2 the
    // smooth step's torque changes at J 6 dw / T^2 through r_1 = 3.53: at 1600 N.m/s,
    // T = sqrt(6 x 0.4 x 139 x 3.53 / 1600) = 0.858 s.
    let (maps, factors) = (maps(), [[1.0; 5]; 7]);
    let fb = feedback(&maps, &factors, 1e5, 353.0);
    let mut cal = calibration();
    cal.inertia_run_on_downshift = 0.4;
    cal.shift_time_target = 2.0;
    let rate_time = (6.0 * 0.4 * 139.0 * 3.53 / 1600.0_f64).sqrt();
    let t = ShiftControl::release_time(&fb, &coast_upshift_1_2(200.0), &cal, -1.0);
    assert!((t - rate_time).abs() < 1e-9, "{t} vs {rate_time}");
    // Within the target: it ends by 0.85 s from the demand, with the handover (0.1 s), the
    // sync (0.07 s) and the end (0.15 s) to follow: 0.53 s.
    cal.shift_time_target = 0.85;
    let t = ShiftControl::release_time(&fb, &coast_upshift_1_2(200.0), &cal, -1.0);
    assert!((t - 0.53).abs() < 1e-9, "{t}");
    // A load that cannot decelerate the input along it alone (1.5 J dw / 100 N.m = 0.83 s
    // at the peak) keeps the plain time, as do kickdowns and J = 0.
    let t = ShiftControl::release_time(&fb, &coast_upshift_1_2(100.0), &cal, -1.0);
    assert_eq!(t, cal.inertia_phase_time);
    assert_eq!(
        ShiftControl::release_time(&fb, &kickdown(20.0), &cal, 1.0),
        cal.inertia_phase_time
    );
    cal.inertia_run_on_downshift = 0.0;
    let t = ShiftControl::release_time(&fb, &coast_upshift_1_2(200.0), &cal, -1.0);
    assert_eq!(t, cal.inertia_phase_time);
}

#[test]
fn a_coast_upshifts_help_fades_with_the_deceleration_it_gives() {
    // The help limit: COAST_HELP_SHARE of the help that fades at the rate by the time the
    // input has covered to_go, its deceleration falling linearly from now (300 rad/s2) to what
    // the load alone gives (40 N.m / 0.4 kg.m2 = 100 rad/s2): to_go = t (300 + 100) / 2.
    let (maps, factors) = (maps(), [[1.0; 5]; 7]);
    let mut fb = feedback(&maps, &factors, 1e5, 150.0);
    fb.drive_torque = -40.0;
    let cal = ShiftCalibration {
        inertia_run_on_downshift: 0.4,
        ..calibration()
    };
    let mut tr = coast_upshift_1_2(40.0);
    tr.input_acceleration = -300.0;
    tr.output_acceleration = 0.0;
    let (to_go, rate) = (50.0, 800.0);
    let limit = ShiftControl::coast_help_limit(&fb, &tr, &cal, to_go, rate);
    let expected = COAST_HELP_SHARE * rate * 2.0 * to_go / 400.0;
    assert!((limit - expected).abs() < 1e-9, "{limit} vs {expected}");
    // A load that alone decelerates the input faster than now counts as now.
    fb.drive_torque = -400.0;
    let limit = ShiftControl::coast_help_limit(&fb, &tr, &cal, to_go, rate);
    let expected = COAST_HELP_SHARE * rate * 2.0 * to_go / 600.0;
    assert!((limit - expected).abs() < 1e-9, "{limit} vs {expected}");
}

#[test]
fn a_coast_upshifts_help_is_gone_short_of_synchronous_by_the_loads_stop_distance() {
    // 120 N.m of load on J = 0.4 kg.m2 decelerate the input at 300 rad/s2 once the help is
    // gone; the off-going element's torque rises to it at 1600 N.m/s through r_1 = 3.53
    // (1133 rad/s3), so the input covers 300^2 / (2 x 1133) = 39.7 rad/s more, of which the
    // handover over 0.1 s takes 300 x 0.1 / 2 = 15: the help must be gone 24.7 rad/s short.
    let (maps, factors) = (maps(), [[1.0; 5]; 7]);
    let mut fb = feedback(&maps, &factors, 1e5, 300.0);
    fb.drive_torque = 0.0;
    let cal = ShiftCalibration {
        inertia_run_on_downshift: 0.4,
        ..calibration()
    };
    let mut tr = coast_upshift_1_2(120.0);
    tr.input_acceleration = -600.0;
    tr.output_acceleration = 0.0;
    let (to_go, rate) = (50.0, 800.0);
    let rise = 1600.0 / (3.53 * 0.4);
    let limit_for = |load: f64| {
        let a = load / 0.4;
        let stop = a * a / (2.0 * rise) - 0.5 * a * 0.1;
        COAST_HELP_SHARE * rate * 2.0 * (to_go - stop) / 600.0
    };
    let limit = ShiftControl::coast_help_limit(&fb, &tr, &cal, to_go, rate);
    assert!((limit - limit_for(120.0)).abs() < 1e-9, "{limit}");
    // The load grows with the sources' drag as the plant reports it (an MG regenerating more
    // as the input slows: 80 -> 100 N.m, 140 N.m of load), and never below zero.
    tr.source_at_inertia = Some(report(-80.0));
    fb.source = Some(report(-100.0));
    assert!((ShiftControl::coast_load(&fb, &tr) - 140.0).abs() < 1e-12);
    let limit = ShiftControl::coast_help_limit(&fb, &tr, &cal, to_go, rate);
    assert!((limit - limit_for(140.0)).abs() < 1e-9, "{limit}");
    fb.source = Some(report(1000.0));
    assert_eq!(ShiftControl::coast_load(&fb, &tr), 0.0);
    // Within the stop distance no help is left; a light load's stop distance is no more than
    // the handover takes (40 N.m: 4.4 - 5 rad/s), so its help counts to synchronous.
    fb.source = None;
    assert_eq!(
        ShiftControl::coast_help_limit(&fb, &tr, &cal, 20.0, rate),
        0.0
    );
    let mut tr_light = coast_upshift_1_2(40.0);
    tr_light.input_acceleration = -600.0;
    let limit = ShiftControl::coast_help_limit(&fb, &tr_light, &cal, to_go, rate);
    let expected = COAST_HELP_SHARE * rate * 2.0 * to_go / 600.0;
    assert!((limit - expected).abs() < 1e-9, "{limit} vs {expected}");
}

#[test]
fn a_coast_upshifts_run_on_counts_only_the_deceleration_its_load_gives() {
    // The input decelerating at 600 rad/s2 with the oncoming element's help, 100 N.m of load:
    // once the help is gone the off-going element has only the load's 100 / 0.4 = 250 rad/s2
    // to stop, run-on 250^2 / (2 x 1600 / (3.53 x 0.4)).
    let (maps, factors) = (maps(), [[1.0; 5]; 7]);
    let fb = feedback(&maps, &factors, 1e5, 250.0);
    let mut cal = calibration();
    cal.inertia_run_on_downshift = 0.4;
    let mut tr = coast_upshift_1_2(100.0);
    tr.input_acceleration = -600.0;
    let jerk = 1600.0 / (3.53 * 0.4);
    let run_on = ShiftControl::run_on(&fb, &tr, &cal, -1.0);
    assert!(
        (run_on - 250.0_f64.powi(2) / (2.0 * jerk)).abs() < 1e-9,
        "{run_on}"
    );
    // The load counts what the sources' drag has grown by since the shift began (80 -> 120 N.m:
    // 140 N.m, 350 rad/s2).
    let mut fb_grown = feedback(&maps, &factors, 1e5, 250.0);
    fb_grown.source = Some(report(-120.0));
    tr.source_at_inertia = Some(report(-80.0));
    let run_on = ShiftControl::run_on(&fb_grown, &tr, &cal, -1.0);
    assert!(
        (run_on - 350.0_f64.powi(2) / (2.0 * jerk)).abs() < 1e-9,
        "{run_on}"
    );
    // Accelerating, it does not run on.
    tr.input_acceleration = 600.0;
    assert_eq!(ShiftControl::run_on(&fb, &tr, &cal, -1.0), 0.0);
}

#[test]
fn the_run_on_and_the_look_ahead_ride_on_the_accelerating_synchronous_speed() {
    // A kickdown 2 -> 1 whose output accelerates at 50 rad/s2: the new synchronous speed moves
    // at 3.53 x 50 = 176.5 rad/s2. An input at 200 rad/s2 gains only 23.5 rad/s2 on it and runs
    // on by that (with J 0.4: 23.5^2 / (2 x 1600 / (2.14 x 0.4))); one keeping pace runs on by
    // nothing. The target, riding on the synchronous speeds, moves the look-ahead (0.05 s) times
    // the output acceleration times the ratio between the old and the new gear's.
    let (maps, factors) = (maps(), [[1.0; 5]; 7]);
    let fb = feedback(&maps, &factors, 1e5, 300.0);
    let mut cal = calibration();
    cal.inertia_run_on_downshift = 0.4;
    let mut tr = kickdown(50.0);
    tr.output_acceleration = 50.0;
    tr.input_acceleration = 200.0;
    let slip = 200.0 - RATIOS[0] * 50.0;
    assert!((ShiftControl::slip_acceleration(&fb, &tr) - slip).abs() < 1e-9);
    let jerk = 1600.0 / (RATIOS[1] * 0.4);
    let run_on = ShiftControl::run_on(&fb, &tr, &cal, 1.0);
    assert!(
        (run_on - slip * slip / (2.0 * jerk)).abs() < 1e-9,
        "{run_on}"
    );
    tr.input_acceleration = RATIOS[0] * 50.0;
    assert!(ShiftControl::run_on(&fb, &tr, &cal, 1.0).abs() < 1e-9);
    let ahead = |share: f64| ShiftControl::target_look_ahead(&fb, &tr, &cal, share);
    assert!((ahead(0.0) - 0.05 * RATIOS[1] * 50.0).abs() < 1e-12);
    assert!((ahead(1.0) - 0.05 * RATIOS[0] * 50.0).abs() < 1e-12);
    assert!((ahead(0.5) - 0.05 * 0.5 * (RATIOS[0] + RATIOS[1]) * 50.0).abs() < 1e-12);
    tr.output_acceleration = 0.0;
    assert_eq!(ShiftControl::target_look_ahead(&fb, &tr, &cal, 1.0), 0.0);
}

#[test]
fn an_oncoming_controlled_inertia_phase_compares_with_the_targets_predicted_speed() {
    // Coast 3 -> 2 a third into its inertia phase. With the output decelerating at 40 rad/s2
    // the target moves the look-ahead times that times the ratio at its share of the way: an
    // input that far ahead of it gets the current an input on it gets when nothing moves.
    let (maps, factors) = (maps(), [[1.0; 5]; 7]);
    let cal = calibration();
    let current = |a_out: f64, ahead: f64| {
        let fb = feedback(&maps, &factors, 1e5, 150.0 + ahead);
        let mut tr = coast_3_2(Phase::Inertia);
        tr.trajectory_offset = Some(0.0);
        tr.output_acceleration = a_out;
        tr.phase_time = ShiftControl::trajectory_time(&fb, &tr, &cal) / 3.0;
        let mut c = ShiftControl::new(Gear::Forward(3), &cal);
        c.upshift(&mut tr, &fb, &cal, 1e-3);
        c.currents[Element::B1.index()]
    };
    let fb = feedback(&maps, &factors, 1e5, 150.0);
    let tr = coast_3_2(Phase::Inertia);
    let duration = ShiftControl::trajectory_time(&fb, &tr, &cal);
    let (pos, _) = speed_trajectory::eased(duration / 3.0, duration, cal.inertia_phase_ease_time);
    let ratio = RATIOS[2] + (RATIOS[1] - RATIOS[2]) * pos;
    let ahead = cal.slip_control_look_ahead * ratio * -40.0;
    let still = current(0.0, 0.0);
    assert!((current(-40.0, ahead) - still).abs() < 1e-12);
    // Compared with where the target is, the same input is off by the look-ahead.
    assert!((current(-40.0, 0.0) - still).abs() > 1e-6);
}

#[test]
fn the_control_filters_the_output_acceleration_like_the_inputs() {
    // One 1 ms step with the output 0.05 rad/s faster (50 rad/s2): the filtered rate moves by
    // h / (h + 10 ms) of it, as the input's does.
    let (cal, maps, factors) = (calibration(), maps(), [[1.0; 5]; 7]);
    let mut c = ShiftControl::new(Gear::Forward(2), &cal);
    let mut fb = feedback(&maps, &factors, 1e5, 214.0);
    c.step(Gear::Forward(1), &fb, &cal, 1e-3);
    fb.output_speed += 0.05;
    c.step(Gear::Forward(1), &fb, &cal, 1e-3);
    let tr = c.transition.as_ref().expect("shifting");
    let expected = 50.0 * 1e-3 / (1e-3 + ACCELERATION_FILTER);
    assert!(
        (tr.output_acceleration - expected).abs() < 1e-9,
        "{}",
        tr.output_acceleration
    );
}

#[test]
fn after_the_handover_the_off_going_element_lets_go_at_the_torque_rate() {
    // Coast 1 -> 2 past its handover, B2 still holding 50 N.m: each 1 ms step it lets go of
    // 1600 / 3.53 x 1e-3 = 0.453 N.m of input torque (1.6 N.m of output torque) instead of
    // opening at once, and the oncoming B1's feedforward is the rest of the load.
    let (cal, maps, factors) = (calibration(), maps(), [[1.0; 5]; 7]);
    let fb = feedback(&maps, &factors, 1e5, 214.0 - cal.sync_slip_offset);
    let mut tr = coast_upshift_1_2(100.0);
    (tr.phase, tr.phase_time, tr.offgoing_hold) = (Phase::Torque, 0.5, 50.0);
    let mut c = ShiftControl::new(Gear::Forward(1), &cal);
    c.downshift(&mut tr, &fb, &cal, 1e-3);
    let step = 1600.0 / RATIOS[0] * 1e-3;
    assert!(
        (tr.offgoing_hold - (50.0 - step)).abs() < 1e-9,
        "{}",
        tr.offgoing_hold
    );
    let b2 = Element::B2.index();
    let expected = maps[b2].current_for(50.0 - step);
    assert!((c.currents[b2] - expected).abs() < 1e-9, "{:?}", c.currents);
    // 50 N.m take 110 steps: then it is open.
    for _ in 0..111 {
        c.downshift(&mut tr, &fb, &cal, 1e-3);
    }
    assert_eq!(tr.offgoing_hold, 0.0);
    assert_eq!(c.currents[b2], 0.0);
}

#[test]
fn a_kickdown_asks_the_source_for_its_assist_ratio_times_the_help() {
    // Inertia phase: the last demand -40 N.m (the oncoming element helping) asks the source for
    // 1.5 x (40 - the help's floor, a tenth of pullTorque) N.m (a negative torque reduction),
    // moving towards it at most at 1.5 x the help's fade rate (downshiftTorqueRate / r_new);
    // a positive demand (the off-going element holding) asks for nothing. In the handover the
    // request fades at the help's rate.
    let (maps, factors) = (maps(), [[1.0; 5]; 7]);
    let cal = ShiftCalibration {
        downshift_assist_ratio: 1.5,
        ..calibration()
    };
    let fb = feedback(&maps, &factors, 1e5, 214.0);
    let wanted = 1.5 * (40.0 - 0.1 * cal.pull_torque);
    let fade = cal.downshift_torque_rate / RATIOS[0] * 1e-3;
    let request = |last: f64, before: f64| {
        let mut tr = kickdown(last);
        tr.phase_time = 0.05;
        let mut c = ShiftControl::new(Gear::Forward(2), &cal);
        c.torque_reduction_request = before;
        c.downshift(&mut tr, &fb, &cal, 1e-3);
        c.torque_reduction_request
    };
    assert!(
        wanted > 1.5 * fade,
        "the test needs a request beyond one step"
    );
    let r = request(-40.0, -wanted);
    assert!((r + wanted).abs() < 1e-9, "held at the request: {r}");
    let r = request(-40.0, 0.0);
    assert!((r + 1.5 * fade).abs() < 1e-9, "rises by one step: {r}");
    let r = request(30.0, -wanted);
    assert!(
        (r + wanted - 1.5 * fade).abs() < 1e-9,
        "falls by one step: {r}"
    );
    let mut tr = kickdown(0.0);
    (tr.phase, tr.phase_time) = (Phase::Torque, 0.01);
    let mut c = ShiftControl::new(Gear::Forward(2), &cal);
    c.torque_reduction_request = -60.0;
    c.downshift(&mut tr, &fb, &cal, 1e-3);
    assert!((c.torque_reduction_request - (-60.0 + fade)).abs() < 1e-9);
}

#[test]
fn a_kickdowns_sync_holds_the_oncoming_element_at_least_at_its_load() {
    // Kickdown 2 -> 1 in its sync, the off-going element open, the input already below the
    // sync target (the controller would take capacity off): the oncoming B2 stays at the
    // current of its load, the larger of the reference torque (100 N.m) and the input torque
    // now (150 N.m, grown since the start).
    let (cal, maps, factors) = (calibration(), maps(), [[1.0; 5]; 7]);
    let mut fb = feedback(&maps, &factors, 1e5, RATIOS[0] * 100.0 - 5.0);
    fb.drive_torque = 150.0;
    let mut tr = kickdown(0.0);
    (tr.phase, tr.phase_time, tr.offgoing_hold) = (Phase::Torque, 1.0, 0.0);
    let mut c = ShiftControl::new(Gear::Forward(2), &cal);
    c.downshift(&mut tr, &fb, &cal, 1e-3);
    let b2 = Element::B2.index();
    let expected = ShiftControl::controlled_current(&fb, Gear::Forward(1), Element::B2, 150.0);
    assert!(
        (c.currents[b2] - expected).abs() < 1e-9,
        "{} vs {expected}",
        c.currents[b2]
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

/// The oncoming C3's current of a power-on 2 -> 3 at 1 N.m, halfway along its trajectory and on
/// it (no speed error), in the first step with `cal`.
fn light_upshift_oncoming_current(cal: &ShiftCalibration) -> f64 {
    let (maps, factors) = (maps(), [[1.0; 5]; 7]);
    let mut fb = feedback(&maps, &factors, 1e5, 214.0);
    let (w_from, w_to) = ShiftControl::synchronous(&fb, &upshift_2_3(Phase::Inertia));
    let mut tr = upshift_2_3(Phase::Inertia);
    tr.reference_torque = 1.0;
    tr.phase_time = 0.5 * ShiftControl::trajectory_time(&fb, &tr, cal);
    // On the trajectory, which started at the old synchronous speed.
    tr.trajectory_offset = Some(0.0);
    fb.input_speed = 0.5 * (w_from + w_to);
    let mut c = ShiftControl::new(Gear::Forward(2), cal);
    c.upshift(&mut tr, &fb, cal, 1e-3);
    c.currents[Element::C3.index()]
}

#[test]
fn inertia_feedforward_raises_a_light_upshift_oncoming_current() {
    // Power-on 2 -> 3 at hardly any load, halfway along its trajectory and on it (no
    // speed error): with the feedforward the oncoming element carries J times the
    // trajectory's acceleration, far above the load-scaled margin.
    let current = |j: f64| {
        let mut cal = calibration();
        cal.inertia_feedforward = j;
        light_upshift_oncoming_current(&cal)
    };
    let (without, with) = (current(0.0), current(0.2));
    // 0.2 kg.m2 x 1.67 x 66 rad/s / 0.314 s = 70 N.m: 0.07 A more on the 1000 N.m/A map.
    assert!((with - without - 0.07).abs() < 0.005, "{without} -> {with}");
}

#[test]
fn a_power_on_upshifts_element_holds_the_sources_torque_from_half_way() {
    // Power-on 2 -> 3 at 100 N.m, the input already 2 rad/s above the new synchronous speed,
    // ahead of its trajectory, the controller's integral wound down: it would take the oncoming
    // C3 below the load.
    // From half-way along the trajectory it carries at least the sources' torque, the
    // reference torque less the reduction delivered (no source report: the whole 0.4 x
    // 100 N.m), or what the sources report if that is less; before half-way it may go lower.
    let (maps, factors) = (maps(), [[1.0; 5]; 7]);
    let cal = calibration();
    let torque = |share: f64, source: Option<f64>| {
        let mut fb = feedback(&maps, &factors, 1e5, 214.0);
        let mut tr = upshift_2_3(Phase::Inertia);
        let (_, w_to) = ShiftControl::synchronous(&fb, &tr);
        fb.input_speed = w_to + 2.0;
        fb.source = source.map(report);
        tr.source_at_inertia = source.map(|_| report(100.0));
        tr.phase_time =
            cal.inertia_phase_ease_time + share * ShiftControl::trajectory_time(&fb, &tr, &cal);
        tr.trajectory_offset = Some(0.0);
        // The controller's integral wound down by the input running ahead.
        tr.integral = -2.0;
        let mut c = ShiftControl::new(Gear::Forward(2), &cal);
        c.upshift(&mut tr, &fb, &cal, 1e-3);
        (c.currents[Element::C3.index()] - 0.15) * 1000.0
    };
    let held = 100.0 * (1.0 - cal.torque_reduction_fraction);
    assert!(
        (torque(0.7, None) - held).abs() < 1e-6,
        "{}",
        torque(0.7, None)
    );
    assert!(torque(0.3, None) < held - 1.0, "{}", torque(0.3, None));
    // The sources give 50 N.m (more than the reduction has come off): the floor is 50.
    assert!(
        (torque(0.7, Some(50.0)) - 50.0).abs() < 1e-6,
        "{}",
        torque(0.7, Some(50.0))
    );
}

#[test]
fn an_upshifts_oncoming_cap_stays_above_its_feedforward() {
    // As above with 1.0 kg.m2: the feedforward (some 350 N.m) is above the old cap, the larger
    // of pull_torque (here 50 N.m) and twice the load with the phase's margin; the element
    // gets it (and the phase's margin above it for the controller), not the old cap.
    let mut cal = calibration();
    cal.inertia_feedforward = 1.0;
    cal.pull_torque = 50.0;
    let torque = (light_upshift_oncoming_current(&cal) - 0.15) * 1000.0;
    assert!(torque > 300.0, "the oncoming element carries {torque} N.m");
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
    let rate = |t: f64| (eased_ramp(t + d, ramp, ease) - eased_ramp(t - d, ramp, ease)) / (2.0 * d);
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

#[test]
fn an_engagement_ramps_over_the_engagement_time_not_the_torque_phase_time() {
    // Neutral -> 1st (a launch): the fill (pulse + hold: nothing detected at zero pressure),
    // then the engaging elements' ramp over `engagement_time` (0.3 s), whatever
    // `torque_phase_time` (0.1 s) says.
    let cal = ShiftCalibration {
        engagement_time: 0.3,
        torque_phase_time: 0.1,
        ..calibration()
    };
    let (maps, factors) = (maps(), [[1.0; 5]; 7]);
    let fb = feedback(&maps, &factors, 0.0, 0.0);
    let mut control = ShiftControl::new(Gear::Neutral, &cal);
    let h = 1e-3;
    let (mut torque_steps, mut steps) = (0, 0);
    while steps < 2000 {
        control.step(Gear::Forward(1), &fb, &cal, h);
        steps += 1;
        if control.phase() == Phase::Torque {
            torque_steps += 1;
        }
        if !control.active() {
            break;
        }
    }
    assert!(!control.active(), "the engagement must end");
    assert!(
        (torque_steps as f64 * h - 0.3).abs() <= 1.5 * h,
        "{torque_steps} steps"
    );
}
