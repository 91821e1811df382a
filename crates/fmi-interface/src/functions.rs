//! The C functions the library exports: every function an FMI 2.0 co-simulation FMU must
//! export (FMI 2.0.x, sections 2.1 and 4.2), every function of FMI 3.0 (fmi3Functions.h;
//! one library serves both FMUs of a model, as the symbols differ), and nothing else.
//!
//! `cargo xtask dist` checks every platform's binary against this list; `build.rs` writes it
//! as the Windows module-definition file, because zig's Windows linker otherwise exports every
//! global symbol of the Rust runtime as well.

pub const FMI2_CO_SIMULATION: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// FMI 3.0: every function of fmi3Functions.h, in its order: the common ones, Model
/// Exchange, co-simulation and Scheduled Execution. The FMUs are co-simulation only, and the
/// standard asks for the common and co-simulation functions; the others exist because
/// importers (fmpy among them) load every function when they load the library. They refuse
/// with a message.
pub const FMI3_CO_SIMULATION: [&str; 75] = [
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
    "fmi3ActivateModelPartition",
];

/// Everything the library exports: FMI 2.0 and FMI 3.0 co-simulation.
pub fn exported() -> Vec<&'static str> {
    FMI2_CO_SIMULATION
        .iter()
        .chain(FMI3_CO_SIMULATION.iter())
        .copied()
        .collect()
}

/// A Windows module-definition (`.def`) file that exports exactly `functions`.
pub fn module_definition(library: &str, functions: &[&str]) -> String {
    let mut def = format!("LIBRARY {library}\nEXPORTS\n");
    for name in functions {
        def.push_str("    ");
        def.push_str(name);
        def.push('\n');
    }
    def
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_each_function_once() {
        let mut names = FMI2_CO_SIMULATION.to_vec();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), FMI2_CO_SIMULATION.len());
        assert!(names.iter().all(|n| n.starts_with("fmi2")));
    }

    #[test]
    fn lists_each_fmi3_function_once() {
        let mut names = FMI3_CO_SIMULATION.to_vec();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), FMI3_CO_SIMULATION.len());
        assert!(names.iter().all(|n| n.starts_with("fmi3")));
        assert_eq!(exported().len(), 34 + FMI3_CO_SIMULATION.len());
    }

    #[test]
    fn writes_a_def_file() {
        let def = module_definition("x", &["fmi2DoStep", "fmi2Reset"]);
        assert_eq!(def, "LIBRARY x\nEXPORTS\n    fmi2DoStep\n    fmi2Reset\n");
    }
}
