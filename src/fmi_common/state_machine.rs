//! The FMI 2.0 co-simulation state machine (FMI 2.0.4, section 4.2.4).

use std::fmt;

#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum FmiState {
    Instantiated,
    InitializationMode,
    /// "slaveInitialized / stepComplete": ready for fmi2DoStep.
    StepComplete,
    Terminated,
    Error,
    Fatal,
}

impl fmt::Display for FmiState {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = match self {
            FmiState::Instantiated => "Instantiated",
            FmiState::InitializationMode => "InitializationMode",
            FmiState::StepComplete => "StepComplete",
            FmiState::Terminated => "Terminated",
            FmiState::Error => "Error",
            FmiState::Fatal => "Fatal",
        };
        f.write_str(s)
    }
}

use FmiState::*;

/// The calls that depend on the state, and the states in which each is allowed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    Get,
    Set,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializeFmuState,
    DeserializeFmuState,
    DoStep,
    CancelStep,
    GetStatus,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
}

impl Call {
    pub fn allowed_in(self) -> &'static [FmiState] {
        match self {
            Call::SetDebugLogging | Call::Reset | Call::FreeFmuState => &[
                Instantiated,
                InitializationMode,
                StepComplete,
                Terminated,
                Error,
            ],
            Call::SetupExperiment | Call::EnterInitializationMode => &[Instantiated],
            Call::ExitInitializationMode => &[InitializationMode],
            Call::Terminate | Call::DoStep => &[StepComplete],
            Call::CancelStep => &[],
            Call::Get | Call::GetDirectionalDerivative => {
                &[InitializationMode, StepComplete, Terminated, Error]
            }
            Call::GetRealOutputDerivatives | Call::GetStatus => &[StepComplete, Terminated, Error],
            Call::Set | Call::SetRealInputDerivatives => {
                &[Instantiated, InitializationMode, StepComplete]
            }
            Call::GetFmuState
            | Call::SetFmuState
            | Call::SerializeFmuState
            | Call::DeserializeFmuState => &[
                Instantiated,
                InitializationMode,
                StepComplete,
                Terminated,
                Error,
            ],
        }
    }

    /// Ok if the call is allowed in `state`, else a message that says why not.
    pub fn check(self, state: FmiState) -> Result<(), String> {
        let allowed = self.allowed_in();
        if allowed.contains(&state) {
            return Ok(());
        }
        if allowed.is_empty() {
            return Err("not allowed: this FMU never has an asynchronous step pending".into());
        }
        let names: Vec<String> = allowed.iter().map(|s| s.to_string()).collect();
        Err(format!(
            "illegal call sequence: not allowed in state {state} (allowed in: {})",
            names.join(", ")
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn do_step_only_after_initialization() {
        assert!(Call::DoStep.check(Instantiated).is_err());
        assert!(Call::DoStep.check(InitializationMode).is_err());
        assert!(Call::DoStep.check(StepComplete).is_ok());
        assert!(Call::DoStep.check(Error).is_err());
    }

    #[test]
    fn nothing_but_free_in_fatal() {
        for call in [
            Call::Reset,
            Call::Get,
            Call::Set,
            Call::SetFmuState,
            Call::DoStep,
        ] {
            assert!(call.check(Fatal).is_err());
        }
    }
}
