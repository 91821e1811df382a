//! The exported `fmi3*` functions: every common and co-simulation function of FMI 3.0. Each
//! is a thin adapter over the shared guard ([`crate::fmi_common::guard`]): pointers checked,
//! the call checked against the state machine, the body inside `catch_unwind`, every failure
//! a logged message and an error status. Functions of what this FMU does not offer (event
//! mode, clocks, configuration mode, derivatives, other interface types) refuse with a
//! message that names the capability flag saying so.

use super::stepping::{self, Extra, Fmi3};
use super::types::*;
use crate::fmi_common::guard::{
    self, c_str, caught, install_panic_hook, panic_message, slice, slice_mut,
};
use crate::fmi_common::instance::{CallResult, Component, Interface};
use crate::fmi_common::logger::{Logger, Sink};
use crate::fmi_common::registry::Create;
use crate::fmi_common::state_machine::Call;
use crate::models;
use crate::variables::ModelInfo;
use std::os::raw::c_char;
use std::path::PathBuf;

/// # Safety
/// `c` must be null or a pointer returned by `fmi3InstantiateCoSimulation`.
unsafe fn guarded(
    c: fmi3Instance,
    function: &str,
    call: Option<Call>,
    f: impl FnOnce(&mut dyn Component) -> CallResult,
) -> fmi3Status {
    // SAFETY: forwarded.
    unsafe { guard::guarded::<Fmi3>(c, function, call, |b| f(b.inner.as_mut())) }
}

/// A refusal of a function this FMU does not offer.
///
/// # Safety
/// As for [`guarded`].
unsafe fn not_offered(c: fmi3Instance, function: &str, why: &str) -> fmi3Status {
    // SAFETY: forwarded.
    unsafe { guarded(c, function, None, |_| Err(format!("not offered: {why}"))) }
}

fn check_counts(n_vr: usize, n_values: usize) -> Result<(), String> {
    if n_vr != n_values {
        return Err(format!(
            "nValues = {n_values} but nValueReferences = {n_vr}: this FMU has no Binary variables, so each value reference stands for one value"
        ));
    }
    Ok(())
}

/// The scalars' value references that `vr` stands for (each array's elements in row-major
/// order), checked to be `n_values` many: FMI 3.0 counts the elements of arrays in nValues.
fn scalars_of(comp: &dyn Component, vr: &[u32], n_values: usize) -> Result<Vec<u32>, String> {
    let arrays = comp.fmi3_arrays();
    let scalars = arrays.expand(vr)?;
    if scalars.len() != n_values {
        let counts: Vec<String> = vr
            .iter()
            .map(|r| format!("{r}: {}", arrays.len_of(*r)))
            .collect();
        return Err(format!(
            "nValues = {n_values} but the {} value reference(s) stand for {} value(s) (arrays count their elements; values by value reference: {})",
            vr.len(),
            scalars.len(),
            counts.join(", ")
        ));
    }
    Ok(scalars)
}

#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// # Safety
/// FMI 3.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    c: fmi3Instance,
    logging_on: fmi3Boolean,
    n_categories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    // SAFETY: pointers as the standard describes.
    unsafe {
        guarded(
            c,
            "fmi3SetDebugLogging",
            Some(Call::SetDebugLogging),
            |comp| {
                let list = slice(categories, n_categories, "categories")?;
                let mut names = Vec::with_capacity(list.len());
                for &s in list {
                    names.push(c_str(s).ok_or("a category name is NULL")?);
                }
                comp.logger_mut()
                    .set_debug_logging(logging_on != FMI3_FALSE, &names)?;
                Ok(Status::Ok)
            },
        )
    }
}

/// A message before there is an instance: through the host's callback if it gave one.
fn early_error(callback: fmi3LogMessageCallback, environment: fmi3InstanceEnvironment, msg: &str) {
    let logger = Logger::with_sink(Sink::Fmi3(callback), environment, "", false);
    logger.error(msg);
}

