//! The exported `fmi2*` functions. Each one is a thin, guarded adapter: it checks the pointers
//! it is given, checks the call against the state machine, runs the instance method inside
//! `catch_unwind` (a panic never crosses the C boundary) and turns any failure into a logged
//! message and an error status.

use super::types::*;
use crate::fmi_common::guard::{
    self, c_str, caught, install_panic_hook, panic_message, slice, slice_mut,
};
use crate::fmi_common::instance::{CallResult, Component, Interface};
use crate::fmi_common::logger::Logger;
use crate::fmi_common::registry::Create;
use crate::fmi_common::state_machine::Call;
use crate::models;
use std::os::raw::c_char;

/// The FMI 2.0 flavour of the shared guard: its own magic number, so that an FMI 3.0
/// instance handed to an `fmi2*` function is refused.
struct Fmi2;

impl guard::Api for Fmi2 {
    const MAGIC: u64 = 0x5054_464d_5549_4e53; // "PTFMUINS"
    const HANDLE: &'static str = "fmi2Component";
    type Extra = ();
}

/// Runs `f` on the instance behind `c` with all the guards. `call` is the state-machine rule.
///
/// # Safety
/// `c` must be null or a pointer returned by `fmi2Instantiate` (live or freed-but-unreused).
unsafe fn guarded(
    c: fmi2Component,
    function: &str,
    call: Option<Call>,
    f: impl FnOnce(&mut dyn Component) -> CallResult,
) -> fmi2Status {
    // SAFETY: forwarded.
    unsafe { guard::guarded::<Fmi2>(c, function, call, |b| f(b.inner.as_mut())) }
}

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// Called by an FMI host with arguments as the FMI 2.0 standard describes.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    install_panic_hook();
    let result = caught(|| {
        if functions.is_null() {
            eprintln!("powertrain-fmu: fmi2Instantiate: the callback functions pointer is NULL");
            return std::ptr::null_mut();
        }
        // SAFETY: non-null, and the host passes a valid fmi2CallbackFunctions.
        let functions = unsafe { &*functions };
        // SAFETY: the host passes NUL-terminated strings or NULL.
        let name = unsafe { c_str(instance_name) }.unwrap_or_default();
        let logger = Logger::new(
            functions.logger,
            functions.component_environment,
            &name,
            logging_on != FMI2_FALSE,
        );
        if functions.logger.is_none() {
            eprintln!("powertrain-fmu: fmi2Instantiate: no logger callback; messages go to stderr");
        }
        if name.is_empty() {
            logger.error("fmi2Instantiate: instanceName must be a non-empty string");
            return std::ptr::null_mut();
        }
        if fmu_type != FMI2_CO_SIMULATION {
            logger.error("fmi2Instantiate: this FMU supports only fmi2CoSimulation");
            return std::ptr::null_mut();
        }
        // SAFETY: as above.
        let Some(guid) = (unsafe { c_str(guid) }) else {
            logger.error("fmi2Instantiate: fmuGUID is NULL");
            return std::ptr::null_mut();
        };
        // SAFETY: as above.
        let resources = match unsafe { c_str(resource_location) } {
            Some(uri) => super::resource_location::to_path(&uri),
            None => Err("the host passed no fmuResourceLocation (NULL)".to_owned()),
        };
        let create = Create {
            logger,
            resources,
            interface: Interface::Fmi2,
        };
        let inner = match models::find(&guid, create) {
            Ok(inner) => inner,
            Err(Create { logger, .. }) => {
                logger.error(&format!(
                    "fmi2Instantiate: GUID {guid} is not that of any model in this binary; the modelDescription.xml and the binary do not belong together"
                ));
                return std::ptr::null_mut();
            }
        };
        guard::into_handle::<Fmi2>(inner, ())
    });
    result.unwrap_or_else(|payload| {
        eprintln!(
            "powertrain-fmu: fmi2Instantiate: internal error (panic): {}",
            panic_message(payload.as_ref())
        );
        std::ptr::null_mut()
    })
}

/// # Safety
/// `c` must be null or an instance from fmi2Instantiate; it is invalid afterwards.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // SAFETY: checked by `guard::free` (null and magic).
    unsafe { guard::free::<Fmi2>(c, "fmi2FreeInstance") }
}

/// # Safety
/// FMI 2.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: pointers as the standard describes.
    unsafe {
        guarded(
            c,
            "fmi2SetDebugLogging",
            Some(Call::SetDebugLogging),
            |comp| {
                let list = slice(categories, n_categories, "categories")?;
                let mut names = Vec::with_capacity(list.len());
                for &s in list {
                    names.push(c_str(s).ok_or("a category name is NULL")?);
                }
                comp.logger_mut()
                    .set_debug_logging(logging_on != FMI2_FALSE, &names)?;
                Ok(Status::Ok)
            },
        )
    }
}

/// # Safety
/// FMI 2.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    // SAFETY: c as the standard describes.
    unsafe {
        guarded(
            c,
            "fmi2SetupExperiment",
            Some(Call::SetupExperiment),
            |comp| {
                comp.setup_experiment(
                    (tolerance_defined != FMI2_FALSE).then_some(tolerance),
                    start_time,
                    (stop_time_defined != FMI2_FALSE).then_some(stop_time),
                )
            },
        )
    }
}

