//! How a model type becomes instantiable through the C API: one `Registration` per model,
//! listed in `crate::models::REGISTRY`; fmi2Instantiate picks the entry by GUID.

use super::instance::{Component, Instance};
use super::logger::Logger;
use crate::model::Model;
use crate::variables::ModelInfo;

pub struct Registration {
    pub info: fn() -> &'static ModelInfo,
    pub create: fn(Logger) -> Box<dyn Component>,
}

impl Registration {
    pub const fn of<M: Model>() -> Self {
        Registration {
            info: M::info,
            create: create::<M>,
        }
    }
}

fn create<M: Model>(logger: Logger) -> Box<dyn Component> {
    Box::new(Instance::<M>::new(logger))
}