/// # Safety
/// Called by an FMI host with arguments as the FMI 3.0 standard describes.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    early_return_allowed: fmi3Boolean,
    _required_intermediate_variables: *const fmi3ValueReference,
    _n_required_intermediate_variables: usize,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    intermediate_update: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    install_panic_hook();
    let result = caught(|| {
        const NAME: &str = "fmi3InstantiateCoSimulation";
        // SAFETY: the host passes NUL-terminated strings or NULL.
        let name = unsafe { c_str(instance_name) }.unwrap_or_default();
        let logger = Logger::with_sink(
            Sink::Fmi3(log_message),
            instance_environment,
            &name,
            logging_on != FMI3_FALSE,
        );
        if log_message.is_none() {
            eprintln!("powertrain-fmu: {NAME}: no logMessage callback; messages go to stderr");
        }
        if name.is_empty() {
            logger.error(&format!("{NAME}: instanceName must be a non-empty string"));
            return std::ptr::null_mut();
        }
        if event_mode_used != FMI3_FALSE {
            logger.error(&format!(
                "{NAME}: eventModeUsed = true, but this FMU does not offer event mode (hasEventMode=\"false\"); instantiate it with eventModeUsed = false"
            ));
            return std::ptr::null_mut();
        }
        // SAFETY: as above.
        let Some(token) = (unsafe { c_str(instantiation_token) }) else {
            logger.error(&format!("{NAME}: instantiationToken is NULL"));
            return std::ptr::null_mut();
        };
        // SAFETY: as above. FMI 3.0 passes a native path (with a trailing separator).
        let resources = match unsafe { c_str(resource_path) } {
            Some(path) if !path.is_empty() => Ok(PathBuf::from(path)),
            _ => Err("the host passed no resourcePath (NULL)".to_owned()),
        };
        let create = Create {
            logger,
            resources,
            interface: Interface::Fmi3,
        };
        let key_of: fn(&ModelInfo) -> &str = |info| info.instantiation_token;
        let inner = match models::find_by(key_of, &token, create) {
            Ok(inner) => inner,
            Err(Create { logger, .. }) => {
                let guid = models::infos().iter().find(|i| i.guid == token);
                logger.error(&match guid {
                    Some(info) => format!(
                        "{NAME}: {token} is the FMI 2.0 GUID of {}, not its FMI 3.0 instantiationToken: the modelDescription.xml is not that of the FMI 3.0 FMU",
                        info.model_name
                    ),
                    None => format!(
                        "{NAME}: instantiationToken {token} is not that of any model in this binary; the modelDescription.xml and the binary do not belong together"
                    ),
                });
                return std::ptr::null_mut();
            }
        };
        let splits_steps = inner.splits_steps();
        let extra = Extra {
            early_return_allowed: early_return_allowed != FMI3_FALSE,
            intermediate_update,
            environment: instance_environment,
            in_intermediate_update: false,
            splits_steps,
        };
        guard::into_handle::<Fmi3>(inner, extra)
    });
    result.unwrap_or_else(|payload| {
        eprintln!(
            "powertrain-fmu: fmi3InstantiateCoSimulation: internal error (panic): {}",
            panic_message(payload.as_ref())
        );
        std::ptr::null_mut()
    })
}

/// # Safety
/// FMI 3.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    _instance_name: fmi3String,
    _instantiation_token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    _logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let _ = caught(|| {
        early_error(
            log_message,
            instance_environment,
            "fmi3InstantiateModelExchange: this FMU offers co-simulation only (no <ModelExchange> element)",
        )
    });
    std::ptr::null_mut()
}

/// # Safety
/// FMI 3.0 arguments.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    _instance_name: fmi3String,
    _instantiation_token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    _logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _clock_update: fmi3ClockUpdateCallback,
    _lock_preemption: fmi3LockPreemptionCallback,
    _unlock_preemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    let _ = caught(|| {
        early_error(
            log_message,
            instance_environment,
            "fmi3InstantiateScheduledExecution: this FMU offers co-simulation only (no <ScheduledExecution> element)",
        )
    });
    std::ptr::null_mut()
}