macro_rules! simple_call {
    ($name:ident, $call:expr, $method:ident) => {
        /// # Safety
        /// FMI 2.0 arguments.
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: fmi2Component) -> fmi2Status {
            // SAFETY: c as the standard describes.
            unsafe { guarded(c, stringify!($name), Some($call), |comp| comp.$method()) }
        }
    };
}

simple_call!(
    fmi2EnterInitializationMode,
    Call::EnterInitializationMode,
    enter_initialization_mode
);
simple_call!(
    fmi2ExitInitializationMode,
    Call::ExitInitializationMode,
    exit_initialization_mode
);
simple_call!(fmi2Terminate, Call::Terminate, terminate);
simple_call!(fmi2Reset, Call::Reset, reset);

macro_rules! getter {
    ($name:ident, $t:ty, $method:ident) => {
        /// # Safety
        /// FMI 2.0 arguments: `vr` and `value` hold `nvr` elements.
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut $t,
        ) -> fmi2Status {
            // SAFETY: arrays of nvr elements as the standard describes.
            unsafe {
                guarded(c, stringify!($name), Some(Call::Get), |comp| {
                    let vr = slice(vr, nvr, "vr")?;
                    let out = slice_mut(value, nvr, "value")?;
                    comp.$method(vr, out)
                })
            }
        }
    };
}

getter!(fmi2GetReal, fmi2Real, get_real);
getter!(fmi2GetInteger, fmi2Integer, get_integer);
getter!(fmi2GetBoolean, fmi2Boolean, get_boolean);

macro_rules! setter {
    ($name:ident, $t:ty, $method:ident) => {
        /// # Safety
        /// FMI 2.0 arguments: `vr` and `value` hold `nvr` elements.
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const $t,
        ) -> fmi2Status {
            // SAFETY: arrays of nvr elements as the standard describes.
            unsafe {
                guarded(c, stringify!($name), Some(Call::Set), |comp| {
                    let vr = slice(vr, nvr, "vr")?;
                    let values = slice(value, nvr, "value")?;
                    comp.$method(vr, values)
                })
            }
        }
    };
}

setter!(fmi2SetReal, fmi2Real, set_real);
setter!(fmi2SetInteger, fmi2Integer, set_integer);
setter!(fmi2SetBoolean, fmi2Boolean, set_boolean);

/// # Safety
/// FMI 2.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: vr holds nvr elements.
    unsafe {
        guarded(c, "fmi2GetString", Some(Call::Get), |comp| {
            comp.check_no_variables_of(slice(vr, nvr, "vr")?, "String")
        })
    }
}

/// # Safety
/// FMI 2.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: vr holds nvr elements.
    unsafe {
        guarded(c, "fmi2SetString", Some(Call::Set), |comp| {
            comp.check_no_variables_of(slice(vr, nvr, "vr")?, "String")
        })
    }
}

/// # Safety
/// FMI 2.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: state is a writable pointer; *state is NULL or a state of ours.
    unsafe {
        guarded(c, "fmi2GetFMUstate", Some(Call::GetFmuState), |comp| {
            if state.is_null() {
                return Err("the FMUstate argument is NULL".into());
            }
            *state = comp.get_fmu_state(*state)?;
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// FMI 2.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    // SAFETY: state is a state returned by fmi2GetFMUstate/fmi2DeSerializeFMUstate.
    unsafe {
        guarded(c, "fmi2SetFMUstate", Some(Call::SetFmuState), |comp| {
            comp.set_fmu_state(state)
        })
    }
}

/// # Safety
/// FMI 2.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: state is a writable pointer to NULL or to a state of ours.
    unsafe {
        guarded(c, "fmi2FreeFMUstate", Some(Call::FreeFmuState), |comp| {
            if state.is_null() {
                return Err("the FMUstate argument is NULL".into());
            }
            comp.free_fmu_state(*state)?;
            *state = std::ptr::null_mut();
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// FMI 2.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: size is writable; state is a state of ours.
    unsafe {
        guarded(
            c,
            "fmi2SerializedFMUstateSize",
            Some(Call::SerializeFmuState),
            |comp| {
                if size.is_null() {
                    return Err("the size argument is NULL".into());
                }
                *size = comp.serialize_fmu_state(state)?.len();
                Ok(Status::Ok)
            },
        )
    }
}

/// # Safety
/// FMI 2.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    state: fmi2FMUstate,
    buffer: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: buffer holds size writable bytes; state is a state of ours.
    unsafe {
        guarded(
            c,
            "fmi2SerializeFMUstate",
            Some(Call::SerializeFmuState),
            |comp| {
                let bytes = comp.serialize_fmu_state(state)?;
                if size < bytes.len() {
                    return Err(format!(
                    "buffer of {size} bytes is too small: the state needs {} (see fmi2SerializedFMUstateSize)",
                    bytes.len()
                ));
                }
                let out = slice_mut(buffer as *mut u8, bytes.len(), "serializedState")?;
                out.copy_from_slice(&bytes);
                Ok(Status::Ok)
            },
        )
    }
}

/// # Safety
/// FMI 2.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    buffer: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: buffer holds size bytes; state is writable.
    unsafe {
        guarded(
            c,
            "fmi2DeSerializeFMUstate",
            Some(Call::DeserializeFmuState),
            |comp| {
                if state.is_null() {
                    return Err("the FMUstate argument is NULL".into());
                }
                let bytes = slice(buffer as *const u8, size, "serializedState")?;
                let new_state = comp.deserialize_fmu_state(bytes)?;
                if !(*state).is_null() {
                    // The standard allows passing a state to be overwritten: free it first.
                    comp.free_fmu_state(*state)?;
                }
                *state = new_state;
                Ok(Status::Ok)
            },
        )
    }
}

/// # Safety
/// FMI 2.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _unknown: *const fmi2ValueReference,
    _n_unknown: usize,
    _known: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: c as the standard describes.
    unsafe {
        guarded(
            c,
            "fmi2GetDirectionalDerivative",
            Some(Call::GetDirectionalDerivative),
            |_| {
                Err("not provided: the model description declares providesDirectionalDerivative=\"false\"".into())
            },
        )
    }
}

/// # Safety
/// FMI 2.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: c as the standard describes.
    unsafe {
        guarded(
            c,
            "fmi2SetRealInputDerivatives",
            Some(Call::SetRealInputDerivatives),
            |_| {
                Err("not supported: the model description declares canInterpolateInputs=\"false\"; inputs are held constant over a step".into())
            },
        )
    }
}

