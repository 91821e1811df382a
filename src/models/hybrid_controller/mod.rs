//! The HybridController FMU: a reference controller for the HybridVehicle FMU — a driver that
//! follows the drive cycle, the hybrid control unit (modes, torque split, charge sustaining,
//! regenerative braking, start-stop) and the transmission control unit (gear schedule). Every
//! output carries the name of the HybridVehicle input it drives, every input the name of the
//! HybridVehicle output it reads, so a user can swap in their own controller.

mod driver;
mod hcu;
mod tcu;
mod variables;

use crate::log_event;
use crate::model::{Log, Model};
use crate::variables::{ModelInfo, Values};
use driver::{Driver, DriverParams};
use hcu::{Hcu, HcuParams, Inputs};
use serde::{Deserialize, Serialize};
use tcu::{Tcu, TcuParams};
use variables as vars;

#[derive(Clone, Serialize, Deserialize)]
pub struct HybridController {
    driver_params: DriverParams,
    tcu_params: TcuParams,
    hcu_params: HcuParams,
    final_drive: f64,
    driver: Driver,
    tcu: Tcu,
    hcu: Hcu,
    wheel_torque: f64,
}

/// The parameters, read and checked together (at initialization and whenever tunable ones
/// change).
struct Params {
    driver: DriverParams,
    tcu: TcuParams,
    hcu: HcuParams,
    final_drive: f64,
}

impl Params {
    fn read(values: &Values) -> Result<Self, String> {
        let r = |v| values.real(v);
        let driver_params = DriverParams {
            kp: r(vars::driver::PROPORTIONAL_GAIN),
            ki: r(vars::driver::INTEGRAL_GAIN),
            mass: r(vars::driver::MASS_ESTIMATE),
            drag_area: r(vars::driver::DRAG_AREA),
            rolling_resistance: r(vars::driver::ROLLING_RESISTANCE),
            air_density: r(vars::driver::AIR_DENSITY),
            wheel_radius: r(vars::driver::WHEEL_RADIUS),
            standstill_speed: r(vars::driver::STANDSTILL_SPEED),
        };
        let ratio: [f64; 6] = std::array::from_fn(|i| r(vars::tcu::RATIO[i]));
        if ratio.windows(2).any(|w| w[1] >= w[0]) {
            return Err("tcu.ratio[1..6] must decrease from first to sixth gear".into());
        }
        let tcu_params = TcuParams {
            ratio,
            upshift_low: r(vars::tcu::UPSHIFT_SPEED_LOW),
            upshift_high: r(vars::tcu::UPSHIFT_SPEED_HIGH),
            downshift_low: r(vars::tcu::DOWNSHIFT_SPEED_LOW),
            downshift_high: r(vars::tcu::DOWNSHIFT_SPEED_HIGH),
            minimum_gear_time: r(vars::tcu::MINIMUM_GEAR_TIME),
            load_filter_time: r(vars::tcu::LOAD_FILTER_TIME),
            load_hysteresis: r(vars::tcu::LOAD_HYSTERESIS),
            load_peak_decay_time: r(vars::tcu::LOAD_PEAK_DECAY_TIME),
            kickdown_load: r(vars::tcu::KICKDOWN_LOAD),
            kickdown_speed_fraction: r(vars::tcu::KICKDOWN_SPEED_FRACTION),
        };
        if tcu_params.downshift_low >= tcu_params.upshift_low
            || tcu_params.downshift_high >= tcu_params.upshift_high
        {
            return Err(
                "tcu: downshift speeds must lie below the upshift speeds (hysteresis)".into(),
            );
        }
        let hcu_params = HcuParams {
            z: 67.0 / 28.0,
            soc_target: r(vars::hcu::SOC_TARGET),
            soc_gain: r(vars::hcu::SOC_GAIN),
            regen_reserve: r(vars::hcu::REGEN_RESERVE),
            battery_energy: r(vars::hcu::BATTERY_ENERGY),
            mass: r(vars::driver::MASS_ESTIMATE),
            electric_soc_threshold: r(vars::hcu::ELECTRIC_SOC_THRESHOLD),
            electric_power_limit: r(vars::hcu::ELECTRIC_POWER_LIMIT),
            electric_speed_limit: r(vars::hcu::ELECTRIC_SPEED_LIMIT),
            crank_torque: r(vars::hcu::CRANK_TORQUE),
            launch_ice_speed: r(vars::hcu::LAUNCH_ICE_SPEED),
            ice_speed_gain: r(vars::hcu::ICE_SPEED_GAIN),
            k0_close_slip: r(vars::hcu::K0_CLOSE_SLIP),
            k0_open_speed: r(vars::hcu::K0_OPEN_SPEED),
            k0_current: r(vars::hcu::K0_CURRENT),
            brake_hold_torque: r(vars::hcu::BRAKE_HOLD_TORQUE),
            regen_speed_min: r(vars::hcu::REGEN_SPEED_MIN),
            stop_speed: r(vars::hcu::STOP_SPEED),
            boost: values.boolean(vars::hcu::BOOST),
            standstill_speed: driver_params.standstill_speed,
            wheel_radius: driver_params.wheel_radius,
            engine_drag: (15.0, 0.03),
        };
        Ok(Params {
            driver: driver_params,
            tcu: tcu_params,
            hcu: hcu_params,
            final_drive: r(vars::driver::FINAL_DRIVE_RATIO),
        })
    }
}