/// # Safety
/// `c` must be null or an instance from fmi3InstantiateCoSimulation; it is invalid afterwards.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
    // SAFETY: checked by `guard::component` (null and magic).
    if let Some(b) = unsafe { guard::component::<Fmi3>(c, "fmi3FreeInstance") } {
        if b.extra.in_intermediate_update {
            // fmi3DoStep is still running on this instance: freeing it now would pull the
            // instance from under it.
            b.inner.logger().error(
                "fmi3FreeInstance: not allowed inside the intermediateUpdate callback; the instance is kept",
            );
            return;
        }
    }
    // SAFETY: checked by `guard::free` (null and magic).
    unsafe { guard::free::<Fmi3>(c, "fmi3FreeInstance") }
}

/// # Safety
/// FMI 3.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    c: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    // SAFETY: c as the standard describes.
    unsafe {
        guarded(
            c,
            "fmi3EnterInitializationMode",
            Some(Call::EnterInitializationMode),
            |comp| {
                // FMI 3.0 folds FMI 2.0's fmi2SetupExperiment into this call.
                comp.setup_experiment(
                    (tolerance_defined != FMI3_FALSE).then_some(tolerance),
                    start_time,
                    (stop_time_defined != FMI3_FALSE).then_some(stop_time),
                )?;
                comp.enter_initialization_mode()
            },
        )
    }
}

macro_rules! simple_call {
    ($name:ident, $call:expr, $method:ident) => {
        /// # Safety
        /// FMI 3.0 arguments.
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: fmi3Instance) -> fmi3Status {
            // SAFETY: c as the standard describes.
            unsafe { guarded(c, stringify!($name), Some($call), |comp| comp.$method()) }
        }
    };
}

// With eventModeUsed = false, fmi3ExitInitializationMode leads to Step Mode directly.
simple_call!(
    fmi3ExitInitializationMode,
    Call::ExitInitializationMode,
    exit_initialization_mode
);
simple_call!(fmi3Terminate, Call::Terminate, terminate);
simple_call!(fmi3Reset, Call::Reset, reset);

macro_rules! refuse {
    ($name:ident ( $($arg:ident : $t:ty),* ), $why:expr) => {
        /// # Safety
        /// FMI 3.0 arguments.
        #[no_mangle]
        pub unsafe extern "C" fn $name(instance: fmi3Instance, $($arg: $t),*) -> fmi3Status {
            $(let _ = $arg;)*
            // SAFETY: the instance as the standard describes.
            unsafe { not_offered(instance, stringify!($name), $why) }
        }
    };
}

const NO_EVENT_MODE: &str =
    "this FMU has no event mode (hasEventMode=\"false\"): it is instantiated with eventModeUsed = false and goes from initialization to Step Mode directly";
const NO_CLOCKS: &str = "this FMU has no clocks";
const NO_STRUCTURAL: &str =
    "this FMU has no structural parameters, so there is no configuration mode";

refuse!(fmi3EnterEventMode(), NO_EVENT_MODE);
refuse!(fmi3EnterStepMode(), NO_EVENT_MODE);
refuse!(
    fmi3EvaluateDiscreteStates(),
    "fmi3EvaluateDiscreteStates (providesEvaluateDiscreteStates=\"false\")"
);
refuse!(
    fmi3UpdateDiscreteStates(
        _a: *mut fmi3Boolean,
        _b: *mut fmi3Boolean,
        _c_flag: *mut fmi3Boolean,
        _d: *mut fmi3Boolean,
        _e: *mut fmi3Boolean,
        _f: *mut fmi3Float64
    ),
    NO_EVENT_MODE
);
refuse!(fmi3EnterConfigurationMode(), NO_STRUCTURAL);
refuse!(fmi3ExitConfigurationMode(), NO_STRUCTURAL);

macro_rules! getter {
    ($name:ident, $t:ty, $convert:expr) => {
        /// # Safety
        /// FMI 3.0 arguments: `vr` holds `nvr` elements, `value` `n_values`.
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            value: *mut $t,
            n_values: usize,
        ) -> fmi3Status {
            // SAFETY: arrays of the announced lengths as the standard describes.
            unsafe {
                guarded(c, stringify!($name), Some(Call::Get), |comp| {
                    let vr = slice(vr, nvr, "valueReferences")?;
                    let scalars = scalars_of(comp, vr, n_values)?;
                    let out = slice_mut(value, n_values, "values")?;
                    $convert(comp, &scalars, out)
                })
            }
        }
    };
}

