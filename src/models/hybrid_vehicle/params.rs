//! Reading the HybridVehicle parameters from its values.

use super::variables as vars;
use crate::components::battery::BatteryParams;
use crate::components::clutch_drag::DragLaw;
use crate::components::engine_thermal::ThermalParams;
use crate::components::ice::IceParams;
use crate::components::motor_generator::MgParams;
use crate::components::table::Table1D;
use crate::components::tyre::TyreParams;
use crate::variables::Values;

/// Vehicle, final drive and brake constants.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct VehicleParams {
    pub mass: f64,
    pub drag_area: f64,
    pub rolling_resistance: f64,
    pub wheel_radius: f64,
    pub wheel_inertia_total: f64,
    pub air_density: f64,
    pub final_drive_ratio: f64,
    pub final_drive_efficiency: f64,
    pub max_brake_torque: f64,
    /// Inertia of the wheels on the driven axle (the rest turn with the vehicle body).
    pub driven_wheel_inertia: f64,
}

pub const GRAVITY: f64 = 9.80665;

impl VehicleParams {
    /// Inertia of the wheel body: the wheels plus the vehicle mass seen at the wheel.
    pub fn wheel_body_inertia(&self) -> f64 {
        self.wheel_inertia_total + self.mass * self.wheel_radius * self.wheel_radius
    }
}

pub fn vehicle(values: &Values) -> Result<VehicleParams, String> {
    let mass = values.real(vars::vehicle::MASS);
    if mass <= 0.0 {
        return Err(format!("vehicle.mass = {mass} kg must be positive"));
    }
    Ok(VehicleParams {
        mass,
        drag_area: values.real(vars::vehicle::DRAG_AREA),
        rolling_resistance: values.real(vars::vehicle::ROLLING_RESISTANCE),
        wheel_radius: values.real(vars::vehicle::WHEEL_RADIUS),
        wheel_inertia_total: values.real(vars::vehicle::WHEEL_INERTIA)
            * f64::from(values.integer(vars::vehicle::WHEEL_COUNT)),
        air_density: values.real(vars::vehicle::AIR_DENSITY),
        final_drive_ratio: values.real(vars::final_drive::RATIO),
        final_drive_efficiency: values.real(vars::final_drive::EFFICIENCY),
        max_brake_torque: values.real(vars::brake::MAX_TORQUE),
        driven_wheel_inertia: values.real(vars::vehicle::WHEEL_INERTIA)
            * f64::from(
                values
                    .integer(vars::vehicle::DRIVEN_WHEEL_COUNT)
                    .min(values.integer(vars::vehicle::WHEEL_COUNT)),
            ),
    })
}

pub fn ice(values: &Values) -> Result<IceParams, String> {
    use vars::ice as v;
    let speed: Vec<f64> = v::full_load::SPEED
        .iter()
        .map(|x| values.real(*x))
        .collect();
    let torque: Vec<f64> = v::full_load::TORQUE
        .iter()
        .map(|x| values.real(*x))
        .collect();
    let p = IceParams {
        full_load: Table1D::new(speed, torque, "ice.fullLoad.speed")?,
        time_constant: values.real(v::TIME_CONSTANT),
        idle_speed: values.real(v::IDLE_SPEED),
        idle_gain: values.real(v::IDLE_GAIN),
        idle_integral_gain: values.real(v::IDLE_INTEGRAL_GAIN),
        firing_speed: values.real(v::FIRING_SPEED),
        stall_speed: values.real(v::STALL_SPEED),
        max_speed: values.real(v::MAX_SPEED),
        friction_torque: values.real(v::FRICTION_TORQUE),
        viscous_friction: values.real(v::VISCOUS_FRICTION),
        indicated_efficiency: values.real(v::INDICATED_EFFICIENCY),
        heating_value: values.real(v::FUEL_HEATING_VALUE),
        displacement: values.real(v::DISPLACEMENT),
        stroke: values.real(v::STROKE),
        fmep_constant: values.real(v::fmep::CONSTANT),
        fmep_load: values.real(v::fmep::LOAD_COEFFICIENT),
        fmep_piston_speed: values.real(v::fmep::PISTON_SPEED_COEFFICIENT),
        fmep_piston_speed_squared: values.real(v::fmep::PISTON_SPEED_SQUARED_COEFFICIENT),
        pmep_no_load: values.real(v::pmep::NO_LOAD),
    };
    p.validate("ice.")?;
    Ok(p)
}