/// Declared [min, max] of the four Real commands, read once from the model description.
fn command_ranges() -> [(f64, f64); 4] {
    static RANGES: std::sync::OnceLock<[(f64, f64); 4]> = std::sync::OnceLock::new();
    *RANGES.get_or_init(|| {
        let range = |name: &str| {
            let v = vars::INFO
                .variable_by_name(name)
                .expect("command declared in the model description");
            (v.min.unwrap_or(f64::MIN), v.max.unwrap_or(f64::MAX))
        };
        [
            range("iceTorqueRequest"),
            range("mgTorqueRequest"),
            range("brakeTorqueRequest"),
            range("k0SolenoidCurrent"),
        ]
    })
}

impl HybridController {
    fn write_outputs(&self, values: &mut Values, c: &hcu::Commands) {
        // The commands stay within the declared ranges of the outputs, which are those of the
        // vehicle inputs they drive, so that the vehicle never has to clamp them.
        let [ice, mg, brake, k0] = command_ranges();
        values.set_boolean(vars::ICE_ON, c.ice_on);
        values.set_real(vars::ICE_TORQUE_REQUEST, c.ice_torque.clamp(ice.0, ice.1));
        values.set_real(vars::MG_TORQUE_REQUEST, c.mg_torque.clamp(mg.0, mg.1));
        values.set_real(
            vars::BRAKE_TORQUE_REQUEST,
            c.brake_torque.clamp(brake.0, brake.1),
        );
        values.set_real(vars::K0_SOLENOID_CURRENT, c.k0_current.clamp(k0.0, k0.1));
        values.set_integer(vars::GEAR_DEMAND, self.tcu.gear.clamp(-1, 6));
        values.set_boolean(vars::TRANSMISSION_LOCK, c.transmission_lock);
        values.set_boolean(vars::NEUTRAL, false);
        values.set_integer(vars::hcu::MODE, self.hcu.mode as i32);
        values.set_real(vars::driver::WHEEL_TORQUE_DEMAND, self.wheel_torque);
        values.set_real(vars::driver::SPEED_ERROR, self.driver.speed_error);
    }

    fn check_inputs(values: &Values) -> Result<(), String> {
        crate::model::check_finite(
            values,
            &[
                ("targetSpeed", vars::TARGET_SPEED),
                ("vehicleSpeed", vars::VEHICLE_SPEED),
                ("iceSpeed", vars::ICE_SPEED),
                ("mgSpeed", vars::MG_SPEED),
                ("iceTorqueMax", vars::ICE_TORQUE_MAX),
                ("mgTorqueMax", vars::MG_TORQUE_MAX),
                ("mgTorqueMin", vars::MG_TORQUE_MIN),
                ("torqueReductionRequest", vars::TORQUE_REDUCTION_REQUEST),
            ],
        )
    }