/// The value reference of FMI 3.0's independent variable `time`, which the FMI 3.0 model
/// description adds (no source description uses it; `cargo xtask dist` checks that).
pub const TIME_VALUE_REFERENCE: fmi3ValueReference = 0;

getter!(
    fmi3GetFloat64,
    fmi3Float64,
    |comp: &mut dyn Component, vr: &[u32], out: &mut [f64]| {
        if !vr.contains(&TIME_VALUE_REFERENCE) {
            return comp.get_real(vr, out);
        }
        for (r, o) in vr.iter().zip(out.iter_mut()) {
            if *r == TIME_VALUE_REFERENCE {
                *o = comp.time();
            } else {
                comp.get_real(std::slice::from_ref(r), std::slice::from_mut(o))?;
            }
        }
        Ok(Status::Ok)
    }
);
getter!(
    fmi3GetInt32,
    fmi3Int32,
    |comp: &mut dyn Component, vr: &[u32], out: &mut [i32]| comp.get_integer(vr, out)
);
getter!(
    fmi3GetBoolean,
    fmi3Boolean,
    |comp: &mut dyn Component, vr: &[u32], out: &mut [u8]| {
        let mut ints = vec![0i32; vr.len()];
        let status = comp.get_boolean(vr, &mut ints)?;
        for (o, i) in out.iter_mut().zip(ints) {
            *o = u8::from(i != 0);
        }
        Ok(status)
    }
);

macro_rules! setter {
    ($name:ident, $t:ty, $convert:expr) => {
        /// # Safety
        /// FMI 3.0 arguments: `vr` holds `nvr` elements, `value` `n_values`.
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            value: *const $t,
            n_values: usize,
        ) -> fmi3Status {
            // SAFETY: arrays of the announced lengths as the standard describes.
            unsafe {
                guarded(c, stringify!($name), Some(Call::Set), |comp| {
                    let vr = slice(vr, nvr, "valueReferences")?;
                    let scalars = scalars_of(comp, vr, n_values)?;
                    let values = slice(value, n_values, "values")?;
                    $convert(comp, &scalars, values)
                })
            }
        }
    };
}

setter!(
    fmi3SetFloat64,
    fmi3Float64,
    |comp: &mut dyn Component, vr: &[u32], v: &[f64]| comp.set_real(vr, v)
);
setter!(
    fmi3SetInt32,
    fmi3Int32,
    |comp: &mut dyn Component, vr: &[u32], v: &[i32]| comp.set_integer(vr, v)
);
setter!(
    fmi3SetBoolean,
    fmi3Boolean,
    |comp: &mut dyn Component, vr: &[u32], v: &[u8]| {
        let ints: Vec<i32> = v.iter().map(|b| i32::from(*b != 0)).collect();
        comp.set_boolean(vr, &ints)
    }
);

/// Getters and setters of types no model has: any value reference is refused (as unknown, or
/// as a variable of another type).
macro_rules! no_such_type {
    ($get:ident, $set:ident, $t:ty, $type_name:expr) => {
        getter!($get, $t, |comp: &mut dyn Component,
                           vr: &[u32],
                           _out: &mut [$t]| {
            comp.check_no_variables_of(vr, $type_name)
        });
        setter!($set, $t, |comp: &mut dyn Component,
                           vr: &[u32],
                           _v: &[$t]| {
            comp.check_no_variables_of(vr, $type_name)
        });
    };
}