pub fn mg(values: &Values) -> MgParams {
    use vars::mg as v;
    MgParams {
        max_torque: values.real(v::MAX_TORQUE),
        max_power: values.real(v::MAX_POWER),
        max_speed: values.real(v::MAX_SPEED),
        copper_loss: values.real(v::COPPER_LOSS_COEFFICIENT),
        iron_loss: values.real(v::IRON_LOSS_COEFFICIENT),
        friction_loss: values.real(v::FRICTION_LOSS_COEFFICIENT),
        inverter_linear_loss: values.real(v::inverter::LINEAR_LOSS_COEFFICIENT),
        inverter_quadratic_loss: values.real(v::inverter::QUADRATIC_LOSS_COEFFICIENT),
    }
}

pub fn tyre(values: &Values) -> TyreParams {
    TyreParams {
        friction: values.real(vars::road::FRICTION_COEFFICIENT),
        sliding_ratio: values.real(vars::tyre::SLIDING_FRICTION_RATIO),
        slip_stiffness: values.real(vars::tyre::SLIP_STIFFNESS_COEFFICIENT),
        relaxation_length: values.real(vars::tyre::RELAXATION_LENGTH),
        damping: values.real(vars::tyre::DAMPING),
        load_share: values.real(vars::vehicle::DRIVEN_AXLE_LOAD_SHARE),
        cg_height: values.real(vars::vehicle::CG_HEIGHT),
        wheelbase: values.real(vars::vehicle::WHEELBASE),
    }
}

pub fn thermal(values: &Values) -> Result<ThermalParams, String> {
    use vars::engine as v;
    let p = ThermalParams {
        capacity: values.real(v::THERMAL_CAPACITY),
        heat_fraction: values.real(v::HEAT_FRACTION),
        ambient_conductance: values.real(v::AMBIENT_CONDUCTANCE),
        radiator_conductance: values.real(v::RADIATOR_CONDUCTANCE),
        thermostat_temperature: values.real(v::THERMOSTAT_TEMPERATURE),
        thermostat_band: values.real(v::THERMOSTAT_BAND),
        ambient_temperature: values.real(vars::ambient::TEMPERATURE),
        reference_temperature: values.real(v::FRICTION_REFERENCE_TEMPERATURE),
        friction_exponent: values.real(v::FRICTION_VISCOSITY_EXPONENT),
        vogel_b: values.real(v::oil::VOGEL_B),
        vogel_c: values.real(v::oil::VOGEL_C),
    };
    p.validate("")?;
    let t0 = values.real(v::INITIAL_COOLANT_TEMPERATURE);
    if t0 < p.vogel_c + 20.0 {
        return Err(format!(
            "engine.initialCoolantTemperature = {t0} K is below {} K, where the oil's Vogel equation (engine.oil.vogelC) does not hold",
            p.vogel_c + 20.0
        ));
    }
    Ok(p)
}

pub fn drag_law(values: &Values) -> Result<DragLaw, String> {
    use vars::drag as v;
    let law = DragLaw {
        oil_temperature: values.real(v::OIL_TEMPERATURE),
        reference_temperature: values.real(v::REFERENCE_TEMPERATURE),
        vogel_b: values.real(v::oil::VOGEL_B),
        vogel_c: values.real(v::oil::VOGEL_C),
        clearance: values.real(v::CLEARANCE),
        reference_clearance: values.real(v::REFERENCE_CLEARANCE),
        critical_slip_speed: values.real(v::CRITICAL_SLIP_SPEED),
        decay_exponent: values.real(v::DECAY_EXPONENT),
    };
    law.validate()?;
    Ok(law)
}

pub fn battery(values: &Values) -> Result<BatteryParams, String> {
    use vars::battery as v;
    let soc: Vec<f64> = v::ocv::SOC.iter().map(|x| values.real(*x)).collect();
    let voltage: Vec<f64> = v::ocv::VOLTAGE.iter().map(|x| values.real(*x)).collect();
    let p = BatteryParams {
        ocv: Table1D::new(soc, voltage, "battery.ocv.soc")?,
        capacity: values.real(v::CAPACITY),
        resistance: values.real(v::RESISTANCE),
        max_discharge_current: values.real(v::MAX_DISCHARGE_CURRENT),
        max_charge_current: values.real(v::MAX_CHARGE_CURRENT),
        max_discharge_power: values.real(v::MAX_DISCHARGE_POWER),
        max_charge_power: values.real(v::MAX_CHARGE_POWER),
        soc_min: values.real(v::SOC_MIN),
        soc_max: values.real(v::SOC_MAX),
        auxiliary_power: values.real(v::AUXILIARY_POWER),
    };
    p.validate("battery.")?;
    Ok(p)
}
