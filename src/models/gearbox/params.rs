//! Reading the Gearbox parameters from its values.

use super::variables as vars;
use crate::components::lepelletier::GearTrainParams;
use crate::components::shift_control::ShiftCalibration;
use crate::components::wet_clutch::WetClutchParams;
use crate::read_wet_clutch_params;
use crate::variables::Values;

pub fn gear_train(values: &Values) -> Result<GearTrainParams, String> {
    let teeth = |v| f64::from(values.integer(v));
    let p = GearTrainParams {
        pgs1_sun_teeth: teeth(vars::pgs1::SUN_TEETH),
        pgs1_ring_teeth: teeth(vars::pgs1::RING_TEETH),
        small_sun_teeth: teeth(vars::ravigneaux::SMALL_SUN_TEETH),
        large_sun_teeth: teeth(vars::ravigneaux::LARGE_SUN_TEETH),
        ring_teeth: teeth(vars::ravigneaux::RING_TEETH),
        pgs1_efficiency: values.real(vars::pgs1::MESH_EFFICIENCY),
        ravigneaux_efficiency: values.real(vars::ravigneaux::MESH_EFFICIENCY),
        pgs1_carrier_inertia: values.real(vars::PGS1_CARRIER_INERTIA),
        ravigneaux_carrier_inertia: values.real(vars::RAVIGNEAUX_CARRIER_INERTIA),
        small_sun_inertia: values.real(vars::SMALL_SUN_INERTIA),
        large_sun_inertia: values.real(vars::LARGE_SUN_INERTIA),
        drag: [
            values.real(vars::c1::DRAG_COEFFICIENT),
            values.real(vars::c2::DRAG_COEFFICIENT),
            values.real(vars::c3::DRAG_COEFFICIENT),
            values.real(vars::b1::DRAG_COEFFICIENT),
            values.real(vars::b2::DRAG_COEFFICIENT),
        ],
    };
    if p.ring_teeth <= p.large_sun_teeth || p.large_sun_teeth <= p.small_sun_teeth {
        return Err(format!(
            "ravigneaux teeth: need smallSunTeeth ({}) < largeSunTeeth ({}) < ringTeeth ({}) for the set to assemble",
            p.small_sun_teeth, p.large_sun_teeth, p.ring_teeth
        ));
    }
    if p.pgs1_ring_teeth <= p.pgs1_sun_teeth {
        return Err(format!(
            "pgs1.ringTeeth ({}) must exceed pgs1.sunTeeth ({})",
            p.pgs1_ring_teeth, p.pgs1_sun_teeth
        ));
    }
    Ok(p)
}

pub fn elements(values: &Values) -> Result<[WetClutchParams; 5], String> {
    Ok([
        read_wet_clutch_params!(values, vars::c1, "C1.")?,
        read_wet_clutch_params!(values, vars::c2, "C2.")?,
        read_wet_clutch_params!(values, vars::c3, "C3.")?,
        read_wet_clutch_params!(values, vars::b1, "B1.")?,
        read_wet_clutch_params!(values, vars::b2, "B2.")?,
    ])
}

pub fn calibration(values: &Values) -> Result<ShiftCalibration, String> {
    use vars::shift as s;
    let c = ShiftCalibration {
        hold_current: values.real(s::HOLD_CURRENT),
        fill_pulse_current: values.real(s::FILL_PULSE_CURRENT),
        fill_pulse_time: values.real(s::FILL_PULSE_TIME),
        fill_hold_current: values.real(s::FILL_HOLD_CURRENT),
        fill_hold_time: values.real(s::FILL_HOLD_TIME),
        torque_phase_time: values.real(s::TORQUE_PHASE_TIME),
        torque_margin: values.real(s::TORQUE_MARGIN),
        inertia_phase_margin: values.real(s::INERTIA_PHASE_MARGIN),
        inertia_phase_timeout: values.real(s::INERTIA_PHASE_TIMEOUT),
        end_time: values.real(s::END_TIME),
        torque_reduction_fraction: values.real(s::TORQUE_REDUCTION_FRACTION),
        min_reference_torque: values.real(s::MIN_REFERENCE_TORQUE),
        downshift_slip_fraction: values.real(s::DOWNSHIFT_SLIP_FRACTION),
        power_on_threshold: values.real(s::POWER_ON_THRESHOLD),
        sync_speed_tolerance: values.real(s::SYNC_SPEED_TOLERANCE),
    };
    if c.fill_hold_current > c.hold_current {
        return Err(format!(
            "shift.fillHoldCurrent = {} A must not exceed shift.holdCurrent = {} A",
            c.fill_hold_current, c.hold_current
        ));
    }
    Ok(c)
}