/// # Safety
/// FMI 2.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: c as the standard describes.
    unsafe {
        guarded(
            c,
            "fmi2GetRealOutputDerivatives",
            Some(Call::GetRealOutputDerivatives),
            |_| {
                Err(
                    "not supported: the model description declares maxOutputDerivativeOrder=\"0\""
                        .into(),
                )
            },
        )
    }
}

/// # Safety
/// FMI 2.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: c as the standard describes.
    unsafe {
        guarded(c, "fmi2DoStep", Some(Call::DoStep), |comp| {
            comp.do_step(
                current_communication_point,
                communication_step_size,
                no_set_fmu_state_prior_to_current_point != FMI2_FALSE,
            )
        })
    }
}

/// # Safety
/// FMI 2.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // SAFETY: c as the standard describes.
    unsafe {
        guarded(c, "fmi2CancelStep", Some(Call::CancelStep), |_| {
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// FMI 2.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    // SAFETY: value is writable.
    unsafe {
        guarded(c, "fmi2GetStatus", Some(Call::GetStatus), |_| {
            if value.is_null() {
                return Err("the value argument is NULL".into());
            }
            // FMI 2.0 (section 4.2.3): fmi2DoStepStatus and fmi2PendingStatus apply only after
            // fmi2DoStep returned fmi2Pending, which this FMU never does (its steps complete
            // synchronously); fmi2GetStatus defines no other kinds. A status that does not
            // apply is answered with fmi2Discard, *value untouched and the state unchanged.
            let _ = kind;
            Ok(Status::Discard)
        })
    }
}

/// # Safety
/// FMI 2.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: value is writable.
    unsafe {
        guarded(c, "fmi2GetRealStatus", Some(Call::GetStatus), |comp| {
            if value.is_null() {
                return Err("the value argument is NULL".into());
            }
            if kind != FMI2_LAST_SUCCESSFUL_TIME {
                return Ok(Status::Discard);
            }
            *value = comp.last_successful_time();
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// FMI 2.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: c as the standard describes.
    unsafe {
        guarded(c, "fmi2GetIntegerStatus", Some(Call::GetStatus), |_| {
            // FMI 2.0 defines no Integer status kinds.
            Ok(Status::Discard)
        })
    }
}

/// # Safety
/// FMI 2.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: value is writable.
    unsafe {
        guarded(c, "fmi2GetBooleanStatus", Some(Call::GetStatus), |_| {
            if value.is_null() {
                return Err("the value argument is NULL".into());
            }
            if kind != FMI2_TERMINATED {
                return Ok(Status::Discard);
            }
            // The models never ask the master to end the simulation.
            *value = FMI2_FALSE;
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// FMI 2.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: value is writable.
    unsafe {
        guarded(c, "fmi2GetStringStatus", Some(Call::GetStatus), |_| {
            if value.is_null() {
                return Err("the value argument is NULL".into());
            }
            // fmi2PendingStatus is the only String status kind and applies only while an
            // asynchronous step is pending, which never happens here (see fmi2GetStatus).
            let _ = kind;
            Ok(Status::Discard)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi_common::logger;

    #[test]
    fn every_model_declares_the_log_categories_the_logger_uses() {
        for info in models::infos().iter().copied() {
            assert_eq!(
                info.log_categories,
                &logger::CATEGORIES,
                "{}",
                info.model_name
            );
        }
    }

    #[test]
    fn guids_are_unique() {
        let infos = models::infos();
        for (i, a) in infos.iter().enumerate() {
            for b in &infos[i + 1..] {
                assert_ne!(a.guid, b.guid);
            }
        }
    }
}
