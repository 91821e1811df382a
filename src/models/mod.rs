//! The models. Each lives in its own folder with its variables (generated from
//! `modelDescription/<Model>.xml`) and its documentation; adding a model means adding its
//! folder, its XML, and one line to the `models!` list below.

pub mod clutch;
pub mod drive_cycle;
pub mod gearbox;
pub mod hybrid_controller;
pub mod hybrid_vehicle;

mod transmission_params;
mod wet_clutch_params;

use crate::model::{Model, ModelVisitor};
use crate::variables::ModelInfo;

/// The one list of models: [`infos`] lists them, [`find`] picks one by GUID.
macro_rules! models {
    ($($model:ty),+ $(,)?) => {
        /// Every model this library can instantiate.
        pub fn infos() -> &'static [&'static ModelInfo] {
            static INFOS: std::sync::OnceLock<Vec<&'static ModelInfo>> =
                std::sync::OnceLock::new();
            INFOS.get_or_init(|| vec![$(<$model as Model>::info()),+])
        }

        /// Does `visitor`'s job with the model whose GUID is `guid`; gives the visitor back
        /// if no model has that GUID.
        pub fn find<V: ModelVisitor>(guid: &str, visitor: V) -> Result<V::Output, V> {
            find_by(|info| info.guid, guid, visitor)
        }

        /// As [`find`], by another identity of the model (`key_of`, e.g. the FMI 3.0
        /// instantiation token).
        pub fn find_by<V: ModelVisitor>(
            key_of: fn(&ModelInfo) -> &str,
            key: &str,
            visitor: V,
        ) -> Result<V::Output, V> {
            $(
                if key_of(<$model as Model>::info()) == key {
                    return Ok(visitor.visit::<$model>());
                }
            )+
            Err(visitor)
        }
    };
}

models!(
    clutch::Clutch,
    gearbox::Gearbox,
    hybrid_vehicle::HybridVehicle,
    hybrid_controller::HybridController,
    drive_cycle::DriveCycle,
);

#[cfg(test)]
mod tests {
    use super::{clutch, gearbox, hybrid_controller, hybrid_vehicle};
    use crate::model::{Model, NoLog};
    use crate::variables::{Causality, Values, VarType, Variability, VariableInfo};

    /// A value 1 % away from `x`, inside the declared range (small, so that rules between
    /// parameters, such as the shift schedule's hysteresis, still hold).
    fn nearby(x: f64, v: &VariableInfo) -> f64 {
        let span = v.max.zip(v.min).map_or(1.0, |(hi, lo)| hi - lo);
        let step = if x != 0.0 {
            0.01 * x.abs()
        } else {
            0.01 * span
        };
        let up = x + step;
        if v.in_range(up) {
            up
        } else {
            x - step
        }
    }

    /// Every tunable parameter reaches the model: changed after initialization, it changes the
    /// model (its serialized form, which the FMU state carries), so no parameter is declared
    /// tunable in the XML and then ignored. Each is a parameter with a start value.
    fn tunables_reach_the_model<M: Model>() -> usize {
        let info = M::info();
        let mut values = Values::from_start(info);
        let base = M::initialize(&mut values, 0.0, &mut NoLog).expect("initialize");
        let before = bincode::serialize(&base).unwrap();
        let mut count = 0;
        for v in info
            .variables
            .iter()
            .filter(|v| v.variability == Variability::Tunable)
        {
            assert_eq!(v.causality, Causality::Parameter, "{}", v.name);
            let mut tuned = values.clone();
            match v.var_type {
                VarType::Real => tuned.reals[v.index] = nearby(tuned.reals[v.index], v),
                VarType::Integer => {
                    let x = tuned.integers[v.index];
                    let up = x + 1;
                    tuned.integers[v.index] = if v.in_range(f64::from(up)) { up } else { x - 1 };
                }
                VarType::Boolean => tuned.booleans[v.index] = !tuned.booleans[v.index],
            }
            let mut model = base.clone();
            model
                .parameters_changed(&tuned, &mut NoLog)
                .unwrap_or_else(|e| panic!("{}: {e}", v.name));
            assert_ne!(
                bincode::serialize(&model).unwrap(),
                before,
                "{} is declared tunable but {} ignores a change of it",
                v.name,
                info.model_name
            );
            count += 1;
        }
        count
    }

    #[test]
    fn every_tunable_parameter_reaches_its_model() {
        assert_eq!(tunables_reach_the_model::<clutch::Clutch>(), 0);
        assert_eq!(tunables_reach_the_model::<gearbox::Gearbox>(), 47);
        assert_eq!(
            tunables_reach_the_model::<hybrid_vehicle::HybridVehicle>(),
            48 // gearbox.shift.* and battery.auxiliaryPower
        );
        assert_eq!(
            tunables_reach_the_model::<hybrid_controller::HybridController>(),
            22
        );
    }
}
