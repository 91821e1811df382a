//! fmi3DoStep with intermediate update and early return.
//!
//! A master that gave an `intermediateUpdate` callback, or allowed early return, gets the
//! communication step split into the model's internal steps (its `maxInternalStep` grid): after
//! each, the outputs are those of that internal step and the callback is called (Intermediate
//! Update Mode: getters only). The step returns early after an internal step in which the
//! model reported a discrete event (clutch lock-up or break-away, shift start and end, engine
//! firing and stall), when early return is allowed, or when the master asked for it in the
//! callback. Every internal step runs the same model call as inside an unsplit step, so both
//! ways give the same bits. A master that wants neither gets the FMI 2.0 path unchanged.
//!
//! The callback is called with no Rust reference into the instance alive, so that the
//! getters it calls can borrow the instance afresh.

use super::types::*;
use crate::fmi_common::guard::{self, ComponentBox};
use crate::fmi_common::instance::StepPlan;
use crate::fmi_common::state_machine::{Call, FmiState};
use crate::number_text::Num;

/// The FMI 3.0 flavour of the shared guard.
pub struct Fmi3;

/// What an FMI 3.0 instance has beyond the shared instance.
pub struct Extra {
    pub early_return_allowed: bool,
    pub intermediate_update: fmi3IntermediateUpdateCallback,
    pub environment: fmi3InstanceEnvironment,
    /// Inside the intermediateUpdate callback: only getters are allowed.
    pub in_intermediate_update: bool,
    /// Whether the model has internal steps to split a communication step into.
    pub splits_steps: bool,
}

impl Default for Extra {
    fn default() -> Self {
        Extra {
            early_return_allowed: false,
            intermediate_update: None,
            environment: std::ptr::null_mut(),
            in_intermediate_update: false,
            splits_steps: false,
        }
    }
}

// SAFETY: the environment pointer is opaque to us and only handed back to the host's callback,
// which the standard requires to be callable from whatever thread uses the instance.
unsafe impl Send for Extra {}

impl guard::Api for Fmi3 {
    const MAGIC: u64 = 0x5054_464d_5533_494e; // "PTFMU3IN"
    const HANDLE: &'static str = "fmi3Instance";
    type Extra = Extra;

    fn check(extra: &Extra, call: Option<Call>, function: &str) -> Result<(), String> {
        if extra.in_intermediate_update && call != Some(Call::Get) {
            return Err(format!(
                "{function} is not allowed inside the intermediateUpdate callback: this FMU \
                 allows only getters there (intermediateVariableSetRequested = false)"
            ));
        }
        Ok(())
    }
}

/// What fmi3DoStep hands back through its output arguments.
pub struct StepOutcome {
    pub status: fmi3Status,
    pub early_return: bool,
    pub last_successful_time: f64,
}

/// Runs fmi3DoStep on the instance behind `c`.
///
/// # Safety
/// `c` must be null or an instance of this layer.
pub unsafe fn do_step(c: fmi3Instance, time: f64, step: f64, no_prior_state: bool) -> StepOutcome {
    const NAME: &str = "fmi3DoStep";
    let mut plan: Option<StepPlan> = None;
    // SAFETY: forwarded.
    let status = unsafe {
        guard::guarded::<Fmi3>(c, NAME, Some(Call::DoStep), |b: &mut ComponentBox<Fmi3>| {
            let split = b.extra.splits_steps
                && (b.extra.intermediate_update.is_some() || b.extra.early_return_allowed);
            if split {
                plan = Some(b.inner.plan_step(time, step)?);
                Ok(Status::Ok)
            } else {
                b.inner.do_step(time, step, no_prior_state)
            }
        })
    };
    let Some(plan) = plan else {
        // SAFETY: forwarded.
        return unsafe { outcome(c, status, false, time) };
    };
    // SAFETY: forwarded.
    unsafe { run_plan(c, &plan) }
}

