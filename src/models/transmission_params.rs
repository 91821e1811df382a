//! Reads the parameters of a [`Transmission`](crate::components::transmission::Transmission)
//! from a model's values. The Gearbox FMU declares them at the top level, the HybridVehicle
//! under `gearbox.`; one macro serves both and keeps the names checked at compile time. The
//! tunable `shift.*` part has its own macro, which the models also use when those change.

/// `read_transmission_params!(values, path::to::vars, "prefix.")` →
/// `Result<TransmissionParams, String>`.
#[macro_export]
macro_rules! read_transmission_params {
    ($values:expr, $($m:ident)::+, $prefix:expr) => {{
        use $crate::components::lepelletier::GearTrainParams;
        use $crate::components::transmission::TransmissionParams;
        let values: &$crate::variables::Values = $values;
        let prefix: &str = $prefix;
        (|| -> Result<TransmissionParams, String> {
            use $($m)::+ as v;
            let teeth = |x| f64::from(values.integer(x));
            let gear_train = GearTrainParams {
                pgs1_sun_teeth: teeth(v::pgs1::SUN_TEETH),
                pgs1_ring_teeth: teeth(v::pgs1::RING_TEETH),
                small_sun_teeth: teeth(v::ravigneaux::SMALL_SUN_TEETH),
                large_sun_teeth: teeth(v::ravigneaux::LARGE_SUN_TEETH),
                ring_teeth: teeth(v::ravigneaux::RING_TEETH),
                pgs1_efficiency: values.real(v::pgs1::MESH_EFFICIENCY),
                ravigneaux_efficiency: values.real(v::ravigneaux::MESH_EFFICIENCY),
                pgs1_carrier_inertia: values.real(v::PGS1_CARRIER_INERTIA),
                ravigneaux_carrier_inertia: values.real(v::RAVIGNEAUX_CARRIER_INERTIA),
                small_sun_inertia: values.real(v::SMALL_SUN_INERTIA),
                large_sun_inertia: values.real(v::LARGE_SUN_INERTIA),
                drag: [
                    values.real(v::c1::DRAG_COEFFICIENT),
                    values.real(v::c2::DRAG_COEFFICIENT),
                    values.real(v::c3::DRAG_COEFFICIENT),
                    values.real(v::b1::DRAG_COEFFICIENT),
                    values.real(v::b2::DRAG_COEFFICIENT),
                ],
            };
            gear_train.validate(prefix)?;
            let elements = [
                $crate::read_wet_clutch_params!(values, $($m)::+::c1, &format!("{prefix}C1."))?,
                $crate::read_wet_clutch_params!(values, $($m)::+::c2, &format!("{prefix}C2."))?,
                $crate::read_wet_clutch_params!(values, $($m)::+::c3, &format!("{prefix}C3."))?,
                $crate::read_wet_clutch_params!(values, $($m)::+::b1, &format!("{prefix}B1."))?,
                $crate::read_wet_clutch_params!(values, $($m)::+::b2, &format!("{prefix}B2."))?,
            ];
            let shift = $crate::read_shift_settings!(values, $($m)::+, prefix)?;
            Ok(TransmissionParams {
                gear_train,
                elements,
                shift,
                external_valves: values.boolean(v::EXTERNAL_VALVE_CONTROL),
            })
        })()
    }};
}

