//! How fmi2Instantiate and fmi3InstantiateCoSimulation make an instance of the model they
//! found by GUID or instantiation token ([`crate::models::find`]): the C layers' job for a
//! model type.

use super::instance::{Component, Instance, Interface};
use super::logger::Logger;
use crate::model::{Model, ModelVisitor};
use std::path::PathBuf;

/// Makes an instance; `resources` is the FMU's resources folder, or why it is unknown (see
/// [`super::resource_location`]).
pub struct Create {
    pub logger: Logger,
    pub resources: Result<PathBuf, String>,
    pub interface: Interface,
}

impl ModelVisitor for Create {
    type Output = Box<dyn Component>;

    fn visit<M: Model>(self) -> Box<dyn Component> {
        Box::new(Instance::<M>::new(
            self.logger,
            self.resources,
            self.interface,
        ))
    }
}
