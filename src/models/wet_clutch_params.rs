//! Reads the parameters of a [`WetClutch`](crate::components::wet_clutch::WetClutch) from a
//! model's values. Every model with a wet clutch declares the same parameter names under its
//! own prefix (none for the Clutch FMU, `C1.` … for the gearbox elements, `k0.` for the
//! hybrid's input clutch), so one macro serves all of them and the generated constants keep
//! the names checked at compile time.

/// `read_wet_clutch_params!(values, path::to::vars, "prefix.")` →
/// `Result<WetClutchParams, String>`.
#[macro_export]
macro_rules! read_wet_clutch_params {
    ($values:expr, $($m:ident)::+, $prefix:expr) => {{
        use $crate::components::table::Table1D;
        use $crate::components::valve::ValveParams;
        use $crate::components::clutch_actuator::ActuatorParams;
        use $crate::components::wet_clutch::{PlatePack, WetClutchParams};
        let values: &$crate::variables::Values = $values;
        let prefix: &str = $prefix;
        (|| -> Result<WetClutchParams, String> {
            let current: Vec<f64> = $($m)::+::valve::CURRENT.iter().map(|v| values.real(*v)).collect();
            let pressure: Vec<f64> = $($m)::+::valve::PRESSURE.iter().map(|v| values.real(*v)).collect();
            let params = WetClutchParams {
                valve: ValveParams {
                    characteristic: Table1D::new(current, pressure, &format!("{prefix}valve.current"))?,
                    time_constant: values.real($($m)::+::valve::TIME_CONSTANT),
                },
                actuator: ActuatorParams {
                    flow_conductance: values.real($($m)::+::FLOW_CONDUCTANCE),
                    clearance_volume: values.real($($m)::+::CLEARANCE_VOLUME),
                    piston_area: values.real($($m)::+::PISTON_AREA),
                    action_point_stroke: values.real($($m)::+::ACTION_POINT_STROKE),
                    max_stroke: values.real($($m)::+::MAX_STROKE),
                    spring_preload: values.real($($m)::+::RETURN_SPRING_PRELOAD),
                    spring_rate: values.real($($m)::+::RETURN_SPRING_RATE),
                    plate_stiffness: values.real($($m)::+::PLATE_STIFFNESS),
                    damping: values.real($($m)::+::PISTON_DAMPING),
                    seal_friction: values.real($($m)::+::PISTON_FRICTION),
                },
                plates: PlatePack {
                    surfaces: f64::from(values.integer($($m)::+::FRICTION_SURFACES)),
                    radius: values.real($($m)::+::EFFECTIVE_RADIUS),
                    friction_coefficient: values.real($($m)::+::FRICTION_COEFFICIENT),
                    static_ratio: values.real($($m)::+::STATIC_FRICTION_RATIO),
                },
            };
            params.validate(prefix)?;
            Ok(params)
        })()
    }};
}