/// `read_shift_settings!(values, path::to::vars, "prefix.")` →
/// `Result<ShiftSettings, String>`: the tunable `shift.*` parameters, checked together.
#[macro_export]
macro_rules! read_shift_settings {
    ($values:expr, $($m:ident)::+, $prefix:expr) => {{
        use $crate::components::shift_control::ShiftCalibration;
        use $crate::components::transmission::ShiftSettings;
        let values: &$crate::variables::Values = $values;
        let prefix: &str = $prefix;
        (|| -> Result<ShiftSettings, String> {
            use $($m)::+::shift as s;
            let calibration = ShiftCalibration {
                hold_current: values.real(s::HOLD_CURRENT),
                fill_pulse_current: values.real(s::FILL_PULSE_CURRENT),
                fill_pulse_time: values.real(s::FILL_PULSE_TIME),
                fill_hold_current: values.real(s::FILL_HOLD_CURRENT),
                fill_hold_time: values.real(s::FILL_HOLD_TIME),
                torque_phase_time: values.real(s::TORQUE_PHASE_TIME),
                engagement_time: values.real(s::ENGAGEMENT_TIME),
                torque_margin: values.real(s::TORQUE_MARGIN),
                breakaway_margin: values.real(s::BREAKAWAY_MARGIN),
                downshift_handover_stretch: values.real(s::DOWNSHIFT_HANDOVER_STRETCH),
                downshift_handover_boost: values.real(s::DOWNSHIFT_HANDOVER_BOOST),
                downshift_assist_ratio: values.real(s::DOWNSHIFT_ASSIST_RATIO),
                inertia_phase_margin: values.real(s::INERTIA_PHASE_MARGIN),
                inertia_phase_timeout: values.real(s::INERTIA_PHASE_TIMEOUT),
                end_time: values.real(s::END_TIME),
                torque_reduction_fraction: values.real(s::TORQUE_REDUCTION_FRACTION),
                min_reference_torque: values.real(s::MIN_REFERENCE_TORQUE),
                downshift_slip_fraction: values.real(s::DOWNSHIFT_SLIP_FRACTION),
                power_on_threshold: values.real(s::POWER_ON_THRESHOLD),
                sync_speed_tolerance: values.real(s::SYNC_SPEED_TOLERANCE),
                inertia_phase_time: values.real(s::INERTIA_PHASE_TIME),
                inertia_phase_acceleration: values.real(s::INERTIA_PHASE_ACCELERATION),
                inertia_phase_time_max: values.real(s::INERTIA_PHASE_TIME_MAX),
                torque_phase_rate: values.real(s::TORQUE_PHASE_RATE),
                slip_control_gain: values.real(s::SLIP_CONTROL_GAIN),
                slip_control_integral_gain: values.real(s::SLIP_CONTROL_INTEGRAL_GAIN),
                slip_control_look_ahead: values.real(s::SLIP_CONTROL_LOOK_AHEAD),
                sync_slip_offset: values.real(s::SYNC_SLIP_OFFSET),
                fill_detection_pressure: values.real(s::FILL_DETECTION_PRESSURE),
                fill_landing_rise: values.real(s::FILL_LANDING_RISE),
                downshift_torque_phase_time: values.real(s::DOWNSHIFT_TORQUE_PHASE_TIME),
                pull_torque: values.real(s::PULL_TORQUE),
                downshift_torque_rate: values.real(s::DOWNSHIFT_TORQUE_RATE),
                downshift_sync_time: values.real(s::DOWNSHIFT_SYNC_TIME),
                inertia_feedforward: values.real(s::INERTIA_FEEDFORWARD),
                inertia_feedforward_downshift: values.real(s::INERTIA_FEEDFORWARD_DOWNSHIFT),
                inertia_phase_ease_time: values.real(s::INERTIA_PHASE_EASE_TIME),
                inertia_torque_rate: values.real(s::INERTIA_TORQUE_RATE),
                shift_time_target: values.real(s::SHIFT_TIME_TARGET),
                shift_time_limit: values.real(s::SHIFT_TIME_LIMIT),
                inertia_run_on_downshift: values.real(s::INERTIA_RUN_ON_DOWNSHIFT),
                inertia_coast_downshift_assist: values.real(s::INERTIA_COAST_DOWNSHIFT_ASSIST),
                fill_adaptation_gain: values.real(s::FILL_ADAPTATION_GAIN),
                fill_landing_delay: values.real(s::FILL_LANDING_DELAY),
                fill_adaptation_range: values.real(s::FILL_ADAPTATION_RANGE),
            };
            calibration.validate(prefix)?;
            Ok(ShiftSettings {
                calibration,
                jerk_filter: values.real(s::JERK_FILTER_TIME_CONSTANT),
                tie_up_ratio: values.real(s::TIE_UP_CAPACITY_RATIO),
            })
        })()
    }};
}

/// `write_shift_quality!(values, path::to::vars, &transmission.monitor)`: writes the metrics of
/// the last completed shift that the Gearbox and the HybridVehicle both output (same names in
/// both model descriptions). The peak jerk differs (output torque rate in the Gearbox, vehicle
/// jerk in the HybridVehicle), so each model writes that one itself.
#[macro_export]
macro_rules! write_shift_quality {
    ($values:expr, $($m:ident)::+, $monitor:expr) => {{
        use $($m)::+ as v;
        let values: &mut $crate::variables::Values = $values;
        let monitor: &$crate::components::shift_monitor::ShiftMonitor = $monitor;
        let q = &monitor.last;
        values.set_real(v::LAST_SHIFT_DURATION, q.duration);
        values.set_real(v::LAST_SHIFT_FILL_TIME, q.phase_time[0]);
        values.set_real(v::LAST_SHIFT_TORQUE_PHASE_TIME, q.phase_time[1]);
        values.set_real(v::LAST_SHIFT_INERTIA_PHASE_TIME, q.phase_time[2]);
        values.set_real(v::LAST_SHIFT_END_PHASE_TIME, q.phase_time[3]);
        values.set_real(v::LAST_SHIFT_TORQUE_HOLE, q.torque_hole);
        values.set_real(v::LAST_SHIFT_TORQUE_OVERSHOOT, q.torque_overshoot);
        // In the order of `Element::ALL`.
        let per_element = [
            v::LAST_SHIFT_ENERGY_C1,
            v::LAST_SHIFT_ENERGY_C2,
            v::LAST_SHIFT_ENERGY_C3,
            v::LAST_SHIFT_ENERGY_B1,
            v::LAST_SHIFT_ENERGY_B2,
        ];
        for (var, e) in per_element.iter().zip(q.element_energy) {
            values.set_real(*var, e);
        }
        values.set_boolean(v::LAST_SHIFT_TIE_UP, q.tie_up);
        values.set_integer(v::LAST_SHIFT_ONCOMING_LOCKS, q.oncoming_locks);
        values.set_real(v::LAST_SHIFT_FLARE, q.flare);
        values.set_real(v::LAST_SHIFT_ENERGY, q.energy);
        values.set_integer(v::SHIFT_COUNT, monitor.count);
    }};
}

/// `write_fill_adaptation!(values, path::to::vars, &transmission.control)`: writes each
/// element's learned fill-pulse correction (`C1.fillAdaptation` … under the models' prefix).
#[macro_export]
macro_rules! write_fill_adaptation {
    ($values:expr, $($m:ident)::+, $control:expr) => {{
        use $($m)::+ as v;
        let values: &mut $crate::variables::Values = $values;
        let control: &$crate::components::shift_control::ShiftControl = $control;
        // In the order of `Element::ALL`.
        let vars = [
            v::c1::FILL_ADAPTATION,
            v::c2::FILL_ADAPTATION,
            v::c3::FILL_ADAPTATION,
            v::b1::FILL_ADAPTATION,
            v::b2::FILL_ADAPTATION,
        ];
        for (var, x) in vars.iter().zip(control.fill_adaptation) {
            values.set_real(*var, x);
        }
    }};
}