    fn control(&mut self, values: &Values, h: f64, log: &mut dyn Log) -> hcu::Commands {
        let target = values.real(vars::TARGET_SPEED);
        let speed = values.real(vars::VEHICLE_SPEED);
        self.wheel_torque = self
            .driver
            .wheel_torque(&self.driver_params, target, speed, h);
        let plant_gear = values.integer(vars::GEAR);
        // A driving gear for the ratio: the plant's, else the schedule's (which the TCU keeps
        // within 1..=6; clamped too, so that no gear can index outside the ratio table).
        let gear = if (1..=6).contains(&plant_gear) {
            plant_gear
        } else {
            self.tcu.gear.clamp(1, 6)
        };
        let input_per_wheel = 1.0 / (self.tcu_params.ratio[(gear - 1) as usize] * self.final_drive);
        let inputs = Inputs {
            target_speed: target,
            vehicle_speed: speed,
            ice_speed: values.real(vars::ICE_SPEED),
            mg_speed: values.real(vars::MG_SPEED),
            gear,
            k0_locked: values.boolean(vars::K0_LOCKED),
            ice_running: values.boolean(vars::ICE_RUNNING),
            ice_torque_max: values.real(vars::ICE_TORQUE_MAX),
            // Ordered: a plant (or a master) may send crossed limits, which every clamp
            // below would panic on (found by the property test).
            mg_torque_max: values
                .real(vars::MG_TORQUE_MAX)
                .max(values.real(vars::MG_TORQUE_MIN)),
            mg_torque_min: values
                .real(vars::MG_TORQUE_MIN)
                .min(values.real(vars::MG_TORQUE_MAX)),
            soc: values.real(vars::SOC),
            torque_reduction: values.real(vars::TORQUE_REDUCTION_REQUEST),
            wheel_torque: self.wheel_torque,
            input_per_wheel,
        };
        let before = self.hcu.mode;
        let commands = self.hcu.step(&self.hcu_params, &inputs);
        if self.hcu.mode != before {
            log_event!(
                log,
                "mode {:?} → {:?} at {:.2} m/s",
                before,
                self.hcu.mode,
                speed
            );
        }
        if commands.first_gear {
            self.tcu.force(1);
        } else {
            let available = (inputs.ice_torque_max + inputs.mg_torque_max).max(1.0);
            let load = self.wheel_torque * input_per_wheel / available;
            let wheel = speed / self.driver_params.wheel_radius;
            self.tcu.step(
                &self.tcu_params,
                wheel,
                self.final_drive,
                load,
                values.boolean(vars::SHIFT_ACTIVE),
                h,
            );
        }
        commands
    }
}

impl Model for HybridController {
    fn info() -> &'static ModelInfo {
        &vars::INFO
    }

    fn check_restored(&self, reference: &Self) -> Result<(), String> {
        use crate::model::{same, within};
        let r = reference;
        same("driver_params", &self.driver_params, &r.driver_params)?;
        same("tcu_params", &self.tcu_params, &r.tcu_params)?;
        same("hcu_params", &self.hcu_params, &r.hcu_params)?;
        same("final_drive", &self.final_drive, &r.final_drive)?;
        // The schedule's gear is a driving gear: the TCU starts in 1st and steps within 1..=6
        // (a crafted state with 0 indexed the ratio table at -1: found by the fuzz target
        // state_then_step).
        within("tcu.gear", f64::from(self.tcu.gear), 1.0, 6.0)
    }

    fn initialize(
        values: &mut Values,
        _start_time: f64,
        log: &mut dyn Log,
    ) -> Result<Self, String> {
        Self::check_inputs(values)?;
        let p = Params::read(values)?;
        let mut model = HybridController {
            driver_params: p.driver,
            tcu_params: p.tcu,
            hcu_params: p.hcu,
            final_drive: p.final_drive,
            driver: Driver::default(),
            tcu: Tcu::new(),
            hcu: Hcu::default(),
            wheel_torque: 0.0,
        };
        let commands = model.control(values, 0.01, log);
        model.driver = Driver::default();
        model.write_outputs(values, &commands);
        Ok(model)
    }

    /// The tunable parameters (driver gains, shift schedule and hysteresis, start-stop,
    /// electric-driving and regeneration thresholds, charge sustaining) are read again and
    /// take effect at the next step; the controller's state (driver integral, load filter,
    /// gear timer, mode) carries on.
    fn parameters_changed(&mut self, values: &Values, _log: &mut dyn Log) -> Result<(), String> {
        let p = Params::read(values)?;
        self.driver_params = p.driver;
        self.tcu_params = p.tcu;
        self.hcu_params = p.hcu;
        self.final_drive = p.final_drive;
        Ok(())
    }

    fn do_step(
        &mut self,
        values: &mut Values,
        _time: f64,
        step: f64,
        log: &mut dyn Log,
    ) -> Result<(), String> {
        Self::check_inputs(values)?;
        let commands = self.control(values, step, log);
        self.write_outputs(values, &commands);
        Ok(())
    }
}