no_such_type!(fmi3GetFloat32, fmi3SetFloat32, fmi3Float32, "Float32");
no_such_type!(fmi3GetInt8, fmi3SetInt8, fmi3Int8, "Int8");
no_such_type!(fmi3GetUInt8, fmi3SetUInt8, fmi3UInt8, "UInt8");
no_such_type!(fmi3GetInt16, fmi3SetInt16, fmi3Int16, "Int16");
no_such_type!(fmi3GetUInt16, fmi3SetUInt16, fmi3UInt16, "UInt16");
no_such_type!(fmi3GetUInt32, fmi3SetUInt32, fmi3UInt32, "UInt32");
no_such_type!(fmi3GetInt64, fmi3SetInt64, fmi3Int64, "Int64");
no_such_type!(fmi3GetUInt64, fmi3SetUInt64, fmi3UInt64, "UInt64");
no_such_type!(fmi3GetString, fmi3SetString, fmi3String, "String");

/// # Safety
/// FMI 3.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBinary(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    _sizes: *mut usize,
    _values: *mut fmi3Binary,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: vr holds nvr elements.
    unsafe {
        guarded(c, "fmi3GetBinary", Some(Call::Get), |comp| {
            check_counts(nvr, n_values)?;
            comp.check_no_variables_of(slice(vr, nvr, "valueReferences")?, "Binary")
        })
    }
}

/// # Safety
/// FMI 3.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBinary(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    _sizes: *const usize,
    _values: *const fmi3Binary,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: vr holds nvr elements.
    unsafe {
        guarded(c, "fmi3SetBinary", Some(Call::Set), |comp| {
            check_counts(nvr, n_values)?;
            comp.check_no_variables_of(slice(vr, nvr, "valueReferences")?, "Binary")
        })
    }
}

refuse!(
    fmi3GetClock(_vr: *const fmi3ValueReference, _n: usize, _v: *mut fmi3Clock),
    NO_CLOCKS
);
refuse!(
    fmi3SetClock(_vr: *const fmi3ValueReference, _n: usize, _v: *const fmi3Clock),
    NO_CLOCKS
);
refuse!(
    fmi3GetIntervalDecimal(
        _vr: *const fmi3ValueReference,
        _n: usize,
        _i: *mut fmi3Float64,
        _q: *mut fmi3IntervalQualifier
    ),
    NO_CLOCKS
);
refuse!(
    fmi3GetIntervalFraction(
        _vr: *const fmi3ValueReference,
        _n: usize,
        _counter: *mut fmi3UInt64,
        _r: *mut fmi3UInt64,
        _q: *mut fmi3IntervalQualifier
    ),
    NO_CLOCKS
);
refuse!(
    fmi3GetShiftDecimal(_vr: *const fmi3ValueReference, _n: usize, _s: *mut fmi3Float64),
    NO_CLOCKS
);
refuse!(
    fmi3GetShiftFraction(
        _vr: *const fmi3ValueReference,
        _n: usize,
        _counter: *mut fmi3UInt64,
        _r: *mut fmi3UInt64
    ),
    NO_CLOCKS
);
refuse!(
    fmi3SetIntervalDecimal(_vr: *const fmi3ValueReference, _n: usize, _i: *const fmi3Float64),
    NO_CLOCKS
);
refuse!(
    fmi3SetIntervalFraction(
        _vr: *const fmi3ValueReference,
        _n: usize,
        _counter: *const fmi3UInt64,
        _r: *const fmi3UInt64
    ),
    NO_CLOCKS
);
refuse!(
    fmi3SetShiftDecimal(_vr: *const fmi3ValueReference, _n: usize, _s: *const fmi3Float64),
    NO_CLOCKS
);
refuse!(
    fmi3SetShiftFraction(
        _vr: *const fmi3ValueReference,
        _n: usize,
        _counter: *const fmi3UInt64,
        _r: *const fmi3UInt64
    ),
    NO_CLOCKS
);
refuse!(
    fmi3GetNumberOfVariableDependencies(_vr: fmi3ValueReference, _n: *mut usize),
    "per-element dependencies (providesPerElementDependencies=\"false\"); the <ModelStructure> gives the dependencies"
);
refuse!(
    fmi3GetVariableDependencies(
        _dependent: fmi3ValueReference,
        _ei: *mut usize,
        _independents: *mut fmi3ValueReference,
        _eii: *mut usize,
        _kinds: *mut fmi3DependencyKind,
        _n: usize
    ),
    "per-element dependencies (providesPerElementDependencies=\"false\"); the <ModelStructure> gives the dependencies"
);
refuse!(
    fmi3GetDirectionalDerivative(
        _unknowns: *const fmi3ValueReference,
        _nu: usize,
        _knowns: *const fmi3ValueReference,
        _nk: usize,
        _seed: *const fmi3Float64,
        _ns: usize,
        _sensitivity: *mut fmi3Float64,
        _nsens: usize
    ),
    "directional derivatives (providesDirectionalDerivatives=\"false\")"
);
refuse!(
    fmi3GetAdjointDerivative(
        _unknowns: *const fmi3ValueReference,
        _nu: usize,
        _knowns: *const fmi3ValueReference,
        _nk: usize,
        _seed: *const fmi3Float64,
        _ns: usize,
        _sensitivity: *mut fmi3Float64,
        _nsens: usize
    ),
    "adjoint derivatives (providesAdjointDerivatives=\"false\")"
);
refuse!(
    fmi3GetOutputDerivatives(
        _vr: *const fmi3ValueReference,
        _nvr: usize,
        _orders: *const fmi3Int32,
        _values: *mut fmi3Float64,
        _n: usize
    ),
    "output derivatives (maxOutputDerivativeOrder=\"0\")"
);