/// The internal steps of `plan`, with the callback after each.
///
/// # Safety
/// As for [`do_step`]; the instance was checked by the caller.
unsafe fn run_plan(c: fmi3Instance, plan: &StepPlan) -> StepOutcome {
    const NAME: &str = "fmi3DoStep";
    let mut worst = Status::Ok.c();
    let mut requested: Option<f64> = None;
    for k in 0..plan.n {
        let mut event = false;
        let mut callback = None;
        let mut environment = std::ptr::null_mut();
        let mut early_return_allowed = false;
        // SAFETY: forwarded; no reference into the instance outlives this call.
        let status = unsafe {
            guard::guarded::<Fmi3>(c, NAME, None, |b| {
                let r = b.inner.do_substep(plan, k)?;
                event = r.event;
                callback = b.extra.intermediate_update;
                environment = b.extra.environment;
                early_return_allowed = b.extra.early_return_allowed;
                if callback.is_some() {
                    b.extra.in_intermediate_update = true;
                }
                Ok(r.status)
            })
        };
        worst = worst.max(status);
        let t = plan.end_of(k);
        if status >= Status::Error.c() {
            // SAFETY: forwarded.
            return unsafe { outcome(c, worst, false, t) };
        }
        let last_step = k + 1 == plan.n;
        if let Some(cb) = callback {
            let mut early_requested = FMI3_FALSE;
            let mut early_time = t;
            // SAFETY: the host's callback, called as FMI 3.0 (section 4.2.2) describes, with
            // valid pointers to our locals; no Rust reference into the instance is alive.
            unsafe {
                cb(
                    environment,
                    t,
                    FMI3_FALSE,
                    FMI3_TRUE,
                    FMI3_TRUE,
                    if early_return_allowed && !last_step {
                        FMI3_TRUE
                    } else {
                        FMI3_FALSE
                    },
                    &mut early_requested,
                    &mut early_time,
                );
            }
            // SAFETY: forwarded; leaves Intermediate Update Mode.
            if let Some(b) = unsafe { guard::component::<Fmi3>(c, NAME) } {
                b.extra.in_intermediate_update = false;
                if b.inner.state() != FmiState::StepComplete {
                    // A call in the callback failed: the step ends with the instance's error.
                    b.inner.logger().error(&format!(
                        "{NAME}: stopped at t = {} s: a call in the intermediateUpdate callback failed",
                        Num(t)
                    ));
                    // SAFETY: forwarded.
                    return unsafe { outcome(c, Status::Error.c(), false, t) };
                }
                if early_requested != FMI3_FALSE && early_return_allowed {
                    let when = if early_time.is_finite() {
                        early_time
                    } else {
                        t
                    };
                    if when < t {
                        b.inner.logger().warning(&format!(
                            "{NAME}: early return requested at t = {} s, before the internal step just completed at {} s: returning at {} s",
                            Num(when),
                            Num(t),
                            Num(t)
                        ));
                    }
                    requested = Some(when);
                }
            }
        }
        if last_step {
            break;
        }
        let master_wants = requested.is_some_and(|when| when <= t);
        if early_return_allowed && (event || master_wants) {
            // SAFETY: forwarded.
            return unsafe { outcome(c, worst, true, t) };
        }
    }
    // SAFETY: forwarded.
    unsafe { outcome(c, worst, false, plan.time + plan.step) }
}

/// The outcome, with the instance's last successful time (`t` if the instance is gone).
///
/// # Safety
/// As for [`do_step`].
unsafe fn outcome(c: fmi3Instance, status: fmi3Status, early: bool, t: f64) -> StepOutcome {
    // SAFETY: forwarded.
    let last = unsafe { guard::component::<Fmi3>(c, "fmi3DoStep") }
        .map_or(t, |b| b.inner.last_successful_time());
    StepOutcome {
        status,
        early_return: early,
        last_successful_time: last,
    }
}