/// # Safety
/// FMI 3.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    // SAFETY: state is a writable pointer; *state is NULL or a state of ours.
    unsafe {
        guarded(c, "fmi3GetFMUState", Some(Call::GetFmuState), |comp| {
            if state.is_null() {
                return Err("the FMUState argument is NULL".into());
            }
            *state = comp.get_fmu_state(*state)?;
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// FMI 3.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    // SAFETY: state is a state returned by fmi3GetFMUState/fmi3DeserializeFMUState.
    unsafe {
        guarded(c, "fmi3SetFMUState", Some(Call::SetFmuState), |comp| {
            comp.set_fmu_state(state)
        })
    }
}

/// # Safety
/// FMI 3.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    // SAFETY: state is a writable pointer to NULL or to a state of ours.
    unsafe {
        guarded(c, "fmi3FreeFMUState", Some(Call::FreeFmuState), |comp| {
            if state.is_null() {
                return Err("the FMUState argument is NULL".into());
            }
            comp.free_fmu_state(*state)?;
            *state = std::ptr::null_mut();
            Ok(Status::Ok)
        })
    }
}

/// # Safety
/// FMI 3.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    // SAFETY: size is writable; state is a state of ours.
    unsafe {
        guarded(
            c,
            "fmi3SerializedFMUStateSize",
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
/// FMI 3.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    c: fmi3Instance,
    state: fmi3FMUState,
    buffer: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    // SAFETY: buffer holds size writable bytes; state is a state of ours.
    unsafe {
        guarded(
            c,
            "fmi3SerializeFMUState",
            Some(Call::SerializeFmuState),
            |comp| {
                let bytes = comp.serialize_fmu_state(state)?;
                if size < bytes.len() {
                    return Err(format!(
                        "buffer of {size} bytes is too small: the state needs {} (see fmi3SerializedFMUStateSize)",
                        bytes.len()
                    ));
                }
                let out = slice_mut(buffer, bytes.len(), "serializedState")?;
                out.copy_from_slice(&bytes);
                Ok(Status::Ok)
            },
        )
    }
}

/// # Safety
/// FMI 3.0 arguments.
#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    c: fmi3Instance,
    buffer: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: buffer holds size bytes; state is writable.
    unsafe {
        guarded(
            c,
            "fmi3DeserializeFMUState",
            Some(Call::DeserializeFmuState),
            |comp| {
                if state.is_null() {
                    return Err("the FMUState argument is NULL".into());
                }
                let bytes = slice(buffer, size, "serializedState")?;
                let new_state = comp.deserialize_fmu_state(bytes)?;
                if !(*state).is_null() {
                    // A state to be overwritten: free it first.
                    comp.free_fmu_state(*state)?;
                }
                *state = new_state;
                Ok(Status::Ok)
            },
        )
    }
}

/// # Safety
/// FMI 3.0 arguments: the four output pointers must be writable (NULL is refused).
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3DoStep(
    c: fmi3Instance,
    current_communication_point: fmi3Float64,
    communication_step_size: fmi3Float64,
    no_set_fmu_state_prior_to_current_point: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    if event_handling_needed.is_null()
        || terminate_simulation.is_null()
        || early_return.is_null()
        || last_successful_time.is_null()
    {
        // SAFETY: c as the standard describes.
        return unsafe {
            guarded(c, "fmi3DoStep", None, |_| {
                Err("an output argument (eventHandlingNeeded, terminateSimulation, earlyReturn or lastSuccessfulTime) is NULL".into())
            })
        };
    }
    // SAFETY: c as the standard describes.
    let outcome = unsafe {
        stepping::do_step(
            c,
            current_communication_point,
            communication_step_size,
            no_set_fmu_state_prior_to_current_point != FMI3_FALSE,
        )
    };
    // SAFETY: the four pointers are non-null and writable per the contract.
    unsafe {
        // No event mode: never a request to handle an event; the models never end a run.
        *event_handling_needed = FMI3_FALSE;
        *terminate_simulation = FMI3_FALSE;
        *early_return = u8::from(outcome.early_return);
        *last_successful_time = outcome.last_successful_time;
    }
    outcome.status
}

// Model Exchange and Scheduled Execution: these FMUs declare neither, but importers (fmpy
// among them) load every function of fmi3Functions.h, so they exist and refuse.
const NO_MODEL_EXCHANGE: &str = "this FMU offers co-simulation only (no <ModelExchange>)";
const NO_SCHEDULED_EXECUTION: &str = "this FMU offers co-simulation only (no <ScheduledExecution>)";

refuse!(fmi3EnterContinuousTimeMode(), NO_MODEL_EXCHANGE);
refuse!(
    fmi3CompletedIntegratorStep(
        _no_prior: fmi3Boolean,
        _enter_event_mode: *mut fmi3Boolean,
        _terminate: *mut fmi3Boolean
    ),
    NO_MODEL_EXCHANGE
);
refuse!(fmi3SetTime(_time: fmi3Float64), NO_MODEL_EXCHANGE);
refuse!(
    fmi3SetContinuousStates(_x: *const fmi3Float64, _n: usize),
    NO_MODEL_EXCHANGE
);
refuse!(
    fmi3GetContinuousStateDerivatives(_dx: *mut fmi3Float64, _n: usize),
    NO_MODEL_EXCHANGE
);
refuse!(
    fmi3GetEventIndicators(_z: *mut fmi3Float64, _n: usize),
    NO_MODEL_EXCHANGE
);
refuse!(
    fmi3GetContinuousStates(_x: *mut fmi3Float64, _n: usize),
    NO_MODEL_EXCHANGE
);
refuse!(
    fmi3GetNominalsOfContinuousStates(_nominals: *mut fmi3Float64, _n: usize),
    NO_MODEL_EXCHANGE
);
refuse!(
    fmi3GetNumberOfEventIndicators(_n: *mut usize),
    NO_MODEL_EXCHANGE
);
refuse!(
    fmi3GetNumberOfContinuousStates(_n: *mut usize),
    NO_MODEL_EXCHANGE
);
refuse!(
    fmi3ActivateModelPartition(_clock: fmi3ValueReference, _time: fmi3Float64),
    NO_SCHEDULED_EXECUTION
);

#[cfg(test)]
mod tests {
    #[test]
    fn time_has_the_value_reference_the_model_descriptions_give_it() {
        assert_eq!(
            super::TIME_VALUE_REFERENCE,
            fmi_interface::FMI3_TIME_VALUE_REFERENCE
        );
    }

    #[test]
    fn no_model_uses_the_value_reference_of_time() {
        for info in crate::models::infos() {
            assert!(info.variable(super::TIME_VALUE_REFERENCE).is_none());
            assert_ne!(info.guid, info.instantiation_token);
        }
    }
}
